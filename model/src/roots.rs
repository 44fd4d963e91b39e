//! The positive real roots of a polynomial with `f64` coefficients, found
//! by a method that cannot miss one.
//!
//! The polynomial is the one its `f64` coefficients describe exactly (each
//! is a dyadic rational). Roots are isolated, then refined to `f64`
//! precision:
//!
//! - a polynomial in `x^2` only is solved in `x^2` (the basic bicycle's
//!   criteria all are, up to a power of `x`);
//! - degree 1 and 2 in closed form, with the discriminant's sign exact
//!   (the products are formed without rounding by `mul_add`);
//! - otherwise Descartes' rule of signs counts the positive roots with
//!   multiplicity; with no sign variation there are none, with one there is
//!   exactly one (simple), bracketed by `(0, bound)` and refined by bisection;
//! - with two or more variations, the same isolation as below runs first in
//!   floating point with a rigorous bound on every coefficient's rounding
//!   error (scaling by powers of two is exact; only the Taylor shifts round):
//!   when every sign it relies on is certain, its count is exact;
//! - otherwise (a sign within its rounding error, a multiple root, roots too
//!   close for `f64`), the roots are isolated exactly:
//!   the coefficients become integers, the square-free part is taken
//!   (exact gcd with the derivative), and Descartes' rule with bisection
//!   (the Vincent–Collins–Akritas method) splits `(0, bound)` until each
//!   interval holds one root. Every step is integer arithmetic, so no root
//!   is lost or duplicated; whether the polynomial changes sign at a root
//!   (odd multiplicity) is decided by its exact sign at the interval ends.

use arrayvec::ArrayVec;
use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// `m 2^e`: one multiplication by an exact power of two where `2^e` is a
/// normal number, else in steps so that no intermediate power overflows.
pub(crate) fn ldexp(m: f64, e: i64) -> f64 {
    if (-1022..=1023).contains(&e) {
        return m * f64::from_bits(((e + 1023) as u64) << 52);
    }
    let mut x = m;
    let mut e = e.clamp(-2200, 2200);
    while e > 1000 {
        x *= 2f64.powi(1000);
        e -= 1000;
    }
    while e < -1000 {
        x *= 2f64.powi(-1000);
        e += 1000;
    }
    x * 2f64.powi(e as i32)
}

/// Most positive roots a polynomial handled here can have (its degree).
pub const MAX_DEGREE: usize = crate::system::SPEED_TERMS - 1;

/// A positive real root.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// Where (the nearest `f64` the refinement reaches).
    pub x: f64,
    /// Whether the polynomial changes sign there (odd multiplicity).
    pub sign_change: bool,
}

/// The positive roots of one polynomial, ascending.
pub type Roots = ArrayVec<Root, MAX_DEGREE>;

/// `p(x)` by Horner's rule, coefficients ascending.
pub fn eval(p: &[f64], x: f64) -> f64 {
    p.iter().rev().fold(0.0, |acc, &c| acc * x + c)
}

/// The sign of `p` just above zero: that of its lowest nonzero coefficient
/// (0 when `p` is identically zero).
pub fn sign_near_zero(p: &[f64]) -> i8 {
    p.iter()
        .find(|c| **c != 0.0)
        .map_or(0, |c| if *c > 0.0 { 1 } else { -1 })
}

/// The sign of `p` for large `x`: that of its highest nonzero coefficient.
pub fn sign_at_infinity(p: &[f64]) -> i8 {
    p.iter()
        .rev()
        .find(|c| **c != 0.0)
        .map_or(0, |c| if *c > 0.0 { 1 } else { -1 })
}

