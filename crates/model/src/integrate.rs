//! Time integration of a compiled model with `hopf_eval`'s Dopri5 driver, and the amplitude of
//! the motion it settles to just past a Hopf point.

use std::cell::RefCell;

use hopf_eval::{dopri5, Trajectory};
use nalgebra::DVector;
use ode_solvers::System;

use crate::compiled::CompiledModel;
use crate::error::{Error, Result};

struct ModelOde<'a> {
    model: RefCell<&'a mut CompiledModel>,
    inputs: RefCell<Vec<f64>>,
}

impl System<f64, DVector<f64>> for ModelOde<'_> {
    fn system(&self, _t: f64, x: &DVector<f64>, dx: &mut DVector<f64>) {
        let mut inputs = self.inputs.borrow_mut();
        let n = x.len();
        inputs[..n].copy_from_slice(x.as_slice());
        self.model.borrow_mut().rhs(&inputs, dx.as_mut_slice());
    }
}

/// Integrates `x' = f(x, p)` from the states `x0` over `[0, t_end]` at the full input vector
/// `inputs` (its states part is overwritten), relative tolerance 1e-10, sampling every `dt`.
pub fn integrate(
    model: &mut CompiledModel,
    inputs: &[f64],
    x0: &[f64],
    t_end: f64,
    dt: f64,
) -> Result<Trajectory> {
    let system = ModelOde {
        model: RefCell::new(model),
        inputs: RefCell::new(inputs.to_vec()),
    };
    let trajectory = dopri5(
        system,
        DVector::from_column_slice(x0),
        (t_end, dt),
        1e-10,
        50_000_000,
    )
    .map_err(|_| hopf_eval::Error::NoConvergence("Dopri5 (the integration stopped)"))?;
    if trajectory
        .states
        .iter()
        .any(|x| !x.iter().all(|v| v.is_finite()))
    {
        return Err(hopf_eval::Error::NoConvergence(
            "Dopri5 (the solution left the floating-point range)",
        )
        .into());
    }
    Ok(trajectory)
}

/// The normal form's amplitude against a simulation just past a Hopf point.
#[derive(Clone, Debug)]
pub struct OnsetCheck {
    /// The parameter value simulated (on the side where the equilibrium is unstable).
    pub value: f64,
    /// The state compared (the largest component of the eigenvector).
    pub state: usize,
    /// `2 |z| |q_k|` with `|z|^2 = -alpha (mu - mu_H) / Re(c1)`.
    pub predicted: f64,
    /// Half the peak-to-peak range of the state over the last 20 periods.
    pub simulated: f64,
    /// Whether the range changed by less than 1% between the two halves of those periods.
    pub settled: bool,
}

/// Integrates the model at `mu_H + offset` (`offset` on the unstable side) from the
/// equilibrium displaced along the eigenvector to about the predicted amplitude, for
/// `settle_rates` times `1 / (alpha offset)` plus 20 periods.
pub fn onset_check(
    model: &mut CompiledModel,
    point: &crate::hopf_points::ModelHopfPoint,
    parameter: usize,
    offset: f64,
    settle_rates: f64,
) -> Result<OnsetCheck> {
    let nf = &point.normal_form;
    let state = (0..nf.right.len())
        .max_by(|&a, &b| nf.right[a].norm().total_cmp(&nf.right[b].norm()))
        .unwrap_or(0);
    let predicted = nf
        .amplitude(point.alpha, offset, state)
        .ok_or(Error::NoHopfCycle)?;
    let mut values = point.parameters.clone();
    values[parameter] = point.value + offset;
    let inputs = model.point_from(&values, &point.equilibrium)?;
    let n = model.dimension();
    let scale = predicted / (2.0 * nf.right[state].norm());
    let x0: Vec<f64> = (0..n)
        .map(|k| inputs[k] + 2.0 * scale * nf.right[k].re)
        .collect();
    let period = 2.0 * std::f64::consts::PI / point.omega;
    let growth = (point.alpha * offset).abs();
    let t_end = settle_rates / growth + 20.0 * period;
    let samples = integrate(model, &inputs, &x0, t_end, period / 200.0)?;
    let simulated = samples.half_range(state, t_end - 20.0 * period, t_end);
    let earlier = samples.half_range(state, t_end - 20.0 * period, t_end - 10.0 * period);
    let later = samples.half_range(state, t_end - 10.0 * period, t_end);
    Ok(OnsetCheck {
        value: values[parameter],
        state,
        predicted,
        simulated,
        settled: (earlier - later).abs() <= 0.01 * later.abs(),
    })
}
