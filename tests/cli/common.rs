//! Helpers for end-to-end tests: run the `hopf` binary and capture what it prints.

use std::path::PathBuf;
use std::process::Command;

/// What one run of the binary produced.
pub struct Run {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

/// Runs `hopf` with `args` from the workspace root.
pub fn hopf(args: &[&str]) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_hopf"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the hopf binary runs");
    Run {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// The standard output of a successful run of `hopf args` (the run's stderr if it failed).
pub fn stdout_of(args: &[&str]) -> String {
    let run = hopf(args);
    assert_eq!(run.code, 0, "hopf {args:?}: {}", run.stderr);
    run.stdout
}

/// A fresh scratch file with `contents`, unique per test name.
pub fn scratch_file(name: &str, contents: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hopf-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, contents).expect("write scratch file");
    path
}

/// Asserts a bad-input run: exit 2, nothing on stdout, one line on stderr containing `needle`.
pub fn assert_input_error(run: &Run, needle: &str) {
    assert_eq!(run.code, 2, "exit code; stderr: {}", run.stderr);
    assert!(
        run.stdout.is_empty(),
        "stdout should be empty: {}",
        run.stdout
    );
    assert_eq!(
        run.stderr.lines().count(),
        1,
        "one line on stderr: {}",
        run.stderr
    );
    assert!(
        run.stderr.contains(needle),
        "stderr {:?} should mention {needle:?}",
        run.stderr
    );
    assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
}

/// Runs a sharded job (`hopf job... --out DIR`) in `count` shards into `shards`, merges them
/// (`hopf merge... --merge --out DIR`) and asserts the merged `file` is byte for byte `whole`.
pub fn assert_shards_merge_to(
    job: &[&str],
    merge: &[&str],
    shards: &std::path::Path,
    count: usize,
    (file, whole): (&str, &str),
) {
    let dir = shards.to_str().unwrap();
    for i in 1..=count {
        let shard = format!("{i}/{count}");
        let mut args = job.to_vec();
        args.extend(["--out", dir, "--shard", &shard]);
        let run = hopf(&args);
        assert_eq!(run.code, 0, "shard {shard}: {}", run.stderr);
    }
    let mut args = merge.to_vec();
    args.extend(["--merge", "--out", dir]);
    let run = hopf(&args);
    assert_eq!(run.code, 0, "merge: {}", run.stderr);
    let merged = std::fs::read_to_string(shards.join(file)).unwrap();
    assert_eq!(merged, whole, "the merged {file} is the whole job's");
}
