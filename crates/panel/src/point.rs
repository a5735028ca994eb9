//! The analysis of the flat panel at one `(p2, R_T)` point: its flutter point, the first
//! Lyapunov coefficient there with its [`HopfKind`], and the buckled branch where
//! `R_T > pi^2`; when the flat panel has no flutter point but is buckled, the buckled branch
//! alone.

use std::f64::consts::PI;

use hopf_eval::HopfKind;

use crate::buckled::{buckled_branch, BuckledBranch};
use crate::dynamics::PanelDynamics;
use crate::error::{Error, Result};
use crate::flutter::{FlutterPoint, FlutterSolver, Method};

/// The thermal load above which the flat panel is buckled at `p1 = 0`: `R_T = pi^2`, where
/// the first mode's stiffness `pi^4 - R_T pi^2` vanishes.
pub const BUCKLING_R_T: f64 = PI * PI;

/// How far in p1 the buckled branch is followed when the flat panel has no flutter point to
/// scale it by (the branch ends near p1 = 110 for every N, at a fold or on the flat state).
pub const BUCKLED_P1_MAX: f64 = 1000.0;

/// How far the buckled branch is followed beside a flutter point: to this multiple of `p1_cr`.
pub const BUCKLED_EXTENT: f64 = 2.0;

/// The near-onset window: the normal form's amplitude is compared with simulations for
/// `p1_cr < p1 <= NEAR_ONSET * p1_cr`.
pub const NEAR_ONSET: f64 = 1.1;

/// Whether `p1` is in the near-onset window past `p1_cr` (see [`NEAR_ONSET`]).
pub fn near_onset(p1: f64, p1_cr: f64) -> bool {
    p1 > p1_cr && p1 <= NEAR_ONSET * p1_cr
}

/// The flat panel's flutter point with what lies beyond the linear criterion.
#[derive(Clone, Debug)]
pub struct FlatFlutter {
    /// `p1_cr`, `omega` and `p1_div`.
    pub point: FlutterPoint,
    /// Kuznetsov's first Lyapunov coefficient at the flutter point.
    pub l1: f64,
    /// Super- or subcritical, or degenerate (l1 vanishing to rounding).
    pub kind: HopfKind,
}

/// What the panel does at one point.
#[derive(Clone, Debug)]
pub enum PointOutcome {
    /// The flat panel flutters.
    Flutter(FlatFlutter),
    /// The flat panel has no flutter point, but `R_T > pi^2`: it is buckled at `p1 = 0`.
    BuckledOnly {
        /// Why there is no flat flutter point.
        no_flutter: Error,
    },
}

/// The analysis of one point (see [`analyse_point`]).
#[derive(Clone, Debug)]
pub struct PointAnalysis {
    /// The flat flutter point, or why there is none.
    pub outcome: PointOutcome,
    /// The buckled branch (`None` for `R_T <= pi^2`), followed to
    /// [`BUCKLED_EXTENT`]` * p1_cr`, or to [`BUCKLED_P1_MAX`] without a flutter point.
    pub buckled: Option<BuckledBranch>,
}

/// The flutter point of the `modes`-mode flat panel at `p2`, `R_T` by `method`, its `l1` and
/// [`HopfKind`], and the buckled branch. Without a flat flutter point this is an error unless
/// `R_T > pi^2`, where the buckled branch is still reported ([`PointOutcome::BuckledOnly`]):
/// also where the flat criterion does not apply (two modes at `R_T >= 17 pi^2/5`), since the
/// buckled branch needs no flat criterion. The inputs are checked by
/// [`crate::check_point_values`] first (without the 2-mode criterion's bound).
///
/// ```
/// use hopf_panel::point::{analyse_point, PointOutcome};
/// use hopf_panel::Method;
/// let a = analyse_point(Method::Hurwitz, 2, 0.1, 0.0).unwrap();
/// let PointOutcome::Flutter(f) = a.outcome else { panic!("flutters") };
/// assert!(f.l1 < 0.0 && f.kind.name() == "supercritical");
/// assert!(a.buckled.is_none());
/// // Two modes at R_T = 45: no flat criterion, but the buckled branch.
/// let b = analyse_point(Method::Hurwitz, 2, 0.1, 45.0).unwrap();
/// assert!(matches!(b.outcome, PointOutcome::BuckledOnly { .. }) && b.buckled.is_some());
/// ```
pub fn analyse_point(method: Method, modes: usize, p2: f64, r_t: f64) -> Result<PointAnalysis> {
    crate::check_point_values(None, &[p2], &[r_t])?;
    let mut solver = FlutterSolver::new(method, modes)?;
    let d = PanelDynamics::of_modes(modes)?;
    match solver.solve(p2, r_t) {
        Ok(point) => {
            let f = d.flutter_normal_form(point.p1_cr, p2, r_t)?;
            let buckled = buckled_branch(&d, p2, r_t, BUCKLED_EXTENT * point.p1_cr)?;
            Ok(PointAnalysis {
                outcome: PointOutcome::Flutter(FlatFlutter {
                    point,
                    l1: f.normal_form.l1,
                    kind: HopfKind::of(&f.normal_form, f.alpha_prime),
                }),
                buckled,
            })
        }
        Err(no_flutter) if r_t > BUCKLING_R_T => Ok(PointAnalysis {
            outcome: PointOutcome::BuckledOnly { no_flutter },
            buckled: buckled_branch(&d, p2, r_t, BUCKLED_P1_MAX)?,
        }),
        Err(e) => Err(e),
    }
}
