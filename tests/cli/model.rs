//! End-to-end tests of `hopf model` and `hopf codegen --model`: the panel written as a model
//! file against `hopf derive` and `hopf paper`, the JSON shapes, maps, and every bad input.

use crate::common::{assert_input_error, hopf, scratch_file};
use hopf_poly::{Poly, VarMap};

fn json(args: &[&str]) -> serde_json::Value {
    let run = hopf(args);
    assert_eq!(run.code, 0, "{}", run.stderr);
    serde_json::from_str(&run.stdout).expect("valid JSON")
}

fn polys(doc: &serde_json::Value, key: &str) -> Vec<Poly> {
    let vars = VarMap::new(&["pi", "p1", "p2", "R_T"]);
    doc[key]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| Poly::parse_in(v.as_str().unwrap(), &vars).unwrap())
        .collect()
}

#[test]
fn the_panel_model_file_gives_what_derive_gives() {
    let model = json(&[
        "model",
        "examples/models/panel-2mode.toml",
        "--format",
        "json",
    ]);
    let derived = json(&["derive", "--modes", "2", "--format", "json"]);
    assert_eq!(polys(&model, "charpoly"), polys(&derived, "charpoly"));
    assert_eq!(polys(&model, "hurwitz"), polys(&derived, "hurwitz"));
    for key in ["variables", "jacobian", "charpoly", "hurwitz", "hopf"] {
        assert!(model.get(key).is_some(), "{key}");
    }
    assert_eq!(model["jacobian"].as_array().unwrap().len(), 4);
}

