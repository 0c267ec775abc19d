#!/usr/bin/env python3
"""The rendering statistics from sbn-render-study's CSV: mean RMSE and SSIM with
95% confidence intervals over the rotations, paired comparisons of SBN against each peer
(the same rotations), log-log slopes of error against N, the reference's own error against
the smallest error it ranks, and SVG plots. Writes the block between the study markers of
the markdown file and the plots into its folder.

usage: python3 bench/render_study_report.py RESULTS.csv DOC.md PLOT_DIR [NOTE]
(needs numpy and scipy; bench/render_study.sh calls it)
"""
import csv
import math
import os
import sys
from collections import defaultdict

import numpy as np
from scipy import stats

NAMES = {"sbn": "SBN", "fibonacci": "Fibonacci", "hammersley": "Hammersley", "sobol": "Sobol", "lp": "LP",
         "random": "random"}
COLOURS = {"sbn": "#d62728", "fibonacci": "#1f77b4", "hammersley": "#2ca02c", "sobol": "#9467bd", "lp": "#8c564b",
           "random": "#7f7f7f"}
REGIMES = {"global": "one random rotation per image (a fixed orientation, drawn at random)",
           "pixel": "a random rotation per pixel (randomised QMC)"}


def ci95(x):
    x = np.asarray(x, float)
    if len(x) < 2:
        return float(x.mean()), float("nan")
    return float(x.mean()), float(stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / math.sqrt(len(x)))


def load(path):
    rows = list(csv.DictReader(open(path)))
    for r in rows:
        r["n"] = int(r["n"])
        r["rotation"] = int(r["rotation"])
        r["ssim"] = float(r["ssim"])
        r["rmse"] = float(r["rmse"])
    return rows


