//! How a subcommand fails: bad input (exit 2) or no result for valid input (exit 1).

use std::fmt::Display;

/// A failed run, with the one sentence to print on stderr.
#[derive(Debug)]
pub enum Failure {
    /// The input is invalid (unreadable, malformed, out of range): exit code 2.
    Input(String),
    /// The input is valid but the asked-for result does not exist (e.g. no flutter point in the
    /// searched range), or a check failed: exit code 1.
    NoResult(String),
}

impl Failure {
    /// Bad input, from anything printable.
    pub fn input(message: impl Display) -> Failure {
        Failure::Input(message.to_string())
    }

    /// The one-line message.
    pub fn message(&self) -> &str {
        match self {
            Failure::Input(m) | Failure::NoResult(m) => m,
        }
    }

    /// The process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            Failure::Input(_) => 2,
            Failure::NoResult(_) => 1,
        }
    }
}

/// What a subcommand returns: the full text to print (written only once it is complete).
pub type Outcome = Result<String, Failure>;

/// A failure of `kind`: bad input is exit 2, anything else (no result, a bug) exit 1.
fn of_kind(kind: hopf_poly::ErrorKind, message: String) -> Failure {
    match kind {
        hopf_poly::ErrorKind::Input => Failure::Input(message),
        _ => Failure::NoResult(message),
    }
}

impl From<hopf_panel::Error> for Failure {
    fn from(e: hopf_panel::Error) -> Failure {
        of_kind(e.kind(), e.to_string())
    }
}

impl From<hopf_paper::Error> for Failure {
    fn from(e: hopf_paper::Error) -> Failure {
        of_kind(e.kind(), e.to_string())
    }
}
