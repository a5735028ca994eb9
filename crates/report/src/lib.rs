//! `hopf-report`: every output of hopf rendered from a library result, for every front end:
//! the typed JSON schemas ([`schema`]); the reports of a Hurwitz analysis ([`hurwitz`]), a
//! model ([`model`]), the panel ([`flutter`], [`lco`], [`converge`], [`sweep`], [`regions`])
//! and the paper ([`paper`]) as text, Markdown, LaTeX, JSON, SMT-LIB ([`smtlib`]) and CSV; and the SVG plots
//! ([`plot`], [`grid`]) in one [`palette`]. It sits between the libraries and the front ends
//! and knows no command line: text that names an option is the front end's, passed in where a
//! report needs it. Its [`Error`] is a plot that cannot be drawn.
//!
//! ```
//! use hopf_poly::PolyMatrix;
//! let matrix = PolyMatrix::parse_text("-a, 1\n-1, -a", &["lambda"]).unwrap();
//! let analysis = hopf_derive::analyse(&matrix, hopf_derive::Algorithm::Auto).unwrap();
//! let json = hopf_report::hurwitz::render(
//!     &analysis,
//!     matrix.vars().names(),
//!     "A damped rotation",
//!     hopf_report::SymbolicFormat::Json,
//! );
//! assert!(json.starts_with("{\n  \"variables\": [\n    \"a\"\n  ],"));
//! ```

#![deny(missing_docs)]

pub mod converge;
pub mod curve;
mod error;
pub mod flutter;
pub mod grid;
pub mod hurwitz;
pub mod lco;
pub mod model;
pub mod palette;
pub mod paper;
pub mod plot;
pub mod regions;
pub mod schema;
pub mod smtlib;
pub mod sweep;
pub mod window_end;

pub use error::{Error, Result};
pub use schema::to_json_text;

/// The forms of a symbolic report (a Hurwitz analysis, a model's exact analysis).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SymbolicFormat {
    /// Plain text.
    Text,
    /// LaTeX.
    Latex,
    /// JSON.
    Json,
    /// An SMT-LIB 2 formula over the reals ([`smtlib::formula`]).
    Smtlib,
}
