//! `hopf.hurwitz`: what `hopf hurwitz FILE` does (`PolyMatrix::parse_text`, then
//! `hopf_derive::derive_within`, then `hopf_report::hurwitz::matrix_report`), with the
//! polynomials handed back as terms for SymPy and python-flint (the report rendered on request).

use hopf_derive::{
    characteristic_coefficients, derive_within, Algorithm, Homogeneity, HurwitzAnalysis, LAMBDA,
    MAX_MATRIX_SIZE,
};
use hopf_poly::{Error as PolyError, Poly, PolyMatrix};
use hopf_report::hurwitz::matrix_report;
use hopf_report::SymbolicFormat;
use num_bigint::BigInt;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::boundary::{guarded, input_error, of_kind};
use crate::long_call::run_long;
use crate::rendering::{Rendering, Report};

/// A polynomial's terms: `(numerator, denominator, exponents)` per term, exponents in the
/// order of the analysis's variables.
pub type Terms = Vec<(Integer, Integer, Vec<u16>)>;

/// An integer as Python receives it: a machine integer where it fits (converted without
/// going through bytes), else a big one.
#[derive(IntoPyObject)]
pub enum Integer {
    /// Fits in 64 bits.
    Small(i64),
    /// Does not.
    Big(BigInt),
}

impl From<&BigInt> for Integer {
    fn from(n: &BigInt) -> Integer {
        i64::try_from(n).map_or_else(|_| Integer::Big(n.clone()), Integer::Small)
    }
}

/// The terms of `p`.
pub fn terms(p: &Poly) -> Terms {
    p.terms()
        .map(|(c, e)| (c.numer().into(), c.denom().into(), e.to_vec()))
        .collect()
}

/// The algorithm named `name` (`auto`, `modular`, `bareiss`), as the CLI's `--algorithm`.
pub fn algorithm(name: &str) -> PyResult<Algorithm> {
    match name {
        "auto" => Ok(Algorithm::Auto),
        "modular" => Ok(Algorithm::Modular),
        "bareiss" => Ok(Algorithm::Bareiss),
        other => Err(input_error(format!(
            "algorithm = {other:?} is not allowed: use \"auto\", \"modular\" or \"bareiss\""
        ))),
    }
}

/// The matrix in `text` (one row per line, entries separated by commas), read as the CLI reads
/// a matrix file named `name`.
fn read_matrix(text: &str, name: &str) -> PyResult<PolyMatrix> {
    let matrix = PolyMatrix::parse_text(text, &[LAMBDA]).map_err(|e| match e {
        PolyError::Parse { .. } => input_error(format!("{name}:{e}")),
        PolyError::EmptyMatrix => input_error(format!(
            "{name}: no matrix rows found (every line is blank or a comment); write one row per line, entries separated by commas"
        )),
        other => input_error(format!("{name}: {other}")),
    })?;
    let n = matrix.rows();
    if n > MAX_MATRIX_SIZE {
        return Err(input_error(format!(
            "{name}: a {n}x{} matrix is larger than the {MAX_MATRIX_SIZE}x{MAX_MATRIX_SIZE} hopf hurwitz takes",
            matrix.cols()
        )));
    }
    Ok(matrix)
}

/// The analysis of `report` as a dict of terms, with its text and LaTeX behind a
/// [`Rendering`] (made only when Python asks).
pub fn analysis_dict<'py>(
    py: Python<'py>,
    report: impl Report + 'static,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let analysis = report.hurwitz();
    let polys = |ps: &[Poly]| -> Vec<Terms> { ps.iter().map(terms).collect() };
    d.set_item("variables", report.variables())?;
    d.set_item("charpoly", polys(&analysis.coefficients))?;
    d.set_item("minors", polys(&analysis.minors))?;
    d.set_item("route", analysis.route.name())?;
    if let Some(h) = &analysis.hopf {
        let positive: Vec<(String, Terms)> = h
            .positive
            .iter()
            .map(|(label, p)| (label.clone(), terms(p)))
            .collect();
        let omega = h
            .omega_squared
            .as_ref()
            .map(|w| (terms(w.numerator()), terms(w.denominator())));
        let hopf = PyTuple::new(
            py,
            [
                terms(&h.zero).into_pyobject(py)?.into_any(),
                positive.into_pyobject(py)?.into_any(),
                omega.into_pyobject(py)?.into_any(),
            ],
        )?;
        d.set_item("hopf", hopf)?;
    }
    d.set_item("rendering", Rendering::new(report))?;
    Ok(d)
}

