#!/usr/bin/env bash
# Random-start descents of eq. 4 alone (no dynamics): seeded random points (sbn-gen --method
# random), the exact descent to convergence. Prints "seed energy roughness defects
# defects_in_chains order_z" per seed: an anchor of docs/best-known.md (the lowest of many
# plain multi-starts) and the order-independent figures of random-start minima, which a
# table from another start must not be worse than (sbn-eval's spectral roughness,
# sbn-crystal's defects and order test).
# usage: bash bench/random_descents.sh BUILD_DIR N FIRST_SEED LAST_SEED
set -euo pipefail
build=$1 n=$2 a=$3 b=$4
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
echo "seed energy roughness defects defects_in_chains order_z"
for ((s = a; s <= b; s++)); do
  "$build/src/sbn-gen" --method random --n "$n" --seed "$s" --out "$w/start.txt" > /dev/null 2>&1
  line=$("$build/src/sbn-descend" "$w/start.txt" --iterations 20000 --stall 1e-13 --out "$w/min.txt" 2>&1 | tail -1)
  rough=$("$build/src/sbn-eval" --rotations 1 --caps 16 "$w/min.txt" | sed -nE 's/.*spectral roughness ([0-9.]+).*/\1/p')
  crystal=$("$build/bench/sbn-crystal" "$w/min.txt" | tail -1 | awk -F, '{print $4, $6, $7}')
  echo "$s $(sed -E 's/.*energy_after=([^ ]+).*/\1/' <<<"$line") $rough $crystal"
done
