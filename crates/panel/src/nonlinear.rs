//! Beyond the paper: the kind of Hopf bifurcation (first Lyapunov coefficient) and the
//! limit-cycle amplitude, predicted by the normal form and measured by time integration.

use nalgebra::DVector;

use hopf_eval::{numeric_matrix, spectral_abscissa, HopfNormalForm};

use crate::cubic::CubicForces;
use crate::error::Result;
use crate::model::{PanelModel, PanelPoint};
use crate::simulate::simulate;

/// Integration length and sampling for limit-cycle runs (dimensionless time tau).
const SETTLE_TIME: f64 = 120.0;
const SAMPLE_STEP: f64 = 0.001;
/// The window at the end of a run in which the amplitude is read.
const WINDOW: f64 = 5.0;

/// Predicted and simulated limit-cycle amplitude of `q1` at one `p1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LimitCycle {
    /// The aerodynamic pressure of the run.
    pub p1: f64,
    /// `2 |z| |q_1|` from the normal form.
    pub predicted: f64,
    /// Peak `|q1|` over the last window of the run.
    pub simulated: f64,
    /// Peak `|q1|` over the window before it (to show the run has settled).
    pub simulated_previous: f64,
}

/// The nonlinear analysis at a flutter point `critical` of the panel.
#[derive(Clone, Debug)]
pub struct NonlinearAnalysis {
    /// The normal form at the Hopf point.
    pub normal_form: HopfNormalForm,
    /// `alpha'` used (p2 held at its critical value).
    pub alpha_prime: f64,
    /// Limit cycles above the flutter point.
    pub cycles: Vec<LimitCycle>,
    /// `p1` below flutter where stability is shown.
    pub stable_p1: f64,
    /// Largest real part of the eigenvalues there.
    pub stable_abscissa: f64,
    /// Peak `|q1|` at the end of a run there, from `q1 = 0.01`.
    pub stable_final_peak: f64,
}

/// Predicts and simulates the limit cycles at `cycle_p1` and shows stability at `stable_p1`,
/// with `p2` held at its critical value; runs start from `q1 = 0.01`.
pub fn analyse(
    model: &PanelModel,
    critical: PanelPoint,
    alpha_prime: f64,
    cycle_p1: &[f64],
    stable_p1: f64,
) -> Result<NonlinearAnalysis> {
    let cubic = CubicForces::new(model)?;
    let jacobian = model.jacobian();
    let at = |p1: f64| numeric_matrix(&jacobian, &PanelPoint { p1, ..critical }.values());
    let normal_form = HopfNormalForm::at(&at(critical.p1)?, &cubic)?;
    let start = || {
        let mut x = DVector::zeros(jacobian.rows());
        x[0] = 0.01;
        x
    };
    let mut cycles = Vec::with_capacity(cycle_p1.len());
    for &p1 in cycle_p1 {
        let run = simulate(&at(p1)?, &cubic, start(), SETTLE_TIME, SAMPLE_STEP)?;
        cycles.push(LimitCycle {
            p1,
            predicted: normal_form
                .amplitude(alpha_prime, p1 - critical.p1, 0)
                .unwrap_or(f64::NAN),
            simulated: run.peak(0, SETTLE_TIME - WINDOW, SETTLE_TIME),
            simulated_previous: run.peak(0, SETTLE_TIME - 2.0 * WINDOW, SETTLE_TIME - WINDOW),
        });
    }
    let stable = at(stable_p1)?;
    let run = simulate(&stable, &cubic, start(), SETTLE_TIME / 4.0, SAMPLE_STEP)?;
    Ok(NonlinearAnalysis {
        normal_form,
        alpha_prime,
        cycles,
        stable_p1,
        stable_abscissa: spectral_abscissa(&stable),
        stable_final_peak: run.peak(0, SETTLE_TIME / 4.0 - WINDOW, SETTLE_TIME / 4.0),
    })
}
