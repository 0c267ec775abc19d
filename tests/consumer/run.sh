#!/usr/bin/env bash
# Builds tests/consumer/project against sbn the way an outside renderer would, then runs
# its checks (C program, C++ program, GLSL shader on the Vulkan device vs the .bin files).
# usage: run.sh MODE SBN_SOURCE_DIR WORK_DIR
#   MODE: find_package (install sbn into WORK_DIR/prefix first), add_subdirectory,
#         fetchcontent (from a tarball of the source tree), pkg-config (install, then plain
#         cc/c++/glslangValidator with `pkg-config sbn`, no CMake in the consumer).
set -euo pipefail
mode=$1 src=$(cd "$2" && pwd) work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake_quiet=(-G Ninja -DCMAKE_BUILD_TYPE=Release -Wno-dev)

install_sbn() {
  # As a packager builds the library: sbn is top level here, so SBN_BUILD_TOOLS=OFF (which
  # turns render, bench and tests off too) leaves only the tables and the loader.
  cmake -S "$src" -B "$work/sbn-build" "${cmake_quiet[@]}" -DSBN_BUILD_TOOLS=OFF \
    -DCMAKE_INSTALL_PREFIX="$work/prefix" >"$work/sbn-configure.log"
  if grep -q "sbn-gen\|sbn_simulation" "$work/sbn-build/build.ninja"; then
    echo "run.sh: SBN_BUILD_TOOLS=OFF still configured tools" >&2
    exit 1
  fi
  cmake --build "$work/sbn-build" >"$work/sbn-build.log"
  cmake --install "$work/sbn-build" >"$work/sbn-install.log"
}

run_checks() {  # BIN_DIR DATA_DIR
  "$1/check_c" "$2"
  "$1/check_cpp" "$2"
  "$1/run_shader" "$2"
}

consumer() {  # extra cmake arguments
  cmake -S "$here/project" -B "$work/consumer" "${cmake_quiet[@]}" "$@" >"$work/consumer-configure.log" ||
    { cat "$work/consumer-configure.log"; exit 1; }
  cmake --build "$work/consumer" >"$work/consumer-build.log" || { cat "$work/consumer-build.log"; exit 1; }
  run_checks "$work/consumer" "$(cat "$work/consumer/data_dir.txt")"
}

case "$mode" in
  find_package)
    install_sbn
    consumer -DSBN_CONSUMER_MODE=find_package -DCMAKE_PREFIX_PATH="$work/prefix"
    ;;
  add_subdirectory)
    consumer -DSBN_CONSUMER_MODE=add_subdirectory -DSBN_SOURCE_DIR="$src"
    ;;
  fetchcontent)
    # The tree as a release tarball would hold it: no .git, no build directories.
    tar -C "$src" --exclude=./.git --exclude='./build*' -czf "$work/sbn-src.tar.gz" .
    consumer -DSBN_CONSUMER_MODE=fetchcontent -DSBN_FETCH_URL="$work/sbn-src.tar.gz"
    ;;
  pkg-config)
    install_sbn
    export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
    [ -d "$work/prefix/lib/pkgconfig" ] || export PKG_CONFIG_PATH=$(dirname "$(find "$work/prefix" -name sbn.pc)")
    bin=$work/pc && mkdir -p "$bin"
    p=$here/project
    # shellcheck disable=SC2046  # pkg-config output is meant to be word-split
    "${CC:-cc}" -std=c99 -Wall -Wextra -Wpedantic -Werror $(pkg-config --cflags sbn) -o "$bin/check_c" "$p/check_c.c" \
      $(pkg-config --libs --static sbn)
    # shellcheck disable=SC2046
    "${CXX:-c++}" -std=c++17 -Wall -Wextra -Wpedantic -Werror $(pkg-config --cflags sbn) -o "$bin/check_cpp" "$p/check_cpp.cpp" \
      "$p/check_cpp_list.cpp" $(pkg-config --libs sbn)
    "${GLSLANG:-glslangValidator}" -V --target-env vulkan1.1 --quiet -I"$(pkg-config --variable=tablesdir sbn)" --vn points_spv \
      -o "$bin/points_spv.h" "$p/points.comp"
    # shellcheck disable=SC2046
    "${CXX:-c++}" -std=c++17 -Wall -Wextra -Wno-missing-field-initializers -Werror $(pkg-config --cflags sbn vulkan) -I"$bin" -o "$bin/run_shader" \
      "$p/run_shader.cpp" $(pkg-config --libs sbn vulkan)
    run_checks "$bin" "$(pkg-config --variable=datadir sbn)"
    ;;
  *)
    echo "run.sh: unknown mode '$mode' (find_package, add_subdirectory, fetchcontent, pkg-config)" >&2
    exit 2
    ;;
esac
echo "consumer ($mode): ok"
