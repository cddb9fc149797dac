#!/usr/bin/env python3
"""Generate tests/support/fuzz_calls.rs: one argument decoder per C entry point.

Reads
  tools/gl-entry-points.txt   every GL 1.0-1.5 prototype (one per line),
  include/GL/glext.h          prototypes of the extension entry points swgl exports,
  include/GL/glu.h, include/GL/osmesa.h   the GLU and OSMesa prototypes,
  include/GL/gl.h, glext.h    every #define GL_* value: the table enums are drawn from,
  src/capi/*.rs               which module exports each function (swgl::capi::<module>).

For every exported function it writes one `match` arm of `call(f, id)`: each
argument is decoded from the fuzz stream by a method of `Fuzz`
(tests/support/fuzz_harness.rs) chosen from the parameter's C type and name
(enums from the table, learned per parameter; sizes, strides, orders and image
dimensions from bounded sets so that a correct GL never reads or writes outside
the harness's scratch memory; pointers into that scratch memory), then the
call is traced (SWGL_FUZZ_TRACE=1), made, and `f.after(id)` checks glGetError.
Functions whose arguments depend on each other or on harness state (draws,
array pointers, display lists, select/feedback buffers, buffer objects, pixel
store, OSMesa, GLU objects) call a hand-written `f.custom_<name>()` instead.

Usage:  python3 tools/gen_fuzz_calls.py     (rewrites tests/support/fuzz_calls.rs)
"""
import os
import re

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DST = os.path.join(ROOT, "tests", "support", "fuzz_calls.rs")

# Hand-written decoders in fuzz_harness.rs (`custom_<name>`).
CUSTOM = {
    "glBegin", "glEnd",
    "glDrawArrays", "glDrawElements", "glDrawRangeElements", "glArrayElement",
    "glMultiDrawArrays", "glMultiDrawElements", "glMultiDrawArraysEXT", "glMultiDrawElementsEXT",
    "glVertexPointer", "glNormalPointer", "glColorPointer", "glIndexPointer", "glTexCoordPointer",
    "glEdgeFlagPointer", "glFogCoordPointer", "glSecondaryColorPointer", "glInterleavedArrays",
    "glVertexPointerEXT", "glNormalPointerEXT", "glColorPointerEXT", "glIndexPointerEXT",
    "glTexCoordPointerEXT", "glEdgeFlagPointerEXT",
    "glNewList", "glEndList", "glCallList", "glCallLists",
    "glSelectBuffer", "glFeedbackBuffer",
    "glBufferData", "glBufferSubData", "glBufferDataARB", "glBufferSubDataARB",
    "glPixelStoref", "glPixelStorei",
    "gluNewQuadric", "gluDeleteQuadric", "gluQuadricCallback", "gluCheckExtension",
    "OSMesaCreateContext", "OSMesaCreateContextExt", "OSMesaCreateContextAttribs",
    "OSMesaDestroyContext", "OSMesaMakeCurrent", "OSMesaGetCurrentContext", "OSMesaPixelStore",
    "OSMesaGetIntegerv", "OSMesaGetDepthBuffer", "OSMesaGetColorBuffer", "OSMesaGetProcAddress",
    "OSMesaColorClamp", "OSMesaPostprocess",
    "glutSolidSierpinskiSponge", "glutWireSierpinskiSponge",
}

# The GLUT entry points fuzzed: those that need no window and never end the
# program (shapes and fonts draw on the current GL context; the queries
# answer without glutInit). Window, main-loop and callback functions are left
# out: without glutInit they end the program, as freeglut's do.
GLUT_FUZZED = {
    "glutSolidCube", "glutWireCube", "glutSolidSphere", "glutWireSphere", "glutSolidCone", "glutWireCone",
    "glutSolidTorus", "glutWireTorus", "glutSolidCylinder", "glutWireCylinder", "glutSolidTeapot",
    "glutWireTeapot", "glutSolidDodecahedron", "glutWireDodecahedron", "glutSolidOctahedron",
    "glutWireOctahedron", "glutSolidTetrahedron", "glutWireTetrahedron", "glutSolidIcosahedron",
    "glutWireIcosahedron", "glutSolidRhombicDodecahedron", "glutWireRhombicDodecahedron",
    "glutSolidSierpinskiSponge", "glutWireSierpinskiSponge",
    "glutSolidTeacup", "glutWireTeacup", "glutSolidTeaspoon", "glutWireTeaspoon",
    "glutBitmapCharacter", "glutBitmapWidth", "glutBitmapLength", "glutBitmapString", "glutBitmapHeight",
    "glutStrokeCharacter", "glutStrokeWidth", "glutStrokeWidthf", "glutStrokeLength", "glutStrokeLengthf",
    "glutStrokeString", "glutStrokeHeight",
    "glutGet", "glutDeviceGet", "glutGetModifiers", "glutLayerGet", "glutExtensionSupported",
    "glutGetProcAddress",
}

