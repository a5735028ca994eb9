//! A model's formulas for code generation: the coefficients, the Hurwitz minors and Liu's
//! `omega^2` (numerator and denominator) of its cleared Jacobian, written over the variables
//! they use and compiled into one tape for `hopf_eval::compile::codegen`.

use hopf_eval::compile::{compile, Output, Tape, PI};
use hopf_poly::{Poly, VarMap};

use crate::error::Result;
use crate::model::{Model, PI_NAME};

/// The term budget of the analysis behind the formulas.
pub const FORMULAS_MAX_TERMS: f64 = 1e6;

/// Which formulas to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Formulas {
    /// The characteristic polynomial's coefficients `charpoly_a{k}`.
    Charpoly,
    /// The Hurwitz minors `hurwitz_delta{k}`.
    Hurwitz,
    /// Both, with Liu's `omega^2` as `hopf_omega_squared_numerator` and `_denominator`.
    All,
}

/// Liu's Hopf conditions as the formulas name them: `Delta_zero_minor = 0` with each of
/// `positive` above zero.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LiuConditions {
    /// `n - 1`: the index of the minor that vanishes.
    pub zero_minor: usize,
    /// The quantities that must be positive (`a3`, `Delta_1`, ...).
    pub positive: Vec<String>,
}

/// The formulas of a model and what a header says about them.
#[derive(Clone, Debug)]
pub struct ModelFormulas {
    /// The formulas, in order.
    pub outputs: Vec<Output>,
    /// The variables they use (parameters and root symbols, not `pi`), in the model's order.
    pub inputs: Vec<String>,
    /// Their compiled tape.
    pub tape: Tape,
    /// The common denominator cleared from the Jacobian, if any (the formulas are those of
    /// `D J`; same signs where `D > 0`).
    pub denominator: Option<Poly>,
    /// Liu's conditions, with [`Formulas::All`] when the model has them.
    pub liu: Option<LiuConditions>,
}

/// The formulas `which` of `model`, analysed within [`FORMULAS_MAX_TERMS`].
///
/// ```
/// use hopf_model::{model_formulas, Formulas, Model};
/// let model = Model::from_toml(r#"
/// [model]
/// states = ["x", "y"]
/// parameters = ["a", "b"]
/// [equations]
/// x = "a - (b + 1)*x + x^2*y"
/// y = "b*x - x^2*y"
/// [equilibrium]
/// x = "a"
/// y = "b/a"
/// "#).unwrap();
/// let f = model_formulas(&model, Formulas::Hurwitz).unwrap();
/// let names: Vec<&str> = f.outputs.iter().map(|o| o.name.as_str()).collect();
/// assert_eq!(names, ["hurwitz_delta1", "hurwitz_delta2"]);
/// assert_eq!(f.inputs, ["a", "b"]);
/// ```
pub fn model_formulas(model: &Model, which: Formulas) -> Result<ModelFormulas> {
    let analysis = model.analyse(FORMULAS_MAX_TERMS)?;
    let h = &analysis.hurwitz;
    let mut outputs: Vec<Output> = Vec::new();
    if matches!(which, Formulas::Charpoly | Formulas::All) {
        outputs.extend(
            h.coefficients
                .iter()
                .enumerate()
                .map(|(k, p)| Output::poly(&format!("charpoly_a{k}"), p.clone())),
        );
    }
    if matches!(which, Formulas::Hurwitz | Formulas::All) {
        outputs.extend(
            h.minors
                .iter()
                .enumerate()
                .map(|(k, p)| Output::poly(&format!("hurwitz_delta{}", k + 1), p.clone())),
        );
    }
    let mut liu = None;
    if let (Formulas::All, Some(c)) = (which, &h.hopf) {
        if let Some(w) = &c.omega_squared {
            outputs.push(Output::poly(
                "hopf_omega_squared_numerator",
                w.numerator().clone(),
            ));
            outputs.push(Output::poly(
                "hopf_omega_squared_denominator",
                w.denominator().clone(),
            ));
        }
        liu = Some(LiuConditions {
            zero_minor: h.coefficients.len() - 2,
            positive: c.positive.iter().map(|(l, _)| l.clone()).collect(),
        });
    }
    let inputs: Vec<String> = analysis
        .linearisation
        .cleared
        .vars()
        .names()
        .iter()
        .filter(|v| v.as_str() != PI_NAME)
        .filter(|v| outputs.iter().any(|o| o.poly.degree_in(v) > 0))
        .cloned()
        .collect();
    let input_refs: Vec<&str> = inputs.iter().map(String::as_str).collect();
    // Written over the variables they use (a reduced root symbol drops out).
    let used = VarMap::new(&[input_refs.clone(), vec![PI_NAME]].concat());
    for o in &mut outputs {
        o.poly = o.poly.with_vars(&used)?;
    }
    let tape = compile(&outputs, &input_refs, &[PI])?;
    Ok(ModelFormulas {
        outputs,
        inputs,
        tape,
        denominator: analysis.linearisation.cleared_denominator().cloned(),
        liu,
    })
}
