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

/// A multistable cell's second region goes through the shard files and the merge unchanged (a
/// simulated cell without a second start, past the buckled branch's fold, has none).
#[test]
fn a_second_attractor_survives_the_merge() {
    use hopf_jobs::{shard_files, Shard};
    use hopf_panel::regions::{chart, merge, table, ChartRecord, ChartSpec};
    let axis = |lo: f64, hi: f64, count: usize| hopf_eval::MapAxis {
        parameter: 0,
        lo,
        hi,
        count,
    };
    let spec = ChartSpec::new(2, 0.1, axis(150.0, 250.0, 2), axis(30.0, 31.0, 2)).unwrap();
    let mut whole = chart(&spec, Shard::WHOLE, &|| {}).unwrap();
    let simulated = whole.rows[0].1[0];
    assert_eq!(simulated.decided_by, DecidedBy::Simulation);
    assert_eq!(simulated.other_region, None, "{simulated:?}");
    // Mark one cell as if the flat start had found a limit cycle, then shard and merge.
    whole.rows[1].1[0].other_region = Some(Region::LimitCycle);
    let dir = tempfile::tempdir().unwrap();
    for index in 1..=2 {
        let shard = Shard { index, count: 2 };
        let part = hopf_panel::regions::Chart {
            spec: spec.clone(),
            rows: whole
                .rows
                .iter()
                .filter(|(j, _)| shard.takes(*j))
                .cloned()
                .collect(),
        };
        let record = ChartRecord::of(&spec, shard);
        for (name, text) in shard_files("regions", shard, table(&part, index == 1), &record) {
            std::fs::write(dir.path().join(name), text).unwrap();
        }
    }
    let (merged, shards) = merge(dir.path()).unwrap();
    assert_eq!(shards, 2);
    assert_eq!(merged.rows, whole.rows);
    assert_eq!(merged.multistable(), 1);
}
