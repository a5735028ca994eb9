//! Where the flat panel's stable window ends: its Bogdanov-Takens (BT) points, exactly and for
//! every `p2 > 0` at once.
//!
//! The flat Jacobian is `[[0, I], [-K, -p2 I]]`, so `p(lambda) = det(mu I + K)` with
//! `mu = lambda^2 + p2 lambda`: each eigenvalue `kappa` of the stiffness `K(p1, R_T)` gives the
//! pair of roots of `lambda^2 + p2 lambda + kappa`. In `e_k`, the elementary symmetric
//! functions of `K`'s eigenvalues, the lowest coefficients are `a_(2N) = e_N = det K`,
//! `a_(2N-1) = p2 e_(N-1)` and `a_(2N-2) = e_(N-1) + p2^2 e_(N-2)`. A double zero root of
//! `p` (BT) is therefore `det K = e_(N-1) = 0`, a system free of `p2`; it is not a triple
//! zero where `e_(N-2) != 0`. Under the panel's weighted homogeneity (`pi` 1, `p1` 4, `R_T` 2,
//! `K` 4) the system in `r = R_T / pi^2` and `s = p1 / pi^4` has rational coefficients, so its
//! real solutions are found exactly: the roots `r` of `Res_s` and `s` of `Res_r`, isolated,
//! every pair kept where both polynomials vanish exactly (hopf-poly's [`sign_at_point`]).
//! `R_T` and `p1` are then enclosed with `pi`'s enclosure [`PI_LOWER`, `PI_UPPER`].
//!
//! The eigenvalues of the flat Jacobian at the point (at the caller's `p2`) say whether the
//! other `2N - 2` roots are stable there: such a BT point is where the stable window
//! `p1_div < p1 < p1_cr` closes, the flutter curve ending tangent to the divergence curve.

use std::cmp::Ordering;

use hopf_poly::{
    first_subresultant, resultant, sign_at_point, BigInt, BigRational, Poly, RealRoot, UniPoly,
    VarMap,
};
use num_traits::{One, Signed, Zero};

use crate::error::{Error, Result};
use crate::model::PanelModel;

/// `pi` rounded down to 40 decimals.
const PI_LOWER: &str = "3.1415926535897932384626433832795028841971";
/// `pi` rounded up to 40 decimals.
const PI_UPPER: &str = "3.1415926535897932384626433832795028841972";

/// The most modes whose curves the f64 tracer follows (`hopf curves`); above, it loses the
/// flutter curve (docs/panel-beyond-hopf.md) and only the window's end is computed, here.
pub const MAX_TRACED_MODES: usize = 6;

/// The width, relative to the value, to which the roots `r` and `s` are refined.
const RELATIVE_WIDTH: f64 = 1e-30;

/// An exact coordinate: the root of `polynomial` (in `r = R_T/pi^2` or `s = p1/pi^4`) in the
/// isolating interval `[lo, hi]`, and the enclosure of the parameter it gives.
#[derive(Clone, Debug, PartialEq)]
pub struct ScaledRoot {
    /// The primitive square-free polynomial, in `r` or `s`, printed plainly.
    pub polynomial: String,
    /// The isolating interval's ends, exact rationals, refined to `1e-30` of the root.
    pub interval: (String, String),
    /// The parameter (`R_T` or `p1`): a certain lower bound, with 20 significant digits.
    pub lower: String,
    /// A certain upper bound, with 20 significant digits.
    pub upper: String,
    /// The parameter's `f64` value.
    pub value: f64,
}

/// A BT point of the flat panel, with its eigenvalue check.
#[derive(Clone, Debug, PartialEq)]
pub struct BogdanovTakensPoint {
    /// `R_T` (`pi^2 r`).
    pub r_t: ScaledRoot,
    /// `p1` (`pi^4 s`).
    pub p1: ScaledRoot,
    /// The two eigenvalues of the flat Jacobian (at the caller's `p2`) nearest zero, by
    /// modulus (a Jordan block: rounding splits the double zero by about `sqrt(eps)`).
    pub zero_moduli: [f64; 2],
    /// The smallest singular value of `K` but one (non-zero: the double zero is one Jordan
    /// block, not two eigenvectors).
    pub second_singular_value: f64,
    /// The largest real part of the other `2N - 2` eigenvalues.
    pub others_abscissa: f64,
}

