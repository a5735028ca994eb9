//! End-to-end tests of `hopf flutter --config` and `hopf sweep`: the paper's panel, the JSON
//! keys, sweeps (rows, monotone U_cr, SVG, shards and their merge) and every bad input.

use crate::common::{assert_input_error, hopf, scratch_file};
use std::path::PathBuf;

fn paper() -> String {
    std::fs::read_to_string("examples/paper.toml").unwrap()
}

/// The arguments of `hopf sweep` of `param` from `from` to `to` in `steps` steps into `dir`,
/// with `extra` flags.
pub fn sweep_args(
    config: &str,
    param: &str,
    (from, to, steps): (&str, &str, &str),
    dir: &std::path::Path,
    extra: &[&str],
) -> Vec<String> {
    let mut args: Vec<String> = [
        "sweep", "--config", config, "--param", param, "--from", from, "--to", to, "--steps",
        steps, "--out",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    args.push(dir.to_str().unwrap().to_string());
    args.extend(extra.iter().map(|s| s.to_string()));
    args
}

/// Runs [`sweep_args`].
pub fn sweep(
    config: &str,
    param: &str,
    range: (&str, &str, &str),
    dir: &std::path::Path,
    extra: &[&str],
) -> crate::common::Run {
    let args = sweep_args(config, param, range, dir, extra);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    hopf(&args)
}

fn out_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hopf-sweep-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn flutter_config_gives_the_papers_flutter_speed() {
    let run = hopf(&[
        "flutter",
        "--config",
        "examples/paper.toml",
        "--format",
        "json",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    for key in [
        "U_cr",
        "q_cr",
        "p1_cr",
        "p2_cr",
        "R_T",
        "omega",
        "frequency_hz",
        "D",
    ] {
        assert!(doc[key].is_f64(), "{key} in {doc}");
    }
    // The paper's Eq. 26 value and its Sec. 4.2 figures, typed from the paper.
    assert!((doc["U_cr"].as_f64().unwrap() - 1219.0157).abs() < 5e-5);
    assert!((doc["p2_cr"].as_f64().unwrap() - 1.25624).abs() < 5e-6);
    assert!((doc["R_T"].as_f64().unwrap() - 7.0761).abs() < 5e-5);
    assert!((doc["omega"].as_f64().unwrap() - 25.5613).abs() < 5e-5);
    assert!((doc["D"].as_f64().unwrap() - 57.5458).abs() < 5e-5);
    assert_eq!(doc["regime"], "flutter");
    let text = hopf(&["flutter", "--config", "examples/paper.toml"]);
    assert!(
        text.stdout.contains("U_cr       = 1219.0157 m/s"),
        "{}",
        text.stdout
    );
}

#[test]
fn matched_and_buckled_panels() {
    let run = hopf(&[
        "flutter",
        "--config",
        "examples/titanium.toml",
        "--matched",
        "--format",
        "json",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(doc["analysis"], "matched");
    let (u, m) = (doc["U_cr"].as_f64().unwrap(), doc["mach"].as_f64().unwrap());
    assert!(
        m > std::f64::consts::SQRT_2 && (u / m - 295.0696).abs() < 1e-3,
        "{u} {m}"
    );
    let buckled = scratch_file(
        "buckled.toml",
        &paper().replace("delta_t = 0.31999890827", "delta_t = 0.6"),
    );
    let run = hopf(&["flutter", "--config", buckled.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert!(
        run.stdout.contains("buckled") && run.stdout.contains("U_div"),
        "{}",
        run.stdout
    );
}

#[test]
fn sweep_writes_rows_a_monotone_flutter_speed_and_an_svg() {
    let dir = out_dir("delta_t");
    let run = sweep(
        "examples/paper.toml",
        "thermal.delta_t",
        ("0", "0.3", "13"),
        &dir,
        &[],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    let csv = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 14, "header and 13 rows");
    assert!(lines[0].starts_with("step,thermal.delta_t,U_cr,q_cr,p1_cr,"));
    let speeds: Vec<f64> = lines[1..]
        .iter()
        .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
        .collect();
    assert!(
        speeds.windows(2).all(|w| w[1] < w[0]),
        "U_cr falls as the panel heats: {speeds:?}"
    );
    assert!(lines[1..].iter().all(|l| l.contains(",flutter,")));
    let svg = std::fs::read_to_string(dir.join("sweep.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("thermal.delta_t (K)") && svg.contains("flow speed U (m/s)"));
    assert_eq!(svg.matches("<svg").count(), 1);
}

#[test]
fn buckled_steps_are_windows_and_are_shaded() {
    let dir = out_dir("window");
    let run = sweep(
        "examples/paper.toml",
        "thermal.delta_t",
        ("0.3", "0.6", "7"),
        &dir,
        &[],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    let csv = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    let window: Vec<&str> = csv.lines().filter(|l| l.contains(",window,")).collect();
    assert!(!window.is_empty(), "{csv}");
    for row in window {
        let f: Vec<&str> = row.split(',').collect();
        let (u_cr, u_div): (f64, f64) = (f[2].parse().unwrap(), f[9].parse().unwrap());
        assert!(0.0 < u_div && u_div < u_cr, "{row}");
    }
    let svg = std::fs::read_to_string(dir.join("sweep.svg")).unwrap();
    assert!(svg.contains("<polygon") && svg.contains("buckled"));
}

#[test]
fn shards_concatenate_and_merge_to_the_whole_sweep() {
    let mach = ("3", "9", "10");
    let whole = out_dir("whole");
    let run = sweep("examples/paper.toml", "flow.mach", mach, &whole, &[]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let sharded = out_dir("shards");
    for shard in ["1/3", "2/3", "3/3"] {
        let run = sweep(
            "examples/paper.toml",
            "flow.mach",
            mach,
            &sharded,
            &["--shard", shard],
        );
        assert_eq!(run.code, 0, "{}", run.stderr);
    }
    let expected = std::fs::read_to_string(whole.join("sweep.csv")).unwrap();
    let mut cat = String::new();
    for i in 1..=3 {
        cat += &std::fs::read_to_string(sharded.join(format!("sweep.shard-{i}-of-3.csv"))).unwrap();
    }
    let sorted = |t: &str| {
        let mut l: Vec<String> = t.lines().map(String::from).collect();
        l[1..].sort_by_key(|r| r.split(',').next().unwrap().parse::<usize>().unwrap());
        l
    };
    assert_eq!(sorted(&cat), sorted(&expected), "cat of the shards");
    let run = hopf(&["sweep", "--merge", "--out", sharded.to_str().unwrap()]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    assert_eq!(
        std::fs::read_to_string(sharded.join("sweep.csv")).unwrap(),
        expected
    );
    assert!(sharded.join("sweep.svg").exists());
}

/// `(what, the change to the paper's file, a word the message must contain)`.
const BAD_INPUTS: [(&str, &str, &str, &str); 16] = [
    (
        "zero length",
        "length = 0.5 ",
        "length = 0.0 ",
        "geometry.length",
    ),
    (
        "negative thickness",
        "thickness = 0.002",
        "thickness = -0.002",
        "geometry.thickness",
    ),
    (
        "thick plate",
        "thickness = 0.002",
        "thickness = 0.2",
        "thin-plate",
    ),
    (
        "zero modulus",
        "youngs_modulus = 78.55e9",
        "youngs_modulus = 0",
        "material.youngs_modulus",
    ),
    (
        "negative density",
        "density = 2710.0",
        "density = -2710.0",
        "material.density",
    ),
    (
        "Poisson ratio",
        "poisson_ratio = 0.3",
        "poisson_ratio = 0.5",
        "material.poisson_ratio",
    ),
    (
        "NaN",
        "thermal_expansion = 22.68e-6",
        "thermal_expansion = nan",
        "material.thermal_expansion",
    ),
    (
        "infinite",
        "speed_of_sound = 295.065",
        "speed_of_sound = inf",
        "flow.speed_of_sound",
    ),
    ("subsonic", "mach = 5.0", "mach = 0.8", "supersonic"),
    (
        "piston theory not a name",
        "piston_theory = \"hypersonic\"",
        "piston_theory = 3",
        "model.piston_theory",
    ),
    (
        "R_T beyond 17 pi^2/5",
        "delta_t = 0.31999890827",
        "delta_t = 2.0",
        "does not apply",
    ),
    ("wrong type", "mach = 5.0", "mach = \"high\"", "flow.mach"),
    (
        "unknown key",
        "mach = 5.0",
        "mach = 5.0\nmach_number = 5.0",
        "mach_number",
    ),
    ("unknown section", "[model]", "[models]", "models"),
    (
        "altitude outside the model",
        "density = 0.36399866817",
        "altitude = 60000.0\n#",
        "flow.altitude",
    ),
    ("bad syntax", "[thermal]", "[thermal", "unclosed table"),
];

#[test]
fn every_bad_input_is_one_sentence_and_exit_2() {
    for (what, from, to, needle) in BAD_INPUTS {
        let slug: String = what
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
            .collect();
        let text = paper().replacen(from, to, 1);
        assert_ne!(text, paper(), "{what}: the change applies");
        let text = if what == "altitude outside the model" {
            text.lines()
                .filter(|l| !l.starts_with("speed_of_sound"))
                .collect::<Vec<_>>()
                .join("\n")
        } else {
            text
        };
        let path = scratch_file(&format!("bad-{slug}.toml"), &text);
        let run = hopf(&["flutter", "--config", path.to_str().unwrap()]);
        assert_input_error(&run, needle);
        // A sweep of the same file (over another key) writes nothing.
        let dir = out_dir(&slug);
        let param = if what == "subsonic" {
            "material.density"
        } else {
            "flow.mach"
        };
        let run = sweep(
            path.to_str().unwrap(),
            param,
            ("3000", "4000", "2"),
            &dir,
            &[],
        );
        // Beyond 17 pi^2/5 every step is valid input without a flutter point: exit 1.
        let code = if what.starts_with("R_T") { 1 } else { 2 };
        assert_eq!(run.code, code, "{what}: {}", run.stderr);
        assert!(!dir.exists(), "{what}: nothing written");
    }
    let full = paper()
        .replace("\"hypersonic\"", "\"full\"")
        .replace("mach = 5.0", "mach = 1.3");
    let path = scratch_file("full-1.3.toml", &full);
    assert_input_error(
        &hopf(&["flutter", "--config", path.to_str().unwrap()]),
        "sqrt(2)",
    );
    assert_input_error(
        &hopf(&["flutter", "--config", "no/such/file.toml"]),
        "cannot read",
    );
}

#[test]
fn bad_sweep_arguments_are_refused_before_any_work() {
    let dir = out_dir("bad-args");
    /// `(param, (from, to, steps), extra flags, what the message must say)`.
    type Case<'a> = (&'a str, (&'a str, &'a str, &'a str), &'a [&'a str], &'a str);
    let cases: [Case; 4] = [
        (
            "flow.colour",
            ("1", "2", "3"),
            &[],
            "not a numeric configuration key",
        ),
        ("flow.mach", ("0.5", "6", "3"), &[], "at step 1"),
        ("flow.mach", ("2", "6", "3"), &["--shard", "4/3"], "--shard"),
        (
            "geometry.thickness",
            ("0.002", "-0.001", "4"),
            &[],
            "geometry.thickness",
        ),
    ];
    for (param, range, extra, needle) in cases {
        assert_input_error(
            &sweep("examples/paper.toml", param, range, &dir, extra),
            needle,
        );
        assert!(!dir.exists());
    }
    assert_input_error(
        &hopf(&["sweep", "--merge", "--out", dir.to_str().unwrap()]),
        "cannot read",
    );
}

#[test]
fn no_flutter_point_is_exit_1() {
    let dense = scratch_file(
        "dense.toml",
        &std::fs::read_to_string("examples/titanium.toml")
            .unwrap()
            .replace("altitude = 20000.0", "altitude = 5000.0"),
    );
    let run = hopf(&["flutter", "--config", dense.to_str().unwrap(), "--matched"]);
    assert_eq!(run.code, 1, "{}", run.stderr);
    assert!(
        run.stdout.is_empty() && run.stderr.lines().count() == 1,
        "{}",
        run.stderr
    );
}

mod fuzz {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(40))]

        /// A random value (number, special float, string, array) for a random key of the
        /// paper's file: the binary never panics, prints nothing on failure, and prints a flutter
        /// speed only for values in their documented range.
        #[test]
        fn the_binary_never_panics_on_a_bad_value(
            key in prop::sample::select(vec!["youngs_modulus", "poisson_ratio", "thickness", "mach", "density", "delta_t", "modes"]),
            value in prop_oneof![
                Just("nan".to_string()), Just("-inf".to_string()), Just("0".to_string()),
                Just("\"x\"".to_string()), Just("[1, 2]".to_string()), Just("{}".to_string()),
                (-1e3..1e3f64).prop_map(|v| format!("{v:e}")),
                any::<i64>().prop_map(|v| v.to_string()),
            ],
        ) {
            let base = paper();
            let line = base.lines().find(|l| l.starts_with(&format!("{key} "))).unwrap().to_string();
            let path = scratch_file("fuzz.toml", &base.replace(&line, &format!("{key} = {value}")));
            let run = hopf(&["flutter", "--config", path.to_str().unwrap(), "--format", "json"]);
            prop_assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
            prop_assert!([0, 1, 2].contains(&run.code), "exit {}", run.code);
            if run.code == 0 {
                let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
                prop_assert!(doc["U_cr"].as_f64().is_some_and(|u| u.is_finite() && u > 0.0));
                let v: f64 = value.parse().unwrap();
                let ok = match key {
                    "poisson_ratio" => v > -1.0 && v < 0.5,
                    "thickness" => v > 0.0 && v <= 0.05,
                    "mach" => v > 1.0,
                    "delta_t" => v.is_finite(),
                    "modes" => (1.0..=8.0).contains(&v),
                    _ => v > 0.0,
                };
                prop_assert!(ok, "{key} = {value} gave a result");
            } else {
                prop_assert!(run.stdout.is_empty());
                prop_assert_eq!(run.stderr.lines().count(), 1);
            }
        }
    }
}
