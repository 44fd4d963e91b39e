//! Expressions to Rust tokens, with shared subexpressions bound once and an
//! operation count of what is emitted.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use rustc_hash::{FxHashMap, FxHashSet};
use std::ops::AddAssign;
use whipple_derivation::engine::{Context, ExprId, Func, Rational, View};

/// Arithmetic emitted by the generator.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OperationCount {
    /// Additions and subtractions.
    pub add: u32,
    /// Multiplications.
    pub mul: u32,
    /// Divisions.
    pub div: u32,
    /// Negations.
    pub neg: u32,
    /// Calls of `sin`, `cos`, `sqrt`, `powf`.
    pub call: u32,
}

impl OperationCount {
    /// Additions, multiplications, divisions and negations together.
    pub fn arithmetic(&self) -> u32 {
        self.add + self.mul + self.div + self.neg
    }
}

impl AddAssign for OperationCount {
    fn add_assign(&mut self, o: OperationCount) {
        self.add += o.add;
        self.mul += o.mul;
        self.div += o.div;
        self.neg += o.neg;
        self.call += o.call;
    }
}

/// How atoms and program symbols are written.
pub struct Names {
    /// Tokens for atoms (inputs, the speed, state entries).
    pub atoms: FxHashMap<ExprId, TokenStream>,
    /// Program symbols with their definitions, in a valid evaluation order.
    pub definitions: Vec<(ExprId, String, ExprId)>,
}

/// The definitions `outputs` need, transitively.
fn needed(ctx: &Context, names: &Names, outputs: &[ExprId]) -> FxHashSet<ExprId> {
    let defs: FxHashMap<ExprId, ExprId> = names.definitions.iter().map(|d| (d.0, d.2)).collect();
    let mut needed = FxHashSet::default();
    let mut stack: Vec<ExprId> = outputs.to_vec();
    let mut seen = FxHashSet::default();
    while let Some(e) = stack.pop() {
        if !seen.insert(e) {
            continue;
        }
        if let Some(&v) = defs.get(&e) {
            needed.insert(e);
            stack.push(v);
        }
        stack.extend(ctx.children(e));
    }
    needed
}

/// Emits one function body.
pub struct Body<'a> {
    ctx: &'a Context,
    names: &'a Names,
    bound: FxHashMap<ExprId, TokenStream>,
    lets: Vec<TokenStream>,
    uses: FxHashMap<ExprId, u32>,
    fresh: u32,
    generic: bool,
    /// Operations emitted so far.
    pub ops: OperationCount,
}

