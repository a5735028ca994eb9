//! The panel's cubic forces in floating point: evaluation for time integration and the
//! symmetric trilinear form `C(x, y, z)` for the Lyapunov coefficient.

use hopf_eval::Trilinear;

use crate::model::PanelModel;
use nalgebra::Complex;

use crate::error::Result;

/// `F_i(q) = sum_m c_m q_a q_b q_c` for every mode `i`, with `pi` evaluated.
#[derive(Clone, Debug)]
pub struct CubicForces {
    terms: Vec<Vec<(f64, [usize; 3])>>,
    /// The same forces as `F_i = scale_i q_i sum_j weight_j q_j^2`, where the terms factor so
    /// (the membrane force of the panel: `3 pi^4 i^2 q_i sum_j j^2 q_j^2`): `O(N)` a call,
    /// not `O(N^2)`, in the equations of motion.
    tension: Option<Tension>,
}

/// Cubic forces of the form `F_i = scale_i q_i sum_j weight_j q_j^2` (one tension for all
/// modes).
#[derive(Clone, Debug, PartialEq)]
struct Tension {
    scale: Vec<f64>,
    weight: Vec<f64>,
}

impl Tension {
    /// The factored form of `terms`, if every term of `F_i` is `c q_i q_j^2` with
    /// `c = scale_i weight_j` to rounding.
    fn of(terms: &[Vec<(f64, [usize; 3])>]) -> Option<Tension> {
        let n = terms.len();
        // c[i][j]: the coefficient of q_i q_j^2 in F_i.
        let mut c = vec![vec![0.0; n]; n];
        for (i, list) in terms.iter().enumerate() {
            for (coefficient, index) in list {
                let mut sorted = *index;
                sorted.sort_unstable();
                let j = match sorted {
                    [a, b, d] if a == i && b == d => b,
                    [a, b, d] if d == i && a == b => a,
                    _ => return None,
                };
                c[i][j] += coefficient;
            }
        }
        let pivot = c[0][0];
        if pivot == 0.0 {
            return None;
        }
        let weight: Vec<f64> = c[0].iter().map(|v| v / pivot).collect();
        let scale: Vec<f64> = c.iter().map(|row| row[0]).collect();
        let factors = (0..n).all(|i| {
            (0..n).all(|j| {
                let product = scale[i] * weight[j];
                (c[i][j] - product).abs() <= 1e-13 * c[i][j].abs().max(product.abs())
            })
        });
        factors.then_some(Tension { scale, weight })
    }

    /// `sum_j weight_j q_j^2`.
    fn tension(&self, q: &[f64]) -> f64 {
        self.weight.iter().zip(q).map(|(w, v)| w * v * v).sum()
    }
}

impl CubicForces {
    /// The forces of `model` (variables `pi, q1 .. qN`).
    pub fn new(model: &PanelModel) -> Result<CubicForces> {
        let pi = std::f64::consts::PI;
        let mut terms = Vec::with_capacity(model.modes());
        for force in model.cubic_forces() {
            let mut list = Vec::with_capacity(force.nterms());
            for (c, e) in force.terms() {
                let mut index = [0usize; 3];
                let mut k = 0;
                for (v, &power) in e.iter().enumerate().skip(1) {
                    for _ in 0..power {
                        index[k] = v - 1;
                        k += 1;
                    }
                }
                debug_assert_eq!(k, 3, "the forces are homogeneous cubics");
                list.push((
                    hopf_poly::rational_to_f64(c) * pi.powi(i32::from(e[0])),
                    index,
                ));
            }
            terms.push(list);
        }
        Ok(CubicForces {
            tension: Tension::of(&terms),
            terms,
        })
    }

    /// `(scale, weight)` of the factored form `F_i = scale_i q_i sum_j weight_j q_j^2`, where
    /// the forces take it.
    pub(crate) fn tension_factors(&self) -> Option<(&[f64], &[f64])> {
        self.tension
            .as_ref()
            .map(|t| (t.scale.as_slice(), t.weight.as_slice()))
    }

