//! The Dopri5 and DOP853 drivers of the workspace (`ode_solvers`' explicit Runge-Kutta 5(4)
//! and 8(5,3) pairs with dense output), shared by the panel's simulations and users' models.

use nalgebra::allocator::Allocator;
use nalgebra::{DVector, DefaultAllocator, Dim, OVector};
use ode_solvers::{Dop853, Dopri5, System};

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

/// [`dopri5`] by Dormand and Prince's 8(5,3) pair (`ode_solvers`' `Dop853`, with Hairer's step
/// control: safety 0.9, step ratio in `[1/3, 6]`): at tight tolerances it takes several times
/// fewer steps than the 5(4) pair for the same accuracy.
///
/// ```
/// use hopf_eval::dop853;
/// use nalgebra::Vector2;
/// struct Oscillator;
/// impl ode_solvers::System<f64, Vector2<f64>> for Oscillator {
///     fn system(&self, _t: f64, x: &Vector2<f64>, dx: &mut Vector2<f64>) {
///         dx[0] = x[1];
///         dx[1] = -x[0];
///     }
/// }
/// let t = std::f64::consts::PI;
/// let run = dop853(Oscillator, Vector2::new(1.0, 0.0), (t, t / 4.0), 1e-10, 10_000).unwrap();
/// assert_eq!(run.times.len(), 5);
/// for (time, x) in run.times.iter().zip(&run.states) {
///     assert!((x[0] - time.cos()).abs() < 1e-8, "x = cos t at t = {time}");
/// }
/// ```
pub fn dop853<D: Dim, S: System<f64, OVector<f64, D>>>(
    system: S,
    x0: OVector<f64, D>,
    (t_end, dt): (f64, f64),
    rtol: f64,
    max_steps: u32,
) -> std::result::Result<Trajectory, String>
where
    DefaultAllocator: Allocator<D>,
{
    // `ode_solvers`' DOP853 interpolates its last step badly (1e-5 off at the end of a
    // quarter-period step at rtol 1e-10): run one sample past `t_end`, keep the samples to it.
    let mut solver = Dop853::from_param(
        system,
        0.0,
        t_end + dt,
        dt,
        x0,
        rtol,
        rtol / 100.0,
        0.9,
        0.0,
        1.0 / 3.0,
        6.0,
        t_end + dt,
        0.0,
        max_steps,
        1000,
        ode_solvers::dop_shared::OutputType::Dense,
    );
    solver.integrate().map_err(|e| describe(&e))?;
    let mut run = trajectory(solver.results().get());
    let kept = run.times.partition_point(|t| *t <= t_end + 1e-9 * dt);
    run.times.truncate(kept);
    run.states.truncate(kept);
    Ok(run)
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

/// Dopri5's failure in words, with times as `t`.
fn describe(e: &ode_solvers::dop_shared::IntegrationError) -> String {
    use ode_solvers::dop_shared::IntegrationError as E;
    match e {
        E::MaxNumStepReached { x, .. } => format!("stopped at t = {x}, out of steps"),
        E::StepSizeUnderflow { x } => format!("stopped at t = {x}, the step size underflowed"),
        E::StiffnessDetected { x } => format!("stopped at t = {x}, the problem became stiff"),
    }
}
