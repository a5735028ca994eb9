//! Characteristic polynomials and Hurwitz minors against textbook formulas, Liu's Hopf
//! conditions on matrices built from known roots, and the paper's Eq. 22 -> Eq. 24, 25
//! (transcribed here, independently of the model code).

use hopf_derive::{
    analyse, characteristic_coefficients, hopf_conditions, hurwitz_minors, Algorithm, Error,
};
use hopf_poly::{BigRational, Poly, PolyMatrix, VarMap};
use num_traits::{Signed, Zero};

fn p(text: &str) -> Poly {
    Poly::parse(text).unwrap()
}

fn matrix(text: &str) -> PolyMatrix {
    PolyMatrix::parse_text(text, &[]).unwrap()
}

/// The companion matrix of `lambda^n + c1 lambda^(n-1) + ... + cn` with symbolic `c_k`.
fn companion(n: usize) -> PolyMatrix {
    let names: Vec<String> = (1..=n).map(|k| format!("c{k}")).collect();
    let vars = VarMap::new(&names);
    let zero = Poly::zero_in(&vars);
    PolyMatrix::from_fn(n, &vars, |r, c| {
        if r + 1 < n {
            if c == r + 1 {
                zero.integer(1)
            } else {
                zero.clone()
            }
        } else {
            -Poly::var_in(&vars, n - 1 - c)
        }
    })
}

#[test]
fn companion_matrix_has_its_coefficients_and_textbook_minors() {
    for n in 2..=5 {
        let a = characteristic_coefficients(&companion(n)).unwrap();
        assert_eq!(a[0], p("1"));
        for (k, ak) in a.iter().enumerate().skip(1) {
            assert_eq!(ak, &p(&format!("c{k}")), "n = {n}, a{k}");
        }
    }
    let a = characteristic_coefficients(&companion(4)).unwrap();
    let d = hurwitz_minors(&a).unwrap();
    assert_eq!(d[0], p("c1"));
    assert_eq!(d[1], p("c1*c2 - c3"));
    assert_eq!(d[2], p("c1*c2*c3 - c1^2*c4 - c3^2"));
    assert_eq!(d[3], p("c4*(c1*c2*c3 - c1^2*c4 - c3^2)"));
}

