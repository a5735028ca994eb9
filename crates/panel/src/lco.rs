//! Limit cycles of the nonlinear N-mode panel past the flat panel's Hopf point: for each `p1`,
//! the panel is integrated until its motion has settled, and the motion is classified.
//!
//! **Settling rule.** The run starts from the flat state with `q1 = 1e-3` (or, where the flat
//! panel is statically unstable, from the buckled state with `q1` displaced by `1e-3`) and goes
//! in chunks of 20 reference periods (`2 pi / omega`, `omega` the largest imaginary part of the
//! flat Jacobian's eigenvalues, at least 1). After each chunk:
//! - **static**: every state's range over the chunk is below `1e-9 (1 + |mean|)`;
//! - **periodic**: the Poincare section (the successive maxima of `q1`, each located on the cubic
//!   interpolant of the samples of `q1` and `q1'` about it) closes with some period
//!   `k <= 4` (`|max_i - max_(i+k)| <= 1e-4` of the range of `q1`) and the range changed by
//!   less than `1e-4` of itself since the previous chunk; a period `k > 1` only once the same
//!   `k` has closed in [`CONFIRM_CHUNKS`] consecutive chunks and the spread of the maxima (their
//!   largest less their smallest) has stopped shrinking (changed by less than 1% of itself from
//!   chunk to chunk), since a transient that dies out into a period-1 cycle can close a section of
//!   period 3 or 4 for a while;
//! - otherwise the next chunk; after 200 chunks the motion is **non-periodic** (the section does
//!   not close).
//!
//! `hopf lco` ([`SettleRule::CYCLES`]) then goes on integrating a periodic motion until its
//! range holds to [`POLISHED`] a chunk, for its amplitude; `hopf regions` ([`SettleRule::DEFAULT`])
//! does not.
//!
//! The range of `q1` is its largest interpolated maximum less its smallest minimum. Dormand and
//! Prince's 8(5,3) pair (DOP853) runs at relative tolerance `1e-10` ([`SettleRule`]), sampled
//! 100 times a reference period.

use nalgebra::DVector;
use rayon::prelude::*;

use crate::buckled::buckled_branch;
use crate::dynamics::{FlutterNormalForm, PanelDynamics};
use crate::error::{Error, Result};
use crate::flutter::{FlutterSolver, Method};
use crate::point::near_onset;
use crate::simulate::simulate_samples;

/// The most p1 values one run of [`lco_run`] takes (each is a long integration).
pub const MAX_P1_VALUES: usize = 10_000;

/// How the panel moves once settled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MotionKind {
    /// At rest (flat or buckled).
    Static,
    /// A limit cycle.
    Periodic,
    /// Neither within the settling budget.
    NonPeriodic,
}

impl MotionKind {
    /// `static`, `periodic`, `non-periodic`.
    pub fn name(self) -> &'static str {
        match self {
            MotionKind::Static => "static",
            MotionKind::Periodic => "periodic",
            MotionKind::NonPeriodic => "non-periodic",
        }
    }
}

/// The settled motion at one `p1`.
#[derive(Clone, Debug)]
pub struct LcoPoint {
    /// The aerodynamic pressure.
    pub p1: f64,
    /// The kind of motion.
    pub kind: MotionKind,
    /// Half the range of `q1` over the last chunk.
    pub amplitude: f64,
    /// The largest `|w/h|` at `x = 0.75` over the last chunk, `w = sum q_i sin(i pi x)`.
    pub peak_deflection: f64,
    /// The period (`k` times the mean interval between maxima of `q1`), for periodic motion.
    pub period: Option<f64>,
    /// The mean of `q1` over the last chunk (non-zero about a buckled state).
    pub mean_q1: f64,
    /// Simulated time until settled.
    pub time: f64,
}

