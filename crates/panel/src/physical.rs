//! A panel in physical units (Eq. 1-5): bending stiffness, time scale, `R_T`, and the
//! aerodynamic coefficients `p1(U)`, `p2(U)` by full or hypersonic piston theory.

use crate::error::{Error, NoFlutterSpeed, Result};

/// Material and geometry of the panel, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Panel {
    /// Young's modulus E, Pa.
    pub youngs_modulus: f64,
    /// Poisson's ratio mu.
    pub poisson_ratio: f64,
    /// Density rho, kg/m^3.
    pub density: f64,
    /// Coefficient of thermal expansion alpha, 1/K.
    pub thermal_expansion: f64,
    /// Length L, m.
    pub length: f64,
    /// Thickness h, m.
    pub thickness: f64,
}

/// The free stream, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Flow {
    /// Air density rho_inf, kg/m^3.
    pub density: f64,
    /// Speed of sound a_inf, m/s.
    pub speed_of_sound: f64,
    /// Mach number M (the unmatched analysis keeps it fixed while U varies).
    pub mach: f64,
}

/// Which form of Eq. 5 turns the flow into `p1`, `p2` (`"full"` or `"hypersonic"` in TOML).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PistonTheory {
    /// `beta = sqrt(M^2 - 1)` and `(M^2 - 2)/(M^2 - 1)^(3/2)` as in Eq. 5.
    Full,
    /// `beta ~ M` and `(M^2 - 2)/(M^2 - 1)^(3/2) ~ 1/M`: the approximation behind Eq. 26.
    Hypersonic,
}

impl PistonTheory {
    /// `(1/beta, g)` for Mach `m`: the factors of `p1` and `p2` in Eq. 5.
    fn factors(self, m: f64) -> (f64, f64) {
        match self {
            PistonTheory::Full => {
                let b2 = m * m - 1.0;
                (1.0 / b2.sqrt(), (m * m - 2.0) / b2.powf(1.5))
            }
            PistonTheory::Hypersonic => (1.0 / m, 1.0 / m),
        }
    }

    /// The Mach number the theory needs to be exceeded: 1 (supersonic flow) for both, and
    /// sqrt(2) for the full theory, below which Eq. 5's aerodynamic damping is not positive.
    pub fn minimum_mach(self) -> f64 {
        match self {
            PistonTheory::Full => std::f64::consts::SQRT_2,
            PistonTheory::Hypersonic => 1.0,
        }
    }

    /// What the Mach number must be under this theory, and why, for messages.
    pub fn mach_rule(self) -> &'static str {
        match self {
            PistonTheory::Full => {
                "above sqrt(2) = 1.4142 for full piston theory (below it the aerodynamic damping \
                 (M^2 - 2)/(M^2 - 1)^1.5 of Eq. 5 is not positive)"
            }
            PistonTheory::Hypersonic => {
                "above 1 for hypersonic piston theory (piston theory needs supersonic flow)"
            }
        }
    }

    /// Name used in reports.
    pub fn name(self) -> &'static str {
        match self {
            PistonTheory::Full => "full",
            PistonTheory::Hypersonic => "hypersonic",
        }
    }
}

impl Panel {
    /// Bending stiffness `D = E h^3 / (12 (1 - mu^2))`, N m.
    pub fn bending_stiffness(&self) -> f64 {
        self.youngs_modulus * self.thickness.powi(3) / (12.0 * (1.0 - self.poisson_ratio.powi(2)))
    }

    /// Time scale `T = sqrt(rho h L^4 / D)`, s: `tau = t / T`.
    pub fn time_scale(&self) -> f64 {
        (self.density * self.thickness * self.length.powi(4) / self.bending_stiffness()).sqrt()
    }

    /// `R_T = N_T h L^2 / D` with `N_T = E alpha dT / (1 - mu)` for a uniform rise `dT` (K).
    pub fn r_t(&self, delta_t: f64) -> f64 {
        delta_t * self.r_t_per_kelvin()
    }

    /// `dR_T / d(dT)`, 1/K.
    pub fn r_t_per_kelvin(&self) -> f64 {
        let n_t_per_k = self.youngs_modulus * self.thermal_expansion / (1.0 - self.poisson_ratio);
        n_t_per_k * self.thickness * self.length.powi(2) / self.bending_stiffness()
    }

    /// `(alpha, gamma)` with `p1 = alpha U^2` and `p2 = gamma U` (Eq. 5).
    pub fn aerodynamic_scales(&self, flow: &Flow, theory: PistonTheory) -> Result<(f64, f64)> {
        if flow.mach.is_nan() || flow.mach <= theory.minimum_mach() {
            return Err(Error::OutOfRange {
                name: "flow.mach".into(),
                value: flow.mach,
                allowed: theory.mach_rule().into(),
            });
        }
        let (inv_beta, g) = theory.factors(flow.mach);
        let d = self.bending_stiffness();
        let alpha = self.length.powi(3) * flow.density * inv_beta / d;
        let gamma =
            self.length.powi(2) * flow.density * g / (self.density * self.thickness * d).sqrt();
        Ok((alpha, gamma))
    }
}

/// Solves `p1(U)^2 = c0 + c2 p2(U)^2` for the flutter speed, with `p1 = alpha U^2`,
/// `p2 = gamma U`: the positive root `U^2` of `alpha^2 Y^2 - c2 gamma^2 Y - c0 = 0`.
pub fn flutter_speed(alpha: f64, gamma: f64, c0: f64, c2: f64) -> Result<f64> {
    let a = alpha * alpha;
    let b = c2 * gamma * gamma;
    let discriminant = b * b + 4.0 * a * c0;
    if discriminant.is_nan() || discriminant < 0.0 || a <= 0.0 {
        return Err(Error::NoFlutterSpeed(NoFlutterSpeed::NoRealRoot));
    }
    let y = (b + discriminant.sqrt()) / (2.0 * a);
    if y.is_nan() || y <= 0.0 {
        return Err(Error::NoFlutterSpeed(NoFlutterSpeed::NoPositiveRoot));
    }
    Ok(y.sqrt())
}
