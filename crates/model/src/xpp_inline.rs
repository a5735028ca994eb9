//! The inlining of an XPPAUT file's definitions into its equations: fixed variables, derived
//! parameters and numbers become their parenthesised bodies, user functions their bodies with
//! the arguments put in, names their declared spelling (XPPAUT's names are case-insensitive),
//! and every construct that changes the vector field is refused, naming it.

use std::collections::HashMap;

use crate::error::Error;
use crate::source::Named;
use crate::xpp_features::XppFeature;

/// The deepest nesting of definitions (deeper is a definition that uses itself).
const MAX_DEPTH: usize = 64;

/// The longest a right-hand side may grow by inlining, in characters (definitions nested in
/// each other's arguments grow it exponentially).
pub(crate) const MAX_INLINED_CHARS: usize = 1 << 20;

/// What a definition of an XPPAUT file is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum DefinitionKind {
    /// `r = x^2 + y^2`.
    Fixed,
    /// `!p = a/b`.
    Derived,
    /// `number c=3`.
    Number,
    /// `f(u,v) = u*v`.
    Function,
}

impl DefinitionKind {
    pub(crate) fn noun(self) -> &'static str {
        match self {
            DefinitionKind::Fixed => "a fixed variable",
            DefinitionKind::Derived => "a derived parameter",
            DefinitionKind::Number => "a number",
            DefinitionKind::Function => "a function",
        }
    }
}

/// A definition as written: its name, arguments (lower case), body and line.
#[derive(Clone, Debug)]
pub(crate) struct Definition {
    pub name: String,
    pub arguments: Vec<String>,
    pub body: String,
    pub line: usize,
    pub kind: DefinitionKind,
}

/// What a builtin function of XPPAUT does to the vector field, if hopf knows it.
fn builtin(lower: &str) -> Option<XppFeature> {
    Some(match lower {
        "delay" | "ndelay" | "delshft" | "del_shft" => XppFeature::Delay(lower.into()),
        "sum" => XppFeature::Sum,
        "if" => XppFeature::Conditional,
        "heav" | "sign" | "abs" | "min" | "max" | "mod" | "flr" | "ceil" => {
            XppFeature::NonSmooth(lower.into())
        }
        "ran" | "normal" => XppFeature::Random(lower.into()),
        "shift" | "ishift" => XppFeature::Array,
        "int" => XppFeature::Volterra,
        "exp" | "ln" | "log" | "log10" | "sqrt" | "sin" | "cos" | "tan" | "asin" | "acos"
        | "atan" | "atan2" | "sinh" | "cosh" | "tanh" | "erf" | "erfc" | "besselj" | "bessely"
        | "besseli" | "besselk" | "gamma" | "lgamma" => XppFeature::NotRational(lower.into()),
        _ => return None,
    })
}

/// Where an expansion is: the line and the words for messages, and the equation it is for.
struct Context<'a> {
    line: usize,
    place: &'a str,
    equation_line: usize,
    equation: &'a str,
}

/// Inlines definitions and respells names.
pub(crate) struct Expander<'a> {
    spellings: HashMap<String, String>,
    definitions: HashMap<String, &'a Definition>,
}

