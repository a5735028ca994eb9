//! The console blocks of README.md and docs/**/*.md, run against the built binary so that the
//! documentation cannot drift from what `hopf` prints.
//!
//! Conventions (CONTRIBUTING.md has them for writers):
//! - a fenced block whose info string is `console` is run; `console,no-run` is shown but not
//!   run (for the few commands too slow for a test); any other `console...` info is an error;
//! - in a block, a line `$ hopf ARGS` runs the test binary with ARGS split at whitespace (no
//!   quotes, pipes or redirections), from the workspace root; a line ending in ` \` continues
//!   on the next; `$ head -N FILE` prints the first N lines of a file a command wrote;
//! - the lines after a command, up to the next `$ ` line, are its stdout; when the first of them
//!   starts with `error:`, the command must fail and they are its stderr;
//! - an argument `out` or `out/...` is a path in a fresh temporary directory of the block (shared
//!   by the block's commands), and that directory is printed back as `out`;
//! - a line `...` stands for any number of lines, and `...` at the end of a line for the rest
//!   of that line; trailing spaces are ignored.

use std::path::{Path, PathBuf};
use std::process::Command;

/// One fenced console block of a Markdown file.
struct Block {
    file: PathBuf,
    /// The 1-based line of each of the block's lines in the file, with the line.
    lines: Vec<(usize, String)>,
}

/// A command of a block with what it should print.
struct Step {
    line: usize,
    command: String,
    expected: Vec<(usize, String)>,
}

/// Where the shown output first differs from the actual one.
#[derive(Debug, PartialEq)]
struct Mismatch {
    /// Index into the shown lines (the shown lines' length when the output is longer).
    shown: usize,
    /// The actual line there, if any.
    actual: Option<String>,
}

/// The workspace root, where the commands run.
fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// README.md and every Markdown file under docs/, sorted.
fn markdown_files() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let entries = std::fs::read_dir(dir).expect("docs/ is readable");
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "md") {
                out.push(path);
            }
        }
    }
    let mut files = vec![root().join("README.md")];
    walk(&root().join("docs"), &mut files);
    files.sort();
    files
}

/// Where the scan of a Markdown file is.
enum Scan {
    Prose,
    /// Inside a fenced block that is not a console block.
    OtherBlock,
    /// Inside a console block; `run` is false for `console,no-run`.
    Console {
        run: bool,
        block: Block,
    },
}

/// The blocks of `text` to run; `console,no-run` blocks are counted in `skipped`.
fn console_blocks(file: &Path, text: &str, skipped: &mut usize) -> Result<Vec<Block>, String> {
    let mut blocks = Vec::new();
    let mut scan = Scan::Prose;
    for (k, line) in text.lines().enumerate() {
        let fence = line.trim_start().strip_prefix("```");
        scan = match (scan, fence) {
            (Scan::Prose, Some(info)) => match info.trim() {
                "console" | "console,no-run" => Scan::Console {
                    run: info.trim() == "console",
                    block: Block::empty(file),
                },
                info if info.starts_with("console") => {
                    return Err(format!(
                        "{}:{}: unknown info string {info:?}: use console or console,no-run",
                        file.display(),
                        k + 1
                    ))
                }
                _ => Scan::OtherBlock,
            },
            (Scan::Prose, None) => Scan::Prose,
            (Scan::OtherBlock, Some(_)) => Scan::Prose,
            (Scan::OtherBlock, None) => Scan::OtherBlock,
            (Scan::Console { run, block }, Some(_)) => {
                if run {
                    blocks.push(block);
                } else {
                    *skipped += 1;
                }
                Scan::Prose
            }
            (Scan::Console { run, mut block }, None) => {
                block.lines.push((k + 1, line.to_string()));
                Scan::Console { run, block }
            }
        };
    }
    Ok(blocks)
}

impl Block {
    fn empty(file: &Path) -> Block {
        Block {
            file: file.to_path_buf(),
            lines: Vec::new(),
        }
    }

