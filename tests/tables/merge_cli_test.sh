#!/usr/bin/env bash
# sbn-table merge on shards that sbn-bake baked in separate processes at once (as a farm
# would): the merged set verifies and holds each shard's .bin byte for byte; a shard baked
# with other settings is refused unless --allow-mismatch, a conflicting one always, and a
# refusal writes nothing.
set -u
bake=$1 table=$2
source "$(dirname "$0")/../support/cli_check.sh"

"$bake" --sizes 24 --out "$dir/a" 2>"$dir/a.log" &
pa=$!
"$bake" --sizes 32 --out "$dir/b" 2>"$dir/b.log" &
pb=$!
"$bake" --sizes 24 --seed 7 --out "$dir/c" 2>"$dir/c.log" &
pc=$!
wait $pa || say "bake of shard a failed: $(tail -1 "$dir/a.log")"
wait $pb || say "bake of shard b failed: $(tail -1 "$dir/b.log")"
wait $pc || say "bake of shard c failed: $(tail -1 "$dir/c.log")"

"$table" merge "$dir/a" "$dir/b" --out "$dir/t" >"$dir/m.log" 2>&1 || say "merge failed: $(cat "$dir/m.log")"
grep -q "merged 2 tables from 2 shards" "$dir/m.log" || say "merge said: $(cat "$dir/m.log")"
"$table" verify "$dir/t/manifest.json" >/dev/null || say "the merged set does not verify"
cmp -s "$dir/a/sbn_0024.bin" "$dir/t/sbn_0024.bin" || say "sbn_0024.bin changed in the merge"
cmp -s "$dir/b/sbn_0032.bin" "$dir/t/sbn_0032.bin" || say "sbn_0032.bin changed in the merge"
# The merged set is a set like a bake's: a bake of those sizes into it keeps both.
"$bake" --sizes 24,32 --out "$dir/t" 2>"$dir/keep.log" || say "bake over the merged set failed"
[ "$(grep -c 'current, kept' "$dir/keep.log")" -eq 2 ] || say "a bake did not keep the merged tables"

before=$(cd "$dir/t" && sha256sum ./*)
"$table" merge "$dir/b" "$dir/c" --out "$dir/t" >"$dir/s.log" 2>&1
rc=$?
[ $rc -eq 2 ] || say "other settings: exit $rc"
grep -q "baked with other settings" "$dir/s.log" || say "other settings: $(cat "$dir/s.log")"
[ "$(wc -l <"$dir/s.log")" -eq 1 ] || say "other settings: more than one line"
"$table" merge "$dir/a" "$dir/c" --out "$dir/t" --allow-mismatch >"$dir/x.log" 2>&1
rc=$?
[ $rc -eq 2 ] || say "conflicting shard: exit $rc"
grep -q "conflicting shards: sbn_0024 differs" "$dir/x.log" || say "conflict: $(cat "$dir/x.log")"
[ "$(cd "$dir/t" && sha256sum ./*)" = "$before" ] || say "a refused merge changed the target"
"$table" merge "$dir/b" "$dir/c" --out "$dir/u" --allow-mismatch >/dev/null 2>&1 || say "--allow-mismatch refused"
"$table" verify "$dir/u/manifest.json" >/dev/null || say "the set merged with --allow-mismatch does not verify"
exit $fail
