#!/usr/bin/env python3
"""Generate swgl's public headers include/GL/{gl.h,glext.h,glu.h} and tools/gl-entry-points.txt.

Only *facts* are taken from the installed system headers (by default Mesa's /usr/include/GL):
token names and values, and function names with their C parameter lists. Everything is then
written out in swgl's own layout: tokens sorted by value inside each version or extension
block, functions sorted by name, one declaration per line.

The generated files are committed, so building swgl never needs this script or Mesa.
Re-run it after changing the fact selection below:

    python3 tools/gen_headers.py [--sysinc /usr/include/GL]
"""

import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Functions that OpenGL 1.1 added to 1.0 (OpenGL 1.1 specification, appendix C).
GL11_FUNCTIONS = {
    "glAreTexturesResident", "glArrayElement", "glBindTexture", "glColorPointer",
    "glCopyTexImage1D", "glCopyTexImage2D", "glCopyTexSubImage1D", "glCopyTexSubImage2D",
    "glDeleteTextures", "glDisableClientState", "glDrawArrays", "glDrawElements",
    "glEdgeFlagPointer", "glEnableClientState", "glGenTextures", "glGetPointerv",
    "glIndexPointer", "glIndexub", "glIndexubv", "glInterleavedArrays", "glIsTexture",
    "glNormalPointer", "glPolygonOffset", "glPopClientAttrib", "glPrioritizeTextures",
    "glPushClientAttrib", "glTexCoordPointer", "glTexSubImage1D", "glTexSubImage2D",
    "glVertexPointer",
}

# Extensions declared in glext.h (ARB_multitexture lives in gl.h, as in Mesa's gl.h, where
# its prototypes are unconditional).
GLEXT_EXTENSIONS = [
    "GL_ARB_depth_texture", "GL_ARB_multisample", "GL_ARB_occlusion_query", "GL_ARB_point_parameters",
    "GL_ARB_point_sprite", "GL_ARB_shadow", "GL_ARB_shadow_ambient",
    "GL_ARB_texture_border_clamp", "GL_ARB_texture_compression", "GL_ARB_texture_cube_map",
    "GL_ARB_texture_env_combine", "GL_ARB_texture_env_crossbar", "GL_ARB_texture_env_dot3",
    "GL_ARB_texture_mirrored_repeat", "GL_ARB_texture_non_power_of_two",
    "GL_ARB_transpose_matrix", "GL_ARB_vertex_buffer_object", "GL_ARB_window_pos", "GL_MESA_window_pos",
    "GL_EXT_abgr", "GL_EXT_bgra", "GL_EXT_blend_color", "GL_EXT_blend_equation_separate",
    "GL_EXT_blend_func_separate", "GL_EXT_blend_minmax", "GL_EXT_blend_subtract",
    "GL_EXT_compiled_vertex_array", "GL_EXT_draw_range_elements", "GL_EXT_fog_coord", "GL_EXT_framebuffer_object",
    "GL_EXT_multi_draw_arrays", "GL_EXT_packed_pixels", "GL_EXT_rescale_normal", "GL_EXT_secondary_color",
    "GL_EXT_separate_specular_color", "GL_EXT_stencil_two_side", "GL_EXT_stencil_wrap",
    "GL_EXT_texture_edge_clamp", "GL_EXT_texture_env_combine",
    "GL_EXT_texture_filter_anisotropic", "GL_EXT_texture_lod_bias", "GL_EXT_vertex_array",
    "GL_NV_blend_square", "GL_NV_fog_distance", "GL_NV_light_max_exponent",
    "GL_SGIS_generate_mipmap", "GL_SWGL_specular_vector", "GL_WIN_phong_shading",
    "GL_EXT_texture3D", "GL_EXT_texture_object", "GL_EXT_copy_texture", "GL_EXT_subtexture",
    "GL_ARB_texture_env_add", "GL_EXT_texture_env_add", "GL_EXT_texture_env_dot3",
    "GL_SGIS_texture_lod", "GL_SGIS_texture_edge_clamp", "GL_EXT_shadow_funcs",
    "GL_EXT_polygon_offset", "GL_ARB_depth_clamp", "GL_NV_depth_clamp", "GL_EXT_point_parameters",
]

