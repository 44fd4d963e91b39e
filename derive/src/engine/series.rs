//! Truncated multivariate series.
//!
//! Every atom carries an order: small coordinates and all their derivatives
//! order 1; a *steady* coordinate (forward position, wheel angles) has the
//! coordinate and its rate at order 0 and its accelerations at order 1;
//! everything else (parameters) order 0. A term's order is the sum over its
//! factors of `order(base) * exponent`. A series of order `n` is an expanded
//! sum of terms of order `<= n`; products drop terms past `n` before building
//! them. Non-polynomial functions are expanded about the order-0 part of their
//! argument: `sin`, `cos`, and `(s0 + d)^r` by the binomial series (which
//! covers `sqrt` and `1/(1+x)`).

use super::arena::{Context, CoordId, ExprId, Func, SymbolId, View};
use super::error::EngineError;
use super::rational::Rational;
use rustc_hash::FxHashMap;

/// How the derivatives of a coordinate are ordered.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Scale {
    /// The coordinate and all its derivatives are small (order 1).
    Small,
    /// The coordinate and its rate are order 0; accelerations are order 1.
    Steady,
    /// Everything is order 0.
    Large,
}

/// The order assignment of a series computation.
#[derive(Clone, Default, Debug)]
pub struct Orders {
    coords: FxHashMap<CoordId, Scale>,
    symbols: FxHashMap<SymbolId, u32>,
}

impl Orders {
    /// No small quantities yet.
    pub fn new() -> Orders {
        Orders::default()
    }

    /// Sets how coordinate `c` and its derivatives are ordered.
    pub fn coordinate(&mut self, c: CoordId, scale: Scale) -> &mut Self {
        self.coords.insert(c, scale);
        self
    }

    /// Gives parameter `s` an order (parameters default to 0).
    pub fn symbol(&mut self, s: SymbolId, order: u32) -> &mut Self {
        self.symbols.insert(s, order);
        self
    }

    /// The order of an atom.
    pub fn atom_order(&self, ctx: &Context, atom: ExprId) -> u32 {
        match ctx.view(atom) {
            View::Coord(c, k) => match self.coords.get(&c).copied().unwrap_or(Scale::Large) {
                Scale::Small => 1,
                Scale::Steady => u32::from(k >= 2),
                Scale::Large => 0,
            },
            View::Sym(s) => self.symbols.get(&s).copied().unwrap_or(0),
            _ => 0,
        }
    }
}

/// A series computation: the orders plus memo tables.
pub struct Series {
    orders: Orders,
    base_orders: FxHashMap<ExprId, u32>,
    memo: FxHashMap<(ExprId, u32), ExprId>,
}

impl Series {
    /// A computation with the given orders.
    pub fn new(orders: Orders) -> Series {
        Series {
            orders,
            base_orders: FxHashMap::default(),
            memo: FxHashMap::default(),
        }
    }

    /// The order assignment.
    pub fn orders(&self) -> &Orders {
        &self.orders
    }

    /// The order of any sub-expression used as a factor base: atoms by their
    /// order, compound expressions by the lowest order of any atom in them
    /// (0 means "a constant of the expansion").
    fn base_order(&mut self, ctx: &Context, b: ExprId) -> u32 {
        if let Some(&o) = self.base_orders.get(&b) {
            return o;
        }
        let o = match ctx.view(b) {
            View::Sym(_) | View::Coord(..) => self.orders.atom_order(ctx, b),
            View::Num(_) => 0,
            _ => {
                let atoms = ctx.atoms(b);
                atoms
                    .iter()
                    .map(|&a| self.orders.atom_order(ctx, a))
                    .filter(|&o| o > 0)
                    .min()
                    .unwrap_or(0)
            }
        };
        self.base_orders.insert(b, o);
        o
    }

    /// The order of one term of an expanded series. Errors if a small
    /// quantity sits inside a function, a sum raised to a power, or under a
    /// non-natural power (the input was not expanded as a series).
    pub fn term_order(&mut self, ctx: &Context, t: ExprId) -> Result<u32, EngineError> {
        let (_, factors) = ctx.split_coeff(t);
        let mut total = 0u32;
        for &f in factors.as_slice() {
            let (b, n) = ctx.split_pow(f);
            let o = self.base_order(ctx, b);
            if o == 0 {
                continue;
            }
            let atomic = matches!(ctx.view(b), View::Sym(_) | View::Coord(..));
            match n.to_i64() {
                Some(k) if k > 0 && atomic => total += o * k as u32,
                _ => {
                    return Err(EngineError::NoExpansion(format!(
                        "factor {} is not a polynomial in the small quantities",
                        ctx.to_text(f)
                    )))
                }
            }
        }
        Ok(total)
    }

