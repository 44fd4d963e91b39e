//! A parser for plain-text expressions.
//!
//! Grammar (whitespace between tokens is ignored):
//!
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '/') unary)*
//! unary   := ('-' | '+') unary | power
//! power   := postfix ('^' unary)?            right-associative; the exponent
//!                                           must be a rational constant
//! postfix := primary "'"*                   q' is dq/dt, q'' is d2q/dt2
//! primary := number | ident | ident '(' expr ')' | '(' expr ')'
//! number  := digits ('.' digits?)? (('e' | 'E') ('+' | '-')? digits)?
//!          | '.' digits (...)                decimals are exact rationals;
//!                                           3/4 is the rational 3/4
//! ident   := [A-Za-z_][A-Za-z0-9_]*
//! ```
//!
//! Functions: `sin`, `cos`, `sqrt`, and `dot(e)`, the total time derivative
//! (`dot(q)` is `q'`). An identifier is a coordinate if the context already
//! knows it as one or if this input applies a rate to it (`q'` or `dot(q)`);
//! otherwise it is a parameter. Errors carry the byte offset and what was
//! expected there.

use super::arena::{Context, ExprId, Name, View};
use super::error::EngineError;
use super::rational::Rational;
use std::fmt;

/// A parse failure at a byte offset of the input.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    /// Byte offset into the input.
    pub position: usize,
    /// What the parser expected at that position.
    pub expected: String,
    /// What it found instead.
    pub found: String,
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "at byte {}: expected {}, found {}",
            self.position, self.expected, self.found
        )
    }
}

impl std::error::Error for ParseError {}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Tok<'a> {
    Num(&'a str),
    Ident(&'a str),
    Sym(u8),
    End,
}

struct Lexer<'a> {
    toks: Vec<(Tok<'a>, usize)>,
}

/// The digits of a number literal before its exponent.
fn mantissa_digits(text: &str) -> usize {
    text.bytes()
        .take_while(|b| !matches!(b, b'e' | b'E'))
        .filter(u8::is_ascii_digit)
        .count()
}

/// At most the first 100 characters of a token, for messages.
fn excerpt(s: &str) -> String {
    match s.char_indices().nth(100) {
        Some((i, _)) => format!("{}... ({} bytes)", &s[..i], s.len()),
        None => s.to_owned(),
    }
}

fn describe(t: Tok) -> String {
    match t {
        Tok::Num(s) => format!("number '{}'", excerpt(s)),
        Tok::Ident(s) => format!("identifier '{}'", excerpt(s)),
        Tok::Sym(c) => format!("'{}'", c as char),
        Tok::End => "end of input".to_owned(),
    }
}

impl<'a> Lexer<'a> {
    fn lex(src: &'a str) -> Result<Lexer<'a>, ParseError> {
        let b = src.as_bytes();
        let mut toks = Vec::new();
        let mut i = 0;
        while i < b.len() {
            let c = b[i];
            if c.is_ascii_whitespace() {
                i += 1;
            } else if c.is_ascii_digit() || (c == b'.' && b.get(i + 1).is_some_and(u8::is_ascii_digit)) {
                let start = i;
                while i < b.len() && b[i].is_ascii_digit() {
                    i += 1;
                }
                if i < b.len() && b[i] == b'.' {
                    i += 1;
                    while i < b.len() && b[i].is_ascii_digit() {
                        i += 1;
                    }
                }
                if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
                    let mut j = i + 1;
                    if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
                        j += 1;
                    }
                    if j < b.len() && b[j].is_ascii_digit() {
                        while j < b.len() && b[j].is_ascii_digit() {
                            j += 1;
                        }
                        i = j;
                    }
                }
                toks.push((Tok::Num(&src[start..i]), start));
            } else if c.is_ascii_alphabetic() || c == b'_' {
                let start = i;
                while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                    i += 1;
                }
                toks.push((Tok::Ident(&src[start..i]), start));
            } else if b"+-*/^()'".contains(&c) {
                toks.push((Tok::Sym(c), i));
                i += 1;
            } else {
                let ch = src[i..].chars().next().unwrap_or('?');
                return Err(ParseError {
                    position: i,
                    expected: "a number, identifier, operator or parenthesis".into(),
                    found: format!("'{}'", ch.escape_debug()),
                });
            }
        }
        toks.push((Tok::End, src.len()));
        Ok(Lexer { toks })
    }
}

