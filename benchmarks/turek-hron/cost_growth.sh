#!/bin/sh
# The cost growth (issue 21): CPU seconds per step of FSI3 against the dofs, one line per
# strategy, on levels 0–2, with the exponent of cost ~ dofs^p fitted per strategy. The window
# is the first 20 steps of 1 ms from rest: the same for every run, cheap enough for level 2, and
# early in the inflow's ramp, so the coupling schemes' iterations are those of a slowly moving
# flag (their count, and so their line's height, grows once the flag swings).
# Writes DIR/table.csv (fsilab compare) and DIR/cost_growth.png; the exponents to stdout.
#
#   benchmarks/turek-hron/cost_growth.sh [FSILAB] [DIR]
set -eu
fsilab=${1:-build/fsilab}
dir=${2:-out/cost-growth}
"$fsilab" compare turek-hron/fsi3 --strategies unified,iqn-ils,aitken --levels 0,1,2 --dt 0.001 \
  --set time.end=0.02 --set output.fields=false --set fem.degree=1 -o "$dir" -j 2 --no-charts
/usr/bin/python3 "$(dirname "$0")/../charts/cost_growth.py" "$dir/table.csv"
