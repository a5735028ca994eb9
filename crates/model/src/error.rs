//! The error type of `hopf-model`: each variant about a model file is one sentence that says
//! what is wrong, where (line, column, equation) and what is allowed; the errors of the layers
//! below (`hopf-poly`, `hopf-derive`, `hopf-eval`, `hopf-jobs`) are wrapped whole.

/// What can go wrong with a model file, its exact analysis or its numerics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An error of the exact polynomial layer.
    #[error(transparent)]
    Poly(#[from] hopf_poly::Error),
    /// An error of the derivation (a term budget passed, a name it reserves).
    #[error(transparent)]
    Derive(#[from] hopf_derive::Error),
    /// An error of the numeric layer (compilation, root finding, the normal form).
    #[error(transparent)]
    Eval(#[from] hopf_eval::Error),
    /// An error of a map's shards (their files, their records, their rows).
    #[error(transparent)]
    Jobs(#[from] hopf_jobs::Error),
    /// The shards to merge are a map of another model file (another name or text).
    #[error("{}: the shards are a map of {shards_of}, not of {given}", dir.display())]
    OtherModel {
        /// The shards' directory.
        dir: std::path::PathBuf,
        /// The model file the shards name.
        shards_of: String,
        /// The model file given.
        given: String,
    },
    /// `Delta_(n-1)` vanishes identically along the searched parameter: every equilibrium with
    /// a complex pair there is a centre (a family of centres), none is a Hopf point.
    #[error(
        "Delta_(n-1) vanishes identically along {parameter} ({}): a family of centres, no isolated Hopf point",
        if *exact { "exactly" } else { "to within 1e-10 of prod (|lambda_i| + |lambda_j|) at every scanned point" }
    )]
    CentreFamily {
        /// The searched parameter.
        parameter: String,
        /// Whether it was decided on the exact minor (otherwise on the numeric one).
        exact: bool,
    },
    /// The file is not valid TOML, or a table or key is wrong.
    #[error("line {line}: {message}")]
    File {
        /// 1-based line.
        line: usize,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// An expression does not parse, uses an unknown name or a function.
    #[error("line {line}, column {column} ({place}): {message}")]
    Expression {
        /// Which expression (`the equation for x`).
        place: String,
        /// 1-based line in the file.
        line: usize,
        /// 1-based column in the file.
        column: usize,
        /// What the parser found and expected.
        message: String,
    },
    /// An XPPAUT construct that changes the vector field beyond what hopf reads.
    #[error("line {line}: {feature} (in {place}); hopf reads autonomous ODEs x' = f(x, p) with rational right-hand sides")]
    XppUnsupported {
        /// 1-based line of the construct.
        line: usize,
        /// Where it is: a keyword line, or the equation or definition that uses it.
        place: String,
        /// What it is.
        feature: crate::XppFeature,
    },
    /// An XPPAUT expression calls a function that the file does not define.
    #[error("line {line}: `{name}(...)` (in {place}) is neither a function defined in the file nor one of XPPAUT's")]
    XppUnknownFunction {
        /// 1-based line of the call.
        line: usize,
        /// Where it is.
        place: String,
        /// The function called.
        name: String,
    },
    /// A user function of an XPPAUT file is called with the wrong number of arguments.
    #[error("line {line}: `{name}` takes {expected} argument(s), not {given} (in {place})")]
    XppArity {
        /// 1-based line of the call.
        line: usize,
        /// Where it is.
        place: String,
        /// The function.
        name: String,
        /// Its arguments as defined.
        expected: usize,
        /// The arguments given.
        given: usize,
    },
    /// A fixed variable, derived parameter or function of an XPPAUT file uses itself.
    #[error("line {line}: `{name}` is defined in terms of itself")]
    XppCycle {
        /// 1-based line of its definition.
        line: usize,
        /// The name.
        name: String,
    },
    /// A name is not a valid identifier or is reserved.
    #[error("the name `{name}` ({place}) {why}")]
    BadName {
        /// The name.
        name: String,
        /// Where it is declared.
        place: String,
        /// Why it is refused.
        why: String,
    },
    /// A name is declared twice (a state also listed as a parameter, a repeated state).
    #[error(
        "`{name}` is declared twice: as {first} and as {second}; every name must be declared once"
    )]
    Duplicate {
        /// The name.
        name: String,
        /// Its first declaration.
        first: String,
        /// Its second declaration.
        second: String,
    },
    /// A state has no equation (or no equilibrium value).
    #[error("the state `{state}` has no {table} entry; give one `{state} = \"...\"` per state")]
    Missing {
        /// The state.
        state: String,
        /// `[equations]` or `[equilibrium]`.
        table: &'static str,
    },
    /// A table has an entry for a name that is not a state.
    #[error("line {line}: `{name}` in {table} is not a state; the states are {}", states.join(", "))]
    Extra {
        /// The name.
        name: String,
        /// The table.
        table: &'static str,
        /// 1-based line.
        line: usize,
        /// The declared states.
        states: Vec<String>,
    },
    /// The model declares more states than its exact analysis takes.
    #[error("the model declares {count} states, more than the {limit} a model may have (the Jacobian's Hurwitz analysis grows too fast beyond)")]
    TooManyStates {
        /// The states declared.
        count: usize,
        /// The most a model takes ([`crate::MAX_STATES`]).
        limit: usize,
    },
    /// The given equilibrium does not make a right-hand side vanish.
    #[error("the equilibrium is not one: the equation for `{state}` is {} there, not 0", hopf_poly::shown(&remainder.to_string()))]
    NotAnEquilibrium {
        /// The state whose equation does not vanish.
        state: String,
        /// The reduced value of the right-hand side at the equilibrium.
        remainder: Box<hopf_poly::RationalFunction>,
    },
    /// A denominator vanishes at the equilibrium.
    #[error("a denominator of {place} vanishes at the equilibrium ({denominator} = 0 there)")]
    VanishingDenominator {
        /// The equation or entry.
        place: String,
        /// The denominator.
        denominator: hopf_poly::Poly,
    },
    /// The exact analysis was asked for a model whose equilibrium is numeric only.
    #[error("the symbolic analysis needs an exact equilibrium: this model gives only a starting point (XPPAUT `init`); write it as a TOML model with an [equilibrium] table")]
    NeedsExactEquilibrium,
    /// A variable name that the SymPy strings of the JSON output could not carry back.
    #[error("the variable name `{name}` is not allowed: {why}, so the SymPy strings of the JSON output could not be read back; rename it")]
    SympyUnreadableName {
        /// The name.
        name: String,
        /// Why SymPy cannot read it.
        why: &'static str,
    },
    /// A value given by name names no parameter.
    #[error("`{name}` ({place}{}) is not a parameter; the parameters are {}", if *is_state { "; it is a state" } else { "" }, parameters.join(", "))]
    UnknownParameter {
        /// The name given.
        name: String,
        /// Where the name was given (`[values]`, or as the front end calls its option).
        place: String,
        /// Whether the name is a state's.
        is_state: bool,
        /// The declared parameters.
        parameters: Vec<String>,
    },
    /// The model's equilibrium does not exist at the point asked.
    #[error("no equilibrium there: {0}")]
    NoEquilibrium(NoEquilibrium),
    /// A denominator of the model vanishes or changes sign inside a map's range.
    #[error("a denominator of the Jacobian at the equilibrium vanishes at ({x:e}, {y:e}) inside the map's range; choose a range where it keeps one sign")]
    DenominatorVanishes {
        /// The first parameter's value.
        x: f64,
        /// The second's.
        y: f64,
    },
    /// The normal form predicts no limit cycle on the side simulated.
    #[error(
        "the normal form predicts no limit cycle there (l1 and alpha of the same sign or zero)"
    )]
    NoHopfCycle,
    /// A `name=value` item has no `=`.
    #[error("expected NAME=VALUE")]
    NotAnAssignment {
        /// The item as given.
        item: String,
    },
    /// The value of a `name=value` item is not a finite number.
    #[error("the value {value} is not a finite number")]
    NotFinite {
        /// The item as given.
        item: String,
        /// Its value part.
        value: String,
    },
    /// A parameter the computation needs has no value.
    #[error("the parameter `{parameter}` has no value")]
    NoValue {
        /// The parameter.
        parameter: String,
    },
    /// A search range is empty or not finite.
    #[error("the range must be finite with from < to")]
    BadRange {
        /// Its lower end.
        lo: f64,
        /// Its upper end.
        hi: f64,
    },
    /// An axis `NAME=LO:HI:N` of a map is malformed.
    #[error("{problem}")]
    BadAxis {
        /// The axis as given.
        text: String,
        /// What is wrong with it.
        problem: AxisProblem,
    },
    /// A map was asked of a model with fewer states than a Hopf bifurcation needs.
    #[error("a stability map needs a model of at least 2 states (a Hopf bifurcation needs a pair of eigenvalues); this model has {states}")]
    MapNeedsTwoStates {
        /// The model's states.
        states: usize,
    },
    /// The two axes of a map name one parameter.
    #[error("the two axes need two different parameters")]
    SameAxes {
        /// The parameter.
        parameter: String,
    },
    /// An axis `NAME=LO:HI` of a curve's box is malformed.
    #[error("{problem}")]
    BadBox {
        /// The axis as given.
        text: String,
        /// What is wrong with it.
        problem: AxisProblem,
    },
    /// Curves were asked of a model with fewer states than a Hopf bifurcation needs.
    #[error("the Hopf curve needs a model of at least 2 states (a Hopf bifurcation needs a pair of eigenvalues); this model has {states}")]
    CurveNeedsTwoStates {
        /// The model's states.
        states: usize,
    },
    /// `Delta_(n-1)` vanishes identically in the two parameters: no curve to trace.
    #[error("{quantity} vanishes identically in {x} and {y} at the other parameters' values: every equilibrium with a complex pair is a centre (a family of centres), there is no Hopf curve")]
    CurveVanishes {
        /// `Delta_k`.
        quantity: String,
        /// The first parameter.
        x: String,
        /// The second.
        y: String,
    },
    /// A curve's polynomial keeps a root symbol: it is no polynomial in the two parameters.
    #[error("{quantity} depends on the root symbol {root}, so it is no polynomial in the two parameters; the curves need a model whose Hurwitz minors are free of [roots] symbols")]
    CurveNotPolynomial {
        /// The quantity.
        quantity: String,
        /// The root symbol.
        root: String,
    },
    /// A map's grid has more points than a map takes.
    #[error("{x} x {y} is {} points, more than the {limit} a map takes", x * y)]
    TooManyPoints {
        /// Points along the first axis.
        x: usize,
        /// Points along the second.
        y: usize,
        /// The most a map takes.
        limit: usize,
    },
}

