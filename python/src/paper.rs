//! `hopf.paper.report`: `hopf paper --format json`, i.e. `hopf_paper::reproduce` rendered by
//! `hopf_report::paper::json`.

use hopf_paper::{reproduce, Error};
use pyo3::prelude::*;

use crate::boundary::{guarded, no_result, of_kind};
use crate::long_call::run_long;

/// The JSON report of every check of the paper.
#[pyfunction]
pub fn paper_report(py: Python<'_>) -> PyResult<String> {
    run_long(py, 0, None, |_| {
        guarded(|| {
            let report = reproduce().map_err(|e| match e {
                Error::UnexplainedDifferences { .. } => of_kind(e.kind(), &e),
                other => no_result(format!("the paper reproduction failed: {other}")),
            })?;
            Ok(hopf_report::paper::json(&report))
        })
    })
}
