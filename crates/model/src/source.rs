//! What a model reader hands over before the exact checks: names and expressions with their
//! places in the file, and the checks on names and tables every format shares.

use crate::error::Error;
use crate::model::PI_NAME;

/// A declared name and its line.
#[derive(Clone, Debug)]
pub(crate) struct Named {
    pub name: String,
    pub line: usize,
}

/// Expression text and where it starts in the file (1-based).
#[derive(Clone, Debug)]
pub(crate) struct Located {
    pub text: String,
    pub line: usize,
    pub column: usize,
}

/// A model as read, in the reader's order, before any expression is parsed.
#[derive(Clone, Debug, Default)]
pub(crate) struct RawModel {
    pub name: String,
    pub states: Vec<Named>,
    pub parameters: Vec<Named>,
    pub roots: Vec<(Named, Located)>,
    pub equations: Vec<(Named, Located)>,
    pub equilibrium: Option<Vec<(Named, Located)>>,
    pub values: Vec<(Named, f64)>,
    /// XPPAUT `init` values (starting point of Newton's method).
    pub initial: Vec<(Named, f64)>,
    /// XPPAUT lines read past, by kind.
    pub ignored: Vec<crate::IgnoredLines>,
    /// Whether names are compared in any case (XPPAUT).
    pub case_insensitive: bool,
}

impl RawModel {
    /// Every expression text of the model.
    pub fn expressions(&self) -> impl Iterator<Item = &Located> {
        self.roots
            .iter()
            .chain(&self.equations)
            .chain(self.equilibrium.iter().flatten())
            .map(|(_, e)| e)
    }
}

/// The most states a model declares: the size of the largest matrix whose Hurwitz analysis
/// is attempted ([`hopf_derive::MAX_MATRIX_SIZE`]).
pub const MAX_STATES: usize = hopf_derive::MAX_MATRIX_SIZE;

/// Names the characteristic polynomial and the constants reserve.
const RESERVED: [(&str, &str); 2] = [
    (
        "lambda",
        "is reserved for the characteristic polynomial's variable",
    ),
    (
        PI_NAME,
        "is the built-in constant pi and cannot be declared",
    ),
];

/// Refuses names that are not identifiers, are reserved, or are declared twice.
pub(crate) fn check_names(raw: &RawModel) -> Result<(), Error> {
    if raw.states.is_empty() {
        return Err(Error::File {
            line: 1,
            message: "the model declares no states; list them in [model] states = [\"x\", ...]"
                .into(),
        });
    }
    if raw.states.len() > MAX_STATES {
        return Err(Error::TooManyStates {
            count: raw.states.len(),
            limit: MAX_STATES,
        });
    }
    let declared = raw
        .states
        .iter()
        .map(|n| (n, "a state"))
        .chain(raw.parameters.iter().map(|n| (n, "a parameter")))
        .chain(raw.roots.iter().map(|(n, _)| (n, "a root symbol")));
    let mut seen: Vec<(&str, String)> = Vec::new();
    for (n, kind) in declared {
        let place = format!("{kind}, line {}", n.line);
        if !is_identifier(&n.name) {
            return Err(Error::BadName {
                name: n.name.clone(),
                place,
                why: "is not an identifier (letters, digits and `_`, not starting with a digit)"
                    .into(),
            });
        }
        if n.name.bytes().all(|b| b == b'_') {
            return Err(Error::BadName {
                name: n.name.clone(),
                place,
                why: "is only underscores, which generated Julia code cannot read back".into(),
            });
        }
        if let Some((_, why)) = RESERVED.iter().find(|(r, _)| *r == n.name) {
            return Err(Error::BadName {
                name: n.name.clone(),
                place,
                why: (*why).into(),
            });
        }
        if let Some((_, first)) = seen.iter().find(|(s, _)| *s == n.name) {
            return Err(Error::Duplicate {
                name: n.name.clone(),
                first: first.clone(),
                second: place,
            });
        }
        seen.push((&n.name, place));
    }
    Ok(())
}

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The entries of a per-state table in the order of the states: one per state, none extra.
pub(crate) fn ordered<'a>(
    entries: &'a [(Named, Located)],
    states: &'a [Named],
    table: &'static str,
) -> Result<Vec<(&'a str, &'a Located)>, Error> {
    if let Some((n, _)) = entries
        .iter()
        .find(|(n, _)| !states.iter().any(|s| s.name == n.name))
    {
        return Err(Error::Extra {
            name: n.name.clone(),
            table,
            line: n.line,
            states: state_list(states),
        });
    }
    states
        .iter()
        .map(|s| {
            entries
                .iter()
                .find(|(n, _)| n.name == s.name)
                .map(|(_, e)| (s.name.as_str(), e))
                .ok_or_else(|| Error::Missing {
                    state: s.name.clone(),
                    table,
                })
        })
        .collect()
}

fn state_list(states: &[Named]) -> Vec<String> {
    states.iter().map(|s| s.name.clone()).collect()
}

/// The starting point of Newton's method: `init` values, 0 for a state without one.
pub(crate) fn initial_point(raw: &RawModel) -> Result<Vec<f64>, Error> {
    if let Some((n, _)) = raw
        .initial
        .iter()
        .find(|(n, _)| !raw.states.iter().any(|s| s.name == n.name))
    {
        return Err(Error::Extra {
            name: n.name.clone(),
            table: "init",
            line: n.line,
            states: state_list(&raw.states),
        });
    }
    Ok(raw
        .states
        .iter()
        .map(|s| {
            raw.initial
                .iter()
                .find(|(n, _)| n.name == s.name)
                .map_or(0.0, |(_, v)| *v)
        })
        .collect())
}

/// The default values, each naming a parameter and finite.
pub(crate) fn values(raw: &RawModel) -> Result<Vec<(String, f64)>, Error> {
    raw.values
        .iter()
        .map(|(n, v)| {
            if !raw.parameters.iter().any(|p| p.name == n.name) {
                return Err(Error::UnknownParameter {
                    name: n.name.clone(),
                    place: format!("a default value, line {}", n.line),
                    is_state: false,
                    parameters: raw.parameters.iter().map(|p| p.name.clone()).collect(),
                });
            }
            if !v.is_finite() {
                return Err(Error::File {
                    line: n.line,
                    message: format!(
                        "the value of `{}` is {v}; a finite number is needed",
                        n.name
                    ),
                });
            }
            Ok((n.name.clone(), *v))
        })
        .collect()
}
