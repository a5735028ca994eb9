//! End-to-end tests of `hopf regions`: the files, shards merging into the whole chart, and bad
//! input.

use crate::common::{assert_input_error, assert_shards_merge_to, hopf};

#[test]
fn regions_shards_merge_into_the_whole_chart() {
    let base = std::env::temp_dir().join(format!("hopf-regions-{}", std::process::id()));
    let (whole, shards) = (base.join("whole"), base.join("shards"));
    let args = [
        "regions", "--modes", "2", "--p2", "0.1", "--p1", "0:250:3", "--rt", "0:15:3",
    ];
    let mut a = args.to_vec();
    a.extend(["--out", whole.to_str().unwrap()]);
    let run = hopf(&a);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let csv = std::fs::read_to_string(whole.join("regions.csv")).unwrap();
    assert!(csv.starts_with("p1,R_T,region,decided_by,q_norm,mean_q1,q1_half_range,other_region\n"));
    assert_eq!(csv.lines().count(), 1 + 9);
    // At p1 = 0: flat and stable for R_T = 0 and 7.5 (< pi^2), buckled for R_T = 15.
    assert!(csv.contains("0,0,flat-stable,criterion,0,,,\n"));
    // Buckled at R_T = 15 by continuation: |q| is mode 1's closed form at p1 = 0,
    // q1^2 = (R_T - pi^2) / (3 pi^2).
    let row = csv
        .lines()
        .find(|l| l.starts_with("0,15,buckled-static,continuation,"))
        .expect("the buckled cell");
    let q_norm: f64 = row.split(',').nth(4).unwrap().parse().unwrap();
    let pi2 = std::f64::consts::PI.powi(2);
    assert!(
        (q_norm - ((15.0 - pi2) / (3.0 * pi2)).sqrt()).abs() < 1e-12,
        "{row}"
    );
    assert!(std::fs::read_to_string(whole.join("regions.svg"))
        .unwrap()
        .contains("Hopf curve"));
    assert_shards_merge_to(&args, &["regions"], &shards, 2, ("regions.csv", &csv));
    std::fs::remove_file(shards.join("regions.shard-1-of-2.csv")).unwrap();
    assert_input_error(
        &hopf(&["regions", "--merge", "--out", shards.to_str().unwrap()]),
        "missing",
    );
    std::fs::remove_dir_all(&base).ok();
}

#[test]
fn regions_refuse_bad_input() {
    let out = std::env::temp_dir().join(format!("hopf-regions-bad-{}", std::process::id()));
    let o = out.to_str().unwrap();
    let run = |p1: &str, rt: &str, p2: &str| {
        hopf(&["regions", "--p2", p2, "--p1", p1, "--rt", rt, "--out", o])
    };
    assert_input_error(&run("-10:10:3", "0:1:2", "0.1"), "must not be negative");
    assert_input_error(&run("5", "0:1:2", "0.1"), "at least 2 points");
    assert_input_error(&run("0:10:3", "0:1:2", "1:2:2"), "one value of p2");
    assert_input_error(&run("0:10:3", "0:1:2", "-1"), "p2");
    assert_input_error(&run("0:10:1001", "0:1:1001", "0.1"), "more than");
    assert!(!out.exists(), "nothing written");
}
