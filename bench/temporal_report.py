#!/usr/bin/env python3
"""Report of bench/temporal_study.sh: per environment, K and sequence, the error of single
frames and of the running mean after T frames, as means over the repetitions with 95%
intervals (Student t), and each against the progressive table's (paired by repetition).
Usage: temporal_report.py ROWS.csv OUTDIR  -> OUTDIR/temporal_summary.csv, OUTDIR/temporal.svg
"""
import csv
import math
import statistics
import sys
from collections import defaultdict

T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228,
       11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 16: 2.120, 20: 2.086, 30: 2.042}


def ci(xs):
    m = statistics.mean(xs)
    if len(xs) < 2:
        return m, float("nan")
    t = T95.get(len(xs) - 1, 1.96 if len(xs) > 31 else 2.05)
    return m, t * statistics.stdev(xs) / math.sqrt(len(xs))


def main():
    rows_path, out = sys.argv[1], sys.argv[2]
    frame = defaultdict(list)      # (env, k, seq, rep) -> frame rmse list
    mean = {}                      # (env, k, seq, rep, T) -> running-mean rmse
    for r in csv.DictReader(open(rows_path)):
        key = (r["env"], int(r["k"]), r["sequence"], int(r["repetition"]))
        frame[key].append(float(r["frame_rmse"]))
        mean[key + (int(r["frame"]),)] = float(r["mean_rmse"])
    envs = sorted({k[0] for k in frame})
    ks = sorted({k[1] for k in frame})
    seqs = ["sbn-progressive", "fibonacci-rotated", "sobol-owen", "random"]
    seqs = [s for s in seqs if any(k[2] == s for k in frame)]
    Ts = [1, 2, 4, 8, 16, 32, 64]
    lines = ["env,k,sequence,measure,T,mean,ci95,ratio_to_sbn,ratio_ci95,repetitions"]
    curves = {}
    for env in envs:
        for k in ks:
            reps = sorted({key[3] for key in frame if key[0] == env and key[1] == k})
            for s in seqs:
                per_rep = [statistics.mean(frame[(env, k, s, r)]) for r in reps]
                base = [statistics.mean(frame[(env, k, "sbn-progressive", r)]) for r in reps]
                m, h = ci(per_rep)
                rm, rh = ci([a / b for a, b in zip(per_rep, base)])
                lines.append(f"{env},{k},{s},frame,1,{m:.6g},{h:.3g},{rm:.4f},{rh:.4f},{len(reps)}")
                tmax = max(key[4] for key in mean if key[:3] == (env, k, s))
                curve = []
                for T in range(1, tmax + 1):
                    xs = [mean[(env, k, s, r, T)] for r in reps]
                    curve.append(statistics.mean(xs))
                    if T in Ts:
                        bs = [mean[(env, k, "sbn-progressive", r, T)] for r in reps]
                        m, h = ci(xs)
                        rm, rh = ci([a / b for a, b in zip(xs, bs)])
                        lines.append(f"{env},{k},{s},running-mean,{T},{m:.6g},{h:.3g},{rm:.4f},{rh:.4f},{len(reps)}")
                curves[(env, k, s)] = curve
    with open(f"{out}/temporal_summary.csv", "w") as f:
        f.write("\n".join(lines) + "\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("python3-matplotlib missing: wrote the CSV only")
        return
    fig, axes = plt.subplots(len(ks), len(envs), figsize=(4 * len(envs), 3.3 * len(ks)), squeeze=False)
    for i, k in enumerate(ks):
        for j, env in enumerate(envs):
            ax = axes[i][j]
            for s in seqs:
                c = curves[(env, k, s)]
                ax.plot(range(1, len(c) + 1), c, label=s, linewidth=1)
            ax.set_xscale("log", base=2); ax.set_yscale("log")
            ax.set_title(f"{env}, K = {k} a frame", fontsize=9)
            ax.set_xlabel("frames T"); ax.set_ylabel("RMSE of the mean of T frames")
            ax.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.tight_layout(); fig.savefig(f"{out}/temporal.svg")
    print("wrote", f"{out}/temporal_summary.csv", f"{out}/temporal.svg")


if __name__ == "__main__":
    main()
