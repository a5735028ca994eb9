//! Physical panels: configurations, their checking, flutter speeds (unmatched and matched, the
//! buckled window), each checked against an independent computation; and a fuzz test of the
//! configuration and expression inputs.

use hopf_eval::{numeric_matrix, spectral_abscissa};
use hopf_panel::config::{Analysis, ConfigTable, PanelConfig};
use hopf_panel::si_flutter::{PanelFlutter, PanelSolver};
use hopf_panel::{criterion_r_t_bound, Error, Flow, Method, PanelModel, PanelPoint};
use proptest::prelude::*;

fn paper_text() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/paper.toml"
    ))
    .unwrap()
}

fn solve(text: &str, analysis: Analysis, method: Method) -> hopf_panel::Result<PanelFlutter> {
    let panel = PanelConfig::from_toml(text)?.resolve(analysis)?;
    PanelSolver::new(method, panel.modes)?.solve(&panel, analysis)
}

/// The largest real part of the eigenvalues at flow speed `u` and Mach `mach`.
fn abscissa(text: &str, u: f64, mach: f64) -> f64 {
    let panel = PanelConfig::from_toml(text)
        .unwrap()
        .resolve(Analysis::Matched)
        .unwrap();
    let flow = Flow {
        density: panel.air.density,
        speed_of_sound: panel.air.speed_of_sound,
        mach,
    };
    let (alpha, gamma) = panel.panel.aerodynamic_scales(&flow, panel.theory).unwrap();
    let jacobian = PanelModel::new(panel.modes).unwrap().jacobian();
    let at = PanelPoint {
        p1: alpha * u * u,
        p2: gamma * u,
        r_t: panel.r_t,
    };
    spectral_abscissa(&numeric_matrix(&jacobian, &at.values()).unwrap())
}

#[test]
fn the_paper_panel_flutters_at_the_papers_speed() {
    let f = solve(&paper_text(), Analysis::Unmatched, Method::Hurwitz).unwrap();
    // Eq. 26 as printed.
    assert!((f.speed - 1219.0157).abs() < 5e-5, "{}", f.speed);
    assert!(
        (f.frequency_hz - 53.0237).abs() < 1e-4,
        "{}",
        f.frequency_hz
    );
    assert!((f.dynamic_pressure - 0.5 * 0.36399866817 * f.speed * f.speed).abs() < 1e-6);
    assert!(f.divergence.is_none());
    // Full piston theory: part 2's 1206.59 m/s.
    let full = paper_text().replace("\"hypersonic\"", "\"full\"");
    let f = solve(&full, Analysis::Unmatched, Method::Hurwitz).unwrap();
    assert!((f.speed - 1206.59).abs() < 0.01, "{}", f.speed);
}

#[test]
fn the_flutter_speed_is_where_the_eigenvalues_cross() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/titanium.toml"
    ))
    .unwrap();
    let f = solve(&text, Analysis::Unmatched, Method::Hurwitz).unwrap();
    assert!(abscissa(&text, 0.999 * f.speed, 6.0) < 0.0);
    assert!(abscissa(&text, 1.001 * f.speed, 6.0) > 0.0);
    let by_eigenvalues = solve(&text, Analysis::Unmatched, Method::EigenBrent).unwrap();
    assert!(((f.speed - by_eigenvalues.speed) / f.speed).abs() < 1e-8);
    // Matched: U = M a at the flutter Mach number, which the eigenvalues confirm.
    let m = solve(&text, Analysis::Matched, Method::Hurwitz).unwrap();
    let a = 295.0696; // ISA speed of sound at 20 km, m/s
    assert!((m.speed / m.mach - a).abs() < 1e-3, "{}", m.speed / m.mach);
    assert!(abscissa(&text, 0.999 * m.speed, 0.999 * m.mach) < 0.0);
    assert!(abscissa(&text, 1.001 * m.speed, 1.001 * m.mach) > 0.0);
}

#[test]
fn a_buckled_panel_is_stable_only_in_its_window() {
    let text = paper_text().replace("delta_t = 0.31999890827", "delta_t = 0.6");
    let f = solve(&text, Analysis::Unmatched, Method::Hurwitz).unwrap();
    assert!(f.r_t > std::f64::consts::PI.powi(2));
    let d = f.divergence.expect("R_T > pi^2 has a divergence speed");
    assert!(d.speed < f.speed);
    assert!(
        abscissa(&text, 0.99 * d.speed, 5.0) > 0.0,
        "buckled below U_div"
    );
    assert!(
        abscissa(&text, 0.5 * (d.speed + f.speed), 5.0) < 0.0,
        "stable inside"
    );
    assert!(
        abscissa(&text, 1.01 * f.speed, 5.0) > 0.0,
        "flutter above U_cr"
    );
}

#[test]
fn beyond_the_coefficient_condition_the_criterion_does_not_apply() {
    let text = paper_text().replace("delta_t = 0.31999890827", "delta_t = 2.0");
    let e = PanelConfig::from_toml(&text)
        .unwrap()
        .resolve(Analysis::Unmatched)
        .unwrap_err();
    assert!(matches!(e, Error::CriterionDoesNotApply(_)), "{e}");
    assert!(e.to_string().contains("17 pi^2/5"));
}

