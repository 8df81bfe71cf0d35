"""Sweep runner (examples/studies/sweep.py, studylib.py) against the FAKE vtgear of this folder.

Parallel runs, resumability, the summary table, the parameter set, failing cases, missing program, bad grids.
Standard library only."""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.environ.get("VTG_SOURCE_DIR", os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, os.path.join(SRC, "tests", "python"))
sys.path.insert(0, os.path.join(SRC, "examples", "studies"))
from harness import check, done, raises  # noqa: E402
import studylib  # noqa: E402

FAKE = os.path.join(HERE, "fake_vtgear.py")
SWEEP = os.path.join(SRC, "examples", "studies", "sweep.py")
TMP = tempfile.mkdtemp(prefix="vtg_sweep_")
LOG = os.path.join(TMP, "runs.log")


def write_grid(name, obj):
    p = os.path.join(TMP, name)
    with open(p, "w") as f:
        f.write(obj if isinstance(obj, str) else json.dumps(obj))
    return p


def sweep(grid, *extra, env=None, out="out"):
    e = dict(os.environ, FAKE_VTGEAR_LOG=LOG)
    e.pop("FAKE_VTGEAR_FAIL_SPEED", None)
    e.update(env or {})
    argv = [sys.executable, SWEEP, grid, "--vtgear", FAKE, "--out", os.path.join(TMP, out), "--jobs", "2"] + list(extra)
    return subprocess.run(argv, capture_output=True, text=True, env=e, timeout=300)


def log_lines():
    if not os.path.isfile(LOG):
        return []
    with open(LOG) as f:
        return [json.loads(x) for x in f if x.strip()]


def reset_log():
    if os.path.isfile(LOG):
        os.remove(LOG)


GRID = {"study": "demo", "description": "test grid", "set": {"track.irregularity.spectrum": "chinese-hsr"},
        "duration_s": 0.1,
        "grid": {"speed_kmh": [100, 200, 300, 350], "wheelset": ["flexible", "rigid"],
                 "pinion_eccentricity_m": [1e-4], "seed": [7]}}

# ---- a first sweep: 8 cases on 2 processes ----
g1 = write_grid("demo.json", GRID)
reset_log()
r = sweep(g1, env={"FAKE_VTGEAR_SLEEP": "0.5"})
check(r.returncode == 0, "first sweep exits 0 (status %d; %s)" % (r.returncode, r.stderr.strip()[-200:]))
runs = log_lines()
check(len(runs) == 8, "first sweep runs 8 cases (%d)" % len(runs))
# parallel: count how many runs were alive at each start
overlap = max(sum(1 for q in runs if q["start"] <= p["start"] < q["end"]) for p in runs) if runs else 0
check(overlap == 2, "runs overlap in time: at most and at least 2 at once with --jobs 2 (%d)" % overlap)
check(len({p["pid"] for p in runs}) == 8, "each case is its own process")
check(all(p["openblas"] == "1" for p in runs), "children run with OPENBLAS_NUM_THREADS=1")
check(all("track.irregularity.seed=7" in " ".join(p["argv"]) for p in runs), "the seed goes through --set "
      "track.irregularity.seed=7")
check(all("--set" in p["argv"] and "track.irregularity.spectrum=chinese-hsr" in p["argv"] for p in runs),
      "the study's --set overrides reach every case")
check(all(a in runs[0]["argv"] for a in ("--speed-kmh", "--wheelset", "--pinion-eccentricity", "--gear-eccentricity",
                                        "--duration", "--out", "--json", "--quiet")), "docs/vehicle.md §6.0 flags are passed")
check(r.stderr.count("[") >= 8 and "[8/8]" in r.stderr, "progress lines on stderr ([k/8])")
out = os.path.join(TMP, "out")
cases = sorted(os.listdir(os.path.join(out, "cases")))
check(len(cases) == 8, "8 case folders (%d)" % len(cases))
check("v300_rigid_pe100um_ge0um_s7_d0p1s" in cases[0] or any(c.startswith("v300_rigid_pe100um_ge0um_s7_d0p1s")
                                                              for c in cases),
      "folder named from the parameters (%s)" % cases[-1])
