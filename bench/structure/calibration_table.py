#!/usr/bin/env python3
"""Markdown tables from docs/structure/calibration.csv (bench/structure_calibration.sh):
spectral roughness per set and N (random: min-max over its seeds), and the neighbour memory
of relaxed random and relaxed Fibonacci starts.
usage: python3 bench/structure/calibration_table.py [CSV]"""
import csv
import sys
from collections import defaultdict

rows = list(csv.DictReader(open(sys.argv[1] if len(sys.argv) > 1 else "docs/structure/calibration.csv")))
rough = defaultdict(list)
memory = {}
for r in rows:
    rough[(r["set"], int(r["n"]))].append(float(r["spectral_roughness"]))
    if r["neighbour_memory"]:
        memory[(r["set"], int(r["n"]))] = float(r["neighbour_memory"])
sizes = sorted({n for _, n in rough})
sets = ["fibonacci", "hammersley", "lp", "sobol", "random", "relaxed-random", "relaxed-fibonacci"]
print("| N | " + " | ".join(sets) + " |")
print("|---|" + "---|" * len(sets))
for n in sizes:
    cells = []
    for s in sets:
        v = rough.get((s, n))
        cells.append("-" if not v else f"{v[0]:.3f}" if len(v) == 1 else f"{min(v):.3f}-{max(v):.3f}")
    print(f"| {n} | " + " | ".join(cells) + " |")
print()
print("| N | memory, relaxed random start | memory, relaxed Fibonacci start |")
print("|---|---|---|")
for n in sizes:
    a, b = memory.get(("relaxed-random", n)), memory.get(("relaxed-fibonacci", n))
    if a is not None:
        print(f"| {n} | {a:.3f} | {b:.3f} |")
