//! Where a Hurwitz minor's coefficients can be non-zero: per grid variable a progression of
//! exponents (probed), cut by weighted-degree limits that follow from the characteristic
//! coefficients. The set of indices is a lower set, so Newton interpolation needs the values
//! at its own nodes only.

use hopf_poly::modular::AxisExponents;

/// A minor's support in the indices of its axes: the box of the axes' counts, cut by limits
/// `sum_v w_v e_v <= limit` on the exponents `e_v` (non-negative weights, so the set is lower).
#[derive(Clone, Debug)]
pub(crate) struct Support {
    pub(crate) axes: Vec<AxisExponents>,
    limits: Vec<(Vec<usize>, usize)>,
}

impl Support {
    /// The support of `D_m` with `axes` from the probes, cut by every weight vector of
    /// `weights`. For weights `w`, `h_k` the largest weighted degree of `a_k` and
    /// `delta = max_k h_k / k`, every term of `D_m` is a product `a_(2r - s(r))` over the rows
    /// `r = 1..m` (`s` a permutation), of weighted degree at most
    /// `delta sum_r (2r - s(r)) = delta m (m + 1) / 2`.
    pub(crate) fn new(
        axes: Vec<AxisExponents>,
        m: usize,
        weights: &[Vec<usize>],
        heights: &[Vec<usize>],
    ) -> Support {
        let limits = weights
            .iter()
            .zip(heights)
            .map(|(w, h)| {
                let limit = h
                    .iter()
                    .enumerate()
                    .skip(1)
                    .map(|(k, &hk)| hk * m * (m + 1) / (2 * k))
                    .max()
                    .unwrap_or(0);
                (w.clone(), limit)
            })
            .collect();
        Support { axes, limits }
    }

    /// Whether the box index `index` (one entry per axis) is in the support.
    pub(crate) fn contains(&self, index: &[usize]) -> bool {
        index.iter().zip(&self.axes).all(|(&i, a)| i < a.count)
            && self.limits.iter().all(|(w, limit)| {
                let degree: usize = index
                    .iter()
                    .zip(&self.axes)
                    .zip(w)
                    .map(|((&i, a), &w)| w * a.exponent(i))
                    .sum();
                degree <= *limit
            })
    }

    /// The number of nodes on each axis (the box).
    pub(crate) fn dims(&self) -> Vec<usize> {
        self.axes.iter().map(|a| a.count).collect()
    }

    /// The support's box indices in box order (last axis fastest).
    pub(crate) fn indices(&self) -> Vec<Vec<usize>> {
        let dims = self.dims();
        let size: usize = dims.iter().product();
        let mut index = vec![0usize; dims.len()];
        let mut out = Vec::new();
        for _ in 0..size {
            if self.contains(&index) {
                out.push(index.clone());
            }
            for v in (0..dims.len()).rev() {
                index[v] += 1;
                if index[v] < dims[v] {
                    break;
                }
                index[v] = 0;
            }
        }
        out
    }

    /// The exponents of the box index `index`.
    pub(crate) fn exponents(&self, index: &[usize]) -> Vec<u32> {
        index
            .iter()
            .zip(&self.axes)
            .map(|(&i, a)| a.exponent(i) as u32)
            .collect()
    }
}
