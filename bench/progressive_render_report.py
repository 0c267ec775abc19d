#!/usr/bin/env python3
"""Summary of bench/progressive_render.sh's images: per map and regime, the log-log slope of
mean RMSE against K for each set, and the progressive table's RMSE over each other set's at
the same K, paired by rotation seed (geometric mean, 95% t interval on the logs).

usage: python3 bench/progressive_render_report.py docs/progressive/render_rows.csv (needs numpy, scipy)
"""
import csv
import math
import sys
from collections import defaultdict

import numpy as np
from scipy import stats

rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["regime"] in ("global", "pixel")]
by = defaultdict(dict)  # (env, regime, set, k) -> {rotation: rmse}
for r in rows:
    by[(r["env"], r["regime"], r["set"], int(r["n"]))][int(r["rotation"])] = float(r["rmse"])
envs = sorted({k[0] for k in by})
sets = ["sbn-progressive", "sbn", "sobol", "fibonacci", "random"]
print("| map | regime | set | slope of mean RMSE against K (16..256) |")
print("|---|---|---|---|")
for env in envs:
    for regime in ("global", "pixel"):
        for s in sets:
            ks = sorted(k for (e, g, ss, k) in by if (e, g, ss) == (env, regime, s))
            x = np.log([k for k in ks])
            y = np.log([np.mean(list(by[(env, regime, s, k)].values())) for k in ks])
            slope = np.polyfit(x, y, 1)[0]
            print(f"| {env} | {regime} | {s} | {slope:.2f} |")
print()
print("| map | regime | K | progressive / sbn | progressive / sobol | progressive / fibonacci |")
print("|---|---|---|---|---|---|")
for env in envs:
    for regime in ("global", "pixel"):
        for k in (16, 32, 64, 128, 256):
            cells = []
            for other in ("sbn", "sobol", "fibonacci"):
                a, b = by[(env, regime, "sbn-progressive", k)], by[(env, regime, other, k)]
                d = np.log([a[r] / b[r] for r in sorted(a) if r in b])
                m = d.mean()
                h = stats.t.ppf(0.975, len(d) - 1) * d.std(ddof=1) / math.sqrt(len(d))
                cells.append(f"{math.exp(m):.2f} [{math.exp(m - h):.2f}, {math.exp(m + h):.2f}]")
            print(f"| {env} | {regime} | {k} | " + " | ".join(cells) + " |")
