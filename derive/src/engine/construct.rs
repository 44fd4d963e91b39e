//! Canonical constructors: every expression is built through these, so the
//! invariants listed in [`super::arena`] hold for every id in a context.

use super::arena::{Context, ExprId, Factors, Func, View};
use super::error::EngineError;
use super::rational::Rational;

/// Exact numeric powers are evaluated only while the result stays below
/// this many bits; beyond, `pow` reports [`EngineError::TooLarge`].
pub const MAX_NUMBER_BITS: u64 = 1 << 16;

/// `r^k` exactly, refusing results over [`MAX_NUMBER_BITS`].
fn checked_powi(r: &Rational, k: i64) -> Result<Rational, EngineError> {
    let bits = r.numer().bits().max(r.denom().bits());
    if bits.saturating_mul(k.unsigned_abs()) > MAX_NUMBER_BITS {
        return Err(EngineError::TooLarge(format!("({r})^{k}")));
    }
    r.powi(k).ok_or(EngineError::DivisionByZero)
}

impl Context {
    /// The canonical sum of `terms`.
    pub fn add(&mut self, terms: &[ExprId]) -> ExprId {
        let mut acc: Vec<(ExprId, Rational)> = Vec::with_capacity(terms.len());
        let mut constant = Rational::ZERO;
        for &t in terms {
            self.collect_term(t, &mut acc, &mut constant);
        }
        self.finish_sum(acc, constant)
    }

    /// `a + b`.
    pub fn add2(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.add(&[a, b])
    }

    /// `a - b`.
    pub fn sub(&mut self, a: ExprId, b: ExprId) -> ExprId {
        let nb = self.neg(b);
        self.add(&[a, nb])
    }

    /// `-a`.
    pub fn neg(&mut self, a: ExprId) -> ExprId {
        self.scale(a, &Rational::integer(-1))
    }

    /// `r * a`, distributing over a sum.
    pub fn scale(&mut self, a: ExprId, r: &Rational) -> ExprId {
        let c = self.num(r.clone());
        self.mul(&[c, a])
    }

    fn collect_term(&mut self, t: ExprId, acc: &mut Vec<(ExprId, Rational)>, constant: &mut Rational) {
        match self.view(t) {
            View::Num(r) => *constant = constant.add(r),
            View::Add(ch) => {
                for i in 0..ch.len() {
                    let c = match self.view(t) {
                        View::Add(ch) => ch[i],
                        _ => unreachable!(),
                    };
                    self.collect_term(c, acc, constant);
                }
            }
            _ => {
                let (coeff, rest) = self.split_coeff(t);
                let coeff = coeff.clone();
                let rest = match rest {
                    Factors::One(e) => e,
                    Factors::Slice(s) if s.len() == 1 => s[0],
                    Factors::Slice(s) => {
                        if coeff.is_one() {
                            t
                        } else {
                            let s = s.to_vec();
                            self.mul_node(&s)
                        }
                    }
                };
                acc.push((rest, coeff));
            }
        }
    }

    fn finish_sum(&mut self, mut acc: Vec<(ExprId, Rational)>, constant: Rational) -> ExprId {
        if acc.len() > 1 {
            acc.sort_by(|a, b| self.cmp(a.0, b.0));
        }
        let mut out: Vec<ExprId> = Vec::with_capacity(acc.len() + 1);
        if !constant.is_zero() {
            out.push(self.num(constant));
        }
        let mut i = 0;
        while i < acc.len() {
            let rest = acc[i].0;
            let mut c = acc[i].1.clone();
            let mut j = i + 1;
            while j < acc.len() && acc[j].0 == rest {
                c = c.add(&acc[j].1);
                j += 1;
            }
            if !c.is_zero() {
                let term = self.with_coeff(rest, &c);
                out.push(term);
            }
            i = j;
        }
        match out.len() {
            0 => self.zero(),
            1 => out[0],
            _ => self.add_node(&out),
        }
    }

    /// `c * rest` for a coefficient-free `rest` (no distribution).
    fn with_coeff(&mut self, rest: ExprId, c: &Rational) -> ExprId {
        let factors = match self.view(rest) {
            View::Mul(ch) => ch.to_vec(),
            _ => vec![rest],
        };
        self.term_from(c, &factors)
    }

