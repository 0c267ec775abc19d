#!/usr/bin/env bash
# Random-start descents of eq. 4 alone (no dynamics): seeded random points (sbn-gen --method
# random), the exact descent to convergence. Prints "seed energy" per seed; an anchor of
# docs/best-known.md (the lowest of many plain multi-starts).
# usage: bash bench/random_descents.sh BUILD_DIR N FIRST_SEED LAST_SEED
set -euo pipefail
build=$1 n=$2 a=$3 b=$4
w=$(mktemp -d)
trap 'rm -rf "$w"' EXIT
for ((s = a; s <= b; s++)); do
  "$build/src/sbn-gen" --method random --n "$n" --seed "$s" --out "$w/start.txt" > /dev/null 2>&1
  line=$("$build/src/sbn-descend" "$w/start.txt" --iterations 20000 --stall 1e-13 2>&1 | tail -1)
  echo "$s $(sed -E 's/.*energy_after=([^ ]+).*/\1/' <<<"$line")"
done
