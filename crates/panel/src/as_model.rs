//! The N-mode panel written as a user's ODE model (the TOML model format of
//! `examples/models/README.md`), so that the generic two-parameter tools take it as they take
//! any model: states `q1 .. qN` and `v1 .. vN` (`q' = v`), parameters `p1, p2, R_T`, the flat
//! equilibrium at the origin, and the weighted homogeneity of [`derive_panel`](crate::derive_panel)
//! under which its exact minors are derived.

use hopf_derive::Homogeneity;
use hopf_poly::Poly;

use crate::derivation::panel_homogeneity;
use crate::error::Result;
use crate::model::PanelModel;

/// The panel as a model file's text with the homogeneity its derivation uses.
#[derive(Clone, Debug)]
pub struct PanelAsModel {
    /// The TOML model file: `v_i' = -(K q)_i - p2 v_i - F_i(q)`.
    pub toml: String,
    /// pi 1, p1 4, p2 2, R_T 2, lambda 2 (pi set to 1 in the derivation).
    pub homogeneity: Homogeneity,
}

/// The `modes`-mode panel as a model file (every entry from [`PanelModel`]'s exact integrals).
///
/// ```
/// let panel = hopf_panel::panel_as_model(2).unwrap();
/// assert!(panel.toml.contains("q1 = \"v1\""));
/// assert_eq!(panel.homogeneity.eliminated(), "pi");
/// ```
pub fn panel_as_model(modes: usize) -> Result<PanelAsModel> {
    let model = PanelModel::new(modes)?;
    let names = |prefix: &'static str| (1..=modes).map(move |i| format!("{prefix}{i}"));
    let quoted: Vec<String> = names("q")
        .chain(names("v"))
        .map(|s| format!("\"{s}\""))
        .collect();
    let mut toml = format!(
        "[model]\nname = \"heated panel, {modes} modes\"\nstates = [{}]\n\
         parameters = [\"p1\", \"p2\", \"R_T\"]\n[equations]\n",
        quoted.join(", ")
    );
    for i in 1..=modes {
        toml.push_str(&format!("q{i} = \"v{i}\"\n"));
    }
    let forces = model.cubic_forces();
    for (r, force) in forces.iter().enumerate() {
        let mut terms: Vec<String> = Vec::new();
        for c in 0..modes {
            push_product(
                &mut terms,
                model.stiffness().get(r, c),
                &format!("q{}", c + 1),
            );
            push_product(
                &mut terms,
                model.damping().get(r, c),
                &format!("v{}", c + 1),
            );
        }
        if !force.is_zero() {
            terms.push(format!("({})", force.to_plain()));
        }
        toml.push_str(&format!("v{} = \"-({})\"\n", r + 1, terms.join(" + ")));
    }
    toml.push_str("[equilibrium]\n");
    for name in names("q").chain(names("v")) {
        toml.push_str(&format!("{name} = \"0\"\n"));
    }
    Ok(PanelAsModel {
        toml,
        homogeneity: panel_homogeneity(),
    })
}

/// `(coefficient)*state` onto `terms` unless the coefficient is zero.
fn push_product(terms: &mut Vec<String>, coefficient: &Poly, state: &str) {
    if !coefficient.is_zero() {
        terms.push(format!("({})*{state}", coefficient.to_plain()));
    }
}