def svg_plot(path, title, series, xlabel, ylabel, logy=True, hline=None):
    """series: list of (label, colour, [(x, y, err)])"""
    w, h, ml, mr, mt, mb = 520, 360, 70, 130, 30, 45
    xs = [p[0] for _, _, pts in series for p in pts]
    ys = [p[1] for _, _, pts in series for p in pts if p[1] > 0 or not logy]
    if not xs or not ys:
        return
    fx = lambda x: math.log(x)
    fy = (lambda y: math.log(max(y, 1e-12))) if logy else (lambda y: y)
    x0, x1 = fx(min(xs)), fx(max(xs))
    y0, y1 = min(fy(y) for y in ys), max(fy(y) for y in ys)
    if hline is not None:
        y0, y1 = min(y0, fy(hline)), max(y1, fy(hline))
    if y1 - y0 < 1e-9:
        y0, y1 = y0 - 1, y1 + 1
    pad = 0.05 * (y1 - y0)
    y0, y1 = y0 - pad, y1 + pad
    X = lambda x: ml + (fx(x) - x0) / max(x1 - x0, 1e-9) * (w - ml - mr)
    Y = lambda y: mt + (y1 - fy(y)) / (y1 - y0) * (h - mt - mb)
    o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="11">',
         f'<rect width="{w}" height="{h}" fill="white"/>',
         f'<text x="{w / 2}" y="16" text-anchor="middle" font-size="12">{title}</text>',
         f'<rect x="{ml}" y="{mt}" width="{w - ml - mr}" height="{h - mt - mb}" fill="none" stroke="black"/>']
    for x in sorted(set(xs)):
        o.append(f'<text x="{X(x):.1f}" y="{h - mb + 14}" text-anchor="middle">{x:g}</text>')
    for k in range(6):
        v = y0 + (y1 - y0) * k / 5
        val = math.exp(v) if logy else v
        o.append(f'<text x="{ml - 4}" y="{Y(val) + 4:.1f}" text-anchor="end">{val:.3g}</text>')
        o.append(f'<line x1="{ml}" x2="{w - mr}" y1="{Y(val):.1f}" y2="{Y(val):.1f}" stroke="#ddd"/>')
    if hline is not None:
        o.append(f'<line x1="{ml}" x2="{w - mr}" y1="{Y(hline):.1f}" y2="{Y(hline):.1f}" stroke="black" '
                 'stroke-dasharray="4,3"/>')
    o.append(f'<text x="{(ml + w - mr) / 2}" y="{h - 8}" text-anchor="middle">{xlabel}</text>')
    o.append(f'<text x="14" y="{(mt + h - mb) / 2}" text-anchor="middle" '
             f'transform="rotate(-90 14 {(mt + h - mb) / 2})">{ylabel}</text>')
    for i, (label, colour, pts) in enumerate(series):
        pts = sorted(p for p in pts if p[1] > 0 or not logy)
        if not pts:
            continue
        o.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' %
                 (colour, " ".join(f"{X(x):.1f},{Y(y):.1f}" for x, y, _ in pts)))
        for x, y, e in pts:
            if e == e and e > 0:
                lo, hi = (y - e, y + e)
                o.append(f'<line x1="{X(x):.1f}" x2="{X(x):.1f}" y1="{Y(max(lo, 1e-12) if logy else lo):.1f}" '
                         f'y2="{Y(hi):.1f}" stroke="{colour}"/>')
            o.append(f'<circle cx="{X(x):.1f}" cy="{Y(y):.1f}" r="2.5" fill="{colour}"/>')
        o.append(f'<line x1="{w - mr + 10}" x2="{w - mr + 30}" y1="{mt + 12 + 16 * i}" y2="{mt + 12 + 16 * i}" '
                 f'stroke="{colour}" stroke-width="2"/>')
        o.append(f'<text x="{w - mr + 34}" y="{mt + 16 + 16 * i}">{label}</text>')
    o.append("</svg>")
    open(path, "w").write("\n".join(o) + "\n")


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    rows = load(sys.argv[1])
    doc, plot_dir = sys.argv[2], sys.argv[3]
    note = sys.argv[4] if len(sys.argv) > 4 else ""
    os.makedirs(plot_dir, exist_ok=True)
    by = defaultdict(dict)  # (scene, env, regime, set, n) -> {rotation: (rmse, ssim)}
    refcheck = {}
    for r in rows:
        if r["regime"] == "reference-check":
            refcheck[(r["scene"], r["env"])] = r
            continue
        by[(r["scene"], r["env"], r["regime"], r["set"], r["n"])][r["rotation"]] = (r["rmse"], r["ssim"])
    scenes = sorted({k[0] for k in by})
    envs = sorted({k[1] for k in by})
    sets = [s for s in NAMES if any(k[3] == s for k in by)]
    sizes = sorted({k[4] for k in by})
    rots = sorted({rot for k, v in by.items() if k[2] == "global" for rot in v})
    out = []
    P = out.append

    def table_head(first, names):  # a markdown table's first two lines
        P(f"| {first} | " + " | ".join(names) + " |")
        P("|---|" + "---|" * len(names))

    def rmse_tally(regime, peer, keys):  # SBN against peer over (scene, env, n): better / tie / worse
        t = [0, 0, 0]
        for scene, env, n in keys:
            a, b = by.get((scene, env, regime, "sbn", n)), by.get((scene, env, regime, peer, n))
            if not a or not b:
                continue
            common = sorted(set(a) & set(b))
            m, e = ci95([a[r][0] - b[r][0] for r in common])
            t[0 if m + e < 0 else 2 if m - e > 0 else 1] += 1
        return f"{t[0]} / {t[1]} / {t[2]}"
    P(f"Written by `python3 bench/render_study_report.py` from {len(rows)} rows: scenes {', '.join(scenes)}; "
      f"environments {', '.join(envs)}; sets {', '.join(NAMES[s] for s in sets)}; N = "
      f"{', '.join(map(str, sizes))}; {len(rots)} rotations per case. {note}")
    P("")

    # The reference's own error against the smallest error it ranks.
    P("**The reference's own error** (RMSE and SSIM of the reference against the check reference with 4x the")
    P("directions and 4 x 4 sub-texels; the smallest mean RMSE it ranks; their ratio, which should be at most 0.1):")
    P("")
    P("| scene | environment | reference s | reference RMSE | reference SSIM | smallest ranked RMSE | ratio |")
    P("|---|---|---|---|---|---|---|")
    worst_ratio = 0.0
    for (scene, env), r in sorted(refcheck.items()):
        means = [np.mean([v[0] for v in by[k].values()]) for k in by if k[0] == scene and k[1] == env]
        smallest = min(means) if means else float("nan")
        ratio = r["rmse"] / smallest if smallest > 0 else float("nan")
        worst_ratio = max(worst_ratio, ratio)
        P(f"| {scene} | {env} | {float(r['seconds']):.1f} | {r['rmse']:.3g} | {r['ssim']:.5f} | {smallest:.3g} | "
          f"{ratio:.3f}{' **over 0.1**' if ratio > 0.1 else ''} |")
    P("")

    slopes = defaultdict(list)  # (regime, set) -> slopes over scene/env
    for regime, what in REGIMES.items():
        P(f"### {what.capitalize()}")
        P("")
        P("Mean RMSE (linear) with 95% confidence interval over the rotations, per scene and environment; "
          "best mean in bold.")
        P("")
        for scene in scenes:
            for env in envs:
                if not any(k[:3] == (scene, env, regime) for k in by):
                    continue
                P(f"*{scene} / {env}*")
                P("")
                table_head("N", [NAMES[s] for s in sets])
                for n in sizes:
                    cells = []
                    means = {}
                    for s in sets:
                        v = by.get((scene, env, regime, s, n))
                        if v:
                            means[s] = ci95([x[0] for x in v.values()])
                    best = min(means, key=lambda s: means[s][0]) if means else None
                    for s in sets:
                        if s in means:
                            m, e = means[s]
                            t = f"{m:.4f} ± {e:.4f}"
                            cells.append(f"**{t}**" if s == best else t)
                        else:
                            cells.append("")
                    P(f"| {n} | " + " | ".join(cells) + " |")
                P("")
                for s in sets:
                    pts = [(n, np.mean([x[0] for x in by[(scene, env, regime, s, n)].values()])) for n in sizes
                           if (scene, env, regime, s, n) in by]
                    if len(pts) >= 2:
                        slope = np.polyfit(np.log([p[0] for p in pts]), np.log([p[1] for p in pts]), 1)[0]
                        slopes[(regime, s)].append(slope)
        # SSIM summary, averaged over scenes and environments.
        P("Mean SSIM over all scenes and environments (each case's mean over the rotations, then averaged):")
        P("")
        table_head("N", [NAMES[s] for s in sets])
        for n in sizes:
            cells = []
            for s in sets:
                vals = [np.mean([x[1] for x in by[k].values()]) for k in by if k[2] == regime and k[3] == s and k[4] == n]
                cells.append(f"{np.mean(vals):.4f}" if vals else "")
            P(f"| {n} | " + " | ".join(cells) + " |")
        P("")

        # Paired comparisons: SBN minus peer, the same rotation seeds.
        P("**Paired, SBN against each peer** (the same rotations): in how many cases (scene x environment x N) the "
          "mean RMSE difference's 95% CI lies below zero (SBN better), above (SBN worse), or spans it (tie); "
          "then SBN's wins over all paired images; then the same for SSIM.")
        P("")
        P("| peer | RMSE: better / tie / worse | images SBN lower RMSE | SSIM: better / tie / worse | "
          "images SBN higher SSIM |")
        P("|---|---|---|---|---|")
        for peer in sets:
            if peer == "sbn":
                continue
            tally = {"rmse": [0, 0, 0], "ssim": [0, 0, 0]}
            wins = {"rmse": [0, 0], "ssim": [0, 0]}
            for scene in scenes:
                for env in envs:
                    for n in sizes:
                        a, b = by.get((scene, env, regime, "sbn", n)), by.get((scene, env, regime, peer, n))
                        if not a or not b:
                            continue
                        common = sorted(set(a) & set(b))
                        for idx, key in ((0, "rmse"), (1, "ssim")):
                            d = [a[r][idx] - b[r][idx] for r in common]
                            if key == "ssim":
                                d = [-x for x in d]  # negative = SBN better for both
                            m, e = ci95(d)
                            tally[key][0 if m + e < 0 else 2 if m - e > 0 else 1] += 1
                            wins[key][0] += sum(x < 0 for x in d)
                            wins[key][1] += len(d)
            P(f"| {NAMES[peer]} | {tally['rmse'][0]} / {tally['rmse'][1]} / {tally['rmse'][2]} | "
              f"{wins['rmse'][0]} of {wins['rmse'][1]} | {tally['ssim'][0]} / {tally['ssim'][1]} / "
              f"{tally['ssim'][2]} | {wins['ssim'][0]} of {wins['ssim'][1]} |")
        P("")

        # The same tally per environment: the sun-size regime (sky12 against sky027) and each HDRI.
        P("Per environment (RMSE; better / tie / worse over scenes x N):")
        P("")
        peers = [p for p in sets if p != "sbn"]
        table_head("environment", [NAMES[p] for p in peers])
        for env in envs:
            cells = [rmse_tally(regime, peer, [(scene, env, n) for scene in scenes for n in sizes]) for peer in peers]
            P(f"| {env} | " + " | ".join(cells) + " |")
        P("")
        # Per N (pooled over scenes and environments): where along N SBN wins or loses.
        P("Per N (RMSE; better / tie / worse over scenes x environments):")
        P("")
        table_head("N", [NAMES[p] for p in peers])
        for n in sizes:
            cells = [rmse_tally(regime, peer, [(scene, env, n) for scene in scenes for env in envs]) for peer in peers]
            P(f"| {n} | " + " | ".join(cells) + " |")
        P("")
        # Plots: per environment, the geometric mean over scenes of the mean RMSE.
        for env in envs:
            series = []
            for s in sets:
                pts = []
                for n in sizes:
                    ms = [np.mean([x[0] for x in by[(scene, env, regime, s, n)].values()]) for scene in scenes
                          if (scene, env, regime, s, n) in by]
                    if ms:
                        pts.append((n, float(np.exp(np.mean(np.log(ms)))), float("nan")))
                series.append((NAMES[s], COLOURS[s], pts))
            name = f"rmse_{regime}_{env}.svg"
            svg_plot(os.path.join(plot_dir, name), f"{env}, {regime} rotation: RMSE vs N (geo. mean over scenes)",
                     series, "N (directions)", "mean RMSE")
        P("Plots (RMSE against N, log-log, geometric mean over the scenes): " +
          ", ".join(f"[{env}]({os.path.basename(plot_dir)}/rmse_{regime}_{env}.svg)" for env in envs))
        P("")
        # Paired ratio plot: SBN's RMSE over each peer's, per N, geometric mean over scenes and environments.
        series = []
        for peer in sets:
            if peer == "sbn":
                continue
            pts = []
            for n in sizes:
                ratios = []
                for scene in scenes:
                    for env in envs:
                        a, b = by.get((scene, env, regime, "sbn", n)), by.get((scene, env, regime, peer, n))
                        if a and b:
                            ratios.append(np.mean([v[0] for v in a.values()]) / np.mean([v[0] for v in b.values()]))
                if ratios:
                    pts.append((n, float(np.exp(np.mean(np.log(ratios)))), float("nan")))
            series.append((NAMES[peer], COLOURS[peer], pts))
        svg_plot(os.path.join(plot_dir, f"ratio_{regime}.svg"),
                 f"{regime} rotation: SBN's mean RMSE / peer's (below 1: SBN better)", series, "N (directions)",
                 "RMSE ratio", hline=1.0)
        P(f"![SBN against each peer, {regime}]({os.path.basename(plot_dir)}/ratio_{regime}.svg)")
        P("")

    P("**Slopes of log RMSE against log N** (least squares over N; median and range over the scenes and "
      "environments; Monte Carlo is -0.5):")
    P("")
    P("| set | " + " | ".join(REGIMES) + " |")
    P("|---|" + "---|" * len(REGIMES))
    for s in sets:
        cells = []
        for regime in REGIMES:
            v = slopes.get((regime, s), [])
            cells.append(f"{np.median(v):.2f} ({min(v):.2f} .. {max(v):.2f})" if v else "")
        P(f"| {NAMES[s]} | " + " | ".join(cells) + " |")
    P("")
    P("**As stored** (each set in its own orientation, one image per case; RMSE, geometric mean over scenes and "
      "environments):")
    P("")
    table_head("N", [NAMES[s] for s in sets])
    for n in sizes:
        cells = []
        for s in sets:
            vals = [v[0][0] for k, v in by.items() if k[2] == "stored" and k[3] == s and k[4] == n]
            cells.append(f"{float(np.exp(np.mean(np.log(vals)))):.4f}" if vals else "")
        P(f"| {n} | " + " | ".join(cells) + " |")
    P("")
    P(f"Largest ratio of reference error to smallest ranked error: {worst_ratio:.3f}.")

    text = "\n".join(out) + "\n"
    begin, end = "<!-- render-study:begin -->", "<!-- render-study:end -->"
    body = open(doc).read() if os.path.exists(doc) else f"{begin}\n{end}\n"
    if begin not in body:
        body += f"\n{begin}\n{end}\n"
    head, rest = body.split(begin, 1)
    tail = rest.split(end, 1)[1]
    tmp = doc + ".tmp"
    open(tmp, "w").write(head + begin + "\n" + text + end + tail)
    os.replace(tmp, doc)
    print(text)


if __name__ == "__main__":
    main()
