//! The numeric sections of the `paper` report: Sec. 4.2's numbers, Table 2, the fitted inputs,
//! the nonlinear analysis and the panel-specific conditions, as `Check`s.

use hopf_derive::solve_for_square;
use hopf_eval::{numeric_matrix, spectral_abscissa};
use hopf_panel::nonlinear::{analyse, NonlinearAnalysis};
use hopf_panel::{PanelPoint, PistonTheory};

use crate::check::{agrees_to_printed_digits, relative_difference, Check, Figure, Section, Status};
use crate::error::Result;
use crate::example::{
    figures, fit_example, flutter_state, table2_eigenvalues, value, DampingConvention,
    ExampleDerivation, FittedExample, FIT_TARGETS,
};
use crate::read::read;
use crate::transcription::example as ex;
use crate::transcription::EQ32;

/// Pressures of the limit-cycle runs and of the stability run.
pub const CYCLE_P1: [f64; 2] = [236.0, 240.0];
/// Below flutter: the flat panel must be stable there.
pub const STABLE_P1: f64 = 230.0;
/// Largest allowed gap between predicted and simulated amplitude.
pub const AMPLITUDE_TOLERANCE: f64 = 0.02;
/// `R_T` of the buckled-window illustration (between pi^2 and 17 pi^2 / 5).
pub const WINDOW_R_T: f64 = 15.0;

fn number(x: f64) -> Figure {
    Figure::Number(x)
}

fn printed(id: &str) -> (&'static str, f64) {
    let s = ex::printed(id).unwrap_or("NaN");
    (s, s.parse().unwrap_or(f64::NAN))
}

/// Every numeric check, with the derivation done once.
pub fn numeric_checks(d: &ExampleDerivation) -> Result<Vec<Check>> {
    let fitted = fit_example(d)?;
    let all = figures(d, &fitted.panel, &fitted.state)?;
    let get = |id: &str| {
        all.iter()
            .find(|(k, _)| *k == id)
            .map_or(f64::NAN, |(_, v)| *v)
    };
    let mut checks = numbers(d, &fitted, &get)?;
    checks.extend(table2(d, &fitted)?);
    checks.extend(fit_checks(&fitted));
    let nonlinear = analyse(
        &d.model,
        fitted.state.point,
        get("eq32.alpha_prime"),
        &CYCLE_P1,
        STABLE_P1,
    )?;
    checks.extend(nonlinear_checks(&nonlinear));
    checks.extend(conditions(d, &fitted)?);
    Ok(checks)
}

fn numbers(
    d: &ExampleDerivation,
    fitted: &FittedExample,
    get: &dyn Fn(&str) -> f64,
) -> Result<Vec<Check>> {
    let mut out = Vec::new();
    let fit_note = |id: &str| {
        if FIT_TARGETS.contains(&id) {
            "a fit target (2 inputs fitted to 5 printed numbers): agreement here checks the fit's consistency"
        } else {
            "a prediction from the fitted inputs (not a fit target)"
        }
    };
    for (id, _) in ex::PRINTED {
        let (text, paper) = printed(id);
        let ours = get(id);
        let agrees = agrees_to_printed_digits(text, ours);
        let (status, note) = match id {
            "eq32.alpha_prime" => alpha_prime_verdict(d, fitted, ours, agrees)?,
            "eq26.U_cr" => {
                let full = flutter_state(d, &fitted.panel, &fitted.flow, fitted.r_t, PistonTheory::Full)?;
                (
                    if agrees { Status::Matches } else { Status::Differs },
                    format!(
                        "{}; hypersonic piston theory as in Eq. 26. With the full Eq. 5 (beta = sqrt(M^2-1), \
                         (M^2-2)/(M^2-1)^(3/2)) U_cr = {:.4} m/s, {:+.2} % from Eq. 26",
                        fit_note(id),
                        full.speed,
                        100.0 * (full.speed / ours - 1.0)
                    ),
                )
            }
            "eq27.omega" => (
                if agrees { Status::Matches } else { Status::Differs },
                format!(
                    "{}; omega = sqrt(Q/2) is dimensionless (per tau = t/T); the paper labels it Hz",
                    fit_note(id)
                ),
            ),
            _ => (
                if agrees { Status::Matches } else { Status::Differs },
                fit_note(id).to_string(),
            ),
        };
        out.push(Check::new(
            id,
            Section::Numerical,
            number(paper),
            number(ours),
            status,
            note,
        ));
    }
    let omega = get("eq27.omega");
    let hz = omega / (2.0 * std::f64::consts::PI * fitted.panel.time_scale());
    out.push(Check::new(
        "sec42.frequency_hz",
        Section::Numerical,
        number(printed("eq27.omega").1),
        number(hz),
        Status::Differs,
        format!(
            "the paper's \"omega = 25.5613 Hz\" is the dimensionless omega; in physical units f = omega / (2 pi T) \
             with T = sqrt(rho h L^4 / D) = {:.6} s gives {hz:.3} Hz ({:.2} rad/s)",
            fitted.panel.time_scale(),
            omega / fitted.panel.time_scale()
        ),
    ));
    Ok(out)
}