impl BogdanovTakensPoint {
    /// Whether the other `2N - 2` roots are stable: the stable window closes here.
    pub fn closes_window(&self) -> bool {
        self.others_abscissa < 0.0
    }
}

/// The BT points of the `modes`-mode flat panel with `R_T` in `r_t` and `p1` in `p1` (closed
/// ranges), each checked by the eigenvalues of the flat Jacobian at damping `p2`; in
/// increasing `R_T`.
///
/// # Errors
///
/// [`Error::Modes`] above `MAX_MODEL_MODES`; [`Error::OutOfRange`] for fewer than 2 modes, a
/// range that is not finite and increasing or a `p2` that is not finite and positive;
/// [`Error::SharedFactor`] where `det K` and `e_(N-1)` share a factor;
/// [`Error::NotBogdanovTakens`] where the exact check finds a triple zero (`e_(N-2) = 0`), a
/// case this module does not classify; errors of the exact layer.
///
/// ```
/// // N = 2: R_T = 17 pi^2 / 5, p1 = 9 pi^4 / 10 (the closed form of docs/panel-beyond-hopf.md).
/// let points = hopf_panel::window_end::bogdanov_takens_points(2, [0.0, 60.0], [0.0, 400.0], 0.1).unwrap();
/// let bt = &points[0];
/// assert_eq!(bt.r_t.polynomial, "5*r - 17");
/// assert!((bt.p1.value - 0.9 * std::f64::consts::PI.powi(4)).abs() < 1e-12);
/// assert!(bt.closes_window());
/// ```
pub fn bogdanov_takens_points(
    modes: usize,
    r_t: [f64; 2],
    p1: [f64; 2],
    p2: f64,
) -> Result<Vec<BogdanovTakensPoint>> {
    if modes < 2 {
        return Err(Error::OutOfRange {
            name: "modes".into(),
            value: modes as f64,
            allowed: "at least 2 (a double zero root of K needs two modes)".into(),
        });
    }
    check_range("R_T", r_t)?;
    check_range("p1", p1)?;
    if !(p2.is_finite() && p2 > 0.0) {
        return Err(Error::OutOfRange {
            name: "p2".into(),
            value: p2,
            allowed: "finite and positive".into(),
        });
    }
    let model = PanelModel::new(modes)?;
    let system = ScaledSystem::new(&model)?;
    let pi = PiEnclosure::new();
    let mut out = Vec::new();
    for (r, s) in system.common_roots(&pi.scaled(r_t, 2), &pi.scaled(p1, 4))? {
        if vanishes(&system.below, &r, &s)? {
            return Err(Error::NotBogdanovTakens {
                r_t: pi.value(&r, 2),
                p1: pi.value(&s, 4),
            });
        }
        let (r, s) = (pi.enclose(r, "r", 2), pi.enclose(s, "s", 4));
        if (r_t[0]..=r_t[1]).contains(&r.value) && (p1[0]..=p1[1]).contains(&s.value) {
            out.push(eigenvalue_check(&model, r, s, p2)?);
        }
    }
    out.sort_by(|a, b| a.r_t.value.total_cmp(&b.r_t.value));
    Ok(out)
}

/// An error unless `range` is finite with `lo <= hi`.
fn check_range(name: &str, range: [f64; 2]) -> Result<()> {
    for (end, value) in [("lower", range[0]), ("upper", range[1])] {
        if !value.is_finite() {
            return Err(Error::OutOfRange {
                name: format!("the {end} end of the {name} range"),
                value,
                allowed: "a finite number".into(),
            });
        }
    }
    if range[0] > range[1] {
        return Err(Error::OutOfRange {
            name: format!("the lower end of the {name} range"),
            value: range[0],
            allowed: format!("at most the upper end, {}", range[1]),
        });
    }
    Ok(())
}

