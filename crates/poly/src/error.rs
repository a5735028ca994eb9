//! The error type of `hopf-poly`.

/// Everything that can go wrong in exact polynomial work. Library code returns these instead of
/// panicking on user input; [`Error::kind`] says which are bad input and which are bugs.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// Text could not be read as a polynomial; `line` and `column` are 1-based.
    #[error("{line}:{column}: {message}")]
    Parse {
        /// 1-based line of the offending character.
        line: usize,
        /// 1-based column (in characters) of the offending character.
        column: usize,
        /// What was found and what was expected.
        message: String,
    },
    /// Division by the zero constant or the zero polynomial.
    #[error("division by zero")]
    DivisionByZero,
    /// An exact polynomial division left a remainder.
    #[error("the division is not exact")]
    NotDivisible,
    /// An exponent would not fit the representation (at most 65535 per variable).
    #[error("exponent {exponent} of `{variable}` is above the limit 65535")]
    ExponentOverflow {
        /// The variable whose exponent overflows.
        variable: String,
        /// The exponent that was asked for.
        exponent: u64,
    },
    /// A computation would produce an unreasonably large result (terms or digits); the text
    /// says what was refused and the estimate.
    #[error("result too large: {0}")]
    TooLarge(String),
    /// A matrix row has a different number of entries from the first row.
    #[error("row {row} has {found} entries but row 1 has {expected}")]
    RaggedMatrix {
        /// 1-based row number.
        row: usize,
        /// Entries in the first row.
        expected: usize,
        /// Entries in this row.
        found: usize,
    },
    /// A square matrix was needed.
    #[error("the matrix is {rows}x{cols}; a square matrix is needed")]
    NotSquare {
        /// Number of rows.
        rows: usize,
        /// Number of columns.
        cols: usize,
    },
    /// A matrix with no entries.
    #[error("the matrix is empty (no rows)")]
    EmptyMatrix,
    /// The number of values given for evaluation differs from the number of variables.
    #[error("{found} values given for {expected} variables")]
    ArityMismatch {
        /// Number of variables.
        expected: usize,
        /// Number of values.
        found: usize,
    },
    /// Evaluation by name was not given a value for a variable the polynomial uses.
    #[error("no value given for variable `{0}`")]
    MissingValue(String),
    /// A variable name was looked up that the polynomial does not have.
    #[error("unknown variable `{0}`")]
    UnknownVariable(String),
    /// A variable occurs that the operation does not allow (a univariate polynomial was
    /// needed, or one in two given variables).
    #[error("`{found}` occurs in the polynomial, but only {allowed} may")]
    ExtraVariable {
        /// The variable that occurs.
        found: String,
        /// The variables allowed, written out (`` `x` `` or `` `x` and `y` ``).
        allowed: String,
    },
    /// A subresultant asked of polynomials whose degrees in its variable are too low.
    #[error("the degrees {} and {} in `{variable}` are too low: the first subresultant needs both at least 1 and one at least 2", .degrees.0, .degrees.1)]
    LowDegree {
        /// The variable.
        variable: String,
        /// The two degrees.
        degrees: (usize, usize),
    },
    /// Two interpolation nodes have the same power modulo the prime, so the values do not
    /// determine the coefficients.
    #[error("two interpolation nodes have the same {stride}-th power modulo the prime")]
    NodesCoincide {
        /// The power taken of each node.
        stride: usize,
    },
}

/// What kind of failure an error is, for a front end to map to its own convention (the `hopf`
/// binary: exit code 2 for bad input, 1 otherwise; a Python package: its exception classes). Every
/// library crate's `Error` answers `kind()`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The input is invalid: unreadable, malformed, out of range, or too large to attempt.
    Input,
    /// The input is valid but the asked-for result does not exist or was not found (no root in
    /// a range, a check that failed, an integration that did not settle).
    NoResult,
    /// A bug: an invariant of the library itself does not hold.
    Internal,
}

impl Error {
    /// What kind of failure this is: [`ErrorKind::Internal`] for [`Error::NodesCoincide`] (the
    /// callers choose the nodes), [`ErrorKind::Input`] for every other variant.
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::NodesCoincide { .. } => ErrorKind::Internal,
            _ => ErrorKind::Input,
        }
    }
}

/// `text` as typed, cut to at most 80 characters (`...` marking the cut), for echoing a value
/// in an error message of any crate or front end.
///
/// ```
/// assert_eq!(hopf_poly::shown("1e300"), "1e300");
/// assert_eq!(hopf_poly::shown(&"x".repeat(100)).chars().count(), 80);
/// ```
pub fn shown(text: &str) -> String {
    const LIMIT: usize = 80;
    if text.chars().count() <= LIMIT {
        text.to_string()
    } else {
        let head: String = text.chars().take(LIMIT - 3).collect();
        format!("{head}...")
    }
}

/// Result alias of `hopf-poly`.
pub type Result<T> = std::result::Result<T, Error>;