/// The flutter point and its normal form, to print its prediction beside the amplitudes.
#[derive(Clone, Debug)]
pub struct Onset {
    /// `p1_cr` of the flat panel.
    pub p1_cr: f64,
    /// The normal form there.
    pub form: FlutterNormalForm,
}

impl Onset {
    /// The normal form's `q1` amplitude `2 |z| |q_1|` at `p1`, `|z|^2 = -alpha' (p1 - p1_cr) /
    /// Re(c1)`, where a cycle exists.
    pub fn predicted(&self, p1: f64) -> Option<f64> {
        self.form
            .normal_form
            .amplitude(self.form.alpha_prime, p1 - self.p1_cr, 0)
    }
}

const CHUNK_PERIODS: f64 = 20.0;
/// How long a run may take to settle, and at what tolerance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SettleRule {
    /// The most chunks before the motion is called non-periodic.
    pub chunks: usize,
    /// The integrator's relative tolerance.
    pub tolerance: f64,
    /// Once a motion is called periodic, at most this many further chunks in which its range
    /// settles to [`POLISHED`] of itself (the kind and the period stay those decided; only the
    /// amplitude, the peak and the mean are taken from the last chunk).
    pub polish: usize,
}

impl SettleRule {
    /// The rule of `hopf regions`: 200 chunks at relative tolerance `1e-10`, the amplitude as
    /// the range holds to `1e-4` a chunk.
    pub const DEFAULT: SettleRule = SettleRule {
        chunks: 200,
        tolerance: 1e-10,
        polish: 0,
    };

    /// The rule of `hopf lco`: [`SettleRule::DEFAULT`], then up to 200 chunks more for a cycle's
    /// range to hold to [`POLISHED`] of itself (a cycle that still shrinks by `1e-4` a chunk is
    /// about `1e-4` above its limit).
    pub const CYCLES: SettleRule = SettleRule {
        polish: 200,
        ..SettleRule::DEFAULT
    };
}

/// How little a settled cycle's range may change from one chunk to the next, relative to
/// itself, once polished.
pub const POLISHED: f64 = 1e-8;
/// Samples a reference period (the extrema are refined by cubic interpolation).
const SAMPLES_PER_PERIOD: f64 = 100.0;

/// The most integrator steps a chunk may take unless told otherwise (a chunk of a settled motion
/// needs a few thousand).
pub const DEFAULT_CHUNK_STEPS: u32 = 1_000_000;
const CLOSE: f64 = 1e-4;
/// Consecutive chunks in which a section of period `k > 1` must close, its maxima's spread
/// steady, before the motion is called periodic with that period.
pub const CONFIRM_CHUNKS: usize = 3;
/// How much the maxima's spread may change from one chunk to the next, relative to itself, for a
/// section of period `k > 1` to count as steady (a dying transient shrinks it by tens of percent
/// a chunk).
const STEADY: f64 = 0.01;

/// A section of period `k > 1` seen closing: in how many consecutive chunks, and the spread of
/// the maxima in the last.
#[derive(Clone, Copy)]
struct Candidate {
    period: usize,
    chunks: usize,
    spread: f64,
}

/// The largest maximum less the smallest.
fn spread(m: &[(f64, f64)]) -> f64 {
    let (lo, hi) = m
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), (_, v)| {
            (l.min(*v), h.max(*v))
        });
    hi - lo
}

/// Whether a section that closed with `period` in this chunk (maxima `m`, range `range`) is
/// settled: at once for period 1; for `k > 1` when `previous` saw the same `k` close with a
/// steady spread in the chunks before, [`CONFIRM_CHUNKS`] in all. Returns the candidate to carry.
fn confirm(period: usize, m: &[(f64, f64)], previous: Option<Candidate>) -> (bool, Candidate) {
    let spread = spread(m);
    let chunks = match previous {
        Some(c) if c.period == period && (spread - c.spread).abs() <= STEADY * c.spread => {
            c.chunks + 1
        }
        _ => 1,
    };
    let candidate = Candidate {
        period,
        chunks,
        spread,
    };
    (period == 1 || chunks >= CONFIRM_CHUNKS, candidate)
}

