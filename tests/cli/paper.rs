//! End-to-end tests of `hopf paper`: one test per report section. The paper's numbers are typed
//! here again, independently of the transcription the program uses.

use std::sync::OnceLock;

use crate::common::hopf;
use serde_json::Value;

/// The JSON report, computed once for all tests.
fn document() -> &'static Value {
    static REPORT: OnceLock<Value> = OnceLock::new();
    REPORT.get_or_init(|| {
        let run = hopf(&["paper", "--format", "json"]);
        assert_eq!(run.code, 0, "hopf paper failed: {}", run.stderr);
        serde_json::from_str(&run.stdout).expect("valid JSON")
    })
}

fn report() -> &'static Vec<Value> {
    document()["checks"].as_array().expect("checks")
}

#[test]
fn the_summary_counts_every_status() {
    let summary = &document()["summary"];
    let mut total = 0;
    for status in ["identical", "equivalent", "matches", "differs"] {
        let counted = report().iter().filter(|c| c["status"] == status).count();
        assert_eq!(summary[status].as_u64(), Some(counted as u64), "{status}");
        total += counted;
    }
    assert_eq!(total, report().len());
}

#[test]
fn theorem_two_is_liu_for_n_4() {
    assert_eq!(status("conditions.theorem2_liu"), "equivalent");
}

#[test]
fn text_is_wrapped_and_markdown_is_the_default_off_a_terminal() {
    let text = hopf(&["paper", "--format", "text"]);
    assert_eq!(text.code, 0, "{}", text.stderr);
    assert!(text.stdout.lines().all(|l| l.chars().count() <= 100));
    assert!(text.stdout.contains("eq24  [identical]"));
    assert!(text
        .stdout
        .trim_end()
        .ends_with("(each difference explained)."));
    // The test harness's stdout is a pipe: the default is the Markdown table.
    let piped = hopf(&["paper"]);
    assert!(piped
        .stdout
        .contains("| id | paper | ours | rel. diff | status | note |"));
}

fn check(id: &str) -> &'static Value {
    report()
        .iter()
        .find(|c| c["id"] == id)
        .unwrap_or_else(|| panic!("no check {id}"))
}

fn status(id: &str) -> &'static str {
    check(id)["status"].as_str().unwrap()
}

fn ours(id: &str) -> f64 {
    check(id)["ours"]
        .as_f64()
        .unwrap_or_else(|| panic!("{id}: ours is not a number"))
}

/// `value` agrees with the printed `paper` to one unit in its last printed place.
fn assert_printed(id: &str, paper: &str) {
    let p: f64 = paper.parse().unwrap();
    let decimals = paper.split_once('.').map_or(0, |(_, f)| f.len()) as i32;
    let got = ours(id);
    assert!(
        (got - p).abs() <= 10f64.powi(-decimals),
        "{id}: ours {got}, paper {paper}"
    );
    assert_eq!(status(id), "matches", "{id}");
    assert_eq!(
        check(id)["paper"].as_f64().unwrap(),
        p,
        "{id}: the paper column"
    );
}

#[test]
fn every_check_has_the_documented_fields_and_a_reason_when_it_differs() {
    for c in report() {
        for key in ["id", "paper", "ours", "rel_diff", "status", "note"] {
            assert!(c.get(key).is_some(), "{} lacks {key}", c["id"]);
        }
        let s = c["status"].as_str().unwrap();
        assert!(["identical", "equivalent", "matches", "differs"].contains(&s));
        if s == "differs" {
            assert!(
                c["note"].as_str().unwrap().len() > 20,
                "{} differs without a reason",
                c["id"]
            );
        }
    }
    let run = hopf(&["paper"]);
    assert_eq!(run.code, 0);
    assert!(run.stdout.contains("## Symbolic identities"));
    assert!(run.stdout.contains("| eq24.a4 | 427937.36 |"));
}

#[test]
fn symbolic_identities() {
    for id in ["eq9", "eq22", "eq24", "eq25"] {
        assert_eq!(status(id), "identical", "{id}");
    }
    for id in ["eq25.p1_cr", "eq26", "eq27", "eq28", "eq29", "eq32"] {
        assert_eq!(status(id), "equivalent", "{id}");
    }
    assert!(check("eq27")["ours"]
        .as_str()
        .unwrap()
        .contains("17/2*pi^4 - 5/2*pi^2*R_T"));
    assert_eq!(status("eq26.p1_printed"), "differs");
}

