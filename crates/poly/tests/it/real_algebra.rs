//! The exact tools of real algebra against slow or closed-form oracles: resultants against the
//! Sylvester determinant (Bareiss), gcds and square-free parts against known factors, real
//! roots against products of known linear and irreducible quadratic factors, signs at roots
//! against the arithmetic of `Q(sqrt k)`, signs at algebraic points against constructed zeros.

use std::cmp::Ordering;

use hopf_poly::{
    first_subresultant, ratio, rational, resultant, sign_at_point, BigRational, Poly, PolyMatrix,
    UniPoly, VarMap,
};
use num_traits::Zero;
use proptest::prelude::*;

#[test]
fn square_free_parts_in_x_with_content_and_unlucky_images() {
    let vars = VarMap::new(&["x", "y"]);
    let poly = |t: &str| Poly::parse_in(t, &vars).unwrap();
    // Square-free once the content y^2 is dropped (the certified path).
    let p = poly("y^2 * (x + 1) * (x - y)");
    assert_eq!(
        p.square_free_part_in(0).unwrap(),
        poly("(x + 1) * (x - y)").primitive_part()
    );
    // Square-free, but its image at y = 3 (the first point tried) is (x - 3)^2: the gcd decides.
    let p = poly("(x - 3) * (x - y)");
    assert_eq!(p.square_free_part_in(0).unwrap(), p.primitive_part());
    // Not square-free: the gcd removes the repeated factor.
    let p = poly("(x - y)^2 * (x + y) * (y + 2)^3");
    assert_eq!(
        p.square_free_part_in(0).unwrap(),
        poly("(x - y) * (x + y)").primitive_part()
    );
    // Free of x.
    assert_eq!(poly("y^2 + 1").square_free_part_in(0).unwrap(), poly("1"));
    // Univariate: a square-free polynomial is its own (monic) square-free part.
    let u = UniPoly::parse("2*x^3 - x + 5", "x").unwrap();
    assert_eq!(u.square_free_part(), u.monic());
}

/// A random polynomial in `x`, `y` over `vars` with small integer coefficients and degrees up
/// to `degree` in each.
fn arb_bivariate(max_terms: usize, degree: u16) -> impl Strategy<Value = Poly> {
    prop::collection::vec(((-5i64..=5), (0..=degree), (0..=degree)), 1..=max_terms).prop_map(
        |terms| {
            let vars = VarMap::new(&["x", "y"]);
            Poly::from_terms(
                &vars,
                terms
                    .into_iter()
                    .map(|(c, i, j)| (rational(c), vec![i, j]))
                    .collect(),
            )
        },
    )
}

/// The Sylvester matrix of `a`, `b` in variable `index`, its determinant by Bareiss.
fn sylvester_determinant(a: &Poly, b: &Poly, index: usize) -> Poly {
    let ca = a.coefficients_in(index);
    let cb = b.coefficients_in(index);
    let size = ca.len() + cb.len() - 2;
    let mut rows: Vec<Vec<Poly>> = (0..cb.len() - 1)
        .map(|i| sylvester_row(&ca, i, size))
        .collect();
    rows.extend((0..ca.len() - 1).map(|i| sylvester_row(&cb, i, size)));
    PolyMatrix::from_rows(rows).unwrap().det_bareiss().unwrap()
}

