//! Compiled evaluators against exact rational evaluation, for every panel coefficient and minor
//! up to N = 4; batch and closure forms against the single-point form.

use hopf_derive::{characteristic_coefficients, hurwitz_minors};
use hopf_eval::compile::{compile, Evaluator, Output, PI};
use hopf_panel::PanelModel;
use hopf_poly::{BigRational, Poly};
use proptest::prelude::*;

const INPUTS: [&str; 3] = ["p1", "p2", "R_T"];

fn panel_outputs(modes: usize) -> Vec<Output> {
    let a = characteristic_coefficients(&PanelModel::new(modes).unwrap().jacobian()).unwrap();
    let d = hurwitz_minors(&a).unwrap();
    a.iter()
        .enumerate()
        .map(|(k, p)| Output::poly(&format!("charpoly_a{k}"), p.clone()))
        .chain(
            d.iter()
                .enumerate()
                .map(|(k, p)| Output::poly(&format!("hurwitz_delta{}", k + 1), p.clone())),
        )
        .collect()
}

/// The exact value at the f64 point (pi as the f64 PI read exactly), and sum |term| for the
/// conditioning bound.
fn exact(p: &Poly, point: &[f64; 3]) -> (f64, f64) {
    let value_of = |name: &str| match name {
        "pi" => std::f64::consts::PI,
        "p1" => point[0],
        "p2" => point[1],
        _ => point[2],
    };
    let values: Vec<BigRational> = p
        .vars()
        .names()
        .iter()
        .map(|n| BigRational::from_float(value_of(n)).unwrap())
        .collect();
    let v = hopf_poly::rational_to_f64(&p.eval_exact(&values).unwrap());
    let magnitude: f64 = p
        .terms()
        .map(|(c, e)| {
            let m: f64 = p
                .vars()
                .names()
                .iter()
                .zip(e)
                .map(|(n, &k)| value_of(n).abs().powi(i32::from(k)))
                .product();
            hopf_poly::rational_to_f64(c).abs() * m
        })
        .sum();
    (v, magnitude)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    #[test]
    fn compiled_minors_agree_with_exact_evaluation(
        p1 in 0.0f64..600.0, p2 in 0.01f64..20.0, r_t in -10.0f64..33.0
    ) {
        for modes in 1..=4 {
            let outputs = panel_outputs(modes);
            let tape = compile(&outputs, &INPUTS, &[PI]).unwrap();
            let mut e = Evaluator::new(&tape);
            let mut got = vec![0.0; outputs.len()];
            e.evaluate(&[p1, p2, r_t], &mut got);
            for (o, g) in outputs.iter().zip(&got) {
                let (want, magnitude) = exact(&o.poly, &[p1, p2, r_t]);
                let error = (g - want).abs();
                // 1e-12 relative, or where cancellation is severe, the Horner bound
                // (a few ulps per operation times sum |term|).
                let bound = (1e-12 * want.abs()).max(4.0 * tape.count_ops().total() as f64 * f64::EPSILON * magnitude);
                prop_assert!(error <= bound, "N={modes} {}: {g} vs {want} (bound {bound})", o.name);
            }
        }
    }
}

#[test]
fn batch_and_closure_forms_agree_with_single_points() {
    let outputs = panel_outputs(3);
    let tape = compile(&outputs, &INPUTS, &[PI]).unwrap();
    let mut e = Evaluator::new(&tape);
    let m = 150;
    let mut inputs = vec![0.0; 3 * m];
    for j in 0..m {
        inputs[j] = 3.0 * j as f64;
        inputs[m + j] = 0.1 + 0.01 * j as f64;
        inputs[2 * m + j] = -5.0 + 0.2 * j as f64;
    }
    let mut batch = vec![0.0; outputs.len() * m];
    e.evaluate_batch(&inputs, &mut batch);
    let mut one = vec![0.0; outputs.len()];
    for j in 0..m {
        e.evaluate(&[inputs[j], inputs[m + j], inputs[2 * m + j]], &mut one);
        for k in 0..outputs.len() {
            assert_eq!(batch[k * m + j], one[k], "output {k} point {j}");
        }
    }
    let f = Evaluator::new(&tape).into_fn();
    e.evaluate(&[200.0, 1.0, 3.0], &mut one);
    assert_eq!(f(&[200.0, 1.0, 3.0]), one[0]);
}

#[test]
fn shared_subexpressions_make_the_set_cheaper_than_its_parts() {
    let outputs = panel_outputs(3);
    let together = compile(&outputs, &INPUTS, &[PI])
        .unwrap()
        .count_ops()
        .total();
    let apart: usize = outputs
        .iter()
        .map(|o| {
            compile(std::slice::from_ref(o), &INPUTS, &[PI])
                .unwrap()
                .count_ops()
                .total()
        })
        .sum();
    assert!(together < apart, "together {together}, apart {apart}");
    // Horner beats the expanded form (one multiply per factor per term).
    let delta = &outputs.last().unwrap().poly;
    let naive: usize = delta
        .terms()
        .map(|(_, e)| e.iter().map(|&k| k as usize).sum::<usize>() + 1)
        .sum();
    let horner = compile(
        std::slice::from_ref(outputs.last().unwrap()),
        &INPUTS,
        &[PI],
    )
    .unwrap()
    .count_ops()
    .total();
    assert!(horner < naive, "horner {horner}, naive {naive}");
}

#[test]
fn unknown_variables_are_refused() {
    let o = Output::poly("f", Poly::parse("x + p1").unwrap());
    assert!(compile(&[o], &INPUTS, &[PI]).is_err());
}
