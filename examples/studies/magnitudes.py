#!/usr/bin/env python3
"""The paper's numbers at 300 km/h beside ours: the magnitude table of docs/studies.md (Wang et al. §3.1, §3.3).

usage: magnitudes.py [--run] [--quick] [--out DIR] [--write FILE.md] [--print] [--jobs N] [--vtgear PATH]
       magnitudes.py --bands CASE_DIR [CASE_DIR ...]

Every number §3 states at 300 km/h: the eight RMS accelerations of the bogie frame and the gearbox (flexible and
rigid wheelset, §3.1), the four peak increases of the DMF and the left wheel's LCF with 100 um eccentricity of the
pinion or of the gear wheel (flexible wheelset, §3.3), and the drive's frequencies f1, f2, fm and the pinion
period (§3.3). The library's values come from the cases of grids/paper_300.json (the same cases, folders and
parameter set as the full studies, so the full run and this short one share them): --run runs them (4 cases,
a few minutes on 2 cores), otherwise the table is computed from what DIR/cases holds. The frequencies are
measured: the highest line of the DMF's amplitude spectrum within +-25 % of the kinematic value (+-5 % for fm).
Verdict: "within 20 %" when |ratio - 1| <= 0.2, "within x0.6-1.6" when 0.6 <= ratio <= 1.6, else "outside".
--write replaces the text between BEGIN_MARK and END_MARK in FILE.md.
--bands prints, for each case folder, the RMS of the frame and gearbox accelerations in frequency bands (the
mean removed): which band carries the RMS. Standard library (numpy used when importable).
"""
import argparse
import datetime
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import spectra  # noqa: E402
import studylib  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
GRID = os.path.join(HERE, "grids", "paper_300.json")
BEGIN_MARK = "<!-- studies-magnitudes:begin (written by examples/studies/magnitudes.py; do not edit by hand) -->"
END_MARK = "<!-- studies-magnitudes:end -->"

FLEX = {"wheelset": "flexible", "pinion_eccentricity_m": 0.0, "gear_eccentricity_m": 0.0}
RIGID = dict(FLEX, wheelset="rigid")
PINION = dict(FLEX, pinion_eccentricity_m=1e-4)
GEAR = dict(FLEX, gear_eccentricity_m=1e-4)

