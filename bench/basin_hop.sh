#!/usr/bin/env bash
# One basin-hopping step from each committed table: every point moved by a seeded Gaussian of
# SIGMA mean spacings (Python's Mersenne Twister, seeded), then the bake's exact eq. 4 descent
# to convergence (sbn-descend --iterations 20000 --stall 1e-13). Prints N, seed, the table's
# energy, the hop's and their relative difference (negative: the hop found a lower minimum).
# Writes docs/best-known/basin_hop.csv. The measurements behind docs/best-known.md.
# usage: bash bench/basin_hop.sh [BUILD_DIR] [SIZES] [SEEDS] [SIGMA]   (default 128,256,512,1024 1 0.3)
set -euo pipefail
build=${1:-build}
sizes=${2:-128,256,512,1024}
seeds=${3:-1}
sigma=${4:-0.3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
out=docs/best-known/basin_hop.csv
mkdir -p docs/best-known
echo "n,seed,sigma,table_energy,hop_energy,relative,iterations,seconds" > "$work/out.csv"
for n in ${sizes//,/ }; do
  name=$(printf 'sbn_%04d' "$n")
  "$build/src/sbn-table" dump "tables/$name.bin" > "$work/table.txt"
  table=$(python3 -c "import json; print(repr([t['energy'] for t in json.load(open('tables/manifest.json'))['tables'] if t['n'] == $n and not t.get('progressive')][0]))")
  for seed in ${seeds//,/ }; do
    python3 bench/jitter_points.py "$work/table.txt" "$work/start.txt" "$seed" "$sigma"
    line=$("$build/src/sbn-descend" "$work/start.txt" --iterations 20000 --stall 1e-13 2>&1 | tail -1)
    e=$(sed -E 's/.*energy_after=([^ ]+).*/\1/' <<<"$line")
    it=$(sed -E 's/.* iterations=([^ ]+).*/\1/' <<<"$line")
    sec=$(sed -E 's/.* seconds=([^ ]+).*/\1/' <<<"$line")
    rel=$(python3 -c "print('%+.3e' % ($e / $table - 1))")
    echo "$n,$seed,$sigma,$table,$e,$rel,$it,$sec" | tee -a "$work/out.csv"
  done
done
mv "$work/out.csv" "$out"
echo "wrote $out (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
