//! Criterion benches of users' models (the examples in `examples/models/`):
//! `model_derive/<name>`, reading the file and the whole exact analysis (equilibrium check,
//! Jacobian, charpoly, Hurwitz minors by the fastest route, Liu's conditions);
//! `model_map/<name>`, a 1000 x 1000 stability map from the compiled minors (Routh's signs), and
//! `model_map_eigen/<name>`, the eigenvalue map of the same grid, in the same run.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use hopf_eval::MapAxis;
use hopf_model::Model;
use hopf_model::{eigen_map, stability_map, MapEvaluator};

/// A map axis: parameter, first and last value.
type Axis = (&'static str, f64, f64);

/// Each example with the two parameters of its map and their ranges.
const EXAMPLES: [(&str, Axis, Axis); 5] = [
    ("brusselator", ("a", 0.1, 3.0), ("b", 0.1, 8.0)),
    ("rosenzweig-macarthur", ("K", 0.5, 6.0), ("m", 0.05, 0.9)),
    ("lorenz", ("sigma", 2.0, 20.0), ("r", 1.5, 60.0)),
    ("selkov", ("a", 0.0, 0.14), ("b", 0.05, 1.2)),
    ("panel-2mode", ("p1", 0.0, 800.0), ("R_T", -20.0, 40.0)),
];

/// Grid points per axis.
const GRID: usize = 1000;

fn text(name: &str) -> String {
    let path = format!(
        "{}/../examples/models/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(path).expect("example model")
}

fn model_derive(c: &mut Criterion) {
    let mut group = c.benchmark_group("model_derive");
    for (name, _, _) in EXAMPLES {
        let t = text(name);
        group.bench_with_input(BenchmarkId::from_parameter(name), &t, |b, t| {
            b.iter(|| {
                let m = Model::from_toml(black_box(t)).expect("model");
                m.analyse(1e6).expect("analysis")
            })
        });
    }
    group.finish();
}

fn model_map(c: &mut Criterion) {
    for (name, (xn, x0, x1), (yn, y0, y1)) in EXAMPLES {
        let m = Model::from_toml(&text(name)).expect("model");
        let analysis = m.analyse(1e6).expect("analysis");
        let evaluator = MapEvaluator::for_model(&m, &analysis).expect("compiled");
        let base: Vec<f64> = m
            .parameters
            .iter()
            .map(|p| {
                m.values
                    .iter()
                    .find(|(n, _)| n == p)
                    .map_or(1.0, |(_, v)| *v)
            })
            .collect();
        let axis = |n: &str, lo: f64, hi: f64| MapAxis {
            parameter: m.parameter_index(n, "bench").expect("parameter"),
            lo,
            hi,
            count: GRID,
        };
        let (x, y) = (axis(xn, x0, x1), axis(yn, y0, y1));
        let rows: Vec<usize> = (0..GRID).collect();
        let mut group = c.benchmark_group("model_map");
        group.sample_size(10);
        group.measurement_time(Duration::from_secs(5));
        group.bench_function(name, |b| {
            b.iter(|| stability_map(&evaluator, &base, &x, &y, &rows, &|| {}).expect("map"))
        });
        group.finish();
        let mut group = c.benchmark_group("model_map_eigen");
        group.sample_size(10);
        group.measurement_time(Duration::from_secs(20));
        group.bench_function(name, |b| b.iter(|| eigen_map(&evaluator, &base, &x, &y)));
        group.finish();
    }
}

criterion_group!(benches, model_derive, model_map);
criterion_main!(benches);
