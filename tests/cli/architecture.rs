//! ARCHITECTURE.md's invariants, checked: the crates' dependencies point one way and keep the
//! generic crates free of what they must not need, library sources name no command-line
//! option, the binary holds no parallel loops and no command imports another, and every
//! source file says what it is.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Each workspace package and the names of its normal (non-dev, non-build) dependencies.
fn workspace_dependencies() -> BTreeMap<String, Vec<String>> {
    let out = Command::new(env!("CARGO"))
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    doc["packages"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let deps = p["dependencies"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|d| d["kind"].is_null())
                .map(|d| d["name"].as_str().unwrap().to_string())
                .collect();
            (p["name"].as_str().unwrap().to_string(), deps)
        })
        .collect()
}

/// `package` and every package it depends on, through the workspace's own packages.
fn closure(deps: &BTreeMap<String, Vec<String>>, package: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut open = vec![package.to_string()];
    while let Some(p) = open.pop() {
        for d in deps.get(&p).into_iter().flatten() {
            if seen.insert(d.clone()) {
                open.push(d.clone());
            }
        }
    }
    seen
}

#[test]
fn dependencies_point_one_way_and_the_generic_crates_stay_lean() {
    let deps = workspace_dependencies();
    // Each crate may use only the crates above it in this order (the model and the panel are
    // siblings; the job layer knows no domain).
    let order = [
        "hopf-poly",
        "hopf-derive",
        "hopf-eval",
        "hopf-jobs",
        "hopf-panel",
        "hopf-model",
        "hopf-paper",
        "hopf-report",
        "hopf",
    ];
    for (k, package) in order.iter().enumerate() {
        let uses = closure(&deps, package);
        for later in &order[k..] {
            assert!(!uses.contains(*later), "{package} depends on {later}");
        }
    }
    assert!(!closure(&deps, "hopf-model").contains("hopf-panel"));
    for domain in ["hopf-derive", "hopf-eval", "hopf-panel", "hopf-model"] {
        assert!(
            !closure(&deps, "hopf-jobs").contains(domain),
            "hopf-jobs uses {domain}"
        );
    }
    let derive = closure(&deps, "hopf-derive");
    for heavy in ["nalgebra", "ode_solvers", "toml", "serde"] {
        assert!(!derive.contains(heavy), "hopf-derive depends on {heavy}");
    }
    assert!(!closure(&deps, "hopf-eval").contains("toml"));
    assert!(
        !deps["hopf"].contains(&"rayon".to_string()),
        "the binary uses rayon"
    );
}

/// Every `.rs` file under `dir`.
fn sources(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut open = vec![dir.to_path_buf()];
    while let Some(d) = open.pop() {
        for entry in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let path = entry.path();
            if path.is_dir() {
                if !path.ends_with("target") {
                    open.push(path);
                }
            } else if path.extension().is_some_and(|e| e == "rs") {
                files.push(path);
            }
        }
    }
    files.sort();
    files
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The lines of `file` that are code, not comments.
fn code_lines(file: &Path) -> Vec<(usize, String)> {
    std::fs::read_to_string(file)
        .unwrap()
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim_start().starts_with("//"))
        .map(|(k, l)| (k + 1, l.to_string()))
        .collect()
}

/// Every long option of the binary, from the `--help` of each subcommand.
fn options() -> BTreeSet<String> {
    let help = |args: &[&str]| -> String {
        let out = Command::new(env!("CARGO_BIN_EXE_hopf"))
            .args(args)
            .output()
            .unwrap();
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let top = help(&["--help"]);
    let commands: Vec<String> = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .filter(|c| c != "help")
        .collect();
    assert!(commands.len() >= 10, "{commands:?}");
    let mut flags = BTreeSet::new();
    for c in &commands {
        for word in help(&[c, "--help"]).split(|ch: char| !(ch.is_alphanumeric() || ch == '-')) {
            if let Some(name) = word.strip_prefix("--") {
                if name.len() > 1 && !["help", "version"].contains(&name) {
                    flags.insert(format!("--{name}"));
                }
            }
        }
    }
    flags
}

#[test]
fn library_sources_name_no_command_line_option() {
    let flags = options();
    let mut found = Vec::new();
    for file in sources(&root().join("crates")) {
        if file.components().any(|c| c.as_os_str() == "tests") {
            continue;
        }
        for (line, text) in code_lines(&file) {
            for flag in &flags {
                let named = text.match_indices(flag.as_str()).any(|(at, _)| {
                    let next = text[at + flag.len()..].chars().next();
                    !next.is_some_and(|c| c.is_alphanumeric() || c == '-' || c == '_')
                });
                if named {
                    found.push(format!("{}:{line}: {flag}", file.display()));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "library code names options:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_binary_holds_no_parallel_loop_and_no_command_imports_another() {
    let mut lines = 0;
    for file in sources(&root().join("src")) {
        let code = code_lines(&file);
        lines += std::fs::read_to_string(&file).unwrap().lines().count();
        for (line, text) in &code {
            assert!(
                !text.contains("rayon") && !text.contains("par_iter"),
                "{}:{line}: a parallel loop in the binary",
                file.display()
            );
            if file.parent().is_some_and(|p| p.ends_with("commands")) {
                assert!(
                    !text.contains("super::") && !text.contains("crate::commands::"),
                    "{}:{line}: a command imports another",
                    file.display()
                );
            }
        }
    }
    assert!(lines <= 2500, "src/ has {lines} lines, more than 2,500");
}

#[test]
fn the_python_package_holds_no_parallel_loop() {
    for file in sources(&root().join("python/src")) {
        for (line, text) in &code_lines(&file) {
            assert!(
                !["rayon", "par_iter", "thread::scope"]
                    .iter()
                    .any(|loop_word| text.contains(loop_word)),
                "{}:{line}: a parallel loop in the Python package (it belongs in a library)",
                file.display()
            );
        }
    }
}

#[test]
fn every_source_file_says_what_it_is() {
    let mut missing = Vec::new();
    for dir in [
        "src",
        "crates",
        "tests",
        "benches",
        "examples",
        "python/src",
    ] {
        for file in sources(&root().join(dir)) {
            let text = std::fs::read_to_string(&file).unwrap();
            let first = text.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
            if !first.starts_with("//!") {
                missing.push(file.display().to_string());
            }
        }
    }
    assert!(
        missing.is_empty(),
        "files without a //! line:\n{}",
        missing.join("\n")
    );
}

#[test]
fn the_architecture_picture_names_every_crate() {
    let text = std::fs::read_to_string(root().join("ARCHITECTURE.md")).unwrap();
    let picture: String = text
        .split("```")
        .nth(1)
        .expect("ARCHITECTURE.md opens with its picture")
        .to_string();
    for package in workspace_dependencies().keys() {
        if package == "hopf-benches" {
            continue;
        }
        assert!(
            picture.split_whitespace().any(|w| w == package),
            "ARCHITECTURE.md's picture lacks {package}"
        );
        if package != "hopf" {
            assert!(
                text.contains(&format!("**`{package}`**")),
                "ARCHITECTURE.md has no section on {package}"
            );
        }
    }
}
