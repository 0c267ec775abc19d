#!/usr/bin/env bash
# The measurements behind docs/progressive.md, on this machine's CPU (no Vulkan involved):
#   docs/progressive/tradeoff.csv  the prefix-weight grid at N = 1024 (power-of-two share x full-set share)
#   docs/progressive/methods.csv   the methods tried, at the bake's weights
#   docs/progressive/prefix_*.csv  E_k / 0.8936 k^-3/4 for every k, per configuration
# Usage: bash bench/progressive_tradeoff.sh [BUILD_DIR]   (about 10 minutes on 2 cores, more while other jobs run)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
tool=$build/bench/sbn-progressive-methods
bake=$build/baker/sbn-bake
table=$build/src/sbn-table
out=$root/docs/progressive
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Standalone energies: the committed tables, plus N = 16 baked here (tables/ starts at 32).
"$bake" --sizes 16 --out "$tmp/t16" 2>/dev/null
python3 - "$root/tables/manifest.json" "$tmp/t16/manifest.json" > "$tmp/standalone.txt" <<'PY'
import json, sys
for path in sys.argv[1:]:
    for e in json.load(open(path))["tables"]:
        if not e.get("progressive"):
            print(e["n"], repr(e["energy"]))
PY
header="label,N,seconds,worst_ratio,worst_k,median_ratio,worst_pow2_to_standalone,pow2_k,full_to_standalone"
common=(--standalone "$tmp/standalone.txt" --iterations 500 --reorder 1)

echo "$header" > "$tmp/tradeoff.csv"
for f in 0.25 1 2 4; do
  for b in 0 2 8 32; do
    "$tool" --n 1024 "${common[@]}" --power-of-two $b --full-set $f --label "power_of_two=$b;full_set=$f" \
      --csv "$out/prefix_1024_b${b}_f${f}.csv" 2>/dev/null >> "$tmp/tradeoff.csv"
  done
done
mv "$tmp/tradeoff.csv" "$out/tradeoff.csv"

# Methods, at the bake's weights (power_of_two 8, full_set 2), N = 1024.
w=(--power-of-two 8 --full-set 2)
echo "$header" > "$tmp/methods.csv"
m() { local label=$1; shift; "$tool" --standalone "$tmp/standalone.txt" --label "$label" "$@" 2>/dev/null >> "$tmp/methods.csv"; }
m "hierarchical insertion + descent" --n 1024 --iterations 500 "${w[@]}"
m "hierarchical + elimination reorder per level (the bake)" --n 1024 "${common[@]}" "${w[@]}"
m "hierarchical + reorder + 2000 iterations" --n 1024 --iterations 2000 --reorder 1 --standalone "$tmp/standalone.txt" "${w[@]}"
m "hierarchical + reorder, levels x1.25" --n 1024 "${common[@]}" "${w[@]}" --growth 1.25
m "hierarchical + reorder, levels x4" --n 1024 "${common[@]}" "${w[@]}" --growth 4
m "hierarchical + reorder, only the last level moves" --n 1024 "${common[@]}" "${w[@]}" --movable 1
m "hierarchical + reorder + final reorder of every level" --n 1024 "${common[@]}" "${w[@]}" --final 1
"$table" dump "$root/tables/sbn_1024.bin" > "$tmp/s1024.txt"
m "elimination order of the standalone table, no descent" --input "$tmp/s1024.txt" --order --iterations 1 "${w[@]}"
m "elimination order of the standalone table + descent" --input "$tmp/s1024.txt" --order --iterations 1000 "${w[@]}"
for seed in 2 3; do
  m "the bake, seed $seed" --n 1024 --seed $seed "${common[@]}" "${w[@]}"
done
# How much nesting alone costs: only k = 128 and 256 weighted, then also k = 192 (N = 256).
"$tool" --n 256 --every 0 --power-of-two 1 --iterations 20000 --stall 0 --out "$tmp/nested.txt" 2>/dev/null > /dev/null
m "N=256, only k=16,32,..,256 weighted" --input "$tmp/nested.txt" --iterations 1
m "N=256, then only k=128,192,256 weighted" --input "$tmp/nested.txt" --only 128,192,256 --iterations 20000 --stall 0
mv "$tmp/methods.csv" "$out/methods.csv"
echo "wrote $out/tradeoff.csv and $out/methods.csv"
