//! Snapshots of every output format of the panel and paper commands (`paper`, `hurwitz`,
//! `derive`, `flutter`, `codegen`, `converge`, `lco`): the printed bytes are the contract, and
//! a change to any of them shows as a diff of its `.snap` file in `tests/cli/snapshots/`.

use std::path::Path;
use std::process::Command;

use crate::common::stdout_of;

/// A fresh, empty output directory for one test.
fn out_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("hopf-snapshots-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn read(dir: &Path, file: &str) -> String {
    std::fs::read_to_string(dir.join(file)).expect("the command wrote the file")
}

#[test]
fn paper_text_at_a_fixed_width() {
    let out = Command::new(env!("CARGO_BIN_EXE_hopf"))
        .args(["paper", "--format", "text"])
        .env("COLUMNS", "100")
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the hopf binary runs");
    assert!(out.status.success());
    insta::assert_snapshot!("paper_text", String::from_utf8_lossy(&out.stdout));
}

#[test]
fn paper_markdown() {
    insta::assert_snapshot!(
        "paper_markdown",
        stdout_of(&["paper", "--format", "markdown"])
    );
}

#[test]
fn paper_json() {
    insta::assert_snapshot!("paper_json", stdout_of(&["paper", "--format", "json"]));
}

#[test]
fn hurwitz_every_format() {
    for format in ["text", "latex", "json"] {
        insta::assert_snapshot!(
            format!("hurwitz_panel_2mode_{format}"),
            stdout_of(&["hurwitz", "examples/panel-2mode.txt", "--format", format])
        );
    }
}

#[test]
fn derive_two_modes_every_format() {
    for format in ["text", "latex", "json"] {
        insta::assert_snapshot!(
            format!("derive_modes_2_{format}"),
            stdout_of(&["derive", "--modes", "2", "--format", format])
        );
    }
}

#[test]
fn flutter_point_with_its_buckled_branch() {
    for format in ["text", "json"] {
        insta::assert_snapshot!(
            format!("flutter_point_{format}"),
            stdout_of(&["flutter", "--p2", "0.1", "--rt", "15", "--format", format])
        );
    }
}

#[test]
fn flutter_buckled_only_without_a_flat_point() {
    for format in ["text", "json"] {
        insta::assert_snapshot!(
            format!("flutter_buckled_only_{format}"),
            stdout_of(&[
                "flutter", "--modes", "4", "--p2", "0.1", "--rt", "40", "--format", format
            ])
        );
    }
}

#[test]
fn flutter_of_a_configured_panel() {
    for format in ["text", "json"] {
        insta::assert_snapshot!(
            format!("flutter_config_{format}"),
            stdout_of(&[
                "flutter",
                "--config",
                "examples/titanium.toml",
                "--format",
                format
            ])
        );
    }
}

#[test]
fn flutter_grid_csv() {
    insta::assert_snapshot!(
        "flutter_grid_csv",
        stdout_of(&[
            "flutter",
            "--modes",
            "4",
            "--p2",
            "0.1:0.2:2",
            "--rt",
            "0:40:3"
        ])
    );
}

#[test]
fn codegen_two_modes_every_language() {
    for lang in ["rust", "c", "python", "julia", "latex"] {
        insta::assert_snapshot!(
            format!("codegen_modes_2_{lang}"),
            stdout_of(&["codegen", "--modes", "2", "--lang", lang])
        );
    }
}

#[test]
fn converge_table_and_csv() {
    let dir = out_dir("converge");
    let dir_text = dir.display().to_string();
    let table = stdout_of(&["converge", "--max-modes", "3", "--out", &dir_text]);
    insta::assert_snapshot!("converge_text", table.replace(&dir_text, "OUT"));
    insta::assert_snapshot!("converge_csv", read(&dir, "converge.csv"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn lco_small_run_every_format() {
    let dir = out_dir("lco");
    let dir_text = dir.display().to_string();
    let args = ["lco", "--p2", "0.1", "--rt", "0", "--p1", "300:400:3"];
    let text = stdout_of(&[&args[..], &["--out", &dir_text]].concat());
    insta::assert_snapshot!("lco_text", text);
    insta::assert_snapshot!("lco_csv", read(&dir, "lco.csv"));
    insta::assert_snapshot!(
        "lco_json",
        stdout_of(&[&args[..], &["--format", "json"]].concat())
    );
    let _ = std::fs::remove_dir_all(&dir);
}
