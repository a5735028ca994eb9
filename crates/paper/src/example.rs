//! The numerical example of Sec. 4.2: the inputs the paper does not print (air density and
//! temperature rise) fitted to its printed numbers, then every printed number recomputed.

use hopf_eval::fit::least_squares;
use hopf_eval::{eigenvalues, numeric_matrix};
use hopf_panel::{
    flutter_speed, Flow, Panel, PanelModel, PanelPoint, PistonTheory, TwoModeFlutter,
};
use hopf_poly::Poly;

use crate::eigenvectors::{HopfEigenvectors, OMEGA};
use crate::error::Result;
use crate::transcription::example as ex;

/// The printed figures used as fit targets (2 unknowns, 5 data).
pub const FIT_TARGETS: [&str; 5] = ["eq24.a1", "eq24.a2", "eq24.a4", "eq25.Delta2", "eq26.U_cr"];

/// The aluminium panel of Table 1.
pub fn paper_panel() -> Panel {
    Panel {
        youngs_modulus: ex::YOUNGS_MODULUS,
        poisson_ratio: ex::POISSON_RATIO,
        density: ex::DENSITY,
        thermal_expansion: ex::THERMAL_EXPANSION,
        length: ex::LENGTH,
        thickness: ex::THICKNESS,
    }
}

/// The symbolic results the numbers are computed from.
#[derive(Clone, Debug)]
pub struct ExampleDerivation {
    /// The 2-mode closed forms.
    pub flutter: TwoModeFlutter,
    /// Eigenvectors and `alpha'` at the Hopf point.
    pub eigen: HopfEigenvectors,
    /// The 2-mode model.
    pub model: PanelModel,
}

impl ExampleDerivation {
    /// Derives everything once.
    pub fn new() -> Result<ExampleDerivation> {
        let flutter = TwoModeFlutter::derive()?;
        let eigen = HopfEigenvectors::derive(&flutter)?;
        Ok(ExampleDerivation {
            flutter,
            eigen,
            model: PanelModel::new(2)?,
        })
    }
}

/// Evaluates a derived polynomial at `(p1, p2, R_T, w)`.
pub fn value(p: &Poly, at: PanelPoint, omega: f64) -> Result<f64> {
    Ok(p.eval_f64_named(&[
        ("pi", std::f64::consts::PI),
        ("p1", at.p1),
        ("p2", at.p2),
        ("R_T", at.r_t),
        (OMEGA, omega),
    ])?)
}

/// The flutter point of a physical panel: speed and the dimensionless parameters there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlutterState {
    /// Flutter speed U_cr, m/s.
    pub speed: f64,
    /// `(p1_cr, p2 at U_cr, R_T)`.
    pub point: PanelPoint,
}

/// Solves `Delta_3 = 0` in U with `p1`, `p2` from Eq. 5 under `theory`.
pub fn flutter_state(
    d: &ExampleDerivation,
    panel: &Panel,
    flow: &Flow,
    r_t: f64,
    theory: PistonTheory,
) -> Result<FlutterState> {
    let by_p2 = d.flutter.p1_cr_squared.coefficients_in_var("p2");
    let at = PanelPoint {
        p1: 0.0,
        p2: 0.0,
        r_t,
    };
    let c0 = value(&by_p2[0], at, 0.0)?;
    let c2 = value(&by_p2[2], at, 0.0)?;
    let (alpha, gamma) = panel.aerodynamic_scales(flow, theory)?;
    let speed = flutter_speed(alpha, gamma, c0, c2)?;
    Ok(FlutterState {
        speed,
        point: PanelPoint {
            p1: alpha * speed * speed,
            p2: gamma * speed,
            r_t,
        },
    })
}

/// Every printed figure of Sec. 4.2 recomputed at a flutter state, by id.
pub fn figures(
    d: &ExampleDerivation,
    panel: &Panel,
    state: &FlutterState,
) -> Result<Vec<(&'static str, f64)>> {
    let p = state.point;
    let f = &d.flutter;
    let omega = value(&f.omega_squared, p, 0.0)?.sqrt();
    let alpha_prime = d.eigen.alpha_prime.eval_f64_named(&[
        ("pi", std::f64::consts::PI),
        ("p1", p.p1),
        ("p2", p.p2),
        ("R_T", p.r_t),
        (OMEGA, omega),
    ])?;
    let mut out = vec![("sec42.D", panel.bending_stiffness())];
    for (k, id) in ["eq24.a0", "eq24.a1", "eq24.a2", "eq24.a3", "eq24.a4"]
        .into_iter()
        .enumerate()
    {
        out.push((id, value(&f.coefficients[k], p, 0.0)?));
    }
    out.push(("eq25.Delta1", value(&f.minors[0], p, 0.0)?));
    out.push(("eq25.Delta2", value(&f.minors[1], p, 0.0)?));
    out.push(("eq26.U_cr", state.speed));
    out.push(("eq27.omega", omega));
    out.push(("eq32.alpha_prime", alpha_prime));
    out.push(("sec42.p1_cr", p.p1));
    Ok(out)
}

