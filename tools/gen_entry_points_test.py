#!/usr/bin/env python3
"""Generate capi-tests/entry_points.c from tools/gl-entry-points.txt.

The generated C API test calls every OpenGL 1.0-1.5 entry point listed in
tools/gl-entry-points.txt (one C prototype per line):

  1. between glBegin(GL_POINTS) and glEnd(), one function at a time, logging
     the error glGetError() reports afterwards ("F in Begin/End: <error>");
  2. once each with no current context (after OSMesaMakeCurrent(NULL, NULL,
     0, 0, 0)), logging only "no context: done" at the end: nothing may crash.

Arguments come from the parameter types: every pointer (of any type, const or
not, pointer-to-pointer, or an array parameter such as `const GLfloat m[16]`)
points into a static zeroed buffer `scratch` (4096 doubles, enough for any
query to write into), every other parameter (enums, integers, sizes, floats,
booleans, bitfields) is 0.

It also writes capi-tests/entry_points_args.c: outside Begin/End, for every
entry point except the imaging subset and the mode- or state-changing ones
listed in ARGS_EXCLUDED, one line per (function, class):
  "bad enum":      each GLenum parameter in turn is 0x1234
                   ("F arg N = 0x1234: <first error>");
  "negative size": each GLsizei parameter in turn is -1
                   ("F arg N = -1: <first error>");
the other arguments as above (0, pointers to the zeroed scratch buffer).
Pending errors are drained before each call.

Usage:  python3 tools/gen_entry_points_test.py      (rewrites capi-tests/entry_points.c
                                                     and capi-tests/entry_points_args.c)
Then:   capi-tests/gen-refs.sh entry_points entry_points_args   (the Mesa reference logs)
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SRC = os.path.join(HERE, "gl-entry-points.txt")
DST = os.path.join(ROOT, "capi-tests", "entry_points.c")
DST_ARGS = os.path.join(ROOT, "capi-tests", "entry_points_args.c")

# Not called between glBegin/glEnd: the bracket itself, and glGetError (it
# reads the result).
NOT_IN_BEGIN_END = {"glBegin", "glEnd", "glGetError"}

# The GL 1.2 imaging subset (GL_ARB_imaging): Mesa's OSMesa compatibility
# profile does not offer it, so there is no reference for these in part 1.
# (They are still called with no current context, in part 2.)
IMAGING = re.compile(
    r"^gl(ColorTable\w*|ColorSubTable|CopyColor\w*|Convolution\w*|CopyConvolution\w*"
    r"|SeparableFilter2D|GetColorTable\w*|GetConvolution\w*|GetSeparableFilter"
    r"|Histogram|Minmax|GetHistogram\w*|GetMinmax\w*|ResetHistogram|ResetMinmax)$"
)

# Functions that Mesa crashes on with the generic arguments, with better
# arguments or None (skip); each with the reason. Found by running the Mesa
# build (capi-tests/gen-refs.sh entry_points). None with Mesa 22.3.6
# (softpipe and llvmpipe): every entry point survives the generic arguments.
# Form: "glName": ("arg, arg", "why") or (None, "why").
SPECIAL = {
}

# GL 1.5 §2.6.3: the only commands allowed between Begin and End.
ALLOWED = re.compile(
    r"^gl(Vertex[234]|Color[34]|SecondaryColor3|Index[dfisu]|Normal3|TexCoord[1-4]"
    r"|MultiTexCoord[1-4]|FogCoord[df]|EdgeFlag(v|$)|Material|EvalCoord|EvalPoint"
    r"|ArrayElement|CallList)"
)
# GL 1.5 §2.8 / §4.3.1: not allowed between Begin and End, "but an error may or
# may not be generated" (vertex array client state and pixel storage).
MAY_OR_MAY_NOT = re.compile(
    r"^gl(EnableClientState|DisableClientState|\w+Pointer$|InterleavedArrays"
    r"|ClientActiveTexture|PixelStore)"
)


def split_params(params):
    params = params.strip()
    if params in ("", "void"):
        return []
    return [p.strip() for p in params.split(",")]


def arg_for(param):
    """A C argument expression for one parameter declaration."""
    if "*" in param or "[" in param:
        decl = re.sub(r"\s*\[\d*\]\s*$", "", param)  # `const GLfloat m[16]`
        is_array = decl != param
        m = re.match(r"^(.*?)(\w+)$", decl)
        ctype = m.group(1).strip() if m and m.group(1).strip() else decl
        if is_array:
            ctype += " *"
        return "(%s)scratch" % ctype
    return "0"


def parse():
    funcs = []
    for line in open(SRC):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        m = re.match(r"^(.*?)\b(gl\w+)\s*\((.*)\)$", line)
        if not m:
            sys.exit("cannot parse: " + line)
        ret, name, params = m.group(1).strip(), m.group(2), m.group(3)
        funcs.append((ret, name, split_params(params), line))
    return funcs


def call_expr(ret, name, params):
    if name in SPECIAL and SPECIAL[name][0] is not None:
        args = SPECIAL[name][0]
    else:
        args = [arg_for(p) for p in params]
        # The allowed commands get valid arguments where 0 would be a bad
        # value, so that their lines test the Begin/End rule, not argument
        # checks: a texture unit for glMultiTexCoord (Mesa does not check
        # it), an undefined list other than 0 for glCallList (Mesa raises
        # GL_INVALID_VALUE for 0, the spec nothing).
        if name.startswith("glMultiTexCoord"):
            args[0] = "GL_TEXTURE0"
        elif name == "glCallList":
            args[0] = "1000"
        args = ", ".join(args)
    call = "%s(%s)" % (name, args)
    if ret != "void":
        call = "(void)" + call
    return call


HEADER = """\
/* Every OpenGL 1.0-1.5 entry point of tools/gl-entry-points.txt, called
 *  1. between glBegin(GL_POINTS) and glEnd(), one at a time; the log line
 *     "F in Begin/End: <error>" is the first error glGetError() reports after
 *     the glEnd (further errors are drained). GL 1.5 §2.6.3 allows only the
 *     vertex attribute commands (glVertex, glColor, glSecondaryColor, glIndex,
 *     glNormal, glTexCoord, glMultiTexCoord, glFogCoord, glEdgeFlag,
 *     glMaterial), glEvalCoord, glEvalPoint, glArrayElement, glCallList and
 *     glCallLists there; any other command is GL_INVALID_OPERATION (for the
 *     vertex array client state commands and glPixelStore, §2.8 and §4.3.1
 *     say an error may or may not be generated);
 *  2. once each with no current context (OSMesaMakeCurrent(NULL, NULL, 0, 0,
 *     0)): nothing may crash; only "no context: done" is logged.
 * Arguments: every pointer points to a static zeroed buffer (large enough for
 * any query to write into), every other parameter is 0 (an invalid enum for
 * many commands: the Begin/End error must come first).
 *
 * Not called in part 1:
 *  glBegin, glEnd, glGetError (the bracket and the error query themselves);
 *  the GL 1.2 imaging subset (GL_ARB_imaging, not offered by Mesa's OSMesa):
 *   %s.
%s *
 * GENERATED by tools/gen_entry_points_test.py from tools/gl-entry-points.txt:
 * do not edit. Regenerate with `python3 tools/gen_entry_points_test.py`, then
 * the reference with `capi-tests/gen-refs.sh entry_points`. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

static double scratch[4096];

/* Log the first error after one test, then drain any others. */
static void check(const char *name)
{
    GLenum e = glGetError();
    int n = 0;
    log_printf("%%s in Begin/End: %%s\\n", name, gl_error_name(e));
    while (e != GL_NO_ERROR && n++ < 100)
        e = glGetError();
}
"""


def wrap(words, width=72, indent=" *   "):
    lines, cur = [], ""
    for w in words:
        if cur and len(cur) + 2 + len(w) > width:
            lines.append(cur + ",")
            cur = w
        else:
            cur = cur + ", " + w if cur else w
    lines.append(cur)
    return ("\n" + indent).join(lines)


def main():
    funcs = parse()
    names = [f[1] for f in funcs]
    imaging = [n for n in names if IMAGING.match(n)]
    skipped = [(n, SPECIAL[n][1]) for n in names if n in SPECIAL and SPECIAL[n][0] is None]
    special_doc = ""
    if skipped:
        special_doc = " *  skipped because Mesa crashes on them:\n" + "".join(
            " *   %s: %s\n" % (n, why) for n, why in skipped)
    out = [HEADER % (wrap(imaging), special_doc)]

    out.append("\nstatic void begin_end_tests(void)\n{\n")
    for ret, name, params, _ in funcs:
        if name in NOT_IN_BEGIN_END or IMAGING.match(name):
            continue
        if name in SPECIAL:
            args, why = SPECIAL[name]
            if args is None:
                out.append("    /* %s: skipped, %s */\n" % (name, why))
                continue
            out.append("    /* %s: %s */\n" % (name, why))
        note = ""
        if ALLOWED.match(name):
            note = " /* allowed */"
        elif MAY_OR_MAY_NOT.match(name):
            note = " /* error optional */"
        out.append('    glBegin(GL_POINTS); %s; glEnd(); check("%s");%s\n'
                   % (call_expr(ret, name, params), name, note))
    out.append("}\n")

    out.append("\n/* With no current context. */\nstatic void no_context_calls(void)\n{\n")
    for ret, name, params, _ in funcs:
        if name in SPECIAL and SPECIAL[name][0] is None:
            out.append("    /* %s: skipped, %s */\n" % (name, SPECIAL[name][1]))
            continue
        out.append("    %s;\n" % call_expr(ret, name, params))
    out.append("}\n")

    out.append("""
