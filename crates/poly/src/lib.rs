//! `hopf-poly`: exact multivariate polynomials over Q and matrices of them.
//!
//! The principal types are [`Poly`] (a sparse polynomial in flat, sorted form over a shared
//! [`VarMap`]) and [`PolyMatrix`] (dense, with Bareiss, Berkowitz and Laplace determinants).
//! Text goes in through [`Poly::parse`] and out through [`Poly::print`] in plain, SymPy or
//! LaTeX [`Syntax`]. Nothing here knows about panels or flutter.
//!
//! The exact tools of real algebra: [`resultant`], [`Poly::gcd`], square-free parts
//! ([`Poly::square_free_part`]), the split [`Poly::split_monomial_content`]; univariate
//! polynomials [`UniPoly`] with real root isolation ([`UniPoly::real_roots`] into
//! [`RealRoot`]s), and the exact sign of a bivariate polynomial at an isolated real algebraic
//! point ([`sign_at_point`]).
//!
//! Fallible functions return this crate's [`Error`] (each says its [`ErrorKind`]); panics are
//! kept for broken preconditions that the documentation names (an index out of range).
//!
//! ```
//! use hopf_poly::Poly;
//! let p = Poly::parse("(x + 1/2)^2 - x^2").unwrap();
//! assert_eq!(p.to_plain(), "x + 1/4");
//! ```

#![deny(missing_docs)]

mod algebraic_point;
mod arith;
mod bareiss;
mod berkowitz;
mod coeff;
mod divide;
mod error;
mod laplace;
mod matrix;
mod matrix_text;
pub mod modular;
mod modular_resultant;
mod mul;
mod pack;
mod parse;
mod poly;
mod print;
mod rational_function;
mod real_roots;
mod resultant;
mod subresultant;
mod transform;
mod univariate;
mod vars;

pub use algebraic_point::sign_at_point;
pub use error::{shown, Error, ErrorKind, Result};
pub use matrix::PolyMatrix;
pub use mul::MulMethod;
pub use num_bigint::BigInt;
pub use num_rational::BigRational;
pub use poly::{ratio, rational, Poly, MAX_EXPONENT};
pub use print::{latex_name, Syntax};
pub use rational_function::RationalFunction;
pub use real_roots::RealRoot;
pub use resultant::resultant;
pub use subresultant::first_subresultant;
pub use transform::rational_to_f64;
pub use univariate::UniPoly;
pub use vars::VarMap;
