//! The exact side of the codimension-2 points, on the plane polynomials `P = Delta_(n-1)(X, Y)`,
//! `Q = a_n(X, Y)` and `N = a_(n-1)(X, Y)` (hopf-poly's resultants, real root isolation and
//! exact signs at real algebraic points):
//!
//! - **BT and ZH:** the common real points of the square-free `P` and `Q` in the box: the roots
//!   `X` of `Res_Y(P, Q)` and `Y` of `Res_X(P, Q)`, isolated in the box's ranges, every pair kept
//!   where `P` and `Q` vanish there exactly (so no spurious solution is kept). A point is BT
//!   where `N` vanishes too (a double zero root), ZH where the eigenvalues show a pair
//!   `+-i omega` beside the zero root.
//! - **HH:** the real singular points of `P = 0`: `P` is split into its content in `X` (lines
//!   `Y = c`), its content in `Y` (lines `X = c`) and a core free of both; the singular points
//!   are the core's (`core = d core/dX = d core/dY = 0`, exactly) and the meeting points of the
//!   parts. HH where the eigenvalues show two pairs on the imaginary axis.
//! - **Seeds:** the points of the core with `d core/dY = 0` (where `X` is extremal along the
//!   curve, its singular points among them): every closed branch has two, so none is missed
//!   by the tracer however small.
//! - **Notes:** a repeated factor of `P`, a factor shared by `P` and `Q`, a curve that touches an
//!   edge of the box without crossing it or runs along it.

use std::cmp::Ordering;

use hopf_poly::{resultant, sign_at_point, BigRational, Poly, RealRoot, UniPoly, VarMap};

use crate::codim2::{ExactLocation, Special, SpecialKind, SpecialPoint};
use crate::curve::{BoxMap, PointProbe};
use crate::error::{Error, Result};
use crate::hopf_points::EIGENVALUE_TOLERANCE;

/// Whether `p` (over `X, Y, pi`) is free of `X` and `Y`: a constant in the plane.
fn flat(p: &Poly) -> bool {
    p.degree(0) == 0 && p.degree(1) == 0
}

/// `p` over `X, Y` alone, `pi` put in as the rational the `f64` nearest it is.
fn numeric_pi(p: &Poly) -> Result<Poly> {
    let pi = BigRational::from_float(std::f64::consts::PI).expect("pi is finite");
    let q = p.substitute(2, &p.constant(pi))?;
    Ok(q.with_vars(&VarMap::new(&p.vars().names()[..2]))?)
}

/// The plane polynomials of a diagram (over `X, Y, pi`).
pub(crate) struct PlanePolynomials<'a> {
    /// `Delta_(n-1)(X, Y)`.
    pub hopf: &'a Poly,
    /// `a_n(X, Y)`.
    pub fold: &'a Poly,
    /// `a_(n-1)(X, Y)`.
    pub next: &'a Poly,
}

/// A real point of the plane whose coordinates are isolated algebraic numbers.
#[derive(Clone, Debug)]
struct AlgebraicPoint {
    x: RealRoot,
    y: RealRoot,
    /// Where `pi` occurs: the polynomial in `X` and `pi` whose root (at `pi`'s `f64`) `x` is.
    with_pi: Option<Poly>,
}

impl AlgebraicPoint {
    fn value(&self) -> [f64; 2] {
        [self.x.to_f64(), self.y.to_f64()]
    }

    /// Whether `f` vanishes here, exactly.
    fn on(&self, f: &Poly) -> Result<bool> {
        if f.is_zero() {
            return Ok(true);
        }
        Ok(sign_at_point(&numeric_pi(f)?, 0, &self.x, 1, &self.y)? == Ordering::Equal)
    }

    /// The exact description of `X`: its primitive square-free polynomial in `name` (and `pi`,
    /// where it occurs: the interval is then that of the root at `pi`'s `f64`) and an isolating
    /// interval refined to `1e-12` of it.
    fn location(&self, name: &str) -> ExactLocation {
        let mut x = self.x.clone();
        let scale = BigRational::from_float(self.x.to_f64().abs().max(1.0) * 1e-12)
            .expect("a finite width");
        x.refine(&scale);
        let (lo, hi) = x.interval();
        let polynomial = match (self.x.exact().cloned(), &self.with_pi) {
            (Some(r), _) => UniPoly::new(vec![-r, BigRational::from_integer(1.into())])
                .primitive()
                .to_poly(&VarMap::new(&[name]), 0)
                .to_plain(),
            (None, Some(p)) => p.to_plain(),
            (None, None) => x
                .polynomial()
                .primitive()
                .to_poly(&VarMap::new(&[name]), 0)
                .to_plain(),
        };
        ExactLocation {
            polynomial,
            interval: (lo.to_string(), hi.to_string()),
        }
    }
}

fn rational(v: f64) -> BigRational {
    BigRational::from_float(v).expect("the box's ends are finite")
}

