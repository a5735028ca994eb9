//! The reports of a user's ODE model: its exact analysis at the equilibrium (text, LaTeX,
//! JSON), its Hopf points along a parameter (text, JSON), its stability map's files and
//! summaries, and the header of its generated code.

use std::path::{Path, PathBuf};

use hopf_eval::format_number;
use hopf_model::{
    map_table, HopfFindings, HopfReport, MapPlan, Model, ModelAnalysis, ModelFormulas,
    ModelHopfPoint, NumericAnalysis, PointStatus, StabilityMap,
};

use crate::grid::map_svg;
use crate::hurwitz::{json_value, render};
use crate::schema::model::{
    HopfPointJson, HopfPointsJson, ModelAnalysisJson, RejectedJson, SimulationJson, StateValues,
};
use crate::{to_json_text, Result, SymbolicFormat};

/// The sentence on the cleared denominator `D`.
fn cleared_note(analysis: &ModelAnalysis) -> String {
    match analysis.linearisation.cleared_denominator() {
        None => {
            "The Jacobian has no denominator: the quantities below are those of J itself.".into()
        }
        Some(d) => format!(
            "Denominators cleared: the quantities below are those of D*J with D = {d}, polynomials; \
             a_k(D*J) = D^k a_k(J) and Delta_k(D*J) = D^(k(k+1)/2) Delta_k(J), so where D > 0 they \
             have the signs of J's and the same zeros."
        ),
    }
}

/// The default report of a model with a numeric equilibrium (XPPAUT): the equilibrium found by
/// Newton's method, its eigenvalues and stability, the lines read past, then the exact analysis
/// of `J(x, p)` where `f(x, p) = 0`; `pointer` (the front end's words) says where to go next.
/// JSON holds the exact part; LaTeX has the rest as `%` comments.
pub fn numeric_report(
    name: &str,
    model: &Model,
    found: &NumericAnalysis,
    pointer: &str,
    format: SymbolicFormat,
) -> String {
    let pairs = |names: &[String], values: &[f64]| -> String {
        let items: Vec<String> = names
            .iter()
            .zip(values)
            .map(|(n, v)| format!("{n} = {}", format_number(*v)))
            .collect();
        items.join(", ")
    };
    let mut head = format!(
        "Numeric equilibrium of \"{}\" ({name}) by Newton's method from {}",
        model.name,
        pairs(&model.states, &found.start)
    );
    if !model.parameters.is_empty() {
        head += &format!(", with {}", pairs(&model.parameters, &found.parameters));
    }
    head += ":\n";
    match &found.equilibrium {
        Ok(e) => {
            let eigenvalues: Vec<String> = e
                .eigenvalues
                .iter()
                .map(|l| format!("{} {:+}i", format_number(l.re), l.im))
                .collect();
            head += &format!(
                "  {}\n  eigenvalues: {}\n  {}\n",
                pairs(&model.states, &e.states),
                eigenvalues.join(", "),
                e.stability
            );
        }
        Err(e) => head += &format!("  none found: {e}\n"),
    }
    for ignored in &model.ignored {
        head += &format!("Note: {ignored}.\n");
    }
    let side: Vec<String> = model.equations.iter().map(|f| format!("{f} = 0")).collect();
    head += &format!(
        "\nThe exact analysis below is of J(x, p) in the states and parameters, where {}.\n{pointer}\n\n",
        side.join(" and ")
    );
    let exact = match &found.exact {
        Ok(analysis) => analysis_report(name, model, analysis, format),
        Err(e) => format!("No exact analysis: {e}\n"),
    };
    match format {
        SymbolicFormat::Json | SymbolicFormat::Smtlib => exact,
        SymbolicFormat::Text => head + &exact,
        SymbolicFormat::Latex => {
            let commented: String = head.lines().map(|l| format!("% {l}\n")).collect();
            commented + &exact
        }
    }
}

