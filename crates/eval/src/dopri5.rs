//! The Dopri5 driver of the workspace (`ode_solvers`' explicit Runge-Kutta 5(4) pair with dense
//! output) for users' models, and the [`Trajectory`] the simulations return.

use nalgebra::allocator::Allocator;
use nalgebra::{DVector, DefaultAllocator, Dim, OVector};
use ode_solvers::{Dopri5, System};

use crate::dop853::Dop853Error;

/// A trajectory sampled every `dt`: the times and the states there, for every client (the
/// panel's simulations, users' models).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trajectory {
    /// The times.
    pub times: Vec<f64>,
    /// The states at those times.
    pub states: Vec<DVector<f64>>,
}

impl Trajectory {
    /// The samples at times in `[from, to]`.
    fn between(&self, from: f64, to: f64) -> impl Iterator<Item = &DVector<f64>> {
        self.times
            .iter()
            .zip(&self.states)
            .filter(move |(t, _)| **t >= from && **t <= to)
            .map(|(_, x)| x)
    }

    /// The largest `|x_k|` over the times in `[from, to]` (0 when none is).
    pub fn peak(&self, k: usize, from: f64, to: f64) -> f64 {
        self.between(from, to)
            .map(|x| x[k].abs())
            .fold(0.0, f64::max)
    }

    /// Half the peak-to-peak range of `x_k` over the times in `[from, to]` (NaN when none is).
    ///
    /// ```
    /// use hopf_eval::Trajectory;
    /// use nalgebra::DVector;
    /// let t = Trajectory {
    ///     times: vec![0.0, 1.0, 2.0],
    ///     states: vec![DVector::from_vec(vec![1.0]), DVector::from_vec(vec![-3.0]), DVector::from_vec(vec![5.0])],
    /// };
    /// assert_eq!(t.half_range(0, 0.0, 1.0), 2.0);
    /// assert_eq!(t.peak(0, 0.0, 2.0), 5.0);
    /// assert!(t.half_range(0, 3.0, 4.0).is_nan());
    /// ```
    pub fn half_range(&self, k: usize, from: f64, to: f64) -> f64 {
        let (lo, hi) = self
            .between(from, to)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x[k]), hi.max(x[k]))
            });
        if lo.is_finite() {
            (hi - lo) / 2.0
        } else {
            f64::NAN
        }
    }
}

/// Integrates `system` from `x0` over `[0, t_end]` with Dopri5 (relative tolerance `rtol`,
/// absolute `rtol / 100`, at most `max_steps` steps), sampled every `dt` by dense output: the
/// [`Trajectory`], or the solver's complaint as text. The states may have a fixed size
/// (`SVector`: the solver's stages then live on the stack) or a dynamic one (`DVector`).
pub fn dopri5<D: Dim, S: System<f64, OVector<f64, D>>>(
    system: S,
    x0: OVector<f64, D>,
    (t_end, dt): (f64, f64),
    rtol: f64,
    max_steps: u32,
) -> std::result::Result<Trajectory, String>
where
    DefaultAllocator: Allocator<D>,
{
    let mut solver = Dopri5::from_param(
        system,
        0.0,
        t_end,
        dt,
        x0,
        rtol,
        rtol / 100.0,
        0.9,
        0.04,
        0.2,
        10.0,
        t_end,
        0.0,
        max_steps,
        1000,
        ode_solvers::dop_shared::OutputType::Dense,
    );
    solver.integrate().map_err(|e| describe(&e))?;
    Ok(trajectory(solver.results().get()))
}

/// The solver's samples as a [`Trajectory`].
fn trajectory<D: Dim>((times, states): (&Vec<f64>, &Vec<OVector<f64, D>>)) -> Trajectory
where
    DefaultAllocator: Allocator<D>,
{
    Trajectory {
        times: times.clone(),
        states: states
            .iter()
            .map(|s| DVector::from_column_slice(s.as_slice()))
            .collect(),
    }
}

/// The solver's failure in words, with times as `t` (the words of [`Dop853Error`]).
fn describe(e: &ode_solvers::dop_shared::IntegrationError) -> String {
    use ode_solvers::dop_shared::IntegrationError as E;
    match *e {
        E::MaxNumStepReached { x, .. } => Dop853Error::OutOfSteps(x),
        E::StepSizeUnderflow { x } => Dop853Error::StepUnderflow(x),
        E::StiffnessDetected { x } => Dop853Error::Stiff(x),
    }
    .to_string()
}
