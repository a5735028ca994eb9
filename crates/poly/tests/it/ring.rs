//! Algebraic laws and operations of `Poly` on random polynomials.

use crate::common::{arb_poly, check_ring_axioms, test_vars};
use hopf_poly::{ratio, rational, BigRational, Error, MulMethod, Poly, VarMap};
use proptest::prelude::*;

fn p(text: &str) -> Poly {
    Poly::parse(text).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn ring_axioms_hold(a in arb_poly(6), b in arb_poly(6), c in arb_poly(6)) {
        check_ring_axioms(&[a, b, c]);
    }

    #[test]
    fn every_multiplication_method_agrees(a in arb_poly(12), b in arb_poly(12)) {
        let reference = a.mul_with(&b, MulMethod::Schoolbook).unwrap();
        for m in [MulMethod::Dense, MulMethod::Heap, MulMethod::Auto] {
            let got = a.mul_with(&b, m).unwrap();
            got.check_invariants().unwrap();
            prop_assert_eq!(&got, &reference);
        }
    }

    /// Factors scaled by `2^shift + 1` around the 126 bits where products leave machine
    /// words for big integers: the methods' word and big-integer paths against schoolbook's.
    #[test]
    fn every_multiplication_method_agrees_on_large_coefficients(
        a in arb_poly(12),
        b in arb_poly(12),
        shift in 50u32..75,
    ) {
        let factor = BigRational::from_integer((hopf_poly::BigInt::from(1) << shift) + 1);
        let (a, b) = (a.scale(&factor), b.scale(&factor));
        let reference = a.mul_with(&b, MulMethod::Schoolbook).unwrap();
        for m in [MulMethod::Dense, MulMethod::Heap, MulMethod::Auto] {
            let got = a.mul_with(&b, m).unwrap();
            got.check_invariants().unwrap();
            prop_assert_eq!(&got, &reference);
        }
    }

    #[test]
    fn exact_division_round_trips(a in arb_poly(8), b in arb_poly(5)) {
        prop_assume!(!b.is_zero());
        let product = &a * &b;
        let q = product.div_exact(&b).unwrap();
        q.check_invariants().unwrap();
        prop_assert_eq!(q, a);
    }

    #[test]
    fn division_with_remainder_is_refused(a in arb_poly(6), b in arb_poly(4)) {
        prop_assume!(b.total_degree() > 0);
        // a*b + 1 is never a multiple of b when b is not constant.
        let not_multiple = &(&a * &b) + &a.one();
        prop_assert_eq!(not_multiple.div_exact(&b), Err(Error::NotDivisible));
    }

    #[test]
    fn exact_and_float_evaluation_agree_with_products(a in arb_poly(6), b in arb_poly(6),
            x in -5i64..5, y in -5i64..5, z in -5i64..5) {
        let point = [rational(x), ratio(y, 2), ratio(z, 3)];
        let pa = a.eval_exact(&point).unwrap();
        let pb = b.eval_exact(&point).unwrap();
        prop_assert_eq!((&a * &b).eval_exact(&point).unwrap(), &pa * &pb);
        prop_assert_eq!((&a + &b).eval_exact(&point).unwrap(), &pa + &pb);
        let fp = [x as f64, y as f64 / 2.0, z as f64 / 3.0];
        let exact = hopf_poly::rational_to_f64(&pa);
        let float = a.eval_f64(&fp).unwrap();
        prop_assert!((exact - float).abs() <= 1e-9 * (1.0 + exact.abs()));
    }

    #[test]
    fn derivative_obeys_the_product_rule(a in arb_poly(6), b in arb_poly(6)) {
        for v in 0..3 {
            let lhs = (&a * &b).derivative(v);
            let rhs = &(&a.derivative(v) * &b) + &(&a * &b.derivative(v));
            prop_assert_eq!(lhs, rhs);
        }
    }

    #[test]
    fn substitution_is_evaluation_after_composition(a in arb_poly(5), s in arb_poly(3),
            x in -3i64..3, y in -3i64..3, z in -3i64..3) {
        let composed = a.substitute(0, &s).unwrap();
        let point = [rational(x), rational(y), rational(z)];
        let sx = s.eval_exact(&point).unwrap();
        let direct = a.eval_exact(&[sx, rational(y), rational(z)]).unwrap();
        prop_assert_eq!(composed.eval_exact(&point).unwrap(), direct);
    }

    #[test]
    fn coefficients_in_a_variable_rebuild_the_polynomial(a in arb_poly(8)) {
        let parts = a.coefficients_in(1);
        let y = a.var(1);
        let mut rebuilt = a.zero();
        for (k, c) in parts.iter().enumerate() {
            prop_assert_eq!(c.degree(1), 0);
            rebuilt = &rebuilt + &(c * &y.pow(k as u32).unwrap());
        }
        prop_assert_eq!(rebuilt, a);
    }

    #[test]
    fn content_times_primitive_part_is_the_polynomial(a in arb_poly(6)) {
        prop_assume!(!a.is_zero());
        let pp = a.primitive_part();
        prop_assert!(pp.coefficients().iter().all(|c| c.is_integer()));
        prop_assert_eq!(pp.content(), rational(1));
        prop_assert_eq!(pp.scale(&a.content()), a);
    }
}

