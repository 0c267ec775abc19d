#!/usr/bin/env bash
# Redoes the paper's Figures 1 and 7 (Wong & Wong 2018): the shipped scene under the
# project's sky, lit with 32 and 64 directions of SBN, spherical Fibonacci, Hammersley and
# random (plus Sobol and LP), each compared with the reference (the environment quadrature,
# sbn-render --reference) by SSIM (on the tone-mapped luma) and RMSE (linear). Writes the tables between the render-report
# markers of docs/rendering.md and the side-by-side figures into docs/rendering/.
#
#   bash bench/render_report.sh            # after building (cmake ... && ninja -C build)
#
# Environment: BUILD (default build), RES (image side, default 256), SEEDS (global
# rotations per set and size, default 8), REF_CHECK (1: also render the check reference, 4x the
# directions and 4 x 4 sub-texels, to measure the reference's own error; about 4x the
# reference's time; default 0), WORK (scratch, default BUILD/render_report).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD:-$root/build}
res=${RES:-256}
seeds=${SEEDS:-8}
ref_check=${REF_CHECK:-0}
work=${WORK:-$build/render_report}
render=$build/src/sbn-render
compare=$build/src/sbn-compare
sky=$build/src/sbn-sky
scene=$root/scenes/shadows.gltf
doc=$root/docs/rendering.md
figs=$root/docs/rendering
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
for tool in "$render" "$compare" "$sky"; do
  [ -x "$tool" ] || { echo "render_report: $tool is missing; build first" >&2; exit 2; }
done
grep -q '<!-- render-report:begin -->' "$doc" || { echo "render_report: no markers in $doc" >&2; exit 2; }
mkdir -p "$work" "$figs"
start=$(date +%s)
env=$work/sky.exr
"$sky" --out "$env"  # the defaults: the same map the build writes to build/scenes/sky.exr
R=("$render" --scene "$scene" --env "$env" --width "$res" --height "$res")

echo "render_report: reference (environment quadrature, ${res}x${res})"
ref_line=$("${R[@]}" --reference --out "$work/ref")
echo "  $ref_line"
device=$(echo "$ref_line" | sed -n 's/.*camera [a-z ]*; \(.*\): [0-9.]* s in .*/\1/p')
ref_time=$(echo "$ref_line" | sed -n 's/.*: \([0-9.]*\) s in [0-9]* dispatch.*/\1/p')

# The renderer's speed: 256 x 256, 64 SBN directions, after one warm-up run.
"$render" --scene "$scene" --env "$env" --samples 64 --set sbn --out "$work/speed" >/dev/null
speed_line=$("$render" --scene "$scene" --env "$env" --samples 64 --set sbn --out "$work/speed")
speed=$(echo "$speed_line" | sed -n 's/.*: \([0-9.]*\) s in \([0-9]*\) dispatch(es), wall \([0-9.]*\) s.*/device \1 s, wall \3 s/p')
rays=$(echo "$speed_line" | sed -n 's/.* \([0-9]*\) visibility rays.*/\1/p')
echo "render_report: 256x256, 64 directions: $speed, $rays visibility rays"

cmp() {  # image -> "ssim rmse"
  "$compare" "$1" "$work/ref.exr" | awk '{print $2, $4}'
}

sets_main="sbn fibonacci hammersley random"
sets_all="sbn fibonacci hammersley random sobol lp"
declare -A fixed pixel global_ssim global_rmse
for n in 32 64; do
  for s in $sets_all; do
    "${R[@]}" --set "$s" --samples "$n" --out "$work/${s}_$n" >/dev/null
    fixed[$s,$n]=$(cmp "$work/${s}_$n.exr")
  done
  for s in $sets_main; do
    "${R[@]}" --set "$s" --samples "$n" --rotate --seed 1 --out "$work/${s}_${n}_pixel" >/dev/null
    pixel[$s,$n]=$(cmp "$work/${s}_${n}_pixel.exr")
    vals=""
    for seed in $(seq 1 "$seeds"); do
      "${R[@]}" --set "$s" --samples "$n" --global-rotation --seed "$seed" --out "$work/g" >/dev/null
      vals="$vals $(cmp "$work/g.exr")"
    done
    global_ssim[$s,$n]=$(echo $vals | awk '{n = 0; s = 0; lo = 9; hi = -9; for (i = 1; i <= NF; i += 2) { n++; s += $i;
      if ($i < lo) lo = $i; if ($i > hi) hi = $i } printf "%.4f (%.4f-%.4f)", s / n, lo, hi}')
    global_rmse[$s,$n]=$(echo $vals | awk '{n = 0; s = 0; for (i = 2; i <= NF; i += 2) { n++; s += $i } printf "%.4f", s / n}')
  done
  echo "render_report: N=$n done ($(( $(date +%s) - start )) s)"
