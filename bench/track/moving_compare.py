#!/usr/bin/python3
"""Compare tracks in motion: the moving load's receptance and sidebands (files of moving_receptance --out=FILE).

usage: moving_compare.py REFERENCE.txt NAME=FILE.txt [NAME=FILE.txt ...]

Each file holds lines "direction f_Hz n re im": the harmonic U_n of the response under a harmonic load moving
along the rail (bench/track/moving_receptance.c). For every file and direction against the reference, on the
frequencies of the files (the 48 of `convergence_track reduced` when run as docs/performance.md says):
  mean: |U_0 - U_0,ref| / |U_0,ref|, the moving load's mean receptance;
  all:  sqrt(sum_n |U_n - U_n,ref|^2 / sum_n |U_n,ref|^2), every harmonic |n| <= 30 (the response in time);
each as max to 2.5 kHz / max to 5 kHz / median, the format of the receptance bounds at rest.
"""
import sys

import numpy as np

NAMES = {0: "vertical", 2: "torsion", 3: "head lateral"}


def read(path):
    """{direction: (freqs, U of shape (nfreq, nharmonics))}"""
    try:
        a = np.loadtxt(path, ndmin=2)
    except (OSError, ValueError) as e:
        sys.exit("moving_compare.py: cannot read '%s': %s" % (path, e))
    if a.shape[1] != 5 or not np.all(np.isfinite(a)):
        sys.exit("moving_compare.py: '%s' is not a moving_receptance --out file (5 finite columns)" % path)
    out = {}
    for d in np.unique(a[:, 0]).astype(int):
        b = a[a[:, 0] == d]
        f = np.unique(b[:, 1])
        ns = np.unique(b[:, 2])
        U = np.zeros((len(f), len(ns)), complex)
        for row in b:
            U[np.searchsorted(f, row[1]), np.searchsorted(ns, row[2])] = row[3] + 1j * row[4]
        out[d] = (f, U, ns)
    return out


def stats(f, e):
    lo = e[f <= 2500.0]
    return "%7.2f / %7.2f / %5.2f %%" % (100 * lo.max(), 100 * e.max(), 100 * np.median(e))


def main(argv):
    if len(argv) < 3 or any("=" not in a for a in argv[2:]):
        sys.exit(__doc__.strip().splitlines()[2])
    ref = read(argv[1])
    print("against %s: max to 2.5 kHz / max to 5 kHz / median" % argv[1])
    print("%-14s %-13s %-30s %-30s" % ("track", "direction", "mean receptance U_0", "all harmonics"))
    for arg in argv[2:]:
        name, path = arg.split("=", 1)
        other = read(path)
        for d, (f, U, ns) in sorted(ref.items()):
            if d not in other or not np.array_equal(other[d][0], f) or not np.array_equal(other[d][2], ns):
                sys.exit("moving_compare.py: '%s' lacks the frequencies or harmonics of the reference (%s)"
                         % (path, NAMES.get(d, d)))
            V = other[d][1]
            k0 = int(np.searchsorted(ns, 0))
            mean = np.abs(V[:, k0] - U[:, k0]) / np.abs(U[:, k0])
            full = np.sqrt(np.sum(np.abs(V - U) ** 2, axis=1) / np.sum(np.abs(U) ** 2, axis=1))
            print("%-14s %-13s %-30s %-30s" % (name, NAMES.get(d, d), stats(f, mean), stats(f, full)))


if __name__ == "__main__":
    main(sys.argv)
