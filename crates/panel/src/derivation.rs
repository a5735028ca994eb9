//! The exact characteristic polynomial and Hurwitz minors of the N-mode panel, through the
//! generic derivation: pi is removed by weighted homogeneity (pi 1, p1 4, p2 2, R_T 2,
//! lambda 2) before the minors and restored after them.

use std::time::{Duration, Instant};

use hopf_derive::{derive, Algorithm, Derivation, Homogeneity, HurwitzAnalysis};

use crate::error::{Error, Result};

/// The largest number of modes the Bareiss oracle is offered for (12 s at 6 modes, growing
/// about twentyfold a mode; the modular route gives the same polynomials).
pub const MAX_BAREISS_MODES: usize = 6;

/// The Hurwitz analysis of the N-mode panel with the time each stage took.
#[derive(Clone, Debug)]
pub struct PanelAnalysis {
    /// Coefficients, minors and Liu's conditions.
    pub analysis: HurwitzAnalysis,
    /// Each stage's name and duration, in order.
    pub stages: Vec<(String, Duration)>,
}

/// The panel's characteristic polynomial, Hurwitz minors and Liu's conditions with `omega^2`
/// ([`derive_panel`], then [`HurwitzAnalysis`]); the Bareiss route is offered up to
/// [`MAX_BAREISS_MODES`] modes.
///
/// ```
/// use hopf_derive::Algorithm;
/// let a = hopf_panel::analyse_panel(2, Algorithm::Auto).unwrap();
/// assert_eq!(a.analysis.coefficients.len(), 5);
/// ```
pub fn analyse_panel(modes: usize, algorithm: Algorithm) -> Result<PanelAnalysis> {
    if algorithm == Algorithm::Bareiss && modes > MAX_BAREISS_MODES {
        return Err(Error::BareissModes {
            modes,
            max: MAX_BAREISS_MODES,
        });
    }
    let derivation = derive_panel(modes, algorithm)?;
    let mut stages = derivation.stages.clone();
    let started = Instant::now();
    let analysis = HurwitzAnalysis::from(derivation);
    stages.push((
        "Liu's conditions and omega^2 (its numerator multiplied out)".to_string(),
        started.elapsed(),
    ));
    Ok(PanelAnalysis { analysis, stages })
}
use crate::model::PanelModel;

/// The weights under which every entry of `lambda I - A` of the panel is homogeneous:
/// pi 1, p1 4, p2 2, R_T 2, lambda 2. Then `a_k` has weight `2k` and `Delta_m` weight `m(m+1)`.
pub(crate) fn panel_homogeneity() -> Homogeneity {
    Homogeneity::new("pi", &[("pi", 1), ("p1", 4), ("p2", 2), ("R_T", 2)], 2)
}

/// Derives the panel's characteristic polynomial and Hurwitz minors; the first stage is the
/// model itself (mode integrals and Jacobian).
///
/// ```
/// use hopf_derive::Algorithm;
/// let d = hopf_panel::derive_panel(2, Algorithm::Auto).unwrap();
/// assert_eq!(d.coefficients[1].to_plain(), "2*p2");
/// ```
pub fn derive_panel(modes: usize, algorithm: Algorithm) -> Result<Derivation> {
    let started = Instant::now();
    let model = PanelModel::new(modes)?;
    let built = started.elapsed();
    let mut d = derive_model(&model, algorithm)?;
    d.stages
        .insert(0, ("model: mode integrals and Jacobian".to_string(), built));
    Ok(d)
}

/// [`derive_panel`] for a model already built.
pub(crate) fn derive_model(model: &PanelModel, algorithm: Algorithm) -> Result<Derivation> {
    Ok(derive(
        &model.jacobian(),
        algorithm,
        Some(&panel_homogeneity()),
    )?)
}
