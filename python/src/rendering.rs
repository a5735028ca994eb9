//! The text report and LaTeX of an exact analysis, rendered only when Python asks for them
//! (`str()` or a notebook's display): at 10x10 rendering costs more than the derivation.

use std::sync::Arc;

use hopf_derive::HurwitzAnalysis;
use hopf_poly::Poly;
use pyo3::prelude::*;

use crate::boundary::guarded;

/// What an analysis's report is made from: its coefficients and minors, and the text that the
/// matching CLI command prints.
pub trait Report: Send + Sync {
    /// The coefficients, minors and Liu's conditions.
    fn hurwitz(&self) -> &HurwitzAnalysis;
    /// The variables, in the order of the terms' exponents.
    fn variables(&self) -> Vec<String>;
    /// The CLI's text report.
    fn text(&self) -> String;
}

/// The LaTeX of `a0 .. an`, of `Delta_1 .. Delta_n` and of `omega^2`'s numerator and
/// denominator.
pub type Latex = (Vec<String>, Vec<String>, Option<(String, String)>);

/// An analysis's report and LaTeX, rendered on request (without the GIL; a panic is the
/// package's `NoResultError`, as everywhere).
#[pyclass(module = "hopf._native", frozen)]
pub struct Rendering {
    report: Arc<dyn Report>,
}

impl Rendering {
    /// The renderer of `report`.
    pub fn new(report: impl Report + 'static) -> Rendering {
        Rendering {
            report: Arc::new(report),
        }
    }
}

#[pymethods]
impl Rendering {
    /// The CLI's text report.
    fn text(&self, py: Python<'_>) -> PyResult<String> {
        let report = Arc::clone(&self.report);
        py.detach(move || guarded(|| Ok(report.text())))
    }

    /// The LaTeX of the coefficients, the minors and `omega^2`.
    fn latex(&self, py: Python<'_>) -> PyResult<Latex> {
        let report = Arc::clone(&self.report);
        py.detach(move || guarded(|| Ok(latex_of(report.hurwitz()))))
    }
}

fn latex_of(analysis: &HurwitzAnalysis) -> Latex {
    let latex = |ps: &[Poly]| -> Vec<String> { ps.iter().map(Poly::to_latex).collect() };
    let omega = analysis
        .hopf
        .as_ref()
        .and_then(|h| h.omega_squared.as_ref())
        .map(|w| (w.numerator().to_latex(), w.denominator().to_latex()));
    (
        latex(&analysis.coefficients),
        latex(&analysis.minors),
        omega,
    )
}
