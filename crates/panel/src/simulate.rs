//! Time integration of the nonlinear panel (Eq. 10) with our DOP853 on fixed-size states
//! (`hopf_eval::dop853_samples`), the right-hand side inlined into its stages.

use hopf_eval::{dop853_samples, VectorField};
use nalgebra::{DMatrix, DVector};

use crate::cubic::CubicForces;
use crate::error::{Error, Result};

/// `x' = A x - (0, F(q))` with `x = (q, q')` over `D` states, `A` of the panel's form
/// `[[0, I], [-K, -p2 I]]` taken by its blocks (the zeros left out change no sum: each
/// component is summed in the same order as the full product).
struct PanelRhs<'a, const D: usize> {
    /// `A` column by column, for a matrix not of the panel's form.
    columns: [[f64; D]; D],
    /// Whether `A` is `[[0, I], [S, diag(c)]]`.
    second_order: bool,
    /// `S` column by column (`stiffness[j][i] = A[N + i][j]`, `i, j < N`).
    stiffness: [[f64; D]; D],
    /// `c` (`damping[i] = A[N + i][N + i]`).
    damping: [f64; D],
    /// The factored cubic forces `(scale, weight)` in the first `N` places, where they factor.
    tension: Option<([f64; D], [f64; D])>,
    cubic: &'a CubicForces,
}

