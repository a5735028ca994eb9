//! The worker-thread count: `RAYON_NUM_THREADS` checked and clamped before any parallel work.

use crate::failure::Failure;

/// Most worker threads the program starts, whatever `RAYON_NUM_THREADS` says: four per core.
fn max_threads() -> usize {
    4 * std::thread::available_parallelism().map_or(1, usize::from)
}

/// Builds the global thread pool from `RAYON_NUM_THREADS` (a whole number; 0 or unset means
/// one thread per core), clamped to [`max_threads`]. Returns a note when it clamped.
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
    let limit = max_threads();
    let threads = if asked == 0 { 0 } else { asked.min(limit) };
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build_global()
        .map_err(|e| Failure::input(format!("cannot start {threads} worker threads: {e}")))?;
    Ok((asked > limit).then(|| {
        format!("note: RAYON_NUM_THREADS = {asked} is more than {limit} (four per core); using {limit} threads\n")
    }))
}