/// The positive roots of `p` (coefficients ascending, all finite), sorted.
/// An identically zero polynomial has none.
pub fn positive_roots(p: &[f64]) -> Roots {
    debug_assert!(p.iter().all(|c| c.is_finite()), "coefficients must be finite");
    assert!(p.len() <= MAX_DEGREE + 1, "degree above {MAX_DEGREE}");
    let Some(lo) = p.iter().position(|c| *c != 0.0) else {
        return Roots::new();
    };
    let hi = p.iter().rposition(|c| *c != 0.0).expect("a nonzero coefficient");
    // x^lo has no positive root.
    let q = &p[lo..=hi];
    let mut roots = Roots::new();
    if q.len() == 1 {
        return roots;
    }
    if q.iter().skip(1).step_by(2).all(|c| *c == 0.0) {
        // q(x) = r(x^2): the sign of q at x is that of r at x^2.
        match q.len() {
            3 => linear(q[0], q[2], &mut roots),
            5 => quadratic(q[0], q[2], q[4], &mut roots),
            _ => {
                let r: ArrayVec<f64, { MAX_DEGREE + 1 }> = q.iter().step_by(2).copied().collect();
                roots = positive_roots(&r);
            }
        }
        for root in roots.iter_mut() {
            root.x = root.x.sqrt();
        }
        return roots;
    }
    match q.len() - 1 {
        1 => linear(q[0], q[1], &mut roots),
        2 => quadratic(q[0], q[1], q[2], &mut roots),
        _ => match variations(q) {
            0 => {}
            1 => roots.push(Root {
                x: single_root(q),
                sign_change: true,
            }),
            _ => {
                if certified::isolate(q, &mut roots).is_err() {
                    roots.clear();
                    exact::isolate(q, &mut roots);
                }
            }
        },
    }
    roots
}

/// The same as [`positive_roots`] with the isolation done in exact integer
/// arithmetic only (no closed forms, no floating-point shortcut): slower;
/// the reference the fast paths are checked against.
pub fn positive_roots_exact(p: &[f64]) -> Roots {
    let mut roots = Roots::new();
    let Some(lo) = p.iter().position(|c| *c != 0.0) else {
        return roots;
    };
    let hi = p.iter().rposition(|c| *c != 0.0).expect("a nonzero coefficient");
    if hi > lo {
        exact::isolate(&p[lo..=hi], &mut roots);
    }
    roots
}

/// Sign variations of the nonzero coefficients (Descartes' bound).
fn variations(q: &[f64]) -> usize {
    let mut last = 0i8;
    let mut count = 0;
    for &c in q {
        let s = if c > 0.0 {
            1
        } else if c < 0.0 {
            -1
        } else {
            continue;
        };
        if last != 0 && s != last {
            count += 1;
        }
        last = s;
    }
    count
}

/// `b^2 - 4ac` with its sign exact: both products are formed without
/// rounding (error-free transformations with `mul_add`).
fn discriminant(a: f64, b: f64, c: f64) -> f64 {
    let bb = b * b;
    let bb_err = b.mul_add(b, -bb);
    let ac = 4.0 * a * c;
    let ac_err = (4.0 * a).mul_add(c, -ac);
    (bb - ac) + (bb_err - ac_err)
}

/// The positive root of `c0 + c1 x`, `c1 != 0`.
fn linear(c0: f64, c1: f64, roots: &mut Roots) {
    let x = -c0 / c1;
    if x > 0.0 && x.is_finite() {
        roots.push(Root { x, sign_change: true });
    }
}

/// Positive roots of `c0 + c1 x + c2 x^2`, `c2 != 0`.
fn quadratic(c0: f64, c1: f64, c2: f64, roots: &mut Roots) {
    let disc = discriminant(c2, c1, c0);
    if disc < 0.0 || !disc.is_finite() {
        return;
    }
    if disc == 0.0 {
        let x = -c1 / (2.0 * c2);
        if x > 0.0 {
            roots.push(Root {
                x,
                sign_change: false,
            });
        }
        return;
    }
    // Cancellation-free form; c0 != 0 here (the caller trimmed x^k).
    let q = -0.5 * (c1 + c1.signum() * disc.sqrt());
    let (mut a, mut b) = (q / c2, c0 / q);
    if a > b {
        std::mem::swap(&mut a, &mut b);
    }
    for x in [a, b] {
        if x > 0.0 && x.is_finite() {
            roots.push(Root { x, sign_change: true });
        }
    }
}

