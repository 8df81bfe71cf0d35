"""The Kahraman-Singh sweep of test_gear_ks against an independent harmonic-balance solution.

test_gear_ks sweeps the single-DOF gear pair with backlash (built from the library's mesh element, integrated
with RK4 at 64 steps per mesh period) up and down through the primary resonance and writes gear_ks_sweep.csv.
This test solves the same equation of motion a second way, written here from docs/gear.md section 3 (the mesh
element's documented law) with numpy only, not with libvtgear: the periodic response at the mesh frequency by
harmonic balance (H harmonics, the non-smooth force evaluated on N time samples and projected back, the
"alternating frequency-time" scheme) continued in frequency by Newton's method. The end of each branch is a
turning point of the continuation: the up-sweep must jump up where the small-amplitude branch ends, the
down-sweep must leave the large-amplitude (contact-loss) branch no later than where it ends, and on both
branches the RMS of the sweep must equal the harmonic-balance RMS.

Non-dimensional model (b_c = half the backlash, x in units of b_c, tau = omega_n t, r = omega_mesh / omega_n,
s = r tau the mesh phase): x'' + F(s, x, x') = Fm with
  DTE = x - e sin(s + kappa x),  kappa = z1 b_c / r_b (the mesh phase follows the pinion, docs/gear.md s3),
  k = 1 + a1 cos(phi) + a2 cos(2 phi) + a3 cos(3 phi),  phi = s + kappa x  (the fourier stiffness model),
  F = max(0, k DTE + 2 zeta DTE')            for DTE > 0   (drive flank, a flank never pulls)
  F = 0                                       for -2 <= DTE <= 0 (inside the backlash, no damping)
  F = min(0, k (DTE + 2) + 2 zeta DTE')      for DTE < -2  (back flank)
with the parameters of test_gear_ks: a = 0.2/0.1/0.05, zeta = 0.05, Fm = 0.1, e = 0.01, z1 = 16,
r_b = 0.05 m, b_c = 1e-4 m.

Usage: test_gear_ks_hb.py SWEEP_CSV (the file test_gear_ks wrote; CTest runs test_gear_ks first, a fixture).
"""
import csv
import os
import sys

from harness import check, check_le, done, need, skip

need("numpy")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # small products: BLAS threads only cost on a busy machine
import numpy as np  # noqa: E402

A = (0.2, 0.1, 0.05)
ZETA, FM, E_STE, BACK = 0.05, 0.1, 0.01, 2.0
KAPPA = 16 * 1e-4 / 0.05
# harmonics of the mesh frequency, time samples per mesh period: the small branch's end moves by < 1e-3 from
# N = 512 to 2048 and H = 20, the contact-loss branch's end (a non-smooth turning point) by 0.002
# (0.5055 / 0.5077 / 0.5086 at N = 512 / 1024 / 2048); the RMS on the branches by < 3e-4 relative
H, N = 12, 1024

S = 2 * np.pi * np.arange(N) / N
HK = np.arange(1, H + 1)
COS = np.cos(np.outer(HK, S))
SIN = np.sin(np.outer(HK, S))


def residual(c, r):
    """Fourier coefficients (mean, cos 1..H, sin 1..H) of x'' + F - Fm for x with coefficients c at ratio r."""
    ac, bs = c[1:H + 1], c[H + 1:]
    x = c[0] + ac @ COS + bs @ SIN
    xs = (-ac * HK) @ SIN + (bs * HK) @ COS  # dx/ds
    xss = (-ac * HK * HK) @ COS - (bs * HK * HK) @ SIN
    phi = S + KAPPA * x
    dte = x - E_STE * np.sin(phi)
    dte_rate = r * xs - E_STE * np.cos(phi) * r * (1 + KAPPA * xs)  # d(DTE)/dtau
    k = 1 + sum(an * np.cos((n + 1) * phi) for n, an in enumerate(A))
    drive = np.maximum(0.0, k * dte + 2 * ZETA * dte_rate)
    back = np.minimum(0.0, k * (dte + BACK) + 2 * ZETA * dte_rate)
    f = np.where(dte > 0, drive, np.where(dte < -BACK, back, 0.0))
    res = r * r * xss + f - FM
    return np.concatenate(([res.mean()], 2 * COS @ res / N, 2 * SIN @ res / N))


def newton(c, r):
    """Periodic solution at ratio r from the guess c (finite-difference Jacobian); None if Newton fails."""
    c = c.copy()
    for _ in range(40):
        f = residual(c, r)
        jac = np.empty((c.size, c.size))
        for i in range(c.size):
            d = np.zeros_like(c)
            d[i] = 1e-7
            jac[:, i] = (residual(c + d, r) - f) / 1e-7
        try:
            dc = np.linalg.solve(jac, -f)
        except np.linalg.LinAlgError:
            return None
        c += dc
        if not np.all(np.isfinite(c)) or np.abs(c).max() > 1e3:
            return None
        if np.linalg.norm(dc) < 1e-11:
            return c if np.linalg.norm(residual(c, r)) < 1e-9 else None
    return None


def rms(c):
    return float(np.sqrt(0.5 * np.sum(c[1:] ** 2)))


