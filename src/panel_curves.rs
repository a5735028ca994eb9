//! The heated panel's curve diagram for `hopf curves` and `hopf regions --curves`: the panel
//! written as a model (`hopf_panel::panel_as_model`) and given to
//! `hopf_model::hopf_curves_within` under the panel's homogeneity; and, where the curves are not
//! traced, the window's end (`hopf_panel::window_end`).

use hopf_model::{hopf_curves_within, CurveDiagram, CurveRequest, Model};

use crate::failure::Failure;
use crate::range::shown;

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

/// The Bogdanov-Takens points of the flat panel in `window`'s box, checked at its `p2` (given
/// as `p2_text` by `--p2`: the one input the library checks that the flags do not, its sign).
pub fn panel_window_end(
    window: &hopf_report::window_end::WindowBox,
    p2_text: &str,
) -> Result<Vec<hopf_panel::window_end::BogdanovTakensPoint>, Failure> {
    use hopf_panel::window_end::bogdanov_takens_points;
    bogdanov_takens_points(window.modes, window.r_t, window.p1, window.p2).map_err(|e| match e {
        hopf_panel::Error::OutOfRange { ref name, .. } if name == "p2" => {
            Failure::input(format!("--p2 {:?}: {e}", shown(p2_text)))
        }
        other => other.into(),
    })
}
