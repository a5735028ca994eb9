//! Reading polynomials from text: `+ - * / ^ **`, parentheses, exact integers, rationals and
//! decimals, identifiers. Errors carry the 1-based line and column.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, ToPrimitive, Zero};

use crate::error::{Error, Result};
use crate::poly::{Poly, MAX_EXPONENT};
use crate::vars::VarMap;

/// Largest power of ten a decimal exponent (`1e400`) may carry.
const MAX_DECIMAL_EXPONENT: i64 = 4096;
/// Deepest nesting of parentheses and unary signs accepted.
const MAX_DEPTH: usize = 256;

#[derive(Clone, Debug, PartialEq)]
enum Token {
    Number(BigRational),
    Ident(String),
    Plus,
    Minus,
    Star,
    Slash,
    Caret,
    LParen,
    RParen,
    End,
}

impl Token {
    fn describe(&self) -> String {
        match self {
            Token::Number(_) => "a number".into(),
            Token::Ident(s) => format!("`{s}`"),
            Token::Plus => "`+`".into(),
            Token::Minus => "`-`".into(),
            Token::Star => "`*`".into(),
            Token::Slash => "`/`".into(),
            Token::Caret => "`^`".into(),
            Token::LParen => "`(`".into(),
            Token::RParen => "`)`".into(),
            Token::End => "the end of the expression".into(),
        }
    }
}

/// A token and where it starts.
#[derive(Clone, Debug)]
struct Spanned {
    token: Token,
    line: usize,
    column: usize,
}

fn error_at(line: usize, column: usize, message: impl Into<String>) -> Error {
    Error::Parse {
        line,
        column,
        message: message.into(),
    }
}

/// Splits text into tokens, tracking line and column.
struct Lexer<'a> {
    chars: std::iter::Peekable<std::str::CharIndices<'a>>,
    text: &'a str,
    line: usize,
    column: usize,
}

