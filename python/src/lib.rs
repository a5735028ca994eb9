//! `hopf._native`: the Rust half of the Python package. Each function makes the library call
//! that the matching CLI command makes and hands back plain data (terms, numbers, the
//! renderers' text, on request); `hopf/__init__.py` turns that into SymPy, numpy and dataclasses.

mod boundary;
mod hurwitz;
mod lambdify;
mod long_call;
mod model;
mod panel;
mod paper;
mod rendering;

use pyo3::prelude::*;

/// The native module: exceptions, functions and the model class.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("InputError", py.get_type::<boundary::InputError>())?;
    m.add("NoResultError", py.get_type::<boundary::NoResultError>())?;
    m.add("VERSION", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(hurwitz::hurwitz_text, m)?)?;
    m.add_function(wrap_pyfunction!(lambdify::compile_tape, m)?)?;
    m.add_class::<lambdify::Tape>()?;
    m.add_class::<model::NativeModel>()?;
    m.add_class::<rendering::Rendering>()?;
    m.add_function(wrap_pyfunction!(model::merge_map_files, m)?)?;
    m.add_function(wrap_pyfunction!(panel::panel_derive, m)?)?;
    m.add_function(wrap_pyfunction!(panel::panel_flutter, m)?)?;
    m.add_function(wrap_pyfunction!(panel::panel_lco, m)?)?;
    m.add_function(wrap_pyfunction!(panel::panel_regions, m)?)?;
    m.add_function(wrap_pyfunction!(panel::panel_regions_merge, m)?)?;
    m.add_function(wrap_pyfunction!(panel::panel_config_flutter, m)?)?;
    m.add_function(wrap_pyfunction!(paper::paper_report, m)?)?;
    m.add("LCO_MAX_STEPS", hopf_panel::lco::DEFAULT_CHUNK_STEPS)?;
    Ok(())
}
