#!/usr/bin/env bash
# Size of a C++ program that includes sbn_tables.h in 3 translation units (docs/library.md):
# shows whether each unit carries its own copy of the table data.
#   bash bench/header_size.sh TABLES_DIR [CXX]
# Two programs: "use" (each unit looks a table up by N through sbn_tables_list, -O2) and
# "include" (the units only include the header, -O0). Prints the ELF sizes (size -A:
# .rodata and the file) of each.
set -euo pipefail
dir=$(cd "$1" && pwd) cxx=${2:-c++}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for u in a b c; do
  cat >"$work/use_$u.cpp" <<SRC
#include "sbn_tables.h"
float unit_$u(unsigned n) {
  for (const sbn_table_entry& e : sbn_tables_list)
    if (e.n == n) return e.xyz[0];
  return 0.0f;
}
SRC
  printf '#include "sbn_tables.h"\nint unit_%s() { return SBN_TABLES_COUNT; }\n' "$u" >"$work/include_$u.cpp"
done
cat >"$work/use_main.cpp" <<'SRC'
#include <cstdio>
float unit_a(unsigned), unit_b(unsigned), unit_c(unsigned);
int main(int argc, char**) { std::printf("%g\n", unit_a(32u * argc) + unit_b(64u * argc) + unit_c(128u * argc)); }
SRC
cat >"$work/include_main.cpp" <<'SRC'
int unit_a(), unit_b(), unit_c();
int main() { return unit_a() + unit_b() + unit_c() == 0; }
SRC
report() {  # name flags
  "$cxx" -std=c++17 $2 -I"$dir" -o "$work/$1" "$work/$1"_{a,b,c,main}.cpp
  rodata=$(size -A "$work/$1" | awk '$1 == ".rodata" { print $2 }')
  printf '%-8s %-4s .rodata %8s bytes, file %8s bytes\n' "$1" "$2" "$rodata" "$(stat -c %s "$work/$1")"
}
echo "tables: $dir ($(grep -c '^#include' "$dir/sbn_tables.h") headers), compiler: $("$cxx" --version | head -1)"
report use -O2
report include -O0