impl<'a> Body<'a> {
    /// Prepares a body that computes `outputs`; every definition they need
    /// (transitively) is emitted as a `let`, in order.
    pub fn new(ctx: &'a Context, names: &'a Names, outputs: &[ExprId]) -> Body<'a> {
        Body::with_style(ctx, names, outputs, false)
    }

    /// [`Body::new`] for a number type `T` in place of `f64`: numbers are
    /// `T::from(x)`, and the sine and cosine are calls of the function's
    /// arguments `sin` and `cos` (the only functions such a body supports).
    pub fn generic(ctx: &'a Context, names: &'a Names, outputs: &[ExprId]) -> Body<'a> {
        Body::with_style(ctx, names, outputs, true)
    }

    fn with_style(ctx: &'a Context, names: &'a Names, outputs: &[ExprId], generic: bool) -> Body<'a> {
        let mut body = Body {
            ctx,
            names,
            bound: FxHashMap::default(),
            lets: Vec::new(),
            uses: FxHashMap::default(),
            fresh: 0,
            generic,
            ops: OperationCount::default(),
        };
        let needed = needed(ctx, names, outputs);
        // Count parents of every node over all needed values and outputs.
        let mut roots: Vec<ExprId> = names
            .definitions
            .iter()
            .filter(|d| needed.contains(&d.0))
            .map(|d| d.2)
            .collect();
        roots.extend_from_slice(outputs);
        let mut seen = FxHashSet::default();
        let mut stack = roots.clone();
        for r in &roots {
            *body.uses.entry(*r).or_default() += 1;
        }
        while let Some(e) = stack.pop() {
            if !seen.insert(e) {
                continue;
            }
            for c in ctx.children(e) {
                *body.uses.entry(c).or_default() += 1;
                stack.push(c);
            }
        }
        for (sym, name, value) in &names.definitions {
            if needed.contains(sym) {
                let v = body.expr(*value);
                let ident = format_ident!("{}", name);
                body.lets.push(quote! { let #ident = #v; });
                body.bound.insert(*sym, quote! { #ident });
            }
        }
        body
    }

    /// The `let` statements emitted so far.
    pub fn statements(&self) -> &[TokenStream] {
        &self.lets
    }

    fn is_compound(&self, e: ExprId) -> bool {
        matches!(
            self.ctx.view(e),
            View::Add(_) | View::Mul(_) | View::Pow(..) | View::Fun(..)
        )
    }

    /// Tokens for `e`, binding it first if it is shared.
    pub fn expr(&mut self, e: ExprId) -> TokenStream {
        self.fragment(e).0
    }

    fn fragment(&mut self, e: ExprId) -> (TokenStream, Prec) {
        if let Some(t) = self.bound.get(&e) {
            return (t.clone(), Prec::Atom);
        }
        if let Some(t) = self.names.atoms.get(&e) {
            return (t.clone(), Prec::Atom);
        }
        let shared = self.uses.get(&e).copied().unwrap_or(0) > 1 && self.is_compound(e);
        let (t, prec) = self.raw(e);
        if shared {
            (self.bind(e, t), Prec::Atom)
        } else {
            (t, prec)
        }
    }

    /// `e` as an operand of `*` or `/`: parenthesised when it is a sum or a
    /// negation.
    pub fn operand(&mut self, e: ExprId) -> TokenStream {
        let (t, prec) = self.fragment(e);
        if prec >= Prec::Sum {
            quote! { (#t) }
        } else {
            t
        }
    }

    /// `e` as the receiver of a method call.
    fn receiver(&mut self, e: ExprId) -> TokenStream {
        let (t, prec) = self.fragment(e);
        if prec == Prec::Atom {
            t
        } else {
            quote! { (#t) }
        }
    }

    fn bind(&mut self, e: ExprId, t: TokenStream) -> TokenStream {
        let ident = format_ident!("t{}", self.fresh);
        self.fresh += 1;
        self.lets.push(quote! { let #ident = #t; });
        let r = quote! { #ident };
        self.bound.insert(e, r.clone());
        r
    }

    /// A number: an `f64` literal, or `T::from` of one in a generic body.
    fn number(&self, x: f64) -> TokenStream {
        let lit = Literal::f64_unsuffixed(x);
        if self.generic {
            assert!(
                x.fract() == 0.0 && x.abs() < 2f64.powi(53),
                "a generic body's numbers are integers exact in f64 (rationals are split into p / q)"
            );
            quote! { T::from(#lit) }
        } else {
            quote! { #lit }
        }
    }

    fn raw(&mut self, e: ExprId) -> (TokenStream, Prec) {
        match self.ctx.view(e) {
            View::Num(r) => {
                let lit = self.number(r.to_f64().abs());
                if r.is_negative() {
                    self.ops.neg += 1;
                    (quote! { -#lit }, Prec::Neg)
                } else {
                    (quote! { #lit }, Prec::Atom)
                }
            }
            View::Sym(_) | View::Coord(..) => {
                panic!("atom {} has no name in generated code", self.ctx.to_text(e))
            }
            View::Add(terms) => (self.sum(terms.to_vec()), Prec::Sum),
            View::Mul(_) | View::Pow(..) => {
                let (neg, t, prec) = self.product(e);
                if neg {
                    self.ops.neg += 1;
                    if prec == Prec::Atom {
                        (quote! { -#t }, Prec::Neg)
                    } else {
                        (quote! { -(#t) }, Prec::Neg)
                    }
                } else {
                    (t, prec)
                }
            }
            View::Fun(f, a) => {
                let a = self.receiver(a);
                self.ops.call += 1;
                match (f, self.generic) {
                    (Func::Sin, false) => (quote! { #a.sin() }, Prec::Atom),
                    (Func::Cos, false) => (quote! { #a.cos() }, Prec::Atom),
                    (Func::Sin, true) => (quote! { sin(#a) }, Prec::Atom),
                    (Func::Cos, true) => (quote! { cos(#a) }, Prec::Atom),
                }
            }
        }
    }

    /// A term of a sum: its sign and its magnitude's tokens.
    fn term(&mut self, t: ExprId) -> (bool, TokenStream) {
        let shared = self.bound.contains_key(&t)
            || (self.uses.get(&t).copied().unwrap_or(0) > 1 && self.is_compound(t));
        if !shared && matches!(self.ctx.view(t), View::Mul(_) | View::Pow(..) | View::Num(_)) {
            let (neg, body, _) = self.product(t);
            (neg, body)
        } else {
            (false, self.expr(t))
        }
    }

    fn sum(&mut self, terms: Vec<ExprId>) -> TokenStream {
        let mut parts: Vec<(bool, TokenStream)> = terms.iter().map(|&t| self.term(t)).collect();
        // Start from a positive term when there is one: no negation needed.
        if let Some(i) = parts.iter().position(|p| !p.0) {
            parts.swap(0, i);
        }
        let mut out = TokenStream::new();
        for (i, (negative, body)) in parts.into_iter().enumerate() {
            if i == 0 {
                if negative {
                    self.ops.neg += 1;
                    out = quote! { -#body };
                } else {
                    out = body;
                }
            } else {
                self.ops.add += 1;
                out = if negative {
                    quote! { #out - #body }
                } else {
                    quote! { #out + #body }
                };
            }
        }
        out
    }

    /// `|e|` as a product: its sign, tokens and precedence.
    fn product(&mut self, e: ExprId) -> (bool, TokenStream, Prec) {
        if let View::Num(r) = self.ctx.view(e) {
            return (r.is_negative(), self.number(r.to_f64().abs()), Prec::Atom);
        }
        let (c, factors) = self.ctx.split_coeff(e);
        let negative = c.is_negative();
        let c = if negative { c.neg() } else { c.clone() };
        let factors = factors.as_slice().to_vec();
        let mut num: Vec<TokenStream> = Vec::new();
        let mut den: Vec<TokenStream> = Vec::new();
        // A rational coefficient p/q: multiply by p, divide by q.
        let (cn, cd) = (
            Rational::from_big(c.numer(), 1.into()).expect("nonzero"),
            Rational::from_big(c.denom(), 1.into()).expect("nonzero"),
        );
        if !cn.is_one() {
            num.push(self.number(cn.to_f64()));
        }
        if !cd.is_one() {
            den.push(self.number(cd.to_f64()));
        }
        for f in factors {
            let (b, n) = self.ctx.split_pow(f);
            let into_den = n.is_negative();
            let k = if into_den { n.neg() } else { n.clone() };
            let t = match k.to_i64() {
                Some(k) => {
                    let base = if k > 1 && self.is_compound(b) && !self.bound.contains_key(&b) {
                        let (t, _) = self.raw(b);
                        self.bind(b, t)
                    } else {
                        self.operand(b)
                    };
                    vec![base; k as usize]
                }
                None => {
                    assert!(!self.generic, "a generic body has no roots or powers");
                    let base = self.receiver(b);
                    self.ops.call += 1;
                    if k == Rational::new(1, 2).expect("nonzero") {
                        vec![quote! { #base.sqrt() }]
                    } else {
                        let lit = Literal::f64_unsuffixed(k.to_f64());
                        vec![quote! { #base.powf(#lit) }]
                    }
                }
            };
            if into_den {
                den.extend(t);
            } else {
                num.extend(t);
            }
        }
        let mut ops = OperationCount::default();
        let one = self.number(1.0);
        let mut join = |parts: &[TokenStream]| -> TokenStream {
            let mut it = parts.iter();
            let first = it.next().cloned().unwrap_or_else(|| one.clone());
            it.fold(first, |acc, p| {
                ops.mul += 1;
                quote! { #acc * #p }
            })
        };
        let n = join(&num);
        let single = num.len() <= 1;
        let (out, prec) = if den.is_empty() {
            (n, if single { Prec::Atom } else { Prec::Product })
        } else {
            let d = join(&den);
            let d = if den.len() > 1 {
                quote! { (#d) }
            } else {
                d
            };
            ops.div += 1;
            (quote! { #n / #d }, Prec::Product)
        };
        self.ops += ops;
        (negative, out, prec)
    }
}

/// How tightly an emitted fragment binds.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
enum Prec {
    Atom,
    Product,
    Sum,
    Neg,
}

/// The rounding error of an emitted value: a constant multiple of the unit
/// roundoff relative to the value (inputs, numbers and products of them,
/// known when generating), or an absolute bound computed at run time.
#[derive(Clone)]
enum Error {
    /// `k U |v|`.
    Relative(f64),
    /// The tokens of an absolute bound.
    Absolute(TokenStream),
}

/// A value and its rounding error.
type Bounded = (TokenStream, Error);

/// The absolute bound of a value with error `e`.
fn absolute(v: &TokenStream, e: &Error) -> TokenStream {
    match e {
        Error::Relative(k) if *k == 0.0 => quote! { 0.0 },
        Error::Relative(k) => {
            let k = Literal::f64_unsuffixed(*k);
            quote! { #k * UNIT_ROUNDOFF * #v.abs() }
        }
        Error::Absolute(t) => t.clone(),
    }
}

/// Emits a body that computes, besides each output's value, a bound on its
/// absolute rounding error: first-order running error analysis, every
/// input taken with a relative error of one unit roundoff (parameters are
/// often computed themselves), every operation rounding once. Products of
/// inputs and numbers keep their relative bound as a constant known when
/// generating, so only sums and functions cost arithmetic. Each node is
/// bound once, in evaluation order.
pub struct BoundsBody<'a> {
    ctx: &'a Context,
    names: &'a Names,
    bound: FxHashMap<ExprId, Bounded>,
    lets: Vec<TokenStream>,
    fresh: u32,
}

impl<'a> BoundsBody<'a> {
    /// Prepares the value and bound of every definition the outputs need.
    pub fn new(ctx: &'a Context, names: &'a Names, outputs: &[ExprId]) -> BoundsBody<'a> {
        let mut body = BoundsBody {
            ctx,
            names,
            bound: FxHashMap::default(),
            lets: Vec::new(),
            fresh: 0,
        };
        let needed = needed(ctx, names, outputs);
        for (sym, name, value) in &names.definitions {
            if needed.contains(sym) {
                let (v, e) = body.node(*value);
                let vi = format_ident!("{}", name);
                let ei = format_ident!("{}_err", name);
                body.lets.push(quote! { let #vi: f64 = #v; });
                let e = body.keep(e, &ei);
                body.bound.insert(*sym, (quote! { #vi }, e));
            }
        }
        body
    }

    /// The `let` statements.
    pub fn statements(&self) -> &[TokenStream] {
        &self.lets
    }

    /// The absolute error bound of `e`.
    pub fn error(&mut self, e: ExprId) -> TokenStream {
        let (v, err) = self.node(e);
        absolute(&v, &err)
    }

    /// An absolute error bound to the name `ei`; a relative one stays a constant.
    fn keep(&mut self, e: Error, ei: &proc_macro2::Ident) -> Error {
        match e {
            Error::Absolute(t) => {
                self.lets.push(quote! { let #ei: f64 = #t; });
                Error::Absolute(quote! { #ei })
            }
            relative => relative,
        }
    }

    /// Binds a value to a fresh name; its error as [`BoundsBody::keep`] does.
    /// `error` gets the value's name.
    fn bind(&mut self, v: TokenStream, error: impl FnOnce(&TokenStream) -> Error) -> Bounded {
        let vi = format_ident!("b{}", self.fresh);
        let ei = format_ident!("b{}_err", self.fresh);
        self.fresh += 1;
        self.lets.push(quote! { let #vi: f64 = #v; });
        let value = quote! { #vi };
        let e = error(&value);
        let e = self.keep(e, &ei);
        (value, e)
    }

    fn number(&mut self, r: &Rational) -> Bounded {
        let x = r.to_f64();
        let lit = Literal::f64_unsuffixed(x.abs());
        let v = if r.is_negative() {
            quote! { -#lit }
        } else {
            quote! { #lit }
        };
        // Integers of this size are exact in f64.
        let exact = r.is_integer() && x.abs() < 9.0e15;
        self.bind(v, |_| Error::Relative(if exact { 0.0 } else { 1.0 }))
    }

    /// `x y`, rounding once; to first order its error is
    /// `|y| ex + |x| ey + U |x y|`.
    fn product(&mut self, (x, ex): Bounded, (y, ey): Bounded) -> Bounded {
        let v = quote! { #x * #y };
        match (ex, ey) {
            (Error::Relative(a), Error::Relative(b)) => self.bind(v, |_| Error::Relative(a + b + 1.0)),
            (Error::Relative(a), Error::Absolute(t)) => {
                let k = Literal::f64_unsuffixed(a + 1.0);
                self.bind(v, |p| {
                    Error::Absolute(quote! { #x.abs() * #t + #k * UNIT_ROUNDOFF * #p.abs() })
                })
            }
            (Error::Absolute(t), Error::Relative(b)) => {
                let k = Literal::f64_unsuffixed(b + 1.0);
                self.bind(v, |p| {
                    Error::Absolute(quote! { #y.abs() * #t + #k * UNIT_ROUNDOFF * #p.abs() })
                })
            }
            (Error::Absolute(a), Error::Absolute(b)) => self.bind(v, |p| {
                Error::Absolute(quote! { #y.abs() * #a + #x.abs() * #b + UNIT_ROUNDOFF * #p.abs() })
            }),
        }
    }

    fn node(&mut self, e: ExprId) -> Bounded {
        if let Some(t) = self.bound.get(&e) {
            return t.clone();
        }
        let out = match self.ctx.view(e) {
            View::Num(r) => {
                let r = r.clone();
                self.number(&r)
            }
            View::Sym(_) | View::Coord(..) => {
                let t = self
                    .names
                    .atoms
                    .get(&e)
                    .unwrap_or_else(|| panic!("atom {} has no name in generated code", self.ctx.to_text(e)))
                    .clone();
                (t, Error::Relative(1.0))
            }
            View::Add(terms) => {
                let parts: Vec<Bounded> = terms.iter().map(|&t| self.node(t)).collect();
                let n = (parts.len() - 1) as f64;
                let values: Vec<&TokenStream> = parts.iter().map(|p| &p.0).collect();
                let v = quote! { #(#values)+* };
                // sum e_i + (n - 1) U sum |v_i|, the relative errors folded
                // into the same sum of magnitudes.
                let mut scaled = Vec::new();
                let mut absolute_errors = Vec::new();
                for (value, err) in &parts {
                    match err {
                        Error::Relative(k) => {
                            let k = Literal::f64_unsuffixed(k + n);
                            scaled.push(quote! { #k * #value.abs() });
                        }
                        Error::Absolute(t) => {
                            let k = Literal::f64_unsuffixed(n);
                            scaled.push(quote! { #k * #value.abs() });
                            absolute_errors.push(t.clone());
                        }
                    }
                }
                self.bind(v, |_| {
                    Error::Absolute(quote! { #(#absolute_errors +)* UNIT_ROUNDOFF * (#(#scaled)+*) })
                })
            }
            View::Mul(_) => {
                let (c, factors) = self.ctx.split_coeff(e);
                let (c, factors) = (c.clone(), factors.as_slice().to_vec());
                let mut parts = factors.into_iter();
                let first = parts.next().expect("a product has a factor");
                let mut acc = self.node(first);
                if !c.is_one() {
                    let k = self.number(&c);
                    acc = self.product(k, acc);
                }
                for f in parts {
                    let x = self.node(f);
                    acc = self.product(acc, x);
                }
                acc
            }
            View::Pow(b, n) => {
                let n = n.clone();
                let base = self.node(b);
                match n.to_i64() {
                    Some(k) => {
                        let mut acc = base.clone();
                        for _ in 1..k.unsigned_abs() {
                            acc = self.product(acc, base.clone());
                        }
                        if k < 0 {
                            let (y, ey) = acc;
                            let v = quote! { 1.0 / #y };
                            match ey {
                                // The relative error of 1/y is y's plus one rounding.
                                Error::Relative(r) => self.bind(v, |_| Error::Relative(r + 1.0)),
                                // First order, and infinite when y is not
                                // certainly away from zero.
                                Error::Absolute(t) => self.bind(v, |_| {
                                    Error::Absolute(quote! {
                                        if #y.abs() > #t { #t / (#y.abs() * (#y.abs() - #t)) + UNIT_ROUNDOFF / #y.abs() } else { f64::INFINITY }
                                    })
                                }),
                            }
                        } else {
                            acc
                        }
                    }
                    None if n == Rational::new(1, 2).expect("nonzero") => {
                        let (y, ey) = base;
                        let v = quote! { #y.sqrt() };
                        match ey {
                            Error::Relative(r) => self.bind(v, |_| Error::Relative(r / 2.0 + 1.0)),
                            Error::Absolute(t) => self.bind(v, |p| {
                                Error::Absolute(
                                    quote! { #t / (#p + (#y - #t).max(0.0).sqrt()) + UNIT_ROUNDOFF * #p },
                                )
                            }),
                        }
                    }
                    None => {
                        let (y, _) = base;
                        let lit = Literal::f64_unsuffixed(n.to_f64());
                        self.bind(quote! { #y.powf(#lit) }, |_| {
                            Error::Absolute(quote! { f64::INFINITY })
                        })
                    }
                }
            }
            View::Fun(f, a) => {
                let (x, ex) = self.node(a);
                let v = match f {
                    Func::Sin => quote! { #x.sin() },
                    Func::Cos => quote! { #x.cos() },
                };
                // |sin'|, |cos'| <= 1, and the call rounds once.
                let ex = absolute(&x, &ex);
                self.bind(v, |_| Error::Absolute(quote! { #ex + UNIT_ROUNDOFF }))
            }
        };
        self.bound.insert(e, out.clone());
        out
    }
}

/// A value's a priori error data: the tokens of its absolute-value
/// evaluation `m` and the number `n` of roundings on its longest path, so
/// that `|fl(e) - e| <= gamma_n m` with `gamma_n = n U / (1 - n U)`; `None`
/// when no such bound holds (a quotient by, or root of, a sum).
type Magnitude = Option<(TokenStream, f64)>;

/// `a * b * ...` (at least one factor).
fn product_of(factors: &[TokenStream]) -> TokenStream {
    let (first, rest) = factors.split_first().expect("a product has a factor");
    rest.iter().fold(first.clone(), |acc, f| quote! { #acc * #f })
}

/// Emits the a priori rounding-error bound of each output: its
/// absolute-value evaluation (every input and number by its magnitude,
/// every difference a sum) times `gamma_n`, `n` counted when generating.
/// Looser than [`BoundsBody`]'s running bounds and much cheaper: where a
/// value is above it, no running bound can reach it.
pub struct MagnitudeBody<'a> {
    ctx: &'a Context,
    names: &'a Names,
    bound: FxHashMap<ExprId, (Magnitude, bool)>,
    lets: Vec<TokenStream>,
    fresh: u32,
}

impl<'a> MagnitudeBody<'a> {
    /// Prepares the magnitude of every definition the outputs need.
    pub fn new(ctx: &'a Context, names: &'a Names, outputs: &[ExprId]) -> MagnitudeBody<'a> {
        let mut body = MagnitudeBody {
            ctx,
            names,
            bound: FxHashMap::default(),
            lets: Vec::new(),
            fresh: 0,
        };
        let needed = needed(ctx, names, outputs);
        for (sym, name, value) in &names.definitions {
            if needed.contains(sym) {
                let (m, monomial) = body.node(*value);
                let m = m.map(|(t, n)| {
                    let mi = format_ident!("{}_mag", name);
                    body.lets.push(quote! { let #mi: f64 = #t; });
                    (quote! { #mi }, n)
                });
                body.bound.insert(*sym, (m, monomial));
            }
        }
        body
    }

    /// The `let` statements.
    pub fn statements(&self) -> &[TokenStream] {
        &self.lets
    }

    /// The a priori absolute error bound of `e` (twice first order), or
    /// infinity when there is none.
    pub fn error(&mut self, e: ExprId) -> TokenStream {
        match self.node(e).0 {
            Some((m, n)) => {
                let gamma =
                    Literal::f64_unsuffixed(2.0 * n * f64::EPSILON / 2.0 / (1.0 - n * f64::EPSILON / 2.0));
                quote! { #gamma * #m }
            }
            None => quote! { f64::INFINITY },
        }
    }

    fn bind(&mut self, t: TokenStream) -> TokenStream {
        let mi = format_ident!("m{}", self.fresh);
        self.fresh += 1;
        self.lets.push(quote! { let #mi: f64 = #t; });
        quote! { #mi }
    }

    /// The magnitude, and whether the value is a monomial (no sums inside:
    /// its magnitude is its own absolute value).
    fn node(&mut self, e: ExprId) -> (Magnitude, bool) {
        if let Some(t) = self.bound.get(&e) {
            return t.clone();
        }
        let out = match self.ctx.view(e) {
            View::Num(r) => {
                let x = r.to_f64();
                let lit = Literal::f64_unsuffixed(x.abs());
                let exact = r.is_integer() && x.abs() < 9.0e15;
                (Some((quote! { #lit }, if exact { 0.0 } else { 1.0 })), true)
            }
            View::Sym(_) | View::Coord(..) => {
                let t = self
                    .names
                    .atoms
                    .get(&e)
                    .unwrap_or_else(|| panic!("atom {} has no name in generated code", self.ctx.to_text(e)))
                    .clone();
                (Some((quote! { #t.abs() }, 1.0)), true)
            }
            View::Add(terms) => {
                let parts: Option<Vec<(TokenStream, f64)>> = terms.iter().map(|&t| self.node(t).0).collect();
                let m = parts.map(|parts| {
                    let n = parts.iter().map(|p| p.1).fold(0.0, f64::max) + (parts.len() - 1) as f64;
                    let values = parts.iter().map(|p| &p.0);
                    (self.bind(quote! { #(#values)+* }), n)
                });
                (m, false)
            }
            View::Mul(_) => {
                let (c, factors) = self.ctx.split_coeff(e);
                let (c, factors) = (c.clone(), factors.as_slice().to_vec());
                let mut parts = Vec::new();
                let mut monomial = true;
                for f in factors {
                    let (m, mono) = self.node(f);
                    monomial &= mono;
                    parts.push(m);
                }
                let parts: Option<Vec<(TokenStream, f64)>> = parts.into_iter().collect();
                let m = parts.map(|parts| {
                    let mut n = parts.iter().map(|p| p.1).sum::<f64>() + (parts.len() - 1) as f64;
                    let mut values: Vec<TokenStream> = parts.into_iter().map(|p| p.0).collect();
                    if !c.is_one() {
                        let x = c.to_f64();
                        let lit = Literal::f64_unsuffixed(x.abs());
                        n += 1.0
                            + if c.is_integer() && x.abs() < 9.0e15 {
                                0.0
                            } else {
                                1.0
                            };
                        values.push(quote! { #lit });
                    }
                    (self.bind(product_of(&values)), n)
                });
                (m, monomial)
            }
            View::Pow(b, k) => {
                let k = k.clone();
                let (base, monomial) = self.node(b);
                let m = match (base, k.to_i64()) {
                    (Some((t, n)), Some(k)) if k > 0 => {
                        let factors = vec![t; k as usize];
                        let n = k as f64 * n + (k - 1) as f64;
                        Some((self.bind(product_of(&factors)), n))
                    }
                    // A monomial's magnitude is its absolute value, so its
                    // reciprocal keeps the relative bound (one more rounding).
                    (Some((t, n)), Some(k)) if monomial => {
                        let factors = vec![t; k.unsigned_abs() as usize];
                        let n = k.unsigned_abs() as f64 * n + k.unsigned_abs() as f64;
                        let product = product_of(&factors);
                        Some((self.bind(quote! { 1.0 / (#product) }), n))
                    }
                    (Some((t, n)), None) if monomial && k == Rational::new(1, 2).expect("nonzero") => {
                        Some((self.bind(quote! { #t.sqrt() }), n + 1.0))
                    }
                    _ => None,
                };
                (m, monomial)
            }
            View::Fun(_, a) => {
                // |sin|, |cos| <= 1: the argument's error passes through
                // (slope at most one) and the call adds one rounding.
                let m = self
                    .node(a)
                    .0
                    .map(|(t, n)| (self.bind(quote! { 1.0 + #t }), n + 1.0));
                (m, false)
            }
        };
        self.bound.insert(e, out.clone());
        out
    }
}
