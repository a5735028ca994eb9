//! Dormand and Prince's explicit Runge-Kutta pair of order 8(5,3) (DOP853, Hairer's tableau and
//! step-size control) on fixed-size states, its dense output of order 7 evaluated only at evenly
//! spaced sample times and handed to a callback: no allocation in a step, and the dense
//! output's three extra stages only in the steps that hold a sample.
//!
//! The arithmetic is that of `ode_solvers`' `Dop853` (0.6) operation for operation, without its
//! terms whose coefficient is zero, so that a run gives the same steps and the same samples to
//! the last bit (the tests check it against `ode_solvers` and against closed forms).

/// Why an integration was refused or stopped before its end, and where.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum Dop853Error {
    /// The span is not one: `t_end` must be finite and not negative, `dt` finite and positive.
    #[error("an integration needs a finite end time t_end >= 0 and a finite sample step dt > 0 (t_end = {t_end}, dt = {dt})")]
    BadSpan {
        /// The end time given.
        t_end: f64,
        /// The sample step given.
        dt: f64,
    },
    /// The step budget ran out.
    #[error("stopped at t = {0}, out of steps")]
    OutOfSteps(f64),
    /// The step size fell below the resolution of `t`.
    #[error("stopped at t = {0}, the step size underflowed")]
    StepUnderflow(f64),
    /// Hairer's stiffness test failed 15 times.
    #[error("stopped at t = {0}, the problem became stiff")]
    Stiff(f64),
}

/// The right-hand side `f` of an autonomous system `x' = f(x)` on `D` states: `eval(x, dx)`
/// writes `f(x)` into `dx`. Closures are ones; a type of its own may force its evaluation
/// inline into the stages.
pub trait VectorField<const D: usize> {
    /// `dx = f(x)`.
    fn eval(&mut self, x: &[f64; D], dx: &mut [f64; D]);
}

impl<const D: usize, F: FnMut(&[f64; D], &mut [f64; D])> VectorField<D> for F {
    #[inline(always)]
    fn eval(&mut self, x: &[f64; D], dx: &mut [f64; D]) {
        self(x, dx)
    }
}