/// The exact analysis of `model` (read from the file `name`) as an SMT-LIB formula
/// ([`crate::smtlib::formula`]) over its parameters, with each of `positive` asserted above 0;
/// the model's assumptions are stated in comments.
pub fn analysis_smtlib(
    name: &str,
    model: &Model,
    analysis: &ModelAnalysis,
    positive: &[String],
) -> String {
    let variables = analysis.linearisation.cleared.vars().names().to_vec();
    let title = format!(
        "Hopf and stability conditions of the model \"{}\" ({name}) at its equilibrium",
        model.name
    );
    let mut comments = vec![cleared_note(analysis)];
    comments.extend(
        analysis
            .assumptions(model)
            .iter()
            .map(|a| format!("Assumed: {a}.")),
    );
    crate::smtlib::formula(&analysis.hurwitz, &variables, &title, positive, &comments)
}

/// The exact analysis of `model` (read from the file `name`) at its equilibrium in `format`.
pub fn analysis_report(
    name: &str,
    model: &Model,
    analysis: &ModelAnalysis,
    format: SymbolicFormat,
) -> String {
    let variables = analysis.linearisation.cleared.vars().names().to_vec();
    let title = format!(
        "Exact analysis of the model \"{}\" ({name}) at its equilibrium",
        model.name
    );
    let assumed: Vec<String> = analysis
        .assumptions(model)
        .iter()
        .map(ToString::to_string)
        .collect();
    match format {
        SymbolicFormat::Smtlib => analysis_smtlib(name, model, analysis, &[]),
        SymbolicFormat::Json => to_json_text(&ModelAnalysisJson {
            hurwitz: json_value(&analysis.hurwitz, &variables),
            model: model.name.clone(),
            states: model.states.clone(),
            parameters: model.parameters.clone(),
            jacobian: analysis.linearisation.jacobian_sympy(),
            denominator: analysis.linearisation.denominator.to_sympy(),
            assumptions: assumed,
        }),
        SymbolicFormat::Text => {
            let mut out = format!("{title}\nStates: {}\n", model.states.join(", "));
            if let Ok(e) = model.exact_equilibrium() {
                let items: Vec<String> = model
                    .states
                    .iter()
                    .zip(e)
                    .map(|(s, v)| format!("{s} = {v}"))
                    .collect();
                out += &format!("Equilibrium: {}\n", items.join(", "));
            }
            out += "\nJacobian J at the equilibrium (row i: d f_i / d x_j):\n";
            for row in &analysis.linearisation.jacobian {
                let entries: Vec<String> = row.iter().map(ToString::to_string).collect();
                out += &format!("  [ {} ]\n", entries.join(" | "));
            }
            out += &format!("\n{}\n", cleared_note(analysis));
            if !assumed.is_empty() {
                out += &format!("Assumed: {}.\n", assumed.join("; "));
            }
            out += "\n";
            out + &render(
                &analysis.hurwitz,
                &variables,
                "Characteristic polynomial and Hurwitz minors",
                format,
            )
        }
        SymbolicFormat::Latex => {
            let rows: Vec<String> = analysis
                .linearisation
                .jacobian
                .iter()
                .map(|row| {
                    row.iter()
                        .map(|e| match e.as_polynomial() {
                            Some(p) => p.to_latex(),
                            None => format!(
                                "\\frac{{{}}}{{{}}}",
                                e.numerator().to_latex(),
                                e.denominator().to_latex()
                            ),
                        })
                        .collect::<Vec<_>>()
                        .join(" & ")
                })
                .collect();
            let mut out = format!(
                "% {title}\n\\[ J = \\begin{{pmatrix}} {} \\end{{pmatrix}} \\]\n% {}\n",
                rows.join(" \\\\ "),
                cleared_note(analysis)
            );
            if !assumed.is_empty() {
                out += &format!("% Assumed: {}.\n", assumed.join("; "));
            }
            out + &render(&analysis.hurwitz, &variables, &title, format)
        }
    }
}

/// `, with p = v, ...` for the parameters of `model` at `values` but those at `except`
/// (nothing when none is left).
fn others_text(model: &Model, values: &[f64], except: &[usize]) -> String {
    let items: Vec<String> = model
        .parameters
        .iter()
        .zip(values)
        .enumerate()
        .filter(|(k, _)| !except.contains(k))
        .map(|(_, (p, v))| format!("{p} = {}", format_number(*v)))
        .collect();
    if items.is_empty() {
        String::new()
    } else {
        format!(", with {}", items.join(", "))
    }
}

