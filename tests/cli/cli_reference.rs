//! The command-line reference `docs/reference/cli.md`, rendered from the `--help` of `hopf`
//! and of every subcommand, is kept fresh; every subcommand's help shows an example, and the
//! README's table names every subcommand.

use std::path::Path;

use crate::common::hopf;

/// The committed page, relative to the workspace root.
const PAGE: &str = "docs/reference/cli.md";

/// What regenerates the page.
const REGENERATE: &str = "HOPF_REGENERATE=1 cargo test --test cli cli_reference";

/// The `--help` text of `hopf` followed by `args`.
fn help(args: &[&str]) -> String {
    let mut all = args.to_vec();
    all.push("--help");
    let run = hopf(&all);
    assert_eq!(run.code, 0, "hopf {all:?}: {}", run.stderr);
    run.stdout
}

/// The subcommands in the order `hopf --help` lists them (without clap's `help`).
fn subcommands() -> Vec<String> {
    let top = help(&[]);
    let listed: Vec<String> = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next())
        .filter(|name| *name != "help")
        .map(str::to_string)
        .collect();
    assert!(
        listed.len() >= 10,
        "hopf --help lists the subcommands under `Commands:`: {top}"
    );
    listed
}

/// The reference page: `hopf --help`, then each subcommand's `--help`.
fn render() -> String {
    let subs = subcommands();
    let mut page = format!(
        "# Command-line reference\n\n\
         Generated from the clap definitions in `src/cli.rs` by `tests/cli/cli_reference.rs`: the\n\
         `--help` of `hopf` and of every subcommand, in the order `hopf --help` lists them. Do not\n\
         edit it by hand; after changing a help text, regenerate it with\n\
         `{REGENERATE}`.\n\n\
         The guides say more: [the panel](../guide/panel.md), [your own model](../guide/models.md),\n\
         [clusters and shards](../guide/clusters.md); the inputs are in [formats](formats.md) and the\n\
         outputs in [outputs](outputs.md).\n\n\
         - [`hopf`](#hopf)\n"
    );
    for sub in &subs {
        page += &format!("- [`hopf {sub}`](#hopf-{sub})\n");
    }
    page += &format!("\n## hopf\n\n```text\n{}```\n", help(&[]));
    for sub in &subs {
        page += &format!("\n## hopf {sub}\n\n```text\n{}```\n", help(&[sub]));
    }
    page
}

/// The first line (1-based) where `a` and `b` differ, with both lines.
fn first_difference(a: &str, b: &str) -> Option<(usize, String, String)> {
    let (mut left, mut right) = (a.lines(), b.lines());
    for k in 1.. {
        match (left.next(), right.next()) {
            (None, None) => return None,
            (l, r) if l == r => continue,
            (l, r) => {
                let shown =
                    |s: Option<&str>| s.map_or("(end of file)".into(), |s| format!("{s:?}"));
                return Some((k, shown(l), shown(r)));
            }
        }
    }
    unreachable!("the loop returns")
}

#[test]
fn the_cli_reference_page_is_fresh() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(PAGE);
    let fresh = render();
    if std::env::var("HOPF_REGENERATE").as_deref() == Ok("1") {
        std::fs::write(&path, &fresh).expect("write docs/reference/cli.md");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    if let Some((line, was, now)) = first_difference(&committed, &fresh) {
        panic!(
            "{PAGE} is stale: line {line} is {was} but the binary's help gives {now}; \
             regenerate it with: {REGENERATE}"
        );
    }
}

#[test]
fn every_subcommand_help_shows_an_example() {
    let subs = subcommands();
    assert!(subs.iter().any(|s| s == "model"), "{subs:?}");
    for sub in subs {
        let text = help(&[&sub]);
        let call = format!("  hopf {sub}");
        assert!(
            text.contains("Example"),
            "hopf {sub} --help has no Example: {text}"
        );
        assert!(
            text.lines()
                .any(|l| l == call || l.starts_with(&format!("{call} "))),
            "hopf {sub} --help has no example line starting {call:?}: {text}"
        );
    }
}

#[test]
fn the_readme_table_names_every_subcommand() {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
        .expect("README.md");
    for sub in subcommands() {
        assert!(
            readme.contains(&format!("| `{sub}` |")),
            "README.md's table of subcommands lacks a row `| `{sub}` |`"
        );
    }
}

#[test]
fn a_difference_is_found_at_its_line() {
    assert_eq!(first_difference("a\nb\n", "a\nb\n"), None);
    assert_eq!(
        first_difference("a\nb\n", "a\nc\n"),
        Some((2, "\"b\"".into(), "\"c\"".into()))
    );
    assert_eq!(
        first_difference("a\n", "a\nb\n"),
        Some((2, "(end of file)".into(), "\"b\"".into()))
    );
}
