#!/usr/bin/env python3
"""Moves every point of a point file by a seeded Gaussian of SIGMA mean spacings
sqrt(4 pi / N) and renormalises: the start of a basin-hopping step and of the fast-against-
exact descent comparison. Python's Mersenne Twister, so the same stream on every Python.

usage: python3 bench/jitter_points.py IN OUT SEED SIGMA
"""
import math
import random
import sys


def main():
    src, dst, seed, sigma = sys.argv[1], sys.argv[2], int(sys.argv[3]), float(sys.argv[4])
    pts = [tuple(map(float, line.split())) for line in open(src) if line.strip()]
    rng = random.Random(seed)
    s = sigma * math.sqrt(4 * math.pi / len(pts))
    with open(dst, "w") as f:
        for p in pts:
            q = [c + rng.gauss(0, s) for c in p]
            r = math.sqrt(sum(c * c for c in q))
            f.write("%.17g %.17g %.17g\n" % tuple(c / r for c in q))


if __name__ == "__main__":
    main()
