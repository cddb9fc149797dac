/* The state variables of OpenGL 1.5 (chapter 6, tables 6.5-6.30) as data:
 * one `struct var` per variable (how to query it, with how many values),
 * grouped in tables by section. Shared by state_dump.c (which logs every
 * table) and entry_points_args.c (which takes a snapshot of the state
 * before and after each failing call: a call that raises an error changes
 * no state). */
#ifndef STATE_VARS_H
#define STATE_VARS_H
#include "common.h"
#include <GL/glext.h>

enum {
    K_GET,      /* glGetIntegerv/Floatv/Doublev/Booleanv */
    K_GETNI,    /* the same without glGetIntegerv */
    K_EN,       /* glIsEnabled and the four glGet */
    K_LIGHT,    /* glGetLightfv/iv */
    K_MAT,      /* glGetMaterialfv/iv */
    K_TEXENV,   /* glGetTexEnvfv/iv */
    K_TEXGEN,   /* glGetTexGenfv/iv/dv */
    K_TEXPARAM, /* glGetTexParameterfv/iv */
    K_TEXPARAMNI,
    K_TEXLEVEL, /* glGetTexLevelParameteriv/fv, level 0 */
    K_CLIP,     /* glGetClipPlane */
    K_MAP,      /* glGetMapfv/iv/dv */
    K_PMAP,     /* glGetPixelMapfv/uiv/usv */
    K_PMAPNUI,  /* the same without glGetPixelMapuiv */
    K_BUF       /* glGetBufferParameteriv */
};

struct var {
    const char *name;
    int kind;
    GLenum target;
    GLenum pname;
    int n;
};

#define G(p, n) {#p, K_GET, 0, p, n}
#define GNI(p, n) {#p, K_GETNI, 0, p, n}
#define EN(p) {#p, K_EN, 0, p, 1}
#define LTS(s, l, p, n) {s " " #p, K_LIGHT, l, p, n}
#define MTS(s, f, p, n) {s " " #p, K_MAT, f, p, n}
#define TGS(s, c, p, n) {s " " #p, K_TEXGEN, c, p, n}
#define MPS(s, m, q, n) {s " " #q, K_MAP, m, q, n}
#define ENS(s, p) {s, K_EN, 0, p, 1}
#define TE(t, p, n) {#t " " #p, K_TEXENV, t, p, n}
#define TP(t, p, n) {#t " " #p, K_TEXPARAM, t, p, n}
#define TPNI(t, p, n) {#t " " #p, K_TEXPARAMNI, t, p, n}
#define TL(t, p) {#t " level 0 " #p, K_TEXLEVEL, t, p, 1}
#define CP(p) {#p, K_CLIP, p, 0, 4}
#define PM(m, n) {#m, K_PMAP, m, 0, n}
#define PMNUI(m, n) {#m, K_PMAPNUI, m, 0, n}
#define BP(p) {"GL_ARRAY_BUFFER " #p, K_BUF, GL_ARRAY_BUFFER, p, 1}
#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* ---------------------------------------------------------------- tables */