int main(int argc, char **argv)
{
    test_init(argc, argv, 16, 16);
    begin_end_tests();
    if (!OSMesaMakeCurrent(NULL, NULL, 0, 0, 0))
        die("OSMesaMakeCurrent(NULL, NULL, 0, 0, 0) failed");
    no_context_calls();
    log_printf("no context: done\\n");
    /* test_finish flushes and destroys the context: make it current again. */
    if (!OSMesaMakeCurrent(g_ctx, g_buf, GL_UNSIGNED_BYTE, g_w, g_h))
        die("OSMesaMakeCurrent failed");
    return test_finish();
}
""")
    with open(DST, "w") as f:
        f.write("".join(out))
    n1 = sum(1 for ret, name, params, _ in funcs
             if name not in NOT_IN_BEGIN_END and not IMAGING.match(name)
             and not (name in SPECIAL and SPECIAL[name][0] is None))
    print("%s: %d entry points, %d tested between Begin/End" % (DST, len(funcs), n1))
    main_args(funcs)


# entry_points_args.c: not called at all (they change the mode or push/pop
# state in ways that would disturb the later calls, or read the error itself).
ARGS_EXCLUDED = re.compile(
    r"^gl(Begin|End|GetError|NewList|EndList|CallLists?|DeleteLists|Finish|Flush"
    r"|RenderMode|FeedbackBuffer|SelectBuffer|PushAttrib|PopAttrib"
    r"|PushClientAttrib|PopClientAttrib|PushMatrix|PopMatrix|PushName|PopName"
    r"|MapBuffer\w*|UnmapBuffer\w*)$"
)

BAD_ENUM = "0x1234"
NEG_SIZE = "-1"

# (function, class) pairs skipped in entry_points_args.c because Mesa crashes
# or misbehaves with those arguments, with the reason. Found by running the
# Mesa build (capi-tests/gen-refs.sh entry_points_args).
# Form: ("glName", "bad enum" | "negative size"): "why".
ARGS_SKIP = {
}
# Whole functions whose "bad enum" class is left out because Mesa departs from
# the spec there (swgl keeps the spec): Mesa does not check glMultiTexCoord's
# texture unit (GL_NO_ERROR for 0x1234; §2.5 makes it GL_INVALID_ENUM).
ARGS_SPEC_DIFFERS = re.compile(r"^glMultiTexCoord")
# Functions after whose failing calls the state is not compared, because
# Mesa changes it (swgl keeps the spec, GL 1.5 section 2.5): Mesa 22 stores
# glEdgeFlagPointer's stride before it rejects a negative one.
ARGS_STATE_DIFFERS = {"glEdgeFlagPointer"}


# Valid arguments for functions whose generic arguments (zeros) raise an
# error before the one a line tests (a target of 0 is GL_INVALID_ENUM before
# a negative width is looked at): each is first called once with these
# ("F valid: <error>", normally GL_NO_ERROR; it defines the image or map the
# later calls refer to), then each enum and size in turn is made bad in it.
S = "(const GLvoid *)scratch"
RGBA_UB = ["GL_RGBA", "GL_UNSIGNED_BYTE", S]
BASE_ARGS = {
    "glTexImage1D": ["GL_TEXTURE_1D", "0", "GL_RGBA", "4", "0"] + RGBA_UB,
    "glTexImage2D": ["GL_TEXTURE_2D", "0", "GL_RGBA", "4", "4", "0"] + RGBA_UB,
    "glTexImage3D": ["GL_TEXTURE_3D", "0", "GL_RGBA", "4", "4", "4", "0"] + RGBA_UB,
    "glTexSubImage1D": ["GL_TEXTURE_1D", "0", "0", "4"] + RGBA_UB,
    "glTexSubImage2D": ["GL_TEXTURE_2D", "0", "0", "0", "4", "4"] + RGBA_UB,
    "glTexSubImage3D": ["GL_TEXTURE_3D", "0", "0", "0", "0", "4", "4", "4"] + RGBA_UB,
    "glCopyTexImage1D": ["GL_TEXTURE_1D", "0", "GL_RGBA", "0", "0", "4", "0"],
    "glCopyTexImage2D": ["GL_TEXTURE_2D", "0", "GL_RGBA", "0", "0", "4", "4", "0"],
    "glCopyTexSubImage1D": ["GL_TEXTURE_1D", "0", "0", "0", "0", "4"],
    "glCopyTexSubImage2D": ["GL_TEXTURE_2D", "0", "0", "0", "0", "0", "4", "4"],
    "glCopyTexSubImage3D": ["GL_TEXTURE_3D", "0", "0", "0", "0", "0", "0", "4", "4"],
    # No compressed format is offered (GL_NUM_COMPRESSED_TEXTURE_FORMATS 0):
    # these stay errors whatever the arguments; the targets are valid.
    "glCompressedTexImage1D": ["GL_TEXTURE_1D", "0", "GL_COMPRESSED_RGBA", "4", "0", "16", S],
    "glCompressedTexImage2D": ["GL_TEXTURE_2D", "0", "GL_COMPRESSED_RGBA", "4", "4", "0", "16", S],
    "glCompressedTexImage3D": ["GL_TEXTURE_3D", "0", "GL_COMPRESSED_RGBA", "4", "4", "4", "0",
                               "16", S],
    "glCompressedTexSubImage1D": ["GL_TEXTURE_1D", "0", "0", "4", "GL_COMPRESSED_RGBA", "16", S],
    "glCompressedTexSubImage2D": ["GL_TEXTURE_2D", "0", "0", "0", "4", "4", "GL_COMPRESSED_RGBA",
                                  "16", S],
    "glCompressedTexSubImage3D": ["GL_TEXTURE_3D", "0", "0", "0", "0", "4", "4", "4",
                                  "GL_COMPRESSED_RGBA", "16", S],
    "glMap1d": ["GL_MAP1_VERTEX_3", "0", "1", "3", "2", "(const GLdouble *)scratch"],
    "glMap1f": ["GL_MAP1_VERTEX_3", "0", "1", "3", "2", "(const GLfloat *)scratch"],
    "glMap2d": ["GL_MAP2_VERTEX_3", "0", "1", "3", "2", "0", "1", "6", "2",
                "(const GLdouble *)scratch"],
    "glMap2f": ["GL_MAP2_VERTEX_3", "0", "1", "3", "2", "0", "1", "6", "2",
                "(const GLfloat *)scratch"],
    "glPixelMapfv": ["GL_PIXEL_MAP_I_TO_R", "1", "(const GLfloat *)scratch"],
    "glPixelMapuiv": ["GL_PIXEL_MAP_I_TO_R", "1", "(const GLuint *)scratch"],
    "glPixelMapusv": ["GL_PIXEL_MAP_I_TO_R", "1", "(const GLushort *)scratch"],
}


def param_type(param):
    """The scalar type of a non-pointer parameter declaration, else None."""
    if "*" in param or "[" in param:
        return None
    words = param.replace("const ", "").split()
    return words[0] if words else None


ARGS_HEADER = """\
/* Argument checks of every OpenGL 1.0-1.5 entry point of
 * tools/gl-entry-points.txt, outside glBegin/glEnd, one line per (function,
 * class):
 *  - "bad enum": each GLenum parameter in turn is 0x1234 (no GL 1.x enum),
 *    logged as "F arg N = 0x1234: <first error>";
 *  - "negative size": each GLsizei parameter in turn is -1, logged as
 *    "F arg N = -1: <first error>".
 * The other arguments are as in entry_points.c: every pointer points to a
 * static zeroed buffer, every other parameter is 0 (often an invalid enum
 * or value itself: then two errors are possible and Mesa's choice is the
 * reference), except for the texture image, evaluator map and pixel map
 * commands: they are first called with valid arguments ("F valid: <error>")
 * and the lines vary those. Pending errors are drained before each call; N
 * counts from 1. After a call that raises an error, a snapshot of the state
 * (the tables of state_vars.h) is compared with the one before it: a
 * command that raises an error has no other effect (GL 1.5 section 2.5),
 * and a change is logged as "  state changed by the failing call: NAME".
 *
 * Not called:
 *  the GL 1.2 imaging subset (GL_ARB_imaging, not offered by Mesa's OSMesa);
 *  %s
 *   (mode or state changes that would disturb the later calls, and the
 *   error query itself).
%s *
 * GENERATED by tools/gen_entry_points_test.py from tools/gl-entry-points.txt:
 * do not edit. Regenerate with `python3 tools/gen_entry_points_test.py`, then
 * the reference with `capi-tests/gen-refs.sh entry_points_args`. */
