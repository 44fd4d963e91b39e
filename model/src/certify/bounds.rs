//! Intervals of `f64` with outward rounding: every operation's result
//! encloses the exact result for every pair of numbers the operands
//! enclose. Exact results stay points (the rounding error of each
//! operation is found exactly, by `fma` and Knuth's two-sum), so exact
//! zeros, such as the trail of a bicycle without one, stay exactly zero.

use super::Enclosure;
use crate::scalar::Scalar;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// An interval `[lo, hi]` of `f64`; infinite ends when nothing is known.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

const WHOLE: Bounds = Bounds {
    lo: f64::NEG_INFINITY,
    hi: f64::INFINITY,
};

/// The next `f64` above `x` (finite `x`).
pub(crate) fn up(x: f64) -> f64 {
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let bits = x.to_bits();
    f64::from_bits(if x > 0.0 { bits + 1 } else { bits - 1 })
}

/// The next `f64` below `x`.
pub(crate) fn down(x: f64) -> f64 {
    -up(-x)
}

/// `[x, x]` moved outward by the sign of its rounding error `e` (`x + e`
/// is the exact value).
fn rounded(x: f64, e: f64) -> (f64, f64) {
    if !x.is_finite() || !e.is_finite() {
        (f64::NEG_INFINITY, f64::INFINITY)
    } else if e > 0.0 {
        (x, up(x))
    } else if e < 0.0 {
        (down(x), x)
    } else {
        (x, x)
    }
}

fn sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    rounded(s, e)
}

/// `a b` rounded down (`up_` false) or up: the rounded product moved one
/// place outward (exact for a zero factor). Cheaper than finding the
/// error exactly, which without a hardware `fma` costs a library call.
fn product_toward(a: f64, b: f64, up_: bool) -> f64 {
    let p = a * b;
    if a == 0.0 || b == 0.0 {
        return 0.0;
    }
    if p.is_nan() {
        return p;
    }
    if up_ {
        up(p)
    } else {
        down(p)
    }
}

/// `a / b` rounded down or up, likewise (exact for a zero dividend).
fn quotient_toward(a: f64, b: f64, up_: bool) -> f64 {
    let q = a / b;
    if a == 0.0 || q.is_nan() {
        return q;
    }
    if up_ {
        up(q)
    } else {
        down(q)
    }
}

impl Bounds {
    /// The point `x`.
    pub fn point(x: f64) -> Bounds {
        Bounds { lo: x, hi: x }
    }

    /// `x` and its neighbours: an enclosure of every real number that
    /// rounds to `x` (a decimal as written, read into `x`). Integers are
    /// taken as exact.
    pub fn around(x: f64) -> Bounds {
        if x.fract() == 0.0 && x.abs() < 2f64.powi(53) {
            Bounds::point(x)
        } else {
            Bounds {
                lo: down(x),
                hi: up(x),
            }
        }
    }

    /// `c 2^e`, enclosed.
    pub fn dyadic(c: u128, e: i32) -> Bounds {
        let x = c as f64;
        let (lo, hi) = if x as u128 == c { (x, x) } else { (down(x), up(x)) };
        let scale = |y: f64| crate::certify::ldexp(y, e);
        Bounds {
            lo: scale(lo),
            hi: scale(hi),
        }
    }

    fn from_pairs(pairs: [(f64, f64); 4]) -> Bounds {
        let lo = pairs.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
        let hi = pairs.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        if lo.is_nan() || hi.is_nan() {
            WHOLE
        } else {
            Bounds { lo, hi }
        }
    }

    fn is_whole(&self) -> bool {
        !self.lo.is_finite() || !self.hi.is_finite()
    }

    /// `sin` and `cos` of every angle enclosed: the library's values at
    /// the midpoint, each within one unit in the last place (glibc's bound
    /// for both), widened by two units and by the half-width (both are
    /// 1-Lipschitz). The angle zero gives exactly 0 and 1.
    fn sin_cos_of(self) -> (Bounds, Bounds) {
        if self == Bounds::point(0.0) {
            return (Bounds::point(0.0), Bounds::point(1.0));
        }
        if self.is_whole() {
            let unit = Bounds { lo: -1.0, hi: 1.0 };
            return (unit, unit);
        }
        let mid = 0.5 * (self.lo + self.hi);
        let radius = up((self.hi - mid).max(mid - self.lo));
        let (s, c) = mid.sin_cos();
        let widen = |v: f64| {
            let slack = up(radius + 2.0 * f64::EPSILON * v.abs().max(f64::MIN_POSITIVE));
            Bounds {
                lo: down(v - slack).max(-1.0),
                hi: up(v + slack).min(1.0),
            }
        };
        (widen(s), widen(c))
    }
}

impl From<f64> for Bounds {
    fn from(x: f64) -> Bounds {
        Bounds::point(x)
    }
}

impl Add for Bounds {
    type Output = Bounds;
    fn add(self, o: Bounds) -> Bounds {
        let (lo, hi) = (sum(self.lo, o.lo).0, sum(self.hi, o.hi).1);
        if lo.is_nan() || hi.is_nan() {
            return WHOLE;
        }
        Bounds { lo, hi }
    }
}

