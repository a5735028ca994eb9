//! `hopf curves`: the heated panel's flutter and divergence curves in its two planes, checked
//! against `hopf flutter` (an independent route: the criterion solver along p1) and the 2-mode
//! panel's Bogdanov-Takens point in closed form; every bad input of its flags (one line, exit 2).

use std::f64::consts::PI;

use crate::common::{assert_input_error, hopf};

fn scratch_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("hopf-curves-{}-{name}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    dir
}

/// `p1_cr` of `hopf flutter --modes N --p2 P2 --rt RT --format json`.
fn flutter(modes: &str, p2: f64, r_t: f64) -> f64 {
    let run = hopf(&[
        "flutter",
        "--modes",
        modes,
        "--p2",
        &p2.to_string(),
        "--rt",
        &r_t.to_string(),
        "--format",
        "json",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    json["p1_cr"].as_f64().unwrap()
}

/// The rows `(X, Y)` of a curve.csv.
fn rows(csv: &str) -> Vec<(f64, f64)> {
    csv.lines()
        .skip(1)
        .map(|l| {
            let f: Vec<f64> = l
                .split(',')
                .skip(1)
                .take(2)
                .map(|v| v.parse().unwrap())
                .collect();
            (f[0], f[1])
        })
        .collect()
}

#[test]
fn the_two_mode_flutter_curve_ends_at_its_bogdanov_takens_point() {
    let out = scratch_dir("bt");
    let run = hopf(&[
        "curves",
        "--modes",
        "2",
        "--p2",
        "0.1",
        "--rt",
        "0:60",
        "--p1",
        "0:400",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("points.json")).unwrap()).unwrap();
    let bt = &json["points"][0];
    assert_eq!(bt["type"], "BT");
    // R_T = 17 pi^2 / 5, p1 = 9 pi^4 / 10 for every p2 (docs/panel-beyond-hopf.md, closed form).
    assert!((bt["X"].as_f64().unwrap() - 17.0 * PI * PI / 5.0).abs() < 1e-6);
    assert!((bt["Y"].as_f64().unwrap() - 0.9 * PI.powi(4)).abs() < 1e-5);
    // Along the flutter curve p1 is hopf flutter's p1_cr at that R_T.
    let csv = std::fs::read_to_string(out.join("curve.csv")).unwrap();
    for (r_t, p1) in rows(&csv).into_iter().step_by(20) {
        if r_t < 33.0 {
            let p1_cr = flutter("2", 0.1, r_t);
            assert!(
                (p1 - p1_cr).abs() < 1e-6 * p1_cr,
                "R_T {r_t}: {p1} vs {p1_cr}"
            );
        }
    }
    assert!(std::fs::read_to_string(out.join("curve.svg"))
        .unwrap()
        .starts_with("<svg"));
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn the_p1_p2_plane_holds_the_flutter_curve_at_one_r_t() {
    let out = scratch_dir("p1p2");
    let run = hopf(&[
        "curves",
        "--modes",
        "3",
        "--rt",
        "10",
        "--p1",
        "0:600",
        "--p2",
        "0.05:2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let csv = std::fs::read_to_string(out.join("curve.csv")).unwrap();
    assert!(csv.starts_with("branch,p1,p2,omega,l1,kind"), "{csv}");
    let points = rows(&csv);
    assert!(points.len() > 20);
    for (p1, p2) in points.into_iter().step_by(25) {
        let p1_cr = flutter("3", p2, 10.0);
        assert!(
            (p1 - p1_cr).abs() < 1e-6 * p1_cr,
            "p2 {p2}: {p1} vs {p1_cr}"
        );
    }
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn bad_curves_flags_are_refused_in_one_line() {
    let base = ["curves", "--modes", "2"];
    let cases: [(&[&str], &str); 9] = [
        (
            &["--p2", "0.1", "--rt", "0:60", "--p1", "400"],
            "--p1 \"400\"",
        ),
        (&["--p2", "0.1", "--rt", "0:60", "--p1", "a:400"], "--p1"),
        (
            &["--p2", "0.1", "--rt", "60:0", "--p1", "0:400"],
            "--rt \"60:0\"",
        ),
        (
            &["--p2", "0.1", "--rt", "10", "--p1", "0:400"],
            "exactly one of them",
        ),
        (
            &["--p2", "0:1", "--rt", "0:60", "--p1", "0:400"],
            "exactly one of them",
        ),
        (
            &["--p2", "x", "--rt", "0:60", "--p1", "0:400"],
            "--p2 \"x\"",
        ),
        (&["--p2", "0.1", "--rt", "inf:1", "--p1", "0:400"], "--rt"),
        (&["--p2", "0", "--rt", "0:60", "--p1", "0:400"], "Delta"),
        (
            &["--p2", "0.1", "--rt", "nan", "--p1", "0:400"],
            "exactly one of them",
        ),
    ];
    for (flags, needle) in cases {
        let args: Vec<&str> = base.iter().chain(flags).copied().collect();
        assert_input_error(&hopf(&args), needle);
    }
    // clap's own refusals (exit 2, the flag named).
    let clap_cases: [&[&str]; 4] = [
        &["--modes", "9"],
        &["--modes", "1"],
        &["--format", "latex"],
        &["--max-terms", "0"],
    ];
    for flags in clap_cases {
        let mut args = vec!["curves", "--p2", "0.1", "--rt", "0:1", "--p1", "0:1"];
        args.extend_from_slice(flags);
        let run = hopf(&args);
        assert_eq!(run.code, 2, "{}", run.stderr);
        assert!(run.stderr.contains(flags[0]), "{}", run.stderr);
    }
}

#[test]
fn at_seven_modes_the_window_ends_where_hopf_flutter_loses_its_window() {
    // `hopf flutter --modes 7 --p2 0.01` (the criterion solver, an independent route) finds
    // the window at R_T = 34.3983 (omega 0.17) and none at R_T = 34.4003 (2026-12-25).
    let run = hopf(&[
        "curves", "--modes", "7", "--p2", "0.01", "--rt", "0:60", "--p1", "0:400", "--format",
        "json",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    let points = json["points"].as_array().unwrap();
    assert_eq!(points.len(), 1, "{}", run.stdout);
    let r_t = &points[0]["R_T"];
    let value = r_t["value"].as_f64().unwrap();
    assert!(34.3983 < value && value < 34.4003, "{value}");
    let bound = |k: usize| r_t["bounds"][k].as_str().unwrap().parse::<f64>().unwrap();
    assert!(bound(0) <= value && value <= bound(1) && bound(1) - bound(0) < 1e-12);
    assert_eq!(points[0]["closes_window"], true);
}

#[test]
fn bad_window_end_flags_are_refused_in_one_line() {
    let base = ["curves", "--modes", "8"];
    let cases: [(&[&str], &str); 6] = [
        (
            &["--p2", "0:1", "--rt", "34", "--p1", "0:400"],
            "--rt \"34\"",
        ),
        (
            &[
                "--p2", "0.01", "--rt", "0:60", "--p1", "0:400", "--out", "x",
            ],
            "--out",
        ),
        (
            &["--p2", "0.01", "--rt", "60:0", "--p1", "0:400"],
            "--rt \"60:0\"",
        ),
        (
            &["--p2", "0.01", "--rt", "0:60", "--p1", "0:abc"],
            "--p1 \"0:abc\"",
        ),
        (
            &["--p2", "0.01", "--rt", "0:inf", "--p1", "0:400"],
            "--rt \"0:inf\"",
        ),
        (
            &["--p2", "0", "--rt", "0:60", "--p1", "0:400"],
            "--p2 \"0\": p2 = 0",
        ),
    ];
    for (flags, needle) in cases {
        let args: Vec<&str> = base.iter().chain(flags).copied().collect();
        assert_input_error(&hopf(&args), needle);
    }
}

#[test]
fn regions_draw_the_codimension_two_points_with_curves() {
    let out = scratch_dir("regions");
    let o = out.to_str().unwrap();
    let base = [
        "regions", "--modes", "2", "--p2", "0.1", "--p1", "0:250:3", "--rt", "0:40:3", "--out", o,
    ];
    let plain = hopf(&base);
    assert_eq!(plain.code, 0, "{}", plain.stderr);
    let without = std::fs::read_to_string(out.join("regions.svg")).unwrap();
    std::fs::remove_dir_all(&out).ok();
    let mut args = base.to_vec();
    args.push("--curves");
    let run = hopf(&args);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let with = std::fs::read_to_string(out.join("regions.svg")).unwrap();
    // The BT point of the box (R_T = 17 pi^2 / 5 < 40, p1 = 9 pi^4 / 10 < 250) is labelled.
    assert!(with.contains("\nBT\n") && !without.contains("\nBT\n"));
    assert!(with.contains("codimension-2") && !without.contains("codimension-2"));
    let refused = hopf(&[
        "regions", "--p2", "0.1", "--p1", "0:1:2", "--rt", "0:1:2", "--out", o, "--curves",
        "--shard", "1/2",
    ]);
    assert_eq!(refused.code, 2, "{}", refused.stderr);
    assert!(refused.stderr.contains("--shard"), "{}", refused.stderr);
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn a_sign_change_of_l1_through_its_pole_at_the_window_end_is_no_bautin_point() {
    // N = 3, p2 = 0.01: the flutter curve ends on the divergence curve with omega -> 0 (a
    // Bogdanov-Takens point, docs/panel-beyond-hopf.md), where the normal form's l1 grows
    // without bound and flips sign between the last two traced points.
    let out = scratch_dir("pole");
    let run = hopf(&[
        "curves",
        "--modes",
        "3",
        "--p2",
        "0.01",
        "--rt",
        "0:60",
        "--p1",
        "0:400",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("points.json")).unwrap()).unwrap();
    let points = json["points"].as_array().unwrap();
    assert!(points.iter().all(|p| p["type"] != "GH"), "{json}");
    let printed = format!("{}{}", run.stdout, run.stderr);
    assert!(printed.contains("through a pole"), "{printed}");
    std::fs::remove_dir_all(&out).ok();
}
