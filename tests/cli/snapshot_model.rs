//! Snapshots of every output format of `hopf model`: the exact analysis as text, JSON and
//! LaTeX, the Hopf points (with the onset simulation) as text and JSON, and a map's CSV. The
//! snapshots under `tests/cli/snapshots/` were written by the binary and reviewed; a change in
//! any byte of these outputs fails here.

use crate::common::stdout_of as stdout;

/// A model with a cleared denominator and its sign assumption.
const PREDATOR_PREY: &str = "examples/models/rosenzweig-macarthur.toml";

#[test]
fn exact_analysis_text() {
    insta::assert_snapshot!("exact_text", stdout(&["model", PREDATOR_PREY]));
}

#[test]
fn exact_analysis_json() {
    insta::assert_snapshot!(
        "exact_json",
        stdout(&["model", PREDATOR_PREY, "--format", "json"])
    );
}

#[test]
fn exact_analysis_latex_with_a_root_symbol() {
    insta::assert_snapshot!(
        "exact_latex",
        stdout(&["model", "examples/models/lorenz.toml", "--format", "latex"])
    );
}

/// `hopf model` on the Brusselator along b in (0, 10), simulated past onset, in `format`.
fn brusselator_hopf(format: &str) -> String {
    stdout(&[
        "model",
        "examples/models/brusselator.toml",
        "--hopf",
        "b",
        "--from",
        "0",
        "--to",
        "10",
        "--simulate",
        "--format",
        format,
    ])
}

#[test]
fn hopf_points_text() {
    insta::assert_snapshot!("hopf_text", brusselator_hopf("text"));
}

#[test]
fn hopf_points_json() {
    insta::assert_snapshot!("hopf_json", brusselator_hopf("json"));
}

#[test]
fn map_csv() {
    let out = std::env::temp_dir().join(format!("hopf-snapshot-map-{}", std::process::id()));
    stdout(&[
        "model",
        "examples/models/brusselator.toml",
        "--map",
        "a=0.2:3:5",
        "--map",
        "b=0.1:8:4",
        "--out",
        out.to_str().expect("a UTF-8 temporary directory"),
    ]);
    let csv = std::fs::read_to_string(out.join("map.csv")).expect("map.csv written");
    std::fs::remove_dir_all(&out).ok();
    insta::assert_snapshot!("map_csv", csv);
}

/// The default command on a published XPPAUT file (Lorenz, from XPPAUT's examples): the
/// numeric equilibrium with its eigenvalues, the `@` note, then J(x, p)'s exact analysis.
#[test]
fn xpp_numeric_equilibrium_text() {
    insta::assert_snapshot!(
        "xpp_numeric_text",
        stdout(&["model", "tests/data/xpp/xppaut-ode-lorenz.ode"])
    );
}