# Called after these: `f.sanitize_arrays()` (an array whose buffer object was
# deleted keeps its offset as a client pointer: point it back into scratch memory).
POST_SANITIZE = {"glDeleteBuffers", "glDeleteBuffersARB", "glPopClientAttrib"}

# Pointer parameters where the API allows NULL (or the library checks for it):
# sometimes NULL there.
NULL_OK = {
    ("glTexImage1D", "pixels"), ("glTexImage2D", "pixels"), ("glTexImage3D", "pixels"),
    ("glGetPointerv", "params"), ("glGetPointervEXT", "params"),
}

# Functions with an image: width/height/depth above the texture limits must be refused.
TEX_DIMS = re.compile(r"^gl(Tex(Sub)?Image|CopyTex(Sub)?Image|CompressedTex(Sub)?Image)")

TYPES = {
    "GLenum": "u32", "GLbitfield": "u32", "GLboolean": "u8", "GLbyte": "i8", "GLubyte": "u8",
    "GLshort": "i16", "GLushort": "u16", "GLint": "i32", "GLuint": "u32", "GLsizei": "i32",
    "GLfloat": "f32", "GLclampf": "f32", "GLdouble": "f64", "GLclampd": "f64",
    "GLintptr": "isize", "GLsizeiptr": "isize", "GLintptrARB": "isize", "GLsizeiptrARB": "isize",
    "int": "i32",
}


def parse_proto(line):
    m = re.match(r"^(.*?)\b(\w+)\s*\((.*)\)\s*;?\s*$", line.strip())
    if not m:
        return None
    ret, name, params = m.group(1).strip(), m.group(2), m.group(3).strip()
    out = []
    if params and params != "void":
        for p in params.split(","):
            p = p.strip()
            is_ptr = "*" in p or "[" in p
            p2 = re.sub(r"\[.*?\]", "", p)
            toks = re.findall(r"\w+", p2)
            pname = toks[-1]
            ctype = [t for t in toks[:-1] if t != "const"]
            base = ctype[0] if ctype else "int"
            out.append({"name": pname, "type": base, "ptr": is_ptr,
                        "const": p.startswith("const"), "text": p})
    return name, ret, out


def read_protos():
    protos = {}
    for line in open(os.path.join(HERE, "gl-entry-points.txt")):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        r = parse_proto(line)
        if r:
            protos[r[0]] = r
    for hdr, pat in (("glext.h", r"GLAPI\s+([^;#]*?)\s*APIENTRY\s+(\w+)\s*\((.*?)\);"),
                     ("glu.h", r"GLAPI\s+([^;#]*?)\s*GLAPIENTRY\s+(\w+)\s*\((.*?)\);"),
                     ("osmesa.h", r"GLAPI\s+([^;#]*?)\s*GLAPIENTRY\s+(\w+)\s*\((.*?)\);"),
                     ("glut.h", r"FGAPI\s+([^;#]*?)\s*FGAPIENTRY\s+(\w+)\s*\((.*?)\);"),
                     ("freeglut.h", r"FGAPI\s+([^;#]*?)\s*FGAPIENTRY\s+(\w+)\s*\((.*?)\);")):
        text = open(os.path.join(ROOT, "include", "GL", hdr)).read()
        for m in re.finditer(pat, text, re.S):
            ret, name, params = m.group(1), m.group(2), " ".join(m.group(3).split())
            if name.startswith("glut") and name not in GLUT_FUZZED:
                continue
            if name not in protos:
                protos[name] = parse_proto(f"{ret} {name}({params})")
    return protos


