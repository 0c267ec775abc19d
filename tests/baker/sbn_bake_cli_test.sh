#!/usr/bin/env bash
# sbn-bake end to end on small sizes: reproducible bytes, skipping current sizes,
# verification, and a clean refusal of bad input.
set -u
bake=$1 table=$2
source "$(dirname "$0")/../support/cli_check.sh"

# Two bakes with the same command line (the --out path is part of it, so the same
# relative path from two working directories) give the same table bytes.
mkdir -p "$dir/x" "$dir/y"
(cd "$dir/x" && "$bake" --sizes 24,32 --out a 2>"$dir/log1") || say "first bake failed: $(tail -3 "$dir/log1")"
(cd "$dir/y" && "$bake" --sizes 24,32 --out a 2>/dev/null) || say "second bake failed"
grep -q "sizes 24 32" "$dir/log1" || say "expanded size list not printed"
for f in sbn_0024.bin sbn_0024.h sbn_0032.bin sbn_0032.h sbn_tables.h; do
  cmp -s "$dir/x/a/$f" "$dir/y/a/$f" || say "$f differs between two bakes"
done
mv "$dir/x/a" "$dir/a"
"$table" verify "$dir/a/manifest.json" || say "verify of a fresh bake failed"

# A re-run keeps current sizes; --force re-bakes them to the same bytes.
cp "$dir/a/sbn_0032.bin" "$dir/keep.bin"
"$bake" --sizes 24,32 --out "$dir/a" 2>"$dir/log2" || say "re-run failed"
[ "$(grep -c 'current, kept' "$dir/log2")" -eq 2 ] || say "re-run did not keep both sizes: $(cat "$dir/log2")"
"$bake" --sizes 32 --out "$dir/a" --force 2>"$dir/log3" || say "--force failed"
grep -q "current, kept" "$dir/log3" && say "--force kept a size"
cmp -s "$dir/a/sbn_0032.bin" "$dir/keep.bin" || say "--force re-bake changed the bytes"
grep -q '"n": 24' "$dir/a/manifest.json" || say "a partial re-bake dropped N=24 from the manifest"
# ... nor the set's regenerating command (the re-run's, which covers the partial re-bake).
grep -qF "  \"command\": \"sbn-bake --sizes 24,32 --out $dir/a\"," "$dir/a/manifest.json" ||
  say "a partial re-bake replaced the set's command: $(grep -m1 '"command"' "$dir/a/manifest.json")"
grep -qF "sbn-bake --sizes 24,32 --out $dir/a" "$dir/a/sbn_tables.h" || say "sbn_tables.h lost the set's command"

# A damaged table is re-baked, not kept.
printf 'x' | dd of="$dir/a/sbn_0024.bin" bs=1 seek=100 conv=notrunc 2>/dev/null
"$table" verify "$dir/a/manifest.json" >/dev/null 2>&1 && say "verify accepted a flipped byte"
"$bake" --sizes 24 --out "$dir/a" 2>"$dir/log4" || say "re-bake of a damaged size failed"
grep -q "current, kept" "$dir/log4" && say "a damaged size was kept"
"$table" verify "$dir/a/manifest.json" || say "verify after repair failed"

# --descent-iterations 5: the eq. 4 descent stops at 5 iterations, and the flag is in the command.
"$bake" --sizes 24 --out "$dir/fib" --descent-iterations 5 2>"$dir/logf" || say "--descent-iterations 5 failed"
grep -q "start=fibonacci" "$dir/logf" && say "a lattice start was tried"
grep -q "eq.4 descent: 5 iterations" "$dir/logf" || say "--descent-iterations 5 did not limit the descent"
grep -q -- "--descent-iterations 5" "$dir/fib/sbn_0024.h" || say "regenerating command lacks --descent-iterations"