done

ref_note=""
if [ "$ref_check" = 1 ]; then
  # A finer quadrature: how far the reference itself is from the integral.
  "${R[@]}" --reference --reference-directions 65536 --reference-subsamples 4 --out "$work/ref_check" >/dev/null
  ref_note=$(cmp "$work/ref_check.exr")
fi

name() {
  case $1 in
    sbn) echo "SBN (tables/)" ;; fibonacci) echo "spherical Fibonacci" ;; hammersley) echo "Hammersley" ;;
    random) echo "random (seed 1)" ;; sobol) echo "Sobol" ;; lp) echo "LP" ;;
  esac
}
fmt() { echo "$1" | awk '{printf "%.4f | %.4f", $1, $2}'; }

# Figures, left to right: spherical Fibonacci, SBN, Hammersley, random, reference. Crops of
# the middle of the frame keep the PNGs small (the noisy per-pixel ones compress worst).
crop=$(( res * 40 / 256 )),$(( res * 60 / 256 )),$(( res * 176 / 256 )),$(( res * 160 / 256 ))
small=$(( res * 72 / 256 )),$(( res * 84 / 256 )),$(( res * 112 / 256 )),$(( res * 96 / 256 ))
for n in 32 64; do
  "$compare" --montage "$figs/fixed_n$n.png" --crop "$crop" "$work/fibonacci_$n.exr" "$work/sbn_$n.exr" \
    "$work/hammersley_$n.exr" "$work/random_$n.exr" "$work/ref.exr"
done
"$compare" --montage "$figs/rotated_n64.png" --crop "$small" "$work/fibonacci_64_pixel.exr" \
  "$work/sbn_64_pixel.exr" "$work/hammersley_64_pixel.exr" "$work/random_64_pixel.exr" "$work/ref.exr"
"$compare" --montage "$figs/reference.png" "$work/ref.exr"

elapsed=$(( $(date +%s) - start ))
table=$work/table.md
{
  echo "Written by \`bash bench/render_report.sh\` (RES=$res, SEEDS=$seeds): ${res}x${res} pixels, scene"
  echo "\`scenes/shadows.gltf\`, environment \`sbn-sky\` defaults, reference \`sbn-render --reference\`"
  echo "(16384-direction environment quadrature, ${ref_time} s). Device: $device. Whole report: ${elapsed} s."
  echo
  echo "**The paper's setup** (each set as stored, the same directions for every pixel):"
  echo
  echo "| set | SSIM, 32 | RMSE, 32 | SSIM, 64 | RMSE, 64 |"
  echo "|---|---|---|---|---|"
  for s in $sets_all; do
    echo "| $(name $s) | $(fmt "${fixed[$s,32]}") | $(fmt "${fixed[$s,64]}") |"
  done
  echo
  echo "**Over $seeds random orientations** of each set (one rotation per image, seeds 1..$seeds;"
  echo "SSIM mean (min-max), RMSE mean):"
  echo
  echo "| set | SSIM, 32 | RMSE, 32 | SSIM, 64 | RMSE, 64 |"
  echo "|---|---|---|---|---|"
  for s in $sets_main; do
    echo "| $(name $s) | ${global_ssim[$s,32]} | ${global_rmse[$s,32]} | ${global_ssim[$s,64]} | ${global_rmse[$s,64]} |"
  done
  echo
  echo "**Rotated per pixel** (\`--rotate --seed 1\`: a randomised QMC rule, noise instead of structure):"
  echo
  echo "| set | SSIM, 32 | RMSE, 32 | SSIM, 64 | RMSE, 64 |"
  echo "|---|---|---|---|---|"
  for s in $sets_main; do
    echo "| $(name $s) | $(fmt "${pixel[$s,32]}") | $(fmt "${pixel[$s,64]}") |"
  done
  echo
  if [ -n "$ref_note" ]; then
    echo "The reference against the check reference (65536 directions, 4 x 4 sub-texels):"
    echo "SSIM $(echo $ref_note | awk '{printf "%.4f, RMSE %.4f", $1, $2}')."
    echo
  fi
  echo "Speed: 256x256, 64 SBN directions, the shipped scene: $speed ($rays visibility rays)."
} >"$table"

awk -v f="$table" '
  BEGIN { while ((getline line < f) > 0) t = t line "\n" }
  /<!-- render-report:begin -->/ { print; printf "%s", t; skip = 1; next }
  /<!-- render-report:end -->/ { skip = 0 }
  !skip { print }' "$doc" >"$doc.tmp"
mv "$doc.tmp" "$doc"
cat "$table"
echo "render_report: wrote $doc and $figs/*.png in ${elapsed} s"
