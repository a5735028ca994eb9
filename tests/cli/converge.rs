//! End-to-end test of `hopf converge`: the table's flutter pressures against an eigenvalue
//! computation done here from the model of docs/conventions.md, the files it writes, and bad input.

use crate::common::{assert_input_error, hopf};
use nalgebra::DMatrix;

/// The N-mode Jacobian from docs/conventions.md, typed here independently of the crates.
fn jacobian(n: usize, p1: f64, p2: f64, r_t: f64) -> DMatrix<f64> {
    let pi = std::f64::consts::PI;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        a[(n + i, n + i)] = -p2;
        for j in 0..n {
            let (fi, fj) = ((i + 1) as f64, (j + 1) as f64);
            let k = if i == j {
                (fi * pi).powi(4) - r_t * (fi * pi).powi(2)
            } else {
                let sign = if (i + j) % 2 == 1 { 2.0 } else { 0.0 };
                p1 * 2.0 * fi * fj * sign / (fi * fi - fj * fj)
            };
            a[(n + i, j)] = -k;
        }
    }
    a
}

/// The first p1 where the largest real part crosses zero: step 5, then bisection.
fn flutter_by_eigenvalues(n: usize, p2: f64, r_t: f64) -> f64 {
    let abscissa = |p1: f64| {
        jacobian(n, p1, p2, r_t)
            .complex_eigenvalues()
            .iter()
            .map(|z| z.re)
            .fold(f64::MIN, f64::max)
    };
    let mut lo = 0.0;
    while abscissa(lo + 5.0) < 0.0 {
        lo += 5.0;
    }
    let mut hi = lo + 5.0;
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if abscissa(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn convergence_table_matches_eigenvalues_and_writes_its_files() {
    let out = std::env::temp_dir().join(format!("hopf-converge-{}", std::process::id()));
    let run = hopf(&[
        "converge",
        "--max-modes",
        "6",
        "--p2",
        "0.01",
        "--rt",
        "0",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let csv = std::fs::read_to_string(out.join("converge.csv")).unwrap();
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 6);
    assert_eq!(rows[0][1], "", "one mode has no flutter");
    for (n, row) in rows.iter().enumerate().skip(1) {
        let p1: f64 = row[1].parse().unwrap();
        let expected = flutter_by_eigenvalues(n + 1, 0.01, 0.0);
        assert!(
            ((p1 - expected) / expected).abs() < 1e-9,
            "N = {}: {p1} vs {expected}",
            n + 1
        );
    }
    // Two modes: 45 pi^4 / 16 as p2 -> 0; six modes: near the converged 343.3.
    let two: f64 = rows[1][1].parse().unwrap();
    assert!((two / (45.0 * std::f64::consts::PI.powi(4) / 16.0) - 1.0).abs() < 1e-5);
    let six: f64 = rows[5][1].parse().unwrap();
    assert!((six / 343.3 - 1.0).abs() < 0.002, "{six}");
    assert!(run
        .stdout
        .contains("Two modes underestimate the flutter pressure by"));
    for svg in ["converge.svg", "stability_map.svg"] {
        let text = std::fs::read_to_string(out.join(svg)).unwrap();
        assert!(
            text.starts_with("<svg") && text.trim_end().ends_with("</svg>"),
            "{svg}"
        );
    }
    let map = std::fs::read_to_string(out.join("stability_map.svg")).unwrap();
    for label in ["N = 2", "N = 4", "N = 6", "R_T = pi^2"] {
        assert!(map.contains(label), "stability map lacks {label}");
    }
}

#[test]
fn converge_refuses_bad_input() {
    assert_input_error(
        &hopf(&["converge", "--max-modes", "3", "--p2", "-1"]),
        "must be positive",
    );
    assert_input_error(
        &hopf(&["converge", "--max-modes", "3", "--rt", "inf"]),
        "must be finite",
    );
    assert_eq!(hopf(&["converge", "--max-modes", "9"]).code, 2);
}

/// The buckled panel (R_T = 15 > pi^2): the CSV's p1_div column holds the lower end of the
/// stable window; for N = 2 it is the closed form 3/8 sqrt(-k1 k2), computed here.
#[test]
fn converge_csv_has_p1_div_for_a_buckled_panel() {
    let out = std::env::temp_dir().join(format!("hopf-converge-div-{}", std::process::id()));
    let run = hopf(&[
        "converge",
        "--max-modes",
        "3",
        "--p2",
        "0.01",
        "--rt",
        "15",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let csv = std::fs::read_to_string(out.join("converge.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("modes,p1_cr,omega,p1_div,p1_cr_eigen,omega_eigen,l1")
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // l1 for every N with a flutter point: a number (its sign is tested against simulation in
    // the panel crate's tests).
    assert!(rows[0][6].is_empty(), "one mode: no flutter, no l1");
    for r in &rows[1..] {
        assert!(r[6].parse::<f64>().unwrap().is_finite());
    }
    let pi2 = std::f64::consts::PI.powi(2);
    let expected = 3.0 / 8.0 * (-(pi2 * pi2 - 15.0 * pi2) * (16.0 * pi2 * pi2 - 60.0 * pi2)).sqrt();
    let p1_div: f64 = rows[1][3].parse().unwrap();
    assert!(
        (p1_div / expected - 1.0).abs() < 1e-10,
        "{p1_div} vs {expected}"
    );
    let three: f64 = rows[2][3].parse().unwrap();
    assert!(three > 0.0 && three < rows[2][1].parse::<f64>().unwrap());
    assert!(run.stdout.contains("p1_div"));
}
