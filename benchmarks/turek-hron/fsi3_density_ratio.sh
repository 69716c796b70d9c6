#!/bin/sh
# The stability map of FSI3 over the density ratio: the solid's density scaled from the
# benchmark's rho_s = rho_f (ratio 1) to 10 and 100, every strategy, level 0, P1 solid, the
# first 0.5 s (the ramp, where explicit coupling fails at ratio 1), into one compare
# directory, then its table and charts (stability_density_ratio.png).
#
#   benchmarks/turek-hron/fsi3_density_ratio.sh [FSILAB] [DIR]
set -eu
fsilab=${1:-build/fsilab}
dir=${2:-out/compare/fsi3-density-ratio}
for rho in 1000 10000 100000; do
  "$fsilab" compare turek-hron/fsi3 --strategies unified,explicit,aitken,iqn-ils \
    --set solid.rho=$rho --set time.end=0.5 --set fem.degree=1 --set output.fields=false \
    --no-charts -j "${JOBS:-2}" -o "$dir"
done
/usr/bin/python3 benchmarks/charts/compare_charts.py "$dir"
