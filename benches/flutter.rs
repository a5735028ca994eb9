//! Criterion bench `flutter_point`: the cost of one flutter point by each method, for N modes,
//! at the paper's p2 and R_T: the closed form, Liu's criterion on compiled minors (the roots of
//! Delta_(n-1) in p1^2), and the eigenvalue and bialternate baselines on `A0 + p1 B`.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use hopf_derive::Algorithm;
use hopf_eval::compile::PI;
use hopf_eval::{bialternate, eigen_brent, eigen_scan, CriterionSolver, LinearFamily, SearchRange};
use hopf_panel::generated::panel_2mode;
use hopf_panel::{derive_panel, PanelModel, PanelPoint, MAX_P1};

const P2: f64 = 1.25624;
const R_T: f64 = 7.0761;
const RANGE: SearchRange = SearchRange {
    parameter: "p1",
    limit: MAX_P1,
};

fn flutter_point(c: &mut Criterion) {
    let mut group = c.benchmark_group("flutter_point");
    group.bench_with_input(BenchmarkId::new("closed_form", 2), &2, |b, _| {
        b.iter(|| {
            (
                panel_2mode::flutter_p1_cr(0.0, black_box(P2), black_box(R_T)),
                panel_2mode::flutter_omega(0.0, black_box(P2), black_box(R_T)),
            )
        })
    });
    for modes in [2usize, 4, 6] {
        let jacobian = PanelModel::new(modes).expect("model").jacobian();
        let d = derive_panel(modes, Algorithm::Modular).expect("derivation");
        let mut hurwitz =
            CriterionSolver::new(&d.coefficients, &d.minors, "p1", &["p2", "R_T"], &[PI])
                .expect("compile");
        if modes > 2 {
            group.sample_size(20);
            group.measurement_time(Duration::from_secs(6));
        }
        group.bench_with_input(BenchmarkId::new("hurwitz_root", modes), &modes, |b, _| {
            b.iter(|| {
                hurwitz
                    .first_hopf_point(&[black_box(P2), black_box(R_T)], MAX_P1)
                    .expect("flutter")
            })
        });
        // The numeric family is rebuilt per call, as a sweep over (p2, R_T) would.
        let family = |p2: f64, r_t: f64| {
            let values = PanelPoint { p1: 0.0, p2, r_t }.values();
            LinearFamily::new(&jacobian, "p1", &[values[0], values[2], values[3]]).expect("A")
        };
        group.bench_with_input(BenchmarkId::new("eigen_sweep", modes), &modes, |b, _| {
            b.iter(|| {
                eigen_scan(&family(black_box(P2), black_box(R_T)), 1.0, RANGE).expect("flutter")
            })
        });
        group.bench_with_input(BenchmarkId::new("eigen_brent", modes), &modes, |b, _| {
            b.iter(|| eigen_brent(&family(black_box(P2), black_box(R_T)), RANGE).expect("flutter"))
        });
        group.bench_with_input(BenchmarkId::new("bialternate", modes), &modes, |b, _| {
            b.iter(|| bialternate(&family(black_box(P2), black_box(R_T)), RANGE).expect("flutter"))
        });
    }
    group.finish();
}

criterion_group!(benches, flutter_point);
criterion_main!(benches);