/// Integrates the autonomous system `x' = f(x)` (`rhs`, see [`VectorField`]) from `x0`
/// at `t = 0` with DOP853 at relative tolerance `rtol` (absolute `rtol / 100`), in at most
/// `max_steps` steps, calling `sample(t, x)` at `t = 0, dt, 2 dt, ...` up to `t_end` (the
/// times accumulated by adding `dt`, the last one kept within `1e-9 dt` of `t_end`).
///
/// The steps are those of a run to `t_end + dt` (its last step shortened to end there), as
/// `hopf_eval`'s earlier `ode_solvers` driver took them; the integration stops once the last
/// sample is out.
///
/// ```
/// use hopf_eval::dop853_samples;
/// // x'' = -x from (1, 0): x = cos t.
/// let oscillator = |x: &[f64; 2], dx: &mut [f64; 2]| *dx = [x[1], -x[0]];
/// let t = std::f64::consts::PI;
/// let mut seen = Vec::new();
/// dop853_samples(oscillator, [1.0, 0.0], (t, t / 4.0), 1e-10, 10_000, |time, x| {
///     seen.push((time, x[0]))
/// })
/// .unwrap();
/// assert_eq!(seen.len(), 5);
/// for (time, x) in seen {
///     assert!((x - time.cos()).abs() < 1e-8, "x = cos t at t = {time}");
/// }
/// ```
pub fn dop853_samples<const D: usize>(
    mut rhs: impl VectorField<D>,
    x0: [f64; D],
    (t_end, dt): (f64, f64),
    rtol: f64,
    max_steps: u32,
    mut sample: impl FnMut(f64, &[f64; D]),
) -> Result<(), Dop853Error> {
    if !(t_end.is_finite() && t_end >= 0.0 && dt.is_finite() && dt > 0.0) {
        return Err(Dop853Error::BadSpan { t_end, dt });
    }
    let x_end = t_end + dt;
    let last_sample = t_end + 1e-9 * dt;
    let tolerance = Tolerance {
        rtol,
        atol: rtol / 100.0,
    };
    let mut control = StepControl::new(x_end);
    let mut y = x0;
    let mut k = [[0.0; D]; 16];
    rhs.eval(&y, &mut k[0]);
    let mut h = initial_step(&mut rhs, &y, &k[0], tolerance, control.h_max);
    sample(0.0, &y);
    let mut t_sample = dt;
    if t_sample > last_sample {
        return Ok(());
    }
    let (mut t, mut steps, mut last) = (0.0f64, 0u32, false);
    let mut stiffness = StiffnessTest::default();
    let mut dense = [[0.0; D]; 8];
    loop {
        if steps >= max_steps {
            return Err(Dop853Error::OutOfSteps(t));
        }
        if 0.1 * h.abs() <= f64::EPSILON * t.abs() {
            return Err(Dop853Error::StepUnderflow(t));
        }
        if t + 1.01 * h - x_end > 0.0 {
            h = x_end - t;
            last = true;
        }
        steps += 1;
        let stage12_input = stages(&mut rhs, &y, h, &mut k);
        let (y_new, err) = solution_and_error(&y, h, &k, tolerance);
        let Some(h_next) = control.next_step(err, h) else {
            last = false;
            h = control.h_new;
            continue;
        };
        let mut f_new = [0.0; D];
        rhs.eval(&y_new, &mut f_new);
        if stiffness.stiff(h, (&f_new, &k[11]), (&y_new, &stage12_input)) {
            return Err(Dop853Error::Stiff(t));
        }
        let t_old = t;
        t += h;
        // The dense output only where a sample falls in the step (at tight tolerances many
        // steps are shorter than `dt`).
        if t_sample <= t {
            dense_coefficients(&mut rhs, (&y, &y_new, &f_new), h, &mut k, &mut dense);
        }
        while t_sample <= t {
            let theta = (t_sample - t_old) / h;
            sample(t_sample, &interpolate(&dense, theta));
            t_sample += dt;
            if t_sample > last_sample {
                return Ok(());
            }
        }
        k[0] = f_new;
        y = y_new;
        if last {
            return Ok(());
        }
        h = h_next;
    }
}

/// The error weights' tolerances.
#[derive(Clone, Copy)]
struct Tolerance {
    rtol: f64,
    atol: f64,
}

impl Tolerance {
    /// The scale of component `x` (and `y`, the other end of the step).
    fn scale(self, x: f64, y: f64) -> f64 {
        self.atol + x.abs().max(y.abs()) * self.rtol
    }
}

/// Hairer's starting step for an 8th-order method from `y` with slope `f0`, at most `h_max`.
fn initial_step<const D: usize>(
    rhs: &mut impl VectorField<D>,
    y: &[f64; D],
    f0: &[f64; D],
    tolerance: Tolerance,
    h_max: f64,
) -> f64 {
    let (mut d0, mut d1) = (0.0f64, 0.0f64);
    for i in 0..D {
        let sc = tolerance.scale(y[i], 0.0);
        d0 += (y[i] / sc) * (y[i] / sc);
        d1 += (f0[i] / sc) * (f0[i] / sc);
    }
    let h0 = if d0 < 1e-10 || d1 < 1e-10 {
        1e-6
    } else {
        0.01 * (d0 / d1).sqrt()
    }
    .min(h_max);
    let mut y1 = [0.0; D];
    for i in 0..D {
        y1[i] = y[i] + f0[i] * h0;
    }
    let mut f1 = [0.0; D];
    rhs.eval(&y1, &mut f1);
    let mut d2 = 0.0f64;
    for i in 0..D {
        let sc = tolerance.scale(y[i], 0.0);
        d2 += ((f1[i] - f0[i]) / sc) * ((f1[i] - f0[i]) / sc);
    }
    let d2 = d2.sqrt() / h0;
    let h1 = if d1.sqrt().max(d2.abs()) <= 1e-15 {
        1e-6f64.max(h0.abs() * 1e-3)
    } else {
        (0.01 / d1.sqrt().max(d2)).powf(0.125)
    };
    (100.0 * h0.abs()).min(h1.min(h_max))
}

