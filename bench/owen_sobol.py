#!/usr/bin/env python3
"""Owen-scrambled 2D Sobol points mapped to the sphere by the cylindrical equal-area map
(z = 1 - 2u, phi = 2 pi v): the scrambled low-discrepancy peer of a progressive table.

The scramble is the hash-based nested uniform scramble (Burley 2020, "Practical Hash-based
Owen Scrambling"): bit-reverse, a Laine-Karras style hash keyed by the seed, bit-reverse back.
Each dimension gets its own key from the seed, so seeds give independent scrambles.
"""
import numpy as np

M32 = 0xFFFFFFFF


def reverse_bits(x):
    x = np.asarray(x, dtype=np.uint64)
    r = np.zeros_like(x)
    for b in range(32):
        r |= ((x >> np.uint64(b)) & np.uint64(1)) << np.uint64(31 - b)
    return r


def lk_hash(x, seed):
    x = np.asarray(x, dtype=np.uint64)
    m = np.uint64(M32)
    x = (x + np.uint64(seed)) & m
    for c in (0x6C50B47C, 0xB82F1E52, 0xC7AFE638, 0x8D22F6E6):
        x = x ^ ((x * np.uint64(c)) & m)
    return x & m


def owen(x, seed):
    return reverse_bits(lk_hash(reverse_bits(x), seed))


def key(seed, dim):
    # splitmix64-style mix of (seed, dim) to a 32-bit key
    z = (seed * 0x9E3779B97F4A7C15 + dim * 0xBF58476D1CE4E5B9 + 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
    return (z ^ (z >> 31)) & M32


def sobol_2d(n):
    """The first n points of the 2D Sobol sequence as 32-bit integers (dim 0: van der Corput,
    dim 1: direction numbers of the polynomial x + 1, i.e. the Pascal matrix mod 2)."""
    i = np.arange(n, dtype=np.uint64)
    d0 = reverse_bits(i)
    v = [np.uint64(1 << 31)]
    for k in range(1, 32):
        v.append(v[-1] ^ (v[-1] >> np.uint64(1)))
    d1 = np.zeros(n, dtype=np.uint64)
    for k in range(32):
        d1 ^= np.where(((i >> np.uint64(k)) & np.uint64(1)) == 1, v[k], np.uint64(0))
    return d0, d1


def owen_sobol_sphere(n, seed):
    d0, d1 = sobol_2d(n)
    u = (owen(d0, key(seed, 0)).astype(float) + 0.5) / 2.0**32
    v = (owen(d1, key(seed, 1)).astype(float) + 0.5) / 2.0**32
    z = 1.0 - 2.0 * u
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    phi = 2.0 * np.pi * v
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


if __name__ == "__main__":
    import sys
    n, seed = int(sys.argv[1]), int(sys.argv[2])
    for p in owen_sobol_sphere(n, seed):
        print(f"{p[0]:.9g} {p[1]:.9g} {p[2]:.9g}")
