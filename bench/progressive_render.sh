#!/usr/bin/env bash
# Render error against the sample count K for the progressive table (the first K of its 4096
# points, any K) beside the standalone SBN tables and the peers at the sizes they are built
# for: sbn-render-study's environment-quadrature reference, 64 x 64 pixels, one random
# rotation per image (8 rotations) and per pixel. Writes docs/progressive/render.csv (mean
# RMSE per set, K and map) and docs/progressive/render_rows.csv (every image).
#
# The build needs the sizes: cmake -S . -B build-study -DSBN_RENDER_SIZES="16;32;64;128;256"
# Inputs as in bench/render_study.sh (blender-data's camera-captured forest HDRI, via apt-get
# download; the procedural sky of sbn-sky).
# Usage: BUILD=build-study bash bench/progressive_render.sh   (about 10 minutes on lavapipe)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build-study}
work=${WORK:-$build/render_study}
study=$build/bench/sbn-render-study
sky=$build/src/sbn-sky
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
for tool in "$study" "$sky"; do [ -x "$tool" ] || { echo "progressive_render: $tool is missing; build first" >&2; exit 2; }; done
mkdir -p "$work/debs" "$root/docs/progressive"
if [ ! -d "$work/pkg/blender-data" ]; then
  (cd "$work/debs" && apt-get download blender-data)
  mkdir -p "$work/pkg/blender-data.tmp"
  dpkg-deb -x "$work/debs/$(cd "$work/debs" && ls blender-data_*.deb | head -1)" "$work/pkg/blender-data.tmp"
  mv "$work/pkg/blender-data.tmp" "$work/pkg/blender-data"
fi
[ -f "$work/sky12.exr" ] || "$sky" --out "$work/sky12.exr"
envs="$work/sky12.exr,$work/pkg/blender-data/usr/share/blender/datafiles/studiolights/world/forest.exr"
rows=$work/progressive_rows.csv
rm -f "$rows"
common=(--scene "$root/scenes/shadows.gltf" --env "$envs" --out "$rows" --width 64 --height 64 --rotations 8
        --reference-directions 8192)
nice -n 10 "$study" "${common[@]}" --sets sbn-progressive --sizes 16,24,32,48,64,96,128,192,256
nice -n 10 "$study" "${common[@]}" --sets sbn,fibonacci,sobol,random --sizes 16,32,64,128,256
cp "$rows" "$root/docs/progressive/render_rows.csv"
python3 - "$rows" "$root/docs/progressive/render.csv" <<'PY'
import csv, sys, statistics
from collections import defaultdict
rows = list(csv.DictReader(open(sys.argv[1])))
by = defaultdict(list)
for r in rows:
    if r["regime"] in ("global", "pixel", "stored"):
        by[(r["env"], r["regime"], r["set"], int(r["n"]))].append(float(r["rmse"]))
with open(sys.argv[2], "w") as f:
    f.write("env,regime,set,k,images,mean_rmse,median_rmse\n")
    for (env, regime, s, k), v in sorted(by.items()):
        f.write(f"{env},{regime},{s},{k},{len(v)},{statistics.mean(v):.6g},{statistics.median(v):.6g}\n")
print("wrote", sys.argv[2])
PY
