//! Flutter solvers for the N-mode panel at given `p2`, `R_T`, on the generic core: the closed
//! form (N = 2), the algebraic criterion (Liu's conditions along `p1` on compiled minors), and
//! the eigenvalue and bialternate baselines on `A(p1) = A0 + p1 B`. Every solver also gives
//! `p1_div`, the lower end of the stable window of a panel that diverges at low `p1`.

use hopf_eval::compile::PI;
use hopf_eval::format_number;
use hopf_eval::{
    bialternate, eigen_brent, eigen_scan, CompiledUnivariate, CriterionSolver, HopfPoint,
    LinearFamily, SearchRange,
};
use hopf_poly::PolyMatrix;

use crate::bounds::{beyond_r_t_limit, TWO_MODE_R_T_REASON};
use crate::derivation::derive_model;
use crate::error::{Error, Result};
use crate::generated::panel_2mode;
use crate::model::PanelModel;
use hopf_derive::Algorithm;

/// Largest `p1` any search goes to.
pub const MAX_P1: f64 = 1.0e7;

/// The search range of every flutter search.
const RANGE: SearchRange = SearchRange {
    parameter: "p1",
    limit: MAX_P1,
};

/// How the flutter point is found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The derived `p1_cr` and `omega` formulas (N = 2 only), compiled.
    ClosedForm,
    /// The algebraic criterion: the smallest `p1` where `Delta_(n-1) = 0` with Liu's other
    /// conditions, on the compiled minors; omega from `a_n Delta_(n-3) / Delta_(n-2)`.
    Hurwitz,
    /// Eigenvalues on a scan of `p1` with step 1 (growing as 0.1 % of p1 beyond 1000), then
    /// bisection to 1e-12 relative.
    Eigen,
    /// Eigenvalues, bracketing by doubling, Brent's method on the largest real part.
    EigenBrent,
    /// `det(2A (.) I)` located like `EigenBrent`.
    Bialternate,
}

impl Method {
    /// The method's name in reports and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Method::ClosedForm => "closed-form",
            Method::Hurwitz => "hurwitz",
            Method::Eigen => "eigen",
            Method::EigenBrent => "eigen-brent",
            Method::Bialternate => "bialternate",
        }
    }
}

/// A flutter point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlutterPoint {
    /// Critical aerodynamic pressure p1_cr.
    pub p1_cr: f64,
    /// Flutter frequency omega (dimensionless, per tau).
    pub omega: f64,
    /// Where the stable window below `p1_cr` opens: the largest `p1 < p1_cr` with `det A = 0`
    /// (below it the flat panel is statically unstable, i.e. buckled); `None` when the flat
    /// panel is stable from `p1 = 0` up to `p1_cr`.
    pub p1_div: Option<f64>,
}

/// The R_T above which the 2-mode criterion never applies: `a3 = p2 (17 pi^4 - 5 pi^2 R_T)`
/// does not depend on `p1` and must be positive at a Hopf point, so `R_T < 17 pi^2 / 5`. For
/// other numbers of modes no coefficient gives such a bound; the solver decides per point.
pub fn criterion_r_t_bound(modes: usize) -> Option<f64> {
    (modes == 2).then(|| 17.0 * std::f64::consts::PI.powi(2) / 5.0)
}

/// The largest R_T accepted with `modes` modes: [`criterion_r_t_bound`] less a relative 1e-9,
/// since closer to the bound `a3` rounds to 0 in floating point (at the last float below it the
/// criterion would refuse a point the closed form still gives). `None`: no such bound.
pub fn criterion_r_t_limit(modes: usize) -> Option<f64> {
    criterion_r_t_bound(modes).map(|b| b * (1.0 - 1e-9))
}

/// The static boundary `det A = det K(p1) = 0`, compiled (it does not depend on p2).
#[derive(Clone, Debug)]
struct Divergence {
    det: CompiledUnivariate,
}

impl Divergence {
    fn new(model: &PanelModel) -> Result<Divergence> {
        let det = model.stiffness().det_bareiss()?;
        Ok(Divergence {
            det: CompiledUnivariate::new(&det, "p1", &["p1", "p2", "R_T"], &[PI])?,
        })
    }

    /// The largest root of `det K(p1)` below `p1_cr`.
    fn below(&mut self, p2: f64, r_t: f64, p1_cr: f64) -> Option<f64> {
        self.det
            .roots(&[p2, r_t], 0.0, p1_cr)
            .into_iter()
            .rfind(|&p1| p1 < p1_cr)
    }
}

/// How a solver finds `p1_cr`.
#[derive(Clone, Debug)]
enum Route {
    ClosedForm,
    Hurwitz(Box<CriterionSolver>),
    Numeric {
        jacobian: PolyMatrix,
        method: Method,
    },
}

