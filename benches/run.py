#!/usr/bin/env python3
"""Time the same C scenes on swgl and on Mesa (llvmpipe 1 thread, llvmpipe N
threads, softpipe) and print a table of median ms/frame and swgl/Mesa ratios.

Usage: benches/run.sh [--quick] [--scene NAME[,NAME]] [--impl NAME[,NAME]]
                      [--runs K] [--frames N] [--target-ms MS] [--json FILE]
                      [--build-lib] [-v]
The swgl library is taken from target/release (or $SWGL_LIB_DIR).

See benches/README.md. Exits 0 even when swgl cannot be built or run (its
column shows n/a).
"""

import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

BENCH_DIR = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(BENCH_DIR)
SCENE_DIR = os.path.join(BENCH_DIR, "scenes")
BUILD_DIR = os.path.join(BENCH_DIR, "build")
SWGL_LIB_DIR = os.environ.get("SWGL_LIB_DIR") or os.path.join(ROOT, "target", "release")
SWGL_INCLUDE = os.path.join(ROOT, "include")

SCENES = ["fillrate", "smalltris", "midtris", "lines", "foliage", "mesh_elements", "list_tris",
          "lit_mesh", "fog_scene", "tex_planes", "tex_lightmap", "tex_upload", "accum_blur",
          "blend_quads", "shadow_volumes", "particles", "aa_lines", "gears", "lit_torus", "lit_torus_vbo", "lit_torus_list",
          "draw_pixels", "bitmap_text"]
# Cap on timed frames per run, so calibration never asks for absurd counts.
MAX_FRAMES = 200

# Environment variables that select or tune a Mesa driver; removed from
# every run and then set per implementation.
MESA_VARS = ["GALLIUM_DRIVER", "LP_NUM_THREADS", "LIBGL_ALWAYS_SOFTWARE",
             "MESA_LOADER_DRIVER_OVERRIDE", "GALLIUM_PRINT_OPTIONS", "LP_DEBUG"]


