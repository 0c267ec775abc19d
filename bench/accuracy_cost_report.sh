#!/usr/bin/env bash
# What accuracy costs in time: runs sbn-accuracy-cost (lavapipe by default; pass device
# options after the build dir) and writes docs/accuracy-cost.md with plots in docs/accuracy/.
# usage: bash bench/accuracy_cost_report.sh [BUILD_DIR] [sbn-accuracy-cost options]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}; shift || true
out=$root/docs/accuracy
mkdir -p "$out"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
start=$(date -u '+%Y-%m-%d %H:%M UTC')
# PLOT_ONLY=1 redraws the plots and the page from the existing CSV and summary.
if [ "${PLOT_ONLY:-0}" != 1 ]; then
  "$build/bench/sbn-accuracy-cost" --csv "$out/accuracy.csv" --markdown "$out/summary.md" "$@" 2>"$out/log.txt" >/dev/null
  cp "$out/summary.md" "$out/summary.keep"
fi
cp "$out/summary.keep" "$out/summary.md"
device=$("$build/src/sbn-gen" --list-devices | head -1)

plot() {  # N
  local n=$1
  gnuplot <<GP
set datafile separator ","
set terminal pngcairo size 1100,420 font ",10"
set output "$out/energy_$n.png"
set multiplot layout 1,2 title "N = $n: energy / (0.8936 N^{-3/4}) - 1"
set logscale xy; set grid; set key top right font ",8"
set xlabel "iterations"
plot for [c in "inverse-square,random,gpu-float32 inverse-square,random,cpu-double inverse-square,fibonacci,gpu-float32 inverse-square,fibonacci,cpu-double cosine,random,gpu-float32 cosine,random,cpu-double cosine,fibonacci,gpu-float32 cosine,fibonacci,cpu-double"] \
  "< awk -F, -v key=".c." '\$1==$n && (\$2\",\"\$3\",\"\$4)==key && \$5>0' $out/accuracy.csv" using 5:(\$8-1) with linespoints title c
set xlabel "seconds (wall, this machine)"
plot for [c in "inverse-square,random,gpu-float32 inverse-square,random,cpu-double inverse-square,fibonacci,gpu-float32 inverse-square,fibonacci,cpu-double cosine,random,gpu-float32 cosine,random,cpu-double cosine,fibonacci,gpu-float32 cosine,fibonacci,cpu-double"] \
  "< awk -F, -v key=".c." '\$1==$n && (\$2\",\"\$3\",\"\$4)==key && \$6>0' $out/accuracy.csv" using 6:(\$8-1) with linespoints title c
unset multiplot
GP
}
for n in $(tail -n +2 "$out/accuracy.csv" | cut -d, -f1 | sort -un); do plot "$n"; done

{
  echo "# What accuracy costs in time"
  echo
  echo "Made by \`bash bench/accuracy_cost_report.sh\` on $start; device for gpu-float32: $device;"
  echo "cpu-double is the double-precision CPU twin (src/simulation/cpu_twin.cpp, 2 OpenMP threads)."
  echo "Every run uses the default parameters (qs = 10 (1024/N)^0.625, dt = 1e-3, D = 1.6e-3,"
  echo "S = 0.95) with no early stop, from a seeded random start (seed 1) or spherical Fibonacci,"
  echo "and records the energy (eq. 4) at 25, 50, 100, ..., 1600 iterations. The twin is given"
  echo "at most 2e9 pair evaluations per run (fewer iterations at large N). Seconds are wall"
  echo "time of the simulation calls on this shared 2-core machine (energy evaluation excluded)."
  echo "\"within x%\" is the first checkpoint whose energy is within x% of the best energy any run"
  echo "reached at that N. Raw data: \`docs/accuracy/accuracy.csv\`."
  echo
  if [ -f "$root/bench/accuracy_cost_findings.md" ]; then cat "$root/bench/accuracy_cost_findings.md"; fi
  echo
  cat "$out/summary.md"
  echo
  for n in $(tail -n +2 "$out/accuracy.csv" | cut -d, -f1 | sort -un); do echo "![N = $n](accuracy/energy_$n.png)"; echo; done
} >"$root/docs/accuracy-cost.md.tmp"
mv "$root/docs/accuracy-cost.md.tmp" "$root/docs/accuracy-cost.md"
rm -f "$out/summary.md"
