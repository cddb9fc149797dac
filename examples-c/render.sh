#!/bin/sh
# Build libswgl, then compile and run every examples-c/*.c program against it.
#
#   examples-c/render.sh              all programs -> out/examples/NAME.png
#                                     (GLUT programs, marked on their first
#                                     line, run headless: their last frame)
#   examples-c/render.sh NAME ...     only these (NAME or NAME.c)
#   examples-c/render.sh --mesa ...   also build each program against the
#                                     system Mesa (-lOSMesa -lGLU, softpipe)
#                                     into out/examples/mesa/NAME.png and, if
#                                     python3 exists, print how many pixels
#                                     differ (examples-c/compare.py);
#                                     MESA_DRIVER=llvmpipe picks another
#                                     Gallium driver (default softpipe)
#
# Needs only a C compiler (cc, or $CC) and cargo. Works from any directory.
# The programs are linked with an rpath to the freshly built library, so they
# also run by hand: target/examples-c/NAME out.png
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
cc=${CC:-cc}
mesa=0
if [ "${1:-}" = "--mesa" ]; then
    mesa=1
    shift
fi

# 1. The library (cargo prints nothing new if it is up to date).
(cd "$root" && cargo build --release --lib)
target=${CARGO_TARGET_DIR:-$root/target}
case $target in /*) ;; *) target=$root/$target ;; esac
lib=$target/release
if [ ! -f "$lib/libswgl.so" ]; then
    echo "render.sh: $lib/libswgl.so was not built" >&2
    exit 1
fi

out=$root/out/examples
bin=$target/examples-c
mkdir -p "$out" "$bin"
[ $mesa -eq 1 ] && mkdir -p "$out/mesa" "$bin/mesa"

if [ $# -eq 0 ]; then
    set -- "$here"/*.c
fi

# 2. Each program: compile, run, print the PNG path.
status=0
for arg in "$@"; do
    name=$(basename "$arg" .c)
    src=$here/$name.c
    if [ ! -f "$src" ]; then
        echo "render.sh: no such program: $src" >&2
        status=1
        continue
    fi
    if ! "$cc" -std=c99 -O2 -Wall -Wextra -I"$root/include" "$src" -o "$bin/$name" \
            -L"$lib" -Wl,-rpath,"$lib" -lswgl -lm; then
        echo "render.sh: $name does not compile" >&2
        status=1
        continue
    fi
    # A GLUT program says so on its first line, with the environment of its
    # headless run: "/* render.sh: glut SWGL_FRAMES=N SWGL_KEYS=... */". Its
    # last frame goes to SWGL_OUTPUT.
    glut_env=$(head -n 1 "$src" | sed -n 's|^/\* render.sh: glut *||p')
    is_glut=0
    head -n 1 "$src" | grep -q 'render.sh: glut' && is_glut=1
    if [ $is_glut -eq 1 ]; then
        # shellcheck disable=SC2086  # the assignments split on spaces
        run() { env $glut_env SWGL_OUTPUT="$out/$name.png" "$bin/$name"; }
    else
        run() { "$bin/$name" "$out/$name.png"; }
    fi
    if run; then
        echo "$out/$name.png"
    else
        echo "render.sh: $name failed" >&2
        status=1
        continue
    fi
    if [ $mesa -eq 1 ] && [ $is_glut -eq 1 ]; then
        echo "render.sh: $name is a GLUT program: no Mesa build (freeglut needs a display)" >&2
    elif [ $mesa -eq 1 ]; then
        # -lOSMesa before -lGLU so that GLU's gl* calls bind to OSMesa's GL.
        if "$cc" -std=c99 -O2 -Wall -I"$here" "$src" -o "$bin/mesa/$name" -lOSMesa -lGLU -lm &&
                GALLIUM_DRIVER=${MESA_DRIVER:-softpipe} "$bin/mesa/$name" "$out/mesa/$name.png"; then
            echo "$out/mesa/$name.png"
            if command -v python3 >/dev/null 2>&1; then
                python3 "$here/compare.py" "$out/$name.png" "$out/mesa/$name.png" "$out/mesa/$name.diff.png" || status=1
            fi
        else
            echo "render.sh: $name failed with Mesa" >&2
            status=1
        fi
    fi
done
exit $status
