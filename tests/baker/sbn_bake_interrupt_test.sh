#!/usr/bin/env bash
# Interrupting sbn-bake mid-size (SIGINT, then SIGKILL) keeps every table it had before
# intact and verifiable; the next run keeps those and completes the rest.
set -u
set -m  # job control: background jobs keep the default SIGINT action (else bash ignores it)
bake=$1 table=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }

"$bake" --sizes 24,32 --out "$dir/t" 2>/dev/null || say "initial bake failed"
sha_before=$(cd "$dir/t" && sha256sum sbn_0024.bin sbn_0024.h sbn_0032.bin sbn_0032.h)

interrupt() {  # signal: start a bake that must spend a while on N=768, kill it there
  local sig=$1
  "$bake" --sizes 24,32,768 --out "$dir/t" 2>"$dir/log" &
  local pid=$!
  for _ in $(seq 1 300); do
    grep -q "N=768" "$dir/log" 2>/dev/null && break
    sleep 0.1
  done
  # N=768 has started: its first candidate is done, the others are running.
  kill -"$sig" "$pid"
  wait "$pid" 2>/dev/null
  "$table" verify "$dir/t/manifest.json" >/dev/null || say "after SIG$sig: the table set does not verify"
  now=$(cd "$dir/t" && sha256sum sbn_0024.bin sbn_0024.h sbn_0032.bin sbn_0032.h)
  [ "$now" = "$sha_before" ] || say "after SIG$sig: earlier tables changed"
  [ -e "$dir/t/sbn_0768.bin" ] && say "after SIG$sig: a half-baked N=768 was written"
  ls "$dir/t" | grep -v -E '^(sbn_00(24|32)\.(bin|h|hlsl|wgsl)|sbn_tables\.h|manifest\.json)$' \
    | sed 's/^/unexpected file: /' | grep . && say "after SIG$sig: stray files"
}
interrupt INT
interrupt KILL

"$bake" --sizes 24,32,768 --out "$dir/t" 2>"$dir/log" || say "completing run failed"
[ "$(grep -c 'current, kept' "$dir/log")" -eq 2 ] || say "completing run did not keep 24 and 32"
"$table" verify "$dir/t/manifest.json" >/dev/null || say "completed set does not verify"
[ -e "$dir/t/sbn_0768.bin" ] || say "N=768 missing after the completing run"
ls -a "$dir" "$dir/t" | grep -q -E 'sbn-stage|sbn-tmp|sbn-commit|sbn-new' && say "temporary files left after the completing run"
exit $fail
