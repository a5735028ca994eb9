//! Compiling polynomials to fast f64 code, as a pipeline of types: `Poly` -> multivariate Horner
//! scheme (variable order chosen by counting operations) -> `Tape` (instructions with
//! common-subexpression elimination across all outputs, done on exact keys) -> `Evaluator`.
//! Code generation (`codegen`) prints the same tape.

pub mod codegen;
mod evaluator;
mod horner;
mod names;
mod parallel;
mod tape;

use hopf_poly::{BigRational, Poly, VarMap};
use num_traits::Zero;

pub use evaluator::Evaluator;
pub use parallel::{evaluate_parallel, evaluate_parallel_into};
pub use tape::{Constant, Instr, OpCount, Slot, Tape};

use crate::error::{Error, Result};
use horner::{emit, Binding};
use tape::TapeBuilder;

/// One output of a compiled set: a polynomial, or the square root of one.
#[derive(Clone, Debug)]
pub struct Output {
    /// Function name in generated code.
    pub name: String,
    /// The polynomial.
    pub poly: Poly,
    /// Whether the output is `sqrt(poly)`.
    pub sqrt: bool,
    /// Its LaTeX symbol, if the name's default (`charpoly_a3` is `a_{3}`, `hurwitz_delta3` is
    /// `\Delta_{3}`, anything else `\mathrm{name}`) is not wanted.
    pub latex: Option<String>,
}

impl Output {
    /// The polynomial itself.
    pub fn poly(name: &str, poly: Poly) -> Output {
        Output {
            name: name.to_string(),
            poly,
            sqrt: false,
            latex: None,
        }
    }

    /// Its square root.
    pub fn sqrt_of(name: &str, poly: Poly) -> Output {
        Output {
            name: name.to_string(),
            poly,
            sqrt: true,
            latex: None,
        }
    }

    /// The same output with the LaTeX symbol `symbol`.
    pub fn with_latex(mut self, symbol: &str) -> Output {
        self.latex = Some(symbol.to_string());
        self
    }
}

/// Most variables for which every elimination order is tried.
const MAX_ORDER_SEARCH: usize = 5;

/// Most terms (over all outputs) for which every elimination order is tried; larger sets are
/// compiled in one order (variables by decreasing highest degree), so compiling stays linear.
const MAX_ORDER_SEARCH_TERMS: usize = 50_000;

/// The constant `pi`, for [`compile`]'s `constants`.
pub const PI: (&str, f64) = ("pi", std::f64::consts::PI);

/// Compiles `outputs` over the inputs `inputs`; each variable named in `constants` becomes that
/// constant (`[PI]` makes `pi` the circle constant). Every variable used must be an input or a
/// constant. The Horner variable order is the one with the fewest operations over all orders
/// (for up to 5 variables and 50,000 terms), else by decreasing degree.
///
/// ```
/// use hopf_eval::compile::{compile, Evaluator, Output, PI};
/// let p = hopf_poly::Poly::parse("pi*x^2 + 1").unwrap();
/// let mut e = Evaluator::new(&compile(&[Output::poly("f", p)], &["x"], &[PI]).unwrap());
/// let mut out = [0.0];
/// e.evaluate(&[2.0], &mut out);
/// assert!((out[0] - (4.0 * std::f64::consts::PI + 1.0)).abs() < 1e-12);
/// ```
pub fn compile(outputs: &[Output], inputs: &[&str], constants: &[(&str, f64)]) -> Result<Tape> {
    let vars = outputs
        .iter()
        .fold(VarMap::new(inputs), |m, o| m.union(o.poly.vars()));
    let polys: Vec<Poly> = outputs
        .iter()
        .map(|o| o.poly.with_vars(&vars))
        .collect::<std::result::Result<_, _>>()?;
    let used: Vec<usize> = (0..vars.len())
        .filter(|&v| polys.iter().any(|p| p.degree(v) > 0))
        .collect();
    let mut slots = Vec::with_capacity(vars.len());
    // Every build registers the constants that occur first, in the order of `present`.
    let present: Vec<(&str, f64)> = constants
        .iter()
        .filter(|(name, _)| vars.index_of(name).is_some() && !inputs.contains(name))
        .copied()
        .collect();
    for name in vars.names() {
        slots.push(if let Some(i) = inputs.iter().position(|n| n == name) {
            Slot::Input(i)
        } else if let Some(k) = present.iter().position(|(n, _)| n == name) {
            Slot::Constant(k)
        } else {
            return Err(Error::UnknownVariable(name.clone()));
        });
    }
    let binding = Binding { slots };
    let terms: usize = polys.iter().map(Poly::nterms).sum();
    let orders = if used.len() <= MAX_ORDER_SEARCH && terms <= MAX_ORDER_SEARCH_TERMS {
        permutations(&used)
    } else {
        let mut by_degree = used.clone();
        let degree = |v: usize| polys.iter().map(|p| p.degree(v)).max().unwrap_or(0);
        by_degree.sort_by_key(|&v| std::cmp::Reverse(degree(v)));
        vec![by_degree]
    };
    let build = |order: &[usize]| {
        let mut b = TapeBuilder::default();
        for &(name, value) in &present {
            b.constant(Constant::Named {
                name: name.to_string(),
                value,
            });
        }
        let result: Vec<Slot> = polys
            .iter()
            .zip(outputs)
            .map(|(p, o)| {
                let s = emit(&mut b, p, order, &binding)
                    .unwrap_or_else(|| b.constant(Constant::Rational(BigRational::zero())));
                if o.sqrt {
                    b.push(Instr::Sqrt(s))
                } else {
                    s
                }
            })
            .collect();
        b.finish(inputs.iter().map(|s| s.to_string()).collect(), result)
    };
    let best = orders
        .iter()
        .map(|o| build(o))
        .min_by_key(|t| t.count_ops().total())
        .expect("at least one order");
    Ok(best)
}

/// All orderings of `items`.
fn permutations(items: &[usize]) -> Vec<Vec<usize>> {
    if items.len() <= 1 {
        return vec![items.to_vec()];
    }
    let mut out = Vec::new();
    for (k, &first) in items.iter().enumerate() {
        let mut rest = items.to_vec();
        rest.remove(k);
        for mut tail in permutations(&rest) {
            tail.insert(0, first);
            out.push(tail);
        }
    }
    out
}