/// The BT system in `s = p1/pi^4` (variable 0) and `r = R_T/pi^2` (variable 1), with
/// `e_(N-2)`, whose vanishing would make the zero root triple.
struct ScaledSystem {
    /// `e_N = det K`.
    det: Poly,
    /// `e_(N-1)`.
    next: Poly,
    /// `e_(N-2)`.
    below: Poly,
}

impl ScaledSystem {
    fn new(model: &PanelModel) -> Result<ScaledSystem> {
        let plane = VarMap::new(&["p1", "R_T"]);
        let one = Poly::constant_in(model.vars(), BigRational::one());
        let stiffness = model
            .stiffness()
            .try_map(|k| k.substitute(0, &one))?
            .with_vars(&plane)?;
        // det(x I - K) = sum c_k x^(N-k), c_k = (-1)^k e_k.
        let c = stiffness.charpoly_berkowitz()?;
        let n = model.modes();
        let e = |k: usize| {
            if k.is_multiple_of(2) {
                c[k].clone()
            } else {
                -&c[k]
            }
        };
        Ok(ScaledSystem {
            det: e(n),
            next: e(n - 1),
            below: e(n - 2),
        })
    }

    /// The common real roots `(r, s)` of `det K` and `e_(N-1)` with `r` in `r_range` and `s`
    /// in `s_range`, exactly. Where both are even in `s` (the panel's symmetry `p1 -> -p1`),
    /// the roots are found in `w = s^2` (so that a common root is single) and `s = +-sqrt w`
    /// kept in the range.
    fn common_roots(
        &self,
        r_range: &[BigRational; 2],
        s_range: &[BigRational; 2],
    ) -> Result<Vec<(RealRoot, RealRoot)>> {
        let shared = self.det.gcd(&self.next)?;
        if shared.total_degree() > 0 {
            return Err(Error::SharedFactor(shared.to_plain()));
        }
        let (Some(det), Some(next)) = (halved(&self.det), halved(&self.next)) else {
            return common_roots_in(&self.det, &self.next, r_range, s_range);
        };
        let mut out = Vec::new();
        for (r, mut w) in common_roots_in(&det, &next, r_range, &squared(s_range))? {
            let in_s = spread(w.polynomial()).square_free_part();
            for s in in_s.real_roots_in(&s_range[0], &s_range[1]) {
                if square_is(&s, &mut w) {
                    out.push((r.clone(), s));
                }
            }
        }
        Ok(out)
    }
}

/// Whether `f` vanishes at `(w, r)` (variables 0 and 1), exactly.
fn vanishes(f: &Poly, r: &RealRoot, w: &RealRoot) -> Result<bool> {
    Ok(f.is_zero() || sign_at_point(f, 1, r, 0, w)? == Ordering::Equal)
}

/// The common real roots `(r, w)` of `f` and `g` (in `w`, variable 0, and `r`, variable 1;
/// without a common factor) in the ranges, exactly: for each root `r` of `Res_w`, where the
/// leading coefficients in `w` and the first subresultant's `s_1` do not vanish, the one
/// common root is `w = -s_0(r)/s_1(r)`, matched to its isolated root of `Res_r`; elsewhere each
/// isolated `w` is tested with [`sign_at_point`].
fn common_roots_in(
    f: &Poly,
    g: &Poly,
    r_range: &[BigRational; 2],
    w_range: &[BigRational; 2],
) -> Result<Vec<(RealRoot, RealRoot)>> {
    let roots = |index: usize, range: &[BigRational; 2]| -> Result<Vec<RealRoot>> {
        let eliminated = resultant(f, g, 1 - index)?;
        Ok(UniPoly::from_poly(&eliminated, index)?
            .square_free_part()
            .real_roots_in(&range[0], &range[1]))
    };
    let rs = roots(1, r_range)?;
    let mut ws = roots(0, w_range)?;
    let in_r = |p: &Poly| UniPoly::from_poly(p, 1);
    let parametrised = match first_subresultant(f, g, 0) {
        Ok([s0, s1]) => {
            let mut nonzero = vec![in_r(&s1)?];
            for p in [f, g] {
                nonzero.push(in_r(
                    p.coefficients_in(0).last().expect("degree at least 1"),
                )?);
            }
            Some((in_r(&s0)?, nonzero))
        }
        Err(hopf_poly::Error::LowDegree { .. }) => None,
        Err(e) => return Err(e.into()),
    };
    let mut out = Vec::new();
    for r in &rs {
        if let Some((s0, nonzero)) = &parametrised {
            if nonzero.iter().all(|p| nonzero_at(r, p)) {
                if let Some(k) = matched_root(r.clone(), s0, &nonzero[0], &mut ws) {
                    out.push((r.clone(), ws[k].clone()));
                }
                continue;
            }
        }
        for w in &ws {
            if vanishes(f, r, w)? && vanishes(g, r, w)? {
                out.push((r.clone(), w.clone()));
            }
        }
    }
    Ok(out)
}

