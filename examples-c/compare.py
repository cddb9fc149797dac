#!/usr/bin/env python3
"""Compare two 8-bit RGB/RGBA PNGs (e.g. swgl's and Mesa's render of one example).

    python3 examples-c/compare.py a.png b.png [diff.png]

Prints how many pixels differ, how many of them by more than 2 levels in
some channel (a ±1 difference is colour rounding, invisible), by how much
at most, and the bounding box of the differences; with a third argument also writes a difference image
(differing pixels white, equal pixels a dimmed copy of a.png). Standard
library only; checks each chunk's CRC-32 and the zlib Adler-32 while reading.
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, w = 8, b"", None
    while pos < len(data):
        (n,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        (crc,) = struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])
        if zlib.crc32(kind + body) != crc:
            raise ValueError(f"{path}: bad CRC in {kind!r}")
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            if depth != 8 or ctype not in (2, 6) or body[12] != 0:
                raise ValueError(f"{path}: only 8-bit RGB/RGBA, non-interlaced")
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pr = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pr) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(w)])
        prev = line
    return w, h, rows


def write_png(path, w, h, rows):
    raw = b"".join(b"\0" + bytes(c for px in row for c in px) for row in rows)

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    wa, ha, a = read_png(sys.argv[1])
    wb, hb, b = read_png(sys.argv[2])
    if (wa, ha) != (wb, hb):
        sys.exit(f"sizes differ: {wa}x{ha} vs {wb}x{hb}")
    ndiff, nbig, maxd, box = 0, 0, 0, None
    out = []
    for y in range(ha):
        row = []
        for x in range(wa):
            d = max(abs(p - q) for p, q in zip(a[y][x], b[y][x]))
            if d:
                ndiff += 1
                nbig += d > 2
                maxd = max(maxd, d)
                box = (x, y, x, y) if box is None else (min(box[0], x), min(box[1], y), max(box[2], x), max(box[3], y))
                row.append((255, 255, 255))
            else:
                row.append(tuple(c // 4 for c in a[y][x]))
        out.append(row)
    print(f"{sys.argv[1]}: {ndiff} of {wa * ha} pixels differ ({100.0 * ndiff / (wa * ha):.2f}%), {nbig} by more than 2, "
          f"max channel difference {maxd}" + (f", in x {box[0]}..{box[2]}, y {box[1]}..{box[3]} (top-down)" if box else ""))
    if len(sys.argv) == 4:
        write_png(sys.argv[3], wa, ha, out)


if __name__ == "__main__":
    main()
