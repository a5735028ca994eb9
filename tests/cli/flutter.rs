//! End-to-end tests of `hopf flutter`: methods agree through the command line, sweeps write CSV,
//! bad values are refused with exit 2 and no output.

use crate::common::{assert_input_error, hopf};
use serde_json::Value;

fn point(args: &[&str]) -> Value {
    let run = hopf(args);
    assert_eq!(run.code, 0, "{}", run.stderr);
    serde_json::from_str(&run.stdout).expect("JSON")
}

#[test]
fn every_method_gives_the_same_flutter_point() {
    let base = [
        "flutter", "--modes", "2", "--p2", "1.25624", "--rt", "7.0761", "--format", "json",
        "--method",
    ];
    let reference = point(&[&base[..], &["eigen-brent"]].concat());
    for method in ["closed-form", "hurwitz", "eigen", "bialternate"] {
        let p = point(&[&base[..], &[method]].concat());
        assert_eq!(p["method"], method);
        for key in ["p1_cr", "omega"] {
            let (a, b) = (p[key].as_f64().unwrap(), reference[key].as_f64().unwrap());
            assert!(((a - b) / b).abs() < 1e-9, "{method} {key}: {a} vs {b}");
        }
    }
    // The paper's flutter point (Sec. 4.2 prints p1_cr = 234.99, omega = 25.5613).
    assert!((reference["p1_cr"].as_f64().unwrap() - 234.99).abs() < 0.01);
    assert!((reference["omega"].as_f64().unwrap() - 25.5613).abs() < 1e-3);
}

#[test]
fn two_mode_closed_form_at_rest_is_45_pi4_over_16() {
    let p = point(&[
        "flutter",
        "--p2",
        "1e-6",
        "--rt",
        "0",
        "--method",
        "closed-form",
        "--format",
        "json",
    ]);
    let expected = 45.0 * std::f64::consts::PI.powi(4) / 16.0;
    assert!((p["p1_cr"].as_f64().unwrap() - expected).abs() < 1e-6 * expected);
}

