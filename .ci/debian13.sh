#!/usr/bin/env bash
# Debian 13 (trixie) check: makes a debootstrap chroot from Debian's packages, copies this
# checkout into it and runs the README's own set-up there (`.ci/setup.sh test`: install the
# packages, build, ctest). Needs root (debootstrap, mount, chroot) and Debian's registry.
#
#   bash .ci/debian13.sh [CHROOT_DIR] [-- COMMAND...]
#
# CHROOT_DIR defaults to /var/tmp/sbn-trixie and is kept, so a second run skips the
# debootstrap and the package downloads. With `-- COMMAND...`, that command runs in the
# copied checkout instead of `bash .ci/setup.sh test` (e.g. `-- bash` for a shell).
# Not part of .ci/run: it takes longer than the CI budget (timing in docs/library.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=/var/tmp/sbn-trixie
if [ $# -gt 0 ] && [ "$1" != "--" ]; then dir=$1; shift; fi
[ "${1:-}" = "--" ] && shift
command=("$@")
[ ${#command[@]} -eq 0 ] && command=(bash .ci/setup.sh test)
mirror=${SBN_DEBIAN_MIRROR:-http://deb.debian.org/debian}

if [ "$(id -u)" -ne 0 ]; then
  echo "debian13.sh: needs root (debootstrap, mount, chroot)" >&2
  exit 2
fi
if ! command -v debootstrap >/dev/null; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap
fi

# A half-made chroot is never reused: debootstrap into DIR.partial, rename when complete.
if [ ! -x "$dir/usr/bin/apt-get" ]; then
  rm -rf "$dir.partial"
  nice -n 10 debootstrap --variant=minbase trixie "$dir.partial" "$mirror"
  mv "$dir.partial" "$dir"
fi
cp /etc/resolv.conf "$dir/etc/resolv.conf"
# The host's local certificate authorities (a proxy's, say): without them cargo and pip in
# the chroot cannot reach their registries where the host can.
if [ -d /usr/local/share/ca-certificates ]; then
  mkdir -p "$dir/usr/local/share/ca-certificates"
  cp -r /usr/local/share/ca-certificates/. "$dir/usr/local/share/ca-certificates/"
  [ -x "$dir/usr/sbin/update-ca-certificates" ] && chroot "$dir" /usr/sbin/update-ca-certificates >/dev/null
fi

mounted=()
cleanup() {
  for ((i = ${#mounted[@]} - 1; i >= 0; i--)); do umount -l "${mounted[i]}" || true; done
}
trap cleanup EXIT
for m in proc sys dev dev/pts; do
  mountpoint -q "$dir/$m" && continue
  mkdir -p "$dir/$m"
  case $m in
    proc) mount -t proc proc "$dir/proc" ;;
    sys) mount -t sysfs sys "$dir/sys" ;;
    *) mount --bind "/$m" "$dir/$m" ;;
  esac
  mounted+=("$dir/$m")
done

# The checkout as git sees it (tracked and untracked-but-not-ignored files), not build/.
rm -rf "$dir/sbn.new"
mkdir -p "$dir/sbn.new"
(cd "$root" && git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf -) | tar -C "$dir/sbn.new" -xf -
# Keep the chroot's build/ between runs so a re-run only rebuilds what changed.
if [ -d "$dir/sbn/build" ]; then mv "$dir/sbn/build" "$dir/sbn.new/build"; fi
rm -rf "$dir/sbn" && mv "$dir/sbn.new" "$dir/sbn"

echo "debian13.sh: running '${command[*]}' in $dir (Debian $(cat "$dir/etc/debian_version"))"
start=$(date +%s)
status=0
chroot "$dir" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME=/root \
  TERM="${TERM:-dumb}" LANG=C.UTF-8 bash -c 'cd /sbn && exec nice -n 10 "$@"' bash "${command[@]}" || status=$?
echo "debian13.sh: exit $status after $(( $(date +%s) - start )) s"
exit $status