/// The local maxima of `q` in a run sampled every `dt` with its derivative `dq`: each between
/// two samples where `dq` turns from positive to not positive, located on the cubic Hermite
/// interpolant of the two samples (`q` and `dq` at both ends: exact to `O(dt^4)`, so that
/// the sampling step blurs neither the section, nor the range, nor the period): its position
/// in samples and its value.
fn maxima(q: &[f64], dq: &[f64], dt: f64) -> Vec<(f64, f64)> {
    (0..q.len().saturating_sub(1))
        .filter(|&i| dq[i] > 0.0 && dq[i + 1] <= 0.0)
        .map(|i| {
            let (y0, y1, d0, d1) = (q[i], q[i + 1], dq[i] * dt, dq[i + 1] * dt);
            // p(s) = y0 + d0 s + b s^2 + c s^3 on s in [0, 1]; p'(s) = d0 + 2 b s + 3 c s^2.
            let b = 3.0 * (y1 - y0) - 2.0 * d0 - d1;
            let c = 2.0 * (y0 - y1) + d0 + d1;
            let s = falling_root(d0, 2.0 * b, 3.0 * c).clamp(0.0, 1.0);
            (i as f64 + s, y0 + s * (d0 + s * (b + s * c)))
        })
        .collect()
}

/// The root in `[0, 1]` of `u + v s + w s^2` where it falls through zero (`u > 0 >= u + v + w`).
fn falling_root(u: f64, v: f64, w: f64) -> f64 {
    if w.abs() <= 1e-12 * (u.abs() + v.abs()) {
        return -u / v;
    }
    let root = (v * v - 4.0 * w * u).max(0.0).sqrt();
    // Of the two roots, the one where the quadratic decreases: derivative v + 2 w s < 0.
    let s = (-v - root) / (2.0 * w);
    if v + 2.0 * w * s < 0.0 {
        s
    } else {
        (-v + root) / (2.0 * w)
    }
}

/// The interpolated range of `q` (largest maximum less smallest minimum, see [`maxima`]), or
/// the samples' range where `q` has no interior maximum or minimum.
fn range(q: &[f64], dq: &[f64], dt: f64, peaks: &[(f64, f64)]) -> (f64, f64) {
    let (lo, hi) = q
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| {
            (l.min(*v), h.max(*v))
        });
    let (neg_q, neg_dq): (Vec<f64>, Vec<f64>) = q.iter().zip(dq).map(|(v, d)| (-v, -d)).unzip();
    let troughs = maxima(&neg_q, &neg_dq, dt);
    let hi = peaks.iter().fold(hi, |h, (_, v)| h.max(*v));
    let lo = troughs.iter().fold(lo, |l, (_, v)| l.min(-*v));
    (lo, hi)
}

/// The period `k <= 4` with which the maxima repeat, if any.
fn section_period(m: &[(f64, f64)], range: f64) -> Option<usize> {
    (1..=4).find(|&k| {
        m.len() > 2 * k + 2
            && m.windows(k + 1)
                .all(|w| (w[0].1 - w[k].1).abs() <= CLOSE * range)
    })
}

/// Integrates the panel at `p1` from `x0` until its motion settles by [`SettleRule::DEFAULT`],
/// each chunk of `CHUNK_PERIODS` reference periods within `max_chunk_steps` integrator steps
/// (`Err(Integration)` beyond).
pub fn settle(
    d: &PanelDynamics,
    p1: f64,
    p2: f64,
    r_t: f64,
    x0: DVector<f64>,
    max_chunk_steps: u32,
) -> Result<LcoPoint> {
    settle_by(SettleRule::DEFAULT, d, (p1, p2, r_t), x0, max_chunk_steps)
}

