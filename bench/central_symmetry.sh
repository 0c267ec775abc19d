#!/usr/bin/env bash
# Does eq. 4 itself favour central symmetry (points in antipodal pairs), or did the force
# law's kink at the antipode put it into some earlier tables? (docs/structure.md)
#  1. sbn-gen's default pipeline (dynamics, then the eq. 4 descent) from 12 random seeds at
#     N = 32, 64, 512: energy and antipodal fraction of each result.
#  2. The eq. 4 descent alone (no dynamics, so no kink) from raw random starts at N = 32.
#  3. Centrally symmetric random starts (N/2 random points and their antipodes) through the
#     default pipeline, N = 64..1024.
#  4. The paper's dynamics from spherical Fibonacci at N = 512 (qs 15.42): the antipodal
#     fraction after 200 and 1000 iterations.
#  5. The centrally symmetric tables of commit 359ac55 (N = 32, 512), descended on eq. 4
#     as they are and after a 1e-3 rad random perturbation, which breaks the symmetry.
# usage: bash bench/central_symmetry.sh [BUILD_DIR]   (prints CSV lines)
set -euo pipefail
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
report() {  # label file
  "$build/src/sbn-eval" --caps 8 --rotations 1 --json "$2" |
    python3 -c "import json,sys; s=json.load(sys.stdin)[0]; print('$1,%d,%.10e,%.3f' % (s['n'], s['energy'], s['structure']['antipodal_fraction']))"
}
echo "case,n,energy,antipodal_fraction"
for n in 32 64 512; do
  for seed in $(seq 1 12); do
    [ $n -eq 512 ] && [ $seed -gt 4 ] && break
    "$build/src/sbn-gen" --n $n --seed $seed --out "$tmp/p.txt" > /dev/null
    report "default-run-seed-$seed" "$tmp/p.txt"
  done
done
for seed in 1 2 3 4 5 6; do
  "$build/src/sbn-gen" --method random --n 32 --seed $seed --out "$tmp/r.txt" > /dev/null
  "$build/src/sbn-descend" "$tmp/r.txt" --iterations 3000 --out "$tmp/p.txt" > /dev/null
  report "descent-only-seed-$seed" "$tmp/p.txt"
done
for n in 64 128 256 512 1024; do
  for seed in 1 2; do
    "$build/src/sbn-gen" --method random --n $((n / 2)) --seed $seed --out "$tmp/h.txt" > /dev/null
    python3 - "$tmp/h.txt" "$tmp/s.txt" <<'PY'
import sys
rows = [line.split() for line in open(sys.argv[1])]
out = [" ".join(r) for r in rows] + [" ".join("%.9g" % -float(c) for c in r) for r in rows]
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
    "$build/src/sbn-gen" --n $n --init "$tmp/s.txt" --out "$tmp/p.txt" > /dev/null
    report "symmetric-start-seed-$seed" "$tmp/p.txt"
  done
done
for it in 200 1000; do
  "$build/src/sbn-gen" --n 512 --init fibonacci --qs 15.42 --iterations $it --plateau 0 --descent-iterations 0 \
    --out "$tmp/p.txt" > /dev/null
  report "fibonacci-start-dynamics-$it" "$tmp/p.txt"
done
for n in 0032 0512; do
  git show 359ac55:tables/sbn_$n.bin > "$tmp/t.bin"
  "$build/src/sbn-table" dump "$tmp/t.bin" > "$tmp/t.txt"
  report "old-table" "$tmp/t.txt"
  "$build/src/sbn-descend" "$tmp/t.txt" --iterations 3000 --out "$tmp/d.txt" > /dev/null
  report "old-table-descended" "$tmp/d.txt"
  python3 - "$tmp/t.txt" "$tmp/q.txt" <<'PY'
import math, random, sys
random.seed(7)
out = []
for line in open(sys.argv[1]):
    v = [float(c) + random.gauss(0, 1e-3) for c in line.split()]
    r = math.sqrt(sum(c * c for c in v))
    out.append(" ".join("%.9g" % (c / r) for c in v))
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
  "$build/src/sbn-descend" "$tmp/q.txt" --iterations 3000 --out "$tmp/d.txt" > /dev/null
  report "old-table-perturbed-descended" "$tmp/d.txt"
done
