#!/usr/bin/env python3
"""The paper's Table 1 / Figure 5 and Figure 6, redone with the tool itself: energy (eq. 4)
and other metrics of every peer set and of the baked tables for N = 32..4096, a log-log
plot with the conjectured optimum, the angular power spectrum and pair correlation at
N = 2048, and pictures of 2048-point sets. Writes docs/peers.md and docs/peers/*.png.

usage: python3 bench/peers_report.py [BUILD_DIR]   (needs gnuplot for the plots)
"""
import json
import os
import subprocess
import sys
import tempfile

build = sys.argv[1] if len(sys.argv) > 1 else "build"
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
out_dir = os.path.join(root, "docs", "peers")
os.makedirs(out_dir, exist_ok=True)
tmp = tempfile.mkdtemp(prefix="sbn-peers-")
env = dict(os.environ, XDG_RUNTIME_DIR=os.environ.get("XDG_RUNTIME_DIR", "/tmp"))
SIZES = [32, 64, 128, 256, 512, 1024, 2048, 4096]
# The named sets of src/sets/named_sets.def, in its order; HEALPix has its own sizes.
NAMED = [line.split("(", 1)[1].split(",", 1)[0]
         for line in open(os.path.join(root, "src", "sets", "named_sets.def")) if line.startswith("SBN_NAMED_SET(")]
PEERS = [m for m in NAMED if m != "healpix"]
HEALPIX = [48, 192, 768, 3072]


def run(*args):
    return subprocess.run(args, check=True, capture_output=True, text=True, env=env).stdout


def sbn_table(n):
    # The committed table of N points, by the manifest (not by re-typing the naming rule).
    with open(os.path.join(root, "tables", "manifest.json")) as f:
        bins = {t["n"]: next(x["file"] for x in t["files"] if x["kind"] == "bin")
                for t in json.load(f)["tables"] if not t.get("progressive")}
    return os.path.join(root, "tables", bins[n])


def points_file(method, n):
    path = os.path.join(tmp, f"{method}_{n}.txt")
    if not os.path.exists(path):
        if method == "sbn":
            with open(path, "w") as f:
                f.write(run(os.path.join(build, "src/sbn-table"), "dump", sbn_table(n)))
        else:
            run(os.path.join(build, "src/sbn-gen"), "--method", method, "--n", str(n), "--seed", "1", "--out", path)
    return path


def evaluate(files, *extra):
    return json.loads(run(os.path.join(build, "src/sbn-eval"), "--json", *extra, *files))


# Metrics of every set and size.
rows = []
sets = [("sbn", n) for n in SIZES] + [(m, n) for m in PEERS for n in SIZES] + [("healpix", n) for n in HEALPIX]
results = evaluate([points_file(m, n) for m, n in sets])
for (m, n), r in zip(sets, results):
    rows.append((m, n, r))

with open(os.path.join(out_dir, "energy.dat"), "w") as f:
    for m in ["sbn"] + PEERS + ["healpix"]:
        f.write(f"# {m}\n")
        for mm, n, r in rows:
            if mm == m:
                f.write(f"{n} {r['energy']:.8e}\n")
        f.write("\n\n")

# Spectrum and pair correlation at N = 2048.
spec_sets = ["sbn", "fibonacci", "random"]
spec = evaluate([points_file(m, 2048) for m in spec_sets], "--spectrum", "96", "--pcf", "60")
with open(os.path.join(out_dir, "spectrum.dat"), "w") as f:
    for m, r in zip(spec_sets, spec):
        f.write(f"# {m}\n")
        for l, p in enumerate(r["spectrum"]):
            if l > 0:
                f.write(f"{l} {p:.8e}\n")
        f.write("\n\n")
with open(os.path.join(out_dir, "pcf.dat"), "w") as f:
    for m, r in zip(spec_sets, spec):
        f.write(f"# {m}\n")
        e, g = r["pcf"]["edges"], r["pcf"]["g"]
        for k in range(len(g)):
            f.write(f"{0.5 * (e[k] + e[k + 1]):.6e} {g[k]:.6e}\n")
        f.write("\n\n")

