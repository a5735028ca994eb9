//! The heated panel's curve diagram for `hopf curves` and `hopf regions --curves`: the panel
//! written as a model (`hopf_panel::panel_as_model`) and given to
//! `hopf_model::hopf_curves_within` under the panel's homogeneity.

use hopf_model::{hopf_curves_within, CurveDiagram, CurveRequest, Model};

use crate::failure::Failure;

/// The diagram of the `modes`-mode panel for `request`; `model_failure` words an error of the
/// curve library (given the model's name).
pub fn panel_diagram(
    modes: usize,
    request: &CurveRequest,
    model_failure: impl Fn(hopf_model::Error, &str) -> Failure,
) -> Result<CurveDiagram, Failure> {
    let panel = hopf_panel::panel_as_model(modes)?;
    let model = Model::from_toml(&panel.toml)
        .map_err(|e| Failure::from_error("the panel as a model", &e))?;
    hopf_curves_within(&model, request, Some(&panel.homogeneity))
        .map_err(|e| model_failure(e, &model.name))
}
