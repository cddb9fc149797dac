//! The lighting and fog entry points through the C ABI: error codes,
//! out-parameters always written (as many values as the parameter has),
//! NULL pointers as errors, integer conversions, and the Rust methods they
//! forward to. (Images and logged state are compared with Mesa by
//! capi-tests/light_*.c and fog_*.c.)

#[path = "support/osmesa.rs"]
mod osmesa_shim;

use osmesa_shim::Current;
use std::ptr::{null, null_mut};
use swgl::capi::gl::*;
use swgl::capi::gl_arrays::{glCallList, glEndList, glNewList, glPopAttrib, glPushAttrib};
use swgl::capi::gl_light::*;
use swgl::enums::*;


#[track_caller]
fn error(want: u32, what: &str) {
    assert_eq!(glGetError(), want, "{what}");
}

#[test]
fn light_errors_and_queries() {
    let _c = Current::new(8, 8);
    // SAFETY: every pointer points to at least as many values as the call reads or writes.
    unsafe {
        let mut v = [7.0f32; 5];
        glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v.as_mut_ptr());
        error(GL_NO_ERROR, "glGetLightfv");
        assert_eq!(v, [1.0, 1.0, 1.0, 1.0, 7.0], "LIGHT0's diffuse is white; 4 values written");
        let mut v = [7.0f32; 5];
        glGetLightfv(GL_LIGHT1, GL_SPECULAR, v.as_mut_ptr());
        assert_eq!(v, [0.0, 0.0, 0.0, 1.0, 7.0], "the other lights' specular is black");
        let mut v = [7.0f32; 4];
        glGetLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, v.as_mut_ptr());
        assert_eq!(v, [0.0, 0.0, -1.0, 7.0], "3 values");
        // Room for GL_DIFFUSE's 4 values (an error writes all 4 as zeros:
        // out-parameters are always written).
        let mut v = [7.0f32; 5];
        glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v.as_mut_ptr());
        error(GL_INVALID_ENUM, "GL_LIGHT0 + 8");
        assert_eq!(v, [0.0, 0.0, 0.0, 0.0, 7.0], "zeros written on an error, 4 of them");
        glGetLightfv(GL_LIGHT0, 0x1234, v.as_mut_ptr());
        error(GL_INVALID_ENUM, "unknown pname");
        glGetLightfv(GL_LIGHT0, GL_DIFFUSE, null_mut());
        error(GL_INVALID_VALUE, "NULL out-parameter");

        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95.0);
        error(GL_INVALID_VALUE, "cutoff 95");
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0);
        error(GL_NO_ERROR, "cutoffs 180 and 90");
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.5);
        error(GL_INVALID_VALUE, "exponent 128.5");
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.1);
        error(GL_INVALID_VALUE, "negative attenuation");
        glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, f32::NAN);
        error(GL_INVALID_VALUE, "NaN attenuation");
        glLightf(GL_LIGHT0, GL_DIFFUSE, 0.5);
        error(GL_INVALID_ENUM, "the scalar form of a vector parameter");
        glLightfv(GL_LIGHT0, GL_POSITION, null());
        error(GL_INVALID_VALUE, "NULL parameters");
        let mut i = [0i32; 1];
        glGetLightiv(GL_LIGHT0, GL_SPOT_CUTOFF, i.as_mut_ptr());
        assert_eq!(i, [90]);

        // Integer colours map to [-1, 1] and back.
        glLightiv(GL_LIGHT2, GL_AMBIENT, [i32::MAX, 0, i32::MIN, i32::MAX].as_ptr());
        let mut f = [0.0f32; 4];
        glGetLightfv(GL_LIGHT2, GL_AMBIENT, f.as_mut_ptr());
        assert!((f[0] - 1.0).abs() < 1e-6 && f[1].abs() < 1e-6 && (f[2] + 1.0).abs() < 1e-6, "{f:?}");
        let mut i = [0i32; 4];
        glGetLightiv(GL_LIGHT2, GL_AMBIENT, i.as_mut_ptr());
        assert_eq!(i[0], i32::MAX);
        assert_eq!(i[2], -i32::MAX, "-1 maps to -(2^31 - 1), as Mesa");

        // The position is stored in eye coordinates.
        glTranslatef(1.0, 2.0, 3.0);
        glLightfv(GL_LIGHT3, GL_POSITION, [0.0f32, 0.0, 1.0, 1.0].as_ptr());
        glGetLightfv(GL_LIGHT3, GL_POSITION, f.as_mut_ptr());
        assert_eq!(f, [1.0, 2.0, 4.0, 1.0]);
        glLoadIdentity();

        // In a display list: recorded as given, checked when the list runs.
        glNewList(1, GL_COMPILE);
        glLightf(GL_LIGHT0, GL_DIFFUSE, 0.5);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.5f32, 0.25, 0.125, 1.0].as_ptr());
        glEndList();
        error(GL_NO_ERROR, "compiling raises nothing");
        glCallList(1);
        error(GL_INVALID_ENUM, "the scalar form with a vector parameter, from a list");
        glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f.as_mut_ptr());
        assert_eq!(f, [0.5, 0.25, 0.125, 1.0], "the vector call of the list still ran");

        // Not between glBegin and glEnd.
        glBegin(GL_POINTS);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0);
        glEnd();
        error(GL_INVALID_OPERATION, "glLight inside glBegin/glEnd");
    }
}

