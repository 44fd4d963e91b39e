//! Rewriting operations: expansion, differentiation (partial and total time
//! derivative), substitution, numeric evaluation and coefficient collection.
//! Every operation returns a canonical expression with the same value as its
//! input (property-tested in `tests/engine_props.rs`).

use super::arena::{Context, ExprId, Func, View};
use super::error::EngineError;
use super::rational::Rational;
use rustc_hash::FxHashMap;
use std::collections::BTreeMap;

/// Memo tables that live with the arena (results depend only on the ids).
#[derive(Default)]
pub(crate) struct Caches {
    pub(crate) expand: FxHashMap<ExprId, ExprId>,
    pub(crate) trig: FxHashMap<ExprId, ExprId>,
    pub(crate) dt: FxHashMap<ExprId, ExprId>,
    pub(crate) primitive: FxHashMap<ExprId, (Rational, ExprId)>,
}

/// A monomial key of [`Context::collect`]: the exponent of each chosen variable.
pub type Monomial = Vec<u32>;

impl Context {
    /// Fully expanded form: products and positive integer powers of sums are
    /// multiplied out; arguments of functions and bases of other powers are
    /// expanded recursively.
    pub fn expand(&mut self, e: ExprId) -> ExprId {
        if let Some(&r) = self.caches.expand.get(&e) {
            return r;
        }
        let r = match self.view(e) {
            View::Num(_) | View::Sym(_) | View::Coord(..) => e,
            View::Add(ch) => {
                let ch = ch.to_vec();
                let parts: Vec<ExprId> = ch.into_iter().map(|c| self.expand(c)).collect();
                self.add(&parts)
            }
            View::Mul(ch) => {
                let ch = ch.to_vec();
                let mut acc = self.one();
                for c in ch {
                    let x = self.expand(c);
                    acc = self.expand_product(acc, x);
                }
                acc
            }
            View::Pow(b, exp) => {
                let exp = exp.clone();
                let b = self.expand(b);
                match exp.to_i64() {
                    Some(k) if k > 1 && matches!(self.view(b), View::Add(_)) => {
                        self.expand_power(b, k as u64)
                    }
                    _ => {
                        let p = self.pow(b, exp).expect("re-building an existing power");
                        // The rebuilt power may be a product of powers (distribution).
                        if p != e && matches!(self.view(p), View::Mul(_) | View::Add(_)) {
                            self.expand(p)
                        } else {
                            p
                        }
                    }
                }
            }
            View::Fun(f, a) => {
                let a = self.expand(a);
                self.fun(f, a)
            }
        };
        self.caches.expand.insert(e, r);
        r
    }

    /// Product of two expanded expressions, expanded.
    pub fn expand_product(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let ta = self.terms(a);
        let tb = self.terms(b);
        if ta.len() == 1 && tb.len() == 1 {
            return self.mul2(a, b);
        }
        let mut out = Vec::with_capacity(ta.len() * tb.len());
        for &x in &ta {
            for &y in &tb {
                out.push(self.mul2(x, y));
            }
        }
        self.add(&out)
    }

    fn expand_power(&mut self, b: ExprId, k: u64) -> ExprId {
        // Binary powering keeps intermediate sums collected.
        let mut result = self.one();
        let mut base = b;
        let mut e = k;
        while e > 0 {
            if e & 1 == 1 {
                result = self.expand_product(result, base);
            }
            e >>= 1;
            if e > 0 {
                base = self.expand_product(base, base);
            }
        }
        result
    }

    /// The terms of a sum (a non-sum is its own single term).
    pub fn terms(&self, e: ExprId) -> Vec<ExprId> {
        match self.view(e) {
            View::Add(ch) => ch.to_vec(),
            _ if self.is_zero(e) => Vec::new(),
            _ => vec![e],
        }
    }

    /// Partial derivative of `e` by the atom `x` (a parameter or a coordinate
    /// derivative; all other atoms are independent of it).
    pub fn diff(&mut self, e: ExprId, x: ExprId) -> ExprId {
        let mut memo = FxHashMap::default();
        self.diff_memo(e, x, &mut memo)
    }

    fn diff_memo(&mut self, e: ExprId, x: ExprId, memo: &mut FxHashMap<ExprId, ExprId>) -> ExprId {
        if e == x {
            return self.one();
        }
        if let Some(&r) = memo.get(&e) {
            return r;
        }
        let r = match self.view(e) {
            View::Num(_) | View::Sym(_) | View::Coord(..) => self.zero(),
            View::Add(ch) => {
                let ch = ch.to_vec();
                let parts: Vec<ExprId> = ch.iter().map(|&c| self.diff_memo(c, x, memo)).collect();
                self.add(&parts)
            }
            View::Mul(ch) => {
                let ch = ch.to_vec();
                let mut parts = Vec::new();
                for i in 0..ch.len() {
                    let d = self.diff_memo(ch[i], x, memo);
                    if self.is_zero(d) {
                        continue;
                    }
                    let mut f = ch.clone();
                    f[i] = d;
                    parts.push(self.mul(&f));
                }
                self.add(&parts)
            }
            View::Pow(b, n) => {
                let n = n.clone();
                let db = self.diff_memo(b, x, memo);
                if self.is_zero(db) {
                    self.zero()
                } else {
                    let lower = self
                        .pow(b, n.sub(&Rational::ONE))
                        .expect("b is nonzero where b^n exists");
                    let c = self.num(n);
                    self.mul(&[c, lower, db])
                }
            }
            View::Fun(f, a) => {
                let da = self.diff_memo(a, x, memo);
                if self.is_zero(da) {
                    self.zero()
                } else {
                    match f {
                        Func::Sin => {
                            let c = self.cos(a);
                            self.mul2(c, da)
                        }
                        Func::Cos => {
                            let s = self.sin(a);
                            let m = self.mul2(s, da);
                            self.neg(m)
                        }
                    }
                }
            }
        };
        memo.insert(e, r);
        r
    }

