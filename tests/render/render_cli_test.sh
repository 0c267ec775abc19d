#!/usr/bin/env bash
# sbn-render, sbn-compare and sbn-sky on the command line: a small render, SSIM of an image
# against itself, and a one-line error with exit code 2 for each kind of bad input.
set -u
render=$1 compare=$2 sky=$3 scenes=$4
source "$(dirname "$0")/../support/cli_check.sh"

"$sky" --width 64 --height 32 --out "$dir/sky.exr"; check "sbn-sky exits 0" test $? -eq 0
"$sky" --width 64 --height 32 --out "$dir/sky2.exr"
check "sbn-sky is deterministic" cmp -s "$dir/sky.exr" "$dir/sky2.exr"

"$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --samples 32 --set fibonacci --width 24 --height 20 \
  --out "$dir/a" >"$dir/out" 2>"$dir/err"
check "sbn-render exits 0 ($(cat "$dir/err"))" test $? -eq 0
check "sbn-render writes the EXR" test -s "$dir/a.exr"
check "sbn-render writes the PNG" test -s "$dir/a.png"
check "sbn-render prints one line" test "$(wc -l <"$dir/out")" -eq 1
check "summary names the table" grep -q "fibonacci_0032 (const array, N=32) 24x20" "$dir/out"
check "summary names the specialisation" grep -q "front-face occlusion on, textures on" "$dir/out"
check "PNG signature" test "$(head -c 4 "$dir/a.png" | tail -c 3)" = "PNG"

"$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --reference --reference-directions 512 --width 16 \
  --height 12 --out "$dir/ref" >"$dir/out" 2>"$dir/err"
check "sbn-render --reference exits 0 ($(cat "$dir/err"))" test $? -eq 0
check "--reference is the environment quadrature" grep -q "reference (quadrature 2x2 sub-texels" "$dir/out"
check "--reference writes both files" test -s "$dir/ref.exr" -a -s "$dir/ref.png"

"$compare" "$dir/a.exr" "$dir/a.exr" >"$dir/cmp"; check "sbn-compare exits 0" test $? -eq 0
check "SSIM of an image with itself is 1, RMSE 0" grep -qx "ssim 1.000000 rmse 0" "$dir/cmp"
"$compare" --montage "$dir/m.png" "$dir/a.exr" "$dir/a.exr"; check "montage" test -s "$dir/m.png"

# Bad input: a one-line error and exit code 2, before any device work.
check_error "cannot open file" "$render" --scene "$dir/none.gltf" --env "$dir/sky.exr" --out "$dir/x"
echo "not an exr" >"$dir/bad.exr"
check_error "not an OpenEXR file" "$render" --scene "$scenes/shadows.gltf" --env "$dir/bad.exr" --out "$dir/x"
head -c 100 "$dir/sky.exr" >"$dir/cut.exr"
check_error "cannot read OpenEXR file" "$render" --scene "$scenes/shadows.gltf" --env "$dir/cut.exr" --out "$dir/x"
check_error "cannot open file" "$render" --scene "$scenes/shadows.gltf" --env "$dir/none.exr" --out "$dir/x"
echo "{ broken" >"$dir/bad.gltf"
check_error "not a readable glTF file" "$render" --scene "$dir/bad.gltf" --env "$dir/sky.exr" --out "$dir/x"
check_error "unknown point set" "$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --set nope --out "$dir/x"
check_error "no sbn table with 33" "$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --samples 33 --out "$dir/x"
check_error "is required" "$render" --scene "$scenes/shadows.gltf" --out "$dir/x"
check_error "unknown option" "$render" --bogus
check_error "cannot be rotated" "$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --reference --rotate --out "$dir/x"
check_error "need --reference" "$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --reference-directions 9 --out "$dir/x"
check_error "drop --samples" "$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --reference --samples 32 --out "$dir/x"
check_error "cannot write" "$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --width 16 --height 16 --out "$dir/no/such/dir/x"
check "no output left by failed runs" test ! -e "$dir/x.exr"
# Outputs are checked before rendering (a 256 x 256 reference takes about a minute): a prefix
# naming no file, a missing directory, a PNG target that is a directory. Nothing is left.
mkdir -p "$dir/outs/y.png"
check_error "names no file" "$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --reference --out ""
check_error "names no file" "$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --reference --out "$dir/outs/"
check_error "it is a directory" "$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --out "$dir/outs/y"
start=$(date +%s)
check_error "cannot write" "$render" --scene "$scenes/shadows.gltf" --env "$dir/sky.exr" --reference \
  --width 2048 --height 2048 --out "$dir/no/such/dir/x"
check "an unwritable --out fails before the render" test $(( $(date +%s) - start )) -lt 10
check "nothing left in the output directory" test "$(find "$dir/outs" -type f | wc -l)" -eq 0
check "no hidden outputs" test ! -e "$dir/outs/.exr" -a ! -e "$dir/outs/.png" -a ! -e ".exr"

check_error "cannot open file" "$compare" "$dir/a.exr" "$dir/none.exr"
check_error "not an OpenEXR file" "$compare" "$dir/a.exr" "$dir/bad.exr"
check_error "differ in size" "$compare" "$dir/a.exr" "$dir/sky.exr"
check_error "needs two images" "$compare" "$dir/a.exr"
check_error "out of range" "$sky" --sun-radius 90 --out "$dir/s.exr"
check_error "is required" "$sky"
check_error "add --float" "$sky" --width 2048 --height 1024 --sun-radius 0.27 --out "$dir/s.exr"
check "no half-float sky with an infinite sun" test ! -e "$dir/s.exr"
check_error "covers no texel" "$sky" --width 256 --height 128 --sun-radius 0.27 --out "$dir/s.exr"

exit $fail
