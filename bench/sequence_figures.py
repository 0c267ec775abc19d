#!/usr/bin/env python3
"""Prefix and aligned-block figures of ordered sphere sequences (eq. 4, double precision).

ratio = E / (0.8936 k^-3/4), E = sqrt(4/3 - sum_{i,j} |x_i - x_j| / k^2) of the points
renormalised in double. Prefix k = the first k points; block (K, t) = points [tK, (t+1)K).
Used by bench/progressive_figures.sh; importable (load_points, prefix_ratios, block_ratios).
"""
import json
import struct
import sys

import numpy as np

BANDS = [(16, 63), (64, 255), (256, 1023), (1024, 4096)]


def optimum(k):
    return 0.8936 * np.asarray(k, dtype=float) ** -0.75


def load_points(path):
    """A .bin table (float32 or oct32 payload) or an 'x y z' text file; renormalised."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] == b"SBNT":
        enc, n = struct.unpack_from("<II", data, 12)
        if enc == 0:
            p = np.frombuffer(data, dtype="<f4", count=3 * n, offset=56).reshape(n, 3).astype(float)
        else:
            raise SystemExit(f"{path}: oct32 payloads are not read here")
    else:
        p = np.loadtxt(path, dtype=float).reshape(-1, 3)
    return p / np.linalg.norm(p, axis=1, keepdims=True)


def chord_matrix(p):
    g = np.clip(2.0 - 2.0 * (p @ p.T), 0.0, None)
    return np.sqrt(g)


def prefix_ratios(p, d=None):
    d = chord_matrix(p) if d is None else d
    n = len(p)
    # S_k = sum over ordered pairs inside the first k points: add 2 * (row k's chords to earlier points).
    lower = np.tril(d, -1).sum(axis=1)
    s = 2.0 * np.cumsum(lower)
    k = np.arange(1, n + 1, dtype=float)
    e = np.sqrt(np.maximum(4.0 / 3.0 - s / k**2, 0.0))
    return e / optimum(k)  # index k - 1


def block_ratios(p, K, d=None):
    d = chord_matrix(p) if d is None else d
    n = len(p) // K * K
    out = []
    for t in range(n // K):
        sub = d[t * K:(t + 1) * K, t * K:(t + 1) * K]
        e = np.sqrt(max(4.0 / 3.0 - sub.sum() / K**2, 0.0))
        out.append(e / optimum(K))
    return np.array(out)


def summary(p, standalone=None):
    """Dictionary of every figure the progressive target names."""
    d = chord_matrix(p)
    n = len(p)
    r = prefix_ratios(p, d)
    res = {"n": n}
    ks = np.arange(16, n + 1)
    res["prefix_median"] = float(np.median(r[ks - 1]))
    res["prefix_worst"] = float(r[ks - 1].max())
    res["prefix_worst_k"] = int(ks[np.argmax(r[ks - 1])])
    res["bands"] = []
    for lo, hi in BANDS:
        hi = min(hi, n)
        if lo > hi:
            continue
        b = r[lo - 1:hi]
        res["bands"].append({"from": lo, "to": hi, "median": float(np.median(b)), "worst": float(b.max()),
                             "worst_k": int(lo + np.argmax(b))})
    res["blocks"] = []
    K = 16
    while K <= n // 2:
        b = block_ratios(p, K, d)
        res["blocks"].append({"K": K, "count": len(b), "median": float(np.median(b)), "worst": float(b.max()),
                              "worst_t": int(np.argmax(b))})
        K *= 2
    if standalone:
        res["to_standalone"] = {}
        for k, e in sorted(standalone.items()):
            if k <= n:
                res["to_standalone"][int(k)] = float(r[k - 1] * optimum(k) / e)
    return res


def standalone_from_manifest(path):
    m = json.load(open(path))
    out = {}
    for t in m["tables"]:
        if not t.get("progressive"):
            out[int(t["n"])] = float(t["energy"])
    return out


def main():
    args = sys.argv[1:]
    manifest = None
    if args and args[0] == "--manifest":
        manifest, args = args[1], args[2:]
    std = standalone_from_manifest(manifest) if manifest else None
    for path in args:
        s = summary(load_points(path), std)
        print(path)
        print(f"  prefixes k>=16: median {s['prefix_median']:.4f} worst {s['prefix_worst']:.4f} (k={s['prefix_worst_k']})")
        for b in s["bands"]:
            print(f"  band [{b['from']},{b['to']}]: median {b['median']:.4f} worst {b['worst']:.4f} (k={b['worst_k']})")
        for b in s["blocks"]:
            print(f"  blocks K={b['K']:5d} x{b['count']:4d}: median {b['median']:.4f} worst {b['worst']:.4f} (t={b['worst_t']})")
        if std:
            print("  to standalone: " + " ".join(f"{k}:{v:.4f}" for k, v in s["to_standalone"].items()))


if __name__ == "__main__":
    main()
