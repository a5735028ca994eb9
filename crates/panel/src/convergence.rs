//! The Galerkin convergence study: the flutter point for N = 1..M modes by the Hurwitz route,
//! each cross-checked by eigenvalues; and flutter boundaries p1_cr(R_T) for several N.

use crate::dynamics::PanelDynamics;
use crate::error::Result;
use crate::flutter::{FlutterPoint, FlutterSolver, Method};

/// One row of the study.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConvergenceRow {
    /// Number of modes.
    pub modes: usize,
    /// The Hurwitz route's flutter point (`None`: no flutter, e.g. one mode).
    pub hurwitz: Option<FlutterPoint>,
    /// The eigenvalue cross-check (eigen-Brent).
    pub eigen: Option<FlutterPoint>,
    /// Kuznetsov's first Lyapunov coefficient at the Hurwitz flutter point (negative:
    /// supercritical).
    pub l1: Option<f64>,
}

impl ConvergenceRow {
    /// `|p1_hurwitz - p1_eigen| / p1_eigen`.
    pub fn cross_check(&self) -> Option<f64> {
        match (self.hurwitz, self.eigen) {
            (Some(h), Some(e)) => Some(((h.p1_cr - e.p1_cr) / e.p1_cr).abs()),
            _ => None,
        }
    }
}

/// Flutter points for 1..=max_modes modes at `p2`, `R_T`; `progress(N)` is called before each N.
pub fn convergence(
    max_modes: usize,
    p2: f64,
    r_t: f64,
    progress: &dyn Fn(usize),
) -> Result<Vec<ConvergenceRow>> {
    (1..=max_modes)
        .map(|modes| {
            progress(modes);
            let hurwitz = FlutterSolver::new(Method::Hurwitz, modes)?
                .solve(p2, r_t)
                .ok();
            let eigen = FlutterSolver::new(Method::EigenBrent, modes)?
                .solve(p2, r_t)
                .ok();
            let l1 = match hurwitz {
                Some(h) => Some(
                    PanelDynamics::of_modes(modes)?
                        .flutter_normal_form(h.p1_cr, p2, r_t)?
                        .normal_form
                        .l1,
                ),
                None => None,
            };
            Ok(ConvergenceRow {
                modes,
                hurwitz,
                eigen,
                l1,
            })
        })
        .collect()
}

/// The flutter boundary `p1_cr(R_T)` of the `modes`-mode panel at `p2`, on the given `R_T`
/// values (`None` where there is no flutter point).
pub fn flutter_boundary(modes: usize, p2: f64, r_t: &[f64]) -> Result<Vec<Option<f64>>> {
    let mut solver = FlutterSolver::new(Method::Hurwitz, modes)?;
    Ok(r_t
        .iter()
        .map(|&r| solver.solve(p2, r).ok().map(|p| p.p1_cr))
        .collect())
}
