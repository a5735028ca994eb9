//! Snapshots of the outputs of the sharded commands and of the SVG charts: `sweep.csv`,
//! `regions.csv` (whole and merged from shards: the same bytes), the map's summary, and one SVG
//! of each kind (a line plot, a grid chart). A change in any byte shows as a diff of its
//! `.snap` file in `tests/cli/snapshots/`.

use crate::common::stdout_of;

/// A fresh, empty output directory for one test.
fn out_dir(name: &str) -> std::path::PathBuf {
    let dir =
        std::env::temp_dir().join(format!("hopf-snapshot-jobs-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn read(dir: &std::path::Path, file: &str) -> String {
    std::fs::read_to_string(dir.join(file)).expect("the command wrote the file")
}

#[test]
fn sweep_table_and_plot() {
    let out = out_dir("sweep");
    let o = out.to_str().unwrap();
    stdout_of(&[
        "sweep",
        "--config",
        "examples/paper.toml",
        "--param",
        "thermal.delta_t",
        "--from",
        "0",
        "--to",
        "0.6",
        "--steps",
        "4",
        "--out",
        o,
    ]);
    insta::assert_snapshot!("sweep_csv", read(&out, "sweep.csv"));
    insta::assert_snapshot!("sweep_svg", read(&out, "sweep.svg"));
}

#[test]
fn regions_table_and_chart_whole_and_merged() {
    let (whole, shards) = (out_dir("regions-whole"), out_dir("regions-shards"));
    let args = [
        "regions", "--modes", "2", "--p2", "0.1", "--p1", "0:250:3", "--rt", "0:15:3",
    ];
    let run = |dir: &std::path::Path, extra: &[&str]| {
        let mut a = args.to_vec();
        a.extend(["--out", dir.to_str().unwrap()]);
        a.extend(extra);
        stdout_of(&a)
    };
    run(&whole, &[]);
    run(&shards, &["--shard", "1/2"]);
    run(&shards, &["--shard", "2/2"]);
    stdout_of(&["regions", "--merge", "--out", shards.to_str().unwrap()]);
    let csv = read(&whole, "regions.csv");
    assert_eq!(read(&shards, "regions.csv"), csv, "merged = whole");
    insta::assert_snapshot!("regions_csv", csv);
    insta::assert_snapshot!("regions_svg", read(&whole, "regions.svg"));
}

#[test]
fn map_summary() {
    let out = out_dir("map");
    let summary = stdout_of(&[
        "model",
        "examples/models/selkov.toml",
        "--map",
        "a=0:0.14:4",
        "--map",
        "b=0.05:1.2:4",
        "--out",
        out.to_str().unwrap(),
    ]);
    // The time it took is the one figure that varies.
    let summary = without_time(&summary);
    insta::assert_snapshot!("map_summary", summary.replace(out.to_str().unwrap(), "OUT"));
}

/// `summary` with its ` in X.XX s` replaced by ` in T s`.
fn without_time(summary: &str) -> String {
    match summary.find(" in ").zip(summary.find(" s (")) {
        Some((a, b)) if a < b => format!("{} in T{}", &summary[..a], &summary[b..]),
        _ => summary.to_string(),
    }
}