    /// The block's commands with their shown output.
    fn steps(&self) -> Result<Vec<Step>, String> {
        let mut steps: Vec<Step> = Vec::new();
        let mut lines = self.lines.iter();
        while let Some((line, text)) = lines.next() {
            if let Some(command) = text.strip_prefix("$ ") {
                let mut command = command.trim_end().to_string();
                while let Some(head) = command.strip_suffix('\\') {
                    let (_, next) = lines.next().ok_or_else(|| {
                        format!(
                            "{}:{line}: the command ends in `\\` at the end of the block",
                            self.file.display()
                        )
                    })?;
                    command = format!("{} {}", head.trim_end(), next.trim());
                }
                steps.push(Step {
                    line: *line,
                    command,
                    expected: Vec::new(),
                });
            } else if let Some(step) = steps.last_mut() {
                step.expected.push((*line, text.trim_end().to_string()));
            } else {
                return Err(format!(
                    "{}:{line}: a console block starts with `$ hopf ...`, not {text:?}",
                    self.file.display()
                ));
            }
        }
        Ok(steps)
    }
}

/// Whether an actual line matches a shown one (`...` at the end elides the rest).
fn line_matches(shown: &str, actual: &str) -> bool {
    match shown.strip_suffix("...") {
        Some(prefix) => actual.starts_with(prefix),
        None => shown == actual,
    }
}

/// The first shown line that the actual output does not match; a shown line `...` elides any
/// number of lines, after which the next shown line matches its first occurrence.
fn first_mismatch(shown: &[&str], actual: &[&str]) -> Option<Mismatch> {
    let (mut s, mut a) = (0, 0);
    while s < shown.len() {
        if shown[s].trim() == "..." {
            while s < shown.len() && shown[s].trim() == "..." {
                s += 1;
            }
            if s == shown.len() {
                return None;
            }
            match (a..actual.len()).find(|&k| line_matches(shown[s], actual[k])) {
                Some(k) => a = k,
                None => {
                    return Some(Mismatch {
                        shown: s,
                        actual: None,
                    })
                }
            }
        }
        if a >= actual.len() || !line_matches(shown[s], actual[a]) {
            return Some(Mismatch {
                shown: s,
                actual: actual.get(a).map(|l| l.to_string()),
            });
        }
        s += 1;
        a += 1;
    }
    (a < actual.len()).then(|| Mismatch {
        shown: shown.len(),
        actual: Some(actual[a].to_string()),
    })
}

/// The arguments of a command, `out` paths moved into `scratch`.
fn arguments(command: &str, scratch: &Path) -> Result<Vec<String>, String> {
    command
        .split_whitespace()
        .map(|word| {
            if word.contains(['|', '>', '<', ';', '&', '\'', '"', '`', '$', '*']) {
                return Err(format!(
                    "{word:?}: console commands take plain words (no quotes, pipes or redirections)"
                ));
            }
            Ok(match word.strip_prefix("out") {
                Some(rest) if rest.is_empty() || rest.starts_with('/') => {
                    format!("{}{rest}", scratch.join("out").display())
                }
                _ => word.to_string(),
            })
        })
        .collect()
}

/// Runs one command; the lines it printed (stdout, or stderr for a shown `error:`).
fn run(step: &Step, scratch: &Path) -> Result<Vec<String>, String> {
    let words = arguments(&step.command, scratch)?;
    let expect_error = step
        .expected
        .first()
        .is_some_and(|(_, l)| l.starts_with("error:"));
    let printed = match words.first().map(String::as_str) {
        Some("hopf") => {
            let out = Command::new(env!("CARGO_BIN_EXE_hopf"))
                .args(&words[1..])
                .current_dir(root())
                .output()
                .map_err(|e| format!("the hopf binary does not run: {e}"))?;
            let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
            match (out.status.success(), expect_error) {
                (true, false) => String::from_utf8_lossy(&out.stdout).into_owned(),
                (false, true) => stderr,
                (true, true) => return Err("it succeeded, but the block shows an error".into()),
                (false, false) => return Err(format!("it failed ({}): {stderr}", out.status)),
            }
        }
        Some("head") => {
            let (Some(count), Some(file), 3) = (
                words
                    .get(1)
                    .and_then(|n| n.strip_prefix('-')?.parse::<usize>().ok()),
                words.get(2),
                words.len(),
            ) else {
                return Err("head takes `-N FILE`".into());
            };
            let text = std::fs::read_to_string(root().join(file))
                .map_err(|e| format!("cannot read {file}: {e}"))?;
            text.lines().take(count).map(|l| format!("{l}\n")).collect()
        }
        _ => return Err("a console command is `hopf ...` or `head -N FILE`".into()),
    };
    let shown_dir = scratch.join("out").display().to_string();
    Ok(printed
        .replace(&shown_dir, "out")
        .lines()
        .map(|l| l.trim_end().to_string())
        .collect())
}

