#!/usr/bin/env python3
"""Counts the hand-written blocks of six or more lines that occur more than once in the
repository's code (C/C++, GLSL, shell, Python, CMake; not the generated tables/ nor the
fuzz corpus). Lines are compared stripped; blank lines, lines without a letter or digit
and #include/import lines are skipped. A block counts as deliberate when a comment with
the word "deliberate" stands in it or in the five lines above one of its copies. Fails
(exit 1) when more than MAX_BLOCKS blocks remain or any of them is not marked deliberate.
  .ci/duplicates.py [--list]"""
import re
import subprocess
import sys

WINDOW = 6
MAX_BLOCKS = 4
PATTERNS = ["*.cpp", "*.h", "*.c", "*.comp", "*.glsl", "*.sh", "*.py", "*.cmake", "CMakeLists.txt", "*.in",
            ".ci/run"]
EXCLUDE = [":!:tables/", ":!:tests/fuzz/gltf_corpus/"]


def significant(line):
    s = line.strip()
    if not re.search(r"[A-Za-z0-9]", s):
        return None
    if s.startswith("#include") or s.startswith("import ") or s.startswith("from "):
        return None
    return s


def main():
    files = subprocess.run(["git", "ls-files", "--", *PATTERNS, *EXCLUDE], capture_output=True, text=True,
                           check=True).stdout.split()
    texts, lines = {}, {}  # per file: all lines; (text, original line number) of the significant ones
    windows = {}  # window text -> [(file, index into lines[file])]
    for f in files:
        try:
            raw = open(f, encoding="utf-8").read().split("\n")
        except (UnicodeDecodeError, FileNotFoundError):
            continue
        texts[f] = raw
        sig = [(s, k) for k, s in ((k, significant(l)) for k, l in enumerate(raw)) if s is not None]
        lines[f] = sig
        for i in range(len(sig) - WINDOW + 1):
            windows.setdefault(tuple(t for t, _ in sig[i:i + WINDOW]), []).append((f, i))
    # Union-find over (file, window start): copies of a window, and overlapping repeated windows.
    parent = {}

    def find(a):
        while parent.setdefault(a, a) != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    def union(a, b):
        parent[find(a)] = find(b)

    repeated = set()
    for occ in windows.values():
        if len(occ) > 1:
            for o in occ:
                repeated.add(o)
                union(o, occ[0])
    for f, i in repeated:
        if (f, i + 1) in repeated:
            union((f, i), (f, i + 1))
    groups = {}
    for o in repeated:
        groups.setdefault(find(o), []).append(o)
    blocks = []
    for members in groups.values():
        spans = {}  # file -> list of (first, last) original line numbers of its windows
        deliberate = False
        for f, i in members:
            first, last = lines[f][i][1], lines[f][i + WINDOW - 1][1]
            spans.setdefault(f, []).append((first, last))
            context = texts[f][max(0, first - 5):last + 1]
            if any("deliberate" in l.lower() for l in context):
                deliberate = True
        where = []
        for f, s in sorted(spans.items()):
            s.sort()
            merged = [list(s[0])]
            for a, b in s[1:]:
                if a <= merged[-1][1] + 1:
                    merged[-1][1] = max(merged[-1][1], b)
                else:
                    merged.append([a, b])
            where += [f"{f}:{a + 1}-{b + 1}" for a, b in merged]
        blocks.append((deliberate, sorted(where)))
    blocks.sort(key=lambda b: b[1])
    undeliberate = [b for b in blocks if not b[0]]
    if "--list" in sys.argv or len(blocks) > MAX_BLOCKS or undeliberate:
        for deliberate, where in blocks:
            print(("deliberate " if deliberate else "repeated   ") + " ".join(where))
    print(f"duplicates: {len(blocks)} repeated blocks of {WINDOW}+ lines ({len(blocks) - len(undeliberate)} marked "
          f"deliberate; at most {MAX_BLOCKS} allowed, all marked)")
    return 0 if len(blocks) <= MAX_BLOCKS and not undeliberate else 1


if __name__ == "__main__":
    sys.exit(main())