struct Parser<'c, 'a> {
    ctx: &'c mut Context,
    toks: Vec<(Tok<'a>, usize)>,
    pos: usize,
    depth: usize,
}

const MAX_DEPTH: usize = 256;

/// The most digits a number literal may have (its mantissa, before any
/// exponent). Converting a literal to a big integer costs time quadratic in
/// its length, so a megabyte of digits would stall the parser for seconds;
/// no coefficient needs more than a few dozen.
const MAX_LITERAL_DIGITS: usize = 400;

impl Context {
    /// Parses `src` into a canonical expression (see the module docs for the grammar).
    pub fn parse(&mut self, src: &str) -> Result<ExprId, ParseError> {
        let lexer = Lexer::lex(src)?;
        // Pre-scan: identifiers with a rate applied are coordinates.
        let t = &lexer.toks;
        for i in 0..t.len() {
            let rate_target = match t[i].0 {
                Tok::Ident(name) if matches!(t.get(i + 1), Some((Tok::Sym(b'\''), _))) => Some(name),
                Tok::Ident("dot") => match (t.get(i + 1), t.get(i + 2), t.get(i + 3)) {
                    (
                        Some((Tok::Sym(b'('), _)),
                        Some((Tok::Ident(n), _)),
                        Some((Tok::Sym(b')' | b'\''), _)),
                    ) if !is_function(n) => Some(*n),
                    _ => None,
                },
                _ => None,
            };
            if let Some(name) = rate_target {
                if is_function(name) || self.try_coordinate(name).is_none() {
                    return Err(ParseError {
                        position: t[i].1,
                        expected: "a coordinate before a rate mark".into(),
                        found: format!("parameter '{}'", excerpt(name)),
                    });
                }
            }
        }
        let mut p = Parser {
            ctx: self,
            toks: lexer.toks,
            pos: 0,
            depth: 0,
        };
        let e = p.expr()?;
        match p.peek() {
            Tok::End => Ok(e),
            t => Err(p.error("an operator or end of input", t)),
        }
    }
}

/// The identifiers of `src` that name parameters or coordinates (not the
/// functions `sin`, `cos`, `sqrt`, `dot`), with their byte offsets, in
/// order: for reporting where a name occurs.
pub fn identifiers(src: &str) -> Result<Vec<(usize, &str)>, ParseError> {
    let toks = Lexer::lex(src)?.toks;
    Ok(toks
        .iter()
        .enumerate()
        .filter_map(|(i, &(t, at))| match t {
            Tok::Ident(name)
                if !(is_function(name) && matches!(toks.get(i + 1), Some((Tok::Sym(b'('), _)))) =>
            {
                Some((at, name))
            }
            _ => None,
        })
        .collect())
}

/// The byte ranges of the top-level terms of `src`: the operands of its
/// outermost `+` and `-`, each with its sign, surrounding blanks trimmed.
/// For reporting which term of an expression is at fault.
pub fn top_level_terms(src: &str) -> Result<Vec<std::ops::Range<usize>>, ParseError> {
    let toks = Lexer::lex(src)?.toks;
    let mut out = Vec::new();
    let mut depth = 0usize;
    let mut start = 0;
    for (i, &(t, at)) in toks.iter().enumerate() {
        let binary = i > 0
            && matches!(
                toks[i - 1].0,
                Tok::Num(_) | Tok::Ident(_) | Tok::Sym(b')') | Tok::Sym(b'\'')
            );
        match t {
            Tok::Sym(b'(') => depth += 1,
            Tok::Sym(b')') => depth = depth.saturating_sub(1),
            Tok::Sym(b'+' | b'-') if depth == 0 && binary => {
                out.push(start..at);
                start = at;
            }
            Tok::End => out.push(start..at),
            _ => {}
        }
    }
    Ok(out
        .into_iter()
        .map(|r| {
            let text = &src[r.clone()];
            let lead = text.len() - text.trim_start().len();
            r.start + lead..r.start + text.trim_end().len()
        })
        .filter(|r| !r.is_empty())
        .collect())
}

fn is_function(name: &str) -> bool {
    matches!(name, "sin" | "cos" | "sqrt" | "dot")
}

impl<'a> Parser<'_, 'a> {
    fn peek(&self) -> Tok<'a> {
        self.toks[self.pos].0
    }

    fn here(&self) -> usize {
        self.toks[self.pos].1
    }

    fn bump(&mut self) -> Tok<'a> {
        let t = self.peek();
        if t != Tok::End {
            self.pos += 1;
        }
        t
    }

    fn error(&self, expected: &str, found: Tok) -> ParseError {
        ParseError {
            position: self.here(),
            expected: expected.into(),
            found: describe(found),
        }
    }

    fn engine_error(&self, at: usize, e: EngineError) -> ParseError {
        ParseError {
            position: at,
            expected: "a well-defined expression".into(),
            found: e.to_string(),
        }
    }

    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(ParseError {
                position: self.here(),
                expected: format!("nesting at most {MAX_DEPTH} deep"),
                found: "deeper nesting".into(),
            });
        }
        Ok(())
    }

    fn expr(&mut self) -> Result<ExprId, ParseError> {
        self.enter()?;
        let mut terms = vec![self.term()?];
        loop {
            match self.peek() {
                Tok::Sym(b'+') => {
                    self.bump();
                    terms.push(self.term()?);
                }
                Tok::Sym(b'-') => {
                    self.bump();
                    let t = self.term()?;
                    terms.push(self.ctx.neg(t));
                }
                _ => break,
            }
        }
        self.depth -= 1;
        Ok(self.ctx.add(&terms))
    }

    fn term(&mut self) -> Result<ExprId, ParseError> {
        // One n-ary product of every factor: multiplying them in one by one
        // would build (and hash-cons) every partial product, quadratic in
        // time and memory for a product of 10^5 factors.
        let mut factors = vec![self.unary()?];
        loop {
            match self.peek() {
                Tok::Sym(b'*') => {
                    self.bump();
                    factors.push(self.unary()?);
                }
                Tok::Sym(b'/') => {
                    self.bump();
                    let at = self.here();
                    let f = self.unary()?;
                    let inv = self.ctx.inv(f).map_err(|e| self.engine_error(at, e))?;
                    factors.push(inv);
                }
                _ => break,
            }
        }
        Ok(self.ctx.mul(&factors))
    }

    fn unary(&mut self) -> Result<ExprId, ParseError> {
        match self.peek() {
            Tok::Sym(b'-') => {
                self.bump();
                self.enter()?;
                let u = self.unary()?;
                self.depth -= 1;
                Ok(self.ctx.neg(u))
            }
            Tok::Sym(b'+') => {
                self.bump();
                self.enter()?;
                let u = self.unary()?;
                self.depth -= 1;
                Ok(u)
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<ExprId, ParseError> {
        let base = self.postfix()?;
        if self.peek() != Tok::Sym(b'^') {
            return Ok(base);
        }
        self.bump();
        let at = self.here();
        self.enter()?;
        let exp = self.unary()?;
        self.depth -= 1;
        let r = match self.ctx.view(exp) {
            View::Num(r) => r.clone(),
            _ => {
                return Err(ParseError {
                    position: at,
                    expected: "a rational constant exponent".into(),
                    found: format!("'{}'", self.ctx.to_text(exp)),
                })
            }
        };
        if r.numer().bits() > 32 || r.denom().bits() > 32 {
            return Err(ParseError {
                position: at,
                expected: "an exponent with numerator and denominator below 2^32".into(),
                found: r.to_string(),
            });
        }
        self.ctx.pow(base, r).map_err(|e| self.engine_error(at, e))
    }

    fn postfix(&mut self) -> Result<ExprId, ParseError> {
        let at = self.here();
        let mut e = self.primary()?;
        while self.peek() == Tok::Sym(b'\'') {
            if !matches!(self.ctx.view(e), View::Coord(..)) {
                return Err(ParseError {
                    position: self.here(),
                    expected: "a rate mark only after a coordinate".into(),
                    found: format!("'{}' before it (at byte {at})", self.ctx.to_text(e)),
                });
            }
            self.bump();
            e = self.ctx.dt(e);
        }
        Ok(e)
    }

    fn primary(&mut self) -> Result<ExprId, ParseError> {
        let at = self.here();
        match self.bump() {
            Tok::Num(text) if mantissa_digits(text) > MAX_LITERAL_DIGITS => Err(ParseError {
                position: at,
                expected: format!("a number with at most {MAX_LITERAL_DIGITS} digits"),
                found: format!("{} digits", mantissa_digits(text)),
            }),
            Tok::Num(text) => match Rational::parse_decimal(text) {
                Some(r) => Ok(self.ctx.num(r)),
                None => Err(ParseError {
                    position: at,
                    expected: "a decimal number with at most 400 powers of ten".into(),
                    found: format!("'{}'", excerpt(text)),
                }),
            },
            Tok::Ident(name) => {
                if self.peek() == Tok::Sym(b'(') {
                    if !is_function(name) {
                        return Err(ParseError {
                            position: at,
                            expected: "a function name (sin, cos, sqrt, dot) before '('".into(),
                            found: format!("'{}'", excerpt(name)),
                        });
                    }
                    self.bump();
                    let arg = self.expr()?;
                    match self.bump() {
                        Tok::Sym(b')') => {}
                        t => {
                            self.pos -= usize::from(t != Tok::End);
                            return Err(self.error("')'", t));
                        }
                    }
                    return match name {
                        "sin" => Ok(self.ctx.sin(arg)),
                        "cos" => Ok(self.ctx.cos(arg)),
                        "sqrt" => self.ctx.sqrt(arg).map_err(|e| self.engine_error(at, e)),
                        _ => Ok(self.ctx.dt(arg)),
                    };
                }
                if is_function(name) {
                    return Err(ParseError {
                        position: self.here(),
                        expected: format!("'(' after function '{name}'"),
                        found: describe(self.peek()),
                    });
                }
                match self.ctx.lookup(name) {
                    Some(Name::Coordinate(c)) => Ok(self.ctx.coord(c, 0)),
                    _ => Ok(self.ctx.symbol(name)),
                }
            }
            Tok::Sym(b'(') => {
                let e = self.expr()?;
                match self.bump() {
                    Tok::Sym(b')') => Ok(e),
                    t => {
                        self.pos -= usize::from(t != Tok::End);
                        Err(self.error("')'", t))
                    }
                }
            }
            t => {
                self.pos -= usize::from(t != Tok::End);
                Err(self.error("a number, identifier or '('", t))
            }
        }
    }
}
