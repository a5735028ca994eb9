//! XPPAUT `.ode` files as they are written: equations `x' = ...` and `dx/dt = ...`, `par`
//! (several assignments a line, by commas or spaces), `init` and `x(0)=...` (Newton's start),
//! `number`, derived parameters `!p=...`, fixed variables `r = ...` and user functions
//! `f(u,v) = ...` (inlined), `#` and `"` comments, `\` continuation lines, `done` or `d`, a
//! UTF-8 byte-order mark; names case-insensitive as in XPPAUT, spelt as first written. `@`,
//! `aux`, `bndry`, `only`, `set` and `option` lines are read past with a note; what changes the
//! vector field (time, delays, noise, tables, events, non-rational functions...) is refused,
//! naming it.

use crate::error::Error;
use crate::source::{Located, Named, RawModel};
use crate::xpp_features::{Ignored, IgnoredLines, XppFeature};
use crate::xpp_inline::{Definition, DefinitionKind, Expander};

/// Reads the `.ode` text into a raw model (no `[equilibrium]`: the equilibrium is numeric).
pub(crate) fn read(text: &str) -> Result<RawModel, Error> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = Reader::default();
    for (line, content) in logical_lines(text) {
        if reader.take(line, &content)? == Flow::Done {
            break;
        }
    }
    reader.finish()
}

/// The file's lines with `\` continuations joined, each with the number of its first line.
fn logical_lines(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut pending: Option<(usize, String)> = None;
    for (k, physical) in text.lines().enumerate() {
        let (start, mut joined) = pending.take().unwrap_or((k + 1, String::new()));
        match physical.split_once('\\') {
            Some((before, _)) => {
                joined.push_str(before);
                pending = Some((start, joined));
            }
            None => {
                joined.push_str(physical);
                out.push((start, joined));
            }
        }
    }
    if let Some((start, joined)) = pending {
        out.push((start, joined));
    }
    out
}

#[derive(PartialEq, Eq)]
enum Flow {
    Continue,
    Done,
}

/// The keywords of XPPAUT lines, with the spellings XPPAUT accepts.
#[derive(Clone, Copy)]
enum Keyword {
    Par,
    Init,
    Number,
    Ignore(Ignored),
    Refuse(fn() -> XppFeature),
}

fn keyword(word: &str) -> Option<Keyword> {
    Some(match word.to_ascii_lowercase().as_str() {
        "p" | "par" | "param" | "params" | "parameter" | "parameters" => Keyword::Par,
        "i" | "init" | "initial" => Keyword::Init,
        "n" | "num" | "number" | "numbers" => Keyword::Number,
        "a" | "aux" => Keyword::Ignore(Ignored::Aux),
        "b" | "bdry" | "bndry" | "boundary" => Keyword::Ignore(Ignored::Boundary),
        "only" => Keyword::Ignore(Ignored::Only),
        "set" => Keyword::Ignore(Ignored::Sets),
        "o" | "opt" | "option" | "options" => Keyword::Ignore(Ignored::OptionFile),
        "g" | "global" => Keyword::Refuse(|| XppFeature::Global),
        "t" | "tab" | "table" => Keyword::Refuse(|| XppFeature::Table),
        "w" | "wiener" => Keyword::Refuse(|| XppFeature::Wiener),
        "m" | "markov" => Keyword::Refuse(|| XppFeature::Markov),
        "special" | "spec" => Keyword::Refuse(|| XppFeature::Special),
        "export" => Keyword::Refuse(|| XppFeature::Export),
        "v" | "volt" | "volterra" => Keyword::Refuse(|| XppFeature::Volterra),
        "solv" => Keyword::Refuse(|| XppFeature::Algebraic),
        _ => return None,
    })
}

/// What the lines declare, in the file's order.
#[derive(Default)]
struct Reader {
    equations: Vec<(Named, Located)>,
    parameters: Vec<Named>,
    values: Vec<(Named, f64)>,
    initial: Vec<(Named, String)>,
    definitions: Vec<Definition>,
    ignored: Vec<IgnoredLines>,
}

