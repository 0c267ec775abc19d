#!/usr/bin/env bash
# Is every committed table at a local minimum of eq. 4? Runs a double-precision L-BFGS
# (sbn-descend, 300 iterations, other memory than the bake's) from each table in a manifest
# (the plain ones: a progressive table is not a minimum of eq. 4 by design, docs/progressive.md)
# and records the relative energy drop; the bar the tables must meet is 2e-6. Writes docs/local-minimum.csv.
# Up to N = 4096: above it the bake's descent runs on the near-linear sum for 200 iterations
# by design (docs/scaling.md), and 300 exact iterations would cost minutes per size.
#
# usage: bash bench/local_minimum_check.sh [BUILD_DIR] [MANIFEST] [OUT_CSV]
set -euo pipefail
build=${1:-build}
manifest=${2:-tables/manifest.json}
out=${3:-docs/local-minimum.csv}
dir=$(dirname "$manifest")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "n,energy,polished_energy,relative_drop,iterations,stop,seconds,pass" > "$tmp/out.csv"
status=0
for bin in $(python3 -c "import json,sys; [print(next(x['file'] for x in t['files'] if x['kind'] == 'bin')) for t in sorted(json.load(open('$manifest'))['tables'], key=lambda t: t['n']) if not t.get('progressive') and t['n'] <= 4096]"); do
  "$build/src/sbn-table" dump "$dir/$bin" > "$tmp/p.txt"
  line=$("$build/src/sbn-descend" "$tmp/p.txt" --iterations 300 --stall 0 --check 2e-6 2>/dev/null) && pass=yes || { pass=no; status=1; }
  echo "$bin: $line pass=$pass"
  python3 - "$line" "$pass" >> "$tmp/out.csv" <<'PY'
import sys
kv = dict(f.split("=", 1) for f in sys.argv[1].split())
print(",".join([kv["N"], kv["energy_before"], kv["energy_after"], kv["relative_drop"], kv["iterations"],
                kv["stop"], kv["seconds"], sys.argv[2]]))
PY
done
mv "$tmp/out.csv" "$out"
echo "wrote $out"
exit $status