#[test]
fn ranges_give_one_csv_row_per_point() {
    let run = hopf(&[
        "flutter", "--modes", "3", "--p2", "0.5:2:4", "--rt", "0:30:5", "--method", "hurwitz",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let lines: Vec<&str> = run.stdout.lines().collect();
    assert_eq!(lines[0], "p2,R_T,p1_cr,omega,p1_div,status");
    assert_eq!(lines.len(), 1 + 4 * 5);
    // p1_cr falls as the panel heats (rows for p2 = 0.5: R_T = 0, 7.5, ..., 30).
    let p1: Vec<f64> = lines[1..6]
        .iter()
        .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
        .collect();
    assert!(p1.windows(2).all(|w| w[1] < w[0]), "{p1:?}");
    let jacobian = hopf_panel::PanelModel::new(3).unwrap().jacobian();
    for line in &lines[1..] {
        let f: Vec<&str> = line.split(',').collect();
        let (r_t, p1_cr): (f64, f64) = (f[1].parse().unwrap(), f[2].parse().unwrap());
        if r_t < std::f64::consts::PI.powi(2) {
            // Below the buckling load the flat panel is stable from p1 = 0.
            assert!(line.ends_with(",,flutter"), "{line}");
            continue;
        }
        assert_eq!(f[5], "window", "{line}");
        let p1_div: f64 = f[4].parse().unwrap();
        assert!(0.0 < p1_div && p1_div < p1_cr, "{line}");
        // det A vanishes at p1_div (nalgebra's determinant, independent of the criterion).
        let det = |p1: f64| {
            let values = hopf_panel::PanelPoint { p1, p2: 0.5, r_t }.values();
            hopf_eval::numeric_matrix(&jacobian, &values)
                .unwrap()
                .determinant()
        };
        assert!(det(p1_div).abs() < 1e-9 * det(0.0).abs(), "{line}");
    }
}

#[test]
fn bad_values_are_refused() {
    let f = |p2: &str, rt: &str| hopf(&["flutter", "--p2", p2, "--rt", rt]);
    assert_input_error(
        &f("-1", "0"),
        "--p2 = -1 is not allowed: the aerodynamic damping p2 must be positive",
    );
    assert_input_error(&f("0", "0"), "must be positive");
    // A grid beyond the 2-mode criterion's bound is refused; one point there gets the buckled
    // branch (below).
    assert_input_error(&f("1", "0:40:3"), "below 17 pi^2/5");
    assert_input_error(&f("1", "0:3"), "expected a number or start:stop:count");
    assert_input_error(&f("1", "0:3:0"), "count");
    assert_input_error(&f("1", "0:3:x"), "count");
    assert_input_error(&f("abc", "0"), "is not a number");
    assert_input_error(&f("nan", "0"), "finite");
    assert_input_error(&f("1", "2:3:1"), "start = stop");
    let run = hopf(&[
        "flutter",
        "--modes",
        "3",
        "--p2",
        "1",
        "--rt",
        "0",
        "--method",
        "closed-form",
    ]);
    assert_input_error(&run, "2 modes only");
    // One maximum of modes for every method (clap's usage error, exit 2).
    for method in ["hurwitz", "eigen-brent"] {
        let run = hopf(&[
            "flutter", "--modes", "9", "--p2", "1", "--rt", "0", "--method", method,
        ]);
        assert_eq!(run.code, 2);
        assert!(run.stderr.contains("9 is not in 1..=8"), "{}", run.stderr);
    }
}

#[test]
fn one_mode_has_no_flutter_and_says_so() {
    let run = hopf(&[
        "flutter",
        "--modes",
        "1",
        "--p2",
        "1",
        "--rt",
        "0",
        "--method",
        "eigen-brent",
    ]);
    assert_eq!(run.code, 1, "{}", run.stdout);
    assert!(run.stdout.is_empty());
    assert!(
        run.stderr.starts_with("error: no flutter point"),
        "{}",
        run.stderr
    );
}

/// R_T > pi^2 without a flat flutter point: the reason, and the buckled branch all the same
/// (exit 0); its state at p1 = 0 is the closed form q1^2 = (R_T - pi^2) / (3 pi^2).
#[test]
fn no_flat_flutter_point_still_reports_the_buckled_branch() {
    let args = ["flutter", "--modes", "3", "--p2", "0.1", "--rt", "60"];
    let run = hopf(&[&args[..], &["--format", "json"]].concat());
    assert_eq!(run.code, 0, "{}", run.stderr);
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert!(doc["p1_cr"].is_null() && doc["l1"].is_null());
    assert!(
        doc["no_flutter"]
            .as_str()
            .unwrap()
            .contains("no Hopf point"),
        "{doc}"
    );
    let pi2 = std::f64::consts::PI.powi(2);
    let q1 = doc["buckled"]["q_at_p1_0"][0].as_f64().unwrap();
    assert!(
        (q1 - ((60.0 - pi2) / (3.0 * pi2)).sqrt()).abs() < 1e-12,
        "{q1}"
    );
    assert_eq!(doc["buckled"]["loss"]["kind"], "fold");
    let text = hopf(&args);
    assert_eq!(text.code, 0);
    assert!(text.stdout.contains("ends at a fold"), "{}", text.stdout);
}

/// `p1_div` in JSON: null for a panel stable from p1 = 0, the closed form 3/8 sqrt(-k1 k2) for
/// the buckled 2-mode panel at R_T = 15 (computed here), and said in the text.
#[test]
fn json_and_text_give_p1_div() {
    let json = |rt: &str| -> serde_json::Value {
        let run = hopf(&["flutter", "--p2", "0.01", "--rt", rt, "--format", "json"]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        serde_json::from_str(&run.stdout).unwrap()
    };
    assert!(json("0")["p1_div"].is_null());
    let pi2 = std::f64::consts::PI.powi(2);
    let expected = 3.0 / 8.0 * (-(pi2 * pi2 - 15.0 * pi2) * (16.0 * pi2 * pi2 - 60.0 * pi2)).sqrt();
    let p1_div = json("15")["p1_div"].as_f64().unwrap();
    assert!((p1_div / expected - 1.0).abs() < 1e-10, "{p1_div}");
    let text = hopf(&["flutter", "--p2", "0.01", "--rt", "15"]);
    assert!(text.stdout.contains("p1_div = 82.95"), "{}", text.stdout);
    assert!(text.stdout.contains("window"));
}

#[test]
fn flutter_reports_l1_for_any_n_and_the_buckled_branch() {
    let report: serde_json::Value =
        serde_json::from_str(&crate::common::hopf(&["paper", "--format", "json"]).stdout).unwrap();
    let ours = |id: &str| -> f64 {
        let c = report["checks"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["id"] == id)
            .unwrap();
        match &c["ours"] {
            serde_json::Value::Number(n) => n.as_f64().unwrap(),
            serde_json::Value::String(s) => s.parse().unwrap(),
            other => panic!("{other}"),
        }
    };
    let (p2, r_t) = (
        format!("{:e}", ours("eq24.a1") / 2.0),
        format!("{:e}", ours("fit.R_T")),
    );
    let run = crate::common::hopf(&[
        "flutter", "--modes", "2", "--p2", &p2, "--rt", &r_t, "--format", "json",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    let (l1, paper_l1) = (doc["l1"].as_f64().unwrap(), ours("lyapunov.l1"));
    assert!(
        (l1 - paper_l1).abs() < 1e-9 * paper_l1.abs(),
        "{l1} vs {paper_l1}"
    );
    assert_eq!(doc["kind"], "supercritical");
    assert!(doc["buckled"].is_null(), "R_T < pi^2: no buckled state");
    for modes in ["3", "6"] {
        let run = crate::common::hopf(&[
            "flutter", "--modes", modes, "--p2", "0.1", "--rt", "25", "--format", "json",
        ]);
        let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
        assert!(doc["l1"].as_f64().unwrap().is_finite());
        let b = &doc["buckled"];
        let q1 = b["q_at_p1_0"][0].as_f64().unwrap();
        let pi2 = std::f64::consts::PI.powi(2);
        assert!((q1 - ((25.0 - pi2) / (3.0 * pi2)).sqrt()).abs() < 1e-12);
        assert_eq!(b["loss"]["kind"], "merges_with_flat");
        let (merge, p1_div) = (
            b["loss"]["p1"].as_f64().unwrap(),
            doc["p1_div"].as_f64().unwrap(),
        );
        assert!(
            (merge - p1_div).abs() < 1e-8 * p1_div,
            "{merge} vs {p1_div}"
        );
    }
    let text = crate::common::hopf(&["flutter", "--modes", "4", "--p2", "0.1", "--rt", "25"]);
    assert!(
        text.stdout.contains("l1 = ") && text.stdout.contains("Buckled equilibrium"),
        "{}",
        text.stdout
    );
}

/// Two modes at R_T = 45: the flat criterion does not apply (R_T >= 17 pi^2/5), but the buckled
/// branch needs none; it folds at 9 pi^4/8 whatever R_T (the exact 2-mode branch,
/// crates/panel/tests/it/buckled.rs).
#[test]
fn two_modes_beyond_the_flat_criterion_give_the_buckled_branch() {
    let run = hopf(&["flutter", "--p2", "0.1", "--rt", "45", "--format", "json"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert!(doc["p1_cr"].is_null());
    assert!(
        doc["no_flutter"]
            .as_str()
            .unwrap()
            .contains("does not apply"),
        "{}",
        doc["no_flutter"]
    );
    let fold = doc["buckled"]["loss"]["p1"].as_f64().unwrap();
    let exact = 9.0 * std::f64::consts::PI.powi(4) / 8.0;
    assert!((fold - exact).abs() < 1e-10 * exact, "{fold}");
}
