#!/usr/bin/env bash
# Temporal accumulation, in one command: T = 1..64 frames of K = 16 and 32 directions on the
# shipped scene (scenes/shadows.gltf) under two camera-captured HDRIs (blender-data's CC0
# forest and sunset, fetched with `apt-get download`, nothing installed) and the procedural
# sky, for the progressive table's aligned blocks, spherical Fibonacci with a fresh random
# rotation per frame, Owen-scrambled Sobol blocks and random points, REPETITIONS times each
# (bench/temporal_sequences.py). Each frame and each running mean is compared with the
# environment-quadrature reference (RMSE of the linear image). Writes the rows to WORK/temporal_rows.csv,
# and docs/progressive/temporal_summary.csv and docs/progressive/temporal.svg.
# Environment: BUILD (build), WORK (BUILD/temporal), REPETITIONS (8), RES (64).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
work=${WORK:-$build/temporal}
reps=${REPETITIONS:-8}
res=${RES:-64}
study=$build/bench/sbn-temporal-study
sky=$build/src/sbn-sky
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
for t in "$study" "$sky"; do [ -x "$t" ] || { echo "temporal_study: $t is missing; build first" >&2; exit 2; }; done
mkdir -p "$work/debs" "$work/seq"
if [ ! -d "$work/pkg" ]; then
  (cd "$work/debs" && { ls blender-data_*.deb >/dev/null 2>&1 || apt-get download blender-data; })
  dpkg-deb -x "$work/debs/$(cd "$work/debs" && ls blender-data_*.deb | head -1)" "$work/pkg.tmp" && mv "$work/pkg.tmp" "$work/pkg"
fi
hdri=$work/pkg/usr/share/blender/datafiles/studiolights/world
[ -f "$work/sky12.exr" ] || "$sky" --out "$work/sky12.exr" >/dev/null
envs="$hdri/forest.exr,$hdri/sunset.exr,$work/sky12.exr"
python3 "$root/bench/temporal_sequences.py" "$root" "$work/seq" "$reps" 16,32
rows=$work/temporal_rows.csv  # 1 MB: kept in the build directory
rm -f "$rows"
for k in 16 32; do
  seqs=""
  for r in $(seq 1 "$reps"); do
    seqs+="sbn-progressive=$work/seq/sbn-progressive_$r.txt,fibonacci-rotated=$work/seq/fibonacci-rotated-${k}_$r.txt,"
    seqs+="sobol-owen=$work/seq/sobol-owen_$r.txt,random=$work/seq/random_$r.txt,"
  done
  "$study" --scene "$root/scenes/shadows.gltf" --env "$envs" --sequence "${seqs%,}" --sizes $k --frames 64 \
    --width "$res" --height "$res" --out "$rows"
done
python3 "$root/bench/temporal_report.py" "$rows" "$root/docs/progressive"