# Front hemisphere (z > 0) of 2048- and 4096-point sets, orthographic, and a side view
# (y > 0, looking along y), where a lattice's rows of latitude would show.
for n in [2048, 4096]:
    for m in ["hammersley", "fibonacci", "sbn"]:
        with open(points_file(m, n)) as src, open(os.path.join(out_dir, f"points_{m}_{n}.dat"), "w") as dst, \
                open(os.path.join(out_dir, f"side_{m}_{n}.dat"), "w") as side:
            for line in src:
                x, y, z = map(float, line.split())
                if z > 0:
                    dst.write(f"{x} {y}\n")
                if y > 0:
                    side.write(f"{x} {z}\n")

names = {"sbn": "SBN (baked)", "fibonacci": "spherical Fibonacci", "hammersley": "Hammersley", "sobol": "Sobol",
         "lp": "LP (0,2)", "random": "random", "healpix": "HEALPix"}
for m in PEERS:
    names.setdefault(m, m)  # a set added to named_sets.def since: its own name
gp = f"""
set terminal pngcairo size 900,600 font ",11"
set output "{out_dir}/energy.png"
set logscale xy
set xlabel "N"; set ylabel "energy (eq. 4)"; set key top right; set grid
plot for [i=0:6] "{out_dir}/energy.dat" index i using 1:2 with linespoints title columnheader(1), \\
     0.8936*x**(-0.75) with lines dt 2 lw 2 title "0.8936 N^(-3/4)"
set output "{out_dir}/energy_ratio.png"
unset logscale y; set logscale x
set ylabel "energy / (0.8936 N^(-3/4))"; set yrange [0.99:1.5]
plot for [i=0:5] "{out_dir}/energy.dat" index i using 1:($2/(0.8936*$1**(-0.75))) with linespoints title columnheader(1)
set output "{out_dir}/spectrum.png"
unset logscale; set logscale y; set yrange [*:*]
set xlabel "l"; set ylabel "P(l)"
plot for [i=0:2] "{out_dir}/spectrum.dat" index i using 1:2 with lines title columnheader(1)
set output "{out_dir}/pcf.png"
unset logscale; set xlabel "angle (rad)"; set ylabel "g"
plot for [i=0:2] "{out_dir}/pcf.dat" index i using 1:2 with lines title columnheader(1)
set terminal pngcairo size 1200,800 font ",11"
unset key; unset grid; set size ratio -1; unset xlabel; unset ylabel; set xrange [-1:1]; set yrange [-1:1]
"""
for n in [2048, 4096]:
    gp += f"""set output "{out_dir}/points_{n}.png"
set multiplot layout 2,3
"""
    for view, label in [("points", "from the pole (z > 0)"), ("side", "from the side (y > 0)")]:
        for m, title in [("hammersley", "Hammersley"), ("fibonacci", "spherical Fibonacci"), ("sbn", "SBN (baked)")]:
            gp += f"""set title "{title}, N = {n}, {label}"; plot "{out_dir}/{view}_{m}_{n}.dat" with dots lc rgb "black"
"""
    gp += "unset multiplot\n"
# gnuplot reads the titles from the "# name" comment lines only with columnheader on a data
# line, so write the titles as the first data line instead.
for name in ["energy.dat", "spectrum.dat", "pcf.dat"]:
    path = os.path.join(out_dir, name)
    text = open(path).read().replace("# ", "")
    for key, label in names.items():
        text = text.replace(f"\n{key}\n", f"\n\"{label}\"\n")
    if text.split("\n", 1)[0] in names:
        text = f"\"{names[text.split(chr(10), 1)[0]]}\"\n" + text.split("\n", 1)[1]
    open(path, "w").write(text)
subprocess.run(["gnuplot"], input=gp, text=True, check=True)
for name in os.listdir(out_dir):
    if name.endswith(".dat"):
        os.remove(os.path.join(out_dir, name))

# Markdown.
by = {(m, n): r for m, n, r in rows}
lines = ["| N | " + " | ".join(names[m] for m in ["sbn"] + PEERS) + " | optimum 0.8936 N^-3/4 |",
         "|---|" + "---|" * (len(PEERS) + 2)]
