#!/usr/bin/python3
"""Feasibility: a small linear time-periodic model of what a moving wheel sees of the track
(docs/performance.md, "Tried: what a moving wheel sees", the fit in motion).

usage: moving_fit.py FIT.txt CHECK.txt [--orders 16,32,64,128] [--direction 0|2|3] [--iters N]
       moving_fit.py --selftest

FIT.txt and CHECK.txt are files of `moving_receptance SPEED DIRECTION FREQS DT --out=FILE` at the same speed:
FIT on a fine frequency grid, CHECK on other frequencies (the 48 of `convergence_track reduced`). The model:

    x_k' = p_k x_k + F(t),   u(t) = sum_k Re-pairs of c_k(t) x_k,   c_k(t) = sum_n r_kn e^{i n 2 pi t / T},

N states with poles p_k (and their conjugates, so that u is real for a real F) and output weights periodic in the
slab passing period T (tabulated over the slab in a coupled run). Under F e^{i w t} its harmonics are
U_n(w) = sum_k r_kn / (i w - p_k) + conj(r_k,-n) / (i w - conj p_k): one pole set for every harmonic n. The poles
come from vector fitting (Gustavsen & Semlyen 1999, IEEE Trans. Power Delivery 14(3) 1052) on every harmonic at
once, the upper-half-plane poles with complex residues and weights 1 / ||U(w)||; then the residues r_kn of the
real model by least squares, harmonics n and -n together. Printed: the errors on CHECK of U_0 and over all
harmonics (max to 2.5 kHz / max to 5 kHz / median), as moving_compare.py prints them. --selftest fits a known
model of this form (8 pole pairs 80-4500 Hz, damping ratios 0.1-5 %, residues on harmonics -3..3) and exits 1
unless it is recovered to 1e-8 (docs/validation.md).
"""
import argparse
import os
import sys

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import moving_compare as mc  # noqa: E402  (its reader of the --out files)
import receptance_fit as rf  # noqa: E402  (its basis and pole relocation of real-coefficient pairs)


def read(path, direction):
    """(freqs, harmonics, U of shape (harmonics, freqs)) of one direction of a moving_receptance --out file"""
    data = mc.read(path)
    if direction not in data:
        sys.exit("moving_fit.py: no direction %d in '%s'" % (direction, path))
    f, U, ns = data[direction]
    return f, ns.astype(int), U.T


def real_form(M):
    """The real matrix of a complex linear map on (Re y, Im y)."""
    return np.block([[M.real, -M.imag], [M.imag, M.real]])


def relocate(s, F, W, poles):
    """One vector-fitting pole relocation (Gustavsen & Semlyen 1999): sigma is a real-coefficient function on the
    pairs (p, conj p) as in receptance_fit.py; each harmonic has free complex residues on p and on conj p (a
    harmonic n != 0 is not conjugate-symmetric by itself). sigma's coefficients from each harmonic's QR."""
    both = np.concatenate([poles, np.conj(poles)])
    Phi = W[:, None] / (s[:, None] - both[None, :])
    Sig = W[:, None] * rf.basis(s, poles)
    n = Phi.shape[1]
    rows, rhs = [], []
    for r in range(len(F)):
        S = -F[r][:, None] * Sig
        A = np.hstack([real_form(Phi), np.concatenate([S.real, S.imag])])
        b = np.concatenate([(W * F[r]).real, (W * F[r]).imag])
        Q, R = np.linalg.qr(A)
        rows.append(R[2 * n:, 2 * n:])
        rhs.append(Q[:, 2 * n:].T @ b)
    ct = np.linalg.lstsq(np.vstack(rows), np.concatenate(rhs), rcond=None)[0]
    return rf.new_poles(poles, ct)


def real_residues(s, F, W, ns, poles):
    """r_kn of the real model: harmonics n and -n share unknowns through conj(r_k,-n)."""
    Pu = 1.0 / (s[:, None] - poles[None, :])
    Pc = 1.0 / (s[:, None] - np.conj(poles)[None, :])
    idx = {n: i for i, n in enumerate(ns)}
    r = np.zeros((len(ns), len(poles)), complex)
    K = len(poles)
    for n in ns[ns >= 0]:
        i, j = idx[n], idx[-n]
        # unknowns: Re r_n, Im r_n, Re r_-n, Im r_-n (for n = 0 one set)
        def block(P, conj):
            return np.hstack([P, (-1j if conj else 1j) * P])
        if n == 0:
            A = W[:, None] * (block(Pu, False) + block(Pc, True))
            b = W * F[i]
            x = np.linalg.lstsq(np.concatenate([A.real, A.imag]), np.concatenate([b.real, b.imag]), rcond=None)[0]
            r[i] = x[:K] + 1j * x[K:]
            continue
        A1 = np.hstack([W[:, None] * block(Pu, False), W[:, None] * block(Pc, True)])   # harmonic n
        A2 = np.hstack([W[:, None] * block(Pc, True), W[:, None] * block(Pu, False)])   # harmonic -n
        A = np.vstack([A1, A2])
        b = np.concatenate([W * F[i], W * F[j]])
        x = np.linalg.lstsq(np.concatenate([A.real, A.imag]), np.concatenate([b.real, b.imag]), rcond=None)[0]
        r[i] = x[:K] + 1j * x[K:2 * K]
        r[j] = x[2 * K:3 * K] + 1j * x[3 * K:]
    return r


