//! Criterion bench `flutter_point`: the cost of one flutter point by each method, for N modes,
//! at the paper's p2 and R_T.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use hopf_derive::PanelModel;
use hopf_eval::flutter::{
    bialternate, eigen_brent, eigen_scan, ClosedFormSolver, HurwitzSolver, LinearJacobian,
};

const P2: f64 = 1.25624;
const R_T: f64 = 7.0761;

fn flutter_point(c: &mut Criterion) {
    let mut group = c.benchmark_group("flutter_point");
    group.bench_with_input(BenchmarkId::new("closed_form", 2), &2, |b, _| {
        b.iter(|| {
            ClosedFormSolver
                .solve(black_box(P2), black_box(R_T))
                .expect("flutter")
        })
    });
    for modes in [2usize, 4, 6] {
        let jacobian = PanelModel::new(modes).expect("model").jacobian();
        let mut hurwitz = HurwitzSolver::new(modes).expect("derivation");
        if modes > 2 {
            group.sample_size(20);
            group.measurement_time(Duration::from_secs(6));
        }
        group.bench_with_input(BenchmarkId::new("hurwitz_root", modes), &modes, |b, _| {
            b.iter(|| {
                hurwitz
                    .solve(black_box(P2), black_box(R_T))
                    .expect("flutter")
            })
        });
        // The numeric Jacobian is rebuilt per call, as a sweep over (p2, R_T) would.
        group.bench_with_input(BenchmarkId::new("eigen_sweep", modes), &modes, |b, _| {
            b.iter(|| {
                eigen_scan(
                    &LinearJacobian::new(&jacobian, black_box(P2), black_box(R_T)).expect("A"),
                )
                .expect("flutter")
            })
        });
        group.bench_with_input(BenchmarkId::new("eigen_brent", modes), &modes, |b, _| {
            b.iter(|| {
                eigen_brent(
                    &LinearJacobian::new(&jacobian, black_box(P2), black_box(R_T)).expect("A"),
                )
                .expect("flutter")
            })
        });
        group.bench_with_input(BenchmarkId::new("bialternate", modes), &modes, |b, _| {
            b.iter(|| {
                bialternate(
                    &LinearJacobian::new(&jacobian, black_box(P2), black_box(R_T)).expect("A"),
                )
                .expect("flutter")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, flutter_point);
criterion_main!(benches);
