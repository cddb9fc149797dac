//! A process-wide pool of persistent worker threads for shading bands.
//!
//! [`run_all`] runs a set of jobs that may borrow from the caller's stack
//! (bands of a framebuffer, the commands of a batch) on the pool's workers
//! and on the calling thread, and returns only when every job has finished
//! — also when a job panics (the panic is re-raised in the caller after all
//! jobs are done). Workers are started lazily, up to the most threads any
//! caller asked for, and live for the rest of the process; the caller also
//! takes jobs from the shared list while it waits, so the jobs finish even
//! if no worker could be started or all are busy with another context's.

use std::collections::VecDeque;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, OnceLock};

/// A job as the workers see it.
type Task = Box<dyn FnOnce() + Send + 'static>;

struct Pool {
    tasks: Mutex<VecDeque<Task>>,
    ready: Condvar,
    workers: Mutex<usize>,
    /// The process the pool was made in: the child of a fork() has the pool
    /// but not its threads (nor, perhaps, unlocked mutexes).
    pid: u32,
}

fn pool() -> &'static Pool {
    static POOL: OnceLock<Pool> = OnceLock::new();
    POOL.get_or_init(|| Pool { tasks: Mutex::new(VecDeque::new()), ready: Condvar::new(), workers: Mutex::new(0), pid: std::process::id() })
}

/// Locks `m`, ignoring poisoning (no lock is held while a job runs).
fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl Pool {
    /// Starts workers until there are `n` (or the system refuses).
    fn grow(&'static self, n: usize) {
        let mut w = lock(&self.workers);
        while *w < n {
            let spawned = std::thread::Builder::new().name("swgl-worker".into()).spawn(move || loop {
                let task = {
                    let mut q = lock(&self.tasks);
                    loop {
                        if let Some(t) = q.pop_front() {
                            break t;
                        }
                        q = self.ready.wait(q).unwrap_or_else(|e| e.into_inner());
                    }
                };
                task();
            });
            if spawned.is_err() {
                break;
            }
            *w += 1;
        }
    }

    fn pop(&self) -> Option<Task> {
        lock(&self.tasks).pop_front()
    }
}

/// Counts the unfinished jobs of one [`run_all`].
struct Latch {
    left: Mutex<usize>,
    done: Condvar,
    panicked: AtomicBool,
}

impl Latch {
    fn finish(&self) {
        let mut l = lock(&self.left);
        *l -= 1;
        if *l == 0 {
            self.done.notify_all();
        }
    }
}

/// Waits, when dropped, until every job of the latch has finished, running
/// queued jobs meanwhile.
struct WaitAll<'l>(&'l Latch);

impl Drop for WaitAll<'_> {
    fn drop(&mut self) {
        loop {
            if *lock(&self.0.left) == 0 {
                return;
            }
            // Help: run whatever is queued (ours or another caller's).
            if let Some(t) = pool().pop() {
                t();
                continue;
            }
            let l = lock(&self.0.left);
            if *l == 0 {
                return;
            }
            // Our remaining jobs are running on workers; wait for them.
            drop(self.0.done.wait(l).unwrap_or_else(|e| e.into_inner()));
        }
    }
}

/// Runs every job, on up to `threads` threads including the calling one,
/// and returns when all have finished. A panic in a job is re-raised here
/// after the others have finished.
pub fn run_all<'a>(threads: usize, mut jobs: Vec<Box<dyn FnOnce() + Send + 'a>>) {
    let p = pool();
    // In a fork's child the pool's workers do not exist: run here.
    if threads <= 1 || jobs.len() <= 1 || p.pid != std::process::id() {
        jobs.into_iter().for_each(|j| j());
        return;
    }
    p.grow(threads - 1);
    let first = jobs.remove(0);
    let latch = Arc::new(Latch { left: Mutex::new(jobs.len()), done: Condvar::new(), panicked: AtomicBool::new(false) });
    {
        let wait = WaitAll(&latch);
        {
            let mut q = lock(&p.tasks);
            for job in jobs {
                let l = latch.clone();
                let task: Box<dyn FnOnce() + Send + 'a> = Box::new(move || {
                    if catch_unwind(AssertUnwindSafe(job)).is_err() {
                        l.panicked.store(true, Ordering::Relaxed);
                    }
                    l.finish();
                });
                #[allow(unsafe_code)]
                // SAFETY: the task borrows data that lives for 'a, which
                // outlives this call; `wait` (a drop guard, so also on
                // unwinding) does not return before the task has run and
                // finished (the latch counts it), so the borrow never
                // outlives its data. Only the lifetime is changed.
                let task: Task = unsafe { std::mem::transmute::<Box<dyn FnOnce() + Send + 'a>, Task>(task) };
                q.push_back(task);
            }
        }
        p.ready.notify_all();
        first();
        drop(wait);
    }
    if latch.panicked.load(Ordering::Relaxed) {
        panic!("a rasterizer job panicked");
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn runs_every_job_and_borrows() {
        let mut out = vec![0u32; 64];
        for round in 0..50u32 {
            let jobs: Vec<Box<dyn FnOnce() + Send + '_>> = out
                .chunks_mut(4)
                .enumerate()
                .map(|(i, c)| Box::new(move || c.iter_mut().for_each(|v| *v += i as u32 + round)) as Box<dyn FnOnce() + Send>)
                .collect();
            super::run_all(3, jobs);
        }
        for (i, v) in out.iter().enumerate() {
            assert_eq!(*v, (0..50).map(|r| (i / 4) as u32 + r).sum::<u32>());
        }
    }

    #[test]
    fn a_panicking_job_is_reraised_after_the_others() {
        let done = std::sync::atomic::AtomicUsize::new(0);
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let mut jobs: Vec<Box<dyn FnOnce() + Send + '_>> = Vec::new();
            for i in 0..8 {
                let d = &done;
                jobs.push(Box::new(move || {
                    if i == 3 {
                        panic!("job 3");
                    }
                    d.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                }));
            }
            super::run_all(2, jobs);
        }));
        assert!(r.is_err());
        assert_eq!(done.load(std::sync::atomic::Ordering::SeqCst), 7);
    }
}