static const struct var v_enables[] = {
    EN(GL_ALPHA_TEST), EN(GL_AUTO_NORMAL), EN(GL_BLEND), EN(GL_CLIP_PLANE0), EN(GL_CLIP_PLANE1),
    EN(GL_CLIP_PLANE2), EN(GL_CLIP_PLANE3), EN(GL_CLIP_PLANE4), EN(GL_CLIP_PLANE5),
    EN(GL_COLOR_LOGIC_OP), EN(GL_COLOR_MATERIAL), EN(GL_COLOR_SUM), EN(GL_CULL_FACE),
    EN(GL_DEPTH_TEST), EN(GL_DITHER), EN(GL_FOG), EN(GL_INDEX_LOGIC_OP), EN(GL_LIGHT0),
    EN(GL_LIGHT1), EN(GL_LIGHT2), EN(GL_LIGHT3), EN(GL_LIGHT4), EN(GL_LIGHT5), EN(GL_LIGHT6),
    EN(GL_LIGHT7), EN(GL_LIGHTING), EN(GL_LINE_SMOOTH), EN(GL_LINE_STIPPLE),
    EN(GL_MAP1_COLOR_4), EN(GL_MAP1_INDEX), EN(GL_MAP1_NORMAL), EN(GL_MAP1_TEXTURE_COORD_1),
    EN(GL_MAP1_TEXTURE_COORD_2), EN(GL_MAP1_TEXTURE_COORD_3), EN(GL_MAP1_TEXTURE_COORD_4),
    EN(GL_MAP1_VERTEX_3), EN(GL_MAP1_VERTEX_4), EN(GL_MAP2_COLOR_4), EN(GL_MAP2_INDEX),
    EN(GL_MAP2_NORMAL), EN(GL_MAP2_TEXTURE_COORD_1), EN(GL_MAP2_TEXTURE_COORD_2),
    EN(GL_MAP2_TEXTURE_COORD_3), EN(GL_MAP2_TEXTURE_COORD_4), EN(GL_MAP2_VERTEX_3),
    EN(GL_MAP2_VERTEX_4), EN(GL_MULTISAMPLE), EN(GL_NORMALIZE), EN(GL_POINT_SMOOTH),
    EN(GL_POLYGON_OFFSET_FILL), EN(GL_POLYGON_OFFSET_LINE), EN(GL_POLYGON_OFFSET_POINT),
    EN(GL_POLYGON_SMOOTH), EN(GL_POLYGON_STIPPLE), EN(GL_RESCALE_NORMAL),
    EN(GL_SAMPLE_ALPHA_TO_COVERAGE), EN(GL_SAMPLE_ALPHA_TO_ONE), EN(GL_SAMPLE_COVERAGE),
    EN(GL_SCISSOR_TEST), EN(GL_STENCIL_TEST), EN(GL_TEXTURE_1D), EN(GL_TEXTURE_2D),
    EN(GL_TEXTURE_3D), EN(GL_TEXTURE_CUBE_MAP), EN(GL_TEXTURE_GEN_S), EN(GL_TEXTURE_GEN_T),
    EN(GL_TEXTURE_GEN_R), EN(GL_TEXTURE_GEN_Q),
};

static const struct var v_lights_color_sum[] = {
    EN(GL_LIGHT0), EN(GL_LIGHT1), EN(GL_LIGHT2), EN(GL_LIGHT3), EN(GL_LIGHT4), EN(GL_LIGHT5),
    EN(GL_LIGHT6), EN(GL_LIGHT7), EN(GL_COLOR_SUM),
};

static const struct var v_client_enables[] = {
    EN(GL_VERTEX_ARRAY), EN(GL_NORMAL_ARRAY), EN(GL_COLOR_ARRAY), EN(GL_INDEX_ARRAY),
    EN(GL_TEXTURE_COORD_ARRAY), EN(GL_EDGE_FLAG_ARRAY), EN(GL_FOG_COORD_ARRAY),
    EN(GL_SECONDARY_COLOR_ARRAY),
};

/* Table 6.5, current values; the texture coordinates per unit below. */
static const struct var v_current_initial[] = {
    G(GL_CURRENT_COLOR, 4), G(GL_CURRENT_SECONDARY_COLOR, 4), G(GL_CURRENT_INDEX, 1),
    G(GL_CURRENT_NORMAL, 3), G(GL_CURRENT_FOG_COORD, 1), G(GL_EDGE_FLAG, 1),
    G(GL_CURRENT_RASTER_POSITION, 4), G(GL_CURRENT_RASTER_POSITION_VALID, 1),
    G(GL_CURRENT_RASTER_DISTANCE, 1), G(GL_CURRENT_RASTER_COLOR, 4),
    G(GL_CURRENT_RASTER_INDEX, 1),
};

/* The raster distance may be approximated (2.13, 3.10) and the raster
 * index is undefined in RGBA mode: only their initial values are logged. */
static const struct var v_current[] = {
    G(GL_CURRENT_COLOR, 4), G(GL_CURRENT_SECONDARY_COLOR, 4), G(GL_CURRENT_INDEX, 1),
    G(GL_CURRENT_NORMAL, 3), G(GL_CURRENT_FOG_COORD, 1), G(GL_EDGE_FLAG, 1),
    G(GL_CURRENT_RASTER_POSITION, 4), G(GL_CURRENT_RASTER_POSITION_VALID, 1),
    G(GL_CURRENT_RASTER_COLOR, 4),
};

static const struct var v_current_unit[] = {
    G(GL_CURRENT_TEXTURE_COORDS, 4), G(GL_CURRENT_RASTER_TEXTURE_COORDS, 4),
};

/* Colours outside [-1, 1] have no integer form (6.1.2). */
static const struct var v_current_color_ni[] = {
    GNI(GL_CURRENT_COLOR, 4),
};

static const struct var v_raster_valid[] = {
    G(GL_CURRENT_RASTER_POSITION_VALID, 1),
};

