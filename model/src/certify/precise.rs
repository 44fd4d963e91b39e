//! Intervals with dyadic ends `m 2^e` (`m` a big integer) rounded outward
//! to a chosen number of bits: the high-precision arithmetic that decides
//! the signs `f64` intervals leave open. Values live in a [`Workspace`]
//! (which fixes the precision and holds `pi`); a [`Precise`] is a `Copy`
//! handle to one, so that the conversion to Hand's parameters and the
//! generated `coefficients_in` run on it unchanged. Numbers made without a
//! workspace (`From<f64>`, the generated code's constants) are exact `f64`
//! until they meet a handle.

use super::{Enclosure, Numbers};
use crate::scalar::Scalar;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cell::RefCell;
use std::cmp::Ordering;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// `m 2^e`.
#[derive(Clone, Debug, PartialEq)]
struct Dyadic {
    m: BigInt,
    e: i64,
}

impl Dyadic {
    fn zero() -> Dyadic {
        Dyadic {
            m: BigInt::zero(),
            e: 0,
        }
    }

    /// Exactly the `f64` `x` (finite).
    fn of(x: f64) -> Dyadic {
        if x == 0.0 {
            return Dyadic::zero();
        }
        let bits = x.to_bits();
        let exp = ((bits >> 52) & 0x7ff) as i64;
        let frac = (bits & ((1u64 << 52) - 1)) as i64;
        let (m, e) = if exp == 0 {
            (frac, -1074)
        } else {
            (frac | (1i64 << 52), exp - 1075)
        };
        let m = if bits >> 63 == 1 { -m } else { m };
        Dyadic { m: m.into(), e }
    }

    /// Rounded to `bits` significant bits, down (`up` false) or up.
    fn round(self, bits: u32, up: bool) -> Dyadic {
        let excess = self.m.bits() as i64 - bits as i64;
        if excess <= 0 {
            return self;
        }
        // `>>` rounds toward minus infinity.
        let m = if up {
            -((-self.m) >> excess as usize)
        } else {
            self.m >> excess as usize
        };
        Dyadic {
            m,
            e: self.e + excess,
        }
    }

    /// Both on the smaller exponent.
    fn align(a: &Dyadic, b: &Dyadic) -> (BigInt, BigInt, i64) {
        let e = a.e.min(b.e);
        (&a.m << (a.e - e) as usize, &b.m << (b.e - e) as usize, e)
    }

    fn add(&self, o: &Dyadic) -> Dyadic {
        let (a, b, e) = Dyadic::align(self, o);
        Dyadic { m: a + b, e }
    }

    fn mul(&self, o: &Dyadic) -> Dyadic {
        Dyadic {
            m: &self.m * &o.m,
            e: self.e + o.e,
        }
    }

    /// `self / o` (`o != 0`) with `bits` significant bits, rounded down or up.
    fn div(&self, o: &Dyadic, bits: u32, up: bool) -> Dyadic {
        let shift = (bits as i64 + o.m.bits() as i64 - self.m.bits() as i64 + 2).max(0);
        let n = &self.m << shift as usize;
        let q = if up {
            -((-n).div_floor(&o.m))
        } else {
            n.div_floor(&o.m)
        };
        Dyadic {
            m: q,
            e: self.e - o.e - shift,
        }
        .round(bits, up)
    }

    fn cmp(&self, o: &Dyadic) -> Ordering {
        let (a, b, _) = Dyadic::align(self, o);
        a.cmp(&b)
    }

    fn to_f64(&self) -> f64 {
        let shift = (self.m.bits() as i64 - 60).max(0);
        let m = (&self.m >> shift as usize).to_i64().unwrap_or(0) as f64;
        super::ldexp(m, (self.e + shift).clamp(-1_000_000, 1_000_000) as i32)
    }

    /// An `f64` at or below (`up` false) or at or above the value.
    fn to_f64_outward(&self, up: bool) -> f64 {
        let x = self.to_f64();
        if !x.is_finite() {
            return x;
        }
        let exact = Dyadic::of(x);
        match (exact.cmp(self), up) {
            (Ordering::Greater, false) => super::bounds::down(x),
            (Ordering::Less, true) => super::bounds::up(x),
            _ => x,
        }
    }
}

/// An interval of dyadics, or the whole line (`None`).
#[derive(Clone, Debug, PartialEq)]
pub struct Big(Option<(Dyadic, Dyadic)>);

