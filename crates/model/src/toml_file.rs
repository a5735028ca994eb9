//! The TOML model format: `[model]` (name, states, parameters), `[equations]`,
//! `[equilibrium]`, `[roots]` and `[values]`; unknown tables and keys are refused.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Spanned;

use crate::error::Error;
use crate::source::{Located, Named, RawModel};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ModelFile {
    model: ModelTable,
    equations: Option<BTreeMap<Spanned<String>, Spanned<String>>>,
    equilibrium: Option<BTreeMap<Spanned<String>, Spanned<String>>>,
    roots: Option<BTreeMap<Spanned<String>, Spanned<String>>>,
    values: Option<BTreeMap<Spanned<String>, Spanned<f64>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ModelTable {
    name: Option<String>,
    states: Vec<Spanned<String>>,
    #[serde(default)]
    parameters: Vec<Spanned<String>>,
}

/// 1-based line and column of byte `offset` of `text`.
pub(crate) fn position(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

/// Where a string value's content starts: after its opening quote(s), and after the newline
/// that may follow triple quotes.
fn content_start(text: &str, span: std::ops::Range<usize>) -> usize {
    let raw = &text[span.clone()];
    let quotes = if raw.starts_with("\"\"\"") || raw.starts_with("'''") {
        3
    } else {
        1
    };
    let after = span.start + quotes;
    match text[after..].chars().next() {
        Some('\n') if quotes == 3 => after + 1,
        _ => after,
    }
}

fn named(text: &str, s: &Spanned<String>) -> Named {
    Named {
        name: s.get_ref().clone(),
        line: position(text, s.span().start).0,
    }
}

fn located(text: &str, s: &Spanned<String>) -> Located {
    let (line, column) = position(text, content_start(text, s.span()));
    Located {
        text: s.get_ref().clone(),
        line,
        column,
    }
}

fn entries(
    text: &str,
    table: Option<&BTreeMap<Spanned<String>, Spanned<String>>>,
) -> Vec<(Named, Located)> {
    let mut out: Vec<(Named, Located)> = table
        .into_iter()
        .flatten()
        .map(|(k, v)| (named(text, k), located(text, v)))
        .collect();
    out.sort_by_key(|(n, _)| n.line);
    out
}

/// Reads the TOML text into a raw model.
pub(crate) fn read(text: &str) -> Result<RawModel, Error> {
    let file: ModelFile = toml::from_str(text).map_err(|e| Error::File {
        line: e.span().map_or(1, |s| position(text, s.start).0),
        message: format!(
            "{} (a model file has the tables [model], [equations], [equilibrium], [roots], [values])",
            e.message().trim_end_matches('\n')
        ),
    })?;
    if file.equations.is_none() {
        return Err(Error::File {
            line: 1,
            message: "the file has no [equations] table; give one `state = \"right-hand side\"` per state".into(),
        });
    }
    let mut values: Vec<(Named, f64)> = file
        .values
        .iter()
        .flatten()
        .map(|(k, v)| (named(text, k), *v.get_ref()))
        .collect();
    values.sort_by_key(|(n, _)| n.line);
    Ok(RawModel {
        name: file.model.name.unwrap_or_else(|| "model".into()),
        states: file.model.states.iter().map(|s| named(text, s)).collect(),
        parameters: file
            .model
            .parameters
            .iter()
            .map(|s| named(text, s))
            .collect(),
        roots: entries(text, file.roots.as_ref()),
        equations: entries(text, file.equations.as_ref()),
        equilibrium: file.equilibrium.as_ref().map(|t| entries(text, Some(t))),
        values,
        ..RawModel::default()
    })
}
