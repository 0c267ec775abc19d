#!/usr/bin/env python3
"""Structure measures that were tried and rejected (docs/structure.md): the hexatic
bond-orientational correlation g6(r) (parallel transport along geodesics) and the axial
orientational order A_k (k-fold bond order measured against the local east direction of the
best of 500 axes). Needs numpy and scipy (pip install numpy scipy).

usage: python3 bench/structure/alternatives.py POINTS.txt...
"""
import sys

import numpy as np
from scipy.spatial import cKDTree


def load(path):
    x = np.loadtxt(path)
    return x / np.linalg.norm(x, axis=1)[:, None]


def neighbour_bonds(x, k):
    _, idx = cKDTree(x).query(x, k + 1)
    return x[idx[:, 1:]] - x[:, None, :]


def frames(x):
    a = np.where(np.abs(x[:, 2:3]) < 0.9, np.array([[0, 0, 1.0]]), np.array([[1.0, 0, 0]]))
    e1 = a - (a * x).sum(1)[:, None] * x
    e1 /= np.linalg.norm(e1, axis=1)[:, None]
    return e1, np.cross(x, e1)


def g6(x, k=6, radii=(1, 2, 4, 8, 12), samples=600):
    """Correlation of the k-fold bond orientation between points r * spacing apart."""
    n = len(x)
    h = np.sqrt(4 * np.pi / n)
    b = neighbour_bonds(x, k)
    e1, e2 = frames(x)
    psi = np.exp(1j * k * np.arctan2((b * e2[:, None]).sum(2), (b * e1[:, None]).sum(2))).mean(1)
    ph = np.angle(psi) / k
    d = np.cos(ph)[:, None] * e1 + np.sin(ph)[:, None] * e2  # director, defined mod 2 pi / k
    rng = np.random.default_rng(0)
    out = []
    for rm in radii:
        cs = []
        for i in rng.choice(n, min(n, samples), replace=False):
            ang = np.arccos(np.clip(x @ x[i], -1, 1))
            J = np.nonzero(np.abs(ang - rm * h) < 0.25 * h)[0]
            if len(J) == 0:
                continue
            xi = np.repeat(x[i:i + 1], len(J), 0)
            c = (x[J] * xi).sum(1, keepdims=True)
            ax = np.cross(x[J], xi)  # rotation taking x_j to x_i, applied to d_j (Rodrigues)
            t = d[J] * c + np.cross(ax, d[J]) + ax * (ax * d[J]).sum(1, keepdims=True) / (1 + c)
            cr = (np.cross(np.repeat(d[i][None], len(J), 0), t) * x[i]).sum(1)
            cs.append(np.cos(k * np.arctan2(cr, t @ d[i])).mean())
        out.append(float(np.mean(cs)))
    return float(np.abs(psi).mean()), out


def axial(x, k, n_axes=1000):
    """max over axes of |mean exp(i k angle(bond, local east))|."""
    i = np.arange(n_axes)
    z = 1 - (2 * i + 1) / n_axes
    phi = 2 * np.pi * i / ((1 + 5 ** 0.5) / 2)
    axes = np.stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z], 1)
    b = neighbour_bonds(x, k)
    best = 0.0
    for a in axes[axes[:, 2] >= 0]:
        e = np.cross(a[None], x)
        s = np.linalg.norm(e, axis=1)
        ok = s > 0.3
        e = e[ok] / s[ok, None]
        nrt = np.cross(x[ok], e)
        ang = np.arctan2((b[ok] * nrt[:, None]).sum(2), (b[ok] * e[:, None]).sum(2))
        best = max(best, abs(np.exp(1j * k * ang).mean(1).mean()))
    return best


if __name__ == "__main__":
    for path in sys.argv[1:]:
        x = load(path)
        m6, c6 = g6(x)
        print(f"{path}: N={len(x)} |psi6|={m6:.3f} g6(r = 1,2,4,8,12 spacings)=" +
              " ".join(f"{v:.3f}" for v in c6) + f" A4={axial(x, 4):.3f} A6={axial(x, 6):.3f}")
