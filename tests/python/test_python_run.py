"""vtgear.run(): a short run of the coupled model through the binding, the same figures as `vtgear run`,
the summary keys of docs/vehicle.md §6.0 and channels, and bad input raising VtgError / TypeError."""
import json
import os
import subprocess
import tempfile

from harness import check, raises, done

import vtgear

SHORT = ["vehicle.run.track=rigid", "vehicle.run.settle=0.01"]
res = vtgear.run(speed_kmh=250, pinion_eccentricity=50e-6, duration=0.02, set=SHORT)
need_summary = ["speed_kmh", "wheelset", "pinion_eccentricity_m", "gear_eccentricity_m", "duration_s", "dt_s",
                "bogie_lat_acc_rms_g", "bogie_vert_acc_rms_g", "gearbox_lat_acc_rms_g", "gearbox_vert_acc_rms_g",
                "dmf_rms_N", "dmf_max_N", "lcf_left_rms_N", "lcf_right_rms_N", "lcf_left_max_N", "lcf_right_max_N",
                "pinion_ang_acc_rms_rad_s2", "gear_ang_acc_rms_rad_s2", "wheel_left_ang_acc_rms_rad_s2",
                "wheel_right_ang_acc_rms_rad_s2", "wall_time_s", "realtime_factor"]
missing = [k for k in need_summary if k not in res.summary]
check(not missing, "summary dict has the summary keys of docs/vehicle.md §6.0 (missing: %s)" % (", ".join(missing) or "none"))
check(abs(res.summary["speed_kmh"] - 250) < 1e-9 and abs(res.summary["pinion_eccentricity_m"] - 50e-6) < 1e-15,
      "study flags reach the case (speed %g km/h, e_p %g m)" % (res.summary["speed_kmh"], res.summary["pinion_eccentricity_m"]))
need_channels = ["time_s", "speed_m_s", "dmf_N", "lcf_left_N", "lcf_right_N", "bogie_lat_acc_m_s2",
                 "bogie_vert_acc_m_s2", "gearbox_lat_acc_m_s2", "gearbox_vert_acc_m_s2", "pinion_ang_acc_rad_s2",
                 "gear_ang_acc_rad_s2", "wheel_left_ang_acc_rad_s2", "wheel_right_ang_acc_rad_s2"]
missing = [k for k in need_channels if k not in res.channels]
check(not missing, "channels include the channels of docs/vehicle.md §6.0 (missing: %s)" % (", ".join(missing) or "none"))
t = list(res.channels["time_s"])
check(len(t) > 100 and all(b > a for a, b in zip(t, t[1:])), "time column increases over %d rows" % len(t))
dmf = list(res.channels["dmf_N"])
rms = (sum(x * x for x in dmf) / len(dmf)) ** 0.5
check(abs(rms - res.summary["dmf_rms_N"]) <= 1e-6 * rms, "dmf_rms_N equals the RMS of the dmf_N column (%.6g N)" % rms)

# The command and the binding run the same case to the same figures (deterministic).
cli = subprocess.run([os.environ["VTG_CLI"], "run", "--speed-kmh", "250", "--pinion-eccentricity", "50e-6",
                      "--duration", "0.02", "--set", SHORT[0], "--set", SHORT[1], "--json", "--quiet"],
                     capture_output=True, text=True)
ok = cli.returncode == 0
summary = json.loads(cli.stdout) if ok else {}
check(ok and abs(summary.get("dmf_rms_N", 0) - res.summary["dmf_rms_N"]) <= 1e-9 * res.summary["dmf_rms_N"],
      "vtgear run --json gives the same dmf_rms_N (%s)" % (summary.get("dmf_rms_N") if ok else cli.stderr.strip()))

raises(lambda: vtgear.run(duration=-1.0, set=SHORT), vtgear.VtgError, "negative duration raises", "vehicle.run.duration")
raises(lambda: vtgear.run(duration=0.01, set=["vehicle.run.nothing=1"]), vtgear.VtgError, "unknown key raises",
       "vehicle.run.nothing")
raises(lambda: vtgear.run(speed=3), TypeError, "unknown flag raises TypeError", "speed")
raises(lambda: vtgear.run(case="/nonexistent/case.ini"), vtgear.VtgError, "missing case file raises", "case.ini")

# RunResult.write in each format: the same channels read back (vtgear.channels.read), an unknown format refused
with tempfile.TemporaryDirectory() as tmp:
    got = {}
    for fmt in ("csv", "vtgb"):
        chan, summ = res.write(os.path.join(tmp, fmt), format=fmt)
        rec = vtgear.channels.read(chan)
        got[fmt] = [list(rec.column(i)) for i in range(rec.cols)]
        check(chan.endswith("channels." + fmt) and os.path.isfile(summ), "write(format=%r) writes %s" % (fmt, chan))
    check(got["csv"] == got["vtgb"] and len(got["csv"][0]) > 100, "csv and vtgb hold the same numbers")
    raises(lambda: res.write(os.path.join(tmp, "x"), format="txt"), ValueError, "an unknown format is refused", "txt")
done()