#[test]
fn material_color_material_and_light_model() {
    let _c = Current::new(8, 8);
    // SAFETY: as above.
    unsafe {
        let mut v = [7.0f32; 5];
        glGetMaterialfv(GL_FRONT, GL_AMBIENT, v.as_mut_ptr());
        assert_eq!(v, [0.2, 0.2, 0.2, 1.0, 7.0]);
        glGetMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, v.as_mut_ptr());
        error(GL_INVALID_ENUM, "glGetMaterial of GL_FRONT_AND_BACK");
        assert_eq!(&v[..4], &[0.0; 4], "zeros written on an error");
        glMaterialf(GL_FRONT, GL_SHININESS, 129.0);
        error(GL_INVALID_VALUE, "shininess 129");
        glMaterialfv(GL_FRONT, GL_POSITION, [0.0f32; 4].as_ptr());
        error(GL_INVALID_ENUM, "GL_POSITION is no material parameter");
        glMaterialfv(GL_FRONT_LEFT, GL_AMBIENT, [0.0f32; 4].as_ptr());
        error(GL_INVALID_ENUM, "GL_FRONT_LEFT is no face");
        // Allowed between glBegin and glEnd; applies to what follows.
        glBegin(GL_POINTS);
        glMaterialfv(GL_BACK, GL_DIFFUSE, [0.5f32, 0.25, 0.125, 1.0].as_ptr());
        glEnd();
        error(GL_NO_ERROR, "glMaterial inside glBegin/glEnd");
        glGetMaterialfv(GL_BACK, GL_DIFFUSE, v.as_mut_ptr());
        assert_eq!(&v[..4], &[0.5, 0.25, 0.125, 1.0]);

        glColorMaterial(GL_FRONT, GL_POSITION);
        error(GL_INVALID_ENUM, "glColorMaterial mode");
        glColorMaterial(GL_FRONT, GL_EMISSION);
        glColor4f(0.1, 0.2, 0.3, 0.4);
        glEnable(GL_COLOR_MATERIAL);
        glGetMaterialfv(GL_FRONT, GL_EMISSION, v.as_mut_ptr());
        assert_eq!(&v[..4], &[0.1, 0.2, 0.3, 0.4], "enabling copies the current colour");
        glColor4f(0.5, 0.5, 0.5, 1.0);
        glGetMaterialfv(GL_FRONT, GL_EMISSION, v.as_mut_ptr());
        assert_eq!(&v[..4], &[0.5, 0.5, 0.5, 1.0], "the tracked parameter follows the colour");
        glMaterialfv(GL_FRONT, GL_EMISSION, [0.9f32; 4].as_ptr());
        glGetMaterialfv(GL_FRONT, GL_EMISSION, v.as_mut_ptr());
        assert_eq!(&v[..4], &[0.5, 0.5, 0.5, 1.0], "glMaterial does not change a tracked parameter (Mesa)");
        glDisable(GL_COLOR_MATERIAL);
        let mut i = [0i32; 2];
        glGetIntegerv(GL_COLOR_MATERIAL_FACE, i.as_mut_ptr());
        glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, i.as_mut_ptr().add(1));
        assert_eq!(i, [GL_FRONT as i32, GL_EMISSION as i32]);

        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR as i32);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
        glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, i.as_mut_ptr());
        assert_eq!(i[0], GL_SEPARATE_SPECULAR_COLOR as i32);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FRONT as i32);
        error(GL_INVALID_ENUM, "bad colour control");
        glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.5);
        error(GL_INVALID_ENUM, "the scalar form of GL_LIGHT_MODEL_AMBIENT");
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, null());
        error(GL_INVALID_VALUE, "NULL parameters");

        // GL_LIGHTING_BIT saves and restores all of it.
        glPushAttrib(GL_LIGHTING_BIT);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
        glShadeModel(GL_PHONG_WIN);
        glMaterialf(GL_FRONT, GL_SHININESS, 10.0);
        glPopAttrib();
        glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, i.as_mut_ptr());
        glGetIntegerv(GL_SHADE_MODEL, i.as_mut_ptr().add(1));
        assert_eq!(i, [1, GL_SMOOTH as i32]);
        glGetMaterialfv(GL_FRONT, GL_SHININESS, v.as_mut_ptr());
        assert_eq!(v[0], 0.0);
        error(GL_NO_ERROR, "push/pop");
    }
}