/// Runs every step of a block in a fresh scratch directory; the first failure in words.
fn check_block(block: &Block) -> Result<(), String> {
    let scratch = tempfile::tempdir().map_err(|e| format!("no temporary directory: {e}"))?;
    for step in block.steps()? {
        let at = |line: usize| format!("{}:{line}: `$ {}`", block.file.display(), step.command);
        let actual = run(&step, scratch.path()).map_err(|e| format!("{}: {e}", at(step.line)))?;
        let shown: Vec<&str> = step.expected.iter().map(|(_, l)| l.as_str()).collect();
        let actual: Vec<&str> = actual.iter().map(String::as_str).collect();
        if let Some(m) = first_mismatch(&shown, &actual) {
            let (line, wanted) = step
                .expected
                .get(m.shown)
                .map_or((step.line, "(end of the shown output)"), |(l, t)| {
                    (*l, t.as_str())
                });
            return Err(format!(
                "{}: first differing line: shown {wanted:?}, printed {}",
                at(line),
                m.actual.map_or("nothing more".into(), |a| format!("{a:?}"))
            ));
        }
    }
    Ok(())
}

#[test]
fn the_console_blocks_of_the_docs_print_what_they_show() {
    let (mut ran, mut skipped, mut failures) = (0, 0, Vec::new());
    let mut readme_blocks = 0;
    for file in markdown_files() {
        let text = std::fs::read_to_string(&file).expect("a readable Markdown file");
        let shown = file.strip_prefix(root()).unwrap_or(&file).to_path_buf();
        let blocks = match console_blocks(&shown, &text, &mut skipped) {
            Ok(blocks) => blocks,
            Err(e) => {
                failures.push(e);
                continue;
            }
        };
        if shown == Path::new("README.md") {
            readme_blocks = blocks.len();
        }
        for block in blocks {
            ran += 1;
            if let Err(e) = check_block(&block) {
                failures.push(e);
            }
        }
    }
    eprintln!("console blocks: {ran} run, {skipped} not run (console,no-run)");
    assert!(
        failures.is_empty(),
        "{} of {ran} console blocks differ:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert!(readme_blocks > 0, "README.md has no console block to run");
    assert!(ran > readme_blocks, "docs/ has no console block to run");
}

/// The lines of `markdown` outside fenced blocks, each with its 1-based number.
fn prose_lines(markdown: &str) -> Vec<(usize, &str)> {
    let mut fenced = false;
    let mut prose = Vec::new();
    for (k, line) in markdown.lines().enumerate() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
        } else if !fenced {
            prose.push((k + 1, line));
        }
    }
    prose
}

/// The anchor a heading gets (as GitHub makes it): lower case, punctuation dropped, spaces as
/// hyphens.
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter(|c| c.is_alphanumeric() || matches!(c, ' ' | '-' | '_'))
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// The anchors of the headings of `markdown`.
fn anchors(markdown: &str) -> Vec<String> {
    prose_lines(markdown)
        .into_iter()
        .filter(|(_, l)| l.starts_with('#'))
        .map(|(_, l)| anchor(l.trim_start_matches('#')))
        .collect()
}

/// The targets of the inline links `[text](target)` in `line`.
fn link_targets(line: &str) -> Vec<&str> {
    line.match_indices("](")
        .filter_map(|(i, _)| {
            let rest = &line[i + 2..];
            rest.find(')').map(|end| &rest[..end])
        })
        .collect()
}

