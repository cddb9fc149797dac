#!/bin/sh
# Minimise every CANDIDATE of WORK/results.txt into WORK/min/ (sequentially).
W=${DIFFTEST_WORK:-/tmp/dt}
mkdir -p "$W/min"
for s in $(grep ' CANDIDATE ' "$W/results.txt" | cut -d' ' -f1); do
    [ -f "$W/min/$s" ] && continue
    python3 "$(dirname "$0")/difftest.py" min "$W/scenes/$s" "$W/min/$s" > /dev/null
    echo "== $s"; cat "$W/min/$s"
done
