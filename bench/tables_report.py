#!/usr/bin/env python3
"""Markdown table of a baked table set: N, qs, energy, spherical Fibonacci, the paper's
Table 1, ratio to the conjectured optimum 0.8936 N^(-3/4). Reads manifest.json only.

usage: python3 bench/tables_report.py [tables/manifest.json]
"""
import json
import sys

# Wong & Wong 2018, Table 1 (labelled x10^-3, the values are x10^-2): N -> (energy, qs).
PAPER = {64: (3.976e-2, 120), 128: (2.366e-2, 115), 256: (1.407e-2, 105),
         512: (0.837e-2, 115), 1024: (0.497e-2, 180), 2048: (0.296e-2, 170)}


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "tables/manifest.json"
    with open(path) as f:
        manifest = json.load(f)
    print("| N | qs | energy | spherical Fibonacci | paper's SBN (qs) | ratio to optimum | start | iterations | seconds |")
    print("|---|---|---|---|---|---|---|---|---|")
    for t in sorted(manifest["tables"], key=lambda t: t["n"]):
        n, tuning = t["n"], t.get("tuning", {})
        paper = PAPER.get(n)
        paper_cell = f"{paper[0]:.4g} ({paper[1]})" if paper else "-"
        print(f"| {n} | {t['qs']:.4g} | {t['energy']:.6e} | {tuning.get('fibonacci_energy', float('nan')):.6e} | "
              f"{paper_cell} | {t['energy_ratio_to_optimum']:.5f} | {tuning.get('start', '?')} | "
              f"{tuning.get('iterations', '?')} | {tuning.get('seconds', '?')} |")


if __name__ == "__main__":
    main()
