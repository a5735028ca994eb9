//! The Galerkin convergence study: the flutter point for N = 1..M modes by the Hurwitz route,
//! each cross-checked by eigenvalues; and flutter boundaries p1_cr(R_T) for several N.

use crate::dynamics::PanelDynamics;
use crate::error::{Error, Result};
use crate::flutter::{criterion_r_t_bound, FlutterPoint, FlutterSolver, Method};

/// The mode counts of the stability map.
pub const MAP_MODES: [usize; 3] = [2, 4, 6];
/// The points of the stability map in `R_T`.
pub const MAP_POINTS: usize = 61;
/// The stability map spans `R_T` from 0 to this fraction of the 2-mode bound
/// [`criterion_r_t_bound`] (the 2-mode curve rises steeply at the bound).
pub const MAP_R_T_FRACTION: f64 = 0.98;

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

/// A row of the study with its changes: against the previous N with a flutter point, and
/// against the largest N.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StudyRow {
    /// The row.
    pub row: ConvergenceRow,
    /// `p1_cr / p1_cr(N - 1) - 1` (`None` for the first row with flutter, or after a row
    /// without).
    pub change: Option<f64>,
    /// `p1_cr / p1_cr(largest N) - 1`.
    pub against_largest: Option<f64>,
}

/// The flutter boundary `p1_cr(R_T)` for each of [`MAP_MODES`] on [`MAP_POINTS`] values of
/// `R_T` up to [`MAP_R_T_FRACTION`] of the 2-mode bound.
#[derive(Clone, Debug, PartialEq)]
pub struct StabilityMap {
    /// The `R_T` values.
    pub r_t: Vec<f64>,
    /// For each mode count, `p1_cr` at each `R_T` (`None`: no flutter point).
    pub curves: Vec<(usize, Vec<Option<f64>>)>,
}

/// The convergence study of [`convergence_study`].
#[derive(Clone, Debug, PartialEq)]
pub struct ConvergenceStudy {
    /// One row per N = 1..M.
    pub rows: Vec<StudyRow>,
    /// `p1_cr` of the largest N (`None` if it has no flutter point).
    pub reference: Option<f64>,
    /// `1 - p1_cr(2) / p1_cr(largest N)`: how much two modes underestimate the flutter
    /// pressure.
    pub two_mode_shortfall: Option<f64>,
    /// The stability map at the same `p2`.
    pub map: StabilityMap,
}

/// The convergence study at `p2`, `R_T` for N = 1..=`max_modes` with its stability map;
/// [`Error::NoStudyFlutter`] when no N has a flutter point. The inputs
/// are checked by [`crate::check_point_values`] first.
pub fn convergence_study(max_modes: usize, p2: f64, r_t: f64) -> Result<ConvergenceStudy> {
    crate::check_point_values(None, &[p2], &[r_t])?;
    let rows = convergence(max_modes, p2, r_t, &|_| {})?;
    if rows.iter().all(|r| r.hurwitz.is_none()) {
        return Err(Error::NoStudyFlutter { max_modes, p2, r_t });
    }
    let reference = rows.last().and_then(|r| r.hurwitz).map(|p| p.p1_cr);
    let mut previous: Option<f64> = None;
    let rows: Vec<StudyRow> = rows
        .into_iter()
        .map(|row| {
            let p1_cr = row.hurwitz.map(|h| h.p1_cr);
            let change = previous.zip(p1_cr).map(|(p, c)| c / p - 1.0);
            let against_largest = reference.zip(p1_cr).map(|(r, c)| c / r - 1.0);
            previous = p1_cr;
            StudyRow {
                row,
                change,
                against_largest,
            }
        })
        .collect();
    let two_mode_shortfall = rows
        .iter()
        .find(|r| r.row.modes == 2)
        .and_then(|r| r.row.hurwitz)
        .zip(reference)
        .map(|(two, best)| 1.0 - two.p1_cr / best);
    Ok(ConvergenceStudy {
        rows,
        reference,
        two_mode_shortfall,
        map: stability_map(p2)?,
    })
}

/// The stability map at `p2` (see [`StabilityMap`]).
pub fn stability_map(p2: f64) -> Result<StabilityMap> {
    let limit = criterion_r_t_bound(2).expect("two modes have a bound");
    let r_t: Vec<f64> = (0..MAP_POINTS)
        .map(|k| MAP_R_T_FRACTION * limit * k as f64 / (MAP_POINTS - 1) as f64)
        .collect();
    let curves = MAP_MODES
        .iter()
        .map(|&modes| Ok((modes, flutter_boundary(modes, p2, &r_t)?)))
        .collect::<Result<_>>()?;
    Ok(StabilityMap { r_t, curves })
}