impl Big {
    fn point(d: Dyadic) -> Big {
        Big(Some((d.clone(), d)))
    }

    fn of(x: f64) -> Big {
        if x.is_finite() {
            Big::point(Dyadic::of(x))
        } else {
            Big(None)
        }
    }

    fn neg(&self) -> Big {
        Big(self
            .0
            .as_ref()
            .map(|(lo, hi)| (Dyadic { m: -&hi.m, e: hi.e }, Dyadic { m: -&lo.m, e: lo.e })))
    }

    fn add(&self, o: &Big, bits: u32) -> Big {
        match (&self.0, &o.0) {
            (Some((a, b)), Some((c, d))) => {
                Big(Some((a.add(c).round(bits, false), b.add(d).round(bits, true))))
            }
            _ => Big(None),
        }
    }

    fn hull_of(candidates: [Dyadic; 4], up: [Dyadic; 4]) -> Big {
        let lo = candidates
            .into_iter()
            .min_by(|a, b| a.cmp(b))
            .expect("four candidates");
        let hi = up.into_iter().max_by(|a, b| a.cmp(b)).expect("four candidates");
        Big(Some((lo, hi)))
    }

    fn mul(&self, o: &Big, bits: u32) -> Big {
        let (Some((a, b)), Some((c, d))) = (&self.0, &o.0) else {
            return Big(None);
        };
        let p = [a.mul(c), a.mul(d), b.mul(c), b.mul(d)];
        Big::hull_of(
            p.clone().map(|x| x.round(bits, false)),
            p.map(|x| x.round(bits, true)),
        )
    }

    fn div(&self, o: &Big, bits: u32) -> Big {
        let (Some((a, b)), Some((c, d))) = (&self.0, &o.0) else {
            return Big(None);
        };
        if c.m.sign() != d.m.sign() || c.m.is_zero() {
            return Big(None);
        }
        let q = |up: bool| {
            [
                a.div(c, bits, up),
                a.div(d, bits, up),
                b.div(c, bits, up),
                b.div(d, bits, up),
            ]
        };
        Big::hull_of(q(false), q(true))
    }

    fn sign(&self) -> Option<i8> {
        let (lo, hi) = self.0.as_ref()?;
        if lo.m.is_positive() {
            Some(1)
        } else if hi.m.is_negative() {
            Some(-1)
        } else if lo.m.is_zero() && hi.m.is_zero() {
            Some(0)
        } else {
            None
        }
    }

    /// Widened by `r >= 0` each way.
    fn widen(&self, r: &Dyadic, bits: u32) -> Big {
        let plus = Big(Some((Dyadic { m: -&r.m, e: r.e }, r.clone())));
        self.add(&plus, bits)
    }

    /// Half the width, rounded up (0 for a point).
    fn radius(&self, bits: u32) -> Option<Dyadic> {
        let (lo, hi) = self.0.as_ref()?;
        let w = hi.add(&Dyadic { m: -&lo.m, e: lo.e });
        Some(Dyadic { m: w.m, e: w.e - 1 }.round(bits, true))
    }
}

/// `pi` to `bits` bits: Machin's `16 atan(1/5) - 4 atan(1/239)` in fixed
/// point, each truncated term off by less than one unit.
fn pi(bits: u32) -> Big {
    let w = bits as usize + 16;
    let atan_inv = |n: u32| -> (BigInt, BigInt) {
        // sum (-1)^k / ((2k + 1) n^(2k + 1)), scaled by 2^w; error < 2 per term.
        let one = BigInt::one() << w;
        let n2 = BigInt::from(n) * n;
        let mut power = &one / n;
        let (mut total, mut terms) = (BigInt::zero(), 0u32);
        let mut k = 0u32;
        while !power.is_zero() {
            let term = &power / (2 * k + 1);
            if k % 2 == 0 {
                total += term;
            } else {
                total -= term;
            }
            power /= &n2;
            k += 1;
            terms += 1;
        }
        (total, BigInt::from(2 * terms + 2))
    };
    let (a, ea) = atan_inv(5);
    let (b, eb) = atan_inv(239);
    let value = a * 16 - b * 4;
    let err = ea * 16 + eb * 4;
    let e = -(w as i64);
    Big(Some((
        Dyadic { m: &value - &err, e },
        Dyadic { m: value + err, e },
    )))
}

/// The arena of one high-precision computation: its precision, `pi`, and
/// the values its handles point to.
pub struct Workspace {
    bits: u32,
    pi: Big,
    values: RefCell<Vec<Big>>,
}

