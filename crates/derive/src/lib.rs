//! `hopf-derive`: the algebraic Hopf criterion for any square polynomial matrix, derived exactly.
//!
//! Principal items: [`characteristic_coefficients`] (Berkowitz), [`hurwitz_minors`] (Bareiss)
//! and [`hurwitz_minors_modular`] (multi-modular), [`derive`] (either route, timed, with an
//! optional weighted-[`Homogeneity`] rule), [`hopf_conditions`] (Liu's conditions and `omega^2`
//! for any degree), [`analyse`] (all of it for one matrix), and normal forms modulo `v^2 = r`
//! ([`reduce`]), and the names SymPy could not read back ([`sympy_unreadable_name`]). It knows
//! no panel and no model file: the panel, users' models and the paper are its clients.
//!
//! ```
//! use hopf_derive::{analyse, Algorithm};
//! use hopf_poly::PolyMatrix;
//! let a = PolyMatrix::parse_text("0, 1\n-k, -c", &["lambda"]).unwrap();
//! let analysis = analyse(&a, Algorithm::Auto).unwrap();
//! let hopf = analysis.hopf.unwrap();
//! assert_eq!(hopf.zero.to_plain(), "c"); // Delta_1 = a1 = c must vanish
//! ```

#![deny(missing_docs)]

mod budget;
mod charpoly;
mod derivation;
mod error;
mod grading;
mod homogeneity;
mod hopf;
mod hurwitz;
mod modular;
mod polynomial;
mod reduce;
mod solve;
mod sympy_names;

pub use budget::{
    available_memory, bytes_per_term, check_bounds, check_memory, coefficient_term_bounds,
    minor_term_bounds, MEMORY_TO_ASK,
};
pub use charpoly::{characteristic_coefficients, LAMBDA};
pub use derivation::{derive, derive_within, Algorithm, Derivation};
pub use error::{Error, Result};
pub use grading::detect_homogeneity;
pub use homogeneity::Homogeneity;
pub use hopf::{
    hopf_conditions, liu_quantities, omega_squared_quantities, HopfConditions, Quantity,
    StrippedCondition,
};
pub use hurwitz::{hurwitz_entry, hurwitz_matrix, hurwitz_minors};
pub use modular::{hurwitz_minors_modular, MAX_GRID_POINTS};
pub use polynomial::analyse_polynomial;
pub use reduce::{real_and_imaginary, reduce, vanishes, SquareRule};
pub use solve::solve_for_square;
pub use sympy_names::{sympy_unreadable_name, UnreadableName};

/// The largest matrix whose analysis is attempted (its characteristic polynomial by Berkowitz
/// costs O(n^4) exact products, and its minors grow with n): 40 x 40.
pub const MAX_MATRIX_SIZE: usize = 40;

/// Everything `hopf hurwitz` reports about a matrix.
#[derive(Clone, Debug)]
pub struct HurwitzAnalysis {
    /// `a0 .. an` of `det(lambda I - A)`.
    pub coefficients: Vec<hopf_poly::Poly>,
    /// `Delta_1 .. Delta_n`.
    pub minors: Vec<hopf_poly::Poly>,
    /// Liu's conditions and `omega^2` (`None` for n = 1: no pair of imaginary roots).
    pub hopf: Option<HopfConditions>,
    /// The route that derived the minors.
    pub route: Algorithm,
}

impl From<Derivation> for HurwitzAnalysis {
    fn from(d: Derivation) -> HurwitzAnalysis {
        HurwitzAnalysis {
            hopf: d.hopf(),
            route: d.route,
            coefficients: d.coefficients,
            minors: d.minors,
        }
    }
}

/// Characteristic polynomial, Hurwitz minors and Liu's Hopf conditions of a square matrix.
pub fn analyse(a: &hopf_poly::PolyMatrix, algorithm: Algorithm) -> Result<HurwitzAnalysis> {
    Ok(derive(a, algorithm, None)?.into())
}

/// [`analyse`] within a budget of `max_terms` terms per coefficient or minor, checked before
/// each stage expands (see [`derive_within`]).
pub fn analyse_within(
    a: &hopf_poly::PolyMatrix,
    algorithm: Algorithm,
    max_terms: f64,
) -> Result<HurwitzAnalysis> {
    Ok(derive_within(a, algorithm, None, max_terms)?.into())
}