/// Coefficients `c` (ascending) written descending from column `shift` in a row of `size`.
fn sylvester_row(c: &[Poly], shift: usize, size: usize) -> Vec<Poly> {
    let degree = c.len() - 1;
    (0..size)
        .map(|col| match col.checked_sub(shift) {
            Some(k) if k <= degree => c[degree - k].clone(),
            _ => c[0].zero(),
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn resultant_is_the_sylvester_determinant(a in arb_bivariate(6, 3), b in arb_bivariate(6, 3)) {
        for index in 0..2 {
            prop_assume!(a.degree(index) > 0 && b.degree(index) > 0);
            let fast = resultant(&a, &b, index).unwrap();
            prop_assert_eq!(&fast, &sylvester_determinant(&a, &b, index), "index {}", index);
        }
    }

    #[test]
    fn resultant_in_three_variables_is_the_sylvester_determinant(
        a in arb_bivariate(4, 2), b in arb_bivariate(4, 2), za in 0u16..=2, zb in 1u16..=2,
    ) {
        // A third variable z takes the subresultant route instead of the modular one.
        let vars = VarMap::new(&["x", "y", "z"]);
        let z = |p: &Poly, k: u16| &p.with_vars(&vars).unwrap() + &Poly::from_terms(&vars, vec![(rational(1), vec![1, 0, k])]);
        let (a, b) = (z(&a, za), z(&b, zb));
        prop_assume!(a.degree(1) > 0 && b.degree(1) > 0);
        prop_assert_eq!(resultant(&a, &b, 1).unwrap(), sylvester_determinant(&a, &b, 1));
    }

    #[test]
    fn the_first_subresultant_vanishes_at_a_common_root(a in arb_bivariate(4, 2), b in arb_bivariate(4, 2)) {
        // (x - y) divides a and b, so it divides S_1 = U a + V b = s_1 x + s_0.
        let line = Poly::parse_in("x - y", a.vars()).unwrap();
        let (a, b) = (&a * &line, &b * &line);
        prop_assume!(a.degree(0) >= 1 && b.degree(0) >= 1 && a.degree(0).max(b.degree(0)) >= 2);
        let [s0, s1] = first_subresultant(&a, &b, 0).unwrap();
        prop_assert_eq!(s0.degree(0) + s1.degree(0), 0);
        let s = &(&s1 * &a.var(0)) + &s0;
        prop_assert!(s.div_exact(&line).is_ok(), "{} is not a multiple of x - y", s);
    }

    #[test]
    fn the_first_subresultant_is_zero_where_the_gcd_is_quadratic(a in arb_bivariate(3, 2), b in arb_bivariate(3, 2)) {
        let quadratic = Poly::parse_in("x^2 + y*x + 1", a.vars()).unwrap();
        prop_assume!(!a.is_zero() && !b.is_zero());
        let [s0, s1] = first_subresultant(&(&a * &quadratic), &(&b * &quadratic), 0).unwrap();
        prop_assert!(s0.is_zero() && s1.is_zero(), "{} {}", s0, s1);
    }

    #[test]
    fn a_common_factor_makes_the_resultant_zero(a in arb_bivariate(4, 2), b in arb_bivariate(4, 2), c in arb_bivariate(3, 2)) {
        prop_assume!(c.degree(1) > 0);
        prop_assert!(resultant(&(&a * &c), &(&b * &c), 1).unwrap().is_zero());
    }

    #[test]
    fn gcd_finds_the_common_factor(a in arb_bivariate(4, 2), b in arb_bivariate(4, 2), c in arb_bivariate(3, 2)) {
        prop_assume!(!a.is_zero() && !b.is_zero() && !c.is_zero());
        let (ac, bc) = (&a * &c, &b * &c);
        let g = ac.gcd(&bc).unwrap();
        // g is c times gcd(a, b), up to a constant.
        let expected = (&c * &a.gcd(&b).unwrap()).primitive_part();
        prop_assert_eq!(g.primitive_part(), expected);
        prop_assert!(ac.div_exact(&g).is_ok() && bc.div_exact(&g).is_ok());
    }

    #[test]
    fn square_free_part_in_x_is_the_gcd_definitions(a in arb_bivariate(3, 2), b in arb_bivariate(3, 2), c in arb_bivariate(2, 2)) {
        // p = c(y)^2 a^2 b: its square-free part in x by definition is p / gcd(p, dp/dx) with
        // the factors free of x dropped; the modular certificate must not change that.
        let c = c.substitute(0, &c.one()).unwrap();
        prop_assume!(!a.is_zero() && !b.is_zero() && !c.is_zero());
        let p = &(&(&c * &c) * &(&a * &a)) * &b;
        let x = 0;
        let by_definition = {
            let primitive = p.div_exact(&p.content_in(x).unwrap()).unwrap();
            let g = primitive.gcd(&primitive.derivative(x)).unwrap();
            if primitive.degree(x) == 0 { p.one() } else { primitive.div_exact(&g).unwrap().primitive_part() }
        };
        prop_assert_eq!(p.square_free_part_in(x).unwrap(), by_definition);
    }

    #[test]
    fn square_free_part_drops_repeated_factors(a in arb_bivariate(3, 2), b in arb_bivariate(3, 2)) {
        prop_assume!(!a.is_constant() && !b.is_zero());
        let p = &(&a * &a) * &b;
        let s = p.square_free_part().unwrap();
        prop_assert_eq!(&s, &(&a * &b).square_free_part().unwrap());
        // Square-free: no factor in common with every derivative.
        let mut g = s.clone();
        for v in 0..2 {
            g = g.gcd(&s.derivative(v)).unwrap();
        }
        prop_assert!(g.is_constant());
        prop_assert!(p.div_exact(&s).is_ok());
    }

    #[test]
    fn split_monomial_content_multiplies_back(p in arb_bivariate(5, 3)) {
        let (c, monomial, rest) = p.split_monomial_content();
        let m = Poly::from_terms(p.vars(), vec![(c, monomial)]);
        prop_assert_eq!(&m * &rest, p.clone());
        if !p.is_zero() {
            prop_assert_eq!(rest.content(), rational(1));
            prop_assert!(rest.terms().any(|(_, e)| e[0] == 0));
            prop_assert!(rest.terms().any(|(_, e)| e[1] == 0));
        }
    }

    #[test]
    fn roots_of_products_of_known_factors(
        linear in prop::collection::vec(((-20i64..=20), (1i64..=6), (1usize..=3)), 0..5),
        quadratic in prop::collection::vec((2i64..=30, 1usize..=2), 0..3),
        scale in 1i64..=5,
    ) {
        // prod (x - n/d)^k * prod (x^2 - q)^k: the roots are the n/d and +-sqrt q.
        let mut p = UniPoly::constant(rational(scale));
        let mut expected: Vec<(f64, usize)> = Vec::new();
        let note = |value: f64, k: usize, expected: &mut Vec<(f64, usize)>| {
            match expected.iter_mut().find(|(v, _)| *v == value) {
                Some(e) => e.1 += k,
                None => expected.push((value, k)),
            }
        };
        for &(n, d, k) in &linear {
            for _ in 0..k {
                p = p.mul(&UniPoly::from_roots(&[ratio(n, d)]));
            }
            note(n as f64 / d as f64, k, &mut expected);
        }
        for &(q, k) in &quadratic {
            prop_assume!(((q as f64).sqrt().round() as i64).pow(2) != q);
            for _ in 0..k {
                p = p.mul(&UniPoly::from_integers(&[-q, 0, 1]));
            }
            note((q as f64).sqrt(), k, &mut expected);
            note(-(q as f64).sqrt(), k, &mut expected);
        }
        expected.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
        let roots = p.real_roots();
        prop_assert_eq!(roots.len(), expected.len());
        for (root, (value, k)) in roots.iter().zip(&expected) {
            prop_assert!((root.to_f64() - value).abs() <= 4.0 * f64::EPSILON * value.abs().max(1.0), "{:?} vs {}", root, value);
            prop_assert_eq!(root.multiplicity(), *k);
            let (lo, hi) = root.interval();
            prop_assert!(lo <= hi);
            prop_assert!(root.polynomial().eval(lo).is_zero() == (lo == hi));
        }
        // The roots in a window are those of the full list inside it.
        let (lo, hi) = (ratio(-3, 2), rational(4));
        let inside: Vec<f64> = p.real_roots_in(&lo, &hi).iter().map(|r| r.to_f64()).collect();
        let wanted: Vec<f64> = expected.iter().map(|e| e.0).filter(|v| (-1.5..=4.0).contains(v)).collect();
        prop_assert_eq!(inside, wanted);
    }

    #[test]
    fn sign_at_a_square_root_matches_arithmetic_in_q_sqrt_k(
        k in 2i64..=50,
        coefficients in prop::collection::vec(-6i64..=6, 1..6),
        root_index in 0usize..2,
    ) {
        prop_assume!(((k as f64).sqrt().round() as i64).pow(2) != k);
        let root = UniPoly::from_integers(&[-k, 0, 1]).real_roots().remove(root_index);
        let q = UniPoly::from_integers(&coefficients);
        // q(x) = A + B x modulo x^2 - k; at x = +-sqrt k its value is A +- B sqrt k.
        let (mut a, mut b) = (BigRational::zero(), BigRational::zero());
        let mut power = (rational(1), BigRational::zero()); // x^j = power.0 + power.1 x
        for c in q.coefficients() {
            a += c * &power.0;
            b += c * &power.1;
            power = (&power.1 * rational(k), power.0.clone());
        }
        let b = if root_index == 0 { -b } else { b };
        let expected = sign_of_a_plus_b_sqrt(&a, &b, k);
        prop_assert_eq!(root.sign_at(&q), expected);
        prop_assert_eq!(root.vanishes(&q), expected == Ordering::Equal);
    }

    #[test]
    fn sign_at_point_sees_constructed_zeros_and_offsets(
        g in arb_bivariate(3, 2), h in arb_bivariate(3, 2),
        k1 in 2i64..=12, k2 in 2i64..=12, offset in -3i64..=3,
        roots in (0usize..2, 0usize..2),
    ) {
        let square = |k: i64| ((k as f64).sqrt().round() as i64).pow(2) == k;
        prop_assume!(!square(k1) && !square(k2));
        let x = UniPoly::from_integers(&[-k1, 0, 1]).real_roots().remove(roots.0);
        let y = UniPoly::from_integers(&[-k2, 0, 1]).real_roots().remove(roots.1);
        let vars = g.vars().clone();
        let zero_at_point = &(&g * &Poly::parse_in(&format!("x^2 - {k1}"), &vars).unwrap())
            + &(&h * &Poly::parse_in(&format!("y^2 - {k2}"), &vars).unwrap());
        let f = &zero_at_point + &zero_at_point.integer(offset);
        prop_assert_eq!(sign_at_point(&f, 0, &x, 1, &y).unwrap(), offset.cmp(&0));
    }
}

/// The sign of `a + b sqrt k` (`k` not a square), exactly.
fn sign_of_a_plus_b_sqrt(a: &BigRational, b: &BigRational, k: i64) -> Ordering {
    let sa = a.cmp(&BigRational::zero());
    let sb = b.cmp(&BigRational::zero());
    if sa == sb || sb == Ordering::Equal {
        return sa;
    }
    if sa == Ordering::Equal {
        return sb;
    }
    // Opposite signs: the larger of a^2 and b^2 k wins.
    match (a * a).cmp(&(b * b * rational(k))) {
        Ordering::Greater => sa,
        _ => sb,
    }
}

#[test]
fn sign_at_point_with_a_shared_coordinate_polynomial() {
    // x0 = y0 = the real cube root of 2, both roots of x^3 - 2; f = x - y vanishes, x + y does
    // not, and x*y - 1.5874 is positive (2^(2/3) = 1.58740105...).
    let x = UniPoly::parse("x^3 - 2", "x")
        .unwrap()
        .real_roots()
        .remove(0);
    let y = UniPoly::parse("y^3 - 2", "y")
        .unwrap()
        .real_roots()
        .remove(0);
    let vars = VarMap::new(&["x", "y"]);
    let at =
        |text: &str| sign_at_point(&Poly::parse_in(text, &vars).unwrap(), 0, &x, 1, &y).unwrap();
    assert_eq!(at("x - y"), Ordering::Equal);
    assert_eq!(at("x^2 - x*y"), Ordering::Equal);
    assert_eq!(at("x + y"), Ordering::Greater);
    assert_eq!(at("x*y - 1.5874"), Ordering::Greater);
    assert_eq!(at("x*y - 1.5875"), Ordering::Less);
}

#[test]
fn sign_at_point_refuses_other_variables() {
    let x = UniPoly::parse("x - 1", "x").unwrap().real_roots().remove(0);
    let f = Poly::parse("x + y + z").unwrap();
    let error = sign_at_point(&f, 0, &x, 1, &x).unwrap_err();
    assert_eq!(
        error.to_string(),
        "`z` occurs in the polynomial, but only `x` and `y` may"
    );
    assert!(sign_at_point(&f, 0, &x, 0, &x).is_err());
    assert!(sign_at_point(&f, 0, &x, 7, &x).is_err());
}

#[test]
fn a_root_cluster_is_separated() {
    // prod (x - k/1000) for k = 1..20 and a Wilkinson-like spread: twenty roots in order.
    let roots: Vec<BigRational> = (1..=20).map(|k| ratio(k, 1000)).collect();
    let mut p = UniPoly::from_roots(&roots);
    p = p.mul(&UniPoly::from_integers(&[-2, 0, 1]));
    let found = p.real_roots();
    assert_eq!(found.len(), 22);
    for pair in found.windows(2) {
        assert_eq!(pair[0].compare(&pair[1]), Ordering::Less);
    }
    assert!((found[21].to_f64() - 2f64.sqrt()).abs() < 1e-15);
}

#[test]
fn resultant_edge_cases() {
    let vars = VarMap::new(&["x", "y"]);
    let p = |t: &str| Poly::parse_in(t, &vars).unwrap();
    // Against a constant: c^deg a; against zero: zero.
    assert_eq!(resultant(&p("x^2*y + 1"), &p("3"), 0).unwrap(), p("9"));
    assert!(resultant(&p("x + y"), &p("0"), 0).unwrap().is_zero());
    assert!(resultant(&p("x"), &p("y"), 5).is_err());
    // Res_x(x^2 - y, x - 1) = 1 - y.
    assert_eq!(
        resultant(&p("x^2 - y"), &p("x - 1"), 0).unwrap(),
        p("1 - y")
    );
    assert!(p("x").gcd(&p("0")).unwrap() == p("x") && p("0").gcd(&p("0")).unwrap().is_zero());
    // The first subresultant needs degrees (>= 1, >= 1) with one >= 2, and a known variable.
    for (a, b) in [("x + y", "x - y"), ("x^2 + y", "y"), ("y", "x^3")] {
        let e = first_subresultant(&p(a), &p(b), 0).unwrap_err();
        assert!(
            matches!(e, hopf_poly::Error::LowDegree { .. }),
            "{a}, {b}: {e}"
        );
    }
    assert!(first_subresultant(&p("x^2"), &p("x"), 5).is_err());
    // At y = 1, gcd(x^3 - y, x^2 - 1) = x - 1: S_1 is s_1 (x - 1) there, s_1 != 0.
    let [s0, s1] = first_subresultant(&p("x^3 - y"), &p("x^2 - 1"), 0).unwrap();
    let at = |q: &Poly, x: i64, y: i64| q.eval_exact(&[rational(x), rational(y)]).unwrap();
    assert!(!at(&s1, 0, 1).is_zero());
    assert!(
        (at(&s1, 0, 1) + at(&s0, 0, 1)).is_zero(),
        "S_1(x = 1, y = 1) = 0"
    );
}

#[test]
fn a_root_at_zero_is_exactly_zero() {
    // Roots at 0 found on a box's end, inside a box across 0, and beside a cluster of roots
    // near 0: each is 0.0 exactly, not a subnormal.
    let cases = [
        ("x^3 - x", "-2", "2"),
        ("x^2 - x", "0", "1"),
        ("x^2 + x", "-1", "0"),
        ("x^3 - 1/1000000000000*x", "-1", "1"),
        ("x*(x^2 - 2)*(3*x - 1)", "-3/7", "5/11"),
    ];
    for (text, lo, hi) in cases {
        let p = UniPoly::parse(text, "x").unwrap();
        let lo: BigRational = lo.parse().unwrap();
        let hi: BigRational = hi.parse().unwrap();
        let zeros: Vec<f64> = p
            .real_roots_in(&lo, &hi)
            .iter()
            .map(|r| r.to_f64())
            .filter(|v| v.abs() < 1e-100)
            .collect();
        assert_eq!(zeros, [0.0], "{text}");
    }
}
