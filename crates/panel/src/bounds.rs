//! The bounds of the panel's dimensionless inputs, checked in one place before any work:
//! `p2` positive, finite and at least [`MIN_P2`]; `R_T` finite and, for two modes, below
//! [`criterion_r_t_limit`]; `p1` finite and not negative; each at most [`MAX_P2`],
//! [`MAX_R_T`] (in magnitude) and [`MAX_P1`].

use std::fmt;

use crate::error::{Error, Result};
use crate::flutter::{criterion_r_t_limit, MAX_P1};

/// The smallest p2 the dimensionless solvers take: below it the eigenvalue baselines cannot
/// resolve the crossing (real parts near `-p2/2` drown in rounding; at p2 = 1e-10 they are off
/// by 2e-6 relative), so no method is offered a point some method would get wrong.
pub const MIN_P2: f64 = 1e-6;

/// The largest p2 any command takes: far beyond a physical panel's damping (of order 1), and
/// where the flutter point moves past the search's [`MAX_P1`].
pub const MAX_P2: f64 = 1.0e7;

/// The largest magnitude of `R_T` any command takes: far beyond the buckling loads (of order
/// `pi^2` per mode), where an integration of the heated panel would need ever smaller steps.
pub const MAX_R_T: f64 = 1.0e7;

/// A dimensionless input of the panel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// The aerodynamic pressure `p1`.
    P1,
    /// The aerodynamic damping `p2`.
    P2,
    /// The thermal load `R_T`.
    RT,
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Quantity::P1 => "p1",
            Quantity::P2 => "p2",
            Quantity::RT => "R_T",
        })
    }
}

/// The bound an input breaks. It displays as the clause that follows the value in a message,
/// e.g. ` is not allowed: R_T must be finite`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PointBound {
    /// `p2` is not positive and finite.
    P2PositiveFinite,
    /// `p2` is below [`MIN_P2`].
    P2AtLeastMin,
    /// `R_T` is not finite.
    RtFinite,
    /// `R_T` is at or above the two-mode limit (the value of [`criterion_r_t_limit`]).
    RtBelowTwoModeLimit(f64),
    /// `p1` is negative or not finite.
    P1NotNegative,
    /// `p2` is above [`MAX_P2`].
    P2AtMostMax,
    /// `|R_T|` is above [`MAX_R_T`].
    RtAtMostMax,
    /// `p1` is above [`MAX_P1`].
    P1AtMostMax,
}

impl fmt::Display for PointBound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PointBound::P2PositiveFinite => f.write_str(
                " is not allowed: the aerodynamic damping p2 must be positive and finite",
            ),
            PointBound::P2AtLeastMin => write!(
                f,
                " is not allowed: p2 must be at least {MIN_P2:e}, below which the eigenvalue \
                 baselines cannot resolve the flutter point"
            ),
            PointBound::RtFinite => f.write_str(" is not allowed: R_T must be finite"),
            PointBound::RtBelowTwoModeLimit(limit) => write!(
                f,
                " is not allowed with 2 modes: R_T must be below 17 pi^2/5 (1 - 1e-9) = {limit:.10}, where \
                 a3 = p2 (17 pi^4 - 5 pi^2 R_T) turns non-positive and the criterion does not apply to the 2-mode flat panel"
            ),
            PointBound::P1NotNegative => {
                f.write_str(" is not allowed: p1 must be finite and not negative")
            }
            PointBound::P2AtMostMax => write!(
                f,
                " is not allowed: p2 must be at most {MAX_P2:e}, where the panel model is meaningful"
            ),
            PointBound::RtAtMostMax => write!(
                f,
                " is not allowed: R_T must be at most {MAX_R_T:e} in magnitude, where the panel model is meaningful"
            ),
            PointBound::P1AtMostMax => write!(
                f,
                " is not allowed: p1 must be at most {MAX_P1:e}, as far as the flutter search goes"
            ),
        }
    }
}

