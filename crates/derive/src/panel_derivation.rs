//! The exact characteristic polynomial and Hurwitz minors of the N-mode panel, by the simple
//! Bareiss route (the oracle) or the fast route: pi removed by weighted homogeneity, minors by
//! multi-modular evaluation-interpolation, pi restored from the weights. Each stage is timed.

use std::time::{Duration, Instant};

use hopf_poly::{Poly, VarMap};

use crate::charpoly::characteristic_coefficients;
use crate::error::{Error, Result};
use crate::hurwitz::hurwitz_minors;
use crate::modular_minors::hurwitz_minors_modular;
use crate::panel::{PanelModel, PANEL_PARAMETERS};

/// How the minors are derived.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Algorithm {
    /// Berkowitz and one fraction-free Bareiss pass over Q[pi, p1, p2, R_T].
    Bareiss,
    /// Weighted homogeneity (pi = 1), then multi-modular evaluation-interpolation.
    Modular,
}

/// The derived polynomials with the time each stage took.
#[derive(Clone, Debug)]
pub struct PanelDerivation {
    /// `a0 .. a_2N`.
    pub coefficients: Vec<Poly>,
    /// `Delta_1 .. Delta_2N`.
    pub minors: Vec<Poly>,
    /// `(stage, wall time)` in order.
    pub stages: Vec<(String, Duration)>,
}

/// Weights under which every entry of the panel Jacobian, times lambda, is homogeneous:
/// pi 1, p1 4, p2 2, R_T 2 (lambda 2). Then `a_k` has weight `2k` and `Delta_m` weight `m(m+1)`.
fn weight(name: &str) -> u32 {
    match name {
        "pi" => 1,
        "p1" => 4,
        _ => 2,
    }
}

/// `p` over `p1, p2, R_T` (pi = 1) lifted to the homogeneous polynomial of weight `total` over
/// `pi, p1, p2, R_T`.
fn restore_pi(p: &Poly, total: u32, vars: &VarMap) -> Result<Poly> {
    let names = p.vars().names();
    let terms = p
        .terms()
        .map(|(c, e)| {
            let used: u32 = names
                .iter()
                .zip(e)
                .filter(|(n, _)| n.as_str() != "pi")
                .map(|(n, &k)| weight(n) * u32::from(k))
                .sum();
            let pi = total
                .checked_sub(used)
                .ok_or_else(|| Error::Unsolvable("a term is heavier than its weight".into()))?;
            let mut full = vec![0u16; vars.len()];
            full[0] = u16::try_from(pi).map_err(|_| hopf_poly::Error::ExponentOverflow {
                variable: "pi".into(),
                exponent: u64::from(pi),
            })?;
            for (n, &k) in names.iter().zip(e).filter(|(n, _)| n.as_str() != "pi") {
                full[vars.index_of(n).expect("a panel parameter")] = k;
            }
            Ok((c.clone(), full))
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Poly::from_terms(vars, terms))
}

/// Derives the panel's characteristic polynomial and Hurwitz minors.
pub fn derive_panel(modes: usize, algorithm: Algorithm) -> Result<PanelDerivation> {
    let mut stages = Vec::new();
    let mut clock = Instant::now();
    let mut lap = |stages: &mut Vec<(String, Duration)>, name: &str| {
        stages.push((name.to_string(), clock.elapsed()));
        clock = Instant::now();
    };
    let model = PanelModel::new(modes)?;
    let jacobian = model.jacobian();
    lap(&mut stages, "model: mode integrals and Jacobian");
    if algorithm == Algorithm::Bareiss {
        let coefficients = characteristic_coefficients(&jacobian)?;
        lap(&mut stages, "characteristic polynomial (Berkowitz)");
        let minors = hurwitz_minors(&coefficients)?;
        lap(&mut stages, "Hurwitz minors (fraction-free Bareiss)");
        return Ok(PanelDerivation {
            coefficients,
            minors,
            stages,
        });
    }
    let one = Poly::parse("1").expect("constant");
    let dehomogenised =
        jacobian.map(|p| p.substitute_by("pi", &one).expect("a constant substitutes"));
    let light = characteristic_coefficients(&dehomogenised)?;
    lap(&mut stages, "characteristic polynomial (Berkowitz, pi = 1)");
    let light_minors = hurwitz_minors_modular(&light)?.ok_or_else(|| {
        Error::Unsolvable(format!(
            "the evaluation grid for {modes} modes is too large"
        ))
    })?;
    lap(
        &mut stages,
        "Hurwitz minors (multi-modular evaluation-interpolation, pi = 1)",
    );
    let vars = VarMap::new(&PANEL_PARAMETERS);
    let coefficients = light
        .iter()
        .enumerate()
        .map(|(k, a)| restore_pi(a, 2 * k as u32, &vars))
        .collect::<Result<Vec<_>>>()?;
    let minors = light_minors
        .iter()
        .enumerate()
        .map(|(m, d)| restore_pi(d, ((m + 1) * (m + 2)) as u32, &vars))
        .collect::<Result<Vec<_>>>()?;
    lap(&mut stages, "restore pi from the weights");
    Ok(PanelDerivation {
        coefficients,
        minors,
        stages,
    })
}