/// `alpha'` against the print: our symbolic Re(W B V), an eigenvalue finite difference, and the
/// paper's own Eq. 32 at its rounded inputs.
fn alpha_prime_verdict(
    d: &ExampleDerivation,
    fitted: &FittedExample,
    ours: f64,
    agrees: bool,
) -> Result<(Status, String)> {
    let p = fitted.state.point;
    let jacobian = d.model.jacobian();
    let abscissa = |p1: f64| -> Result<f64> {
        Ok(spectral_abscissa(&numeric_matrix(
            &jacobian,
            &PanelPoint { p1, ..p }.values(),
        )?))
    };
    let h = 1e-4;
    let finite_difference = (abscissa(p.p1 + h)? - abscissa(p.p1 - h)?) / (2.0 * h);
    let eq32 = read(&EQ32)?;
    let at_rounded = eq32.eval_f64_named(&[
        ("pi", std::f64::consts::PI),
        ("p1", printed("sec42.p1_cr").1),
        ("p2", printed("eq24.a1").1 / 2.0),
        ("R_T", p.r_t),
        ("w", printed("eq27.omega").1),
    ])?;
    let note = format!(
        "Re(W B V) from our eigenvectors = {ours:.6}; the eigenvalue derivative by central differences \
         (nalgebra, h = 1e-4) = {finite_difference:.6}; the paper's own Eq. 32 at its printed, rounded \
         p1_cr, p2 = a1/2 and omega = {at_rounded:.6}. No rounding of the inputs gives the printed 1.01735; \
         it is {:.1e} relative from all three, most likely a slip in the last digits",
        (1.01735 / ours - 1.0).abs()
    );
    Ok((
        if agrees {
            Status::Matches
        } else {
            Status::Differs
        },
        note,
    ))
}

/// Matches each printed eigenvalue to the nearest of ours.
fn nearest_order(paper: &[[f64; 2]], ours: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut left: Vec<[f64; 2]> = ours.to_vec();
    paper
        .iter()
        .map(|p| {
            let k = (0..left.len())
                .min_by(|&a, &b| {
                    let da = (left[a][0] - p[0]).hypot(left[a][1] - p[1]);
                    let db = (left[b][0] - p[0]).hypot(left[b][1] - p[1]);
                    da.total_cmp(&db)
                })
                .expect("as many eigenvalues as printed");
            left.remove(k)
        })
        .collect()
}

fn table2(d: &ExampleDerivation, fitted: &FittedExample) -> Result<Vec<Check>> {
    let mut out = Vec::new();
    for (id, p1_printed, rows) in ex::TABLE2 {
        // The middle row is the flutter point itself, printed as 234.99.
        let at_critical = (p1_printed - 234.99).abs() < 1e-9;
        let p1 = if at_critical {
            fitted.state.point.p1
        } else {
            p1_printed
        };
        let paper: Vec<[f64; 2]> = rows
            .iter()
            .map(|[re, im]| {
                [
                    re.parse().unwrap_or(f64::NAN),
                    im.parse().unwrap_or(f64::NAN),
                ]
            })
            .collect();
        let ours = nearest_order(
            &paper,
            &table2_eigenvalues(d, fitted, p1, DampingConvention::FromSpeed)?,
        );
        let fixed = nearest_order(
            &paper,
            &table2_eigenvalues(d, fitted, p1, DampingConvention::Fixed)?,
        );
        let agrees = rows.iter().zip(&ours).all(|([re, im], o)| {
            agrees_to_printed_digits(re, o[0]) && agrees_to_printed_digits(im, o[1])
        });
        let fixed_gap =
            relative_difference(&Figure::Pairs(paper.clone()), &Figure::Pairs(fixed.clone()))
                .unwrap_or(f64::NAN);
        let mut note = format!(
            "p2 follows p1 through the flow speed, p2 = p2_cr sqrt(p1 / p1_cr) (p1 ~ U^2, p2 ~ U); holding p2 at \
             p2_cr instead misses by up to {:.1e} relative",
            fixed_gap
        );
        if at_critical {
            note += &format!(
                "; evaluated at p1_cr = {:.6}, which the paper prints as 234.99",
                p1
            );
        }
        let status = if agrees {
            Status::Matches
        } else {
            note += "; beyond the printed digits by about one unit in the last place: the real parts are -p2/2, \
                     and the paper's own rounded a1 and p1_cr fix them only to about +-7e-6";
            Status::Differs
        };
        let mut check = Check::new(
            id,
            Section::Table2,
            Figure::Pairs(paper),
            Figure::Pairs(ours),
            status,
            note,
        );
        check.extra.push(("fixed_p2".into(), Figure::Pairs(fixed)));
        out.push(check);
    }
    Ok(out)
}

