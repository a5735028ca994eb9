//! `hopf model FILE --curve X=LO:HI --curve Y=LO:HI`: the files it writes for every example
//! model with two parameters or more, and every bad input of its flags (one line, exit 2,
//! nothing written).

use crate::common::{assert_input_error, hopf, scratch_file};

fn scratch_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("hopf-curve-{}-{name}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    dir
}

/// The box of each example model (its Hopf curve crosses it).
const EXAMPLES: [(&str, &str, &str); 6] = [
    ("brusselator.toml", "a=0.2:3", "b=0.5:8"),
    ("selkov.toml", "a=0:0.14", "b=0.05:1.2"),
    ("lorenz.toml", "r=1:40", "sigma=1:20"),
    ("rosenzweig-macarthur.toml", "K=0.5:10", "m=0.05:1"),
    ("panel-2mode.toml", "R_T=0:30", "p1=0:300"),
    ("brusselator.ode", "a=0.2:3", "b=0.5:8"),
];

#[test]
fn every_example_model_with_two_parameters_draws_its_curves() {
    for (file, x, y) in EXAMPLES.iter().take(5) {
        let out = scratch_dir(file);
        let path = format!("examples/models/{file}");
        let run = hopf(&[
            "model",
            &path,
            "--curve",
            x,
            "--curve",
            y,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(run.code, 0, "{file}: {}", run.stderr);
        assert!(
            run.stdout.contains("1 Hopf segment(s)"),
            "{file}: {}",
            run.stdout
        );
        let csv = std::fs::read_to_string(out.join("curve.csv")).unwrap();
        assert!(csv.lines().count() > 20, "{file}: {csv}");
        let json: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("points.json")).unwrap())
                .unwrap();
        assert!(json["points"].is_array(), "{file}");
        assert!(std::fs::read_to_string(out.join("curve.svg"))
            .unwrap()
            .starts_with("<svg"));
        std::fs::remove_dir_all(&out).ok();
    }
}

#[test]
fn the_bogdanov_takens_point_is_written_with_its_exact_description() {
    let run = hopf(&[
        "model",
        "tests/data/models/bt-normal-form.toml",
        "--curve",
        "b1=-1:1",
        "--curve",
        "b2=-0.5:0.5",
        "--format",
        "json",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let json: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    let bt = &json["points"][0];
    assert_eq!(bt["type"], "BT");
    assert_eq!(bt["X"], 0.0);
    assert_eq!(bt["exact"]["polynomial"], "b1");
    assert_eq!(json["parameters"]["X"], "b1");
}

#[test]
fn bad_curve_flags_are_refused_in_one_line() {
    let brusselator = "examples/models/brusselator.toml";
    let out = scratch_dir("refused");
    let o = out.to_str().unwrap();
    let cases: [(&[&str], &str); 9] = [
        (&["--curve", "a=0:1"], "--curve is given 1 time(s)"),
        (
            &["--curve", "a=0:1", "--curve", "b=1"],
            "expected NAME=LO:HI",
        ),
        (&["--curve", "a=0:1", "--curve", "b"], "expected NAME=LO:HI"),
        (
            &["--curve", "a=2:1", "--curve", "b=0:1"],
            "LO must be below HI",
        ),
        (&["--curve", "a=x:1", "--curve", "b=0:1"], "finite numbers"),
        (
            &["--curve", "a=0:inf", "--curve", "b=0:1"],
            "finite numbers",
        ),
        (&["--curve", "a=0:1", "--curve", "a=0:2"], "names a twice"),
        (
            &["--curve", "c=0:1", "--curve", "b=0:1"],
            "is not a parameter",
        ),
        (
            &["--curve", "a=0:1", "--curve", "b=0:1", "--format", "latex"],
            "--format latex",
        ),
    ];
    for (args, needle) in cases {
        let mut a = vec!["model", brusselator];
        a.extend(args);
        a.extend(["--out", o]);
        assert_input_error(&hopf(&a), needle);
        assert!(!out.exists(), "{args:?} wrote files");
    }
    let set = hopf(&[
        "model",
        brusselator,
        "--curve",
        "a=0:1",
        "--curve",
        "b=0:1",
        "--set",
        "a",
    ]);
    assert_input_error(&set, "--set");
    let span = hopf(&[
        "model",
        brusselator,
        "--curve",
        "a=-1e308:1e308",
        "--curve",
        "b=0:1",
    ]);
    assert_input_error(&span, "HI - LO must be a finite number");
}

#[test]
fn models_without_a_curve_say_why() {
    let one_state = scratch_file(
        "curve-one-state.toml",
        "[model]\nstates = [\"x\"]\nparameters = [\"a\", \"b\"]\n[equations]\nx = \"a - b*x\"\n\
         [equilibrium]\nx = \"a/b\"\n",
    );
    let run = hopf(&[
        "model",
        one_state.to_str().unwrap(),
        "--curve",
        "a=1:2",
        "--curve",
        "b=1:2",
    ]);
    assert_input_error(&run, "at least 2 states");
    // x' = a y, y' = -a x: Delta_1 = -trace = 0 everywhere, a family of centres.
    let centres = scratch_file(
        "curve-centres.toml",
        "[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\", \"b\"]\n[equations]\n\
         x = \"a*y + b*y^3\"\ny = \"-a*x\"\n[equilibrium]\nx = \"0\"\ny = \"0\"\n",
    );
    let run = hopf(&[
        "model",
        centres.to_str().unwrap(),
        "--curve",
        "a=1:2",
        "--curve",
        "b=1:2",
    ]);
    assert_input_error(&run, "a family of centres");
    let (file, x, y) = EXAMPLES[5];
    let run = hopf(&[
        "model",
        &format!("examples/models/{file}"),
        "--curve",
        x,
        "--curve",
        y,
    ]);
    assert_input_error(&run, "needs an exact equilibrium");
}