impl Reader {
    fn take(&mut self, line: usize, joined: &str) -> Result<Flow, Error> {
        if joined
            .trim_start()
            .to_ascii_lowercase()
            .starts_with("#include")
        {
            return Err(Error::File {
                line,
                message: "`#include` reads another file; hopf reads one file: put its lines in"
                    .into(),
            });
        }
        let content = joined.split('#').next().unwrap_or("");
        let trimmed = content.trim();
        if trimmed.is_empty() || trimmed.starts_with('"') {
            return Ok(Flow::Continue);
        }
        if trimmed.eq_ignore_ascii_case("done") || trimmed.eq_ignore_ascii_case("d") {
            return Ok(Flow::Done);
        }
        if trimmed.starts_with('@') {
            self.ignore(Ignored::Options, line);
            return Ok(Flow::Continue);
        }
        if trimmed.starts_with('%') {
            return Err(Error::XppUnsupported {
                line,
                place: format!("the line `{}`", shorten(trimmed)),
                feature: XppFeature::Array,
            });
        }
        if let Some(rest) = trimmed.strip_prefix('!') {
            let (name, body) = rest.split_once('=').ok_or_else(|| Error::File {
                line,
                message: format!(
                    "`{}`: a derived parameter is written `!name=expression`",
                    shorten(trimmed)
                ),
            })?;
            let name = identifier(name.trim(), line, "a derived parameter")?;
            self.define(name, Vec::new(), body, line, DefinitionKind::Derived);
            return Ok(Flow::Continue);
        }
        let (word, rest) = split_keyword(trimmed);
        if !rest.is_empty()
            && !rest.starts_with('=')
            && word.chars().all(|c| c.is_ascii_alphabetic())
        {
            return match keyword(word) {
                Some(k) => self.keyword(k, word, rest, line).map(|()| Flow::Continue),
                None => Err(Error::File {
                    line,
                    message: format!(
                        "`{}`: `{word}` is not an XPPAUT keyword (par, init, number, aux, @, done, ...) and the line is no equation",
                        shorten(trimmed)
                    ),
                }),
            };
        }
        self.equation(line, content, trimmed)?;
        Ok(Flow::Continue)
    }

    fn ignore(&mut self, kind: Ignored, line: usize) {
        match self.ignored.iter_mut().find(|g| g.kind == kind) {
            Some(g) => g.lines.push(line),
            None => self.ignored.push(IgnoredLines {
                kind,
                lines: vec![line],
            }),
        }
    }

    fn define(
        &mut self,
        name: String,
        arguments: Vec<String>,
        body: &str,
        line: usize,
        kind: DefinitionKind,
    ) {
        self.definitions.push(Definition {
            name,
            arguments,
            body: body.trim().to_string(),
            line,
            kind,
        });
    }

    fn keyword(&mut self, k: Keyword, word: &str, rest: &str, line: usize) -> Result<(), Error> {
        match k {
            Keyword::Par => {
                for (name, value) in assignments(rest, line)? {
                    self.parameters.push(Named {
                        name: name.clone(),
                        line,
                    });
                    self.values.push((Named { name, line }, value));
                }
            }
            Keyword::Init => {
                for (name, value) in assignments(rest, line)? {
                    self.initial.push((Named { name, line }, value.to_string()));
                }
            }
            Keyword::Number => {
                for (name, value) in assignments(rest, line)? {
                    let body = format!("{value:e}");
                    self.define(name, Vec::new(), &body, line, DefinitionKind::Number);
                }
            }
            Keyword::Ignore(kind) => self.ignore(kind, line),
            Keyword::Refuse(feature) => {
                return Err(Error::XppUnsupported {
                    line,
                    place: format!("the line `{}`", shorten(&format!("{word} {rest}"))),
                    feature: feature(),
                })
            }
        }
        Ok(())
    }

    /// `x' = ...`, `dx/dt = ...`, `x(0) = ...`, `f(u,v) = ...` or `r = ...`.
    fn equation(&mut self, line: usize, full: &str, trimmed: &str) -> Result<(), Error> {
        let bad = |why: &str| Error::File {
            line,
            message: format!("`{}`: {why}", shorten(trimmed)),
        };
        let unsupported = |feature| Error::XppUnsupported {
            line,
            place: "the left-hand side".into(),
            feature,
        };
        let (lhs, rhs) = full.split_once('=').ok_or_else(|| {
            bad("not an equation (`x' = ...`), a definition (`r = ...`, `f(u) = ...`), an initial value (`x(0) = ...`), a keyword line or `done`")
        })?;
        let name = lhs.trim();
        if name.contains('[') {
            return Err(unsupported(XppFeature::Array));
        }
        if name == "0" {
            return Err(unsupported(XppFeature::Algebraic));
        }
        if let Some(state) = state_of(name) {
            let column = full[..lhs.len() + 1].chars().count() + 1;
            self.equations.push((
                Named { name: state, line },
                Located {
                    text: rhs.to_string(),
                    line,
                    column,
                },
            ));
            return Ok(());
        }
        if let Some((head, args)) = name.strip_suffix(')').and_then(|s| s.split_once('(')) {
            let head = identifier(head.trim(), line, "a function or initial value")?;
            let args: Vec<&str> = args.split(',').map(str::trim).collect();
            if args == ["0"] {
                self.initial
                    .push((Named { name: head, line }, rhs.trim().to_string()));
                return Ok(());
            }
            if args.iter().any(|a| a.contains('+')) {
                return Err(unsupported(XppFeature::Map));
            }
            let body: String = rhs.chars().filter(|c| !c.is_whitespace()).collect();
            let body = body.to_ascii_lowercase();
            if body.contains("int{") || body.contains("int[") {
                return Err(unsupported(XppFeature::Volterra));
            }
            let arguments = args
                .iter()
                .map(|a| identifier(a, line, "an argument").map(|a| a.to_ascii_lowercase()))
                .collect::<Result<Vec<_>, _>>()?;
            self.define(head, arguments, rhs, line, DefinitionKind::Function);
            return Ok(());
        }
        let name = identifier(name, line, "a fixed variable")?;
        self.define(name, Vec::new(), rhs, line, DefinitionKind::Fixed);
        Ok(())
    }

