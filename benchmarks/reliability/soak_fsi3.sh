#!/bin/sh
# The soak of issue 22: Turek–Hron FSI3 on level 1 to t = 20 s, twice the benchmark's window,
# under one strategy (unified or iqn-ils), with the settings of the recorded 10 s runs
# (RESULTS.md, "Unified continuum": dt 1 ms, P1 solid, kappa2 0.1, the factorization kept while
# the iteration contracts). It runs in segments of 2 s, each resumed from the checkpoint the
# last one left, and keeps each segment's summary (summary-t<end>.json): the stress-state drift
# and the counters on record every 2 s, and a restart every 2000 steps on the way. Started
# again, it goes on from the last checkpoint (a killed soak loses at most the 10 minutes of wall
# clock between checkpoints). benchmarks/reliability/soak_report.py tabulates the segments.
#
#   nice -n 19 benchmarks/reliability/soak_fsi3.sh unified|iqn-ils [FSILAB] [DIR]
set -eu
strategy=$1
fsilab=${2:-build/fsilab}
dir=${3:-out/soak}/fsi3-l1-$strategy
case $strategy in
  unified) section=unified reuse="--set unified.refactor_contraction=0.25" ;;
  *) section=coupling reuse="--set fluid.nonlinear.refactor_contraction=0.25" ;;
esac
mkdir -p "$dir"
for end in 2 4 6 8 10 12 14 16 18 20; do
  [ -f "$dir/summary-t$end.json" ] && continue
  restart=""
  [ -f "$dir/checkpoint.h5" ] && restart="--set $section.restart=$dir/checkpoint.h5"
  "$fsilab" run turek-hron/fsi3 --strategy "$strategy" --level 1 --dt 0.001 --end "$end" \
    --set fem.degree=1 --set fluid.stabilization.kappa2=0.1 --set output.fields=false $reuse \
    --set "$section.checkpoint_interval=1000" $restart -o "$dir" >> "$dir/soak.log" 2>&1
  cp "$dir/summary.json" "$dir/summary-t$end.json"
done
