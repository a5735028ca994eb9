//! The paper's closed forms, derived: the flutter pressure from `Delta_3 = 0` and the flutter
//! frequency from Theorem 3, for the 2-mode panel.

use hopf_derive::{
    characteristic_coefficients, hopf_conditions, hurwitz_minors, reduce, solve_for_square,
    SquareRule,
};
use hopf_poly::{Poly, RationalFunction};

use crate::error::Result;
use crate::model::PanelModel;

/// The 2-mode flutter point in closed form.
#[derive(Clone, Debug)]
pub struct TwoModeFlutter {
    /// `a0 .. a4`.
    pub coefficients: Vec<Poly>,
    /// `Delta_1 .. Delta_4`.
    pub minors: Vec<Poly>,
    /// `p1_cr^2` as a polynomial in `pi, p2, R_T` (from `Delta_3 = 0`, which is linear in `p1^2`).
    pub p1_cr_squared: Poly,
    /// `omega^2` at the flutter point (Theorem 3 reduced on `Delta_3 = 0`).
    pub omega_squared: Poly,
    /// `omega^2 = a4 Delta_1 / Delta_2` (Theorem 3; Liu's form for n = 4) before the reduction.
    pub omega_squared_theorem3: RationalFunction,
}

impl TwoModeFlutter {
    /// Derives the closed forms from the 2-mode model.
    pub fn derive() -> Result<TwoModeFlutter> {
        let model = PanelModel::new(2)?;
        let coefficients = characteristic_coefficients(&model.jacobian())?;
        let minors = hurwitz_minors(&coefficients)?;
        let p1_cr_squared = solve_for_square(&minors[2], "p1")?;
        let omega_squared_theorem3 = hopf_conditions(&coefficients, &minors)
            .and_then(|h| h.omega_squared)
            .ok_or(hopf_derive::Error::NotPolynomial {
                what: "omega^2 of the 2-mode panel".into(),
            })?;
        let rule = [SquareRule::new("p1", p1_cr_squared.clone())];
        let numerator = reduce(omega_squared_theorem3.numerator(), &rule)?;
        let omega_squared = numerator
            .div_exact(omega_squared_theorem3.denominator())
            .map_err(|_| hopf_derive::Error::NotPolynomial {
                what: "omega^2 on Delta_3 = 0".into(),
            })?;
        Ok(TwoModeFlutter {
            coefficients,
            minors,
            p1_cr_squared,
            omega_squared,
            omega_squared_theorem3,
        })
    }

    /// The rules that hold at the Hopf point: `p1^2 = p1_cr^2` and `w^2 = omega^2`.
    pub fn hopf_point_rules(&self) -> Vec<SquareRule> {
        vec![
            SquareRule::new("w", self.omega_squared.clone()),
            SquareRule::new("p1", self.p1_cr_squared.clone()),
        ]
    }
}
