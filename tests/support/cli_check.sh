# The command-line tests' harness, sourced by tests/*/*_cli_test.sh: a scratch directory
# $dir removed on exit, a failure flag $fail, and two checks. End the test with `exit $fail`.
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0

# check DESCRIPTION COMMAND...: COMMAND succeeds.
check() {
  local what=$1; shift
  if ! "$@"; then echo "FAIL: $what"; fail=1; fi
}

# check_error TEXT COMMAND...: COMMAND rejects its input the project's way: exit code 2,
# nothing on stdout, and exactly one stderr line that starts with the tool's name
# ("sbn-gen: ...") and contains TEXT.
check_error() {
  local want=$1; shift
  local tool; tool=$(basename "$1")
  "$@" >"$dir/out" 2>"$dir/err"; local rc=$?
  if [ $rc -ne 2 ] || ! grep -q -- "$want" "$dir/err" || [ "$(wc -l <"$dir/err")" -ne 1 ] ||
     ! grep -q "^$tool: " "$dir/err" || [ -s "$dir/out" ]; then
    echo "FAIL: $* -> rc=$rc, stderr: $(cat "$dir/err")"; fail=1
  fi
}

# say MESSAGE: report a failed expectation and carry on.
say() { echo "FAIL: $*"; fail=1; }