def read_exports():
    """name -> (module, nparams) for every `pub [unsafe] extern "C" fn` in src/capi."""
    exports = {}
    capi = os.path.join(ROOT, "src", "capi")
    for fn in sorted(os.listdir(capi)):
        if not fn.endswith(".rs") or fn in ("mod.rs", "stub.rs"):
            continue
        mod = fn[:-3]
        text = open(os.path.join(capi, fn)).read()
        for m in re.finditer(r'pub (?:unsafe )?extern "C" fn (\w+)\(', text):
            # Count top-level commas up to the matching parenthesis.
            i, depth, commas, nonempty = m.end(), 1, 0, False
            while depth:
                c = text[i]
                if c in "(<[":
                    depth += 1
                elif c in ")>]":
                    if not (c == ">" and text[i - 1] == "-"):
                        depth -= 1
                elif c == "," and depth == 1:
                    commas += 1
                elif not c.isspace() and depth >= 1:
                    nonempty = True
                i += 1
            n = commas + 1 if nonempty else 0
            if text[i - 2] == "," or re.search(r",\s*\)$", text[m.end():i]):
                n -= 1
            exports[m.group(1)] = (mod, n)
    # Entry points defined by macros (`color_family!(i8, glColor3b, ...)`):
    # the module whose code (not comments) names them; no parameter count.
    for fn in sorted(os.listdir(capi)):
        if not fn.endswith(".rs") or fn in ("mod.rs", "stub.rs"):
            continue
        code = "\n".join(l for l in open(os.path.join(capi, fn)) if not l.lstrip().startswith("//"))
        for m in re.finditer(r"\b((?:gl|glu|glut|OSMesa)[A-Z]\w*)\b", code):
            exports.setdefault(m.group(1), (fn[:-3], None))
    return exports


def read_enums():
    vals = set()
    for hdr in ("gl.h", "glext.h"):
        for m in re.finditer(r"#define\s+GL_\w+\s+(0x[0-9A-Fa-f]+|\d+)\b",
                             open(os.path.join(ROOT, "include", "GL", hdr)).read()):
            v = int(m.group(1), 0)
            if v <= 0xFFFFFFFF:
                vals.add(v)
    return sorted(vals)


def rng(a, b):
    return list(range(a, b + 1))


CAPS = ([0x0B50, 0x0B71, 0x0BE2, 0x0DE1, 0x0DE0, 0x806F, 0x8513, 0x0B44, 0x0B60, 0x0BC0, 0x0B90, 0x0C11,
         0x0B57, 0x0BA1, 0x803A, 0x0B10, 0x0B20, 0x0B41, 0x0B24, 0x0B42, 0x0BF2, 0x0BD0, 0x8037, 0x2A02,
         0x2A01, 0x0DD0, 0x809D, 0x8458, 0x8861, 0x0C60, 0x0C61, 0x0C62, 0x0C63]
        + rng(0x4000, 0x4007) + rng(0x3000, 0x3005) + rng(0x0D90, 0x0D98) + rng(0x0DB0, 0x0DB8))
ARRAYS = rng(0x8074, 0x8079) + [0x8457, 0x845E]
TEX_TARGETS = [0x0DE1, 0x0DE0, 0x806F, 0x8513, 0x8063, 0x8064, 0x8070, 0x851B] + rng(0x8515, 0x851A)
TYPES_ = rng(0x1400, 0x140A) + [0x1A00] + rng(0x8032, 0x8036) + rng(0x8362, 0x8368)
FORMATS = rng(0x1900, 0x190A) + [0x80E0, 0x80E1]
IFORMATS = rng(0x1906, 0x190A) + rng(0x803F, 0x805B) + rng(0x83F0, 0x83F3) + rng(0x81A5, 0x81A7) + [1, 2, 3, 4]
VALUES = ([0x2600, 0x2601, 0x2900, 0x2901, 0x812F, 0x812D, 0x8370, 0x2100, 0x2101, 0x0BE2, 0x1E01, 0x0104,
           0x8570, 0x2400, 0x2401, 0x2402, 0x8511, 0x8512, 0x0800, 0x0801, 0x81F9, 0x81FA, 0x0, 0x1]
          + rng(0x2700, 0x2703))
