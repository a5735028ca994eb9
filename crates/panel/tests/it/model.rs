//! The N-mode model against the paper's Eq. 9/22 (typed here) and the design conventions, and
//! the panel's fast derivation route against the Bareiss oracle.

use hopf_derive::{characteristic_coefficients, hurwitz_minors, hurwitz_minors_modular, Algorithm};
use hopf_panel::{derive_panel, PanelModel};
use hopf_poly::{Poly, PolyMatrix};

fn p(text: &str) -> Poly {
    Poly::parse(text).unwrap()
}

/// The paper's Eq. 22 as typed in `examples/panel-2mode.txt` (from the paper's text).
const EQ22: &str = include_str!("../../../../examples/panel-2mode.txt");

#[test]
fn two_mode_model_is_the_papers_eq22() {
    let model = PanelModel::new(2).unwrap();
    assert_eq!(model.jacobian(), PolyMatrix::parse_text(EQ22, &[]).unwrap());
    // Eq. 9's cubic terms.
    let f = model.cubic_forces();
    assert_eq!(f[0], p("3*pi^4*q1^3 + 12*pi^4*q1*q2^2"));
    assert_eq!(f[1], p("12*pi^4*q1^2*q2 + 48*pi^4*q2^3"));
}

#[test]
fn n_mode_model_follows_the_design_conventions() {
    let model = PanelModel::new(5).unwrap();
    let k = model.stiffness();
    for i in 1..=5i64 {
        for j in 1..=5i64 {
            let expected = if i == j {
                p(&format!("{}*pi^4 - R_T*{}*pi^2", i.pow(4), i * i))
            } else {
                let odd = (i + j) % 2 == 1;
                let c = if odd { 4 * i * j } else { 0 };
                // The aerodynamic term enters K with the sign of the weak form: +p1 * int(phi_j' phi_i).
                p(&format!("{c}/({})*p1", i * i - j * j))
            };
            assert_eq!(
                k.get(i as usize - 1, j as usize - 1),
                &expected,
                "K[{i}][{j}]"
            );
        }
    }
    assert!(PanelModel::new(0).is_err());
    assert!(PanelModel::new(hopf_panel::MAX_MODEL_MODES + 1).is_err());
}
#[test]
fn modular_minors_equal_bareiss_on_the_panel() {
    for modes in 1..=4 {
        let a = characteristic_coefficients(&PanelModel::new(modes).unwrap().jacobian()).unwrap();
        let oracle = hurwitz_minors(&a).unwrap();
        let fast = hurwitz_minors_modular(&a, &[])
            .unwrap()
            .expect("small grid");
        assert_eq!(fast, oracle, "N = {modes}");
    }
}

#[test]
fn the_fast_panel_route_equals_the_bareiss_route() {
    for modes in 1..=4 {
        let fast = derive_panel(modes, Algorithm::Modular).unwrap();
        let oracle = derive_panel(modes, Algorithm::Bareiss).unwrap();
        assert_eq!(fast.coefficients, oracle.coefficients, "N = {modes}");
        assert_eq!(fast.minors, oracle.minors, "N = {modes}");
    }
}