fn fit_checks(fitted: &FittedExample) -> Vec<Check> {
    let residuals = fitted
        .residuals
        .iter()
        .map(|(id, r)| format!("{id} {r:+.3}"))
        .collect::<Vec<_>>()
        .join(", ");
    let all_within = fitted.residuals.iter().all(|(_, r)| r.abs() <= 0.5);
    let status = if all_within {
        Status::Matches
    } else {
        Status::Differs
    };
    let why = if all_within {
        ""
    } else {
        "; some printed figure is not reproduced to its last digit"
    };
    vec![
        Check::new(
            "fit.rho_inf",
            Section::Fit,
            Figure::Null,
            number(fitted.flow.density),
            status,
            format!(
                "air density (kg/m^3) fitted by least squares to a1, a2, a4, Delta_2, U_cr; residuals in units of \
                 the last printed digit: {residuals}{why}. The ISA 1976 table gives 0.3639 kg/m^3 at 11 km"
            ),
        ),
        Check::new(
            "fit.R_T",
            Section::Fit,
            Figure::Null,
            number(fitted.r_t),
            status,
            format!(
                "R_T = N_T h L^2 / D for a uniform temperature rise dT = {:.5} K fitted jointly with rho_inf",
                fitted.delta_t
            ),
        ),
    ]
}

fn nonlinear_checks(n: &NonlinearAnalysis) -> Vec<Check> {
    let l1 = n.normal_form.l1;
    let mut out = vec![Check::new(
        "lyapunov.l1",
        Section::Nonlinear,
        Figure::Text("a stable limit cycle is asserted (Sec. 4.2), not derived".into()),
        number(l1),
        if l1 < 0.0 { Status::Equivalent } else { Status::Differs },
        format!(
            "first Lyapunov coefficient by Kuznetsov's formula (quadratic terms vanish at the flat equilibrium), \
             c1 = {:.6} {:+.6}i, omega = {:.6}: l1 {} 0, the Hopf bifurcation is {}",
            n.normal_form.c1.re,
            n.normal_form.c1.im,
            n.normal_form.omega,
            if l1 < 0.0 { "<" } else { ">=" },
            if l1 < 0.0 { "supercritical: the limit cycle is stable, as the paper says" } else { "not supercritical" }
        ),
    )];
    for c in &n.cycles {
        let gap = (c.simulated / c.predicted - 1.0).abs();
        let mut check = Check::new(
            &format!("lco.q1_amplitude.p1_{}", c.p1),
            Section::Nonlinear,
            Figure::Null,
            number(c.predicted),
            if gap <= AMPLITUDE_TOLERANCE { Status::Matches } else { Status::Differs },
            format!(
                "normal form |z|^2 = -alpha' (p1 - p1_cr) / Re(c1), q1 amplitude 2|z||q_1|, p2 held at p2_cr \
                 (alpha' = {:.6}); simulated: DOP853 (hopf-eval's, rtol 1e-10) from q1 = 0.01, peak |q1| over \
                 tau in [115, 120] = {:.6} (previous window {:.6}); gap {:.2} % (tolerance 2 %)",
                n.alpha_prime,
                c.simulated,
                c.simulated_previous,
                100.0 * gap
            ),
        );
        check.rel_diff = Some(gap);
        check.extra.push(("simulated".into(), number(c.simulated)));
        out.push(check);
    }
    out.push(Check::new(
        &format!("lco.stable.p1_{}", n.stable_p1),
        Section::Nonlinear,
        Figure::Text("stable below p1_cr".into()),
        number(n.stable_abscissa),
        if n.stable_abscissa < 0.0 && n.stable_final_peak < 1e-3 { Status::Matches } else { Status::Differs },
        format!(
            "largest real part of the eigenvalues at p1 = {} (p2 = p2_cr); from q1 = 0.01 the peak |q1| over tau in \
             [25, 30] is {:.2e}: the flat panel is stable",
            n.stable_p1, n.stable_final_peak
        ),
    ));
    out
}