# Enum values a parameter starts its learned list with (by function pattern and
# parameter name); the rest is learned from calls that raised no error.
HINTS = [
    (r"^glEnableClientState|^glDisableClientState", "cap", ARRAYS),
    (r"^gl(Enable|Disable|IsEnabled)", "cap", CAPS),
    (r"^gl(Bind|Get|Is)?Buffer|^glMapBuffer|^glUnmapBuffer", "target", [0x8892, 0x8893]),
    (r"^gl(Begin|End|Get)Query", "target", [0x8914]),
    (r"^gl(Get)?TexEnv", "target", [0x2300, 0x8500, 0x8861]),
    (r"^gl(Get)?TexEnv", "pname", [0x2200, 0x2201, 0x8501, 0x8862] + rng(0x8570, 0x8573) + rng(0x8580, 0x8592)),
    (r"^gl(Get)?TexGen", "coord", [0x2000, 0x2001, 0x2002, 0x2003]),
    (r"^gl(Get)?TexGen", "pname", [0x2500, 0x2501, 0x2502]),
    (r"^gl(Get)?(Map|EvalMesh|Eval)", "target", rng(0x0D90, 0x0D98) + rng(0x0DB0, 0x0DB8)),
    (r"^glHint", "target", [0x0C50, 0x0C51, 0x0C52, 0x0C53, 0x0C54, 0x8192, 0x84EF]),
    (r"^glHint", "mode", [0x1100, 0x1101, 0x1102]),
    (r"", "target", TEX_TARGETS),
    (r"^gl(Get)?TexParameter|^gl(Get)?TexLevelParameter", "pname",
     rng(0x2800, 0x2803) + [0x8072, 0x1004, 0x8066, 0x8191, 0x884A, 0x884B, 0x884C, 0x8501, 0x1000, 0x1001, 0x1003]
     + rng(0x813A, 0x813D) + rng(0x805C, 0x8061)),
    (r"^gl(Get)?Light[fi]", "pname", rng(0x1200, 0x1209)),
    (r"^glLightModel", "pname", [0x0B51, 0x0B52, 0x0B53, 0x81F8]),
    (r"^gl(Get)?Material", "pname", rng(0x1200, 0x1203) + [0x1600, 0x1601, 0x1602, 0x1603]),
    (r"^glFog", "pname", rng(0x0B61, 0x0B66) + [0x8450]),
    (r"^gl(Get)?Material|^glColorMaterial|^glPolygonMode|^glCullFace", "face", [0x0404, 0x0405, 0x0408]),
    (r"^glColorMaterial", "mode", [0x1200, 0x1201, 0x1202, 0x1600, 0x1602]),
    (r"^glPolygonMode", "mode", [0x1B00, 0x1B01, 0x1B02]),
    (r"", "light", rng(0x4000, 0x4007)),
    (r"", "plane", rng(0x3000, 0x3005)),
    (r"", "type", TYPES_),
    (r"", "format", FORMATS),
    (r"", "internalformat", IFORMATS),
    (r"", "internalFormat", IFORMATS),
    (r"^glBlendFunc", "", [0, 1] + rng(0x0300, 0x0308) + rng(0x8001, 0x8004)),
    (r"^glBlendEquation", "mode", [0x8006, 0x8007, 0x8008, 0x800A, 0x800B]),
    (r"^gl(Depth|Alpha|Stencil)Func", "func", rng(0x0200, 0x0207)),
    (r"^glStencilOp", "", [0, 0x1E00, 0x1E01, 0x1E02, 0x1E03, 0x150A, 0x8507, 0x8508]),
    (r"^glLogicOp", "opcode", rng(0x1500, 0x150F)),
    (r"^glMatrixMode", "mode", [0x1700, 0x1701, 0x1702]),
    (r"^glShadeModel", "mode", [0x1D00, 0x1D01]),
    (r"^glFrontFace", "mode", [0x0900, 0x0901]),
    (r"^glRenderMode", "mode", [0x1C00, 0x1C01, 0x1C02]),
    (r"^gl(Draw|Read)Buffer", "mode", [0x0404, 0x0405, 0x0408, 0x0400, 0x0401, 0]),
    (r"^glAccum", "op", rng(0x0100, 0x0104)),
    (r"^gl(Get)?PixelMap", "map", rng(0x0C70, 0x0C79)),
    (r"^glPixelTransfer", "pname", rng(0x0D10, 0x0D1F) + rng(0x0D10, 0x0D1F)),
    (r"^glCopyPixels", "type", [0x1800, 0x1801, 0x1802]),
    (r"^gl(Active|ClientActive|MultiTexCoord)Texture|^glMultiTexCoord", "target", rng(0x84C0, 0x84C3)),
    (r"^glActiveTexture|^glClientActiveTexture", "texture", rng(0x84C0, 0x84C3)),
    (r"^glGet(Integer|Float|Double|Boolean)v", "pname",
     [0x0BA2, 0x0BA6, 0x0BA7, 0x0BA8, 0x0D3A, 0x0D33, 0x0B21, 0x0B11, 0x0C10, 0x0B00, 0x8894, 0x8895,
      0x0BB0, 0x0BB1, 0x0D32, 0x0B31, 0x0B32, 0x0B70, 0x0B73, 0x0C22, 0x0B02, 0x0D50, 0x84E2, 0x0B30]),
    (r"^glTexImage|^glTexSubImage|^glCopyTex|^glGetTexImage", "target", [0x0DE1, 0x0DE0, 0x806F, 0x8515]),
    (r"", "param", VALUES),
]


