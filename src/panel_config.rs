//! Reading a panel configuration file for `flutter --config` and `sweep`, and turning every
//! error about it into one sentence naming the file, the line (where known) and the key.

use std::path::{Path, PathBuf};

use hopf_panel::config::{line_of_key, ConfigTable};
use hopf_panel::Error;

use crate::failure::Failure;
use crate::inputs::read_input_file;
use crate::range::shown;

/// A configuration file, read and parsed (its values not yet checked).
pub struct LoadedConfig {
    /// Where it came from.
    pub path: PathBuf,
    text: String,
    /// Its TOML.
    pub table: ConfigTable,
}

impl LoadedConfig {
    /// Reads and parses `path` (syntax, unknown keys, types).
    pub fn load(path: &Path) -> Result<LoadedConfig, Failure> {
        let text = read_input_file(path, "configuration file")?;
        let table = ConfigTable::parse(&text).map_err(|e| failure(path, &text, e))?;
        Ok(LoadedConfig {
            path: path.to_path_buf(),
            text,
            table,
        })
    }

    /// A digest of the file's text ([`hopf_jobs::text_digest`]): shards record it, and a merge
    /// refuses shards of different configurations.
    pub fn digest(&self) -> String {
        hopf_jobs::text_digest(&self.text)
    }

    /// The failure for an error about this file (see [`failure`]).
    pub fn failure(&self, e: Error) -> Failure {
        failure(&self.path, &self.text, e)
    }
}

/// Bad input (exit 2) for anything wrong with the file or its values, no result (exit 1) when a
/// valid panel has no flutter point; prefixed with `path:line`.
fn failure(path: &Path, text: &str, e: Error) -> Failure {
    let at = |line: Option<usize>| match line {
        Some(l) => format!("{}:{l}", path.display()),
        None => path.display().to_string(),
    };
    match e {
        Error::Config { line, message } => {
            Failure::Input(format!("{}: {}", at(line), shorten_words(&message)))
        }
        Error::OutOfRange {
            ref name,
            ref allowed,
            ..
        } => {
            let line = line_of_key(text, name);
            let typed = line
                .and_then(|l| typed_value(text, l))
                .unwrap_or_else(|| e.to_string());
            Failure::Input(format!(
                "{}: {name} = {} is not allowed: it must be {allowed}",
                at(line),
                shown(&typed)
            ))
        }
        Error::CriterionDoesNotApply(m) => Failure::Input(format!("{}: {m}", at(None))),
        other => Failure::NoResult(format!("{}: {other}", at(None))),
    }
}

/// The value on line `line` (1-based) of `text` as typed: after `=`, before a `#` comment.
fn typed_value(text: &str, line: usize) -> Option<String> {
    let l = text.lines().nth(line - 1)?;
    let (_, value) = l.split_once('=')?;
    let value = value.split('#').next().unwrap_or(value).trim();
    (!value.is_empty()).then(|| value.to_string())
}

/// `message` with every word longer than 80 characters cut (a huge value in the file must not
/// become a huge line on stderr).
fn shorten_words(message: &str) -> String {
    message.split(' ').map(shown).collect::<Vec<_>>().join(" ")
}