/// [`settle`] by `rule` (a longer or tighter run checks the default's answer).
///
/// ```
/// use hopf_panel::dynamics::PanelDynamics;
/// use hopf_panel::lco::{settle_by, MotionKind, SettleRule};
/// let d = PanelDynamics::of_modes(2).unwrap();
/// let mut x0 = nalgebra::DVector::zeros(4);
/// x0[0] = 1e-3;
/// let rule = SettleRule { chunks: 50, ..SettleRule::DEFAULT };
/// // Past the flat flutter point (p1_cr = 274 at p2 = 0.1, R_T = 0): a limit cycle.
/// let motion = settle_by(rule, &d, (300.0, 0.1, 0.0), x0, 1_000_000).unwrap();
/// assert_eq!(motion.kind, MotionKind::Periodic);
/// ```
pub fn settle_by(
    rule: SettleRule,
    d: &PanelDynamics,
    (p1, p2, r_t): (f64, f64, f64),
    x0: DVector<f64>,
    max_chunk_steps: u32,
) -> Result<LcoPoint> {
    let n = d.modes();
    let a = d.flat_jacobian(p1, p2, r_t)?;
    // The reference frequency: that of the least damped oscillating pair (the flutter mode).
    let eigen = a.complex_eigenvalues();
    let omega = eigen
        .iter()
        .filter(|z| z.im.abs() > 1e-9)
        .max_by(|x, y| x.re.total_cmp(&y.re))
        .map_or(1.0, |z| z.im.abs().max(1.0));
    let period = 2.0 * std::f64::consts::PI / omega;
    let chunk = CHUNK_PERIODS * period;
    let dt = period / SAMPLES_PER_PERIOD;
    let weights: Vec<f64> = (1..=n)
        .map(|i| (i as f64 * std::f64::consts::PI * 0.75).sin())
        .collect();
    let mut x: Vec<f64> = x0.iter().copied().collect();
    let mut samples = Vec::new();
    let mut previous_range = f64::NAN;
    let mut candidate: Option<Candidate> = None;
    // The period of the cycle once the motion is called periodic, and the chunks left to polish.
    let mut accepted: Option<(usize, usize)> = None;
    for k in 1..=rule.chunks + rule.polish {
        simulate_samples(
            &a,
            d.cubic(),
            &x,
            (chunk, dt),
            rule.tolerance,
            max_chunk_steps,
            &mut samples,
        )?;
        let states: Vec<&[f64]> = samples.chunks_exact(2 * n).collect();
        let q1: Vec<f64> = states.iter().map(|s| s[0]).collect();
        let dq1: Vec<f64> = states.iter().map(|s| s[n]).collect();
        let m = maxima(&q1, &dq1, dt);
        let (lo, hi) = range(&q1, &dq1, dt, &m);
        let range = hi - lo;
        let mean = q1.iter().sum::<f64>() / q1.len() as f64;
        let peak = states
            .iter()
            .map(|s| (0..n).map(|i| s[i] * weights[i]).sum::<f64>().abs())
            .fold(0.0, f64::max);
        let still = (0..2 * n).all(|i| {
            let (l, h) = states
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), s| {
                    (l.min(s[i]), h.max(s[i]))
                });
            h - l <= 1e-9 * (1.0 + states[0][i].abs())
        });
        let done = |kind: MotionKind, period: Option<f64>| LcoPoint {
            p1,
            kind,
            amplitude: range / 2.0,
            peak_deflection: peak,
            period,
            mean_q1: mean,
            time: k as f64 * chunk,
        };
        let change = (range - previous_range).abs();
        let periodic = |p: usize| {
            let spacing = (m[m.len() - 1].0 - m[0].0) * dt / (m.len() - 1) as f64;
            done(MotionKind::Periodic, Some(p as f64 * spacing))
        };
        match accepted {
            Some((p, left)) => {
                if left == 0 || change <= POLISHED * range {
                    return Ok(periodic(p));
                }
                accepted = Some((p, left - 1));
            }
            None => {
                if still {
                    return Ok(done(MotionKind::Static, None));
                }
                if let Some(p) = section_period(&m, range) {
                    let (settled, seen) = confirm(p, &m, candidate);
                    candidate = Some(seen);
                    if settled && change <= CLOSE * range {
                        if rule.polish == 0 {
                            return Ok(periodic(p));
                        }
                        accepted = Some((p, rule.polish - 1));
                    }
                } else {
                    candidate = None;
                }
            }
        }
        previous_range = range;
        if let Some(last) = states.last() {
            x = last.to_vec();
        }
        if k == rule.chunks && accepted.is_none() {
            return Ok(done(MotionKind::NonPeriodic, None));
        }
    }
    unreachable!("the loop returns at its last chunk")
}