impl<'a, const D: usize> PanelRhs<'a, D> {
    fn new(a: &DMatrix<f64>, cubic: &'a CubicForces) -> PanelRhs<'a, D> {
        let n = D / 2;
        let mut columns = [[0.0; D]; D];
        let (mut stiffness, mut damping) = ([[0.0; D]; D], [0.0; D]);
        for j in 0..D {
            for i in 0..D {
                columns[j][i] = a[(i, j)];
            }
        }
        for i in 0..n {
            damping[i] = a[(n + i, n + i)];
            for j in 0..n {
                stiffness[j][i] = a[(n + i, j)];
            }
        }
        let second_order = (0..D).all(|i| {
            (0..D).all(|j| match (i < n, j < n) {
                (true, true) => a[(i, j)] == 0.0,
                (true, false) => a[(i, j)] == if j == n + i { 1.0 } else { 0.0 },
                (false, false) => i == j || a[(i, j)] == 0.0,
                (false, true) => true,
            })
        });
        let tension = cubic.tension_factors().map(|(scale, weight)| {
            let (mut s, mut w) = ([0.0; D], [0.0; D]);
            s[..n].copy_from_slice(scale);
            w[..n].copy_from_slice(weight);
            (s, w)
        });
        PanelRhs {
            columns,
            second_order,
            stiffness,
            damping,
            tension,
            cubic,
        }
    }
}

impl<const D: usize> VectorField<D> for PanelRhs<'_, D> {
    /// Inline into every stage: the call's cost is of the order of the work at 2 modes. (Index
    /// loops: each sum's order, that of the full product, is the point.)
    #[inline(always)]
    #[allow(clippy::needless_range_loop)]
    fn eval(&mut self, x: &[f64; D], dx: &mut [f64; D]) {
        let n = D / 2;
        if self.second_order {
            let mut force = [0.0; D];
            for i in 0..n {
                force[i] = self.stiffness[0][i] * x[0];
            }
            for j in 1..n {
                for i in 0..n {
                    force[i] += self.stiffness[j][i] * x[j];
                }
            }
            for i in 0..n {
                dx[i] = x[n + i];
                dx[n + i] = force[i] + self.damping[i] * x[n + i];
            }
        } else {
            for i in 0..D {
                dx[i] = self.columns[0][i] * x[0];
            }
            for j in 1..D {
                for i in 0..D {
                    dx[i] += self.columns[j][i] * x[j];
                }
            }
        }
        match &self.tension {
            Some((scale, weight)) => {
                let mut s = weight[0] * x[0] * x[0];
                for j in 1..n {
                    s += weight[j] * x[j] * x[j];
                }
                for i in 0..n {
                    dx[n + i] -= scale[i] * x[i] * s;
                }
            }
            None => self.cubic.subtract(&x[..n], &mut dx[n..]),
        }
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
    span: (f64, f64),
    rtol: f64,
    max_steps: u32,
) -> Result<Trajectory> {
    let mut run = Trajectory::default();
    sample_run(a, cubic, x0.as_slice(), span, (rtol, max_steps), |t, x| {
        run.times.push(t);
        run.states.push(DVector::from_column_slice(x));
    })?;
    Ok(run)
}

/// [`simulate_to`] from `x0` into `samples`, cleared first: the states one after the other
/// (`x0.len()` numbers each), without their times (`0, dt, 2 dt, ...`).
///
/// ```
/// use hopf_panel::dynamics::PanelDynamics;
/// use hopf_panel::simulate::simulate_samples;
/// let d = PanelDynamics::of_modes(2).unwrap();
/// let a = d.flat_jacobian(100.0, 0.1, 0.0).unwrap();
/// let mut samples = Vec::new();
/// simulate_samples(&a, d.cubic(), &[1e-3, 0.0, 0.0, 0.0], (1.0, 0.25), 1e-10, 10_000, &mut samples).unwrap();
/// assert_eq!(samples.len(), 5 * 4);
/// assert_eq!(samples[..4], [1e-3, 0.0, 0.0, 0.0]);
/// ```
pub fn simulate_samples(
    a: &DMatrix<f64>,
    cubic: &CubicForces,
    x0: &[f64],
    span: (f64, f64),
    rtol: f64,
    max_steps: u32,
    samples: &mut Vec<f64>,
) -> Result<()> {
    samples.clear();
    sample_run(a, cubic, x0, span, (rtol, max_steps), |_, x| {
        samples.extend_from_slice(x)
    })
}

/// The integration behind [`simulate_to`] and [`simulate_samples`], with the states of a fixed
/// size for every number of modes the panel takes (1 to [`crate::MAX_MODES`]).
fn sample_run(
    a: &DMatrix<f64>,
    cubic: &CubicForces,
    x0: &[f64],
    span: (f64, f64),
    budget: (f64, u32),
    sample: impl FnMut(f64, &[f64]),
) -> Result<()> {
    let forces = (a, cubic);
    match x0.len() {
        2 => run::<2>(forces, x0, span, budget, sample),
        4 => run::<4>(forces, x0, span, budget, sample),
        6 => run::<6>(forces, x0, span, budget, sample),
        8 => run::<8>(forces, x0, span, budget, sample),
        10 => run::<10>(forces, x0, span, budget, sample),
        12 => run::<12>(forces, x0, span, budget, sample),
        14 => run::<14>(forces, x0, span, budget, sample),
        16 => run::<16>(forces, x0, span, budget, sample),
        n => Err(Error::Integration(format!(
            "{n} states: the panel is integrated with 1 to {} modes (2 to {} states)",
            crate::MAX_MODES,
            2 * crate::MAX_MODES
        ))),
    }
}

/// [`sample_run`] with `D` states.
fn run<const D: usize>(
    (a, cubic): (&DMatrix<f64>, &CubicForces),
    x0: &[f64],
    span: (f64, f64),
    (rtol, max_steps): (f64, u32),
    mut sample: impl FnMut(f64, &[f64]),
) -> Result<()> {
    let mut start = [0.0; D];
    start.copy_from_slice(x0);
    dop853_samples(
        PanelRhs::<D>::new(a, cubic),
        start,
        span,
        rtol,
        max_steps,
        |t, x| sample(t, x),
    )
    .map_err(|e| Error::Integration(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::PanelDynamics;

    /// `A x - (0, F(q))` by nalgebra's product and `CubicForces::evaluate`, independently of
    /// [`PanelRhs`]' blocks.
    fn reference(a: &DMatrix<f64>, cubic: &CubicForces, x: &[f64]) -> Vec<f64> {
        let n = cubic.modes();
        let mut out: Vec<f64> = (a * DVector::from_column_slice(x))
            .iter()
            .copied()
            .collect();
        let mut f = vec![0.0; n];
        cubic.evaluate(&x[..n], &mut f);
        for (o, f) in out[n..].iter_mut().zip(&f) {
            *o -= f;
        }
        out
    }

    #[test]
    fn the_right_hand_side_by_blocks_is_the_full_product() {
        let d = PanelDynamics::of_modes(3).unwrap();
        let x = [0.3, -0.2, 0.05, 1.5, -0.7, 0.4];
        let mut a = d.flat_jacobian(300.0, 0.1, 20.0).unwrap();
        for panel_form in [true, false] {
            let mut rhs = PanelRhs::<6>::new(&a, d.cubic());
            assert_eq!(rhs.second_order, panel_form);
            let mut dx = [0.0; 6];
            rhs.eval(&x, &mut dx);
            for (ours, theirs) in dx.iter().zip(reference(&a, d.cubic(), &x)) {
                assert!(
                    (ours - theirs).abs() <= 1e-12 * theirs.abs().max(1.0),
                    "{ours} against {theirs}"
                );
            }
            // Not of the panel's form: a coupling of q1 into q1'.
            a[(0, 0)] = 0.5;
        }
    }

    #[test]
    fn a_state_of_a_size_the_panel_never_has_is_refused() {
        let d = PanelDynamics::of_modes(1).unwrap();
        let a = DMatrix::zeros(3, 3);
        let result = simulate_samples(
            &a,
            d.cubic(),
            &[0.0; 3],
            (1.0, 0.1),
            1e-10,
            100,
            &mut Vec::new(),
        );
        assert!(matches!(result, Err(Error::Integration(_))), "{result:?}");
    }
}
