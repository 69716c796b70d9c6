#!/bin/sh
# The 2D native valve restarted after a real contact (issue 22): the coarsest mesh of the valve
# mesh study (h_valve 1.6, h_leaflet 0.5, h 2.5 mm; contact at t = 0.371 s), dt 1 ms. One
# uninterrupted run to t = 0.40 s with a checkpoint at step 380 (9 ms after the contact, the
# valve closed), copied aside once step 381 is in the history; then a run resumed from that
# copy to 0.40 s in a directory that holds the first 380 rows (which a resumed run keeps), and
# the two histories compared column by column, the timing columns left out
# (compare_histories.py): the resumed 20 steps against the uninterrupted ones.
#
#   nice -n 10 benchmarks/reliability/valve_restart_after_contact.sh [FSILAB] [DIR]
set -eu
fsilab=${1:-build/fsilab}
dir=${2:-out/valve-restart-after-contact}
case=benchmarks/cases/valves/native-2d.yaml
mesh="--set geometry.parameters.h=0.0025 --set geometry.parameters.h_valve=0.0016"
mesh="$mesh --set geometry.parameters.h_leaflet=0.0005 --set output.fields=false"
mkdir -p "$dir/resumed"
"$fsilab" run $case $mesh --end 0.40 --set unified.checkpoint_interval=380 --set output.checkpoint_minutes=0 -o "$dir/whole" > "$dir/whole.log" 2>&1 &
run=$!
rows() { if [ -f "$1" ]; then wc -l < "$1"; else echo 0; fi; }
while [ "$(rows "$dir/whole/history.csv")" -le 381 ] && kill -0 $run 2> /dev/null; do sleep 1; done
cp "$dir/whole/checkpoint.h5" "$dir/checkpoint-380.h5"  # step 380's: the next is the last, at step 400
wait $run
head -n 381 "$dir/whole/history.csv" > "$dir/resumed/history.csv"
"$fsilab" run $case $mesh --end 0.40 --set unified.restart="$dir/checkpoint-380.h5" -o "$dir/resumed" \
  > "$dir/resumed.log" 2>&1
/usr/bin/python3 benchmarks/reliability/compare_histories.py "$dir/whole/history.csv" "$dir/resumed/history.csv"
