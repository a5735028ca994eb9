//! A long check of chart cells: each cell `p1,R_T` (N modes, p2 given) is integrated from the
//! flat state with `q1 = 1e-3` (the chart's start where no buckled state reaches `p1`) and from
//! `STARTS - 1` starts displaced by a further `1e-9 k`, by a rule ten times longer and tighter
//! than the chart's (2000 chunks, DOP853 at `1e-12`),
//! and prints per start the kind of motion and the chunks (of 20 reference periods) it took to
//! settle.
//!
//! `cargo run --release -p hopf-panel --example long_settle -- MODES P2 P1,R_T [P1,R_T ...]`

use hopf_panel::dynamics::PanelDynamics;
use hopf_panel::lco::{settle_by, SettleRule};
use nalgebra::DVector;
use rayon::prelude::*;

/// Starts per cell.
const STARTS: usize = 3;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: long_settle MODES P2 P1,R_T [P1,R_T ...]";
    let (Some(modes), Some(p2)) = (
        args.first().and_then(|m| m.parse::<usize>().ok()),
        args.get(1).and_then(|p| p.parse::<f64>().ok()),
    ) else {
        eprintln!("{usage}");
        std::process::exit(2);
    };
    let cells: Vec<(f64, f64)> = args[2..]
        .iter()
        .filter_map(|c| {
            let (p1, r_t) = c.split_once(',')?;
            Some((p1.parse().ok()?, r_t.parse().ok()?))
        })
        .collect();
    let d = PanelDynamics::of_modes(modes).expect("a panel of 2..10 modes");
    let rule = SettleRule {
        chunks: 2000,
        tolerance: 1e-12,
        ..SettleRule::DEFAULT
    };
    let runs: Vec<String> = cells
        .par_iter()
        .flat_map(|&(p1, r_t)| (0..STARTS).into_par_iter().map(move |k| (p1, r_t, k)))
        .map(|(p1, r_t, k)| {
            let mut x0 = DVector::zeros(2 * modes);
            x0[0] = 1e-3 + 1e-9 * k as f64;
            let one = SettleRule { chunks: 1, ..rule };
            let chunk = settle_by(one, &d, (p1, p2, r_t), x0.clone(), 10_000_000).map(|m| m.time);
            match (settle_by(rule, &d, (p1, p2, r_t), x0, 10_000_000), chunk) {
                (Ok(m), Ok(chunk)) => format!(
                    "p1 = {p1}, R_T = {r_t}, start {k}: {} after {:.0} chunks{}",
                    m.kind.name(),
                    m.time / chunk,
                    m.period
                        .map_or(String::new(), |p| format!(", period {p:.6}"))
                ),
                (Err(e), _) | (_, Err(e)) => {
                    format!("p1 = {p1}, R_T = {r_t}, start {k}: failed ({e})")
                }
            }
        })
        .collect();
    for line in runs {
        println!("{line}");
    }
}
