#!/bin/sh
# Minimise every CANDIDATE listed in RESULTS (default WORK/results.txt) into
# WORK/min/ (sequentially, skipping those already done).
W=${DIFFTEST_WORK:-/tmp/dt}
R=${1:-$W/results.txt}
mkdir -p "$W/min"
for s in $(grep ' CANDIDATE ' "$R" | cut -d' ' -f1); do
    [ -f "$W/min/$s" ] && continue
    python3 "$(dirname "$0")/difftest.py" min "$W/scenes/$s" "$W/min/$s" > /dev/null
    echo "== $s"; cat "$W/min/$s"
done