impl<'a> Expander<'a> {
    pub(crate) fn new(
        states: &[Named],
        parameters: &[Named],
        definitions: &'a [Definition],
    ) -> Expander<'a> {
        Expander {
            spellings: states
                .iter()
                .chain(parameters)
                .map(|n| (n.name.to_ascii_lowercase(), n.name.clone()))
                .collect(),
            definitions: definitions
                .iter()
                .map(|d| (d.name.to_ascii_lowercase(), d))
                .collect(),
        }
    }

    /// The declared spelling of a state or parameter named `name` in any case (`name` itself
    /// if none is).
    pub(crate) fn spelling(&self, name: &str) -> String {
        self.spellings
            .get(&name.to_ascii_lowercase())
            .cloned()
            .unwrap_or_else(|| name.to_string())
    }

    /// The right-hand side `text` (of the equation at `line`, called `place`) inlined.
    pub(crate) fn expand_equation(
        &self,
        text: &str,
        line: usize,
        place: &str,
    ) -> Result<String, Error> {
        let at = Context {
            line,
            place,
            equation_line: line,
            equation: place,
        };
        self.expand(text, &[], &at, 0)
    }

    fn expand(
        &self,
        text: &str,
        scope: &[(String, String)],
        at: &Context,
        depth: usize,
    ) -> Result<String, Error> {
        let chars: Vec<char> = text.chars().collect();
        let mut out = String::with_capacity(text.len());
        let mut i = 0;
        while i < chars.len() {
            let c = chars[i];
            if c.is_ascii_digit()
                || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit))
            {
                let end = number_end(&chars, i);
                out.extend(&chars[i..end]);
                i = end;
            } else if c.is_ascii_alphabetic() || c == '_' {
                let mut end = i;
                while end < chars.len() && (chars[end].is_ascii_alphanumeric() || chars[end] == '_')
                {
                    end += 1;
                }
                let word: String = chars[i..end].iter().collect();
                let mut next = end;
                while next < chars.len() && chars[next].is_whitespace() {
                    next += 1;
                }
                if word.eq_ignore_ascii_case("int") && matches!(chars.get(next), Some('{' | '[')) {
                    return Err(unsupported(at, XppFeature::Volterra));
                }
                if chars.get(next) == Some(&'(') {
                    let close = matching(&chars, next).ok_or_else(|| unbalanced(at))?;
                    let inner: String = chars[next + 1..close].iter().collect();
                    out.push_str(&self.call(&word, &inner, scope, at, depth)?);
                    i = close + 1;
                } else {
                    out.push_str(&self.name(&word, scope, at, depth)?);
                    i = end;
                }
            } else if c == '[' {
                return Err(unsupported(at, XppFeature::Array));
            } else {
                out.push(c);
                i += 1;
            }
            if out.len() > MAX_INLINED_CHARS {
                return Err(Error::File {
                    line: at.equation_line,
                    message: format!(
                        "{}: with its definitions inlined it passes {MAX_INLINED_CHARS} characters",
                        at.equation
                    ),
                });
            }
        }
        Ok(out)
    }

    fn name(
        &self,
        word: &str,
        scope: &[(String, String)],
        at: &Context,
        depth: usize,
    ) -> Result<String, Error> {
        let lower = word.to_ascii_lowercase();
        if let Some((_, value)) = scope.iter().find(|(formal, _)| *formal == lower) {
            return Ok(value.clone());
        }
        if let Some(s) = self.spellings.get(&lower) {
            return Ok(s.clone());
        }
        if let Some(d) = self.definitions.get(&lower) {
            if d.kind != DefinitionKind::Function {
                let body = self.inside(d, &[], at, depth)?;
                return Ok(format!("({body})"));
            }
        }
        if lower == "t" {
            return Err(unsupported(at, XppFeature::Time));
        }
        if lower == crate::PI_NAME {
            return Ok(lower);
        }
        Ok(word.to_string())
    }

    fn call(
        &self,
        word: &str,
        inner: &str,
        scope: &[(String, String)],
        at: &Context,
        depth: usize,
    ) -> Result<String, Error> {
        let lower = word.to_ascii_lowercase();
        let function = self
            .definitions
            .get(&lower)
            .filter(|d| d.kind == DefinitionKind::Function);
        let Some(d) = function else {
            // The time in an argument (`sin(omega*t)`) is the first thing to say.
            self.expand(inner, scope, at, depth + 1)?;
            return Err(match builtin(&lower) {
                Some(feature) => unsupported(at, feature),
                None => Error::XppUnknownFunction {
                    line: at.line,
                    place: at.place.to_string(),
                    name: word.to_string(),
                },
            });
        };
        let actual = split_arguments(inner);
        if actual.len() != d.arguments.len() {
            return Err(Error::XppArity {
                line: at.line,
                place: at.place.to_string(),
                name: d.name.clone(),
                expected: d.arguments.len(),
                given: actual.len(),
            });
        }
        let values = actual
            .iter()
            .map(|a| {
                self.expand(a, scope, at, depth + 1)
                    .map(|v| format!("({v})"))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let bound: Vec<(String, String)> = d.arguments.iter().cloned().zip(values).collect();
        let body = self.inside(d, &bound, at, depth)?;
        Ok(format!("({body})"))
    }

    /// The body of `d` expanded, errors placed in `d` (used from `at`).
    fn inside(
        &self,
        d: &Definition,
        bound: &[(String, String)],
        at: &Context,
        depth: usize,
    ) -> Result<String, Error> {
        if depth >= MAX_DEPTH {
            return Err(Error::XppCycle {
                line: d.line,
                name: d.name.clone(),
            });
        }
        let place = format!("{} `{}`, used in {}", d.kind.noun(), d.name, at.equation);
        let inner = Context {
            line: d.line,
            place: &place,
            equation_line: at.equation_line,
            equation: at.equation,
        };
        self.expand(&d.body, bound, &inner, depth + 1)
    }
}

fn unsupported(at: &Context, feature: XppFeature) -> Error {
    Error::XppUnsupported {
        line: at.line,
        place: at.place.to_string(),
        feature,
    }
}

fn unbalanced(at: &Context) -> Error {
    Error::File {
        line: at.line,
        message: format!("{}: a `(` is not closed", at.place),
    }
}

/// The end of the number literal starting at `i`: digits, a point, an exponent.
fn number_end(chars: &[char], mut i: usize) -> usize {
    while i < chars.len() && (chars[i].is_ascii_digit() || chars[i] == '.') {
        i += 1;
    }
    if i < chars.len() && matches!(chars[i], 'e' | 'E') {
        let mut j = i + 1;
        if j < chars.len() && matches!(chars[j], '+' | '-') {
            j += 1;
        }
        if j < chars.len() && chars[j].is_ascii_digit() {
            i = j;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
        }
    }
    i
}

/// The index of the `)` closing the `(` at `open`.
fn matching(chars: &[char], open: usize) -> Option<usize> {
    let mut depth = 0usize;
    for (k, c) in chars.iter().enumerate().skip(open) {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    return Some(k);
                }
            }
            _ => {}
        }
    }
    None
}

/// `a, f(b, c)` as `["a", "f(b, c)"]`: split at the commas outside parentheses.
fn split_arguments(inner: &str) -> Vec<String> {
    let mut out = vec![String::new()];
    let mut depth = 0usize;
    for c in inner.chars() {
        match c {
            '(' => depth += 1,
            ')' => depth = depth.saturating_sub(1),
            ',' if depth == 0 => {
                out.push(String::new());
                continue;
            }
            _ => {}
        }
        out.last_mut().expect("never empty").push(c);
    }
    if out.len() == 1 && out[0].trim().is_empty() {
        return Vec::new();
    }
    out
}
