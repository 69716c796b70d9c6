#!/bin/sh
# Where each coupling strategy holds on the native valve: native-2d on its coarse mesh over the
# density ratio rho_s/rho_f (1: soft tissue, the default; 10; 100; 1000) and the time step, the
# valve's rapid opening (its first 20 ms, where the leaflets move fastest and explicit coupling
# meets its added mass), every strategy, into one compare directory; then its table, and the
# map (stability_density_ratio_dt.png: one panel per strategy over both parameters).
#
#   benchmarks/valves/stability_map.sh [FSILAB] [DIR]
set -eu
fsilab=${1:-build/fsilab}
dir=${2:-out/compare/native-2d-stability}
for rho in 1060 10600 106000 1060000; do
  "$fsilab" compare valves/native-2d --strategies unified,explicit,aitken,iqn-ils --dt 0.002,0.001,0.0005 \
    --set solid.rho=$rho --set time.end=0.02 --set output.fields=false \
    --set geometry.parameters.h_valve=0.0016 --set geometry.parameters.h_leaflet=0.0005 \
    --set geometry.parameters.h=0.0025 --no-charts -j "${JOBS:-1}" -o "$dir"
done
/usr/bin/python3 benchmarks/charts/compare_charts.py "$dir"
/usr/bin/python3 benchmarks/charts/stability_map.py "$dir/table.csv" --x density_ratio --y dt \
  -o "$dir/stability_density_ratio_dt.png"
