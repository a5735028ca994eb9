//! `hopf paper`: every equation and number of Cao & Yao (2019) — the paper's value, ours, the
//! relative difference and the verdict — as Markdown tables or JSON.

use hopf_derive::paper::identities::symbolic_checks;
use hopf_derive::{Check, Figure, Section, Status};
use hopf_eval::paper_example::Derivation;
use hopf_eval::paper_report::numeric_checks;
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
    Ok(match args.format {
        ReportFormat::Markdown => markdown(&checks),
        ReportFormat::Json => json_report(&checks),
    })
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
    let mut s =
        serde_json::to_string_pretty(&json!({ "checks": list })).expect("JSON values serialise");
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
    let sections = [
        Section::Symbolic,
        Section::Numerical,
        Section::Table2,
        Section::Fit,
        Section::Nonlinear,
        Section::Conditions,
    ];
    for section in sections {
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
    let count = |s: Status| checks.iter().filter(|c| c.status == s).count();
    out += &format!(
        "\n{} checks: {} identical, {} equivalent, {} matches, {} differs (each explained).\n",
        checks.len(),
        count(Status::Identical),
        count(Status::Equivalent),
        count(Status::Matches),
        count(Status::Differs)
    );
    out
}