/// `p` in `w = s^2` (variable 0) where every power of `s` in it is even.
fn halved(p: &Poly) -> Option<Poly> {
    let mut terms = Vec::with_capacity(p.nterms());
    for (c, e) in p.terms() {
        if e[0] % 2 == 1 {
            return None;
        }
        terms.push((c.clone(), vec![e[0] / 2, e[1]]));
    }
    Some(Poly::from_terms(p.vars(), terms))
}

/// The range of `s^2` for `s` in `range`.
fn squared(range: &[BigRational; 2]) -> [BigRational; 2] {
    let [lo, hi] = range.clone().map(|v| &v * &v);
    if range[0] >= BigRational::zero() {
        [lo, hi]
    } else if range[1] <= BigRational::zero() {
        [hi, lo]
    } else {
        [BigRational::zero(), lo.max(hi)]
    }
}

/// `p(s^2)` for `p(w)`.
fn spread(p: &UniPoly) -> UniPoly {
    let mut coefficients = vec![BigRational::zero(); 2 * p.degree() + 1];
    for (k, c) in p.coefficients().iter().enumerate() {
        coefficients[2 * k] = c.clone();
    }
    UniPoly::new(coefficients)
}

/// Whether `s^2` is the root `w`, where `s` is a root of `p(s^2)` for `w`'s polynomial `p`
/// (so `s^2` is a root of `p`, and it is `w` once it is enclosed in `w`'s isolating interval).
fn square_is(s: &RealRoot, w: &mut RealRoot) -> bool {
    if let Some(q) = w.exact() {
        let square_minus_q =
            UniPoly::new(vec![-q.clone(), BigRational::zero(), BigRational::one()]);
        return s.sign_at(&square_minus_q) == Ordering::Equal;
    }
    let square = UniPoly::new(vec![
        BigRational::zero(),
        BigRational::zero(),
        BigRational::one(),
    ]);
    let mut s = s.clone();
    loop {
        let [a, b] = {
            let (lo, hi) = s.interval();
            enclosure(&square, lo, hi)
        };
        let (lo, hi) = w.interval();
        if lo <= &a && &b <= hi {
            return true;
        }
        if &b < lo || hi < &a {
            return false;
        }
        s.bisect();
        w.bisect();
        if let Some(q) = w.exact() {
            let square_minus_q =
                UniPoly::new(vec![-q.clone(), BigRational::zero(), BigRational::one()]);
            return s.sign_at(&square_minus_q) == Ordering::Equal;
        }
    }
}

/// `pi` between two rationals.
struct PiEnclosure {
    lower: BigRational,
    upper: BigRational,
}

impl PiEnclosure {
    fn new() -> PiEnclosure {
        PiEnclosure {
            lower: decimal_rational(PI_LOWER),
            upper: decimal_rational(PI_UPPER),
        }
    }