/// Hairer's step-size controller of DOP853 (exponent 1/8, no PI term, safety 0.9, the next
/// step within `[1/3, 6]` times the last, no growth right after a rejection).
struct StepControl {
    /// The ratio bounds `1 / fac_min` and `1 / fac_max`.
    facc1: f64,
    facc2: f64,
    h_max: f64,
    rejected: bool,
    /// The step to retry with after a rejection.
    h_new: f64,
}

impl StepControl {
    const SAFETY: f64 = 0.9;

    fn new(h_max: f64) -> StepControl {
        StepControl {
            facc1: 1.0 / (1.0 / 3.0),
            facc2: 1.0 / 6.0,
            h_max: h_max.abs(),
            rejected: false,
            h_new: 0.0,
        }
    }

    /// The next step after a step `h` of scaled error `err`: `Some` when the step is accepted,
    /// `None` (the retry in `h_new`) when it is not.
    fn next_step(&mut self, err: f64, h: f64) -> Option<f64> {
        let fac11 = err.powf(0.125);
        let fac = self.facc2.max(self.facc1.min(fac11 / Self::SAFETY));
        let mut h_new = h / fac;
        if err <= 1.0 {
            if h_new.abs() > self.h_max {
                h_new = self.h_max;
            }
            if self.rejected {
                h_new = h_new.abs().min(h.abs());
            }
            self.rejected = false;
            Some(h_new)
        } else {
            self.h_new = h / self.facc1.min(fac11 / Self::SAFETY);
            self.rejected = true;
            None
        }
    }
}

/// Hairer's stiffness test, every 1000 accepted steps and after each positive one: stiff after 15
/// positive tests without 6 negative ones in a row.
#[derive(Default)]
struct StiffnessTest {
    accepted: u32,
    positive: u32,
    negative: u32,
}

impl StiffnessTest {
    /// Counts an accepted step `h` (slopes `f` at its end and at stage 12, their arguments `y`)
    /// and says whether the problem has become stiff.
    fn stiff<const D: usize>(
        &mut self,
        h: f64,
        (f_end, f_12): (&[f64; D], &[f64; D]),
        (y_end, y_12): (&[f64; D], &[f64; D]),
    ) -> bool {
        self.accepted += 1;
        if !(self.accepted.is_multiple_of(1000) || self.positive > 0) {
            return false;
        }
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..D {
            num += (f_end[i] - f_12[i]) * (f_end[i] - f_12[i]);
            den += (y_end[i] - y_12[i]) * (y_end[i] - y_12[i]);
        }
        let h_lambda = if den > 0.0 {
            h * (num / den).sqrt()
        } else {
            0.0
        };
        if h_lambda > 6.1 {
            self.negative = 0;
            self.positive += 1;
            self.positive == 15
        } else {
            self.negative += 1;
            if self.negative == 6 {
                self.positive = 0;
            }
            false
        }
    }
}

/// `y + sum_j k_j (h a_j)` over the non-zero `(j, a_j)` of a row of the tableau.
fn stage_input<const D: usize, const M: usize>(
    y: &[f64; D],
    h: f64,
    k: &[[f64; D]; 16],
    row: &[(usize, f64); M],
) -> [f64; D] {
    let mut out = *y;
    for (j, a) in row {
        let ha = h * a;
        for i in 0..D {
            out[i] += k[*j][i] * ha;
        }
    }
    out
}

/// `y + (sum_j k_j a_j) h` (the form of the dense output's extra stages).
fn extra_stage_input<const D: usize, const M: usize>(
    y: &[f64; D],
    h: f64,
    k: &[[f64; D]; 16],
    row: &[(usize, f64); M],
) -> [f64; D] {
    let mut out = [0.0; D];
    for i in 0..D {
        let mut s = k[row[0].0][i] * row[0].1;
        for (j, a) in &row[1..] {
            s += k[*j][i] * a;
        }
        out[i] = y[i] + s * h;
    }
    out
}

/// `sum_j k_j w_j` over the non-zero weights `(j, w_j)`.
fn weighted<const D: usize, const M: usize>(k: &[[f64; D]; 16], w: &[(usize, f64); M]) -> [f64; D] {
    let mut out = [0.0; D];
    for i in 0..D {
        let mut s = k[w[0].0][i] * w[0].1;
        for (j, c) in &w[1..] {
            s += k[*j][i] * c;
        }
        out[i] = s;
    }
    out
}

