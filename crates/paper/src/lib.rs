//! `hopf-paper`: Cao & Yao (2019), *Hopf Bifurcation of Heated Panels Flutter in Supersonic
//! Flow*, transcribed and checked, as a client of the generic core and the panel.
//!
//! Principal items: [`transcription`] (the paper's equations and numbers typed from its text,
//! independently of the code that derives them), [`identities`] (the symbolic checks of
//! Eq. 9-32), [`example`] (the numerical example of Sec. 4.2 with the fit of the unprinted
//! inputs), [`report`] (the numeric checks), and [`Check`] (one row of the report).
//!
//! ```
//! let transcribed = hopf_paper::transcription::EQ24[1];
//! assert_eq!(hopf_paper::read_poly(transcribed).unwrap().to_plain(), "2*p2");
//! ```

#![deny(missing_docs)]

mod check;
pub mod eigenvectors;
mod error;
pub mod example;
pub mod identities;
mod read;
pub mod report;
pub mod reproduction;
pub mod transcription;

pub use check::{agrees_to_printed_digits, relative_difference, Check, Figure, Section, Status};
pub use error::{Error, Result};
pub use read::{read, read_matrix, read_poly};
pub use reproduction::{reproduce, Reproduction};