#define GL_GLEXT_PROTOTYPES
#include "state_vars.h"

static double scratch[4096];

/* Drain pending errors before a call. */
static void drain(void)
{
    int n = 0;
    while (glGetError() != GL_NO_ERROR && n++ < 100)
        ;
}

/* A snapshot of the state: every variable of these tables of state_vars.h
 * (for the active texture unit and the 2D texture bound to it) and the
 * polygon stipple, as floats. */
static const struct {
    const struct var *v;
    int n;
} snap_tables[] = {
#define T(a) {a, COUNT(a)}
    T(v_enables), T(v_client_enables), T(v_current), T(v_current_unit), T(v_arrays),
    T(v_arrays_unit), T(v_transform), T(v_transform_unit), T(v_viewport), T(v_fog),
    T(v_lighting), T(v_point), T(v_line), T(v_polygon), T(v_multisample), T(v_texture_unit),
    T(v_texlevel_empty), T(v_active_texture), T(v_scissor), T(v_color_buffer), T(v_depth),
    T(v_stencil), T(v_accum), T(v_pixel_store), T(v_pixel_mode), T(v_pixel_map_sizes),
    T(v_pixel_maps), T(v_maps_initial), T(v_eval), T(v_hints), T(v_lists), T(v_misc),
#undef T
};