/// The value of check `id` in the paper report's JSON (`ours`).
fn paper_value(report: &serde_json::Value, id: &str) -> f64 {
    let check = report["checks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["id"] == id)
        .unwrap_or_else(|| panic!("check {id}"));
    match &check["ours"] {
        serde_json::Value::Number(n) => n.as_f64().unwrap(),
        serde_json::Value::String(s) => s.parse().unwrap(),
        other => panic!("{id}: {other}"),
    }
}

#[test]
fn the_panel_model_file_reproduces_the_papers_hopf_point() {
    let report = json(&["paper", "--format", "json"]);
    // The report's inputs: p2 = a1/2 and the fitted R_T.
    let p2 = paper_value(&report, "eq24.a1") / 2.0;
    let r_t = paper_value(&report, "fit.R_T");
    let (p2, r_t) = (format!("p2={p2:e}"), format!("R_T={r_t:e}"));
    let doc = json(&[
        "model",
        "examples/models/panel-2mode.toml",
        "--hopf",
        "p1",
        "--set",
        &p2,
        "--set",
        &r_t,
        "--from",
        "0",
        "--to",
        "2000",
        "--format",
        "json",
    ]);
    let points = doc["points"].as_array().unwrap();
    assert_eq!(points.len(), 1);
    let p = &points[0];
    let close = |key: &str, id: &str, rel: f64| {
        let ours = p[key].as_f64().unwrap();
        let paper = paper_value(&report, id);
        assert!(
            (ours - paper).abs() <= rel * paper.abs(),
            "{key}: {ours} vs {paper}"
        );
    };
    close("value", "sec42.p1_cr", 1e-10);
    close("omega", "eq27.omega", 1e-10);
    // The report's alpha' is Re(W B V) exactly; ours differences the Jacobian (h = 1e-6 p1).
    close("alpha", "eq32.alpha_prime", 1e-7);
    close("l1", "lyapunov.l1", 1e-7);
    assert_eq!(p["kind"], "supercritical");
    for key in [
        "parameter",
        "value",
        "omega",
        "alpha",
        "l1",
        "kind",
        "equilibrium",
    ] {
        assert!(p.get(key).is_some(), "{key}");
    }
}

#[test]
fn text_analysis_states_the_cleared_denominator_and_its_assumption() {
    let run = hopf(&["model", "examples/models/rosenzweig-macarthur.toml"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(
        run.stdout.contains("Denominators cleared"),
        "{}",
        run.stdout
    );
    assert!(run.stdout.contains("Assumed: "), "{}", run.stdout);
    let latex = hopf(&["model", "examples/models/lorenz.toml", "--format", "latex"]);
    assert!(latex.stdout.contains("\\begin{pmatrix}") && latex.stdout.contains("s > 0"));
}

#[test]
fn hopf_points_come_in_increasing_order_and_none_exits_1() {
    let doc = json(&[
        "model",
        "examples/models/selkov.toml",
        "--hopf",
        "b",
        "--from",
        "0",
        "--to",
        "3",
        "--format",
        "json",
    ]);
    let values: Vec<f64> = doc["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["value"].as_f64().unwrap())
        .collect();
    assert_eq!(values.len(), 2);
    assert!(values[0] < values[1]);
    let run = hopf(&[
        "model",
        "examples/models/brusselator.toml",
        "--hopf",
        "b",
        "--from",
        "3",
        "--to",
        "4",
    ]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(run.stdout.is_empty() && run.stderr.contains("no Hopf point"));
}

#[test]
fn simulate_prints_both_amplitudes() {
    let run = hopf(&[
        "model",
        "examples/models/brusselator.toml",
        "--hopf",
        "b",
        "--from",
        "0",
        "--to",
        "10",
        "--simulate",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(
        run.stdout.contains("simulated at b = 2.01") && run.stdout.contains("normal form"),
        "{}",
        run.stdout
    );
}

#[test]
fn a_map_writes_csv_and_svg_whose_counts_match_the_summary() {
    let out = std::env::temp_dir().join(format!("hopf-map-{}", std::process::id()));
    let out_s = out.to_str().unwrap();
    let run = hopf(&[
        "model",
        "examples/models/brusselator.toml",
        "--map",
        "a=0.2:3:41",
        "--map",
        "b=0.1:8:31",
        "--out",
        out_s,
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let csv = std::fs::read_to_string(out.join("map.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("a,b,unstable_roots,status,hopf_side,fold_side,hopf_conditions")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 41 * 31);
    for r in &rows {
        let (a, b): (f64, f64) = (r[0].parse().unwrap(), r[1].parse().unwrap());
        // Closed form: stable iff b < 1 + a^2 (the determinant a^2 is positive).
        let expected = if b < 1.0 + a * a { "0" } else { "2" };
        if (b - 1.0 - a * a).abs() > 1e-9 {
            assert_eq!(r[2], expected, "at a = {a}, b = {b}");
        }
    }
    let svg = std::fs::read_to_string(out.join("map.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("Hopf curve"));
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn codegen_writes_the_models_formulas() {
    let run = hopf(&[
        "codegen",
        "--lang",
        "c",
        "--model",
        "examples/models/lorenz.toml",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    for name in [
        "charpoly_a3",
        "hurwitz_delta2",
        "hopf_omega_squared_numerator",
    ] {
        assert!(run.stdout.contains(name), "{name}");
    }
    assert!(
        !run.stdout.contains("double s,") && !run.stdout.contains("double s)"),
        "the reduced formulas do not take s"
    );
}

#[test]
fn bad_model_inputs_exit_2_with_one_line_and_write_nothing() {
    let head = "[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\"]\n";
    let good = format!("{head}[equations]\nx = \"y\"\ny = \"a*y - x - y^3\"\n[equilibrium]\nx = \"0\"\ny = \"0\"\n[values]\na = 0\n");
    let cases: Vec<(String, &str)> = vec![
        (format!("{head}[equations]\nx = \"y\"\ny = \"-x + q\"\n"), "unknown name `q`"),
        ("[model]\nstates = [\"x\"]\nparameters = [\"x\"]\n[equations]\nx = \"-x\"\n".into(), "declared twice"),
        (format!("{head}[equations]\nx = \"y\"\n"), "has no [equations] entry"),
        (format!("{head}[equations]\nx = \"y\"\ny = \"-x\"\nz = \"0\"\n"), "is not a state"),
        (format!("{head}[equations]\nx = \"y\"\ny = \"a - x\"\n[equilibrium]\nx = \"0\"\ny = \"0\"\n"), "the equilibrium is not one"),
        ("[model]\nstates = [\"lambda\"]\n[equations]\nlambda = \"-lambda\"\n".into(), "reserved"),
        (format!("{head}[equations]\nx = \"y\"\ny = \"(x\"\n"), "line 6, column"),
        (format!("{head}[equations]\nx = \"y\"\ny = \"sin(x)\"\n"), "`sin(` is a function call"),
    ];
    for (k, (text, needle)) in cases.iter().enumerate() {
        let path = scratch_file(&format!("bad-model-{k}.toml"), text);
        assert_input_error(&hopf(&["model", path.to_str().unwrap()]), needle);
    }
    let path = scratch_file("good-model.toml", &good);
    let p = path.to_str().unwrap();
    assert_input_error(
        &hopf(&["model", p, "--hopf", "a", "--set", "b=1"]),
        "`b` (--set) is not a parameter",
    );
    assert_input_error(
        &hopf(&["model", p, "--hopf", "c"]),
        "`c` (--hopf) is not a parameter",
    );
    assert_input_error(&hopf(&["model", p, "--hopf", "x"]), "it is a state");
    assert_input_error(
        &hopf(&["model", p, "--hopf", "a", "--set", "a=zz"]),
        "not a finite number",
    );
    assert_input_error(
        &hopf(&["model", p, "--hopf", "a", "--from", "2", "--to", "1"]),
        "from < to",
    );
    // The van der Pol-like model's Hopf point at a = 0 is found and classified.
    let run = hopf(&[
        "model", p, "--hopf", "a", "--from", "-1", "--to", "1", "--format", "json",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let out = std::env::temp_dir().join(format!("hopf-bad-map-{}", std::process::id()));
    let o = out.to_str().unwrap();
    assert_input_error(
        &hopf(&["model", p, "--map", "a=0:1:5", "--out", o]),
        "exactly two",
    );
    assert_input_error(
        &hopf(&[
            "model", p, "--map", "a=0:1:5", "--map", "a=0:1:5", "--out", o,
        ]),
        "twice",
    );
    assert_input_error(
        &hopf(&[
            "model", p, "--map", "a=1:0:5", "--map", "a=0:1:5", "--out", o,
        ]),
        "LO must be below HI",
    );
    // Rosenzweig-MacArthur's denominator K a e (e - m h) vanishes at m = e/h = 1.
    assert_input_error(
        &hopf(&[
            "model",
            "examples/models/rosenzweig-macarthur.toml",
            "--map",
            "K=1:5:20",
            "--map",
            "m=0.5:1.5:21",
            "--out",
            o,
        ]),
        "vanishes",
    );
    assert!(!out.exists(), "nothing written");
    // Issue 20: the default command on an XPP file gives a result, not a refusal.
    let xpp = hopf(&["model", "examples/models/brusselator.ode"]);
    assert_eq!(xpp.code, 0, "{}", xpp.stderr);
    // a = 1, b = 2 is the Hopf point b = 1 + a^2: eigenvalues +-i, not hyperbolic.
    assert!(
        xpp.stdout
            .contains("  x = 1, y = 2\n  eigenvalues: 0 +1i, 0 -1i\n  not hyperbolic"),
        "{}",
        xpp.stdout
    );
    assert!(
        xpp.stdout.contains("a1 = x^2 - 2*x*y + b + 1"),
        "{}",
        xpp.stdout
    );
    assert!(
        xpp.stdout.contains("--hopf NAME") && xpp.stdout.contains("[equilibrium]"),
        "{}",
        xpp.stdout
    );
    // XPPAUT's names match in any case and print as the file spells them: `--hopf R` on
    // XPPAUT's lorenz.ode (r, s = 10, b = 2.66666) finds r_H = s (s + b + 3) / (s - b - 1).
    let lorenz = hopf(&[
        "model",
        "tests/data/xpp/xppaut-ode-lorenz.ode",
        "--hopf",
        "R",
        "--from",
        "1",
        "--to",
        "100",
    ]);
    assert_eq!(lorenz.code, 0, "{}", lorenz.stderr);
    let (s, b) = (10.0f64, 2.66666f64);
    let r_h = s * (s + b + 3.0) / (s - b - 1.0);
    let line = lorenz.stdout.lines().nth(1).unwrap();
    let value: f64 = line
        .trim()
        .strip_prefix("r = ")
        .unwrap()
        .split(':')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((value - r_h).abs() < 1e-9 * r_h, "{line}");
    assert!(
        lorenz.stdout.contains("along r in (1, 100)"),
        "{}",
        lorenz.stdout
    );
    let unsupported = scratch_file("bad.ode", "x' = -x\ntable t data.tab\n");
    assert_input_error(&hopf(&["model", unsupported.to_str().unwrap()]), "line 2:");
}

#[test]
fn map_shards_merge_into_the_whole_map_and_refuse_gaps() {
    let base = std::env::temp_dir().join(format!("hopf-map-shards-{}", std::process::id()));
    let (shards, whole) = (base.join("shards"), base.join("whole"));
    let (s, w) = (shards.to_str().unwrap(), whole.to_str().unwrap());
    let model = "examples/models/lorenz.toml";
    let axes = ["--map", "sigma=2:20:23", "--map", "r=0.5:60:17"];
    for i in 1..=3 {
        let shard = format!("{i}/3");
        let mut args = vec!["model", model];
        args.extend(axes);
        args.extend(["--out", s, "--shard", &shard]);
        let run = hopf(&args);
        assert_eq!(run.code, 0, "{}", run.stderr);
    }
    let mut args = vec!["model", model];
    args.extend(axes);
    args.extend(["--out", w]);
    assert_eq!(hopf(&args).code, 0);
    let run = hopf(&["model", model, "--merge", "--out", s]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let merged = std::fs::read_to_string(shards.join("map.csv")).unwrap();
    assert_eq!(
        merged,
        std::fs::read_to_string(whole.join("map.csv")).unwrap()
    );
    // r < 1: no equilibrium (s^2 = beta (r - 1) < 0) is reported, not counted.
    assert!(merged.contains(",no_equilibrium,"));
    std::fs::remove_file(shards.join("map.shard-2-of-3.csv")).unwrap();
    assert_input_error(
        &hopf(&["model", model, "--merge", "--out", s]),
        "shards 2 of 3 are missing",
    );
    let other = hopf(&[
        "model",
        "examples/models/brusselator.toml",
        "--merge",
        "--out",
        w,
    ]);
    assert_input_error(&other, "no map.shard-I-of-N.csv files");
    std::fs::remove_dir_all(&base).ok();
}

fn hopf_json(model: &str, parameter: &str, range: &[&str]) -> serde_json::Value {
    let mut args = vec!["model", model, "--hopf", parameter, "--format", "json"];
    args.extend_from_slice(range);
    json(&args)
}

#[test]
fn every_one_of_twelve_hopf_points_is_reported_over_the_default_range() {
    // Delta_1 = -(b - 1)...(b - 12): b = 1..12 exactly (tests/data/models/twelve-hopf-points.toml).
    let doc = hopf_json("tests/data/models/twelve-hopf-points.toml", "b", &[]);
    let values: Vec<f64> = doc["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["value"].as_f64().unwrap())
        .collect();
    assert_eq!(values, (1..=12).map(f64::from).collect::<Vec<_>>());
    assert!(doc.get("rejected").is_none());
}

#[test]
fn clustered_roots_are_printed_to_the_last_place() {
    // Delta_1 = -(b - 1/1000)...(b - 20/1000) (tests/data/models/clustered-hopf-points.toml).
    let doc = hopf_json("tests/data/models/clustered-hopf-points.toml", "b", &[]);
    let points = doc["points"].as_array().unwrap();
    assert_eq!(points.len(), 20);
    for (k, p) in (1..=20).zip(points) {
        let exact = f64::from(k) / 1000.0;
        let value = p["value"].as_f64().unwrap();
        assert!(
            (value - exact).abs() <= 2.0 * f64::EPSILON * exact,
            "{value}"
        );
    }
}

#[test]
fn a_double_root_is_a_non_crossing_point() {
    // Delta_1 = -(b - 1)^2 (tests/data/models/double-root.toml): alpha = 0 at b = 1.
    let doc = hopf_json(
        "tests/data/models/double-root.toml",
        "b",
        &["--from", "-5", "--to", "5"],
    );
    let p = &doc["points"][0];
    assert_eq!(p["value"], 1.0);
    assert_eq!(p["alpha"], 0.0);
    assert_eq!(p["transversal"], false);
    assert_eq!(p["kind"], "degenerate");
}

#[test]
fn a_hopf_point_of_an_unstable_equilibrium_and_a_neutral_saddle() {
    // Eigenvalues mu/2 +- sqrt(mu^2/4 - 1) and 2 (tests/data/models/unstable-hopf.toml).
    let args = ["--from", "-10", "--to", "10"];
    let doc = hopf_json("tests/data/models/unstable-hopf.toml", "mu", &args);
    assert_eq!(doc["points"].as_array().unwrap().len(), 1);
    assert_eq!(doc["points"][0]["value"], 0.0);
    assert_eq!(doc["points"][0]["unstable_roots"], 1);
    assert_eq!(doc["rejected"][0]["value"], -2.5);
    let reason = doc["rejected"][0]["reason"].as_str().unwrap();
    assert!(
        reason.starts_with("a neutral saddle: real eigenvalues 2 and -2"),
        "{reason}"
    );
    let text = hopf(&[
        "model",
        "tests/data/models/unstable-hopf.toml",
        "--hopf",
        "mu",
        "--from",
        "-10",
        "--to",
        "10",
    ]);
    assert!(text
        .stdout
        .contains("(supercritical, of an unstable equilibrium with 1 unstable roots)"));
}

#[test]
fn a_family_of_centres_exits_1_saying_so() {
    // Lotka-Volterra: trace J = 0 for every parameter value (tests/data/models/lotka-volterra.*).
    for (file, how) in [
        ("tests/data/models/lotka-volterra.toml", "(exactly)"),
        ("tests/data/models/lotka-volterra.ode", "(to within 1e-10"),
    ] {
        let run = hopf(&["model", file, "--hopf", "a", "--from", "0.01", "--to", "10"]);
        assert_eq!(run.code, 1, "{}", run.stderr);
        assert!(run.stdout.is_empty());
        assert!(run.stderr.contains("a family of centres") && run.stderr.contains(how));
    }
}

#[test]
fn rossler_at_b_0_is_degenerate() {
    // c1 = 0 exactly (tests/data/models/rossler-b0.toml).
    let args = ["--from", "-1", "--to", "1"];
    let doc = hopf_json("tests/data/models/rossler-b0.toml", "a", &args);
    assert_eq!(doc["points"][0]["kind"], "degenerate");
}

#[test]
fn an_assumption_that_the_values_break_is_stated_as_broken() {
    // J = -1/b, D = b assumed positive, [values] b = -0.01 (tests/data/models/broken-assumption.toml).
    let run = hopf(&["model", "tests/data/models/broken-assumption.toml"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(run
        .stdout
        .contains("Assumed: b > 0 (broken by the [values]: b = -0.01 < 0, where the signs"));
}

#[test]
fn the_json_says_why_a_key_is_null() {
    // omega = sqrt(-a) = 1e-150 next to a Bogdanov-Takens point (tests/data/models/bogdanov-takens.toml).
    let doc = json(&[
        "model",
        "tests/data/models/bogdanov-takens.toml",
        "--hopf",
        "mu",
        "--set",
        "a=-1e-300",
        "--format",
        "json",
    ]);
    let p = &doc["points"][0];
    assert!(p["l1"].is_null());
    assert_eq!(p["alpha"], 0.5);
    assert!(p["undefined"]["l1"]
        .as_str()
        .unwrap()
        .contains("omega -> 0"));
}

#[test]
fn rejected_roots_are_listed_and_no_point_says_what_was_searched() {
    // The neutral saddle at mu = -2.5 of tests/data/models/unstable-hopf.toml.
    let args = [
        "model",
        "tests/data/models/unstable-hopf.toml",
        "--hopf",
        "mu",
    ];
    let run = hopf(&[&args[..], &["--from", "-10", "--to", "10"]].concat());
    assert!(run
        .stdout
        .contains("  not a Hopf point: mu = -2.5: a neutral saddle"));
    let none = hopf(&[&args[..], &["--from", "-10", "--to", "-1"]].concat());
    assert_eq!(none.code, 1);
    assert!(none.stderr.contains("no Hopf point of"));
    assert!(none.stderr.contains("for mu in (-10, -1), with r = 2 (roots of Delta_(n-1) that are none: mu = -2.5: a neutral saddle"));
}
