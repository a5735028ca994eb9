//! The first subresultant of two polynomials in one variable, by its determinantal formula:
//! where `a` and `b` have exactly one common root in that variable, the root is rational in the
//! other variables through it.

use crate::error::{Error, Result};
use crate::matrix::PolyMatrix;
use crate::poly::Poly;
use crate::resultant::aligned_at;

/// The first subresultant `S_1 = s_1 x + s_0` of `a` and `b` in their variable number `index`
/// (`x`), as `[s_0, s_1]`, both free of `x`.
///
/// With `m`, `n` the degrees in `x`, `S_1` is the determinantal polynomial of the
/// `(m + n - 2) x (m + n - 1)` matrix whose rows are the coefficients (in `x^(m+n-2), ..., 1`)
/// of `x^(n-2) a, ..., a, x^(m-2) b, ..., b`: `s_i` is the determinant of its first `m + n - 3`
/// columns with the column of `x^i`. `S_1 = U a + V b` for polynomials `U`, `V`, so it
/// vanishes at every common root. **Use:** at a point of the other variables where the leading
/// coefficients of `a` and `b` are not zero, their resultant is zero and `s_1` is not, the
/// gcd of `a` and `b` has degree exactly one, and their only common root is `x = -s_0 / s_1`
/// (real where the point is).
///
/// # Errors
///
/// [`Error::UnknownVariable`] if `index` is not below `a.nvars()`; [`Error::LowDegree`] unless
/// both degrees are at least 1 and one at least 2; errors of the determinant.
///
/// ```
/// use hopf_poly::{first_subresultant, Poly};
/// // (x - 1)(x - 2) and (x - 1)(x - 3) y: the common root x = 1 = -s_0/s_1 wherever y != 0.
/// let a = Poly::parse("x^2 - 3*x + 2").unwrap();
/// let b = Poly::parse_in("(x^2 - 4*x + 3)*y", a.vars()).unwrap();
/// let [s0, s1] = first_subresultant(&a, &b, 0).unwrap();
/// assert_eq!((s0.to_plain(), s1.to_plain()), ("y".to_string(), "-y".to_string()));
/// ```
pub fn first_subresultant(a: &Poly, b: &Poly, index: usize) -> Result<[Poly; 2]> {
    let (a, b, index) = aligned_at(a, b, index)?;
    let (m, n) = (a.degree(index) as usize, b.degree(index) as usize);
    if m.min(n) < 1 || m.max(n) < 2 {
        return Err(Error::LowDegree {
            variable: a.vars().names()[index].clone(),
            degrees: (m, n),
        });
    }
    let width = m + n - 1;
    let (ca, cb) = (a.coefficients_in(index), b.coefficients_in(index));
    let mut rows: Vec<Vec<Poly>> = (0..n - 1).map(|k| shifted_row(&ca, k, width)).collect();
    rows.extend((0..m - 1).map(|k| shifted_row(&cb, k, width)));
    // The first m + n - 3 columns, then the one of x^i.
    let leading = width - 2;
    let minor = |column: usize| -> Result<Poly> {
        let square = rows
            .iter()
            .map(|row| {
                let mut r = row[..leading].to_vec();
                r.push(row[column].clone());
                r
            })
            .collect();
        PolyMatrix::from_rows(square)?.det_bareiss()
    };
    // Column c holds x^(width - 1 - c): x^1 is column width - 2, x^0 column width - 1.
    Ok([minor(width - 1)?, minor(width - 2)?])
}

/// The coefficients `c` (ascending) of `x^k p` in a row of `width`, highest power first:
/// `p`'s leading coefficient in column `width - 1 - k - deg p`.
fn shifted_row(c: &[Poly], k: usize, width: usize) -> Vec<Poly> {
    let degree = c.len() - 1;
    let first = width - 1 - k - degree;
    (0..width)
        .map(|col| match col.checked_sub(first) {
            Some(i) if i <= degree => c[degree - i].clone(),
            _ => c[0].zero(),
        })
        .collect()
}
