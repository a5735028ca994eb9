//! The symbolic checks of the paper: each transcribed equation against what the code derives.

use hopf_poly::{Poly, PolyMatrix, RationalFunction};

use hopf_derive::{real_and_imaginary, reduce, vanishes, SquareRule};
use hopf_panel::{PanelModel, TwoModeFlutter};

use crate::check::{Check, Figure, Section, Status};
use crate::eigenvectors::{hopf_rules, HopfEigenvectors, UNIT};
use crate::error::Result;
use crate::read::{read, read_matrix, read_poly};
use crate::transcription as paper;

fn text(s: impl Into<String>) -> Figure {
    Figure::Text(s.into())
}

fn symbolic(
    id: &str,
    paper: Figure,
    ours: Figure,
    holds: bool,
    ok: Status,
    note: &str,
    failed: &str,
) -> Check {
    let (status, note) = if holds {
        (ok, note.to_string())
    } else {
        (Status::Differs, failed.to_string())
    };
    Check::new(id, Section::Symbolic, paper, ours, status, note)
}

fn matrix_text(m: &PolyMatrix) -> String {
    (0..m.rows())
        .map(|r| {
            (0..m.cols())
                .map(|c| m.get(r, c).to_plain())
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// A transcribed matrix as typed, rows joined by `; `.
fn typed_rows(text: &str) -> String {
    text.lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|l| !l.is_empty())
        .collect::<Vec<_>>()
        .join("; ")
}

fn list_text(ps: &[Poly]) -> String {
    ps.iter().map(Poly::to_plain).collect::<Vec<_>>().join("; ")
}

/// Every symbolic check of the report, in paper order.
pub fn symbolic_checks() -> Result<Vec<Check>> {
    let model = PanelModel::new(2)?;
    let flutter = TwoModeFlutter::derive()?;
    let eigen = HopfEigenvectors::derive(&flutter)?;
    let mut checks = vec![
        eq9(&model)?,
        eq22(&model)?,
        eq24(&flutter)?,
        eq25(&flutter)?,
    ];
    checks.push(flutter_pressure(&model, &flutter)?);
    checks.extend(eq26(&flutter)?);
    checks.push(eq27(&flutter)?);
    checks.extend(eq28_29(&model, &flutter)?);
    checks.push(eq32(&model, &eigen)?);
    Ok(checks)
}

fn eq9(model: &PanelModel) -> Result<Check> {
    let k = read_matrix(paper::EQ9_STIFFNESS)?;
    let c = read_matrix(paper::EQ9_DAMPING)?;
    let f: Vec<Poly> = paper::EQ9_FORCES
        .iter()
        .map(|t| read_poly(t))
        .collect::<Result<_>>()?;
    let holds =
        model.stiffness() == &k && model.damping() == &c && model.cubic_forces() == f.as_slice();
    Ok(symbolic(
        "eq9",
        text(format!(
            "K = [{}], F = [{}]",
            typed_rows(paper::EQ9_STIFFNESS),
            paper::EQ9_FORCES.join("; ")
        )),
        text(format!(
            "K = [{}], F = [{}]",
            matrix_text(model.stiffness()),
            list_text(model.cubic_forces())
        )),
        holds,
        Status::Identical,
        "stiffness, damping and cubic terms from exact mode integrals of sin(i pi x) equal Eq. 9",
        "the mode integrals do not give Eq. 9",
    ))
}

fn eq22(model: &PanelModel) -> Result<Check> {
    let a = read_matrix(paper::EQ22)?;
    Ok(symbolic(
        "eq22",
        text(typed_rows(paper::EQ22)),
        text(matrix_text(&model.jacobian())),
        model.jacobian() == a,
        Status::Identical,
        "the 4x4 Jacobian of the 2-mode model at the flat equilibrium",
        "the model's Jacobian is not Eq. 22",
    ))
}

fn eq24(flutter: &TwoModeFlutter) -> Result<Check> {
    let printed: Vec<Poly> = paper::EQ24
        .iter()
        .map(|t| read_poly(t))
        .collect::<Result<_>>()?;
    Ok(symbolic(
        "eq24",
        text(paper::EQ24.join("; ")),
        text(list_text(&flutter.coefficients)),
        printed == flutter.coefficients,
        Status::Identical,
        "a0..a4 of det(lambda I - A), Berkowitz's algorithm",
        "the characteristic polynomial differs from Eq. 24",
    ))
}

fn eq25(flutter: &TwoModeFlutter) -> Result<Check> {
    let printed: Vec<Poly> = paper::EQ25
        .iter()
        .map(|t| read_poly(t))
        .collect::<Result<_>>()?;
    Ok(symbolic(
        "eq25",
        text(paper::EQ25.join("; ")),
        text(list_text(&flutter.minors[..3])),
        printed.as_slice() == &flutter.minors[..3],
        Status::Identical,
        "Delta_1..Delta_3 from one fraction-free Bareiss pass over the Hurwitz matrix",
        "the Hurwitz minors differ from Eq. 25",
    ))
}

/// `p1_cr^2` from `Delta_3 = 0`, checked against `(3/16)^2 ((k2 - k1)^2 + 2 Q p2^2)` built from
/// the model's own stiffness entries.
fn flutter_pressure(model: &PanelModel, flutter: &TwoModeFlutter) -> Result<Check> {
    let k1 = model.stiffness().get(0, 0);
    let k2 = model.stiffness().get(1, 1);
    let q = k1 + k2;
    let p2 = k1.var_named("p2");
    let expected = (&(k2 - k1).pow(2)? + &(&(&q * &p2.pow(2)?) * &q.integer(2)))
        .scale(&hopf_poly::ratio(9, 256));
    let even = flutter.minors[2]
        .coefficients_in_var("p1")
        .iter()
        .skip(1)
        .step_by(2)
        .all(Poly::is_zero);
    Ok(symbolic(
        "eq25.p1_cr",
        text("Delta_3 = 0 (Eq. 25); the paper solves it only through U_cr (Eq. 26)"),
        text(format!("p1_cr^2 = {}", flutter.p1_cr_squared)),
        even && flutter.p1_cr_squared == expected,
        Status::Equivalent,
        "Delta_3 depends on p1 only through p1^2, so Delta_3 = 0 gives p1_cr = (3/16) sqrt((k2-k1)^2 + 2 Q p2^2) \
         with k1 = pi^4 - R_T pi^2, k2 = 16 pi^4 - 4 R_T pi^2, Q = k1 + k2 = 17 pi^4 - 5 pi^2 R_T",
        "Delta_3 = 0 does not give the expected p1_cr^2",
    ))
}

/// Eq. 26: the transcribed `U_cr^2 = A + B sqrt(N)` solves our `Delta_3 = 0` once `p1` and `p2`
/// are written in `U` with `beta = M` and `g = 1/M`; the printed `p1_cr` omits `D`.
fn eq26(flutter: &TwoModeFlutter) -> Result<Vec<Check>> {
    let rf = |t: &'static str| {
        read(&paper::Formula {
            text: t,
            definitions: &[],
        })
    };
    let approx = |f: RationalFunction| -> Result<RationalFunction> {
        let f = f
            .substitute_by("beta", &rf("M")?)?
            .substitute_by("g", &rf("1/M")?)?;
        Ok(f)
    };
    let p1 = approx(rf(paper::EQ5_P1)?)?;
    let p2 = approx(rf(paper::EQ5_P2)?)?;
    // Delta_3 / p2^2 = 0  <=>  p1^2 - p1_cr^2(p2) = 0, as a rational function of U.
    let condition = RationalFunction::from_poly(
        &flutter.p1_cr_squared.var_named("p1").pow(2)? - &flutter.p1_cr_squared,
    )
    .substitute_by("p1", &p1)?
    .substitute_by("p2", &p2)?;
    let s_rule = [SquareRule::new("s", read_poly("rho*h*D")?)];
    let numerator = reduce(condition.numerator(), &s_rule)?;
    let by_u = numerator.coefficients_in_var("U");
    let quadratic_in_u_squared = by_u.len() == 5 && by_u[1].is_zero() && by_u[3].is_zero();
    let (a, b, c) = (&by_u[4], &by_u[2], &by_u[0]);
    let first = rf(paper::EQ26_FIRST)?;
    let coefficient = rf(paper::EQ26_SQRT_COEFFICIENT)?;
    let n = rf(paper::EQ26_N)?;
    let to_rf = |p: &Poly| RationalFunction::from_poly(p.clone());
    // Y = A + B sqrt(N) is a root of a Y^2 + b Y + c iff -2A a = b and (A^2 - B^2 N) a = c.
    let sum_ok = first.mul(&to_rf(a))?.mul(&rf("-2")?)? == to_rf(b);
    let product_ok = first
        .pow(2)?
        .sub(&coefficient.pow(2)?.mul(&n)?)?
        .mul(&to_rf(a))?
        == to_rf(c);
    let holds = quadratic_in_u_squared && sum_ok && product_ok;
    let identity = symbolic(
        "eq26",
        text(format!("U_cr^2 = {} + {} * sqrt(N), N = {}", paper::EQ26_FIRST, paper::EQ26_SQRT_COEFFICIENT, paper::EQ26_N)),
        text("the larger root U^2 of Delta_3(p1(U), p2(U)) = 0 with p1 = L^3 rho_inf U^2/(D M), p2 = L^2 rho_inf U/(M sqrt(rho h D))"),
        holds,
        Status::Equivalent,
        "identical to our solution of Delta_3 = 0 in U, but only under the approximations of Eq. 5: \
         beta = sqrt(M^2-1) ~ M and (M^2-2)/(M^2-1)^(3/2) ~ 1/M (checked symbolically: sum and product of the roots)",
        "Eq. 26 does not solve Delta_3 = 0 even under the approximations",
    );
    let printed_p1 = rf(paper::EQ26_P1_AS_PRINTED)?;
    let p1_typo = Check::new(
        "eq26.p1_printed",
        Section::Symbolic,
        text(format!("p1_cr = {}", paper::EQ26_P1_AS_PRINTED)),
        text(format!("p1 = {p1}")),
        if printed_p1 == p1 { Status::Identical } else { Status::Differs },
        "the text after Eq. 26 prints p1_cr = L^3 rho_inf U_cr^2 / M; Eq. 5 (with beta ~ M) gives \
         L^3 rho_inf U^2 / (D M): the printed form drops the bending stiffness D (a typo; with D the \
         numbers of Sec. 4.2 come out)",
    );
    Ok(vec![identity, p1_typo])
}

fn eq27(flutter: &TwoModeFlutter) -> Result<Check> {
    let printed = read(&paper::EQ27)?;
    let same_as_theorem3 = printed == flutter.omega_squared_theorem3;
    let rules = flutter.hopf_point_rules();
    let on_flutter = RationalFunction::new(
        reduce(printed.numerator(), &rules)?,
        printed.denominator().clone(),
    )?;
    let q_half = flutter.coefficients[3].div_exact(&flutter.coefficients[1])?;
    let holds = same_as_theorem3
        && on_flutter == RationalFunction::from_poly(flutter.omega_squared.clone())
        && flutter.omega_squared == q_half;
    Ok(symbolic(
        "eq27",
        text(format!("omega^2 = {}", paper::EQ27.text)),
        text(format!("omega^2 = {} = a3/a1 = Q/2", flutter.omega_squared)),
        holds,
        Status::Equivalent,
        "Eq. 27 is Theorem 3 (Delta_1/Delta_2 * a4) exactly; on Delta_3 = 0, substituting p1^2 = p1_cr^2 \
         reduces it to Q/2 = (17 pi^4 - 5 pi^2 R_T)/2 = a3/a1: the flutter frequency depends on neither p1 nor p2",
        "Eq. 27 does not reduce to Q/2 on Delta_3 = 0",
    ))
}

/// `W A = i w W`, `A V = i w V`, `W V = 1` at the Hopf point, for the transcribed W and V.
fn eq28_29(model: &PanelModel, flutter: &TwoModeFlutter) -> Result<Vec<Check>> {
    let w: Vec<RationalFunction> = paper::EQ28_W.iter().map(read).collect::<Result<_>>()?;
    let v: Vec<RationalFunction> = paper::EQ29_V.iter().map(read).collect::<Result<_>>()?;
    let a = model.jacobian();
    let rules = hopf_rules(flutter, a.get(0, 0));
    let i_w = RationalFunction::parse("I*w")?;
    let entry = |r: usize, c: usize| RationalFunction::from_poly(a.get(r, c).clone());
    let mut left_ok = true;
    let mut right_ok = true;
    for j in 0..4 {
        let mut wa = RationalFunction::parse("0")?;
        let mut av = RationalFunction::parse("0")?;
        for k in 0..4 {
            wa = wa.add(&w[k].mul(&entry(k, j))?)?;
            av = av.add(&entry(j, k).mul(&v[k])?)?;
        }
        left_ok &= vanishes(&wa.sub(&i_w.mul(&w[j])?)?, &rules)?;
        right_ok &= vanishes(&av.sub(&i_w.mul(&v[j])?)?, &rules)?;
    }
    let mut wv = RationalFunction::parse("0")?;
    for k in 0..4 {
        wv = wv.add(&w[k].mul(&v[k])?)?;
    }
    let normalised = vanishes(&wv.sub(&RationalFunction::parse("1")?)?, &rules)?;
    let conditions =
        "at the Hopf point: I^2 = -1, w^2 = Q/2 (Eq. 27), p1^2 = p1_cr^2 (Delta_3 = 0); \
                      residuals reduced to normal form and found to be zero";
    Ok(vec![
        symbolic(
            "eq28",
            text(format!(
                "W = ({})",
                paper::EQ28_W
                    .iter()
                    .map(|f| f.text)
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
            text("W A - i w W = 0 and W V = 1, checked symbolically"),
            left_ok && normalised,
            Status::Equivalent,
            conditions,
            &format!(
                "W A = i w W holds: {left_ok}; W V = 1 holds: {normalised} (at the Hopf point)"
            ),
        ),
        symbolic(
            "eq29",
            text(format!(
                "V = ({})",
                paper::EQ29_V
                    .iter()
                    .map(|f| f.text)
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
            text("A V - i w V = 0 checked symbolically"),
            right_ok,
            Status::Equivalent,
            conditions,
            "A V = i w V fails at the Hopf point",
        ),
    ])
}

/// Eq. 32 against `Re(W B V)` from the paper's W, V, against ours (adjugate eigenvectors), and
/// B against `dA/dp1`.
fn eq32(model: &PanelModel, eigen: &HopfEigenvectors) -> Result<Check> {
    let printed = read(&paper::EQ32)?;
    let b_printed = read_matrix(paper::EQ29_B)?;
    let b_ok = b_printed == model.jacobian_derivative_p1();
    let rules = &eigen.rules;
    let w: Vec<RationalFunction> = paper::EQ28_W.iter().map(read).collect::<Result<_>>()?;
    let v: Vec<RationalFunction> = paper::EQ29_V.iter().map(read).collect::<Result<_>>()?;
    let mut wbv = RationalFunction::parse("0")?;
    for (r, wr) in w.iter().enumerate() {
        for (c, vc) in v.iter().enumerate() {
            let e = b_printed.get(r, c);
            if !e.is_zero() {
                wbv = wbv.add(&wr.mul(&RationalFunction::from_poly(e.clone()))?.mul(vc)?)?;
            }
        }
    }
    let (re_paper_vectors, _) = real_and_imaginary(&wbv, UNIT, rules)?;
    let same = |x: &RationalFunction, y: &RationalFunction| -> Result<bool> {
        let cross = x.numerator().checked_mul(y.denominator())?
            - y.numerator().checked_mul(x.denominator())?;
        Ok(reduce(&cross, rules)?.is_zero())
    };
    let formula_vs_vectors = same(&printed, &re_paper_vectors)?;
    let vectors_vs_ours = same(&re_paper_vectors, &eigen.alpha_prime)?;
    let holds = b_ok && formula_vs_vectors && vectors_vs_ours;
    let failed = format!(
        "B = dA/dp1: {b_ok}; Eq. 32 = Re(W B V) with the paper's W, V: {formula_vs_vectors}; \
         Re(W B V) = our alpha' from adjugate eigenvectors: {vectors_vs_ours}"
    );
    Ok(symbolic(
        "eq32",
        text(format!("alpha' = {}", paper::EQ32.text)),
        text(format!("alpha' = Re(W B V / W V) with W, V from the adjugate of A - i w I = {}", eigen.alpha_prime)),
        holds,
        Status::Equivalent,
        "B printed after Eq. 29 equals dA/dp1; Eq. 32 equals Re(W B V) for the paper's W, V and equals \
         Re(W B V / W V) for eigenvectors we derive from the adjugate of A - i w I (at the Hopf point)",
        &failed,
    ))
}
