//! The stability chart: every cell where the exact criterion decides agrees with it, the
//! buckled cells come from the continued branch, and flutter past the Hopf curve is periodic.

use hopf_panel::regions::{chart_parts, DecidedBy, FlatCriterion, Region, RegionRow};
use hopf_panel::{FlutterSolver, Method};

#[test]
fn the_chart_agrees_with_the_criterion_and_the_exact_curves() {
    let (p2, modes) = (0.1, 2);
    let (dynamics, criterion) = chart_parts(modes).unwrap();
    let mut flat = FlutterSolver::new(Method::Hurwitz, modes).unwrap();
    let mut check = FlatCriterion::new(modes).unwrap();
    for r_t in [0.0, 5.0, 15.0] {
        let f = flat.solve(p2, r_t).unwrap();
        let mut row = RegionRow::new(&dynamics, criterion.clone(), p2, r_t, 1.1 * f.p1_cr).unwrap();
        for p1 in [0.2 * f.p1_cr, 0.6 * f.p1_cr, 0.95 * f.p1_cr, 1.02 * f.p1_cr] {
            let cell = row.cell(p1).unwrap();
            // The criterion decides exactly the cells where the flat panel is stable.
            let stable = check.stable(p1, p2, r_t);
            assert_eq!(
                cell.region == Region::FlatStable,
                stable,
                "p1 = {p1}, R_T = {r_t}"
            );
            if stable {
                assert_eq!(cell.decided_by, DecidedBy::Criterion);
            }
            // Below p1_div (R_T > pi^2) the panel rests on its buckled branch.
            if f.p1_div.is_some_and(|d| p1 < d) {
                assert_eq!(cell.region, Region::BuckledStatic, "p1 = {p1}, R_T = {r_t}");
                assert_eq!(cell.decided_by, DecidedBy::Continuation);
            }
            // Just past the flat Hopf curve (supercritical): a limit cycle, by simulation.
            if p1 > f.p1_cr {
                assert_eq!(cell.region, Region::LimitCycle, "p1 = {p1}, R_T = {r_t}");
                assert_eq!(cell.decided_by, DecidedBy::Simulation);
            }
        }
    }
}
