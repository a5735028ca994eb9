//! The worker-thread count: `RAYON_NUM_THREADS` checked before any parallel work, and the pool
//! started by the job layer.

use crate::failure::Failure;

/// Starts the worker pool from `RAYON_NUM_THREADS` (a whole number; 0 or unset means one
/// thread per core), clamped by [`hopf_jobs::start_workers`]. Returns a note when it clamped.
pub fn configure_threads() -> Result<Option<String>, Failure> {
    let Ok(text) = std::env::var("RAYON_NUM_THREADS") else {
        return Ok(None);
    };
    let shown: String = text.chars().take(40).collect();
    let asked: usize = text.trim().parse().map_err(|_| {
        Failure::input(format!(
            "RAYON_NUM_THREADS = '{shown}' is not allowed: it must be a whole number of threads (0 for one per core)"
        ))
    })?;
    let workers = hopf_jobs::start_workers(asked).map_err(Failure::input)?;
    Ok(workers.clamped_to.map(|limit| {
        format!("note: RAYON_NUM_THREADS = {asked} is more than {limit} (four per core); using {limit} threads\n")
    }))
}