/// The search of a Hopf point in words: `parameter` (number `k`) in `range`, with the other
/// parameters' `values`.
pub fn search_context(
    model: &Model,
    parameter: &str,
    k: usize,
    (lo, hi): (f64, f64),
    values: &[f64],
) -> String {
    format!(
        "{parameter} in ({}, {}){}",
        format_number(lo),
        format_number(hi),
        others_text(model, values, &[k])
    )
}

/// The candidates `findings` rejected, each as `parameter = value: reason`.
pub fn rejected_lines(parameter: &str, findings: &HopfFindings) -> Vec<String> {
    findings
        .rejected
        .iter()
        .map(|r| format!("{parameter} = {}: {}", format_number(r.value), r.reason))
        .collect()
}

/// What a search without a Hopf point dropped, for its message: the first three rejected roots
/// and how many more (empty when none was rejected).
pub fn dropped_roots(rejected: &[String]) -> String {
    if rejected.is_empty() {
        return String::new();
    }
    let more = match rejected.len() {
        0..=3 => String::new(),
        n => format!("; and {} more", n - 3),
    };
    format!(
        " (roots of Delta_(n-1) that are none: {}{more})",
        rejected[..rejected.len().min(3)].join("; ")
    )
}

/// The kind, then where the pair does not cross or the equilibrium is unstable, that.
fn point_kind(p: &ModelHopfPoint) -> String {
    let mut kind = p.kind.name().to_string();
    if !p.transversal {
        kind += ", no crossing";
    }
    if p.unstable_roots > 0 {
        kind += &format!(
            ", of an unstable equilibrium with {} unstable roots",
            p.unstable_roots
        );
    }
    kind
}

/// The Hopf points of `findings` along `parameter` as the JSON document.
pub fn hopf_points_json(model: &Model, parameter: &str, findings: &HopfFindings) -> String {
    let points = findings
        .points
        .iter()
        .map(|HopfReport { point: p, onset }| HopfPointJson {
            parameter: parameter.to_string(),
            value: p.value,
            omega: p.omega,
            alpha: p.alpha,
            transversal: p.transversal,
            l1: p.normal_form.l1,
            kind: p.kind.name(),
            unstable_roots: p.unstable_roots,
            equilibrium: StateValues(
                model
                    .states
                    .iter()
                    .cloned()
                    .zip(p.equilibrium.iter().copied())
                    .collect(),
            ),
            c1: [p.normal_form.c1.re, p.normal_form.c1.im],
            eigenvalue: [p.eigenvalue.re, p.eigenvalue.im],
            undefined: p.undefined().into_iter().collect(),
            simulation: onset.as_ref().map(|c| match c {
                Ok(c) => SimulationJson::Done {
                    value: c.value,
                    state: model.states[c.state].clone(),
                    predicted_amplitude: c.predicted,
                    simulated_amplitude: c.simulated,
                    settled: c.settled,
                },
                Err(e) => SimulationJson::Failed {
                    error: e.to_string(),
                },
            }),
        })
        .collect();
    let rejected = findings
        .rejected
        .iter()
        .map(|r| RejectedJson {
            value: r.value,
            reason: r.reason.to_string(),
        })
        .collect();
    to_json_text(&HopfPointsJson { points, rejected })
}

/// The Hopf points of `findings` along `parameter` in words, each rejected root after them;
/// `context` is [`search_context`].
pub fn hopf_points_text(
    model: &Model,
    parameter: &str,
    context: &str,
    findings: &HopfFindings,
) -> String {
    let found = &findings.points;
    let mut out = format!(
        "Hopf points of \"{}\" along {context} (Liu's criterion on Delta_(n-1), checked against the eigenvalues):\n",
        model.name
    );
    for HopfReport { point: p, onset } in found {
        let equilibrium: Vec<String> = model
            .states
            .iter()
            .zip(&p.equilibrium)
            .map(|(s, v)| format!("{s} = {}", format_number(*v)))
            .collect();
        out += &format!(
            "  {parameter} = {}: omega = {}, alpha = d Re(lambda)/d {parameter} = {}, l1 = {} ({})\n    equilibrium {}; nearest eigenvalue {} {:+}i\n",
            format_number(p.value),
            format_number(p.omega),
            format_number(p.alpha),
            format_number(p.normal_form.l1),
            point_kind(p),
            equilibrium.join(", "),
            format_number(p.eigenvalue.re),
            p.eigenvalue.im,
        );
        match onset {
            Some(Ok(c)) => {
                out += &format!(
                    "    simulated at {parameter} = {}: amplitude of {} {} (normal form {}, {:.2}% apart){}\n",
                    format_number(c.value),
                    model.states[c.state],
                    format_number(c.simulated),
                    format_number(c.predicted),
                    100.0 * (c.simulated - c.predicted).abs() / c.predicted,
                    if c.settled { "" } else { "; not settled" }
                );
            }
            Some(Err(e)) => out += &format!("    simulation failed: {e}\n"),
            None => {}
        }
    }
    for r in rejected_lines(parameter, findings) {
        out += &format!("  not a Hopf point: {r}\n");
    }
    out += "l1 is Kuznetsov's: A q = i omega q, A^T p = -i omega p, <q, q> = 1, <p, q> = 1, l1 = Re(c1)/omega.\n";
    out
}

