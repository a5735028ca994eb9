//! `Check`: one comparison of a paper's figure or formula with ours, as the `paper` report lists it.

/// How a figure of the paper compares with ours.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// The same polynomial (or matrix) exactly.
    Identical,
    /// Equal under a stated condition or approximation (the note says which).
    Equivalent,
    /// Numerically equal to the printed digits.
    Matches,
    /// Not equal; the note explains.
    Differs,
}

impl Status {
    /// The name used in reports.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Identical => "identical",
            Status::Equivalent => "equivalent",
            Status::Matches => "matches",
            Status::Differs => "differs",
        }
    }
}

/// A value in a report.
#[derive(Clone, Debug, PartialEq)]
pub enum Figure {
    /// The paper gives none.
    Null,
    /// A number.
    Number(f64),
    /// A list of complex numbers `[re, im]`.
    Pairs(Vec<[f64; 2]>),
    /// A formula or a statement.
    Text(String),
}

/// Which part of the report a check belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Section {
    /// Symbolic identities (Eq. 9-32).
    Symbolic,
    /// The numerical example of Sec. 4.2.
    Numerical,
    /// Table 2's eigenvalues.
    Table2,
    /// Inputs the paper does not print, recovered by least squares.
    Fit,
    /// Lyapunov coefficient and limit cycles (beyond the paper).
    Nonlinear,
    /// Conditions the criterion needs (beyond the paper).
    Conditions,
}

impl Section {
    /// The heading used in reports.
    pub fn title(self) -> &'static str {
        match self {
            Section::Symbolic => "Symbolic identities",
            Section::Numerical => "Numerical example (Sec. 4.2)",
            Section::Table2 => "Table 2: eigenvalues of A",
            Section::Fit => "Fitted inputs (not printed in the paper)",
            Section::Nonlinear => "Nonlinear analysis (beyond the paper)",
            Section::Conditions => "Conditions of the criterion for this panel",
        }
    }
}

/// One line of the `paper` report.
#[derive(Clone, Debug)]
pub struct Check {
    /// Stable identifier, e.g. `eq24.a1`.
    pub id: String,
    /// Report section.
    pub section: Section,
    /// What the paper prints.
    pub paper: Figure,
    /// What we derive or compute.
    pub ours: Figure,
    /// `|ours - paper| / |paper|` for numbers (largest over lists).
    pub rel_diff: Option<f64>,
    /// The verdict.
    pub status: Status,
    /// Why, how, and under which condition.
    pub note: String,
    /// Further named figures (e.g. `simulated`).
    pub extra: Vec<(String, Figure)>,
}

impl Check {
    /// A check with no extra figures.
    pub fn new(
        id: &str,
        section: Section,
        paper: Figure,
        ours: Figure,
        status: Status,
        note: impl Into<String>,
    ) -> Check {
        let rel_diff = relative_difference(&paper, &ours);
        Check {
            id: id.to_string(),
            section,
            paper,
            ours,
            rel_diff,
            status,
            note: note.into(),
            extra: Vec::new(),
        }
    }

    /// True when the check is `differs` and nothing explains why.
    pub fn is_unexplained_difference(&self) -> bool {
        self.status == Status::Differs && self.note.trim().is_empty()
    }
}

/// Relative difference of two numbers, or the largest over two lists of complex numbers
/// (each entry relative to the modulus of the paper's entry).
pub fn relative_difference(paper: &Figure, ours: &Figure) -> Option<f64> {
    match (paper, ours) {
        (Figure::Number(p), Figure::Number(o)) => Some(rel(*p, *o)),
        (Figure::Pairs(p), Figure::Pairs(o)) if p.len() == o.len() => p
            .iter()
            .zip(o)
            .map(|(a, b)| {
                let scale = a[0].hypot(a[1]).max(f64::MIN_POSITIVE);
                (a[0] - b[0]).hypot(a[1] - b[1]) / scale
            })
            .reduce(f64::max),
        _ => None,
    }
}

fn rel(paper: f64, ours: f64) -> f64 {
    if paper == 0.0 {
        (ours - paper).abs()
    } else {
        ((ours - paper) / paper).abs()
    }
}

/// True when `ours` rounds to `paper` at the number of significant digits printed in `printed`
/// (e.g. `"1219.0157"` has 8), allowing one unit in the last printed place.
pub fn agrees_to_printed_digits(printed: &str, ours: f64) -> bool {
    let paper: f64 = printed.parse().unwrap_or(f64::NAN);
    let decimals = printed
        .split_once('.')
        .map_or(0, |(_, frac)| frac.trim_start_matches('-').len()) as i32;
    let unit = 10f64.powi(-decimals);
    (ours - paper).abs() <= unit
}