def hints(fname, pname):
    for pat, name, vals in HINTS:
        if re.search(pat, fname) and (name == "" or name == pname):
            return vals
    return []


def decoder(fname, p, slot):
    """Rust expression decoding parameter `p` of `fname`, and whether it is a learned enum."""
    n, t = p["name"], p["type"]
    ln = n.lower()
    if p["ptr"]:
        if t == "GLUquadric":
            return "f.quadric()", False
        if fname.startswith("glut") and n == "font":
            return "f.font()", False
        if fname.startswith("glut") and n in ("string", "extension", "procName"):
            return "f.glut_string()", False
        kind = {"GLfloat": 1, "GLclampf": 1, "GLdouble": 2, "GLclampd": 2}.get(t, 0)
        if (fname, n) in NULL_OK or (re.sub(r"(EXT|ARB)$", "", fname), n) in NULL_OK:
            return f"f.ptr_or_null({kind})", False
        if p["const"]:
            return f"f.ptr_in({kind})", False
        return "f.ptr_out()", False
    if t == "GLenum":
        return f"f.enum_({slot})", True
    if t == "GLbitfield":
        return "f.bitfield()", False
    if t == "GLboolean":
        return "f.boolean()", False
    if t in ("GLfloat", "GLclampf"):
        return "f.float()", False
    if t in ("GLdouble", "GLclampd"):
        return "f.double()", False
    if t in ("GLintptr", "GLintptrARB"):
        return "f.buf_offset()", False
    if t in ("GLsizeiptr", "GLsizeiptrARB"):
        return "f.count() as isize", False
    if t == "GLbyte":
        return "f.byte_()", False
    if t == "GLubyte":
        return "f.ubyte()", False
    if t == "GLshort":
        return "f.short()", False
    if t == "GLushort":
        return "f.ushort()", False
    # Integers.
    if ln in ("width", "height", "depth"):
        return ("f.tex_dim()" if TEX_DIMS.match(fname) else
                "f.huge_dim()" if fname in ("glViewport", "glScissor", "glCopyPixels") else "f.dim()"), False
    if "stride" in ln:
        return "f.stride()", False
    if ln in ("order", "uorder", "vorder"):
        return "f.order()", False
    if fname.startswith("glMapGrid") and ln in ("un", "vn"):
        return "f.grid_n()", False
    if fname.startswith("glEvalMesh") and ln in ("i1", "i2", "j1", "j2"):
        return "f.mesh_i()", False
    if ln in ("slices", "stacks", "loops", "sides", "nsides", "rings"):
        return "f.slices()", False
    if ln in ("n", "count", "mapsize", "range", "drawcount", "primcount", "size", "imagesize", "first", "start"):
        return "f.count()", False
    if ln == "border":
        return "f.border()", False
    if (ln == "internalformat" or ln == "param") and t == "GLint":
        return f"f.internal_format({slot})", True
    if ln == "list":
        return "f.list_name()", False
    if t == "GLuint":
        return "f.name_u()", False
    if t == "GLsizei":
        return "f.count()", False
    return "f.int_full()", False


