#!/usr/bin/env bash
# Fails (exit 1) when a C/C++ file the committed .clang-format covers (see its header: not
# tables/, not shaders/) differs from clang-format's output, and lists the lines. The tree
# is formatted with clang-format 14 (Debian 12); other major versions break some lines
# differently, so with another version the check says so and runs clang-format-14 if present.
# Fix drift with:
#   git ls-files '*.cpp' '*.h' '*.c' ':!:tables/' ':!:shaders/' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "$0")/.."
tool=clang-format
version=$($tool --version | sed -E 's/.*version ([0-9]+).*/\1/')
if [ "$version" != 14 ]; then
  if command -v clang-format-14 >/dev/null; then
    tool=clang-format-14
  else
    echo "format_check: clang-format $version is not the 14 the tree is formatted with; checking with it anyway" >&2
  fi
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.c' ':!:tables/' ':!:shaders/')
if ! "$tool" --dry-run -Werror "${files[@]}"; then
  echo "format_check: formatting differs from .clang-format (fix: see the top of .ci/format_check.sh)" >&2
  exit 1
fi
echo "format_check: ${#files[@]} files match .clang-format"
