//! The worker threads of every parallel job: one pool for the process, its size asked for by
//! the caller and clamped to four per core.

use crate::Error;

/// The most worker threads a process starts: four per core.
pub fn max_workers() -> usize {
    4 * std::thread::available_parallelism().map_or(1, usize::from)
}

/// The worker pool that was started: its size, and whether the size asked for was clamped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Workers {
    /// Threads started (0: one per core).
    pub threads: usize,
    /// The limit the request was clamped to, if it was.
    pub clamped_to: Option<usize>,
}

/// Starts the global pool with `asked` threads (0: one per core), clamped to [`max_workers`];
/// call it once, before any parallel work.
///
/// ```
/// let workers = hopf_jobs::start_workers(usize::MAX).unwrap();
/// assert_eq!(workers.clamped_to, Some(hopf_jobs::max_workers()));
/// ```
pub fn start_workers(asked: usize) -> Result<Workers, Error> {
    let limit = max_workers();
    let threads = if asked == 0 { 0 } else { asked.min(limit) };
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build_global()
        .map_err(|e| Error::Workers {
            threads,
            message: e.to_string(),
        })?;
    Ok(Workers {
        threads,
        clamped_to: (asked > limit).then_some(limit),
    })
}
