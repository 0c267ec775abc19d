#!/usr/bin/env bash
# The figures a progressive table is judged by, for the committed table and its peers, in one
# command: every prefix's and every aligned block's eq. 4 ratio to 0.8936 k^-3/4 for
# sbn_progressive_4096, the greedy chord-sum sequence (each point maximises its summed
# distance to the earlier ones, best of 200k seeded candidates, refined), Owen-scrambled Sobol
# on the equal-area map (8 scrambles) and random points (8 seeds).
# Writes docs/progressive/sequence_figures.csv, docs/progressive/sequence_prefix_ratio.svg and
# docs/progressive/sequence_block_ratio.svg.
# Usage: bash bench/progressive_figures.sh [BUILD_DIR]   (a few minutes on 2 cores)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
tool=$build/bench/sbn-progressive-methods
gen=$build/src/sbn-gen
out=$root/docs/progressive
n=4096
for t in "$tool" "$gen"; do [ -x "$t" ] || { echo "progressive_figures: $t is missing; build first" >&2; exit 2; }; done
[ -f "$root/tables/sbn_progressive_$n.bin" ] || { echo "no tables/sbn_progressive_$n.bin: bake it first" >&2; exit 2; }
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$tool" --n $n --greedy-sequence --pool 200000 --seed 1 --out "$tmp/greedy.txt" --label greedy >/dev/null 2>&1
for s in 1 2 3 4 5 6 7 8; do
  "$gen" --method random --n $n --seed $s --out "$tmp/random_$s.txt" >/dev/null 2>&1
  python3 "$root/bench/owen_sobol.py" $n $s > "$tmp/sobol_$s.txt"
done
python3 - "$root" "$tmp" "$out" <<'PY'
import sys
root, tmp, out = sys.argv[1:4]
sys.path.insert(0, f"{root}/bench")
import numpy as np
import sequence_figures as sf
std = sf.standalone_from_manifest(f"{root}/tables/manifest.json")
sets = {"sbn-progressive": [f"{root}/tables/sbn_progressive_4096.bin"], "greedy": [f"{tmp}/greedy.txt"],
        "sobol-owen": [f"{tmp}/sobol_{s}.txt" for s in range(1, 9)],
        "random": [f"{tmp}/random_{s}.txt" for s in range(1, 9)]}
rows, curves, blocks = [], {}, {}
for name, files in sets.items():
    for i, path in enumerate(files):
        p = sf.load_points(path)
        d = sf.chord_matrix(p)
        r = sf.prefix_ratios(p, d)
        s = sf.summary(p, std)
        if i == 0:
            curves[name] = r
            blocks[name] = {K: sf.block_ratios(p, K, d) for K in [2**m for m in range(4, 12)]}
        row = {"set": name, "instance": i + 1, "prefix_median": s["prefix_median"], "prefix_worst": s["prefix_worst"],
               "prefix_worst_k": s["prefix_worst_k"]}
        for b in s["bands"]:
            row[f"band_{b['from']}_{b['to']}_median"] = b["median"]
            row[f"band_{b['from']}_{b['to']}_worst"] = b["worst"]
        for b in s["blocks"]:
            row[f"block_{b['K']}_median"] = b["median"]
            row[f"block_{b['K']}_worst"] = b["worst"]
        for k, v in s["to_standalone"].items():
            row[f"to_standalone_{k}"] = v
        rows.append(row)
keys = list(rows[0].keys())
with open(f"{out}/sequence_figures.csv", "w") as f:
    f.write(",".join(keys) + "\n")
    for row in rows:
        f.write(",".join(f"{row[k]:.5f}" if isinstance(row[k], float) else str(row[k]) for k in keys) + "\n")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("python3-matplotlib missing: wrote the CSV only"); sys.exit(0)
ks = np.arange(16, 4097)
fig, ax = plt.subplots(figsize=(8, 4.5))
for name, r in curves.items():
    ax.plot(ks, r[ks - 1], label=name, linewidth=0.8)
ax.set_xscale("log", base=2); ax.set_yscale("log")
ax.set_xlabel("prefix size k (first k points)"); ax.set_ylabel("E_k / (0.8936 k^-3/4)")
ax.set_title("Every prefix of a 4096-point sequence (eq. 4), first instance of each")
ax.legend(); ax.grid(True, which="both", alpha=0.3)
fig.tight_layout(); fig.savefig(f"{out}/sequence_prefix_ratio.svg")
fig, ax = plt.subplots(figsize=(8, 4.5))
for j, (name, b) in enumerate(blocks.items()):
    Ks = sorted(b)
    med = [np.median(b[K]) for K in Ks]
    worst = [np.max(b[K]) for K in Ks]
    line, = ax.plot(Ks, med, marker="o", label=f"{name} median", linewidth=1)
    ax.plot(Ks, worst, marker="v", linestyle="--", color=line.get_color(), label=f"{name} worst", linewidth=0.8)
ax.axhline(1.30, color="grey", linestyle=":", linewidth=0.8); ax.axhline(1.20, color="grey", linestyle=":", linewidth=0.8)
ax.set_xscale("log", base=2); ax.set_yscale("log")
ax.set_xlabel("block size K (blocks [tK, (t+1)K) of the 4096)"); ax.set_ylabel("E / (0.8936 K^-3/4)")
ax.set_title("Aligned blocks: median and worst over t")
ax.legend(fontsize=7, ncol=2); ax.grid(True, which="both", alpha=0.3)
fig.tight_layout(); fig.savefig(f"{out}/sequence_block_ratio.svg")
print("wrote", f"{out}/sequence_figures.csv", f"{out}/sequence_prefix_ratio.svg", f"{out}/sequence_block_ratio.svg")
PY
