//! The detected weighted homogeneity: found on graded matrices, absent on ungraded ones, and the
//! derivation under it equal to Bareiss without it.

use hopf_derive::{derive, detect_homogeneity, Algorithm, Derivation};
use hopf_poly::PolyMatrix;
use proptest::prelude::*;

/// A small linear congruential generator, so one proptest seed fixes a whole matrix.
struct Lcg(u64);

impl Lcg {
    fn below(&mut self, n: u64) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 33) % n
    }
}

/// An `n x n` matrix graded by the weights `x 1, y wy, z wz`, lambda `wl` and row offsets `r`:
/// entry `(i, j)` is a random combination of the monomials of weight `wl + r_i - r_j` (degree
/// at most 3 in x and 2 in y and z), and each diagonal entry holds `x^wl`.
fn graded_matrix(seed: u64, n: usize, wy: u16, wz: u16, wl: u16) -> String {
    let mut rng = Lcg(seed);
    let r: Vec<i32> = (0..n).map(|_| rng.below(3) as i32).collect();
    let mut rows = Vec::new();
    for i in 0..n {
        let mut row = Vec::new();
        for j in 0..n {
            let target = i32::from(wl) + r[i] - r[j];
            let mut terms = Vec::new();
            for (ex, ey, ez) in
                (0..4).flat_map(|a| (0..3).flat_map(move |b| (0..3).map(move |c| (a, b, c))))
            {
                let weight = i32::from(ex + wy * ey + wz * ez);
                let forced = i == j && (ex, ey, ez) == (wl, 0, 0);
                if weight == target && (forced || rng.below(4) == 0) {
                    let c = rng.below(19) as i64 - 9;
                    let c = if c == 0 || forced { 5 } else { c };
                    terms.push(format!("({c}/{})*x^{ex}*y^{ey}*z^{ez}", rng.below(4) + 1));
                }
            }
            row.push(if terms.is_empty() {
                "0".to_string()
            } else {
                terms.join(" + ")
            });
        }
        rows.push(row.join(", "));
    }
    rows.join("\n")
}

fn parse(text: &str) -> PolyMatrix {
    PolyMatrix::parse_text(text, &["lambda"]).unwrap()
}

fn same_results(a: &Derivation, b: &Derivation) -> bool {
    a.coefficients == b.coefficients && a.minors == b.minors
}

#[test]
fn the_panels_weights_are_found_with_pi_eliminated() {
    // The 2-mode panel's Jacobian (examples/panel-2mode.txt); its hand-made rule is
    // pi 1, p1 4, p2 2, R_T 2, lambda 2 (crates/panel/src/derivation.rs).
    let a = parse(&std::fs::read_to_string("../../examples/panel-2mode.txt").unwrap());
    let h = detect_homogeneity(&a).unwrap();
    assert_eq!(h.eliminated(), "pi");
    let weights: Vec<u32> = ["pi", "p1", "p2", "R_T"]
        .iter()
        .map(|v| h.weight(v).unwrap())
        .collect();
    assert_eq!((weights, h.coefficient_weight(1)), (vec![1, 4, 2, 2], 2));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn graded_matrices_are_detected_and_derive_as_bareiss(
        seed in any::<u64>(), n in 2usize..=4, wy in 0u16..=2, wz in 0u16..=2, wl in 1u16..=3,
    ) {
        let a = parse(&graded_matrix(seed, n, wy, wz, wl));
        let h = detect_homogeneity(&a);
        prop_assert!(h.is_some(), "no grading found for\n{a:?}");
        let plain = derive(&a, Algorithm::Bareiss, None).unwrap();
        let graded = derive(&a, Algorithm::Bareiss, h.as_ref()).unwrap();
        prop_assert!(same_results(&graded, &plain));
        prop_assert!(same_results(&derive(&a, Algorithm::Auto, None).unwrap(), &plain));
    }

    #[test]
    fn a_constant_on_the_diagonal_leaves_no_grading(
        seed in any::<u64>(), n in 2usize..=4, wy in 0u16..=2, wz in 0u16..=2, wl in 1u16..=3,
        at in 0usize..4, c in 1i64..=9,
    ) {
        let text = graded_matrix(seed, n, wy, wz, wl);
        let mut rows: Vec<Vec<String>> = text
            .lines()
            .map(|l| l.split(", ").map(str::to_string).collect())
            .collect();
        let k = at % n;
        rows[k][k] = format!("{} + {c}", rows[k][k]);
        let joined: Vec<String> = rows.iter().map(|r| r.join(", ")).collect();
        prop_assert!(detect_homogeneity(&parse(&joined.join("\n"))).is_none());
    }
}

#[test]
fn a_generic_dense_matrix_has_no_grading() {
    let a = parse("1 + x, y, 2\nx*y, 3 - y, x\n1, x^2, y + 1");
    assert!(detect_homogeneity(&a).is_none());
}
