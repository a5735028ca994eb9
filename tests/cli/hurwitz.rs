//! End-to-end tests of `hopf hurwitz` and `hopf derive`: output shapes and every bad input.

use crate::common::{assert_input_error, hopf, scratch_file};
use hopf_poly::{Poly, VarMap};

fn poly_from_json(v: &serde_json::Value, vars: &VarMap) -> Poly {
    Poly::parse_in(v.as_str().expect("string"), vars).expect("SymPy syntax parses back")
}

/// The `variables` of a JSON report, in order.
fn variable_names(doc: &serde_json::Value) -> Vec<String> {
    doc["variables"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect()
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
    assert_eq!(keys.len(), 4);
    for k in ["variables", "charpoly", "hurwitz", "hopf"] {
        assert!(keys.contains(&k), "missing {k}");
    }
    let names = variable_names(&doc);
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
    assert!(run.stdout.contains("omega^2 = a4 * Delta_1 / Delta_2"));
    assert!(run.stdout.ends_with('\n'));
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
    // The last minor's term counts, 6, 43, 217, 820 for N = 2..5 (python-flint, benches/compare/peers.py).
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

/// A pseudo-random n x n matrix over x, y with small integer coefficients (xorshift, seeded).
fn random_matrix(n: usize, seed: u64) -> String {
    let mut state = seed;
    let mut next = |m: u64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state % m) as i64
    };
    let mut rows = Vec::new();
    for _ in 0..n {
        let row: Vec<String> = (0..n)
            .map(|_| format!("{}*x + {}*y + {}", next(5) - 2, next(3) - 1, next(7) - 3))
            .collect();
        rows.push(row.join(", "));
    }
    rows.join("\n")
}

/// The coefficients a0..an of det(lambda I - A) by Laplace expansion (not Berkowitz).
fn charpoly_by_laplace(text: &str) -> Vec<Poly> {
    let a = hopf_poly::PolyMatrix::parse_text(text, &[]).unwrap();
    let n = a.rows();
    let vars = a.vars().with_var("lambda");
    let lambda = Poly::var_in(&vars, vars.index_of("lambda").unwrap());
    let shifted = hopf_poly::PolyMatrix::from_fn(n, &vars, |r, c| {
        let entry = -a.get(r, c).with_vars(&vars).unwrap();
        if r == c {
            &entry + &lambda
        } else {
            entry
        }
    });
    let det = shifted.det_laplace().unwrap();
    let by_power = det.coefficients_in_var("lambda");
    (0..=n)
        .map(|k| {
            by_power[n - k]
                .with_vars(a.vars())
                .unwrap_or_else(|_| by_power[n - k].clone())
        })
        .collect()
}

/// Delta_1..Delta_n from a Hurwitz matrix built here, H[r][c] = a_(2r - c) (1-based), by Laplace.
fn minors_by_laplace(a: &[Poly]) -> Vec<Poly> {
    let n = a.len() - 1;
    let vars = a[0].vars().clone();
    let h = hopf_poly::PolyMatrix::from_fn(n, &vars, |r, c| {
        let k = 2 * (r as isize + 1) - (c as isize + 1);
        if (0..=n as isize).contains(&k) {
            a[k as usize].clone()
        } else {
            Poly::zero_in(&vars)
        }
    });
    (1..=n)
        .map(|m| h.leading(m).det_laplace().unwrap())
        .collect()
}

#[test]
fn json_hopf_object_equals_an_independent_computation_for_n_1_to_6() {
    for n in 1..=6 {
        for seed in [7u64, 1234567] {
            let text = random_matrix(n, seed + n as u64);
            let file = scratch_file(&format!("random-{n}-{seed}.txt"), &text);
            let run = hopf(&["hurwitz", file.to_str().unwrap(), "--format", "json"]);
            assert_eq!(run.code, 0, "{}", run.stderr);
            let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
            let vars = VarMap::new(&variable_names(&doc));
            let a: Vec<Poly> = charpoly_by_laplace(&text)
                .iter()
                .map(|p| p.with_vars(&vars).unwrap())
                .collect();
            let d = minors_by_laplace(&a);
            let json = |v: &serde_json::Value| poly_from_json(v, &vars);
            if n == 1 {
                assert!(doc["hopf"].is_null(), "n = 1 has no Hopf pair");
                continue;
            }
            let hopf = &doc["hopf"];
            assert_eq!(json(&hopf["zero"]), d[n - 2], "n = {n}: Delta_(n-1)");
            let positive: Vec<Poly> = hopf["positive"]
                .as_array()
                .unwrap()
                .iter()
                .map(json)
                .collect();
            let mut expected = vec![a[n].clone()];
            expected.extend(d[..n - 2].iter().cloned());
            assert_eq!(positive, expected, "n = {n}: a_n, Delta_1..Delta_(n-2)");
            // omega^2 = a_n Delta_(n-3) / Delta_(n-2), Delta_0 = Delta_(-1) = 1: compared crosswise.
            let one = Poly::parse_in("1", &vars).unwrap();
            let minor = |k: isize| {
                if k <= 0 {
                    one.clone()
                } else {
                    d[k as usize - 1].clone()
                }
            };
            let w = hopf["omega_squared"].as_array().unwrap();
            let (num, den) = (json(&w[0]), json(&w[1]));
            let (num_e, den_e) = (&a[n] * &minor(n as isize - 3), minor(n as isize - 2));
            assert_eq!(&num * &den_e, &num_e * &den, "n = {n}: omega^2");
        }
    }
}