impl<'a> Lexer<'a> {
    fn new(text: &'a str, line: usize, column: usize) -> Lexer<'a> {
        Lexer {
            chars: text.char_indices().peekable(),
            text,
            line,
            column,
        }
    }

    fn bump(&mut self) -> Option<(usize, char)> {
        let next = self.chars.next();
        if let Some((_, c)) = next {
            if c == '\n' {
                self.line += 1;
                self.column = 1;
            } else {
                self.column += 1;
            }
        }
        next
    }

    fn peek_char(&mut self) -> Option<char> {
        self.chars.peek().map(|&(_, c)| c)
    }

    fn tokens(mut self) -> Result<Vec<Spanned>> {
        let mut out = Vec::new();
        loop {
            while self.peek_char().is_some_and(char::is_whitespace) {
                self.bump();
            }
            let (line, column) = (self.line, self.column);
            let Some(&(start, c)) = self.chars.peek() else {
                out.push(Spanned {
                    token: Token::End,
                    line,
                    column,
                });
                return Ok(out);
            };
            let token = match c {
                '0'..='9' | '.' => self.number(line, column)?,
                c if c.is_ascii_alphabetic() || c == '_' => self.ident(start),
                '+' | '-' | '/' | '^' | '(' | ')' => {
                    self.bump();
                    match c {
                        '+' => Token::Plus,
                        '-' => Token::Minus,
                        '/' => Token::Slash,
                        '^' => Token::Caret,
                        '(' => Token::LParen,
                        _ => Token::RParen,
                    }
                }
                '*' => {
                    self.bump();
                    if self.peek_char() == Some('*') {
                        self.bump();
                        Token::Caret
                    } else {
                        Token::Star
                    }
                }
                other => {
                    return Err(error_at(
                        line,
                        column,
                        format!(
                            "unexpected character {other:?}; expected a number, a variable, \
                             an operator (+ - * / ^ **) or a parenthesis"
                        ),
                    ))
                }
            };
            out.push(Spanned {
                token,
                line,
                column,
            });
        }
    }

    fn ident(&mut self, start: usize) -> Token {
        let mut end = start;
        while let Some(c) = self.peek_char() {
            if c.is_ascii_alphanumeric() || c == '_' {
                let (i, c) = self.bump().expect("peeked");
                end = i + c.len_utf8();
            } else {
                break;
            }
        }
        Token::Ident(self.text[start..end].to_string())
    }

    fn take_digits(&mut self) -> String {
        let mut s = String::new();
        while let Some(c) = self.peek_char().filter(char::is_ascii_digit) {
            s.push(c);
            self.bump();
        }
        s
    }

    /// `digits [. digits] [e [+-] digits]`, read exactly.
    fn number(&mut self, line: usize, column: usize) -> Result<Token> {
        let int_part = self.take_digits();
        let mut frac_part = String::new();
        if self.peek_char() == Some('.') {
            self.bump();
            frac_part = self.take_digits();
        }
        if int_part.is_empty() && frac_part.is_empty() {
            return Err(error_at(
                line,
                column,
                "a lone `.` is not a number; expected digits",
            ));
        }
        let mut exponent: i64 = 0;
        if matches!(self.peek_char(), Some('e' | 'E')) {
            let mut ahead = self.chars.clone();
            ahead.next();
            let sign_or_digit = ahead.next().map(|(_, c)| c);
            let digit_after_sign = ahead.next().map(|(_, c)| c);
            let has_exponent = match sign_or_digit {
                Some(c) if c.is_ascii_digit() => true,
                Some('+' | '-') => digit_after_sign.is_some_and(|c| c.is_ascii_digit()),
                _ => false,
            };
            if has_exponent {
                self.bump();
                let negative = match self.peek_char() {
                    Some('-') => {
                        self.bump();
                        true
                    }
                    Some('+') => {
                        self.bump();
                        false
                    }
                    _ => false,
                };
                let digits = self.take_digits();
                let value = digits
                    .parse::<i64>()
                    .ok()
                    .filter(|v| *v <= MAX_DECIMAL_EXPONENT)
                    .ok_or_else(|| {
                        error_at(
                            line,
                            column,
                            format!("decimal exponent e{digits} is too large (at most {MAX_DECIMAL_EXPONENT})"),
                        )
                    })?;
                exponent = if negative { -value } else { value };
            }
        }
        let digits = format!("{int_part}{frac_part}");
        let mantissa: BigInt = digits.parse().expect("digits only");
        let scale = exponent - frac_part.len() as i64;
        let ten = BigInt::from(10);
        let value = if scale >= 0 {
            BigRational::from_integer(mantissa * num_traits::pow::pow(ten, scale as usize))
        } else {
            BigRational::new(mantissa, num_traits::pow::pow(ten, (-scale) as usize))
        };
        Ok(Token::Number(value))
    }
}

/// What the parser builds: polynomials, or rational functions. Each operation may refuse with a
/// message (placed at the operator by the parser).
pub(crate) trait Algebra: Sized {
    /// A constant over `vars`.
    fn constant(vars: &VarMap, c: BigRational) -> Self;
    /// The variable `name`, over `vars` extended by it.
    fn variable(vars: &VarMap, name: &str) -> Self;
    /// The variable map of the value.
    fn var_map(&self) -> &VarMap;
    /// The value if it is a constant.
    fn as_constant(&self) -> Option<BigRational>;
    /// `self + rhs`.
    fn plus(self, rhs: Self) -> Result<Self>;
    /// `-self`.
    fn negated(self) -> Self;
    /// `self * rhs`.
    fn times(self, rhs: Self) -> Result<Self>;
    /// `self / rhs`, or a message saying why not.
    fn divided_by(self, rhs: Self) -> std::result::Result<Self, String>;
    /// `self ^ e`.
    fn power(self, e: u32) -> Result<Self>;
    /// Machine-word operations of `self * rhs` (and of `self / rhs`), by estimate.
    fn product_work(&self, rhs: &Self) -> f64;
    /// Machine-word operations of `self ^ e`, by estimate.
    fn power_work(&self, e: u32) -> f64;
    /// The sum of `items` (all over one variable map), `first` first.
    fn sum(first: Self, rest: Vec<Self>) -> Result<Self> {
        rest.into_iter().try_fold(first, Self::plus)
    }
}

impl Algebra for Poly {
    fn constant(vars: &VarMap, c: BigRational) -> Poly {
        Poly::constant_in(vars, c)
    }
    fn variable(vars: &VarMap, name: &str) -> Poly {
        match vars.index_of(name) {
            Some(i) => Poly::var_in(vars, i),
            None => Poly::zero_in(vars).var_named(name),
        }
    }
    /// One sort of all the terms: linear-logarithmic in their number, where adding them one by
    /// one would copy the growing sum each time.
    fn sum(first: Poly, rest: Vec<Poly>) -> Result<Poly> {
        if rest.iter().any(|p| !p.vars().same_as(first.vars())) {
            return Ok(rest.into_iter().fold(first, |a, b| &a + &b));
        }
        let vars = first.vars().clone();
        let terms = std::iter::once(&first)
            .chain(&rest)
            .flat_map(|p| p.terms().map(|(c, e)| (c.clone(), e.to_vec())))
            .collect();
        Ok(Poly::from_terms(&vars, terms))
    }
    fn var_map(&self) -> &VarMap {
        self.vars()
    }
    fn as_constant(&self) -> Option<BigRational> {
        self.constant_value()
    }
    fn plus(self, rhs: Poly) -> Result<Poly> {
        Ok(&self + &rhs)
    }
    fn negated(self) -> Poly {
        -self
    }
    fn times(self, rhs: Poly) -> Result<Poly> {
        self.checked_mul(&rhs)
    }
    fn divided_by(self, rhs: Poly) -> std::result::Result<Poly, String> {
        match rhs.constant_value() {
            None => {
                Err("division is allowed only by a constant (the divisor has variables)".into())
            }
            Some(c) if c.is_zero() => Err("division by zero".into()),
            Some(c) => Ok(self.scale(&c.recip())),
        }
    }
    fn power(self, e: u32) -> Result<Poly> {
        self.pow(e)
    }
    fn product_work(&self, rhs: &Poly) -> f64 {
        crate::arith::estimated_product_work(self, rhs)
    }
    fn power_work(&self, e: u32) -> f64 {
        crate::arith::estimated_power_work_of(self, e)
    }
}

/// Recursive-descent parser over the token list.
struct Parser {
    tokens: Vec<Spanned>,
    pos: usize,
    vars: VarMap,
    depth: usize,
    /// Whether names outside the starting map are refused (a closed vocabulary).
    closed: bool,
    /// The machine-word operations of the products and powers so far, by estimate: the whole
    /// expression stays within the budget of one power.
    work: f64,
}

impl Parser {
    fn peek(&self) -> &Spanned {
        &self.tokens[self.pos]
    }

