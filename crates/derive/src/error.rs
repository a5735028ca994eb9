//! The error type of `hopf-derive`.

/// What can go wrong while deriving characteristic polynomials, minors and closed forms.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// An error of the exact polynomial layer.
    #[error(transparent)]
    Poly(#[from] hopf_poly::Error),
    /// The matrix uses the name reserved for the characteristic polynomial's variable.
    #[error(
        "the matrix uses `{0}`, which is reserved for the characteristic polynomial's variable"
    )]
    ReservedVariable(String),
    /// The number of Galerkin modes is outside what is supported.
    #[error("{0} modes asked for; the panel model needs at least 1 mode")]
    NoModes(usize),
    /// A mode integral did not reduce to a polynomial in pi (a bug in the model, reported rather
    /// than hidden).
    #[error("mode integral is not polynomial in pi: {0}")]
    NotPolynomialInPi(String),
    /// A required equation could not be solved in closed form.
    #[error("cannot solve: {0}")]
    Unsolvable(String),
    /// A transcribed formula of the paper could not be read.
    #[error("paper formula `{id}`: {source}")]
    Transcription {
        /// Which formula.
        id: String,
        /// What the parser said.
        source: hopf_poly::Error,
    },
}

/// Result alias of `hopf-derive`.
pub type Result<T> = std::result::Result<T, Error>;