/// The settled motion at each of `p1s` (in parallel, each chunk within `max_chunk_steps` steps),
/// calling `progress` after each. A point whose integration fails is `Err` in its place (the
/// others stand); `Err` overall only when the buckled branch cannot be followed.
pub fn lco_sweep(
    d: &PanelDynamics,
    p2: f64,
    r_t: f64,
    p1s: &[f64],
    max_chunk_steps: u32,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Result<LcoPoint>>> {
    let p1_max = p1s.iter().copied().fold(0.0, f64::max);
    let branch = buckled_branch(d, p2, r_t, p1_max.max(1.0))?;
    p1s.par_iter()
        .map(|&p1| {
            let n = d.modes();
            let mut x0 = DVector::zeros(2 * n);
            // Where the flat panel is statically unstable, start beside the buckled state.
            let (_, tangent) = d.static_residual(&vec![0.0; n], p1, r_t)?;
            // A negative real eigenvalue of K(p1): a static (divergence) instability.
            let statically_unstable = tangent
                .complex_eigenvalues()
                .iter()
                .any(|z| z.re < 0.0 && z.im.abs() <= 1e-9 * (1.0 + z.re.abs()));
            if let (true, Some(b)) = (statically_unstable, &branch) {
                if let Some(point) = b
                    .points
                    .iter()
                    .min_by(|u, v| (u.p1 - p1).abs().total_cmp(&(v.p1 - p1).abs()))
                {
                    for (i, q) in point.q.iter().enumerate() {
                        x0[i] = *q;
                    }
                }
            }
            x0[0] += 1e-3;
            let point = settle_by(SettleRule::CYCLES, d, (p1, p2, r_t), x0, max_chunk_steps);
            progress();
            Ok(point)
        })
        .collect()
}

/// One p1 value of a run: its settled motion (or why its integration failed) and, in the
/// near-onset window, the normal form's prediction.
#[derive(Clone, Debug)]
pub struct LcoRow {
    /// The aerodynamic pressure.
    pub p1: f64,
    /// The settled motion, or the integration's error.
    pub motion: Result<LcoPoint>,
    /// The normal form's `q1` amplitude where `p1` is near onset
    /// ([`crate::point::near_onset`]) and a cycle is predicted.
    pub predicted: Option<f64>,
}

/// A run of [`lco_run`]: the flat flutter point (if any) and one row per p1 value.
#[derive(Clone, Debug)]
pub struct LcoRun {
    /// The flat panel's flutter point and its normal form (`None`: no flat flutter point).
    pub onset: Option<Onset>,
    /// The rows, in the order of the p1 values.
    pub rows: Vec<LcoRow>,
}

impl LcoRun {
    /// How many rows are undecided (their integration failed).
    pub fn undecided(&self) -> usize {
        self.rows.iter().filter(|r| r.motion.is_err()).count()
    }
}

/// The limit cycles of the `modes`-mode panel at `p2`, `R_T` for each of `p1s` (at most
/// [`MAX_P1_VALUES`], each finite and not negative), each chunk of the integration within
/// `max_chunk_steps` steps, with the flat flutter point by the Hurwitz route and the normal
/// form's prediction near onset; `progress` is called after each p1.
pub fn lco_run(
    modes: usize,
    p2: f64,
    r_t: f64,
    p1s: &[f64],
    max_chunk_steps: u32,
    progress: &(dyn Fn() + Sync),
) -> Result<LcoRun> {
    crate::check_point_values(None, &[p2], &[r_t])?;
    if p1s.len() > MAX_P1_VALUES {
        return Err(Error::TooManyValues {
            count: p1s.len(),
            max: MAX_P1_VALUES,
        });
    }
    crate::bounds::check_p1_values(p1s)?;
    let d = PanelDynamics::of_modes(modes)?;
    let onset = FlutterSolver::new(Method::Hurwitz, modes)?
        .solve(p2, r_t)
        .ok()
        .and_then(|f| {
            Some(Onset {
                p1_cr: f.p1_cr,
                form: d.flutter_normal_form(f.p1_cr, p2, r_t).ok()?,
            })
        });
    let outcomes = lco_sweep(&d, p2, r_t, p1s, max_chunk_steps, progress)?;
    let rows = p1s
        .iter()
        .zip(outcomes)
        .map(|(&p1, motion)| {
            let predicted = match (&motion, &onset) {
                (Ok(p), Some(o)) if near_onset(p.p1, o.p1_cr) => o.predicted(p.p1),
                _ => None,
            };
            LcoRow {
                p1,
                motion,
                predicted,
            }
        })
        .collect();
    Ok(LcoRun { onset, rows })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Maxima alternating between `1 + s` and `1 - s`: a section of period 2 of spread `2 s`.
    fn two_cycle(s: f64) -> Vec<(f64, f64)> {
        (0..20)
            .map(|i| (i as f64, if i % 2 == 0 { 1.0 + s } else { 1.0 - s }))
            .collect()
    }

    /// `cos(t)` sampled 25 times a period: the interpolated maxima sit at `t = 2 pi k` (to 1e-4
    /// of a period) with value 1 (the samples alone miss it by up to `1 - cos(pi / 25)` = 8e-3),
    /// and the range is 2.
    #[test]
    fn the_extrema_are_located_between_the_samples() {
        let dt = std::f64::consts::TAU / 25.0;
        let t: Vec<f64> = (0..90).map(|i| 0.3 + i as f64 * dt).collect();
        let (q, dq): (Vec<f64>, Vec<f64>) = t.iter().map(|t| (t.cos(), -t.sin())).unzip();
        let m = maxima(&q, &dq, dt);
        assert_eq!(m.len(), 3);
        for (k, (position, value)) in m.iter().enumerate() {
            let time = 0.3 + position * dt;
            assert!(
                (time - std::f64::consts::TAU * (k + 1) as f64).abs() < 5e-4,
                "{time}"
            );
            assert!((value - 1.0).abs() < 1e-5, "{value}");
        }
        let (lo, hi) = range(&q, &dq, dt, &m);
        assert!((hi - lo - 2.0).abs() < 2e-5, "{lo} {hi}");
    }

    #[test]
    fn a_steady_period_two_section_is_confirmed_a_shrinking_one_is_not() {
        let (mut steady, mut shrinking) = (None, None);
        let mut confirmed = (Vec::new(), Vec::new());
        for chunk in 0..4 {
            let (ok, c) = confirm(2, &two_cycle(0.1), steady);
            steady = Some(c);
            confirmed.0.push(ok);
            let (ok, c) = confirm(2, &two_cycle(0.1 * 0.7f64.powi(chunk)), shrinking);
            shrinking = Some(c);
            confirmed.1.push(ok);
        }
        assert_eq!(confirmed.0, [false, false, true, true]);
        assert_eq!(confirmed.1, [false; 4]);
        assert!(confirm(1, &two_cycle(0.0), None).0, "period 1 at once");
    }
}
