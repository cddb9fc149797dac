#!/usr/bin/env python3
"""Differential testing of swgl against Mesa (softpipe and llvmpipe).

Scenes are text lists of GL calls (see interp.c), generated at random,
run by one interpreter compiled against swgl and one against Mesa, and
compared with the metric of tests/capi.rs (a pixel is off when a channel
differs by more than 12, bad when off and no pixel of the other image in
its 3x3 neighbourhood matches, in both directions; an image fails when
more than 8 pixels are bad).

  difftest.py build                 compile interp against swgl and Mesa
  difftest.py gen N [SEED]          write N random scenes to WORK/scenes
  difftest.py run [SCENE...]        run scenes, classify, write WORK/results.txt
  difftest.py one SCENE             run one scene, print the comparison
  difftest.py min SCENE OUT         minimise a candidate scene (swgl differs
                                    from both Mesa drivers, which agree)
  difftest.py triage SCENE...       say which known class (repro_NN) explains
                                    each candidate, or UNEXPLAINED
  difftest.py toc SCENE OUT.c       turn a scene into a standalone C program

WORK is $DIFFTEST_WORK or /tmp/dt. The swgl library is copied to WORK first
(`build`), so a rebuild by someone else does not change it mid-run.
"""
import os
import random
import shutil
import struct
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
WORK = os.environ.get("DIFFTEST_WORK", "/tmp/dt")
TOL = 12
MAX_BAD = 8


# ---------------------------------------------------------------- running

def build():
    os.makedirs(WORK, exist_ok=True)
    shutil.copy(os.path.join(ROOT, "target/release/libswgl.so"), os.path.join(WORK, "libswgl.so"))
    src = os.path.join(HERE, "interp.c")
    subprocess.check_call(["cc", "-O1", "-Wall", "-I" + os.path.join(ROOT, "include"), src, "-o",
                           os.path.join(WORK, "interp_swgl"), "-L" + WORK, "-lswgl",
                           "-Wl,-rpath," + WORK, "-lm"])
    subprocess.check_call(["cc", "-O1", "-Wall", src, "-o", os.path.join(WORK, "interp_mesa"),
                           "-lOSMesa", "-lGLU", "-lm"])


