"""One naming convention in every output (docs/outputs.md, "Names, units and numbers"): the unit suffixes of every
command's --json keys and CSV columns use the documented spellings (N m as _N_m, m/s as _m_s, never _Nm, _mps,
_kph, _hz, ...; degrees and km/h only beside their SI twin or as the echo of an input), each CSV column's unit
row agrees with its suffix, and every JSON number is the shortest text that reads back as the same double."""
import csv
import json
import os
import re
import subprocess
import tempfile

from harness import check, done
from vtgear.channels import read_csv, unit_from_name

CLI = os.environ["VTG_CLI"]
COMMANDS = {
    "version": ["version"],
    "params": ["params"],
    "hertz": ["hertz", "--curvature-x", "2", "--curvature-y", "5", "--load", "7e4"],
    "creep": ["creep", "--semi-axis-a", "6e-3", "--semi-axis-b", "4e-3", "--load", "7e4", "--xi", "-1e-3"],
    "mesh-stiffness": ["mesh-stiffness"],
    "traction": ["traction"],
    "contact-geometry": ["contact-geometry"],
    "irregularity": ["irregularity", "--spectrum", "chinese-hsr"],
    "track-receptance": ["track-receptance", "--points", "8", "--slabs", "3"],
    "wheelset-modes": ["wheelset-modes"],
    "gear-rig": ["gear-rig", "--set", "gear.rig.duration=0.05", "--set", "gear.rig.settle=0.05"],
    "run": ["run", "--set", "vehicle.run.track=rigid", "--set", "vehicle.run.settle=0.01", "--duration", "0.01",
            "--wheelset", "rigid"],
}
BANNED = re.compile(r"(Nm|_mps|_kph|_km_h|_hz|_HZ|_rpm|_kgm2|_rads2?|_ms2?|_mm|_kN|_MPa|_Npm|_per_s)$")
NUMBER = re.compile(r'(?<![\w".])-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w"])')


def keys_of(obj, out):
    if isinstance(obj, dict):
        for k, v in obj.items():
            if k == "parameters":  # registry keys, not output names
                continue
            out.add(k)
            keys_of(v, out)
    elif isinstance(obj, list):
        for v in obj:
            keys_of(v, out)
    return out


def digits(text):
    mant = text.lower().lstrip("-").split("e")[0].replace(".", "").lstrip("0")
    return len(mant.rstrip("0")) or 1


def strip_strings(text):
    return re.sub(r'"(?:[^"\\]|\\.)*"', '""', text)


with tempfile.TemporaryDirectory() as tmp:
    csvs = {}
    for name, args in COMMANDS.items():
        out = os.path.join(tmp, name)
        extra = ["--out", out] if name in ("traction", "irregularity", "track-receptance", "gear-rig", "run") else []
        r = subprocess.run([CLI] + args + ["--json"] + extra, capture_output=True, text=True, timeout=300)
        if not check(r.returncode == 0, "vtgear %s --json runs (%s)" % (name, r.stderr.strip()[:120])):
            continue
        data = json.loads(r.stdout)
        keys = keys_of(data, set()) if name != "params" else set()
        bad = sorted(k for k in keys if BANNED.search(k))
        check(not bad, "%s: no key with an undocumented unit spelling (%s)" % (name, bad))
        bad = sorted(k for k in keys if k.endswith("_deg") and k[:-4] + "_rad" not in keys)
        check(not bad, "%s: every _deg key beside its _rad twin (%s)" % (name, bad))
        bad = sorted(k for k in keys if k.endswith("_kmh") and k[:-4] + "_m_s" not in keys and k != "speed_kmh")
        check(not bad, "%s: every _kmh key beside its _m_s twin or the speed input (%s)" % (name, bad))
        tokens = NUMBER.findall(strip_strings(r.stdout))
        longer = [t for t in tokens if digits(t) > digits(repr(float(t)))]
        check(tokens and not longer, "%s: %d JSON numbers, each the shortest round-trip text (longer: %s)"
              % (name, len(tokens), longer[:3]))
        if extra:
            csvs[name] = [os.path.join(out, f) for f in sorted(os.listdir(out)) if f.endswith(".csv")]
    for name, files in sorted(csvs.items()):
        for path in files:
            with open(path) as f:
                header = next(csv.reader(ln for ln in f if not ln.startswith("#")))
            bad = sorted(h for h in header if BANNED.search(h.strip()))
            check(not bad, "%s %s: no column with an undocumented unit spelling (%s)"
                  % (name, os.path.basename(path), bad))
            if os.path.basename(path) == "channels.csv":
                rec = read_csv(path, use_numpy=False)
                wrong = [(n, u) for n, u in zip(rec.names, rec.units) if unit_from_name(n) and unit_from_name(n) != u]
                check(rec.names[0] == "t" and rec.units[0] == "s" and not wrong,
                      "%s channels.csv: t in s first, every unit row entry agrees with its suffix (%s)"
                      % (name, wrong))
done()