    fn finish(self) -> Result<RawModel, Error> {
        let states: Vec<Named> = self.equations.iter().map(|(n, _)| n.clone()).collect();
        check_duplicates(&states, &self.parameters, &self.definitions)?;
        let expander = Expander::new(&states, &self.parameters, &self.definitions);
        let equations = self
            .equations
            .iter()
            .map(|(n, e)| {
                let place = format!("the equation for {}", n.name);
                let text = expander.expand_equation(&e.text, e.line, &place)?;
                Ok((
                    n.clone(),
                    Located {
                        text,
                        line: e.line,
                        column: e.column,
                    },
                ))
            })
            .collect::<Result<Vec<_>, Error>>()?;
        let initial = self
            .initial
            .iter()
            .map(|(n, value)| {
                let number: f64 = value.parse().map_err(|_| Error::File {
                    line: n.line,
                    message: format!(
                        "the initial value of `{}` is `{}`, not a number",
                        n.name,
                        shorten(value)
                    ),
                })?;
                let name = expander.spelling(&n.name);
                Ok((Named { name, line: n.line }, number))
            })
            .collect::<Result<Vec<_>, Error>>()?;
        Ok(RawModel {
            name: "XPPAUT model".into(),
            states,
            parameters: self.parameters,
            equations,
            values: self.values,
            initial,
            ignored: self.ignored,
            case_insensitive: true,
            ..RawModel::default()
        })
    }
}

/// Refuses a name declared twice, in any case (a `number` may not shadow a state or a
/// parameter, a state has one equation).
fn check_duplicates(
    states: &[Named],
    parameters: &[Named],
    definitions: &[Definition],
) -> Result<(), Error> {
    let declared = states
        .iter()
        .map(|n| (n.name.as_str(), n.line, "a state"))
        .chain(
            parameters
                .iter()
                .map(|n| (n.name.as_str(), n.line, "a parameter")),
        )
        .chain(
            definitions
                .iter()
                .map(|d| (d.name.as_str(), d.line, d.kind.noun())),
        );
    let mut seen: Vec<(&str, usize, &str)> = Vec::new();
    for (name, line, kind) in declared {
        if let Some((_, l, k)) = seen.iter().find(|(s, _, _)| s.eq_ignore_ascii_case(name)) {
            let (first, second) = ((*k, *l), (kind, line));
            let (first, second) = if first.1 <= second.1 {
                (first, second)
            } else {
                (second, first)
            };
            return Err(Error::Duplicate {
                name: name.to_string(),
                first: format!("{}, line {}", first.0, first.1),
                second: format!("{}, line {}", second.0, second.1),
            });
        }
        seen.push((name, line, kind));
    }
    Ok(())
}

fn shorten(s: &str) -> String {
    if s.chars().count() <= 60 {
        s.to_string()
    } else {
        format!("{}...", s.chars().take(57).collect::<String>())
    }
}

/// `("par", "a=1, b=2")` from `par a=1, b=2`; the keyword is the first word.
fn split_keyword(line: &str) -> (&str, &str) {
    match line.find(|c: char| c.is_whitespace()) {
        Some(i) => (&line[..i], line[i..].trim()),
        None => (line, ""),
    }
}

/// `name` if it is an identifier; otherwise an error saying what it should have named.
fn identifier(name: &str, line: usize, what: &str) -> Result<String, Error> {
    let mut chars = name.chars();
    let ok = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if ok {
        Ok(name.to_string())
    } else {
        Err(Error::File {
            line,
            message: format!(
                "`{}` is not a name for {what} (letters, digits and `_`, not starting with a digit)",
                shorten(name)
            ),
        })
    }
}

