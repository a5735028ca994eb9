//! The JSON documents of `hopf flutter` (a point, a configured panel) and `hopf lco`.

use hopf_panel::buckled::{BuckledBranch, BuckledLoss};
use serde::Serialize;

/// `hopf flutter --p2 X --rt Y --format json`: the flat panel at one point.
#[derive(Serialize)]
pub struct FlutterPointJson {
    /// The number of Galerkin modes.
    pub modes: u32,
    /// The aerodynamic damping.
    pub p2: f64,
    /// The thermal load.
    #[serde(rename = "R_T")]
    pub r_t: f64,
    /// The flutter pressure (`null`: no flat flutter point).
    pub p1_cr: Option<f64>,
    /// The flutter frequency (per tau).
    pub omega: Option<f64>,
    /// The lower end of the stable window (`null`: stable from `p1 = 0`, or no flutter point).
    pub p1_div: Option<f64>,
    /// The first Lyapunov coefficient at the flutter point.
    pub l1: Option<f64>,
    /// `supercritical`, `subcritical` or `degenerate`.
    pub kind: Option<&'static str>,
    /// Why there is no flat flutter point (present only then).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub no_flutter: Option<String>,
    /// The buckled branch (`null` for `R_T <= pi^2`).
    pub buckled: Option<BuckledJson>,
    /// The solver's method.
    pub method: &'static str,
}

/// The buckled branch of a point.
#[derive(Serialize)]
pub struct BuckledJson {
    /// The modal deflections at `p1 = 0`.
    pub q_at_p1_0: Vec<f64>,
    /// Whether the buckled state is stable at `p1 = 0`.
    pub stable_at_p1_0: bool,
    /// The largest `p1` the branch was followed to.
    pub continued_to_p1: Option<f64>,
    /// How it loses stability or ends (`null`: stable up to `continued_to_p1`).
    pub loss: Option<BuckledLossJson>,
}

/// How the buckled branch loses stability, tagged by `kind`.
#[derive(Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum BuckledLossJson {
    /// A Hopf bifurcation of the buckled panel.
    Hopf {
        /// Where.
        p1: f64,
        /// Its frequency.
        omega: f64,
        /// Its first Lyapunov coefficient.
        l1: f64,
    },
    /// A fold (a real eigenvalue through zero).
    Fold {
        /// Where.
        p1: f64,
    },
    /// The branch merges with the flat state.
    MergesWithFlat {
        /// Where.
        p1: f64,
    },
}

impl BuckledJson {
    /// The branch's document.
    pub fn of(b: &BuckledBranch) -> BuckledJson {
        BuckledJson {
            q_at_p1_0: b.points[0].q.clone(),
            stable_at_p1_0: b.stable_at_zero(),
            continued_to_p1: b.points.last().map(|p| p.p1),
            loss: b.loss.as_ref().map(|loss| match *loss {
                BuckledLoss::Hopf { p1, omega, l1, .. } => BuckledLossJson::Hopf { p1, omega, l1 },
                BuckledLoss::Fold { p1 } => BuckledLossJson::Fold { p1 },
                BuckledLoss::MergesWithFlat { p1 } => BuckledLossJson::MergesWithFlat { p1 },
            }),
        }
    }
}

/// `hopf flutter --config FILE --format json`: the flutter speed of a physical panel.
#[derive(Serialize)]
pub struct PanelFlutterJson {
    /// The flutter speed (m/s).
    #[serde(rename = "U_cr")]
    pub speed: f64,
    /// The dynamic pressure at flutter (Pa).
    pub q_cr: f64,
    /// The dimensionless flutter pressure.
    pub p1_cr: f64,
    /// The dimensionless aerodynamic damping at flutter.
    pub p2_cr: f64,
    /// The dimensionless thermal load.
    #[serde(rename = "R_T")]
    pub r_t: f64,
    /// The dimensionless flutter frequency.
    pub omega: f64,
    /// The flutter frequency (Hz).
    pub frequency_hz: f64,
    /// The bending stiffness (N m).
    #[serde(rename = "D")]
    pub bending_stiffness: f64,
    /// The Mach number at flutter.
    pub mach: f64,
    /// `flutter`, or `window` when the flat panel is buckled below `U_div`.
    pub regime: &'static str,
    /// The divergence speed (m/s; `null` without a window).
    #[serde(rename = "U_div")]
    pub divergence_speed: Option<f64>,
    /// The Mach number at divergence.
    pub mach_div: Option<f64>,
    /// `unmatched` or `matched`.
    pub analysis: &'static str,
    /// The piston theory's name.
    pub piston_theory: &'static str,
    /// The number of Galerkin modes.
    pub modes: usize,
    /// The solver's method.
    pub method: &'static str,
}

/// `hopf lco --format json`: the motion at each p1.
#[derive(Serialize)]
pub struct LcoJson {
    /// The number of Galerkin modes.
    pub modes: usize,
    /// The aerodynamic damping.
    pub p2: f64,
    /// The thermal load.
    #[serde(rename = "R_T")]
    pub r_t: f64,
    /// The flat flutter pressure (`null`: none).
    pub p1_cr: Option<f64>,
    /// One entry per p1 value, in order.
    pub points: Vec<LcoPointJson>,
}

/// The motion at one p1: settled, or undecided with the reason.
#[derive(Serialize)]
#[serde(untagged)]
pub enum LcoPointJson {
    /// The motion settled.
    Settled {
        /// The aerodynamic pressure.
        p1: f64,
        /// `static`, `periodic` or `non-periodic`.
        kind: &'static str,
        /// Half the range of `q1`.
        q1_amplitude: f64,
        /// The normal form's amplitude near onset (`null` elsewhere).
        normal_form_q1_amplitude: Option<f64>,
        /// The largest `|w/h|` at `x = 0.75`.
        #[serde(rename = "peak_w_at_0.75")]
        peak_deflection: f64,
        /// The period of periodic motion (`null` otherwise).
        period: Option<f64>,
        /// The mean of `q1`.
        mean_q1: f64,
    },
    /// The integration failed.
    Undecided {
        /// The aerodynamic pressure.
        p1: f64,
        /// Always `undecided`.
        kind: &'static str,
        /// Why.
        reason: String,
    },
}
