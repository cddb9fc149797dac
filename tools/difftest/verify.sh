#!/bin/sh
# Compile every repro_NN.c against swgl (target/release) and Mesa, run them
# and say whether swgl prints the same as softpipe and llvmpipe.
#   tools/difftest/verify.sh [NN ...]
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ $# -eq 0 ]; then
    set -- $(cd "$here" && ls repro_*.c | sed 's/repro_\(.*\)\.c/\1/')
fi
for n in "$@"; do
    src="$here/repro_$n.c"
    cc -O1 -w -I"$root/include" "$src" -o "$tmp/s" -L"$root/target/release" -lswgl \
        -Wl,-rpath,"$root/target/release" -lm || { echo "$n: swgl build failed"; continue; }
    cc -O1 -w "$src" -o "$tmp/m" -lOSMesa -lGLU -lm || { echo "$n: mesa build failed"; continue; }
    "$tmp/s" > "$tmp/s.txt" 2>&1
    GALLIUM_DRIVER=softpipe "$tmp/m" > "$tmp/sp.txt" 2>/dev/null
    GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1 "$tmp/m" > "$tmp/lp.txt" 2>/dev/null
    title=$(sed -n '2s/^ \* //p' "$src" | cut -c1-60)
    if cmp -s "$tmp/s.txt" "$tmp/sp.txt" && cmp -s "$tmp/s.txt" "$tmp/lp.txt"; then
        echo "repro_$n: swgl = softpipe = llvmpipe   ($title)"
    else
        d=$(diff "$tmp/lp.txt" "$tmp/s.txt" | grep -c '^>')
        echo "repro_$n: swgl differs ($d lines vs llvmpipe)   ($title)"
    fi
done
