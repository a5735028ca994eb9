//! `hopf paper`: every equation and number of Cao & Yao (2019) — the paper's value, ours, the
//! relative difference and the verdict — as a wrapped text report, Markdown tables or JSON.

use std::io::IsTerminal;

use hopf_paper::example::Derivation;
use hopf_paper::identities::symbolic_checks;
use hopf_paper::report::numeric_checks;
use hopf_paper::{Check, Figure, Section, Status};
use serde_json::{json, Map, Value};

use crate::cli::{PaperArgs, ReportFormat};
use crate::failure::{Failure, Outcome};

/// Runs every check and renders the report.
pub fn run(args: &PaperArgs) -> Outcome {
    let internal = |e: &dyn std::fmt::Display| {
        Failure::NoResult(format!("the paper reproduction failed: {e}"))
    };
    let mut checks = symbolic_checks().map_err(|e| internal(&e))?;
    let derivation = Derivation::new().map_err(|e| internal(&e))?;
    checks.extend(numeric_checks(&derivation).map_err(|e| internal(&e))?);
    let unexplained: Vec<&str> = checks
        .iter()
        .filter(|c| c.is_unexplained_difference())
        .map(|c| c.id.as_str())
        .collect();
    if !unexplained.is_empty() {
        return Err(Failure::NoResult(format!(
            "checks differ from the paper without explanation: {}",
            unexplained.join(", ")
        )));
    }
    let format = args.format.unwrap_or(if std::io::stdout().is_terminal() {
        ReportFormat::Text
    } else {
        ReportFormat::Markdown
    });
    Ok(match format {
        ReportFormat::Text => text(&checks, text_width()),
        ReportFormat::Markdown => markdown(&checks),
        ReportFormat::Json => json_report(&checks),
    })
}

/// The sections in report order.
const SECTIONS: [Section; 6] = [
    Section::Symbolic,
    Section::Numerical,
    Section::Table2,
    Section::Fit,
    Section::Nonlinear,
    Section::Conditions,
];

/// The statuses in report order.
const STATUSES: [Status; 4] = [
    Status::Identical,
    Status::Equivalent,
    Status::Matches,
    Status::Differs,
];

/// How many checks have each status, in the order of [`STATUSES`].
fn summary(checks: &[Check]) -> [(Status, usize); 4] {
    STATUSES.map(|s| (s, checks.iter().filter(|c| c.status == s).count()))
}

/// The closing line of the text and Markdown reports.
fn summary_line(checks: &[Check]) -> String {
    let counts: Vec<String> = summary(checks)
        .iter()
        .map(|(s, n)| format!("{n} {}", s.as_str()))
        .collect();
    format!(
        "{} checks: {} (each difference explained).\n",
        checks.len(),
        counts.join(", ")
    )
}

/// The width to wrap text to: `COLUMNS` when set (40 to 200), else 100.
fn text_width() -> usize {
    std::env::var("COLUMNS")
        .ok()
        .and_then(|c| c.parse::<usize>().ok())
        .map_or(100, |w| w.clamp(40, 200))
}

/// `text` wrapped at `width`, every line after the first indented by `indent` spaces; words
/// longer than a line are cut.
fn wrap(text: &str, width: usize, indent: usize) -> String {
    let room = width.saturating_sub(indent).max(20);
    let mut lines: Vec<String> = vec![String::new()];
    for word in text.split_whitespace() {
        let mut word: Vec<char> = word.chars().collect();
        loop {
            let line = lines.last_mut().expect("one line");
            let used = line.chars().count();
            let gap = usize::from(used > 0);
            if used + gap + word.len() <= room {
                if gap == 1 {
                    line.push(' ');
                }
                line.extend(word.iter());
                break;
            }
            if used == 0 {
                line.extend(word.drain(..room));
            }
            lines.push(String::new());
        }
    }
    lines.join(&format!("\n{}", " ".repeat(indent)))
}

