#!/usr/bin/env bash
# One chain of basin hops outside the bake, from any point file: every point moved by a seeded
# Gaussian of SIGMA mean spacings (bench/jitter_points.py, Python's Mersenne Twister, hop h
# with seed 1000 SEED + h), the exact eq. 4 descent to convergence (sbn-descend --iterations
# 20000 --stall 1e-13), and the chain moves on from the result when it is lower. An anchor for
# the bake's own hops (docs/best-known.md): other random numbers, the same method.
# Prints one line per hop; the last "best" is the chain's result.
# usage: bash bench/hop_chain.sh BUILD_DIR START_FILE HOPS [SIGMA] [SEED]   (default 0.3 1)
# BEST_OUT=FILE keeps the chain's lowest minimum (its points) in FILE.
set -euo pipefail
build=$1 start=$2 hops=$3 sigma=${4:-0.3} seed0=${5:-1}
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
"$build/src/sbn-descend" "$start" --iterations 20000 --stall 1e-13 --out "$w/best.txt" > "$w/line" 2>&1
best=$(tail -1 "$w/line" | sed -E 's/.*energy_after=([^ ]+).*/\1/')
echo "start $start descended: $best"
for ((h = 0; h < hops; h++)); do
  python3 bench/jitter_points.py "$w/best.txt" "$w/start.txt" $((seed0 * 1000 + h)) "$sigma"
  line=$("$build/src/sbn-descend" "$w/start.txt" --iterations 20000 --stall 1e-13 --out "$w/cand.txt" 2>&1 | tail -1)
  e=$(sed -E 's/.*energy_after=([^ ]+).*/\1/' <<<"$line")
  if python3 -c "import sys; sys.exit(0 if $e < $best else 1)"; then best=$e; cp "$w/cand.txt" "$w/best.txt"; fi
  echo "hop $h energy $e best $best"
done
if [[ -n "${BEST_OUT:-}" ]]; then cp "$w/best.txt" "$BEST_OUT"; fi