/// A whole stability map's files, `map.csv` and `map.svg`, of the model named `model_name`.
pub fn map_files(
    map: &StabilityMap,
    model_name: &str,
    x_name: &str,
    y_name: &str,
) -> Result<[(&'static str, String); 2]> {
    let title = format!("{model_name}: stability map");
    let svg = map_svg(map, &title, x_name, y_name)?;
    let csv = map_table(map, x_name, y_name, true);
    Ok([("map.csv", csv), ("map.svg", svg)])
}

/// What a map run of `plan` on `model` did: the points by state, the time it took and the files
/// it wrote.
pub fn map_summary(
    model: &Model,
    plan: &MapPlan,
    map: &StabilityMap,
    seconds: f64,
    files: &[PathBuf],
) -> String {
    let others = others_text(model, &plan.values, &[plan.x.parameter, plan.y.parameter]);
    let mut counts: Vec<(String, usize)> = Vec::new();
    for p in map.rows.iter().flat_map(|(_, r)| r) {
        let key = match (p.status, p.unstable_roots) {
            (PointStatus::Stable | PointStatus::Unstable, Some(k)) => format!("{k} unstable roots"),
            (s, _) => s.name().to_string(),
        };
        match counts.iter_mut().find(|(k, _)| *k == key) {
            Some((_, n)) => *n += 1,
            None => counts.push((key, 1)),
        }
    }
    counts.sort();
    let list: Vec<String> = counts.iter().map(|(k, n)| format!("{k}: {n}")).collect();
    format!(
        "Stability map of {} x {} points ({} rows computed){others} in {seconds:.2} s (compiled coefficients and minors, Routh's signs, no eigenvalues)\n  {}\nWrote {}\n",
        map.x.count,
        map.y.count,
        map.rows.len(),
        list.join(", "),
        files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>().join(" and ")
    )
}

/// What a merge of `shards` map shards into `dir` did.
pub fn merge_summary(shards: usize, map: &StabilityMap, dir: &Path) -> String {
    format!(
        "merged {shards} shards ({} x {} points) into {} and {}\n",
        map.x.count,
        map.y.count,
        dir.join("map.csv").display(),
        dir.join("map.svg").display()
    )
}

/// The header of a model's generated code: `command` (the command line that makes it) and what
/// the formulas of the model named `model_name` are.
pub fn formulas_header(command: &str, model_name: &str, formulas: &ModelFormulas) -> String {
    let cleared = match &formulas.denominator {
        None => String::new(),
        Some(d) => format!("Denominators cleared: these are the quantities of D*J with D = {d} (same signs where D > 0).\n"),
    };
    let liu = match &formulas.liu {
        None => String::new(),
        Some(c) => {
            let positive: Vec<String> = c.positive.iter().map(|l| format!("{l} > 0")).collect();
            format!(
                "Hopf conditions (Liu): Delta_{} = 0 with {}; there omega^2 = numerator / denominator.\n",
                c.zero_minor,
                positive.join(", ")
            )
        }
    };
    format!(
        "{command}\n\
         Formulas of the model \"{model_name}\" at its equilibrium (Jacobian J):\n\
         charpoly_a{{k}}: coefficients of det(lambda*I - J); hurwitz_delta{{k}}: Hurwitz minors.\n{cleared}{liu}\
         Inputs: {}.",
        formulas.inputs.join(", ")
    )
}
