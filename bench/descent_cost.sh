#!/usr/bin/env bash
# What the eq. 4 descent (the bake's second stage) costs in time: from the end of the
# paper's dynamics (sbn-gen defaults, seed 1, `--descent-iterations 0`), sbn-descend runs
# 3000 iterations with no stall stop and records E_N after every iteration. Prints, per N,
# the iterations and seconds to come within 1e-4, 1e-5, 1e-6 and 1e-7 (relative) of the
# final energy. Writes docs/accuracy/descent.csv.
# usage: bash bench/descent_cost.sh [BUILD_DIR] [SIZES...]   (default 256 1024 4096)
set -euo pipefail
build=${1:-build}; shift || true
sizes=${*:-256 1024 4096}
out=docs/accuracy/descent.csv
mkdir -p docs/accuracy
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "n,iteration,energy,seconds" > "$tmp/all.csv"
for n in $sizes; do
  "$build/src/sbn-gen" --n $n --seed 1 --descent-iterations 0 --out "$tmp/d.txt" > "$tmp/gen.txt"
  "$build/src/sbn-descend" "$tmp/d.txt" --iterations 3000 --stall 0 --trace "$tmp/t.csv" > "$tmp/desc.txt"
  tail -n +2 "$tmp/t.csv" | sed "s/^/$n,/" >> "$tmp/all.csv"
  python3 - "$tmp/t.csv" "$n" "$(grep -o 'dynamics_energy=[^ ]*' "$tmp/gen.txt")" <<'PY'
import csv, sys
rows = [(int(r["iteration"]), float(r["energy"]), float(r["seconds"])) for r in csv.DictReader(open(sys.argv[1]))]
final = rows[-1][1]
cells = []
for tol in (1e-4, 1e-5, 1e-6, 1e-7):
    hit = next(((k, s) for k, e, s in rows if (e - final) / final <= tol), None)
    cells.append(f"{tol:g}: {hit[0]} it / {hit[1]:.2f} s" if hit else f"{tol:g}: -")
print(f"N={sys.argv[2]} {sys.argv[3]} final={final:.9e} after {rows[-1][0]} it / {rows[-1][2]:.1f} s; within " + ", ".join(cells))
PY
done
mv "$tmp/all.csv" "$out"
echo "wrote $out"