/* Table 6.6-6.7, vertex arrays (client). */
static const struct var v_arrays[] = {
    G(GL_CLIENT_ACTIVE_TEXTURE, 1),
    G(GL_VERTEX_ARRAY_SIZE, 1), G(GL_VERTEX_ARRAY_TYPE, 1), G(GL_VERTEX_ARRAY_STRIDE, 1),
    G(GL_NORMAL_ARRAY_TYPE, 1), G(GL_NORMAL_ARRAY_STRIDE, 1),
    G(GL_FOG_COORD_ARRAY_TYPE, 1), G(GL_FOG_COORD_ARRAY_STRIDE, 1),
    G(GL_COLOR_ARRAY_SIZE, 1), G(GL_COLOR_ARRAY_TYPE, 1), G(GL_COLOR_ARRAY_STRIDE, 1),
    G(GL_SECONDARY_COLOR_ARRAY_SIZE, 1), G(GL_SECONDARY_COLOR_ARRAY_TYPE, 1),
    G(GL_SECONDARY_COLOR_ARRAY_STRIDE, 1),
    G(GL_INDEX_ARRAY_TYPE, 1), G(GL_INDEX_ARRAY_STRIDE, 1),
    G(GL_EDGE_FLAG_ARRAY_STRIDE, 1),
    G(GL_ARRAY_BUFFER_BINDING, 1), G(GL_ELEMENT_ARRAY_BUFFER_BINDING, 1),
    G(GL_VERTEX_ARRAY_BUFFER_BINDING, 1), G(GL_NORMAL_ARRAY_BUFFER_BINDING, 1),
    G(GL_COLOR_ARRAY_BUFFER_BINDING, 1), G(GL_INDEX_ARRAY_BUFFER_BINDING, 1),
    G(GL_EDGE_FLAG_ARRAY_BUFFER_BINDING, 1), G(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, 1),
    G(GL_FOG_COORD_ARRAY_BUFFER_BINDING, 1),
    EN(GL_VERTEX_ARRAY), EN(GL_NORMAL_ARRAY), EN(GL_COLOR_ARRAY), EN(GL_INDEX_ARRAY),
    EN(GL_EDGE_FLAG_ARRAY), EN(GL_FOG_COORD_ARRAY), EN(GL_SECONDARY_COLOR_ARRAY),
};

static const struct var v_arrays_unit[] = {
    G(GL_TEXTURE_COORD_ARRAY_SIZE, 1), G(GL_TEXTURE_COORD_ARRAY_TYPE, 1),
    G(GL_TEXTURE_COORD_ARRAY_STRIDE, 1), G(GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, 1),
    EN(GL_TEXTURE_COORD_ARRAY),
};

static const struct var v_buffer[] = {
    BP(GL_BUFFER_SIZE), BP(GL_BUFFER_USAGE), BP(GL_BUFFER_ACCESS), BP(GL_BUFFER_MAPPED),
};

/* Table 6.8, transformation. */
/* Matrices without glGetIntegerv: Mesa 22 maps matrix elements to integers
 * like colours (1.0 gives 2147483647, 2.9 overflows), where 6.1.2 rounds. */
static const struct var v_transform[] = {
    G(GL_MATRIX_MODE, 1), GNI(GL_MODELVIEW_MATRIX, 16), GNI(GL_PROJECTION_MATRIX, 16),
    GNI(GL_TRANSPOSE_MODELVIEW_MATRIX, 16), GNI(GL_TRANSPOSE_PROJECTION_MATRIX, 16),
    G(GL_MODELVIEW_STACK_DEPTH, 1), G(GL_PROJECTION_STACK_DEPTH, 1),
    EN(GL_NORMALIZE), EN(GL_RESCALE_NORMAL),
    CP(GL_CLIP_PLANE0), CP(GL_CLIP_PLANE1), CP(GL_CLIP_PLANE2), CP(GL_CLIP_PLANE3),
    CP(GL_CLIP_PLANE4), CP(GL_CLIP_PLANE5),
    EN(GL_CLIP_PLANE0), EN(GL_CLIP_PLANE5),
};

static const struct var v_transform_unit[] = {
    GNI(GL_TEXTURE_MATRIX, 16), G(GL_TEXTURE_STACK_DEPTH, 1),
};

/* Mesa 22 returns unit 0's matrix for GL_TRANSPOSE_TEXTURE_MATRIX whatever
 * the active unit: queried with unit 0 active only. */
static const struct var v_transpose_texture[] = {
    GNI(GL_TRANSPOSE_TEXTURE_MATRIX, 16),
};

static const struct var v_viewport[] = {
    G(GL_VIEWPORT, 4), G(GL_DEPTH_RANGE, 2),
};

