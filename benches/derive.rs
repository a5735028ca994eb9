//! Criterion bench `derive_hurwitz`: the exact characteristic polynomial plus every Hurwitz minor
//! of the N-mode panel Jacobian, by the fast multi-modular route (N = 2..8), by the simple
//! Bareiss route it is checked against (N = 2..5) and by the route the cost model chooses
//! (`auto`, N = 2..4).

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use hopf_derive::Algorithm;
use hopf_panel::derive_panel;

fn derive_hurwitz(c: &mut Criterion) {
    let mut group = c.benchmark_group("derive_hurwitz");
    for (name, algorithm, largest) in [
        ("modular", Algorithm::Modular, 8),
        ("bareiss", Algorithm::Bareiss, 5),
        ("auto", Algorithm::Auto, 4),
    ] {
        for modes in 2..=largest {
            if modes >= 4 {
                group.sample_size(10);
                let seconds = match modes {
                    4 => 4,
                    5 | 6 => 15,
                    7 => 30,
                    _ => 50,
                };
                group.measurement_time(Duration::from_secs(seconds));
            }
            group.bench_with_input(BenchmarkId::new(name, modes), &modes, |b, &n| {
                b.iter(|| derive_panel(black_box(n), algorithm).expect("derivation"))
            });
        }
    }
    group.finish();
}

criterion_group!(benches, derive_hurwitz);
criterion_main!(benches);
