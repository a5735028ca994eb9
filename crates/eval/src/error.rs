//! The error type of `hopf-eval`.

/// What can go wrong in numeric evaluation, solving and simulation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// An error of the symbolic layer.
    #[error(transparent)]
    Derive(#[from] hopf_derive::Error),
    /// An error of the exact polynomial layer.
    #[error(transparent)]
    Poly(#[from] hopf_poly::Error),
    /// A physical input is outside its allowed range.
    #[error("{name} = {value} is out of range: {allowed}")]
    OutOfRange {
        /// The input's name.
        name: String,
        /// The value given.
        value: f64,
        /// What is allowed.
        allowed: String,
    },
    /// No flutter point exists for these inputs.
    #[error("no flutter point: {0}")]
    NoFlutter(String),
    /// An iterative method did not converge.
    #[error("{0} did not converge")]
    NoConvergence(String),
    /// The ODE integrator failed.
    #[error("time integration failed: {0}")]
    Integration(String),
}

/// Result alias of `hopf-eval`.
pub type Result<T> = std::result::Result<T, Error>;
