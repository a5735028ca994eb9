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
    /// Reads a matrix: each non-blank line (after removing a `#` comment) is a row, entries are
    /// separated by commas. Entries may not use any name in `reserved`. Errors name the 1-based
    /// line and column.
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
