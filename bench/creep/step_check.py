#!/usr/bin/env python3
"""The linearly-implicit creep update against small-step explicit references (docs/timestep.md §8).

usage: step_check.py run [--vtgear PATH] [--speeds 100,200,300,350] [--wheelsets rigid,flexible]
                         [--settle 0.1] [--duration 0.3] [--dt 1e-5] [--out DIR]
       step_check.py compare REF_DIR RUN_DIR [REF_DIR RUN_DIR ...]

run: for every speed and wheelset model, `vtgear run --out` of the default case with the implicit update
(contact.creep.implicit = on, solver.dt = --dt) and of the explicit reference (off, dt = 1.25e-6 s at 100 km/h,
2.5e-6 s above: at most half the creep-damping limit of docs/timestep.md §6) into DIR/<speed><r|f>_{imp,ref};
folders that already hold a summary.json are kept. Then it compares them as `compare` does.
compare: every summary figure of RUN_DIR/summary.json against REF_DIR's, and the spectral lines of the mesh
frequency f_m = z_pinion f_pinion and its sidebands f_m +- f_pinion (the pinion eccentricity) in the recorded
channels: Hann window over the whole record, amplitude = 2 |X| / sum(w); per line the power of the nearest bin and
its two neighbours (over the window's noise bandwidth of 1.5 bins: a pure tone's amplitude) and their centroid
frequency. The sidebands sit among the broadband response to the irregularity, so they measure that too.
Prints Markdown tables. Needs numpy (Debian python3-numpy).
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.dirname(os.path.dirname(HERE))
FIGS = ["bogie_lat_acc_rms_g", "bogie_vert_acc_rms_g", "gearbox_lat_acc_rms_g", "gearbox_vert_acc_rms_g",
        "dmf_rms_N", "dmf_max_N", "lcf_left_rms_N", "lcf_right_rms_N", "lcf_left_max_N", "lcf_right_max_N",
        "pinion_ang_acc_rms_rad_s2", "gear_ang_acc_rms_rad_s2", "wheel_left_ang_acc_rms_rad_s2",
        "wheel_right_ang_acc_rms_rad_s2"]
CHANNELS = ["dmf_N", "gearbox_vert_acc_m_s2", "gearbox_lat_acc_m_s2", "pinion_ang_acc_rad_s2",
            "wheel_left_vert_force_N", "wheel_left_lat_force_N"]


def ref_dt(kmh):
    return 1.25e-6 if kmh <= 150 else 2.5e-6


def run_one(vtgear, out, kmh, ws, dt, implicit, settle, duration):
    if os.path.exists(os.path.join(out, "summary.json")):
        return
    cmd = [vtgear, "run", "--speed-kmh", str(kmh), "--wheelset", ws, "--duration", str(duration),
           "--set", "vehicle.run.settle=%g" % settle, "--set", "solver.dt=%g" % dt,
           "--set", "contact.creep.implicit=%s" % ("on" if implicit else "off"), "--out", out, "--quiet"]
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    subprocess.run(cmd, check=True, env=env)


def load(d):
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    names, rows, dt_sample = None, [], None
    with open(os.path.join(d, "channels.csv")) as f:
        for line in f:
            if line.startswith("#"):
                if "sample_interval_s=" in line:
                    dt_sample = float(line.split("sample_interval_s=")[1].split(";")[0])
                continue
            if names is None:
                names = line.strip().split(",")
                continue
            rows.append([float(x) for x in line.split(",")])
    return s, names, np.array(rows), dt_sample


def lines_of(summary):
    p = summary["provenance"]["parameters"]
    v = p["vehicle.run.speed"]
    r0 = p["wheelset.wheel.radius"]
    zp, zg = p["gear.pinion.teeth"], p["gear.wheel.teeth"]
    fp = v / (2 * math.pi * r0) * zg / zp
    fm = zp * fp
    return {"f_m - f_p": fm - fp, "f_m": fm, "f_m + f_p": fm + fp}


def line(x, fs, f0):
    """centroid frequency and amplitude of the line at f0: the Hann spectrum's power over the nearest bin +-1
    (divided by the window's noise bandwidth, 1.5 bins, so that a pure tone gives its amplitude)"""
    w = np.hanning(len(x))
    A = 2 * np.abs(np.fft.rfft((x - x.mean()) * w)) / w.sum()
    df = fs / len(x)
    k0 = int(round(f0 / df))
    P = A[k0 - 1:k0 + 2] ** 2
    return df * float(np.dot(np.arange(k0 - 1, k0 + 2), P) / P.sum()), math.sqrt(P.sum() / 1.5)


def compare(ref_dir, run_dir):
    sr, names, xr, dsr = load(ref_dir)
    si, names_i, xi, dsi = load(run_dir)
    title = "%s km/h, %s wheelsets: dt %.3g s (implicit) against %.3g s (explicit)" % (
        sr["speed_kmh"], sr["wheelset"], si["dt_s"], sr["dt_s"])
    print("\n### " + title + "\n")
    print("| summary figure | reference | implicit | deviation |")
    print("|---|---|---|---|")
    worst = (0.0, "")
    for k in FIGS:
        a, b = sr[k], si[k]
        dev = 100.0 * (b / a - 1.0) if a else float("nan")
        if abs(dev) > abs(worst[0]):
            worst = (dev, k)
        print("| %s | %.6g | %.6g | %+.3f %% |" % (k, a, b, dev))
    n = min(len(xr), len(xi))
    fs = 1.0 / dsr
    print("\n| channel | line | f ref (Hz) | f implicit (Hz) | amplitude ref | amplitude implicit | deviation |")
    print("|---|---|---|---|---|---|---|")
    wl = (0.0, "", 0.0)
    for ch in CHANNELS:
        cr, ci = names.index(ch), names_i.index(ch)
        for lname, f0 in lines_of(sr).items():
            f1, a1 = line(xr[:n, cr], fs, f0)
            f2, a2 = line(xi[:n, ci], fs, f0)
            dev = 100.0 * (a2 / a1 - 1.0)
            if abs(dev) > abs(wl[0]):
                wl = (dev, ch + " " + lname, f2 - f1)
            print("| %s | %s | %.2f | %.2f | %.5g | %.5g | %+.3f %% |" % (ch, lname, f1, f2, a1, a2, dev))
    return title, worst, wl


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--vtgear", default=os.path.join(SRC, "build", "apps", "vtgear"))
    r.add_argument("--speeds", default="100,200,300,350")
    r.add_argument("--wheelsets", default="rigid,flexible")
    r.add_argument("--settle", type=float, default=0.1)
    r.add_argument("--duration", type=float, default=0.3)
    r.add_argument("--dt", type=float, default=1e-5)
    r.add_argument("--out", default="step_check")
    c = sub.add_parser("compare")
    c.add_argument("dirs", nargs="+")
    a = ap.parse_args()
    pairs = []
    if a.cmd == "run":
        for ws in a.wheelsets.split(","):
            for s in a.speeds.split(","):
                kmh = float(s)
                base = os.path.join(a.out, "%s%s" % (s, ws[0]))
                run_one(a.vtgear, base + "_ref", kmh, ws, ref_dt(kmh), False, a.settle, a.duration)
                run_one(a.vtgear, base + "_imp", kmh, ws, a.dt, True, a.settle, a.duration)
                pairs.append((base + "_ref", base + "_imp"))
    else:
        if len(a.dirs) % 2:
            sys.exit("step_check.py compare: give REF_DIR RUN_DIR pairs")
        pairs = list(zip(a.dirs[0::2], a.dirs[1::2]))
    out = [compare(p, q) for p, q in pairs]
    print("\n| case | largest summary deviation | largest line-amplitude deviation | its frequency shift |")
    print("|---|---|---|---|")
    for title, w, l in out:
        print("| %s | %+.3f %% (%s) | %+.3f %% (%s) | %.3f Hz |" % (title, w[0], w[1], l[0], l[1], l[2]))


if __name__ == "__main__":
    main()
