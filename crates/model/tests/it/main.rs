//! Integration tests of `hopf-model`, one binary: the exact analysis of model files and their
//! refusals, the numerics (Hopf points, `alpha`, `l1`, simulations, maps), and the library calls
//! behind `hopf model` (error kinds, parameter values, a map's shards and merge).

mod checks;
mod curves;
mod exact;
mod jobs;
mod numeric;

/// The model file `dir/name` below the workspace root (`examples/models`,
/// `tests/data/models`), read as XPPAUT for `.ode` and as TOML otherwise.
pub fn read_model(dir: &str, name: &str) -> hopf_model::Model {
    let path = format!("{}/../../{dir}/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).expect("a model file of the repository");
    if name.ends_with(".ode") {
        hopf_model::Model::from_xpp(&text).expect("valid model")
    } else {
        hopf_model::Model::from_toml(&text).expect("valid model")
    }
}

/// The model's parameter values: those of `set`, else the file's `[values]`.
pub fn parameter_values(m: &hopf_model::Model, set: &[(&str, f64)]) -> Vec<f64> {
    m.parameters
        .iter()
        .map(|p| {
            set.iter()
                .find(|(n, _)| n == p)
                .map(|(_, v)| *v)
                .or_else(|| m.values.iter().find(|(n, _)| n == p).map(|(_, v)| *v))
                .expect("a value")
        })
        .collect()
}