#[test]
fn numerical_example_to_the_printed_digits() {
    for (id, printed) in [
        ("sec42.D", "57.546"),
        ("eq24.a0", "1"),
        ("eq24.a1", "2.51248"),
        ("eq24.a2", "1308.34"),
        ("eq24.a3", "1641.61"),
        ("eq24.a4", "427937.36"),
        ("eq25.Delta1", "2.51248"),
        ("eq25.Delta2", "1645.57"),
        ("eq26.U_cr", "1219.0157"),
        ("eq27.omega", "25.5613"),
        ("sec42.p1_cr", "234.99"),
    ] {
        assert_printed(id, printed);
    }
    // alpha' is documented to differ in the 5th digit: ours 1.017305, printed 1.01735.
    let alpha = ours("eq32.alpha_prime");
    assert!(
        (alpha - 1.01735).abs() < 1e-4 && (alpha - 1.01735).abs() > 1e-5,
        "{alpha}"
    );
    assert_eq!(status("eq32.alpha_prime"), "differs");
    // The flutter frequency in Hz: f = omega / (2 pi T), T = sqrt(rho h L^4 / D), computed here.
    let d = 78.55e9 * 0.002f64.powi(3) / (12.0 * (1.0 - 0.09));
    let t = (2710.0 * 0.002 * 0.5f64.powi(4) / d).sqrt();
    let hz = ours("eq27.omega") / (2.0 * std::f64::consts::PI * t);
    assert!((ours("sec42.frequency_hz") - hz).abs() < 1e-9 * hz);
    assert!((hz - 53.02).abs() < 0.01, "{hz}");
}

#[test]
fn table_two_eigenvalues() {
    let pairs = |id: &str| -> Vec<[f64; 2]> {
        check(id)["ours"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
            .collect()
    };
    // Tolerances for the real and the imaginary parts (the table prints them to different places).
    let close = |got: &[[f64; 2]], paper: &[[f64; 2]], tol: (f64, f64)| {
        got.iter()
            .zip(paper)
            .all(|(g, p)| (g[0] - p[0]).abs() <= tol.0 && (g[1] - p[1]).abs() <= tol.1)
    };
    assert!(close(
        &pairs("table2.p1_260"),
        &[[-6.36051, 26.1808], [5.0391, 26.1808]],
        (1e-4, 1e-4)
    ));
    assert!(close(
        &pairs("table2.p1_234.99"),
        &[[-1.25624, 25.5613], [0.0, 25.5613]],
        (1e-5, 1e-4)
    ));
    assert_eq!(status("table2.p1_260"), "matches");
    assert_eq!(status("table2.p1_234.99"), "matches");
    // Documented: the real part at p1 = 200 is 1.3 units off the printed 6th decimal.
    assert!(close(
        &pairs("table2.p1_200"),
        &[[-0.579477, 31.3121], [-0.579477, 18.0455]],
        (2e-6, 1e-4)
    ));
    // Holding p2 fixed does not reproduce the table.
    let fixed: Vec<[f64; 2]> = check("table2.p1_200")["fixed_p2"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
        .collect();
    assert!(!close(
        &fixed,
        &[[-0.579477, 31.3121], [-0.579477, 18.0455]],
        (1e-3, 1e-2)
    ));
}

#[test]
fn fitted_inputs() {
    // Near the ISA 1976 density at 11 km (0.36392 kg/m^3).
    let rho = ours("fit.rho_inf");
    assert!((rho - 0.36392).abs() < 0.0005, "{rho}");
    assert!(check("fit.rho_inf")["paper"].is_null());
    // R_T = E alpha dT h L^2 / ((1 - mu) D) for a fraction of a kelvin.
    let r_t = ours("fit.R_T");
    let d = 78.55e9 * 0.002f64.powi(3) / (12.0 * (1.0 - 0.09));
    let per_kelvin = 78.55e9 * 22.68e-6 / 0.7 * 0.002 * 0.25 / d;
    let delta_t = r_t / per_kelvin;
    assert!((0.25..0.4).contains(&delta_t), "dT = {delta_t}");
    assert_eq!(status("fit.R_T"), "matches");
}

#[test]
fn nonlinear_analysis_prediction_agrees_with_simulation() {
    assert!(ours("lyapunov.l1") < 0.0);
    for id in ["lco.q1_amplitude.p1_236", "lco.q1_amplitude.p1_240"] {
        let predicted = ours(id);
        let simulated = check(id)["simulated"].as_f64().unwrap();
        assert!(predicted > 0.0);
        assert!(
            (simulated / predicted - 1.0).abs() <= 0.02,
            "{id}: {predicted} vs {simulated}"
        );
    }
    // Amplitude grows like sqrt(p1 - p1_cr): 240 vs 236.
    let ratio = ours("lco.q1_amplitude.p1_240") / ours("lco.q1_amplitude.p1_236");
    let p1_cr = ours("sec42.p1_cr");
    assert!((ratio - ((240.0 - p1_cr) / (236.0 - p1_cr)).sqrt()).abs() < 1e-9);
    assert!(ours("lco.stable.p1_230") < 0.0);
    assert_eq!(status("lco.stable.p1_230"), "matches");
}

#[test]
fn conditions_of_the_criterion() {
    let limit = ours("conditions.R_T_limit");
    assert!((limit - 17.0 * std::f64::consts::PI.powi(2) / 5.0).abs() < 1e-12);
    let window = check("conditions.buckled_window")["ours"].as_str().unwrap();
    assert!(window.contains("stable only for"), "{window}");
    assert!(!check("conditions.buckled_window")["note"]
        .as_str()
        .unwrap()
        .contains("FAILED"));
}
