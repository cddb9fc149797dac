#!/bin/sh
# Generate the reference images and logs of the C API tests with Mesa.
#
#   capi-tests/gen-refs.sh            all tests (capi-tests/*.c)
#   capi-tests/gen-refs.sh NAME ...   only these (NAME or NAME.c)
#
# Each test is compiled against the system Mesa headers and libraries
# (-lOSMesa before -lGLU, so GLU's gl* calls bind to OSMesa's GL), run with
# GALLIUM_DRIVER=softpipe, and its output is stored as capi-tests/ref/NAME.png
# (if it wrote an image) and capi-tests/ref/NAME.txt (its log). GLUT tests
# (marker "capi-test: glut" in their first lines) are linked with freeglut
# (-lglut -lGLU -lGL) and run under xvfb-run with Mesa's software renderer.
# DRIVER=llvmpipe capi-tests/gen-refs.sh ... uses another Gallium driver
# (for experiments only: the committed references are softpipe's).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
driver=${DRIVER:-softpipe}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$here/ref"

if [ $# -eq 0 ]; then
    set -- $(cd "$here" && ls *.c | sed 's/\.c$//')
fi

status=0
for arg in "$@"; do
    name=$(basename "$arg" .c)
    src="$here/$name.c"
    if [ ! -f "$src" ]; then
        echo "no such test: $src" >&2
        status=1
        continue
    fi
    out="$tmp/$name.out"
    mkdir -p "$out"
    # A test whose first lines say "capi-test: glut" uses GLUT: its reference
    # comes from freeglut + Mesa (GLX, software) under xvfb-run.
    if head -n 3 "$src" | grep -q 'capi-test: glut'; then
        libs="-lglut -lGLU -lGL -lm"
        # DRAW_USE_LLVM=0: Mesa 22.3's LLVM vertex path crashes (inside
        # LLVM) in feedback mode under GLX (glut_shapes_feedback).
        run="xvfb-run -a -s '-screen 0 1280x1024x24' env LIBGL_ALWAYS_SOFTWARE=1 DRAW_USE_LLVM=0"
    else
        libs="-lOSMesa -lGLU -lm"
        run=""
    fi
    if ! cc -O1 -Wall -Wno-unused-function -o "$tmp/$name" "$src" $libs; then
        echo "$name: compile failed" >&2
        status=1
        continue
    fi
    if ! eval GALLIUM_DRIVER=$driver LP_NUM_THREADS=1 timeout 60 $run '"$tmp/$name"' '"$out"'; then
        echo "$name: run failed" >&2
        status=1
        continue
    fi
    if [ -f "$out/image.pam" ]; then
        python3 - "$out/image.pam" "$here/ref/$name.png" <<'PY'
import struct, sys, zlib
src, dst = sys.argv[1], sys.argv[2]
data = open(src, 'rb').read()
end = data.index(b'ENDHDR\n') + len(b'ENDHDR\n')
hdr = dict(l.split(' ', 1) for l in data[:end].decode().splitlines()[1:-1])
w, h = int(hdr['WIDTH']), int(hdr['HEIGHT'])
assert hdr['DEPTH'] == '4' and hdr['MAXVAL'] == '255'
px = data[end:end + w * h * 4]
raw = b''.join(b'\0' + px[y * w * 4:(y + 1) * w * 4] for y in range(h))
def chunk(t, d):
    return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 6, 0, 0, 0))
png += chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b'')
open(dst, 'wb').write(png)
PY
    else
        rm -f "$here/ref/$name.png"
    fi
    cp "$out/log.txt" "$here/ref/$name.txt"
    echo "$name: ok"
done
exit $status