# --progressive: sbn_progressive_0064 beside the plain tables (which stay byte for byte),
# flagged in the .bin, the manifest and the header; the same bytes twice; a re-run keeps it.
cp "$dir/a/sbn_0032.bin" "$dir/plain.bin"
"$bake" --progressive --sizes 64 --out "$dir/a" 2>"$dir/logp" || say "--progressive failed: $(tail -3 "$dir/logp")"
cmp -s "$dir/a/sbn_0032.bin" "$dir/plain.bin" || say "--progressive changed a plain table"
"$table" verify "$dir/a/manifest.json" >/dev/null || say "verify after --progressive failed"
grep -q '"progressive": true' "$dir/a/manifest.json" || say "manifest lacks progressive: true"
grep -q '^#define SBN_PROGRESSIVE_0064_PROGRESSIVE 1$' "$dir/a/sbn_progressive_0064.h" || say "header lacks _PROGRESSIVE"
grep -q "sbn_progressive" "$dir/a/sbn_tables.h" && say "the index header lists the progressive table"
[ "$(od -An -tu4 -j20 -N4 "$dir/a/sbn_progressive_0064.bin" | tr -d ' ')" = 1 ] || say "flags word is not 1"
grep -q "worst .* median" "$dir/logp" || say "--progressive did not report its prefixes"
# The same inputs: the power-of-two and full-set targets are relative to the plain tables in --out.
"$bake" --sizes 32 --out "$dir/p2" 2>/dev/null || say "plain bake into p2 failed"
"$bake" --progressive --sizes 64 --out "$dir/p2" 2>/dev/null || say "second --progressive bake failed"
cmp -s "$dir/a/sbn_progressive_0064.bin" "$dir/p2/sbn_progressive_0064.bin" || say "--progressive bytes differ between bakes"
"$bake" --progressive --sizes 64 --out "$dir/a" 2>"$dir/logq" || say "--progressive re-run failed"
grep -q "current, kept" "$dir/logq" || say "--progressive re-run did not keep the table"
# Its power-of-two targets come from the plain tables beside it: once they give other targets
# than the ones it recorded (here the record is changed), it is re-baked, to the same bytes.
cp "$dir/a/sbn_progressive_0064.bin" "$dir/prog.bin"
python3 - "$dir/a/manifest.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
for t in m["tables"]:
    if t.get("progressive"):
        t["tuning"]["standalone_ratios_targeted"]["32"] *= 1.001
json.dump(m, open(sys.argv[1], "w"), indent=2, sort_keys=True)
PY
"$bake" --progressive --sizes 64 --out "$dir/a" 2>"$dir/logq" || say "--progressive after a moved target failed"
grep -q "current, kept" "$dir/logq" && say "--progressive kept a table whose targets moved"
cmp -s "$dir/a/sbn_progressive_0064.bin" "$dir/prog.bin" || say "the re-bake of the progressive table changed its bytes"
"$bake" --progressive --law cosine --sizes 64 --out "$dir/a" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] || say "--progressive --law: exit $rc"

# A directory name with a space and a quote goes into the regenerating command as one shell
# word; one holding "*/" (which would end the headers' comments) is refused.
"$bake" --sizes 24 --out "$dir/sp ace'q" 2>/dev/null || say "bake into a name with a space failed"
grep -qF " --out '$dir/sp ace'\''q'" "$dir/sp ace'q/sbn_0024.h" || say "regenerating command does not quote --out"
"$bake" --sizes 24 --out "$dir/a*/b" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "must not contain" "$dir/err" || say "--out with */: exit $rc, $(cat "$dir/err")"

# Bad input: one line, exit 2, nothing written.
for spec in abc 0 4096..32 70000 32..64:0; do
  "$bake" --sizes "$spec" --out "$dir/bad" >"$dir/out" 2>"$dir/err"; rc=$?
  [ $rc -eq 2 ] || say "--sizes $spec: exit $rc"
  [ "$(wc -l <"$dir/err")" -eq 1 ] || say "--sizes $spec: not one line: $(cat "$dir/err")"
  [ -e "$dir/bad" ] && say "--sizes $spec created the output directory"