/// The real roots in `[lo, hi]` of `p` (in variable `index` and `pi`).
fn roots_in(p: &Poly, index: usize, lo: f64, hi: f64) -> Result<Vec<RealRoot>> {
    if p.is_zero() {
        return Ok(Vec::new());
    }
    Ok(UniPoly::from_poly(&numeric_pi(p)?, index)?
        .square_free_part()
        .real_roots_in(&rational(lo), &rational(hi)))
}

/// The common real points in the box of `f` and `g` (over `X, Y`, without a common factor),
/// exactly.
fn common_points(f: &Poly, g: &Poly, map: &BoxMap) -> Result<Vec<AlgebraicPoint>> {
    let in_x = resultant(f, g, 1)?;
    let xs = roots_in(&in_x, 0, map.x.lo, map.x.hi)?;
    let with_pi = if in_x.degree(2) > 0 && !xs.is_empty() {
        Some(in_x.square_free_part_in(0)?)
    } else {
        None
    };
    let ys = roots_in(&resultant(f, g, 0)?, 1, map.y.lo, map.y.hi)?;
    let mut out = Vec::new();
    for x in &xs {
        for y in &ys {
            let p = AlgebraicPoint {
                x: x.clone(),
                y: y.clone(),
                with_pi: with_pi.clone(),
            };
            if p.on(f)? && p.on(g)? {
                out.push(p);
            }
        }
    }
    Ok(out)
}

/// `p` split into its content in `Y` (a polynomial in `X`: lines `X = c`), its content in `X`
/// (lines `Y = c`) and the rest; the non-constant ones.
fn parts(p: &Poly) -> Result<Vec<Poly>> {
    let in_x = p.content_in(1)?;
    let rest = p.div_exact(&in_x)?;
    let in_y = rest.content_in(0)?;
    let core = rest.div_exact(&in_y)?;
    Ok([in_x, in_y, core]
        .into_iter()
        .filter(|q| !flat(q))
        .collect())
}

/// The pairs `+-i omega` on the imaginary axis of the Jacobian at `p`, their `omega`s
/// increasing; with whether a zero root is there too. `None` where the equilibrium fails.
fn axis_pairs(probe: &mut PointProbe, p: [f64; 2]) -> Option<(Vec<f64>, bool)> {
    let (j, _) = probe.jacobian(p)?;
    let tolerance = EIGENVALUE_TOLERANCE * j.norm().max(1.0);
    let eigen = hopf_eval::eigenvalues(&j);
    let mut omegas: Vec<f64> = eigen
        .iter()
        .filter(|z| z.re.abs() <= tolerance && z.im > tolerance)
        .map(|z| z.im)
        .collect();
    omegas.sort_by(f64::total_cmp);
    let zero = eigen.iter().any(|z| z.norm() <= tolerance);
    Some((omegas, zero))
}

/// One edge of the box: the coordinate `fixed` at `at`, the other, `free`, over `range`.
struct Edge<'a> {
    fixed: usize,
    free: usize,
    at: f64,
    range: &'a crate::curve::CurveRange,
}

/// `p` restricted to each of the box's edges (its fixed variable set to the edge's value).
fn restrictions<'a>(p: &Poly, map: &'a BoxMap) -> Result<Vec<(Edge<'a>, Poly)>> {
    edges(map)
        .into_iter()
        .map(|edge| {
            let on_edge = p.substitute(edge.fixed, &p.constant(rational(edge.at)))?;
            Ok((edge, on_edge))
        })
        .collect()
}

/// The box's four edges.
fn edges(map: &BoxMap) -> [Edge<'_>; 4] {
    let edge = |fixed: usize, at: f64| Edge {
        fixed,
        free: 1 - fixed,
        at,
        range: if fixed == 0 { &map.y } else { &map.x },
    };
    [
        edge(0, map.x.lo),
        edge(0, map.x.hi),
        edge(1, map.y.lo),
        edge(1, map.y.hi),
    ]
}

/// The notes on where `p` touches an edge of the box without crossing it (a real root of
/// even multiplicity of its restriction to the edge), or runs along it.
fn edge_notes(p: &Poly, map: &BoxMap) -> Result<Vec<String>> {
    let names = p.vars().names().to_vec();
    let mut notes = Vec::new();
    for (
        Edge {
            fixed,
            free,
            at,
            range,
        },
        on_edge,
    ) in restrictions(p, map)?
    {
        {
            let edge_name = format!("{} = {}", names[fixed], hopf_eval::format_number(at));
            if on_edge.is_zero() {
                notes.push(format!(
                    "the Hopf curve runs along the edge {edge_name} of the box"
                ));
                continue;
            }
            let restricted = UniPoly::from_poly(&numeric_pi(&on_edge)?, free)?;
            for root in restricted.real_roots_in(&rational(range.lo), &rational(range.hi)) {
                if root.multiplicity() % 2 == 0 {
                    notes.push(format!(
                        "the Hopf curve touches the edge {edge_name} of the box at {} = {} without crossing it",
                        names[free],
                        hopf_eval::format_number(root.to_f64())
                    ));
                }
            }
        }
    }
    Ok(notes)
}

