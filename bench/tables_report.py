#!/usr/bin/env python3
"""Markdown table of a baked table set: N, qs, energy, spherical Fibonacci, the paper's
Table 1, ratio to the conjectured optimum 0.8936 N^(-3/4). Reads manifest.json only.

usage: python3 bench/tables_report.py [tables/manifest.json] [docs/local-minimum.csv]
"""
import json
import sys

# Wong & Wong 2018, Table 1 (labelled x10^-3, the values are x10^-2): N -> (energy, qs).
PAPER = {64: (3.976e-2, 120), 128: (2.366e-2, 115), 256: (1.407e-2, 105),
         512: (0.837e-2, 115), 1024: (0.497e-2, 180), 2048: (0.296e-2, 170)}


def polished(path):
    """N -> energy after the local-minimum check's extra descent (bench/local_minimum_check.sh)."""
    try:
        with open(path) as f:
            rows = [line.strip().split(",") for line in f][1:]
        return {int(r[0]): float(r[2]) for r in rows if r and r[0].isdigit()}
    except OSError:
        return {}


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "tables/manifest.json"
    with open(path) as f:
        manifest = json.load(f)
    pol = polished(sys.argv[2] if len(sys.argv) > 2 else "docs/local-minimum.csv")
    print("| N | qs | energy | spherical Fibonacci | paper's SBN (qs) | ratio to optimum | ratio to polished | "
          "start | dynamics iterations | descent iterations | hops accepted | structure (roughness, memory) | seconds |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    # The plain tables; a progressive one (docs/progressive.md) has its own report in its tuning.
    for t in sorted((t for t in manifest["tables"] if not t.get("progressive")), key=lambda t: t["n"]):
        n, tuning = t["n"], t.get("tuning", {})
        paper = PAPER.get(n)
        paper_cell = f"{paper[0]:.4g} ({paper[1]})" if paper else "-"
        stages = {s.get("stage"): s for s in tuning.get("stages", [])}
        st = tuning.get("structure", {})
        ratio = f"{t['energy'] / pol[n]:.9f}" if n in pol else "-"
        dynamics = stages.get("paper-dynamics", {}).get("iterations", "-")
        descent = stages.get("eq4-descent", {}).get("iterations", "?")
        hops = stages.get("basin-hopping")
        hops_cell = f"{hops['accepted']} of {hops['steps']}" if hops else "-"
        c, o = tuning.get("crystal", {}), tuning.get("order_mixing", {})
        if not st.get("memory_judged", True):  # the stored order is judged (docs/baking.md)
            judged = "" if st.get("roughness_judged") else " (not judged)"
            rough = f"{st['spectral_roughness']:.3f}{judged}, " if n <= 4096 else ""
            structure = (f"{rough}{c.get('defects', '?')} defects, order z {o.get('z', float('nan')):.2f}, "
                         f"memory {st.get('neighbour_memory', float('nan')):.3f} (not judged): {st.get('verdict', '?')}")
        else:
            judged = "" if st.get("roughness_judged") else " (not judged)"
            structure = (f"{st.get('spectral_roughness', float('nan')):.3f}{judged}, "
                         f"{st.get('neighbour_memory', float('nan')):.3f}, {c.get('defects', '?')} defects: "
                         f"{st.get('verdict', '?')}")
        print(f"| {n} | {t['qs']:.4g} | {t['energy']:.7e} | {tuning.get('fibonacci_energy', float('nan')):.6e} | "
              f"{paper_cell} | {t['energy_ratio_to_optimum']:.5f} | {ratio} | {tuning.get('start', '?')} | "
              f"{dynamics} | {descent} | {hops_cell} | {structure} | {tuning.get('seconds', '?')} |")


if __name__ == "__main__":
    main()
