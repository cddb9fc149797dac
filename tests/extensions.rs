//! GL_EXTENSIONS tells the truth and is complete: for every extension it
//! names, every prototype include/GL/glext.h declares for it is returned by
//! OSMesaGetProcAddress (and exported: tools/abi-extensions.txt lists it, so
//! tests/abi.rs checks the symbols); a gluCheckExtension-style search finds
//! each name and no prefix of one; docs/extensions.md claims exactly these.
//! Also the behaviour of GL_EXT_compiled_vertex_array's lock and of
//! GL_EXT_vertex_array's counts through the C ABI.

#[path = "../tools/cheader.rs"]
mod cheader;

use std::collections::BTreeSet;
use std::ffi::CString;
use std::path::Path;
use swgl::enums::*;

fn read(rel: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join(rel);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("cannot read {}: {e}", p.display()))
}

/// GL_EXTENSIONS through the Rust API, which gives it without C's NUL
/// (src/get.rs checks that the C string ends with one).
fn extension_string() -> String {
    let mut ctx = swgl::Context::new(4, 4);
    let s = ctx.get_string(swgl::StringName::Extensions);
    assert!(!s.contains('\0'), "GL_EXTENSIONS has a NUL inside");
    assert_eq!(ctx.get_error(), None);
    s.to_string()
}

fn claimed() -> Vec<String> {
    let s = extension_string();
    assert!(!s.starts_with(' ') && !s.ends_with(' ') && !s.contains("  "), "GL_EXTENSIONS is not single-space separated: {s:?}");
    s.split(' ').filter(|n| !n.is_empty()).map(str::to_string).collect()
}

fn proc_address(name: &str) -> *const libc::c_void {
    let c = CString::new(name).expect("name without NUL");
    // SAFETY: a NUL-terminated name; OSMesaGetProcAddress needs no context.
    unsafe { swgl::capi::osmesa::OSMesaGetProcAddress(c.as_ptr()) }
}

/// gluCheckExtension (swgl's, through the C ABI).
fn glu_check(name: &str, list: &str) -> bool {
    let n = CString::new(name).expect("name without NUL");
    let l = CString::new(list).expect("list without NUL");
    // SAFETY: two NUL-terminated strings.
    unsafe { swgl::capi::glu::gluCheckExtension(n.as_ptr().cast(), l.as_ptr().cast()) != 0 }
}

