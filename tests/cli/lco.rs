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
        "p1,kind,q1_amplitude,normal_form_q1_amplitude,peak_w_at_0.75,period,mean_q1\n"
    ));
    assert_eq!(csv.lines().count(), 4);
    assert!(std::fs::read_to_string(out.join("lco.svg"))
        .unwrap()
        .contains("normal form"));
    std::fs::remove_dir_all(&out).ok();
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