# The OpenGL 2.0 functions swgl offers (separate stencil and blend equations) and their
# tokens (with the point sprite origin). glext.h declares them in a block of its own, guarded
# by GL_VERSION_2_0 but without defining it: swgl is not an OpenGL 2.0 implementation.
GL20_SUBSET_FUNCTIONS = ["glBlendEquationSeparate", "glStencilFuncSeparate",
                         "glStencilMaskSeparate", "glStencilOpSeparate"]
GL20_SUBSET_TOKENS = ["GL_BLEND_EQUATION_RGB", "GL_BLEND_EQUATION_ALPHA", "GL_STENCIL_BACK_FUNC",
                      "GL_STENCIL_BACK_FAIL", "GL_STENCIL_BACK_PASS_DEPTH_FAIL",
                      "GL_STENCIL_BACK_PASS_DEPTH_PASS", "GL_POINT_SPRITE_COORD_ORIGIN",
                      "GL_LOWER_LEFT", "GL_UPPER_LEFT", "GL_STENCIL_BACK_REF",
                      "GL_STENCIL_BACK_VALUE_MASK", "GL_STENCIL_BACK_WRITEMASK"]
# OpenGL 2.1's query of the raster position's secondary colour, which swgl answers; declared
# in the same block.
GL21_SUBSET_TOKENS = ["GL_CURRENT_RASTER_SECONDARY_COLOR"]

# Extensions whose tokens we declare but whose functions we do not prototype (swgl does not
# implement them); their PFN typedefs are kept so code that loads them by pointer compiles.
ENUMS_ONLY = {"GL_ARB_texture_compression"}

# Facts for extensions that Mesa's glext.h no longer carries (from the Khronos registry).
EXTRA_EXTENSION_TOKENS = {
    "GL_EXT_texture_edge_clamp": [("GL_CLAMP_TO_EDGE_EXT", "0x812F")],
    "GL_EXT_rescale_normal": [("GL_RESCALE_NORMAL_EXT", "0x803A")],
    # Mesa's glext.h declares GL_DEPTH_CLAMP with OpenGL 3.2, not in this block.
    "GL_ARB_depth_clamp": [("GL_DEPTH_CLAMP", "0x864F")],
    # swgl's own: the specular form of GL_WIN_phong_shading's per-fragment lighting.
    "GL_SWGL_specular_vector": [("GL_LIGHT_MODEL_SPECULAR_VECTOR_SWGL", "0x19A00"),
                                ("GL_HALF_VECTOR_SWGL", "0x19A01"),
                                ("GL_REFLECTION_VECTOR_SWGL", "0x19A02")],
}

# Extension-specific typedefs (values from khrplatform.h: pointer-sized signed integers).
EXTENSION_TYPEDEFS = {
    "GL_ARB_vertex_buffer_object": ["GLsizeiptrARB", "GLintptrARB"],
}

# GLU functions swgl exports today. The rest of GLU 1.3 is added by later work.
GLU_EXPORTED = [
    "gluCheckExtension", "gluCylinder", "gluDeleteQuadric", "gluDisk", "gluErrorString",
    "gluGetString", "gluLookAt", "gluNewQuadric", "gluOrtho2D", "gluPartialDisk",
    "gluPerspective", "gluProject", "gluQuadricCallback", "gluQuadricDrawStyle",
    "gluQuadricNormals", "gluQuadricOrientation", "gluQuadricTexture", "gluSphere",
    "gluUnProject", "gluUnProject4", "gluPickMatrix",
    "gluScaleImage", "gluBuild1DMipmaps", "gluBuild2DMipmaps", "gluBuild3DMipmaps",
    "gluBuild1DMipmapLevels", "gluBuild2DMipmapLevels", "gluBuild3DMipmapLevels",
]


# ---------------------------------------------------------------------------------------------
# Reading facts
# ---------------------------------------------------------------------------------------------