impl Workspace {
    /// A workspace rounding every result to `bits` significant bits.
    pub fn new(bits: u32) -> Workspace {
        Workspace {
            bits,
            pi: pi(bits + 32),
            values: RefCell::new(Vec::new()),
        }
    }

    /// The precision, in bits.
    pub fn bits(&self) -> u32 {
        self.bits
    }

    fn put(&self, b: Big) -> Precise<'_> {
        let mut v = self.values.borrow_mut();
        v.push(b);
        Precise::Held(self, (v.len() - 1) as u32)
    }

    /// Every real number whose shortest `f64` round-trip decimal is that of
    /// `x`: the decimal as written (within `2^-bits` of it, relatively),
    /// exactly when it is an integer.
    pub fn decimal(&self, x: f64) -> Precise<'_> {
        if !x.is_finite() || (x.fract() == 0.0 && x.abs() < 2f64.powi(53)) {
            return self.put(Big::of(x));
        }
        let text = format!("{:e}", x);
        let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
        let exponent: i64 = exponent.parse().unwrap_or(0);
        let negative = mantissa.starts_with('-');
        let digits: String = mantissa.chars().filter(|c| c.is_ascii_digit()).collect();
        let decimals = mantissa.split_once('.').map_or(0, |(_, f)| f.len()) as i64;
        let n: BigInt = digits.parse().unwrap_or_default();
        let n = if negative { -n } else { n };
        // x = n 10^(exponent - decimals).
        let k = exponent - decimals;
        let ten = BigInt::from(10).pow(k.unsigned_abs() as u32);
        let exact = if k >= 0 {
            Big::point(Dyadic { m: n * ten, e: 0 })
        } else {
            let num = Big::point(Dyadic { m: n, e: 0 });
            num.div(&Big::point(Dyadic { m: ten, e: 0 }), self.bits)
        };
        self.put(exact)
    }

    /// `pi / 180`: radians per degree.
    pub fn radians_per_degree(&self) -> Precise<'_> {
        let p = self.put(self.pi.clone());
        p / Precise::from(180.0)
    }

    fn get(&self, i: u32) -> Big {
        self.values.borrow()[i as usize].clone()
    }

    /// `sin` and `cos` of every angle in `x`: Taylor series about the
    /// lower end reduced by a multiple of `pi / 2`, with the remainder
    /// bounded, widened by the width (both are 1-Lipschitz).
    fn sin_cos(&self, x: &Big) -> (Big, Big) {
        let bits = self.bits + 16;
        let unit = || {
            Big(Some((
                Dyadic {
                    m: BigInt::from(-1),
                    e: 0,
                },
                Dyadic {
                    m: BigInt::one(),
                    e: 0,
                },
            )))
        };
        let (Some((lo, _)), Some(width)) = (x.0.as_ref(), x.radius(bits)) else {
            return (unit(), unit());
        };
        if lo.m.is_zero() && width.m.is_zero() {
            return (Big::of(0.0), Big::of(1.0));
        }
        // lo = k pi/2 + r, |r| <= pi/4 about.
        let half_pi = self.pi.mul(&Big::of(0.5), bits);
        let k = (lo.to_f64() / std::f64::consts::FRAC_PI_2).round();
        if !k.is_finite() || k.abs() > 1e15 {
            return (unit(), unit());
        }
        let r = Big::point(lo.clone()).add(&half_pi.mul(&Big::of(-k), bits), bits);
        let (s, c) = taylor(&r, bits);
        let (s, c) = match (k as i64).rem_euclid(4) {
            0 => (s, c),
            1 => (c, s.neg()),
            2 => (s.neg(), c.neg()),
            _ => (c.neg(), s),
        };
        let w = Dyadic {
            m: width.m,
            e: width.e + 1,
        };
        (s.widen(&w, bits), c.widen(&w, bits))
    }
}