#define SNAP_MAX 8192
static GLfloat snaps[2][SNAP_MAX];
static const char *snap_names[SNAP_MAX];
static int snap_len, snap_cur;

static void snapshot(GLfloat *out)
{
    GLfloat tmp[VAR_FLOATS_MAX];
    GLubyte stipple[128];
    unsigned t;
    int i, k, n = 0;
    for (t = 0; t < sizeof snap_tables / sizeof snap_tables[0]; t++)
        for (i = 0; i < snap_tables[t].n; i++) {
            const struct var *v = &snap_tables[t].v[i];
            int m = var_floats(v, tmp);
            for (k = 0; k < m && n < SNAP_MAX; k++) {
                snap_names[n] = v->name;
                out[n++] = tmp[k];
            }
        }
    memset(stipple, 0, sizeof stipple);
    glGetPolygonStipple(stipple);
    for (k = 0; k < 128 && n < SNAP_MAX; k++) {
        snap_names[n] = "polygon stipple";
        out[n++] = stipple[k];
    }
    snap_len = n;
    drain();
}

/* Log the first error after one call; after an error, also the first state
 * variable whose value differs from the snapshot before the call (a command
 * that raises an error has no other effect, GL 1.5 section 2.5). */
static void check(const char *name, int arg, const char *value)
{
    GLenum e = glGetError();
    const GLfloat *before = snaps[snap_cur];
    GLfloat *after = snaps[snap_cur ^ 1];
    int i;
    log_printf("%%s arg %%d = %%s: %%s\\n", name, arg, value, gl_error_name(e));
    drain();
    snapshot(after);
    if (e != GL_NO_ERROR)
        for (i = 0; i < snap_len; i++)
            if (before[i] != after[i]) {
                log_printf("  state changed by the failing call: %%s\\n", snap_names[i]);
                break;
            }
    snap_cur ^= 1;
}