/// An upper bound of the moduli of the roots (Fujiwara), as a power of two.
fn root_bound(q: &[f64]) -> f64 {
    let n = q.len() - 1;
    let lead = q[n].abs();
    let mut e = f64::NEG_INFINITY;
    for (i, &c) in q[..n].iter().enumerate() {
        if c != 0.0 {
            let ratio = (c.abs() / lead).log2() / (n - i) as f64;
            e = e.max(ratio);
        }
    }
    // Fujiwara: |z| <= 2 max |a_i / a_n|^(1/(n-i)); one more factor of two
    // covers the rounding of the logarithms.
    2f64.powi(e.ceil() as i32 + 2)
}

/// The one positive root of `q` when Descartes' rule counts exactly one
/// (so it is simple and `q` changes sign there): bisection in `(0, bound)`.
fn single_root(q: &[f64]) -> f64 {
    let (mut lo, mut hi) = (0.0, root_bound(q));
    let s_lo = sign_near_zero(q);
    if !hi.is_finite() {
        // The bound overflowed: the coefficients span too many decades for
        // f64; the exact path copes with any spread.
        let mut roots = Roots::new();
        exact::isolate(q, &mut roots);
        return roots.first().map_or(f64::NAN, |r| r.x);
    }
    for _ in 0..2200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let v = eval(q, mid);
        if v == 0.0 {
            return mid;
        }
        if (v > 0.0) == (s_lo > 0) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Descartes' rule with bisection in floating point, every coefficient
/// carrying a bound on its rounding error; gives up (`Err`) as soon as a
/// sign it needs is not certain.
mod certified {
    use super::{eval, root_bound, Root, Roots, MAX_DEGREE};
    use arrayvec::ArrayVec;

    /// Unit roundoff.
    const U: f64 = f64::EPSILON / 2.0;

    /// Deepest bisection before handing over to the exact method.
    const MAX_DEPTH: u32 = 48;

    /// A coefficient and a bound on its absolute error.
    #[derive(Clone, Copy)]
    struct Coef {
        v: f64,
        e: f64,
    }

    type Poly = ArrayVec<Coef, { MAX_DEGREE + 1 }>;

    /// The sign is not certain: use the exact method.
    pub struct Uncertain;

    fn sign(c: Coef) -> Result<i8, Uncertain> {
        if c.v.is_nan() || c.v.abs() <= c.e || !c.v.is_finite() {
            return Err(Uncertain);
        }
        Ok(if c.v > 0.0 { 1 } else { -1 })
    }

    /// `p(x + 1)`, with the rounding of every addition bounded.
    fn shift_one(p: &mut Poly) {
        let n = p.len();
        for i in 0..n {
            for j in (i..n - 1).rev() {
                let (a, b) = (p[j], p[j + 1]);
                let v = a.v + b.v;
                p[j] = Coef {
                    v,
                    e: a.e + b.e + U * v.abs(),
                };
            }
        }
    }

    /// Scales by a power of two (exact) so that the largest coefficient is
    /// about one.
    fn normalise(p: &mut Poly) -> Result<(), Uncertain> {
        let top = p.iter().map(|c| c.v.abs()).fold(0.0, f64::max);
        if top == 0.0 || !top.is_finite() {
            return Err(Uncertain);
        }
        let k = top.log2().floor() as i32;
        let f = 2f64.powi(-k.clamp(-1000, 1000));
        for c in p.iter_mut() {
            c.v *= f;
            c.e *= f;
        }
        Ok(())
    }

    /// Sign variations of `(1 + y)^n p(1 / (1 + y))`, certain or not at all.
    fn variations01(p: &Poly) -> Result<usize, Uncertain> {
        let mut t: Poly = p.iter().rev().copied().collect();
        shift_one(&mut t);
        let mut last = 0;
        let mut count = 0;
        for &c in &t {
            let s = sign(c)?;
            if last != 0 && s != last {
                count += 1;
            }
            last = s;
        }
        Ok(count)
    }

    /// `2^n p(y / 2)`: exact.
    fn halve(p: &Poly) -> Poly {
        let n = p.len() as i32 - 1;
        p.iter()
            .enumerate()
            .map(|(i, c)| {
                let f = 2f64.powi(n - i as i32);
                Coef {
                    v: c.v * f,
                    e: c.e * f,
                }
            })
            .collect()
    }

    /// The sign of `q` at `x`, certain or not at all (Horner's error bound).
    fn sign_at(q: &[f64], x: f64) -> Result<i8, Uncertain> {
        let v = eval(q, x);
        let magnitude: f64 = q.iter().rev().fold(0.0, |acc, c| acc * x + c.abs());
        let bound = 2.0 * q.len() as f64 * U * magnitude * 1.01;
        sign(Coef { v, e: bound })
    }

    /// The positive roots of `q` (coefficients ascending, `q[0] != 0`,
    /// degree at least 3), each simple, or `Err` when a sign is uncertain.
    pub fn isolate(q: &[f64], roots: &mut Roots) -> Result<(), Uncertain> {
        let bound = root_bound(q);
        if !bound.is_finite() || bound == 0.0 {
            return Err(Uncertain);
        }
        // P(y) = q(bound y): exact, the bound being a power of two.
        let mut p: Poly = q
            .iter()
            .enumerate()
            .map(|(i, &c)| Coef {
                v: c * bound.powi(i as i32),
                e: 0.0,
            })
            .collect();
        let representable = q
            .iter()
            .zip(&p)
            .all(|(a, b)| *a == 0.0 || (b.v.is_finite() && b.v.abs() >= f64::MIN_POSITIVE));
        if !representable {
            return Err(Uncertain);
        }
        normalise(&mut p)?;
        // (polynomial on (0, 1), interval (c / 2^d, (c + 1) / 2^d) of y)
        let mut stack: ArrayVec<(Poly, u64, u32), 128> = ArrayVec::new();
        stack.push((p, 0, 0));
        let mut found: ArrayVec<(u64, u32), MAX_DEGREE> = ArrayVec::new();
        while let Some((p, c, d)) = stack.pop() {
            match variations01(&p)? {
                0 => {}
                1 => found.try_push((c, d)).map_err(|_| Uncertain)?,
                _ => {
                    if d >= MAX_DEPTH {
                        return Err(Uncertain);
                    }
                    let mut left = halve(&p);
                    // The midpoint must not be a root (certainly).
                    let mid: Coef = left.iter().fold(Coef { v: 0.0, e: 0.0 }, |acc, x| {
                        let v = acc.v + x.v;
                        Coef {
                            v,
                            e: acc.e + x.e + U * v.abs(),
                        }
                    });
                    sign(mid)?;
                    let mut right = left.clone();
                    shift_one(&mut right);
                    normalise(&mut left)?;
                    normalise(&mut right)?;
                    stack.try_push((right, 2 * c + 1, d + 1)).map_err(|_| Uncertain)?;
                    stack.try_push((left, 2 * c, d + 1)).map_err(|_| Uncertain)?;
                }
            }
        }
        // By position: c / 2^d on the common denominator 2^MAX_DEPTH.
        found.sort_by_key(|&(c, d)| c << (MAX_DEPTH - d));
        for (c, d) in found {
            let step = bound * 2f64.powi(-(d as i32));
            let (mut lo, mut hi) = (c as f64 * step, (c + 1) as f64 * step);
            let s_lo = if c == 0 {
                super::sign_near_zero(q)
            } else {
                sign_at(q, lo)?
            };
            let s_hi = sign_at(q, hi)?;
            if s_lo == s_hi {
                return Err(Uncertain);
            }
            while hi - lo > 0.0 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                let v = eval(q, mid);
                if v == 0.0 {
                    lo = mid;
                    hi = mid;
                    break;
                }
                if (v > 0.0) == (s_lo > 0) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            roots.push(Root {
                x: 0.5 * (lo + hi),
                sign_change: true,
            });
        }
        Ok(())
    }
}

/// Exact isolation over the integers.
mod exact {
    use super::*;

    /// An integer polynomial, coefficients ascending.
    type Poly = Vec<BigInt>;

    /// A dyadic rational `n / 2^k`.
    #[derive(Clone, Debug)]
    struct Dyadic {
        n: BigInt,
        k: u32,
    }

    impl Dyadic {
        fn to_f64(&self) -> f64 {
            // n / 2^k without overflow: keep 62 significant bits of n.
            let shift = (self.n.bits() as i64 - 62).max(0);
            let m = (&self.n >> shift as u32).to_i64().map_or(f64::NAN, |m| m as f64);
            ldexp(m, shift - self.k as i64)
        }

        /// Both on the denominator `2^k`.
        fn align(a: &Dyadic, b: &Dyadic) -> (BigInt, BigInt, u32) {
            let k = a.k.max(b.k);
            (&a.n << (k - a.k), &b.n << (k - b.k), k)
        }

        fn mid(a: &Dyadic, b: &Dyadic) -> Dyadic {
            let (x, y, k) = Dyadic::align(a, b);
            Dyadic { n: x + y, k: k + 1 }
        }
    }

    /// Exact integer coefficients proportional to the `f64` ones.
    fn to_integers(q: &[f64]) -> Poly {
        let parts: Vec<(i64, i32)> = q.iter().map(|&c| decompose(c)).collect();
        let emin = parts.iter().filter(|p| p.0 != 0).map(|p| p.1).min().unwrap_or(0);
        parts
            .iter()
            .map(|&(m, e)| BigInt::from(m) << ((e - emin) as u32))
            .collect()
    }

    /// `c = m 2^e` with integer `m`.
    fn decompose(c: f64) -> (i64, i32) {
        if c == 0.0 {
            return (0, 0);
        }
        let bits = c.to_bits();
        let sign = if bits >> 63 == 0 { 1 } else { -1 };
        let exp = ((bits >> 52) & 0x7ff) as i32;
        let frac = (bits & ((1u64 << 52) - 1)) as i64;
        let (m, e) = if exp == 0 {
            (frac, -1074)
        } else {
            (frac | (1i64 << 52), exp - 1075)
        };
        (sign * m, e)
    }

    fn degree(p: &Poly) -> usize {
        p.iter().rposition(|c| !c.is_zero()).unwrap_or(0)
    }

    fn trim(p: &mut Poly) {
        while p.len() > 1 && p.last().is_some_and(|c| c.is_zero()) {
            p.pop();
        }
    }

    fn content(p: &Poly) -> BigInt {
        p.iter().fold(BigInt::zero(), |g, c| g.gcd(c))
    }

    /// The primitive part, with a positive leading coefficient.
    fn primitive(mut p: Poly) -> Poly {
        trim(&mut p);
        let g = content(&p);
        if !g.is_zero() && !g.is_one() {
            for c in p.iter_mut() {
                *c /= &g;
            }
        }
        if p.last().is_some_and(|c| c.is_negative()) {
            for c in p.iter_mut() {
                *c = -&*c;
            }
        }
        p
    }

    fn derivative(p: &Poly) -> Poly {
        p.iter()
            .enumerate()
            .skip(1)
            .map(|(i, c)| c * BigInt::from(i))
            .collect()
    }

    /// Pseudo-division: `lc(b)^(deg a - deg b + 1) a = quotient b + remainder`.
    fn pseudo_divide(a: &Poly, b: &Poly) -> (Poly, Poly) {
        let (da, db) = (degree(a), degree(b));
        let lb = b[db].clone();
        let mut r: Poly = a.clone();
        trim(&mut r);
        if da < db {
            return (vec![BigInt::zero()], r);
        }
        let mut quot = vec![BigInt::zero(); da - db + 1];
        for k in (0..=da - db).rev() {
            // Multiply everything by lc(b), then cancel the top term.
            let top = r.get(k + db).cloned().unwrap_or_default();
            for c in quot.iter_mut() {
                *c *= &lb;
            }
            for c in r.iter_mut() {
                *c *= &lb;
            }
            quot[k] += &top;
            for (i, bc) in b.iter().enumerate().take(db + 1) {
                r[k + i] -= &top * bc;
            }
        }
        trim(&mut r);
        (quot, r)
    }

    /// The square-free part (primitive): `p / gcd(p, p')`.
    fn square_free(p: &Poly) -> Poly {
        let p = primitive(p.clone());
        let mut a = p.clone();
        let mut b = primitive(derivative(&p));
        while degree(&b) > 0 || !b[0].is_zero() {
            let (_, r) = pseudo_divide(&a, &b);
            if r.iter().all(|c| c.is_zero()) {
                break;
            }
            a = b;
            b = primitive(r);
        }
        // b is the gcd (up to a constant).
        if degree(&b) == 0 {
            return p;
        }
        let (quot, r) = pseudo_divide(&p, &b);
        debug_assert!(r.iter().all(|c| c.is_zero()), "the gcd divides p");
        primitive(quot)
    }

    /// `p(x + 1)` (Taylor shift by one).
    fn shift_one(p: &Poly) -> Poly {
        let mut a = p.clone();
        let n = a.len();
        for i in 0..n {
            for j in (i..n - 1).rev() {
                let t = a[j + 1].clone();
                a[j] += t;
            }
        }
        a
    }

    /// Sign variations of `(1 + y)^n p(1 / (1 + y))`: an upper bound, exact
    /// when 0 or 1, of the roots of `p` in `(0, 1)`.
    fn variations01(p: &Poly) -> usize {
        let mut rev: Poly = p.iter().rev().cloned().collect();
        rev = shift_one(&rev);
        let mut last = Sign::NoSign;
        let mut count = 0;
        for c in &rev {
            let s = c.sign();
            if s == Sign::NoSign {
                continue;
            }
            if last != Sign::NoSign && s != last {
                count += 1;
            }
            last = s;
        }
        count
    }

    /// `2^(j n) p(s / 2^j)`: the value at a dyadic point, scaled to an integer.
    fn eval_dyadic(p: &Poly, x: &Dyadic) -> BigInt {
        let n = p.len().saturating_sub(1) as u32;
        let mut acc = BigInt::zero();
        for (i, c) in p.iter().enumerate().rev() {
            // Horner on n / 2^k: acc = acc * n + c * 2^(k (n - i)) progressively.
            acc = acc * &x.n + (c << (x.k * (n - i as u32)));
        }
        acc
    }

    /// `p` restricted to `(lo, hi)` and mapped to `(0, 1)`:
    /// `2^(k n) p(lo + (hi - lo) y)` with integer coefficients.
    fn restrict(p: &Poly, lo: &Dyadic, hi: &Dyadic) -> Poly {
        let (a, b, k) = Dyadic::align(lo, hi);
        let w = b - &a;
        let n = p.len() - 1;
        // H(x) = 2^(k n) p(x / 2^k): coefficients c_i 2^(k (n - i)).
        let mut h: Poly = p
            .iter()
            .enumerate()
            .map(|(i, c)| c << (k as usize * (n - i)))
            .collect();
        // H(a + w y): shift by a (repeated Horner steps), then scale by w^i.
        let len = h.len();
        for i in 0..len {
            for j in (i..len - 1).rev() {
                let t = &h[j + 1] * &a;
                h[j] += t;
            }
        }
        let mut wp = BigInt::one();
        for c in h.iter_mut() {
            *c *= &wp;
            wp *= &w;
        }
        h
    }

    /// A point inside `(lo, hi)` that is not a root of `p`: the midpoint,
    /// else `lo + (hi - lo) (1/2 - 1/2^j)` for `j = 2, 3, ...` (distinct
    /// points, of which at most `deg p` are roots).
    fn split_point(p: &Poly, lo: &Dyadic, hi: &Dyadic) -> Dyadic {
        let (a, b, k) = Dyadic::align(lo, hi);
        let w = b - &a;
        let mut point = Dyadic::mid(lo, hi);
        let mut j = 2u32;
        while eval_dyadic(p, &point).is_zero() {
            let frac = (BigInt::one() << (j - 1)) - 1;
            point = Dyadic {
                n: (&a << j) + &w * frac,
                k: k + j,
            };
            j += 1;
        }
        point
    }

    /// Isolating intervals of the positive roots of the square-free `sf`
    /// below `2^e`, none with a root at an end.
    fn isolate_intervals(sf: &Poly, e: i32) -> Vec<(Dyadic, Dyadic)> {
        let zero = Dyadic {
            n: BigInt::zero(),
            k: 0,
        };
        let top = if e >= 0 {
            Dyadic {
                n: BigInt::one() << (e as u32),
                k: 0,
            }
        } else {
            Dyadic {
                n: BigInt::one(),
                k: (-e) as u32,
            }
        };
        let mut out = Vec::new();
        let mut stack = vec![(zero, top)];
        let mut nodes = 0usize;
        while let Some((lo, hi)) = stack.pop() {
            nodes += 1;
            if nodes > 20_000 {
                panic!(
                    "VCA did not terminate for {:?}",
                    sf.iter().map(|c| c.to_string()).collect::<Vec<_>>()
                );
            }
            let local = restrict(sf, &lo, &hi);
            match variations01(&local) {
                0 => {}
                1 => out.push((lo, hi)),
                _ => {
                    let mid = split_point(sf, &lo, &hi);
                    stack.push((mid.clone(), hi));
                    stack.push((lo, mid));
                }
            }
        }
        out.sort_by(|a, b| a.0.to_f64().total_cmp(&b.0.to_f64()));
        out
    }

    fn sign(x: &BigInt) -> i8 {
        match x.sign() {
            Sign::Plus => 1,
            Sign::Minus => -1,
            Sign::NoSign => 0,
        }
    }

    /// Refines an isolating interval of the square-free `sf` until its ends
    /// are adjacent in `f64`, by exact bisection.
    fn refine(sf: &Poly, mut lo: Dyadic, mut hi: Dyadic) -> f64 {
        let s_lo = sign(&eval_dyadic(sf, &lo));
        for _ in 0..2200 {
            let (a, b) = (lo.to_f64(), hi.to_f64());
            let m = 0.5 * (a + b);
            if m <= a || m >= b {
                break;
            }
            let mid = Dyadic::mid(&lo, &hi);
            let s = sign(&eval_dyadic(sf, &mid));
            if s == 0 {
                return mid.to_f64();
            }
            if s == s_lo {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo.to_f64() + hi.to_f64())
    }

    /// The positive roots of `q` (coefficients ascending, `q[0] != 0`).
    pub fn isolate(q: &[f64], roots: &mut Roots) {
        let p = to_integers(q);
        let sf = square_free(&p);
        let n = degree(&sf);
        if n == 0 {
            return;
        }
        // Fujiwara's bound from bit lengths: |z| < 2^e.
        let lead = sf[n].bits() as i64;
        let mut e = i64::MIN;
        for (i, c) in sf[..n].iter().enumerate() {
            if !c.is_zero() {
                let num = c.bits() as i64 - lead + 1;
                let d = (n - i) as i64;
                let ceil = num.div_euclid(d) + i64::from(num.rem_euclid(d) != 0);
                e = e.max(ceil);
            }
        }
        let e = (e.max(-1000) + 1) as i32;
        for (lo, hi) in isolate_intervals(&sf, e) {
            // The root's multiplicity in p is odd iff p changes sign.
            let change = sign(&eval_dyadic(&p, &lo)) != sign(&eval_dyadic(&p, &hi));
            let x = refine(&sf, lo, hi);
            if x > 0.0 && x.is_finite() {
                roots.push(Root {
                    x,
                    sign_change: change,
                });
            }
        }
    }
}
