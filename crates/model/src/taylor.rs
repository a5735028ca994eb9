//! The exact first, second and third derivatives of a model's right-hand sides by the states
//! (functions of states and parameters): what Newton's method, `alpha` and Kuznetsov's
//! Lyapunov coefficient evaluate at a numeric Hopf point.

use hopf_poly::RationalFunction;

use crate::error::Error;
use crate::model::{algebra_error, Model};

/// One non-zero entry `d^k f_i / dx_j ...` of a derivative tensor; `index` is `[i, j, ..]`
/// with the state indices non-decreasing (the tensors are symmetric in them).
#[derive(Clone, Debug)]
pub struct TensorEntry {
    /// `[equation, state, state, ..]`.
    pub index: Vec<usize>,
    /// The derivative, over the model's variables.
    pub value: RationalFunction,
}

/// The non-zero entries of the Jacobian, the second and the third derivative tensors.
#[derive(Clone, Debug)]
pub struct TaylorTerms {
    /// `d f_i / d x_j`.
    pub jacobian: Vec<TensorEntry>,
    /// `d^2 f_i / d x_j d x_k`, `j <= k`.
    pub second: Vec<TensorEntry>,
    /// `d^3 f_i / d x_j d x_k d x_l`, `j <= k <= l`.
    pub third: Vec<TensorEntry>,
}

impl Model {
    /// The derivative tensors of the right-hand sides up to order three.
    pub fn taylor_terms(&self) -> Result<TaylorTerms, Error> {
        let n = self.states.len();
        let derive = |f: &RationalFunction, j: usize| -> Result<RationalFunction, Error> {
            let place = format!("a derivative by {}", self.states[j]);
            let d = f
                .derivative_by(&self.states[j])
                .map_err(|e| algebra_error(&place, e))?;
            self.cancel(&d)
        };
        let mut terms = TaylorTerms {
            jacobian: Vec::new(),
            second: Vec::new(),
            third: Vec::new(),
        };
        for (i, f) in self.equations.iter().enumerate() {
            for j in 0..n {
                let fj = derive(f, j)?;
                if fj.is_zero() {
                    continue;
                }
                for k in j..n {
                    let fjk = derive(&fj, k)?;
                    if fjk.is_zero() {
                        continue;
                    }
                    for l in k..n {
                        let fjkl = derive(&fjk, l)?;
                        if !fjkl.is_zero() {
                            terms.third.push(TensorEntry {
                                index: vec![i, j, k, l],
                                value: fjkl,
                            });
                        }
                    }
                    terms.second.push(TensorEntry {
                        index: vec![i, j, k],
                        value: fjk,
                    });
                }
                terms.jacobian.push(TensorEntry {
                    index: vec![i, j],
                    value: fj,
                });
            }
        }
        Ok(terms)
    }

    /// The fourth and fifth derivative tensors of the right-hand sides (what the second
    /// Lyapunov coefficient needs), from the third ones in `terms`.
    pub(crate) fn higher_terms(
        &self,
        terms: &TaylorTerms,
    ) -> Result<(Vec<TensorEntry>, Vec<TensorEntry>), Error> {
        let fourth = self.next_order(&terms.third)?;
        let fifth = self.next_order(&fourth)?;
        Ok((fourth, fifth))
    }

    /// The non-zero derivatives of `entries` by one more state, indices kept non-decreasing.
    fn next_order(&self, entries: &[TensorEntry]) -> Result<Vec<TensorEntry>, Error> {
        let mut out = Vec::new();
        for entry in entries {
            let last = entry.index[entry.index.len() - 1];
            for (m, state) in self.states.iter().enumerate().skip(last) {
                let place = format!("a derivative by {state}");
                let d = entry
                    .value
                    .derivative_by(state)
                    .map_err(|e| algebra_error(&place, e))?;
                let d = self.cancel(&d)?;
                if !d.is_zero() {
                    let mut index = entry.index.clone();
                    index.push(m);
                    out.push(TensorEntry { index, value: d });
                }
            }
        }
        Ok(out)
    }
}
