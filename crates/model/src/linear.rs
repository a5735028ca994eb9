//! The exact side of a model at its equilibrium: the equilibrium check modulo the `[roots]`
//! relations, the Jacobian there with its denominators cleared, and its Hurwitz analysis.

use hopf_poly::{Poly, PolyMatrix, RationalFunction};

use crate::error::Error;
use crate::model::{algebra_error, Model};
use hopf_derive::hopf_conditions;
use hopf_derive::HurwitzAnalysis;
use hopf_derive::{derive_within, Algorithm};
use hopf_derive::{reduce, SquareRule};

/// The Jacobian at the equilibrium, over the parameters and root symbols.
#[derive(Clone, Debug)]
pub struct Linearisation {
    /// `J_ij = d f_i / d x_j` at the equilibrium, reduced modulo the root relations, with known
    /// factors cancelled and denominators free of root symbols.
    pub jacobian: Vec<Vec<RationalFunction>>,
    /// The product `D` of the distinct non-constant denominators of `J` (1 if none); each is
    /// primitive with a positive leading coefficient.
    pub denominator: Poly,
    /// The distinct factors whose product is `denominator`.
    pub denominator_factors: Vec<Poly>,
    /// `D J`, a polynomial matrix: its eigenvalues are `D` times those of `J`.
    pub cleared: PolyMatrix,
}

/// Everything `hopf model` prints: the linearisation and the Hurwitz analysis of `D J`.
#[derive(Clone, Debug)]
pub struct ModelAnalysis {
    /// The Jacobian and its cleared form.
    pub linearisation: Linearisation,
    /// Coefficients, minors and Liu's conditions of `det(lambda I - D J)`, reduced modulo the
    /// root relations. Where `D > 0` they have the signs of those of `J`:
    /// `a_k(D J) = D^k a_k(J)`, `Delta_k(D J) = D^(k(k+1)/2) Delta_k(J)`.
    pub hurwitz: HurwitzAnalysis,
}

/// The non-constant primitive factors of `p` that are easy to see: each variable of its
/// monomial content, and what is left if it is not constant.
fn visible_factors(p: &Poly, out: &mut Vec<Poly>) {
    if p.is_zero() || p.is_constant() {
        return;
    }
    let mut rest = p.primitive_part();
    for v in 0..p.nvars() {
        let lowest = (0..p.nterms())
            .map(|i| p.exponents(i)[v])
            .min()
            .unwrap_or(0);
        if lowest > 0 {
            let x = p.var(v);
            for _ in 0..lowest {
                rest = rest.div_exact(&x).unwrap_or(rest);
            }
            push_new(out, x);
        }
    }
    if !rest.is_constant() {
        push_new(out, rest.primitive_part());
    }
}

fn push_new(out: &mut Vec<Poly>, p: Poly) {
    if !out.iter().any(|q| q == &p || q == &-&p) {
        out.push(p);
    }
}

/// `f` at the equilibrium `x = e`, reduced modulo the relations, its denominator freed of root
/// symbols (multiplied by its conjugate), known factors cancelled.
fn at_equilibrium(
    model: &Model,
    f: &RationalFunction,
    place: &str,
) -> Result<RationalFunction, Error> {
    let equilibrium = model.exact_equilibrium()?;
    let mut g = f.clone();
    for (state, value) in model.states.iter().zip(equilibrium) {
        g = g.substitute_by(state, value).map_err(|e| match e {
            hopf_poly::Error::DivisionByZero => vanishing(place, f.denominator()),
            other => algebra_error(place, other),
        })?;
        g = model.cancel(&g)?;
    }
    let rules = model.rules();
    let (n, d) = rationalise(&g, &rules).map_err(|e| algebra_error(place, e))?;
    if d.is_zero() {
        return Err(vanishing(place, f.denominator()));
    }
    let g = RationalFunction::new(n, d).map_err(|e| algebra_error(place, e))?;
    model.cancel(&g)
}

