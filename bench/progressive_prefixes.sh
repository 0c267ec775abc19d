#!/usr/bin/env bash
# Prefix quality of one 4096-point ordering per set: E_k / 0.8936 k^-3/4 for every k from 16,
# for the committed progressive table, the standalone sbn_4096 table in its stored order,
# spherical Fibonacci, Sobol and random points (seed 1). Writes docs/progressive/prefixes.csv
# (k and one column per set), docs/progressive/prefix_summary.csv and the plot
# docs/progressive/prefix_ratio.svg (python3-matplotlib).
# Usage: bash bench/progressive_prefixes.sh [BUILD_DIR]   (about a minute)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
tool=$build/bench/sbn-progressive-methods
gen=$build/src/sbn-gen
table=$build/src/sbn-table
out=$root/docs/progressive
n=4096
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -f "$root/tables/sbn_progressive_$n.bin" ] || { echo "no tables/sbn_progressive_$n.bin: bake it first" >&2; exit 2; }
"$table" dump "$root/tables/sbn_progressive_$n.bin" > "$tmp/sbn-progressive.txt"
"$table" dump "$root/tables/sbn_$n.bin" > "$tmp/sbn-standalone.txt"
for set in fibonacci sobol random; do "$gen" --method $set --n $n --seed 1 --out "$tmp/$set.txt" 2>/dev/null; done
sets="sbn-progressive sbn-standalone fibonacci sobol random"
for set in $sets; do
  "$tool" --input "$tmp/$set.txt" --iterations 1 --label "$set" --csv "$tmp/$set.csv" 2>/dev/null > "$tmp/$set.row"
done
python3 - "$tmp" "$out" $sets <<'PY'
import csv, sys, statistics
tmp, out, sets = sys.argv[1], sys.argv[2], sys.argv[3:]
cols = {s: [float(r["ratio_to_conjectured"]) for r in csv.DictReader(open(f"{tmp}/{s}.csv"))] for s in sets}
ks = [int(r["k"]) for r in csv.DictReader(open(f"{tmp}/{sets[0]}.csv"))]
with open(f"{out}/prefixes.csv", "w") as f:
    f.write("k," + ",".join(sets) + "\n")
    for i, k in enumerate(ks):
        f.write(f"{k}," + ",".join(f"{cols[s][i]:.5f}" for s in sets) + "\n")
with open(f"{out}/prefix_summary.csv", "w") as f:
    f.write("set,median_ratio,worst_ratio,worst_k," + ",".join(f"k{k}" for k in ks if k & (k - 1) == 0) + "\n")
    for s in sets:
        c = cols[s]
        w = max(range(len(c)), key=lambda i: c[i])
        f.write(f"{s},{statistics.median(c):.4f},{c[w]:.4f},{ks[w]}," +
                ",".join(f"{c[i]:.4f}" for i, k in enumerate(ks) if k & (k - 1) == 0) + "\n")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("python3-matplotlib missing: wrote the CSVs only"); sys.exit(0)
fig, ax = plt.subplots(figsize=(8, 4.5))
for s in sets:
    ax.plot(ks, cols[s], label=s, linewidth=1)
ax.set_xscale("log", base=2); ax.set_yscale("log")
ax.set_xlabel("prefix size k (first k points of the 4096)"); ax.set_ylabel("E_k / (0.8936 k^-3/4)")
ax.axhline(1.03, color="grey", linestyle=":", linewidth=0.8)
ax.set_title("Prefix energy ratio to the conjectured optimum (eq. 4)")
ax.legend(); ax.grid(True, which="both", alpha=0.3)
fig.tight_layout(); fig.savefig(f"{out}/prefix_ratio.svg")
print("wrote", f"{out}/prefixes.csv", f"{out}/prefix_summary.csv", f"{out}/prefix_ratio.svg")
PY