    /// `[lo, hi] / pi^power`, widened to hold it for every `pi` in the enclosure.
    fn scaled(&self, range: [f64; 2], power: i32) -> [BigRational; 2] {
        let low = self.lower.pow(power);
        let high = self.upper.pow(power);
        let end = |v: f64, down: bool| {
            let v = BigRational::from_float(v).expect("a finite range end");
            let scaled = if (v >= BigRational::zero()) == down {
                v / &high
            } else {
                v / &low
            };
            // Outward to a multiple of 1/1024, so that the isolating intervals stay short.
            let grid = BigRational::from_integer(1024.into());
            let steps = &scaled * &grid;
            let steps = if down { steps.floor() } else { steps.ceil() };
            steps / grid
        };
        [end(range[0], true), end(range[1], false)]
    }

    /// `pi^power x` to `f64`.
    fn value(&self, x: &RealRoot, power: i32) -> f64 {
        x.to_f64() * std::f64::consts::PI.powi(power)
    }

    /// The root refined to `1e-30` of itself, with the certain bounds of `pi^power x`.
    fn enclose(&self, mut x: RealRoot, name: &str, power: i32) -> ScaledRoot {
        let width = BigRational::from_float(x.to_f64().abs().max(1.0) * RELATIVE_WIDTH)
            .expect("a finite width");
        x.refine(&width);
        let (lo, hi) = x.interval();
        let bound = |v: &BigRational, up: bool| {
            let factor = if (v >= &BigRational::zero()) == up {
                self.upper.pow(power)
            } else {
                self.lower.pow(power)
            };
            v * factor
        };
        let (lower, upper) = (bound(lo, false), bound(hi, true));
        let polynomial = match x.exact() {
            Some(q) => UniPoly::new(vec![-q.clone(), BigRational::one()]),
            None => x.polynomial().clone(),
        };
        ScaledRoot {
            polynomial: polynomial
                .primitive()
                .to_poly(&VarMap::new(&[name]), 0)
                .to_plain(),
            interval: (lo.to_string(), hi.to_string()),
            value: hopf_poly::rational_to_f64(
                &((&lower + &upper) / BigRational::from_integer(2.into())),
            ),
            lower: digits(&lower, false),
            upper: digits(&upper, true),
        }
    }
}

/// The rational a decimal text `d.ddd` is.
fn decimal_rational(text: &str) -> BigRational {
    let (whole, fraction) = text.split_once('.').unwrap_or((text, ""));
    let numerator: BigInt = format!("{whole}{fraction}")
        .parse()
        .expect("decimal digits");
    BigRational::new(numerator, BigInt::from(10).pow(fraction.len() as u32))
}

/// Decimals kept by [`digits`].
const DECIMALS: u32 = 18;

/// `x` with [`DECIMALS`] decimals, rounded up or down.
fn digits(x: &BigRational, up: bool) -> String {
    let scale = BigRational::from_integer(BigInt::from(10).pow(DECIMALS));
    let scaled = x * scale;
    let n = if up { scaled.ceil() } else { scaled.floor() }.to_integer();
    let sign = if n.is_negative() { "-" } else { "" };
    let text = format!(
        "{:0>width$}",
        n.abs().to_string(),
        width = DECIMALS as usize + 1
    );
    let (whole, fraction) = text.split_at(text.len() - DECIMALS as usize);
    format!("{sign}{whole}.{fraction}")
}

/// The point with the eigenvalues of its flat Jacobian at `p2`.
fn eigenvalue_check(
    model: &PanelModel,
    r_t: ScaledRoot,
    p1: ScaledRoot,
    p2: f64,
) -> Result<BogdanovTakensPoint> {
    let values = crate::model::PanelPoint {
        p1: p1.value,
        p2,
        r_t: r_t.value,
    }
    .values();
    let jacobian = hopf_eval::numeric_matrix(&model.jacobian(), &values)?;
    let mut eigen = hopf_eval::eigenvalues(&jacobian);
    eigen.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    let stiffness = hopf_eval::numeric_matrix(model.stiffness(), &values)?;
    let mut singular: Vec<f64> = stiffness.singular_values().iter().copied().collect();
    singular.sort_by(f64::total_cmp);
    Ok(BogdanovTakensPoint {
        r_t,
        p1,
        zero_moduli: [eigen[0].norm(), eigen[1].norm()],
        second_singular_value: singular[1],
        others_abscissa: eigen[2..]
            .iter()
            .map(|z| z.re)
            .fold(f64::NEG_INFINITY, f64::max),
    })
}