# (id, what, paper value, unit, kind, spec). kind rms: spec = (summary key, case); increase: spec = (summary key,
# eccentric case), the peak (maximum) with and without eccentricity; fluct: spec = (channel, eccentric case), the
# peak of the fluctuation about the mean instead; line: spec = (line name, case, relative window); period:
# 1 / the measured f2.
PAPER = (
    ("P1", "bogie frame lateral RMS, flexible WS (§3.1)", 0.38, "g", "rms", ("bogie_lat_acc_rms_g", FLEX)),
    ("P2", "bogie frame lateral RMS, rigid WS (§3.1)", 0.40, "g", "rms", ("bogie_lat_acc_rms_g", RIGID)),
    ("P3", "bogie frame vertical RMS, flexible WS (§3.1)", 0.73, "g", "rms", ("bogie_vert_acc_rms_g", FLEX)),
    ("P4", "bogie frame vertical RMS, rigid WS (§3.1)", 0.71, "g", "rms", ("bogie_vert_acc_rms_g", RIGID)),
    ("P5", "gearbox lateral RMS, flexible WS (§3.1)", 3.63, "g", "rms", ("gearbox_lat_acc_rms_g", FLEX)),
    ("P6", "gearbox lateral RMS, rigid WS (§3.1)", 4.11, "g", "rms", ("gearbox_lat_acc_rms_g", RIGID)),
    ("P7", "gearbox vertical RMS, flexible WS (§3.1)", 8.49, "g", "rms", ("gearbox_vert_acc_rms_g", FLEX)),
    ("P8", "gearbox vertical RMS, rigid WS (§3.1)", 8.51, "g", "rms", ("gearbox_vert_acc_rms_g", RIGID)),
    ("P1b", "the same, bogie frame over the leading axle box, lateral, flexible WS (another reading of §3.1)", 0.38,
     "g", "rms", ("bogie_box_lat_acc_rms_g", FLEX)),
    ("P2b", "the same, frame over the box, lateral, rigid WS", 0.40, "g", "rms", ("bogie_box_lat_acc_rms_g", RIGID)),
    ("P3b", "the same, frame over the box, vertical, flexible WS", 0.73, "g", "rms", ("bogie_box_vert_acc_rms_g", FLEX)),
    ("P4b", "the same, frame over the box, vertical, rigid WS", 0.71, "g", "rms", ("bogie_box_vert_acc_rms_g", RIGID)),
    ("P7b", "the same, gearbox at its hanger, vertical, flexible WS (another reading of §3.1)", 8.49, "g", "rms",
     ("gearbox_hanger_vert_acc_rms_g", FLEX)),
    ("P8b", "the same, gearbox at its hanger, vertical, rigid WS", 8.51, "g", "rms",
     ("gearbox_hanger_vert_acc_rms_g", RIGID)),
    ("P9", "DMF peak increase, pinion e = 100 um (§3.3)", 41.6, "%", "increase", ("dmf_max_N", PINION)),
    ("P10", "left-wheel LCF peak increase, pinion e = 100 um (§3.3)", 44.1, "%", "increase", ("lcf_left_max_N", PINION)),
    ("P11", "DMF peak increase, gear-wheel e = 100 um (§3.3)", 32.8, "%", "increase", ("dmf_max_N", GEAR)),
    ("P12", "left-wheel LCF peak increase, gear-wheel e = 100 um (§3.3)", 26.5, "%", "increase", ("lcf_left_max_N", GEAR)),
    ("P9f", "the same, peak of the fluctuation, max abs(DMF - mean) (another reading of §3.3)", 41.6, "%", "fluct",
     ("dmf_N", PINION)),
    ("P10f", "the same, max abs(LCF - mean), left wheel", 44.1, "%", "fluct", ("lcf_left_N", PINION)),
    ("P11f", "the same, max abs(DMF - mean), gear-wheel e", 32.8, "%", "fluct", ("dmf_N", GEAR)),
    ("P12f", "the same, max abs(LCF - mean), left wheel, gear-wheel e", 26.5, "%", "fluct", ("lcf_left_N", GEAR)),
    ("P13", "f1, gear-wheel rotation, in the DMF with gear-wheel e (§3.3)", 30.0, "Hz", "line", ("f1", GEAR, 0.25)),
    ("P14", "f2, pinion rotation, in the DMF with pinion e (§3.3)", 70.0, "Hz", "line", ("f2", PINION, 0.25)),
    ("P15", "fm, mesh frequency, in the DMF (§3.3)", 2451.0, "Hz", "line", ("fm", FLEX, 0.05)),
    ("P16", "pinion rotation period = 1 / f2 (§3.3)", 0.014, "s", "period", ("f2", PINION, 0.25)),
)

# The mechanism behind each miss, with the sensitivity figures that show it (docs/studies.md, "Magnitudes at
# 300 km/h"). Keyed by id; shown for a row whose verdict is not "within 20 %".
_LAT = ("long-wave alignment level, a rigid frame: the RMS sits at 0-20 Hz (0.070 g) and 20-100 Hz (0.059 g); the "
        "vertical roughness adds 0.006 g; the German low-disturbance spectrum (rougher in alignment) gives 0.235 g, "
        "2.6 x TB/T 3352; the poor roughness level 0.176 g with a wheel unloaded in 14.5 % of the samples; over the "
        "leading axle box the frame's yaw adds: 0.157 g flexible, 0.142 g rigid (0.41, 0.36 of the paper); Sato's "
        "spectrum applied laterally as well (a probe) changes the frame by < 2 %; the estimated lateral suspension values "
        "at the ends of their ranges by <= 3.6 %; S3's primary node stiffnesses with 1360 mm back-to-back +45 % "
        "(0.133 g)")
