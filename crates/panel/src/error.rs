//! The error type of `hopf-panel`.

/// What can go wrong with the panel: its model, physical inputs, configurations and solvers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// An error of the symbolic layer.
    #[error(transparent)]
    Derive(#[from] hopf_derive::Error),
    /// An error of the numeric layer.
    #[error(transparent)]
    Eval(#[from] hopf_eval::Error),
    /// An error of the exact polynomial layer.
    #[error(transparent)]
    Poly(#[from] hopf_poly::Error),
    /// An error of a sharded job's files.
    #[error(transparent)]
    Jobs(#[from] hopf_jobs::Error),
    /// The number of Galerkin modes is outside what is supported.
    #[error("{modes} modes asked for; the panel model takes 1 to {max} modes")]
    Modes {
        /// The number asked for.
        modes: usize,
        /// The largest supported.
        max: usize,
    },
    /// The closed form exists for two modes only.
    #[error("{0} modes asked for, but the flutter closed forms exist for 2 modes only")]
    ClosedFormNeedsTwoModes(usize),
    /// A mode integral did not reduce to a polynomial in pi (a bug in the model, reported rather
    /// than hidden).
    #[error("mode integral is not polynomial in pi: {0}")]
    NotPolynomialInPi(String),
    /// A physical input is outside its allowed range.
    #[error("{name} = {value} is not allowed: it must be {allowed}")]
    OutOfRange {
        /// The input's name (a configuration key).
        name: String,
        /// The value given.
        value: f64,
        /// What is allowed.
        allowed: String,
    },
    /// A configuration file is malformed: bad TOML, an unknown key, a wrong type, a missing or
    /// contradictory entry.
    #[error("{}", located(*.line, .message))]
    Config {
        /// The line (1-based) the problem is on, when known.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// The inputs are valid but the algebraic criterion does not apply to them: a necessary
    /// condition of a Hopf point fails for every `p1`.
    #[error("{0}")]
    CriterionDoesNotApply(String),
    /// No flutter point exists for these inputs.
    #[error("no flutter point: {0}")]
    NoFlutter(String),
    /// An axis of a stability chart is not one a chart can take.
    #[error("{why}")]
    ChartAxis {
        /// Which axis.
        axis: crate::regions::ChartAxis,
        /// Why not.
        why: String,
    },
    /// A stability chart would have too many cells.
    #[error("{cells} cells, more than the {limit} a chart takes")]
    TooManyCells {
        /// Cells asked for.
        cells: usize,
        /// The most a chart takes.
        limit: usize,
    },
    /// The ODE integrator failed.
    #[error("time integration failed: {0}")]
    Integration(String),
}

fn located(line: Option<usize>, message: &str) -> String {
    match line {
        Some(l) => format!("line {l}: {message}"),
        None => message.to_string(),
    }
}

/// Result alias of `hopf-panel`.
pub type Result<T, E = Error> = std::result::Result<T, E>;