    /// Total time derivative: parameters are constant, `d/dt q^(k) = q^(k+1)`,
    /// and the chain rule runs through every coordinate derivative present.
    pub fn dt(&mut self, e: ExprId) -> ExprId {
        if let Some(&r) = self.caches.dt.get(&e) {
            return r;
        }
        let r = match self.view(e) {
            View::Num(_) | View::Sym(_) => self.zero(),
            View::Coord(c, k) => self.coord(c, k + 1),
            View::Add(ch) => {
                let ch = ch.to_vec();
                let parts: Vec<ExprId> = ch.iter().map(|&c| self.dt(c)).collect();
                self.add(&parts)
            }
            View::Mul(ch) => {
                let ch = ch.to_vec();
                let mut parts = Vec::new();
                for i in 0..ch.len() {
                    let d = self.dt(ch[i]);
                    if self.is_zero(d) {
                        continue;
                    }
                    let mut f = ch.clone();
                    f[i] = d;
                    parts.push(self.mul(&f));
                }
                self.add(&parts)
            }
            View::Pow(b, n) => {
                let n = n.clone();
                let db = self.dt(b);
                if self.is_zero(db) {
                    self.zero()
                } else {
                    let lower = self
                        .pow(b, n.sub(&Rational::ONE))
                        .expect("b is nonzero where b^n exists");
                    let c = self.num(n);
                    self.mul(&[c, lower, db])
                }
            }
            View::Fun(f, a) => {
                let da = self.dt(a);
                if self.is_zero(da) {
                    self.zero()
                } else {
                    match f {
                        Func::Sin => {
                            let c = self.cos(a);
                            self.mul2(c, da)
                        }
                        Func::Cos => {
                            let s = self.sin(a);
                            let m = self.mul2(s, da);
                            self.neg(m)
                        }
                    }
                }
            }
        };
        self.caches.dt.insert(e, r);
        r
    }

    /// Replaces atoms by expressions, simultaneously (keys must be atoms).
    pub fn subs(&mut self, e: ExprId, map: &FxHashMap<ExprId, ExprId>) -> Result<ExprId, EngineError> {
        let mut memo = FxHashMap::default();
        self.subs_memo(e, map, &mut memo)
    }

    fn subs_memo(
        &mut self,
        e: ExprId,
        map: &FxHashMap<ExprId, ExprId>,
        memo: &mut FxHashMap<ExprId, ExprId>,
    ) -> Result<ExprId, EngineError> {
        if let Some(&r) = map.get(&e) {
            return Ok(r);
        }
        if let Some(&r) = memo.get(&e) {
            return Ok(r);
        }
        let r = match self.view(e) {
            View::Num(_) | View::Sym(_) | View::Coord(..) => e,
            View::Add(ch) => {
                let ch = ch.to_vec();
                let mut parts = Vec::with_capacity(ch.len());
                for c in ch {
                    parts.push(self.subs_memo(c, map, memo)?);
                }
                self.add(&parts)
            }
            View::Mul(ch) => {
                let ch = ch.to_vec();
                let mut parts = Vec::with_capacity(ch.len());
                for c in ch {
                    parts.push(self.subs_memo(c, map, memo)?);
                }
                self.mul(&parts)
            }
            View::Pow(b, n) => {
                let n = n.clone();
                let b = self.subs_memo(b, map, memo)?;
                self.pow(b, n)?
            }
            View::Fun(f, a) => {
                let a = self.subs_memo(a, map, memo)?;
                self.fun(f, a)
            }
        };
        memo.insert(e, r);
        Ok(r)
    }

    /// Substitutes one atom.
    pub fn subs1(&mut self, e: ExprId, atom: ExprId, value: ExprId) -> Result<ExprId, EngineError> {
        let mut map = FxHashMap::default();
        map.insert(atom, value);
        self.subs(e, &map)
    }

    /// Numeric value with atoms valued by `value_of` (`None` leaves the
    /// atom unvalued, which makes the result NaN).
    pub fn eval(&self, e: ExprId, value_of: &dyn Fn(ExprId) -> Option<f64>) -> f64 {
        let mut memo = FxHashMap::default();
        self.eval_memo(e, value_of, &mut memo)
    }

