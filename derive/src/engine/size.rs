//! How large an expression becomes once expanded, and how much work
//! expanding it is, bounded before any expansion (for refusing what would
//! not finish). Two upper bounds on a sum's terms are combined: the product
//! rule (a product of sums has at most the product of their terms; a sum
//! of n terms raised to k at most C(n + k − 1, k), the number of its
//! multinomial terms), and the support (the number of monomials in the
//! atoms that occur, of total degree within the range that occurs), which
//! is what makes `(a + b + c)^400` 80,601 terms and not 3^400.

use super::arena::{Context, ExprId, View};
use rustc_hash::FxHashMap;

/// Atoms a [`Shape`] follows by identity; with more, the support bound is
/// dropped (it would be astronomically loose anyway).
const TRACKED: usize = 64;

/// The support of an expanded polynomial: the atoms that occur and the
/// range of the terms' total degrees.
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    /// The atoms (sorted, no repeats); `None` when more than [`TRACKED`].
    atoms: Option<Vec<ExprId>>,
    /// The lowest total degree of a term.
    lo: f64,
    /// The highest total degree of a term.
    hi: f64,
}

impl Shape {
    /// A number: no atoms, degree 0.
    pub const CONSTANT: Shape = Shape {
        atoms: Some(Vec::new()),
        lo: 0.0,
        hi: 0.0,
    };

    fn atom(a: ExprId) -> Shape {
        Shape {
            atoms: Some(vec![a]),
            lo: 1.0,
            hi: 1.0,
        }
    }

    fn union(&self, o: &Shape) -> Option<Vec<ExprId>> {
        let (a, b) = (self.atoms.as_ref()?, o.atoms.as_ref()?);
        let mut out: Vec<ExprId> = a.iter().chain(b).copied().collect();
        out.sort_unstable();
        out.dedup();
        (out.len() <= TRACKED).then_some(out)
    }