    /// Every term of a sum multiplied by `r` (term order is unchanged).
    fn scaled_terms(&mut self, terms: &[ExprId], r: &Rational) -> Vec<ExprId> {
        terms
            .iter()
            .map(|&t| {
                let (c, rest) = self.split_coeff(t);
                let c = c.mul(r);
                let rest = rest.as_slice().to_vec();
                self.term_from(&c, &rest)
            })
            .collect()
    }

    /// The canonical product of `factors`.
    pub fn mul(&mut self, factors: &[ExprId]) -> ExprId {
        let mut coeff = Rational::ONE;
        let mut pairs: Vec<(ExprId, Rational)> = Vec::with_capacity(factors.len() + 2);
        for &f in factors {
            self.collect_factor(f, &mut coeff, &mut pairs);
        }
        loop {
            if coeff.is_zero() {
                return self.zero();
            }
            if pairs.len() > 1 {
                pairs.sort_by(|a, b| self.cmp_base(a.0, b.0));
            }
            // Merge equal bases. A merged factor whose power simplifies further
            // (a number, an integer power of a product or of a power) is rebuilt
            // through `pow` and flattened again; everything else is final.
            let mut kept: Vec<(ExprId, Rational)> = Vec::with_capacity(pairs.len());
            let mut redo: Vec<ExprId> = Vec::new();
            let mut i = 0;
            while i < pairs.len() {
                let base = pairs[i].0;
                let mut e = pairs[i].1.clone();
                let mut j = i + 1;
                while j < pairs.len() && pairs[j].0 == base {
                    e = e.add(&pairs[j].1);
                    j += 1;
                }
                i = j;
                if e.is_zero() {
                    continue;
                }
                if let View::Num(_) = self.view(base) {
                    // A power of a number: absorb it when it is rational,
                    // re-flatten it when `pow` splits off an integer part.
                    if let Ok(p) = self.pow(base, e.clone()) {
                        match self.view(p) {
                            View::Num(v) => {
                                coeff = coeff.mul(v);
                                continue;
                            }
                            View::Pow(b2, e2) if b2 == base && *e2 == e => {}
                            _ => {
                                redo.push(p);
                                continue;
                            }
                        }
                    }
                    kept.push((base, e));
                    continue;
                }
                // A sum whose merged exponent is an integer (sqrt(s)*sqrt(s))
                // enters like any integer power of a sum: as its primitive
                // part, its content going to the coefficient.
                if let (View::Add(_), Some(k)) = (self.view(base), e.to_i64()) {
                    let (content, primitive) = self.primitive(base);
                    if !content.is_one() {
                        if let Ok(c) = checked_powi(&content, k) {
                            coeff = coeff.mul(&c);
                            let p = if k == 1 {
                                primitive
                            } else {
                                self.pow_node(primitive, e.clone())
                            };
                            redo.push(p);
                            continue;
                        }
                    }
                }
                let suspect = matches!(self.view(base), View::Mul(_) | View::Pow(..));
                if suspect {
                    if let Ok(p) = self.pow(base, e.clone()) {
                        let unchanged = match self.view(p) {
                            View::Pow(b2, e2) => b2 == base && *e2 == e,
                            _ => p == base && e.is_one(),
                        };
                        if !unchanged {
                            redo.push(p);
                            continue;
                        }
                    }
                }
                kept.push((base, e));
            }
            pairs = kept;
            if redo.is_empty() {
                break;
            }
            for p in redo {
                self.collect_factor(p, &mut coeff, &mut pairs);
            }
        }
        if coeff.is_zero() {
            return self.zero();
        }
        let mut nodes: Vec<ExprId> = Vec::with_capacity(pairs.len() + 1);
        for (b, e) in &pairs {
            let f = if e.is_one() {
                *b
            } else {
                self.pow_node(*b, e.clone())
            };
            nodes.push(f);
        }
        if nodes.is_empty() {
            return self.num(coeff);
        }
        if nodes.len() == 1 && coeff.is_one() {
            return nodes[0];
        }
        if nodes.len() == 1 && matches!(self.view(nodes[0]), View::Add(_)) {
            // Distribute a number over a sum.
            let terms: Vec<ExprId> = match self.view(nodes[0]) {
                View::Add(ch) => ch.to_vec(),
                _ => unreachable!(),
            };
            let scaled = self.scaled_terms(&terms, &coeff);
            return self.add(&scaled);
        }
        if !coeff.is_one() {
            let c = self.num(coeff);
            nodes.insert(0, c);
        }
        self.mul_node(&nodes)
    }