fn text(checks: &[Check], width: usize) -> String {
    let mut out = wrap(
        "Cao & Yao (2019), \"Hopf Bifurcation of Heated Panels Flutter in Supersonic Flow\", reproduced by hopf. \
         Each check gives what the paper prints, what hopf derives or computes, the relative difference and a \
         status: identical (the same polynomial), equivalent (equal under the stated condition), matches (to the \
         printed digits), differs (the note explains why).",
        width,
        0,
    );
    out.push('\n');
    for section in SECTIONS {
        out += &format!(
            "\n{}\n{}\n",
            section.title(),
            "=".repeat(section.title().len())
        );
        for c in checks.iter().filter(|c| c.section == section) {
            let mut ours = plain_figure(&c.ours);
            for (k, v) in &c.extra {
                ours += &format!(" ({k}: {})", plain_figure(v));
            }
            out += &format!("\n{}  [{}]\n", c.id, c.status.as_str());
            let rows = [
                ("paper", plain_figure(&c.paper)),
                ("ours", ours),
                (
                    "rel. diff",
                    c.rel_diff.map_or("—".into(), |x| format!("{x:.2e}")),
                ),
                ("note", c.note.clone()),
            ];
            for (label, value) in rows {
                let head = format!("  {label:<10} ");
                out += &format!("{head}{}\n", wrap(&value, width, head.chars().count()));
            }
        }
    }
    out.push('\n');
    out += &summary_line(checks);
    out
}

/// A figure as plain text (no Markdown quoting).
fn plain_figure(f: &Figure) -> String {
    match f {
        Figure::Text(t) => t.clone(),
        other => figure_text(other),
    }
}

fn figure_json(f: &Figure) -> Value {
    match f {
        Figure::Null => Value::Null,
        Figure::Number(x) => json!(x),
        Figure::Pairs(ps) => json!(ps),
        Figure::Text(t) => json!(t),
    }
}

fn json_report(checks: &[Check]) -> String {
    let list: Vec<Value> = checks
        .iter()
        .map(|c| {
            let mut m = Map::new();
            m.insert("id".into(), json!(c.id));
            m.insert("section".into(), json!(c.section.title()));
            m.insert("paper".into(), figure_json(&c.paper));
            m.insert("ours".into(), figure_json(&c.ours));
            m.insert(
                "rel_diff".into(),
                c.rel_diff.map_or(Value::Null, |x| json!(x)),
            );
            m.insert("status".into(), json!(c.status.as_str()));
            m.insert("note".into(), json!(c.note));
            for (k, v) in &c.extra {
                m.insert(k.clone(), figure_json(v));
            }
            Value::Object(m)
        })
        .collect();
    let summary: Map<String, Value> = summary(checks)
        .iter()
        .map(|(s, n)| (s.as_str().to_string(), json!(n)))
        .collect();
    let mut s = serde_json::to_string_pretty(&json!({ "checks": list, "summary": summary }))
        .expect("JSON values serialise");
    s.push('\n');
    s
}

fn number_text(x: f64) -> String {
    if x == 0.0 || (1e-4..1e7).contains(&x.abs()) {
        let digits = (9 - x.abs().log10().floor().max(0.0) as usize).min(9);
        let s = format!("{x:.digits$}");
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    } else {
        format!("{x:.6e}")
    }
}

fn figure_text(f: &Figure) -> String {
    match f {
        Figure::Null => "—".into(),
        Figure::Number(x) => number_text(*x),
        Figure::Pairs(ps) => ps
            .iter()
            .map(|[re, im]| format!("{} ± {}i", number_text(*re), number_text(*im)))
            .collect::<Vec<_>>()
            .join("; "),
        Figure::Text(t) => format!("`{t}`"),
    }
}

fn cell(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

fn markdown(checks: &[Check]) -> String {
    let mut out = String::from(
        "# Cao & Yao (2019), \"Hopf Bifurcation of Heated Panels Flutter in Supersonic Flow\", reproduced by hopf\n\n\
         Each row gives what the paper prints, what hopf derives or computes, the relative difference and a status:\n\
         `identical` (the same polynomial), `equivalent` (equal under the stated condition or approximation),\n\
         `matches` (numerically, to the printed digits), `differs` (the note explains why).\n",
    );
    for section in SECTIONS {
        out += &format!(
            "\n## {}\n\n| id | paper | ours | rel. diff | status | note |\n|---|---|---|---|---|---|\n",
            section.title()
        );
        for c in checks.iter().filter(|c| c.section == section) {
            let mut ours = figure_text(&c.ours);
            for (k, v) in &c.extra {
                ours += &format!(" ({k}: {})", figure_text(v));
            }
            out += &format!(
                "| {} | {} | {} | {} | {} | {} |\n",
                c.id,
                cell(&figure_text(&c.paper)),
                cell(&ours),
                c.rel_diff.map_or("—".into(), |x| format!("{x:.2e}")),
                c.status.as_str(),
                cell(&c.note)
            );
        }
    }
    out.push('\n');
    out += &summary_line(checks);
    out
}
