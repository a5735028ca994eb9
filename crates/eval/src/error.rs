//! The error type of `hopf-eval`.

/// What can go wrong in compilation, numeric evaluation and root finding.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An error of the symbolic layer.
    #[error(transparent)]
    Derive(#[from] hopf_derive::Error),
    /// An error of the exact polynomial layer.
    #[error(transparent)]
    Poly(#[from] hopf_poly::Error),
    /// A polynomial uses a variable that is neither an input nor a named constant.
    #[error("the variable `{0}` is neither an input nor a named constant")]
    UnknownVariable(String),
    /// The matrix family is not linear in its parameter.
    #[error("the matrix is not linear in `{parameter}` (degree {degree})")]
    NotLinear {
        /// The parameter.
        parameter: String,
        /// Its degree in some entry.
        degree: u32,
    },
    /// A search left the region it was given without finding a boundary.
    #[error("no stability boundary in {parameter} up to {limit:e}")]
    NoBoundary {
        /// The searched parameter.
        parameter: String,
        /// Where the search stopped.
        limit: f64,
    },
    /// A necessary condition of a Hopf point does not depend on the parameter and fails: no
    /// value of the parameter gives a Hopf point.
    #[error("{condition} = {value:.6e} is not positive and does not depend on {parameter}, so no {parameter} gives a Hopf point")]
    CriterionDoesNotApply {
        /// The condition's quantity, e.g. `a3`.
        condition: String,
        /// Its value.
        value: f64,
        /// The searched parameter.
        parameter: String,
    },
    /// No Hopf point in the searched range.
    #[error("no Hopf point for {parameter} in (0, {limit:e}]")]
    NoHopfPoint {
        /// The searched parameter.
        parameter: String,
        /// The end of the range.
        limit: f64,
    },
    /// The matrix has no pair of complex eigenvalues (no Hopf frequency).
    #[error("the matrix has no pair of complex eigenvalues here")]
    NoComplexPair,
    /// An iterative method did not converge.
    #[error("{0} did not converge")]
    NoConvergence(&'static str),
}

impl Error {
    /// What kind of failure this is: a wrapped error's own kind; a variable or a family the
    /// evaluator cannot take is bad input; a search or an iteration that finds nothing is no
    /// result.
    pub fn kind(&self) -> hopf_poly::ErrorKind {
        use hopf_poly::ErrorKind;
        match self {
            Error::Derive(e) => e.kind(),
            Error::Poly(e) => e.kind(),
            Error::UnknownVariable(_) | Error::NotLinear { .. } => ErrorKind::Input,
            Error::NoBoundary { .. }
            | Error::CriterionDoesNotApply { .. }
            | Error::NoHopfPoint { .. }
            | Error::NoComplexPair
            | Error::NoConvergence(_) => ErrorKind::NoResult,
        }
    }
}

/// Result alias of `hopf-eval`.
pub type Result<T, E = Error> = std::result::Result<T, E>;