check(all(os.path.isfile(os.path.join(out, "cases", c, f)) for c in cases
          for f in ("summary.json", "channels.csv", "case.json", "run.log")),
      "every case folder keeps summary.json, channels.csv, case.json, run.log")
# the parameter set of the study
with open(os.path.join(out, "demo", "params.json")) as f:
    pj = json.load(f)
vals = {e["key"]: e["value"] for e in pj["params"]}
check(vals.get("track.irregularity.spectrum") == "chinese-hsr", "params.json holds the study's override")
check(vals.get("gear.pinion.teeth") == 35, "params.json holds the whole registry (gear.pinion.teeth = 35)")
check(os.path.getsize(os.path.join(out, "demo", "params.txt")) > 0, "params.txt written")
# the table
rows = studylib.read_table(os.path.join(out, "demo", "summary.csv"))
check(len(rows) == 8 and all(x["status"] == "ok" for x in rows), "summary.csv: 8 rows, all ok")
hdr = open(os.path.join(out, "demo", "summary.csv")).readline().strip().split(",")
check(all(k in hdr for k in studylib.SUMMARY_KEYS), "summary.csv has every summary key of docs/vehicle.md §6.0")
row = studylib.select(rows, speed_kmh=300.0, wheelset="rigid")[0]
with open(os.path.join(out, "cases", row["case"], "summary.json")) as f:
    sj = json.load(f)
check(all(math.isclose(row[k], sj[k], rel_tol=1e-12) for k in ("dmf_rms_N", "lcf_left_max_N", "realtime_factor")),
      "table values are those of the case's summary.json")
# wheel-rail RMS from the channels: the fake's vertical force is 65 kN + a sin(2 pi 50 t), a = 4 kN v/300,
# 5 whole periods in 0.1 s, so RMS = sqrt(65000^2 + a^2/2) and the standard deviation a/sqrt(2) (closed form).
a_ = 4000.0 * 300.0 / 300.0
check(math.isclose(row["wr_left_vert_rms_N"], math.sqrt(65000.0 ** 2 + a_ * a_ / 2), rel_tol=1e-6),
      "wheel-rail vertical RMS = closed form (%.3f N)" % row["wr_left_vert_rms_N"])
check(math.isclose(row["wr_left_vert_std_N"], a_ / math.sqrt(2), rel_tol=1e-5),
      "wheel-rail vertical std = a/sqrt(2) (%.3f N)" % row["wr_left_vert_std_N"])
check(all(k in hdr for k in ("wr_right_lat_rms_N", "dmf_std_N", "lcf_left_std_N")), "derived columns in the table")
dj = os.path.join(out, "cases", row["case"], "derived.json")
with open(dj) as f:
    cached = json.load(f)
check(math.isclose(cached["metrics"]["wr_left_vert_rms_N"], row["wr_left_vert_rms_N"], rel_tol=1e-12),
      "derived metrics cached in derived.json")
cached["metrics"]["wr_left_vert_rms_N"] = -1.0
with open(dj, "w") as f:
    json.dump(cached, f)
check(studylib.cached_derived_metrics(os.path.dirname(dj), 0.1)["wr_left_vert_rms_N"] == -1.0,
      "the cache is used while channels.csv is unchanged")
check(studylib.cached_derived_metrics(os.path.dirname(dj), 0.05)["wr_left_vert_rms_N"] > 0,
      "another statistics window recomputes")
os.utime(os.path.join(os.path.dirname(dj), "channels.csv"))
check(studylib.cached_derived_metrics(os.path.dirname(dj), 0.1)["wr_left_vert_rms_N"] > 0,
      "a rewritten channels.csv recomputes")

# ---- resumability ----
reset_log()
r = sweep(g1)
check(r.returncode == 0 and not log_lines(), "second sweep runs nothing (%d runs)" % len(log_lines()))
check("8 skipped" in r.stdout, "second sweep reports 8 skipped (%s)" % r.stdout.strip())
g2 = write_grid("demo.json", dict(GRID, grid=dict(GRID["grid"], speed_kmh=[100, 200, 250, 300, 350])))
reset_log()
r = sweep(g2)
new = log_lines()
check(r.returncode == 0 and len(new) == 2, "grid with one more speed runs only the 2 new cases (%d)" % len(new))
check(all("250" in p["argv"][p["argv"].index("--speed-kmh") + 1] for p in new), "the new cases are those at 250 km/h")
check(len(studylib.read_table(os.path.join(out, "demo", "summary.csv"))) == 10, "table now has 10 rows")
# changed recorded inputs make a case run again; so does a missing summary
one = os.path.join(out, "cases", cases[0])
with open(os.path.join(one, "case.json")) as f:
    cj = json.load(f)
