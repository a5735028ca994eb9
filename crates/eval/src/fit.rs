//! A small Levenberg-Marquardt least-squares fit, for recovering the paper's unprinted inputs.

use crate::error::{Error, Result};

/// The outcome of a fit.
#[derive(Clone, Debug)]
pub struct Fit<const K: usize> {
    /// The fitted parameters.
    pub parameters: [f64; K],
    /// Residuals at the solution.
    pub residuals: Vec<f64>,
    /// Iterations used.
    pub iterations: usize,
}

/// Minimises `sum r_i(x)^2` from `start` by Levenberg-Marquardt with a forward-difference
/// Jacobian (relative step 1e-7). Stops when a step changes the cost by less than 1e-15 relative.
pub fn least_squares<const K: usize, E: From<Error>>(
    residuals: impl Fn(&[f64; K]) -> Result<Vec<f64>, E>,
    start: [f64; K],
) -> Result<Fit<K>, E> {
    let cost = |r: &[f64]| r.iter().map(|x| x * x).sum::<f64>();
    let mut x = start;
    let mut r = residuals(&x)?;
    let mut damping = 1e-3;
    for iteration in 0..200 {
        let jacobian = forward_jacobian(&residuals, &x, &r)?;
        // Normal equations (J^T J + damping diag) dx = -J^T r.
        let mut jtj = [[0.0; K]; K];
        let mut jtr = [0.0; K];
        for (i, ri) in r.iter().enumerate() {
            for a in 0..K {
                jtr[a] += jacobian[i][a] * ri;
                for b in 0..K {
                    jtj[a][b] += jacobian[i][a] * jacobian[i][b];
                }
            }
        }
        let mut improved = false;
        for _ in 0..30 {
            let mut system = jtj;
            for (a, row) in system.iter_mut().enumerate() {
                row[a] *= 1.0 + damping;
            }
            let Some(step) = solve(system, jtr.map(|v| -v)) else {
                damping *= 10.0;
                continue;
            };
            let mut trial = x;
            for a in 0..K {
                trial[a] += step[a];
            }
            if let Ok(rt) = residuals(&trial) {
                if cost(&rt) < cost(&r) {
                    let relative_change = (cost(&r) - cost(&rt)) / cost(&r).max(f64::MIN_POSITIVE);
                    x = trial;
                    r = rt;
                    damping = (damping / 10.0).max(1e-12);
                    improved = true;
                    if relative_change < 1e-15 {
                        return Ok(Fit {
                            parameters: x,
                            residuals: r,
                            iterations: iteration + 1,
                        });
                    }
                    break;
                }
            }
            damping *= 10.0;
        }
        if !improved {
            return Ok(Fit {
                parameters: x,
                residuals: r,
                iterations: iteration + 1,
            });
        }
    }
    Err(Error::NoConvergence("least-squares fit").into())
}

fn forward_jacobian<const K: usize, E>(
    residuals: &impl Fn(&[f64; K]) -> Result<Vec<f64>, E>,
    x: &[f64; K],
    r: &[f64],
) -> Result<Vec<[f64; K]>, E> {
    let mut jacobian = vec![[0.0; K]; r.len()];
    for a in 0..K {
        let h = 1e-7 * x[a].abs().max(1e-7);
        let mut shifted = *x;
        shifted[a] += h;
        let rs = residuals(&shifted)?;
        for (i, row) in jacobian.iter_mut().enumerate() {
            row[a] = (rs[i] - r[i]) / h;
        }
    }
    Ok(jacobian)
}

/// Gaussian elimination with partial pivoting; `None` if singular.
fn solve<const K: usize>(mut m: [[f64; K]; K], mut b: [f64; K]) -> Option<[f64; K]> {
    for col in 0..K {
        let pivot = (col..K).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[pivot][col].abs() < 1e-300 {
            return None;
        }
        m.swap(col, pivot);
        b.swap(col, pivot);
        let pivot_row = m[col];
        for row in col + 1..K {
            let f = m[row][col] / pivot_row[col];
            for (x, p) in m[row].iter_mut().zip(pivot_row).skip(col) {
                *x -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; K];
    for row in (0..K).rev() {
        let s: f64 = (row + 1..K).map(|k| m[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / m[row][row];
    }
    Some(x)
}