/// `sin r`, `cos r` for `|r| <= 1`: the series to the term below `2^-bits`,
/// the rest bounded by the next term's size.
fn taylor(r: &Big, bits: u32) -> (Big, Big) {
    let (mut s, mut c) = (Big::of(0.0), Big::of(0.0));
    let mut term = Big::of(1.0); // r^n / n!
    let mut n = 0u32;
    loop {
        let slot = match n % 4 {
            0 => (&mut c, false),
            1 => (&mut s, false),
            2 => (&mut c, true),
            _ => (&mut s, true),
        };
        *slot.0 = if slot.1 {
            slot.0.add(&term.neg(), bits)
        } else {
            slot.0.add(&term, bits)
        };
        n += 1;
        term = term.mul(r, bits).div(&Big::of(f64::from(n)), bits);
        let small = term.0.as_ref().is_none_or(|(lo, hi)| {
            let size = lo.m.bits().max(hi.m.bits()) as i64 + lo.e.max(hi.e);
            size < -(bits as i64) - 4
        });
        if n > 4 && small {
            break;
        }
        if n > 10_000 {
            break;
        }
    }
    // The alternating tails are below the first omitted term, |term| <= 2^-bits.
    let tail = Dyadic {
        m: BigInt::one(),
        e: -(bits as i64),
    };
    (s.widen(&tail, bits), c.widen(&tail, bits))
}

/// A number of a [`Workspace`], or an exact `f64` made without one.
#[derive(Clone, Copy)]
pub enum Precise<'a> {
    /// Exactly this `f64`.
    Exact(f64),
    /// A value held by a workspace.
    Held(&'a Workspace, u32),
}

impl std::fmt::Debug for Precise<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (lo, hi) = self.ends();
        write!(f, "[{lo:e}, {hi:e}]")
    }
}

impl<'a> Precise<'a> {
    fn big(&self) -> Big {
        match *self {
            Precise::Exact(x) => Big::of(x),
            Precise::Held(w, i) => w.get(i),
        }
    }

    fn workspace(&self) -> Option<&'a Workspace> {
        match *self {
            Precise::Exact(_) => None,
            Precise::Held(w, _) => Some(w),
        }
    }

    /// `op` on two values; two exact `f64` whose result is not one give
    /// the whole line (a workspace is needed to hold it).
    fn binary(
        self,
        o: Precise<'a>,
        exact: fn(f64, f64) -> Option<f64>,
        op: fn(&Big, &Big, u32) -> Big,
    ) -> Precise<'a> {
        match self.workspace().or(o.workspace()) {
            Some(w) => w.put(op(&self.big(), &o.big(), w.bits)),
            None => {
                let (Precise::Exact(a), Precise::Exact(b)) = (self, o) else {
                    unreachable!("without a workspace both are exact");
                };
                Precise::Exact(exact(a, b).unwrap_or(f64::NAN))
            }
        }
    }
}

impl From<f64> for Precise<'_> {
    fn from(x: f64) -> Self {
        Precise::Exact(x)
    }
}

/// `f(a, b)` when it is exact in `f64` (checked with `fma`).
fn exact_sum(a: f64, b: f64) -> Option<f64> {
    let s = a + b;
    let bb = s - a;
    ((a - (s - bb)) + (b - bb) == 0.0).then_some(s)
}

fn exact_product(a: f64, b: f64) -> Option<f64> {
    let p = a * b;
    (a.mul_add(b, -p) == 0.0 && (p == 0.0 || p.abs() >= f64::MIN_POSITIVE)).then_some(p)
}

fn exact_quotient(a: f64, b: f64) -> Option<f64> {
    let q = a / b;
    (q.is_finite() && q.mul_add(b, -a) == 0.0 && (q == 0.0 || q.abs() >= f64::MIN_POSITIVE)).then_some(q)
}

impl<'a> Add for Precise<'a> {
    type Output = Precise<'a>;
    fn add(self, o: Precise<'a>) -> Precise<'a> {
        self.binary(o, exact_sum, |a, b, bits| a.add(b, bits))
    }
}

impl<'a> Sub for Precise<'a> {
    type Output = Precise<'a>;
    fn sub(self, o: Precise<'a>) -> Precise<'a> {
        self + (-o)
    }
}

impl<'a> Mul for Precise<'a> {
    type Output = Precise<'a>;
    fn mul(self, o: Precise<'a>) -> Precise<'a> {
        self.binary(o, exact_product, |a, b, bits| a.mul(b, bits))
    }
}

impl<'a> Div for Precise<'a> {
    type Output = Precise<'a>;
    fn div(self, o: Precise<'a>) -> Precise<'a> {
        self.binary(o, exact_quotient, |a, b, bits| a.div(b, bits))
    }
}

impl<'a> Neg for Precise<'a> {
    type Output = Precise<'a>;
    fn neg(self) -> Precise<'a> {
        match self {
            Precise::Exact(x) => Precise::Exact(-x),
            Precise::Held(w, i) => w.put(w.get(i).neg()),
        }
    }
}

impl Scalar for Precise<'_> {
    fn value(self) -> f64 {
        let (lo, hi) = self.ends();
        0.5 * lo + 0.5 * hi
    }

