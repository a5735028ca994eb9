//! `hopf-derive`: characteristic polynomials, Hurwitz minors and the Hopf conditions of any
//! polynomial matrix, and the N-mode heated-panel model of Cao & Yao (2019).
//!
//! Principal items: [`characteristic_coefficients`], [`hurwitz_minors`], [`hopf_conditions`],
//! [`hopf_frequency_squared`], [`analyse`] for any matrix; [`PanelModel`] for the panel.

mod charpoly;
mod error;
mod hurwitz;
mod panel;
mod trig;

pub use charpoly::{characteristic_coefficients, characteristic_polynomial, LAMBDA};
pub use error::{Error, Result};
pub use hurwitz::{
    analyse, hopf_conditions, hopf_frequency_squared, hurwitz_matrix, hurwitz_minors, Condition,
    HurwitzAnalysis, Relation,
};
pub use panel::{PanelModel, PANEL_PARAMETERS};
pub use trig::{integral_of_product, ModeDerivative};
