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
        Ok(CubicForces { terms })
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
