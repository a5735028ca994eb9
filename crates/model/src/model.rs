//! Users' ODE models `x' = f(x, p)`: read from TOML or XPPAUT files, checked exactly (names,
//! equations, the equilibrium modulo the `[roots]` relations), linearised at the equilibrium
//! and analysed by the generic Hurwitz machinery.

use hopf_derive::SquareRule;
use hopf_poly::{Poly, RationalFunction, VarMap};

use crate::error::Error;
use crate::source::{self, Located, Named, RawModel};
use crate::{linear, toml_file, xpp};

/// The name of the circle constant, usable in every expression without being declared.
pub const PI_NAME: &str = "pi";

/// A symbol `name > 0` with `name^2 = square` (a polynomial in the parameters).
#[derive(Clone, Debug)]
pub struct RootSymbol {
    /// The symbol.
    pub name: String,
    /// What its square equals.
    pub square: Poly,
}

/// How the model's equilibrium is known.
#[derive(Clone, Debug)]
pub enum Equilibrium {
    /// Exact expressions in the parameters and root symbols, one per state (checked).
    Exact(Vec<RationalFunction>),
    /// Only a starting point for Newton's method (XPPAUT `init`), one value per state.
    Numeric(Vec<f64>),
}

/// The two formats of a model file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelFormat {
    /// The TOML model format (`examples/models/README.md`).
    Toml,
    /// The usual subset of an XPPAUT `.ode` file.
    Xpp,
}

impl ModelFormat {
    /// The format of the file at `path`: XPPAUT for a `.ode` file, TOML otherwise.
    ///
    /// ```
    /// use hopf_model::ModelFormat;
    /// assert_eq!(ModelFormat::of_path("lorenz.ode".as_ref()), ModelFormat::Xpp);
    /// assert_eq!(ModelFormat::of_path("brusselator.toml".as_ref()), ModelFormat::Toml);
    /// ```
    pub fn of_path(path: &std::path::Path) -> ModelFormat {
        if path.extension().is_some_and(|e| e == "ode") {
            ModelFormat::Xpp
        } else {
            ModelFormat::Toml
        }
    }
}

/// An ODE model `x' = f(x, p)` whose right-hand sides are rational functions.
///
/// ```
/// use hopf_model::Model;
/// let m = Model::from_toml(r#"
/// [model]
/// name = "Brusselator"
/// states = ["x", "y"]
/// parameters = ["a", "b"]
/// [equations]
/// x = "a - (b + 1)*x + x^2*y"
/// y = "b*x - x^2*y"
/// [equilibrium]
/// x = "a"
/// y = "b/a"
/// "#).unwrap();
/// let analysis = m.analyse(f64::INFINITY).unwrap();
/// assert_eq!(analysis.hurwitz.coefficients[1].to_plain(), "a^2 - b + 1");
/// ```
#[derive(Clone, Debug)]
pub struct Model {
    /// The model's name.
    pub name: String,
    /// The state variables, in order.
    pub states: Vec<String>,
    /// The parameters, in order.
    pub parameters: Vec<String>,
    /// The `[roots]` symbols.
    pub roots: Vec<RootSymbol>,
    /// `f_i`, one per state, over [`Model::vars`].
    pub equations: Vec<RationalFunction>,
    /// The equilibrium.
    pub equilibrium: Equilibrium,
    /// Default parameter values (`[values]`, XPPAUT `par`), by name.
    pub values: Vec<(String, f64)>,
    /// The lines of an XPPAUT file that were read past, by kind (none for TOML).
    pub ignored: Vec<crate::IgnoredLines>,
    /// Whether names given by the caller match in any case (XPPAUT's names do).
    case_insensitive: bool,
    vars: VarMap,
    /// Factors known to the model (divisors written in it, variables): what
    /// [`RationalFunction::cancel`] tries.
    factors: Vec<Poly>,
}

impl Model {
    /// Reads a TOML model file (see `examples/models/README.md` for the format).
    pub fn from_toml(text: &str) -> Result<Model, Error> {
        Model::build(toml_file::read(text)?)
    }