/// Any of the methods for one number of modes, ready to solve at many `(p2, R_T)` points.
///
/// ```
/// use hopf_panel::{FlutterSolver, Method};
/// let mut s = FlutterSolver::new(Method::Hurwitz, 2).unwrap();
/// let f = s.solve(0.01, 0.0).unwrap();
/// // The 2-mode closed form at R_T = 0, p2 -> 0 is 45 pi^4 / 16 = 273.96.
/// assert!((f.p1_cr - 273.963).abs() < 0.01);
/// assert!(f.p1_div.is_none());
/// ```
#[derive(Clone, Debug)]
pub struct FlutterSolver {
    modes: usize,
    route: Route,
    divergence: Divergence,
}

impl FlutterSolver {
    /// Prepares `method` for the `modes`-mode panel (derivation and compilation happen here).
    pub fn new(method: Method, modes: usize) -> Result<FlutterSolver> {
        let model = PanelModel::new(modes)?;
        let route = match method {
            Method::ClosedForm if modes != 2 => return Err(Error::ClosedFormNeedsTwoModes(modes)),
            Method::ClosedForm => Route::ClosedForm,
            Method::Hurwitz => {
                let d = derive_model(&model, Algorithm::Modular)?;
                Route::Hurwitz(Box::new(CriterionSolver::new(
                    &d.coefficients,
                    &d.minors,
                    "p1",
                    &["p2", "R_T"],
                    &[PI],
                )?))
            }
            _ => Route::Numeric {
                jacobian: model.jacobian(),
                method,
            },
        };
        Ok(FlutterSolver {
            modes,
            divergence: Divergence::new(&model)?,
            route,
        })
    }

    /// The number of modes.
    pub fn modes(&self) -> usize {
        self.modes
    }

    /// The flutter point at `p2`, `R_T`.
    pub fn solve(&mut self, p2: f64, r_t: f64) -> Result<FlutterPoint> {
        if let Some(bound) = beyond_r_t_limit(self.modes, r_t) {
            return Err(Error::CriterionDoesNotApply(format!(
                "R_T = {} is not below 17 pi^2/5 = {bound:.4}: there {TWO_MODE_R_T_REASON}",
                format_number(r_t)
            )));
        }
        let point = match &mut self.route {
            Route::ClosedForm => closed_form(p2, r_t)?,
            Route::Hurwitz(s) => s
                .first_hopf_point(&[p2, r_t], MAX_P1)
                .map_err(|e| no_flutter(e, p2, r_t))?,
            Route::Numeric { jacobian, method } => {
                let family = LinearFamily::new(
                    jacobian,
                    "p1",
                    &[("pi", std::f64::consts::PI), ("p2", p2), ("R_T", r_t)],
                )?;
                match method {
                    Method::Eigen => eigen_scan(&family, 1.0, RANGE),
                    Method::Bialternate => bialternate(&family, RANGE),
                    _ => eigen_brent(&family, RANGE),
                }
                .map_err(|e| match e {
                    hopf_eval::Error::NoBoundary { .. } => Error::NoScanBoundary {
                        p2,
                        r_t,
                        method: *method,
                        limit: MAX_P1,
                    },
                    other => no_flutter(other, p2, r_t),
                })?
            }
        };
        Ok(FlutterPoint {
            p1_cr: point.mu,
            omega: point.omega,
            p1_div: self.divergence.below(p2, r_t, point.mu),
        })
    }
}

/// A failed search as the panel's error: no Hopf point (or no boundary) is "no flutter point",
/// a failing `p1`-free condition is `CriterionDoesNotApply`.
fn no_flutter(e: hopf_eval::Error, p2: f64, r_t: f64) -> Error {
    match e {
        hopf_eval::Error::NoBoundary { .. } | hopf_eval::Error::NoHopfPoint { .. } => {
            Error::NoFlutter { p2, r_t, source: e }
        }
        hopf_eval::Error::CriterionDoesNotApply { .. } => Error::CriterionDoesNotApply(format!(
            "at p2 = {}, R_T = {} the criterion does not apply to the flat panel: {e}",
            format_number(p2),
            format_number(r_t)
        )),
        other => other.into(),
    }
}

/// The 2-mode closed form, compiled natively: `hopf codegen --lang rust --modes 2` output checked
/// in as `generated::panel_2mode` (`p1_cr = sqrt(p1_cr^2(p2, R_T))`, `omega = sqrt(Q/2)`).
fn closed_form(p2: f64, r_t: f64) -> Result<HopfPoint> {
    let mu = panel_2mode::flutter_p1_cr(0.0, p2, r_t);
    let omega = panel_2mode::flutter_omega(0.0, p2, r_t);
    if !mu.is_finite() || !omega.is_finite() {
        return Err(Error::NoClosedFormValue { p2, r_t });
    }
    Ok(HopfPoint { mu, omega })
}
