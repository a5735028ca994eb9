//! The error type of `hopf-paper`.

use hopf_poly::ErrorKind;

/// What can go wrong while checking the paper.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An error of the symbolic layer.
    #[error(transparent)]
    Derive(#[from] hopf_derive::Error),
    /// An error of the numeric layer.
    #[error(transparent)]
    Eval(#[from] hopf_eval::Error),
    /// An error of the panel.
    #[error(transparent)]
    Panel(#[from] hopf_panel::Error),
    /// An error of the exact polynomial layer.
    #[error(transparent)]
    Poly(#[from] hopf_poly::Error),
    /// A transcribed formula of the paper could not be read.
    #[error("paper formula `{id}`: {source}")]
    Transcription {
        /// Which formula.
        id: String,
        /// What the parser said.
        source: hopf_poly::Error,
    },
    /// The matrix `A - i omega I` at the Hopf point has rank below `n - 1`, so its eigenvector
    /// is not unique.
    #[error("A - i w I has rank below n - 1 at the Hopf point")]
    DegenerateEigenvector,
    /// Checks differ from the paper without a note that explains why.
    #[error("checks differ from the paper without explanation: {}", .ids.join(", "))]
    UnexplainedDifferences {
        /// The checks' ids.
        ids: Vec<String>,
    },
}

impl Error {
    /// What kind of failure this is: a check that differs unexplained is no result; anything
    /// else is a bug, since the paper's inputs are fixed.
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::UnexplainedDifferences { .. } => ErrorKind::NoResult,
            _ => ErrorKind::Internal,
        }
    }
}

/// Result alias of `hopf-paper`.
pub type Result<T, E = Error> = std::result::Result<T, E>;