_VERT = ("unreachable for a rigid frame (bound): the RMS sits below 100 Hz (0-20 Hz 0.033 g, 20-100 Hz 0.044 g, above "
         "100 Hz < 0.004 g: the primary suspension isolates); 0.73 g = 19 kN RMS net force on the 2.7 t frame, i.e. "
         ">= 2.4 mm RMS box-to-frame deflection over 4 x (1.1 + 0.875) MN/m, at 40 Hz a 15 g RMS wheelset and "
         "~240 kN RMS dynamic axle load against 124 kN static; poor roughness gives 0.172 g with 14.5 % unloaded; "
         "over the leading axle box the frame's pitch (3.3-3.6 rad/s^2 RMS at 20-100 Hz, track-driven) gives 0.405 g "
         "flexible, 0.447 g rigid (0.55, 0.63 of the paper): the paper's point on the frame is not stated")
_GBL = ("no lateral short-wave input (the roughness is vertical: 0.206 -> 0.238 g) and a rigid housing; 20-100 Hz "
        "carries 0.21 g, the mesh band > 2 kHz 0.083 g; German low-disturbance alignment 0.39 g; poor roughness "
        "0.54 g with 14.5 % unloaded; no published lateral short-wave spectrum found: the probe applying Sato's "
        "spectrum laterally too gives 0.294 g flexible, 0.281 g rigid (+31-34 %, at 100-500 Hz)")
_GBV = ("excitation band and level: roughness 0.1-2 m carries it (TB/T alone 0.336 g, + roughness 1.37 g, cut at 0.1 m "
        "1.35 g, only < 0.1 m 0.41 g; contact filter off 1.371 g); 20-100 Hz 1.21 g, 100-500 Hz 0.59 g; the poor "
        "level gives 4.41 g with a wheel unloaded in 14.5 % of the samples: 8.5 g needs loss of contact or housing "
        "modes (the housing is rigid, in the paper too); at the hanger the housing's nodding about the axle gives "
        "0.84 g flexible, 0.72 g rigid without eccentricity, 1.47 g with the pinion's 100 um (f2 adds): not 8.5 g; the "
        "housing bearings and hanger at the ends of their sources' ranges move the centre by -2 to +16 % (1.52 g)")
# Rows P9-P12f: the bound peak increase <= max|d| / reference peak, d = the eccentric run minus the reference on the
# same track (docs/studies.md, "Eccentricity: a bound on the peak increase"), and the drive's closed form
# (bench/gear/eccentric_bound).
_BOUND = "bound: increase <= max|d| / reference peak, d = eccentric run - reference (same track, nearly a line); "
_P9 = (_BOUND + "the pinion's d is an f2 line of 1848 N (max 2162 N) against a 12885 N peak that holds the traction "
       "mean (8270 N): <= 16.8 %; 41.6 % needs >= 5360 N; about the mean the same line gives P9f")
_P10 = (_BOUND + "LCF d: f2 line 557 N (max 726 N) against a 5596 N peak (mean 2576 N): <= 13.0 %; 44.1 % needs "
        ">= 2468 N")
_P11 = (_BOUND + "the gear wheel's d is an f1 line of 803 N (max 1008 N) against 12885 N: <= 7.8 %; 32.8 % needs "
        ">= 4226 N; the drive's closed form gives 522 N at f1 (355-933 N over the registry ranges of coupling, rotor, "
        "pinion, bearings; 1887 N with every end at once, which cuts the pinion's f2 line to 0.22)")
_P12 = (_BOUND + "LCF d: f1 line 179 N (max 235 N; one wheel gets 0.22 of the DMF line, closed form 0.25 = "
        "r_b2 / 2 r0 x 0.91 into the creep damping) against 5596 N: <= 4.2 %; 26.5 % needs >= 1483 N")
_P9F = (_BOUND + "max|d| 2162 N against a 4615 N fluctuation peak: <= 46.8 %; 41.6 % needs >= 1920 N")
_P10F = (_BOUND + "max|d| 726 N against a 3020 N fluctuation peak: <= 24.0 %; 44.1 % needs >= 1332 N, 1.8 x ours; "
         "one wheel gets 0.30 of the DMF's f2 line")
_P11F = (_BOUND + "max|d| 1008 N against a 4615 N fluctuation peak: <= 21.8 %; 32.8 % needs >= 1514 N, 1.5 x ours; "
         "the f1 line is set by the pinion side's inertia (closed form 522 N, car 803 N: the housing nodding on its "
         "hanger amplifies it, held it gives 510 N); within the sources' ranges "
         "at most 933 N (coupling 1e5 N m/rad), which cuts the pinion's f2 line to 0.28")
