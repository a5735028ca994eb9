//! How a subcommand fails: bad input (exit 2) or no result for valid input (exit 1), and the
//! one place where a library error's kind becomes an exit code.

use std::fmt::Display;

use hopf_poly::ErrorKind;

/// A failed run, with the one sentence to print on stderr.
#[derive(Debug)]
pub enum Failure {
    /// The input is invalid (unreadable, malformed, out of range): exit code 2.
    Input(String),
    /// The input is valid but the asked-for result does not exist (e.g. no flutter point in the
    /// searched range), or a check failed: exit code 1.
    NoResult(String),
}

/// What the binary needs of a library error: its kind, and whether it is a term budget passed
/// (which a command with `--max-terms` answers with a hint).
pub trait LibraryError: Display {
    /// The error's kind.
    fn kind(&self) -> ErrorKind;

    /// Whether a derivation's term budget was passed.
    fn over_term_budget(&self) -> bool {
        false
    }
}

impl LibraryError for hopf_derive::Error {
    fn kind(&self) -> ErrorKind {
        hopf_derive::Error::kind(self)
    }

    fn over_term_budget(&self) -> bool {
        matches!(self, hopf_derive::Error::TooLarge { .. })
    }
}

impl LibraryError for hopf_model::Error {
    fn kind(&self) -> ErrorKind {
        hopf_model::Error::kind(self)
    }

    fn over_term_budget(&self) -> bool {
        matches!(self, hopf_model::Error::Derive(e) if e.over_term_budget())
    }
}

impl Failure {
    /// Bad input, from anything printable.
    pub fn input(message: impl Display) -> Failure {
        Failure::Input(message.to_string())
    }

    /// The failure of `kind` with `message`: bad input exits 2, no result 1; a library's
    /// internal error exits 2 as well, with its message.
    pub fn from_kind(kind: ErrorKind, message: impl Display) -> Failure {
        match kind {
            ErrorKind::NoResult => Failure::NoResult(message.to_string()),
            _ => Failure::Input(message.to_string()),
        }
    }

    /// A library error as `context: error` (the context is typically the input file), by its
    /// kind.
    pub fn from_error(context: &str, e: &impl LibraryError) -> Failure {
        Failure::from_kind(e.kind(), format!("{context}: {e}"))
    }

    /// Like [`Failure::from_error`], for a command with `--max-terms`: a passed term budget
    /// says how to try anyway.
    pub fn from_budgeted_error(context: &str, e: &impl LibraryError) -> Failure {
        if e.over_term_budget() {
            Failure::from_kind(
                e.kind(),
                format!("{context}: {e}; raise --max-terms to try it anyway"),
            )
        } else {
            Failure::from_error(context, e)
        }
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

impl From<hopf_report::Error> for Failure {
    /// A plot that cannot be drawn is no result; the panel's curves under a chart that cannot
    /// be computed are bad input.
    fn from(e: hopf_report::Error) -> Failure {
        match e {
            hopf_report::Error::Panel(e) => Failure::input(e),
            other => of_kind(other.kind(), other.to_string()),
        }
    }
}