    /// The support of a sum of the two.
    fn sum(&self, o: &Shape) -> Shape {
        Shape {
            atoms: self.union(o),
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    /// The support of their product.
    fn product(&self, o: &Shape) -> Shape {
        Shape {
            atoms: self.union(o),
            lo: self.lo + o.lo,
            hi: self.hi + o.hi,
        }
    }

    /// The support of the `k`-th power.
    fn power(&self, k: f64) -> Shape {
        Shape {
            atoms: self.atoms.clone(),
            lo: self.lo * k,
            hi: self.hi * k,
        }
    }

    /// At most this many monomials have this support: those in v atoms of
    /// total degree d, C(d + v − 1, v − 1), summed over lo ≤ d ≤ hi.
    pub fn monomials(&self) -> f64 {
        let Some(atoms) = &self.atoms else {
            return f64::INFINITY;
        };
        let v = atoms.len() as f64;
        if v == 0.0 {
            return 1.0;
        }
        if self.hi - self.lo <= 64.0 {
            let mut d = self.lo;
            let mut total = 0.0;
            while d <= self.hi {
                total += binomial(d + v - 1.0, v - 1.0);
                d += 1.0;
            }
            return total;
        }
        // Σ_{d ≤ hi} C(d + v − 1, v − 1) = C(hi + v, v).
        let below = if self.lo >= 1.0 {
            binomial(self.lo - 1.0 + v, v)
        } else {
            0.0
        };
        binomial(self.hi + v, v) - below
    }
}

/// C(n, k) for whole numbers, in floating point (saturating at infinity).
fn binomial(n: f64, k: f64) -> f64 {
    let k = k.min(n - k);
    if k < 0.0 {
        return 0.0;
    }
    if k > 4096.0 {
        return f64::INFINITY;
    }
    let mut out = 1.0;
    let mut i = 1.0;
    while i <= k {
        out *= (n - k + i) / i;
        i += 1.0;
    }
    out
}

/// A bound on an expression's size once expanded over its least common
/// denominator ([`Context::expanded_size_bound`]), and on the work.
#[derive(Clone, Debug, PartialEq)]
pub struct SizeBound {
    /// At most this many terms in the numerator.
    pub numerator: f64,
    /// The denominator's factors: (base, exponent, at most this many terms
    /// in the base).
    pub denominator: Vec<(ExprId, f64, f64)>,
    /// The numerator's support, when it is followed (not over a common
    /// denominator of a sum, not with more than 64 atoms).
    pub shape: Option<Shape>,
    /// At most this many products of two terms are formed in expanding it
    /// ([`Context::expand`] multiplies sums term by term, powers by
    /// repeated squaring): the time and the memory expansion takes.
    pub products: f64,
}

impl SizeBound {
    /// One term, no denominator.
    pub const ONE: SizeBound = SizeBound {
        numerator: 1.0,
        denominator: Vec::new(),
        shape: Some(Shape::CONSTANT),
        products: 0.0,
    };

    /// At most this many terms in all, numerator and denominator expanded.
    pub fn terms(&self) -> f64 {
        self.numerator
            + self
                .denominator
                .iter()
                .map(|&(_, k, size)| size.powf(k))
                .product::<f64>()
    }

    fn atom(a: ExprId) -> SizeBound {
        SizeBound {
            shape: Some(Shape::atom(a)),
            ..SizeBound::ONE
        }
    }

    /// The numerator's terms capped by its support.
    fn capped(mut self) -> SizeBound {
        if let Some(s) = &self.shape {
            self.numerator = self.numerator.min(s.monomials());
        }
        self
    }
}

/// The work of multiplying out a sum of `a` terms by one of `b` terms
/// (none for two single terms).
fn product_work(a: f64, b: f64) -> f64 {
    if a <= 1.0 && b <= 1.0 {
        0.0
    } else {
        a * b
    }
}

impl Context {
    /// An upper bound on the number of terms of `e`'s numerator expanded
    /// over its least common denominator, that denominator's factors (base,
    /// exponent, the base's own bound), and the work of expanding it (see
    /// the module's documentation for the rules). Functions and fractional
    /// powers stay atoms. `atom` gives the bound of a symbol that stands for
    /// an expression (`None`: one term). Saturates at infinity.
    pub fn expanded_size_bound(&self, e: ExprId, atom: &dyn Fn(ExprId) -> Option<SizeBound>) -> SizeBound {
        let mut memo: FxHashMap<ExprId, SizeBound> = FxHashMap::default();
        self.size_bound_memo(e, atom, &mut memo)
    }

    fn size_bound_memo(
        &self,
        e: ExprId,
        atom: &dyn Fn(ExprId) -> Option<SizeBound>,
        memo: &mut FxHashMap<ExprId, SizeBound>,
    ) -> SizeBound {
        if let Some(b) = memo.get(&e) {
            return b.clone();
        }
        let b = match self.view(e) {
            View::Num(_) => SizeBound::ONE,
            View::Coord(..) | View::Fun(..) => SizeBound::atom(e),
            View::Sym(_) => atom(e).unwrap_or_else(|| SizeBound::atom(e)),
            View::Add(terms) => {
                let parts: Vec<SizeBound> = terms
                    .iter()
                    .map(|&t| self.size_bound_memo(t, atom, memo))
                    .collect();
                sum_bound(&parts)
            }
            View::Mul(factors) => {
                let parts: Vec<SizeBound> = factors
                    .iter()
                    .map(|&f| self.size_bound_memo(f, atom, memo))
                    .collect();
                product_bound(parts)
            }
            View::Pow(base, r) => {
                let p = self.size_bound_memo(base, atom, memo);
                if !r.is_integer() {
                    SizeBound {
                        products: p.products,
                        ..SizeBound::atom(e)
                    }
                } else if r.is_negative() {
                    reciprocal_bound(base, p, r.to_f64().abs().min(1e6))
                } else {
                    power_bound(p, r.to_f64().min(1e6))
                }
            }
        };
        memo.insert(e, b.clone());
        b
    }
}

/// A sum: its terms share their denominator factors (the highest power of
/// each), each numerator multiplied by the factors it lacks.
fn sum_bound(parts: &[SizeBound]) -> SizeBound {
    let mut lcd: Vec<(ExprId, f64, f64)> = Vec::new();
    for p in parts {
        for &(base, k, size) in &p.denominator {
            match lcd.iter_mut().find(|f| f.0 == base) {
                Some(f) => f.1 = f.1.max(k),
                None => lcd.push((base, k, size)),
            }
        }
    }
    let mut numerator = 0.0;
    let mut products = 0.0;
    for p in parts {
        let missing: f64 = lcd
            .iter()
            .map(|&(base, k, size)| {
                let have = p.denominator.iter().find(|f| f.0 == base).map_or(0.0, |f| f.1);
                size.powf(k - have)
            })
            .product();
        numerator += p.numerator * missing;
        products += p.products + product_work(p.numerator, missing);
    }
    let shape = match lcd.is_empty() {
        true => parts
            .iter()
            .try_fold(None, |acc: Option<Shape>, p| {
                let s = p.shape.as_ref()?;
                Some(Some(acc.map_or_else(|| s.clone(), |a| a.sum(s))))
            })
            .flatten(),
        false => None,
    };
    SizeBound {
        numerator,
        denominator: lcd,
        shape,
        products,
    }
    .capped()
}

/// A product, multiplied out factor by factor as [`Context::expand`] does.
fn product_bound(parts: Vec<SizeBound>) -> SizeBound {
    let mut out = SizeBound::ONE;
    for p in parts {
        out.products += p.products + product_work(out.numerator, p.numerator);
        out.numerator *= p.numerator;
        out.shape = match (&out.shape, &p.shape) {
            (Some(a), Some(b)) => Some(a.product(b)),
            _ => None,
        };
        for (base, k, size) in p.denominator {
            match out.denominator.iter_mut().find(|f| f.0 == base) {
                Some(f) => f.1 += k,
                None => out.denominator.push((base, k, size)),
            }
        }
        out = out.capped();
    }
    out
}

/// The `k`-th power (k ≥ 0) of `p`, by repeated squaring; a power of j of
/// a sum of n terms has at most min(n^j, C(n + j − 1, j)) terms, and no
/// more than its support allows.
fn power_bound(p: SizeBound, k: f64) -> SizeBound {
    let n = p.numerator;
    let size = |j: f64| {
        let mut s = n.powf(j).min(binomial(n - 1.0 + j, j));
        if let Some(shape) = &p.shape {
            s = s.min(shape.power(j).monomials());
        }
        s
    };
    let mut products = p.products;
    if n > 1.0 {
        let (mut result, mut result_exp) = (1.0, 0.0);
        let (mut base, mut base_exp) = (n, 1.0);
        let mut e = k as u64;
        while e > 0 {
            if e & 1 == 1 {
                products += product_work(result, base);
                result_exp += base_exp;
                result = size(result_exp);
            }
            e >>= 1;
            if e > 0 {
                products += product_work(base, base);
                base_exp *= 2.0;
                base = size(base_exp);
            }
        }
    }
    SizeBound {
        numerator: size(k),
        denominator: p.denominator.iter().map(|&(b, j, s)| (b, j * k, s)).collect(),
        shape: p.shape.as_ref().map(|s| s.power(k)),
        products,
    }
}

/// 1/base^k: its numerator is base's denominator raised, its denominator
/// base's numerator (base itself, raised).
fn reciprocal_bound(base: ExprId, p: SizeBound, k: f64) -> SizeBound {
    let numerator = p
        .denominator
        .iter()
        .map(|&(_, j, size)| size.powf(j * k))
        .product();
    SizeBound {
        numerator,
        shape: p.denominator.is_empty().then_some(Shape::CONSTANT),
        denominator: vec![(base, k, p.numerator)],
        products: p.products,
    }
}
