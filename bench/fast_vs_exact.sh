#!/usr/bin/env bash
# Does the descent on the near-linear sum reach the minimum the exact descent reaches? At
# N = 4096, from one start (sbn_4096 with every point moved by a seeded Gaussian of SIGMA mean
# spacings: small enough that both descents stay in the table's basin), both run to convergence; the fast one with leaves
# of 16 so that most pairs go through the far field (at the default 64 almost all are exact at
# this size). Both final energies are exact sums. Writes docs/scaling/fast_vs_exact_SIGMA.csv.
# usage: bash bench/fast_vs_exact.sh [BUILD_DIR] [SIGMA] [NODES...]   (default 0.05, nodes 8 12)
# ITERATIONS=K in the environment caps every descent at K iterations (default 20000).
set -euo pipefail
iterations=${ITERATIONS:-20000}
build=${1:-build}
sigma=${2:-0.05}
shift 2 || shift $# || true
nodes=("$@")
[ ${#nodes[@]} -gt 0 ] || nodes=(8 12)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$build/src/sbn-table" dump tables/sbn_4096.bin > "$work/table.txt"
python3 bench/jitter_points.py "$work/table.txt" "$work/start.txt" 1 "$sigma"
descend() {  # descend LABEL ARGS...: prints LABEL,energy,iterations,stop,seconds
  local label=$1; shift
  "$build/src/sbn-descend" "$work/start.txt" --iterations "$iterations" --stall 1e-13 "$@" 2>&1 |
    tail -1 | sed -E 's/.*energy_after=([^ ]+).* iterations=([^ ]+).* stop=([^ ]+).* seconds=([^ ]+).*/'"$label,$sigma"',\1,\2,\3,\4/'
}
out=docs/scaling/fast_vs_exact_$sigma.csv
mkdir -p docs/scaling
{
  echo "sum,sigma,energy,iterations,stop,seconds"
  descend exact
  for q in "${nodes[@]}"; do descend "fast-nodes$q-leaf16" --fast --nodes "$q" --theta 0.9 --leaf 16 --rebuild 2; done
} | tee "$work/out.csv"
mv "$work/out.csv" "$out"
python3 - "$out" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
e0 = float(rows[0]["energy"])
for r in rows[1:]:
    print("%s: energy %s, relative to the exact descent's %+.3e" % (r["sum"], r["energy"], float(r["energy"]) / e0 - 1))
PY
echo "wrote $out (load average: $(cut -d' ' -f1-3 /proc/loadavg))"