_P12F = (_BOUND + "max|d| 235 N against a 3020 N fluctuation peak: <= 7.8 %; 26.5 % needs >= 800 N, 3.4 x ours; the "
         "LCF/DMF ratio of the increases is 0.78 against the paper's 0.81: the LCF path agrees, the DMF line is the gap")
# Rows P1b-P8b: the same bodies at a point off the centre of mass (docs/studies.md, "Measuring points off the centre
# of mass"); the paper names no point, so these are another reading, not the paper case's figure.
_BOXL = ("the frame's yaw (about 1 rad/s^2 RMS) x 1.25 m adds to the centre's lateral motion; still the long-wave "
         "alignment and no lateral short-wave input (the lateral probe changes the box by 0 %)")
_BOXV = ("the frame's pitch (3.3-3.6 rad/s^2 RMS at 20-100 Hz, track-driven: the two axles meet the roughness 0.030 s "
         "apart) x 1.25 m, driven partly through the gearbox hanger; the same without eccentricity; the paper's value "
         "would need 1.8 x our pitch or a point farther out; the hanger stiffness at the ends of its source's range "
         "(1e6-1e7 N/m, an estimate of 5e6) gives 0.32-0.57 g (0.44-0.78 of the paper)")
_HANG = ("the housing nods about the axle: without eccentricity (the case of §3.1) the hanger moves less than the "
         "centre, which follows the axle's bounce; with the pinion's 100 um its f2 forcing makes the hanger move more "
         "(1.47 against 1.34 g in a 1 s run); a rigid housing, as in the paper, reaches 8.5 g at neither point")
MECHANISMS = {"P1b": _BOXL, "P2b": _BOXL, "P3b": _BOXV, "P4b": _BOXV, "P7b": _HANG, "P8b": _HANG, "P1": _LAT, "P2": _LAT, "P3": _VERT, "P4": _VERT, "P5": _GBL, "P6": _GBL, "P7": _GBV, "P8": _GBV,
              "P9": _P9, "P10": _P10, "P11": _P11, "P12": _P12, "P9f": _P9F, "P10f": _P10F, "P11f": _P11F, "P12f": _P12F}


def paper_marks():
    """{summary column: [(300, wheelset, paper value)]} of the eight §3.1 accelerations (for the figures)."""
    out = {}
    for rid, what, paper, unit, kind, spec in PAPER:
        if kind == "rms":
            out.setdefault(spec[0], []).append((300.0, spec[1]["wheelset"], paper))
    return out


def verdict(ratio):
    if not isinstance(ratio, float) or math.isnan(ratio) or math.isinf(ratio):
        return "not yet run"
    if abs(ratio - 1.0) <= 0.2:
        return "within 20 %"
    if 0.6 <= ratio <= 1.6:
        return "within x0.6-1.6"
    return "outside"


# ---------------------------------------------------------------------------------------------- cases

def grid_cases(grid_path=GRID, quick=False):
    grid = studylib.load_grid(grid_path)
    if quick:
        grid = studylib.apply_quick(grid)
    return grid, studylib.expand(grid)


def find_case(cases, where):
    for c in cases:
        if all(studylib._close(c.get(k), v) for k, v in where.items()) and studylib._close(c["speed_kmh"], 300.0):
            return c
    return None


def load_summary(cases_dir, c):
    import json
    d = os.path.join(cases_dir, studylib.case_name(c))
    try:
        with open(os.path.join(d, "summary.json")) as f:
            return d, json.load(f)
    except (OSError, ValueError):
        return d, None


def peak_fluctuation(case_dir, column, duration):
    """max |x - mean| of a channel over the statistics window (nan when no channels)."""
    path = studylib.channels_path(case_dir)
    if not os.path.isfile(path):
        return float("nan")
    ch = studylib.read_channels(path, ["time_s", column])
    x = ch[column][studylib.window(ch["time_s"], duration):]
    m = sum(x) / len(x)
    return max(abs(v - m) for v in x)


