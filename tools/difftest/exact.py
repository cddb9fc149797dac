#!/usr/bin/env python3
"""Exact pixel-set comparison of single points / lines / triangles against
both Mesa drivers (the capi metric tolerates one-pixel edge differences;
this does not). Reports configurations where softpipe and llvmpipe agree
exactly and swgl does not.

  exact.py points|lines|tris|bigtris|neartie [N]
"""
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import difftest as d  # noqa: E402

HEAD = ["size 32 32", "glClearColor 0 0 0 0", "glClear GL_COLOR_BUFFER_BIT", "gluOrtho2D 0 32 0 32"]


def lit(img):
    w, h, data = img
    return frozenset((i % w, i // w) for i in range(w * h) if data[i * 4] > 0)


def run(lines, tag):
    path = os.path.join(d.WORK, "exact_%s.txt" % tag)
    d.write_scene(path, HEAD + lines)
    return {i: lit(d.run_impl(i, path, "e")[0]) for i in ("softpipe", "llvmpipe", "swgl")}


def cases(kind, n, rnd):
    for k in range(n):
        if kind == "points":
            s = rnd.choice([1, 2, 3, 4, 5, 6, 1.5, 2.5, 3.5])
            x, y = 10 + rnd.choice([0, 0.25, 0.5, 0.75, 0.1, 0.9]), 10 + rnd.choice([0, 0.25, 0.5, 0.75, 0.1, 0.9])
            yield "glPointSize %g; point (%g, %g)" % (s, x, y), ["glPointSize %g" % s, "glBegin GL_POINTS",
                                                                   "glVertex2f %g %g" % (x, y), "glEnd"]
        elif kind == "lines":
            wdt = rnd.choice([1, 1, 2, 3, 4, 1.5, 2.5])
            q = rnd.choice([1, 2, 4, 8])
            p = [round(rnd.uniform(4, 28) * q) / q for _ in range(4)]
            yield "glLineWidth %g; line (%g, %g)-(%g, %g)" % (wdt, *p), [
                "glLineWidth %g" % wdt, "glBegin GL_LINES", "glVertex2f %g %g" % (p[0], p[1]),
                "glVertex2f %g %g" % (p[2], p[3]), "glEnd"]
        elif kind == "neartie":
            # coordinates within 1/512 of pixel centres / pixel edges (snapping + tie rules)
            def c():
                return rnd.randint(4, 27) + rnd.choice([0, 0.5]) + rnd.choice([-1, 1]) * rnd.choice([0.0005, 0.001, 0.0015, 0])
            what = rnd.choice(["rect", "tri", "point", "line"])
            if what == "rect":
                p = (c(), c(), c(), c())
                yield "glRectf %g %g %g %g" % p, ["glRectf %g %g %g %g" % p]
            elif what == "tri":
                p = [c() for _ in range(6)]
                yield "triangle (%g, %g) (%g, %g) (%g, %g)" % tuple(p), [
                    "glBegin GL_TRIANGLES"] + ["glVertex2f %g %g" % (p[2 * i], p[2 * i + 1]) for i in range(3)] + ["glEnd"]
            elif what == "point":
                s = rnd.choice([1, 2, 3, 4])
                p = (c(), c())
                yield "glPointSize %d; point (%g, %g)" % (s, *p), ["glPointSize %d" % s, "glBegin GL_POINTS",
                                                                 "glVertex2f %g %g" % p, "glEnd"]
            else:
                p = (c(), c(), c(), c())
                yield "line (%g, %g)-(%g, %g)" % p, ["glBegin GL_LINES", "glVertex2f %g %g" % p[:2],
                                                     "glVertex2f %g %g" % p[2:], "glEnd"]
        elif kind == "bigtris":
            # vertices far outside the window (clipped by swgl, guard band in Mesa)
            p = []
            for _ in range(3):
                if rnd.random() < 0.6:
                    p += [round(rnd.uniform(-3000, 3000), 2), round(rnd.uniform(-3000, 3000), 2)]
                else:
                    p += [round(rnd.uniform(0, 32), 2), round(rnd.uniform(0, 32), 2)]
            yield "triangle (%g, %g) (%g, %g) (%g, %g)" % tuple(p), [
                "glBegin GL_TRIANGLES"] + ["glVertex2f %g %g" % (p[2 * i], p[2 * i + 1]) for i in range(3)] + ["glEnd"]
        else:
            q = rnd.choice([1, 2, 4, 8])
            p = [round(rnd.uniform(2, 30) * q) / q for _ in range(6)]
            yield "triangle (%g, %g) (%g, %g) (%g, %g)" % tuple(p), [
                "glBegin GL_TRIANGLES"] + ["glVertex2f %g %g" % (p[2 * i], p[2 * i + 1]) for i in range(3)] + ["glEnd"]


def main():
    kind = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 100
    rnd = random.Random(int(os.environ.get("SEED", "1")))
    stats = {"all equal": 0, "mesa differ": 0, "swgl=softpipe only": 0, "swgl=llvmpipe only": 0, "SWGL DIFFERS": 0}
    for label, lines in cases(kind, n, rnd):
        r = run(lines, kind)
        sp, lp, sw = r["softpipe"], r["llvmpipe"], r["swgl"]
        if sp == lp == sw:
            stats["all equal"] += 1
        elif sp == lp:
            stats["SWGL DIFFERS"] += 1
            print("SWGL DIFFERS: %s: mesa %d px, swgl %d px; only mesa %s; only swgl %s" % (
                label, len(sp), len(sw), sorted(sp - sw)[:6], sorted(sw - sp)[:6]))
        elif sw == sp:
            stats["swgl=softpipe only"] += 1
        elif sw == lp:
            stats["swgl=llvmpipe only"] += 1
        else:
            stats["mesa differ"] += 1
    print(kind, stats)


if __name__ == "__main__":
    main()