cj["duration_s"] = 99.0
with open(os.path.join(one, "case.json"), "w") as f:
    json.dump(cj, f)
os.remove(os.path.join(out, "cases", cases[1], "summary.json"))
reset_log()
r = sweep(g2)
check(len(log_lines()) == 2, "a case with other recorded inputs and one without summary.json are rerun (%d)"
      % len(log_lines()))
# a summary whose own inputs disagree is not taken as done
with open(os.path.join(one, "summary.json")) as f:
    sj = json.load(f)
sj["speed_kmh"] = 123.0
with open(os.path.join(one, "summary.json"), "w") as f:
    json.dump(sj, f)
reset_log()
sweep(g2)
check(len(log_lines()) == 1, "a summary.json of another speed is not taken as done (%d rerun)" % len(log_lines()))
# a different --set in the grid is another case (other folder)
g3 = write_grid("demo3.json", dict(GRID, study="demo3", set={"track.irregularity.spectrum": "german-low"},
                                   grid=dict(GRID["grid"], speed_kmh=[300], wheelset=["flexible"])))
reset_log()
sweep(g3)
check(len(log_lines()) == 1, "the same case under other --set overrides runs again, in its own folder")

# ---- a failing case is reported and stops nothing ----
gf = write_grid("fail.json", dict(GRID, study="failing"))
reset_log()
r = sweep(gf, env={"FAKE_VTGEAR_FAIL_SPEED": "200"}, out="outf")
check(r.returncode == 2, "a failing case gives exit status 2 (%d)" % r.returncode)
check(len(log_lines()) == 6, "the 6 other cases ran (%d)" % len(log_lines()))
check("failed" in r.stderr and "v200" in r.stderr, "the failure is reported on stderr")
check("failed: v200" in r.stdout, "the failure is listed in the final report")
rows = studylib.read_table(os.path.join(TMP, "outf", "failing", "summary.csv"))
st = {(x["speed_kmh"], x["status"]) for x in rows}
check((200.0, "failed") in st and (300.0, "ok") in st and len(rows) == 8, "the table marks the failed cases")
ft = open(os.path.join(TMP, "outf", "failing", "failed.txt")).read()
check(len(ft.strip().splitlines()) == 2 and all(x.startswith("v200") for x in ft.splitlines()) and "status 1" in ft, "failed.txt lists both failed cases with the exit status")
fdir = [c for c in os.listdir(os.path.join(TMP, "outf", "cases")) if c.startswith("v200_flexible")][0]
check("synthetic failure" in open(os.path.join(TMP, "outf", "cases", fdir, "run.log")).read(),
      "the case's run.log keeps vtgear's message")
reset_log()
r = sweep(gf, out="outf")
check(r.returncode == 0 and len(log_lines()) == 2, "after the fix only the 2 failed cases run (%d)" % len(log_lines()))
# no channels.csv: a failure, not a silent success
reset_log()
gn = write_grid("nochan.json", dict(GRID, study="nochan", grid=dict(GRID["grid"], speed_kmh=[150])))
r = sweep(gn, env={"FAKE_VTGEAR_NO_CHANNELS": "1"}, out="outn")
check(r.returncode == 2 and "no channel file" in r.stdout, "a run without channels.csv is a failure")

# ---- --pool: the cases of two grids that share some, each run once, in one pool, then both tables ----
reset_log()
ga = write_grid("poola.json", dict(GRID, study="poola", grid=dict(GRID["grid"], speed_kmh=[120, 140])))
gb = write_grid("poolb.json", dict(GRID, study="poolb", grid=dict(GRID["grid"], speed_kmh=[140, 160])))
r = subprocess.run([sys.executable, SWEEP, ga, gb, "--pool", "--vtgear", FAKE, "--out", os.path.join(TMP, "outp"),
                    "--jobs", "2"], capture_output=True, text=True, env=dict(os.environ, FAKE_VTGEAR_LOG=LOG), timeout=300)


