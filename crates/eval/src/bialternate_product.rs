//! The bialternate product `2A (.) I`, whose determinant is `prod_{i<j} (lambda_i + lambda_j)`:
//! the Hopf test function of continuation tools such as MatCont.

use nalgebra::DMatrix;

/// `2A (.) I` of order `n(n-1)/2`, rows and columns indexed by pairs `(p, q)`, `p > q`
/// (Kuznetsov, Elements of Applied Bifurcation Theory, Sec. 10.2).
pub fn bialternate_product(a: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let pairs: Vec<(usize, usize)> = (1..n).flat_map(|p| (0..p).map(move |q| (p, q))).collect();
    let m = pairs.len();
    DMatrix::from_fn(m, m, |row, col| {
        let (p, q) = pairs[row];
        let (r, s) = pairs[col];
        if r == q {
            -a[(p, s)]
        } else if r != p && s == q {
            a[(p, r)]
        } else if r == p && s == q {
            a[(p, p)] + a[(q, q)]
        } else if r == p && s != q {
            a[(q, s)]
        } else if s == p {
            -a[(q, r)]
        } else {
            0.0
        }
    })
}

/// `det(2A (.) I)`.
pub fn bialternate_determinant(a: &DMatrix<f64>) -> f64 {
    bialternate_product(a).determinant()
}
