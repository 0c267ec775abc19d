#!/usr/bin/env bash
# Calibration of the structure measure (docs/structure.md): spectral roughness of the peer
# constructions and of random points over N and seeds, and the neighbour memory of sets
# relaxed (eq. 4 descent, 300 iterations) from random starts and from spherical Fibonacci.
# Writes docs/structure/calibration.csv. CPU only.
#
# usage: bash bench/structure_calibration.sh [BUILD_DIR] [OUT_CSV]
set -euo pipefail
build=${1:-build}
out=${2:-docs/structure/calibration.csv}
mkdir -p "$(dirname "$out")"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
gen="$build/src/sbn-gen" eval="$build/src/sbn-eval" descend="$build/src/sbn-descend"
field() { python3 -c "import json,sys; s=json.load(open('$1'))[0]['structure']; print(s.get('$2', ''))"; }
echo "set,n,seed,spectral_roughness,neighbour_memory,antipodal_fraction,verdict" > "$tmp/c.csv"
row() {  # name n seed points.txt [start.txt]
  local extra=()
  [ $# -ge 5 ] && extra=(--start "$5")
  "$eval" --caps 8 --rotations 1 --json "${extra[@]}" "$4" > "$tmp/e.json"
  echo "$1,$2,$3,$(field "$tmp/e.json" spectral_roughness),$(field "$tmp/e.json" neighbour_memory),$(field "$tmp/e.json" antipodal_fraction),\"$(field "$tmp/e.json" verdict)\"" >> "$tmp/c.csv"
}
for n in 32 64 128 256 512 1024 2048 4096; do
  for m in fibonacci hammersley lp sobol; do
    "$gen" --method $m --n $n --out "$tmp/p.txt" > /dev/null
    row $m $n - "$tmp/p.txt"
  done
  for seed in 1 2 3 4; do
    "$gen" --method random --n $n --seed $seed --out "$tmp/p.txt" > /dev/null
    row random $n $seed "$tmp/p.txt"
  done
  if [ $n -le 2048 ]; then
    "$gen" --method random --n $n --seed 1 --out "$tmp/s.txt" > /dev/null
    "$descend" "$tmp/s.txt" --iterations 300 --out "$tmp/p.txt" > /dev/null
    row relaxed-random $n 1 "$tmp/p.txt" "$tmp/s.txt"
    "$gen" --method fibonacci --n $n --out "$tmp/s.txt" > /dev/null
    "$descend" "$tmp/s.txt" --iterations 300 --out "$tmp/p.txt" > /dev/null
    row relaxed-fibonacci $n - "$tmp/p.txt" "$tmp/s.txt"
  fi
  echo "N=$n done" >&2
done
mv "$tmp/c.csv" "$out"
echo "wrote $out"