    fn advance(&mut self) -> Spanned {
        let t = self.tokens[self.pos].clone();
        if self.pos + 1 < self.tokens.len() {
            self.pos += 1;
        }
        t
    }

    fn unexpected(&self, expected: &str) -> Error {
        let t = self.peek();
        error_at(
            t.line,
            t.column,
            format!("expected {expected}, found {}", t.token.describe()),
        )
    }

    fn enter(&mut self) -> Result<()> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            let t = self.peek();
            return Err(error_at(
                t.line,
                t.column,
                format!("nesting deeper than {MAX_DEPTH} levels"),
            ));
        }
        Ok(())
    }

    /// Adds `work` to the expression's estimate, refusing it (at the operator `at`) past
    /// [`crate::arith::MAX_POWER_WORK`].
    fn charge(&mut self, work: f64, at: &Spanned) -> Result<()> {
        self.work += work;
        let limit = crate::arith::MAX_POWER_WORK;
        if self.work > limit {
            return Err(error_at(
                at.line,
                at.column,
                Error::TooLarge(format!(
                    "the products and powers up to here take about {:.1e} word operations, \
                     more than the {limit:.0e} allowed",
                    self.work
                ))
                .to_string(),
            ));
        }
        Ok(())
    }

    /// expr = term (('+' | '-') term)*, summed in one pass.
    fn expr<T: Algebra>(&mut self) -> Result<T> {
        let first: T = self.term()?;
        let mut rest: Vec<T> = Vec::new();
        loop {
            match self.peek().token {
                Token::Plus => {
                    self.advance();
                    rest.push(self.term()?);
                }
                Token::Minus => {
                    self.advance();
                    rest.push(self.term::<T>()?.negated());
                }
                _ => return T::sum(first, rest).map_err(|e| self.locate(e)),
            }
        }
    }

    /// term = unary (('*' | '/') unary)*.
    fn term<T: Algebra>(&mut self) -> Result<T> {
        let mut acc: T = self.unary()?;
        loop {
            match self.peek().token {
                Token::Star => {
                    let at = self.advance();
                    let rhs = self.unary()?;
                    self.charge(acc.product_work(&rhs), &at)?;
                    acc = acc.times(rhs).map_err(|e| self.locate(e))?;
                }
                Token::Slash => {
                    let at = self.advance();
                    let rhs = self.unary()?;
                    self.charge(acc.product_work(&rhs), &at)?;
                    acc = acc
                        .divided_by(rhs)
                        .map_err(|message| error_at(at.line, at.column, message))?;
                }
                _ => return Ok(acc),
            }
        }
    }

    /// unary = ('-' | '+') unary | power
    fn unary<T: Algebra>(&mut self) -> Result<T> {
        match self.peek().token {
            Token::Minus => {
                self.advance();
                self.enter()?;
                let p = self.unary::<T>()?.negated();
                self.depth -= 1;
                Ok(p)
            }
            Token::Plus => {
                self.advance();
                self.enter()?;
                let p = self.unary()?;
                self.depth -= 1;
                Ok(p)
            }
            _ => self.power(),
        }
    }

    /// power = atom [('^' | '**') exponent], exponent a non-negative integer; right-associative.
    fn power<T: Algebra>(&mut self) -> Result<T> {
        let base: T = self.atom()?;
        if self.peek().token != Token::Caret {
            return Ok(base);
        }
        let at = self.advance();
        let exponent_start = self.peek().clone();
        self.enter()?;
        let exponent: T = self.unary()?;
        self.depth -= 1;
        let e = integer_exponent(exponent.as_constant())
            .map_err(|message| error_at(exponent_start.line, exponent_start.column, message))?;
        self.charge(base.power_work(e), &at)?;
        base.power(e).map_err(|err| match err {
            Error::ExponentOverflow { .. } | Error::TooLarge(_) => {
                error_at(at.line, at.column, err.to_string())
            }
            other => other,
        })
    }

    /// atom = number | identifier | '(' expr ')'
    fn atom<T: Algebra>(&mut self) -> Result<T> {
        let t = self.peek().clone();
        match t.token {
            Token::Number(c) => {
                self.advance();
                Ok(T::constant(&self.vars, c))
            }
            Token::Ident(name) => {
                self.advance();
                if self.peek().token == Token::LParen {
                    return Err(error_at(
                        t.line,
                        t.column,
                        format!(
                            "`{name}(` is a function call; only polynomials and rational functions \
                             are allowed (+ - * / and integer powers; write `{name}*(...)` for a product)"
                        ),
                    ));
                }
                if self.closed && self.vars.index_of(&name).is_none() {
                    return Err(error_at(
                        t.line,
                        t.column,
                        format!(
                            "unknown name `{name}`; the known names are {}",
                            known_names(&self.vars)
                        ),
                    ));
                }
                let p = T::variable(&self.vars, &name);
                self.vars = p.var_map().clone();
                Ok(p)
            }
            Token::LParen => {
                self.advance();
                self.enter()?;
                let inner = self.expr()?;
                self.depth -= 1;
                if self.peek().token != Token::RParen {
                    return Err(self
                        .unexpected(&format!("`)` to close the `(` at {}:{}", t.line, t.column)));
                }
                self.advance();
                Ok(inner)
            }
            Token::RParen => Err(self.unexpected("a number, a variable or `(` (unbalanced `)`?)")),
            _ => Err(self.unexpected("a number, a variable or `(`")),
        }
    }

    /// Gives a location to an arithmetic error raised at the current token.
    fn locate(&self, err: Error) -> Error {
        match err {
            Error::Parse { .. } => err,
            other => {
                let t = self.peek();
                error_at(t.line, t.column, other.to_string())
            }
        }
    }
}

