#!/usr/bin/env bash
# sbn-eval's command line: known values for the octahedron, JSON and extras, and a one-line
# error with exit code 2 for each kind of bad input.
set -u
ev=$1
source "$(dirname "$0")/../support/cli_check.sh"
printf '1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n' >"$dir/octa.txt"

"$ev" --help >"$dir/help" 2>&1; check "--help exits 0" test $? -eq 0
check "--help shows usage" grep -q "usage: sbn-eval" "$dir/help"

"$ev" "$dir/octa.txt" >"$dir/text" 2>"$dir/err"; check "text run exits 0" test $? -eq 0
check "text names the file" grep -q "octa.txt" "$dir/text"
check "text separation pi/2" grep -q "separation        1.570796e+00" "$dir/text"
check "text covering acos(1/sqrt3)" grep -q "covering radius   9.553166e-01" "$dir/text"
check "text integration table" grep -q "polynomial" "$dir/text"

"$ev" --json --spectrum 3 --pcf 3 --pcf-max 3.141592653589793 "$dir/octa.txt" "$dir/octa.txt" >"$dir/json"
check "json run exits 0" test $? -eq 0
check "json separation" grep -q '"separation": 1.57079632679489' "$dir/json"
check "json covering exact" grep -q '"covering_exact": true' "$dir/json"
check "json two files" test "$(grep -c '"file"' "$dir/json")" -eq 2
check "json spectrum" grep -q '"spectrum"' "$dir/json"
check "json pcf" grep -q '"pcf"' "$dir/json"
check "json integration" grep -q '"tanh_step"' "$dir/json"
if command -v python3 >/dev/null; then  # a real parser where one is available
  check "json parses" python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert len(d)==2 and d[0]['pcf']['pairs']==[0,12,3]" "$dir/json"
fi

# Thread count must not change a single digit.
awk 'BEGIN { for (i = 0; i < 700; i++) { z = 1 - (2 * i + 1) / 700; r = sqrt(1 - z * z); f = i * 2.39996322972865332;
             printf "%.9f %.9f %.9f\n", r * cos(f), r * sin(f), z } }' >"$dir/spiral.txt"
OMP_NUM_THREADS=1 "$ev" --json --spectrum 8 --pcf 8 "$dir/spiral.txt" >"$dir/one.json"
OMP_NUM_THREADS=2 "$ev" --json --spectrum 8 --pcf 8 "$dir/spiral.txt" >"$dir/two.json"
check "same output with 1 and 2 threads" cmp -s "$dir/one.json" "$dir/two.json"
"$ev" '{"x":1}' "$dir/spiral.txt" >/dev/null 2>&1; check "odd file name is just unreadable" test $? -eq 2

check_error "no point files" "$ev" --json
check_error "cannot read point file" "$ev" "$dir/missing.txt"
check_error "unknown option --bogus" "$ev" --bogus "$dir/octa.txt"
check_error "needs a value" "$ev" "$dir/octa.txt" --pcf
check_error "not a non-negative integer" "$ev" --spectrum x "$dir/octa.txt"
check_error "out of range" "$ev" --pcf 0 "$dir/octa.txt"
check_error "out of range" "$ev" --pcf-max 4 "$dir/octa.txt"
check_error "out of range" "$ev" --caps 0 "$dir/octa.txt"
printf '1 0 0\n0 1\n' >"$dir/bad.txt"
check_error "expected 3 columns" "$ev" "$dir/octa.txt" "$dir/bad.txt"
printf '1 0 0\n0 0 2\n' >"$dir/bad.txt"
check_error "not a unit vector" "$ev" "$dir/bad.txt"
printf '# only a comment\n' >"$dir/bad.txt"
check_error "holds no points" "$ev" "$dir/bad.txt"
exit $fail