impl Neg for Bounds {
    type Output = Bounds;
    fn neg(self) -> Bounds {
        Bounds {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Sub for Bounds {
    type Output = Bounds;
    fn sub(self, o: Bounds) -> Bounds {
        self + (-o)
    }
}

impl Mul for Bounds {
    type Output = Bounds;
    fn mul(self, o: Bounds) -> Bounds {
        if self.is_whole() || o.is_whole() {
            return WHOLE;
        }
        // By a power of two: exact, unless it leaves the normal range.
        for (x, y) in [(self, o), (o, self)] {
            if y.lo == y.hi && y.lo > 0.0 && y.lo.to_bits() & ((1u64 << 52) - 1) == 0 {
                let (lo, hi) = (x.lo * y.lo, x.hi * y.lo);
                let normal = |v: f64| v == 0.0 || (v.is_finite() && v.abs() >= f64::MIN_POSITIVE);
                if normal(lo) && normal(hi) {
                    return Bounds { lo, hi };
                }
            }
        }
        let (a, b) = (self, o);
        // By the signs of the ends: two products instead of four.
        let ends = match (a.lo >= 0.0, a.hi <= 0.0, b.lo >= 0.0, b.hi <= 0.0) {
            (true, _, true, _) => Some((a.lo, b.lo, a.hi, b.hi)),
            (_, true, _, true) => Some((a.hi, b.hi, a.lo, b.lo)),
            (true, _, _, true) => Some((a.hi, b.lo, a.lo, b.hi)),
            (_, true, true, _) => Some((a.lo, b.hi, a.hi, b.lo)),
            _ => None,
        };
        if let Some((p, q, r, s)) = ends {
            let (lo, hi) = (product_toward(p, q, false), product_toward(r, s, true));
            return if lo.is_nan() || hi.is_nan() {
                WHOLE
            } else {
                Bounds { lo, hi }
            };
        }
        let pair = |x: f64, y: f64| (product_toward(x, y, false), product_toward(x, y, true));
        Bounds::from_pairs([
            pair(a.lo, b.lo),
            pair(a.lo, b.hi),
            pair(a.hi, b.lo),
            pair(a.hi, b.hi),
        ])
    }
}

impl Div for Bounds {
    type Output = Bounds;
    fn div(self, o: Bounds) -> Bounds {
        if self.is_whole() || o.is_whole() || (o.lo <= 0.0 && o.hi >= 0.0) {
            return WHOLE;
        }
        let (a, b) = (self, o);
        // b has one sign: a / b is monotone in each end.
        let (lo, hi) = match (b.lo > 0.0, a.lo >= 0.0, a.hi <= 0.0) {
            (true, true, _) => ((a.lo, b.hi), (a.hi, b.lo)),
            (true, _, true) => ((a.lo, b.lo), (a.hi, b.hi)),
            (true, _, _) => ((a.lo, b.lo), (a.hi, b.lo)),
            (false, true, _) => ((a.hi, b.hi), (a.lo, b.lo)),
            (false, _, true) => ((a.hi, b.lo), (a.lo, b.hi)),
            (false, _, _) => ((a.hi, b.hi), (a.lo, b.hi)),
        };
        let (lo, hi) = (
            quotient_toward(lo.0, lo.1, false),
            quotient_toward(hi.0, hi.1, true),
        );
        if lo.is_nan() || hi.is_nan() {
            return WHOLE;
        }
        Bounds { lo, hi }
    }
}

impl Scalar for Bounds {
    fn value(self) -> f64 {
        0.5 * self.lo + 0.5 * self.hi
    }

    fn sin_cos(self) -> (Bounds, Bounds) {
        self.sin_cos_of()
    }
}

impl Enclosure for Bounds {
    fn sign(self) -> Option<i8> {
        if self.lo > 0.0 {
            Some(1)
        } else if self.hi < 0.0 {
            Some(-1)
        } else if self.lo == 0.0 && self.hi == 0.0 {
            Some(0)
        } else {
            None
        }
    }

    fn hull(self, o: Bounds) -> Bounds {
        Bounds {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    fn ends(self) -> (f64, f64) {
        (self.lo, self.hi)
    }

    fn magnitude(self) -> f64 {
        self.lo.abs().max(self.hi.abs())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outward_rounding_encloses_the_exact_results() {
        let third = Bounds::from(1.0) / Bounds::from(3.0);
        assert!(third.lo < third.hi && third.hi - third.lo <= 2.0 * f64::EPSILON);
        // 3 * [1/3] must contain 1.
        let one = third * Bounds::from(3.0);
        assert!(one.lo <= 1.0 && one.hi >= 1.0 && one.lo < one.hi);
        // Exact operations stay points; 0.1 + 0.2 does not.
        assert_eq!(Bounds::from(0.5) + Bounds::from(0.25), Bounds::point(0.75));
        let q = Bounds::from(-1.0) / Bounds { lo: 2.0, hi: 4.0 };
        assert!(q.lo <= -0.5 && q.hi >= -0.25 && q.hi < 0.0, "{q:?}");
        let s = Bounds::from(0.1) + Bounds::from(0.2);
        assert!(s.lo < s.hi && s.lo <= 0.30000000000000004 && s.hi >= 0.30000000000000004);
        assert_eq!((Bounds::from(0.0) * Bounds::around(0.1)).sign(), Some(0));
        assert_eq!((Bounds::around(0.1) - Bounds::around(0.1)).sign(), None);
        assert!((Bounds::from(1.0) / Bounds { lo: -1.0, hi: 1.0 }).is_whole());
    }

    #[test]
    fn sine_and_cosine_enclose_high_precision_values() {
        // sin(1), cos(1) to 20 digits (mpmath 1.3.0, mp.dps = 30).
        let (s, c) = Bounds::around(1.0).sin_cos();
        // 0.84147098480789650665, 0.54030230586813971740: the nearest f64.
        let (s0, c0) = (0.841_470_984_807_896_5_f64, 0.540_302_305_868_139_8_f64);
        assert!(s.lo <= s0 && s0 <= s.hi && s.hi - s.lo < 1e-15);
        assert!(c.lo <= c0 && c0 <= c.hi && c.hi - c.lo < 1e-15);
        assert_eq!(
            Bounds::point(0.0).sin_cos(),
            (Bounds::point(0.0), Bounds::point(1.0))
        );
    }
}
