//! Reading the transcribed formulas: text to exact rational functions, polynomials and
//! matrices, with the paper's shorthands substituted.

use hopf_poly::{PolyMatrix, RationalFunction};

use crate::error::{Error, Result};
use crate::transcription::Formula;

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
