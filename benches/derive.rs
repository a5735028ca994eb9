//! Criterion bench `derive_hurwitz`: the exact characteristic polynomial plus every Hurwitz minor
//! of the N-mode panel Jacobian, N = 2..5.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use hopf_derive::{characteristic_coefficients, hurwitz_minors, PanelModel};

fn derive_hurwitz(c: &mut Criterion) {
    let mut group = c.benchmark_group("derive_hurwitz");
    for modes in 2..=5usize {
        let jacobian = PanelModel::new(modes).expect("model").jacobian();
        if modes >= 4 {
            group.sample_size(10);
            group.measurement_time(Duration::from_secs(if modes == 5 { 12 } else { 4 }));
        }
        group.bench_with_input(BenchmarkId::from_parameter(modes), &jacobian, |b, a| {
            b.iter(|| {
                let coefficients = characteristic_coefficients(black_box(a)).expect("charpoly");
                hurwitz_minors(&coefficients).expect("minors")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, derive_hurwitz);
criterion_main!(benches);