    fn sin_cos(self) -> (Self, Self) {
        match self {
            Precise::Exact(0.0) => (Precise::Exact(0.0), Precise::Exact(1.0)),
            // Only a workspace can hold the sine of another angle.
            Precise::Exact(_) => (Precise::Exact(f64::NAN), Precise::Exact(f64::NAN)),
            Precise::Held(w, i) => {
                let (s, c) = w.sin_cos(&w.get(i));
                (w.put(s), w.put(c))
            }
        }
    }
}

impl Enclosure for Precise<'_> {
    fn sign(self) -> Option<i8> {
        match self {
            Precise::Exact(x) if x.is_nan() => None,
            Precise::Exact(x) => Some(if x > 0.0 {
                1
            } else if x < 0.0 {
                -1
            } else {
                0
            }),
            Precise::Held(w, i) => w.get(i).sign(),
        }
    }

    fn hull(self, o: Self) -> Self {
        let w = self.workspace().or(o.workspace());
        let (a, b) = (self.big(), o.big());
        let joined = match (a.0, b.0) {
            (Some((p, q)), Some((r, s))) => Big(Some((
                if p.cmp(&r) == Ordering::Less { p } else { r },
                if q.cmp(&s) == Ordering::Greater { q } else { s },
            ))),
            _ => Big(None),
        };
        match w {
            Some(w) => w.put(joined),
            None => match joined.0 {
                Some((lo, hi)) if lo == hi => Precise::Exact(lo.to_f64()),
                _ => Precise::Exact(f64::NAN),
            },
        }
    }

    fn ends(self) -> (f64, f64) {
        match self.big().0 {
            Some((lo, hi)) => (lo.to_f64_outward(false), hi.to_f64_outward(true)),
            None => (f64::NEG_INFINITY, f64::INFINITY),
        }
    }

    fn magnitude(self) -> f64 {
        let (lo, hi) = self.ends();
        lo.abs().max(hi.abs())
    }
}

impl<'w> Numbers for &'w Workspace {
    type N = Precise<'w>;

    fn dyadic(&self, c: u128, e: i32) -> Precise<'w> {
        self.put(Big::point(Dyadic {
            m: BigInt::from(c),
            e: i64::from(e),
        }))
    }

    fn hull(&self, lo: Precise<'w>, hi: Precise<'w>) -> Precise<'w> {
        lo.hull(hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pi_and_the_sine_of_one_degree_agree_with_mpmath() {
        let w = Workspace::new(200);
        // pi and sin(1 degree), cos(1 degree) to 40 digits: mpmath 1.3.0, mp.dps = 60.
        let p = w.put(w.pi.clone());
        let (lo, hi) = p.ends();
        assert!(lo <= std::f64::consts::PI && std::f64::consts::PI <= hi);
        let one_degree = w.radians_per_degree();
        let (s, c) = one_degree.sin_cos();
        // sin: 0.01745240643728351281941897851631619247225, cos: 0.9998476951563912391570115588139148516927
        let sd = s - w.decimal(0.017_452_406_437_283_51);
        let cd = c - w.decimal(0.9998476951563913);
        assert!(sd.magnitude() < 3e-18, "{sd:?}");
        assert!(cd.magnitude() < 2e-16, "{cd:?}");
        // The width is far below f64's.
        let (a, b) = s.ends();
        assert!(b - a <= 2.0 * f64::EPSILON * 0.0175, "{s:?}");
        // Exact zero stays exact.
        assert_eq!((w.decimal(0.0) * s).sign(), Some(0));
        assert_eq!(Precise::from(0.0).sin_cos().1.sign(), Some(1));
    }

    #[test]
    fn decimals_are_read_as_written() {
        let w = Workspace::new(128);
        // 0.1 * 10 - 1 is exactly zero for the decimal (not for the f64).
        let x = w.decimal(0.1) * Precise::from(10.0) - Precise::from(1.0);
        let (lo, hi) = x.ends();
        assert!(lo <= 0.0 && hi >= 0.0 && hi - lo < 1e-36, "{x:?}");
        // The f64 0.1 is not the decimal: 10 times it is above 1.
        let y = Precise::from(0.1) * w.decimal(10.0) - Precise::from(1.0);
        assert_eq!(y.sign(), Some(1));
    }
}
