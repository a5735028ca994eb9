//! The N-mode Galerkin model of the heated panel (Eq. 4 with `phi_i = sin(i pi x)`): mass,
//! damping, stiffness and cubic terms from exact mode integrals, and the state-space Jacobian.

use hopf_poly::{BigRational, Poly, PolyMatrix, VarMap};
use num_traits::Zero;

use crate::error::{Error, Result};
use crate::trig::{integral_of_product, ModeDerivative};

/// Names of the model's parameters, in the variable order of its Jacobian.
pub const PANEL_PARAMETERS: [&str; 4] = ["pi", "p1", "p2", "R_T"];

/// The largest number of Galerkin modes (the same for every command and method).
pub const MAX_MODES: usize = 8;

/// The most modes the exact model and its derivation (`hopf derive`) take: the numeric solvers
/// stop at [`MAX_MODES`].
pub const MAX_MODEL_MODES: usize = 10;

/// The point `(p1, p2, R_T)` in the panel's dimensionless parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PanelPoint {
    /// Aerodynamic stiffness p1.
    pub p1: f64,
    /// Aerodynamic damping p2.
    pub p2: f64,
    /// Thermal parameter R_T.
    pub r_t: f64,
}

impl PanelPoint {
    /// The named values of the model's variables at this point, `pi` included.
    pub fn values(&self) -> [(&'static str, f64); 4] {
        [
            ("pi", std::f64::consts::PI),
            ("p1", self.p1),
            ("p2", self.p2),
            ("R_T", self.r_t),
        ]
    }
}

/// The Galerkin-reduced panel `q'' + p2 q' + K q + F(q) = 0` (rows normalised by the modal mass).
///
/// **Invariant:** every matrix entry and force comes from an exact mode integral; for `N = 2`
/// they equal the paper's Eq. 9.
#[derive(Clone, Debug)]
pub struct PanelModel {
    modes: usize,
    vars: VarMap,
    stiffness: PolyMatrix,
    damping: PolyMatrix,
    /// `1 / m_i`, the modal masses' inverses.
    inverse_mass: Vec<BigRational>,
    /// The cubic forces, computed on first use (the linear analysis never needs them).
    cubic: std::sync::OnceLock<Vec<Poly>>,
}

/// Variable map of the cubic forces: `pi, q1 .. qN`.
fn force_vars(n: usize) -> VarMap {
    let mut names = vec!["pi".to_string()];
    names.extend((1..=n).map(|i| format!("q{i}")));
    VarMap::new(&names)
}

impl PanelModel {
    /// The model with `1 <= modes <= MAX_MODEL_MODES` Galerkin modes.
    pub fn new(modes: usize) -> Result<PanelModel> {
        if !(1..=MAX_MODEL_MODES).contains(&modes) {
            return Err(Error::Modes {
                modes,
                max: MAX_MODEL_MODES,
            });
        }
        let vars = VarMap::new(&PANEL_PARAMETERS);
        let var = |name: &str| Poly::var_in(&vars, vars.index_of(name).expect("parameter"));
        let (p1, p2, r_t) = (var("p1"), var("p2"), var("R_T"));
        let integral = |a: (usize, u32), b: (usize, u32)| {
            integral_of_product(
                &[
                    ModeDerivative::new(a.0 as u32, a.1),
                    ModeDerivative::new(b.0 as u32, b.1),
                ],
                &vars,
            )
        };
        // Row i is the projection on phi_i; column j the contribution of q_j.
        let mut mass = Vec::with_capacity(modes);
        let mut stiffness = Vec::with_capacity(modes * modes);
        let mut damping = Vec::with_capacity(modes * modes);
        for i in 1..=modes {
            let m_ii = integral((i, 0), (i, 0))?;
            let inverse_mass = m_ii
                .constant_value()
                .filter(|c| !c.is_zero())
                .ok_or_else(|| Error::NotPolynomialInPi("modal mass is not a constant".into()))?
                .recip();
            mass.push(inverse_mass.clone());
            for j in 1..=modes {
                if i != j && !integral((j, 0), (i, 0))?.is_zero() {
                    return Err(Error::NotPolynomialInPi("modes are not orthogonal".into()));
                }
                let bending = integral((j, 4), (i, 0))?;
                let membrane = &r_t * &integral((j, 2), (i, 0))?;
                let aerodynamic = &p1 * &integral((j, 1), (i, 0))?;
                let k = &(&bending + &membrane) + &aerodynamic;
                stiffness.push(k.scale(&inverse_mass));
                damping.push((&p2 * &integral((j, 0), (i, 0))?).scale(&inverse_mass));
            }
        }
        let square = |entries: Vec<Poly>| {
            PolyMatrix::from_fn(modes, &vars, |r, c| entries[r * modes + c].clone())
        };
        Ok(PanelModel {
            modes,
            stiffness: square(stiffness),
            damping: square(damping),
            inverse_mass: mass,
            cubic: std::sync::OnceLock::new(),
            vars,
        })
    }