def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def norm_param(p):
    """'const  GLvoid   * pixels' -> 'const GLvoid *pixels'."""
    p = " ".join(p.split())
    p = re.sub(r"\s*\*\s*", " *", p)
    p = p.replace("* *", "**")
    return p.strip()


def norm_params(plist):
    plist = " ".join(plist.split())
    if plist in ("", "void"):
        return ["void"]
    return [norm_param(p) for p in plist.split(",")]


def norm_type(t):
    t = " ".join(t.split())
    t = re.sub(r"\s*\*\s*", " *", t).replace("* *", "**")
    return t.strip()


class Facts:
    """Tokens, prototypes and PFN typedefs of one block of a header, in source order."""

    def __init__(self):
        self.tokens = []   # (name, value)
        self.protos = []   # (ret, name, [params])
        self.pfns = []     # (ret, name, [params])


def read_block(text, feature_macros=False):
    """Facts of a header block. Feature macros (GL_VERSION_1_2, GL_ARB_imaging: names with
    lower-case letters or GL_VERSION_) are skipped unless asked for."""
    text = strip_comments(text)
    f = Facts()
    for m in re.finditer(r"^[ \t]*#[ \t]*define[ \t]+(GLU?_\w+)[ \t]+(\S+)", text, re.M):
        name = m.group(1)
        if not feature_macros and (re.search(r"[a-z]", name) or name.startswith("GL_VERSION_")):
            continue
        f.tokens.append((name, m.group(2)))
    for m in re.finditer(
            r"GLAPI\s+([^;()]*?)\s*\b(?:GLAPIENTRY|APIENTRY)\s+(glu?\w+)\s*\(([^)]*)\)\s*;", text):
        f.protos.append((norm_type(m.group(1)), m.group(2), norm_params(m.group(3))))
    for m in re.finditer(
            r"typedef\s+([^;()]*?)\s*\(\s*APIENTRYP\s+(PFN\w+)\s*\)\s*\(([^)]*)\)\s*;", text):
        f.pfns.append((norm_type(m.group(1)), m.group(2), norm_params(m.group(3))))
    return f


def split_mesa_gl_h(text):
    """Cut Mesa's gl.h at its section comments: 1.0/1.1, 1.2, imaging, 1.3, ARB_multitexture."""
    marks = [
        ("1.2", r"^ \* OpenGL 1\.2\s*$"),
        ("imaging", r"^ \* GL_ARB_imaging\s*$"),
        ("1.3", r"^ \* OpenGL 1\.3\s*$"),
        ("GL_ARB_multitexture", r"^ \* GL_ARB_multitexture\b"),
        ("end", r"^#if defined\(GL_GLEXT_LEGACY\)"),
    ]
    pos = []
    for key, rx in marks:
        m = re.search(rx, text, re.M)
        if not m:
            sys.exit("gen_headers: cannot find section %r in gl.h" % key)
        pos.append((key, m.start()))
    start = re.search(r"^ \* Constants", text, re.M).start()
    parts = {}
    prev_key, prev = "1.0", start
    for key, p in pos:
        parts[prev_key] = text[prev:p]
        prev_key, prev = key, p
    return parts


def glext_block(text, name):
    rx = r"^#ifndef %s\n#define %s 1\n(.*?)^#endif /\* %s \*/" % (name, name, name)
    m = re.search(rx, text, re.M | re.S)
    return m.group(1) if m else None


# ---------------------------------------------------------------------------------------------
# Writing
# ---------------------------------------------------------------------------------------------

def value_key(v):
    try:
        return (0, int(v.rstrip("uUlL"), 0))
    except ValueError:
        return (1, 0)


def token_lines(tokens):
    """Bit masks first, then the other tokens, each sorted by value."""
    bits = [t for t in tokens if re.search(r"_BIT(_[A-Z]+)?$|_ATTRIB_BITS$", t[0])]
    rest = [t for t in tokens if t not in bits]
    out = []
    for group in (bits, rest):
        if out and group:
            out.append("")
        for name, value in sorted(group, key=lambda t: (value_key(t[1]), t[0])):
            out.append("#define %-44s %s" % (name, value))
    return out


def banner(title):
    return "/* ---- %s %s */" % (title, "-" * max(4, 80 - len(title)))