/// A matrix's analysis and what `hopf hurwitz FILE` names it and its variables.
struct MatrixReport {
    analysis: HurwitzAnalysis,
    variables: Vec<String>,
    name: String,
}

impl Report for MatrixReport {
    fn hurwitz(&self) -> &HurwitzAnalysis {
        &self.analysis
    }

    fn variables(&self) -> Vec<String> {
        self.variables.clone()
    }

    fn text(&self) -> String {
        matrix_report(
            &self.analysis,
            &self.variables,
            &self.name,
            SymbolicFormat::Text,
        )
    }
}

/// A weighted-homogeneity rule: the variable set to 1, every variable's weight, lambda's.
pub type Weights = (String, Vec<(String, u32)>, u32);

/// `hopf hurwitz`: the matrix text `text` (named `name` in messages) analysed by `algorithm`
/// within `max_terms` terms per coefficient or minor; with `homogeneity`, the derivation of
/// `hopf_derive::derive_within` under that `Homogeneity` (as `hopf derive` runs the panel's).
#[pyfunction]
#[pyo3(signature = (text, name, algorithm_name = "auto", max_terms = 1e6, homogeneity = None))]
pub fn hurwitz_text<'py>(
    py: Python<'py>,
    text: String,
    name: String,
    algorithm_name: &str,
    max_terms: f64,
    homogeneity: Option<Weights>,
) -> PyResult<Bound<'py, PyDict>> {
    let algorithm = algorithm(algorithm_name)?;
    let homogeneity = homogeneity.map(|(eliminated, weights, lambda)| {
        let weights: Vec<(&str, u32)> = weights.iter().map(|(n, w)| (n.as_str(), *w)).collect();
        Homogeneity::new(&eliminated, &weights, lambda)
    });
    let report = run_long(py, 0, None, move |_| {
        guarded(|| {
            let matrix = read_matrix(&text, &name)?;
            let derivation = derive_within(&matrix, algorithm, homogeneity.as_ref(), max_terms)
                .map_err(|e| budgeted(&name, &e))?;
            if homogeneity.is_some() {
                check_homogeneous(&matrix, &derivation.coefficients, &name)?;
            }
            Ok(MatrixReport {
                analysis: HurwitzAnalysis::from(derivation),
                variables: matrix.vars().names().to_vec(),
                name,
            })
        })
    })?;
    analysis_dict(py, report)
}

/// Refuses a derivation under weights that `lambda I - A` is not homogeneous under: then the
/// restored coefficients differ from the matrix's own (Berkowitz, cheap). Where they agree, the
/// coefficients are homogeneous, and so is every Hurwitz minor (a polynomial in them whose
/// terms all have the minor's weight), so every restored minor is exact.
fn check_homogeneous(matrix: &PolyMatrix, restored: &[Poly], name: &str) -> PyResult<()> {
    let direct = characteristic_coefficients(matrix).map_err(|e| budgeted(name, &e))?;
    if direct.as_slice() == restored {
        return Ok(());
    }
    Err(input_error(format!(
        "{name}: lambda*I - A is not homogeneous under the weights given (its characteristic polynomial's coefficients are not), so the homogeneity cannot be used; leave it out"
    )))
}

/// A derivation's error as the CLI words it for `name`; a passed term budget says how to try
/// anyway.
pub fn budgeted(name: &str, e: &hopf_derive::Error) -> PyErr {
    if matches!(e, hopf_derive::Error::TooLarge { .. }) {
        of_kind(
            e.kind(),
            format!("{name}: {e}; raise max_terms to try it anyway"),
        )
    } else {
        of_kind(e.kind(), format!("{name}: {e}"))
    }
}