/// The fitted inputs and what they reproduce.
#[derive(Clone, Debug)]
pub struct FittedExample {
    /// The panel of Table 1.
    pub panel: Panel,
    /// The flow with the fitted air density.
    pub flow: Flow,
    /// Fitted uniform temperature rise, K.
    pub delta_t: f64,
    /// `R_T` from it.
    pub r_t: f64,
    /// Residuals of the fit targets, in units of their last printed digit.
    pub residuals: Vec<(&'static str, f64)>,
    /// The flutter state under the paper's (hypersonic) approximation.
    pub state: FlutterState,
}

/// One unit in the last printed place of `id` (e.g. 1e-4 for `1219.0157`).
fn printed_unit(id: &str) -> f64 {
    let decimals = ex::printed(id)
        .and_then(|s| s.split_once('.'))
        .map_or(0, |(_, frac)| frac.len());
    10f64.powi(-(decimals as i32))
}

fn printed_value(id: &str) -> f64 {
    ex::printed(id)
        .and_then(|s| s.parse().ok())
        .unwrap_or(f64::NAN)
}

/// Fits air density and temperature rise to the printed a1, a2, a4, Delta_2 and U_cr, each
/// residual in units of its last printed digit (hypersonic piston theory, as in Eq. 26).
pub fn fit_example(d: &ExampleDerivation) -> Result<FittedExample> {
    let panel = paper_panel();
    let flow_with = |density: f64| Flow {
        density,
        speed_of_sound: ex::SPEED_OF_SOUND,
        mach: ex::MACH,
    };
    let residuals = |x: &[f64; 2]| -> Result<Vec<f64>> {
        let state = flutter_state(
            d,
            &panel,
            &flow_with(x[0]),
            panel.r_t(x[1]),
            PistonTheory::Hypersonic,
        )?;
        let all = figures(d, &panel, &state)?;
        Ok(FIT_TARGETS
            .iter()
            .map(|id| {
                let ours = all
                    .iter()
                    .find(|(k, _)| k == id)
                    .map_or(f64::NAN, |(_, v)| *v);
                (ours - printed_value(id)) / printed_unit(id)
            })
            .collect())
    };
    // Start from the ISA density at 11 km and a fraction of a kelvin.
    let fit = least_squares(residuals, [0.36, 0.3])?;
    let [density, delta_t] = fit.parameters;
    let r_t = panel.r_t(delta_t);
    let state = flutter_state(
        d,
        &panel,
        &flow_with(density),
        r_t,
        PistonTheory::Hypersonic,
    )?;
    Ok(FittedExample {
        panel,
        flow: flow_with(density),
        delta_t,
        r_t,
        residuals: FIT_TARGETS.iter().copied().zip(fit.residuals).collect(),
        state,
    })
}

/// How `p2` follows `p1` away from the flutter point in Table 2.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DampingConvention {
    /// `p1 ~ U^2`, `p2 ~ U`: `p2 = p2_cr sqrt(p1 / p1_cr)` (both from the flow speed).
    FromSpeed,
    /// `p2` held at its flutter value.
    Fixed,
}

/// The eigenvalues with positive imaginary part of `A` at `p1` under a damping convention.
pub fn table2_eigenvalues(
    d: &ExampleDerivation,
    ex: &FittedExample,
    p1: f64,
    convention: DampingConvention,
) -> Result<Vec<[f64; 2]>> {
    let cr = ex.state.point;
    let p2 = match convention {
        DampingConvention::FromSpeed => cr.p2 * (p1 / cr.p1).sqrt(),
        DampingConvention::Fixed => cr.p2,
    };
    let m = numeric_matrix(
        &d.model.jacobian(),
        &PanelPoint {
            p1,
            p2,
            r_t: cr.r_t,
        }
        .values(),
    )?;
    Ok(eigenvalues(&m)
        .into_iter()
        .filter(|z| z.im > 0.0)
        .map(|z| [z.re, z.im])
        .collect())
}
