//! What the XPPAUT reader refuses, because it changes the vector field (time, delays, noise,
//! tables, events, non-rational functions...), and what it ignores with a note, because it
//! only concerns numerics, plots or outputs (`@` options, `aux` columns, boundary conditions).

/// A construct of an XPPAUT file that changes the vector field beyond `x' = f(x, p)` with
/// rational `f`, so that hopf refuses the file.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum XppFeature {
    /// The time `t` in a right-hand side (a forced, non-autonomous system).
    Time,
    /// A delayed value (`delay(x, tau)` and its kin).
    Delay(String),
    /// `sum(...)of(...)`.
    Sum,
    /// `if(...)then(...)else(...)`.
    Conditional,
    /// A function that is not smooth (`abs`, `heav`, `min`, `mod`...).
    NonSmooth(String),
    /// A random value (`ran`, `normal`).
    Random(String),
    /// A smooth function that is not rational (`exp`, `tanh`, `sqrt`...).
    NotRational(String),
    /// Array notation (`x[1..9]'`, `[j]`, `shift`).
    Array,
    /// A `table` (values read from a file or tabulated).
    Table,
    /// A `wiener` process (noise).
    Wiener,
    /// A `markov` variable (random switching).
    Markov,
    /// A `global` event that resets states (a hybrid system).
    Global,
    /// A `special` network function.
    Special,
    /// An `export` to compiled code.
    Export,
    /// A Volterra integral (`int{...}`, `volt`).
    Volterra,
    /// An algebraic condition `0= ...` (a differential-algebraic system).
    Algebraic,
    /// A difference equation `x(t+1) = ...` (a map, not a flow).
    Map,
}

impl std::fmt::Display for XppFeature {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            XppFeature::Time => write!(f, "the time `t` occurs: the vector field depends on time"),
            XppFeature::Delay(name) => {
                write!(f, "`{name}(...)` is a delay: a delay equation is not an ODE in its states")
            }
            XppFeature::Sum => write!(f, "`sum(...)of(...)` is a sum over an index"),
            XppFeature::Conditional => {
                write!(f, "`if(...)then(...)else(...)` makes the vector field piecewise")
            }
            XppFeature::NonSmooth(name) => write!(f, "`{name}(...)` is not a smooth function"),
            XppFeature::Random(name) => write!(f, "`{name}(...)` draws random numbers"),
            XppFeature::NotRational(name) => write!(
                f,
                "`{name}(...)` is not a rational function: only polynomials and their quotients are read"
            ),
            XppFeature::Array => write!(
                f,
                "array notation (`x[1..n]`, `[j]`, `shift`) is not expanded; write each equation out"
            ),
            XppFeature::Table => write!(f, "a `table` gives the vector field tabulated values"),
            XppFeature::Wiener => write!(f, "a `wiener` variable adds noise"),
            XppFeature::Markov => write!(f, "a `markov` variable switches at random"),
            XppFeature::Global => write!(
                f,
                "a `global` event resets states when a condition is crossed (a hybrid system)"
            ),
            XppFeature::Special => write!(f, "a `special` network function"),
            XppFeature::Export => write!(f, "`export` calls compiled code"),
            XppFeature::Volterra => write!(f, "a Volterra integral (`int`, `volt`)"),
            XppFeature::Algebraic => write!(
                f,
                "an algebraic condition `0= ...` makes a differential-algebraic system"
            ),
            XppFeature::Map => {
                write!(f, "`x(t+1) = ...` is a difference equation (a map, not a flow)")
            }
        }
    }
}

/// Lines of an XPPAUT file that do not change the vector field, read past with a note.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Ignored {
    /// `@ dt=..., total=...`: numerics and plots.
    Options,
    /// `aux name=...`: extra output columns.
    Aux,
    /// `bndry ...`: boundary conditions of a boundary-value problem.
    Boundary,
    /// `only ...`: which columns are stored.
    Only,
    /// `set name {...}`: named sets of values.
    Sets,
    /// `option file`: an options file.
    OptionFile,
}

impl Ignored {
    /// The lines' kind and why they do not matter here.
    pub fn description(self) -> &'static str {
        match self {
            Ignored::Options => "`@` options (numerics and plots)",
            Ignored::Aux => "`aux` lines (extra output columns)",
            Ignored::Boundary => "`bndry` lines (boundary conditions of a boundary-value problem)",
            Ignored::Only => "`only` lines (the columns stored)",
            Ignored::Sets => "`set` lines (named sets of values)",
            Ignored::OptionFile => "`option` lines (an options file)",
        }
    }
}

/// The lines of one ignored kind.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct IgnoredLines {
    /// What they are.
    pub kind: Ignored,
    /// Their 1-based line numbers.
    pub lines: Vec<usize>,
}

impl std::fmt::Display for IgnoredLines {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let lines: Vec<String> = self.lines.iter().map(ToString::to_string).collect();
        let word = if self.lines.len() == 1 {
            "line"
        } else {
            "lines"
        };
        write!(
            f,
            "{} ignored ({word} {}): they do not change the vector field",
            self.kind.description(),
            lines.join(", ")
        )
    }
}
