//! The ISA 1976 atmosphere against published table values (ICAO / U.S. Standard Atmosphere 1976,
//! geopotential altitude; the layer-boundary values as tabulated, e.g. 22632.1 Pa at 11 km).

use hopf_panel::atmosphere::{standard_atmosphere, TOP};

/// (altitude m, temperature K, pressure Pa, density kg/m^3, speed of sound m/s), as printed.
const TABLE: [(f64, f64, f64, f64, f64); 5] = [
    (0.0, 288.15, 101_325.0, 1.2250, 340.294),
    (5_000.0, 255.65, 54_019.9, 0.736_116, 320.529),
    (11_000.0, 216.65, 22_632.1, 0.363_918, 295.070),
    (20_000.0, 216.65, 5_474.89, 0.088_035, 295.070),
    (32_000.0, 228.65, 868.019, 0.013_225, 303.131),
];

#[test]
fn matches_the_published_table() {
    for (h, t, p, rho, a) in TABLE {
        let s = standard_atmosphere(h).unwrap();
        let rel = |ours: f64, printed: f64| ((ours - printed) / printed).abs();
        assert!(
            (s.temperature - t).abs() < 1e-9,
            "T at {h} m: {}",
            s.temperature
        );
        // Six printed digits: half a unit in the sixth place is below 1e-5 relative.
        assert!(rel(s.pressure, p) < 1e-5, "p at {h} m: {}", s.pressure);
        assert!(rel(s.density, rho) < 4e-5, "rho at {h} m: {}", s.density);
        assert!(
            (s.speed_of_sound - a).abs() < 1e-3,
            "a at {h} m: {}",
            s.speed_of_sound
        );
    }
}

#[test]
fn is_continuous_at_the_layer_boundaries() {
    for h in [11_000.0, 20_000.0, 32_000.0] {
        let below = standard_atmosphere(h - 1e-6).unwrap();
        let above = standard_atmosphere(h + 1e-6).unwrap();
        assert!((below.pressure - above.pressure).abs() / below.pressure < 1e-9);
        assert!((below.temperature - above.temperature).abs() < 1e-6);
    }
}

#[test]
fn refuses_altitudes_outside_the_model() {
    for h in [-1.0, TOP + 1.0, f64::NAN, f64::INFINITY] {
        let e = standard_atmosphere(h).unwrap_err().to_string();
        assert!(e.contains("flow.altitude") && e.contains("47000"), "{e}");
    }
    assert!(standard_atmosphere(TOP).is_ok());
}
