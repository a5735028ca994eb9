//! The usual subset of XPPAUT `.ode` files: `x' = ...`, `dx/dt = ...`, `par a=1, b=2`,
//! `init x=0.1`, `number c=3` (a constant, substituted), `#` comments and `done`. Any other
//! line is refused, naming it.

use crate::error::Error;
use crate::source::{Located, Named, RawModel};

/// Reads the `.ode` text into a raw model (no `[equilibrium]`: the equilibrium is numeric).
pub(crate) fn read(text: &str) -> Result<RawModel, Error> {
    let mut raw = RawModel {
        name: "XPPAUT model".into(),
        ..RawModel::default()
    };
    let mut numbers: Vec<(String, String)> = Vec::new();
    for (k, full) in text.lines().enumerate() {
        let line = k + 1;
        let content = full.split('#').next().unwrap_or("");
        let trimmed = content.trim();
        if trimmed.is_empty() {
            continue;
        }
        if trimmed == "done" {
            break;
        }
        let bad = |why: &str| Error::File {
            line,
            message: format!("`{}`: {why}", shorten(trimmed)),
        };
        let (keyword, rest) = split_keyword(trimmed);
        match keyword.to_ascii_lowercase().as_str() {
            "par" | "param" | "p" => {
                for (name, value) in assignments(rest, line)? {
                    raw.parameters.push(Named {
                        name: name.clone(),
                        line,
                    });
                    raw.values.push((Named { name, line }, value));
                }
            }
            "init" | "i" => {
                for (name, value) in assignments(rest, line)? {
                    raw.initial.push((Named { name, line }, value));
                }
            }
            "number" | "num" => {
                for (name, value) in assignments(rest, line)? {
                    numbers.push((name, format!("({value:e})")));
                }
            }
            _ => {
                let (lhs, rhs) = content
                    .split_once('=')
                    .ok_or_else(|| bad("not an equation, `par`, `init`, `number`, a comment or `done` (the XPPAUT subset hopf reads)"))?;
                let state = state_of(lhs.trim()).ok_or_else(|| {
                    bad("only `x' = ...` and `dx/dt = ...` equations are read (no auxiliary, table, function or Markov lines)")
                })?;
                let offset = lhs.len() + 1;
                let column = full[..offset].chars().count() + 1;
                raw.states.push(Named {
                    name: state.clone(),
                    line,
                });
                raw.equations.push((
                    Named { name: state, line },
                    Located {
                        text: rhs.to_string(),
                        line,
                        column,
                    },
                ));
            }
        }
    }
    for (_, e) in &mut raw.equations {
        e.text = substitute_numbers(&e.text, &numbers);
    }
    Ok(raw)
}

fn shorten(s: &str) -> String {
    if s.chars().count() <= 60 {
        s.to_string()
    } else {
        format!("{}...", s.chars().take(57).collect::<String>())
    }
}

/// `("par", "a=1, b=2")` from `par a=1, b=2`; the keyword is the first word.
fn split_keyword(line: &str) -> (&str, &str) {
    match line.find(|c: char| c.is_whitespace()) {
        Some(i) => (&line[..i], line[i..].trim()),
        None => (line, ""),
    }
}

/// `x` from `x'` or `dx/dt`.
fn state_of(lhs: &str) -> Option<String> {
    let name = lhs
        .strip_suffix('\'')
        .or_else(|| lhs.strip_prefix('d').and_then(|s| s.strip_suffix("/dt")))?
        .trim();
    (!name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'))
        .then(|| name.to_string())
}

/// `a=1, b = 2 c=3` as name-value pairs (XPPAUT separates them by commas or spaces).
fn assignments(rest: &str, line: usize) -> Result<Vec<(String, f64)>, Error> {
    let spaced = rest.replace(',', " ");
    let mut words = spaced.split_whitespace().peekable();
    let mut out = Vec::new();
    while let Some(word) = words.next() {
        let (name, value) = if let Some((n, v)) = word.split_once('=') {
            let v = if v.is_empty() {
                words.next().unwrap_or("")
            } else {
                v
            };
            (n.to_string(), v.to_string())
        } else if words.peek().is_some_and(|w| w.starts_with('=')) {
            let eq = words.next().unwrap_or("=");
            let v = if eq.len() > 1 {
                eq[1..].to_string()
            } else {
                words.next().unwrap_or("").to_string()
            };
            (word.to_string(), v)
        } else {
            return Err(Error::File {
                line,
                message: format!("`{word}` has no value; write name=value"),
            });
        };
        let number: f64 = value.parse().map_err(|_| Error::File {
            line,
            message: format!("the value of `{name}` is `{value}`, not a number"),
        })?;
        out.push((name, number));
    }
    Ok(out)
}

/// `text` with every whole-word occurrence of a `number` name replaced by its value.
fn substitute_numbers(text: &str, numbers: &[(String, String)]) -> String {
    if numbers.is_empty() {
        return text.to_string();
    }
    let mut out = String::with_capacity(text.len());
    let mut word = String::new();
    let flush = |word: &mut String, out: &mut String| {
        match numbers.iter().find(|(n, _)| n == word) {
            Some((_, v)) => out.push_str(v),
            None => out.push_str(word),
        }
        word.clear();
    };
    for c in text.chars() {
        if c.is_ascii_alphanumeric() || c == '_' {
            word.push(c);
        } else {
            flush(&mut word, &mut out);
            out.push(c);
        }
    }
    flush(&mut word, &mut out);
    out
}