def flag(argv, name):
    return argv[argv.index(name) + 1] if name in argv else "?"


names = sorted("%s_%s" % (flag(x["argv"], "--speed-kmh"), flag(x["argv"], "--wheelset")) for x in log_lines())
check(r.returncode == 0 and len(names) == 6 and len(set(names)) == 6,
      "--pool: the 6 distinct cases of two grids run once each (%d runs: %s)" % (len(names), ", ".join(names)))
check(all(os.path.isfile(os.path.join(TMP, "outp", s, "summary.csv")) for s in ("poola", "poolb")),
      "--pool: both studies' tables written")

# ---- missing program ----
r = subprocess.run([sys.executable, SWEEP, g1, "--vtgear", os.path.join(TMP, "no", "vtgear"), "--out",
                    os.path.join(TMP, "outx")], capture_output=True, text=True,
                   env=dict(os.environ, VTGEAR=os.path.join(TMP, "none")))
check(r.returncode == 1 and "vtgear program not found" in r.stderr, "missing vtgear: status 1 and a message (%s)"
      % r.stderr.strip())
raises(lambda: studylib.find_vtgear(os.path.join(TMP, "nothing")), studylib.StudyError, "find_vtgear names the path",
       "nothing")
os.environ["VTGEAR"] = FAKE
check(studylib.find_vtgear(None) == FAKE, "$VTGEAR is used when there is no option")
del os.environ["VTGEAR"]

# ---- bad grid files ----
for name, text, what in (
        ("bad1.json", "{not json", "not valid JSON"),
        ("bad2.json", json.dumps({"study": "x", "duration_s": 1, "grid": {"speeed_kmh": [1]}}), "unknown grid axis"),
        ("bad3.json", json.dumps({"study": "x", "duration_s": 1, "grid": {"wheelset": ["soft"]}}), "'flexible' or"),
        ("bad4.json", json.dumps({"duration_s": 1, "grid": {"speed_kmh": [300]}}), "missing key 'study'"),
        ("bad5.json", json.dumps({"study": "x", "duration_s": 1, "grid": {"speed_kmh": []}}), "non-empty list"),
        ("bad6.json", json.dumps({"study": "x", "duration_s": 1, "grid": {"pinion_eccentricity_m": [100]}}),
         "metres"),
        ("bad7.json", json.dumps({"study": "x", "duration_s": 1, "cases": [{"speed": 300}]}), "unknown key 'speed'"),
        ("bad8.json", json.dumps({"study": "x", "duration_s": -1, "cases": [{}]}), "duration_s"),
        ("bad9.json", json.dumps([1, 2]), "top level"),
        ("bad10.json", json.dumps({"study": "x", "duration_s": 1}), "needs 'grid'"),
        ("bad11.json", json.dumps({"study": "x", "duration_s": 1, "grid": {"speed_kmh": [300]}, "colour": 1}),
         "unknown key 'colour'")):
    r = sweep(write_grid(name, text), out="outbad")
    check(r.returncode == 1 and what in r.stderr, "bad grid %s: status 1, message has \"%s\" (%s)"
          % (name, what, r.stderr.strip()[-150:]))
r = sweep(os.path.join(TMP, "missing.json"), out="outbad")
check(r.returncode == 1 and "cannot read grid file" in r.stderr, "missing grid file: status 1 and a message")
r = sweep(write_grid("badset.json", dict(GRID, set={"track.no_such_key": 1})), out="outbad")
check(r.returncode == 1 and "track.no_such_key" in r.stderr, "unknown --set key of the study is rejected by vtgear "
      "params and named")
r = sweep(write_grid("badseed.json", dict(GRID, seed_key="track.irregularity.sead")), out="outbad")
check(r.returncode == 1 and "track.irregularity.sead" in r.stderr, "a seed key not in the registry is named")
check(not os.path.isdir(os.path.join(TMP, "outbad", "cases")), "nothing ran for the bad grids")

