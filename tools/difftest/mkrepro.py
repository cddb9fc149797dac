#!/usr/bin/env python3
"""Turns a scene into tools/difftest/repro_NN.c with a comment that records
what softpipe, llvmpipe and swgl print for the probed pixels.

  mkrepro.py SCENE NN "x,y x,y ..." DESCRIPTION_FILE

The C program is compiled against Mesa and against the swgl snapshot in
WORK (see difftest.py build) and run; the outputs go into the comment.
"""
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import difftest as d  # noqa: E402


def run_c(src, exe, swgl):
    if swgl:
        cmd = ["cc", "-O1", "-I" + os.path.join(d.ROOT, "include"), src, "-o", exe, "-L" + d.WORK, "-lswgl",
               "-Wl,-rpath," + d.WORK, "-lm"]
    else:
        cmd = ["cc", "-O1", src, "-o", exe, "-lOSMesa", "-lGLU", "-lm"]
    subprocess.check_call(cmd)


def main():
    scene, nn, probes, desc = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
    pr = [tuple(int(v) for v in p.split(",")) for p in probes.split()]
    lines = d.read_scene(scene)
    text = open(desc).read()
    out = os.path.join(HERE, "repro_%s.c" % nn)
    tmp = os.path.join(d.WORK, "repro_tmp.c")
    with open(tmp, "w") as f:
        f.write(d.to_c(lines, pr, text))
    res = {}
    run_c(tmp, tmp + ".mesa", False)
    run_c(tmp, tmp + ".swgl", True)
    for name, exe, env in (("softpipe", ".mesa", {"GALLIUM_DRIVER": "softpipe"}),
                           ("llvmpipe", ".mesa", {"GALLIUM_DRIVER": "llvmpipe", "LP_NUM_THREADS": "1"}),
                           ("swgl", ".swgl", {})):
        e = dict(os.environ)
        e.update(env)
        res[name] = subprocess.run([tmp + exe], env=e, capture_output=True, text=True).stdout
    text += "\nMeasured output (mkrepro.py):\n"
    for k, v in res.items():
        text += "  %s:\n" % k + "".join("    " + l + "\n" for l in v.strip().splitlines())
    with open(out, "w") as f:
        f.write(d.to_c(lines, pr, text))
    print(open(out).read().split("*/")[0])


if __name__ == "__main__":
    main()
