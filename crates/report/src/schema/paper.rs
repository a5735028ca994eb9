//! The JSON document of `hopf paper --format json`.

use hopf_paper::{Check, Figure, Reproduction, Status};
use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};

/// Every check and the summary.
#[derive(Serialize)]
pub struct PaperJson {
    /// The checks in report order.
    pub checks: Vec<CheckJson>,
    /// How many checks have each status.
    pub summary: SummaryJson,
}

/// One check.
#[derive(Serialize)]
pub struct CheckJson {
    /// Its stable identifier, e.g. `eq24.a1`.
    pub id: String,
    /// Its section's title.
    pub section: &'static str,
    /// What the paper prints.
    pub paper: FigureJson,
    /// What hopf derives or computes.
    pub ours: FigureJson,
    /// The relative difference of numbers (`null` otherwise).
    pub rel_diff: Option<f64>,
    /// `identical`, `equivalent`, `matches` or `differs`.
    pub status: &'static str,
    /// Why, how, and under which condition.
    pub note: String,
    /// Further named figures, each its own key after `note`.
    #[serde(flatten)]
    pub extra: ExtraFigures,
}

/// A figure: `null`, a number, a list of `[re, im]` pairs, or text.
#[derive(Serialize)]
#[serde(untagged)]
pub enum FigureJson {
    /// None given.
    Null,
    /// A number.
    Number(f64),
    /// Complex numbers as `[re, im]`.
    Pairs(Vec<[f64; 2]>),
    /// Text (a polynomial, a condition).
    Text(String),
}

/// Named figures, serialised as keys of the enclosing object in their order.
pub struct ExtraFigures(pub Vec<(String, FigureJson)>);

impl Serialize for ExtraFigures {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (key, figure) in &self.0 {
            map.serialize_entry(key, figure)?;
        }
        map.end()
    }
}

/// The counts of each status.
#[derive(Serialize)]
pub struct SummaryJson {
    /// Checks with the same polynomial.
    pub identical: usize,
    /// Checks equal under a stated condition.
    pub equivalent: usize,
    /// Checks matching to the printed digits.
    pub matches: usize,
    /// Checks that differ (each explained).
    pub differs: usize,
}

impl FigureJson {
    fn of(f: &Figure) -> FigureJson {
        match f {
            Figure::Null => FigureJson::Null,
            Figure::Number(x) => FigureJson::Number(*x),
            Figure::Pairs(ps) => FigureJson::Pairs(ps.clone()),
            Figure::Text(t) => FigureJson::Text(t.clone()),
        }
    }
}

impl CheckJson {
    fn of(c: &Check) -> CheckJson {
        CheckJson {
            id: c.id.clone(),
            section: c.section.title(),
            paper: FigureJson::of(&c.paper),
            ours: FigureJson::of(&c.ours),
            rel_diff: c.rel_diff,
            status: c.status.as_str(),
            note: c.note.clone(),
            extra: ExtraFigures(
                c.extra
                    .iter()
                    .map(|(k, v)| (k.clone(), FigureJson::of(v)))
                    .collect(),
            ),
        }
    }
}

impl PaperJson {
    /// The document of the reproduction.
    pub fn of(r: &Reproduction) -> PaperJson {
        let count = |status: Status| {
            r.summary
                .iter()
                .find(|(s, _)| *s == status)
                .map_or(0, |(_, n)| *n)
        };
        PaperJson {
            checks: r.checks.iter().map(CheckJson::of).collect(),
            summary: SummaryJson {
                identical: count(Status::Identical),
                equivalent: count(Status::Equivalent),
                matches: count(Status::Matches),
                differs: count(Status::Differs),
            },
        }
    }
}
