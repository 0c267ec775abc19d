#!/usr/bin/env bash
# Nothing lost, ever, end to end: a second bake waits for the lock, a write that
# fails (file size limit) keeps the previous set byte for byte, damage is reported and never
# dropped, user files in --out survive, a bad --out fails before any work, outputs refuse
# non-regular targets, and a failed write to stdout is an error.
# usage: sbn_bake_robustness_test.sh SBN_BAKE SBN_TABLE SBN_GEN SBN_EVAL
set -u
bake=$1 table=$2 gen=$3 eval=$4
dir=$(mktemp -d)
holder=
trap '[ -n "$holder" ] && kill -KILL $holder 2>/dev/null; rm -rf "$dir"' EXIT
fail=0
say() { echo "FAIL: $*"; fail=1; }
quick=(--iterations 200 --candidates 1 --hops 0)  # robustness, not quality: keep the bakes short
sums() { (cd "$dir/t" && sha256sum manifest.json sbn_*.bin sbn_*.h sbn_tables.h notes.tmp.txt README.md); }

"$bake" --sizes 24,32 "${quick[@]}" --out "$dir/t" 2>/dev/null || say "initial bake failed"
echo "a user's file, named like the old temp files" >"$dir/t/notes.tmp.txt"
echo "readme" >"$dir/t/README.md"

# A second bake into the same directory waits for the first and says who holds it. (The
# first is stopped once it is baking, so it holds the lock for as long as the test needs.)
"$bake" --sizes 2048 --out "$dir/t" 2>"$dir/hold.log" &
holder=$!
for _ in $(seq 1 300); do grep -q "N=2048" "$dir/hold.log" 2>/dev/null && break; sleep 0.1; done
kill -STOP $holder
"$bake" --sizes 24 "${quick[@]}" --out "$dir/t" 2>"$dir/wait.log" &
waiter=$!
for _ in $(seq 1 100); do grep -q "in use by another bake" "$dir/wait.log" 2>/dev/null && break; sleep 0.1; done
grep -q "in use by another bake (pid $holder); waiting" "$dir/wait.log" || say "second bake did not wait: $(cat "$dir/wait.log")"
kill -0 $waiter 2>/dev/null || say "second bake did not wait for the lock"
kill -KILL $holder; wait $holder 2>/dev/null; holder=
wait $waiter || say "second bake failed after the first was killed: $(tail -2 "$dir/wait.log")"
grep -q "N=24 current, kept" "$dir/wait.log" || say "second bake did not keep N=24"
"$table" verify "$dir/t/manifest.json" >/dev/null || say "set does not verify after the lock test"
[ -e "$dir/t/sbn_2048.bin" ] && say "the killed bake wrote N=2048"
[ -e "$dir/t/notes.tmp.txt" ] || say "a user's *.tmp.* file was deleted"

# A write stopped by the file size limit keeps the previous set byte for byte: the tools
# ignore SIGXFSZ, so the write fails with EFBIG (also when the shell did not ignore it);
# the next run completes.
before=$(sums)
# Mesa 25's lavapipe writes its shader cache, and (with the cache off) its compiled code,
# through file mappings, and dies of SIGBUS past a small limit before sbn-bake writes
# anything. Where a tiny Vulkan run cannot live under the limit, this part is skipped: the
# limit itself is tested without Vulkan in tables.Transaction (RLIMIT_FSIZE).
export MESA_SHADER_CACHE_DISABLE=true
if (ulimit -f 4; trap '' XFSZ; "$gen" --n 8 --out - >/dev/null 2>&1); then
(ulimit -f 4; "$bake" --sizes 48 "${quick[@]}" --out "$dir/t" 2>"$dir/full.log"); rc=$?
[ $rc -eq 2 ] || say "bake past the file size limit: exit $rc, expected 2 (SIGXFSZ is ignored, EFBIG reported)"
grep -q "File too large" "$dir/full.log" || say "no error naming the cause: $(tail -1 "$dir/full.log")"
[ "$(sums)" = "$before" ] || say "a write stopped by the file size limit changed the previous set"
"$table" verify "$dir/t/manifest.json" >/dev/null || say "the previous set does not verify after the file size limit"
(ulimit -f 4; trap '' XFSZ; "$bake" --sizes 48 "${quick[@]}" --out "$dir/t" 2>"$dir/full.log"); rc=$?
[ $rc -eq 2 ] || say "a bake that could not write: exit $rc"
grep -q "File too large" "$dir/full.log" || say "no error naming the cause: $(tail -1 "$dir/full.log")"
[ "$(sums)" = "$before" ] || say "a failed write changed the previous set"
"$table" verify "$dir/t/manifest.json" >/dev/null || say "the previous set does not verify after a failed write"
ls -a "$dir" "$dir/t" | grep -q -E 'sbn-stage|sbn-commit|sbn-new' && say "files of the failed write left behind"
else
  echo "note: the Vulkan driver cannot run under ulimit -f 4 here; file-size-limit bakes skipped"