    fn eval_memo(
        &self,
        e: ExprId,
        value_of: &dyn Fn(ExprId) -> Option<f64>,
        memo: &mut FxHashMap<ExprId, f64>,
    ) -> f64 {
        if let Some(&v) = memo.get(&e) {
            return v;
        }
        let v = match self.view(e) {
            View::Num(r) => r.to_f64(),
            View::Sym(_) | View::Coord(..) => value_of(e).unwrap_or(f64::NAN),
            View::Add(ch) => ch.iter().map(|&c| self.eval_memo(c, value_of, memo)).sum(),
            View::Mul(ch) => ch.iter().map(|&c| self.eval_memo(c, value_of, memo)).product(),
            View::Pow(b, n) => {
                let b = self.eval_memo(b, value_of, memo);
                match n.to_i64() {
                    Some(k) if k.unsigned_abs() < i32::MAX as u64 => b.powi(k as i32),
                    _ if *n == Rational::new(1, 2).expect("nonzero") => b.sqrt(),
                    _ => b.powf(n.to_f64()),
                }
            }
            View::Fun(Func::Sin, a) => self.eval_memo(a, value_of, memo).sin(),
            View::Fun(Func::Cos, a) => self.eval_memo(a, value_of, memo).cos(),
        };
        memo.insert(e, v);
        v
    }

    /// Evaluates with atoms looked up by name.
    pub fn eval_named(&self, e: ExprId, values: &dyn Fn(&str, u32) -> Option<f64>) -> f64 {
        self.eval(e, &|atom| match self.view(atom) {
            View::Sym(s) => values(self.symbol_name(s), 0),
            View::Coord(c, k) => values(self.coord_name(c), k),
            _ => None,
        })
    }

    /// Groups the expanded form of `e` by the powers of `vars`: each entry is
    /// a monomial (exponent per variable) and its coefficient, which is free
    /// of `vars` (as polynomial factors). Deterministic order.
    pub fn collect(&mut self, e: ExprId, vars: &[ExprId]) -> BTreeMap<Monomial, ExprId> {
        let ex = self.expand(e);
        let mut groups: BTreeMap<Monomial, Vec<ExprId>> = BTreeMap::new();
        for t in self.terms(ex) {
            let (c, factors) = self.split_coeff(t);
            let c = c.clone();
            let factors = factors.as_slice().to_vec();
            let mut key = vec![0u32; vars.len()];
            let mut rest = Vec::with_capacity(factors.len() + 1);
            rest.push(self.num(c));
            for f in factors {
                let (b, n) = self.split_pow(f);
                match (vars.iter().position(|&v| v == b), n.to_i64()) {
                    (Some(i), Some(k)) if k > 0 => key[i] += k as u32,
                    _ => rest.push(f),
                }
            }
            let coeff = self.mul(&rest);
            groups.entry(key).or_default().push(coeff);
        }
        let mut out = BTreeMap::new();
        for (k, v) in groups {
            let s = self.add(&v);
            if !self.is_zero(s) {
                out.insert(k, s);
            }
        }
        out
    }

    /// The coefficient of the monomial `vars^powers` in the expanded `e`.
    pub fn coefficient(&mut self, e: ExprId, vars: &[ExprId], powers: &[u32]) -> ExprId {
        let groups = self.collect(e, vars);
        groups.get(powers).copied().unwrap_or(self.zero())
    }

    /// Whether atom `x` occurs anywhere in `e`.
    pub fn contains(&self, e: ExprId, x: ExprId) -> bool {
        let mut seen = rustc_hash::FxHashSet::default();
        self.contains_memo(e, x, &mut seen)
    }

    fn contains_memo(&self, e: ExprId, x: ExprId, seen: &mut rustc_hash::FxHashSet<ExprId>) -> bool {
        if e == x {
            return true;
        }
        if !seen.insert(e) {
            return false;
        }
        self.children(e)
            .into_iter()
            .any(|c| self.contains_memo(c, x, seen))
    }

    /// All parameter and coordinate atoms in `e`, in canonical order.
    pub fn atoms(&self, e: ExprId) -> Vec<ExprId> {
        let mut seen = rustc_hash::FxHashSet::default();
        let mut out = Vec::new();
        let mut stack = vec![e];
        while let Some(x) = stack.pop() {
            if !seen.insert(x) {
                continue;
            }
            match self.view(x) {
                View::Sym(_) | View::Coord(..) => out.push(x),
                _ => stack.extend(self.children(x)),
            }
        }
        out.sort_by(|a, b| self.cmp(*a, *b));
        out
    }

    /// Number of distinct nodes reachable from `roots` (the DAG size).
    pub fn dag_size(&self, roots: &[ExprId]) -> usize {
        let mut seen = rustc_hash::FxHashSet::default();
        let mut stack = roots.to_vec();
        while let Some(x) = stack.pop() {
            if seen.insert(x) {
                stack.extend(self.children(x));
            }
        }
        seen.len()
    }
}