# ---- names, lists, column resolution ----
cs = studylib.expand(studylib.load_grid(g2))
names = [studylib.case_name(c) for c in cs]
check(len(set(names)) == len(names) == 10, "case names are unique across the grid")
c0 = dict(cs[0])
c1 = dict(c0, set=dict(c0["set"], **{"solver.dt": 1e-5}))
check(studylib.case_name(c0) != studylib.case_name(c1), "an extra --set changes the folder name")
r = subprocess.run([sys.executable, SWEEP, g2, "--list"], capture_output=True, text=True)
check(r.returncode == 0 and len(r.stdout.strip().splitlines()) == 10, "--list prints the 10 cases, runs nothing")
hdr = ["time_s", "wheel_rail_left_fx_N", "wheel_rail_left_fy_N", "wheel_rail_left_fz_N", "lcf_right_N",
       "wr_right_long_N"]
m = studylib.resolve_wheel_rail(hdr)
check(m.get("wr_left_long_N") == "wheel_rail_left_fx_N" and m.get("wr_left_vert_N") == "wheel_rail_left_fz_N"
      and m.get("wr_right_long_N") == "wr_right_long_N" and "wr_right_lat_N" not in m,
      "wheel-rail columns found under other names, LCF columns not mistaken for them")
m = studylib.resolve_wheel_rail(["time_s", "contact3.left.fz_N", "contact1.left.fz_N", "contact1.left.fx_N"])
check(m.get("wr_left_vert_N") == "contact1.left.fz_N" and m.get("wr_left_long_N") == "contact1.left.fx_N",
      "among several wheelsets the columns of wheelset 1 are taken")
hdr = ["time_s", "lcf_left_N", "wheel_left_ang_acc_rad_s2", "wheel_left_long_force_N", "wheel_left_lat_force_N",
       "wheel_left_vert_force_N", "wheel_right_long_force_N", "wheel_right_lat_force_N", "wheel_right_vert_force_N"]
m = studylib.resolve_wheel_rail(hdr)
check(len(m) == 6 and m["wr_left_long_N"] == "wheel_left_long_force_N" and m["wr_right_vert_N"] ==
      "wheel_right_vert_force_N", "the column names of vtgear run (wheel_<side>_<dir>_force_N) are found")
# the solver's CSV writer format: a '# vtgear channels' line, header with 't', a '# s,unit' line
cf = os.path.join(TMP, "solver_channels.csv")
with open(cf, "w") as f:
    f.write("# vtgear channels; sample_interval_s=0.001; t0_s=0; rows=3\nt,dmf_N,wr_left_lat_N\n# s,N,N\n"
            "0,1,2\n0.001,3,4\n0.002,5,6\n")
ch = studylib.read_channels(cf)
check(ch.get("time_s") == [0.0, 0.001, 0.002] and ch.get("dmf_N") == [1.0, 3.0, 5.0],
      "channels in the solver's CSV format (comment lines, 't' column) are read")
with open(cf, "a") as f:
    f.write("0.003,oops,1\n")
raises(lambda: studylib.read_channels(cf), studylib.StudyError, "a malformed channels row is named", "data row 4")
with open(cf, "w") as f:
    f.write("# only a comment\n")
raises(lambda: studylib.read_channels(cf), studylib.StudyError, "an empty channels file is refused", "empty")
grid_dir = os.path.join(SRC, "examples", "studies", "grids")
for gname in sorted(os.listdir(grid_dir)):
    g = studylib.load_grid(os.path.join(grid_dir, gname))
    full, quick = studylib.expand(g), studylib.expand(studylib.apply_quick(g))
    shorter = len(full) > len(quick) or quick[0]["duration_s"] < full[0]["duration_s"]
    check(len(full) >= len(quick) > 0 and shorter and all(c["seed"] == 1 for c in full),
          "study grid %s expands (%d cases, %d quick, fewer or shorter, seed fixed)" % (gname, len(full), len(quick)))
    # the slab track's creep-damping step limit grows with the speed (3.9e-6 s at 100 km/h, docs/timestep.md): one
    # solver.dt cannot serve a speed sweep, so every case takes its step from the limit
    check(all(c["set"].get("vehicle.run.dt_policy") == "creep_limit" for c in full + quick),
          "study grid %s runs every case with vehicle.run.dt_policy = creep_limit" % gname)

shutil.rmtree(TMP, ignore_errors=True)
done()
