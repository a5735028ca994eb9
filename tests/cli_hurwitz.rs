//! End-to-end tests of `hopf hurwitz` and `hopf derive`: output shapes and every bad input.

mod common;

use common::{assert_input_error, hopf, scratch_file};
use hopf_poly::{Poly, VarMap};

fn poly_from_json(v: &serde_json::Value, vars: &VarMap) -> Poly {
    Poly::parse_in(v.as_str().expect("string"), vars).expect("SymPy syntax parses back")
}

#[test]
fn json_has_the_documented_shape_and_the_papers_polynomials() {
    let run = hopf(&["hurwitz", "examples/panel-2mode.txt", "--format", "json"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).expect("valid JSON");
    let keys: Vec<&str> = doc
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    assert_eq!(keys.len(), 3);
    for k in ["variables", "charpoly", "hurwitz"] {
        assert!(keys.contains(&k), "missing {k}");
    }
    let names: Vec<String> = doc["variables"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    let mut sorted = names.clone();
    sorted.sort();
    assert_eq!(sorted, ["R_T", "p1", "p2", "pi"]);
    let vars = VarMap::new(&names);
    let charpoly = doc["charpoly"].as_array().unwrap();
    let hurwitz = doc["hurwitz"].as_array().unwrap();
    assert_eq!((charpoly.len(), hurwitz.len()), (5, 4));
    assert_eq!(
        poly_from_json(&charpoly[4], &vars),
        Poly::parse("16*pi^8 - 20*pi^6*R_T + 4*pi^4*R_T^2 + 64/9*p1^2").unwrap()
    );
    assert_eq!(
        poly_from_json(&hurwitz[1], &vars),
        Poly::parse("p2*(17*pi^4 - 5*pi^2*R_T) + 2*p2^3").unwrap()
    );
}

#[test]
fn text_and_latex_reports() {
    let run = hopf(&["hurwitz", "examples/panel-2mode.txt"]);
    assert_eq!(run.code, 0);
    assert!(run.stdout.contains("a4 = 16*pi^8"));
    assert!(run.stdout.contains("Delta_3 = 0"));
    assert!(run.stdout.contains("omega^2 = Delta_1 / Delta_2 * a4"));
    let run = hopf(&["hurwitz", "examples/panel-2mode.txt", "--format", "latex"]);
    assert_eq!(run.code, 0);
    assert!(run.stdout.contains("\\begin{align*}"));
    assert!(run.stdout.contains("\\frac{64}{9} p_{1}^{2}"));
}

#[test]
fn derive_two_modes_equals_hurwitz_on_eq22() {
    let derived = hopf(&["derive", "--modes", "2", "--format", "json"]);
    let typed = hopf(&["hurwitz", "examples/panel-2mode.txt", "--format", "json"]);
    let d: serde_json::Value = serde_json::from_str(&derived.stdout).unwrap();
    let t: serde_json::Value = serde_json::from_str(&typed.stdout).unwrap();
    let vars = VarMap::new(&["pi", "p1", "p2", "R_T"]);
    for key in ["charpoly", "hurwitz"] {
        let a: Vec<Poly> = d[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| poly_from_json(v, &vars))
            .collect();
        let b: Vec<Poly> = t[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| poly_from_json(v, &vars))
            .collect();
        assert_eq!(a, b, "{key}");
    }
}

#[test]
fn bad_matrix_files_get_one_clear_line_and_exit_2() {
    let cases: [(&str, &str, &str); 9] = [
        (
            "garbage.txt",
            "1, 2\n3, 4 $\n",
            "garbage.txt:2:6: unexpected character '$'",
        ),
        (
            "ragged.txt",
            "1, 2\n3\n",
            "ragged.txt:2:1: row 2 has 1 entries",
        ),
        (
            "nonsquare.txt",
            "1, 2\n3, 4\n5, 6\n",
            "3x2; a square matrix is needed",
        ),
        ("empty.txt", "# only a comment\n\n", "no matrix rows found"),
        (
            "divzero.txt",
            "1, x/0\n3, 4\n",
            "divzero.txt:1:5: division by zero",
        ),
        ("bigexp.txt", "x^70000, 1\n3, 4\n", "above the limit 65535"),
        (
            "paren.txt",
            "(1 + x, 2\n3, 4\n",
            "paren.txt:1:7: expected `)`",
        ),
        (
            "lambda.txt",
            "1, 2*lambda\n3, 4\n",
            "lambda.txt:1:6: `lambda` is reserved",
        ),
        ("extra.txt", "1, 2)\n3, 4\n", "paren"),
    ];
    for (name, contents, needle) in cases {
        let path = scratch_file(name, contents);
        let run = hopf(&["hurwitz", path.to_str().unwrap()]);
        let needle = if name == "extra.txt" {
            "extra.txt:1:5: expected"
        } else {
            needle
        };
        assert_input_error(&run, needle);
    }
    let run = hopf(&["hurwitz", "/nonexistent/matrix.txt"]);
    assert_input_error(&run, "/nonexistent/matrix.txt: cannot read the matrix file");
}

#[test]
fn usage_errors_exit_2() {
    let run = hopf(&["hurwitz"]);
    assert_eq!(run.code, 2);
    let run = hopf(&["hurwitz", "examples/panel-2mode.txt", "--format", "yaml"]);
    assert_eq!(run.code, 2);
    let run = hopf(&["derive", "--modes", "0"]);
    assert_eq!(run.code, 2);
    let run = hopf(&["no-such-command"]);
    assert_eq!(run.code, 2);
}

#[test]
fn derive_fast_route_equals_the_bareiss_oracle_up_to_five_modes() {
    for modes in 1..=5 {
        let n = modes.to_string();
        let fast = hopf(&["derive", "--modes", &n, "--format", "json"]);
        let oracle = hopf(&[
            "derive",
            "--modes",
            &n,
            "--format",
            "json",
            "--algorithm",
            "bareiss",
        ]);
        assert_eq!(fast.code, 0, "{}", fast.stderr);
        assert_eq!(oracle.code, 0, "{}", oracle.stderr);
        assert_eq!(fast.stdout, oracle.stdout, "N = {modes}");
    }
    // The last minor's term counts of the issue: 6, 43, 217, 820 for N = 2..5.
    for (modes, terms) in [(2, 6), (3, 43), (4, 217), (5, 820)] {
        let run = hopf(&["derive", "--modes", &modes.to_string(), "--format", "json"]);
        let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
        let hurwitz = doc["hurwitz"].as_array().unwrap();
        let vars = VarMap::new(&["pi", "p1", "p2", "R_T"]);
        let last = poly_from_json(&hurwitz[hurwitz.len() - 2], &vars);
        assert_eq!(last.nterms(), terms, "N = {modes}");
    }
}

#[test]
fn derive_time_prints_a_stage_table_on_stderr() {
    let run = hopf(&["derive", "--modes", "3", "--format", "json", "--time"]);
    assert_eq!(run.code, 0);
    assert!(
        run.stderr
            .contains("Hurwitz minors (multi-modular evaluation-interpolation"),
        "{}",
        run.stderr
    );
    assert!(run.stderr.lines().count() >= 5);
    serde_json::from_str::<serde_json::Value>(&run.stdout).expect("stdout stays pure JSON");
}
