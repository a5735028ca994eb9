//! `PolyMatrix`: a dense matrix of polynomials over one shared variable map.

use num_rational::BigRational;
use num_traits::One;

use crate::error::{Error, Result};
use crate::poly::Poly;
use crate::vars::VarMap;

/// A dense row-major matrix of polynomials: made by [`PolyMatrix::from_rows`],
/// [`PolyMatrix::from_fn`] or read by [`PolyMatrix::parse_text`]; determinants by Bareiss,
/// Berkowitz or Laplace expansion.
///
/// **Invariant:** `rows * cols` entries, every one written over the same `VarMap` (`vars`).
#[derive(Clone, Debug)]
pub struct PolyMatrix {
    rows: usize,
    cols: usize,
    vars: VarMap,
    entries: Vec<Poly>,
}

impl PolyMatrix {
    /// A matrix from rows of entries; the entries' variable maps are merged into one (their
    /// union, in order of first appearance).
    ///
    /// # Errors
    ///
    /// [`Error::EmptyMatrix`] for no rows or an empty first row, [`Error::RaggedMatrix`] for the
    /// first row whose length differs from the first row's.
    pub fn from_rows(rows: Vec<Vec<Poly>>) -> Result<PolyMatrix> {
        let first = rows.first().ok_or(Error::EmptyMatrix)?;
        let cols = first.len();
        if cols == 0 {
            return Err(Error::EmptyMatrix);
        }
        if let Some((r, row)) = rows.iter().enumerate().find(|(_, row)| row.len() != cols) {
            return Err(Error::RaggedMatrix {
                row: r + 1,
                expected: cols,
                found: row.len(),
            });
        }
        let vars = rows
            .iter()
            .flatten()
            .fold(VarMap::empty(), |acc, p| acc.union(p.vars()));
        let nrows = rows.len();
        let entries = rows
            .into_iter()
            .flatten()
            .map(|p| p.with_vars(&vars).expect("union holds every variable"))
            .collect();
        Ok(PolyMatrix {
            rows: nrows,
            cols,
            vars,
            entries,
        })
    }

    /// The `n x n` matrix `f(r, c)` (0-based) over `vars`: each entry is rewritten over `vars`.
    ///
    /// # Panics
    ///
    /// When an entry uses a variable that `vars` lacks.
    pub fn from_fn(n: usize, vars: &VarMap, mut f: impl FnMut(usize, usize) -> Poly) -> PolyMatrix {
        let entries = (0..n * n)
            .map(|k| {
                f(k / n, k % n)
                    .with_vars(vars)
                    .expect("entry uses a variable outside the map")
            })
            .collect();
        PolyMatrix {
            rows: n,
            cols: n,
            vars: vars.clone(),
            entries,
        }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// The shared variable map.
    pub fn vars(&self) -> &VarMap {
        &self.vars
    }

    /// Entry at row `r`, column `c` (0-based). Panics if out of range.
    pub fn get(&self, r: usize, c: usize) -> &Poly {
        assert!(r < self.rows && c < self.cols, "matrix index out of range");
        &self.entries[r * self.cols + c]
    }

    /// All entries, row by row.
    pub fn entries(&self) -> &[Poly] {
        &self.entries
    }

    /// The size `n` of a square `n x n` matrix; [`Error::NotSquare`] otherwise.
    pub fn require_square(&self) -> Result<usize> {
        if self.rows == self.cols {
            Ok(self.rows)
        } else {
            Err(Error::NotSquare {
                rows: self.rows,
                cols: self.cols,
            })
        }
    }

    /// The same matrix over another variable map; [`Error::UnknownVariable`] when an entry uses
    /// a variable that `vars` lacks.
    pub fn with_vars(&self, vars: &VarMap) -> Result<PolyMatrix> {
        let entries = self
            .entries
            .iter()
            .map(|p| p.with_vars(vars))
            .collect::<Result<_>>()?;
        Ok(PolyMatrix {
            vars: vars.clone(),
            entries,
            ..*self
        })
    }

    /// Each entry mapped through `f`, which must return polynomials over the matrix's variable
    /// map (the invariant; unchecked).
    pub fn map(&self, f: impl FnMut(&Poly) -> Poly) -> PolyMatrix {
        PolyMatrix {
            entries: self.entries.iter().map(f).collect(),
            vars: self.vars.clone(),
            ..*self
        }
    }

    /// Each entry mapped through the fallible `f` (which must keep the variable map, as for
    /// [`PolyMatrix::map`]); the first error is returned.
    pub fn try_map<E>(
        &self,
        f: impl FnMut(&Poly) -> std::result::Result<Poly, E>,
    ) -> std::result::Result<PolyMatrix, E> {
        Ok(PolyMatrix {
            entries: self
                .entries
                .iter()
                .map(f)
                .collect::<std::result::Result<_, E>>()?,
            vars: self.vars.clone(),
            ..*self
        })
    }

    /// The leading principal `k x k` submatrix (the top-left block). Panics if `k` exceeds the
    /// number of rows or columns.
    pub fn leading(&self, k: usize) -> PolyMatrix {
        PolyMatrix::from_fn(k, &self.vars, |r, c| self.get(r, c).clone())
    }

    /// The matrix without row `r` and column `c` (0-based, in range), for a square matrix of
    /// size at least 1.
    pub fn minor_matrix(&self, r: usize, c: usize) -> PolyMatrix {
        let n = self.rows - 1;
        PolyMatrix::from_fn(n, &self.vars, |i, j| {
            self.get(i + usize::from(i >= r), j + usize::from(j >= c))
                .clone()
        })
    }

    /// `(L * self, L)` with `L` the least common multiple of every coefficient's denominator, so
    /// that the scaled matrix has integer coefficients (its arithmetic then skips gcds). A
    /// `k x k` minor of the scaled matrix is `L^k` times the original minor, and so is the
    /// coefficient `c_k` of its characteristic polynomial.
    ///
    /// ```
    /// let a = hopf_poly::PolyMatrix::parse_text("x/2, 1\n1/3, y", &[]).unwrap();
    /// let (scaled, l) = a.integer_scaled();
    /// assert_eq!(l.to_string(), "6");
    /// assert_eq!(scaled.get(0, 0).to_plain(), "3*x");
    /// assert_eq!(scaled.get(1, 0).to_plain(), "2");
    /// ```
    pub fn integer_scaled(&self) -> (PolyMatrix, BigRational) {
        let l = crate::coeff::denominator_lcm(self.entries.iter().flat_map(|p| p.coefficients()));
        let l = BigRational::from_integer(l);
        if l.is_one() {
            return (self.clone(), l);
        }
        (self.map(|p| p.scale(&l)), l)
    }

    /// Rows as vectors of entries (for algorithms that work in place).
    pub(crate) fn to_rows(&self) -> Vec<Vec<Poly>> {
        self.entries
            .chunks(self.cols)
            .map(<[Poly]>::to_vec)
            .collect()
    }
}

impl PartialEq for PolyMatrix {
    /// Equal shapes and equal entries as polynomials (variable maps may differ).
    fn eq(&self, other: &PolyMatrix) -> bool {
        self.rows == other.rows && self.cols == other.cols && self.entries == other.entries
    }
}