/// The exponent as a `u32` within the limit, or a message saying what is allowed.
fn integer_exponent(c: Option<BigRational>) -> std::result::Result<u32, String> {
    let c = c.ok_or(
        "an exponent must be a constant non-negative integer, not an expression in variables",
    )?;
    if !c.is_integer() {
        return Err(format!(
            "an exponent must be a non-negative integer, not {c}"
        ));
    }
    if c.is_negative() {
        return Err(format!(
            "an exponent must be a non-negative integer, not {c}"
        ));
    }
    c.to_integer()
        .to_u32()
        .filter(|&e| e <= MAX_EXPONENT)
        .ok_or_else(|| format!("exponent {c} is above the limit {MAX_EXPONENT}"))
}

impl Poly {
    /// Reads a polynomial from text; variables appear in the map in order of first use.
    ///
    /// The syntax: `+ - * /`, `^` or `**` for powers, parentheses, exact integers, fractions and
    /// decimals (`0.25` is `1/4`, `1e-3` is `1/1000`), identifiers (`[A-Za-z_][A-Za-z0-9_]*`).
    /// Division is by constants only, and an exponent is a constant non-negative integer of at
    /// most [`MAX_EXPONENT`].
    ///
    /// # Errors
    ///
    /// Every failure is [`Error::Parse`] with the 1-based line and column (in characters) of the
    /// offending token: an unknown character, a missing operand or `)`, a function call,
    /// division by a polynomial with variables or by zero, a power whose exponent is not a
    /// constant non-negative integer, a degree above [`MAX_EXPONENT`], a power too large to form,
    /// a decimal exponent above `e4096`, nesting deeper than 256.
    ///
    /// ```
    /// use hopf_poly::{Error, Poly};
    /// let p = Poly::parse("(p1 + 1/3)^2 - p1^2").unwrap();
    /// assert_eq!(p.to_plain(), "2/3*p1 + 1/9");
    /// // `**` is `^`, decimals are exact, and the map lists the names in order of first use.
    /// let q = Poly::parse("y**2 + 0.25*x").unwrap();
    /// assert_eq!(q.vars().names(), ["y", "x"]);
    /// assert_eq!(q.to_plain(), "y^2 + 1/4*x");
    /// // Errors carry the line and column.
    /// assert!(matches!(Poly::parse("x + $"), Err(Error::Parse { line: 1, column: 5, .. })));
    /// let Err(Error::Parse { line, column, message }) = Poly::parse("x^2 +\n  3/y") else {
    ///     panic!("dividing by a variable is not a polynomial")
    /// };
    /// assert_eq!((line, column), (2, 4));
    /// assert!(message.contains("division is allowed only by a constant"), "{message}");
    /// ```
    pub fn parse(text: &str) -> Result<Poly> {
        Poly::parse_in(text, &VarMap::empty())
    }