def c_ret(ret):
    return ret if ret.endswith("*") else ret + " "


def proto_line(p, api="GLAPIENTRY"):
    ret, name, params = p
    return "GLAPI %s %s %s(%s);" % (ret, api, name, ", ".join(params))


def pfn_line(p):
    ret, name, params = p
    return "typedef %s(APIENTRYP %s)(%s);" % (c_ret(ret), name, ", ".join(params))


def entry_line(p):
    ret, name, params = p
    return "%s%s(%s)" % (c_ret(ret), name, ", ".join(params))


def pfn_name(fname):
    return "PFN" + fname.upper() + "PROC"


# Pointer types as the reference headers spell them; filled in by main().
MESA_PFNS = {}


def pfns_for(protos):
    """Pointer types for functions; Mesa's own spelling where it has one (it may write
    GLfloat where the prototype says GLclampf)."""
    out = []
    for (r, n, ps) in protos:
        name = pfn_name(n)
        out.append(MESA_PFNS.get(name, (r, name, ps)))
    return out



GENERATED = ("/* Generated by tools/gen_headers.py from facts (token values, C signatures) read\n"
             " * out of Mesa's headers; tests/headers.rs checks them against Mesa again.\n"
             " * Edit the generator, not this file. */\n")


class Seen:
    def __init__(self):
        self.names = set()

    def fresh(self, tokens):
        out = []
        for n, v in tokens:
            if n not in self.names:
                self.names.add(n)
                out.append((n, v))
        return out


def write(path, lines):
    with open(path, "w") as f:
        f.write("\n".join(lines).rstrip("\n") + "\n")
    print("wrote", os.path.relpath(path, ROOT))


# The macros every header uses in its declarations, each defined only if not
# yet defined. gl.h defines them; glu.h and glext.h repeat the block so that
# they compile after another loader's gl.h (glad, GLEW), whose include guard
# keeps ours out and which may not define them all.
CALLING_CONVENTION = [
    "#ifndef GLAPIENTRY",
    "#  if defined(_WIN32) && !defined(__CYGWIN__)",
    "#    define GLAPIENTRY __stdcall",
    "#  else",
    "#    define GLAPIENTRY",
    "#  endif",
    "#endif",
    "",
    "#ifndef GLAPI",
    "#  if defined(__GNUC__) && __GNUC__ >= 4",
    "#    define GLAPI __attribute__((visibility(\"default\")))",
    "#  else",
    "#    define GLAPI extern",
    "#  endif",
    "#endif",
    "",
    "#ifndef APIENTRY",
    "#define APIENTRY GLAPIENTRY",
    "#endif",
    "#ifndef APIENTRYP",
    "#define APIENTRYP APIENTRY *",
    "#endif",
    "#ifndef GLAPIENTRYP",
    "#define GLAPIENTRYP GLAPIENTRY *",
    "#endif",
]