for n in SIZES:
    cells = [f"{by[(m, n)]['energy']:.5e}" for m in ["sbn"] + PEERS]
    lines.append(f"| {n} | " + " | ".join(cells) + f" | {0.8936 * n ** -0.75:.5e} |")
energy_table = "\n".join(lines)
hp = "\n".join(f"| {n} | {by[('healpix', n)]['energy']:.5e} | {by[('healpix', n)]['energy_ratio']:.4f} |"
               for n in HEALPIX)
lines = ["| set | N | E / optimum | separation x sqrt(N) | covering x sqrt(N) | mesh ratio | cap discrepancy | "
         "polynomial rms error | cap_step rms error |", "|---|---|---|---|---|---|---|---|---|"]
for m in ["sbn"] + PEERS:
    for n in [256, 4096]:
        r = by[(m, n)]
        lines.append(f"| {names[m]} | {n} | {r['energy_ratio']:.4f} | {r['separation_scaled']:.3f} | "
                     f"{r['covering_scaled']:.3f} | {r['mesh_ratio']:.3f} | {r['cap_discrepancy']:.3e} | "
                     f"{r['integration']['polynomial']['rms']:.3e} | {r['integration']['cap_step']['rms']:.3e} |")
metrics_table = "\n".join(lines)
lines = ["| N | " + " | ".join(names[m] for m in ["sbn"] + PEERS) + " |", "|---|" + "---|" * (len(PEERS) + 1)]
for n in SIZES:
    cells = []
    for m in ["sbn"] + PEERS:
        st = by[(m, n)]["structure"]
        flag = "**flagged**" if st["structured"] else ("not judged" if not st["roughness_judged"] else "pass")
        cells.append(f"{st['spectral_roughness']:.3f} {flag}")
    lines.append(f"| {n} | " + " | ".join(cells) + " |")
structure_table = "\n".join(lines)
doc = f"""# Peer point sets and the baked tables, compared

Made by `python3 bench/peers_report.py build` (sbn-gen for the peers with seed 1, the
committed `tables/` for SBN, `sbn-eval --json` for every metric, gnuplot for the plots).
Everything here is computed by the tool; nothing is copied from the paper.

## Energy (eq. 4), the paper's Table 1 and Figure 5 redone

{energy_table}

HEALPix centres (N = 12 k^2):

| N | energy | E / optimum |
|---|---|---|
{hp}

![energy](peers/energy.png)

![energy ratio](peers/energy_ratio.png)

## Other metrics at N = 256 and 4096

Separation and covering radius are geodesic (rad) times sqrt(N); mesh ratio = covering /
(separation / 2); cap discrepancy is a lower bound over 1024 centres and all heights;
integration errors are rms over 32 random rotations (see `src/metrics/`).

{metrics_table}

## Structure: spectral roughness (docs/structure.md)

Median |second difference of ln P(l)| over l = [0.5, 1.4] x 1.9 sqrt(N); above 0.55 a set is
flagged as carrying global order. It is judged from N = 512 on (below, the band is too
short: random points reach 0.7); the baked tables are also checked against their random
start (neighbour memory, in the manifest).

{structure_table}

## Blue noise: spectrum and pair correlation at N = 2048

P(l) = (1/N) sum_ij P_l(x_i . x_j): SBN and spherical Fibonacci both show the low-l hole of
blue noise; random points are flat at 1. The pair-correlation function g of SBN rises from
0 (no close pairs) with a single peak at the neighbour distance and no long-range ripples.

![spectrum](peers/spectrum.png)

![pair correlation](peers/pcf.png)

## The point sets (orthographic), like the paper's Figure 6

![2048 points](peers/points_2048.png)

![4096 points](peers/points_4096.png)

Every baked table starts from seeded random points (docs/baking.md). What the pictures show
in SBN is the local hexagonal order every equilibrium of a repulsive energy has, in
domains of different orientation with defect lines between them; Hammersley's and
Fibonacci's constructions show their axis (rows of latitude, spirals at the pole).
"""
with open(os.path.join(root, "docs", "peers.md"), "w") as f:
    f.write(doc)
print(energy_table)
