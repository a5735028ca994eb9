//! Users' models in numbers: the compiled model, the criterion's quantities, Hopf points with
//! `alpha` and `l1`, simulation near onset, and two-parameter stability maps.

mod compiled;
mod hopf_points;
mod integrate;
mod map;
mod quantities;

pub use compiled::{CompiledModel, ModelForms};
pub use hopf_points::{HopfKind, HopfSearch, ModelHopfPoint, ModelHopfSolver};
pub use integrate::{dopri5, integrate, onset_check, OnsetCheck, Samples, Solution};
pub use map::{
    eigen_map, stability_map, MapAxis, MapEvaluator, MapPoint, PointStatus, StabilityMap,
    ZERO_TOLERANCE,
};
pub use quantities::{numeric_quantities, CompiledQuantities, Quantities};
