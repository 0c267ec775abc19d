#!/usr/bin/env python3
"""Log-log plot of the cost of the eq. 4 sum against N: CPU seconds per evaluation (sum and
gradient), exact and near-linear, from bench/scaling.sh's CSV, and the seconds per bake from
docs/bake-time.csv (exact descent) and, if present, the fast bakes' CSV (n,seconds,...).
Hand-written SVG, no plotting library.

usage: python3 bench/scaling_plot.py GRADIENT.csv BAKE_TIME.csv FAST_BAKES.csv OUT.svg
"""
import csv
import math
import os
import sys


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:  # rows of sizes only (docs/bake-time.csv ends in a total and a note)
        return [r for r in csv.DictReader(f) if (r.get("n") or "").isdigit()]


def main():
    grad, bake, fast_bake, out = sys.argv[1:5]
    series = []  # (label, colour, dash, [(n, seconds)])
    g = rows(grad)
    series.append(("exact sum, CPU s per evaluation", "#1f77b4", "",
                   [(int(r["n"]), float(r["exact_cpu_s"])) for r in g if float(r["exact_cpu_s"]) > 0]))
    series.append(("near-linear sum, CPU s per evaluation", "#d62728", "",
                   [(int(r["n"]), float(r["fast_cpu_s"])) for r in g]))
    series.append(("bake, exact descent (wall s)", "#1f77b4", "6,4",
                   [(int(r["n"]), float(r["seconds"])) for r in rows(bake)]))
    fb = [(int(r["n"]), float(r["seconds"])) for r in rows(fast_bake)]
    if fb:
        series.append(("bake, near-linear descent (wall s)", "#d62728", "6,4", fb))
    pts = [p for s in series for p in s[3] if p[1] > 0]
    x0, x1 = math.log10(min(p[0] for p in pts)), math.log10(max(p[0] for p in pts))
    y0, y1 = math.floor(math.log10(min(p[1] for p in pts))), math.ceil(math.log10(max(p[1] for p in pts)))
    W, H, L, R, T, B = 720, 480, 70, 20, 20, 60

    def X(n):
        return L + (math.log10(n) - x0) / (x1 - x0) * (W - L - R)

    def Y(s):
        return T + (y1 - math.log10(s)) / (y1 - y0) * (H - T - B)

    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>']
    for e in range(y0, y1 + 1):
        y = Y(10 ** e)
        svg.append(f'<line x1="{L}" y1="{y:.1f}" x2="{W - R}" y2="{y:.1f}" stroke="#ddd"/>')
        svg.append(f'<text x="{L - 6}" y="{y + 4:.1f}" text-anchor="end">1e{e}</text>')
    n = 2 ** math.ceil(x0 / math.log10(2))
    while n <= 10 ** x1 * 1.001:
        x = X(n)
        svg.append(f'<line x1="{x:.1f}" y1="{T}" x2="{x:.1f}" y2="{H - B}" stroke="#eee"/>')
        svg.append(f'<text x="{x:.1f}" y="{H - B + 16}" text-anchor="middle">{n}</text>')
        n *= 2
    svg.append(f'<rect x="{L}" y="{T}" width="{W - L - R}" height="{H - T - B}" fill="none" stroke="black"/>')
    svg.append(f'<text x="{(L + W - R) / 2}" y="{H - 20}" text-anchor="middle">N (points)</text>')
    svg.append(f'<text x="16" y="{(T + H - B) / 2}" text-anchor="middle" '
               f'transform="rotate(-90 16 {(T + H - B) / 2})">seconds</text>')
    for i, (label, colour, dash, data) in enumerate(series):
        data = sorted(p for p in data if p[1] > 0)
        if not data:
            continue
        path = " ".join(f"{'M' if k == 0 else 'L'}{X(a):.1f},{Y(b):.1f}" for k, (a, b) in enumerate(data))
        d = f' stroke-dasharray="{dash}"' if dash else ""
        svg.append(f'<path d="{path}" fill="none" stroke="{colour}" stroke-width="2"{d}/>')
        for a, b in data:
            svg.append(f'<circle cx="{X(a):.1f}" cy="{Y(b):.1f}" r="3" fill="{colour}"/>')
        ly = T + 16 + 16 * i
        svg.append(f'<line x1="{L + 12}" y1="{ly - 4}" x2="{L + 40}" y2="{ly - 4}" stroke="{colour}" stroke-width="2"{d}/>')
        svg.append(f'<text x="{L + 46}" y="{ly}">{label}</text>')
    svg.append("</svg>")
    with open(out + ".tmp", "w") as f:
        f.write("\n".join(svg) + "\n")
    os.replace(out + ".tmp", out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
