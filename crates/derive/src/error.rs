//! The error type of `hopf-derive`.

/// What can go wrong while deriving characteristic polynomials, minors and Hopf conditions.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An error of the exact polynomial layer (parsing, arithmetic, a non-square matrix).
    #[error(transparent)]
    Poly(#[from] hopf_poly::Error),
    /// The matrix uses the name reserved for the characteristic polynomial's variable.
    #[error(
        "the matrix uses `{0}`, which is reserved for the characteristic polynomial's variable"
    )]
    ReservedVariable(String),
    /// The evaluation grid of the modular route would exceed its limit.
    #[error("the modular route needs {points} grid points, more than its limit of {limit}")]
    GridTooLarge {
        /// Points of the box that holds every minor's support.
        points: u128,
        /// The limit.
        limit: usize,
    },
    /// The multi-modular reconstruction did not settle within its prime budget.
    #[error("the multi-modular reconstruction did not settle within {primes} primes")]
    NotSettled {
        /// Primes used.
        primes: usize,
    },
    /// The reconstructed minors disagreed with a fresh elimination at a random point.
    #[error("the multi-modular minors failed their check at a random point")]
    CheckFailed,
    /// A polynomial given as a characteristic polynomial cannot be one.
    #[error("the polynomial is not a characteristic polynomial in `{variable}`: {reason}")]
    NotCharacteristic {
        /// The characteristic polynomial's variable.
        variable: String,
        /// Why not.
        reason: String,
    },
    /// `f = 0` was to be solved for `var^2`, but `f` is not of the form `c0 + c2 var^2`.
    #[error(
        "expected a polynomial of degree 1 in {variable}^2, found degree {degree} in {variable}"
    )]
    NotQuadraticIn {
        /// The variable.
        variable: String,
        /// Its degree in `f`.
        degree: usize,
    },
    /// An exact quotient that had to be a polynomial is not one.
    #[error("{what} is not a polynomial")]
    NotPolynomial {
        /// Which quotient.
        what: String,
    },
    /// A derivation would pass its term budget (checked before any expansion).
    #[error("{what} may have up to {bound:.3e} terms (a bound computed before expanding it), more than the budget of {budget:.3e}")]
    TooLarge {
        /// The quantity with the largest bound (`a3`, `Delta_4`).
        what: String,
        /// Its bound.
        bound: f64,
        /// The budget.
        budget: f64,
    },
    /// A derivation's result would not fit in the memory the process may take (a lower
    /// estimate: the term bound times the least size of a term), checked before any expansion.
    #[error("{what} may need about {:.1} GB (its term bound times the least size of a term), more than the {:.1} GB of memory available", bytes / 1e9, available / 1e9)]
    OutOfMemory {
        /// The quantity with the largest need (`Delta_4`).
        what: String,
        /// Its estimated bytes.
        bytes: f64,
        /// The bytes available.
        available: f64,
    },
    /// A variable has no weight in a weighted-homogeneity rule.
    #[error("the variable `{0}` has no weight in the homogeneity rule")]
    UnweightedVariable(String),
    /// A polynomial is not weighted-homogeneous of the weight it should have.
    #[error("a term of weight {found} exceeds the total weight {total} of its polynomial")]
    NotHomogeneous {
        /// The term's weight without the eliminated variable.
        found: u32,
        /// The polynomial's weight.
        total: u32,
    },
}

impl Error {
    /// What kind of failure this is: a wrapped error's own kind; a reconstruction whose check
    /// failed or a quotient that should be exact is a bug; everything else is input the
    /// derivation cannot take (a reserved or unweighted name, a matrix too large for a budget).
    pub fn kind(&self) -> hopf_poly::ErrorKind {
        use hopf_poly::ErrorKind;
        match self {
            Error::Poly(e) => e.kind(),
            Error::CheckFailed | Error::NotPolynomial { .. } => ErrorKind::Internal,
            Error::ReservedVariable(_)
            | Error::GridTooLarge { .. }
            | Error::NotSettled { .. }
            | Error::NotQuadraticIn { .. }
            | Error::NotCharacteristic { .. }
            | Error::TooLarge { .. }
            | Error::OutOfMemory { .. }
            | Error::UnweightedVariable(_)
            | Error::NotHomogeneous { .. } => ErrorKind::Input,
        }
    }
}

/// Result alias of `hopf-derive`.
pub type Result<T, E = Error> = std::result::Result<T, E>;