IMPLS = {
    "swgl": ("interp_swgl", {}),
    "softpipe": ("interp_mesa", {"GALLIUM_DRIVER": "softpipe"}),
    "llvmpipe": ("interp_mesa", {"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "1"}),
}


def run_impl(impl, scene_path, tag):
    exe, env = IMPLS[impl]
    out = "%s.%s.%s.rgba" % (scene_path, tag, impl)
    e = dict(os.environ)
    e.update(env)
    try:
        p = subprocess.run([os.path.join(WORK, exe), scene_path, out], env=e, capture_output=True,
                           timeout=60)
    except subprocess.TimeoutExpired:
        return None, "timeout"
    if p.returncode != 0:
        return None, "exit %d: %s" % (p.returncode, p.stderr.decode(errors="replace")[-300:])
    with open(out, "rb") as f:
        data = f.read()
    os.unlink(out)
    nl = data.index(b"\n")
    w, h = map(int, data[:nl].split())
    rgba = data[nl + 1:nl + 1 + w * h * 4]
    depth = struct.unpack("%df" % (w * h), data[nl + 1 + w * h * 4:nl + 1 + w * h * 8]) \
        if len(data) >= nl + 1 + w * h * 8 else None
    return DImage(w, h, rgba, depth), p.stdout.decode(errors="replace")


class DImage(tuple):
    """(w, h, rgba bytes) plus .depth (floats, rows bottom to top)."""
    def __new__(cls, w, h, rgba, depth):
        t = tuple.__new__(cls, (w, h, rgba))
        t.depth = depth
        return t


DEPTH_TOL = float(os.environ.get("DT_DEPTH_TOL", "0.0005"))


def compare_depth(e, a):
    """Depth pixels differing by more than DEPTH_TOL with no match in the
    3x3 neighbourhood (both directions), like the colour metric."""
    if e.depth is None or a.depth is None or e.depth == a.depth:
        return 0, []
    w, h = e[0], e[1]
    ed, ad = e.depth, a.depth
    def near(img, x, y, v):
        for ny in range(max(0, y - 1), min(h - 1, y + 1) + 1):
            for nx in range(max(0, x - 1), min(w - 1, x + 1) + 1):
                if abs(img[ny * w + nx] - v) <= DEPTH_TOL:
                    return True
        return False
    def slope(img, x, y):
        v = img[y * w + x]
        m = 0.0
        for ny in range(max(0, y - 1), min(h - 1, y + 1) + 1):
            for nx in range(max(0, x - 1), min(w - 1, x + 1) + 1):
                m = max(m, abs(img[ny * w + nx] - v))
        return m
    bad = []
    for i in range(w * h):
        dd = abs(ed[i] - ad[i])
        if dd > DEPTH_TOL:
            x, y = i % w, i // w
            # a sub-pixel shift of a steep depth plane (different vertex
            # snapping) is not a bug: allow 1/8 of the local depth step
            if dd <= 0.125 * slope(ed, x, y) + DEPTH_TOL:
                continue
            if not (near(ad, x, y, ed[i]) and near(ed, x, y, ad[i])):
                bad.append((x, y))
    return len(bad), bad


def px(img, x, y):
    w, h, d = img
    i = (y * w + x) * 4
    return d[i:i + 4]


def diff(a, b):
    return max(abs(a[0] - b[0]), abs(a[1] - b[1]), abs(a[2] - b[2]), abs(a[3] - b[3]))


def neighbour_matches(img, x, y, p):
    w, h, _ = img
    for ny in range(max(0, y - 1), min(h - 1, y + 1) + 1):
        for nx in range(max(0, x - 1), min(w - 1, x + 1) + 1):
            if diff(px(img, nx, ny), p) <= TOL:
                return True
    return False


def compare(e, a):
    """Returns (bad, off, list of bad (x, y)) — y counted from the bottom."""
    if e[2] == a[2]:
        return 0, 0, []
    w, h, ed = e
    ad = a[2]
    bad, off, where = 0, 0, []
    for i in range(w * h):
        j = i * 4
        ep, ap = ed[j:j + 4], ad[j:j + 4]
        if ep == ap or diff(ep, ap) <= TOL:
            continue
        off += 1
        x, y = i % w, i // w
        if not (neighbour_matches(a, x, y, ep) and neighbour_matches(e, x, y, ap)):
            bad += 1
            where.append((x, y))
    return bad, off, where


def evaluate(scene_path, tag="r"):
    res = {}
    logs = {}
    for impl in IMPLS:
        img, log = run_impl(impl, scene_path, tag)
        res[impl] = img
        logs[impl] = log
    if res["softpipe"] is None or res["llvmpipe"] is None:
        return {"class": "mesa-error", "logs": logs}
    if res["swgl"] is None:
        return {"class": "swgl-crash", "logs": logs}
    sl = compare(res["softpipe"], res["llvmpipe"])
    ss = compare(res["softpipe"], res["swgl"])
    ls = compare(res["llvmpipe"], res["swgl"])
    mesa_agree = sl[0] <= MAX_BAD
    cls = "match"
    if not mesa_agree:
        cls = "mesa-disagree"
    elif ss[0] > MAX_BAD and ls[0] > MAX_BAD:
        cls = "CANDIDATE"
    elif ss[0] > MAX_BAD or ls[0] > MAX_BAD:
        cls = "one-driver"
    dsl = compare_depth(res["softpipe"], res["llvmpipe"])
    dss = compare_depth(res["softpipe"], res["swgl"])
    dls = compare_depth(res["llvmpipe"], res["swgl"])
    if cls == "match" and dsl[0] <= MAX_BAD and dss[0] > MAX_BAD and dls[0] > MAX_BAD:
        cls = "DEPTH-CANDIDATE"
    # error logs: compare the non-image lines of swgl and softpipe
    if logs["swgl"] != logs["softpipe"] and logs["swgl"] != logs["llvmpipe"] and cls in ("match",):
        cls = "log-differs"
    return {"class": cls, "sl": sl, "ss": ss, "ls": ls, "imgs": res, "logs": logs,
            "dsl": dsl, "dss": dss, "dls": dls}


# ---------------------------------------------------------------- generator

# Avoid generating the discrepancy classes already reported (repro_01..03),
# so that new classes stand out; DT_AVOID_KNOWN=0 turns this off.
AVOID_KNOWN = os.environ.get("DT_AVOID_KNOWN", "1") != "0"

# DT_MANY=1: 6..16 primitives with twice the state changes (dirty-state bugs)
MANY = os.environ.get("DT_MANY") == "1"

# DT_BIG=1: 150..400 primitives (several thousand commands: swgl's batching
# to its raster thread)
BIG = os.environ.get("DT_BIG") == "1"

# probability that a primitive of a perspective scene is a GLU quadric
QUADRIC_P = float(os.environ.get("DT_QUADRIC_P", "0.12"))

PALETTE = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1),
           (1, 0.5, 0), (0.5, 0, 1), (0, 0.5, 0.25)]
PRIMS = ["GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
         "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]
FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
         "GL_GEQUAL", "GL_ALWAYS"]


def fmt(v):
    if isinstance(v, str):
        return v
    if isinstance(v, int):
        return str(v)
    s = "%.6g" % v
    return s


