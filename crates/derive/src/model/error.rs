//! The error type of model files: each variant is one sentence that says what is wrong, where
//! (line, column, equation) and what is allowed.

/// What can be wrong with a model file or its exact analysis.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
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
    #[error("line {line}: `{name}` in {table} is not a state; the states are {states}")]
    Extra {
        /// The name.
        name: String,
        /// The table.
        table: &'static str,
        /// 1-based line.
        line: usize,
        /// The declared states.
        states: String,
    },
    /// The given equilibrium does not make a right-hand side vanish.
    #[error("the equilibrium is not one: the equation for `{state}` is {remainder} there, not 0")]
    NotAnEquilibrium {
        /// The state whose equation does not vanish.
        state: String,
        /// The reduced value of the right-hand side at the equilibrium.
        remainder: String,
    },
    /// A denominator vanishes at the equilibrium.
    #[error("a denominator of {place} vanishes at the equilibrium ({denominator} = 0 there)")]
    VanishingDenominator {
        /// The equation or entry.
        place: String,
        /// The denominator.
        denominator: String,
    },
    /// The exact analysis was asked for a model whose equilibrium is numeric only.
    #[error("the symbolic analysis needs an exact equilibrium: {0}")]
    NeedsExactEquilibrium(String),
    /// A value in `[values]` or `--set` names no parameter.
    #[error("`{name}` ({place}) is not a parameter; the parameters are {parameters}")]
    UnknownParameter {
        /// The name given.
        name: String,
        /// Where (`[values]`, `--set`).
        place: String,
        /// The declared parameters.
        parameters: String,
    },
}
