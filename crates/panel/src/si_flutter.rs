//! The flutter speed of a physical panel: the flow speed (unmatched analysis, Mach fixed) or the
//! Mach number (matched, `U = M a_inf`) at which the dimensionless `p1(U)` reaches the flutter
//! pressure `p1_cr(p2(U), R_T)`; with the dynamic pressure, the frequency in Hz and, for a panel
//! buckled at low speed (`R_T > pi^2`), the divergence speed where its stable window opens.

use hopf_eval::roots::brent;
use hopf_eval::TOLERANCE;

use crate::config::{Analysis, ResolvedPanel};
use crate::error::{Error, NoFlutterSpeed, Result};
use crate::flutter::{FlutterSolver, Method};
use crate::physical::{Flow, PistonTheory};

/// Highest flow speed the unmatched search goes to, m/s.
pub const MAX_SPEED: f64 = 1.0e5;
/// Highest Mach number the matched search goes to.
pub const MAX_MACH: f64 = 100.0;

/// The flutter point of a physical panel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PanelFlutter {
    /// Which speed was varied.
    pub analysis: Analysis,
    /// Flutter speed U_cr, m/s.
    pub speed: f64,
    /// Mach number at flutter (given for the unmatched analysis, solved for the matched one).
    pub mach: f64,
    /// Dynamic pressure `q = rho_inf U_cr^2 / 2`, Pa.
    pub dynamic_pressure: f64,
    /// `p1` at flutter.
    pub p1_cr: f64,
    /// `p2` at flutter.
    pub p2_cr: f64,
    /// `R_T`.
    pub r_t: f64,
    /// Dimensionless flutter frequency (per `tau = t / T`).
    pub omega: f64,
    /// Flutter frequency, Hz.
    pub frequency_hz: f64,
    /// Bending stiffness D, N m.
    pub bending_stiffness: f64,
    /// The piston theory used.
    pub theory: PistonTheory,
    /// For `R_T > pi^2`: where the stable window opens (below it the flat panel is buckled).
    pub divergence: Option<Divergence>,
}

/// The lower end of the stable window of a buckled panel: `det A = 0` (static divergence).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Divergence {
    /// Flow speed, m/s.
    pub speed: f64,
    /// Mach number there.
    pub mach: f64,
    /// `p1` there.
    pub p1: f64,
}

/// What solving a panel of one number of modes needs, prepared once (and cloned per worker in
/// sweeps): the flutter solver for `p1_cr(p2, R_T)` and `p1_div(R_T)`.
#[derive(Clone, Debug)]
pub struct PanelSolver {
    modes: usize,
    flutter: FlutterSolver,
}

impl PanelSolver {
    /// Derives and compiles what `method` needs for `modes` modes.
    pub fn new(method: Method, modes: usize) -> Result<PanelSolver> {
        Ok(PanelSolver {
            modes,
            flutter: FlutterSolver::new(method, modes)?,
        })
    }

    /// The flutter point of `panel` (of this solver's number of modes) by `analysis`.
    pub fn solve(&mut self, panel: &ResolvedPanel, analysis: Analysis) -> Result<PanelFlutter> {
        if panel.modes != self.modes {
            return Err(Error::OutOfRange {
                name: "model.modes".into(),
                value: panel.modes as f64,
                allowed: format!(
                    "{}, the number of modes this solver was prepared for",
                    self.modes
                ),
            });
        }
        panel_flutter(panel, analysis, &mut self.flutter)
    }
}