#[test]
fn unknown_keys_and_wrong_types_name_the_key_and_line() {
    let text = paper_text().replace("mach = 5.0", "mach = 5.0\nmachh = 5.0");
    let e = PanelConfig::from_toml(&text).unwrap_err().to_string();
    let line = text.lines().position(|l| l.starts_with("machh")).unwrap() + 1;
    assert!(
        e.contains(&format!("line {line}")) && e.contains("flow.machh"),
        "{e}"
    );
    let text = paper_text().replace("mach = 5.0", "mach = \"5\"");
    let e = PanelConfig::from_toml(&text).unwrap_err().to_string();
    assert!(e.contains("flow.mach") && e.contains("invalid type"), "{e}");
}

/// The documented range of each numeric key, checked here independently of the code under test
/// (`None`: the key cannot be set on the paper's file without a conflict).
/// Whether the derived scales of the paper's panel with `key = v` are usable numbers: the
/// bending stiffness `D = E h^3 / (12 (1 - nu^2))` and the time scale `sqrt(rho h L^4 / D)`,
/// computed here from the example's values (E = 78.55 GPa, nu = 0.3, rho = 2710, L = 0.5 m,
/// h = 2 mm).
fn scales_usable(key: &str, v: f64) -> bool {
    let (mut e, mut nu, mut rho, mut l, mut h) = (78.55e9, 0.3, 2710.0, 0.5, 0.002);
    match key {
        "material.youngs_modulus" => e = v,
        "material.poisson_ratio" => nu = v,
        "material.density" => rho = v,
        "geometry.length" => l = v,
        "geometry.thickness" => h = v,
        _ => return true,
    }
    let d = e * h * h * h / (12.0 * (1.0 - nu * nu));
    let t = (rho * h * l * l * l * l / d).sqrt();
    d.is_finite() && d > 0.0 && t.is_finite() && t > 0.0
}

fn allowed(key: &str, v: f64) -> Option<bool> {
    let finite = v.is_finite() && scales_usable(key, v);
    Some(match key {
        "material.poisson_ratio" => finite && v > -1.0 && v < 0.5,
        // Thin plates only: thickness at most a tenth of the length (0.5 m and 2 mm here).
        "geometry.thickness" => finite && v > 0.0 && v <= 0.05,
        "geometry.length" => finite && v >= 0.02,
        "flow.mach" => finite && v > 1.0,
        "thermal.delta_t" => finite,
        "flow.altitude" | "thermal.r_t" => return None,
        _ => finite && v > 0.0,
    })
}

fn any_value() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        -10.0..10.0f64,
        any::<f64>(),
        1e-6..1e12f64,
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Any value for any key: an invalid panel is never solved, a valid one gives a finite,
    /// positive flutter speed or says there is none; nothing panics.
    #[test]
    fn no_result_for_an_invalid_panel(key in prop::sample::select(hopf_panel::config::NUMERIC_KEYS.map(|k| k.0).to_vec()), value in any_value()) {
        let table = ConfigTable::parse(&paper_text()).unwrap();
        let resolved = table.with_value(key, value).and_then(|c| c.resolve(Analysis::Unmatched));
        match (allowed(key, value), resolved) {
            (Some(false) | None, Ok(_)) => prop_assert!(false, "{key} = {value} was accepted"),
            (Some(true), Err(e)) => prop_assert!(matches!(e, Error::CriterionDoesNotApply(_)), "{key} = {value}: {e}"),
            (_, Err(_)) => {}
            (Some(true), Ok(panel)) => {
                prop_assert!(panel.r_t < criterion_r_t_bound(2).unwrap());
                let mut solver = PanelSolver::new(Method::Hurwitz, 2).unwrap();
                if let Ok(f) = solver.solve(&panel, Analysis::Unmatched) {
                    prop_assert!(f.speed.is_finite() && f.speed > 0.0);
                    prop_assert!(f.frequency_hz.is_finite() && f.frequency_hz > 0.0);
                    prop_assert!(f.p1_cr > 0.0 && f.p2_cr > 0.0);
                }
            }
        }
    }

    /// Random text in place of a value, or as the whole file: an error, never a panic.
    #[test]
    fn malformed_files_are_errors(key in prop::sample::select(vec!["mach", "length", "modes", "piston_theory", "delta_t"]), junk in "\\PC{0,12}", text in "\\PC{0,200}") {
        let base = paper_text();
        let line = base.lines().find(|l| l.starts_with(key)).unwrap().to_string();
        let broken = base.replace(&line, &format!("{key} = {junk}"));
        if let Ok(c) = PanelConfig::from_toml(&broken) {
            let _ = c.resolve(Analysis::Unmatched);
        }
        prop_assert!(PanelConfig::from_toml(&text).is_err());
    }

    /// Random expressions for the polynomial parser and the matrix reader: errors, never panics.
    #[test]
    fn malformed_expressions_are_errors(text in "[-+*/^()0-9a-z_.,\\n ]{0,60}") {
        let _ = hopf_poly::Poly::parse(&text);
        let _ = hopf_poly::PolyMatrix::parse_text(&text, &["lambda"]);
    }
}
