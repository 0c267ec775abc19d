#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (address + undefined sanitizers) and runs each
# for a short while: SECONDS per target (default 10; run longer by hand, e.g. 600).
# usage: run_fuzzers.sh SOURCE_DIR WORK_DIR [SECONDS]
set -euo pipefail
src=$1 work=$2 secs=${3:-10}
mkdir -p "$work"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
clang++ "${flags[@]}" -I"$src/src" "$src/tests/fuzz/fuzz_table_loader.cpp" "$src/src/tables/table_loader.cpp" \
  -o "$work/fuzz_table_loader"
clang++ "${flags[@]}" -I"$src/baker" "$src/tests/fuzz/fuzz_size_spec.cpp" "$src/baker/size_spec.cpp" \
  -o "$work/fuzz_size_spec"

# Seed corpora: real tables (and damaged copies of one) and typical size specs.
mkdir -p "$work/corpus_tables" "$work/corpus_sizes"
cp "$src"/tables/sbn_0032.bin "$src"/tables/sbn_0064.bin "$work/corpus_tables/"
head -c 100 "$src/tables/sbn_0032.bin" >"$work/corpus_tables/truncated.bin"
i=0
for s in 32..4096 48,96,100..400:100 2 65536 4096..32 abc 0 32..64:0 1..8 7,7,7; do
  printf '%s' "$s" >"$work/corpus_sizes/seed$i"; i=$((i + 1))
done
# libFuzzer exits non-zero on a crash, a sanitizer report or an abort().
"$work/fuzz_table_loader" -max_total_time="$secs" -max_len=4096 -print_final_stats=1 "$work/corpus_tables" 2>&1 | tail -3
"$work/fuzz_size_spec" -max_total_time="$secs" -max_len=64 -print_final_stats=1 "$work/corpus_sizes" 2>&1 | tail -3
