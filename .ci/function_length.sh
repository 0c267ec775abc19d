#!/usr/bin/env bash
# Fails (exit 1) when a C/C++ function in src/ or baker/ is longer than 80 lines, counted by
# lizard from its first line to its closing brace, and names it. lizard is a PyPI package
# (Debian has none; pmccabe, which Debian has, misses functions in this tree): it is
# installed pinned into a venv outside the tree (python3-venv, .ci/setup.sh) rather than
# into the system Python with pip --break-system-packages. A lizard already on PATH is used
# as it is.
set -euo pipefail
cd "$(dirname "$0")/.."
MAX_LINES=${SBN_MAX_FUNCTION_LINES:-80}
if command -v lizard >/dev/null; then
  lizard=lizard
else
  venv=${SBN_CI_VENV:-$HOME/.cache/sbn-ci/venv}
  [ -x "$venv/bin/lizard" ] || { python3 -m venv "$venv" && "$venv/bin/pip" install -q lizard==1.26.1; }
  lizard=$venv/bin/lizard
fi
mapfile -t files < <(git ls-files 'src/*.cpp' 'src/*.h' 'src/*.c' 'baker/*.cpp' 'baker/*.h')
# -w: warnings only, one line per function over a threshold; -C 1000: complexity not judged.
# lizard exits non-zero when it warns, so its status is not the verdict; anything on its
# stderr (a crash, a file it cannot read) is.
errors=$(mktemp)
trap 'rm -f "$errors"' EXIT
report=$("$lizard" -L "$MAX_LINES" -C 1000 -w "${files[@]}" 2>"$errors" || true)
if [ -s "$errors" ]; then
  cat "$errors" >&2
  echo "function_length: lizard failed" >&2
  exit 1
fi
failed=0
while IFS= read -r line; do
  [ -z "$line" ] && continue
  # "FILE:LINE: warning: NAME has ... N length, ..."
  file=${line%%:*}
  name=$(sed -E 's/^[^ ]+ warning: (.*) has [0-9]+ NLOC.*/\1/' <<<"$line")
  length=$(sed -E 's/.* ([0-9]+) length.*/\1/' <<<"$line")
  echo "function_length: $file: $name is $length lines (at most $MAX_LINES)" >&2
  failed=1
done <<<"$report"
[ $failed = 0 ] || exit 1
echo "function_length: no function in src/ and baker/ over $MAX_LINES lines (${#files[@]} files)"