    /// Number of Galerkin modes N.
    pub fn modes(&self) -> usize {
        self.modes
    }

    /// The parameters `pi, p1, p2, R_T`.
    pub fn vars(&self) -> &VarMap {
        &self.vars
    }

    /// `K`: bending `(i pi)^4`, membrane `-R_T (i pi)^2` and aerodynamic coupling in `p1`.
    pub fn stiffness(&self) -> &PolyMatrix {
        &self.stiffness
    }

    /// `p2` times the modal damping matrix (the identity).
    pub fn damping(&self) -> &PolyMatrix {
        &self.damping
    }

    /// The cubic forces `F_i(q)` over the variables `pi, q1 .. qN` (computed on first use).
    pub fn cubic_forces(&self) -> &[Poly] {
        self.cubic.get_or_init(|| {
            cubic_forces(self.modes, &self.inverse_mass)
                .expect("the cubic mode integrals are polynomial in pi (checked by the N = 2 test)")
        })
    }

    /// The `2N x 2N` Jacobian at the flat equilibrium: `[[0, I], [-K, -p2 I]]`.
    pub fn jacobian(&self) -> PolyMatrix {
        let n = self.modes;
        let zero = Poly::zero_in(&self.vars);
        let one = zero.integer(1);
        PolyMatrix::from_fn(2 * n, &self.vars, |r, c| match (r < n, c < n) {
            (true, true) => zero.clone(),
            (true, false) => {
                if c - n == r {
                    one.clone()
                } else {
                    zero.clone()
                }
            }
            (false, true) => -self.stiffness.get(r - n, c),
            (false, false) => -self.damping.get(r - n, c - n),
        })
    }

    /// `dA/dp1`, the matrix `B` of Theorem 4 (constant).
    pub fn jacobian_derivative_p1(&self) -> PolyMatrix {
        self.jacobian().map(|p| p.derivative_by("p1"))
    }
}

/// `F_i = -6 (int (w')^2) (int w'' phi_i) / m_i`, expanded over `q1 .. qN`:
/// `F_i = sum_{j,k,l} -6 q_j q_k q_l (int phi_j' phi_k') (int phi_l'' phi_i) / m_i`.
fn cubic_forces(modes: usize, inverse_mass: &[BigRational]) -> Result<Vec<Poly>> {
    let vars = force_vars(modes);
    let q = |j: usize| Poly::var_in(&vars, j);
    let d = |i: usize, k: u32| ModeDerivative::new(i as u32, k);
    let mut slope_energy = Poly::zero_in(&vars);
    for j in 1..=modes {
        for k in 1..=modes {
            let integral = integral_of_product(&[d(j, 1), d(k, 1)], &vars)?;
            slope_energy = &slope_energy + &(&(&q(j) * &q(k)) * &integral);
        }
    }
    (1..=modes)
        .map(|i| {
            let mut curvature = Poly::zero_in(&vars);
            for l in 1..=modes {
                let integral = integral_of_product(&[d(l, 2), d(i, 0)], &vars)?;
                curvature = &curvature + &(&q(l) * &integral);
            }
            Ok((&slope_energy * &curvature)
                .scale(&(inverse_mass[i - 1].clone() * BigRational::from_integer((-6).into()))))
        })
        .collect()
}