    /// Reads a polynomial whose variable map starts with `vars` (new names are appended, in
    /// order of first use). Errors as [`Poly::parse`].
    pub fn parse_in(text: &str, vars: &VarMap) -> Result<Poly> {
        Poly::parse_at(text, vars, 1, 1)
    }

    /// Like [`Poly::parse_in`], with positions in errors counted from `line`, `column` (both
    /// 1-based: where `text` starts in a larger file).
    pub fn parse_at(text: &str, vars: &VarMap, line: usize, column: usize) -> Result<Poly> {
        let (p, vars): (Poly, VarMap) = parse_algebra(text, vars, (line, column), false)?;
        Ok(p.with_vars(&vars)
            .expect("the parser's map holds every name read"))
    }
}

/// The names of `vars` for a message, at most twelve.
fn known_names(vars: &VarMap) -> String {
    let names = vars.names();
    if names.is_empty() {
        return "none".into();
    }
    let shown: Vec<&str> = names.iter().take(12).map(String::as_str).collect();
    let more = if names.len() > 12 { ", ..." } else { "" };
    format!("{}{more}", shown.join(", "))
}

/// `vars` followed by the identifiers of `tokens` it lacks, in order of first appearance.
fn with_names_of(vars: &VarMap, tokens: &[Spanned]) -> VarMap {
    let mut seen: std::collections::HashSet<&str> =
        vars.names().iter().map(String::as_str).collect();
    let mut names: Vec<String> = vars.names().to_vec();
    for t in tokens {
        if let Token::Ident(name) = &t.token {
            if seen.insert(name) {
                names.push(name.clone());
            }
        }
    }
    if names.len() == vars.len() {
        vars.clone()
    } else {
        VarMap::new(&names)
    }
}

/// Parses `text` into any `Algebra`; returns the value and the map of every name read (which
/// starts with `vars`).
pub(crate) fn parse_algebra<T: Algebra>(
    text: &str,
    vars: &VarMap,
    (line, column): (usize, usize),
    closed: bool,
) -> Result<(T, VarMap)> {
    {
        let tokens = Lexer::new(text, line, column).tokens()?;
        // Every name is in the map before parsing, so no partial result is ever re-mapped.
        let vars = if closed {
            vars.clone()
        } else {
            with_names_of(vars, &tokens)
        };
        let mut parser = Parser {
            tokens,
            pos: 0,
            vars,
            depth: 0,
            closed,
            work: 0.0,
        };
        if parser.peek().token == Token::End {
            return Err(parser.unexpected("an expression"));
        }
        let p: T = parser.expr()?;
        if parser.peek().token != Token::End {
            return Err(parser.unexpected("an operator (+ - * / ^) or the end of the expression"));
        }
        Ok((p, parser.vars))
    }
}
