#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (address + undefined sanitizers) and runs each
# for a short while: SECONDS per target (default 10; run longer by hand, e.g. 600).
# Objects are cached in WORK_DIR/obj and rebuilt when a source or a header it includes
# changes (the glTF target compiles tinygltf, ~30 s of CPU, so only the first run pays).
# Targets: the table loader, the --sizes parser, the glTF loader, the image readers (PNG,
# JPEG, EXR), manifest parse + verify.
# usage: run_fuzzers.sh SOURCE_DIR WORK_DIR [SECONDS] [TARGET]  (TARGET: run only that one)
set -euo pipefail
src=$1 work=$2 secs=${3:-10} only=${4:-}
mkdir -p "$work/obj"
flags=(-std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
inc=(-I"$src/src" -I"$src/baker" -I/usr/include/stb $(pkg-config --cflags OpenEXR))

# obj FILE.cpp: prints the cached object, compiling it if it or a dependency is newer.
obj() {
  local cpp=$1 o="$work/obj/$(echo "$1" | sed "s|^$src/||; s|/|_|g").o"
  local stale=0
  if [ ! -e "$o" ] || [ ! -e "$o.d" ] || [ "$0" -nt "$o" ]; then
    stale=1
  else
    for dep in $(sed -e 's/^[^:]*://' -e 's/\\$//' "$o.d"); do
      if [ "$dep" -nt "$o" ]; then stale=1; break; fi
    done
  fi
  [ $stale -eq 0 ] || clang++ "${flags[@]}" "${inc[@]}" -MMD -MF "$o.d" -c "$cpp" -o "$o" >&2
  echo "$o"
}
link() {  # link OUT SOURCES... [-- LIBS...]
  local out=$1; shift
  local objs=() libs=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do objs+=("$(obj "$1")"); shift; done
  [ $# -gt 0 ] && shift && libs=("$@")
  clang++ "${flags[@]}" "${objs[@]}" "${libs[@]}" -o "$out"
}
link "$work/fuzz_table_loader" "$src/tests/fuzz/fuzz_table_loader.cpp" "$src/src/tables/table_loader.cpp"
link "$work/fuzz_size_spec" "$src/tests/fuzz/fuzz_size_spec.cpp" "$src/baker/size_spec.cpp"
link "$work/fuzz_gltf" "$src/tests/fuzz/fuzz_gltf.cpp" "$src/tests/fuzz/tinygltf_impl.cpp" \
  "$src/src/render/gltf_reader.cpp" "$src/src/render/gltf_writer.cpp" "$src/src/render/gltf_files.cpp" \
  "$src/src/render/image_decode.cpp" "$src/src/render/scene.cpp" "$src/src/render/image.cpp" \
  "$src/src/util/atomic_file.cpp" "$src/src/util/json_guard.cpp" "$src/src/util/fault_point.cpp" \
  -- $(pkg-config --libs OpenEXR) -lpng -ljpeg

link "$work/fuzz_image" "$src/tests/fuzz/fuzz_image.cpp" "$src/src/render/image_decode.cpp" \
  "$src/src/render/image.cpp" "$src/src/util/atomic_file.cpp" -- $(pkg-config --libs OpenEXR) -lpng -ljpeg

link "$work/fuzz_manifest" "$src/tests/fuzz/fuzz_manifest.cpp" "$src/src/tables/manifest.cpp" \
  "$src/src/tables/table_loader.cpp" "$src/src/tables/table.cpp" "$src/src/tables/table_bin.cpp" \
  "$src/src/tables/table_header.cpp" "$src/src/tables/table_files.cpp" "$src/src/tables/table_hlsl.cpp" \
  "$src/src/tables/table_wgsl.cpp" "$src/src/tables/oct32.cpp" "$src/src/tables/sha256.cpp" \
  "$src/src/util/directory_lock.cpp" "$src/src/util/file_set_commit.cpp" "$src/src/util/fault_point.cpp" \
  "$src/src/util/atomic_file.cpp" "$src/src/util/hex.cpp" "$src/src/util/json_guard.cpp" -- -lcrypto

# Seed corpora: real tables (and damaged copies of one), typical size specs, and for glTF
# the committed regression set (tests/fuzz/gltf_corpus: part of the KhronosGroup
# glTF-Validator test files, and crafted files for the size and offset overflows found in the readers).
rm -rf "$work/corpus_tables" "$work/corpus_sizes" "$work/corpus_gltf" "$work/corpus_manifest" "$work/corpus_image" "$work/set"
mkdir -p "$work/corpus_tables" "$work/corpus_sizes" "$work/corpus_gltf" "$work/corpus_manifest" "$work/corpus_image" "$work/set"
cp "$src"/tables/sbn_0032.bin "$src"/tables/sbn_0064.bin "$work/corpus_tables/"
head -c 100 "$src/tables/sbn_0032.bin" >"$work/corpus_tables/truncated.bin"
i=0
for s in 32..4096 48,96,100..400:100 2 65536 4096..32 abc 0 32..64:0 1..8 7,7,7; do
  printf '%s' "$s" >"$work/corpus_sizes/seed$i"; i=$((i + 1))
done
cp "$src"/tests/fuzz/gltf_corpus/* "$work/corpus_gltf/"
rm -f "$work/corpus_gltf/README.md"
cp "$src"/tests/fuzz/image_corpus/* "$src/scenes/shadows_texture0.png" "$work/corpus_image/"
# The manifest target rewrites $work/set/manifest.json next to two real tables.
cp "$src"/tables/sbn_0032.* "$src"/tables/sbn_0064.* "$src"/tables/sbn_tables.h "$work/set/"
cp "$src/tables/manifest.json" "$work/corpus_manifest/committed.json"
python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); m["tables"]=[t for t in m["tables"] if t["n"] in (32, 64)]; print(json.dumps(m, indent=2))' \
  "$src/tables/manifest.json" >"$work/corpus_manifest/two_tables.json"
export SBN_FUZZ_TABLES="$work/set"
# libFuzzer exits non-zero on a crash, a sanitizer report, an abort() or a leak; then the
# report is printed, else the final statistics (executions per target).
export TMPDIR="$work"
rm -rf "$work"/sbn-fuzz-gltf-*
fuzz() {  # fuzz NAME ARGS...
  local name=$1; shift
  [ -z "$only" ] || [ "$only" = "$name" ] || return 0
  if ! "$work/$name" -max_total_time="$secs" -print_final_stats=1 -artifact_prefix="$work/" "$@" >"$work/$name.log" 2>&1; then
    echo "FAIL: $name (report in $work/$name.log):"; tail -60 "$work/$name.log"; exit 1
  fi
  echo "$name: $(grep -E 'stat::number_of_executed_units' "$work/$name.log" | tr -s ' '); last status:" \
    "$(grep -E '^#[0-9]+' "$work/$name.log" | tail -1 | tr -s ' ')"
}
fuzz fuzz_table_loader -max_len=4096 "$work/corpus_tables"
fuzz fuzz_size_spec -max_len=64 "$work/corpus_sizes"
# 256 KiB: room for 20,000 levels of nesting (40 KB) and data: URIs of whole images.
fuzz fuzz_gltf -max_len=262144 -rss_limit_mb=2048 -dict="$src/tests/fuzz/gltf.dict" "$work/corpus_gltf"
fuzz fuzz_image -max_len=65536 -rss_limit_mb=2048 -dict="$src/tests/fuzz/image.dict" "$work/corpus_image"
fuzz fuzz_manifest -max_len=65536 "$work/corpus_manifest"
