"""The study runner through the Python API (examples/studies/studylib.py without --vtgear: vtgear.run in threads)
against the same cases run by the real `vtgear run` in child processes: the same files, the same figures bit for
bit, folders of one runner taken as done by the other, a timeout stops a case, a bad override is named."""
import csv
import json
import os
import subprocess
import sys
import tempfile

from harness import check, done

SRC = os.environ["VTG_SOURCE_DIR"]
CLI = os.environ["VTG_CLI"]
SWEEP = os.path.join(SRC, "examples", "studies", "sweep.py")
sys.path.insert(0, os.path.join(SRC, "examples", "studies"))
import studylib  # noqa: E402

TMP = tempfile.mkdtemp(prefix="vtg_sweep_api_")
GRID = {"study": "api", "set": {"vehicle.run.track": "rigid", "vehicle.run.settle": 0.02}, "duration_s": 0.02,
        "cases": [{"speed_kmh": 300, "wheelset": "rigid", "pinion_eccentricity_m": 1e-4},
                  {"speed_kmh": 250, "wheelset": "flexible", "gear_eccentricity_m": 1e-4}]}
WALL = ("wall_time_s", "realtime_factor")


def grid(name, obj):
    p = os.path.join(TMP, name)
    with open(p, "w") as f:
        json.dump(obj, f)
    return p


def sweep(g, out, *extra, env_vtgear=None):
    env = dict(os.environ)
    env.pop("VTGEAR", None)
    if env_vtgear:
        env["VTGEAR"] = env_vtgear
    return subprocess.run([sys.executable, SWEEP, g, "--out", os.path.join(TMP, out), "--jobs", "2"] + list(extra),
                          capture_output=True, text=True, env=env, timeout=900)


g = grid("api.json", GRID)
ra = sweep(g, "api")
rp = sweep(g, "prog", "--vtgear", CLI)
check(ra.returncode == 0 and "threads (vtgear.run)" in ra.stderr, "API runner: both cases ok, in threads (%s)"
      % ra.stderr.strip()[-300:])
check(rp.returncode == 0 and "processes" in rp.stderr, "program runner: both cases ok (%s)" % rp.stderr.strip()[-200:])
for c in studylib.expand(studylib.load_grid(g)):
    name = studylib.case_name(c)
    da, dp = os.path.join(TMP, "api", "cases", name), os.path.join(TMP, "prog", "cases", name)
    with open(os.path.join(da, "summary.json")) as f:
        sa = json.load(f)
    with open(os.path.join(dp, "summary.json")) as f:
        sp = json.load(f)
    check(list(sa) == list(sp), "%s: summary.json keys in the same order" % name)
    diff = [k for k in sp if k not in WALL + ("provenance",) and sa.get(k) != sp[k]]
    check(not diff and all(type(sa[k]) is type(sp[k]) for k in sp), "%s: every figure bit for bit, same JSON types "
          "(differ: %s)" % (name, diff))
    pa, pp = sa["provenance"], sp["provenance"]
    check(list(pa) == list(pp) and pa["parameters"] == pp["parameters"] and pa["build_id"] == pp["build_id"],
          "%s: provenance keys and every parameter the same" % name)
    check(pa["command_line"].startswith("vtgear.run(speed_kmh=") and pp["command_line"].startswith("vtgear run "),
          "%s: the command line says what ran (%s)" % (name, pa["command_line"][:60]))
    fa, fp = studylib.channels_path(da), studylib.channels_path(dp)
    check(fa.endswith("channels.vtgb") and fp.endswith("channels.csv"),
          "%s: the API runner writes channels.vtgb, the program channels.csv (%s, %s)" % (name, fa, fp))
    ca, cp = studylib.read_channels(fa), studylib.read_channels(fp)
    rows = len(ca.get("time_s", []))
    check(rows > 100 and list(ca) == list(cp) and ca == cp,
          "%s: the binary and the CSV channels: the same columns and %d rows, bit for bit" % (name, rows))
    check(studylib.channels_header(fa) == studylib.channels_header(fp), "%s: the same header" % name)
    check(all(os.path.isfile(os.path.join(da, x)) for x in ("run.log", "run.json", "case.json")),
          "%s: run.log, run.json, case.json beside them" % name)
    with open(os.path.join(da, "run.json")) as f:
        check(json.load(f)["dmf_rms_N"] == sp["dmf_rms_N"], "%s: run.json is the summary object" % name)
with open(os.path.join(TMP, "api", "api", "summary.csv")) as f:
    ta = list(csv.DictReader(f))
with open(os.path.join(TMP, "prog", "api", "summary.csv")) as f:
    tp = list(csv.DictReader(f))
check([k for r, s in zip(ta, tp) for k in r if k not in WALL and r[k] != s[k]] == [] and "provenance" not in ta[0],
      "summary.csv: every cell but the wall time equal, no provenance column")
with open(os.path.join(TMP, "api", "api", "params.json")) as f:
    ja = {e["key"]: e["value"] for e in json.load(f)["params"]}
with open(os.path.join(TMP, "prog", "api", "params.json")) as f:
    jp = {e["key"]: e["value"] for e in json.load(f)["params"]}
check(ja == jp and ja["vehicle.run.track"] == "rigid", "params.json: the same %d values" % len(ja))
r = subprocess.run([CLI, "params", os.path.join(TMP, "api", "api", "params.txt"), "--json"], capture_output=True,
                   text=True)
check(r.returncode == 0 and {e["key"]: e["value"] for e in json.loads(r.stdout)["params"]} == jp,
      "params.txt of the API runner is a case file giving the same parameter set")

# the program's folders are done for the API runner (and the other way round)
r = sweep(g, "prog")
check(r.returncode == 0 and "2 done before, 0 to run" in r.stderr, "API runner takes the program's cases as done")
# a timeout stops a case at its next progress call
r = sweep(grid("slow.json", dict(GRID, study="slow", duration_s=5.0, cases=GRID["cases"][:1])), "slow",
          "--timeout", "1")
check(r.returncode == 2 and "timed out after 1" in r.stdout + r.stderr, "--timeout 1 stops a 5 s case (%s)"
      % (r.stdout + r.stderr).strip()[-200:])
# a bad override is named
r = sweep(grid("bad.json", dict(GRID, study="bad", set={"solver.dt": -1})), "bad")
check(r.returncode == 1 and "solver.dt" in r.stderr and "outside" in r.stderr, "an override out of bounds is named "
      "(%s)" % r.stderr.strip()[-160:])
done()
