//! Time integration of the nonlinear panel (Eq. 10) with `ode_solvers`' Dopri5 (the generic
//! driver `hopf_eval::model::dopri5`).

use hopf_eval::model::dopri5;
use nalgebra::{DMatrix, DVector};
use ode_solvers::System;

use crate::cubic::CubicForces;
use crate::error::{Error, Result};

/// `x' = A x - (0, F(q))` with `x = (q, q')`.
struct PanelOde<'a> {
    a: DMatrix<f64>,
    cubic: &'a CubicForces,
}

impl System<f64, DVector<f64>> for PanelOde<'_> {
    fn system(&self, _t: f64, x: &DVector<f64>, dx: &mut DVector<f64>) {
        let n = self.cubic.modes();
        self.a.mul_to(x, dx);
        let mut f = vec![0.0; n];
        self.cubic.evaluate(&x.as_slice()[..n], &mut f);
        for (i, fi) in f.iter().enumerate() {
            dx[n + i] -= fi;
        }
    }
}

/// A computed trajectory, sampled every `dt`.
#[derive(Clone, Debug)]
pub struct Trajectory {
    /// Times (dimensionless tau).
    pub times: Vec<f64>,
    /// States `(q, q')`.
    pub states: Vec<DVector<f64>>,
}

impl Trajectory {
    /// The largest `|x_k|` over the times in `[from, to]`.
    pub fn peak(&self, k: usize, from: f64, to: f64) -> f64 {
        self.times
            .iter()
            .zip(&self.states)
            .filter(|(t, _)| **t >= from && **t <= to)
            .map(|(_, x)| x[k].abs())
            .fold(0.0, f64::max)
    }
}

/// Integrates from `x0` over `[0, t_end]` with relative tolerance 1e-10 (absolute 1e-12),
/// sampling every `dt`.
pub fn simulate(
    a: &DMatrix<f64>,
    cubic: &CubicForces,
    x0: DVector<f64>,
    t_end: f64,
    dt: f64,
) -> Result<Trajectory> {
    simulate_to(a, cubic, x0, (t_end, dt), 1e-10, 10_000_000)
}

/// [`simulate`] over `(t_end, dt)` with relative tolerance `rtol` (absolute `rtol / 100`) and
/// at most `max_steps` steps (`Err(Integration)` beyond: the motion has become too fast to
/// follow).
pub fn simulate_to(
    a: &DMatrix<f64>,
    cubic: &CubicForces,
    x0: DVector<f64>,
    (t_end, dt): (f64, f64),
    rtol: f64,
    max_steps: u32,
) -> Result<Trajectory> {
    let system = PanelOde {
        a: a.clone(),
        cubic,
    };
    let (times, states) =
        dopri5(system, x0, (t_end, dt), rtol, max_steps).map_err(Error::Integration)?;
    Ok(Trajectory { times, states })
}
