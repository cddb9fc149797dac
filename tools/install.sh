#!/usr/bin/env bash
# Installs swgl under a prefix (README, "Drop-in use"):
#   PREFIX/lib/libswgl.so, PREFIX/include/GL/*.h,
#   PREFIX/lib/pkgconfig/swgl.pc            (cc prog.c $(pkg-config --cflags --libs swgl)),
#   PREFIX/lib/swgl/                          the drop-in names (libGL.so.1, libGLU.so.1,
#                                             libglut.so.3, libOSMesa.so.8, ...) and their
#                                             .pc files in PREFIX/lib/swgl/pkgconfig.
# The drop-in names go to their own directory so that installing under /usr/local does not
# put swgl in front of the system's Mesa for every program: a program uses them with
# LD_LIBRARY_PATH=PREFIX/lib/swgl.
#
# Usage: tools/install.sh [PREFIX] [LIB]
#   PREFIX  default /usr/local
#   LIB     the libswgl.so to install (default target/release/libswgl.so, built if missing)
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
PREFIX=${1:-/usr/local}
LIB=${2:-$ROOT/target/release/libswgl.so}
[ -f "$LIB" ] || cargo build --release --lib
mkdir -p "$PREFIX/lib/pkgconfig" "$PREFIX/include/GL"
PREFIX=$(cd "$PREFIX" && pwd)
install -m 0755 "$LIB" "$PREFIX/lib/libswgl.so"
install -m 0644 "$ROOT"/include/GL/*.h "$PREFIX/include/GL/"
SWGL_INCLUDEDIR="$PREFIX/include" "$ROOT/tools/dropin.sh" "$PREFIX/lib/swgl" "$PREFIX/lib/libswgl.so" >/dev/null
# swgl.pc next to the library: -L and the rpath name PREFIX/lib.
sed -e "s|^libdir=.*|libdir=$PREFIX/lib|" "$PREFIX/lib/swgl/pkgconfig/swgl.pc" >"$PREFIX/lib/pkgconfig/swgl.pc"
echo "installed swgl in $PREFIX (pkg-config: PKG_CONFIG_PATH=$PREFIX/lib/pkgconfig; drop-in: LD_LIBRARY_PATH=$PREFIX/lib/swgl)"