/* The same without the state comparison (where Mesa departs from the spec). */
static void check_no_state(const char *name, int arg, const char *value)
{
    log_printf("%%s arg %%d = %%s: %%s\\n", name, arg, value, gl_error_name(glGetError()));
    drain();
    snapshot(snaps[snap_cur]);
}

/* After the call with valid arguments that the lines after it vary. */
static void check_valid(const char *name)
{
    GLenum e = glGetError();
    log_printf("%%s valid: %%s\\n", name, gl_error_name(e));
    drain();
    snapshot(snaps[snap_cur]);
}
"""


def main_args(funcs):
    names = [f[1] for f in funcs]
    excluded = [n for n in names if ARGS_EXCLUDED.match(n)]
    skipped = ["%s (%s): %s" % (n, c, why) for (n, c), why in sorted(ARGS_SKIP.items())]
    skip_doc = ""
    if skipped:
        skip_doc = " *  skipped because Mesa crashes or misbehaves on them:\n" + "".join(
            " *   %s\n" % w for w in skipped)
    out = [ARGS_HEADER % (wrap(excluded, indent=" *  "), skip_doc)]
    out.append("\nstatic void arg_tests(void)\n{\n")
    nfuncs = nlines = 0
    for ret, name, params, _ in funcs:
        if ARGS_EXCLUDED.match(name) or IMAGING.match(name):
            continue
        types = [param_type(p) for p in params]
        lines = []
        base = BASE_ARGS.get(name)
        if base is not None:
            assert len(base) == len(params), name
            call = "%s(%s)" % (name, ", ".join(base))
            if ret != "void":
                call = "(void)" + call
            lines.append('    drain(); %s; check_valid("%s");\n' % (call, name))
            nlines += 1
        for cls, ctype, value in (("bad enum", "GLenum", BAD_ENUM),
                                  ("negative size", "GLsizei", NEG_SIZE)):
            idx = [i for i, t in enumerate(types) if t == ctype]
            if not idx:
                continue
            if cls == "bad enum" and ARGS_SPEC_DIFFERS.match(name):
                lines.append("    /* %s, bad enum: left out, Mesa does not check the unit */\n" % name)
                continue
            if (name, cls) in ARGS_SKIP:
                lines.append("    /* %s, %s: skipped, %s */\n" % (name, cls, ARGS_SKIP[(name, cls)]))
                continue
            for i in idx:
                args = list(base) if base is not None else [arg_for(p) for p in params]
                args[i] = value
                call = "%s(%s)" % (name, ", ".join(args))
                if ret != "void":
                    call = "(void)" + call
                fn = "check_no_state" if name in ARGS_STATE_DIFFERS else "check"
                lines.append('    drain(); %s; %s("%s", %d, "%s");\n'
                             % (call, fn, name, i + 1, value))
                nlines += 1
        if lines:
            nfuncs += 1
            out.extend(lines)
    out.append("}\n")
    out.append("""
int main(int argc, char **argv)
{
    test_init(argc, argv, 16, 16);
    /* Images for the sub-image and copy calls to refer to (the calls come
     * in the order of tools/gl-entry-points.txt). */
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, scratch);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, scratch);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, scratch);
    log_error("setup");
    snapshot(snaps[0]);
    arg_tests();
    return test_finish();
}
""")
    with open(DST_ARGS, "w") as f:
        f.write("".join(out))
    print("%s: %d entry points, %d lines" % (DST_ARGS, nfuncs, nlines))


if __name__ == "__main__":
    main()