fn vanishing(place: &str, denominator: &Poly) -> Error {
    Error::VanishingDenominator {
        place: place.to_string(),
        denominator: denominator.clone(),
    }
}

/// The budget of machine-word operations for freeing one denominator of its root symbols: that
/// of one power in hopf-poly (a few seconds).
const MAX_RATIONALISATION_WORK: f64 = 5.0e9;

/// What one product of two terms costs in machine-word operations (as hopf-poly estimates
/// products), beyond the words of the coefficients.
const PAIR_WORK: f64 = 64.0;

/// Refuses, before any work, to free `d` of its root symbols when the estimate passes
/// [`MAX_RATIONALISATION_WORK`]: each symbol's conjugate multiplies both `n` and `d`, and the
/// product of `T`-term polynomials may have up to `T^2` terms before the relations reduce it.
fn refuse_large_rationalisation(
    n: &Poly,
    d: &Poly,
    rules: &[SquareRule],
) -> Result<(), hopf_poly::Error> {
    let symbols = rules
        .iter()
        .filter(|r| d.degree_in(&r.variable) > 0)
        .count();
    let mut terms = n.nterms().max(d.nterms()) as f64;
    let mut work = 0.0;
    for _ in 0..symbols {
        work += 2.0 * terms * terms * PAIR_WORK;
        terms *= terms;
        if work > MAX_RATIONALISATION_WORK {
            return Err(hopf_poly::Error::TooLarge(format!(
                "freeing a denominator of {} terms of its {symbols} root symbols: about \
                 {work:.1e} word operations by estimate, more than the \
                 {MAX_RATIONALISATION_WORK:.0e} allowed",
                d.nterms()
            )));
        }
    }
    Ok(())
}

/// The numerator and denominator of `f` reduced modulo the relations, the denominator free of
/// their symbols: each symbol's conjugate (`s -> -s`) multiplies both.
fn rationalise(
    f: &RationalFunction,
    rules: &[SquareRule],
) -> Result<(Poly, Poly), hopf_poly::Error> {
    let lift = |e: hopf_derive::Error| match e {
        hopf_derive::Error::Poly(p) => p,
        other => hopf_poly::Error::TooLarge(other.to_string()),
    };
    let mut n = reduce(f.numerator(), rules).map_err(lift)?;
    let mut d = reduce(f.denominator(), rules).map_err(lift)?;
    refuse_large_rationalisation(&n, &d, rules)?;
    for rule in rules {
        if d.degree_in(&rule.variable) == 0 {
            continue;
        }
        let conjugate = d.substitute_by(&rule.variable, &-d.var_named(&rule.variable))?;
        n = reduce(&n.checked_mul(&conjugate)?, rules).map_err(lift)?;
        d = reduce(&d.checked_mul(&conjugate)?, rules).map_err(lift)?;
    }
    Ok((n, d))
}

/// The factors the model knows: the visible factors of every denominator written in it, of
/// each equation's denominator at the equilibrium, and every variable.
pub(crate) fn known_factors(model: &Model) -> Result<Vec<Poly>, Error> {
    let mut out = Vec::new();
    let vars = model.vars();
    for v in 0..vars.len() {
        push_new(&mut out, Poly::var_in(vars, v));
    }
    for f in &model.equations {
        visible_factors(f.denominator(), &mut out);
    }
    if let crate::model::Equilibrium::Exact(e) = &model.equilibrium {
        for f in e {
            visible_factors(f.denominator(), &mut out);
            visible_factors(f.numerator(), &mut out);
        }
    }
    Ok(out)
}

/// Checks that every right-hand side vanishes at the exact equilibrium modulo the relations,
/// and that no denominator vanishes there.
pub(crate) fn check_equilibrium(model: &Model) -> Result<(), Error> {
    for (state, f) in model.states.iter().zip(&model.equations) {
        let place = format!("the equation for {state}");
        let value = at_equilibrium(model, f, &place)?;
        if !value.is_zero() {
            return Err(Error::NotAnEquilibrium {
                state: state.clone(),
                remainder: Box::new(value),
            });
        }
    }
    Ok(())
}

