//! The paper (Cao & Yao 2019): its formulas typed in (`transcription`) and checked against what
//! the code derives (`identities`), plus the Hopf-point eigenvectors used by the numeric layer.

pub mod eigenvectors;
pub mod identities;
pub mod transcription;

use hopf_poly::{PolyMatrix, RationalFunction};

use crate::error::{Error, Result};
use transcription::Formula;

/// Reads a transcribed formula and substitutes its shorthands until none is left.
pub fn read(formula: &Formula) -> Result<RationalFunction> {
    let parse = |id: &str, text: &str| {
        RationalFunction::parse(text).map_err(|source| Error::Transcription {
            id: id.to_string(),
            source,
        })
    };
    let mut f = parse(formula.text, formula.text)?;
    for _ in 0..=formula.definitions.len() {
        for (name, text) in formula.definitions {
            f = f.substitute_by(name, &parse(name, text)?)?;
        }
    }
    Ok(f)
}

/// Reads a transcribed polynomial (no shorthands, constant denominators only).
pub fn read_poly(text: &str) -> Result<hopf_poly::Poly> {
    hopf_poly::Poly::parse(text).map_err(|source| Error::Transcription {
        id: text.trim().to_string(),
        source,
    })
}

/// Reads a transcribed matrix.
pub fn read_matrix(text: &str) -> Result<PolyMatrix> {
    PolyMatrix::parse_text(text, &[]).map_err(|source| Error::Transcription {
        id: "matrix".to_string(),
        source,
    })
}