/// Why the equilibrium does not exist at a parameter point.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum NoEquilibrium {
    /// A root symbol's square is negative.
    #[error("the root symbol {root} needs {root}^2 = {square:e} >= 0")]
    NegativeSquare {
        /// The root symbol.
        root: String,
        /// Its square's value.
        square: f64,
    },
    /// An exact equilibrium value is not finite (a denominator vanishes).
    #[error("the equilibrium value of state {state} is not finite there (a denominator vanishes)")]
    NotFinite {
        /// The state's 1-based index.
        state: usize,
    },
    /// Newton's method met a singular Jacobian.
    #[error("Newton's method met a singular Jacobian")]
    SingularJacobian,
    /// Newton's method did not converge.
    #[error("Newton's method did not converge from the starting point in {steps} steps")]
    NotConverged {
        /// The steps taken.
        steps: usize,
    },
}

/// What is wrong with an axis `NAME=LO:HI:N` of a map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum AxisProblem {
    /// It is not of the form `NAME=LO:HI:N`.
    #[error("expected NAME=LO:HI:N")]
    Form,
    /// An end is not a finite number.
    #[error("LO and HI must be finite numbers")]
    NotFinite,
    /// The count is not an integer in range.
    #[error(
        "N must be an integer from {} to {}",
        crate::MIN_AXIS_POINTS,
        crate::MAX_AXIS_POINTS
    )]
    Count,
    /// It is not of the form `NAME=LO:HI`.
    #[error("expected NAME=LO:HI")]
    RangeForm,
    /// The ends are not in increasing order.
    #[error("LO must be below HI")]
    Order,
    /// `HI - LO` overflows: the points between the ends would not be finite.
    #[error("HI - LO must be a finite number (the points between them are computed from it)")]
    SpanNotFinite,
}

impl Error {
    /// What kind of failure this is: a wrapped error's own kind; a missing equilibrium or limit
    /// cycle is no result; everything else is bad input (the model file, its values, a range).
    pub fn kind(&self) -> hopf_poly::ErrorKind {
        use hopf_poly::ErrorKind;
        match self {
            Error::Poly(e) => e.kind(),
            Error::Derive(e) => e.kind(),
            Error::Eval(e) => e.kind(),
            Error::Jobs(e) => e.kind(),
            Error::NoEquilibrium(_) | Error::NoHopfCycle | Error::CentreFamily { .. } => {
                ErrorKind::NoResult
            }
            _ => ErrorKind::Input,
        }
    }
}

/// Result alias of `hopf-model`.
pub type Result<T, E = Error> = std::result::Result<T, E>;
