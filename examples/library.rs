//! Using the `hopf` libraries from Rust: the exact Hopf conditions of a user's matrix, the Hopf
//! point along one parameter from compiled minors (no eigenvalues), checked against an
//! eigenvalue baseline, and the flutter point of the heated panel.
//!
//! Run with `cargo run --example library`.

use hopf_derive::{analyse, Algorithm};
use hopf_eval::{eigen_brent, CriterionSolver, LinearFamily, SearchRange};
use hopf_panel::{FlutterSolver, Method};
use hopf_poly::PolyMatrix;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // A damped oscillator with negative damping `mu - c` coupled to a stable mode.
    let a = PolyMatrix::parse_text("0, 1, 0\n-k, mu - c, 1\n0, 0, -2", &["lambda"])?;
    let analysis = analyse(&a, Algorithm::Auto)?;
    let hopf = analysis
        .hopf
        .as_ref()
        .expect("a 3x3 matrix has Hopf conditions");
    println!("Delta_2 = {} must vanish", hopf.zero);
    for (label, p) in &hopf.positive {
        println!("{label} = {p} must be positive");
    }
    if let Some(w) = &hopf.omega_squared {
        println!("omega^2 = ({}) / ({})", w.numerator(), w.denominator());
    }

    // The Hopf point along mu at k = 4, c = 1, from the compiled minors ...
    let mut criterion = CriterionSolver::new(
        &analysis.coefficients,
        &analysis.minors,
        "mu",
        &["k", "c"],
        &[],
    )?;
    let point = criterion.first_hopf_point(&[4.0, 1.0], 1e3)?;
    println!(
        "Hopf point: mu = {:.12}, omega = {:.12}",
        point.mu, point.omega
    );
    // ... and by eigenvalues, for comparison.
    let family = LinearFamily::new(&a, "mu", &[("k", 4.0), ("c", 1.0)])?;
    let range = SearchRange {
        parameter: "mu",
        limit: 1e3,
    };
    let baseline = eigen_brent(&family, range)?;
    println!(
        "eigenvalues: mu = {:.12}, omega = {:.12}",
        baseline.mu, baseline.omega
    );

    // The heated panel: the 4-mode flutter point at p2 = 0.1, R_T = 0.
    let flutter = FlutterSolver::new(Method::Hurwitz, 4)?.solve(0.1, 0.0)?;
    println!(
        "4-mode panel: p1_cr = {:.6}, omega = {:.6}",
        flutter.p1_cr, flutter.omega
    );
    Ok(())
}
