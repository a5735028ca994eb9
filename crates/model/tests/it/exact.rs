//! Model files: the exact analysis of the classic examples against closed forms from the
//! literature, and the refusals of bad models (each names what, where and what is allowed).

use hopf_model::{Error as ModelError, Model};
use hopf_poly::{Poly, RationalFunction};

fn example(name: &str) -> Model {
    let path = format!(
        "{}/../../examples/models/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).expect("example model");
    Model::from_toml(&text).expect("valid model")
}

/// `p` with `name` replaced by the rational `value` (a number), as a rational function.
fn at(p: &Poly, values: &[(&str, &str)]) -> RationalFunction {
    let mut f = RationalFunction::from_poly(p.clone());
    for (name, value) in values {
        f = f
            .substitute_by(name, &RationalFunction::parse(value).unwrap())
            .unwrap();
    }
    f
}

#[test]
fn brusselator_coefficients_are_the_textbook_ones() {
    // Strogatz 8.3: tr J = b - 1 - a^2, det J = a^2.
    let a = example("brusselator.toml").analyse(1e6).unwrap();
    let c = &a.hurwitz.coefficients;
    assert_eq!(c[1], Poly::parse_in("a^2 - b + 1", c[1].vars()).unwrap());
    assert_eq!(c[2], Poly::parse_in("a^2", c[2].vars()).unwrap());
    let hopf = a.hurwitz.hopf.unwrap();
    assert_eq!(hopf.zero, c[1]);
}

#[test]
fn lorenz_needs_its_root_and_gives_the_classic_hopf_point() {
    let m = example("lorenz.toml");
    let a = m.analyse(1e6).unwrap();
    // With s^2 = beta (r - 1) reduced away, the coefficients are free of s:
    // lambda^3 + (sigma + beta + 1) lambda^2 + beta (r + sigma) lambda + 2 sigma beta (r - 1).
    for c in &a.hurwitz.coefficients {
        assert_eq!(c.degree_in("s"), 0, "{c}");
    }
    let c = &a.hurwitz.coefficients;
    assert_eq!(
        c[3],
        Poly::parse_in("2*sigma*beta*(r - 1)", c[3].vars()).unwrap()
    );
    // r_H = sigma (sigma + beta + 3) / (sigma - beta - 1) (Sparrow 1982): at sigma = 10,
    // beta = 8/3 it is 470/19, where Delta_2 vanishes exactly.
    let zero = &a.hurwitz.hopf.unwrap().zero;
    assert!(at(zero, &[("sigma", "10"), ("beta", "8/3"), ("r", "470/19")]).is_zero());
    assert!(!at(zero, &[("sigma", "10"), ("beta", "8/3"), ("r", "24")]).is_zero());
}

#[test]
fn rosenzweig_macarthur_hopf_condition_is_the_paradox_of_enrichment() {
    let a = example("rosenzweig-macarthur.toml").analyse(1e6).unwrap();
    // K_H = (e + m h) / (a h (e - m h)) (Rosenzweig 1971), here with r = 1, a = 1, h = 1,
    // e = 1, m = 2/5: K_H = 7/3.
    let zero = a.hurwitz.hopf.unwrap().zero;
    let base = [("r", "1"), ("a", "1"), ("h", "1"), ("e", "1"), ("m", "2/5")];
    let with_k = |k: &'static str| {
        let mut v = base.to_vec();
        v.push(("K", k));
        at(&zero, &v)
    };
    assert!(with_k("7/3").is_zero());
    assert!(!with_k("2").is_zero());
    // The assumption printed for the cleared denominator: K a e (e - m h) > 0.
    let d = &a.linearisation.denominator;
    assert_eq!(d, &Poly::parse_in("K*a*e*(e - m*h)", d.vars()).unwrap());
}

#[test]
fn selkov_hopf_curve_is_strogatz_s() {
    let a = example("selkov.toml").analyse(1e6).unwrap();
    // tr J = 0 on b^4 + (2a - 1) b^2 + a + a^2 = 0 (Strogatz, Example 7.3.2), cleared by
    // D = a + b^2 > 0: Delta_1(D J) = -D tr J... up to the positive factor.
    let zero = a.hurwitz.hopf.unwrap().zero;
    let closed = Poly::parse_in("b^4 + (2*a - 1)*b^2 + a + a^2", zero.vars()).unwrap();
    assert_eq!(zero, closed);
}

#[test]
fn the_panel_model_file_gives_the_derived_panel() {
    let m = example("panel-2mode.toml");
    let a = m.analyse(1e6).unwrap();
    let d = hopf_derive::derive(
        &hopf_poly::PolyMatrix::parse_text(
            "0, 0, 1, 0\n0, 0, 0, 1\n-(pi^4 - R_T*pi^2), 8/3*p1, -p2, 0\n-8/3*p1, -(16*pi^4 - 4*R_T*pi^2), 0, -p2",
            &["lambda"],
        )
        .unwrap(),
        hopf_derive::Algorithm::Bareiss,
        None,
    )
    .unwrap();
    assert_eq!(a.hurwitz.coefficients, d.coefficients);
    assert_eq!(a.hurwitz.minors, d.minors);
}

