//! Occlusion queries (OpenGL 1.5 §4.1.6.1, ARB_occlusion_query): query
//! objects counting the fragments that pass the depth and stencil tests
//! between glBeginQuery and glEndQuery.
//!
//! The count is a fragment stage (`Stage::Count`, the last test of the
//! pipeline): while a query is active the fragment state carries its
//! counter, an `Arc<AtomicU64>` that the band threads add to. A query's
//! result is final once every command queued before its glEndQuery has run,
//! so reading it syncs the queue first; each glBeginQuery starts a fresh
//! counter, so commands still queued for an earlier use of the same name
//! cannot change the new count.

use crate::context::Context;
use crate::dlist::Cmd;
use crate::enums::*;
use crate::error::{GlError, GlResult};
use crate::state::Dirty;
use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// A query counter shared with the fragment states drawn while it is active.
#[derive(Clone, Debug, Default)]
pub struct Counter(pub Arc<AtomicU64>);

impl PartialEq for Counter {
    fn eq(&self, o: &Counter) -> bool {
        Arc::ptr_eq(&self.0, &o.0)
    }
}

impl Counter {
    /// Adds `n` passing fragments.
    #[inline(always)]
    pub fn add(&self, n: u64) {
        self.0.fetch_add(n, Ordering::Relaxed);
    }
}

/// One query object.
#[derive(Debug, Default)]
struct Query {
    /// The counter of its last (or current) glBeginQuery.
    counter: Counter,
    /// glBeginQuery has used the name (glIsQuery is true only then, as in Mesa).
    ever_begun: bool,
}

/// The query objects of a context and the active query.
#[derive(Debug, Default)]
pub struct Queries {
    objects: HashMap<u32, Query>,
    /// Names given out by glGenQueries and not deleted (they are queries
    /// once begun).
    names: crate::names::Names,
    /// The active GL_SAMPLES_PASSED query: its name and counter.
    active: Option<(u32, Counter)>,
}

impl Queries {
    /// The counter the fragment pipeline adds to, while a query is active.
    pub fn active_counter(&self) -> Option<Counter> {
        self.active.as_ref().map(|(_, c)| c.clone())
    }
}

/// The number of bits of the counter (GL_QUERY_COUNTER_BITS), as Mesa's.
pub const QUERY_COUNTER_BITS: i32 = 64;

impl Context {
    /// glGenQueries: `n` unused names; GL_INVALID_VALUE for `n` < 0.
    pub fn gen_queries(&mut self, n: i32) -> Result<Vec<u32>, GlError> {
        let n = self.gen_count(n)?;
        let q = &mut self.queries;
        Ok(q.names.generate(n, |name| q.objects.contains_key(&name)))
    }

    /// glDeleteQueries: unused names and 0 are ignored; deleting the active
    /// query ends it (as Mesa does). GL_INVALID_VALUE for `n` < 0 is the caller's.
    pub fn delete_queries(&mut self, names: &[u32]) {
        if !self.outside() {
            return;
        }
        for &name in names {
            if name == 0 {
                continue;
            }
            if self.queries.active.as_ref().is_some_and(|(a, _)| *a == name) {
                self.queries.active = None;
                self.mark(Dirty::QUERY);
            }
            self.queries.objects.remove(&name);
            self.queries.names.release(name);
        }
    }

    /// glIsQuery: true for a name glBeginQuery has used and not deleted.
    pub fn is_query(&mut self, name: u32) -> bool {
        if !self.outside() {
            return false;
        }
        self.queries.objects.get(&name).is_some_and(|q| q.ever_begun)
    }

    /// glBeginQuery(GL_SAMPLES_PASSED, name).
    pub fn begin_query(&mut self, target: u32, name: u32) -> GlResult {
        if self.save(|| Cmd::BeginQuery(target, name)) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if target != GL_SAMPLES_PASSED {
            return self.reject(GlError::InvalidEnum);
        }
        if name == 0 || self.queries.active.is_some() {
            return self.reject(GlError::InvalidOperation);
        }
        let counter = Counter::default();
        let q = self.queries.objects.entry(name).or_default();
        q.counter = counter.clone();
        q.ever_begun = true;
        self.queries.names.release(name);
        self.queries.active = Some((name, counter));
        self.mark(Dirty::QUERY);
        Ok(())
    }

    /// glEndQuery(GL_SAMPLES_PASSED).
    pub fn end_query(&mut self, target: u32) -> GlResult {
        if self.save(|| Cmd::EndQuery(target)) {
            return Ok(());
        }
        if !self.outside() {
            return Err(GlError::InvalidOperation);
        }
        if target != GL_SAMPLES_PASSED {
            return self.reject(GlError::InvalidEnum);
        }
        if self.queries.active.take().is_none() {
            return self.reject(GlError::InvalidOperation);
        }
        self.mark(Dirty::QUERY);
        Ok(())
    }

    /// glGetQueryiv: GL_CURRENT_QUERY or GL_QUERY_COUNTER_BITS of GL_SAMPLES_PASSED.
    pub fn get_query(&mut self, target: u32, pname: u32) -> Option<i32> {
        if !self.outside() {
            return None;
        }
        if target != GL_SAMPLES_PASSED {
            self.record_error(GlError::InvalidEnum);
            return None;
        }
        match pname {
            GL_CURRENT_QUERY => Some(self.queries.active.as_ref().map_or(0, |(n, _)| *n as i32)),
            GL_QUERY_COUNTER_BITS => Some(QUERY_COUNTER_BITS),
            _ => {
                self.record_error(GlError::InvalidEnum);
                None
            }
        }
    }

    /// glGetQueryObject{i,ui}v: GL_QUERY_RESULT (waits for the queued
    /// commands) or GL_QUERY_RESULT_AVAILABLE (true: the answer is made
    /// available by running the queued commands). GL_INVALID_OPERATION for
    /// a name that is not a query or is active.
    pub fn get_query_object(&mut self, name: u32, pname: u32) -> Option<u64> {
        if !self.outside() {
            return None;
        }
        let active = self.queries.active.as_ref().is_some_and(|(a, _)| *a == name);
        let Some(q) = self.queries.objects.get(&name).filter(|q| q.ever_begun && !active) else {
            self.record_error(GlError::InvalidOperation);
            return None;
        };
        let counter = q.counter.clone();
        match pname {
            GL_QUERY_RESULT | GL_QUERY_RESULT_AVAILABLE => {
                self.fb_sync();
                Some(if pname == GL_QUERY_RESULT { counter.0.load(Ordering::Relaxed) } else { 1 })
            }
            _ => {
                self.record_error(GlError::InvalidEnum);
                None
            }
        }
    }
}
