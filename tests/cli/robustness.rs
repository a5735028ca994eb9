//! The robustness suite: closed pipes, full disks, closed streams, absurd thread counts, huge
//! inputs, grids too large, messages that echo what was typed, files that are all or nothing,
//! interrupted and concurrent runs, and damaged or mismatched shards. No timed assertions.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::common::{assert_input_error, assert_shards_merge_to, hopf, scratch_file};

fn binary() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_hopf"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

/// A shell line run from the workspace root, `HOPF` standing for the binary.
fn shell(line: &str) -> std::process::Output {
    Command::new("sh")
        .arg("-c")
        .arg(line)
        .env("HOPF", env!("CARGO_BIN_EXE_hopf"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("sh runs")
}

fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hopf-robust-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Every file name in `dir`, sorted.
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map(|e| {
            e.flatten()
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    names
}

/// No temporary file in `dir` but those named in `planted`.
fn no_temporaries_but(dir: &Path, planted: &[&str]) {
    let names = listing(dir);
    let left: Vec<&String> = names
        .iter()
        .filter(|n| n.ends_with(".tmp") && !planted.contains(&n.as_str()))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

fn no_temporaries(dir: &Path) {
    no_temporaries_but(dir, &[]);
}

#[test]
fn a_closed_pipe_ends_quietly_with_exit_0() {
    let mut child = binary()
        .args(["derive", "--modes", "4"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 10];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // The read end is dropped here: the rest of the output meets a closed pipe.
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_full_disk_is_one_line_and_exit_2() {
    let out = shell("\"$HOPF\" flutter --p2 1 --rt 0 > /dev/full");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        err.trim_end(),
        "error: cannot write standard output: No space left on device"
    );
    // Bad input with stderr on a full disk: still exit 2, no panic.
    let out = shell("\"$HOPF\" flutter --p2 -1 --rt 0 2> /dev/full");
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn a_closed_stdout_is_an_error_not_lost_output() {
    let out = shell("\"$HOPF\" flutter --p2 1 --rt 0 >&-");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("it is closed"));
    // /dev/null is a choice, not an error.
    assert_eq!(
        shell("\"$HOPF\" flutter --p2 1 --rt 0 > /dev/null")
            .status
            .code(),
        Some(0)
    );
}

#[test]
fn absurd_thread_counts_are_clamped_or_refused() {
    let out = binary()
        .args(["derive", "--modes", "3"])
        .env("RAYON_NUM_THREADS", "100000")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.starts_with("note: RAYON_NUM_THREADS = 100000"), "{err}");
    assert!(!err.contains("panicked"));
    let out = binary()
        .args(["derive", "--modes", "2"])
        .env("RAYON_NUM_THREADS", "many")
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
}

#[test]
fn input_files_are_capped() {
    assert_input_error(&hopf(&["hurwitz", "/dev/zero"]), "larger than 16 MiB");
    assert_input_error(
        &hopf(&["flutter", "--config", "/dev/zero"]),
        "larger than 16 MiB",
    );
    let bytes = scratch_file("latin1.txt", "");
    std::fs::write(&bytes, b"x, \xff\n1, 2\n").unwrap();
    assert_input_error(&hopf(&["hurwitz", bytes.to_str().unwrap()]), "not UTF-8");
}

/// 5,000 variables in one entry: the parser reads them all (it was cubic in their number).
#[test]
fn five_thousand_variables_parse() {
    let sum: Vec<String> = (0..5000).map(|i| format!("v{i}")).collect();
    let file = scratch_file("v5000.txt", &sum.join(" + "));
    let run = hopf(&["hurwitz", file.to_str().unwrap(), "--format", "json"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
    assert_eq!(doc["variables"].as_array().unwrap().len(), 5000);
    // a1 = -(v0 + ... + v4999): 5000 terms.
    assert_eq!(
        doc["charpoly"][1].as_str().unwrap().matches('v').count(),
        5000
    );
}

#[test]
fn grids_and_values_are_checked_before_any_work() {
    assert_input_error(
        &hopf(&["flutter", "--p2", "0.1:1:100000", "--rt", "0:30:100000"]),
        "100000 x 100000 = 10000000000 points",
    );
    // Values are echoed as typed, exponents with their sign, long text cut.
    assert_input_error(
        &hopf(&["flutter", "--p2", "1", "--rt", "1e300"]),
        "--rt = 1e300 ",
    );
    assert_input_error(
        &hopf(&["flutter", "--p2", "-1.5e-9", "--rt", "0"]),
        "--p2 = -1.5e-9 ",
    );
    let long = "9".repeat(10_000);
    let run = hopf(&["flutter", "--p2", &long, "--rt", "0", "--modes", "3"]);
    assert_eq!(run.code, 2);
    assert!(run.stderr.len() < 400, "{} bytes", run.stderr.len());
}

#[test]
fn matched_needs_a_config_and_does_not_sweep_the_mach_number() {
    assert_input_error(
        &hopf(&["flutter", "--matched", "--p2", "1", "--rt", "0"]),
        "--matched needs --config",
    );
    let out = scratch_dir("matched");
    assert_input_error(
        &hopf(&[
            "sweep",
            "--config",
            "examples/paper.toml",
            "--param",
            "flow.mach",
            "--from",
            "2",
            "--to",
            "3",
            "--steps",
            "3",
            "--matched",
            "--out",
            out.to_str().unwrap(),
        ]),
        "--param flow.mach with --matched is not allowed",
    );
    assert!(listing(&out).is_empty());
}

#[test]
fn a_range_without_any_flutter_point_exits_1() {
    let run = hopf(&[
        "flutter", "--modes", "3", "--p2", "1:2:2", "--rt", "60:70:2",
    ]);
    assert_eq!(run.code, 1, "{}", run.stdout);
    assert!(run.stdout.is_empty());
    assert!(run.stderr.contains("no flutter point at any of the 4"));
}

#[test]
fn names_that_sympy_cannot_read_back_are_refused() {
    for name in ["if", "None", "lambda", "E", "Q"] {
        let file = scratch_file(&format!("name-{name}.txt"), &format!("{name}, 1\n-1, 0"));
        let run = hopf(&["hurwitz", file.to_str().unwrap(), "--format", "json"]);
        assert_eq!(run.code, 2, "{name}: {}", run.stdout);
        assert!(run.stdout.is_empty());
    }
}

/// A 7-step sweep of the paper's panel in `thermal.delta_t` into `out`.
fn sweep(out: &Path, extra: &[&str]) -> crate::common::Run {
    crate::panel::sweep(
        "examples/paper.toml",
        "thermal.delta_t",
        ("0", "0.3", "7"),
        out,
        extra,
    )
}

#[test]
fn output_files_are_all_or_nothing() {
    // A directory where the SVG should go: nothing is written, no temporary is left.
    let out = scratch_dir("blocked");
    std::fs::create_dir(out.join("sweep.svg")).unwrap();
    assert_input_error(&sweep(&out, &[]), "is a directory");
    assert_eq!(listing(&out), ["sweep.svg"]);
    // A planted symlink with the old temporary name is never written through.
    let out = scratch_dir("symlink");
    let victim = out.join("victim");
    std::fs::write(&victim, "keep me").unwrap();
    std::os::unix::fs::symlink(&victim, out.join(".sweep.csv.tmp")).unwrap();
    assert_eq!(sweep(&out, &[]).code, 0);
    assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep me");
    no_temporaries_but(&out, &[".sweep.csv.tmp"]);
}

#[test]
fn an_interrupted_sweep_leaves_no_temporary_file() {
    let out = scratch_dir("interrupted");
    let mut child = binary()
        .args(crate::panel::sweep_args(
            "examples/paper.toml",
            "thermal.delta_t",
            ("0", "0.3", "1000000"),
            &out,
            &[],
        ))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let _ = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130), "the handler ran");
    no_temporaries(&out);
    assert!(!out.join("sweep.csv").exists());
}

#[test]
fn two_sweeps_into_one_directory_leave_one_consistent_set() {
    let out = scratch_dir("concurrent");
    let spawn = |param: &str, from: &str, to: &str| {
        binary()
            .args(crate::panel::sweep_args(
                "examples/paper.toml",
                param,
                (from, to, "40"),
                &out,
                &[],
            ))
            .stdout(Stdio::null())
            .spawn()
            .unwrap()
    };
    let a = spawn("thermal.delta_t", "0", "0.3");
    let b = spawn("flow.mach", "3", "4");
    assert!(a.wait_with_output().unwrap().status.success());
    assert!(b.wait_with_output().unwrap().status.success());
    let csv = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let svg = std::fs::read_to_string(out.join("sweep.svg")).unwrap();
    let param = csv.lines().next().unwrap().split(',').nth(1).unwrap();
    assert!(
        svg.contains(&format!("Flutter speed against {param}")),
        "CSV and SVG from one run"
    );
    no_temporaries(&out);
}

#[test]
fn damaged_or_mismatched_shards_are_not_merged() {
    let fresh = |name: &str| {
        let out = scratch_dir(name);
        for i in 1..=3 {
            assert_eq!(sweep(&out, &["--shard", &format!("{i}/3")]).code, 0);
        }
        out
    };
    let merge = |out: &Path| hopf(&["sweep", "--merge", "--out", out.to_str().unwrap()]);
    // Intact shards merge.
    let out = fresh("intact");
    assert_eq!(merge(&out).code, 0);
    // A shard cut in the middle of a row.
    let out = fresh("cut");
    let path = out.join("sweep.shard-2-of-3.csv");
    let text = std::fs::read_to_string(&path).unwrap();
    std::fs::write(&path, &text[..text.len() - 5]).unwrap();
    assert_input_error(&merge(&out), "is cut short");
    assert!(!out.join("sweep.csv").exists());
    // An emptied shard: its steps are missing.
    let out = fresh("empty");
    std::fs::write(out.join("sweep.shard-3-of-3.csv"), "").unwrap();
    assert_input_error(&merge(&out), "is missing");
    // A shard of another sweep (other --to).
    let out = fresh("other");
    let other = crate::panel::sweep(
        "examples/paper.toml",
        "thermal.delta_t",
        ("0", "0.4", "7"),
        &out,
        &["--shard", "2/3"],
    );
    assert_eq!(other.code, 0);
    assert_input_error(&merge(&out), "its --to differs");
    // A shard without its record.
    let out = fresh("record");
    std::fs::remove_file(out.join("sweep.shard-1-of-3.json")).unwrap();
    assert_input_error(&merge(&out), "record of what produced it");
}

/// Every method finds the buckled 2-mode panel's flutter point at R_T = 27 (the stable window
/// 108.2 < p1 < 124.09 was skipped by eigen-Brent's doubling bracket), and agrees with Hurwitz.
#[test]
fn every_method_finds_the_window_of_a_buckled_panel() {
    let p1 = |method: &str| -> f64 {
        let run = hopf(&[
            "flutter", "--p2", "0.5", "--rt", "27", "--method", method, "--format", "json",
        ]);
        assert_eq!(run.code, 0, "{method}: {}", run.stderr);
        let doc: serde_json::Value = serde_json::from_str(&run.stdout).unwrap();
        doc["p1_cr"].as_f64().unwrap()
    };
    let reference = p1("hurwitz");
    for method in ["closed-form", "eigen", "eigen-brent", "bialternate"] {
        let x = p1(method);
        assert!(
            (x / reference - 1.0).abs() < 1e-8,
            "{method}: {x} vs {reference}"
        );
    }
}

#[test]
fn inputs_no_method_can_resolve_are_refused_with_the_bound() {
    assert_input_error(
        &hopf(&["flutter", "--p2", "1e-50", "--rt", "0", "--method", "eigen"]),
        "p2 must be at least 1e-6",
    );
    // The largest f64 below 17 pi^2/5: a3 rounds to 0 there (a grid through it is refused; a
    // single point there gets the buckled branch).
    assert_input_error(
        &hopf(&["flutter", "--p2", "1", "--rt", "0:33.556654963703814:2"]),
        "17 pi^2/5 (1 - 1e-9)",
    );
    assert_input_error(
        &hopf(&["derive", "--modes", "7", "--algorithm", "bareiss"]),
        "offered up to 6 modes",
    );
}

/// A square matrix of distinct variables `a<r>_<c>`.
fn generic_matrix(n: usize) -> String {
    (0..n)
        .map(|r| {
            (0..n)
                .map(|c| format!("a{r}_{c}"))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn symbolic_work_past_the_term_budget_is_refused_before_it_starts() {
    // 5x5 of 25 variables: Delta_4 would need gigabytes (it aborted on allocation before).
    let five = scratch_file("generic5.txt", &generic_matrix(5));
    assert_input_error(
        &hopf(&["hurwitz", five.to_str().unwrap()]),
        "Delta_4 may have up to",
    );
    // With the budget raised past it, under a 4 GB address-space limit: refused by its memory
    // estimate before any expansion, one line and exit 2, not aborted by a failed allocation.
    let out = shell(&format!(
        "ulimit -v 4000000; \"$HOPF\" hurwitz {} --max-terms 1000000000000",
        five.display()
    ));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("GB of memory available"), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    // The generic 4x4 is within the default budget and is derived.
    let four = scratch_file("generic4.txt", &generic_matrix(4));
    assert_eq!(hopf(&["hurwitz", four.to_str().unwrap()]).code, 0);
    // The budget is the user's: a small one refuses even the paper's matrix.
    assert_input_error(
        &hopf(&["hurwitz", "examples/panel-2mode.txt", "--max-terms", "5"]),
        "raise --max-terms",
    );
    // Large matrices: refused by size.
    let rows: Vec<String> = (0..100)
        .map(|r| vec![(r % 7).to_string(); 100].join(", "))
        .collect();
    let big = scratch_file("big100.txt", &rows.join("\n"));
    assert_input_error(
        &hopf(&["hurwitz", big.to_str().unwrap()]),
        "larger than the 40x40",
    );
}

/// Powers fall under a work estimate: computed quickly, or refused with the estimate.
#[test]
fn large_powers_are_computed_or_refused_with_an_estimate() {
    let small = scratch_file("pow2000.txt", "(1+x)^2000");
    let run = hopf(&["hurwitz", small.to_str().unwrap(), "--format", "json"]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    for (name, text) in [
        ("pow10000.txt", "(1+x)^10000"),
        ("powhalf.txt", "(x+1/2)^3000"),
    ] {
        let file = scratch_file(name, text);
        assert_input_error(
            &hopf(&["hurwitz", file.to_str().unwrap()]),
            "word operations",
        );
    }
}

/// The paper's configuration with `key = value` on the key's line.
fn paper_config_with(name: &str, key: &str, value: &str) -> PathBuf {
    let text = std::fs::read_to_string("examples/paper.toml").unwrap();
    let changed: Vec<String> = text
        .lines()
        .map(|l| {
            if l.trim_start().starts_with(&format!("{key} =")) {
                format!("{key} = {value}")
            } else {
                l.to_string()
            }
        })
        .collect();
    scratch_file(name, &changed.join("\n"))
}

#[test]
fn configuration_messages_echo_values_as_typed_and_blame_the_right_key() {
    let config = |name: &str, key: &str, value: &str| {
        let file = paper_config_with(name, key, value);
        hopf(&["flutter", "--config", file.to_str().unwrap()])
    };
    assert_input_error(
        &config("tiny-mach.toml", "mach", "1.5e-999999"),
        "flow.mach = 1.5e-999999 is not allowed",
    );
    // A derived value out of range is blamed on the key that causes it.
    assert_input_error(
        &config("thin.toml", "thickness", "1e-308"),
        "geometry.thickness = 1e-308 is not allowed",
    );
    // A 10 MB value is not echoed whole.
    let run = config(
        "huge.toml",
        "mach",
        &format!("\"{}\"", "x".repeat(10_000_000)),
    );
    assert_eq!(run.code, 2);
    assert!(run.stderr.len() < 400, "{} bytes", run.stderr.len());
}

/// Every `--out` writer, with a small job into `dir` (the commands of the robustness issue).
fn out_commands(dir: &str) -> Vec<Vec<String>> {
    let words = |line: &str| -> Vec<String> {
        line.split_whitespace()
            .map(|w| w.replace("DIR", dir))
            .collect()
    };
    [
        "sweep --config examples/paper.toml --param thermal.delta_t --from 0 --to 300 --steps 3 --out DIR",
        "regions --modes 2 --p2 0.1 --p1 0:250:2 --rt 0:15:2 --out DIR",
        "lco --modes 2 --p2 0.1 --rt 0 --p1 0 --out DIR",
        "converge --max-modes 2 --out DIR",
        "model examples/models/selkov.toml --map a=0:0.14:3 --map b=0.05:1.2:3 --out DIR",
    ]
    .iter()
    .map(|l| words(l))
    .collect()
}

#[test]
fn a_lock_file_planted_as_a_link_is_refused_and_its_target_untouched() {
    for (k, command) in out_commands("OUT").iter().enumerate() {
        let base = scratch_dir(&format!("lock-link-{k}"));
        let (out, victim) = (base.join("out"), base.join("victim"));
        std::fs::create_dir(&out).unwrap();
        std::fs::write(&victim, "keep me").unwrap();
        std::os::unix::fs::symlink("../victim", out.join(".hopf.lock")).unwrap();
        let args: Vec<String> = command
            .iter()
            .map(|w| w.replace("OUT", out.to_str().unwrap()))
            .collect();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let run = hopf(&args);
        assert_input_error(&run, "is a symbolic link");
        assert_eq!(
            std::fs::read_to_string(&victim).unwrap(),
            "keep me",
            "{args:?}"
        );
        assert_eq!(listing(&out), [".hopf.lock"], "{args:?}: nothing written");
        // A dangling link creates nothing outside the directory either.
        std::fs::remove_file(&victim).unwrap();
        assert_input_error(&hopf(&args), "is a symbolic link");
        assert!(!victim.exists(), "{args:?}");
        std::fs::remove_dir_all(&base).ok();
    }
}

#[test]
fn standard_output_on_dev_null_opened_read_write_is_not_closed() {
    // As Python's subprocess.DEVNULL and many harnesses open it.
    let out = shell("\"$HOPF\" flutter --p2 1 --rt 0 1<>/dev/null");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = binary()
        .args(["flutter", "--p2", "1", "--rt", "0"])
        .stdout(Stdio::null())
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
}

/// Shards named outside `1..=N`, or extra to the job, are refused by name, never a panic.
#[test]
fn shard_files_outside_one_to_n_are_refused_by_name() {
    let jobs: [(&str, &str, Vec<&str>); 2] = [
        (
            "sweep",
            "sweep",
            vec![
                "sweep",
                "--config",
                "examples/paper.toml",
                "--param",
                "thermal.delta_t",
                "--from",
                "0",
                "--to",
                "300",
                "--steps",
                "3",
            ],
        ),
        (
            "regions",
            "regions",
            vec![
                "regions", "--modes", "2", "--p2", "0.1", "--p1", "0:250:2", "--rt", "0:15:2",
            ],
        ),
    ];
    for (command, prefix, args) in jobs {
        for planted in ["1-of-0", "4-of-3", "0-of-3"] {
            let out = scratch_dir(&format!("names-{command}-{planted}"));
            for i in 1..=3 {
                let mut a = args.clone();
                let shard = format!("{i}/3");
                a.extend(["--out", out.to_str().unwrap(), "--shard", &shard]);
                assert_eq!(hopf(&a).code, 0, "{a:?}");
            }
            let name = format!("{prefix}.shard-{planted}.csv");
            std::fs::copy(
                out.join(format!("{prefix}.shard-1-of-3.csv")),
                out.join(&name),
            )
            .unwrap();
            std::fs::copy(
                out.join(format!("{prefix}.shard-1-of-3.json")),
                out.join(name.replace(".csv", ".json")),
            )
            .unwrap();
            let run = hopf(&[command, "--merge", "--out", out.to_str().unwrap()]);
            assert_input_error(&run, &name);
            assert!(run.stderr.contains("not a shard file"), "{}", run.stderr);
            assert!(!out.join(format!("{prefix}.csv")).exists());
            std::fs::remove_dir_all(&out).ok();
        }
    }
}

/// R_T values so close that their printed forms repeat: the merge places rows by index.
#[test]
fn a_chart_whose_printed_coordinates_repeat_merges() {
    let base = scratch_dir("narrow-chart");
    let args = [
        "regions",
        "--modes",
        "2",
        "--p2",
        "0.1",
        "--p1",
        "0:10:2",
        "--rt",
        "1:1.0000000000000004:6",
    ];
    let (whole, shards) = (base.join("whole"), base.join("shards"));
    let mut a = args.to_vec();
    a.extend(["--out", whole.to_str().unwrap()]);
    assert_eq!(hopf(&a).code, 0);
    let csv = std::fs::read_to_string(whole.join("regions.csv")).unwrap();
    let printed: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    assert!(
        printed.windows(3).any(|w| w[0] == w[2]),
        "coordinates repeat: {printed:?}"
    );
    assert_shards_merge_to(&args, &["regions"], &shards, 2, ("regions.csv", &csv));
    std::fs::remove_dir_all(&base).ok();
}

#[test]
fn every_value_of_a_chart_range_is_checked() {
    let out = scratch_dir("chart-range");
    let o = out.join("o");
    let chart = |p1: &str| {
        hopf(&[
            "regions",
            "--modes",
            "2",
            "--p2",
            "0.1",
            "--p1",
            p1,
            "--rt",
            "0:1:2",
            "--out",
            o.to_str().unwrap(),
        ])
    };
    assert_input_error(&chart("10:-10:3"), "must not be negative");
    assert_input_error(&chart("0:1e308:2"), "p1 must be at most 1e7");
    assert!(!o.exists());
}

/// A model named with control, bidirectional and XML-special characters: every SVG stays
/// well-formed XML (checked by Python's parser) and shows the name without the controls.
#[test]
fn svg_text_is_escaped_and_stripped_of_control_characters() {
    let text = std::fs::read_to_string("examples/models/selkov.toml").unwrap();
    let line = text.lines().find(|l| l.starts_with("name")).unwrap();
    let model = scratch_file(
        "hostile-name.toml",
        &text.replace(line, r#"name = "Sel\u0001kov <&> \u202Eevil\r""#),
    );
    let out = scratch_dir("svg-text");
    let run = hopf(&[
        "model",
        model.to_str().unwrap(),
        "--map",
        "a=0:0.14:3",
        "--map",
        "b=0.05:1.2:3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let svg = out.join("map.svg");
    let parsed = Command::new("python3")
        .args([
            "-c",
            "import sys, xml.dom.minidom; xml.dom.minidom.parse(sys.argv[1])",
        ])
        .arg(&svg)
        .output()
        .expect("python3 runs");
    assert!(
        parsed.status.success(),
        "{}",
        String::from_utf8_lossy(&parsed.stderr)
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("Selkov &lt;&amp;&gt; evil"),
        "the name shown, escaped"
    );
    assert!(!text.contains('\u{202e}') && !text.contains('\u{1}'));
}

/// Input names that clash with a target language or with the generated code's own names.
const ADVERSARIAL_NAMES: [&str; 12] = [
    "t0", "fn", "INFINITY", "math", "end", "int", "t1", "M_PI", "match", "_sqrt", "double", "x_",
];

/// A model name that, printed raw into a header comment, would end it and inject code (a
/// carriage return, a right-to-left override, and Python's encoding declaration to UTF-7, in
/// which `+AAo-` is a line break).
const ADVERSARIAL_MODEL_NAME: &str = "evil\\rimport sys; sys.exit(3)\\r#error injected\\u202E \
     -*- coding: utf-7 -*- +AAo-raise SystemExit(4)";

/// `text` with every identifier found in `renames` replaced by its new name (number tokens such
/// as `1e-3` left whole).
fn renamed_identifiers(text: &str, renames: &[(String, String)]) -> String {
    let mut out = String::new();
    let mut chars = text.char_indices().peekable();
    while let Some((start, c)) = chars.next() {
        if c.is_ascii_alphanumeric() || c == '_' {
            let mut end = start + c.len_utf8();
            while let Some(&(k, d)) = chars.peek() {
                if !(d.is_ascii_alphanumeric() || d == '_') {
                    break;
                }
                end = k + d.len_utf8();
                chars.next();
            }
            let token = &text[start..end];
            match renames.iter().find(|(old, _)| old == token) {
                Some((_, new)) if !c.is_ascii_digit() => out += new,
                _ => out += token,
            }
        } else {
            out.push(c);
        }
    }
    out
}

/// The model of `text` with its inputs renamed to [`ADVERSARIAL_NAMES`] and its name
/// [`ADVERSARIAL_MODEL_NAME`], written to a file whose name holds a carriage return.
fn adversarial_model(dir: &Path, stem: &str, text: &str) -> (PathBuf, hopf_model::Model) {
    let model = hopf_model::Model::from_toml(text).unwrap();
    let formulas = hopf_model::model_formulas(&model, hopf_model::Formulas::All).unwrap();
    let renames: Vec<(String, String)> = formulas
        .inputs
        .iter()
        .zip(ADVERSARIAL_NAMES)
        .map(|(old, new)| (old.clone(), new.to_string()))
        .collect();
    let text: Vec<String> = renamed_identifiers(text, &renames)
        .lines()
        .map(|l| {
            if l.trim_start().starts_with("name =") {
                format!("name = \"{ADVERSARIAL_MODEL_NAME}\"")
            } else {
                l.to_string()
            }
        })
        .collect();
    let text = text.join("\n");
    let path = dir.join(format!("{stem}\rimport sys; sys.exit(5)\r.toml"));
    std::fs::write(&path, &text).unwrap();
    (path, hopf_model::Model::from_toml(&text).unwrap())
}

/// Runs `tool` and returns its standard output, which must be a success.
fn output_of(tool: &mut Command) -> String {
    let out = tool.output().expect("the tool runs");
    assert!(
        out.status.success(),
        "{tool:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Compiles or runs `code` in `lang`, calling each of `functions` at each of `points`; one line
/// of values per point.
fn run_generated(
    dir: &Path,
    lang: &str,
    code: &str,
    functions: &[String],
    points: &[Vec<f64>],
) -> String {
    let args = |p: &[f64], wrap: &dyn Fn(f64) -> String| {
        p.iter().map(|&v| wrap(v)).collect::<Vec<_>>().join(", ")
    };
    let calls = |p: &[f64], wrap: &dyn Fn(f64) -> String, prefix: &str| -> Vec<String> {
        functions
            .iter()
            .map(|f| format!("{prefix}{f}({})", args(p, wrap)))
            .collect()
    };
    match lang {
        "rust" => {
            let body: String = points
                .iter()
                .map(|p| {
                    format!(
                        "    println!(\"{}\", {});\n",
                        vec!["{:e}"; functions.len()].join(" "),
                        calls(p, &|v| format!("{v:?}"), "").join(", ")
                    )
                })
                .collect();
            let src = dir.join("model.rs");
            std::fs::write(&src, format!("{code}\nfn main() {{\n{body}}}\n")).unwrap();
            let bin = dir.join("model-rs");
            output_of(
                Command::new("rustc")
                    .args(["--edition", "2021", "-o"])
                    .arg(&bin)
                    .arg(&src),
            );
            output_of(&mut Command::new(&bin))
        }
        "c" => {
            let body: String = points
                .iter()
                .map(|p| {
                    let prints: String = calls(p, &|v| format!("{v:?}"), "")
                        .iter()
                        .map(|c| format!("    printf(\"%.17g \", {c});\n"))
                        .collect();
                    format!("{prints}    printf(\"\\n\");\n")
                })
                .collect();
            let src = dir.join("model.c");
            std::fs::write(
                &src,
                format!("{code}\n#include <stdio.h>\nint main(void) {{\n{body}    return 0;\n}}\n"),
            )
            .unwrap();
            let bin = dir.join("model-c");
            output_of(
                Command::new("cc")
                    .args(["-std=c99", "-ffp-contract=off", "-o"])
                    .arg(&bin)
                    .arg(&src)
                    .arg("-lm"),
            );
            output_of(&mut Command::new(&bin))
        }
        "python" => {
            std::fs::write(dir.join("generated_model.py"), code).unwrap();
            let lines: String = points
                .iter()
                .map(|p| {
                    format!(
                        "print(' '.join(repr(float(v)) for v in [{}]))\n",
                        calls(p, &|v| format!("{v:?}"), "generated_model.").join(", ")
                    )
                })
                .collect();
            let script = format!(
                "import sys\nsys.path.insert(0, {:?})\nimport generated_model\n{lines}",
                dir.to_str().unwrap()
            );
            output_of(Command::new("python3").arg("-c").arg(script))
        }
        "julia" => {
            std::fs::write(dir.join("model.jl"), code).unwrap();
            let lines: String = points
                .iter()
                .map(|p| {
                    format!(
                        "println(join(string.([{}]), \" \"))\n",
                        calls(p, &|v| format!("{v:?}"), "").join(", ")
                    )
                })
                .collect();
            let script = format!(
                "include({:?})\n{lines}",
                dir.join("model.jl").to_str().unwrap()
            );
            output_of(Command::new("julia").arg("-e").arg(script))
        }
        other => panic!("no harness for {other}"),
    }
}

/// The values printed, one row per line (`nan` in any spelling is NaN).
fn printed_values(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .map(|l| {
            l.split_whitespace()
                .map(|x| {
                    if x.to_ascii_lowercase().contains("nan") {
                        f64::NAN
                    } else {
                        x.parse::<f64>().unwrap_or_else(|_| panic!("{x:?}"))
                    }
                })
                .collect()
        })
        .collect()
}

/// The languages generated code is checked in: Rust, C and Python, and Julia where installed.
fn target_languages() -> Vec<&'static str> {
    let mut languages = vec!["rust", "c", "python"];
    if Command::new("julia").arg("--version").output().is_ok() {
        languages.push("julia");
    }
    languages
}

/// Every example model, with inputs named as keywords, reserved names and temporaries of every
/// target language, a model and file name that try to end the header comment, and one model
/// with a constant beyond f64: the generated code compiles or runs and agrees with the
/// in-process evaluator.
#[test]
fn generated_code_with_adversarial_names_compiles_and_agrees_in_every_language() {
    let base = scratch_dir("codegen-adversarial");
    let mut models: Vec<(String, String)> = std::fs::read_dir("examples/models")
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| {
            let stem = p.file_stem().unwrap().to_string_lossy().into_owned();
            (stem, std::fs::read_to_string(&p).unwrap())
        })
        .collect();
    models.sort();
    assert!(models.len() >= 5, "{models:?}");
    // 10^400 is beyond f64: written as the language's infinity.
    models.push((
        "beyond-f64".into(),
        "[model]\nname = \"beyond\"\nstates = [\"x\", \"y\"]\nparameters = [\"a\", \"b\"]\n\
         [equations]\nx = \"-(10^400)*x + b*y\"\ny = \"-x - a*y\"\n\
         [equilibrium]\nx = \"0\"\ny = \"0\"\n"
            .into(),
    ));
    for (stem, text) in &models {
        let dir = base.join(stem);
        std::fs::create_dir_all(&dir).unwrap();
        let (path, model) = adversarial_model(&dir, stem, text);
        let formulas = hopf_model::model_formulas(&model, hopf_model::Formulas::All).unwrap();
        let functions: Vec<String> = formulas.outputs.iter().map(|o| o.name.clone()).collect();
        let points: Vec<Vec<f64>> = (0..2)
            .map(|k| {
                (0..formulas.inputs.len())
                    .map(|i| 0.75 + 0.5 * k as f64 + 0.125 * i as f64)
                    .collect()
            })
            .collect();
        let mut evaluator = hopf_eval::compile::Evaluator::new(&formulas.tape);
        let expected: Vec<Vec<f64>> = points
            .iter()
            .map(|p| {
                let mut out = vec![0.0; functions.len()];
                evaluator.evaluate(p, &mut out);
                out
            })
            .collect();
        for lang in target_languages() {
            let run = hopf(&[
                "codegen",
                "--model",
                path.to_str().unwrap(),
                "--lang",
                lang,
                "--what",
                "all",
            ]);
            assert_eq!(run.code, 0, "{stem} {lang}: {}", run.stderr);
            assert!(!run.stdout.contains('\r'), "{stem} {lang}");
            assert!(!run.stdout.contains('\u{202E}'), "{stem} {lang}");
            let got = printed_values(&run_generated(&dir, lang, &run.stdout, &functions, &points));
            assert_eq!(got.len(), expected.len(), "{stem} {lang}");
            for (g, w) in got.iter().zip(&expected) {
                assert_eq!(g.len(), w.len(), "{stem} {lang}");
                for ((gv, wv), f) in g.iter().zip(w).zip(&functions) {
                    let same = (gv.is_nan() && wv.is_nan())
                        || gv == wv
                        || (gv - wv).abs() <= 1e-12 * wv.abs().max(1e-300);
                    assert!(same, "{stem} {lang} {f}: generated {gv}, in-process {wv}");
                }
            }
        }
    }
    // The panel's code in every language (its names are fixed) compiles or runs as well.
    for lang in target_languages() {
        let run = hopf(&["codegen", "--lang", lang, "--modes", "2", "--what", "all"]);
        assert_eq!(run.code, 0, "{}", run.stderr);
        let dir = base.join(format!("panel-{lang}"));
        std::fs::create_dir_all(&dir).unwrap();
        let outputs =
            hopf_panel::formulas::panel_formulas(2, hopf_panel::formulas::Formulas::All).unwrap();
        let functions: Vec<String> = outputs.iter().map(|o| o.name.clone()).collect();
        let mut evaluator = hopf_eval::compile::Evaluator::new(
            &hopf_panel::formulas::compile_panel(&outputs).unwrap(),
        );
        let point = vec![300.0, 0.5, 7.0];
        let mut want = vec![0.0; functions.len()];
        evaluator.evaluate(&point, &mut want);
        let got = printed_values(&run_generated(
            &dir,
            lang,
            &run.stdout,
            &functions,
            &[point],
        ));
        for ((gv, wv), f) in got[0].iter().zip(&want).zip(&functions) {
            assert!(
                (gv - wv).abs() <= 1e-12 * wv.abs().max(1e-300),
                "panel {lang} {f}: generated {gv}, in-process {wv}"
            );
        }
    }
    std::fs::remove_dir_all(&base).ok();
}

/// `hopf model FILE` with `args`, as a run.
fn model_run(file: &Path, args: &[&str]) -> crate::common::Run {
    let mut a = vec!["model", file.to_str().unwrap()];
    a.extend(args);
    hopf(&a)
}

/// A 2-state model whose Jacobian at the equilibrium has the denominator `denominator` in `b`.
fn model_with_denominator(name: &str, denominator: &str) -> PathBuf {
    scratch_file(
        name,
        &format!(
            "[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\", \"b\"]\n[equations]\n\
             x = \"a - x/({denominator}) + y - y\"\ny = \"x - y\"\n\
             [equilibrium]\nx = \"a*({denominator})\"\ny = \"a*({denominator})\"\n\
             [values]\na = 1\nb = 3\n"
        ),
    )
}

#[test]
fn map_shard_files_outside_one_to_n_are_refused_by_name() {
    for planted in ["1-of-0", "4-of-3", "0-of-3"] {
        let out = scratch_dir(&format!("map-names-{planted}"));
        let o = out.to_str().unwrap();
        for i in 1..=3 {
            let shard = format!("{i}/3");
            let run = hopf(&[
                "model",
                "examples/models/selkov.toml",
                "--map",
                "a=0:0.14:3",
                "--map",
                "b=0.05:1.2:3",
                "--out",
                o,
                "--shard",
                &shard,
            ]);
            assert_eq!(run.code, 0, "{}", run.stderr);
        }
        let name = format!("map.shard-{planted}.csv");
        std::fs::copy(out.join("map.shard-1-of-3.csv"), out.join(&name)).unwrap();
        std::fs::copy(
            out.join("map.shard-1-of-3.json"),
            out.join(name.replace(".csv", ".json")),
        )
        .unwrap();
        let run = hopf(&[
            "model",
            "examples/models/selkov.toml",
            "--merge",
            "--out",
            o,
        ]);
        assert_input_error(&run, &name);
        assert!(run.stderr.contains("not a shard file"), "{}", run.stderr);
        assert!(!out.join("map.csv").exists());
        std::fs::remove_dir_all(&out).ok();
    }
}

#[test]
fn map_shards_made_from_a_model_file_edited_between_shards_are_refused() {
    let base = scratch_dir("map-edited");
    let (model, out) = (base.join("selkov.toml"), base.join("out"));
    let text = std::fs::read_to_string("examples/models/selkov.toml").unwrap();
    let axes = ["--map", "a=0:0.14:3", "--map", "b=0.05:1.2:3"];
    for i in 1..=2 {
        // The second shard sees another model under the same name.
        let edited = if i == 1 {
            text.clone()
        } else {
            text.replace("x = \"-x + a*y + x^2*y\"", "x = \"2*(-x + a*y + x^2*y)\"")
        };
        assert_ne!(i == 2, edited == text);
        std::fs::write(&model, &edited).unwrap();
        let shard = format!("{i}/2");
        let mut args = axes.to_vec();
        args.extend(["--out", out.to_str().unwrap(), "--shard", &shard]);
        let run = model_run(&model, &args);
        assert_eq!(run.code, 0, "{}", run.stderr);
    }
    let run = model_run(&model, &["--merge", "--out", out.to_str().unwrap()]);
    assert_input_error(&run, "differs");
    assert!(!out.join("map.csv").exists());
    std::fs::remove_dir_all(&base).ok();
}

/// Values of `a` so close that their printed forms repeat: the map's merge places rows by index.
#[test]
fn a_map_whose_printed_coordinates_repeat_merges() {
    let base = scratch_dir("narrow-map");
    let (whole, shards) = (base.join("whole"), base.join("shards"));
    let model = Path::new("examples/models/selkov.toml");
    let axes = [
        "--map",
        "b=0.05:1.2:4",
        "--map",
        "a=1:1.0000000000000004:50",
    ];
    let mut args = axes.to_vec();
    args.extend(["--out", whole.to_str().unwrap()]);
    assert_eq!(model_run(model, &args).code, 0);
    let csv = std::fs::read_to_string(whole.join("map.csv")).unwrap();
    let printed: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap())
        .collect();
    assert!(
        printed.windows(5).any(|w| w[0] == w[4]),
        "coordinates repeat: {printed:?}"
    );
    let file = model.to_str().unwrap();
    let job: Vec<&str> = ["model", file].into_iter().chain(axes).collect();
    assert_shards_merge_to(&job, &["model", file], &shards, 2, ("map.csv", &csv));
    std::fs::remove_dir_all(&base).ok();
}

/// `D = b` over `b = -1, 1`: no grid point has `D = 0`, each shard sees one sign, yet `D`
/// vanishes at `b = 0`; every shard refuses the map as the whole map is refused.
#[test]
fn a_map_over_which_the_denominator_vanishes_is_refused_in_every_shard() {
    let model = model_with_denominator("d-b.toml", "b");
    let out = scratch_dir("map-d-b");
    let o = out.join("o");
    let axes = [
        "--map",
        "a=0:1:3",
        "--map",
        "b=-1:1:2",
        "--out",
        o.to_str().unwrap(),
    ];
    assert_input_error(&model_run(&model, &axes), "vanishes");
    for i in 1..=2 {
        let shard = format!("{i}/2");
        let mut args = axes.to_vec();
        args.extend(["--shard", &shard]);
        assert_input_error(&model_run(&model, &args), "vanishes");
    }
    assert!(!o.exists() || listing(&o).iter().all(|n| !n.starts_with("map")));
    // Roots between grid points, where D keeps its sign at every point: found exactly.
    for (name, d, axis) in [
        ("d-double.toml", "(b - 1)^2", "b=0:2:4"),
        ("d-two.toml", "(b - 1/3)*(b - 2/5)", "b=0:1:2"),
    ] {
        let model = model_with_denominator(name, d);
        let run = model_run(
            &model,
            &[
                "--map",
                "a=0:1:3",
                "--map",
                axis,
                "--out",
                o.to_str().unwrap(),
            ],
        );
        assert_input_error(&run, "vanishes");
    }
    // D = b^2 + 1 never vanishes: the map is written.
    let model = model_with_denominator("d-none.toml", "b^2 + 1");
    let run = model_run(
        &model,
        &[
            "--map",
            "a=0:1:3",
            "--map",
            "b=-1:1:2",
            "--out",
            o.to_str().unwrap(),
        ],
    );
    assert_eq!(run.code, 0, "{}", run.stderr);
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn map_axes_whose_span_or_points_are_not_finite_are_refused() {
    let out = scratch_dir("map-infinite");
    let o = out.join("o");
    let run = hopf(&[
        "model",
        "examples/models/selkov.toml",
        "--map",
        "a=-1e308:1e308:5",
        "--map",
        "b=0.05:1.2:3",
        "--out",
        o.to_str().unwrap(),
    ]);
    assert_input_error(&run, "HI - LO must be a finite number");
    assert!(!o.exists());
}

#[test]
fn a_map_of_a_one_state_model_says_it_needs_two_states() {
    let model = scratch_file(
        "one-state.toml",
        "[model]\nstates = [\"x\"]\nparameters = [\"a\", \"b\"]\n[equations]\nx = \"a - b*x\"\n\
         [equilibrium]\nx = \"a/b\"\n[values]\na = 1\nb = 2\n",
    );
    let out = scratch_dir("map-one-state");
    let o = out.join("o");
    let run = model_run(
        &model,
        &[
            "--map",
            "a=0:1:3",
            "--map",
            "b=1:2:3",
            "--out",
            o.to_str().unwrap(),
        ],
    );
    assert_input_error(&run, "needs a model of at least 2 states");
    assert!(!o.exists());
}

#[test]
fn models_with_more_states_than_the_analysis_takes_are_refused_at_once() {
    for n in [41, 200, 10_000] {
        let states: Vec<String> = (0..n).map(|k| format!("\"x{k}\"")).collect();
        let equations: String = (0..n).map(|k| format!("x{k} = \"-x{k}\"\n")).collect();
        let equilibrium: String = (0..n).map(|k| format!("x{k} = \"0\"\n")).collect();
        let model = scratch_file(
            &format!("states-{n}.toml"),
            &format!(
                "[model]\nstates = [{}]\nparameters = [\"a\"]\n[equations]\n{equations}\
                 [equilibrium]\n{equilibrium}",
                states.join(", ")
            ),
        );
        assert_input_error(
            &model_run(&model, &[]),
            &format!("declares {n} states, more than the 40"),
        );
    }
}

#[test]
fn a_large_remainder_of_a_wrong_equilibrium_is_cut_to_80_characters() {
    let sum: Vec<String> = (0..2000).map(|k| format!("{k}*a^{}", k % 7)).collect();
    let model = scratch_file(
        "not-equilibrium.toml",
        &format!(
            "[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\"]\n[equations]\n\
             x = \"-x + {}\"\ny = \"-y\"\n[equilibrium]\nx = \"0\"\ny = \"0\"\n",
            sum.join(" + ")
        ),
    );
    let run = model_run(&model, &[]);
    assert_input_error(&run, "the equilibrium is not one");
    assert!(run.stderr.contains("..."), "{}", run.stderr);
    assert!(run.stderr.len() < 400, "{} bytes", run.stderr.len());
}

#[test]
fn lco_values_beyond_the_model_s_range_are_refused_at_once() {
    let out = scratch_dir("lco-bounds");
    let o = out.join("o");
    let run = hopf(&[
        "lco",
        "--modes",
        "2",
        "--p2",
        "0.1",
        "--rt",
        "0",
        "--p1",
        "7e307",
        "--out",
        o.to_str().unwrap(),
    ]);
    // Refused before any integration.
    assert_input_error(&run, "p1 must be at most 1e7");
    assert!(!o.exists());
    for (flag, value, words) in [
        ("--p2", "1e300", "p2 must be at most 1e7"),
        ("--rt", "-1e300", "R_T must be at most 1e7 in magnitude"),
    ] {
        let mut args = vec![
            "lco", "--modes", "2", "--p2", "0.1", "--rt", "0", "--p1", "100",
        ];
        let k = args.iter().position(|a| *a == flag).unwrap();
        args[k + 1] = value;
        assert_input_error(&hopf(&args), words);
    }
    let run = hopf(&[
        "regions",
        "--modes",
        "2",
        "--p2",
        "1e300",
        "--p1",
        "0:10:2",
        "--rt",
        "0:1:2",
        "--out",
        o.to_str().unwrap(),
    ]);
    assert_input_error(&run, "p2 must be at most 1e7");
    assert!(!o.exists());
}

/// `Integer` is called by SymPy's parser on every number: a parameter of that name could not
/// be read back from the JSON; it is refused by the list taken from SymPy's namespace.
#[test]
fn a_parameter_named_as_a_sympy_parser_function_is_refused() {
    let model = scratch_file(
        "integer.toml",
        "[model]\nstates = [\"x\", \"y\"]\nparameters = [\"Integer\"]\n[equations]\n\
         x = \"-Integer*x + y\"\ny = \"-x - y\"\n[equilibrium]\nx = \"0\"\ny = \"0\"\n",
    );
    assert_input_error(&model_run(&model, &["--format", "json"]), "Integer");
    let matrix = scratch_file("integer.txt", "Integer, 1\n-1, 0");
    assert_input_error(
        &hopf(&["hurwitz", matrix.to_str().unwrap(), "--format", "json"]),
        "Integer",
    );
}

/// Parameters near 1e300: the coefficients overflow f64, so the points are `overflow`, not a
/// class read from signs of infinities (every point was `fold`).
#[test]
fn map_points_whose_quantities_overflow_are_marked_overflow() {
    let out = scratch_dir("map-overflow");
    let run = hopf(&[
        "model",
        "examples/models/brusselator.toml",
        "--map",
        "a=1e300:2e300:3",
        "--map",
        "b=1e300:2e300:3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let csv = std::fs::read_to_string(out.join("map.csv")).unwrap();
    let statuses: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(3).unwrap())
        .collect();
    assert_eq!(statuses, ["overflow"; 9], "{csv}");
    // Ordinary values are classified as before.
    let run = hopf(&[
        "model",
        "examples/models/brusselator.toml",
        "--map",
        "a=0.5:2:3",
        "--map",
        "b=1:3:3",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    let csv = std::fs::read_to_string(out.join("map.csv")).unwrap();
    assert!(!csv.contains("overflow"), "{csv}");
    std::fs::remove_dir_all(&out).ok();
}

/// A model whose `x` equation is `-x + y*(rest)`, with the equilibrium at the origin.
fn model_with_product(name: &str, rest: &str) -> PathBuf {
    scratch_file(
        name,
        &format!(
            "[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\", \"b\", \"c\", \"d\"]\n\
             [equations]\nx = \"-x + y*({rest})\"\ny = \"-y\"\n\
             [equilibrium]\nx = \"0\"\ny = \"0\"\n"
        ),
    )
}

/// Products of powers, and products of very many factors, fall under the work estimate of
/// powers: refused with the estimate before the work (the dense buffer asked 7.8 GB; 20,000
/// factors ran for minutes).
#[test]
fn products_of_powers_and_of_many_factors_are_refused_with_an_estimate() {
    let powers = model_with_product(
        "product-of-powers.toml",
        "(a - x)*(a+b+c+d+x)^20*(a+b+c+d+x)^20",
    );
    assert_input_error(&model_run(&powers, &[]), "word operations");
    let factors: Vec<&str> = (0..20_000)
        .map(|k| if k % 2 == 0 { "(a - x)" } else { "(x + a)" })
        .collect();
    let many = model_with_product("many-factors.toml", &factors.join("*"));
    assert_input_error(&model_run(&many, &[]), "word operations");
    let matrix = scratch_file(
        "product-of-powers.txt",
        "(a - x)*(a+b+c+d+x)^20*(a+b+c+d+x)^20, 1\n-1, 0",
    );
    assert_input_error(
        &hopf(&["hurwitz", matrix.to_str().unwrap()]),
        "word operations",
    );
    // A modest product is still computed.
    let small = model_with_product("small-product.toml", "(a - x)*(a+b+x)^3*(c+d)^2");
    assert_eq!(model_run(&small, &[]).code, 0);
}

/// A denominator of `roots` root symbols: freeing it of them is estimated and refused before
/// the work (16 roots asked for 2.9 TB; 8 ran for over a minute); one root is still freed.
#[test]
fn freeing_a_denominator_of_many_root_symbols_is_refused_with_an_estimate() {
    let model = |roots: usize| {
        let names: Vec<String> = (1..=roots).map(|k| format!("s{k}")).collect();
        let table: String = names
            .iter()
            .enumerate()
            .map(|(k, s)| format!("{s} = \"a + {}\"\n", k + 1))
            .collect();
        scratch_file(
            &format!("roots-{roots}.toml"),
            &format!(
                "[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\"]\n[equations]\n\
                 x = \"-x + y/(1 + {})\"\ny = \"-y\"\n[roots]\n{table}\
                 [equilibrium]\nx = \"0\"\ny = \"0\"\n",
                names.join(" + ")
            ),
        )
    };
    for roots in [16, 8] {
        assert_input_error(&model_run(&model(roots), &[]), "word operations");
    }
    let run = model_run(&model(1), &[]);
    assert_eq!(run.code, 0, "{}", run.stderr);
}