/// Why an `R_T` at or above the 2-mode limit is refused, in every message that refuses it.
pub(crate) const TWO_MODE_R_T_REASON: &str =
    "a3 = p2 (17 pi^4 - 5 pi^2 R_T) <= 0 for every p1, so the criterion does not apply to the 2-mode flat panel";

/// The 2-mode limit ([`criterion_r_t_limit`]) when `r_t` is at or above it with `modes` modes.
pub(crate) fn beyond_r_t_limit(modes: usize, r_t: f64) -> Option<f64> {
    criterion_r_t_limit(modes).filter(|&limit| r_t >= limit)
}

/// Checks every `(p2, R_T)` value before any work: p2 from [`MIN_P2`] and finite, R_T finite
/// and, with `modes = Some(2)`, below [`criterion_r_t_limit`] (`None`: no mode-dependent
/// bound, as for a chart whose solver decides per point). The first value out of bounds gives
/// [`Error::PointOutOfBounds`] with its index in its slice.
///
/// ```
/// use hopf_panel::{check_point_values, Error};
/// assert!(check_point_values(Some(2), &[0.1], &[0.0, 30.0]).is_ok());
/// let e = check_point_values(Some(2), &[0.1], &[0.0, 40.0]).unwrap_err();
/// assert!(matches!(e, Error::PointOutOfBounds { index: 1, .. }));
/// ```
pub fn check_point_values(modes: Option<usize>, p2: &[f64], r_t: &[f64]) -> Result<()> {
    let out = |quantity, values: &[f64], index: usize, bound| Error::PointOutOfBounds {
        quantity,
        index,
        value: values[index],
        bound,
    };
    if let Some(k) = p2.iter().position(|&x| !(x.is_finite() && x > 0.0)) {
        return Err(out(Quantity::P2, p2, k, PointBound::P2PositiveFinite));
    }
    if let Some(k) = p2.iter().position(|&x| x < MIN_P2) {
        return Err(out(Quantity::P2, p2, k, PointBound::P2AtLeastMin));
    }
    if let Some(k) = p2.iter().position(|&x| x > MAX_P2) {
        return Err(out(Quantity::P2, p2, k, PointBound::P2AtMostMax));
    }
    if let Some(k) = r_t.iter().position(|x| !x.is_finite()) {
        return Err(out(Quantity::RT, r_t, k, PointBound::RtFinite));
    }
    if let Some(k) = r_t.iter().position(|x| x.abs() > MAX_R_T) {
        return Err(out(Quantity::RT, r_t, k, PointBound::RtAtMostMax));
    }
    if let Some(modes) = modes {
        for (k, &x) in r_t.iter().enumerate() {
            if let Some(limit) = beyond_r_t_limit(modes, x) {
                return Err(out(
                    Quantity::RT,
                    r_t,
                    k,
                    PointBound::RtBelowTwoModeLimit(limit),
                ));
            }
        }
    }
    Ok(())
}

/// Checks `p1` values: each finite, not negative and at most [`MAX_P1`].
///
/// ```
/// use hopf_panel::{check_p1_values, Error, PointBound};
/// assert!(check_p1_values(&[0.0, 1e7]).is_ok());
/// let e = check_p1_values(&[0.0, 7e307]).unwrap_err();
/// assert!(matches!(e, Error::PointOutOfBounds { index: 1, bound: PointBound::P1AtMostMax, .. }));
/// ```
pub fn check_p1_values(p1: &[f64]) -> Result<()> {
    let out = |index: usize, bound| Error::PointOutOfBounds {
        quantity: Quantity::P1,
        index,
        value: p1[index],
        bound,
    };
    if let Some(index) = p1.iter().position(|v| !(v.is_finite() && *v >= 0.0)) {
        return Err(out(index, PointBound::P1NotNegative));
    }
    match p1.iter().position(|&v| v > MAX_P1) {
        Some(index) => Err(out(index, PointBound::P1AtMostMax)),
        None => Ok(()),
    }
}