/* Table 6.9, colouring. */
static const struct var v_fog[] = {
    G(GL_FOG_COLOR, 4), G(GL_FOG_INDEX, 1), G(GL_FOG_DENSITY, 1), G(GL_FOG_START, 1),
    G(GL_FOG_END, 1), G(GL_FOG_MODE, 1), G(GL_FOG_COORD_SRC, 1), EN(GL_FOG), EN(GL_COLOR_SUM),
};

/* Tables 6.10-6.11, lighting. */
#define LIGHT_VARS(l)                                                                         \
    LTS(#l, l, GL_AMBIENT, 4), LTS(#l, l, GL_DIFFUSE, 4), LTS(#l, l, GL_SPECULAR, 4),        \
        LTS(#l, l, GL_POSITION, 4), LTS(#l, l, GL_SPOT_DIRECTION, 3),                         \
        LTS(#l, l, GL_SPOT_EXPONENT, 1), LTS(#l, l, GL_SPOT_CUTOFF, 1),                       \
        LTS(#l, l, GL_CONSTANT_ATTENUATION, 1), LTS(#l, l, GL_LINEAR_ATTENUATION, 1),         \
        LTS(#l, l, GL_QUADRATIC_ATTENUATION, 1), ENS(#l, l)
#define MATERIAL_VARS(f)                                                                      \
    MTS(#f, f, GL_AMBIENT, 4), MTS(#f, f, GL_DIFFUSE, 4), MTS(#f, f, GL_SPECULAR, 4),        \
        MTS(#f, f, GL_EMISSION, 4), MTS(#f, f, GL_SHININESS, 1), MTS(#f, f, GL_COLOR_INDEXES, 3)

static const struct var v_lighting[] = {
    EN(GL_LIGHTING), EN(GL_COLOR_MATERIAL), G(GL_COLOR_MATERIAL_FACE, 1),
    G(GL_COLOR_MATERIAL_PARAMETER, 1), G(GL_SHADE_MODEL, 1), G(GL_LIGHT_MODEL_AMBIENT, 4),
    G(GL_LIGHT_MODEL_LOCAL_VIEWER, 1), G(GL_LIGHT_MODEL_TWO_SIDE, 1),
    G(GL_LIGHT_MODEL_COLOR_CONTROL, 1),
    MATERIAL_VARS(GL_FRONT), MATERIAL_VARS(GL_BACK),
    LIGHT_VARS(GL_LIGHT0), LIGHT_VARS(GL_LIGHT1), LIGHT_VARS(GL_LIGHT7),
};

/* Table 6.12, rasterisation. GL_POINT_SIZE_MAX is initially
 * implementation-dependent. */
static const struct var v_point_initial[] = {
    G(GL_POINT_SIZE, 1), EN(GL_POINT_SMOOTH), G(GL_POINT_SIZE_MIN, 1),
    G(GL_POINT_FADE_THRESHOLD_SIZE, 1), G(GL_POINT_DISTANCE_ATTENUATION, 3),
};

static const struct var v_point[] = {
    G(GL_POINT_SIZE, 1), EN(GL_POINT_SMOOTH), G(GL_POINT_SIZE_MIN, 1), G(GL_POINT_SIZE_MAX, 1),
    G(GL_POINT_FADE_THRESHOLD_SIZE, 1), G(GL_POINT_DISTANCE_ATTENUATION, 3),
};

static const struct var v_line[] = {
    G(GL_LINE_WIDTH, 1), EN(GL_LINE_SMOOTH), G(GL_LINE_STIPPLE_PATTERN, 1),
    G(GL_LINE_STIPPLE_REPEAT, 1), EN(GL_LINE_STIPPLE),
};

static const struct var v_polygon[] = {
    EN(GL_CULL_FACE), G(GL_CULL_FACE_MODE, 1), G(GL_FRONT_FACE, 1), EN(GL_POLYGON_SMOOTH),
    G(GL_POLYGON_MODE, 2), G(GL_POLYGON_OFFSET_FACTOR, 1), G(GL_POLYGON_OFFSET_UNITS, 1),
    EN(GL_POLYGON_OFFSET_POINT), EN(GL_POLYGON_OFFSET_LINE), EN(GL_POLYGON_OFFSET_FILL),
    EN(GL_POLYGON_STIPPLE),
};

/* Table 6.13, multisampling (GL_SAMPLE_BUFFERS and GL_SAMPLES: no
 * multisample buffer in this context). */
static const struct var v_multisample[] = {
    EN(GL_MULTISAMPLE), EN(GL_SAMPLE_ALPHA_TO_COVERAGE), EN(GL_SAMPLE_ALPHA_TO_ONE),
    EN(GL_SAMPLE_COVERAGE), G(GL_SAMPLE_COVERAGE_VALUE, 1), G(GL_SAMPLE_COVERAGE_INVERT, 1),
    G(GL_SAMPLE_BUFFERS, 1), G(GL_SAMPLES, 1),
};

/* Tables 6.14-6.17, texturing: per unit. GL_TEXTURE_PRIORITY without
 * glGetTexParameteriv: Mesa 22 maps it to integers like a colour (0.25 gives
 * 536870911), where 6.1.2 rounds a priority. */
#define GEN_VARS(c) \
    TGS(#c, c, GL_TEXTURE_GEN_MODE, 1), TGS(#c, c, GL_EYE_PLANE, 4), TGS(#c, c, GL_OBJECT_PLANE, 4)

static const struct var v_texture_unit[] = {
    EN(GL_TEXTURE_1D), EN(GL_TEXTURE_2D), EN(GL_TEXTURE_3D), EN(GL_TEXTURE_CUBE_MAP),
    G(GL_TEXTURE_BINDING_1D, 1), G(GL_TEXTURE_BINDING_2D, 1), G(GL_TEXTURE_BINDING_3D, 1),
    G(GL_TEXTURE_BINDING_CUBE_MAP, 1),
    EN(GL_TEXTURE_GEN_S), EN(GL_TEXTURE_GEN_T), EN(GL_TEXTURE_GEN_R), EN(GL_TEXTURE_GEN_Q),
    GEN_VARS(GL_S), GEN_VARS(GL_T), GEN_VARS(GL_R), GEN_VARS(GL_Q),
    TE(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 1), TE(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 4),
    TE(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1),
    TE(GL_TEXTURE_ENV, GL_COMBINE_RGB, 1), TE(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, 1),
    TE(GL_TEXTURE_ENV, GL_SRC0_RGB, 1), TE(GL_TEXTURE_ENV, GL_SRC1_RGB, 1),
    TE(GL_TEXTURE_ENV, GL_SRC2_RGB, 1), TE(GL_TEXTURE_ENV, GL_SRC0_ALPHA, 1),
    TE(GL_TEXTURE_ENV, GL_SRC1_ALPHA, 1), TE(GL_TEXTURE_ENV, GL_SRC2_ALPHA, 1),
    TE(GL_TEXTURE_ENV, GL_OPERAND0_RGB, 1), TE(GL_TEXTURE_ENV, GL_OPERAND1_RGB, 1),
    TE(GL_TEXTURE_ENV, GL_OPERAND2_RGB, 1), TE(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, 1),
    TE(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, 1), TE(GL_TEXTURE_ENV, GL_OPERAND2_ALPHA, 1),
    TE(GL_TEXTURE_ENV, GL_RGB_SCALE, 1), TE(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1),
    /* the 2D texture bound to the unit */
    TP(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 4), TP(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, 1),
    TP(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, 1), TP(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, 1),
    TP(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, 1), TP(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R, 1),
    TPNI(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 1), TP(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1),
    TP(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1), TP(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1),
    TP(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1), TP(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1),
    TP(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, 1), TP(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, 1),
    TP(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, 1), TP(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, 1),
};

/* Level 0 of the bound 2D texture. Without an image Mesa reports
 * GL_TEXTURE_INTERNAL_FORMAT GL_RGBA (table 6.16 of GL 1.5: 1): only logged
 * for a specified image. */
static const struct var v_texlevel_empty[] = {
    TL(GL_TEXTURE_2D, GL_TEXTURE_WIDTH), TL(GL_TEXTURE_2D, GL_TEXTURE_HEIGHT),
    TL(GL_TEXTURE_2D, GL_TEXTURE_DEPTH), TL(GL_TEXTURE_2D, GL_TEXTURE_BORDER),
    TL(GL_TEXTURE_2D, GL_TEXTURE_COMPRESSED),
};

static const struct var v_texlevel_image[] = {
    TL(GL_TEXTURE_2D, GL_TEXTURE_WIDTH), TL(GL_TEXTURE_2D, GL_TEXTURE_HEIGHT),
    TL(GL_TEXTURE_2D, GL_TEXTURE_DEPTH), TL(GL_TEXTURE_2D, GL_TEXTURE_BORDER),
    TL(GL_TEXTURE_2D, GL_TEXTURE_INTERNAL_FORMAT), TL(GL_TEXTURE_2D, GL_TEXTURE_COMPRESSED),
};

static const struct var v_active_texture[] = {
    G(GL_ACTIVE_TEXTURE, 1),
};

/* Table 6.18, pixel operations; 6.19, framebuffer control. The alpha test
 * reference without glGetIntegerv: 6.1.2 does not say whether it is a
 * colour component (linear mapping, as Mesa does) or rounded. */
static const struct var v_scissor[] = {
    EN(GL_SCISSOR_TEST), G(GL_SCISSOR_BOX, 4),
};

static const struct var v_color_buffer[] = {
    EN(GL_ALPHA_TEST), G(GL_ALPHA_TEST_FUNC, 1), GNI(GL_ALPHA_TEST_REF, 1), EN(GL_BLEND),
    G(GL_BLEND_SRC, 1), G(GL_BLEND_DST, 1), G(GL_BLEND_SRC_RGB, 1), G(GL_BLEND_DST_RGB, 1),
    G(GL_BLEND_SRC_ALPHA, 1), G(GL_BLEND_DST_ALPHA, 1), G(GL_BLEND_EQUATION, 1),
    G(GL_BLEND_COLOR, 4), EN(GL_DITHER), EN(GL_INDEX_LOGIC_OP), EN(GL_COLOR_LOGIC_OP),
    G(GL_LOGIC_OP_MODE, 1), G(GL_DRAW_BUFFER, 1), G(GL_COLOR_WRITEMASK, 4),
    G(GL_COLOR_CLEAR_VALUE, 4), G(GL_INDEX_CLEAR_VALUE, 1),
};

/* The index write mask is initially all ones of an implementation-chosen
 * width. */
static const struct var v_index_mask[] = {
    G(GL_INDEX_WRITEMASK, 1),
};

static const struct var v_depth[] = {
    EN(GL_DEPTH_TEST), G(GL_DEPTH_FUNC, 1), G(GL_DEPTH_WRITEMASK, 1), G(GL_DEPTH_CLEAR_VALUE, 1),
};

/* The stencil masks are initially all ones (of the stencil width). */
static const struct var v_stencil_initial[] = {
    EN(GL_STENCIL_TEST), G(GL_STENCIL_FUNC, 1), G(GL_STENCIL_REF, 1), G(GL_STENCIL_FAIL, 1),
    G(GL_STENCIL_PASS_DEPTH_FAIL, 1), G(GL_STENCIL_PASS_DEPTH_PASS, 1),
    G(GL_STENCIL_CLEAR_VALUE, 1),
};

static const struct var v_stencil[] = {
    EN(GL_STENCIL_TEST), G(GL_STENCIL_FUNC, 1), G(GL_STENCIL_VALUE_MASK, 1), G(GL_STENCIL_REF, 1),
    G(GL_STENCIL_FAIL, 1), G(GL_STENCIL_PASS_DEPTH_FAIL, 1), G(GL_STENCIL_PASS_DEPTH_PASS, 1),
    G(GL_STENCIL_WRITEMASK, 1), G(GL_STENCIL_CLEAR_VALUE, 1),
};

static const struct var v_accum[] = {
    G(GL_ACCUM_CLEAR_VALUE, 4),
};

/* Table 6.20, pixels. */
static const struct var v_pixel_store[] = {
    G(GL_UNPACK_SWAP_BYTES, 1), G(GL_UNPACK_LSB_FIRST, 1), G(GL_UNPACK_IMAGE_HEIGHT, 1),
    G(GL_UNPACK_SKIP_IMAGES, 1), G(GL_UNPACK_ROW_LENGTH, 1), G(GL_UNPACK_SKIP_ROWS, 1),
    G(GL_UNPACK_SKIP_PIXELS, 1), G(GL_UNPACK_ALIGNMENT, 1),
    G(GL_PACK_SWAP_BYTES, 1), G(GL_PACK_LSB_FIRST, 1), G(GL_PACK_IMAGE_HEIGHT, 1),
    G(GL_PACK_SKIP_IMAGES, 1), G(GL_PACK_ROW_LENGTH, 1), G(GL_PACK_SKIP_ROWS, 1),
    G(GL_PACK_SKIP_PIXELS, 1), G(GL_PACK_ALIGNMENT, 1),
};

static const struct var v_pixel_mode[] = {
    G(GL_MAP_COLOR, 1), G(GL_MAP_STENCIL, 1), G(GL_INDEX_SHIFT, 1), G(GL_INDEX_OFFSET, 1),
    G(GL_RED_SCALE, 1), G(GL_GREEN_SCALE, 1), G(GL_BLUE_SCALE, 1), G(GL_ALPHA_SCALE, 1),
    G(GL_DEPTH_SCALE, 1), G(GL_RED_BIAS, 1), G(GL_GREEN_BIAS, 1), G(GL_BLUE_BIAS, 1),
    G(GL_ALPHA_BIAS, 1), G(GL_DEPTH_BIAS, 1), G(GL_ZOOM_X, 1), G(GL_ZOOM_Y, 1),
    G(GL_READ_BUFFER, 1),
};

static const struct var v_pixel_map_sizes[] = {
    G(GL_PIXEL_MAP_I_TO_I_SIZE, 1), G(GL_PIXEL_MAP_S_TO_S_SIZE, 1),
    G(GL_PIXEL_MAP_I_TO_R_SIZE, 1), G(GL_PIXEL_MAP_I_TO_G_SIZE, 1),
    G(GL_PIXEL_MAP_I_TO_B_SIZE, 1), G(GL_PIXEL_MAP_I_TO_A_SIZE, 1),
    G(GL_PIXEL_MAP_R_TO_R_SIZE, 1), G(GL_PIXEL_MAP_G_TO_G_SIZE, 1),
    G(GL_PIXEL_MAP_B_TO_B_SIZE, 1), G(GL_PIXEL_MAP_A_TO_A_SIZE, 1),
};

static const struct var v_pixel_maps_initial[] = {
    PM(GL_PIXEL_MAP_I_TO_I, 1), PM(GL_PIXEL_MAP_S_TO_S, 1), PM(GL_PIXEL_MAP_I_TO_R, 1),
    PM(GL_PIXEL_MAP_I_TO_G, 1), PM(GL_PIXEL_MAP_I_TO_B, 1), PM(GL_PIXEL_MAP_I_TO_A, 1),
    PM(GL_PIXEL_MAP_R_TO_R, 1), PM(GL_PIXEL_MAP_G_TO_G, 1), PM(GL_PIXEL_MAP_B_TO_B, 1),
    PM(GL_PIXEL_MAP_A_TO_A, 1),
};

/* glGetPixelMapuiv of the index maps I_TO_I and S_TO_S is left out: Mesa
 * 22 returns -3 for 3.0 and the bits of the float 1.0 for 1. */
static const struct var v_pixel_maps[] = {
    PMNUI(GL_PIXEL_MAP_I_TO_I, 2), PMNUI(GL_PIXEL_MAP_S_TO_S, 4), PM(GL_PIXEL_MAP_I_TO_R, 4),
    PM(GL_PIXEL_MAP_R_TO_R, 3), PM(GL_PIXEL_MAP_A_TO_A, 1),
};

/* Table 6.25, evaluators. */
#define MAP1_VARS(m, k) MPS(#m, m, GL_ORDER, 1), MPS(#m, m, GL_DOMAIN, 2), MPS(#m, m, GL_COEFF, k)
#define MAP2_VARS(m, k) MPS(#m, m, GL_ORDER, 2), MPS(#m, m, GL_DOMAIN, 4), MPS(#m, m, GL_COEFF, k)

static const struct var v_maps_initial[] = {
    MAP1_VARS(GL_MAP1_COLOR_4, 4), MAP1_VARS(GL_MAP1_INDEX, 1), MAP1_VARS(GL_MAP1_NORMAL, 3),
    MAP1_VARS(GL_MAP1_TEXTURE_COORD_1, 1), MAP1_VARS(GL_MAP1_TEXTURE_COORD_2, 2),
    MAP1_VARS(GL_MAP1_TEXTURE_COORD_3, 3), MAP1_VARS(GL_MAP1_TEXTURE_COORD_4, 4),
    MAP1_VARS(GL_MAP1_VERTEX_3, 3), MAP1_VARS(GL_MAP1_VERTEX_4, 4),
    MAP2_VARS(GL_MAP2_COLOR_4, 4), MAP2_VARS(GL_MAP2_INDEX, 1), MAP2_VARS(GL_MAP2_NORMAL, 3),
    MAP2_VARS(GL_MAP2_TEXTURE_COORD_1, 1), MAP2_VARS(GL_MAP2_TEXTURE_COORD_2, 2),
    MAP2_VARS(GL_MAP2_TEXTURE_COORD_3, 3), MAP2_VARS(GL_MAP2_TEXTURE_COORD_4, 4),
    MAP2_VARS(GL_MAP2_VERTEX_3, 3), MAP2_VARS(GL_MAP2_VERTEX_4, 4),
};

static const struct var v_maps[] = {
    MAP1_VARS(GL_MAP1_VERTEX_3, 6), MAP2_VARS(GL_MAP2_TEXTURE_COORD_2, 12),
};

static const struct var v_eval[] = {
    G(GL_MAP1_GRID_DOMAIN, 2), G(GL_MAP1_GRID_SEGMENTS, 1), G(GL_MAP2_GRID_DOMAIN, 4),
    G(GL_MAP2_GRID_SEGMENTS, 2), EN(GL_AUTO_NORMAL), EN(GL_MAP1_VERTEX_3),
    EN(GL_MAP2_TEXTURE_COORD_2),
};

/* Table 6.26, hints. */
static const struct var v_hints[] = {
    G(GL_PERSPECTIVE_CORRECTION_HINT, 1), G(GL_POINT_SMOOTH_HINT, 1), G(GL_LINE_SMOOTH_HINT, 1),
    G(GL_POLYGON_SMOOTH_HINT, 1), G(GL_FOG_HINT, 1), G(GL_GENERATE_MIPMAP_HINT, 1),
    G(GL_TEXTURE_COMPRESSION_HINT, 1),
};

/* Table 6.30, miscellaneous. */
static const struct var v_lists[] = {
    G(GL_LIST_BASE, 1), G(GL_LIST_INDEX, 1), G(GL_LIST_MODE, 1),
};

static const struct var v_misc[] = {
    G(GL_ATTRIB_STACK_DEPTH, 1), G(GL_CLIENT_ATTRIB_STACK_DEPTH, 1), G(GL_NAME_STACK_DEPTH, 1),
    G(GL_RENDER_MODE, 1), G(GL_SELECTION_BUFFER_SIZE, 1), G(GL_FEEDBACK_BUFFER_SIZE, 1),
    G(GL_FEEDBACK_BUFFER_TYPE, 1),
};

/* The name stack outside selection mode is not logged. */
static const struct var v_misc_no_names[] = {
    G(GL_ATTRIB_STACK_DEPTH, 1), G(GL_CLIENT_ATTRIB_STACK_DEPTH, 1), G(GL_RENDER_MODE, 1),
    G(GL_SELECTION_BUFFER_SIZE, 1), G(GL_FEEDBACK_BUFFER_SIZE, 1), G(GL_FEEDBACK_BUFFER_TYPE, 1),
};

/* ------------------------------------------------------------- values */

/* Room for any one query (a 2D evaluator map of the largest order). */
#define VAR_FLOATS_MAX 4096

/* The value of one variable as floats, through its float query (for K_EN
 * glIsEnabled first): writes out[0..returned count). */
static inline int var_floats(const struct var *v, GLfloat *out)
{
    static GLfloat big[VAR_FLOATS_MAX];
    GLdouble dv[4];
    int i, n = v->n, k = 0;
    for (i = 0; i < n + 1 && i < VAR_FLOATS_MAX; i++)
        out[i] = 0.0f;
    switch (v->kind) {
    case K_EN:
        out[k++] = (GLfloat)glIsEnabled(v->pname);
        /* fall through */
    case K_GET:
    case K_GETNI:
        glGetFloatv(v->pname, big);
        break;
    case K_LIGHT:
        glGetLightfv(v->target, v->pname, big);
        break;
    case K_MAT:
        glGetMaterialfv(v->target, v->pname, big);
        break;
    case K_TEXENV:
        glGetTexEnvfv(v->target, v->pname, big);
        break;
    case K_TEXGEN:
        glGetTexGenfv(v->target, v->pname, big);
        break;
    case K_TEXPARAM:
    case K_TEXPARAMNI:
        glGetTexParameterfv(v->target, v->pname, big);
        break;
    case K_TEXLEVEL:
        glGetTexLevelParameterfv(v->target, 0, v->pname, big);
        break;
    case K_CLIP:
        glGetClipPlane(v->target, dv);
        for (i = 0; i < 4; i++)
            big[i] = (GLfloat)dv[i];
        break;
    case K_MAP:
        glGetMapfv(v->target, v->pname, big);
        break;
    case K_PMAP:
    case K_PMAPNUI:
        glGetPixelMapfv(v->target, big);
        break;
    case K_BUF: {
        GLint iv = 0;
        glGetBufferParameteriv(v->target, v->pname, &iv);
        big[0] = (GLfloat)iv;
        break;
    }
    }
    for (i = 0; i < n && k < VAR_FLOATS_MAX; i++)
        out[k++] = big[i];
    return k;
}

#endif