fn refusal(text: &str) -> String {
    let e = Model::from_toml(text).expect_err("a bad model");
    let s = e.to_string();
    assert!(!s.contains('\n'), "one line: {s}");
    s
}

const HEAD: &str = "[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\"]\n";

#[test]
fn bad_models_are_refused_with_what_and_where() {
    let s = refusal(&format!(
        "{HEAD}[equations]\nx = \"y\"\ny = \"-x + q\"\n[equilibrium]\nx = \"0\"\ny = \"0\"\n"
    ));
    assert!(
        s.contains("unknown name `q`") && s.contains("line 6, column 11"),
        "{s}"
    );
    let s = refusal("[model]\nstates = [\"x\"]\nparameters = [\"x\"]\n[equations]\nx = \"-x\"\n");
    assert!(
        s.contains("declared twice") && s.contains("a state") && s.contains("a parameter"),
        "{s}"
    );
    let s = refusal(&format!("{HEAD}[equations]\nx = \"y\"\n"));
    assert!(s.contains("`y` has no [equations] entry"), "{s}");
    let s = refusal(&format!(
        "{HEAD}[equations]\nx = \"y\"\ny = \"-x\"\nz = \"1\"\n"
    ));
    assert!(
        s.contains("line 7: `z` in [equations] is not a state"),
        "{s}"
    );
    let s = refusal(&format!(
        "{HEAD}[equations]\nx = \"y\"\ny = \"a - x\"\n[equilibrium]\nx = \"0\"\ny = \"0\"\n"
    ));
    assert!(
        s.contains("not one: the equation for `y` is a there"),
        "{s}"
    );
    let s = refusal("[model]\nstates = [\"lambda\"]\n[equations]\nlambda = \"-lambda\"\n");
    assert!(s.contains("`lambda`") && s.contains("reserved"), "{s}");
    let s = refusal(&format!("{HEAD}[equations]\nx = \"y\"\ny = \"-x +* a\"\n"));
    assert!(s.contains("line 6, column 10"), "{s}");
    let s = refusal(&format!(
        "{HEAD}[equations]\nx = \"y\"\ny = \"exp(x) - 1\"\n"
    ));
    assert!(
        s.contains("`exp(` is a function call") && s.contains("line 6, column 6"),
        "{s}"
    );
    let s = refusal(&format!(
        "{HEAD}[equations]\nx = \"y\"\ny = \"1/x - 1/x\"\n[equilibrium]\nx = \"0\"\ny = \"0\"\n"
    ));
    assert!(s.contains("denominator") && s.contains("vanishes"), "{s}");
    let s = refusal(&format!(
        "{HEAD}[roots]\ns = \"1/a\"\n[equations]\nx = \"y\"\ny = \"-x\"\n"
    ));
    assert!(s.contains("polynomial in the parameters"), "{s}");
    let s = refusal(&format!(
        "{HEAD}[equations]\nx = \"y\"\ny = \"-x\"\n[values]\nb = 1\n"
    ));
    assert!(s.contains("`b`") && s.contains("not a parameter"), "{s}");
    let s = refusal(&format!("{HEAD}[equation]\nx = \"y\"\n"));
    assert!(s.starts_with("line 4: unknown field `equation`"), "{s}");
    assert!(matches!(
        Model::from_toml("[model]\nstates = []\n[equations]\n"),
        Err(ModelError::File { .. })
    ));
}

#[test]
fn xpp_files_read_the_usual_subset_and_refuse_the_rest() {
    let m = Model::from_xpp("# comment\nx' = a - (b + 1)*x + x^2*y\ndy/dt = b*x - x^2*y\nnumber two=2\npar a=1, b=two\n").err();
    // `number` values are for expressions only; `par b=two` is not a number.
    assert!(m.unwrap().to_string().contains("`two`"));
    let m =
        Model::from_xpp("x'=-x+y\ny'=-y\npar a = 1\ninit x=0.5\ndone\nthis is ignored\n").unwrap();
    assert_eq!(m.states, ["x", "y"]);
    assert_eq!(m.values, [("a".to_string(), 1.0)]);
    assert!(m
        .analyse(1e6)
        .unwrap_err()
        .to_string()
        .contains("needs an exact equilibrium"));
    // Issue 20: `aux` and `@` lines do not change the vector field; they are read past with
    // a note naming their lines.
    let m = Model::from_xpp("x' = -x\naux e = x^2\n").unwrap();
    assert_eq!(m.ignored[0].kind, hopf_model::Ignored::Aux);
    assert_eq!(m.ignored[0].lines, [2]);
    let m = Model::from_xpp("x' = -x\n@ total=100\n").unwrap();
    assert_eq!(m.ignored[0].kind, hopf_model::Ignored::Options);
    let e = Model::from_xpp("x' = -x\ntable t data.tab\n")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("line 2:") && e.contains("`table`"), "{e}");
}
