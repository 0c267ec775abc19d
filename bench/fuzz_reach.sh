#!/usr/bin/env bash
# How far the table-loader fuzzer's inputs get, with and without the custom mutator that
# repairs sizes and checksums: a histogram of the loader's verdicts over RUNS executions.
# usage: bash bench/fuzz_reach.sh [RUNS]   (default 200000; needs clang + libclang-rt-14-dev)
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd) runs=${1:-200000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I"$src/src")
for variant in repair no_repair; do
  extra=(-DSBN_FUZZ_COUNT)
  [ $variant = no_repair ] && extra+=(-DSBN_FUZZ_NO_REPAIR)
  clang++ "${flags[@]}" "${extra[@]}" "$src/tests/fuzz/fuzz_table_loader.cpp" "$src/src/tables/table_loader.cpp" \
    -o "$work/$variant"
  mkdir -p "$work/corpus_$variant"
  cp "$src"/tables/sbn_0032.bin "$src"/tables/sbn_0064.bin "$work/corpus_$variant/"
  echo "== $variant, $runs runs, seed 1"
  "$work/$variant" -runs="$runs" -seed=1 -max_len=4096 "$work/corpus_$variant" 2>&1 | grep '^reach:' | sort -k3 -n -r
done
