//! Criterion bench `panel_simulate`: one integration of the nonlinear N-mode panel (DOP853,
//! relative tolerance 1e-10, dense output every 0.002) over tau = 0..2 from beside the flat
//! state past the flutter point (p2 = 0.1, R_T = 0, p1 = 400: a growing oscillation that
//! settles on the limit cycle), the unit of work of `hopf lco` and `hopf regions`.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use hopf_panel::dynamics::PanelDynamics;
use hopf_panel::simulate::simulate_to;
use nalgebra::DVector;

fn panel_simulate(c: &mut Criterion) {
    let mut group = c.benchmark_group("panel_simulate");
    for modes in [2usize, 4, 6] {
        let d = PanelDynamics::of_modes(modes).expect("dynamics");
        let a = d.flat_jacobian(400.0, 0.1, 0.0).expect("jacobian");
        let mut x0 = DVector::zeros(2 * modes);
        x0[0] = 1e-3;
        group.bench_with_input(BenchmarkId::from_parameter(modes), &modes, |b, _| {
            b.iter(|| {
                simulate_to(
                    &a,
                    d.cubic(),
                    black_box(x0.clone()),
                    (2.0, 0.002),
                    1e-10,
                    1_000_000,
                )
                .expect("integration")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, panel_simulate);
criterion_main!(benches);