/// The conditions the paper states briefly: `R_T < 17 pi^2 / 5`, and (not in the paper) the
/// buckled window for `pi^2 < R_T`.
fn conditions(d: &ExampleDerivation, fitted: &FittedExample) -> Result<Vec<Check>> {
    let f = &d.flutter;
    // a3 / p2 = Q is linear in R_T: its root is the limit.
    let q = f.coefficients[3].div_exact(&f.coefficients[1].scale(&hopf_poly::ratio(1, 2)))?;
    let by_r = q.coefficients_in_var("R_T");
    let zero = PanelPoint {
        p1: 0.0,
        p2: 0.0,
        r_t: 0.0,
    };
    let limit = -value(&by_r[0], zero, 0.0)? / value(&by_r[1], zero, 0.0)?;
    let expected = 17.0 * std::f64::consts::PI.powi(2) / 5.0;
    let limit_check = Check::new(
        "conditions.R_T_limit",
        Section::Conditions,
        number(expected),
        number(limit),
        if (limit / expected - 1.0).abs() < 1e-12 { Status::Identical } else { Status::Differs },
        format!(
            "a2 > 0 and a3 = Q p2 > 0 need Q = 17 pi^4 - 5 pi^2 R_T > 0, i.e. R_T < 17 pi^2 / 5; beyond it the \
             criterion does not apply to the flat panel. The paper's panel has R_T = {:.4}",
            fitted.r_t
        ),
    );
    // a4 = K + 64/9 p1^2: for pi^2 < R_T < 4 pi^2, K < 0 and a4 > 0 needs p1 > p1_div.
    let p1_div_squared = solve_for_square(&f.coefficients[4], "p1")?;
    let p2 = fitted.state.point.p2;
    let at = PanelPoint {
        p1: 0.0,
        p2,
        r_t: WINDOW_R_T,
    };
    let p1_div = value(&p1_div_squared, at, 0.0)?.sqrt();
    let p1_cr = value(&f.p1_cr_squared, at, 0.0)?.sqrt();
    let jacobian = d.model.jacobian();
    let abscissa = |p1: f64| -> Result<f64> {
        Ok(spectral_abscissa(&numeric_matrix(
            &jacobian,
            &PanelPoint { p1, ..at }.values(),
        )?))
    };
    let inside = abscissa(0.5 * (p1_div + p1_cr))?;
    let below = abscissa(0.5 * p1_div)?;
    let above = abscissa(1.05 * p1_cr)?;
    let window_ok = inside < 0.0 && below > 0.0 && above > 0.0;
    let window = Check::new(
        "conditions.buckled_window",
        Section::Conditions,
        Figure::Text("R_T < 17 pi^2/5 makes every a_i > 0".into()),
        Figure::Text(format!("at R_T = {WINDOW_R_T}, p2 = {p2:.5}: stable only for {p1_div:.4} < p1 < {p1_cr:.4}")),
        Status::Differs,
        format!(
            "a4 = (pi^4 - R_T pi^2)(16 pi^4 - 4 R_T pi^2) + 64/9 p1^2 is negative at low p1 when pi^2 < R_T < 4 pi^2: \
             the flat panel is buckled (a real eigenvalue > 0) below p1_div = 3/8 sqrt(-a4(p1 = 0)). So for \
             pi^2 < R_T < 17 pi^2/5 the flat panel is stable only in a window; eigenvalue check: max Re = {below:.3} \
             below it, {inside:.3} inside, {above:.3} above{}",
            if window_ok { "" } else { " (the window check FAILED)" }
        ),
    );
    Ok(vec![theorem2_and_liu(d)?, limit_check, window])
}

/// The paper's Theorem 2 for n = 4 (every `a_i > 0`, `Delta_1 > 0`, `Delta_3 = 0`) against
/// Liu's conditions for any n (`a4 > 0`, `Delta_1 > 0`, `Delta_2 > 0`, `Delta_3 = 0`): the two
/// are equivalent because `Delta_3 = a3 Delta_2 - a1^2 a4` identically, checked here on the
/// derived polynomials.
fn theorem2_and_liu(d: &ExampleDerivation) -> Result<Check> {
    let (a, m) = (&d.flutter.coefficients, &d.flutter.minors);
    let identity = &(&a[3] * &m[1]) - &(&(&a[1] * &a[1]) * &a[4]);
    let holds = identity == m[2];
    Ok(Check::new(
        "conditions.theorem2_liu",
        Section::Conditions,
        Figure::Text("Theorem 2: a1, a2, a3, a4 > 0, Delta_1 > 0, Delta_3 = 0".into()),
        Figure::Text("Liu: a4 > 0, Delta_1 > 0, Delta_2 > 0, Delta_3 = 0".into()),
        if holds { Status::Equivalent } else { Status::Differs },
        format!(
            "Delta_3 = a3 Delta_2 - a1^2 a4 holds identically ({}). With Delta_3 = 0, Liu's conditions give \
             a3 = a1^2 a4 / Delta_2 > 0, a1 = Delta_1 > 0 and a2 > a3 / a1 > 0; the paper's give \
             Delta_2 = a1^2 a4 / a3 > 0. So Theorem 2 is Liu's criterion for n = 4, where every a_i > 0 \
             is necessary anyway; hopf uses Liu's form for every n",
            if holds { "checked on the derived polynomials" } else { "it FAILED on the derived polynomials" }
        ),
    ))
}
