//! Generated code compiled (rustc, cc) or run (python3) and compared with the in-process
//! evaluator at pseudo-random points; the checked-in generated file is kept fresh.

use std::path::Path;
use std::process::Command;

use crate::common::hopf;
use hopf_eval::compile::Evaluator;
use hopf_panel::formulas::{compile_panel, panel_formulas, Formulas};

/// Deterministic points (p1, p2, r_t) spread over the physical range.
fn points() -> Vec<[f64; 3]> {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..8)
        .map(|_| [600.0 * next(), 0.01 + 5.0 * next(), -10.0 + 40.0 * next()])
        .collect()
}

/// In-process values: one row per point, one column per generated function.
fn expected(modes: usize) -> (Vec<String>, Vec<Vec<f64>>) {
    let outputs = panel_formulas(modes, Formulas::All).unwrap();
    let mut e = Evaluator::new(&compile_panel(&outputs).unwrap());
    let names = outputs.iter().map(|o| o.name.clone()).collect();
    let rows = points()
        .iter()
        .map(|p| {
            let mut out = vec![0.0; outputs.len()];
            e.evaluate(p, &mut out);
            out
        })
        .collect();
    (names, rows)
}

fn generated(lang: &str, modes: usize) -> String {
    let run = hopf(&[
        "codegen",
        "--lang",
        lang,
        "--modes",
        &modes.to_string(),
        "--what",
        "all",
    ]);
    assert_eq!(run.code, 0, "{}", run.stderr);
    run.stdout
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("hopf-codegen-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run_ok(cmd: &mut Command) -> String {
    let out = cmd.output().expect("the tool runs");
    assert!(
        out.status.success(),
        "{:?} failed: {}",
        cmd,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn compare(printed: &str, modes: usize) {
    let (names, rows) = expected(modes);
    let got: Vec<Vec<f64>> = printed
        .lines()
        .map(|l| {
            l.split_whitespace()
                .map(|x| x.parse::<f64>().unwrap())
                .collect()
        })
        .collect();
    assert_eq!(got.len(), rows.len());
    for (g, w) in got.iter().zip(&rows) {
        assert_eq!(g.len(), w.len());
        for ((gv, wv), name) in g.iter().zip(w).zip(&names) {
            let scale = wv.abs().max(1e-300);
            assert!(
                (gv - wv).abs() <= 1e-12 * scale,
                "{name}: generated {gv}, in-process {wv}"
            );
        }
    }
}

fn point_list(format: impl Fn(&[f64; 3]) -> String) -> String {
    points().iter().map(format).collect::<Vec<_>>().join(", ")
}

#[test]
fn generated_rust_compiles_alone_and_agrees() {
    for modes in [2, 3] {
        let code = generated("rust", modes);
        assert!(code.contains("pub fn hurwitz_delta3(p1: f64, p2: f64, r_t: f64) -> f64"));
        let (names, _) = expected(modes);
        let calls = names
            .iter()
            .map(|n| format!("{n}(p[0], p[1], p[2])"))
            .collect::<Vec<_>>()
            .join(", ");
        let pts = point_list(|p| format!("[{:?}, {:?}, {:?}]", p[0], p[1], p[2]));
        let main = format!(
            "\nfn main() {{\n    for p in [{pts}] {{\n        let v = [{calls}];\n        \
             println!(\"{{}}\", v.iter().map(|x| format!(\"{{x:e}}\")).collect::<Vec<_>>().join(\" \"));\n    }}\n}}\n"
        );
        let dir = scratch(&format!("rust{modes}"));
        let src = dir.join("panel.rs");
        std::fs::write(&src, format!("{code}{main}")).unwrap();
        let bin = dir.join("panel");
        run_ok(
            Command::new("rustc")
                .args(["--edition", "2021", "-O", "-o"])
                .arg(&bin)
                .arg(&src),
        );
        compare(&run_ok(&mut Command::new(&bin)), modes);
        // And as printed, alone, as a library.
        let lib = dir.join("alone.rs");
        std::fs::write(&lib, &code).unwrap();
        run_ok(
            Command::new("rustc")
                .args(["--edition", "2021", "--crate-type", "lib", "--out-dir"])
                .arg(&dir)
                .arg(&lib),
        );
    }
}

#[test]
fn generated_c_compiles_and_agrees() {
    for modes in [2, 3] {
        let code = generated("c", modes);
        assert!(code.contains("double hurwitz_delta3(double p1, double p2, double r_t)"));
        let (names, _) = expected(modes);
        let pts = point_list(|p| format!("{{{:?}, {:?}, {:?}}}", p[0], p[1], p[2]));
        let prints: String = names
            .iter()
            .map(|n| format!("        printf(\"%.17g \", {n}(p[k][0], p[k][1], p[k][2]));\n"))
            .collect();
        let main = format!(
            "\n#include <stdio.h>\nint main(void) {{\n    const double p[][3] = {{{pts}}};\n    \
             for (int k = 0; k < {}; k++) {{\n{prints}        printf(\"\\n\");\n    }}\n    return 0;\n}}\n",
            points().len()
        );
        let dir = scratch(&format!("c{modes}"));
        let src = dir.join("panel.c");
        std::fs::write(&src, format!("{code}{main}")).unwrap();
        let bin = dir.join("panel");
        run_ok(
            Command::new("cc")
                .args(["-std=c99", "-O2", "-ffp-contract=off", "-o"])
                .arg(&bin)
                .arg(&src)
                .arg("-lm"),
        );
        compare(&run_ok(&mut Command::new(&bin)), modes);
    }
}

#[test]
fn generated_python_runs_with_the_standard_library_and_agrees() {
    for modes in [2, 3] {
        let code = generated("python", modes);
        assert!(code.contains("def hurwitz_delta3(p1, p2, r_t):"));
        let (names, _) = expected(modes);
        let dir = scratch(&format!("python{modes}"));
        std::fs::write(dir.join("panel.py"), &code).unwrap();
        let pts = point_list(|p| format!("({:?}, {:?}, {:?})", p[0], p[1], p[2]));
        let calls = names
            .iter()
            .map(|n| format!("panel.{n}(*p)"))
            .collect::<Vec<_>>()
            .join(", ");
        let script = format!(
            "import sys\nsys.path.insert(0, {:?})\nimport panel\nfor p in [{pts}]:\n    \
             print(' '.join(repr(float(v)) for v in [{calls}]))\n",
            dir.to_str().unwrap()
        );
        compare(
            &run_ok(Command::new("python3").arg("-c").arg(script)),
            modes,
        );
    }
}

#[test]
fn julia_and_latex_have_the_documented_shape() {
    let julia = generated("julia", 2);
    assert!(julia.contains("function hurwitz_delta3(p1, p2, r_t)"));
    assert!(julia.contains("function flutter_p1_cr(p1, p2, r_t)"));
    assert_eq!(
        julia.matches("\nend\n").count(),
        julia.matches("\nfunction ").count()
    );
    let latex = generated("latex", 2);
    assert!(latex.contains("\\begin{align*}") && latex.contains("\\end{align*}"));
    assert!(latex.contains("a_{4} &= 16 \\pi^{8}"));
    assert!(latex.contains(
        "\\omega_{\\mathrm{cr}} &= \\sqrt{\\frac{17}{2} \\pi^{4} - \\frac{5}{2} \\pi^{2} R_{T}}"
    ));
}

#[test]
fn flutter_formulas_need_two_modes() {
    let run = hopf(&[
        "codegen", "--lang", "c", "--modes", "3", "--what", "flutter",
    ]);
    crate::common::assert_input_error(&run, "2 modes only");
}

#[test]
fn the_checked_in_generated_file_is_fresh() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/panel/src/generated/panel_2mode.rs");
    let on_disk =
        std::fs::read_to_string(&path).expect("crates/panel/src/generated/panel_2mode.rs");
    assert_eq!(
        on_disk,
        generated("rust", 2),
        "regenerate with: cargo run --release -- codegen --lang rust --modes 2 --what all > crates/panel/src/generated/panel_2mode.rs"
    );
}
