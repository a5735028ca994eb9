//! The JSON documents of `hopf model`: the exact analysis (`--format json`) and the Hopf points
//! (`--hopf --format json`). Keys are the field names; polynomials are SymPy strings.

use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};

/// `hopf model FILE --format json`: the Hurwitz analysis of `D J`, then the model and its
/// Jacobian.
#[derive(Serialize)]
pub struct ModelAnalysisJson {
    /// The Hurwitz analysis of `D J` (the keys of `hopf hurwitz --format json`: `variables`,
    /// `charpoly`, `hurwitz`, `hopf`), first.
    #[serde(flatten)]
    pub hurwitz: serde_json::Value,
    /// The model's name.
    pub model: String,
    /// The state variables, in order.
    pub states: Vec<String>,
    /// The parameters, in order.
    pub parameters: Vec<String>,
    /// `J_ij = d f_i / d x_j` at the equilibrium, row by row; a quotient is
    /// `(numerator)/(denominator)`.
    pub jacobian: Vec<Vec<String>>,
    /// The common denominator `D` cleared from `J` (`1` if none).
    pub denominator: String,
    /// The signs assumed (`d > 0` for each factor of `D`, `s > 0 with s^2 = ...` for each root
    /// symbol), under which the quantities of `D J` have the signs of `J`'s.
    pub assumptions: Vec<String>,
}

/// `hopf model FILE --hopf P --format json`.
#[derive(Serialize)]
pub struct HopfPointsJson {
    /// The Hopf points, in increasing order of the parameter.
    pub points: Vec<HopfPointJson>,
    /// The roots of `Delta_(n-1)` that are not Hopf points, with why (left out when none).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub rejected: Vec<RejectedJson>,
}

/// A root of `Delta_(n-1)` dropped by the checks.
#[derive(Serialize)]
pub struct RejectedJson {
    /// The parameter's value.
    pub value: f64,
    /// Why it is not a Hopf point.
    pub reason: String,
}

/// One Hopf point.
#[derive(Serialize)]
pub struct HopfPointJson {
    /// The searched parameter's name.
    pub parameter: String,
    /// Its value at the point.
    pub value: f64,
    /// The frequency from Liu's `omega^2`.
    pub omega: f64,
    /// `d Re(lambda) / d parameter` (0 where not transversal).
    pub alpha: f64,
    /// Whether the pair crosses the axis transversally (`|alpha|` above `1e-8 |dJ/dmu|`).
    pub transversal: bool,
    /// Kuznetsov's first Lyapunov coefficient `Re(c1) / omega`.
    pub l1: f64,
    /// `supercritical`, `subcritical` or `degenerate`.
    pub kind: &'static str,
    /// The eigenvalues with positive real part there besides the pair (0: a Hopf point of a
    /// stable equilibrium).
    pub unstable_roots: usize,
    /// The equilibrium there, state by state (an object in the model's order of states).
    pub equilibrium: StateValues,
    /// `c1` as `[re, im]`.
    pub c1: [f64; 2],
    /// The Jacobian's eigenvalue nearest `i omega`, as `[re, im]` (the cross-check).
    pub eigenvalue: [f64; 2],
    /// The keys above written `null` (not finite numbers), each with why; left out when none.
    #[serde(skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub undefined: std::collections::BTreeMap<&'static str, &'static str>,
    /// With `--simulate`, at a supercritical point: the simulation just past it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub simulation: Option<SimulationJson>,
}

/// The simulation just past a supercritical Hopf point, or why it failed.
#[derive(Serialize)]
#[serde(untagged)]
pub enum SimulationJson {
    /// The simulation settled (or ran to its end).
    Done {
        /// The parameter value simulated.
        value: f64,
        /// The state compared.
        state: String,
        /// The normal form's amplitude of that state.
        predicted_amplitude: f64,
        /// Half its peak-to-peak range over the last 20 periods.
        simulated_amplitude: f64,
        /// Whether that range changed by less than 1% between the two halves of those periods.
        settled: bool,
    },
    /// The simulation failed.
    Failed {
        /// Why.
        error: String,
    },
}

/// Values by state name, written as one JSON object in the given order.
pub struct StateValues(pub Vec<(String, f64)>);

impl Serialize for StateValues {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (name, value) in &self.0 {
            map.serialize_entry(name, value)?;
        }
        map.end()
    }
}