fi
unset MESA_SHADER_CACHE_DISABLE
"$bake" --sizes 48 "${quick[@]}" --out "$dir/t" 2>/dev/null || say "the run after a failed write failed"
grep -q '"n": 48' "$dir/t/manifest.json" || say "N=48 missing after the completing run"

# Damage is reported; a damaged table outside --sizes stops the bake, nothing is dropped.
printf 'x' | dd of="$dir/t/sbn_0032.bin" bs=1 seek=100 conv=notrunc 2>/dev/null
before=$(sha256sum "$dir/t/manifest.json")
"$bake" --sizes 24 "${quick[@]}" --out "$dir/t" >/dev/null 2>"$dir/dmg.log"; rc=$?
[ $rc -eq 2 ] || say "damaged table outside --sizes: exit $rc"
grep -q "N=32 (sbn_0032) is DAMAGED: sbn_0032.bin: sha256 mismatch" "$dir/dmg.log" || say "damage not reported: $(cat "$dir/dmg.log")"
grep -q "damaged table(s) N=32 .* not in --sizes" "$dir/dmg.log" || say "no advice to re-bake: $(cat "$dir/dmg.log")"
[ "$(sha256sum "$dir/t/manifest.json")" = "$before" ] || say "the manifest was rewritten around a damaged table"
"$bake" --sizes 32 "${quick[@]}" --out "$dir/t" 2>"$dir/fix.log" || say "re-bake of the damaged size failed"
grep -q "N=32 will be re-baked" "$dir/fix.log" || say "re-bake not announced"
"$table" verify "$dir/t/manifest.json" >/dev/null || say "set does not verify after the repair"
[ "$(grep -c '"n": ' "$dir/t/manifest.json")" -eq 3 ] || say "a table was dropped: $(grep '"n": ' "$dir/t/manifest.json")"
cp "$dir/t/manifest.json" "$dir/manifest.keep"
echo '{"format": "sbn-table-manifest", "format_version": 1.9}' >"$dir/t/manifest.json"
"$bake" --sizes 24 "${quick[@]}" --out "$dir/t" >/dev/null 2>"$dir/bad.log"; rc=$?
[ $rc -eq 2 ] || say "unreadable manifest: exit $rc"
grep -q "nothing is baked" "$dir/bad.log" || say "unreadable manifest: $(cat "$dir/bad.log")"
cp "$dir/manifest.keep" "$dir/t/manifest.json"
[ "$(cat "$dir/t/notes.tmp.txt")" = "a user's file, named like the old temp files" ] || say "user file changed"

# A bad --out fails at once (before the device is opened), naming --out.
"$bake" --sizes 24 --out "$dir/bad
name" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q -- "--out: the directory name must be printable ASCII" "$dir/err" || say "newline in --out: exit $rc, $(cat "$dir/err")"
# A subdirectory of --out is left alone (the set is committed file by file inside --out).
mkdir -p "$dir/withsub/sub"; echo kept >"$dir/withsub/sub/x"
"$bake" --sizes 24 "${quick[@]}" --out "$dir/withsub" >/dev/null 2>"$dir/err" || say "--out holding a directory: $(cat "$dir/err")"
[ "$(cat "$dir/withsub/sub/x")" = kept ] || say "a file in a subdirectory of --out changed"
# --out through a symlink: "sl/../w" is the parent of sl's target (the kernel's reading);
# the bake locks, reads and writes that one directory.
mkdir -p "$dir/deep/inner" "$dir/w"; ln -s "$dir/deep/inner" "$dir/sl"
"$bake" --sizes 24 "${quick[@]}" --out "$dir/sl/../w" >/dev/null 2>"$dir/err" || say "--out sl/../w: $(cat "$dir/err")"
"$bake" --sizes 24,32 "${quick[@]}" --out "$dir/sl/../w" >/dev/null 2>"$dir/err" || say "--out sl/../w again: $(cat "$dir/err")"
[ -z "$(ls -A "$dir/w")" ] || say "--out sl/../w wrote into the lexical directory"
"$table" verify "$dir/deep/w/manifest.json" >/dev/null || say "--out sl/../w: the set does not verify"
[ "$(grep -c '"n": ' "$dir/deep/w/manifest.json")" -eq 2 ] || say "--out sl/../w: the manifest lost a table"

