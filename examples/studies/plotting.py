"""What the three study programs share: their command line, matplotlib, and the channel windows."""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import studylib  # noqa: E402

MISSING_MPL = 3  # exit status when the figures could not be drawn for want of matplotlib


def parse_args(prog, doc, argv=None):
    ap = argparse.ArgumentParser(prog=prog, description=doc.strip().split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=doc)
    ap.add_argument("--quick", action="store_true",
                    help="coarse grid and short duration (smoke run); output under build/studies-quick")
    ap.add_argument("--out", help="study output root (default build/studies, build/studies-quick with --quick)")
    ap.add_argument("--figures", help="folder of the PNG figures (default docs/figures, OUT/figures with --quick)")
    ap.add_argument("--vtgear", help="the vtgear program to run each case as a child process (default $VTGEAR; without either, the cases run through the Python package, vtgear.run, in threads)")
    ap.add_argument("--jobs", type=int, default=None, help="cases at once (default os.cpu_count())")
    ap.add_argument("--quiet", action="store_true", help="no progress on stderr")
    ap.add_argument("--no-plot", action="store_true", help="run the cases and write the tables only")
    a = ap.parse_args(argv)
    if a.out is None:
        a.out = os.path.join(studylib.SOURCE_DIR, "build", "studies-quick" if a.quick else "studies")
    if a.figures is None:
        a.figures = os.path.join(a.out, "figures") if a.quick else os.path.join(studylib.SOURCE_DIR, "docs", "figures")
    return a


def legend(ax, **kw):
    """A legend only when something labelled was drawn."""
    if ax.get_legend_handles_labels()[0]:
        ax.legend(**kw)


def pyplot(prog, rows=None):
    """matplotlib.pyplot with the Agg backend, or None after saying clearly that it is missing.

    With rows given and no finished case among them, returns False: there is nothing to draw, and an empty
    figure must not replace a real one."""
    if rows is not None and not any(r.get("status") == "ok" for r in rows):
        sys.stderr.write("%s: no case finished, so no figure was drawn (see the failed cases)\n" % prog)
        return False
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except ImportError:
        sys.stderr.write(
            "%s: matplotlib is missing from this interpreter (%s), so no figure was drawn; the cases and tables "
            "were written. Install Debian's python3-matplotlib (scripts/deps.sh python3-matplotlib) and run the "
            "study with /usr/bin/python3.\n" % (prog, sys.executable))
        return None


def case_dir(out_root, case):
    return os.path.join(out_root, "cases", studylib.case_name(case))


def load_case(out_root, case, columns=None):
    """(summary dict, channels dict restricted to the statistics window) of a finished case."""
    import json
    d = case_dir(out_root, case)
    with open(os.path.join(d, "summary.json")) as f:
        summary = json.load(f)
    ch = studylib.read_channels(studylib.channels_path(d), columns)
    t = ch.get("time_s", [])
    i0 = studylib.window(t, case["duration_s"])
    return summary, {k: v[i0:] for k, v in ch.items()}


def last_seconds(ch, seconds):
    t = ch["time_s"]
    i0 = studylib.window(t, seconds)
    return {k: v[i0:] for k, v in ch.items()}


def sample_rate(t):
    if len(t) < 2:
        raise studylib.StudyError("the channel file has fewer than two samples")
    return (len(t) - 1) / (t[-1] - t[0])


def save(plt, fig, folder, name, written):
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)


def finish(prog, a, grid, results, written, plotted):
    bad = [r for r in results if r["status"] == "failed"]
    print("%s: %d cases (%d run now, %d done before, %d failed); table %s; parameter set %s"
          % (prog, len(results), sum(r["status"] == "ok" for r in results),
             sum(r["status"] == "skipped" for r in results), len(bad),
             os.path.join(a.out, grid["study"], "summary.csv"), os.path.join(a.out, grid["study"], "params.json")))
    for r in bad:
        print("  failed: %s: %s" % (r["name"], r["message"]))
    for p in written:
        print("  figure %s" % p)
    if plotted is None and not a.no_plot:
        return MISSING_MPL
    return 2 if bad else 0


def start(prog, doc, grid_path, argv=None):
    """Command line, the study's runs and matplotlib: (args, grid, results, rows, plt) or an exit status.

    plt is None without matplotlib (or with --no-plot), False when no case finished."""
    a = parse_args(prog, doc, argv)
    try:
        grid, results, rows = studylib.run_study(grid_path, a.out, a.vtgear, a.jobs, a.quick, a.quiet)
    except studylib.StudyError as exc:
        sys.stderr.write("%s: %s\n" % (prog, exc))
        return 1
    plt = None if a.no_plot else pyplot(prog, rows)
    return a, grid, results, rows, plt


def speed_curve(rows, y, scale=1.0, **where):
    """(speeds, values x scale) of the finished rows matching where, sorted by speed."""
    pts = sorted((r["speed_kmh"], r[y] * scale) for r in studylib.select(rows, **where)
                 if isinstance(r.get(y), (int, float)))
    return [p[0] for p in pts], [p[1] for p in pts]


WHEELSET_STYLE = {"flexible": dict(color="tab:blue", marker="o", label="WS-F (flexible)"),
                  "rigid": dict(color="tab:red", marker="s", linestyle="--", label="WS-R (rigid)")}


def wheelset_figure(plt, rows, panels, title, where=None, paper=None):
    """One panel per (column, scale, y label, subtitle): the column against speed, flexible and rigid.
    paper: {column: [(speed_kmh, wheelset, value in the panel's unit), ...]}, the paper's stated values, drawn
    as stars (examples/studies/magnitudes.py)."""
    fig, axes = plt.subplots(1, len(panels), figsize=(5.0 * len(panels), 3.8), squeeze=False)
    for ax, (y, scale, ylabel, sub) in zip(axes[0], panels):
        for ws in ("flexible", "rigid"):
            x, v = speed_curve(rows, y, scale, wheelset=ws, **(where or {}))
            if x:
                ax.plot(x, v, **WHEELSET_STYLE[ws])
        for sp, ws, val in (paper or {}).get(y, []):
            ax.plot([sp], [val], linestyle="none", marker="*", markersize=12, color=WHEELSET_STYLE[ws]["color"],
                    label="paper §3.1, %s" % WHEELSET_STYLE[ws]["label"].split(" ")[0])
        ax.set_xlabel("speed [km/h]")
        ax.set_ylabel(ylabel)
        ax.set_title(sub)
        ax.grid(True, alpha=0.3)
        legend(ax)
    fig.suptitle(title)
    return fig


def paper_wheelset(rows):
    """The wheelset of the paper's figure: flexible when any flexible case finished, else rigid (a substitute
    that the figure's title says)."""
    return "flexible" if studylib.select(rows, wheelset="flexible") else "rigid"