def model(s, ns, poles, r):
    Pu = 1.0 / (s[:, None] - poles[None, :])
    Pc = 1.0 / (s[:, None] - np.conj(poles)[None, :])
    idx = {n: i for i, n in enumerate(ns)}
    return np.array([Pu @ r[idx[n]] + Pc @ np.conj(r[idx[-n]]) for n in ns])


def stats(f, e):
    return "%7.2f / %7.2f / %5.2f %%" % (100 * e[f <= 2500].max(), 100 * e.max(), 100 * np.median(e))


def fit(s, F, W, ns, N, iters, f0, f1):
    w = np.geomspace(f0, f1, N) * 2 * np.pi
    poles = -w / 100.0 + 1j * w
    for _ in range(iters):
        poles = relocate(s, F, W, poles)
    return poles, real_residues(s, F, W, ns, poles)


def selftest():
    rng = np.random.default_rng(7)
    fk = np.geomspace(80.0, 4500.0, 8)
    zeta = np.geomspace(0.001, 0.05, 8)
    poles = 2 * np.pi * fk * (-zeta + 1j * np.sqrt(1 - zeta ** 2))
    ns = np.arange(-3, 4)
    r = (rng.standard_normal((len(ns), 8)) + 1j * rng.standard_normal((len(ns), 8))) * 1e-6
    f = np.geomspace(20.0, 6000.0, 320)
    s = 2j * np.pi * f
    F = model(s, ns, poles, r)
    W = 1.0 / np.sqrt(np.sum(np.abs(F) ** 2, axis=0))
    p2, r2 = fit(s, F, W, ns, 8, 15, f[0], f[-1])
    e = np.max(np.sqrt(np.sum(np.abs(model(s, ns, p2, r2) - F) ** 2, axis=0) / np.sum(np.abs(F) ** 2, axis=0)))
    ep = max(np.min(np.abs(p2 - p)) / abs(p) for p in poles)
    print("selftest: 8 pole pairs, harmonics -3..3: response error %.1e, poles %.1e (relative)" % (e, ep))
    return 0 if e < 1e-8 else 1


def main():
    if sys.argv[1:] == ["--selftest"]:
        sys.exit(selftest())
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument("fit")
    ap.add_argument("check")
    ap.add_argument("--orders", default="16,32,64,128", help="pole-pair counts, a comma list of whole numbers >= 1")
    ap.add_argument("--direction", type=int, default=0, choices=(0, 2, 3),
                    help="0 vertical, 2 torsion, 3 lateral at the head")
    ap.add_argument("--iters", type=int, default=15, help="pole relocations (>= 1)")
    a = ap.parse_args()
    try:
        orders = [int(x) for x in a.orders.split(",")]
    except ValueError:
        orders = []
    if not orders or min(orders) < 1:
        ap.error("--orders %r: a comma list of whole numbers >= 1" % a.orders)
    if a.iters < 1:
        ap.error("--iters %d: at least 1" % a.iters)
    f, ns, F = read(a.fit, a.direction)
    fc, nc, C = read(a.check, a.direction)
    if not np.array_equal(ns, nc) or not np.array_equal(ns, -ns[::-1]):
        sys.exit("moving_fit.py: the files need the same harmonics -NH..NH")
    s, sc = 2j * np.pi * f, 2j * np.pi * fc
    W = 1.0 / np.sqrt(np.sum(np.abs(F) ** 2, axis=0))
    k0 = int(np.searchsorted(ns, 0))
    print("fit on %d frequencies %.0f-%.0f Hz, %d harmonics; check on %d frequencies" % (len(f), f[0], f[-1],
                                                                                          len(ns), len(fc)))
    print("%-6s %-8s %-30s %-30s %-30s" % ("N", "states", "U_0 on the check grid", "all harmonics, check",
                                             "all harmonics, fit grid"))
    for N in orders:
        poles, r = fit(s, F, W, ns, N, a.iters, f[0], f[-1])
        M, Mf = model(sc, ns, poles, r), model(s, ns, poles, r)
        e0 = np.abs(M[k0] - C[k0]) / np.abs(C[k0])
        ea = np.sqrt(np.sum(np.abs(M - C) ** 2, axis=0) / np.sum(np.abs(C) ** 2, axis=0))
        ef = np.sqrt(np.sum(np.abs(Mf - F) ** 2, axis=0) / np.sum(np.abs(F) ** 2, axis=0))
        band = (fc >= 50) & (fc <= 5000)
        bandf = (f >= 50) & (f <= 5000)
        print("%-6d %-8d %-30s %-30s %-30s" % (N, 2 * N, stats(fc[band], e0[band]), stats(fc[band], ea[band]),
                                               stats(f[bandf], ef[bandf])))


if __name__ == "__main__":
    main()
