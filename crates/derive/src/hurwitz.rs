//! Hurwitz matrices and their leading principal minors `Delta_1 .. Delta_n`.

use hopf_poly::{Poly, PolyMatrix};

use crate::error::Result;

/// Which coefficient stands at row `r`, column `c` (0-based) of the `n x n` Hurwitz matrix:
/// `a_{2(r+1) - (c+1)}`, or `None` (a zero) outside `0..=n`.
///
/// ```
/// // The 4x4 Hurwitz matrix has rows a1 a0 0 0 / a3 a2 a1 a0 / 0 a4 a3 a2 / 0 0 0 a4.
/// assert_eq!(hopf_derive::hurwitz_entry(0, 0, 4), Some(1));
/// assert_eq!(hopf_derive::hurwitz_entry(0, 1, 4), Some(0));
/// assert_eq!(hopf_derive::hurwitz_entry(0, 2, 4), None);
/// assert_eq!(hopf_derive::hurwitz_entry(1, 0, 4), Some(3));
/// ```
pub fn hurwitz_entry(r: usize, c: usize, n: usize) -> Option<usize> {
    let k = 2 * (r as isize + 1) - (c as isize + 1);
    (0..=n as isize).contains(&k).then_some(k as usize)
}

/// The `n x n` Hurwitz matrix of `a0 lambda^n + ... + an`:
/// `H[r][c] = a_{2(r+1) - (c+1)}` (0-based r, c), with `a_k = 0` outside `0..=n`.
pub fn hurwitz_matrix(coefficients: &[Poly]) -> PolyMatrix {
    let n = coefficients.len() - 1;
    let vars = coefficients[0].vars().clone();
    PolyMatrix::from_fn(n, &vars, |r, c| match hurwitz_entry(r, c, n) {
        Some(k) => coefficients[k].clone(),
        None => coefficients[0].zero(),
    })
}

/// The Hurwitz minors `Delta_1 .. Delta_n`: the leading principal minors of the Hurwitz matrix.
///
/// `Delta_1 .. Delta_(n-1)` come from one fraction-free Bareiss pass over the leading
/// `(n-1) x (n-1)` block (the simple route, and the oracle of the modular one), and
/// `Delta_n = a_n Delta_(n-1)`: the last row of the Hurwitz matrix is `0 .. 0 a_n`.
///
/// ```
/// use hopf_derive::hurwitz_minors;
/// use hopf_poly::{Poly, VarMap};
/// let vars = VarMap::new(&["b", "c"]);
/// let a: Vec<Poly> = ["1", "1", "b", "c"]
///     .iter()
///     .map(|t| Poly::parse_in(t, &vars).unwrap())
///     .collect();
/// let minors = hurwitz_minors(&a).unwrap();
/// assert_eq!(minors[1], Poly::parse_in("b - c", &vars).unwrap());
/// assert_eq!(minors[2], Poly::parse_in("b*c - c^2", &vars).unwrap());
/// ```
pub fn hurwitz_minors(coefficients: &[Poly]) -> Result<Vec<Poly>> {
    let n = coefficients.len() - 1;
    let mut minors = if n > 1 {
        hurwitz_matrix(coefficients)
            .leading(n - 1)
            .leading_principal_minors()?
    } else {
        Vec::new()
    };
    let last = match minors.last() {
        Some(previous) => &coefficients[n] * previous,
        None => coefficients[n].clone(),
    };
    minors.push(last);
    Ok(minors)
}
