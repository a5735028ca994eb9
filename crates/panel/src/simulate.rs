//! Time integration of the nonlinear panel (Eq. 10) with `ode_solvers`' DOP853 (the generic
//! driver `hopf_eval::dop853`).

use hopf_eval::dop853;
use nalgebra::allocator::Allocator;
use nalgebra::{Const, DMatrix, DVector, DefaultAllocator, Dim, Dyn, OMatrix, OVector};
use ode_solvers::System;

use crate::cubic::CubicForces;
use crate::error::{Error, Result};

/// `x' = A x - (0, F(q))` with `x = (q, q')`, over states of dimension `D`.
struct PanelOde<'a, D: Dim>
where
    DefaultAllocator: Allocator<D, D>,
{
    a: OMatrix<f64, D, D>,
    cubic: &'a CubicForces,
}

impl<D: Dim> System<f64, OVector<f64, D>> for PanelOde<'_, D>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    fn system(&self, _t: f64, x: &OVector<f64, D>, dx: &mut OVector<f64, D>) {
        let n = self.cubic.modes();
        self.a.mul_to(x, dx);
        self.cubic
            .subtract(&x.as_slice()[..n], &mut dx.as_mut_slice()[n..]);
    }
}

/// A computed trajectory, sampled every `dt`: times (dimensionless tau) and states `(q, q')`.
pub use hopf_eval::Trajectory;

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
    // Fixed sizes for every number of modes the solvers take (no heap in the solver's stages),
    // a dynamic one beyond.
    let run = (cubic, x0, (t_end, dt), rtol, max_steps);
    match a.nrows() {
        2 => integrate::<Const<2>>(a, run),
        4 => integrate::<Const<4>>(a, run),
        6 => integrate::<Const<6>>(a, run),
        8 => integrate::<Const<8>>(a, run),
        10 => integrate::<Const<10>>(a, run),
        12 => integrate::<Const<12>>(a, run),
        14 => integrate::<Const<14>>(a, run),
        16 => integrate::<Const<16>>(a, run),
        _ => integrate::<Dyn>(a, run),
    }
}

/// The arguments of one integration after the matrix: forces, start, `(t_end, dt)`, tolerance,
/// step budget.
type Run<'a> = (&'a CubicForces, DVector<f64>, (f64, f64), f64, u32);

/// [`simulate_to`] with states of dimension `D` (`A` is `D x D`).
fn integrate<D: Dim>(
    a: &DMatrix<f64>,
    (cubic, x0, span, rtol, max_steps): Run,
) -> Result<Trajectory>
where
    DefaultAllocator: Allocator<D, D> + Allocator<D>,
{
    let m = D::from_usize(a.nrows());
    let system = PanelOde {
        a: OMatrix::<f64, D, D>::from_iterator_generic(m, m, a.iter().copied()),
        cubic,
    };
    let x0 = OVector::<f64, D>::from_iterator_generic(m, Const::<1>, x0.iter().copied());
    dop853(system, x0, span, rtol, max_steps).map_err(Error::Integration)
}