def branch(r0, grid, direction):
    """Follow one branch from r0 through the grid points in the given direction (-1 down, +1 up) with Newton
    at fixed ratio; at the branch's end (no solution near the last one) halve the step until it is below 1e-4. Returns ({grid ratio: rms},
    last ratio with a solution)."""
    c = np.zeros(2 * H + 1)
    c[0] = FM
    c = newton(c, r0)
    if c is None:
        return {}, None
    out, r, step = {}, r0, 0.005
    targets = sorted((g for g in grid if (g - r0) * direction >= 0), key=lambda g: g * direction)
    while step >= 1e-4:
        nxt = r + direction * step
        for g in targets:  # land exactly on grid points
            if (g - r) * direction > 1e-12 and (g - nxt) * direction <= 1e-12:
                nxt = g
                break
        if not 0.25 <= nxt <= 1.45:
            break
        cn = newton(c, nxt)
        if cn is None or abs(rms(cn) - rms(c)) > 0.1 * rms(c):  # no solution, or Newton fell onto another branch
            step /= 2
            continue
        c, r = cn, nxt
        if any(abs(r - g) < 1e-12 for g in grid):
            out[round(r, 6)] = rms(c)
    return out, r


if len(sys.argv) < 2 or not os.path.isfile(sys.argv[1]):
    skip("no sweep file (run test_gear_ks first: %s)" % (sys.argv[1:] or "no argument"))
rows = list(csv.DictReader(open(sys.argv[1])))
ratio = [float(q["omega_mesh_over_omega_n"]) for q in rows]
up = [float(q["rms_up_over_bc"]) for q in rows]
dn = [float(q["rms_down_over_bc"]) for q in rows]
check(len(rows) >= 100 and max(np.diff(ratio)) < 0.0051, "sweep of %d frequencies, steps <= 0.005" % len(rows))
band = [i for i in range(len(rows)) if dn[i] > 1.5 * up[i] or up[i] > 1.5 * dn[i]]
check(len(band) >= 2 and band[-1] - band[0] + 1 == len(band) and 0 < band[0] and band[-1] < len(rows) - 1,
      "one contiguous band where the sweeps differ, inside the sweep (%d points)" % len(band))
if len(band) < 2:
    done()
ilo, ihi = band[0], band[-1]

grid = [round(g, 6) for g in ratio]
lower, r_right = branch(0.70, grid, +1)  # small-amplitude branch, followed up in frequency
upper, r_left = branch(1.40, grid, -1)  # from above the resonance down along the contact-loss branch
check(r_right is not None and r_left is not None, "harmonic balance: both branches found")
if r_right is None or r_left is None:
    done()
print("     harmonic balance: small branch ends at r = %.4f, contact-loss branch ends at r = %.4f" % (r_right, r_left))
print("     sweep: up-sweep jumps between %.3f and %.3f, down-sweep leaves the branch between %.3f and %.3f"
      % (ratio[ihi], ratio[ihi + 1], ratio[ilo], ratio[ilo - 1]))
# jump up: the end of the small branch lies in the sweep's jump interval (+- 0.002, the spread of the turning
# point with N and H above)
check(ratio[ihi] - 0.002 <= r_right <= ratio[ihi + 1] + 0.002,
      "up-sweep jumps up where the harmonic-balance small branch ends: %.4f in [%.3f, %.3f] +- 0.002"
      % (r_right, ratio[ihi], ratio[ihi + 1]))
# jump down: the sweep cannot stay on the branch below its end; it leaves it a little earlier, since the
# basin of the large-amplitude branch narrows toward its end and each frequency step disturbs the state
# (measured 0.012 above the end with 0.005 steps): bound 0.02; below, 0.003 (the end's spread with N)
check(r_left - 0.003 <= ratio[ilo] <= r_left + 0.02,
      "down-sweep leaves the contact-loss branch at its harmonic-balance end: last point %.3f within "
      "[-0.003, +0.02] of %.4f" % (ratio[ilo], r_left))
# the response on each branch, point by point, except within 0.005 of a branch's end (there the sweep's dwell
# of 300 mesh periods has not settled: 3 % at 0.930 next to the end at 0.9302). Achieved: small branch 2.7e-5;
# contact-loss branch 3.3e-3 (the sweep's RK4 at 64 steps per period across the impacts; H = 20 changes the
# harmonic-balance RMS by < 3e-4): bounds 2e-4 and 1e-2
err_up = max((abs(dn[i] - upper[g]) / upper[g] for i, g in enumerate(grid) if g in upper and g >= max(ratio[ilo], r_left + 0.005)), default=None)
err_lo = max((abs(up[i] - lower[g]) / lower[g] for i, g in enumerate(grid) if g in lower and g <= r_right - 0.005),
             default=None)
n_up = sum(1 for g in grid if g in upper and g >= ratio[ilo])
n_lo = sum(1 for g in grid if g in lower and g <= r_right - 0.005)
check(n_up >= 50 and n_lo >= 30, "harmonic balance at %d points of the contact-loss branch, %d of the small one"
      % (n_up, n_lo))
check_le(err_up if err_up is not None else float("nan"), 1e-2,
         "contact-loss branch: down-sweep RMS = harmonic-balance RMS (max rel. error)")
check_le(err_lo if err_lo is not None else float("nan"), 2e-4,
         "small branch: up-sweep RMS = harmonic-balance RMS (max rel. error)")
done()
