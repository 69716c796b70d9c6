#!/bin/sh
# The stability map of the added-mass model problem (benchmarks/cases/added-mass/model.yaml):
# every strategy over the density ratio rho_s/rho_f and the time step, into one compare
# directory, then its table and charts (stability_density_ratio_dt.png among them).
# About two minutes on two cores: each run is milliseconds, the time is process start-up.
#
#   benchmarks/added-mass/model_stability.sh [FSILAB] [DIR]
set -eu
fsilab=${1:-build/fsilab}
dir=${2:-out/compare/added-mass-model}
for ratio in 1 3 10 30 100 300 1000 10000; do
  "$fsilab" compare added-mass/model \
    --strategies unified,explicit,constant,aitken,iqn-ils,anderson \
    --dt 2e-4,1e-4,5e-5,2.5e-5 --set model.density_ratio=$ratio --no-charts -j 2 -o "$dir"
done
/usr/bin/python3 benchmarks/charts/compare_charts.py "$dir"
