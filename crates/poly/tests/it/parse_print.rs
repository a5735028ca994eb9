//! The parser and the printers: exact numbers, errors with positions, print-then-parse round trips.

use crate::common::arb_poly;
use hopf_poly::{ratio, Error, Poly, Syntax};
use proptest::prelude::*;

fn p(text: &str) -> Poly {
    Poly::parse(text).unwrap()
}

fn error_of(text: &str) -> (usize, usize, String) {
    match Poly::parse(text) {
        Err(Error::Parse {
            line,
            column,
            message,
        }) => (line, column, message),
        other => panic!("expected a parse error for {text:?}, got {other:?}"),
    }
}

/// One data-driven check: `input` parses to the same polynomial as `expected`.
fn check(input: &str, expected: &str) {
    assert_eq!(p(input), p(expected), "{input} should equal {expected}");
}

#[test]
fn operators_and_precedence() {
    check("2 + 3 * x", "3*x + 2");
    check("-x^2", "-(x^2)");
    check("x ** 3", "x^3");
    check("2^3^2", "512");
    check("(x + y)^2", "x^2 + 2*x*y + y^2");
    check("x - -y", "x + y");
    check("+x", "x");
    check("6/4*x", "3/2*x");
    check("x/2/3", "x/6");
    check("2*x^(1+1)", "2*x^2");
}

#[test]
fn numbers_are_read_exactly() {
    assert_eq!(p("0.25").constant_value(), Some(ratio(1, 4)));
    assert_eq!(p("8/3").constant_value(), Some(ratio(8, 3)));
    assert_eq!(
        p("78.55e9").constant_value(),
        Some(ratio(78_550_000_000, 1))
    );
    assert_eq!(
        p("22.68e-6").constant_value(),
        Some(ratio(2268, 100_000_000))
    );
    assert_eq!(p(".5").constant_value(), Some(ratio(1, 2)));
    assert_eq!(p("1E+2").constant_value(), Some(ratio(100, 1)));
    let big = "123456789012345678901234567890123456789";
    assert_eq!(p(big).to_plain(), big);
}

#[test]
fn identifiers_follow_the_usual_rule() {
    let q = p("R_T + p1 + _x9 + pi");
    assert_eq!(q.used_variables(), vec!["R_T", "p1", "_x9", "pi"]);
}

#[test]
fn errors_say_where_and_what() {
    let (l, c, m) = error_of("x + $");
    assert_eq!((l, c), (1, 5));
    assert!(m.contains("unexpected character '$'"), "{m}");

    let (l, c, m) = error_of("(x + 1");
    assert_eq!((l, c), (1, 7));
    assert!(m.contains("`)`"), "{m}");

    let (_, c, m) = error_of("x + 1)");
    assert_eq!(c, 6);
    assert!(m.contains("end of the expression"), "{m}");

    let (_, c, m) = error_of("x / 0");
    assert_eq!(c, 3);
    assert!(m.contains("division by zero"), "{m}");

    let (_, _, m) = error_of("x / y");
    assert!(m.contains("only by a constant"), "{m}");

    let (_, _, m) = error_of("x^70000");
    assert!(m.contains("limit"), "{m}");

    let (_, _, m) = error_of("x^-1");
    assert!(m.contains("non-negative integer"), "{m}");

    let (_, _, m) = error_of("x^(1/2)");
    assert!(m.contains("non-negative integer"), "{m}");

    let (_, _, m) = error_of("x^y");
    assert!(m.contains("constant"), "{m}");

    let (_, _, m) = error_of("");
    assert!(m.contains("expected an expression"), "{m}");

    let (_, _, m) = error_of("2 x");
    assert!(m.contains("expected an operator"), "{m}");

    let (l, c, _) = error_of("x +\n  * y");
    assert_eq!((l, c), (2, 3));
}

#[test]
fn printers_write_the_expected_forms() {
    let q = p("8/3*p1^2 - pi^4 + 1");
    let q = Poly::parse_in(&q.to_plain(), &hopf_poly::VarMap::new(&["pi", "p1"])).unwrap();
    assert_eq!(q.to_plain(), "-pi^4 + 8/3*p1^2 + 1");
    assert_eq!(q.to_sympy(), "-pi**4 + 8/3*p1**2 + 1");
    assert_eq!(q.to_latex(), "-\\pi^{4} + \\frac{8}{3} p_{1}^{2} + 1");
    assert_eq!(p("R_T").to_latex(), "R_{T}");
    assert_eq!(p("0").to_plain(), "0");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn print_then_parse_gives_back_the_polynomial(a in arb_poly(8)) {
        for syntax in [Syntax::Plain, Syntax::Sympy] {
            let text = a.print(syntax);
            let back = Poly::parse(&text).unwrap();
            prop_assert_eq!(&back, &a, "{}", text);
        }
    }

    #[test]
    fn random_garbage_never_panics(text in "[ -~\\n]{0,40}") {
        let _ = Poly::parse(&text);
    }

    #[test]
    fn expression_shaped_garbage_never_panics(text in "[xy0-9.e+*/^() -]{0,40}") {
        let _ = Poly::parse(&text);
    }
}
