#!/usr/bin/env bash
# Anchors for the committed tables (docs/best-known.md): R. Womersley's minimal-energy sets from
# the public spherepts collection (github.com/gradywright/spherepts, nodes/min_energy/meNNNNN.mat,
# read with scipy), each polished by the eq. 4 descent (sbn-descend, 3000 iterations), against
# the committed table's energy. Prints "n,table,womersley,womersley_polished" rows.
# usage: bash bench/best_known.sh BUILD_DIR SPHEREPTS_CHECKOUT [SIZES]   (default 32 ... 2048)
set -euo pipefail
build=$1; pts=$2; sizes=${3:-32 64 128 256 512 1024 2048}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "n,table,womersley,womersley_polished"
for n in $sizes; do
  f=$(printf "%s/nodes/min_energy/me%05d.mat" "$pts" "$n")
  python3 -c "import scipy.io,sys; x=scipy.io.loadmat(sys.argv[1])['x']; print('\n'.join('%.17g %.17g %.17g' % tuple(r[:3]) for r in x))" "$f" > "$tmp/me.txt"
  d=$(OMP_NUM_THREADS=1 "$build/src/sbn-descend" "$tmp/me.txt" --iterations 3000)
  table=$(python3 -c "import json,sys; m=json.load(open('tables/manifest.json')); print('%.9e' % [t['energy'] for t in m['tables'] if t['n']==int(sys.argv[1]) and not t['name'].startswith('sbn_progressive')][0])" "$n")
  echo "$n,$table,$(echo "$d" | sed 's/.*energy_before=\([^ ]*\).*/\1/'),$(echo "$d" | sed 's/.*energy_after=\([^ ]*\).*/\1/')"
done