    /// Reads an XPPAUT `.ode` file as XPPAUT's users write it: equations, `par`, `init` and
    /// `x(0)=`, `number`, `!derived` parameters, fixed variables and user functions (inlined),
    /// names in any case; `@`, `aux`, `bndry`, `only`, `set` lines read past (see
    /// [`Model::ignored`]); what changes the vector field refused, naming it
    /// ([`Error::XppUnsupported`]). Its equilibrium is numeric (Newton's method from `init`).
    ///
    /// ```
    /// use hopf_model::Model;
    /// let m = Model::from_xpp("f(u)=u*(1-u)\nR = X^2\nx'=f(x) - a*r\npar A=2\n@ dt=.1\nd\n").unwrap();
    /// assert_eq!(m.equations[0].to_string(), "-x^2*A - x^2 + x");
    /// assert_eq!(m.parameter_index("a", "the call").unwrap(), 0); // spelt `A`, found as `a`
    /// assert_eq!(m.ignored[0].lines, [5]);
    /// ```
    pub fn from_xpp(text: &str) -> Result<Model, Error> {
        Model::build(xpp::read(text)?)
    }

    /// Reads a model file's text in `format`, refusing variable names that the SymPy strings of
    /// a JSON output could not carry back (see [`hopf_derive::sympy_unreadable_name`]).
    pub fn read(text: &str, format: ModelFormat) -> Result<Model, Error> {
        let model = match format {
            ModelFormat::Toml => Model::from_toml(text),
            ModelFormat::Xpp => Model::from_xpp(text),
        }?;
        if let Some(bad) = hopf_derive::sympy_unreadable_name(model.vars.names()) {
            return Err(Error::SympyUnreadableName {
                name: bad.name.to_string(),
                why: bad.why,
            });
        }
        Ok(model)
    }

    /// Every variable of the expressions: states, parameters, root symbols, then `pi` if used.
    pub fn vars(&self) -> &VarMap {
        &self.vars
    }

    /// The parameters and root symbols (and `pi` if used): the variables of the linearisation.
    pub fn parameter_vars(&self) -> VarMap {
        VarMap::new(&self.vars.names()[self.states.len()..])
    }

    /// Whether `pi` occurs in the model.
    pub fn uses_pi(&self) -> bool {
        self.vars.index_of(PI_NAME).is_some()
    }

    /// The relations `s^2 = square` of the root symbols.
    pub fn rules(&self) -> Vec<SquareRule> {
        let params = self.parameter_vars();
        self.roots
            .iter()
            .map(|r| {
                // A root's square uses parameters only (checked when read).
                let square = r
                    .square
                    .with_vars(&params)
                    .unwrap_or_else(|_| r.square.clone());
                SquareRule::new(&r.name, square)
            })
            .collect()
    }

    /// The exact equilibrium, or why there is none.
    pub fn exact_equilibrium(&self) -> Result<&[RationalFunction], Error> {
        match &self.equilibrium {
            Equilibrium::Exact(e) => Ok(e),
            Equilibrium::Numeric(_) => Err(Error::NeedsExactEquilibrium),
        }
    }

    /// The index of parameter `name`, or an error naming the parameters (`place` says where the
    /// name came from).
    pub fn parameter_index(&self, name: &str, place: &str) -> Result<usize, Error> {
        let same = |p: &String| {
            if self.case_insensitive {
                p.eq_ignore_ascii_case(name)
            } else {
                p == name
            }
        };
        self.parameters
            .iter()
            .position(same)
            .ok_or_else(|| Error::UnknownParameter {
                name: name.to_string(),
                place: place.to_string(),
                is_state: self.states.iter().any(same),
                parameters: self.parameters.clone(),
            })
    }

    /// `f` with the known factors cancelled.
    pub(crate) fn cancel(&self, f: &RationalFunction) -> Result<RationalFunction, Error> {
        f.cancel(&self.factors)
            .map_err(|e| algebra_error("a quotient", e))
    }