def gen_gl_h(versions, multitex, seen):
    L = []
    L += ["/*",
          " * swgl -- OpenGL 1.0 to 1.5 fixed-function API, implemented on the CPU.",
          " *",
          " * Names, token values and C signatures are those of the OpenGL specification, so",
          " * programs written against Mesa's <GL/gl.h> compile unchanged. The include guard",
          " * matches Mesa's, so only one of the two headers is ever seen by a translation unit.",
          " */"]
    L += [GENERATED.rstrip("\n")]
    L += ["",
          "#if !defined(__gl_h_) && !defined(__GL_H__)",
          "#define __gl_h_",
          "#define __GL_H__",
          "",
          banner("Calling convention and visibility"),
          "",
          *CALLING_CONVENTION,
          "",
          "#ifdef __cplusplus",
          "extern \"C\" {",
          "#endif",
          "",
          banner("Versions this header describes"),
          ""]
    for v in ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5"):
        L.append("#define GL_VERSION_%s 1" % v)
    L += ["#define GL_ARB_imaging 1",
          "",
          banner("Scalar types"),
          "",
          "typedef unsigned int   GLenum;",
          "typedef unsigned char  GLboolean;",
          "typedef unsigned int   GLbitfield;",
          "typedef void           GLvoid;",
          "typedef signed char    GLbyte;",
          "typedef short          GLshort;",
          "typedef int            GLint;",
          "typedef unsigned char  GLubyte;",
          "typedef unsigned short GLushort;",
          "typedef unsigned int   GLuint;",
          "typedef int            GLsizei;",
          "typedef float          GLfloat;",
          "typedef float          GLclampf;   /* clamped to [0, 1] */",
          "typedef double         GLdouble;",
          "typedef double         GLclampd;   /* clamped to [0, 1] */",
          "typedef char           GLchar;",
          "/* Pointer-sized signed integers, as khrplatform.h defines them (OpenGL 1.5). */",
          "#if defined(_WIN64)",
          "typedef signed long long int GLintptr;",
          "typedef signed long long int GLsizeiptr;",
          "#else",
          "typedef signed long int GLintptr;",
          "typedef signed long int GLsizeiptr;",
          "#endif",
          ""]
    titles = {"1.0": "OpenGL 1.0 and 1.1", "1.2": "OpenGL 1.2 (with the ARB_imaging subset)",
              "1.3": "OpenGL 1.3", "1.4": "OpenGL 1.4", "1.5": "OpenGL 1.5"}
    for key in ("1.0", "1.2", "1.3", "1.4", "1.5"):
        toks = seen.fresh(versions[key]["tokens"])
        L += [banner(titles[key] + " tokens"), ""]
        L += token_lines(toks)
        L += [""]
    # Prototypes.
    for key, title in (("1.0", "OpenGL 1.0"), ("1.1", "OpenGL 1.1"), ("1.2", "OpenGL 1.2"),
                       ("1.3", "OpenGL 1.3"), ("1.4", "OpenGL 1.4"), ("1.5", "OpenGL 1.5")):
        protos = sorted(versions[key]["protos"], key=lambda p: p[1])
        L += [banner(title + " functions"), ""]
        guarded = key in ("1.4", "1.5")
        if guarded:
            L += ["/* Like Mesa, the 1.4 and 1.5 prototypes are only declared when",
                  " * GL_GLEXT_PROTOTYPES is defined (programs often declare their own pointer",
                  " * variables with these names). swgl exports all of them. */",
                  "#ifdef GL_GLEXT_PROTOTYPES"]
        L += [proto_line(p) for p in protos]
        if guarded:
            L += ["#endif /* GL_GLEXT_PROTOTYPES */"]
        L += [""]
        if key in ("1.2", "1.3"):
            L += ["/* Pointer types for the %s functions (Mesa's gl.h declares some of them"
                  % title, " * here too; glext.h has those of 1.4 and 1.5). */"]
            L += [pfn_line(p) for p in pfns_for(protos)]
            L += [""]
    # ARB_multitexture.
    L += [banner("GL_ARB_multitexture"),
          "",
          "#ifndef GL_ARB_multitexture",
          "#define GL_ARB_multitexture 1"]
    L += token_lines(seen.fresh(multitex.tokens))
    protos = sorted(multitex.protos, key=lambda p: p[1])
    L += [proto_line(p) for p in protos]
    L += [pfn_line(p) for p in pfns_for(protos)]
    L += ["#endif /* GL_ARB_multitexture */",
          "",
          "#ifndef GL_GLEXT_LEGACY",
          "#include <GL/glext.h>",
          "#endif",
          "",
          "#ifdef __cplusplus",
          "}",
          "#endif",
          "",
          "#endif /* __gl_h_ */"]
    return L


