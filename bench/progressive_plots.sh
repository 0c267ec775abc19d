#!/usr/bin/env bash
# Every plot of docs/progressive.md in one command: the prefix-ratio and block-ratio plots of
# sbn_progressive_4096 against the greedy sequence, Owen-scrambled Sobol and random points
# (bench/progressive_figures.sh, under a minute), then the temporal-accumulation plot
# (bench/temporal_study.sh, about 10 minutes at REPETITIONS=12 RES=48 on 2 cores).
# Usage: [REPETITIONS=12] [RES=48] bash bench/progressive_plots.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
bash "$root/bench/progressive_figures.sh" "$build"
BUILD=$build REPETITIONS=${REPETITIONS:-12} RES=${RES:-48} bash "$root/bench/temporal_study.sh"