    /// Keeps the terms of the expanded `e` with order `<= n`.
    pub fn truncate(&mut self, ctx: &mut Context, e: ExprId, n: u32) -> Result<ExprId, EngineError> {
        let e = ctx.expand(e);
        let mut keep = Vec::new();
        for t in ctx.terms(e) {
            if self.term_order(ctx, t)? <= n {
                keep.push(t);
            }
        }
        Ok(ctx.add(&keep))
    }

    /// The terms of the expanded `e` of order exactly `k`.
    pub fn part(&mut self, ctx: &mut Context, e: ExprId, k: u32) -> Result<ExprId, EngineError> {
        let e = ctx.expand(e);
        let mut keep = Vec::new();
        for t in ctx.terms(e) {
            if self.term_order(ctx, t)? == k {
                keep.push(t);
            }
        }
        Ok(ctx.add(&keep))
    }

    /// The product of two series (expanded first if they are not), truncated at order `n`.
    pub fn mul(&mut self, ctx: &mut Context, a: ExprId, b: ExprId, n: u32) -> Result<ExprId, EngineError> {
        let ta = self.ordered_terms(ctx, a)?;
        let tb = self.ordered_terms(ctx, b)?;
        let mut out = Vec::with_capacity(ta.len() * tb.len());
        for &(x, ox) in &ta {
            for &(y, oy) in &tb {
                if ox + oy <= n {
                    out.push(ctx.mul2(x, y));
                }
            }
        }
        Ok(ctx.add(&out))
    }

    fn ordered_terms(&mut self, ctx: &mut Context, e: ExprId) -> Result<Vec<(ExprId, u32)>, EngineError> {
        let e = ctx.expand(e);
        let terms = ctx.terms(e);
        let mut out = Vec::with_capacity(terms.len());
        for t in terms {
            let o = self.term_order(ctx, t)?;
            out.push((t, o));
        }
        Ok(out)
    }

    /// `s^k` truncated at order `n`.
    pub fn powi(&mut self, ctx: &mut Context, s: ExprId, k: u32, n: u32) -> Result<ExprId, EngineError> {
        let mut result = ctx.one();
        let mut base = s;
        let mut e = k;
        while e > 0 {
            if e & 1 == 1 {
                result = self.mul(ctx, result, base, n)?;
            }
            e >>= 1;
            if e > 0 {
                base = self.mul(ctx, base, base, n)?;
            }
        }
        Ok(result)
    }

    /// The series of an arbitrary expression to order `n`.
    pub fn expand(&mut self, ctx: &mut Context, e: ExprId, n: u32) -> Result<ExprId, EngineError> {
        if let Some(&r) = self.memo.get(&(e, n)) {
            return Ok(r);
        }
        let r = match ctx.view(e) {
            View::Num(_) => e,
            View::Sym(_) | View::Coord(..) => {
                if self.orders.atom_order(ctx, e) <= n {
                    e
                } else {
                    ctx.zero()
                }
            }
            View::Add(ch) => {
                let ch = ch.to_vec();
                let mut parts = Vec::with_capacity(ch.len());
                for c in ch {
                    parts.push(self.expand(ctx, c, n)?);
                }
                ctx.add(&parts)
            }
            View::Mul(ch) => {
                let ch = ch.to_vec();
                let mut acc = ctx.one();
                for c in ch {
                    let s = self.expand(ctx, c, n)?;
                    acc = self.mul(ctx, acc, s, n)?;
                    if ctx.is_zero(acc) {
                        break;
                    }
                }
                acc
            }
            View::Pow(b, r) => {
                let r = r.clone();
                let s = self.expand(ctx, b, n)?;
                match r.to_i64() {
                    Some(k) if k > 0 => self.powi(ctx, s, k as u32, n)?,
                    _ => self.binomial(ctx, s, &r, n)?,
                }
            }
            View::Fun(f, a) => {
                let s = self.expand(ctx, a, n)?;
                self.elementary(ctx, f, s, n)?
            }
        };
        self.memo.insert((e, n), r);
        Ok(r)
    }

    /// Splits an expanded series into its order-0 part and the rest.
    fn split0(&mut self, ctx: &mut Context, s: ExprId) -> Result<(ExprId, ExprId), EngineError> {
        let mut s0 = Vec::new();
        let mut rest = Vec::new();
        for t in ctx.terms(s) {
            if self.term_order(ctx, t)? == 0 {
                s0.push(t);
            } else {
                rest.push(t);
            }
        }
        Ok((ctx.add(&s0), ctx.add(&rest)))
    }

