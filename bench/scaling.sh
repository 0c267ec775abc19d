#!/usr/bin/env bash
# Time per evaluation (sum and gradient) of the eq. 4 pair sum against N, exact
# (simulation/chord_sum) and near-linear (simulation/fast_chord_sum, default settings), on
# seeded random sets, one thread, CPU seconds (the machine is shared: wall clocks count the
# waits), with the fast sum's error. Writes docs/scaling/gradient.csv and the plot
# docs/scaling/scaling.svg (bench/scaling_plot.py).
# usage: bash bench/scaling.sh [BUILD_DIR] [SIZES]   (default 1024,2048,...,65536)
set -euo pipefail
build=${1:-build}
sizes=${2:-1024,2048,4096,8192,16384,32768,65536}
out=docs/scaling/gradient.csv
mkdir -p docs/scaling
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
first=1
for n in ${sizes//,/ }; do
  reps=3
  [ "$n" -gt 8192 ] && reps=1
  OMP_NUM_THREADS=1 "$build/bench/sbn-fast-chord" --sizes "$n" --reps $reps > "$tmp.row"
  if [ $first = 1 ]; then head -1 "$tmp.row" > "$tmp"; first=0; fi
  tail -n +2 "$tmp.row" >> "$tmp"
  tail -n +2 "$tmp.row"
done
rm -f "$tmp.row"
mv "$tmp" "$out"
trap - EXIT
echo "wrote $out (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
python3 bench/scaling_plot.py "$out" docs/bake-time.csv docs/scaling/bakes.csv docs/scaling/scaling.svg
