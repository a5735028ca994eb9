//! The multi-modular Hurwitz minors against the Bareiss oracle.

use hopf_derive::{
    characteristic_coefficients, hurwitz_minors, hurwitz_minors_modular, PanelModel,
};
use hopf_poly::PolyMatrix;

#[test]
fn modular_minors_equal_bareiss_on_the_panel() {
    for modes in 1..=4 {
        let a = characteristic_coefficients(&PanelModel::new(modes).unwrap().jacobian()).unwrap();
        let oracle = hurwitz_minors(&a).unwrap();
        let t = std::time::Instant::now();
        let fast = hurwitz_minors_modular(&a).unwrap().expect("small grid");
        eprintln!("N={modes} {:?}", t.elapsed());
        assert_eq!(fast, oracle, "N = {modes}");
    }
}

#[test]
fn modular_minors_equal_bareiss_on_a_general_matrix() {
    let m = PolyMatrix::parse_text("x, 1, 0\n-y, 2*x - 1/3, z\n3, y^2, -z + x", &[]).unwrap();
    let a = characteristic_coefficients(&m).unwrap();
    assert_eq!(
        hurwitz_minors_modular(&a).unwrap().unwrap(),
        hurwitz_minors(&a).unwrap()
    );
}

#[test]
fn the_fast_panel_route_equals_the_bareiss_route() {
    use hopf_derive::{derive_panel, Algorithm};
    for modes in 1..=4 {
        let fast = derive_panel(modes, Algorithm::Modular).unwrap();
        let oracle = derive_panel(modes, Algorithm::Bareiss).unwrap();
        assert_eq!(fast.coefficients, oracle.coefficients, "N = {modes}");
        assert_eq!(fast.minors, oracle.minors, "N = {modes}");
    }
}
