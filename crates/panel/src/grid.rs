//! Parallel sweeps of a flutter solver over many `(p2, R_T)` points (rayon).

use rayon::prelude::*;

use crate::error::Result;
use crate::flutter::{FlutterPoint, FlutterSolver};

/// Solves at every point in parallel, one solver clone per worker; `progress` is called once per
/// finished point. Results are in the order of `points`.
pub fn sweep(
    solver: &FlutterSolver,
    points: &[(f64, f64)],
    progress: &(dyn Fn() + Sync),
) -> Vec<Result<FlutterPoint>> {
    points
        .par_iter()
        .map_init(
            || solver.clone(),
            |s, &(p2, r_t)| {
                let r = s.solve(p2, r_t);
                progress();
                r
            },
        )
        .collect()
}
