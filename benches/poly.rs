//! Criterion benches `poly_mul`: the multiplication methods on dense and sparse operands, so
//! that `MulMethod::Auto`'s choice can be checked against measurement; `resultant`: the
//! resultant of two dense bivariate polynomials and the real roots of the result.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use hopf_poly::{rational, resultant, MulMethod, Poly, UniPoly, VarMap};

fn operands() -> Vec<(&'static str, Poly, Poly)> {
    let p = |s: &str| Poly::parse(s).expect("bench operand");
    vec![
        (
            "dense_bivariate",
            p("(1 + 2*x + 3*y + x*y - 5*x^2 + 7*y^2)^4"),
            p("(3 - x + 2*y - x*y + x^2 - 4*y^2)^4"),
        ),
        (
            "sparse_4var",
            p("(pi^4 + 3*p1^2*R_T - 7*p2^3 + 11*pi^2*p2*R_T^2 + 2*p1*p2)^3"),
            p("(2*pi^8 - p1^3 + 5*p2*R_T^3 - 3*pi*p1*p2^2 + R_T)^3"),
        ),
        (
            "rational_coefficients",
            p("(1/3 + 2/5*x + 3/7*y + x*y/11)^5"),
            p("(5/3 - x/13 + 2/9*y)^5"),
        ),
    ]
}

fn poly_mul(c: &mut Criterion) {
    let mut group = c.benchmark_group("poly_mul");
    for (name, a, b) in operands() {
        for (label, method) in [
            ("schoolbook", MulMethod::Schoolbook),
            ("dense", MulMethod::Dense),
            ("heap", MulMethod::Heap),
            ("auto", MulMethod::Auto),
        ] {
            group.bench_with_input(BenchmarkId::new(label, name), &(&a, &b), |bench, (a, b)| {
                bench.iter(|| {
                    black_box(a)
                        .mul_with(black_box(b), method)
                        .expect("product")
                })
            });
        }
    }
    group.finish();
}

/// A dense polynomial in x, y of degree `d` in each, with pseudo-random coefficients in
/// -10..=10 (a linear congruential sequence from `seed`).
fn dense_bivariate(d: u16, mut seed: i64) -> Poly {
    let vars = VarMap::new(&["x", "y"]);
    let mut terms = Vec::new();
    for i in 0..=d {
        for j in 0..=d {
            seed = (seed * 1_103_515_245 + 12_345) % 2_147_483_648;
            terms.push((rational(seed % 21 - 10), vec![i, j]));
        }
    }
    Poly::from_terms(&vars, terms)
}

fn resultant_and_roots(c: &mut Criterion) {
    let mut group = c.benchmark_group("resultant");
    group.sample_size(10);
    for d in [10u16, 15] {
        let (a, b) = (dense_bivariate(d, 1), dense_bivariate(d, 7));
        group.bench_with_input(BenchmarkId::new("res_y", d), &(&a, &b), |bench, (a, b)| {
            bench.iter(|| resultant(black_box(a), black_box(b), 1).expect("resultant"))
        });
        let r = UniPoly::from_poly(&resultant(&a, &b, 1).expect("resultant"), 0).expect("in x");
        group.bench_with_input(BenchmarkId::new("real_roots", d), &r, |bench, r| {
            bench.iter(|| black_box(r).real_roots())
        });
    }
    group.finish();
}

criterion_group!(benches, poly_mul, resultant_and_roots);
criterion_main!(benches);
