//! The second Lyapunov coefficient at a generalised Hopf (Bautin) point of
//! `x' = A x + B(x, x)/2 + C(x, x, x)/6 + D(x, x, x, x)/24 + E(x, x, x, x, x)/120 + ...`, by
//! Kuznetsov's formula (Kuznetsov, Elements of Applied Bifurcation Theory, 3rd ed., Sec. 8.7;
//! Kuznetsov, SIAM J. Numer. Anal. 36 (1999) 1104): with `A q = i omega q`,
//! `A^T p = -i omega p`, `<p, q> = 1` (`<u, v> = conj(u)^T v`),
//!
//! ```text
//! h20 = (2 i omega - A)^-1 B(q, q)            h11 = -A^-1 B(q, conj q)
//! G21 = <p, C(q, q, conj q) + B(conj q, h20) + 2 B(q, h11)>
//! h30 = (3 i omega - A)^-1 [C(q, q, q) + 3 B(q, h20)]
//! (i omega - A) h21 = C(q, q, conj q) + B(conj q, h20) + 2 B(q, h11) - G21 q,  <p, h21> = 0
//! h31 = (2 i omega - A)^-1 [D(q,q,q,conj q) + 3 C(q,q,h11) + 3 C(q,conj q,h20) + 3 B(h20,h11)
//!                           + B(conj q,h30) + 3 B(q,h21) - 3 G21 h20]
//! h22 = -A^-1 [D(q,q,conj q,conj q) + 4 C(q,conj q,h11) + C(conj q,conj q,h20) + C(q,q,h02)
//!              + 2 B(h11,h11) + 2 B(q,h12) + 2 B(conj q,h21) + B(h20,h02) - 2 (G21 + conj G21) h11]
//! G32 = <p, E(q,q,q,conj q,conj q) + D(q,q,q,h02) + 3 D(q,conj q,conj q,h20) + 6 D(q,q,conj q,h11)
//!           + C(conj q,conj q,h30) + 3 C(q,q,h12) + 6 C(q,conj q,h21) + 3 C(q,h20,h02)
//!           + 6 C(q,h11,h11) + 6 C(conj q,h20,h11) + 2 B(conj q,h31) + 3 B(q,h22)
//!           + B(h02,h30) + 3 B(h12,h20) + 6 B(h11,h21)>
//! ```
//!
//! with `h02 = conj h20`, `h12 = conj h21`. The normal form is
//! `w' = i omega w + G21/2 w |w|^2 + G32/12 w |w|^4`, and `l2 = Re(G32) / (12 omega)` (as
//! `l1 = Re(G21) / (2 omega)`, time scaled by `omega`).

use nalgebra::{Complex, DMatrix};

use crate::error::{Error, Result};
use crate::lyapunov::{null_vector, solve, Trilinear};

/// The multilinear forms up to order five: `D(x, y, z, w)` and `E(x, y, z, w, v)` beside
/// [`Trilinear`]'s `B` and `C`.
pub trait Quintilinear: Trilinear {
    /// `D(x, y, z, w)`, the fourth derivative.
    fn quadrilinear(&self, vectors: [&[Complex<f64>]; 4]) -> Vec<Complex<f64>>;
    /// `E(x, y, z, w, v)`, the fifth derivative.
    fn quintilinear(&self, vectors: [&[Complex<f64>]; 5]) -> Vec<Complex<f64>>;
}

/// The normal-form coefficients of a Hopf point up to fifth order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BautinCoefficients {
    /// `omega`.
    pub omega: f64,
    /// `G21` (`c1 = G21 / 2`).
    pub g21: Complex<f64>,
    /// `G32` (`c2 = G32 / 12`).
    pub g32: Complex<f64>,
    /// `l1 = Re(G21) / (2 omega)`.
    pub l1: f64,
    /// `l2 = Re(G32) / (12 omega)`.
    pub l2: f64,
}

type Vector = Vec<Complex<f64>>;

/// The forms and the linear part, with the small vector algebra of the formula.
struct Terms<'a, F: Quintilinear> {
    forms: &'a F,
    a: DMatrix<Complex<f64>>,
    n: usize,
}

fn zero(n: usize) -> Vector {
    vec![Complex::new(0.0, 0.0); n]
}

fn conj(v: &[Complex<f64>]) -> Vector {
    v.iter().map(|z| z.conj()).collect()
}

/// `sum_k c_k v_k`.
fn combine(parts: &[(f64, Vector)], n: usize) -> Vector {
    let mut out = zero(n);
    for (c, v) in parts {
        for (o, x) in out.iter_mut().zip(v) {
            *o += *c * x;
        }
    }
    out
}

