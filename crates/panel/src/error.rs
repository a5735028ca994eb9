//! The error type of `hopf-panel`.

use hopf_poly::ErrorKind;

use crate::bounds::{PointBound, Quantity};
use crate::flutter::Method;
use hopf_eval::format_number;

/// What can go wrong with the panel: its model, physical inputs, configurations and solvers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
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
    /// A dimensionless input of the panel is outside its bounds (see [`crate::check_point_values`]).
    #[error("{quantity} = {value}{bound}")]
    PointOutOfBounds {
        /// Which input.
        quantity: Quantity,
        /// Its position in the list of values checked (0 for a single value).
        index: usize,
        /// The value given.
        value: f64,
        /// The bound it breaks.
        bound: PointBound,
    },
    /// More values than a run takes.
    #[error("{count} values, more than the {max} a run takes")]
    TooManyValues {
        /// The number given.
        count: usize,
        /// The most taken.
        max: usize,
    },
    /// The Bareiss oracle is asked for more modes than it is offered for.
    #[error("the Bareiss oracle is offered up to {max} modes, not {modes}")]
    BareissModes {
        /// The number asked for.
        modes: usize,
        /// The largest offered ([`crate::MAX_BAREISS_MODES`]).
        max: usize,
    },
    /// The flutter search at `p2`, `R_T` found no Hopf point of the flat panel.
    #[error("no flutter point: at p2 = {}, R_T = {}: {source}", format_number(*.p2), format_number(*.r_t))]
    NoFlutter {
        /// The aerodynamic damping.
        p2: f64,
        /// The thermal load.
        r_t: f64,
        /// What the search said.
        source: hopf_eval::Error,
    },
    /// An eigenvalue scan at `p2`, `R_T` found no stability boundary (it may step over a narrow
    /// stable window that the Hurwitz route finds).
    #[error(
        "no flutter point: at p2 = {}, R_T = {}: the {} scan found no stability boundary for p1 up to \
         {limit:e}; it resolves stable windows down to about 9 % relative width \
         (method hurwitz finds every one)",
        format_number(*.p2), format_number(*.r_t), .method.name()
    )]
    NoScanBoundary {
        /// The aerodynamic damping.
        p2: f64,
        /// The thermal load.
        r_t: f64,
        /// The scanning method.
        method: Method,
        /// The largest p1 scanned.
        limit: f64,
    },
    /// No number of modes of a convergence study has a flutter point.
    #[error("no flutter point for any N from 1 to {max_modes} at p2 = {p2}, R_T = {r_t}")]
    NoStudyFlutter {
        /// The largest N.
        max_modes: usize,
        /// The aerodynamic damping.
        p2: f64,
        /// The thermal load.
        r_t: f64,
    },
    /// The 2-mode closed form has no real value at `p2`, `R_T`.
    #[error("no flutter point: the closed form has no real value at p2 = {}, R_T = {}", format_number(*.p2), format_number(*.r_t))]
    NoClosedFormValue {
        /// The aerodynamic damping.
        p2: f64,
        /// The thermal load.
        r_t: f64,
    },
    /// No flutter speed of a physical panel.
    #[error("no flutter point: {0}")]
    NoFlutterSpeed(NoFlutterSpeed),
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
    /// `det K` and `e_(N-1)` share a factor: a curve of double zero roots, not isolated BT
    /// points.
    #[error("det K and e_(N-1) share the factor {0}: a curve of double zero roots, whose points are not classified")]
    SharedFactor(String),
    /// The zero root is at least triple at a point of `det K = e_(N-1) = 0`.
    #[error("the zero root is at least triple at R_T = {}, p1 = {} (e_(N-2) = 0 too), a point of higher codimension that is not classified", format_number(*.r_t), format_number(*.p1))]
    NotBogdanovTakens {
        /// Where, in `R_T`.
        r_t: f64,
        /// Where, in `p1`.
        p1: f64,
    },
}

/// Why a physical panel has no flutter speed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum NoFlutterSpeed {
    /// The unmatched analysis was given no Mach number.
    #[error("the unmatched analysis needs a Mach number")]
    NoMach,
    /// `p1(U)^2 = c0 + c2 p2(U)^2` has no real root in `U`.
    #[error("Delta_3 = 0 has no real root in U")]
    NoRealRoot,
    /// It has no positive root in `U^2`.
    #[error("Delta_3 = 0 has no positive root in U^2")]
    NoPositiveRoot,
    /// The flat panel is unstable already at the start of the search.
    #[error("the flat panel is already past its stability boundary at the lowest {} searched", Searched(.variable, *.value, .unit))]
    PastBoundaryAtStart {
        /// The searched variable (`flow speed`, `Mach number`).
        variable: &'static str,
        /// Where the search starts.
        value: f64,
        /// Its unit (empty for none).
        unit: &'static str,
    },
    /// No stability boundary up to the end of the search.
    #[error("no stability boundary up to {}", Searched(.variable, *.limit, .unit))]
    NoBoundaryUpTo {
        /// The searched variable.
        variable: &'static str,
        /// Where the search ends.
        limit: f64,
        /// Its unit (empty for none).
        unit: &'static str,
    },
}

/// A value of a searched variable in words: `flow speed = 1.0000 m/s`.
struct Searched<'a>(&'a str, f64, &'a str);

impl std::fmt::Display for Searched<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let Searched(variable, value, unit) = self;
        let gap = if unit.is_empty() { "" } else { " " };
        write!(f, "{variable} = {value:.4}{gap}{unit}")
    }
}

impl Error {
    /// What kind of failure this is: bad input, a valid input without a result, or a bug.
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::Derive(e) => e.kind(),
            Error::Eval(e) => e.kind(),
            Error::Poly(e) => e.kind(),
            Error::Jobs(e) => e.kind(),
            Error::Modes { .. }
            | Error::ClosedFormNeedsTwoModes(_)
            | Error::OutOfRange { .. }
            | Error::Config { .. }
            | Error::CriterionDoesNotApply(_)
            | Error::PointOutOfBounds { .. }
            | Error::TooManyValues { .. }
            | Error::BareissModes { .. }
            | Error::ChartAxis { .. }
            | Error::TooManyCells { .. } => ErrorKind::Input,
            Error::NotPolynomialInPi(_) => ErrorKind::Internal,
            Error::NoFlutter { .. }
            | Error::NoScanBoundary { .. }
            | Error::NoClosedFormValue { .. }
            | Error::NoStudyFlutter { .. }
            | Error::NoFlutterSpeed(_)
            | Error::Integration(_)
            | Error::SharedFactor(_)
            | Error::NotBogdanovTakens { .. } => ErrorKind::NoResult,
        }
    }
}

fn located(line: Option<usize>, message: &str) -> String {
    match line {
        Some(l) => format!("line {l}: {message}"),
        None => message.to_string(),
    }
}

/// Result alias of `hopf-panel`.
pub type Result<T, E = Error> = std::result::Result<T, E>;
