//! Weighted homogeneity: when every entry of `lambda I - A` is homogeneous under weights of the
//! variables (and of lambda), one variable can be set to 1 before the derivation and restored
//! afterwards from the known weight of each result, which makes the derivation lighter.

use hopf_poly::{Poly, VarMap};

use crate::error::{Error, Result};

/// Weights under which `lambda I - A` is homogeneous: `a_k` then has weight `k * lambda` and
/// `Delta_m` weight `lambda * m (m + 1) / 2`. The variable `eliminated` is set to 1.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Homogeneity {
    eliminated: String,
    weights: Vec<(String, u32)>,
    lambda: u32,
}

impl Homogeneity {
    /// The rule with `weights` for every variable (the eliminated one included, with a weight
    /// of at least 1) and the weight of lambda.
    pub fn new(eliminated: &str, weights: &[(&str, u32)], lambda: u32) -> Homogeneity {
        Homogeneity {
            eliminated: eliminated.to_string(),
            weights: weights.iter().map(|&(n, w)| (n.to_string(), w)).collect(),
            lambda,
        }
    }

    /// The variable that is set to 1.
    pub fn eliminated(&self) -> &str {
        &self.eliminated
    }

    /// The weight of `name`.
    pub fn weight(&self, name: &str) -> Result<u32> {
        self.weights
            .iter()
            .find(|(n, _)| n == name)
            .map(|&(_, w)| w)
            .ok_or_else(|| Error::UnweightedVariable(name.to_string()))
    }

    /// The weights of the variables other than the eliminated one: under them `a_k` (with the
    /// eliminated variable set to 1) has weighted degree at most `k` times the weight of lambda.
    pub fn remaining_weights(&self) -> Vec<(String, u32)> {
        self.weights
            .iter()
            .filter(|(n, _)| *n != self.eliminated)
            .cloned()
            .collect()
    }

    /// The weight of `a_k`.
    pub fn coefficient_weight(&self, k: usize) -> u32 {
        self.lambda * k as u32
    }

    /// The weight of `Delta_m`.
    pub fn minor_weight(&self, m: usize) -> u32 {
        self.lambda * (m * (m + 1) / 2) as u32
    }

    /// `p` with the eliminated variable set to 1.
    pub fn dehomogenise(&self, p: &Poly) -> Result<Poly> {
        Ok(p.substitute_by(&self.eliminated, &p.one())?)
    }

    /// The homogeneous polynomial of weight `total` over `vars` whose value at
    /// `eliminated = 1` is `p`.
    pub fn restore(&self, p: &Poly, total: u32, vars: &VarMap) -> Result<Poly> {
        let names = p.vars().names();
        let target = vars
            .index_of(&self.eliminated)
            .ok_or_else(|| Error::UnweightedVariable(self.eliminated.clone()))?;
        let weight = self.weight(&self.eliminated)?.max(1);
        let terms = p
            .terms()
            .map(|(c, e)| {
                let mut full = vec![0u16; vars.len()];
                let mut used = 0u32;
                for (name, &k) in names.iter().zip(e) {
                    if name == &self.eliminated || k == 0 {
                        continue;
                    }
                    used += self.weight(name)? * u32::from(k);
                    let index = vars
                        .index_of(name)
                        .ok_or_else(|| Error::UnweightedVariable(name.clone()))?;
                    full[index] = k;
                }
                let rest = total
                    .checked_sub(used)
                    .ok_or(Error::NotHomogeneous { found: used, total })?;
                if rest % weight != 0 {
                    return Err(Error::NotHomogeneous { found: used, total });
                }
                full[target] = u16::try_from(rest / weight).map_err(|_| {
                    hopf_poly::Error::ExponentOverflow {
                        variable: self.eliminated.clone(),
                        exponent: u64::from(rest / weight),
                    }
                })?;
                Ok((c.clone(), full))
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(Poly::from_terms(vars, terms))
    }
}