done
"$bake" --sizes 32 --out /proc/no/such >/dev/null 2>"$dir/err"; [ $? -eq 2 ] || say "unwritable --out not exit 2"
"$bake" --sizes 32 --bogus >/dev/null 2>&1; [ $? -eq 2 ] || say "unknown flag not exit 2"
# Published starts and hops: bad values are refused before any work; a damaged start file
# is an error naming it, not a silent bake without it; the checksum is in the settings.
"$bake" --sizes 32 --hops -1 --out "$dir/bad" >/dev/null 2>&1; [ $? -eq 2 ] || say "--hops -1 not exit 2"
"$bake" --sizes 32 --starts "$dir/no/such" --out "$dir/bad" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && [ "$(wc -l <"$dir/err")" -eq 1 ] || say "--starts missing dir: exit $rc, $(cat "$dir/err")"
"$bake" --progressive --sizes 64 --hops 2 --out "$dir/bad" >/dev/null 2>&1; [ $? -eq 2 ] || say "--progressive --hops not exit 2"
mkdir -p "$dir/starts"
printf '0 0 1\n0 1 0\n' > "$dir/starts/womersley_me00024.txt"
"$bake" --sizes 24 --starts "$dir/starts" --out "$dir/bad" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "womersley_me00024.txt has 2 points" "$dir/err" || say "damaged start: exit $rc, $(cat "$dir/err")"
[ -e "$dir/bad" ] && say "a damaged start created the output directory"
"$bake" --sizes 24 --starts none --hops 1 --out "$dir/nostart" 2>/dev/null || say "--starts none failed"
grep -q '"published_start"' "$dir/nostart/manifest.json" && say "--starts none recorded a published start"
grep -q '"basin_hops"' "$dir/nostart/manifest.json" || say "the hops are not in the settings"
grep -qF -- "--hops 1" "$dir/nostart/sbn_0024.h" || say "--hops is not in the regenerating command"
# A searched minimum (search_NNNNN.txt) is one more start, recorded under its own key; the bake
# descends it again, so a table baked beside it is at or below it. A damaged one is an error.
mkdir -p "$dir/searched"
"$table" dump "$dir/a/sbn_0024.bin" > "$dir/searched/search_00024.txt"
"$bake" --sizes 24 --starts "$dir/searched" --hops 0 --out "$dir/withsearch" 2>"$dir/err" || say "searched start failed: $(tail -2 "$dir/err")"
grep -q '"searched_start"' "$dir/withsearch/manifest.json" || say "the searched start is not in the settings"
grep -q '"search:00024"' "$dir/withsearch/manifest.json" || say "the searched start is not a candidate"
python3 - "$dir/a/manifest.json" "$dir/withsearch/manifest.json" <<'PY' || say "the table is above its searched start"
import json, sys
e = [[t["energy"] for t in json.load(open(f))["tables"] if t["n"] == 24][0] for f in sys.argv[1:]]
sys.exit(0 if e[1] <= e[0] * (1 + 1e-9) else 1)
PY
printf '0 0 1\n' > "$dir/searched/search_00024.txt"
"$bake" --sizes 24 --starts "$dir/searched" --out "$dir/bad" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] && grep -q "search_00024.txt has 1 points" "$dir/err" || say "damaged searched start: exit $rc, $(cat "$dir/err")"
# Above 4096 a table is current only with the parent it records: the committed 8192 is kept,
# and re-baked (stopped here after 10 s: the write is transactional) once its recorded
# parent differs from the 2048 beside it.
committed=$(dirname "$0")/../../tables
cp -r "$committed" "$dir/big"
# The committed tables record the device that baked them, and a table from another device is
# not current (Debian 13's lavapipe, a GPU). The copy says this machine's device instead (the
# one the 24-point bake above recorded), so what is tested is the parent rule, not the device.
python3 - "$dir/big/manifest.json" "$dir/nostart/manifest.json" <<'PY' || say "test set-up: no device to carry over"
import json, sys
m, here = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
device = here["tables"][0]["tuning"]["settings"]["device"]
for t in m["tables"]:
    s = t["tuning"].get("settings", {})
    if "device" in s:
        s["device"] = device
json.dump(m, open(sys.argv[1], "w"), indent=2)
PY
"$bake" --sizes 8192 --out "$dir/big" 2>"$dir/logbig" || say "committed 8192: bake failed"
grep -q "N=8192 current, kept" "$dir/logbig" || say "committed 8192 not kept: $(cat "$dir/logbig")"
grep -q "N=2048 is added" "$dir/logbig" || say "the parent 2048 was not added"
python3 - "$dir/big/manifest.json" <<'PY' || say "test set-up: no parent record to change"
import json, sys
m = json.load(open(sys.argv[1]))
e = [t for t in m["tables"] if t["n"] == 8192][0]
e["tuning"]["parent"]["energy"] *= 1 + 1e-12
json.dump(m, open(sys.argv[1], "w"), indent=2)
PY
timeout 10 "$bake" --sizes 8192 --out "$dir/big" 2>"$dir/logbig2"
grep -q "N=8192 current, kept" "$dir/logbig2" && say "8192 kept though its recorded parent differs"
# A parent record of the wrong type is input too: not current, no exception.
python3 - "$dir/big/manifest.json" <<'PY' || say "test set-up: no parent record to change"
import json, sys
m = json.load(open(sys.argv[1]))
[t for t in m["tables"] if t["n"] == 8192][0]["tuning"]["parent"]["energy"] = "x"
json.dump(m, open(sys.argv[1], "w"), indent=2)
PY
timeout 10 "$bake" --sizes 8192 --out "$dir/big" 2>"$dir/logbig3"
grep -q "N=8192 current, kept" "$dir/logbig3" && say "8192 kept with a parent energy that is not a number"
grep -qi "exception\|type_error" "$dir/logbig3" && say "a parent record of the wrong type threw: $(tail -2 "$dir/logbig3")"
rm -rf "$dir/big"

VK_DRIVER_FILES=/nonexistent/icd.json "$bake" --sizes 32 --out "$dir/nodev" >/dev/null 2>"$dir/err"; rc=$?
[ $rc -eq 2 ] || say "no Vulkan driver: exit $rc"
grep -q "mesa-vulkan-drivers" "$dir/err" || say "no Vulkan driver: message lacks the package: $(cat "$dir/err")"
[ -e "$dir/nodev" ] && say "no Vulkan driver: output directory created"
exit $fail
