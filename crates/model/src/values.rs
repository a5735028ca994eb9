//! A model's parameter values: its defaults (`[values]`, XPPAUT `par`) overridden by
//! `name=value` assignments given by the caller.

use crate::error::{Error, Result};
use crate::model::Model;

impl Model {
    /// Every parameter's value, in order: the model's default, or the last of `assignments`
    /// (`name=value` items) that names it. The parameters at the indices `free` may lack a value
    /// (they are the ones searched or mapped; theirs is `NaN` then). `place` says where the
    /// assignments come from, for the error that names an unknown parameter.
    ///
    /// ```
    /// let model = hopf_model::Model::from_toml(r#"
    /// [model]
    /// states = ["x"]
    /// parameters = ["a", "b"]
    /// [equations]
    /// x = "a - b*x"
    /// [equilibrium]
    /// x = "a/b"
    /// [values]
    /// a = 1
    /// "#).unwrap();
    /// assert_eq!(model.parameter_values(&["b = 2".into()], "the call", &[]).unwrap(), [1.0, 2.0]);
    /// assert!(model.parameter_values(&[], "the call", &[]).is_err()); // b has no value
    /// assert!(model.parameter_values(&[], "the call", &[1]).unwrap()[1].is_nan());
    /// ```
    pub fn parameter_values(
        &self,
        assignments: &[String],
        place: &str,
        free: &[usize],
    ) -> Result<Vec<f64>> {
        let mut values: Vec<Option<f64>> = self
            .parameters
            .iter()
            .map(|p| self.values.iter().find(|(n, _)| n == p).map(|(_, v)| *v))
            .collect();
        for item in assignments {
            let (name, text) = item
                .split_once('=')
                .ok_or_else(|| Error::NotAnAssignment { item: item.clone() })?;
            let k = self.parameter_index(name.trim(), place)?;
            let v: f64 = text
                .trim()
                .parse()
                .ok()
                .filter(|v: &f64| v.is_finite())
                .ok_or_else(|| Error::NotFinite {
                    item: item.clone(),
                    value: text.to_string(),
                })?;
            values[k] = Some(v);
        }
        values
            .iter()
            .enumerate()
            .map(|(k, v)| match v {
                Some(v) => Ok(*v),
                None if free.contains(&k) => Ok(f64::NAN),
                None => Err(Error::NoValue {
                    parameter: self.parameters[k].clone(),
                }),
            })
            .collect()
    }
}
