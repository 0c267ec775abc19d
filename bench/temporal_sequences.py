#!/usr/bin/env python3
"""Direction sequences for temporal accumulation (bench/temporal_study.sh): each file holds
4096 points, frame t of K directions being points [tK, (t+1)K).

  sbn-progressive     the committed table, one seeded random rotation per repetition
  fibonacci-rotated   spherical Fibonacci of K points, a fresh random rotation per frame
                      (what DDGI-style probe renderers do); one file per K
  sobol-owen          Owen-scrambled Sobol on the equal-area map, a fresh scramble per repetition
  random              uniform random points, a fresh seed per repetition

Random numbers come from splitmix64 seeded by (repetition, frame), so the files are the same
on every run. Usage: temporal_sequences.py ROOT OUTDIR REPETITIONS K[,K...]
"""
import math
import sys

import numpy as np

sys.path.insert(0, __file__.rsplit("/", 1)[0])
import owen_sobol  # noqa: E402
import sequence_figures  # noqa: E402

N = 4096
MASK = (1 << 64) - 1


class SplitMix64:
    def __init__(self, seed):
        self.s = seed & MASK

    def next(self):
        self.s = (self.s + 0x9E3779B97F4A7C15) & MASK
        z = self.s
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        return z ^ (z >> 31)

    def uniform(self):
        return (self.next() >> 11) * (1.0 / (1 << 53))


def random_rotation(rng):
    # Uniform random rotation from a uniform unit quaternion (Shoemake's method).
    u1, u2, u3 = rng.uniform(), rng.uniform(), rng.uniform()
    a, b = math.sqrt(1 - u1), math.sqrt(u1)
    w, x, y, z = a * math.sin(2 * math.pi * u2), a * math.cos(2 * math.pi * u2), b * math.sin(2 * math.pi * u3), b * math.cos(2 * math.pi * u3)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def fibonacci(k):
    i = np.arange(k, dtype=float)
    z = 1 - (2 * i + 1) / k
    phi = 2 * math.pi * i / ((1 + math.sqrt(5)) / 2)
    r = np.sqrt(1 - z * z)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


def random_points(n, rng):
    out = np.empty((n, 3))
    for i in range(n):
        z = 1 - 2 * rng.uniform()
        phi = 2 * math.pi * rng.uniform()
        r = math.sqrt(max(0.0, 1 - z * z))
        out[i] = (r * math.cos(phi), r * math.sin(phi), z)
    return out


def write(path, p):
    np.savetxt(path, p, fmt="%.9g")


def main():
    root, out, reps, ks = sys.argv[1], sys.argv[2], int(sys.argv[3]), [int(k) for k in sys.argv[4].split(",")]
    table = sequence_figures.load_points(f"{root}/tables/sbn_progressive_{N}.bin")
    for r in range(1, reps + 1):
        write(f"{out}/sbn-progressive_{r}.txt", table @ random_rotation(SplitMix64(1000 + r)).T)
        write(f"{out}/sobol-owen_{r}.txt", owen_sobol.owen_sobol_sphere(N, r))
        write(f"{out}/random_{r}.txt", random_points(N, SplitMix64(2000 + r)))
        for k in ks:
            frames = [fibonacci(k) @ random_rotation(SplitMix64((r << 32) | t)).T for t in range(N // k)]
            write(f"{out}/fibonacci-rotated-{k}_{r}.txt", np.concatenate(frames))


if __name__ == "__main__":
    main()
