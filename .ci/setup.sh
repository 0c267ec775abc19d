#!/usr/bin/env bash
# One-command set-up on Debian 12 and 13: installs missing packages, builds, then either bakes
# the tables (`bake`, extra arguments go to sbn-bake, e.g. --force) or runs the test suite
# (`test`), or stops after the packages (`deps`, which .ci/run uses before its checks). See
# README.md.
set -euo pipefail
mode=${1:-test}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

packages=(cmake ninja-build g++ pkg-config git googletest libgtest-dev
          mesa-vulkan-drivers libvulkan-dev vulkan-validationlayers vulkan-tools
          glslang-tools glslang-dev spirv-tools libglm-dev nlohmann-json3-dev libssl-dev
          libtinygltf-dev libopenexr-dev libstb-dev libpng-dev libjpeg62-turbo-dev clang libclang-rt-dev
          liblbfgs-dev libqhull-dev clang-format python3 python3-venv)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# naga (wgpu's shader compiler, crates.io naga-cli) compiles the baked WGSL tables in the
# tests. Debian packages no WGSL compiler; cargo builds it from crates.io when it is missing
# (a few minutes on 2 cores, once). Debian 12's own cargo is too old for naga-cli 30: a
# rustup toolchain (as on the CI machines) is used when there is one.
export PATH="$PATH:$HOME/.cargo/bin"
if ! command -v naga >/dev/null; then
  if ! command -v cargo >/dev/null; then
    sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends cargo
  fi
  # naga 30 needs rustc 1.87; Debian 13's is 1.85, where naga-cli 28 (rustc 1.82) is the newest
  # that builds.
  naga_version=30.0.1
  rustc_minor=$(rustc --version | sed -E 's/^rustc 1\.([0-9]+).*/\1/')
  [ "$rustc_minor" -lt 87 ] && naga_version=28.0.0
  echo "setup: installing naga-cli $naga_version with cargo"
  cargo install --locked naga-cli --version "$naga_version"
fi
[ "$mode" = deps ] && exit 0

# lavapipe needs a runtime dir only to silence its warning; headless machines often lack one.
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build

case "$mode" in
  # The progressive table first, so the plain bake writes the index header and the manifest
  # last (their "Regenerate with" is then the plain command; both bakes keep what is current).
  bake) ./build/baker/sbn-bake --progressive --sizes 4096 --out tables "${@:2}" &&
        ./build/baker/sbn-bake --sizes 32..16384 --out tables "${@:2}" ;;
  # Two at a time: most tests use one core, and the suite is dominated by a few long ones.
  test) cd build && ctest --output-on-failure -j2 ;;
  *) echo "usage: $0 bake|test|deps" >&2; exit 2 ;;
esac
