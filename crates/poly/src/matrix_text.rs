//! Reading a matrix from text: one row per line, entries separated by commas, `#` comments.

use crate::error::{Error, Result};
use crate::matrix::PolyMatrix;
use crate::poly::Poly;
use crate::vars::VarMap;

/// Column (1-based, in characters) of the first whole-word occurrence of `word` in `text`.
fn word_column(text: &str, word: &str) -> Option<usize> {
    let is_ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut from = 0;
    while let Some(found) = text[from..].find(word) {
        let start = from + found;
        let end = start + word.len();
        let before_ok = text[..start]
            .chars()
            .next_back()
            .is_none_or(|c| !is_ident(c));
        let after_ok = text[end..].chars().next().is_none_or(|c| !is_ident(c));
        if before_ok && after_ok {
            return Some(text[..start].chars().count() + 1);
        }
        from = end;
    }
    None
}

impl PolyMatrix {
    /// Reads a square matrix: each non-blank line (after removing a `#` comment) is a row,
    /// entries are separated by commas, and each entry is a polynomial in the syntax of
    /// [`Poly::parse`]. The variable map lists the names in order of first use (row by row).
    /// Entries may not use any name in `reserved` (the caller's own variable, such as the
    /// characteristic polynomial's).
    ///
    /// # Errors
    ///
    /// - [`Error::Parse`], with the 1-based line and column in `text`: an entry that is not a
    ///   polynomial, a reserved name (at the name), or a row with a different number of entries
    ///   from the first row (at column 1 of that row);
    /// - [`Error::EmptyMatrix`] when no line has an entry;
    /// - [`Error::NotSquare`] when the rows agree in length but the matrix is not square.
    ///
    /// ```
    /// use hopf_poly::{Error, PolyMatrix};
    /// // A damped oscillator x'' + mu x' + x = 0 as a first-order system.
    /// let m = PolyMatrix::parse_text("0, 1\n-1, -mu  # damping mu\n", &["lambda"]).unwrap();
    /// assert_eq!((m.rows(), m.cols()), (2, 2));
    /// assert_eq!(m.vars().names(), ["mu"]);
    /// // det(lambda I - m) = lambda^2 + mu lambda + 1.
    /// let c: Vec<String> = m.charpoly_berkowitz().unwrap().iter().map(|p| p.to_plain()).collect();
    /// assert_eq!(c, ["1", "mu", "1"]);
    /// // A ragged matrix: the error is at the start of the short row.
    /// let Err(Error::Parse { line, column, message }) = PolyMatrix::parse_text("1, 2\n3\n", &[])
    /// else {
    ///     panic!("row 2 is short")
    /// };
    /// assert_eq!((line, column), (2, 1));
    /// assert!(message.starts_with("row 2 has 1 entries but the first row has 2"), "{message}");
    /// // A reserved name, at its column.
    /// assert!(matches!(
    ///     PolyMatrix::parse_text("0, 1\n-1, lambda", &["lambda"]),
    ///     Err(Error::Parse { line: 2, column: 5, .. })
    /// ));
    /// ```
    pub fn parse_text(text: &str, reserved: &[&str]) -> Result<PolyMatrix> {
        let mut rows: Vec<Vec<Poly>> = Vec::new();
        let mut first_len = None;
        let mut vars = VarMap::empty();
        for (index, raw) in text.lines().enumerate() {
            let line_no = index + 1;
            let content = raw.split('#').next().unwrap_or("");
            if content.trim().is_empty() {
                continue;
            }
            let mut row = Vec::new();
            let mut column = 1;
            for piece in content.split(',') {
                let entry = Poly::parse_at(piece, &vars, line_no, column)?;
                if let Some(name) = reserved.iter().find(|r| entry.vars().index_of(r).is_some()) {
                    let at = column - 1 + word_column(piece, name).unwrap_or(1);
                    return Err(Error::Parse {
                        line: line_no,
                        column: at,
                        message: format!(
                            "`{name}` is reserved (it is the characteristic polynomial's \
                             variable); rename this variable"
                        ),
                    });
                }
                vars = entry.vars().clone();
                row.push(entry);
                column += piece.chars().count() + 1;
            }
            let expected = *first_len.get_or_insert(row.len());
            if row.len() != expected {
                return Err(Error::Parse {
                    line: line_no,
                    column: 1,
                    message: format!(
                        "row {} has {} entries but the first row has {expected}; every row \
                         needs the same number of comma-separated entries",
                        rows.len() + 1,
                        row.len()
                    ),
                });
            }
            rows.push(row);
        }
        if rows.is_empty() {
            return Err(Error::EmptyMatrix);
        }
        let m = PolyMatrix::from_rows(rows)?;
        m.require_square()?;
        Ok(m)
    }
}
