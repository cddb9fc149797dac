#!/usr/bin/env bash
# Drop-in use of swgl in place of Mesa (README, "Drop-in use"): makes
#   DIR/libGL.so.1 libOpenGL.so.0 libGLU.so.1 libglut.so.3 libglut.so.3.12
#   libOSMesa.so.8 libOSMesa.so.6 (and the unversioned .so names)
# as symbolic links to libswgl.so, and DIR/pkgconfig/{swgl,gl,glu,glut,osmesa}.pc
# pointing at swgl's headers and library. A program built against Mesa then
# runs on swgl with LD_LIBRARY_PATH=DIR (one libswgl is loaded for all
# names: the dynamic loader sees the same file), and a build that asks
# pkg-config for gl, glu, glut or osmesa gets swgl with
# PKG_CONFIG_PATH=DIR/pkgconfig.
#
# Usage: tools/dropin.sh [DIR] [LIB]
#   DIR  where to put them (default target/release/dropin)
#   LIB  the libswgl.so to link to (default target/release/libswgl.so,
#        built with `cargo build --release` if missing)
# Environment: SWGL_INCLUDEDIR, the headers' directory the .pc files name
# (default the project's include/; tools/install.sh sets it).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
DIR=${1:-$ROOT/target/release/dropin}
LIB=${2:-$ROOT/target/release/libswgl.so}
if [ ! -f "$LIB" ]; then
    cargo build --release --lib
fi
[ -f "$LIB" ] || { echo "dropin: $LIB not found" >&2; exit 1; }
LIB=$(cd "$(dirname "$LIB")" && pwd)/$(basename "$LIB")
mkdir -p "$DIR/pkgconfig"
DIR=$(cd "$DIR" && pwd)
for name in libGL.so libGL.so.1 libOpenGL.so libOpenGL.so.0 libGLU.so libGLU.so.1 \
    libglut.so libglut.so.3 libglut.so.3.12 libOSMesa.so libOSMesa.so.8 libOSMesa.so.6; do
    ln -sfn "$LIB" "$DIR/$name"
done
INCLUDEDIR=${SWGL_INCLUDEDIR:-$ROOT/include}
PREFIX=$(dirname "$INCLUDEDIR")
VERSION=$(sed -n 's/^version *= *"\(.*\)"/\1/p' Cargo.toml | head -1)
pc() { # name description version libs
    cat >"$DIR/pkgconfig/$1.pc" <<PC
prefix=$PREFIX
includedir=$INCLUDEDIR
libdir=$DIR

Name: $1
Description: $2 (swgl, a CPU OpenGL 1.5 in place of Mesa)
Version: $3
Cflags: -I\${includedir}
Libs: -L\${libdir} -Wl,-rpath,\${libdir} $4
PC
}
# The versions of the APIs swgl stands in for (those of Debian 12's packages).
pc swgl "OpenGL 1.5, GLU 1.3, GLUT and OSMesa" "$VERSION" "-lswgl -lm"
pc gl "OpenGL" "1.2" "-lGL"
pc glu "OpenGL Utility library" "9.0.2" "-lGLU"
pc glut "GLUT (freeglut API, headless)" "3.4.0" "-lglut"
pc osmesa "Off-screen Mesa API" "8.0.0" "-lOSMesa"
ln -sfn "$LIB" "$DIR/libswgl.so"
echo "dropin: $DIR (LD_LIBRARY_PATH=$DIR, PKG_CONFIG_PATH=$DIR/pkgconfig)"