def dmf_line(case_dir, duration, f_expected, rel):
    """Frequency of the highest DMF line within f_expected (1 +- rel), Hz (nan when no channels)."""
    path = studylib.channels_path(case_dir)
    if not os.path.isfile(path):
        return float("nan")
    ch = studylib.read_channels(path, ["time_s", "dmf_N"])
    i0 = studylib.window(ch["time_s"], duration)
    t, x = ch["time_s"][i0:], ch["dmf_N"][i0:]
    if len(t) < 16:
        return float("nan")
    fs = (len(t) - 1) / (t[-1] - t[0])
    freqs, amps = spectra.amplitude_spectrum(x, fs)
    best = max(((a, f) for f, a in zip(freqs, amps) if abs(f - f_expected) <= rel * f_expected), default=None)
    return best[1] if best else float("nan")


# ---------------------------------------------------------------------------------------------- table

def compute(out_dir, grid_path=GRID, vtgear=None, quick=False):
    """[(row, ours, ratio, verdict)] from the cases under out_dir/cases."""
    grid, cases = grid_cases(grid_path, quick)
    cases_dir = os.path.join(out_dir, "cases")
    dur = grid["duration_s"]
    kin = None
    try:
        params = studylib.query_params(studylib.find_vtgear(vtgear), grid["set"])
        kin = spectra.drive_frequencies_from_params(300.0, params)
    except studylib.StudyError:
        pass
    out = []
    for row in PAPER:
        rid, what, paper, unit, kind, spec = row
        ours = float("nan")
        if kind == "rms":
            c = find_case(cases, spec[1])
            if c:
                _, s = load_summary(cases_dir, c)
                if s and spec[0] in s:
                    ours = float(s[spec[0]])
        elif kind == "increase":
            c, c0 = find_case(cases, spec[1]), find_case(cases, FLEX)
            if c and c0:
                _, s = load_summary(cases_dir, c)
                _, s0 = load_summary(cases_dir, c0)
                if s and s0 and s0.get(spec[0]):
                    ours = 100.0 * (float(s[spec[0]]) / float(s0[spec[0]]) - 1.0)
        elif kind == "fluct":
            c, c0 = find_case(cases, spec[1]), find_case(cases, FLEX)
            if c and c0:
                a = peak_fluctuation(os.path.join(cases_dir, studylib.case_name(c)), spec[0], dur)
                b = peak_fluctuation(os.path.join(cases_dir, studylib.case_name(c0)), spec[0], dur)
                if b > 0:
                    ours = 100.0 * (a / b - 1.0)
        else:
            c = find_case(cases, spec[1])
            if c and kin:
                d, s = load_summary(cases_dir, c)
                if s:
                    f = dmf_line(d, dur, kin[spec[0]], spec[2])
                    ours = f if kind == "line" else 1.0 / f
        ratio = ours / paper if not math.isnan(ours) else float("nan")
        out.append((row, ours, ratio, verdict(ratio)))
    return out


def _fmt(v, unit):
    if isinstance(v, float) and math.isnan(v):
        return "—"
    if unit == "%":
        return "%+.1f %%" % v
    if unit == "Hz":
        return "%.1f Hz" % v
    if unit == "s":
        return "%.4f s" % v
    return "%.3g %s" % (v, unit)


def render(results, source=""):
    lines = []
    if source:
        lines += [source, ""]
    lines.append("| # | §3 figure at 300 km/h | paper | libvtgear | ratio | verdict | mechanism of the gap |")
    lines.append("|---|---|---|---|---|---|---|")
    counts = {}
    for (rid, what, paper, unit, kind, spec), ours, ratio, v in results:
        counts[v] = counts.get(v, 0) + 1
        mech = MECHANISMS.get(rid, "") if v != "within 20 %" else ""
        r = "—" if math.isnan(ratio) else "%.2f" % ratio
        lines.append("| %s | %s | %s | %s | %s | **%s** | %s |" % (
            rid, what.replace("|", "\\|"), _fmt(paper, unit), _fmt(ours, unit), r, v, mech.replace("|", "\\|")))
    lines.append("")
    lines.append("Totals: " + ", ".join("%s %d" % (k, n) for k, n in sorted(counts.items())) + ".")
    return "\n".join(lines), counts


def write_between_markers(path, text):
    studylib.write_between_markers(path, text, BEGIN_MARK, END_MARK)


# ---------------------------------------------------------------------------------------------- bands

