#!/usr/bin/env bash
# Builds tests/consumer/project against sbn the way an outside renderer would, then runs
# its checks (C program, C++ program, GLSL shader on the Vulkan device vs the .bin files).
# usage: run.sh MODE SBN_SOURCE_DIR WORK_DIR
#   MODE: find_package (install sbn into WORK_DIR/prefix, then move the prefix: it must be
#         relocatable), add_subdirectory, fetchcontent (from a tarball of the source tree),
#         fetchcontent_git (from a git repository of the source tree, file:// URL),
#         pkg-config (install, move, then plain cc/c++/glslangValidator with `pkg-config sbn`,
#         no CMake in the consumer), c_only (a LANGUAGES C project, find_package from a moved
#         prefix; add_subdirectory needs CXX enabled in the parent, docs/library.md), shared (BUILD_SHARED_LIBS=ON: versioned SONAME, a C-only
#         project links it).
set -euo pipefail
mode=$1 src=$(cd "$2" && pwd) work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake_quiet=(-G Ninja -DCMAKE_BUILD_TYPE=Release -Wno-dev)

install_sbn() {  # extra cmake arguments
  # As a packager builds the library: sbn is top level here, so SBN_BUILD_TOOLS=OFF (which
  # turns render, bench and tests off too) leaves only the tables and the loader.
  cmake -S "$src" -B "$work/sbn-build" "${cmake_quiet[@]}" -DSBN_BUILD_TOOLS=OFF \
    -DCMAKE_INSTALL_PREFIX="$work/prefix" "$@" >"$work/sbn-configure.log"
  if grep -q "sbn-gen\|sbn_simulation" "$work/sbn-build/build.ninja"; then
    echo "run.sh: SBN_BUILD_TOOLS=OFF still configured tools" >&2
    exit 1
  fi
  cmake --build "$work/sbn-build" >"$work/sbn-build.log"
  cmake --install "$work/sbn-build" >"$work/sbn-install.log"
  # A package manager may unpack the tree anywhere: nothing may point into the old prefix.
  mv "$work/prefix" "$work/moved-prefix"
  if grep -rlF "$work/prefix" "$work/moved-prefix" >/dev/null; then
    echo "run.sh: the installed files name the install prefix: $(grep -rlF "$work/prefix" "$work/moved-prefix")" >&2
    exit 1
  fi
}
prefix() { echo "$work/moved-prefix"; }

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

c_consumer() {  # build dir name, extra cmake arguments: the C-only project, then its check
  local b=$work/$1
  shift
  cmake -S "$here/c_project" -B "$b" "${cmake_quiet[@]}" "$@" >"$b.configure.log" 2>&1 || { cat "$b.configure.log"; exit 1; }
  cmake --build "$b" >"$b.build.log" 2>&1 || { cat "$b.build.log"; exit 1; }
  "$b/check_c" "$(cat "$b/data_dir.txt")"
}

case "$mode" in
  find_package)
    install_sbn
    consumer -DSBN_CONSUMER_MODE=find_package -DCMAKE_PREFIX_PATH="$(prefix)"
    ;;
  add_subdirectory)
    consumer -DSBN_CONSUMER_MODE=add_subdirectory -DSBN_SOURCE_DIR="$src"
    ;;
  fetchcontent)
    # The tree as a release tarball would hold it: no .git, no build directories.
    tar -C "$src" --exclude=./.git --exclude='./build*' -czf "$work/sbn-src.tar.gz" .
    consumer -DSBN_CONSUMER_MODE=fetchcontent -DSBN_FETCH_URL="$work/sbn-src.tar.gz"
    ;;
  fetchcontent_git)
    # The working tree as a commit of its own repository (uncommitted changes included).
    mkdir -p "$work/sbn-git"
    tar -C "$src" --exclude=./.git --exclude='./build*' -cf - . | tar -C "$work/sbn-git" -xf -
    git -C "$work/sbn-git" init -q
    git -C "$work/sbn-git" add -A
    git -C "$work/sbn-git" -c user.name=test -c user.email=test@localhost commit -qm "sbn source"
    consumer -DSBN_CONSUMER_MODE=fetchcontent_git -DSBN_GIT_URL="file://$work/sbn-git" \
      -DSBN_GIT_TAG="$(git -C "$work/sbn-git" rev-parse HEAD)"
    ;;
  c_only)
    install_sbn
    c_consumer c-find -DCMAKE_PREFIX_PATH="$(prefix)"
    ;;
  shared)
    install_sbn -DBUILD_SHARED_LIBS=ON
    lib=$(find "$(prefix)" -name 'libsbn_table_loader.so.*.*.*' | head -1)
    [ -n "$lib" ] || { echo "run.sh: no versioned libsbn_table_loader.so.X.Y.Z installed" >&2; exit 1; }
    soname=$(readelf -d "$lib" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
    [ "$soname" = "libsbn_table_loader.so.0.1" ] || { echo "run.sh: SONAME is '$soname'" >&2; exit 1; }
    c_consumer c-shared -DCMAKE_PREFIX_PATH="$(prefix)"
    # ldd's whole output first: with pipefail, grep -q stopping early can fail the pipe (SIGPIPE).
    libs=$(ldd "$work/c-shared/check_c")
    grep -q "libsbn_table_loader.so.0.1 => $(prefix)" <<<"$libs" ||
      { echo "run.sh: check_c does not load the installed shared loader" >&2; exit 1; }
    ;;
  pkg-config)
    install_sbn
    export PKG_CONFIG_PATH="$(prefix)/lib/pkgconfig"
    [ -d "$(prefix)/lib/pkgconfig" ] || export PKG_CONFIG_PATH=$(dirname "$(find "$(prefix)" -name sbn.pc)")
    bin=$work/pc && mkdir -p "$bin"
    p=$here/project
    # shellcheck disable=SC2046  # pkg-config output is meant to be word-split
    "${CC:-cc}" -std=c89 -Wall -Wextra -Wpedantic -Wconversion -Werror $(pkg-config --cflags sbn) -o "$bin/check_c" "$p/check_c.c" \
      $(pkg-config --libs --static sbn)
    # shellcheck disable=SC2046
    "${CXX:-c++}" -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Werror $(pkg-config --cflags sbn) -o "$bin/check_cpp" "$p/check_cpp.cpp" \
      "$p/check_cpp_list.cpp" $(pkg-config --libs sbn)
    "${GLSLANG:-glslangValidator}" -V --target-env vulkan1.1 --quiet -I"$(pkg-config --variable=tablesdir sbn)" --vn points_spv \
      -o "$bin/points_spv.h" "$p/points.comp"
    # shellcheck disable=SC2046
    "${CXX:-c++}" -std=c++17 -Wall -Wextra -Wconversion -Wno-missing-field-initializers -Werror $(pkg-config --cflags sbn vulkan) -I"$bin" -o "$bin/run_shader" \
      "$p/run_shader.cpp" $(pkg-config --libs sbn vulkan)
    run_checks "$bin" "$(pkg-config --variable=datadir sbn)"
    ;;
  *)
    echo "run.sh: unknown mode '$mode' (find_package, add_subdirectory, fetchcontent, fetchcontent_git, pkg-config, c_only, shared)" >&2
    exit 2
    ;;
esac
echo "consumer ($mode): ok"
