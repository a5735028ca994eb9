//! The boundary between Rust and Python: the two exceptions, a library error's kind as one of
//! them (the CLI's exit codes 2 and 1), and no panic ever crossing into Python.

use std::fmt::Display;
use std::panic::{catch_unwind, AssertUnwindSafe};

use hopf_poly::ErrorKind;
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::PyErr;

create_exception!(
    hopf,
    InputError,
    PyValueError,
    "The input is invalid (the CLI's exit code 2); the message is the CLI's one line."
);
create_exception!(
    hopf,
    NoResultError,
    PyRuntimeError,
    "The input is valid but the asked-for result does not exist (the CLI's exit code 1)."
);

/// Bad input, from anything printable.
pub fn input_error(message: impl Display) -> PyErr {
    InputError::new_err(message.to_string())
}

/// No result, from anything printable.
pub fn no_result(message: impl Display) -> PyErr {
    NoResultError::new_err(message.to_string())
}

/// The exception of `kind` with `message`, as the CLI's `failure.rs` maps kinds to exit codes.
pub fn of_kind(kind: ErrorKind, message: impl Display) -> PyErr {
    match kind {
        ErrorKind::NoResult => no_result(message),
        _ => input_error(message),
    }
}

/// Runs `f`, turning a panic into a `NoResultError` that says it is a bug.
pub fn guarded<T>(f: impl FnOnce() -> Result<T, PyErr>) -> Result<T, PyErr> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|payload| Err(panic_error(payload.as_ref())))
}

/// The exception for a caught panic (a bug in hopf, never bad input).
pub fn panic_error(payload: &(dyn std::any::Any + Send)) -> PyErr {
    let what = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown".to_string());
    no_result(format!("internal error in hopf (please report it): {what}"))
}