/// Stages 2 to 12 of a step `h` from `y` into `k[1..12]` (`k[0]` holds the slope at `y`);
/// returns the argument of stage 12 (for the stiffness test).
fn stages<const D: usize>(
    rhs: &mut impl VectorField<D>,
    y: &[f64; D],
    h: f64,
    k: &mut [[f64; D]; 16],
) -> [f64; D] {
    let x = stage_input(y, h, k, &tableau::A2);
    rhs.eval(&x, &mut k[1]);
    let x = stage_input(y, h, k, &tableau::A3);
    rhs.eval(&x, &mut k[2]);
    let x = stage_input(y, h, k, &tableau::A4);
    rhs.eval(&x, &mut k[3]);
    let x = stage_input(y, h, k, &tableau::A5);
    rhs.eval(&x, &mut k[4]);
    let x = stage_input(y, h, k, &tableau::A6);
    rhs.eval(&x, &mut k[5]);
    let x = stage_input(y, h, k, &tableau::A7);
    rhs.eval(&x, &mut k[6]);
    let x = stage_input(y, h, k, &tableau::A8);
    rhs.eval(&x, &mut k[7]);
    let x = stage_input(y, h, k, &tableau::A9);
    rhs.eval(&x, &mut k[8]);
    let x = stage_input(y, h, k, &tableau::A10);
    rhs.eval(&x, &mut k[9]);
    let x = stage_input(y, h, k, &tableau::A11);
    rhs.eval(&x, &mut k[10]);
    let x = stage_input(y, h, k, &tableau::A12);
    rhs.eval(&x, &mut k[11]);
    x
}

/// The 8th-order solution at the end of the step and the step's scaled error (Hairer's
/// combination of the 5th- and 3rd-order estimates).
fn solution_and_error<const D: usize>(
    y: &[f64; D],
    h: f64,
    k: &[[f64; D]; 16],
    tolerance: Tolerance,
) -> ([f64; D], f64) {
    let slope = weighted(k, &tableau::B);
    let estimate5 = weighted(k, &tableau::E);
    let mut y_new = [0.0; D];
    let (mut err5, mut err3) = (0.0f64, 0.0f64);
    for i in 0..D {
        y_new[i] = y[i] + slope[i] * h;
        let sc = tolerance.scale(y[i], y_new[i]);
        let [b1, b2, b3] = tableau::BHH;
        let estimate3 = slope[i] - k[0][i] * b1 - k[8][i] * b2 - k[11][i] * b3;
        err5 += (estimate5[i] / sc) * (estimate5[i] / sc);
        err3 += (estimate3 / sc) * (estimate3 / sc);
    }
    let mut deno = err5 + 0.01 * err3;
    if deno <= 0.0 {
        deno = 1.0;
    }
    (y_new, h.abs() * err5 * (1.0 / (deno * D as f64)).sqrt())
}

/// The dense output's 8 coefficient vectors of an accepted step `h` from `y` to `y_new` (slope
/// `f_new` there), with the three extra stages into `k[13..16]`.
fn dense_coefficients<const D: usize>(
    rhs: &mut impl VectorField<D>,
    (y, y_new, f_new): (&[f64; D], &[f64; D], &[f64; D]),
    h: f64,
    k: &mut [[f64; D]; 16],
    dense: &mut [[f64; D]; 8],
) {
    k[12] = *f_new;
    for i in 0..D {
        let y_diff = y_new[i] - y[i];
        let bspl = k[0][i] * h - y_diff;
        dense[0][i] = y[i];
        dense[1][i] = y_diff;
        dense[2][i] = bspl;
        dense[3][i] = y_diff - f_new[i] * h - bspl;
    }
    for (r, d) in tableau::D_STAGES.iter().enumerate() {
        dense[4 + r] = weighted(k, d);
    }
    let x = extra_stage_input(y, h, k, &tableau::A14);
    rhs.eval(&x, &mut k[13]);
    let x = extra_stage_input(y, h, k, &tableau::A15);
    rhs.eval(&x, &mut k[14]);
    let x = extra_stage_input(y, h, k, &tableau::A16);
    rhs.eval(&x, &mut k[15]);
    for (r, d) in tableau::D_EXTRA.iter().enumerate() {
        let row = &mut dense[4 + r];
        for i in 0..D {
            row[i] =
                (row[i] + k[12][i] * d[0] + k[13][i] * d[1] + k[14][i] * d[2] + k[15][i] * d[3])
                    * h;
        }
    }
}