# Outputs refuse targets that are not regular files, and leave them as they were.
mkfifo "$dir/fifo"; ln -s "$dir/elsewhere" "$dir/link"
for target in fifo link; do
  "$gen" --method fibonacci --n 32 --out "$dir/$target" >/dev/null 2>"$dir/err"; rc=$?
  [ $rc -eq 2 ] && grep -q "is not a regular file; refusing to replace it" "$dir/err" || say "--out $target: exit $rc, $(cat "$dir/err")"
done
[ -p "$dir/fifo" ] && [ -L "$dir/link" ] && [ ! -e "$dir/elsewhere" ] || say "a non-regular target was replaced"

# A full stdout is an error, not exit 0.
"$table" dump "$dir/t/sbn_0024.bin" >/dev/full 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "cannot write to standard output" "$dir/err" || say "sbn-table dump >/dev/full: exit $rc"
"$gen" --method fibonacci --n 64 --out - >/dev/full 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "cannot write to standard output" "$dir/err" || say "sbn-gen --out - >/dev/full: exit $rc"
"$gen" --method fibonacci --n 64 --out "$dir/p.txt" >/dev/null 2>&1
"$eval" "$dir/p.txt" >/dev/full 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "cannot write to standard output" "$dir/err" || say "sbn-eval >/dev/full: exit $rc"

# A closed pipe and a file size limit are one-line errors with exit 2, not deaths by
# SIGPIPE (141) or SIGXFSZ (153).
"$gen" --method fibonacci --n 5000 --out - 2>"$dir/err" | head -c 1 >/dev/null; rc=${PIPESTATUS[0]}
[ $rc -eq 2 ] && grep -q "cannot write to standard output: Broken pipe" "$dir/err" || say "sbn-gen | head: exit $rc, $(cat "$dir/err")"
if (ulimit -f 4; "$gen" --method fibonacci --n 8 --out - >/dev/null 2>&1); then
  (ulimit -f 4; "$gen" --method fibonacci --n 2000 --out "$dir/big.txt" >/dev/null 2>"$dir/err"); rc=$?
  [ $rc -eq 2 ] && grep -q "File too large" "$dir/err" || say "sbn-gen past ulimit -f: exit $rc, $(cat "$dir/err")"
fi

# FIFOs given as inputs are refused, not waited on for ever.
mkfifo "$dir/in.fifo"
timeout 20 "$eval" "$dir/in.fifo" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "not a regular file" "$dir/err" || say "sbn-eval FIFO: exit $rc, $(cat "$dir/err")"
timeout 20 "$table" dump "$dir/in.fifo" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "not a regular file" "$dir/err" || say "sbn-table dump FIFO: exit $rc, $(cat "$dir/err")"

# One point is not a point set; a garbage Vulkan driver manifest is named, not "out of memory".
echo "0 0 1" >"$dir/one.txt"
"$eval" "$dir/one.txt" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "holds 1 point" "$dir/err" || say "sbn-eval on 1 point: exit $rc, $(cat "$dir/err")"
echo '{garbage' >"$dir/icd.json"
VK_DRIVER_FILES="$dir/icd.json" "$gen" --method sbn --n 32 --out "$dir/p.txt" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "VK_DRIVER_FILES=$dir/icd.json: check that it names a valid driver manifest" "$dir/err" \
  || say "garbage ICD JSON: exit $rc, $(cat "$dir/err")"
exit $fail