def nproc():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def implementations(base_dir=None):
    n = nproc()
    extra = [("swgl-base", "swgl-base", {}, None)] if base_dir else []
    return extra + [
        # name, build kind, extra env, substring the GL_RENDERER must contain
        ("swgl", "swgl", {}, None),
        ("llvmpipe-1t", "mesa", {"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "1"}, "llvmpipe"),
        ("llvmpipe-%dt" % n, "mesa", {"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": str(n)}, "llvmpipe"),
        ("softpipe", "mesa", {"GALLIUM_DRIVER": "softpipe"}, "softpipe"),
    ]


def log(msg):
    print(msg, file=sys.stderr, flush=True)


BASE_LIB_DIR = None  # --base DIR: a second libswgl.so to compare against


def compile_scene(scene, kind, verbose):
    """Build one scene; return the binary path or (None, reason)."""
    src = os.path.join(SCENE_DIR, scene + ".c")
    out_dir = os.path.join(BUILD_DIR, kind)
    os.makedirs(out_dir, exist_ok=True)
    out = os.path.join(out_dir, scene)
    cc = os.environ.get("CC", "cc")
    cmd = [cc, "-O2", "-I", SCENE_DIR]
    if kind in ("swgl", "swgl-base"):
        lib_dir = SWGL_LIB_DIR if kind == "swgl" else BASE_LIB_DIR
        lib = os.path.join(lib_dir, "libswgl.so")
        if not os.path.exists(lib):
            return None, "no %s" % os.path.relpath(lib, ROOT)
        cmd += ["-I", SWGL_INCLUDE, src, "-o", out, "-L", lib_dir, "-lswgl",
                "-Wl,-rpath," + lib_dir, "-lm"]
    else:
        cmd += [src, "-o", out, "-lOSMesa", "-lm"]
    if verbose:
        log("  $ " + " ".join(cmd))
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        undef = sorted(set(re.findall(r"undefined reference to `([^']+)'", p.stdout)))
        if undef:
            return None, "link failed: %d undefined symbol(s): %s%s" % (
                len(undef), ", ".join(undef[:4]), ", ..." if len(undef) > 4 else "")
        lines = [l for l in p.stdout.strip().splitlines() if "error" in l] or \
            p.stdout.strip().splitlines() or ["?"]
        return None, "compile failed: " + lines[0][:120]
    return out, None


def run_scene(binary, env_extra, frames, warmup, timeout):
    """Run a scene binary once; return a dict with ms, renderer, ... or error."""
    env = {k: v for k, v in os.environ.items() if k not in MESA_VARS}
    env.update(env_extra)
    cmd = [binary, str(frames), "--warmup", str(warmup)]
    try:
        p = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"error": "timeout after %.0f s" % timeout}
    except OSError as e:
        return {"error": str(e)}
    res = {"frames": frames}
    m = re.search(r"^ms_per_frame=([0-9.eE+-]+)\s*$", p.stdout, re.M)
    for key in ("renderer", "vendor", "threads", "checksum", "gl_error"):
        mm = re.search(r"^%s=(\S.*?)\s*$" % key, p.stderr, re.M)
        if mm:
            res[key] = mm.group(1)
    mm = re.search(r"mean=([0-9.]+),([0-9.]+),([0-9.]+) coverage=([0-9.]+)", p.stderr)
    if mm:
        res["mean"] = [float(mm.group(i)) for i in (1, 2, 3)]
        res["coverage"] = float(mm.group(4))
    if res.get("checksum"):
        res["checksum"] = res["checksum"].split()[0]
    if p.returncode != 0 or not m:
        tail = (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
        if p.returncode < 0:
            tail = "killed by signal %d" % -p.returncode
        res["error"] = tail[:100]
        return res
    res["ms"] = float(m.group(1))
    return res


def renderer_ok(impl_expect, renderer):
    r = (renderer or "").lower()
    if impl_expect is None:  # swgl: must not be a Mesa gallium driver
        return bool(r) and not any(s in r for s in ("llvmpipe", "softpipe", "swrast"))
    return impl_expect in r


def fmt_ms(v):
    if v is None:
        return "n/a"
    if v >= 100:
        return "%.0f" % v
    if v >= 10:
        return "%.1f" % v
    return "%.2f" % v


def fmt_ratio(a, b):
    if a is None or b is None or b <= 0:
        return "n/a"
    return "%.2f" % (a / b)


def print_table(headers, rows, left=(0,)):
    """Markdown table; columns whose index is in `left` are left-aligned."""
    widths = [max(len(str(r[i])) for r in [headers] + rows) for i in range(len(headers))]
    def line(cells):
        out = []
        for i, c in enumerate(cells):
            out.append(str(c).ljust(widths[i]) if i in left else str(c).rjust(widths[i]))
        return "| " + " | ".join(out) + " |"
    print(line(headers))
    print("|" + "|".join("-" * (w + 2) if i in left else "-" * (w + 1) + ":"
                         for i, w in enumerate(widths)) + "|")
    for r in rows:
        print(line(r))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help="2 runs, ~0.3 s per run (default: 5 runs, ~1.5 s per run)")
    ap.add_argument("--scene", action="append", default=[],
                    help="scene(s) to run, comma-separated or repeated: " + ",".join(SCENES))
    ap.add_argument("--impl", action="append", default=[],
                    help="implementation(s) to run: swgl,llvmpipe-1t,llvmpipe-Nt,softpipe (and swgl-base with --base)")
    ap.add_argument("--runs", type=int, help="runs per implementation (median is reported)")
    ap.add_argument("--frames", type=int, help="timed frames per run (default: calibrated)")
    ap.add_argument("--target-ms", type=float, help="calibrate frames so a run takes ~this long")
    ap.add_argument("--json", metavar="FILE", help="also write all results as JSON")
    ap.add_argument("--build-lib", action="store_true",
                    help="run `cargo build --release` first to (re)build libswgl.so")
    ap.add_argument("--base", metavar="DIR",
                    help="also time the libswgl.so in DIR (column swgl-base), e.g. a copy of an older build")
    ap.add_argument("-v", "--verbose", action="store_true", help="print every run")
    args = ap.parse_args()
    global BASE_LIB_DIR
    BASE_LIB_DIR = os.path.abspath(args.base) if args.base else None

    runs = args.runs or (2 if args.quick else 5)
    target_ms = args.target_ms or (300.0 if args.quick else 1500.0)
    scenes = [s for a in args.scene for s in a.split(",") if s] or SCENES
    for s in scenes:
        if s not in SCENES:
            ap.error("unknown scene %r (have: %s)" % (s, ", ".join(SCENES)))
    impls = implementations(BASE_LIB_DIR)
    if args.impl:
        want = [i for a in args.impl for i in a.split(",") if i]
        want = ["llvmpipe-%dt" % nproc() if w == "llvmpipe-Nt" else w for w in want]
        names = [i[0] for i in impls]
        for w in want:
            if w not in names:
                ap.error("unknown implementation %r (have: %s)" % (w, ", ".join(names)))
        impls = [i for i in impls if i[0] in want]

    if args.build_lib:
        log("building libswgl (cargo build --release) ...")
        p = subprocess.run(["cargo", "build", "--release"], cwd=ROOT)
        if p.returncode != 0:
            log("cargo build failed; swgl will be n/a if libswgl.so is missing")

    # Build.
    binaries = {}   # (scene, kind) -> path
    build_err = {}  # (scene, kind) -> reason
    kinds = sorted(set(i[1] for i in impls))
    log("building %d scene(s) for %s in %s" % (len(scenes), "+".join(kinds),
                                             os.path.relpath(BUILD_DIR, ROOT)))
    for s in scenes:
        for k in kinds:
            b, err = compile_scene(s, k, args.verbose)
            if b:
                binaries[(s, k)] = b
            else:
                build_err[(s, k)] = err
                log("  %s [%s]: %s" % (s, k, err))
    if any(k == "mesa" for k in kinds) and not any(k == "mesa" for (_, k) in binaries):
        log("no scene could be built against Mesa (is libosmesa6-dev installed?)")
        return 1

    results = {}  # (scene, impl) -> {"runs": [...], "frames": n, "error": str}
    t_start = time.monotonic()
    for s in scenes:
        # Calibrate: one short run per implementation gives a ms/frame
        # estimate, from which the timed frame count is chosen so each run
        # lasts about target_ms (same count for every run of that impl).
        active = []
        for name, kind, env, expect in impls:
            r = results.setdefault((s, name), {"runs": [], "info": None, "error": None})
            b = binaries.get((s, kind))
            if not b:
                r["error"] = build_err.get((s, kind), "not built")
                continue
            cal = run_scene(b, env, 1, 1, timeout=300)
            if "error" in cal:
                r["error"] = cal["error"]
                log("  %s/%s: %s" % (s, name, cal["error"]))
                continue
            if not renderer_ok(expect, cal.get("renderer")):
                r["error"] = "wrong renderer %r" % cal.get("renderer")
                log("  %s/%s: %s" % (s, name, r["error"]))
                continue
            if args.frames:
                frames = args.frames
            else:
                frames = int(math.ceil(target_ms / max(cal["ms"], 0.01)))
                frames = max(2 if not args.quick else 1, min(MAX_FRAMES, frames))
            r["frames"] = frames
            r["warmup"] = 2 if frames >= 10 else 1
            r["timeout"] = max(60.0, 20.0 * cal["ms"] * (frames + r["warmup"]) / 1000.0 + 30.0)
            active.append((name, kind, env, expect))
        # Timed runs, round robin over the implementations.
        for k in range(runs):
            for name, kind, env, expect in active:
                r = results[(s, name)]
                if r["error"]:
                    continue
                res = run_scene(binaries[(s, kind)], env, r["frames"], r["warmup"], r["timeout"])
                if "error" in res:
                    r["error"] = res["error"]
                    log("  %s/%s run %d: %s" % (s, name, k + 1, res["error"]))
                    continue
                if not renderer_ok(expect, res.get("renderer")):
                    r["error"] = "wrong renderer %r" % res.get("renderer")
                    continue
                r["runs"].append(res["ms"])
                r["info"] = res
                if args.verbose:
                    log("  %-10s %-12s run %d/%d: %8.3f ms/frame (%d frames, threads=%s)"
                        % (s, name, k + 1, runs, res["ms"], r["frames"], res.get("threads")))
        if not args.verbose:
            log("  %s done (%.0f s elapsed)" % (s, time.monotonic() - t_start))

    # Table.
    names = [i[0] for i in impls]
    def med(s, n):
        r = results.get((s, n))
        if not r or r["error"] or not r["runs"]:
            return None
        return statistics.median(r["runs"])
    headers = ["scene"] + ["%s ms" % n for n in names]
    others = [n for n in names if n != "swgl"]
    if "swgl" in names:
        headers += ["swgl/%s" % n for n in others]
    rows = []
    for s in scenes:
        row = [s] + [fmt_ms(med(s, n)) for n in names]
        if "swgl" in names:
            row += [fmt_ratio(med(s, "swgl"), med(s, n)) for n in others]
        rows.append(row)
    print()
    print("median ms/frame over %d run(s), 1024x768 unless the scene says otherwise; ratio < 1 means swgl is faster" % runs)
    print()
    print_table(headers, rows)

    # Details: frames, spread, renderer, threads, image summary vs llvmpipe-1t.
    print()
    print("details (frames = timed frames per run; spread = (max-min)/median;"
          " mean rgb/coverage of frame 0)")
    print()
    dh = ["scene", "impl", "frames", "min ms", "spread", "threads", "mean rgb", "coverage",
          "renderer / note"]
    drows = []
    for s in scenes:
        for n in names:
            r = results.get((s, n), {})
            info = r.get("info") or {}
            rs = r.get("runs") or []
            spread = "%.0f%%" % (100 * (max(rs) - min(rs)) / statistics.median(rs)) if len(rs) > 1 else "-"
            mean = info.get("mean")
            note = r.get("error") or info.get("renderer", "")
            if info.get("gl_error"):
                note += " (glGetError %s)" % info["gl_error"]
            drows.append([s, n, str(r.get("frames", "-")) if rs else "-",
                          fmt_ms(min(rs)) if rs else "-", spread if rs else "-",
                          info.get("threads", "-"),
                          "%.1f,%.1f,%.1f" % tuple(mean) if mean else "-",
                          "%.4f" % info["coverage"] if "coverage" in info else "-", note])
    print_table(dh, drows, left=(0, 1, 8))

    # Same-work check: every implementation's final frame should have nearly
    # the same mean colour and coverage as llvmpipe-1t's.
    warn = []
    for s in scenes:
        ref = (results.get((s, "llvmpipe-1t")) or {}).get("info")
        if not ref or "mean" not in ref:
            continue
        for n in names:
            info = (results.get((s, n)) or {}).get("info")
            if not info or "mean" not in info or n == "llvmpipe-1t" or not results[(s, n)]["runs"]:
                continue
            dm = max(abs(a - b) for a, b in zip(info["mean"], ref["mean"]))
            dc = abs(info["coverage"] - ref["coverage"])
            if dm > 2.0 or dc > 0.01:
                warn.append("%s/%s: mean differs by %.2f, coverage by %.4f from llvmpipe-1t"
                            % (s, n, dm, dc))
    # LP_NUM_THREADS check: more rasterizer threads means more threads in
    # the process (llvmpipe also keeps a few helper threads of its own).
    nt = "llvmpipe-%dt" % nproc()
    if nt != "llvmpipe-1t":
        for s in scenes:
            a = ((results.get((s, "llvmpipe-1t")) or {}).get("info") or {}).get("threads")
            b = ((results.get((s, nt)) or {}).get("info") or {}).get("threads")
            if a and b and int(b) <= int(a):
                warn.append("%s: %s has %s threads, llvmpipe-1t %s: LP_NUM_THREADS ignored?"
                            % (s, nt, b, a))
    if warn:
        print()
        print("WARNINGS:")
        for w in warn:
            print("  " + w)

    if args.json:
        out = {"runs": runs, "nproc": nproc(), "results": [
            {"scene": s, "impl": n, "median_ms": med(s, n),
             "runs_ms": results.get((s, n), {}).get("runs", []),
             "frames": results.get((s, n), {}).get("frames"),
             "error": results.get((s, n), {}).get("error"),
             "info": results.get((s, n), {}).get("info")}
            for s in scenes for n in names]}
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
