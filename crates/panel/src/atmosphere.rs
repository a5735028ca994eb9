//! The ISA / U.S. Standard Atmosphere 1976 from sea level to 47 km geopotential altitude (the
//! troposphere and the three stratospheric layers): temperature, pressure, density and the speed
//! of sound from the hydrostatic equation with piecewise-linear temperature.

use crate::error::{Error, Result};

/// Standard gravity g0, m/s^2.
const G0: f64 = 9.80665;
/// Specific gas constant of air, R* / M0 = 8.31432 / 0.0289644, J/(kg K).
const R_AIR: f64 = 8.31432 / 0.028_964_4;
/// Ratio of specific heats of air.
const GAMMA: f64 = 1.4;
/// Sea-level temperature, K, and pressure, Pa.
const T0: f64 = 288.15;
const P0: f64 = 101_325.0;

/// Layer bases (geopotential altitude, m) and temperature gradients (K/m), up to `TOP`.
const LAYERS: [(f64, f64); 4] = [
    (0.0, -0.0065),
    (11_000.0, 0.0),
    (20_000.0, 0.001),
    (32_000.0, 0.0028),
];

/// Highest geopotential altitude of the model, m (the stratopause).
pub const TOP: f64 = 47_000.0;

/// The state of the standard atmosphere at one altitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Atmosphere {
    /// Temperature, K.
    pub temperature: f64,
    /// Pressure, Pa.
    pub pressure: f64,
    /// Density, kg/m^3.
    pub density: f64,
    /// Speed of sound, m/s.
    pub speed_of_sound: f64,
}

/// The standard atmosphere at geopotential altitude `altitude` (m), from 0 to [`TOP`].
pub fn standard_atmosphere(altitude: f64) -> Result<Atmosphere> {
    if !(0.0..=TOP).contains(&altitude) {
        return Err(Error::OutOfRange {
            name: "flow.altitude".into(),
            value: altitude,
            allowed: format!(
                "from 0 to {TOP} m (geopotential), the range of the ISA 1976 model here (troposphere and stratosphere)"
            ),
        });
    }
    let (mut t, mut p) = (T0, P0);
    for (i, &(base, lapse)) in LAYERS.iter().enumerate() {
        let top = LAYERS.get(i + 1).map_or(TOP, |l| l.0);
        (t, p) = layer(t, p, lapse, altitude.min(top) - base);
        if altitude <= top {
            break;
        }
    }
    Ok(state(t, p))
}

/// Temperature and pressure `h` metres above a layer base at `(t, p)` with gradient `lapse`.
fn layer(t: f64, p: f64, lapse: f64, h: f64) -> (f64, f64) {
    if lapse == 0.0 {
        (t, p * (-G0 * h / (R_AIR * t)).exp())
    } else {
        let t_h = t + lapse * h;
        (t_h, p * (t_h / t).powf(-G0 / (R_AIR * lapse)))
    }
}

fn state(temperature: f64, pressure: f64) -> Atmosphere {
    Atmosphere {
        temperature,
        pressure,
        density: pressure / (R_AIR * temperature),
        speed_of_sound: (GAMMA * R_AIR * temperature).sqrt(),
    }
}