/// The index of the isolated root in `candidates` that is `w = -s_0(r)/s_1(r)` (`s_1(r) != 0`;
/// `w` a root of the polynomial whose roots in a range the candidates all are), or `None`
/// where `w` lies outside every candidate's interval. `r` is refined until the enclosure of
/// `w` decides: inside one candidate's isolating interval (then `w`, a root of the same
/// polynomial, is that one; for an exact candidate `q`, `s_0 + q s_1` vanishing at `r`
/// decides), or meeting none; candidates are refined while several meet it.
fn matched_root(
    mut r: RealRoot,
    s0: &UniPoly,
    s1: &UniPoly,
    candidates: &mut [RealRoot],
) -> Option<usize> {
    loop {
        let (lo, hi) = r.interval();
        let numerator = enclosure(s0, lo, hi);
        let denominator = enclosure(s1, lo, hi);
        if let Some(value) = quotient(&numerator, &denominator) {
            let value = [-value[1].clone(), -value[0].clone()];
            let meets = |c: &RealRoot| {
                let (a, b) = c.interval();
                a <= &value[1] && &value[0] <= b
            };
            let met: Vec<usize> = (0..candidates.len())
                .filter(|&k| meets(&candidates[k]))
                .collect();
            match met[..] {
                [] => return None,
                [k] => {
                    if let Some(q) = candidates[k].exact() {
                        if r.vanishes(&s0.sub(&s1.scale(&-q))) {
                            return Some(k);
                        }
                    } else {
                        let (a, b) = candidates[k].interval();
                        if a <= &value[0] && &value[1] <= b {
                            return Some(k);
                        }
                    }
                }
                _ => met.iter().for_each(|&k| candidates[k].bisect()),
            }
        }
        r.bisect();
    }
}

/// Bisections of a copy of a root tried on interval arithmetic before the exact test.
const CHEAP_BISECTIONS: usize = 128;

/// Whether `p` is not zero at `r`: certain once the enclosure of `p` on a refined interval
/// excludes zero, otherwise decided exactly by [`RealRoot::sign_at`] (a gcd, slower).
fn nonzero_at(r: &RealRoot, p: &UniPoly) -> bool {
    let mut copy = r.clone();
    for _ in 0..CHEAP_BISECTIONS {
        let (lo, hi) = copy.interval();
        let [a, b] = enclosure(p, lo, hi);
        if a > BigRational::zero() || b < BigRational::zero() {
            return true;
        }
        copy.bisect();
    }
    !r.vanishes(p)
}

/// An interval holding `p(x)` for every `x` in `[lo, hi]` (Horner in interval arithmetic).
fn enclosure(p: &UniPoly, lo: &BigRational, hi: &BigRational) -> [BigRational; 2] {
    let mut acc = [BigRational::zero(), BigRational::zero()];
    for c in p.coefficients().iter().rev() {
        let products = [&acc[0] * lo, &acc[0] * hi, &acc[1] * lo, &acc[1] * hi];
        let min = products.iter().min().expect("four products").clone();
        let max = products.iter().max().expect("four products").clone();
        acc = [min + c, max + c];
    }
    acc
}

/// `a / b` for intervals, `None` where `b` holds zero.
fn quotient(a: &[BigRational; 2], b: &[BigRational; 2]) -> Option<[BigRational; 2]> {
    if b[0] <= BigRational::zero() && b[1] >= BigRational::zero() {
        return None;
    }
    let quotients = [&a[0] / &b[0], &a[0] / &b[1], &a[1] / &b[0], &a[1] / &b[1]];
    Some([
        quotients.iter().min().expect("four quotients").clone(),
        quotients.iter().max().expect("four quotients").clone(),
    ])
}