def main():
    protos = read_protos()
    exports = read_exports()
    enums = read_enums()
    names = sorted(n for n in exports if n in protos)
    unexported = sorted(n for n in protos if n not in exports)
    # GLUT: only GLUT_FUZZED (the font symbols and the window functions are
    # exported too, and left out on purpose).
    missing = sorted(n for n in exports if n not in protos and not n.startswith("glut"))
    out = []
    w = out.append
    w("// Generated by tools/gen_fuzz_calls.py from tools/gl-entry-points.txt,")
    w("// include/GL/{gl,glext,glu,osmesa}.h and src/capi/*.rs. Do not edit.")
    w("#![allow(unused_unsafe, clippy::all, non_snake_case)]")
    w("use crate::harness::Fuzz;")
    w("")
    w("/// Every fuzzed entry point, by id.")
    w("pub const NAMES: &[&str] = &[")
    for n in names:
        w(f'    "{n}",')
    w("];")
    w("")
    w("/// Every distinct #define GL_* value of gl.h and glext.h.")
    w("pub const GL_ENUMS: &[u32] = &[")
    for i in range(0, len(enums), 10):
        w("    " + ", ".join(f"0x{v:X}" for v in enums[i:i + 10]) + ",")
    w("];")
    w("")
    arms = []
    slot = 0
    slot_hints = []
    for i, n in enumerate(names):
        mod, nparams = exports[n]
        _, ret, params = protos[n]
        if nparams is not None and len(params) != nparams:
            raise SystemExit(f"{n}: {len(params)} C parameters, {nparams} Rust ones")
        if n in CUSTOM:
            arms.append(f"        {i} => f.custom_{n}({i}),")
            continue
        core = re.sub(r"(EXT|ARB)$", "", n)
        if core in CUSTOM and core in names:
            # An alias (glDrawArraysEXT): the core function's decoder and call.
            arms.append(f"        {i} => f.custom_{core}({names.index(core)}), // {n}")
            continue
        lines = [f"        {i} => {{ // {n}"]
        learned = []
        fmt, fargs = [], []
        for k, p in enumerate(params):
            expr, is_enum = decoder(n, p, slot)
            if is_enum:
                slot_hints.append(hints(n, p["name"]))
                learned.append((slot, f"a{k}"))
                slot += 1
            lines.append(f"            let a{k} = {expr};")
            if p["ptr"]:
                fmt.append("{}")
                fargs.append(f"f.pn(a{k} as *const u8)")
            elif p["type"] in ("GLenum", "GLbitfield") or (p["name"].lower() == "internalformat"):
                fmt.append("{:#x}")
                fargs.append(f"a{k}")
            else:
                fmt.append("{:?}")
                fargs.append(f"a{k}")
        args = ", ".join(f"a{k} as _" for k in range(len(params)))
        fa = "".join(", " + a for a in fargs)
        lines.append(f'            if f.trace {{ f.log(format!("{n}({", ".join(fmt)})"{fa})); }}')
        lines.append(f"            f.enter({i});")
        lines.append("            // SAFETY: the decoders keep each pointer inside the harness's static memory, sized for the call.")
        lines.append(f"            let _r = unsafe {{ swgl::capi::{mod}::{n}({args}) }};")
        if learned:
            lines.append(f"            if f.after({i}) {{ " + " ".join(f"f.learn({s}, {a} as u32);" for s, a in learned) + " }")
        else:
            lines.append(f"            f.after({i});")
        if n in POST_SANITIZE:
            lines.append("            f.sanitize_arrays();")
        lines.append("        }")
        arms.extend(lines)
    w("/// The enum values each learned slot starts with.")
    w("pub const HINTS: &[&[u32]] = &[")
    for h in slot_hints:
        w("    &[" + ", ".join(f"0x{v:X}" for v in h) + "],")
    w("];")
    w("")
    w("/// Decodes the arguments of entry point `id` from the stream and calls it.")
    w("pub fn call(f: &mut Fuzz, id: usize) {")
    w("    match id {")
    out.extend(arms)
    w("        _ => {}")
    w("    }")
    w("}")
    w("")
    w("/// The id of an entry point by name (for the harness's scenarios).")
    w("pub fn id(name: &str) -> usize {")
    w("    NAMES.binary_search(&name).expect(name)")
    w("}")
    open(DST, "w").write("\n".join(out) + "\n")
    print(f"{DST}: {len(names)} entry points ({len(CUSTOM & set(names))} custom), "
          f"{slot} enum slots, {len(enums)} enums")
    if unexported:
        print("prototype but not exported (not fuzzed):", " ".join(unexported))
    if missing:
        print("exported but without a prototype (not fuzzed):", " ".join(missing))


if __name__ == "__main__":
    main()