fn add_scaled(v: &mut [Complex<f64>], c: Complex<f64>, w: &[Complex<f64>]) {
    for (x, y) in v.iter_mut().zip(w) {
        *x += c * y;
    }
}

impl<F: Quintilinear> Terms<'_, F> {
    fn b(&self, x: &[Complex<f64>], y: &[Complex<f64>]) -> Vector {
        self.forms.bilinear(x, y).unwrap_or_else(|| zero(self.n))
    }

    fn c(&self, x: &[Complex<f64>], y: &[Complex<f64>], z: &[Complex<f64>]) -> Vector {
        self.forms.trilinear(x, y, z)
    }

    /// `(shift i - A)^-1 v`.
    fn resolve(&self, shift: Complex<f64>, v: Vector) -> Result<Vector> {
        let m = DMatrix::from_fn(self.n, self.n, |r, c| {
            let diagonal = if r == c {
                shift
            } else {
                Complex::new(0.0, 0.0)
            };
            diagonal - self.a[(r, c)]
        });
        solve(m, v)
    }

    /// The solution `h` of `(i omega - A) h = v` with `<p, h> = 0` (the bordered system).
    fn bordered(
        &self,
        omega: f64,
        p: &[Complex<f64>],
        q: &[Complex<f64>],
        v: Vector,
    ) -> Result<Vector> {
        let n = self.n;
        let mut m = DMatrix::from_element(n + 1, n + 1, Complex::new(0.0, 0.0));
        for r in 0..n {
            for c in 0..n {
                let diagonal = if r == c {
                    Complex::new(0.0, omega)
                } else {
                    Complex::new(0.0, 0.0)
                };
                m[(r, c)] = diagonal - self.a[(r, c)];
            }
            m[(r, n)] = q[r];
            m[(n, r)] = p[r].conj();
        }
        let mut rhs = v;
        rhs.push(Complex::new(0.0, 0.0));
        let mut h = solve(m, rhs)?;
        h.truncate(n);
        Ok(h)
    }
}

/// `<p, v> = conj(p)^T v`.
fn inner(p: &[Complex<f64>], v: &[Complex<f64>]) -> Complex<f64> {
    p.iter().zip(v).map(|(a, b)| a.conj() * b).sum()
}

