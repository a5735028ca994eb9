//! The whole reproduction of the paper: every symbolic and numeric check, refused when a
//! difference is unexplained, with the counts of each status, in report order.

use crate::check::{Check, Section, Status};
use crate::error::{Error, Result};
use crate::example::ExampleDerivation;
use crate::identities::symbolic_checks;
use crate::report::numeric_checks;

/// The sections in report order.
pub const SECTIONS: [Section; 6] = [
    Section::Symbolic,
    Section::Numerical,
    Section::Table2,
    Section::Fit,
    Section::Nonlinear,
    Section::Conditions,
];

/// The statuses in report order.
pub const STATUSES: [Status; 4] = [
    Status::Identical,
    Status::Equivalent,
    Status::Matches,
    Status::Differs,
];

/// Every check of the paper with its summary.
#[derive(Clone, Debug)]
pub struct Reproduction {
    /// The symbolic checks, then the numeric ones.
    pub checks: Vec<Check>,
    /// How many checks have each status, in the order of [`STATUSES`].
    pub summary: [(Status, usize); 4],
}

impl Reproduction {
    /// The checks of `section`, in order.
    pub fn in_section(&self, section: Section) -> impl Iterator<Item = &Check> {
        self.checks.iter().filter(move |c| c.section == section)
    }
}

/// Runs every check; [`Error::UnexplainedDifferences`] when some check differs from the paper
/// without a reason.
pub fn reproduce() -> Result<Reproduction> {
    let mut checks = symbolic_checks()?;
    checks.extend(numeric_checks(&ExampleDerivation::new()?)?);
    let unexplained: Vec<String> = checks
        .iter()
        .filter(|c| c.is_unexplained_difference())
        .map(|c| c.id.clone())
        .collect();
    if !unexplained.is_empty() {
        return Err(Error::UnexplainedDifferences { ids: unexplained });
    }
    let summary = STATUSES.map(|s| (s, checks.iter().filter(|c| c.status == s).count()));
    Ok(Reproduction { checks, summary })
}