class Gen:
    def __init__(self, rnd):
        self.r = rnd
        self.lines = []
        self.cw = False
        self.clip_on = False
        self.unfilled = False

    def c(self, *args):
        self.lines.append(" ".join(fmt(a) for a in args))

    def colour(self):
        r = self.r
        if r.random() < 0.7:
            return r.choice(PALETTE)
        return (round(r.random(), 3), round(r.random(), 3), round(r.random(), 3))

    def colour_call(self):
        """glColor3f, or glColor4f with some alpha (alpha is stored, not blended)."""
        c = self.colour()
        if self.r.random() < 0.2:
            self.alpha_used = True
            self.c("glColor4f", *c, self.r.choice([0, 0.25, 0.5, 1, round(self.r.random(), 3)]))
        elif AVOID_KNOWN and getattr(self, "alpha_used", False):
            self.c("glColor4f", *c, 1)  # glColor3f after glColor4f: Mesa bug, repro_08
        else:
            self.c("glColor3f", *c)

    def scene(self):
        r = self.r
        W = r.choice([64, 64, 80, 96, 128])
        H = r.choice([48, 64, 64, 96])
        self.W, self.H = W, H
        self.c("size", W, H)
        # clear
        # The initial colour buffer is undefined (Mesa renders into its own
        # buffer, swgl into the caller's): always clear everything first.
        self.c("glClearColor", *[round(r.random(), 2) for _ in range(3)], r.choice([1, 1, 0, 0.5]))
        self.c("glClear", "GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT")
        if r.random() < 0.3:
            self.c("glClearColor", *[round(r.random(), 2) for _ in range(3)], 1)
        if r.random() < 0.3:
            self.c("glClearDepth", r.choice([0, 0.5, 1, 0.25, 0.75, -1, 2, 0.9999]))
        if r.random() < 0.15:
            self.scissor()
        if r.random() < 0.1:
            self.c("glColorMask", *[r.choice([0, 1, 1]) for _ in range(3)], 1)
        self.c("glClear", r.choice(["GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT"] * 4 +
                                   ["GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT",
                                    "GL_COLOR_BUFFER_BIT|GL_DEPTH_BUFFER_BIT|GL_STENCIL_BUFFER_BIT"]))
        self.c("glDisable", "GL_SCISSOR_TEST")
        self.c("glColorMask", 1, 1, 1, 1)
        self.c("glDisable", "GL_DITHER")
        # projection
        self.c("glMatrixMode", "GL_PROJECTION")
        self.c("glLoadIdentity")
        kind = r.choice(["ndc", "ndc4", "ortho", "pixels", "pixels", "frustum", "persp", "persp"])
        self.kind = kind
        if kind == "ortho":
            self.c("glOrtho", -r.uniform(1, 3), r.uniform(1, 3), -r.uniform(1, 3), r.uniform(1, 3),
                   r.choice([-1, -5, 0.5, -10]), r.choice([1, 5, 10, 2]))
        elif kind == "pixels":
            self.c("gluOrtho2D", 0, W, 0, H)
        elif kind == "frustum":
            n = r.choice([0.1, 0.5, 1, 1, 2])
            self.c("glFrustum", -n * r.uniform(0.5, 1.5), n * r.uniform(0.5, 1.5), -n * r.uniform(0.5, 1.5),
                   n * r.uniform(0.5, 1.5), n, r.choice([3, 5, 10, 100]))
        elif kind == "persp":
            self.c("gluPerspective", r.choice([30, 45, 60, 90, 120]), W / H * r.choice([1, 1, 0.5, 2]),
                   r.choice([0.1, 0.5, 1, 1]), r.choice([3, 5, 10, 100]))
        self.c("glMatrixMode", "GL_MODELVIEW")
        self.c("glLoadIdentity")
        if kind in ("frustum", "persp") and r.random() < 0.3:
            self.c("gluLookAt", r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(0, 2), 0, 0, -3, 0, 1, 0)
        elif r.random() < 0.1 and kind not in ("pixels",):
            self.c("glScalef", r.choice([-1, 1]) * r.uniform(0.5, 1.5), r.choice([-1, 1]) * r.uniform(0.5, 1.5),
                   r.choice([-1, 1]) * r.uniform(0.5, 1.5))
        elif r.random() < 0.05 and kind in ("ndc", "ndc4"):
            m = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
            for i in range(16):
                m[i] += round(r.uniform(-0.4, 0.4), 3)
            self.c("glLoadMatrixf", *m)
        elif r.random() < 0.2:
            if kind == "pixels":
                self.c("glTranslatef", W / 2, H / 2, 0)
                self.c("glRotatef", r.uniform(-180, 180), 0, 0, 1)
                self.c("glTranslatef", -W / 2, -H / 2, 0)
            else:
                self.c("glRotatef", r.uniform(-180, 180), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1))
        # viewport / depth range
        if r.random() < 0.3:
            self.viewport()
        if r.random() < 0.3:
            self.c("glDepthRange", r.choice([0, 0.25, 0.5, 1, -0.5]), r.choice([1, 0.75, 0.5, 0, 1.5]))
        nprims = r.randint(1, 5) if not MANY else r.randint(6, 16)
        if BIG:
            nprims = r.randint(150, 400)
        for _ in range(nprims):
            self.state_changes()
            if MANY:
                self.state_changes()
            start = len(self.lines)
            self.prim()
            if r.random() < 0.1:
                self.c("readpixel", r.randint(0, self.W - 1), r.randint(0, self.H - 1))
            if r.random() < 0.12:
                # invariance: the same primitive again, other colour, depth
                # test EQUAL or LEQUAL must pass wherever it was drawn
                block = [l for l in self.lines[start:] if not l.startswith("glColor")]
                self.c("glEnable", "GL_DEPTH_TEST")
                self.c("glDepthFunc", r.choice(["GL_EQUAL", "GL_LEQUAL"]))
                self.colour_call()
                self.lines += block
        if r.random() < 0.3:
            self.c("geterror")
        if r.random() < 0.2:
            self.c("checkbuf")

    def scissor(self):
        r = self.r
        self.c("glEnable", "GL_SCISSOR_TEST")
        self.c("glScissor", r.randint(-10, self.W), r.randint(-10, self.H), r.randint(0, self.W),
               r.randint(0, self.H))

    def viewport(self):
        r = self.r
        W, H = self.W, self.H
        v = r.choice(["partial", "off", "tiny", "big"])
        if v == "partial":
            x, y = r.randint(0, W // 2), r.randint(0, H // 2)
            self.c("glViewport", x, y, r.randint(8, W - x), r.randint(8, H - y))
        elif v == "off":
            self.c("glViewport", r.randint(-W, W), r.randint(-H, H), r.randint(W // 2, W * 2), r.randint(H // 2, H * 2))
        elif v == "tiny":
            self.c("glViewport", r.randint(0, W - 4), r.randint(0, H - 4), r.randint(1, 4), r.randint(1, 4))
        else:
            self.c("glViewport", -r.randint(0, W), -r.randint(0, H), W * 3, H * 3)

    def state_changes(self):
        r = self.r
        if r.random() < 0.5:
            self.c("glEnable" if r.random() < 0.7 else "glDisable", "GL_DEPTH_TEST")
            self.c("glDepthFunc", r.choice(FUNCS + ["GL_LESS"] * 4 + ["GL_LEQUAL"] * 2))
        if r.random() < 0.2:
            self.c("glDepthMask", r.choice([0, 1]))
        if r.random() < 0.3:
            self.c("glEnable" if r.random() < 0.7 else "glDisable", "GL_CULL_FACE")
            self.c("glCullFace", r.choice(["GL_BACK", "GL_FRONT", "GL_FRONT_AND_BACK"]))
        if r.random() < 0.2:
            self.cw = r.random() < 0.5
            self.c("glFrontFace", "GL_CW" if self.cw else "GL_CCW")
        if r.random() < 0.3:
            mode = r.choice(["GL_POINT", "GL_LINE", "GL_FILL"])
            if AVOID_KNOWN and self.clip_on:
                mode = "GL_FILL"  # repro_03
            self.unfilled = self.unfilled or mode != "GL_FILL"
            self.c("glPolygonMode", r.choice(["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"]), mode)
        if r.random() < 0.4:
            self.c("glShadeModel", r.choice(["GL_FLAT", "GL_SMOOTH"]))
        if r.random() < 0.3:
            self.c("glPointSize", r.choice([1, 1, 2, 3, 4, 5, 7.5, 0.5, 1.5, 10]))
        if r.random() < 0.3:
            self.c("glLineWidth", r.choice([1, 1, 2, 3, 4, 5, 0.5, 1.5, 2.5]))
        if r.random() < 0.15 and not (AVOID_KNOWN and self.unfilled):
            self.clip_on = True
            p = r.randint(0, 5)
            self.c("glClipPlane", "GL_CLIP_PLANE%d" % p, r.uniform(-1, 1), r.uniform(-1, 1),
                   r.uniform(-1, 1), r.uniform(-0.5, 0.5))
            self.c("glEnable", "GL_CLIP_PLANE%d" % p)
            if r.random() < 0.3:
                # the plane was fixed in eye space when specified
                self.c("glMatrixMode", "GL_MODELVIEW")
                if self.kind == "pixels":
                    self.c("glTranslatef", r.uniform(-10, 10), r.uniform(-10, 10), 0)
                else:
                    self.c("glRotatef", r.uniform(-60, 60), r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1))
        if r.random() < 0.1:
            self.scissor()
        if r.random() < 0.1:
            self.c("glColorMask", *[r.choice([0, 1, 1]) for _ in range(4)])
        if r.random() < 0.05:
            self.viewport()
        if r.random() < 0.05:
            self.c("glClear", r.choice(["GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT"]))

    def vertex(self):
        r = self.r
        k = self.kind
        W, H = self.W, self.H
        special = r.random()
        if k == "pixels":
            x, y = r.uniform(-W * 0.3, W * 1.3), r.uniform(-H * 0.3, H * 1.3)
            if special < 0.05:
                x *= r.choice([1e3, 1e6] if not AVOID_KNOWN else [1e3, 1e4])
            if r.random() < 0.5:
                q = r.choice([1, 2, 4])
                x, y = round(x * q) / q, round(y * q) / q
            return ["glVertex3f", x, y, r.uniform(-1.2, 1.2)]
        if k in ("ndc", "ortho"):
            s = 1.3 if k == "ndc" else 3
            x, y, z = r.uniform(-s, s), r.uniform(-s, s), r.uniform(-1.3, 1.3)
            if special < 0.05:
                x *= r.choice([1e4, 1e8, 1e-6] if not AVOID_KNOWN else [1e4, 1e6, 1e-6])  # huge: note in README
            return ["glVertex3f", x, y, z]
        if k == "ndc4":
            w = r.choice([1, 1, 2, 0.5, -1, -0.5, 0.01, r.uniform(-2, 2)])
            x, y, z = r.uniform(-1.3, 1.3), r.uniform(-1.3, 1.3), r.uniform(-1.2, 1.2)
            return ["glVertex4f", x * w, y * w, z * w, w]
        # perspective: eye z mostly in front, sometimes behind the eye
        z = -r.uniform(0.05, 12)
        if special < 0.1:
            z = r.uniform(-1, 2)
        if special > 0.97:
            z = -r.choice([1e3, 1e5])
        x, y = r.uniform(-1, 1) * abs(z), r.uniform(-1, 1) * abs(z)
        return ["glVertex3f", x, y, z]

    def prim(self):
        r = self.r
        if r.random() < 0.08:
            if self.kind == "pixels":
                v = [r.uniform(-10, self.W + 10), r.uniform(-10, self.H + 10),
                     r.uniform(-10, self.W + 10), r.uniform(-10, self.H + 10)]
            else:
                v = [r.uniform(-1.5, 1.5) for _ in range(4)]
            self.colour_call()
            self.c("glRectf", *v)
            return
        if r.random() < QUADRIC_P and self.kind in ("persp", "frustum"):
            self.c("glPushMatrix")
            self.c("glTranslatef", r.uniform(-1, 1), r.uniform(-1, 1), -r.uniform(2, 6))
            self.colour_call()
            self.c("gluQuadricDrawStyle", r.choice(["GLU_FILL", "GLU_LINE", "GLU_POINT", "GLU_SILHOUETTE"]))
            if r.random() < 0.3:
                self.c("gluQuadricOrientation", r.choice(["GLU_INSIDE", "GLU_OUTSIDE"]))
            q = r.choice(["sphere", "cyl", "disk", "pdisk"])
            if q == "sphere":
                self.c("gluSphere", r.uniform(0.3, 1.5), r.randint(3, 16), r.randint(2, 12))
            elif q == "cyl":
                self.c("gluCylinder", r.uniform(0, 1), r.uniform(0, 1), r.uniform(0.2, 2), r.randint(3, 16), r.randint(1, 5))
            elif q == "disk":
                self.c("gluDisk", r.uniform(0, 0.5), r.uniform(0.5, 1.5), r.randint(3, 16), r.randint(1, 4))
            else:
                self.c("gluPartialDisk", r.uniform(0, 0.5), r.uniform(0.5, 1.5), r.randint(3, 16), r.randint(1, 4),
                       r.uniform(-180, 360), r.uniform(-360, 360))
            self.c("glPopMatrix")
            return
        prim = r.choice(PRIMS)
        n = {"GL_POINTS": r.randint(1, 12), "GL_LINES": r.randint(2, 8),
             "GL_LINE_LOOP": r.randint(2, 6), "GL_LINE_STRIP": r.randint(2, 6),
             "GL_TRIANGLES": r.choice([3, 3, 6, 9, 4, 2]), "GL_TRIANGLE_STRIP": r.randint(3, 7),
             "GL_TRIANGLE_FAN": r.randint(3, 7), "GL_QUADS": r.choice([4, 4, 8, 5, 3]),
             "GL_QUAD_STRIP": r.choice([4, 6, 8, 5]), "GL_POLYGON": r.randint(3, 7)}[prim]
        if prim in ("GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON") and (
                r.random() < 0.9 or not os.environ.get("DT_NONCONVEX")):
            self.convex_prim(prim, n)
            return
        self.c("glBegin", prim)
        verts = []
        for i in range(n):
            if r.random() < 0.6 or i == 0:
                self.colour_call()
            if r.random() < 0.05:
                self.c("glEdgeFlag", r.choice([0, 1]))
            if verts and r.random() < 0.05 and not (AVOID_KNOWN and self.cw):  # repro_02
                v = r.choice(verts)  # degenerate: repeated vertex
            else:
                v = self.vertex()
            verts.append(v)
            self.c(*v)
        self.c("glEnd")
        self.c("glEdgeFlag", 1)


    def plane_frame(self):
        """A point and two axes of a random plane, in object coordinates."""
        r = self.r
        k = self.kind
        W, H = self.W, self.H
        if k == "pixels":
            c = [r.uniform(-W * 0.2, W * 1.2), r.uniform(-H * 0.2, H * 1.2), r.uniform(-1, 1)]
            s = r.uniform(3, W)
        elif k in ("ndc", "ndc4", "ortho"):
            c = [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)]
            s = r.uniform(0.1, 2)
        else:
            z = -r.uniform(0.5, 10) if r.random() < 0.9 else r.uniform(-1, 1)
            c = [r.uniform(-0.7, 0.7) * abs(z), r.uniform(-0.7, 0.7) * abs(z), z]
            s = r.uniform(0.2, 1) * max(1, abs(z))
        u = [r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-0.5, 0.5)]
        v = [-u[1] + r.uniform(-0.3, 0.3), u[0] + r.uniform(-0.3, 0.3), r.uniform(-0.5, 0.5)]
        if k in ("pixels", "ndc", "ndc4", "ortho"):
            v[2] = r.uniform(-0.3, 0.3)
        return c, [x * s for x in u], [x * s for x in v]

    def emit_planar(self, c, u, v, a, b):
        p = [c[i] + a * u[i] + b * v[i] for i in range(3)]
        if self.kind == "ndc4":
            self.c("glVertex4f", p[0], p[1], p[2], 1)
        else:
            self.c("glVertex3f", *p)

    def convex_prim(self, prim, n):
        """Convex planar quads / quad strips / polygons (non-convex ones are
        undefined in the spec, so they are not generated)."""
        import math
        r = self.r
        self.c("glBegin", prim)
        groups = n // 4 if prim == "GL_QUADS" else 1
        for _ in range(max(1, groups)):
            c, u, v = self.plane_frame()
            if prim == "GL_QUAD_STRIP":
                k = r.uniform(0.5, 1.5)
                s = 0.0
                for i in range(max(2, n // 2)):
                    for (a, b) in ((s - 0.5, -0.5), (k * s - 0.5, 0.5)):
                        # Known class (repro_01): swgl splits each quad of a
                        # strip along the other diagonal than Mesa, visible
                        # with smooth colours; DT_QSTRIP_COLOURS=1 tests it.
                        if (i == 0 and b < 0) or (r.random() < 0.6 and os.environ.get("DT_QSTRIP_COLOURS")):
                            self.colour_call()
                        self.emit_planar(c, u, v, a, b)
                    s += r.uniform(0.2, 1)
            else:
                m = 4 if prim == "GL_QUADS" else n
                ang = sorted(r.uniform(0, 2 * math.pi) for _ in range(m))
                if r.random() < 0.5:
                    ang = ang[::-1]
                e = r.uniform(0.3, 1)
                flags = r.random() < 0.15
                for t in ang:
                    if r.random() < 0.6 or t == ang[0]:
                        self.colour_call()
                    if flags:
                        self.c("glEdgeFlag", r.choice([0, 1]))
                    self.emit_planar(c, u, v, math.cos(t), e * math.sin(t))
        self.c("glEnd")
        self.c("glEdgeFlag", 1)


def gen(n, seed=1):
    d = os.path.join(WORK, "scenes")
    os.makedirs(d, exist_ok=True)
    paths = []
    for i in range(n):
        g = Gen(random.Random(seed * 100003 + i))
        g.scene()
        p = os.path.join(d, "s%d_%05d.txt" % (seed, i))
        with open(p, "w") as f:
            f.write("\n".join(g.lines) + "\n")
        paths.append(p)
    return paths


# ---------------------------------------------------------------- minimiser

def read_scene(p):
    with open(p) as f:
        return [l.rstrip("\n") for l in f if l.strip()]


def write_scene(p, lines):
    with open(p, "w") as f:
        f.write("\n".join(lines) + "\n")


def is_candidate(lines, tmp, mode):
    write_scene(tmp, lines)
    r = evaluate(tmp, "m")
    if mode == "image":
        return r["class"] == "CANDIDATE"
    return r["class"] == mode


def units(lines):
    """Removable units: Begin..End blocks as one, then single lines."""
    out = []
    i = 0
    while i < len(lines):
        if lines[i].startswith("glBegin"):
            j = i
            while j < len(lines) and not lines[j].startswith("glEnd"):
                j += 1
            out.append((i, j + 1))
            i = j + 1
        else:
            out.append((i, i + 1))
            i += 1
    return out


def block_prim(lines, i):
    for j in range(i, -1, -1):
        if lines[j].startswith("glEnd"):
            return None
        if lines[j].startswith("glBegin"):
            return lines[j].split()[1]
    return None


def in_quads(lines, i):
    return block_prim(lines, i) in ("GL_QUADS", "GL_QUAD_STRIP")


def in_poly(lines, i):
    return block_prim(lines, i) in ("GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")


TRANSFORMS = ("glMatrixMode", "glLoadIdentity", "glFrustum", "glOrtho", "gluPerspective", "gluLookAt",
              "gluOrtho2D", "glRotatef", "glTranslatef", "glScalef", "glPushMatrix", "glPopMatrix",
              "glLoadMatrixf", "glMultMatrixf")


def removable(lines, a, b):
    """Removing lines[a:b] must not make a convex quad or polygon non-convex
    (transforms matter under perspective) nor give a quad strip smooth
    colours (a known class, repro_01)."""
    has_poly = any(l.split()[0] == "glBegin" and l.split()[1] in ("GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON")
                   for l in lines)
    for k in range(a, b):
        name = lines[k].split()[0]
        if has_poly and name in TRANSFORMS:
            return False
        if name.startswith("glColor") and block_prim(lines, k) == "GL_QUAD_STRIP":
            return False
    return True


def minimise(path, out, mode="image"):
    lines = read_scene(path)
    tmp = out + ".tmp"
    if not is_candidate(lines, tmp, mode):
        print("not a candidate:", path)
        return False
    # keep "size" and the first full clear (the initial buffer is undefined)
    keep = next(i for i, l in enumerate(lines) if l.startswith("glClear "))
    # coarse pass for big scenes: drop runs of whole units (ddmin-like)
    chunk = max(1, len(units(lines)) // 2)
    while chunk >= 4:
        us = [u for u in units(lines) if u[0] > keep]
        k = len(us) - chunk
        progressed = False
        while k >= 0:
            a, b = us[k][0], us[min(k + chunk, len(us)) - 1][1]
            if all(removable(lines, x, y) for x, y in us[k:k + chunk]):
                trial = lines[:a] + lines[b:]
                if is_candidate(trial, tmp, mode):
                    lines = trial
                    us = [u for u in units(lines) if u[0] > keep]
                    progressed = True
            k -= chunk
        if not progressed:
            chunk //= 2
    changed = True
    while changed:
        changed = False
        # remove whole units (from the end, so indices stay valid), then lines inside blocks
        for level in ("units", "lines"):
            i = len(lines) - 1
            while i >= 1:
                if level == "units":
                    us = [u for u in units(lines) if u[0] <= i < u[1]]
                    a, b = us[0]
                else:
                    a, b = i, i + 1
                    if lines[i].startswith("glBegin") or lines[i].startswith("glEnd") or \
                            (lines[i].startswith("glVertex") and in_quads(lines, i)):
                        i -= 1
                        continue
                if a <= keep:
                    break
                if not removable(lines, a, b):
                    i = a - 1
                    continue
                trial = lines[:a] + lines[b:]
                if is_candidate(trial, tmp, mode):
                    lines = trial
                    changed = True
                i = a - 1
        # simplify numbers
        for i, l in enumerate(lines):
            if l.startswith("glVertex") and in_poly(lines, i):
                continue  # rounding could make a quad or polygon non-convex
            toks = l.split()
            for k in range(1, len(toks)):
                t = toks[k]
                try:
                    v = float(t)
                except ValueError:
                    continue
                for cand in (str(round(v)), "%.1f" % v, "%.2f" % v):
                    if cand == t or float(cand) == v:
                        continue
                    if cand.endswith(".0"):
                        cand = cand[:-2]
                    if toks[0] == "glVertex4f" and k == 4 and float(cand) == 0:
                        continue  # w = 0: division by zero, undefined
                    nt = toks[:k] + [cand] + toks[k + 1:]
                    trial = lines[:i] + [" ".join(nt)] + lines[i + 1:]
                    if is_candidate(trial, tmp, mode):
                        lines = trial
                        toks = nt
                        changed = True
                        break
    write_scene(out, lines)
    try:
        os.unlink(tmp)
    except OSError:
        pass
    return True


# ---------------------------------------------------------------- triage

def qstrip_as_mesa(lines):
    """GL_QUAD_STRIP blocks rewritten as GL_TRIANGLES split the way Mesa
    splits them (repro_01), keeping the provoking vertex and hiding the
    diagonal with edge flags."""
    out = []
    i = 0
    while i < len(lines):
        l = lines[i]
        if l == "glBegin GL_QUAD_STRIP":
            j = i + 1
            verts = []  # (state lines before it, vertex line)
            pend = []
            while not lines[j].startswith("glEnd"):
                if lines[j].startswith("glVertex"):
                    verts.append((pend, lines[j]))
                    pend = []
                else:
                    pend.append(lines[j])
                j += 1
            out.append("glBegin GL_TRIANGLES")
            # current colour per vertex: replay state lines cumulatively
            state = []
            vs = []
            for p, v in verts:
                state = state + [x for x in p if x.startswith("glColor")]
                vs.append((state[-1:] if state else [], v))
            for q in range(0, len(vs) - 3, 2):
                a, b, c, d = vs[q], vs[q + 1], vs[q + 2], vs[q + 3]
                for (cv, v), flag in ((a, 1), (b, 1), (d, 0), (c, 1), (a, 0), (d, 1)):
                    out += cv + ["glEdgeFlag %d" % flag, v]
            out.append("glEnd")
            out.append("glEdgeFlag 1")
            out += pend
            i = j + 1
            continue
        out.append(l)
        i += 1
    return out


def clip_unfilled_as_fill(lines):
    if not any(l.startswith("glEnable GL_CLIP_PLANE") for l in lines):
        return lines
    return [l.replace("GL_LINE", "GL_FILL").replace("GL_POINT", "GL_FILL") if l.startswith("glPolygonMode") else l
            for l in lines]


def no_huge(lines):
    out = []
    for l in lines:
        t = l.split()
        if t[0].startswith("glVertex") and any(abs(float(x)) >= 1e7 for x in t[1:]):
            t = t[:1] + [x if abs(float(x)) < 1e7 else ("1" if float(x) > 0 else "-1") for x in t[1:]]
            l = " ".join(t)
        out.append(l)
    return out


def colour3_as_4(lines):
    if not any(l.startswith("glColor4f") for l in lines):
        return lines
    return ["glColor4f" + l[len("glColor3f"):] + " 1" if l.startswith("glColor3f") else l for l in lines]


def triage(path):
    """Which known class explains a candidate (None: unexplained)."""
    lines = read_scene(path)
    tmp = path + ".tri"
    # repro_01: swgl given Mesa's quad-strip split must match Mesa
    if any(l == "glBegin GL_QUAD_STRIP" for l in lines):
        write_scene(tmp, qstrip_as_mesa(lines))
        sw, _ = run_impl("swgl", tmp, "t")
        sp, _ = run_impl("softpipe", path, "t")
        if sw and sp and compare(sp, sw)[0] <= MAX_BAD:
            return "repro_01 quad-strip split"
    for name, fn in (("repro_03 user-clip edges unfilled", clip_unfilled_as_fill),
                     ("repro_05 huge coordinates", no_huge),
                     ("repro_08 Mesa bug: glColor3f alpha", colour3_as_4)):
        new = fn(lines)
        if new != lines:
            write_scene(tmp, new)
            if evaluate(tmp, "t")["class"] != "CANDIDATE":
                return name
    return None


# ---------------------------------------------------------------- C output

C_HEAD = r'''#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Build: cc -Iinclude X.c -Ltarget/release -lswgl -Wl,-rpath,$PWD/target/release -lm
 *    or: cc X.c -lOSMesa -lGLU -lm   (GALLIUM_DRIVER=softpipe or llvmpipe)
 * Run:   ./X [OUT.pam]  prints the pixels listed in probe[] (x, y from the
 *        bottom-left, as glReadPixels counts) and the GL error. */
static void write_pam(const char *path, const unsigned char *px, int w, int h)
{
    FILE *f = fopen(path, "wb");
    int y;
    if (!f) return;
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", w, h);
    for (y = h - 1; y >= 0; y--) fwrite(px + (size_t)y * w * 4, 4, (size_t)w, f);
    fclose(f);
}
'''


def to_c(lines, probes=(), comment=""):
    W, H = 64, 64
    body = []
    for lineno, l in enumerate(lines, 1):
        t = ["0x" + x[5:] if x.startswith("GL_0x") else x for x in l.split()]
        name, a = t[0], t[1:]
        if name == "size":
            W, H = int(a[0]), int(a[1])
            continue
        if name == "glClipPlane":
            body.append("    { GLdouble eq[4] = { %s }; glClipPlane(%s, eq); }" % (", ".join(a[1:]), a[0]))
        elif name in ("glLoadMatrixf", "glMultMatrixf"):
            body.append("    { GLfloat m[16] = { %s }; %s(m); }" % (", ".join(a), name))
        elif name.startswith("gluQuadric") or name in ("gluSphere", "gluCylinder", "gluDisk", "gluPartialDisk"):
            body.append("    %s(q, %s);" % (name, ", ".join(a)))
        elif name == "geterror":
            prev = lines[lineno - 2].replace('"', "'") if lineno >= 2 else ""
            body.append('    printf("glGetError after %-40s 0x%%04x\\n", glGetError());' % (prev + ":"))
        elif name in ("get", "geti", "getb", "getd"):
            ty, fn, pf = {"get": ("GLfloat", "glGetFloatv", "%g"), "geti": ("GLint", "glGetIntegerv", "%d"),
                          "getb": ("GLboolean", "glGetBooleanv", "%d"),
                          "getd": ("GLdouble", "glGetDoublev", "%.9g")}[name]
            n = int(a[1])
            cast = "(double)" if name in ("get", "getd") else "(int)"
            body.append('    { %s v[32]; int k; for (k = 0; k < 32; k++) v[k] = (%s)-12345; %s(%s, v);'
                        ' printf("%s %s:"); for (k = 0; k < %d; k++) printf(" %s", %sv[k]); printf("\\n"); }'
                        % (ty, ty, fn, a[0], name, a[0], n, pf, cast))
        elif name == "readpixel":
            body.append('    { unsigned char p4[4] = { 1, 2, 3, 4 }; glReadPixels(%s, %s, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p4);'
                        ' printf("readpixel %s %s: %%d %%d %%d %%d\\n", p4[0], p4[1], p4[2], p4[3]); }' % (a[0], a[1], a[0], a[1]))
        elif name == "checkbuf":
            body.append('    { size_t k, nd = 0; glFinish(); glPixelStorei(GL_PACK_ALIGNMENT, 1);'
                        ' glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);'
                        ' for (k = 0; k < (size_t)w * h * 4; k++) nd += px[k] != buf[k];'
                        ' printf("checkbuf: %lu bytes differ\\n", (unsigned long)nd); }')
        elif name == "isenabled":
            body.append('    printf("isenabled %s: %%d\\n", glIsEnabled(%s));' % (a[0], a[0]))
        else:
            body.append("    %s(%s);" % (name, ", ".join(a)))
    probe_txt = ", ".join("{ %d, %d }" % p for p in probes) or "{ 0, 0 }"
    s = "/*\n" + "\n".join((" * " + c).rstrip() for c in comment.strip().splitlines()) + "\n */\n"
    s += C_HEAD
    s += "\nint main(int argc, char **argv)\n{\n"
    s += "    static const int probe[][2] = { %s };\n" % probe_txt
    s += "    const int w = %d, h = %d;\n" % (W, H)
    s += "    unsigned char *buf = malloc((size_t)w * h * 4), *px = malloc((size_t)w * h * 4);\n"
    s += "    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);\n"
    s += "    GLUquadric *q;\n    unsigned i;\n"
    s += "    if (!ctx || !buf || !px || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, w, h)) return 2;\n"
    s += "    q = gluNewQuadric();\n    (void)q;\n    glViewport(0, 0, w, h);\n"
    s += "\n".join(body) + "\n"
    s += "    glFinish();\n    glPixelStorei(GL_PACK_ALIGNMENT, 1);\n"
    s += "    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);\n"
    s += "    for (i = 0; i < sizeof probe / sizeof probe[0]; i++) {\n"
    s += "        const unsigned char *p = px + ((size_t)probe[i][1] * w + probe[i][0]) * 4;\n"
    s += '        printf("pixel (%d, %d): %d %d %d %d\\n", probe[i][0], probe[i][1], p[0], p[1], p[2], p[3]);\n'
    s += "    }\n"
    s += '    printf("glGetError: 0x%04x\\n", glGetError());\n'
    s += "    if (argc > 1) write_pam(argv[1], px, w, h);\n"
    s += "    gluDeleteQuadric(q);\n    OSMesaDestroyContext(ctx);\n    free(px);\n    free(buf);\n    return 0;\n}\n"
    return s


# ---------------------------------------------------------------- main

def summary_line(p, r):
    if "ss" in r:
        return "%s %s sp-lp=%d sp-sw=%d lp-sw=%d depth: sp-lp=%d sp-sw=%d lp-sw=%d" % (
            os.path.basename(p), r["class"], r["sl"][0], r["ss"][0], r["ls"][0], r["dsl"][0], r["dss"][0],
            r["dls"][0])
    return "%s %s %s" % (os.path.basename(p), r["class"], r["logs"])


def main():
    cmd = sys.argv[1]
    if cmd == "build":
        build()
    elif cmd == "gen":
        n = int(sys.argv[2])
        seed = int(sys.argv[3]) if len(sys.argv) > 3 else 1
        for p in gen(n, seed):
            print(p)
    elif cmd == "run":
        paths = sys.argv[2:] or sorted(
            os.path.join(WORK, "scenes", f) for f in os.listdir(os.path.join(WORK, "scenes")) if f.endswith(".txt"))
        counts = {}
        with ThreadPoolExecutor(max_workers=int(os.environ.get("JOBS", "2"))) as ex:
            results = list(ex.map(lambda p: (p, evaluate(p)), paths))
        with open(os.path.join(WORK, "results.txt"), "a") as f:
            for p, r in results:
                counts[r["class"]] = counts.get(r["class"], 0) + 1
                line = summary_line(p, r)
                f.write(line + "\n")
                if r["class"] != "match":
                    print(line)
        print("total", len(paths), counts)
    elif cmd == "one":
        r = evaluate(sys.argv[2])
        print(summary_line(sys.argv[2], r))
        for k in ("ss", "ls"):
            if k in r:
                print(k, "bad pixels (first 20):", r[k][2][:20])
        if "ss" in r and r["ss"][2]:
            for (x, y) in r["ss"][2][:8]:
                print("  (%d,%d) softpipe %s llvmpipe %s swgl %s" % (
                    x, y, tuple(px(r["imgs"]["softpipe"], x, y)), tuple(px(r["imgs"]["llvmpipe"], x, y)),
                    tuple(px(r["imgs"]["swgl"], x, y))))
        if "dss" in r and r["dss"][1]:
            for (x, y) in r["dss"][1][:8]:
                i = y * r["imgs"]["swgl"][0] + x
                print("  depth (%d,%d) softpipe %.7f llvmpipe %.7f swgl %.7f" % (
                    x, y, r["imgs"]["softpipe"].depth[i], r["imgs"]["llvmpipe"].depth[i], r["imgs"]["swgl"].depth[i]))
        for k, v in r["logs"].items():
            print(k, "log:", v.strip().replace("\n", " | "))
    elif cmd == "min":
        mode = sys.argv[4] if len(sys.argv) > 4 else "image"
        minimise(sys.argv[2], sys.argv[3], mode)
        print(open(sys.argv[3]).read())
    elif cmd == "triage":
        paths = sys.argv[2:]
        for p in paths:
            print(os.path.basename(p), triage(p) or "UNEXPLAINED")
    elif cmd == "toc":
        lines = read_scene(sys.argv[2])
        with open(sys.argv[3], "w") as f:
            f.write(to_c(lines))
    else:
        print(__doc__)


if __name__ == "__main__":
    main()
