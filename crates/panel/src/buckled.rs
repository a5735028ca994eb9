//! The post-buckled panel (R_T > pi^2): the static deflected equilibria `K(p1) q + F(q) = 0`
//! continued in `p1` from `p1 = 0`, where mode 1 alone is exact, `q1^2 = (R_T - pi^2)/(3 pi^2)`,
//! and where the branch loses stability: by a Hopf bifurcation of the buckled panel (with
//! `omega` and `l1`), by a real eigenvalue through zero (a fold or branch point), or by merging
//! with the flat state.

use hopf_eval::HopfKind;
use hopf_eval::{spectral_abscissa, HopfNormalForm};
use nalgebra::{DMatrix, DVector};

use crate::dynamics::PanelDynamics;
use crate::error::{Error, Result};

/// One point of the branch.
#[derive(Clone, Debug)]
pub struct BuckledPoint {
    /// The aerodynamic pressure.
    pub p1: f64,
    /// The modal deflections `q_1..q_N`.
    pub q: Vec<f64>,
    /// The largest real part of the eigenvalues of the Jacobian there.
    pub abscissa: f64,
}

/// How the buckled branch ends or loses stability.
#[derive(Clone, Debug, PartialEq)]
pub enum BuckledLoss {
    /// A complex pair crosses: the buckled panel starts to oscillate about its deflection.
    Hopf {
        /// Where.
        p1: f64,
        /// The crossing frequency.
        omega: f64,
        /// Kuznetsov's first Lyapunov coefficient there (quadratic terms `B = C(x*, ., .)`).
        l1: f64,
        /// Super- or subcritical by `l1`, or degenerate where `l1` vanishes to rounding.
        kind: HopfKind,
    },
    /// A real eigenvalue crosses zero (or the branch turns back): a fold or branch point.
    Fold {
        /// Where.
        p1: f64,
    },
    /// The deflection shrinks to zero: the branch merges with the flat state.
    MergesWithFlat {
        /// Where.
        p1: f64,
    },
}

/// The buckled branch from `p1 = 0` up to where it ends or `p1_max`.
#[derive(Clone, Debug)]
pub struct BuckledBranch {
    /// The points computed, increasing in `p1`, the first at `p1 = 0`.
    pub points: Vec<BuckledPoint>,
    /// Where it loses stability or ends (`None`: stable up to `p1_max`).
    pub loss: Option<BuckledLoss>,
}

impl BuckledBranch {
    /// Whether the buckled state is stable at `p1 = 0` (every eigenvalue in the open left
    /// half-plane).
    pub fn stable_at_zero(&self) -> bool {
        self.points[0].abscissa < 0.0
    }
}

/// The static equilibrium at `p1` nearest `q`: Newton's method on the static equations.
pub fn refine(d: &PanelDynamics, q: &[f64], p1: f64, r_t: f64) -> Result<Vec<f64>> {
    let mut q = q.to_vec();
    let scale = 1.0 + q.iter().map(|v| v.abs()).fold(0.0, f64::max);
    for _ in 0..40 {
        let (r, t) = d.static_residual(&q, p1, r_t)?;
        let norm = r.iter().map(|v| v * v).sum::<f64>().sqrt();
        let step = t
            .lu()
            .solve(&DVector::from_vec(r))
            .ok_or_else(|| Error::Integration("the static tangent is singular".into()))?;
        for (x, s) in q.iter_mut().zip(step.iter()) {
            *x -= s;
        }
        if step.norm() <= 1e-13 * scale && norm.is_finite() {
            return Ok(q);
        }
    }
    Err(Error::Integration(
        "Newton's method did not converge on the static equations".into(),
    ))
}

