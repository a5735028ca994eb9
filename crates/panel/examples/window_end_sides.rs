//! The stable window of the N-mode panel on both sides of its exact end (release-only; the
//! check behind docs/panel-beyond-hopf.md): `cargo run --release -p hopf-panel --example
//! window_end_sides -- N P2`. At `R_T = R_BT - d` the criterion solver's window
//! `p1_div < p1 < p1_cr` is checked by the eigenvalues of the flat Jacobian at its middle (all
//! in the left half-plane); at `R_T = R_BT + d` the solver finds no flutter point and the
//! largest real part, minimised over 20001 p1 in `[p1_BT - 1, p1_BT + 1]`, stays positive.

use hopf_eval::spectral_abscissa;
use hopf_panel::dynamics::PanelDynamics;
use hopf_panel::window_end::bogdanov_takens_points;
use hopf_panel::{FlutterSolver, Method};

fn main() {
    let mut args = std::env::args().skip(1);
    let modes: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(8);
    let p2: f64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(0.01);
    let points =
        bogdanov_takens_points(modes, [0.0, 60.0], [0.0, 400.0], p2).expect("the BT points");
    let bt = points
        .iter()
        .find(|p| p.closes_window())
        .expect("a BT point closing the window");
    let (r_bt, p1_bt) = (bt.r_t.value, bt.p1.value);
    println!(
        "N = {modes}, p2 = {p2}: BT at R_T = {r_bt}, p1 = {p1_bt}; singular values of K there: the least but one {}",
        bt.second_singular_value
    );
    let dynamics = PanelDynamics::of_modes(modes).expect("the model");
    let mut solver = FlutterSolver::new(Method::Hurwitz, modes).expect("the solver");
    for d in [1e-3, 1e-4, 1e-5] {
        let below = r_bt - d;
        match solver.solve(p2, below) {
            Ok(f) => {
                let p1_div = f.p1_div.unwrap_or(0.0);
                let middle = 0.5 * (p1_div + f.p1_cr);
                let j = dynamics
                    .flat_jacobian(middle, p2, below)
                    .expect("the Jacobian");
                println!(
                    "  R_T = R_BT - {d:e}: window ({p1_div}, {}), omega {}, largest real part at its middle {:e}",
                    f.p1_cr,
                    f.omega,
                    spectral_abscissa(&j)
                );
            }
            Err(e) => println!("  R_T = R_BT - {d:e}: {e}"),
        }
        let above = r_bt + d;
        let least = (0..=20000)
            .map(|k| p1_bt - 1.0 + 2.0 * k as f64 / 20000.0)
            .map(|p1| {
                spectral_abscissa(&dynamics.flat_jacobian(p1, p2, above).expect("the Jacobian"))
            })
            .fold(f64::INFINITY, f64::min);
        let solved = match solver.solve(p2, above) {
            Ok(f) => format!("flutter at p1 = {}", f.p1_cr),
            Err(e) => e.to_string(),
        };
        println!(
            "  R_T = R_BT + {d:e}: {solved}; least largest real part over the p1 grid {least:e}"
        );
    }
}