#[test]
fn names_are_well_formed_and_unique() {
    let names = claimed();
    assert!(!names.is_empty(), "GL_EXTENSIONS is empty");
    let mut seen = BTreeSet::new();
    for n in &names {
        assert!(n.starts_with("GL_") && n.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'), "bad extension name {n:?}");
        assert!(seen.insert(n.clone()), "{n} is named twice");
    }
}

#[test]
fn every_prototype_of_every_claimed_extension_is_returned_by_get_proc_address() {
    let glext = read("include/GL/glext.h");
    let glh = read("include/GL/gl.h");
    let mut missing = Vec::new();
    let mut total = 0;
    for ext in claimed() {
        // GL_ARB_multitexture's block is in gl.h, as in Mesa's headers.
        let block = cheader::feature_block(&glext, &ext)
            .or_else(|| cheader::feature_block(&glh, &ext))
            .unwrap_or_else(|| panic!("{ext} is claimed but neither include/GL/glext.h nor gl.h has a block for it"));
        let functions = cheader::parse(block).functions;
        for (f, _) in functions {
            total += 1;
            if proc_address(&f).is_null() {
                missing.push(format!("{ext}: {f}"));
            }
        }
    }
    assert!(missing.is_empty(), "OSMesaGetProcAddress returns NULL for:\n{}", missing.join("\n"));
    assert!(total > 0);
    assert!(proc_address("glXyzzyEXT").is_null());
}

#[test]
fn claimed_extensions_are_checked_by_the_abi_test() {
    let listed: BTreeSet<String> = read("tools/abi-extensions.txt")
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(str::to_string)
        .collect();
    for ext in claimed() {
        assert!(listed.contains(&ext), "{ext} is claimed but not in tools/abi-extensions.txt");
    }
}

#[test]
fn check_extension_finds_each_name_and_no_prefix() {
    let s = extension_string();
    for ext in claimed() {
        assert!(glu_check(&ext, &s), "gluCheckExtension does not find {ext}");
        // Whole words only: a prefix or an extension of the name is not found.
        let prefix = &ext[..ext.len() - 1];
        assert!(!glu_check(prefix, &s) || claimed().iter().any(|n| n == prefix), "{prefix} found as a prefix of {ext}");
        assert!(!glu_check(&format!("{ext}_x"), &s));
    }
    assert!(!glu_check("GL_EXT_bgra", &s));
}

#[test]
fn docs_claim_exactly_these() {
    // docs/extensions.md: a table row `| GL_name | yes | ... |` for each claimed one.
    let doc = read("docs/extensions.md");
    let mut yes = BTreeSet::new();
    let mut no = BTreeSet::new();
    for line in doc.lines() {
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        if cells.len() < 4 || !cells[1].starts_with("`GL_") {
            continue;
        }
        let name = cells[1].trim_matches('`').to_string();
        match cells[2] {
            "yes" => yes.insert(name),
            "no" => no.insert(name),
            other => panic!("docs/extensions.md: {name}: claimed must be yes or no, not {other:?}"),
        };
    }
    let claimed: BTreeSet<String> = claimed().into_iter().collect();
    assert_eq!(yes, claimed, "docs/extensions.md's `yes` rows differ from GL_EXTENSIONS");
    assert!(yes.is_disjoint(&no));
    assert!(no.len() > 10, "docs/extensions.md lists the extensions not claimed");
}

mod c_abi {
    use super::*;
    use swgl::capi::gl::*;
    use swgl::capi::gl_arrays::{glPopClientAttrib, glPushClientAttrib};
    use swgl::capi::gl_ext::*;
    use swgl::capi::osmesa::*;

    struct Current(*mut OsContext, Vec<u8>);
    impl Current {
        fn new() -> Current {
            let ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, std::ptr::null_mut());
            let mut buf = vec![0u8; 8 * 8 * 4];
            // SAFETY: a live context and a buffer of 8x8 RGBA pixels that outlives the binding.
            assert_eq!(unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), GL_UNSIGNED_BYTE, 8, 8) }, 1);
            Current(ctx, buf)
        }
    }
    impl Drop for Current {
        fn drop(&mut self) {
            // SAFETY: unbinds, then destroys the context this value created.
            unsafe {
                OSMesaMakeCurrent(std::ptr::null_mut(), std::ptr::null_mut(), 0, 0, 0);
                OSMesaDestroyContext(self.0);
            }
            let _ = &self.1;
        }
    }

    fn int(pname: u32) -> i32 {
        let mut v = [-7i32; 4];
        // SAFETY: room for the one value of these names.
        unsafe { glGetIntegerv(pname, v.as_mut_ptr()) };
        v[0]
    }

    #[test]
    fn lock_arrays_follows_the_spec_and_mesa() {
        let _c = Current::new();
        glUnlockArraysEXT();
        assert_eq!(glGetError(), GL_INVALID_OPERATION, "unlock when not locked");
        for (f, n) in [(-1, 5), (0, 0), (0, -1), (-1, 0)] {
            glLockArraysEXT(f, n);
            assert_eq!(glGetError(), GL_INVALID_VALUE, "lock({f}, {n})");
        }
        glLockArraysEXT(2, 5);
        assert_eq!(glGetError(), GL_NO_ERROR);
        assert_eq!((int(GL_ARRAY_ELEMENT_LOCK_FIRST_EXT), int(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT)), (2, 5));
        glLockArraysEXT(1, 3);
        assert_eq!(glGetError(), GL_INVALID_OPERATION, "lock when locked");
        glLockArraysEXT(-1, 3);
        assert_eq!(glGetError(), GL_INVALID_VALUE, "values are checked before the lock");
        assert_eq!(int(GL_ARRAY_ELEMENT_LOCK_FIRST_EXT), 2);
        // Client vertex-array state: glPopClientAttrib restores the lock.
        glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
        glUnlockArraysEXT();
        assert_eq!((glGetError(), int(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT)), (GL_NO_ERROR, 0));
        glPopClientAttrib();
        assert_eq!(int(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT), 5);
        glBegin(GL_POINTS);
        glUnlockArraysEXT();
        glEnd();
        assert_eq!(glGetError(), GL_INVALID_OPERATION, "inside glBegin/glEnd");
        assert_eq!(int(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT), 5);
        glUnlockArraysEXT();
        assert_eq!((glGetError(), int(GL_ARRAY_ELEMENT_LOCK_FIRST_EXT), int(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT)), (GL_NO_ERROR, 0, 0));
    }

    #[test]
    fn vertex_array_ext_keeps_its_counts() {
        let _c = Current::new();
        let v = [0f32; 12];
        let flags = [1u8; 4];
        assert_eq!(int(GL_VERTEX_ARRAY_COUNT_EXT), 0);
        glVertexPointerEXT(3, GL_FLOAT, 0, 4, v.as_ptr().cast());
        glNormalPointerEXT(GL_FLOAT, 0, 3, v.as_ptr().cast());
        glColorPointerEXT(4, GL_FLOAT, 0, 2, v.as_ptr().cast());
        glIndexPointerEXT(GL_FLOAT, 0, 5, v.as_ptr().cast());
        glTexCoordPointerEXT(2, GL_FLOAT, 8, 6, v.as_ptr().cast());
        glEdgeFlagPointerEXT(0, 4, flags.as_ptr());
        assert_eq!(glGetError(), GL_NO_ERROR);
        let counts = [
            GL_VERTEX_ARRAY_COUNT_EXT,
            GL_NORMAL_ARRAY_COUNT_EXT,
            GL_COLOR_ARRAY_COUNT_EXT,
            GL_INDEX_ARRAY_COUNT_EXT,
            GL_TEXTURE_COORD_ARRAY_COUNT_EXT,
            GL_EDGE_FLAG_ARRAY_COUNT_EXT,
        ]
        .map(int);
        assert_eq!(counts, [4, 3, 2, 5, 6, 4]);
        assert_eq!((int(GL_TEXTURE_COORD_ARRAY_SIZE), int(GL_TEXTURE_COORD_ARRAY_STRIDE)), (2, 8));
        // A negative count is GL_INVALID_VALUE and changes nothing.
        glVertexPointerEXT(2, GL_FLOAT, 0, -1, std::ptr::null());
        assert_eq!(glGetError(), GL_INVALID_VALUE);
        assert_eq!((int(GL_VERTEX_ARRAY_SIZE), int(GL_VERTEX_ARRAY_COUNT_EXT)), (3, 4));
        let mut p: *mut libc::c_void = std::ptr::null_mut();
        // SAFETY: room for one pointer.
        unsafe { glGetPointervEXT(GL_EDGE_FLAG_ARRAY_POINTER, &mut p) };
        assert_eq!(p as usize, flags.as_ptr() as usize);
    }
}
