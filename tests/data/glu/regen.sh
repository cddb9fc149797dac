#!/bin/sh
# Regenerate the Mesa GLU reference traces used by tests/glu_trace.rs.
# Needs gcc and Debian's libglu1-mesa-dev. Run from anywhere.
set -eu
dir=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# -rdynamic exports the interposing gl* definitions so libGLU binds to them.
gcc -O1 -Wall -Wextra -rdynamic -o "$tmp/trace_mesa" "$dir/trace_mesa.c" -lGLU -lm
for fam in sphere cylinder disk partialdisk clamp matrix project errors strings; do
    "$tmp/trace_mesa" "$fam" > "$dir/$fam.trace"
done
wc -l "$dir"/*.trace
