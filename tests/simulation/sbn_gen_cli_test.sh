#!/usr/bin/env bash
# sbn-gen's command line: outputs, byte-identical reruns, and a one-line error with
# exit code 2 for each kind of bad input.
set -u
gen=$1
source "$(dirname "$0")/../support/cli_check.sh"
check_error "--n" "$gen" --n 1 --out "$dir/p.txt"
check_error "out of range" "$gen" --n 1 --method fibonacci --out "$dir/p.txt"
check_error "qs" "$gen" --n 64 --qs -1 --out "$dir/p.txt"
check_error "unknown law" "$gen" --n 64 --law coulomb --out "$dir/p.txt"
check_error "cannot read" "$gen" --n 64 --init "$dir/missing.txt" --out "$dir/p.txt"
check_error "unknown option" "$gen" --n 64 --bogus --out "$dir/p.txt"
check_error "needs a value" "$gen" --n 64 --out
check_error "not a number" "$gen" --n 64 --dt fast --out "$dir/p.txt"
check_error "no Vulkan device" "$gen" --n 64 --device no-such-gpu --out "$dir/p.txt"
VK_DRIVER_FILES=/nonexistent/icd.json check_error "no Vulkan driver" "$gen" --n 64 --out "$dir/p.txt"
check_error "cannot write" "$gen" --n 64 --method fibonacci --out "$dir/no/such/dir/p.txt"
printf '1 0 0\n0 1\n' >"$dir/bad.txt"
check_error "expected 3 columns" "$gen" --n 2 --init "$dir/bad.txt" --out "$dir/p.txt"
printf '1 0 0\nnan 0 1\n' >"$dir/bad.txt"
check_error "non-finite" "$gen" --n 2 --init "$dir/bad.txt" --out "$dir/p.txt"
printf '1 0 0\n0 0 2\n' >"$dir/bad.txt"
check_error "not a unit vector" "$gen" --n 2 --init "$dir/bad.txt" --out "$dir/p.txt"
[ -e "$dir/p.txt" ] && { echo "FAIL: a failed run left $dir/p.txt"; fail=1; }

# Same seed, same device: the same bytes; the summary names N, law, stop reason, energy.
"$gen" --n 96 --seed 4 --out "$dir/a.txt" >"$dir/sa" || fail=1
"$gen" --n 96 --seed 4 --out "$dir/b.txt" >/dev/null || fail=1
cmp -s "$dir/a.txt" "$dir/b.txt" || { echo "FAIL: reruns differ"; fail=1; }
[ "$(wc -l <"$dir/a.txt")" -eq 96 ] || { echo "FAIL: expected 96 lines"; fail=1; }
for key in N=96 law=inverse-square stop= energy= iterations= device=; do
  grep -q "$key" "$dir/sa" || { echo "FAIL: summary lacks $key: $(cat "$dir/sa")"; fail=1; }
done
# A point file written by sbn-gen is a valid start.
"$gen" --n 96 --init "$dir/a.txt" --iterations 10 --out "$dir/c.txt" >/dev/null || { echo "FAIL: --init FILE"; fail=1; }
"$gen" --method fibonacci --n 64 --out - 2>"$dir/s" | head -1 | grep -q '^0.' || { echo "FAIL: --out -"; fail=1; }
grep -q "energy=4.0161" "$dir/s" || { echo "FAIL: fibonacci 64 energy: $(cat "$dir/s")"; fail=1; }
exit $fail