    fn build(raw: RawModel) -> Result<Model, Error> {
        source::check_names(&raw)?;
        let pi_used = raw.expressions().any(|e| mentions(&e.text, PI_NAME));
        let mut names: Vec<String> = raw.states.iter().map(|n| n.name.clone()).collect();
        names.extend(raw.parameters.iter().map(|n| n.name.clone()));
        names.extend(raw.roots.iter().map(|(n, _)| n.name.clone()));
        if pi_used {
            names.push(PI_NAME.into());
        }
        let vars = VarMap::new(&names);
        let states: Vec<String> = raw.states.iter().map(|n| n.name.clone()).collect();
        let parameters: Vec<String> = raw.parameters.iter().map(|n| n.name.clone()).collect();
        let roots = raw
            .roots
            .iter()
            .map(|(n, e)| read_root(n, e, &vars, &states, &raw))
            .collect::<Result<Vec<_>, _>>()?;
        let equations = source::ordered(&raw.equations, &raw.states, "[equations]")?
            .into_iter()
            .map(|(state, e)| parse(e, &vars, &format!("the equation for {state}")))
            .collect::<Result<Vec<_>, _>>()?;
        let equilibrium = match &raw.equilibrium {
            Some(entries) => Equilibrium::Exact(
                source::ordered(entries, &raw.states, "[equilibrium]")?
                    .into_iter()
                    .map(|(state, e)| read_equilibrium(state, e, &vars, &states))
                    .collect::<Result<Vec<_>, _>>()?,
            ),
            None => Equilibrium::Numeric(source::initial_point(&raw)?),
        };
        let values = source::values(&raw)?;
        let mut model = Model {
            name: raw.name.clone(),
            states,
            parameters,
            roots,
            equations,
            equilibrium,
            values,
            ignored: raw.ignored.clone(),
            case_insensitive: raw.case_insensitive,
            factors: Vec::new(),
            vars,
        };
        model.factors = linear::known_factors(&model)?;
        if let Equilibrium::Exact(_) = model.equilibrium {
            linear::check_equilibrium(&model)?;
        }
        Ok(model)
    }
}

/// Whether `text` contains the identifier `name` as a whole word.
fn mentions(text: &str, name: &str) -> bool {
    text.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .any(|w| w == name)
}

/// An arithmetic failure (a too-large power, a division by zero) as a model error.
pub(crate) fn algebra_error(place: &str, e: hopf_poly::Error) -> Error {
    Error::Expression {
        place: place.to_string(),
        line: 0,
        column: 0,
        message: e.to_string(),
    }
}

/// Parses `e` in the model's closed vocabulary, locating errors in the file.
fn parse(e: &Located, vars: &VarMap, place: &str) -> Result<RationalFunction, Error> {
    RationalFunction::parse_over(&e.text, vars, e.line, e.column).map_err(|err| match err {
        hopf_poly::Error::Parse {
            line,
            column,
            message,
        } => Error::Expression {
            place: place.to_string(),
            line,
            column,
            message,
        },
        other => Error::Expression {
            place: place.to_string(),
            line: e.line,
            column: e.column,
            message: other.to_string(),
        },
    })
}

/// The first of `states` that `f` uses, if any.
fn state_used<'a>(f: &RationalFunction, states: &'a [String]) -> Option<&'a str> {
    states
        .iter()
        .find(|s| f.numerator().degree_in(s) > 0 || f.denominator().degree_in(s) > 0)
        .map(String::as_str)
}

fn read_equilibrium(
    state: &str,
    e: &Located,
    vars: &VarMap,
    states: &[String],
) -> Result<RationalFunction, Error> {
    let place = format!("the equilibrium value of {state}");
    let f = parse(e, vars, &place)?;
    if let Some(s) = state_used(&f, states) {
        return Err(Error::Expression {
            place,
            line: e.line,
            column: e.column,
            message: format!(
                "it uses the state `{s}`; an equilibrium value is an expression in the parameters and root symbols only"
            ),
        });
    }
    Ok(f)
}

fn read_root(
    n: &Named,
    e: &Located,
    vars: &VarMap,
    states: &[String],
    raw: &RawModel,
) -> Result<RootSymbol, Error> {
    let place = format!("the square of the root symbol {}", n.name);
    let f = parse(e, vars, &place)?;
    let located = |message: String| Error::Expression {
        place: place.clone(),
        line: e.line,
        column: e.column,
        message,
    };
    if let Some(s) = state_used(&f, states) {
        return Err(located(format!(
            "it uses the state `{s}`; a root's square is a polynomial in the parameters"
        )));
    }
    let square = f.as_polynomial().ok_or_else(|| {
        located(
            "it has a denominator; a root's square must be a polynomial in the parameters".into(),
        )
    })?;
    if let Some((other, _)) = raw
        .roots
        .iter()
        .find(|(r, _)| square.degree_in(&r.name) > 0)
    {
        return Err(located(format!(
            "it uses the root symbol `{}`; a root's square is a polynomial in the parameters only",
            other.name
        )));
    }
    Ok(RootSymbol {
        name: n.name.clone(),
        square,
    })
}