/// The flutter point of `panel` by `analysis`: `solver` gives `p1_cr(p2, R_T)` and `p1_div`
/// (for `panel.modes` modes).
fn panel_flutter(
    panel: &ResolvedPanel,
    analysis: Analysis,
    solver: &mut FlutterSolver,
) -> Result<PanelFlutter> {
    let a = panel.air.speed_of_sound;
    let (mach, speed) = match analysis {
        Analysis::Unmatched => {
            let mach = panel
                .mach
                .ok_or(Error::NoFlutterSpeed(NoFlutterSpeed::NoMach))?;
            let (alpha, gamma) = scales(panel, mach)?;
            let margin = |u: f64| Ok(solver.solve(gamma * u, panel.r_t)?.p1_cr - alpha * u * u);
            (
                mach,
                first_crossing(margin, 1.0, MAX_SPEED, "flow speed", "m/s")?,
            )
        }
        Analysis::Matched => {
            let start = panel.theory.minimum_mach() + 0.01;
            let margin = |m: f64| {
                let (alpha, gamma) = scales(panel, m)?;
                let u = m * a;
                Ok(solver.solve(gamma * u, panel.r_t)?.p1_cr - alpha * u * u)
            };
            let mach = first_crossing(margin, start, MAX_MACH, "Mach number", "")?;
            (mach, mach * a)
        }
    };
    let (alpha, gamma) = scales(panel, mach)?;
    let (p1_cr, p2_cr) = (alpha * speed * speed, gamma * speed);
    let at_flutter = solver.solve(p2_cr, panel.r_t)?;
    let omega = at_flutter.omega;
    let divergence = match at_flutter.p1_div {
        Some(p1) => Some(divergence(panel, analysis, mach, p1)?),
        None => None,
    };
    Ok(PanelFlutter {
        analysis,
        speed,
        mach,
        dynamic_pressure: 0.5 * panel.air.density * speed * speed,
        p1_cr,
        p2_cr,
        r_t: panel.r_t,
        omega,
        frequency_hz: omega / (2.0 * std::f64::consts::PI * panel.panel.time_scale()),
        bending_stiffness: panel.panel.bending_stiffness(),
        theory: panel.theory,
        divergence,
    })
}

/// `(alpha, gamma)` of `p1 = alpha U^2`, `p2 = gamma U` at Mach `mach`.
fn scales(panel: &ResolvedPanel, mach: f64) -> Result<(f64, f64)> {
    let flow = Flow {
        density: panel.air.density,
        speed_of_sound: panel.air.speed_of_sound,
        mach,
    };
    panel.panel.aerodynamic_scales(&flow, panel.theory)
}

/// Where the buckled panel's stable window opens, `p1_div` (`det A = 0`, which does not depend
/// on p2), turned into a speed.
fn divergence(
    panel: &ResolvedPanel,
    analysis: Analysis,
    flutter_mach: f64,
    p1: f64,
) -> Result<Divergence> {
    let (mach, speed) = match analysis {
        Analysis::Unmatched => {
            let (alpha, _) = scales(panel, flutter_mach)?;
            (flutter_mach, (p1 / alpha).sqrt())
        }
        Analysis::Matched => {
            let a = panel.air.speed_of_sound;
            let start = panel.theory.minimum_mach() + 0.01;
            let margin = |m: f64| {
                let (alpha, _) = scales(panel, m)?;
                Ok(p1 - alpha * (m * a).powi(2))
            };
            let mach = first_crossing(margin, start, flutter_mach, "Mach number", "")?;
            (mach, mach * a)
        }
    };
    Ok(Divergence { speed, mach, p1 })
}

/// The first root of `f` above `start`, where `f` turns from positive to non-positive: steps
/// `start + 2^k` (k = 0, 1, ..) bracket it, Brent's method refines it. `variable` and `unit` name the
/// variable in the error when there is no sign change up to `limit`.
fn first_crossing(
    mut f: impl FnMut(f64) -> Result<f64>,
    start: f64,
    limit: f64,
    variable: &'static str,
    unit: &'static str,
) -> Result<f64> {
    if f(start)? <= 0.0 {
        return Err(Error::NoFlutterSpeed(NoFlutterSpeed::PastBoundaryAtStart {
            variable,
            value: start,
            unit,
        }));
    }
    let mut lo = start;
    let mut step = 1.0;
    loop {
        let hi = (start + step).min(limit);
        if f(hi)? <= 0.0 {
            return brent(&mut f, lo, hi, TOLERANCE);
        }
        if hi >= limit {
            return Err(Error::NoFlutterSpeed(NoFlutterSpeed::NoBoundaryUpTo {
                variable,
                limit,
                unit,
            }));
        }
        lo = hi;
        step *= 2.0;
    }
}