/// The dense output at `theta` in `[0, 1]` of the step.
fn interpolate<const D: usize>(r: &[[f64; D]; 8], theta: f64) -> [f64; D] {
    let theta1 = 1.0 - theta;
    let mut out = [0.0; D];
    for i in 0..D {
        out[i] = r[0][i]
            + (r[1][i]
                + (r[2][i]
                    + (r[3][i]
                        + (r[4][i] + (r[5][i] + (r[6][i] + r[7][i] * theta) * theta1) * theta)
                            * theta1)
                        * theta)
                    * theta1)
                * theta;
    }
    out
}

/// Hairer's coefficients of DOP853 (`dop853.f`, Hairer, Norsett and Wanner, *Solving Ordinary
/// Differential Equations I*, 2nd ed., Section II.10), only the non-zero ones, each as `(j, a)`
/// with `j` the 0-based stage; the stage slopes live in `k[0..12]` (stages 1 to 12), `k[12]`
/// (the slope at the step's end) and `k[13..16]` (the dense output's stages 14 to 16).
// The digits as published (`dop853.f`); each literal rounds to the nearest f64.
#[allow(clippy::excessive_precision)]
mod tableau {
    pub const A2: [(usize, f64); 1] = [(0, 5.26001519587677318785587544488E-2)];
    pub const A3: [(usize, f64); 2] = [
        (0, 1.97250569845378994544595329183E-2),
        (1, 5.91751709536136983633785987549E-2),
    ];
    pub const A4: [(usize, f64); 2] = [
        (0, 2.95875854768068491816892993775E-2),
        (2, 8.87627564304205475450678981324E-2),
    ];
    pub const A5: [(usize, f64); 3] = [
        (0, 2.41365134159266685502369798665E-1),
        (2, -8.84549479328286085344864962717E-1),
        (3, 9.24834003261792003115737966543E-1),
    ];
    pub const A6: [(usize, f64); 3] = [
        (0, 3.7037037037037037037037037037E-2),
        (3, 1.70828608729473871279604482173E-1),
        (4, 1.25467687566822425016691814123E-1),
    ];
    pub const A7: [(usize, f64); 4] = [
        (0, 3.7109375E-2),
        (3, 1.70252211019544039314978060272E-1),
        (4, 6.02165389804559606850219397283E-2),
        (5, -1.7578125E-2),
    ];
    pub const A8: [(usize, f64); 5] = [
        (0, 3.70920001185047927108779319836E-2),
        (3, 1.70383925712239993810214054705E-1),
        (4, 1.07262030446373284651809199168E-1),
        (5, -1.53194377486244017527936158236E-2),
        (6, 8.27378916381402288758473766002E-3),
    ];
    pub const A9: [(usize, f64); 6] = [
        (0, 6.24110958716075717114429577812E-1),
        (3, -3.36089262944694129406857109825E0),
        (4, -8.68219346841726006818189891453E-1),
        (5, 2.75920996994467083049415600797E1),
        (6, 2.01540675504778934086186788979E1),
        (7, -4.34898841810699588477366255144E1),
    ];
    pub const A10: [(usize, f64); 7] = [
        (0, 4.77662536438264365890433908527E-1),
        (3, -2.48811461997166764192642586468E0),
        (4, -5.90290826836842996371446475743E-1),
        (5, 2.12300514481811942347288949897E1),
        (6, 1.52792336328824235832596922938E1),
        (7, -3.32882109689848629194453265587E1),
        (8, -2.03312017085086261358222928593E-2),
    ];
    pub const A11: [(usize, f64); 8] = [
        (0, -9.3714243008598732571704021658E-1),
        (3, 5.18637242884406370830023853209E0),
        (4, 1.09143734899672957818500254654E0),
        (5, -8.14978701074692612513997267357E0),
        (6, -1.85200656599969598641566180701E1),
        (7, 2.27394870993505042818970056734E1),
        (8, 2.49360555267965238987089396762E0),
        (9, -3.0467644718982195003823669022E0),
    ];
    pub const A12: [(usize, f64); 9] = [
        (0, 2.27331014751653820792359768449E0),
        (3, -1.05344954667372501984066689879E1),
        (4, -2.00087205822486249909675718444E0),
        (5, -1.79589318631187989172765950534E1),
        (6, 2.79488845294199600508499808837E1),
        (7, -2.85899827713502369474065508674E0),
        (8, -8.87285693353062954433549289258E0),
        (9, 1.23605671757943030647266201528E1),
        (10, 6.43392746015763530355970484046E-1),
    ];
    /// The weights of the 8th-order solution.
    pub const B: [(usize, f64); 8] = [
        (0, 5.42937341165687622380535766363E-2),
        (5, 4.45031289275240888144113950566E0),
        (6, 1.89151789931450038304281599044E0),
        (7, -5.8012039600105847814672114227E0),
        (8, 3.1116436695781989440891606237E-1),
        (9, -1.52160949662516078556178806805E-1),
        (10, 2.01365400804030348374776537501E-1),
        (11, 4.47106157277725905176885569043E-2),
    ];
    /// The 3rd-order estimate's weights of stages 1, 9 and 12.
    pub const BHH: [f64; 3] = [
        0.244094488188976377952755905512E+00,
        0.733846688281611857341361741547E+00,
        0.220588235294117647058823529412E-01,
    ];
    /// The 5th-order error estimate's weights.
    pub const E: [(usize, f64); 8] = [
        (0, 0.1312004499419488073250102996E-01),
        (5, -0.1225156446376204440720569753E+01),
        (6, -0.4957589496572501915214079952E+00),
        (7, 0.1664377182454986536961530415E+01),
        (8, -0.3503288487499736816886487290E+00),
        (9, 0.3341791187130174790297318841E+00),
        (10, 0.8192320648511571246570742613E-01),
        (11, -0.2235530786388629525884427845E-01),
    ];
    /// The extra stages 14, 15 and 16 of the dense output (`k[12]` is the slope at the end).
    pub const A14: [(usize, f64); 8] = [
        (0, 5.61675022830479523392909219681E-2),
        (6, 2.53500210216624811088794765333E-1),
        (7, -2.46239037470802489917441475441E-1),
        (8, -1.24191423263816360469010140626E-1),
        (9, 1.5329179827876569731206322685E-1),
        (10, 8.20105229563468988491666602057E-3),
        (11, 7.56789766054569976138603589584E-3),
        (12, -8.298E-3),
    ];
    pub const A15: [(usize, f64); 8] = [
        (0, 3.18346481635021405060768473261E-2),
        (5, 2.83009096723667755288322961402E-2),
        (6, 5.35419883074385676223797384372E-2),
        (7, -5.49237485713909884646569340306E-2),
        (10, -1.08347328697249322858509316994E-4),
        (11, 3.82571090835658412954920192323E-4),
        (12, -3.40465008687404560802977114492E-4),
        (13, 1.41312443674632500278074618366E-1),
    ];
    pub const A16: [(usize, f64); 8] = [
        (0, -4.28896301583791923408573538692E-1),
        (5, -4.69762141536116384314449447206E0),
        (6, 7.68342119606259904184240953878E0),
        (7, 4.06898981839711007970213554331E0),
        (8, 3.56727187455281109270669543021E-1),
        (12, -1.39902416515901462129418009734E-3),
        (13, 2.9475147891527723389556272149E0),
        (14, -9.15095847217987001081870187138E0),
    ];
    /// The dense output's coefficients 4 to 7 on stages 1 to 12.
    pub const D_STAGES: [[(usize, f64); 8]; 4] = [
        [
            (0, -0.84289382761090128651353491142E+01),
            (5, 0.56671495351937776962531783590E+00),
            (6, -0.30689499459498916912797304727E+01),
            (7, 0.23846676565120698287728149680E+01),
            (8, 0.21170345824450282767155149946E+01),
            (9, -0.87139158377797299206789907490E+00),
            (10, 0.22404374302607882758541771650E+01),
            (11, 0.63157877876946881815570249290E+00),
        ],
        [
            (0, 0.10427508642579134603413151009E+02),
            (5, 0.24228349177525818288430175319E+03),
            (6, 0.16520045171727028198505394887E+03),
            (7, -0.37454675472269020279518312152E+03),
            (8, -0.22113666853125306036270938578E+02),
            (9, 0.77334326684722638389603898808E+01),
            (10, -0.30674084731089398182061213626E+02),
            (11, -0.93321305264302278729567221706E+01),
        ],
        [
            (0, 0.19985053242002433820987653617E+02),
            (5, -0.38703730874935176555105901742E+03),
            (6, -0.18917813819516756882830838328E+03),
            (7, 0.52780815920542364900561016686E+03),
            (8, -0.11573902539959630126141871134E+02),
            (9, 0.68812326946963000169666922661E+01),
            (10, -0.10006050966910838403183860980E+01),
            (11, 0.77771377980534432092869265740E+00),
        ],
        [
            (0, -0.25693933462703749003312586129E+02),
            (5, -0.15418974869023643374053993627E+03),
            (6, -0.23152937917604549567536039109E+03),
            (7, 0.35763911791061412378285349910E+03),
            (8, 0.93405324183624310003907691704E+02),
            (9, -0.37458323136451633156875139351E+02),
            (10, 0.10409964950896230045147246184E+03),
            (11, 0.29840293426660503123344363579E+02),
        ],
    ];
    /// The dense output's coefficients 4 to 7 on the slope at the end and stages 14 to 16.
    pub const D_EXTRA: [[f64; 4]; 4] = [
        [
            -0.88990336451333310820698117400E-01,
            0.18148505520854727256656404962E+02,
            -0.91946323924783554000451984436E+01,
            -0.44360363875948939664310572000E+01,
        ],
        [
            0.15697238121770843886131091075E+02,
            -0.31139403219565177677282850411E+02,
            -0.93529243588444783865713862664E+01,
            0.35816841486394083752465898540E+02,
        ],
        [
            -0.27782057523535084065932004339E+01,
            -0.60196695231264120758267380846E+02,
            0.84320405506677161018159903784E+02,
            0.11992291136182789328035130030E+02,
        ],
        [
            -0.43533456590011143754432175058E+02,
            0.96324553959188282948394950600E+02,
            -0.39177261675615439165231486172E+02,
            -0.14972683625798562581422125276E+03,
        ],
    ];
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix4, Vector4};

    /// The samples of a run, as `(t, x)`.
    fn samples<const D: usize>(
        rhs: impl FnMut(&[f64; D], &mut [f64; D]),
        x0: [f64; D],
        span: (f64, f64),
        rtol: f64,
    ) -> Vec<(f64, [f64; D])> {
        let mut out = Vec::new();
        dop853_samples(rhs, x0, span, rtol, 1_000_000, |t, x| out.push((t, *x))).unwrap();
        out
    }

    /// Two van der Pol oscillators coupled by a spring: non-linear, self-excited.
    fn coupled_van_der_pol(x: &[f64; 4], dx: &mut [f64; 4]) {
        let [q1, q2, v1, v2] = *x;
        *dx = [
            v1,
            v2,
            1.5 * (1.0 - q1 * q1) * v1 - q1 + 0.3 * (q2 - q1),
            1.5 * (1.0 - q2 * q2) * v2 - 1.3 * q2 + 0.3 * (q1 - q2),
        ];
    }

    struct OdeSolversSystem;

    impl ode_solvers::System<f64, Vector4<f64>> for OdeSolversSystem {
        fn system(&self, _t: f64, x: &Vector4<f64>, dx: &mut Vector4<f64>) {
            let mut out = [0.0; 4];
            coupled_van_der_pol(&[x[0], x[1], x[2], x[3]], &mut out);
            dx.copy_from_slice(&out);
        }
    }

    #[test]
    fn a_harmonic_oscillator_follows_cos_and_sin() {
        let run = samples(
            |x, dx: &mut [f64; 2]| *dx = [x[1], -x[0]],
            [1.0, 0.0],
            (50.0, 0.1),
            1e-10,
        );
        assert_eq!(run.len(), 501);
        for (t, x) in run {
            assert!((x[0] - t.cos()).abs() < 1e-8, "q at t = {t}: {}", x[0]);
            assert!((x[1] + t.sin()).abs() < 1e-8, "q' at t = {t}: {}", x[1]);
        }
    }

    /// Two damped coupled oscillators `x' = A x` against `exp(A t) x0` (nalgebra's matrix
    /// exponential, by Pade approximation with scaling and squaring: independent of any
    /// integrator).
    #[test]
    fn a_linear_system_follows_its_matrix_exponential() {
        #[rustfmt::skip]
        let a = Matrix4::new(
            0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            -2.0, 1.0, -0.1, 0.0,
            1.0, -3.0, 0.0, -0.2,
        );
        let x0 = Vector4::new(1.0, -0.5, 0.0, 0.3);
        let rhs = |x: &[f64; 4], dx: &mut [f64; 4]| {
            let y = a * Vector4::from_column_slice(x);
            dx.copy_from_slice(y.as_slice());
        };
        let run = samples(rhs, [1.0, -0.5, 0.0, 0.3], (20.0, 0.25), 1e-10);
        assert_eq!(run.len(), 81);
        for (t, x) in run {
            let exact = (a * t).exp() * x0;
            for i in 0..4 {
                assert!(
                    (x[i] - exact[i]).abs() < 1e-8,
                    "x_{i} at t = {t}: {} against {}",
                    x[i],
                    exact[i]
                );
            }
        }
    }

    /// The same steps as `ode_solvers`' `Dop853` with the same settings (run to `t_end + dt`,
    /// safety 0.9, no PI term, step ratio in `[1/3, 6]`), so the same samples.
    #[test]
    fn the_samples_are_those_of_ode_solvers() {
        let (t_end, dt, rtol) = (30.0, 0.05, 1e-10);
        let x0 = [2.0, 0.0, 0.0, 0.5];
        let ours = samples(coupled_van_der_pol, x0, (t_end, dt), rtol);
        let mut theirs = ode_solvers::Dop853::from_param(
            OdeSolversSystem,
            0.0,
            t_end + dt,
            dt,
            Vector4::from_column_slice(&x0),
            rtol,
            rtol / 100.0,
            0.9,
            0.0,
            1.0 / 3.0,
            6.0,
            t_end + dt,
            0.0,
            1_000_000,
            1000,
            ode_solvers::dop_shared::OutputType::Dense,
        );
        theirs.integrate().unwrap();
        let (times, states) = theirs.results().get();
        let kept = times.partition_point(|t| *t <= t_end + 1e-9 * dt);
        assert_eq!(ours.len(), kept);
        for ((t, x), (their_t, their_x)) in ours.iter().zip(times.iter().zip(states)) {
            assert_eq!(t, their_t);
            for i in 0..4 {
                assert!(
                    (x[i] - their_x[i]).abs() <= 1e-13 * (1.0 + x[i].abs()),
                    "x_{i} at t = {t}: {} against {}",
                    x[i],
                    their_x[i]
                );
            }
        }
    }

    #[test]
    fn a_bad_span_is_refused() {
        for span in [
            (1.0, 0.0),
            (1.0, -0.1),
            (f64::NAN, 0.1),
            (-1.0, 0.1),
            (1.0, f64::INFINITY),
        ] {
            let result = dop853_samples(coupled_van_der_pol, [1.0; 4], span, 1e-10, 100, |_, _| {});
            assert!(
                matches!(result, Err(Dop853Error::BadSpan { .. })),
                "{span:?}: {result:?}"
            );
        }
    }

    #[test]
    fn a_short_step_budget_stops_the_run_where_it_ran_out() {
        let mut last = 0.0;
        let result = dop853_samples(
            coupled_van_der_pol,
            [2.0, 0.0, 0.0, 0.5],
            (30.0, 0.05),
            1e-10,
            20,
            |t, _| last = t,
        );
        let Err(Dop853Error::OutOfSteps(t)) = result else {
            panic!("{result:?}")
        };
        assert!(
            t > 0.0 && t < 30.0 && last <= t,
            "stopped at {t}, last sample {last}"
        );
    }
}