impl Model {
    /// The Jacobian at the exact equilibrium, cleared of denominators.
    pub fn linearise(&self) -> Result<Linearisation, Error> {
        let params = self.parameter_vars();
        let jacobian = self.jacobian_entries(|d, place| {
            let entry = at_equilibrium(self, d, place)?;
            shrink(&entry, &params).map_err(|e| algebra_error(place, e))
        })?;
        cleared(jacobian, &params)
    }

    /// The Jacobian `J(x, p) = d f / d x` in the states and parameters (no equilibrium put
    /// in), cleared of denominators: for a model whose equilibrium is numeric, the side
    /// condition is `f(x, p) = 0`.
    pub fn linearise_in_states(&self) -> Result<Linearisation, Error> {
        let jacobian = self.jacobian_entries(|d, _| self.cancel(d))?;
        cleared(jacobian, self.vars())
    }

    /// Each `d f_i / d x_j`, through `entry` (given the derivative and its place, e.g.
    /// `d(x)/dy`, for messages), row by row.
    fn jacobian_entries(
        &self,
        entry: impl Fn(&RationalFunction, &str) -> Result<RationalFunction, Error>,
    ) -> Result<Vec<Vec<RationalFunction>>, Error> {
        self.equations
            .iter()
            .zip(&self.states)
            .map(|(f, x_i)| {
                self.states
                    .iter()
                    .map(|state| {
                        let place = format!("d({x_i})/d{state}");
                        let d = f
                            .derivative_by(state)
                            .map_err(|e| algebra_error(&place, e))?;
                        entry(&d, &place)
                    })
                    .collect()
            })
            .collect()
    }

    /// [`Model::analyse`] of the Jacobian `J(x, p)` in the states and parameters
    /// ([`Model::linearise_in_states`]).
    pub fn analyse_in_states(&self, max_terms: f64) -> Result<ModelAnalysis, Error> {
        self.hurwitz_of(self.linearise_in_states()?, max_terms, None)
    }

    /// The linearisation and the Hurwitz analysis of `D J` (coefficients and minors reduced
    /// modulo the relations), within `max_terms` terms per quantity.
    pub fn analyse(&self, max_terms: f64) -> Result<ModelAnalysis, Error> {
        self.hurwitz_of(self.linearise()?, max_terms, None)
    }

    /// [`Model::analyse`] with the minors derived under a weighted `homogeneity` of
    /// `lambda I - D J` (one variable set to 1 and restored: the same polynomials, lighter to
    /// derive), as the heated panel's are.
    ///
    /// ```
    /// use hopf_derive::Homogeneity;
    /// let m = hopf_model::Model::from_toml("[model]\nstates = [\"x\", \"y\"]\nparameters = [\"a\", \"b\"]\n\
    ///     [equations]\nx = \"y\"\ny = \"-a*x - b*y\"\n[equilibrium]\nx = \"0\"\ny = \"0\"\n").unwrap();
    /// let h = Homogeneity::new("b", &[("a", 2), ("b", 1)], 1);
    /// let a = m.analyse_homogeneous(f64::INFINITY, &h).unwrap();
    /// assert_eq!(a.hurwitz.coefficients[2].to_plain(), "a");
    /// ```
    pub fn analyse_homogeneous(
        &self,
        max_terms: f64,
        homogeneity: &hopf_derive::Homogeneity,
    ) -> Result<ModelAnalysis, Error> {
        self.hurwitz_of(self.linearise()?, max_terms, Some(homogeneity))
    }

