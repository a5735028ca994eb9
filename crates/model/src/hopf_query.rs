//! The Hopf points of a model along one parameter as one call: the exact analysis where the
//! equilibrium is exact, the search, and, if asked, the simulation just past each
//! supercritical onset against the normal form's amplitude (its numeric policy lives here).

use crate::error::{Error, Result};
use crate::hopf_points::{HopfSearch, ModelHopfPoint, ModelHopfSolver, RejectedCandidate};
use crate::integrate::{onset_check, OnsetCheck};
use crate::model::Model;
use hopf_eval::HopfKind;

/// The end of the default search range `(-SEARCH_LIMIT, SEARCH_LIMIT)`.
pub const SEARCH_LIMIT: f64 = 1e9;

/// The simulated point's distance past onset, relative to `max(|mu_H|, 1)`: close enough for
/// the normal form, far enough for the cycle to grow in a bounded time.
const ONSET_OFFSET: f64 = 0.005;

/// How many growth times `1 / (alpha offset)` the simulation settles for before its last 20
/// periods are measured.
const SETTLE_RATES: f64 = 25.0;

/// What to search: along which parameter, at which values of the others, where, and whether
/// to simulate.
#[derive(Clone, Debug)]
pub struct HopfQuery {
    /// The searched parameter's index.
    pub parameter: usize,
    /// Every parameter's value (the searched one's is ignored).
    pub values: Vec<f64>,
    /// The open interval searched; finite, its ends in increasing order.
    pub range: (f64, f64),
    /// Whether to simulate just past each supercritical point.
    pub simulate: bool,
    /// The term budget of the exact analysis.
    pub max_terms: f64,
}

impl HopfQuery {
    /// A search along `parameter` at `values` over `(-SEARCH_LIMIT, SEARCH_LIMIT)`, without
    /// simulation or term budget.
    pub fn new(parameter: usize, values: Vec<f64>) -> HopfQuery {
        HopfQuery {
            parameter,
            values,
            range: (-SEARCH_LIMIT, SEARCH_LIMIT),
            simulate: false,
            max_terms: f64::INFINITY,
        }
    }
}

/// A Hopf point and, if one was asked and the point is supercritical, its onset check or why
/// the simulation failed.
#[derive(Clone, Debug)]
pub struct HopfReport {
    /// The point.
    pub point: ModelHopfPoint,
    /// The simulation just past it.
    pub onset: Option<Result<OnsetCheck, Error>>,
}

/// Every Hopf point of a query and the roots of `Delta_(n-1)` that are none, with why.
#[derive(Clone, Debug)]
pub struct HopfFindings {
    /// The Hopf points, in increasing order of the parameter (possibly none).
    pub points: Vec<HopfReport>,
    /// The candidates dropped, with their reasons.
    pub rejected: Vec<RejectedCandidate>,
}

/// Every Hopf point of `query`, in increasing order of the parameter (possibly none), and the
/// candidates dropped. `Err(BadRange)` for an empty or infinite range; the exact analysis'
/// errors (its budget passed) are bad input; a family of centres or a failed search is no
/// result.
pub fn find_hopf_points(model: &Model, query: &HopfQuery) -> Result<HopfFindings> {
    let (lo, hi) = query.range;
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(Error::BadRange { lo, hi });
    }
    let analysis = match model.exact_equilibrium() {
        Ok(_) => Some(model.analyse(query.max_terms)?),
        Err(_) => None,
    };
    let mut solver = ModelHopfSolver::new(model, analysis.as_ref())?;
    let search = HopfSearch {
        parameter: query.parameter,
        values: query.values.clone(),
        lo,
        hi,
    };
    let found = solver.search(&search)?;
    let points = found
        .points
        .into_iter()
        .map(|point| {
            let onset = (query.simulate && point.kind == HopfKind::Supercritical).then(|| {
                let offset = ONSET_OFFSET * point.value.abs().max(1.0) * point.alpha.signum();
                onset_check(
                    solver.compiled(),
                    &point,
                    query.parameter,
                    offset,
                    SETTLE_RATES,
                )
            });
            HopfReport { point, onset }
        })
        .collect();
    Ok(HopfFindings {
        points,
        rejected: found.rejected,
    })
}