    /// `(s0 + d)^r = s0^r * sum_k binom(r, k) (d/s0)^k`.
    fn binomial(
        &mut self,
        ctx: &mut Context,
        s: ExprId,
        r: &Rational,
        n: u32,
    ) -> Result<ExprId, EngineError> {
        let (s0, d) = self.split0(ctx, s)?;
        if ctx.is_zero(d) {
            let p = ctx.pow(s0, r.clone())?;
            return Ok(ctx.expand(p));
        }
        if ctx.is_zero(s0) {
            return Err(EngineError::NoExpansion(format!(
                "({})^({r}) has no series about 0",
                ctx.to_text(s)
            )));
        }
        let inv0 = ctx.pow(s0, Rational::integer(-1))?;
        let inv0 = ctx.expand(inv0);
        let u = ctx.expand_product(d, inv0);
        let mut sum = vec![ctx.one()];
        let mut coeff = Rational::ONE;
        let mut upow = ctx.one();
        for k in 1..=n {
            coeff = coeff
                .mul(&r.sub(&Rational::integer(k as i64 - 1)))
                .div(&Rational::integer(k as i64))
                .expect("k > 0");
            upow = self.mul(ctx, upow, u, n)?;
            if ctx.is_zero(upow) {
                break;
            }
            sum.push(ctx.scale(upow, &coeff));
        }
        let series = ctx.add(&sum);
        let lead = ctx.pow(s0, r.clone())?;
        let lead = ctx.expand(lead);
        Ok(ctx.expand_product(lead, series))
    }

    /// `sin`/`cos` of `s0 + d` by the addition formula and the power series of `d`.
    fn elementary(&mut self, ctx: &mut Context, f: Func, s: ExprId, n: u32) -> Result<ExprId, EngineError> {
        let (s0, d) = self.split0(ctx, s)?;
        if ctx.is_zero(d) {
            return Ok(ctx.fun(f, s0));
        }
        // sin(d) and cos(d) as truncated power series.
        let mut sin_d = Vec::new();
        let mut cos_d = vec![ctx.one()];
        let mut dpow = ctx.one();
        let mut fact = Rational::ONE;
        for k in 1..=n {
            dpow = self.mul(ctx, dpow, d, n)?;
            if ctx.is_zero(dpow) {
                break;
            }
            fact = fact.mul(&Rational::integer(k as i64));
            let sign = if (k / 2) % 2 == 0 { 1 } else { -1 };
            let c = Rational::integer(sign).div(&fact).expect("factorial is nonzero");
            let term = ctx.scale(dpow, &c);
            if k % 2 == 1 {
                sin_d.push(term);
            } else {
                cos_d.push(term);
            }
        }
        let sin_d = ctx.add(&sin_d);
        let cos_d = ctx.add(&cos_d);
        let (sin0, cos0) = (ctx.sin(s0), ctx.cos(s0));
        let (a, b) = match f {
            Func::Sin => (ctx.expand_product(sin0, cos_d), ctx.expand_product(cos0, sin_d)),
            Func::Cos => {
                let x = ctx.expand_product(cos0, cos_d);
                let y = ctx.expand_product(sin0, sin_d);
                (x, ctx.neg(y))
            }
        };
        Ok(ctx.add(&[a, b]))
    }

    /// Solves `f(x, y) = 0` for the small quantity `y` as a series in the other
    /// small quantities, to order `n`, given `f(0, 0) = 0` and an order-0
    /// `df/dy` that is not zero. Each pass fixes one more order:
    /// `y <- y - [f(x, y)]_k / f_y(0)`.
    pub fn solve_implicit(
        &mut self,
        ctx: &mut Context,
        f: ExprId,
        y: ExprId,
        n: u32,
    ) -> Result<ExprId, EngineError> {
        if self.orders.atom_order(ctx, y) != 1 {
            return Err(EngineError::ImplicitSolve(format!(
                "{} must be a small quantity of order 1",
                ctx.to_text(y)
            )));
        }
        let fs = self.expand(ctx, f, n)?;
        let dfdy = ctx.diff(fs, y);
        let (fy0, _) = self.split0(ctx, dfdy)?;
        let fy0 = ctx.simplify(fy0);
        if ctx.is_zero(fy0) {
            return Err(EngineError::ImplicitSolve(format!(
                "d/d{} of the equation vanishes at the expansion point",
                ctx.to_text(y)
            )));
        }
        let inv = ctx.pow(fy0, Rational::integer(-1))?;
        let inv = ctx.expand(inv);
        let mut sol = ctx.zero();
        for k in 0..=n {
            let r = ctx.subs1(fs, y, sol)?;
            let r = self.truncate(ctx, r, k)?;
            let r = ctx.simplify(r);
            // Everything below order k must already vanish.
            for j in 0..k {
                let pj = self.part(ctx, r, j)?;
                if !ctx.is_zero(pj) {
                    return Err(EngineError::ImplicitSolve(format!(
                        "residual of order {j} does not vanish: {}",
                        ctx.to_text(pj)
                    )));
                }
            }
            let rk = self.part(ctx, r, k)?;
            if k == 0 {
                if !ctx.is_zero(rk) {
                    return Err(EngineError::ImplicitSolve(format!(
                        "the equation does not hold at the expansion point: {}",
                        ctx.to_text(rk)
                    )));
                }
                continue;
            }
            let step = ctx.expand_product(rk, inv);
            sol = ctx.sub(sol, step);
            sol = ctx.simplify(sol);
        }
        Ok(sol)
    }
}
