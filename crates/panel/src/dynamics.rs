//! The nonlinear N-mode panel in numbers: the flat Jacobian, the static stiffness and its
//! tangent at a deflected state, the Hopf normal form (`l1`, `alpha'`) at a flutter point of the
//! flat panel, and the forms `B`, `C` about any equilibrium.

use hopf_eval::{numeric_matrix, HopfNormalForm, Trilinear};
use hopf_poly::PolyMatrix;
use nalgebra::{Complex, DMatrix};

use crate::cubic::CubicForces;
use crate::error::Result;
use crate::model::{PanelModel, PanelPoint};

/// The panel's matrices and forces, ready for numbers at any `(p1, p2, R_T)`.
#[derive(Clone, Debug)]
pub struct PanelDynamics {
    modes: usize,
    jacobian: PolyMatrix,
    cubic: CubicForces,
}

/// The normal form of the flat panel at a flutter point.
#[derive(Clone, Debug)]
pub struct FlutterNormalForm {
    /// Kuznetsov's normal form (`l1`, `c1`, eigenvectors).
    pub normal_form: HopfNormalForm,
    /// `alpha' = d Re(lambda) / d p1` at fixed `p2`, `R_T` (central difference of the
    /// Jacobian, projected on the eigenvectors).
    pub alpha_prime: f64,
}

impl PanelDynamics {
    /// The dynamics of `model`.
    pub fn new(model: &PanelModel) -> Result<PanelDynamics> {
        Ok(PanelDynamics {
            modes: model.modes(),
            jacobian: model.jacobian(),
            cubic: CubicForces::new(model)?,
        })
    }

    /// The dynamics of the `modes`-mode panel model.
    pub fn of_modes(modes: usize) -> Result<PanelDynamics> {
        PanelDynamics::new(&PanelModel::new(modes)?)
    }

    /// The number of modes.
    pub fn modes(&self) -> usize {
        self.modes
    }

    /// The cubic forces.
    pub fn cubic(&self) -> &CubicForces {
        &self.cubic
    }

    /// The Jacobian of the flat panel, `[[0, I], [-K(p1), -p2 I]]`.
    pub fn flat_jacobian(&self, p1: f64, p2: f64, r_t: f64) -> Result<DMatrix<f64>> {
        Ok(numeric_matrix(
            &self.jacobian,
            &PanelPoint { p1, p2, r_t }.values(),
        )?)
    }

    /// The Jacobian at the static state `q` (velocities zero): the flat one with `-dF/dq`
    /// added to the stiffness rows.
    pub fn jacobian_at(&self, q: &[f64], p1: f64, p2: f64, r_t: f64) -> Result<DMatrix<f64>> {
        let mut a = self.flat_jacobian(p1, p2, r_t)?;
        let n = self.modes;
        let tangent = self.cubic.tangent(q);
        for i in 0..n {
            for j in 0..n {
                a[(n + i, j)] -= tangent[(i, j)];
            }
        }
        Ok(a)
    }

    /// The static residual `K(p1) q + F(q)` and its tangent `K + dF/dq`.
    pub fn static_residual(
        &self,
        q: &[f64],
        p1: f64,
        r_t: f64,
    ) -> Result<(Vec<f64>, DMatrix<f64>)> {
        let n = self.modes;
        let a = self.jacobian_at(q, p1, 0.0, r_t)?;
        // Rows n.. of the Jacobian at q are [-(K + dF/dq), 0]; the residual uses K q + F(q).
        let flat = self.flat_jacobian(p1, 0.0, r_t)?;
        let mut f = vec![0.0; n];
        self.cubic.evaluate(q, &mut f);
        let residual = (0..n)
            .map(|i| f[i] - (0..n).map(|j| flat[(n + i, j)] * q[j]).sum::<f64>())
            .collect();
        let tangent = DMatrix::from_fn(n, n, |i, j| -a[(n + i, j)]);
        Ok((residual, tangent))
    }

    /// The normal form of the flat panel at its flutter point `p1_cr`.
    pub fn flutter_normal_form(&self, p1_cr: f64, p2: f64, r_t: f64) -> Result<FlutterNormalForm> {
        let a = self.flat_jacobian(p1_cr, p2, r_t)?;
        let normal_form = HopfNormalForm::at(&a, &self.cubic)?;
        let h = 1e-6 * p1_cr.abs().max(1.0);
        let da = (self.flat_jacobian(p1_cr + h, p2, r_t)?
            - self.flat_jacobian(p1_cr - h, p2, r_t)?)
            / (2.0 * h);
        let alpha_prime = project(&normal_form, &da);
        Ok(FlutterNormalForm {
            normal_form,
            alpha_prime,
        })
    }

    /// The forms `B`, `C` about the static state `q`.
    pub fn forms_at<'a>(&'a self, q: &[f64]) -> DeflectedForms<'a> {
        let n = self.modes;
        let mut state = vec![Complex::new(0.0, 0.0); 2 * n];
        for (s, &v) in state.iter_mut().zip(q) {
            *s = Complex::new(v, 0.0);
        }
        DeflectedForms {
            cubic: &self.cubic,
            state,
        }
    }
}

/// `Re <p, M q>` for the normal form's eigenvectors (`left` is `p^*`).
pub fn project(nf: &HopfNormalForm, m: &DMatrix<f64>) -> f64 {
    let m = m.map(|v| Complex::new(v, 0.0));
    (nf.left.transpose() * (m * &nf.right))[(0, 0)].re
}

/// The quadratic and cubic forms of the panel about a deflected state `x*`: the vector field's
/// nonlinear part is `-F(q)`, a cubic, so `B(x, y) = C(x*, x, y)` and `C` is unchanged.
pub struct DeflectedForms<'a> {
    cubic: &'a CubicForces,
    state: Vec<Complex<f64>>,
}

impl Trilinear for DeflectedForms<'_> {
    fn bilinear(&self, x: &[Complex<f64>], y: &[Complex<f64>]) -> Option<Vec<Complex<f64>>> {
        Some(self.cubic.trilinear(&self.state, x, y))
    }

    fn trilinear(
        &self,
        x: &[Complex<f64>],
        y: &[Complex<f64>],
        z: &[Complex<f64>],
    ) -> Vec<Complex<f64>> {
        self.cubic.trilinear(x, y, z)
    }
}