#[test]
fn fog_errors_and_queries() {
    let _c = Current::new(8, 8);
    // SAFETY: as above.
    unsafe {
        let mut i = [0i32; 1];
        glGetIntegerv(GL_FOG_MODE, i.as_mut_ptr());
        assert_eq!(i[0], GL_EXP as i32);
        glGetIntegerv(GL_FOG_DISTANCE_MODE_NV, i.as_mut_ptr());
        assert_eq!(i[0], GL_EYE_PLANE_ABSOLUTE_NV as i32);
        glFogi(GL_FOG_MODE, GL_LINEAR as i32);
        glFogf(GL_FOG_MODE, GL_EXP2 as f32 + 0.5);
        error(GL_INVALID_ENUM, "a fog mode that is no enum");
        glFogf(GL_FOG_DENSITY, -1.0);
        error(GL_INVALID_VALUE, "negative density");
        glFogi(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE as i32);
        glFogi(GL_FOG_DISTANCE_MODE_NV, GL_EYE_RADIAL_NV as i32);
        glFogi(GL_FOG_DISTANCE_MODE_NV, GL_LINEAR as i32);
        error(GL_INVALID_ENUM, "bad distance mode");
        glFogf(GL_FOG_COLOR, 0.5);
        error(GL_INVALID_ENUM, "the scalar form of GL_FOG_COLOR");
        glFogfv(GL_FOG_COLOR, [2.0f32, 0.5, -1.0, 1.0].as_ptr());
        let mut f = [0.0f32; 4];
        glGetFloatv(GL_FOG_COLOR, f.as_mut_ptr());
        assert_eq!(f, [1.0, 0.5, 0.0, 1.0], "the fog colour is clamped");
        glPushAttrib(GL_FOG_BIT);
        glFogi(GL_FOG_COORDINATE_SOURCE, GL_FRAGMENT_DEPTH as i32);
        glPopAttrib();
        glGetIntegerv(GL_FOG_COORDINATE_SOURCE, i.as_mut_ptr());
        assert_eq!(i[0], GL_FOG_COORDINATE as i32, "GL_FOG_BIT restores the coordinate source");
        glGetIntegerv(GL_FOG_MODE, i.as_mut_ptr());
        assert_eq!(i[0], GL_LINEAR as i32);
        error(GL_NO_ERROR, "fog");
        glFogfv(GL_FOG_START, null());
        error(GL_INVALID_VALUE, "NULL parameters");
    }
}
