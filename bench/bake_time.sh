#!/usr/bin/env bash
# Wall time of the whole bake (`sbn-bake --sizes 32..4096`, structure-free starts and the
# eq. 4 descent) into a scratch directory, with the seconds per size from the manifest, and
# the load average beside it (a loaded machine makes every figure larger).
# usage: bash bench/bake_time.sh [BUILD_DIR] [OUT_CSV]   (default docs/bake-time.csv)
set -euo pipefail
build=${1:-build}
out=${2:-docs/bake-time.csv}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
load_before=$(cut -d' ' -f1 /proc/loadavg)
start=$(date +%s.%N)
"$build/baker/sbn-bake" --sizes 32..4096 --out "$tmp/t" 2> "$tmp/log"
end=$(date +%s.%N)
load_after=$(cut -d' ' -f1 /proc/loadavg)
python3 - "$tmp/t/manifest.json" "$start" "$end" "$load_before" "$load_after" "$out" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
start, end = float(sys.argv[2]), float(sys.argv[3])
rows = ["n,seconds,dynamics_seconds,descent_seconds,descent_iterations,energy"]
for t in sorted(m["tables"], key=lambda t: t["n"]):
    tu = t["tuning"]
    dyn = sum(c["seconds"] for c in tu["candidates"])
    des = sum(c.get("descent", {}).get("seconds", 0) for c in tu["candidates"])
    rows.append(f"{t['n']},{tu['seconds']},{dyn:.3f},{des:.3f},{next(s['iterations'] for s in tu['stages'] if s['stage'] == 'eq4-descent')},{t['energy']:.9e}")
rows.append(f"total,{end - start:.1f},,,,")
rows.append(f"# load average before {sys.argv[4]}, after {sys.argv[5]}; device {m['tables'][0]['tuning']['settings']['device']}")
open(sys.argv[6], "w").write("\n".join(rows) + "\n")
print("\n".join(rows))
PY
# Same inputs, same device, same bytes: compare with the committed tables.
for f in "$tmp"/t/sbn_*.bin; do
  if cmp -s "$f" "tables/$(basename "$f")"; then echo "$(basename "$f"): identical to tables/"; else echo "$(basename "$f"): DIFFERS from tables/"; fi
done
