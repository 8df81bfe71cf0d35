#!/usr/bin/env python3
"""Sweep runner of the paper's studies: run a grid of cases of the coupled model in parallel, resumably.

usage: sweep.py GRID.json [GRID.json ...] [--out DIR] [--vtgear PATH] [--jobs N] [--quick] [--quiet]
                [--timeout S] [--list] [--pool]

Each case runs in its own folder DIR/cases/<name>/ (name from speed, wheelset, eccentricities, seed,
duration, integrator and a hash of extra --set overrides) and keeps summary.json, the channels (channels.vtgb
from the Python package, channels.csv from a program), run.log and case.json (the inputs). A case is skipped
when its summary.json exists and its recorded inputs match.
Per study: DIR/<study>/summary.csv (one row per case), params.json and params.txt (the parameter set with
the study's overrides), failed.txt. The runner: the Python package (vtgear.run in --jobs threads; the library
runs them in parallel) unless a vtgear program is given by --vtgear or $VTGEAR (one child process per case).
Exit status 0 when every case ran, 1 on a bad grid, a missing program or no loadable package, 2 when some case
failed. --pool runs the cases of all the grids in one pool first (each case once), so no core idles at the end
of one grid while the next grid's cases wait; the tables follow. Standard library and the vtgear package.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import studylib  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(prog="sweep.py", description=__doc__.split("\n")[0],
                                 epilog="\n".join(__doc__.split("\n")[4:]),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("grids", nargs="+", help="grid files (JSON, see examples/studies/grids/)")
    ap.add_argument("--out", default=os.path.join(studylib.SOURCE_DIR, "build", "studies"),
                    help="output root (default build/studies)")
    ap.add_argument("--vtgear", help="the vtgear program to run each case as a child process (default $VTGEAR; without either, the cases run through the Python package, vtgear.run, in threads)")
    ap.add_argument("--jobs", type=int, default=None, help="cases at once (default os.cpu_count())")
    ap.add_argument("--quick", action="store_true", help="the grids' coarse smoke-run variant")
    ap.add_argument("--quiet", action="store_true", help="no progress on stderr")
    ap.add_argument("--timeout", type=float, default=None, help="seconds after which a case is stopped")
    ap.add_argument("--list", action="store_true", help="print the cases and their folders, run nothing")
    ap.add_argument("--pool", action="store_true", help="run the cases of all the grids in one pool first")
    a = ap.parse_args(argv)
    nfailed = 0
    try:
        if a.pool and not a.list:
            studylib.run_pool(a.grids, a.out, a.vtgear, a.jobs, a.quick, a.quiet, a.timeout)
        for path in a.grids:
            if a.list:
                g = studylib.load_grid(path)
                if a.quick:
                    g = studylib.apply_quick(g)
                for c in studylib.expand(g):
                    print("%s\t%s" % (g["study"], studylib.case_name(c)))
                continue
            grid, results, rows = studylib.run_study(path, a.out, a.vtgear, a.jobs, a.quick, a.quiet, a.timeout)
            bad = [r for r in results if r["status"] == "failed"]
            nfailed += len(bad)
            print("study %s: %d cases (%d run, %d skipped, %d failed); table %s"
                  % (grid["study"], len(results), sum(r["status"] == "ok" for r in results),
                     sum(r["status"] == "skipped" for r in results), len(bad),
                     os.path.join(a.out, grid["study"], "summary.csv")))
            for r in bad:
                print("  failed: %s: %s" % (r["name"], r["message"]))
    except studylib.StudyError as exc:
        sys.stderr.write("sweep.py: %s\n" % exc)
        return 1
    return 2 if nfailed else 0


if __name__ == "__main__":
    sys.exit(main())
