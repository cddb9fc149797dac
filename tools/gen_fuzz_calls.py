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
}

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
                     ("osmesa.h", r"GLAPI\s+([^;#]*?)\s*GLAPIENTRY\s+(\w+)\s*\((.*?)\);")):
        text = open(os.path.join(ROOT, "include", "GL", hdr)).read()
        for m in re.finditer(pat, text, re.S):
            ret, name, params = m.group(1), m.group(2), " ".join(m.group(3).split())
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
        for m in re.finditer(r"\b((?:gl|glu|OSMesa)[A-Z]\w*)\b", code):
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


def decoder(fname, p, slot):
    """Rust expression decoding parameter `p` of `fname`, and whether it is a learned enum."""
    n, t = p["name"], p["type"]
    ln = n.lower()
    if p["ptr"]:
        if t == "GLUquadric":
            return "f.quadric()", False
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
    if ln in ("slices", "stacks", "loops"):
        return "f.slices()", False
    if ln in ("n", "count", "mapsize", "range", "drawcount", "primcount", "size", "imagesize", "first", "start"):
        return "f.count()", False
    if ln == "border":
        return "f.border()", False
    if ln == "internalformat" and t == "GLint":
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
    missing = sorted(n for n in exports if n not in protos)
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
        lines.append(f"            let _r = unsafe {{ swgl::capi::{mod}::{n}({args}) }};")
        if learned:
            lines.append(f"            if f.after({i}) {{ " + " ".join(f"f.learn({s}, {a} as u32);" for s, a in learned) + " }")
        else:
            lines.append(f"            f.after({i});")
        lines.append("        }")
        arms.extend(lines)
    w(f"/// Number of learned enum parameters (`Fuzz::enum_` slots).")
    w(f"pub const ENUM_SLOTS: usize = {slot};")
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