/// The BT, ZH and HH points of the box, the extremal and singular points of the Hopf curve as
/// seeds (in the unit square), and the notes on degenerate features.
pub(crate) fn special_points(
    planes: &PlanePolynomials,
    map: &BoxMap,
    probe: &mut PointProbe,
) -> Result<Special> {
    let mut special = Special {
        notes: edge_notes(planes.hopf, map)?,
        ..Special::default()
    };
    let hopf = planes.hopf.square_free_part()?;
    let plane_degree = |p: &Poly| p.degree(0) + p.degree(1);
    if plane_degree(&hopf) < plane_degree(planes.hopf) {
        special.notes.push(format!(
            "Delta_(n-1) has a repeated factor; its square-free part {hopf} is traced"
        ));
    }
    let names: Vec<String> = hopf.vars().names().to_vec();
    let pieces = parts(&hopf)?;
    let Some(core) = pieces.last() else {
        return Err(Error::CurveVanishes {
            quantity: "Delta_(n-1)".into(),
            x: names[0].clone(),
            y: names[1].clone(),
        });
    };
    // Seeds: X extremal along the core (its singular points among them).
    let core_y = core.derivative(1);
    let extremal = if core_y.is_zero() {
        Vec::new()
    } else {
        common_points(core, &core_y, map)?
    };
    special.seeds = extremal.iter().map(|p| map.unit(p.value())).collect();
    // HH: the core's singular points and where the parts meet.
    let mut singular: Vec<AlgebraicPoint> = Vec::new();
    for p in extremal {
        if p.on(&core.derivative(0))? {
            singular.push(p);
        }
    }
    for (i, a) in pieces.iter().enumerate() {
        for b in &pieces[i + 1..] {
            singular.extend(common_points(a, b, map)?);
        }
    }
    for p in singular {
        let z = p.value();
        if let Some((omegas, _)) = axis_pairs(probe, z) {
            if omegas.len() >= 2 {
                special.points.push(SpecialPoint {
                    kind: SpecialKind::DoubleHopf,
                    x: z[0],
                    y: z[1],
                    omegas: omegas[..2].to_vec(),
                    l2: None,
                    exact: Some(p.location(&names[0])),
                });
            }
        }
    }
    bt_and_zh(&hopf, planes, map, probe, &mut special)?;
    Ok(special)
}

/// Whether `f` vanishes somewhere in the box, exactly: on an edge (a real root of its
/// restriction there), or inside (then its curve has an X-extremal point or is a vertical line).
fn vanishes_in_box(f: &Poly, map: &BoxMap) -> Result<bool> {
    for (Edge { free, range, .. }, on_edge) in restrictions(f, map)? {
        {
            if on_edge.is_zero() || !roots_in(&on_edge, free, range.lo, range.hi)?.is_empty() {
                return Ok(true);
            }
        }
    }
    let f_y = f.derivative(1);
    if f_y.is_zero() {
        return Ok(!roots_in(f, 0, map.x.lo, map.x.hi)?.is_empty());
    }
    let core = f.div_exact(&f.content_in(1)?)?;
    Ok(!flat(&core) && !common_points(&core, &core.derivative(1), map)?.is_empty())
}

/// The BT and ZH points: the common points of `Delta_(n-1) = 0` (square-free: `hopf`) and
/// `a_n = 0`.
fn bt_and_zh(
    hopf: &Poly,
    planes: &PlanePolynomials,
    map: &BoxMap,
    probe: &mut PointProbe,
    special: &mut Special,
) -> Result<()> {
    if flat(planes.fold) {
        return Ok(());
    }
    let fold = planes.fold.square_free_part()?;
    let shared = hopf.gcd(&fold)?;
    let hopf = if flat(&shared) {
        hopf.clone()
    } else {
        if vanishes_in_box(&shared, map)? {
            special.notes.push(format!(
                "Delta_(n-1) and a_n share the factor {shared}: a zero root all along that curve, whose points are not classified"
            ));
        }
        hopf.div_exact(&shared)?
    };
    let x_name = hopf.vars().names()[0].clone();
    for p in common_points(&hopf, &fold, map)? {
        let z = p.value();
        let kind = if p.on(planes.next)? {
            Some((SpecialKind::BogdanovTakens, Vec::new()))
        } else {
            match axis_pairs(probe, z) {
                Some((omegas, _)) if !omegas.is_empty() => {
                    Some((SpecialKind::ZeroHopf, vec![omegas[0]]))
                }
                _ => None,
            }
        };
        match kind {
            Some((kind, omegas)) => special.points.push(SpecialPoint {
                kind,
                x: z[0],
                y: z[1],
                omegas,
                l2: None,
                exact: Some(p.location(&x_name)),
            }),
            None => special.notes.push(format!(
                "Delta_(n-1) = a_n = 0 at ({}, {}) without a pair on the imaginary axis (a zero root beside a neutral saddle, or no equilibrium there)",
                hopf_eval::format_number(z[0]),
                hopf_eval::format_number(z[1])
            )),
        }
    }
    Ok(())
}
