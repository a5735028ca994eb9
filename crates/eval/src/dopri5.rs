//! The one Dopri5 driver of the workspace (`ode_solvers`' explicit Runge-Kutta 5(4) with
//! dense output), shared by the panel's simulations and users' models.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OVector};
use ode_solvers::{Dopri5, System};

/// A sampled solution: the times and the states there.
pub type Solution<D> = (Vec<f64>, Vec<OVector<f64, D>>);

/// Integrates `system` from `x0` over `[0, t_end]` with Dopri5 (relative tolerance `rtol`,
/// absolute `rtol / 100`, at most `max_steps` steps), sampled every `dt` by dense output: the
/// times and the states, or the solver's complaint as text. The states may have a fixed size
/// (`SVector`: the solver's stages then live on the stack) or a dynamic one (`DVector`).
pub fn dopri5<D: Dim, S: System<f64, OVector<f64, D>>>(
    system: S,
    x0: OVector<f64, D>,
    (t_end, dt): (f64, f64),
    rtol: f64,
    max_steps: u32,
) -> std::result::Result<Solution<D>, String>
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
    let (times, states) = solver.results().get();
    Ok((times.clone(), states.clone()))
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