fn norm(q: &[f64]) -> f64 {
    q.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// The buckled branch at `p2`, `R_T`, continued in `p1` up to `p1_max`; `None` for
/// `R_T <= pi^2` (the flat panel is not buckled at `p1 = 0`).
pub fn buckled_branch(
    d: &PanelDynamics,
    p2: f64,
    r_t: f64,
    p1_max: f64,
) -> Result<Option<BuckledBranch>> {
    let pi2 = std::f64::consts::PI.powi(2);
    if r_t <= pi2 {
        return Ok(None);
    }
    let mut q0 = vec![0.0; d.modes()];
    q0[0] = ((r_t - pi2) / (3.0 * pi2)).sqrt();
    let q0 = refine(d, &q0, 0.0, r_t)?;
    let abscissa = |q: &[f64], p1: f64| -> Result<f64> {
        Ok(spectral_abscissa(&d.jacobian_at(q, p1, p2, r_t)?))
    };
    let mut points = vec![BuckledPoint {
        p1: 0.0,
        abscissa: abscissa(&q0, 0.0)?,
        q: q0.clone(),
    }];
    let size = norm(&q0);
    let h_max = p1_max / 200.0;
    let h_min = 1e-7 * p1_max;
    let mut h = h_max;
    while points.last().expect("one point").p1 < p1_max {
        let last = points.last().expect("one point").clone();
        let p1 = (last.p1 + h).min(p1_max);
        // The secant predictor through the last two points.
        let guess: Vec<f64> = match points.len().checked_sub(2).map(|k| &points[k]) {
            Some(prev) => {
                let t = (p1 - last.p1) / (last.p1 - prev.p1);
                last.q
                    .iter()
                    .zip(&prev.q)
                    .map(|(a, b)| a + t * (a - b))
                    .collect()
            }
            None => last.q.clone(),
        };
        // A step is taken only if Newton converges near the prediction (no jump to another
        // branch) and, where stability changes, only once the step is small.
        let step = refine(d, &guess, p1, r_t).ok().and_then(|q| {
            let jump = norm(&q.iter().zip(&guess).map(|(a, b)| a - b).collect::<Vec<_>>());
            let a = abscissa(&q, p1).ok()?;
            (jump <= 0.05 * size).then_some((q, a))
        });
        let (q, a) = match step {
            Some((q, a)) if !(last.abscissa < 0.0 && a >= 0.0) || h <= h_min => (q, a),
            _ if h > h_min => {
                h = (h / 4.0).max(h_min);
                continue;
            }
            _ => {
                // The branch cannot be followed further: it turns back (a fold), or it has
                // shrunk into the flat state.
                let loss = if norm(&last.q) < 0.1 * size {
                    BuckledLoss::MergesWithFlat { p1: last.p1 }
                } else {
                    BuckledLoss::Fold {
                        p1: refine_fold(d, &last.q, last.p1, r_t)?.1,
                    }
                };
                return Ok(Some(BuckledBranch {
                    points,
                    loss: Some(loss),
                }));
            }
        };
        if norm(&q) < 1e-6 * size {
            // On the flat state: the branch left it where det K(p1) = 0, between the two points.
            let p1 = flat_singular_between(d, r_t, last.p1, p1)?;
            return Ok(Some(BuckledBranch {
                points,
                loss: Some(BuckledLoss::MergesWithFlat { p1 }),
            }));
        }
        if last.abscissa < 0.0 && a >= 0.0 {
            let loss = locate_loss(d, p2, r_t, &last, p1)?;
            points.push(BuckledPoint { p1, abscissa: a, q });
            return Ok(Some(BuckledBranch {
                points,
                loss: Some(loss),
            }));
        }
        points.push(BuckledPoint { p1, abscissa: a, q });
        h = (h * 1.5).min(h_max);
    }
    Ok(Some(BuckledBranch { points, loss: None }))
}

/// The fold of the static equations nearest `(q, p1)`: Newton's method on the extended system
/// `G(q, p1) = 0`, `det dG/dq (q, p1) = 0` (a regular fold is a simple root of it), with a
/// central-difference Jacobian; `(q, p1)` to 1e-13 relative in `p1`.
pub fn refine_fold(d: &PanelDynamics, q: &[f64], p1: f64, r_t: f64) -> Result<(Vec<f64>, f64)> {
    let n = d.modes();
    let system = |z: &[f64]| -> Result<Vec<f64>> {
        let (mut r, t) = d.static_residual(&z[..n], z[n], r_t)?;
        r.push(t.determinant());
        Ok(r)
    };
    let mut z: Vec<f64> = q.iter().copied().chain([p1]).collect();
    // The determinant's size sets its equation's scale (Newton is invariant to it, but the
    // stopping rule on the residual is not used: steps decide).
    for _ in 0..50 {
        let f = system(&z)?;
        let mut jacobian = DMatrix::zeros(n + 1, n + 1);
        for j in 0..=n {
            let h = 1e-6 * z[j].abs().max(1e-3);
            let (mut up, mut down) = (z.clone(), z.clone());
            up[j] += h;
            down[j] -= h;
            let (fu, fd) = (system(&up)?, system(&down)?);
            for i in 0..=n {
                jacobian[(i, j)] = (fu[i] - fd[i]) / (2.0 * h);
            }
        }
        let step = jacobian
            .lu()
            .solve(&DVector::from_vec(f))
            .ok_or_else(|| Error::Integration("the fold's extended system is singular".into()))?;
        for (x, s) in z.iter_mut().zip(step.iter()) {
            *x -= s;
        }
        if !z.iter().all(|v| v.is_finite()) {
            break;
        }
        if step[n].abs() <= 1e-13 * z[n].abs().max(1.0)
            && step.rows(0, n).norm() <= 1e-12 * norm(&z[..n]).max(1e-3)
        {
            return Ok((z[..n].to_vec(), z[n]));
        }
    }
    Err(Error::Integration(
        "Newton's method did not converge on the fold's extended system".into(),
    ))
}

/// The `p1` in `[lo, hi]` where `det K(p1)` (the flat panel's static tangent) vanishes, by
/// bisection (`hi` if it keeps one sign there).
fn flat_singular_between(d: &PanelDynamics, r_t: f64, lo: f64, hi: f64) -> Result<f64> {
    let zero = vec![0.0; d.modes()];
    let det = |p1: f64| -> Result<f64> { Ok(d.static_residual(&zero, p1, r_t)?.1.determinant()) };
    let (mut lo, mut hi) = (lo, hi);
    let (f_lo, f_hi) = (det(lo)?, det(hi)?);
    if f_lo.signum() == f_hi.signum() {
        return Ok(hi);
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if det(mid)?.signum() == f_lo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Bisects the stability loss between `stable` and the unstable point `(p1, q)`, then says how
/// it is lost.
fn locate_loss(
    d: &PanelDynamics,
    p2: f64,
    r_t: f64,
    stable: &BuckledPoint,
    p1: f64,
) -> Result<BuckledLoss> {
    let (mut lo, mut hi) = (stable.p1, p1);
    let mut q_lo = stable.q.clone();
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let qm = refine(d, &q_lo, mid, r_t)?;
        if spectral_abscissa(&d.jacobian_at(&qm, mid, p2, r_t)?) < 0.0 {
            lo = mid;
            q_lo = qm;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi.abs().max(1.0) {
            break;
        }
    }
    let p1 = 0.5 * (lo + hi);
    let q = refine(d, &q_lo, p1, r_t)?;
    let a: DMatrix<f64> = d.jacobian_at(&q, p1, p2, r_t)?;
    let crossing = a
        .complex_eigenvalues()
        .iter()
        .copied()
        .max_by(|x, y| x.re.total_cmp(&y.re))
        .ok_or_else(|| Error::Integration("no eigenvalues".into()))?;
    if crossing.im.abs() > 1e-6 * (1.0 + crossing.norm()) {
        let forms = d.forms_at(&q);
        let nf = HopfNormalForm::at(&a, &forms)?;
        // The abscissa changes sign across the bracket, so the pair crosses: only a vanishing
        // l1 makes the point degenerate.
        Ok(BuckledLoss::Hopf {
            p1,
            omega: nf.omega,
            l1: nf.l1,
            kind: HopfKind::of(&nf, 1.0),
        })
    } else {
        Ok(BuckledLoss::Fold { p1 })
    }
}