#[test]
fn pow_matches_repeated_multiplication() {
    let a = p("x + 2*y - 1/3");
    let mut acc = a.one();
    for k in 0..7 {
        assert_eq!(a.pow(k).unwrap(), acc);
        acc = &acc * &a;
    }
}

#[test]
fn degrees_and_queries() {
    let a = p("x^3*y + y^2*z^4 - 7");
    let x = a.vars().index_of("x").unwrap();
    let z = a.vars().index_of("z").unwrap();
    assert_eq!(a.degree(x), 3);
    assert_eq!(a.degree(z), 4);
    assert_eq!(a.total_degree(), 6);
    assert_eq!(a.nterms(), 3);
    assert!(!a.is_constant());
    assert_eq!(p("3/4").constant_value(), Some(ratio(3, 4)));
}

#[test]
fn polynomials_over_different_variable_maps_meet() {
    let a = Poly::parse_in("x + y", &VarMap::new(&["y", "x"])).unwrap();
    let b = p("z - x");
    let s = &a + &b;
    assert_eq!(s, p("y + z"));
    assert_eq!(s.used_variables(), vec!["y".to_string(), "z".to_string()]);
    assert_eq!(&a * &b, p("x*z - x^2 + y*z - x*y"));
}

#[test]
fn exponent_overflow_is_an_error_not_a_panic() {
    let a = p("x^40000");
    assert!(matches!(
        a.checked_mul(&a),
        Err(Error::ExponentOverflow { .. })
    ));
    assert!(matches!(a.pow(2), Err(Error::ExponentOverflow { .. })));
}

#[test]
fn huge_powers_are_refused_up_front() {
    assert!(matches!(
        p("a+b+c+d+e+f").pow(1000),
        Err(Error::TooLarge(_))
    ));
    assert!(matches!(p("2^65535").pow(65535), Err(Error::TooLarge(_))));
}

#[test]
fn coefficients_beyond_f64_do_not_make_a_small_power_too_large() {
    // (c x + c)^2 = c^2 (x^2 + 2 x + 1) with c = 10^400 (above f64's 1.8e308): three terms.
    let c = p("10^400");
    let square = p("10^400*x + 10^400").pow(2).unwrap();
    assert_eq!(square, &(&c * &c) * &p("x^2 + 2*x + 1"));
    assert!(matches!(
        p("10^400*x + 10^400*y + 1").pow(1000),
        Err(Error::TooLarge(_))
    ));
}

#[test]
fn division_by_zero_is_an_error() {
    assert_eq!(p("x").div_exact(&p("0")), Err(Error::DivisionByZero));
    assert_eq!(
        p("x").div_scalar(&BigRational::from_integer(0.into())),
        Err(Error::DivisionByZero)
    );
}

#[test]
fn evaluation_by_name_needs_every_used_variable() {
    let a = p("x*y + 1");
    assert_eq!(a.eval_f64_named(&[("x", 2.0), ("y", 3.0)]).unwrap(), 7.0);
    assert_eq!(
        a.eval_f64_named(&[("x", 2.0)]),
        Err(Error::MissingValue("y".into()))
    );
    assert!(matches!(
        a.eval_f64(&[1.0]),
        Err(Error::ArityMismatch { .. })
    ));
}

#[test]
fn the_representation_is_flat_and_sorted() {
    let a = Poly::from_terms(
        &test_vars(),
        vec![
            (rational(1), vec![0, 1, 0]),
            (rational(2), vec![1, 0, 0]),
            (rational(-1), vec![0, 1, 0]),
            (rational(3), vec![0, 0, 2]),
        ],
    );
    a.check_invariants().unwrap();
    assert_eq!(a.nterms(), 2);
    assert_eq!(a.exponents(0), &[1, 0, 0]);
    assert_eq!(a.exponents(1), &[0, 0, 2]);
}