BANDS = ((0.0, 20.0), (20.0, 100.0), (100.0, 500.0), (500.0, 2000.0), (2000.0, 1e9))
BAND_COLUMNS = ("bogie_lat_acc_m_s2", "bogie_vert_acc_m_s2", "gearbox_lat_acc_m_s2", "gearbox_vert_acc_m_s2")


def band_rms(x, fs, bands=BANDS):
    """RMS of x (mean removed) in each frequency band [lo, hi) from its periodogram (Parseval: the squares sum to
    the variance)."""
    n = len(x)
    m = sum(x) / n
    if spectra._np is not None:
        X = list(spectra._np.fft.fft(spectra._np.asarray(x) - m))
    else:
        X = spectra.fft([v - m for v in x])
    df = fs / n
    out = []
    for lo, hi in bands:
        p = 0.0
        for k in range(1, n // 2 + 1):
            f = k * df
            if lo <= f < hi:
                w = 1.0 if (n % 2 == 0 and k == n // 2) else 2.0
                p += w * abs(X[k]) ** 2 / (n * n)
        out.append(math.sqrt(p))
    return out


def print_bands(case_dirs, duration=None):
    g = 9.80665
    head = "  ".join("%s-%s Hz" % (int(lo), "inf" if hi > 1e8 else int(hi)) for lo, hi in BANDS)
    for d in case_dirs:
        ch = studylib.read_channels(studylib.channels_path(d), ("time_s",) + BAND_COLUMNS)
        t = ch["time_s"]
        i0 = studylib.window(t, duration) if duration else 0
        fs = (len(t[i0:]) - 1) / (t[-1] - t[i0])
        print("%s\n  RMS [g] per band: %s | total" % (os.path.basename(d.rstrip("/")), head))
        for col in BAND_COLUMNS:
            xs = ch[col][i0:]
            b = band_rms(xs, fs)
            print("  %-22s %s | %.4f" % (col, "  ".join("%.4f" % (v / g) for v in b), studylib.std(xs) / g))


# ---------------------------------------------------------------------------------------------- main

def main(argv=None):
    ap = argparse.ArgumentParser(prog="magnitudes.py", description=__doc__.split("\n")[0],
                                 epilog="\n".join(__doc__.split("\n")[4:]),
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(studylib.SOURCE_DIR, "build", "studies"),
                    help="study output root (default build/studies)")
    ap.add_argument("--run", action="store_true", help="run the 300 km/h cases of grids/paper_300.json first")
    ap.add_argument("--write", help="Markdown file whose magnitude section is replaced")
    ap.add_argument("--print", action="store_true", help="print the table on stdout")
    ap.add_argument("--quick", action="store_true", help="the grid's short smoke-run variant (0.25 s)")
    ap.add_argument("--jobs", type=int, default=None, help="cases at once for --run")
    ap.add_argument("--vtgear", help="the vtgear program to run each case as a child process (default $VTGEAR; without either, the cases run through the Python package, vtgear.run, in threads)")
    ap.add_argument("--bands", nargs="+", metavar="CASE_DIR", help="print band RMS of these case folders")
    a = ap.parse_args(argv)
    try:
        if a.bands:
            print_bands(a.bands)
            return 0
        if a.run:
            _, results, _ = studylib.run_study(GRID, a.out, a.vtgear, a.jobs, a.quick)
            if any(r["status"] == "failed" for r in results):
                sys.stderr.write("magnitudes.py: some 300 km/h cases failed (see %s)\n"
                                 % os.path.join(a.out, "paper_300", "failed.txt"))
        results = compute(a.out, GRID, a.vtgear, a.quick)
    except studylib.StudyError as exc:
        sys.stderr.write("magnitudes.py: %s\n" % exc)
        return 1
    src = "Computed by `examples/studies/magnitudes.py` from `%s` on %s." % (
        os.path.relpath(a.out, studylib.SOURCE_DIR) if a.out.startswith(studylib.SOURCE_DIR) else a.out,
        datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"))
    text, counts = render(results, src)
    return studylib.emit_table("magnitudes.py", text, counts, a.write, a.print, BEGIN_MARK, END_MARK)

if __name__ == "__main__":
    sys.exit(main())