    fn hurwitz_of(
        &self,
        linearisation: Linearisation,
        max_terms: f64,
        homogeneity: Option<&hopf_derive::Homogeneity>,
    ) -> Result<ModelAnalysis, Error> {
        let derivation = derive_within(
            &linearisation.cleared,
            Algorithm::Auto,
            homogeneity,
            max_terms,
        )?;
        let rules = self.rules();
        let reduce_all = |ps: &[Poly]| -> Result<Vec<Poly>, hopf_derive::Error> {
            ps.iter().map(|p| reduce(p, &rules)).collect()
        };
        let coefficients = reduce_all(&derivation.coefficients)?;
        let minors = reduce_all(&derivation.minors)?;
        Ok(ModelAnalysis {
            linearisation,
            hurwitz: HurwitzAnalysis {
                hopf: hopf_conditions(&coefficients, &minors),
                route: derivation.route,
                coefficients,
                minors,
            },
        })
    }
}

/// `jacobian` (over `vars`) with its distinct denominators multiplied into `D`, and `D J`.
fn cleared(
    jacobian: Vec<Vec<RationalFunction>>,
    vars: &hopf_poly::VarMap,
) -> Result<Linearisation, Error> {
    let mut factors: Vec<Poly> = Vec::new();
    let mut denominator = Poly::constant_in(vars, hopf_poly::rational(1));
    for d in jacobian.iter().flatten().map(RationalFunction::denominator) {
        if d.is_constant() || denominator.div_exact(d).is_ok() {
            continue;
        }
        denominator = denominator
            .checked_mul(d)
            .map_err(|e| algebra_error("the common denominator", e))?;
        factors.push(d.clone());
    }
    let rows = jacobian
        .iter()
        .map(|row| {
            row.iter()
                .map(|e| {
                    let scale = denominator
                        .div_exact(e.denominator())
                        .map_err(|err| algebra_error("the common denominator", err))?;
                    e.numerator()
                        .checked_mul(&scale)
                        .map_err(|err| algebra_error("the cleared Jacobian", err))
                })
                .collect::<Result<Vec<_>, _>>()
        })
        .collect::<Result<Vec<_>, _>>()?;
    let cleared =
        PolyMatrix::from_rows(rows).map_err(|e| algebra_error("the cleared Jacobian", e))?;
    Ok(Linearisation {
        jacobian,
        denominator,
        denominator_factors: factors,
        cleared,
    })
}

/// `f` (free of states) over the parameter map.
fn shrink(
    f: &RationalFunction,
    params: &hopf_poly::VarMap,
) -> Result<RationalFunction, hopf_poly::Error> {
    RationalFunction::new(
        f.numerator().with_vars(params)?,
        f.denominator().with_vars(params)?,
    )
}

/// A sign the analysis of `D J` assumes: where it holds, the coefficients and minors of `D J`
/// have the signs of those of `J` (and a root symbol is the positive root).
#[derive(Clone, Debug, PartialEq)]
pub enum Assumption {
    /// A factor of the cleared denominator `D` is positive: `d > 0`.
    PositiveFactor(Poly),
    /// A root symbol is the positive root of its square: `s > 0` with `s^2 = square`.
    PositiveRoot {
        /// The symbol.
        name: String,
        /// Its square.
        square: Poly,
    },
}

impl std::fmt::Display for Assumption {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Assumption::PositiveFactor(d) => write!(f, "{d} > 0"),
            Assumption::PositiveRoot { name, square } => {
                write!(f, "{name} > 0 with {name}^2 = {square}")
            }
        }
    }
}

/// An assumption and what the model's `[values]` make of it, where they give every variable
/// it uses.
#[derive(Clone, Debug, PartialEq)]
pub struct CheckedAssumption {
    /// The assumption.
    pub assumption: Assumption,
    /// The assumed-positive quantity at the `[values]` (the factor `d`, or the root's square
    /// `s^2`); `None` where they do not give all its variables.
    pub at_values: Option<f64>,
}