/// `x` from `x'` or `dx/dt` (in any case).
fn state_of(lhs: &str) -> Option<String> {
    let lower = lhs.to_ascii_lowercase();
    let name = match lhs.strip_suffix('\'') {
        Some(n) => n,
        None if lower.starts_with('d') && lower.ends_with("/dt") => &lhs[1..lhs.len() - 3],
        None => return None,
    }
    .trim();
    (!name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'))
        .then(|| name.to_string())
}

/// `a=1, b = 2 c=3` as name-value pairs (XPPAUT separates them by commas or spaces).
fn assignments(rest: &str, line: usize) -> Result<Vec<(String, f64)>, Error> {
    let spaced = rest.replace(',', " ");
    let mut words = spaced.split_whitespace().peekable();
    let mut out = Vec::new();
    while let Some(word) = words.next() {
        let (name, value) = if let Some((n, v)) = word.split_once('=') {
            let v = if v.is_empty() {
                words.next().unwrap_or("")
            } else {
                v
            };
            (n.to_string(), v.to_string())
        } else if words.peek().is_some_and(|w| w.starts_with('=')) {
            let eq = words.next().unwrap_or("=");
            let v = if eq.len() > 1 {
                eq[1..].to_string()
            } else {
                words.next().unwrap_or("").to_string()
            };
            (word.to_string(), v)
        } else {
            return Err(Error::File {
                line,
                message: format!("`{word}` has no value; write name=value"),
            });
        };
        let name = identifier(&name, line, "a value")?;
        let number: f64 = value.parse().map_err(|_| Error::File {
            line,
            message: format!("the value of `{name}` is `{value}`, not a number"),
        })?;
        out.push((name, number));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use crate::{Error, Ignored, Model, XppFeature};

    fn model(text: &str) -> Model {
        Model::from_xpp(text).unwrap_or_else(|e| panic!("{e}"))
    }

    fn refusal(text: &str) -> String {
        Model::from_xpp(text).unwrap_err().to_string()
    }

    fn start(m: &Model) -> Vec<f64> {
        match &m.equilibrium {
            crate::Equilibrium::Numeric(s) => s.clone(),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn initial_data_written_x_of_0_is_newtons_start() {
        let m = model("x'=-x+y\ny'=-y\nx(0)=1\ninit y=2\n");
        assert_eq!(start(&m), [1.0, 2.0]);
    }

    #[test]
    fn options_aux_and_boundary_lines_are_ignored_with_a_note() {
        let m = model("x'=-x\naux e=exp(x)\n@ dt=.1, total=40\nbndry x-1\n@ meth=cvode\n");
        assert_eq!(m.ignored.len(), 3);
        assert_eq!(m.ignored[1].kind, Ignored::Options);
        assert_eq!(m.ignored[1].lines, [3, 5]);
        assert!(m.ignored[0].to_string().contains("`aux` lines"));
    }

    #[test]
    fn derived_parameters_fixed_variables_and_functions_are_inlined() {
        let m = model("par a=2\n!b=a^2\nr=x^2\nf(u,v)=u/(1+v)\nx'=f(r,b)-x\n");
        assert_eq!(m.parameters, ["a"]);
        assert_eq!(m.equations[0].to_string(), "(x^2 - x*a^2 - x) / (a^2 + 1)");
    }

    #[test]
    fn d_ends_the_file_and_continuation_lines_join() {
        let m = model("x'=-a*x+\\\n  y\ny'=-y\npar a=1\nd\nthis is not read\n");
        assert_eq!(m.equations[0].to_string(), "-x*a + y");
    }

    #[test]
    fn names_are_case_insensitive_and_keep_their_first_spelling() {
        let m = model("dV/dt = -A*v + W\nw'=-W\nPAR A=1\nINIT V=3\n");
        assert_eq!(m.states, ["V", "w"]);
        assert_eq!(m.parameters, ["A"]);
        assert_eq!(m.equations[0].to_string(), "-V*A + w");
        assert_eq!(start(&m), [3.0, 0.0]);
        assert_eq!(m.parameter_index("a", "the test").unwrap(), 0);
    }

    #[test]
    fn par_takes_several_assignments_a_line_and_numbers_are_substituted() {
        let m = model("x'=a*x+b-c\npar a=1, b = 2 c=3\nnumber k=0.5\ny'=k*y\n");
        assert_eq!(
            m.values,
            [("a".into(), 1.0), ("b".into(), 2.0), ("c".into(), 3.0)]
        );
        assert_eq!(m.equations[1].to_string(), "1/2*y");
    }

    #[test]
    fn a_number_may_not_shadow_a_state_or_parameter() {
        // issue 19: `number x=3` with x a state, `number a=3` beside `par a=1`.
        let e = Model::from_xpp("x'=a-x\npar a=1\nnumber x=3\n").unwrap_err();
        assert!(matches!(e, Error::Duplicate { .. }), "{e}");
        assert!(
            e.to_string()
                .contains("as a state, line 1 and as a number, line 3"),
            "{e}"
        );
        let e = refusal("x'=a-x\npar a=1\nnumber A=3\n");
        assert!(
            e.contains("as a parameter, line 2 and as a number, line 3"),
            "{e}"
        );
    }

    #[test]
    fn a_byte_order_mark_is_skipped() {
        let m = model("\u{feff}x'=-x\n");
        assert_eq!(m.states, ["x"]);
    }

    #[test]
    fn what_changes_the_vector_field_is_refused_naming_it() {
        let cases = [
            ("x'=-x+sin(t)\n", "the time `t`"),
            ("x'=-x+delay(x,1)\n", "`delay(...)` is a delay"),
            ("x'=if(x>0)then(1)else(-1)\n", "piecewise"),
            ("x'=-abs(x)\n", "not a smooth function"),
            ("x'=-x+ran(1)\n", "random"),
            ("x'=-exp(x)\n", "`exp(...)` is not a rational function"),
            ("table f data.tab\nx'=-x\n", "a `table`"),
            ("wiener w\nx'=-x+w\n", "noise"),
            ("x'=-x\nglobal 1 x-1 {x=0}\n", "a `global` event"),
            ("x[1..3]'=-x[j]\n", "array notation"),
            ("x'=-x+y\n0=y-x\n", "differential-algebraic"),
            ("x(t+1)=x/2\n", "difference equation"),
            ("x'=-x+y\nsolv y=x^2\n", "differential-algebraic"),
            ("%[1..3]\nx'=-x\n", "array notation"),
            ("x(t)=1+int{exp(-t)#x}\ny'=-y\n", "Volterra"),
        ];
        for (text, words) in cases {
            let e = refusal(text);
            assert!(e.contains(words), "{text:?}: {e}");
            assert!(e.contains("hopf reads autonomous ODEs"), "{text:?}: {e}");
        }
        // Through a function: the place names the chain.
        let e = Model::from_xpp("s(u)=sin(u)\nx'=-x+s(x)\n").unwrap_err();
        assert!(
            matches!(
                &e,
                Error::XppUnsupported { line: 1, feature: XppFeature::NotRational(f), .. } if f == "sin"
            ),
            "{e}"
        );
        assert!(
            e.to_string()
                .contains("a function `s`, used in the equation for x"),
            "{e}"
        );
    }

    #[test]
    fn malformed_new_syntax_gets_one_clear_sentence() {
        // f_k(u) = f_(k-1)(f_(k-1)(u)): inlining doubles the text at each level.
        let mut nested = String::from("f0(u)=u*u\n");
        for k in 1..=20 {
            nested += &format!("f{k}(u)=f{}(f{}(u))\n", k - 1, k - 1);
        }
        nested += "x'=-x+f20(x)\n";
        let cases: [(&str, &str); 11] = [
            ("x'=-x\n!b\n", "line 2: `!b`: a derived parameter is written `!name=expression`"),
            ("x'=-x\nx(0)=1-2*\n", "line 2: the initial value of `x` is `1-2*`, not a number"),
            ("x'=f(x)\nf(u,v)=u*v\n", "line 1: `f` takes 2 argument(s), not 1 (in the equation for x)"),
            ("x'=g(x)\n", "line 1: `g(...)` (in the equation for x) is neither a function defined in the file nor one of XPPAUT's"),
            ("r=r+1\nx'=r\n", "line 1: `r` is defined in terms of itself"),
            ("f(2u)=u\nx'=-x\n", "line 1: `2u` is not a name for an argument"),
            ("x'=-f(x\nf(u)=u\n", "line 1: the equation for x: a `(` is not closed"),
            ("par a\nx'=-x\n", "line 1: `a` has no value; write name=value"),
            ("x'=-x\n#include other.ode\n", "line 2: `#include` reads another file"),
            (&nested, "line 22: the equation for x: with its definitions inlined it passes 1048576 characters"),
            ("frobnicate a=1\nx'=-x\n", "line 1: `frobnicate a=1`: `frobnicate` is not an XPPAUT keyword"),
        ];
        for (text, message) in cases {
            let e = refusal(text);
            assert!(e.starts_with(message), "{text:?}: {e}");
        }
    }
}