/// `G21`, `G32`, `l1` and `l2` at a Hopf point of `x' = A x + ...` with the forms `forms`; the
/// crossing pair is the eigenvalue with positive imaginary part closest to the axis.
///
/// ```
/// use hopf_eval::{bautin_coefficients, Quintilinear, Trilinear};
/// use nalgebra::{Complex, DMatrix};
/// type V = Vec<Complex<f64>>;
/// // The Bautin normal form at its GH point: x' = -y - x r^4, y' = x - y r^4 (r^2 = x^2 + y^2).
/// struct Bautin;
/// fn dot(a: &[Complex<f64>], b: &[Complex<f64>]) -> Complex<f64> { a[0] * b[0] + a[1] * b[1] }
/// impl Trilinear for Bautin {
///     fn trilinear(&self, _: &[Complex<f64>], _: &[Complex<f64>], _: &[Complex<f64>]) -> V {
///         vec![Complex::new(0.0, 0.0); 2]
///     }
/// }
/// impl Quintilinear for Bautin {
///     fn quadrilinear(&self, _: [&[Complex<f64>]; 4]) -> V {
///         vec![Complex::new(0.0, 0.0); 2]
///     }
///     // E of -x (x.x)^2: -8 sum_i v_i sum over the pairings of the others (v_a.v_b)(v_c.v_d).
///     fn quintilinear(&self, v: [&[Complex<f64>]; 5]) -> V {
///         let mut out = vec![Complex::new(0.0, 0.0); 2];
///         for i in 0..5 {
///             let r: Vec<usize> = (0..5).filter(|&k| k != i).collect();
///             for p in [[0, 1, 2, 3], [0, 2, 1, 3], [0, 3, 1, 2]] {
///                 let s = dot(v[r[p[0]]], v[r[p[1]]]) * dot(v[r[p[2]]], v[r[p[3]]]);
///                 for k in 0..2 {
///                     out[k] -= 8.0 * v[i][k] * s;
///                 }
///             }
///         }
///         out
///     }
/// }
/// let a = DMatrix::from_row_slice(2, 2, &[0.0, -1.0, 1.0, 0.0]);
/// let c = bautin_coefficients(&a, &Bautin).unwrap();
/// assert!(c.l1.abs() < 1e-12);
/// // z = x + i y = sqrt(2) w for <q, q> = 1, so z' = i z - z |z|^4 is w' = i w - 4 w |w|^4.
/// assert!((c.l2 + 4.0).abs() < 1e-12, "{c:?}");
/// ```
pub fn bautin_coefficients(
    a: &DMatrix<f64>,
    forms: &impl Quintilinear,
) -> Result<BautinCoefficients> {
    if !a.iter().all(|x| x.is_finite()) {
        return Err(Error::NoComplexPair);
    }
    let omega = a
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.im > 0.0)
        .min_by(|x, y| x.re.abs().total_cmp(&y.re.abs()))
        .ok_or(Error::NoComplexPair)?
        .im;
    let n = a.nrows();
    let t = Terms {
        forms,
        a: a.map(|x| Complex::new(x, 0.0)),
        n,
    };
    let i = Complex::new(0.0, 1.0);
    let shifted = DMatrix::from_fn(n, n, |r, c| {
        let diagonal = if r == c {
            i * omega
        } else {
            Complex::new(0.0, 0.0)
        };
        t.a[(r, c)] - diagonal
    });
    let q: Vector = null_vector(&shifted)?.iter().copied().collect();
    let p0: Vector = null_vector(&shifted.adjoint())?.iter().copied().collect();
    // <p, q> = 1: p = p0 / conj(<p0, q>).
    let scale = inner(&p0, &q).conj();
    let p: Vector = p0.iter().map(|z| z / scale).collect();
    let qb = conj(&q);
    let h20 = t.resolve(2.0 * i * omega, t.b(&q, &q))?;
    let h11 = t.resolve(Complex::new(0.0, 0.0), t.b(&q, &qb))?;
    let h02 = conj(&h20);
    let n21 = combine(
        &[
            (1.0, t.c(&q, &q, &qb)),
            (1.0, t.b(&qb, &h20)),
            (2.0, t.b(&q, &h11)),
        ],
        n,
    );
    let g21 = inner(&p, &n21);
    let mut r21 = n21;
    add_scaled(&mut r21, -g21, &q);
    let h21 = t.bordered(omega, &p, &q, r21)?;
    let h12 = conj(&h21);
    let h30 = t.resolve(
        3.0 * i * omega,
        combine(&[(1.0, t.c(&q, &q, &q)), (3.0, t.b(&q, &h20))], n),
    )?;
    let d = |v: [&[Complex<f64>]; 4]| forms.quadrilinear(v);
    let mut n31 = combine(
        &[
            (1.0, d([&q, &q, &q, &qb])),
            (3.0, t.c(&q, &q, &h11)),
            (3.0, t.c(&q, &qb, &h20)),
            (3.0, t.b(&h20, &h11)),
            (1.0, t.b(&qb, &h30)),
            (3.0, t.b(&q, &h21)),
        ],
        n,
    );
    add_scaled(&mut n31, -3.0 * g21, &h20);
    let h31 = t.resolve(2.0 * i * omega, n31)?;
    let mut n22 = combine(
        &[
            (1.0, d([&q, &q, &qb, &qb])),
            (4.0, t.c(&q, &qb, &h11)),
            (1.0, t.c(&qb, &qb, &h20)),
            (1.0, t.c(&q, &q, &h02)),
            (2.0, t.b(&h11, &h11)),
            (2.0, t.b(&q, &h12)),
            (2.0, t.b(&qb, &h21)),
            (1.0, t.b(&h20, &h02)),
        ],
        n,
    );
    add_scaled(&mut n22, -2.0 * (g21 + g21.conj()), &h11);
    let h22 = t.resolve(Complex::new(0.0, 0.0), n22)?;
    let n32 = combine(
        &[
            (1.0, forms.quintilinear([&q, &q, &q, &qb, &qb])),
            (1.0, d([&q, &q, &q, &h02])),
            (3.0, d([&q, &qb, &qb, &h20])),
            (6.0, d([&q, &q, &qb, &h11])),
            (1.0, t.c(&qb, &qb, &h30)),
            (3.0, t.c(&q, &q, &h12)),
            (6.0, t.c(&q, &qb, &h21)),
            (3.0, t.c(&q, &h20, &h02)),
            (6.0, t.c(&q, &h11, &h11)),
            (6.0, t.c(&qb, &h20, &h11)),
            (2.0, t.b(&qb, &h31)),
            (3.0, t.b(&q, &h22)),
            (1.0, t.b(&h02, &h30)),
            (3.0, t.b(&h12, &h20)),
            (6.0, t.b(&h11, &h21)),
        ],
        n,
    );
    let g32 = inner(&p, &n32);
    Ok(BautinCoefficients {
        omega,
        g21,
        g32,
        l1: g21.re / (2.0 * omega),
        l2: g32.re / (12.0 * omega),
    })
}
