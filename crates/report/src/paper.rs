//! The report of the paper's reproduction: every equation and number of Cao & Yao (2019) with
//! the paper's value, ours, the relative difference and the verdict, as wrapped text, Markdown
//! tables or JSON.

use hopf_paper::reproduction::SECTIONS;
use hopf_paper::{Figure, Reproduction};

use crate::schema::paper::PaperJson;
use crate::to_json_text;

/// The report as the JSON document.
pub fn json(report: &Reproduction) -> String {
    to_json_text(&PaperJson::of(report))
}

/// The closing line of the text and Markdown reports.
fn summary_line(report: &Reproduction) -> String {
    let counts: Vec<String> = report
        .summary
        .iter()
        .map(|(s, n)| format!("{n} {}", s.as_str()))
        .collect();
    format!(
        "{} checks: {} (each difference explained).\n",
        report.checks.len(),
        counts.join(", ")
    )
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

/// The report as text wrapped at `width` characters.
pub fn text(report: &Reproduction, width: usize) -> String {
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
        for c in report.in_section(section) {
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
    out += &summary_line(report);
    out
}

/// A figure as plain text (no Markdown quoting).
fn plain_figure(f: &Figure) -> String {
    match f {
        Figure::Text(t) => t.clone(),
        other => figure_text(other),
    }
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

/// The report as Markdown tables, one per section.
pub fn markdown(report: &Reproduction) -> String {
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
        for c in report.in_section(section) {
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
    out += &summary_line(report);
    out
}