def gen_glext_h(versions, exts, glext_version, seen):
    L = ["/*",
         " * swgl -- OpenGL extensions of the 1.x era that swgl knows about, and pointer types",
         " * for the OpenGL 1.4 and 1.5 functions. Included by <GL/gl.h> unless GL_GLEXT_LEGACY",
         " * is defined. Prototypes are declared only if GL_GLEXT_PROTOTYPES is defined.",
         " * The include guard matches Mesa's glext.h.",
         " */",
         GENERATED.rstrip("\n"),
         "",
         "#ifndef __gl_glext_h_",
         "#define __gl_glext_h_ 1",
         "",
         "#include <GL/gl.h>",
         "",
         *CALLING_CONVENTION,
         "",
         "/* Mesa's glext.h brings in <stdint.h> (through khrplatform.h); programs rely on it. */",
         "#include <stdint.h>",
         "",
         "#ifdef __cplusplus",
         "extern \"C\" {",
         "#endif",
         "",
         "#define GL_GLEXT_VERSION %s" % glext_version,
         ""]
    # After a gl.h of an older version (Mesa's is 1.3, Windows' 1.1), the
    # versions it lacks, as Mesa's glext.h declares them; after ours they are
    # all defined already and these blocks are skipped.
    for key, title in (("1.2", "OpenGL 1.2"), ("1.3", "OpenGL 1.3"), ("1.4", "OpenGL 1.4"), ("1.5", "OpenGL 1.5")):
        macro = "GL_VERSION_%s" % key.replace(".", "_")
        L += [banner(title + " for an older gl.h"), "", "#ifndef " + macro, "#define %s 1" % macro]
        if key == "1.5":
            L += ["#if defined(_WIN64)",
                  "typedef signed long long int GLintptr;",
                  "typedef signed long long int GLsizeiptr;",
                  "#else",
                  "typedef signed long int GLintptr;",
                  "typedef signed long int GLsizeiptr;",
                  "#endif"]
        L += token_lines(versions[key]["tokens"])
        protos = sorted(versions[key]["protos"], key=lambda p: p[1])
        if key in ("1.2", "1.3"):
            L += [pfn_line(p) for p in pfns_for(protos)]
        L += ["#ifdef GL_GLEXT_PROTOTYPES"]
        L += [proto_line(p) for p in protos]
        L += ["#endif", "#endif /* %s */" % macro, ""]
    for key, title in (("1.4", "OpenGL 1.4"), ("1.5", "OpenGL 1.5")):
        protos = sorted(versions[key]["protos"], key=lambda p: p[1])
        L += [banner("Pointer types for the %s functions" % title), ""]
        L += [pfn_line(p) for p in pfns_for(protos)]
        L += [""]
    sub = versions["2.0 subset"]
    L += [banner("The OpenGL 2.0 functions swgl offers (GL_VERSION_2_0 is not defined)"), "",
          "#ifndef GL_VERSION_2_0"]
    L += token_lines(sub["tokens"])
    protos = sorted(sub["protos"], key=lambda p: p[1])
    L += [pfn_line(p) for p in pfns_for(protos)]
    L += ["#ifdef GL_GLEXT_PROTOTYPES"]
    L += [proto_line(p) for p in protos]
    L += ["#endif", "#endif /* GL_VERSION_2_0 */", ""]
    for ext in exts:
        name, f = ext
        L += [banner(name),
              "",
              "#ifndef %s" % name,
              "#define %s 1" % name]
        for t in EXTENSION_TYPEDEFS.get(name, []):
            L += ["#if defined(_WIN64)",
                  "typedef signed long long int %s;" % t,
                  "#else",
                  "typedef signed long int %s;" % t,
                  "#endif"]
        L += token_lines(seen.fresh(f.tokens))
        protos = sorted(f.protos, key=lambda p: p[1])
        L += [pfn_line(p) for p in pfns_for(protos)]
        if protos and name not in ENUMS_ONLY:
            L += ["#ifdef GL_GLEXT_PROTOTYPES"]
            L += [proto_line(p, "APIENTRY") for p in protos]
            L += ["#endif"]
        L += ["#endif /* %s */" % name, ""]
    L += ["#ifdef __cplusplus",
          "}",
          "#endif",
          "",
          "#endif /* __gl_glext_h_ */"]
    return L


