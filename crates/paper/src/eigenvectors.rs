//! Left and right eigenvectors of the 2-mode Jacobian for the eigenvalue `i omega`, derived from
//! the adjugate of `A - i w I` (independently of the paper's Eq. 28-29), and `alpha'` from them.

use hopf_poly::{Poly, PolyMatrix, RationalFunction};

use hopf_derive::{real_and_imaginary, reduce, SquareRule};
use hopf_panel::{PanelModel, TwoModeFlutter};

use crate::error::{Error, Result};

/// Name of the imaginary unit in these formulas.
pub const UNIT: &str = "I";
/// Name of omega in these formulas.
pub const OMEGA: &str = "w";

/// Eigenvectors and the eigenvalue's derivative at the 2-mode Hopf point, as formulas in
/// `pi, p1, p2, R_T, w, I` valid under `rules` (`I^2 = -1`, `w^2 = omega^2`, `p1^2 = p1_cr^2`).
#[derive(Clone, Debug)]
pub struct HopfEigenvectors {
    /// Left eigenvector `W` (row), not normalised.
    pub left: Vec<Poly>,
    /// Right eigenvector `V` (column), not normalised.
    pub right: Vec<Poly>,
    /// `alpha'(p1_cr) = Re(W B V / (W V))`, `B = dA/dp1`.
    pub alpha_prime: RationalFunction,
    /// The rules under which these hold.
    pub rules: Vec<SquareRule>,
}

/// `I^2 = -1` followed by the Hopf-point rules.
pub fn hopf_rules(flutter: &TwoModeFlutter, like: &Poly) -> Vec<SquareRule> {
    let mut rules = vec![SquareRule::new(UNIT, -like.one())];
    rules.extend(flutter.hopf_point_rules());
    rules
}

impl HopfEigenvectors {
    /// Derives `W`, `V` and `alpha'` for the 2-mode panel.
    pub fn derive(flutter: &TwoModeFlutter) -> Result<HopfEigenvectors> {
        let model = PanelModel::new(2)?;
        let vars = model.vars().with_var(OMEGA).with_var(UNIT);
        let a = model.jacobian().with_vars(&vars)?;
        let i_w = &Poly::var_in(&vars, vars.index_of(UNIT).expect("I"))
            * &Poly::var_in(&vars, vars.index_of(OMEGA).expect("w"));
        let n = a.rows();
        let shifted = PolyMatrix::from_fn(n, &vars, |r, c| {
            if r == c {
                a.get(r, c) - &i_w
            } else {
                a.get(r, c).clone()
            }
        });
        let rules = hopf_rules(flutter, &i_w);
        let cofactor = |r: usize, c: usize| -> Result<Poly> {
            let d = shifted.minor_matrix(r, c).det_bareiss()?;
            let d = if (r + c).is_multiple_of(2) { d } else { -d };
            Ok(reduce(&d, &rules)?)
        };
        let cofactors: Vec<Vec<Poly>> = (0..n)
            .map(|r| (0..n).map(|c| cofactor(r, c)).collect::<Result<_>>())
            .collect::<Result<_>>()?;
        // Rows of the cofactor matrix are right null vectors, its columns left null vectors.
        let right = (0..n)
            .map(|k| cofactors[k].clone())
            .find(|v| v.iter().any(|x| !x.is_zero()))
            .ok_or(Error::DegenerateEigenvector)?;
        let left = (0..n)
            .map(|k| (0..n).map(|r| cofactors[r][k].clone()).collect::<Vec<_>>())
            .find(|v| v.iter().any(|x| !x.is_zero()))
            .ok_or(Error::DegenerateEigenvector)?;
        let b = model.jacobian_derivative_p1().with_vars(&vars)?;
        let wbv = bilinear(&left, &b, &right)?;
        let wv = dot(&left, &right)?;
        let lambda_prime = RationalFunction::new(reduce(&wbv, &rules)?, reduce(&wv, &rules)?)?;
        let (alpha_prime, _) = real_and_imaginary(&lambda_prime, UNIT, &rules)?;
        Ok(HopfEigenvectors {
            left,
            right,
            alpha_prime,
            rules,
        })
    }
}

/// `w . v`.
pub fn dot(w: &[Poly], v: &[Poly]) -> Result<Poly> {
    let mut acc = w[0].zero();
    for (x, y) in w.iter().zip(v) {
        acc = &acc + &x.checked_mul(y)?;
    }
    Ok(acc)
}

/// `w B v`.
pub fn bilinear(w: &[Poly], b: &PolyMatrix, v: &[Poly]) -> Result<Poly> {
    let mut acc = w[0].zero();
    for (r, wr) in w.iter().enumerate() {
        for (c, vc) in v.iter().enumerate() {
            let e = b.get(r, c);
            if !e.is_zero() {
                acc = &acc + &wr.checked_mul(e)?.checked_mul(vc)?;
            }
        }
    }
    Ok(acc)
}
