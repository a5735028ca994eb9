//! Long calls: the work runs on its own thread without the GIL while the calling thread polls
//! Python's signal handlers (Ctrl-C raises `KeyboardInterrupt` within a tenth of a second) and
//! reports progress to an optional Python callable. Work that reports progress stops at its
//! next step once cancelled: the progress hook unwinds with [`Cancelled`] (no panic message),
//! which the worker catches.

use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{channel, RecvTimeoutError};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use pyo3::prelude::*;

use crate::boundary::panic_error;

/// How often the caller looks at signals and progress.
const POLL: Duration = Duration::from_millis(100);

/// The payload a cancelled progress hook unwinds with.
struct Cancelled;

/// What the work sees: a progress hook to pass to the library (one call per finished item).
#[derive(Clone)]
pub struct Hook {
    done: Arc<AtomicU64>,
    cancel: Arc<AtomicBool>,
}

impl Hook {
    /// One item done; unwinds out of the library's loop when the caller was interrupted.
    pub fn step(&self) {
        self.done.fetch_add(1, Ordering::Relaxed);
        if self.cancel.load(Ordering::Relaxed) {
            resume_unwind(Box::new(Cancelled));
        }
    }
}

/// Runs `work` on a worker thread with the GIL released; `progress(done, total)` is called
/// from the caller's thread about ten times a second when given. A signal handler's exception
/// (`KeyboardInterrupt`) cancels the work and is returned.
pub fn run_long<T: Send + 'static>(
    py: Python<'_>,
    total: u64,
    progress: Option<&Bound<'_, PyAny>>,
    work: impl FnOnce(&Hook) -> PyResult<T> + Send + 'static,
) -> PyResult<T> {
    let hook = Hook {
        done: Arc::new(AtomicU64::new(0)),
        cancel: Arc::new(AtomicBool::new(false)),
    };
    let (sender, receiver) = channel();
    // A lock makes the receiver shareable with the GIL-free closure below.
    let receiver = Mutex::new(receiver);
    let worker_hook = hook.clone();
    std::thread::Builder::new()
        .name("hopf-call".into())
        .spawn(move || {
            let outcome = catch_unwind(AssertUnwindSafe(|| work(&worker_hook)));
            // The caller may have gone (interrupted): nobody to tell then.
            let _ = sender.send(outcome);
        })
        .map_err(|e| crate::boundary::no_result(format!("cannot start a thread: {e}")))?;
    let mut reported = u64::MAX;
    loop {
        match py.detach(|| {
            let receiver = receiver.lock().unwrap_or_else(|p| p.into_inner());
            receiver.recv_timeout(POLL)
        }) {
            Ok(Ok(result)) => {
                report(progress, &hook, total, &mut reported)?;
                return result;
            }
            Ok(Err(payload)) => return Err(panic_error(payload.as_ref())),
            Err(RecvTimeoutError::Disconnected) => {
                return Err(crate::boundary::no_result("the worker thread vanished"))
            }
            Err(RecvTimeoutError::Timeout) => {}
        }
        if let Err(interrupt) = py.check_signals() {
            hook.cancel.store(true, Ordering::Relaxed);
            return Err(interrupt);
        }
        report(progress, &hook, total, &mut reported)?;
    }
}

/// Calls `progress(done, total)` when the count moved.
fn report(
    progress: Option<&Bound<'_, PyAny>>,
    hook: &Hook,
    total: u64,
    reported: &mut u64,
) -> PyResult<()> {
    let Some(callback) = progress else {
        return Ok(());
    };
    let done = hook.done.load(Ordering::Relaxed).min(total);
    if done != *reported {
        *reported = done;
        callback.call1((done, total))?;
    }
    Ok(())
}
