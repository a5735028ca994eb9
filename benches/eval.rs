//! Criterion bench `eval_delta3`: Delta_3 of the 2-mode panel evaluated by the compiled tape (one
//! point, and per point in a batch of 1024), by the generated Rust, by a hand-written formula,
//! and exactly over the rationals.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use hopf_eval::compile::{compile, Evaluator, Output, PI};
use hopf_panel::generated::panel_2mode;
use hopf_panel::TwoModeFlutter;
use hopf_poly::BigRational;

/// Points per batch; the batch bench's time divided by this is the time per point.
const BATCH: usize = 1024;

/// Eq. 25's Delta_3 as printed, typed by hand.
fn delta3_by_hand(p1: f64, p2: f64, r_t: f64) -> f64 {
    let pi2 = std::f64::consts::PI * std::f64::consts::PI;
    let (pi4, pi6, pi8) = (pi2 * pi2, pi2 * pi2 * pi2, pi2 * pi2 * pi2 * pi2);
    p2 * p2
        * (225.0 * pi8 - 90.0 * pi6 * r_t + 9.0 * pi4 * r_t * r_t + 34.0 * pi4 * p2 * p2
            - 10.0 * pi2 * r_t * p2 * p2
            - 256.0 / 9.0 * p1 * p1)
}

fn eval_delta3(c: &mut Criterion) {
    let delta3 = TwoModeFlutter::derive().expect("derivation").minors[2].clone();
    let tape = compile(
        &[Output::poly("hurwitz_delta3", delta3.clone())],
        &["p1", "p2", "R_T"],
        &[PI],
    )
    .expect("compile");
    let mut group = c.benchmark_group("eval_delta3");
    let point = [234.99, 1.25624, 7.0761];
    let mut single = Evaluator::new(&tape);
    let mut out = [0.0];
    group.bench_function("tape", |b| {
        b.iter(|| {
            single.evaluate(black_box(&point), &mut out);
            out[0]
        })
    });
    let mut batch = Evaluator::new(&tape);
    let mut inputs = vec![0.0; 3 * BATCH];
    for j in 0..BATCH {
        inputs[j] = 200.0 + 0.05 * j as f64;
        inputs[BATCH + j] = 1.25624;
        inputs[2 * BATCH + j] = 7.0761;
    }
    let mut outputs = vec![0.0; BATCH];
    group.bench_function("tape_batch", |b| {
        b.iter(|| {
            batch.evaluate_batch(black_box(&inputs), &mut outputs);
            outputs[BATCH - 1]
        })
    });
    group.bench_function("generated_rust", |b| {
        b.iter(|| {
            panel_2mode::hurwitz_delta3(
                black_box(point[0]),
                black_box(point[1]),
                black_box(point[2]),
            )
        })
    });
    group.bench_function("hand_written", |b| {
        b.iter(|| {
            delta3_by_hand(
                black_box(point[0]),
                black_box(point[1]),
                black_box(point[2]),
            )
        })
    });
    let exact_point: Vec<BigRational> = delta3
        .vars()
        .names()
        .iter()
        .map(|n| {
            let x = match n.as_str() {
                "pi" => std::f64::consts::PI,
                "p1" => point[0],
                "p2" => point[1],
                _ => point[2],
            };
            BigRational::from_float(x).expect("finite")
        })
        .collect();
    group.bench_function("exact_rational", |b| {
        b.iter(|| delta3.eval_exact(black_box(&exact_point)).expect("value"))
    });
    group.finish();
}

criterion_group!(benches, eval_delta3);
criterion_main!(benches);