    /// A term `c * f1 * f2 ...` from a coefficient and canonical sorted factors.
    fn term_from(&mut self, c: &Rational, factors: &[ExprId]) -> ExprId {
        if c.is_zero() {
            return self.zero();
        }
        match factors.len() {
            0 => self.num(c.clone()),
            1 if c.is_one() => factors[0],
            _ => {
                let mut f = Vec::with_capacity(factors.len() + 1);
                if !c.is_one() {
                    f.push(self.num(c.clone()));
                }
                f.extend_from_slice(factors);
                self.mul_node(&f)
            }
        }
    }

    fn collect_factor(&mut self, f: ExprId, coeff: &mut Rational, pairs: &mut Vec<(ExprId, Rational)>) {
        match self.view(f) {
            View::Num(r) => *coeff = coeff.mul(r),
            View::Mul(ch) => {
                let ch = ch.to_vec();
                for c in ch {
                    self.collect_factor(c, coeff, pairs);
                }
            }
            View::Pow(b, e) => {
                let e = e.clone();
                self.push_factor(b, e, coeff, pairs);
            }
            _ => self.push_factor(f, Rational::ONE, coeff, pairs),
        }
    }

    /// Records `base^e`; a sum raised to an integer power enters as its
    /// primitive part, its content going to the coefficient, so that
    /// `(2*a + 2*b)/y` and `2*((a + b)/y)` are the same product.
    fn push_factor(
        &mut self,
        base: ExprId,
        e: Rational,
        coeff: &mut Rational,
        pairs: &mut Vec<(ExprId, Rational)>,
    ) {
        if let (View::Add(_), Some(k)) = (self.view(base), e.to_i64()) {
            let (content, primitive) = self.primitive(base);
            match checked_powi(&content, k) {
                Ok(c) => {
                    *coeff = coeff.mul(&c);
                    pairs.push((primitive, e));
                }
                // An absurd power of a sum keeps its content inside.
                Err(_) => pairs.push((base, e)),
            }
        } else {
            pairs.push((base, e));
        }
    }

    /// A sum as `content * primitive`: the primitive part has coprime integer
    /// coefficients and a positive first term.
    pub fn primitive(&mut self, sum: ExprId) -> (Rational, ExprId) {
        if let Some(hit) = self.caches.primitive.get(&sum) {
            return hit.clone();
        }
        let terms = self.terms(sum);
        let mut g = num_bigint::BigInt::from(0);
        let mut l = num_bigint::BigInt::from(1);
        for &t in &terms {
            let c = self.split_coeff(t).0;
            g = num_integer::Integer::gcd(&g, &c.numer());
            l = num_integer::Integer::lcm(&l, &c.denom());
        }
        let mut content = Rational::from_big(g, l).expect("lcm of denominators is nonzero");
        if self.leading_negative(sum) {
            content = content.neg();
        }
        let result = if content.is_one() {
            (content, sum)
        } else {
            let inv = content.recip().expect("content is nonzero");
            let scaled = self.scaled_terms(&terms, &inv);
            (content, self.add_node(&scaled))
        };
        self.caches.primitive.insert(sum, result.clone());
        result
    }

    /// `a * b`.
    pub fn mul2(&mut self, a: ExprId, b: ExprId) -> ExprId {
        self.mul(&[a, b])
    }

    /// `a / b`.
    pub fn div(&mut self, a: ExprId, b: ExprId) -> Result<ExprId, EngineError> {
        let inv = self.pow(b, Rational::integer(-1))?;
        Ok(self.mul(&[a, inv]))
    }

    /// `1 / b`.
    pub fn inv(&mut self, b: ExprId) -> Result<ExprId, EngineError> {
        self.pow(b, Rational::integer(-1))
    }

    /// `b^k` for a non-negative integer `k` (never fails).
    pub fn powi(&mut self, b: ExprId, k: u32) -> ExprId {
        self.pow(b, Rational::integer(k as i64))
            .expect("non-negative integer powers cannot divide by zero")
    }

