//! End-to-end tests of `hopf lco`: the files, the normal form beside the amplitudes near onset,
//! and bad input.

use crate::common::{assert_input_error, hopf};

#[test]
fn lco_writes_csv_and_svg_and_matches_the_normal_form_near_onset() {
    let out = std::env::temp_dir().join(format!("hopf-lco-{}", std::process::id()));
    let o = out.to_str().unwrap();
    let run = hopf(&[
        "lco",
        "--modes",
        "2",
        "--p2",
        "1.25624",
        "--rt",
        "7.0761",
        "--p1",
        "230:240:3",
        "--out",
        o,
        "--format",
        "json",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    let points = doc["points"].as_array().unwrap();
    assert_eq!(points[0]["kind"], "static", "below p1_cr = 234.99");
    for p in &points[1..] {
        assert_eq!(p["kind"], "periodic");
        let (sim, nf) = (
            p["q1_amplitude"].as_f64().unwrap(),
            p["normal_form_q1_amplitude"].as_f64().unwrap(),
        );
        // Within 3 % up to 2 % past the point (the normal form's error grows with the distance).
        assert!((sim - nf).abs() < 0.03 * nf, "{sim} vs {nf}");
    }
    let csv = std::fs::read_to_string(out.join("lco.csv")).unwrap();
    assert!(csv.starts_with(
        "p1,kind,q1_amplitude,normal_form_q1_amplitude,peak_w_at_0.75,period,mean_q1,reason\n"
    ));
    assert_eq!(csv.lines().count(), 4);
    assert!(std::fs::read_to_string(out.join("lco.svg"))
        .unwrap()
        .contains("normal form"));
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn a_failed_integration_marks_its_point_undecided_and_the_others_stand() {
    // p1 = 0 settles (static) within 600 steps a chunk, the cycle at p1 = 400 needs about
    // 1000 (DOP853, measured: p1 = 0 undecided at 300 and static at 500, p1 = 400 undecided at
    // 800 and periodic at 1200).
    let out = std::env::temp_dir().join(format!("hopf-lco-undecided-{}", std::process::id()));
    let o = out.to_str().unwrap();
    let args = [
        "lco", "--modes", "2", "--p2", "0.1", "--rt", "0", "--p1", "0:400:2", "--out", o,
    ];
    // Runs with a step budget; asserts the exit code and a phrase on stderr.
    let with_steps = |steps: &str, code: i32, says: &str| {
        let run = hopf(&[&args[..], &["--max-steps", steps]].concat());
        assert_eq!(run.code, code, "{}", run.stderr);
        assert!(run.stderr.contains(says), "{}", run.stderr);
    };
    with_steps("600", 0, "1 of 2 p1 values are undecided");
    let csv = std::fs::read_to_string(out.join("lco.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert!(rows[0].starts_with("0,static,"), "{csv}");
    assert!(rows[0].ends_with(','), "no reason for a decided row: {csv}");
    // No numbers for the undecided point, and its reason quoted (it holds a comma).
    assert!(
        rows[1].starts_with("400,undecided,,,,,,\"time integration failed: stopped at t = "),
        "{csv}"
    );
    assert!(rows[1].ends_with("out of steps\""), "{csv}");
    assert!(out.join("lco.svg").exists());
    // Every point undecided: no result, no files.
    std::fs::remove_dir_all(&out).ok();
    with_steps("10", 1, "no p1 value was decided");
    assert!(!out.exists());
    // clap's usage error, exit 2, like every range of an option.
    with_steps("0", 2, "0 is not in 1..=100000000");
}

#[test]
fn lco_refuses_bad_input() {
    let base = ["lco", "--modes", "2", "--p2", "1", "--rt", "0"];
    let with = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        hopf(&a)
    };
    assert_input_error(&with(&["--p1", "-5"]), "not negative");
    assert_input_error(&with(&["--p1", "1:2:0"]), "--p1");
    assert_input_error(&with(&["--p1", "nan"]), "--p1");
    let run = hopf(&[
        "lco", "--modes", "2", "--p2", "1:2:3", "--rt", "0", "--p1", "100",
    ]);
    assert_input_error(&run, "one value here");
    let run = hopf(&[
        "lco", "--modes", "2", "--p2", "-1", "--rt", "0", "--p1", "100",
    ]);
    assert_input_error(&run, "p2");
}