    /// Number of modes.
    pub fn modes(&self) -> usize {
        self.terms.len()
    }

    /// The tangent `dF/dq` at `q` (N x N).
    pub fn tangent(&self, q: &[f64]) -> nalgebra::DMatrix<f64> {
        let n = self.modes();
        let mut t = nalgebra::DMatrix::zeros(n, n);
        for (i, list) in self.terms.iter().enumerate() {
            for (c, [a, b, d]) in list {
                t[(i, *a)] += c * q[*b] * q[*d];
                t[(i, *b)] += c * q[*a] * q[*d];
                t[(i, *d)] += c * q[*a] * q[*b];
            }
        }
        t
    }

    /// `F(q)` into `out`.
    pub fn evaluate(&self, q: &[f64], out: &mut [f64]) {
        for (o, f) in out.iter_mut().zip(self.forces(q)) {
            *o = f;
        }
    }

    /// `out -= F(q)`, without a buffer (the right-hand side of the equations of motion).
    pub fn subtract(&self, q: &[f64], out: &mut [f64]) {
        if let Some(t) = &self.tension {
            let s = t.tension(q);
            for ((o, c), v) in out.iter_mut().zip(&t.scale).zip(q) {
                *o -= c * v * s;
            }
            return;
        }
        for (o, f) in out.iter_mut().zip(self.forces(q)) {
            *o -= f;
        }
    }

    /// `F_i(q)` for each mode, in order.
    fn forces<'a>(&'a self, q: &'a [f64]) -> impl Iterator<Item = f64> + 'a {
        self.terms.iter().map(move |list| {
            list.iter()
                .map(|(c, [a, b, d])| c * q[*a] * q[*b] * q[*d])
                .sum()
        })
    }
}

impl Trilinear for CubicForces {
    /// The symmetric trilinear form of the vector field's cubic part, `C(x, y, z)` in state space
    /// (`x = (q, q')`): zero in the first N rows, `-sum_perm c x_a y_b z_c` in the last N.
    fn trilinear(
        &self,
        x: &[Complex<f64>],
        y: &[Complex<f64>],
        z: &[Complex<f64>],
    ) -> Vec<Complex<f64>> {
        let n = self.modes();
        let mut out = vec![Complex::new(0.0, 0.0); 2 * n];
        const PERMUTATIONS: [[usize; 3]; 6] = [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ];
        for (i, list) in self.terms.iter().enumerate() {
            let mut acc = Complex::new(0.0, 0.0);
            for (c, index) in list {
                for p in PERMUTATIONS {
                    acc += x[index[p[0]]] * y[index[p[1]]] * z[index[p[2]]] * *c;
                }
            }
            out[n + i] = -acc;
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The panel's forces factor (`3 pi^4 i^2 q_i sum_j j^2 q_j^2`, docs/conventions.md), and
    /// the factored form gives the terms' values.
    #[test]
    fn the_factored_forces_match_the_terms() {
        let forces = CubicForces::new(&PanelModel::new(3).unwrap()).unwrap();
        let pi4 = std::f64::consts::PI.powi(4);
        let tension = forces.tension.clone().expect("the panel's forces factor");
        assert!((tension.scale[2] - 27.0 * pi4).abs() < 1e-9 && tension.weight[1] == 4.0);
        let terms_only = CubicForces {
            tension: None,
            ..forces.clone()
        };
        let q = [0.3, -0.2, 0.1];
        let subtracted = |f: &CubicForces| {
            let mut out = [1.0; 3];
            f.subtract(&q, &mut out);
            out
        };
        let (factored, terms) = (subtracted(&forces), subtracted(&terms_only));
        for i in 0..3 {
            assert!(
                (factored[i] - terms[i]).abs() < 1e-12 * terms[i].abs(),
                "mode {i}"
            );
        }
    }
}
