//! `hopf-panel`: the heated panel in supersonic flow (Cao & Yao 2019) as a client of the
//! generic core.
//!
//! Principal items: [`PanelModel`] (the N-mode Galerkin model from exact mode integrals) and
//! [`derive_panel`] (its characteristic polynomial and Hurwitz minors); [`FlutterSolver`]
//! (`p1_cr`, `omega` and `p1_div` at given `p2`, `R_T` by five [`Method`]s);
//! [`TwoModeFlutter`] (the 2-mode closed forms); SI physics ([`Panel`], [`Flow`],
//! [`PistonTheory`], the ISA [`atmosphere`]), TOML [`config`]urations, [`si_flutter`] (flutter
//! speeds) and [`sweep`]s; the convergence study ([`convergence`]); the cubic forces, the
//! Lyapunov coefficient and time integration ([`nonlinear`], [`simulate`]); where the stable
//! window ends ([`window_end`], exactly). The front ends'
//! calls: [`check_point_values`] (the bounds of `p2`, `R_T`), [`point::analyse_point`],
//! [`grid::flutter_grid`], [`lco::lco_run`], [`convergence::convergence_study`] and
//! [`analyse_panel`]; every [`Error`] says its [`Error::kind`].
//!
//! ```
//! let model = hopf_panel::PanelModel::new(2).unwrap();
//! assert_eq!(model.jacobian().rows(), 4);
//! ```

#![deny(missing_docs)]

mod as_model;
pub mod atmosphere;
mod bounds;
pub mod buckled;
mod closed_form;
pub mod config;
pub mod convergence;
mod cubic;
mod derivation;
pub mod dynamics;
mod error;
mod flutter;
pub mod formulas;
#[allow(missing_docs)]
pub mod generated;
pub mod grid;
pub mod lco;
mod model;
pub mod nonlinear;
mod physical;
pub mod point;
pub mod regions;
pub mod si_flutter;
pub mod simulate;
pub mod sweep;
mod trig;
pub mod window_end;

pub use as_model::{panel_as_model, PanelAsModel};
pub use bounds::{
    check_p1_values, check_point_values, PointBound, Quantity, MAX_P2, MAX_R_T, MIN_P2,
};
pub use closed_form::TwoModeFlutter;
pub use derivation::{analyse_panel, derive_panel, PanelAnalysis, MAX_BAREISS_MODES};
pub use error::{Error, NoFlutterSpeed, Result};
pub use flutter::{
    criterion_r_t_bound, criterion_r_t_limit, FlutterPoint, FlutterSolver, Method, MAX_P1,
};
pub use model::{PanelModel, PanelPoint, MAX_MODEL_MODES, MAX_MODES, PANEL_PARAMETERS};
pub use physical::{flutter_speed, Flow, Panel, PistonTheory};