    /// `sqrt(b) = b^(1/2)`.
    pub fn sqrt(&mut self, b: ExprId) -> Result<ExprId, EngineError> {
        self.pow(b, Rational::new(1, 2).expect("nonzero"))
    }

    /// The canonical `base ^ exp`.
    pub fn pow(&mut self, base: ExprId, exp: Rational) -> Result<ExprId, EngineError> {
        if exp.is_zero() {
            return Ok(self.one());
        }
        if exp.is_one() {
            return Ok(base);
        }
        match self.view(base) {
            View::Num(r) => {
                let r = r.clone();
                if r.is_zero() {
                    return if exp.is_negative() {
                        Err(EngineError::DivisionByZero)
                    } else {
                        Ok(self.zero())
                    };
                }
                if let Some(k) = exp.to_i64() {
                    let v = checked_powi(&r, k)?;
                    return Ok(self.num(v));
                }
                if let (Some(p), Some(q)) = (
                    num_traits::ToPrimitive::to_i64(&exp.numer()),
                    num_traits::ToPrimitive::to_u32(&exp.denom()),
                ) {
                    if let Some(root) = r.exact_root(q) {
                        let v = checked_powi(&root, p)?;
                        return Ok(self.num(v));
                    }
                    // An irrational power: the integer part of the exponent
                    // goes to a rational factor, the rest stays in [0, 1),
                    // so 5^(3/2) and 5*sqrt(5) are one expression.
                    let whole = p.div_euclid(q as i64);
                    if whole != 0 {
                        let rest = exp.sub(&Rational::integer(whole));
                        let c = checked_powi(&r, whole)?;
                        let c = self.num(c);
                        let f = self.pow_node(base, rest);
                        return Ok(self.mul(&[c, f]));
                    }
                }
                Ok(self.pow_node(base, exp))
            }
            View::Pow(b, e) => {
                if exp.is_integer() {
                    let e2 = e.mul(&exp);
                    self.pow(b, e2)
                } else {
                    Ok(self.pow_node(base, exp))
                }
            }
            View::Add(_) if exp.is_integer() => {
                let (content, primitive) = self.primitive(base);
                let pulled = exp.to_i64().and_then(|k| checked_powi(&content, k).ok());
                match pulled {
                    Some(c) if !content.is_one() => {
                        let c = self.num(c);
                        let p = self.pow_node(primitive, exp);
                        Ok(self.mul(&[c, p]))
                    }
                    // Content 1, or an absurd power that keeps its content inside
                    // (as `mul` does).
                    _ => Ok(self.pow_node(base, exp)),
                }
            }
            View::Mul(ch) if exp.is_integer() => {
                let ch = ch.to_vec();
                let mut parts = Vec::with_capacity(ch.len());
                for c in ch {
                    parts.push(self.pow(c, exp.clone())?);
                }
                Ok(self.mul(&parts))
            }
            _ => Ok(self.pow_node(base, exp)),
        }
    }

    /// `sin(a)`, with `sin(0) = 0` and `sin(-x) = -sin(x)`.
    pub fn sin(&mut self, a: ExprId) -> ExprId {
        if self.is_zero(a) {
            return self.zero();
        }
        if self.leading_negative(a) {
            let na = self.neg(a);
            let s = self.fun_node(Func::Sin, na);
            return self.neg(s);
        }
        self.fun_node(Func::Sin, a)
    }

    /// `cos(a)`, with `cos(0) = 1` and `cos(-x) = cos(x)`.
    pub fn cos(&mut self, a: ExprId) -> ExprId {
        if self.is_zero(a) {
            return self.one();
        }
        if self.leading_negative(a) {
            let na = self.neg(a);
            return self.fun_node(Func::Cos, na);
        }
        self.fun_node(Func::Cos, a)
    }

    /// `f(a)` for an elementary function.
    pub fn fun(&mut self, f: Func, a: ExprId) -> ExprId {
        match f {
            Func::Sin => self.sin(a),
            Func::Cos => self.cos(a),
        }
    }

    /// Whether the first term of `a` has a negative coefficient.
    pub fn leading_negative(&self, a: ExprId) -> bool {
        let first = match self.view(a) {
            View::Add(ch) => ch[0],
            _ => a,
        };
        self.split_coeff(first).0.is_negative()
    }
}
