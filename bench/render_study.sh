#!/usr/bin/env bash
# The rendering statistics in one command: scenes x environments x point sets x
# N x random rotations, each image against the environment-quadrature reference, then the
# report (bench/render_study_report.py) into docs/rendering-study.md and docs/rendering-study/.
#
#   bash bench/render_study.sh                 # the full grid (hours on a 2-core lavapipe)
#   GRID=reduced bash bench/render_study.sh    # docs/rendering-study.md's grid (about an hour)
#
# Light and models that nobody here made come from Debian packages, fetched with
# `apt-get download` into WORK (nothing is installed): blender-data's CC0 world HDRIs
# (camera-captured, Poly Haven / HDRI Haven, usr/share/blender/datafiles/studiolights/world)
# and assimp-testmodels' copies of the Khronos glTF sample models 2CylinderEngine and
# ClearCoatTest. The procedural sky is made by sbn-sky with a 12-degree sun and with the real
# sun's 0.27 degrees (2048 x 1024, so the disc covers a few texels).
#
# The build needs every size: cmake -S . -B build -DSBN_RENDER_SIZES="16;32;64;128;256".
# Environment: BUILD (build), WORK (BUILD/render_study), GRID (full | reduced), RES (image side;
# 64), ROTATIONS (16), SIZES (16,32,64,128,256), SETS (all six), REFERENCE_DIRECTIONS (16384;
# 8192 for the reduced grid), SCENES and ENVS (space-separated paths: every scene under every
# map, replacing the grid), KEEP=1 keeps the CSV of an earlier run and only reports.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
work=${WORK:-$build/render_study}
grid=${GRID:-full}
res=${RES:-64}
rotations=${ROTATIONS:-16}
sizes=${SIZES:-16,32,64,128,256}
# SETS: default sbn and every rendered set of src/sets/named_sets.def (sbn-render-study's own default).
sets=${SETS:-}
refdirs=${REFERENCE_DIRECTIONS:-$([ "$grid" = reduced ] && echo 8192 || echo 16384)}
study=$build/bench/sbn-render-study
sky=$build/src/sbn-sky
render=$build/src/sbn-render
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
for tool in "$study" "$sky" "$render"; do
  [ -x "$tool" ] || { echo "render_study: $tool is missing; build first" >&2; exit 2; }
done
for n in ${sizes//,/ }; do
  "$render" --list-tables | grep -qE "^[a-z0-9_]+ +sbn +N=$n " ||
    { echo "render_study: no SBN table with $n directions in this build; configure with" \
        "-DSBN_RENDER_SIZES=\"${sizes//,/;}\"" >&2; exit 2; }
done
mkdir -p "$work/debs"
start=$(date +%s)

# ---- inputs ----
fetch() {  # package -> extracted into work/pkg/<package>
  local pkg=$1
  [ -d "$work/pkg/$pkg" ] && return
  (cd "$work/debs" && ls ${pkg}_*.deb >/dev/null 2>&1 || apt-get download "$pkg")
  mkdir -p "$work/pkg/$pkg.tmp"
  dpkg-deb -x "$work/debs/$(cd "$work/debs" && ls ${pkg}_*.deb | head -1)" "$work/pkg/$pkg.tmp"
  mv "$work/pkg/$pkg.tmp" "$work/pkg/$pkg"
}
fetch blender-data
fetch assimp-testmodels
hdri=$work/pkg/blender-data/usr/share/blender/datafiles/studiolights/world
models=$work/pkg/assimp-testmodels/usr/share/assimp/models/glTF2
[ -f "$work/sky12.exr" ] || "$sky" --out "$work/sky12.exr"
[ -f "$work/sky027.exr" ] || "$sky" --width 2048 --height 1024 --sun-radius 0.27 --float --out "$work/sky027.exr"  # half overflows

shadows=$root/scenes/shadows.gltf
engine=$models/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
clearcoat=$models/ClearCoat-glTF/ClearCoatTest.gltf
envs_full="$work/sky12.exr,$work/sky027.exr,$hdri/forest.exr,$hdri/city.exr,$hdri/courtyard.exr,$hdri/sunrise.exr"
envs_five="$work/sky12.exr,$work/sky027.exr,$hdri/forest.exr,$hdri/city.exr,$hdri/courtyard.exr"
# Jobs "scene|env,env,...": every scene under every map, or the reduced grid that was run
# for docs/rendering-study.md (the 110k-triangle engine under three maps only).
if [ "$grid" = reduced ]; then
  jobs="$shadows|$envs_five $clearcoat|$envs_five $engine|$work/sky12.exr,$hdri/forest.exr,$work/sky027.exr"
else
  jobs="$shadows|$envs_full $engine|$envs_full $clearcoat|$envs_full"
fi
if [ -n "${SCENES:-}" ]; then  # SCENES and ENVS (space-separated) replace the lists
  jobs=""
  for scene in $SCENES; do jobs="$jobs $scene|$(echo ${ENVS:-${envs_full//,/ }} | tr ' ' ',')"; done
fi

# ---- the images ----
csv=$work/results.csv
if [ "${KEEP:-0}" != 1 ]; then
  rm -f "$csv"
  for job in $jobs; do
    scene=${job%%|*}
    echo "render_study: $(basename "$scene") ($(( $(date +%s) - start )) s)"
    nice -n 10 "$study" --scene "$scene" --env "${job#*|}" --out "$csv" --width "$res" --height "$res" \
      --rotations "$rotations" --sizes "$sizes" ${sets:+--sets "$sets"} --reference-directions "$refdirs"
  done
fi
elapsed=$(( $(date +%s) - start ))
device=$("$render" --list-devices 2>/dev/null | head -1 || true)
if [ "${KEEP:-0}" = 1 ]; then
  note="Report remade from the CSV of an earlier run ($csv); the grid is what that run had."
else
  note="Grid: $grid ($res x $res pixels, reference $refdirs directions), made by \`GRID=$grid bash bench/render_study.sh\` in ${elapsed} s on ${device:-the default device}."
fi
python3 "$root/bench/render_study_report.py" "$csv" "$root/docs/rendering-study.md" "$root/docs/rendering-study" "$note" >/dev/null
echo "render_study: wrote docs/rendering-study.md and docs/rendering-study/*.svg (${elapsed} s)"