/// Why a relative link `target` in `file` does not resolve, if it does not.
fn broken_link(file: &Path, target: &str) -> Option<String> {
    let (path, heading) = target.split_once('#').unwrap_or((target, ""));
    let linked = if path.is_empty() {
        file.to_path_buf()
    } else {
        file.parent().unwrap_or(root()).join(path)
    };
    if !linked.exists() {
        return Some("no such file".into());
    }
    let is_markdown = linked.extension().is_some_and(|e| e == "md");
    if heading.is_empty() || !is_markdown {
        return None;
    }
    let text = std::fs::read_to_string(&linked).unwrap_or_default();
    (!anchors(&text).iter().any(|a| a == heading)).then(|| format!("no heading #{heading}"))
}

#[test]
fn the_relative_links_of_the_docs_resolve() {
    let mut files = markdown_files();
    files.extend(["CHANGELOG.md", "CONTRIBUTING.md"].map(|f| root().join(f)));
    let (mut checked, mut broken) = (0, Vec::new());
    for file in &files {
        let text = std::fs::read_to_string(file).expect("a readable Markdown file");
        for (line, prose) in prose_lines(&text) {
            for target in link_targets(prose) {
                if target.contains("://") || target.starts_with("mailto:") {
                    continue;
                }
                checked += 1;
                if let Some(why) = broken_link(file, target) {
                    let shown = file.strip_prefix(root()).unwrap_or(file);
                    broken.push(format!("{}:{line}: ({target}): {why}", shown.display()));
                }
            }
        }
    }
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
    assert!(checked > 50, "only {checked} relative links found");
}

#[test]
fn headings_become_anchors_and_links_are_found() {
    assert_eq!(
        anchor(" `hopf paper --format json`"),
        "hopf-paper---format-json"
    );
    assert_eq!(anchor(" Users' models"), "users-models");
    assert_eq!(
        link_targets("see [a](x.md#b) and ![c](d.svg)."),
        ["x.md#b", "d.svg"]
    );
    assert_eq!(
        anchors("# A\n```sh\n# not a heading\n```\n## B c\n"),
        ["a", "b-c"]
    );
}

#[test]
fn elisions_match_any_lines_and_the_rest_of_a_line() {
    let actual = ["title", "a = 1", "b = 2", "c = 3", "done in 0.21 s"];
    assert_eq!(
        first_mismatch(&["title", "...", "c = 3", "done in ..."], &actual),
        None
    );
    assert_eq!(first_mismatch(&["title", "..."], &actual), None);
    assert_eq!(
        first_mismatch(&["title", "a = 2", "..."], &actual),
        Some(Mismatch {
            shown: 1,
            actual: Some("a = 1".into())
        })
    );
    assert_eq!(
        first_mismatch(&["title", "...", "d = 4"], &actual),
        Some(Mismatch {
            shown: 2,
            actual: None
        })
    );
    assert_eq!(
        first_mismatch(&["title", "a = 1"], &actual),
        Some(Mismatch {
            shown: 2,
            actual: Some("b = 2".into())
        })
    );
}

#[test]
fn blocks_are_found_by_their_info_string() {
    let text = "```console\n$ hopf paper\nout\n```\n```text\n$ hopf x\n```\n```console,no-run\n$ hopf y\n```\n";
    let mut skipped = 0;
    let blocks = console_blocks(Path::new("t.md"), text, &mut skipped).expect("valid");
    assert_eq!((blocks.len(), skipped), (1, 1));
    let steps = blocks[0].steps().expect("one command");
    assert_eq!(steps[0].command, "hopf paper");
    assert_eq!(steps[0].expected, vec![(3, "out".to_string())]);
    assert!(console_blocks(Path::new("t.md"), "```console,norun\n```\n", &mut skipped).is_err());
}

#[test]
fn out_paths_move_to_the_scratch_directory() {
    let words =
        arguments("hopf sweep --out out/sweep --param outer", Path::new("/s")).expect("plain");
    assert_eq!(
        words,
        ["hopf", "sweep", "--out", "/s/out/sweep", "--param", "outer"]
    );
    assert!(arguments("hopf derive > d.txt", Path::new("/s")).is_err());
}
