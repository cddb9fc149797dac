//! Names handed out by glGen* for objects that exist only once used
//! (queries on glBeginQuery, buffers on glBindBuffer): a name given out is
//! reserved until its object is made or the name is deleted, so two
//! glGen* calls never return the same unused name.

use crate::context::Context;
use crate::error::GlError;
use std::collections::HashSet;

/// The names of one kind of object that glGen* gave out.
#[derive(Debug, Default)]
pub struct Names {
    reserved: HashSet<u32>,
    next: u32,
}

impl Names {
    /// `n` names that are neither reserved nor `taken` (names of existing
    /// objects), now reserved.
    pub fn generate(&mut self, n: usize, taken: impl Fn(u32) -> bool) -> Vec<u32> {
        let mut names = Vec::with_capacity(n);
        while names.len() < n {
            self.next = self.next.wrapping_add(1).max(1);
            let name = self.next;
            if !taken(name) && self.reserved.insert(name) {
                names.push(name);
            }
        }
        names
    }

    /// The name is used by an object now, or deleted: no longer reserved.
    pub fn release(&mut self, name: u32) {
        self.reserved.remove(&name);
    }
}

impl Context {
    /// The checks of a glGen* call for `n` names: outside glBegin/glEnd,
    /// GL_INVALID_VALUE for `n` < 0, GL_OUT_OF_MEMORY when `n` names cannot
    /// be allocated. The count on success.
    pub(crate) fn gen_count(&mut self, n: i32) -> Result<usize, GlError> {
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if n < 0 {
            self.reject(GlError::InvalidValue)?;
        }
        if Vec::<u32>::new().try_reserve(n as usize).is_err() {
            self.reject(GlError::OutOfMemory)?;
        }
        Ok(n as usize)
    }
}
