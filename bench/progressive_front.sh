#!/usr/bin/env bash
# The progressive build's trade-off front at N = 1024 (and 512 for the quick rows): each row one
# sbn-progressive-methods run, seed 1, against the standalone tables in tables/manifest.json.
# Columns: the tool's CSV row, then each prefix band's median and worst and each block size's
# median and worst (from the tool's stderr). Writes docs/progressive/front.csv.
# The rows at N = 4096 (the committed table's size) are the second part: the full set's weight
# and target against the prefixes and blocks, each row about 3 minutes; they write
# docs/progressive/front_4096.csv.
# Usage: bash bench/progressive_front.sh [BUILD_DIR] [1024|4096]   (1024: the default, about 25
# minutes on 2 quiet cores; 4096: about 30 minutes)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
part=${2:-1024}
case $part in 1024 | 4096) ;; *) echo "progressive_front: the part is 1024 or 4096, not $part" >&2; exit 2 ;; esac
tool=$build/bench/sbn-progressive-methods
[ -x "$tool" ] || { echo "progressive_front: $tool is missing; build first" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 - "$root/tables/manifest.json" > "$tmp/standalone.txt" <<'PY'
import json, sys
for t in json.load(open(sys.argv[1]))["tables"]:
    if not t.get("progressive"): print(t["n"], t["energy"])
PY
out=$root/docs/progressive/front.csv
[ "$part" = 4096 ] && out=$root/docs/progressive/front_4096.csv
echo "label,n,seconds,worst,worst_k,median,worst_pow2_to_standalone,pow2_k,full_to_standalone,bands,blocks,arguments" > "$out"
run() {  # label n arguments...
  local label=$1 n=$2; shift 2
  "$tool" --n "$n" --standalone "$tmp/standalone.txt" --label "$label" "$@" 2> "$tmp/log" > "$tmp/row"
  local bands blocks
  bands=$(grep -o 'band \[[0-9,]*\]: median [0-9.]* worst [0-9.]*' "$tmp/log" | sed 's/band \[//; s/\]//; s/,/-/; s/: median /:/; s/ worst /\//' | tr '\n' ' ')
  blocks=$(grep -o 'blocks K=[0-9]* x[0-9]*: median [0-9.]* worst [0-9.]*' "$tmp/log" | sed 's/blocks K=//; s/ x[0-9]*: median /:/; s/ worst /\//' | tr '\n' ' ')
  echo "$(cat "$tmp/row"),${bands% },${blocks% },$*" >> "$out"
}
g="--insertion greedy --iterations 300"
off="--full-limit 100000"  # no full-set press
if [ "$part" = 4096 ]; then
  # Prefix target 1.10 and power target 1.10 throughout; what moves is the full set's weight and
  # target (limit-scale 1: the full set's exponent as the others') and the blocks'.
  run greedy-sequence 4096 --greedy-sequence --pool 200000
  run previous-bake 4096 $g --power-of-two 1 --full-set 1 --block 0.25 --emphasis 5,16 --targets 1140,1200,1050,1005 --limit-scale 1 --full-limit 1005.5
  p="$g --power-of-two 0.25 --emphasis 5,16"  # every row below: prefix and power targets 1.10
  run full-0.25-at-1.03-blocks-0.25-at-1.22 4096 $p $off --limit-scale 1 --full-set 0.25 --block 0.25 --targets 1100,1220,1100,1030
  run full-0.25-at-1.03 4096 $p $off --limit-scale 1 --full-set 0.25 --block 0.35 --targets 1100,1200,1100,1030
  run full-0.5-at-1.02 4096 $p $off --limit-scale 1 --full-set 0.5 --block 0.35 --targets 1100,1200,1100,1020
  run full-1-at-1.01 4096 $p $off --limit-scale 1 --full-set 1 --block 0.35 --targets 1100,1200,1100,1010
  run full-1-at-1.01-x2 4096 $p $off --limit-scale 2 --full-set 1 --block 0.35 --targets 1100,1200,1100,1010
  run full-1-at-1.01-x4-blocks-0.25-at-1.22 4096 $p $off --limit-scale 4 --full-set 1 --block 0.25 --targets 1100,1220,1100,1010
  run full-1-at-1.01-x4-blocks-0.5-at-1.15 4096 $p $off --limit-scale 4 --full-set 1 --block 0.5 --targets 1100,1150,1100,1010
  run full-1-at-1.01-x2-swaps-20 4096 $p $off --limit-scale 2 --full-set 1 --block 0.35 --targets 1100,1200,1100,1010 --swaps 20
  echo "wrote $out"
  exit 0
fi
run greedy-sequence 1024 --greedy-sequence --pool 200000
run previous-bake 1024 --reorder 1 --power-of-two 8 --full-set 2 --iterations 500
run greedy-descent 1024 --insertion greedy --power-of-two 8 --full-set 2 --iterations 500
run greedy+blocks 1024 --insertion greedy --power-of-two 8 --full-set 2 --block 1 --iterations 500
run greedy+reorder+blocks 1024 --insertion greedy --reorder 1 --power-of-two 8 --full-set 2 --block 1 --iterations 500
run prefixes-only-512 512 --insertion greedy --power-of-two 0 --full-set 0.25 --iterations 500
run prefixes+blocks-512 512 --insertion greedy --reorder 1 --power-of-two 0 --full-set 0.25 --block 0.25 --iterations 500
run mw-tails 1024 $g --reorder 1 --power-of-two 8 --full-set 2 --block 1 --emphasis 3,8 --targets 1150,1250,1050,1004 $off
run mw-balanced 1024 $g --power-of-two 1 --full-set 1 --block 0.25 --emphasis 5,16 --targets 1140,1200,1050,1005 --limit-scale 1 $off
run mw-limits-x4 1024 $g --power-of-two 1 --full-set 1 --block 0.25 --emphasis 5,16 --targets 1140,1200,1050,1005 $off
run mw-full4 1024 $g --power-of-two 1 --full-set 4 --block 0.25 --emphasis 5,16 --targets 1140,1200,1050,1005 $off
run mw-full4-power2 1024 $g --power-of-two 2 --full-set 4 --block 0.5 --emphasis 5,16 --targets 1140,1200,1040,1003 $off
run previous-bake-defaults 1024 $g --power-of-two 1 --full-set 1 --block 0.25 --emphasis 5,16 --targets 1140,1200,1050,1005 --limit-scale 1
echo "wrote $out"