/// Orlando: for a monic polynomial with roots r_i, Delta_{n-1} = (-1)^(n(n-1)/2) prod (r_i + r_j).
#[test]
fn triangular_matrix_with_known_eigenvalues_obeys_orlando() {
    for n in 2..=5 {
        let roots: Vec<String> = (1..=n).map(|i| format!("r{i}")).collect();
        let rows: Vec<String> = (0..n)
            .map(|r| {
                (0..n)
                    .map(|c| match r.cmp(&c) {
                        std::cmp::Ordering::Equal => roots[r].clone(),
                        std::cmp::Ordering::Less => format!("{}", r + 2 * c + 1),
                        std::cmp::Ordering::Greater => "0".into(),
                    })
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .collect();
        let a = characteristic_coefficients(&matrix(&rows.join("\n"))).unwrap();
        let minors = hurwitz_minors(&a).unwrap();
        let mut product = p("1");
        for i in 0..n {
            for j in i + 1..n {
                product = &product * &p(&format!("{} + {}", roots[i], roots[j]));
            }
        }
        if (n * (n - 1) / 2) % 2 == 1 {
            product = -product;
        }
        assert_eq!(minors[n - 2], product, "n = {n}");
        // And Delta_n = a_n Delta_{n-1}.
        assert_eq!(minors[n - 1], &a[n] * &minors[n - 2]);
    }
}

/// A real block-diagonal matrix with the roots `s +- i w` (a rotation block, `s` given as text)
/// and the given further parts: a real root `r` is a 1x1 block, a pair `a +- i b` a 2x2 block.
fn with_roots(s: &str, w: i64, real: &[i64], pairs: &[(i64, i64)]) -> PolyMatrix {
    let text = |x: i64| x.to_string();
    let mut blocks: Vec<Vec<Vec<String>>> =
        vec![vec![vec![s.into(), text(w)], vec![text(-w), s.into()]]];
    blocks.extend(real.iter().map(|&r| vec![vec![text(r)]]));
    blocks.extend(
        pairs
            .iter()
            .map(|&(a, b)| vec![vec![text(a), text(b)], vec![text(-b), text(a)]]),
    );
    let n: usize = blocks.iter().map(Vec::len).sum();
    let mut rows = vec![vec!["0".to_string(); n]; n];
    let mut at = 0;
    for b in &blocks {
        for (r, row) in b.iter().enumerate() {
            for (c, x) in row.iter().enumerate() {
                rows[at + r][at + c] = x.clone();
            }
        }
        at += b.len();
    }
    let text: Vec<String> = rows.iter().map(|r| r.join(", ")).collect();
    matrix(&text.join("\n"))
}

/// The constant value of a polynomial with no variables.
fn value(p: &Poly) -> BigRational {
    p.constant_value().unwrap_or_else(BigRational::zero)
}

/// Whether Liu's conditions hold for `a`, and `omega^2` by Liu's formula.
fn liu(a: &PolyMatrix) -> (bool, Option<BigRational>) {
    let analysis = analyse(a, Algorithm::Auto).unwrap();
    let h = analysis.hopf.expect("n >= 2");
    let holds = value(&h.zero).is_zero() && h.positive.iter().all(|(_, p)| value(p).is_positive());
    let w2 = h
        .omega_squared
        .map(|w| value(w.numerator()) / value(w.denominator()));
    (holds, w2)
}

/// The stable parts used for n = 2..6: `n - 2` further roots with negative real parts.
fn stable_parts(n: usize) -> (Vec<i64>, Vec<(i64, i64)>) {
    match n {
        2 => (vec![], vec![]),
        3 => (vec![-2], vec![]),
        4 => (vec![], vec![(-1, 3)]),
        5 => (vec![-4], vec![(-1, 2)]),
        _ => (vec![-1, -5], vec![(-2, 7)]),
    }
}

#[test]
fn liu_conditions_hold_at_known_hopf_roots_and_give_omega() {
    for n in 2..=6 {
        let (real, pairs) = stable_parts(n);
        let (holds, w2) = liu(&with_roots("0", 3, &real, &pairs));
        assert!(
            holds,
            "n = {n}: +-3i with stable others is a Hopf configuration"
        );
        assert_eq!(
            w2,
            Some(BigRational::from_integer(9.into())),
            "n = {n}: omega^2 = 3^2"
        );
    }
}

#[test]
fn liu_conditions_fail_when_a_root_moves() {
    for n in 3..=6 {
        let (mut real, mut pairs) = stable_parts(n);
        // A stable root moved to the right half-plane.
        if let Some(r) = real.first_mut() {
            *r = -*r;
        } else {
            pairs[0].0 = -pairs[0].0;
        }
        assert!(
            !liu(&with_roots("0", 3, &real, &pairs)).0,
            "n = {n}: an unstable root"
        );
    }
    for n in 2..=6 {
        let (real, pairs) = stable_parts(n);
        // The imaginary pair moved off the axis, either way: Delta_(n-1) no longer vanishes.
        for s in ["-1/10", "1/10"] {
            let a = with_roots(s, 3, &real, &pairs);
            assert!(!liu(&a).0, "n = {n}: the pair at {s} +- 3i");
        }
    }
}

#[test]
fn omega_squared_is_a2_for_n_2_and_a3_over_a1_for_n_3() {
    for (n, numerator, denominator) in [(2, "c2", "1"), (3, "c3", "c1"), (4, "c4*c1", "c1*c2 - c3")]
    {
        let a = characteristic_coefficients(&companion(n)).unwrap();
        let d = hurwitz_minors(&a).unwrap();
        let w = hopf_conditions(&a, &d).unwrap().omega_squared.unwrap();
        assert_eq!(w.numerator(), &p(numerator), "n = {n}");
        assert_eq!(w.denominator(), &p(denominator), "n = {n}");
    }
}

#[test]
fn liu_lists_delta_n_minus_1_zero_and_a_n_and_lower_minors_positive() {
    let a = characteristic_coefficients(&companion(6)).unwrap();
    let d = hurwitz_minors(&a).unwrap();
    let h = hopf_conditions(&a, &d).unwrap();
    assert_eq!(h.zero, d[4]);
    let labels: Vec<&str> = h.positive.iter().map(|(l, _)| l.as_str()).collect();
    assert_eq!(labels, ["a6", "Delta_1", "Delta_2", "Delta_3", "Delta_4"]);
    // A 1x1 matrix has no pair of imaginary roots.
    let one = characteristic_coefficients(&matrix("x")).unwrap();
    assert!(hopf_conditions(&one, &hurwitz_minors(&one).unwrap()).is_none());
}

#[test]
fn lambda_is_reserved() {
    let a = matrix("lambda, 1\n0, 2");
    assert_eq!(
        characteristic_coefficients(&a),
        Err(Error::ReservedVariable("lambda".into()))
    );
}

/// The paper's Eq. 22 as typed in `examples/panel-2mode.txt` (from the paper's text).
const EQ22: &str = include_str!("../../../../examples/panel-2mode.txt");

#[test]
fn eq22_gives_the_papers_eq24_and_eq25() {
    let analysis = analyse(&matrix(EQ22), Algorithm::Auto).unwrap();
    let a = &analysis.coefficients;
    // Eq. 24 as printed.
    assert_eq!(a[0], p("1"));
    assert_eq!(a[1], p("2*p2"));
    assert_eq!(a[2], p("17*pi^4 - 5*pi^2*R_T + p2^2"));
    assert_eq!(a[3], p("(17*pi^4 - 5*pi^2*R_T)*p2"));
    assert_eq!(a[4], p("16*pi^8 - 20*pi^6*R_T + 4*pi^4*R_T^2 + 64/9*p1^2"));
    // Eq. 25 as printed.
    let d = &analysis.minors;
    assert_eq!(d[0], p("2*p2"));
    assert_eq!(d[1], p("p2*(17*pi^4 - 5*pi^2*R_T) + 2*p2^3"));
    assert_eq!(
        d[2],
        p("p2^2*(225*pi^8 - 90*pi^6*R_T + 9*pi^4*R_T^2 + 34*pi^4*p2^2 - 10*pi^2*R_T*p2^2 - 256/9*p1^2)")
    );
    // Theorem 3 for n = 4: omega^2 = Delta_1 / Delta_2 * a4.
    let w = analysis.hopf.unwrap().omega_squared.unwrap();
    assert_eq!(w.numerator(), &(&a[4] * &d[0]));
    assert_eq!(w.denominator(), &d[1]);
}
