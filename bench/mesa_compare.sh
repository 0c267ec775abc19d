#!/usr/bin/env bash
# sbn-speed on this system's lavapipe and on a chroot's (e.g. the Debian 13 one that
# .ci/debian13.sh makes), back to back, with the same sbn-speed binary, so only the Vulkan
# driver differs (docs/library.md, "Mesa 25 against Mesa 22.3"). Needs root (chroot).
#   bash bench/mesa_compare.sh CHROOT_DIR [ROUNDS] [-- SBN_SPEED_ARGS...]
# Defaults: 2 rounds of `--sizes 4096 --curve none --reps 5 --verbose`. Environment
# variables LP_NUM_THREADS and OMP_NUM_THREADS are passed into the chroot.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=$1 rounds=${2:-2}
shift $(( $# >= 2 ? 2 : 1 ))
[ "${1:-}" = "--" ] && shift
args=("$@")
[ ${#args[@]} -eq 0 ] && args=(--sizes 4096 --curve none --reps 5 --verbose)
bin=$root/build/bench/sbn-speed
[ -x "$bin" ] || { echo "mesa_compare.sh: build $bin first (SBN_BUILD_BENCH=ON)" >&2; exit 2; }
mountpoint -q "$dir/proc" || { mount -t proc proc "$dir/proc"; trap 'umount "$dir/proc"' EXIT; }
cp "$bin" "$dir/tmp/sbn-speed-host"
env_vars=(XDG_RUNTIME_DIR=/tmp)
[ -n "${LP_NUM_THREADS:-}" ] && env_vars+=(LP_NUM_THREADS="$LP_NUM_THREADS")
[ -n "${OMP_NUM_THREADS:-}" ] && env_vars+=(OMP_NUM_THREADS="$OMP_NUM_THREADS")
for ((r = 1; r <= rounds; r++)); do
  echo "=== round $r, this system, load $(cut -d' ' -f1 /proc/loadavg)"
  env "${env_vars[@]}" "$bin" "${args[@]}" 2>&1 | grep -E "Vulkan device|^N=|^\| [0-9]"
  echo "=== round $r, chroot $dir, load $(cut -d' ' -f1 /proc/loadavg)"
  chroot "$dir" env -i PATH=/usr/bin:/bin "${env_vars[@]}" /tmp/sbn-speed-host "${args[@]}" 2>&1 |
    grep -E "Vulkan device|^N=|^\| [0-9]"
done