def gen_glu_h(facts):
    by_name = {p[1]: p for p in facts.protos}
    missing = [n for n in GLU_EXPORTED if n not in by_name]
    if missing:
        sys.exit("gen_headers: not in glu.h: %s" % missing)
    L = ["/*",
         " * swgl -- the OpenGL Utility library (GLU 1.3) as far as swgl implements it.",
         " * All GLU 1.3 tokens and types are declared; functions are declared as they become",
         " * available in libswgl. The include guard matches Mesa's glu.h.",
         " */",
         GENERATED.rstrip("\n"),
         "",
         "#ifndef __glu_h__",
         "#define __glu_h__",
         "",
         "#include <GL/gl.h>",
         "",
         *CALLING_CONVENTION,
         "",
         "#ifdef __cplusplus",
         "extern \"C\" {",
         "#endif",
         "",
         banner("Tokens"),
         ""]
    L += token_lines(facts.tokens)
    L += ["",
          banner("Object types (opaque)"),
          "",
          "#ifdef __cplusplus",
          "class GLUnurbs;",
          "class GLUquadric;",
          "class GLUtesselator;",
          "#else",
          "typedef struct GLUnurbs GLUnurbs;",
          "typedef struct GLUquadric GLUquadric;",
          "typedef struct GLUtesselator GLUtesselator;",
          "#endif",
          "typedef GLUnurbs GLUnurbsObj;",
          "typedef GLUquadric GLUquadricObj;",
          "typedef GLUtesselator GLUtesselatorObj;",
          "typedef GLUtesselator GLUtriangulatorObj;",
          "",
          "/* Callbacks are passed as this type and cast back by GLU according to `which`. */",
          "typedef void (GLAPIENTRYP _GLUfuncptr)(void);",
          "",
          banner("Functions available in libswgl"),
          ""]
    L += [proto_line(by_name[n]) for n in sorted(GLU_EXPORTED)]
    L += ["",
          banner("Not yet implemented"),
          "/* The tessellator (gluNewTess ... gluTessVertex,",
          " * gluBeginPolygon/gluNextContour/gluEndPolygon) and NURBS (gluNewNurbsRenderer ...",
          " * gluPwlCurve) are declared here, sorted into the list above, as libswgl gains them.",
          " * tools/gen_headers.py: add the name to GLU_EXPORTED and re-run. */",
          "",
          "#ifdef __cplusplus",
          "}",
          "#endif",
          "",
          "#endif /* __glu_h__ */"]
    return L


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sysinc", default="/usr/include/GL",
                    help="directory with the reference gl.h, glext.h, glu.h")
    args = ap.parse_args()
    rd = lambda n: open(os.path.join(args.sysinc, n)).read()
    gl_text, glext_text, glu_text = rd("gl.h"), rd("glext.h"), rd("glu.h")

    parts = split_mesa_gl_h(gl_text)
    f10 = read_block(parts["1.0"])
    f12 = read_block(parts["1.2"])
    fimg = read_block(parts["imaging"])
    f13 = read_block(parts["1.3"])
    multitex = read_block(parts["GL_ARB_multitexture"])
    x = {v: read_block(glext_block(glext_text, "GL_VERSION_" + v) or "")
         for v in ("1_2", "1_3", "1_4", "1_5")}

    names10 = {p[1] for p in f10.protos}
    absent = GL11_FUNCTIONS - names10
    if absent:
        sys.exit("gen_headers: 1.1 functions not found: %s" % sorted(absent))

    def merge_tokens(*lists):
        out, seen = [], set()
        for lst in lists:
            for n, v in lst:
                if n not in seen:
                    seen.add(n)
                    out.append((n, v))
        return out

    versions = {
        "1.0": {"tokens": f10.tokens,
                "protos": [p for p in f10.protos if p[1] not in GL11_FUNCTIONS]},
        "1.1": {"protos": [p for p in f10.protos if p[1] in GL11_FUNCTIONS]},
        "1.2": {"tokens": merge_tokens(f12.tokens, fimg.tokens, x["1_2"].tokens),
                "protos": f12.protos + fimg.protos},
        "1.3": {"tokens": merge_tokens(f13.tokens, x["1_3"].tokens),
                "protos": f13.protos},
        "1.4": {"tokens": x["1_4"].tokens,
                # glBlendColor and glBlendEquation became core in 1.4; declared with 1.2 above.
                "protos": [p for p in x["1_4"].protos
                           if p[1] not in {q[1] for q in f12.protos + fimg.protos}]},
        "1.5": {"tokens": x["1_5"].tokens, "protos": x["1_5"].protos},
    }
    f20 = read_block(glext_block(glext_text, "GL_VERSION_2_0") or "")
    f21 = read_block(glext_block(glext_text, "GL_VERSION_2_1") or "")
    versions["2.0 subset"] = {
        "tokens": [t for t in f20.tokens if t[0] in GL20_SUBSET_TOKENS]
                  + [t for t in f21.tokens if t[0] in GL21_SUBSET_TOKENS],
        "protos": [p for p in f20.protos if p[1] in GL20_SUBSET_FUNCTIONS],
    }
    if len(versions["2.0 subset"]["protos"]) != len(GL20_SUBSET_FUNCTIONS) or \
            len(versions["2.0 subset"]["tokens"]) != len(GL20_SUBSET_TOKENS) + len(GL21_SUBSET_TOKENS):
        sys.exit("gen_headers: GL 2.0 facts not found")
    # Sanity: every 1.2/1.3 function of glext.h is in the gl.h sections.
    for v, key in (("1_2", "1.2"), ("1_3", "1.3")):
        have = {p[1] for p in versions[key]["protos"]}
        lost = [p[1] for p in x[v].protos if p[1] not in have]
        if lost:
            sys.exit("gen_headers: glext.h %s functions missing from gl.h: %s" % (v, lost))

    exts = []
    for name in GLEXT_EXTENSIONS:
        block = glext_block(glext_text, name)
        f = read_block(block) if block is not None else Facts()
        f.tokens += EXTRA_EXTENSION_TOKENS.get(name, [])
        if block is None and name not in EXTRA_EXTENSION_TOKENS:
            sys.exit("gen_headers: no facts for %s" % name)
        exts.append((name, f))
    exts.sort(key=lambda e: (0 if e[0].startswith("GL_ARB_") else
                             1 if e[0].startswith("GL_EXT_") else 2, e[0]))

    m = re.search(r"^#define GL_GLEXT_VERSION (\d+)", glext_text, re.M)
    glext_version = m.group(1)

    # Pointer types as Mesa declares them: gl.h first, then glext.h (incl. ARB_imaging).
    for f in [read_block(t) for t in (gl_text, glext_block(glext_text, "GL_ARB_imaging") or "",
                                      glext_text)]:
        for q in f.pfns:
            MESA_PFNS.setdefault(q[1], q)

    seen = Seen()
    inc = os.path.join(ROOT, "include", "GL")
    os.makedirs(inc, exist_ok=True)
    write(os.path.join(inc, "gl.h"), gen_gl_h(versions, multitex, seen))
    write(os.path.join(inc, "glext.h"), gen_glext_h(versions, exts, glext_version, seen))
    write(os.path.join(inc, "glu.h"), gen_glu_h(read_block(glu_text, feature_macros=True)))

    E = ["# OpenGL 1.0-1.5 entry points declared by include/GL/gl.h, one per line, exactly as",
         "# declared there (without GLAPI/GLAPIENTRY). Checklist for the C entry points;",
         "# tests/abi.rs checks that libswgl.so exports each one.",
         "# Generated by tools/gen_headers.py."]
    groups = [("1.0", versions["1.0"]["protos"]), ("1.1", versions["1.1"]["protos"]),
              ("1.2", f12.protos), ("1.2 imaging subset (GL_ARB_imaging)", fimg.protos),
              ("1.3", f13.protos), ("1.4", versions["1.4"]["protos"]),
              ("1.5", versions["1.5"]["protos"]),
              ("2.0 subset (separate stencil and blend equations)", versions["2.0 subset"]["protos"]),
              ("GL_ARB_multitexture (declared unconditionally by gl.h)", multitex.protos)]
    total = 0
    for title, protos in groups:
        E += ["", "# " + title]
        E += [entry_line(p) for p in sorted(protos, key=lambda p: p[1])]
        total += len(protos)
    write(os.path.join(ROOT, "tools", "gl-entry-points.txt"), E)
    print("%d GL entry points" % total)


if __name__ == "__main__":
    main()