impl CheckedAssumption {
    /// Whether the `[values]` contradict the assumption (the factor is not positive there, or
    /// the root's square is negative).
    pub fn is_broken(&self) -> bool {
        match (self.at_values, &self.assumption) {
            (Some(v), Assumption::PositiveFactor(_)) => v.is_nan() || v <= 0.0,
            (Some(v), Assumption::PositiveRoot { .. }) => v.is_nan() || v < 0.0,
            (None, _) => false,
        }
    }
}

/// The assumption, and where the `[values]` break it, what holds there instead.
impl std::fmt::Display for CheckedAssumption {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.assumption)?;
        let Some(v) = self.at_values.filter(|_| self.is_broken()) else {
            return Ok(());
        };
        let v = hopf_eval::format_number(v);
        match &self.assumption {
            Assumption::PositiveFactor(d) if v == "0" => {
                write!(f, " (broken by the [values]: {d} = 0)")
            }
            Assumption::PositiveFactor(d) => write!(
                f,
                " (broken by the [values]: {d} = {v} < 0, where the signs of a_k and Delta_k of \
                 D J are J's times (-1)^k and (-1)^(k(k+1)/2))"
            ),
            Assumption::PositiveRoot { name, .. } => write!(
                f,
                " (broken by the [values]: {name}^2 = {v} < 0, no real equilibrium)"
            ),
        }
    }
}

impl Linearisation {
    /// The common denominator `D` that was cleared, or `None` if the Jacobian has none (then
    /// `D J` is `J` itself).
    pub fn cleared_denominator(&self) -> Option<&Poly> {
        (!self.denominator.is_constant()).then_some(&self.denominator)
    }

    /// The Jacobian's entries as SymPy strings, `(numerator)/(denominator)` where an entry is a
    /// quotient: the JSON view of `J`.
    pub fn jacobian_sympy(&self) -> Vec<Vec<String>> {
        self.jacobian
            .iter()
            .map(|row| {
                row.iter()
                    .map(|e| match e.as_polynomial() {
                        Some(p) => p.to_sympy(),
                        None => format!(
                            "({})/({})",
                            e.numerator().to_sympy(),
                            e.denominator().to_sympy()
                        ),
                    })
                    .collect()
            })
            .collect()
    }
}

impl ModelAnalysis {
    /// The signs this analysis assumes of `model` (whose analysis it is): each factor of the
    /// cleared denominator positive, then each root symbol the positive root; each with its
    /// value at the model's `[values]` (printed only where they break it).
    ///
    /// ```
    /// let m = hopf_model::Model::from_toml("[model]\nstates = [\"x\"]\nparameters = [\"b\"]\n\
    ///     [equations]\nx = \"1 - x/b\"\n[equilibrium]\nx = \"b\"\n[values]\nb = -0.01\n").unwrap();
    /// // J = -1/b: D = b is assumed positive, and b = -0.01 breaks that.
    /// let a = m.analyse(f64::INFINITY).unwrap().assumptions(&m);
    /// assert!(a[0].is_broken());
    /// assert!(a[0].to_string().starts_with("b > 0 (broken by the [values]: b = -0.01 < 0, where"));
    /// ```
    pub fn assumptions(&self, model: &Model) -> Vec<CheckedAssumption> {
        let values: Vec<(&str, f64)> = model.values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        let at_values = |p: &Poly| p.eval_f64_named(&values).ok();
        self.assumption_list(model)
            .into_iter()
            .map(|assumption| CheckedAssumption {
                at_values: match &assumption {
                    Assumption::PositiveFactor(d) => at_values(d),
                    Assumption::PositiveRoot { square, .. } => at_values(square),
                },
                assumption,
            })
            .collect()
    }

    fn assumption_list(&self, model: &Model) -> Vec<Assumption> {
        let mut out: Vec<Assumption> = self
            .linearisation
            .denominator_factors
            .iter()
            .cloned()
            .map(Assumption::PositiveFactor)
            .collect();
        out.extend(model.roots.iter().map(|r| Assumption::PositiveRoot {
            name: r.name.clone(),
            square: r.square.clone(),
        }));
        out
    }
}
