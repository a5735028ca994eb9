//! `hopf hurwitz --poly` and `--format smtlib`: the characteristic polynomial given directly,
//! and Liu's conditions as an SMT-LIB formula. Where `python3 -c 'import z3'` works (the
//! `z3-solver` package), z3 decides the formulas; otherwise their structure is checked.

use std::process::Command;

use crate::common::{assert_input_error, hopf, scratch_file, stdout_of};

/// z3's verdict on `formula` (written to the scratch file `name`) through its Python
/// bindings, or `None` where they are missing.
fn z3_verdict(name: &str, formula: &str) -> Option<String> {
    let has_z3 = Command::new("python3")
        .args(["-c", "import z3"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !has_z3 {
        return None;
    }
    let file = scratch_file(name, formula);
    let script = format!(
        "import z3\ns = z3.Solver()\ns.from_file({:?})\nprint(s.check())",
        file.to_str().unwrap()
    );
    let out = Command::new("python3")
        .args(["-c", &script])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    Some(String::from_utf8_lossy(&out.stdout).trim().to_string())
}

#[test]
fn the_brusselator_has_a_hopf_point_with_positive_parameters() {
    // J = [[b - 1, a^2], [-b, -a^2]]: a1 = a^2 - b + 1 must vanish with a2 = a^2 > 0, which
    // b = 1 + a^2 does (Strogatz, 8.3), so the formula with a, b > 0 is satisfiable.
    let formula = stdout_of(&[
        "model",
        "examples/models/brusselator.toml",
        "--format",
        "smtlib",
        "--positive",
        "a,b",
    ]);
    assert!(
        formula.contains("(set-logic QF_NRA)\n(declare-fun a () Real)\n(declare-fun b () Real)\n")
    );
    assert!(
        formula.contains("(define-fun hopf () Bool (and (= (+ (* a a) (- b) 1) 0) (> (* a a) 0)))")
    );
    assert!(formula.contains("(assert (> a 0))\n(assert (> b 0))\n(assert hopf)\n(check-sat)\n"));
    if let Some(verdict) = z3_verdict("brusselator.smt2", &formula) {
        assert_eq!(verdict, "sat");
    }
}

#[test]
fn a_system_without_hopf_point_is_unsatisfiable() {
    // lambda^2 + (a^2 + 1) lambda + b: Delta_1 = a^2 + 1 never vanishes over the reals.
    let formula = stdout_of(&[
        "hurwitz",
        "--poly",
        "lambda^2 + (a^2 + 1)*lambda + b",
        "--format",
        "smtlib",
        "--positive",
        "all",
    ]);
    assert!(formula.contains("(define-fun hopf () Bool (and (= (+ (* a a) 1) 0) (> b 0)))"));
    assert!(formula.contains("(define-fun stable () Bool (and (> b 0) (> (+ (* a a) 1) 0)))"));
    if let Some(verdict) = z3_verdict("no-hopf.smt2", &formula) {
        assert_eq!(verdict, "unsat");
    }
}

#[test]
fn a_polynomial_is_analysed_like_its_companion_matrix() {
    // The companion matrix of lambda^3 + a lambda^2 + b lambda + c has the same
    // characteristic polynomial, so the same minors and conditions.
    let matrix = scratch_file("companion.txt", "0, 1, 0\n0, 0, 1\n-c, -b, -a\n");
    let json =
        |args: &[&str]| -> serde_json::Value { serde_json::from_str(&stdout_of(args)).unwrap() };
    let from_poly = json(&[
        "hurwitz",
        "--poly",
        "2*s^3 + 2*a*s^2 + 2*b*s + 2*c",
        "--var",
        "s",
        "--format",
        "json",
    ]);
    let from_matrix = json(&["hurwitz", matrix.to_str().unwrap(), "--format", "json"]);
    let polys = |v: &serde_json::Value| -> Vec<hopf_poly::Poly> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|p| hopf_poly::Poly::parse(p.as_str().unwrap()).unwrap())
            .collect()
    };
    for key in ["charpoly", "hurwitz"] {
        assert_eq!(polys(&from_poly[key]), polys(&from_matrix[key]), "{key}");
    }
    assert_eq!(from_poly["hopf"]["zero"], "a*b - c");
    assert_eq!(from_poly["variables"], serde_json::json!(["a", "b", "c"]));
}

#[test]
fn every_new_flag_refuses_bad_input() {
    let poly = |extra: &[&str]| {
        let mut args = vec!["hurwitz", "--poly"];
        args.extend_from_slice(extra);
        hopf(&args)
    };
    assert_input_error(&poly(&["lambda^2 +"]), "--poly: 1:");
    assert_input_error(&poly(&["a*lambda^2 + 1"]), "is not a number");
    assert_input_error(&poly(&["a + b"]), "its degree in `lambda` is 0");
    assert_input_error(&poly(&["x^41 + 1", "--var", "x"]), "above the 40");
    assert_input_error(
        &poly(&["lambda^2 + a", "--var", "2x"]),
        "--var 2x: not a variable name",
    );
    assert_input_error(
        &hopf(&["hurwitz", "examples/panel-2mode.txt", "--var", "s"]),
        "use it with --poly",
    );
    assert_input_error(
        &poly(&["lambda^2 + a", "--positive", "a"]),
        "use it with --format smtlib",
    );
    assert_input_error(
        &poly(&["lambda^2 + a", "--format", "smtlib", "--positive", "q"]),
        "--positive q: `q` is not a variable here; the variables are a",
    );
    assert_input_error(
        &hopf(&[
            "model",
            "examples/models/brusselator.toml",
            "--hopf",
            "b",
            "--format",
            "smtlib",
        ]),
        "use it without --hopf",
    );
    assert_input_error(
        &hopf(&[
            "model",
            "examples/models/brusselator.toml",
            "--positive",
            "z",
            "--format",
            "smtlib",
        ]),
        "`z` is not a variable here",
    );
    assert_input_error(
        &hopf(&[
            "model",
            "examples/models/brusselator.toml",
            "--positive",
            "a",
        ]),
        "use it with --format smtlib",
    );
    assert_input_error(
        &hopf(&[
            "model",
            "examples/models/brusselator.ode",
            "--positive",
            "a",
            "--format",
            "smtlib",
        ]),
        "equilibrium in closed form",
    );
}
