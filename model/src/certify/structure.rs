//! The crossing structure from enclosed coefficients: every sign it needs
//! decided for every polynomial the enclosures hold, or the speeds where
//! that fails.
//!
//! The positive roots of all polynomials of the Routh sequence are isolated
//! at once, as the roots of their product, by Descartes' rule with bisection
//! (Vincent–Collins–Akritas) on enclosed coefficients: a count of sign
//! variations is used only when it is the same for every sign the
//! enclosures allow, so an interval with no variation holds no root and one
//! with a single variation exactly one simple root, of every polynomial
//! enclosed. A simple root of the product is a simple root of exactly one
//! factor; which one, and the signs the crossings there depend on (`D/B`,
//! `a(n-1)`), are evaluated on the isolating interval, halved until they are
//! certain. Coinciding roots (weave and capsize at one speed, two crossings
//! merging, a double zero eigenvalue) cannot be isolated: past
//! [`MAX_DEPTH`] halvings their speeds are reported as undecided.

use super::{ldexp, Enclosure, Numbers};
use crate::hurwitz::{routh_sequence, sweep, zero_structure, Breakpoint, Hurwitz};
use crate::system::{eval, SpeedPolynomial};
use arrayvec::ArrayVec;

/// The deepest halving of the root bound: `2^-120` of it is below `1e-36`.
pub const MAX_DEPTH: u32 = 120;

/// A polynomial with enclosed coefficients, ascending; the product of the
/// sequence has degree at most 14.
type Poly<N> = ArrayVec<N, 16>;

/// What could not be decided.
#[derive(Clone, Debug, PartialEq)]
pub enum Undecided {
    /// A coefficient's enclosure holds zero and other numbers, or a speed
    /// is not certain to [`SPEED_TOLERANCE`]: more precision may decide.
    Coefficient,
    /// Speed intervals (base units) in which the roots could not be told
    /// apart or a sign at one could not be decided.
    Speeds(Vec<(f64, f64)>),
}

/// A decided breakpoint: which polynomial of the sequence changes sign,
/// the signs its crossings depend on, and its isolating interval
/// `(c / 2^d, (c + 1) / 2^d)` of `y`.
#[derive(Clone, Copy, Debug)]
struct Decided {
    k: usize,
    w2_sign: i8,
    lower: i8,
    c: u128,
    d: u32,
}

/// The seven criteria reduced for root finding: each without its lowest
/// power of `V` (positive for `V > 0`), in `x = V^2` when every one is even,
/// and scaled to `x = 2^bound y` with `y` in `(0, 1)`.
struct Reduced<N> {
    polys: [Poly<N>; 7],
    even: bool,
    bound: i32,
}

fn degree<N>(p: &Poly<N>) -> usize {
    p.len().saturating_sub(1)
}

/// `p(y)` by Horner's rule.
fn horner<N: Enclosure>(p: &Poly<N>, y: N) -> N {
    p.iter().rev().fold(N::from(0.0), |acc, &c| acc * y + c)
}

impl<N: Enclosure> Reduced<N> {
    fn new<W: Numbers<N = N>>(w: &W, criteria: &[[N; 7]; 7], sequence: &[usize]) -> Reduced<N> {
        let stripped: [Poly<N>; 7] = criteria.each_ref().map(|p| {
            let lo = p.iter().position(|c| c.sign() != Some(0));
            let hi = p.iter().rposition(|c| c.sign() != Some(0));
            match (lo, hi) {
                (Some(lo), Some(hi)) => p[lo..=hi].iter().copied().collect(),
                _ => Poly::new(),
            }
        });
        let even = stripped
            .iter()
            .all(|p| p.iter().skip(1).step_by(2).all(|c| c.sign() == Some(0)));
        let polys = stripped.map(|p| match even {
            true => p.iter().step_by(2).copied().collect(),
            false => p,
        });
        // Fujiwara's bound on the roots' moduli, as a power of two.
        let mut e = f64::NEG_INFINITY;
        for p in sequence.iter().map(|&k| &polys[k]) {
            let n = degree(p);
            if n == 0 {
                continue;
            }
            let (lo, hi) = p[n].ends();
            let lead = lo.abs().min(hi.abs());
            for (i, c) in p[..n].iter().enumerate() {
                e = e.max((c.magnitude() / lead).log2() / (n - i) as f64);
            }
        }
        let bound = if e.is_finite() { e.ceil() as i32 + 2 } else { 0 };
        // c_i 2^(bound i - k), k making the largest about one: one exact
        // scaling by a power of two each.
        let polys = polys.map(|p| {
            let top = p
                .iter()
                .enumerate()
                .map(|(i, c)| c.magnitude().log2() + (bound * i as i32) as f64)
                .fold(f64::NEG_INFINITY, f64::max);
            let k = if top.is_finite() { top.floor() as i32 } else { 0 };
            p.iter()
                .enumerate()
                .map(|(i, &c)| match c.sign() {
                    Some(0) => c,
                    _ => c * w.dyadic(1, bound * i as i32 - k),
                })
                .collect()
        });
        Reduced { polys, even, bound }
    }

    /// The speed (base units) at `y = c / 2^d`, to rounding.
    fn value(&self, c: u128, d: u32) -> f64 {
        let x = ldexp(c as f64, self.bound - d as i32);
        if self.even {
            x.sqrt()
        } else {
            x
        }
    }

    /// The speed at `y = c / 2^d`, rounded down or up.
    fn speed(&self, c: u128, d: u32, up: bool) -> f64 {
        let v = self.value(c, d);
        let slack = 4.0 * f64::EPSILON * v;
        if up {
            v + slack
        } else {
            (v - slack).max(0.0)
        }
    }
}

/// Sign variations of `p`'s coefficients if the same for every sign its
/// enclosures allow (an undecided one may be positive, negative or zero).
fn variations<N: Enclosure>(p: &Poly<N>) -> Option<usize> {
    // Fewest: undecided terms skipped (inserting a term never removes a
    // variation). Most: by dynamic programming over the sign of the last
    // nonzero term, `best[1]` ending positive, `best[0]` negative.
    let (mut fewest, mut last) = (0usize, 0i8);
    let mut best: [Option<usize>; 2] = [None, None];
    let mut empty = true;
    let mut certain = true;
    for c in p {
        let s = c.sign();
        let choices: &[i8] = match s {
            Some(0) => continue,
            Some(1) => &[1],
            Some(_) => &[-1],
            None => &[1, -1],
        };
        if let Some(s) = s {
            if last != 0 && s != last {
                fewest += 1;
            }
            last = s;
        } else {
            certain = false;
        }
        let previous = best;
        let mut next: [Option<usize>; 2] = if s.is_none() { previous } else { [None, None] };
        for &ch in choices {
            let slot = usize::from(ch > 0);
            let reach = [
                previous[slot],
                previous[1 - slot].map(|v| v + 1),
                empty.then_some(0),
            ];
            next[slot] = next[slot].max(reach.into_iter().flatten().max());
        }
        best = next;
        empty &= s.is_none();
    }
    let most = best.iter().flatten().copied().max().unwrap_or(0);
    (certain || most == fewest).then_some(fewest)
}

/// `p(y + 1)`.
fn shift_one<N: Enclosure>(p: &mut Poly<N>) {
    let n = p.len();
    for i in 0..n {
        for j in (i..n.saturating_sub(1)).rev() {
            p[j] = p[j] + p[j + 1];
        }
    }
}

/// Variations of `(1 + y)^n p(1 / (1 + y))`: the roots in `(0, 1)`, if certain.
fn roots01<N: Enclosure>(p: &Poly<N>) -> Option<usize> {
    let mut t: Poly<N> = p.iter().rev().copied().collect();
    shift_one(&mut t);
    variations(&t)
}

/// `2^n p(y / 2)`: exact.
fn halve<W: Numbers>(w: &W, p: &Poly<W::N>) -> Poly<W::N> {
    let n = degree(p) as i32;
    p.iter()
        .enumerate()
        .map(|(i, &c)| c * w.dyadic(1, n - i as i32))
        .collect()
}

/// An interval `(c / 2^d, (c + 1) / 2^d)` of `y`, as `(c, d)`.
type Dyadics = Vec<(u128, u32)>;

/// Isolating intervals of the roots of `q` in `(0, 1)`, and the intervals
/// that could not be resolved.
fn isolate<W: Numbers>(w: &W, q: Poly<W::N>, max_depth: u32) -> (Dyadics, Dyadics) {
    let (mut found, mut open) = (Vec::new(), Vec::new());
    let mut stack = vec![(q, 0u128, 0u32)];
    while let Some((p, c, d)) = stack.pop() {
        match roots01(&p) {
            Some(0) => continue,
            Some(1) => {
                found.push((c, d));
                continue;
            }
            _ => {}
        }
        let left = halve(w, &p);
        // The split point must certainly not be a root.
        let mid = left.iter().fold(W::N::from(0.0), |acc, &x| acc + x);
        if d >= max_depth || !matches!(mid.sign(), Some(1) | Some(-1)) {
            open.push((c, d));
            continue;
        }
        let mut right = left.clone();
        shift_one(&mut right);
        stack.push((right, 2 * c + 1, d + 1));
        stack.push((left, 2 * c, d + 1));
    }
    found.sort_by_key(|&(c, d)| c << (127 - d));
    (found, open)
}

/// The problem [`decide`] solves: the seven criteria's enclosures (`A`..`E`,
/// (4.6), (4.7a), coefficients ascending in `V`) and how to treat them.
pub struct Problem<'a, N> {
    /// The enclosures.
    pub criteria: [[N; 7]; 7],
    /// Take a coefficient whose enclosure holds zero as zero (high
    /// precision: the structural zeros of the primitive bicycles); else it
    /// leaves the structure undecided.
    pub zero_if_unsure: bool,
    /// The deepest halving of the root bound.
    pub max_depth: u32,
    /// The criteria in `f64`, for `w` at the crossings.
    pub frequencies: &'a [SpeedPolynomial; 7],
    /// The rounded analysis, kept when the certified structure agrees with it.
    pub rounded: &'a Hurwitz,
}

/// Decides the crossing structure: the rounded analysis if it has the
/// certified structure (the same zeros, intervals and crossings, each speed
/// inside its certified enclosure), else the certified analysis with its
/// speeds refined as far as the enclosures allow; and whether it was the
/// rounded one.
pub fn decide<W: Numbers>(w: &W, problem: Problem<'_, W::N>) -> Result<(Hurwitz, bool), Undecided> {
    let mut criteria = problem.criteria;
    for c in criteria.as_flattened_mut() {
        match c.sign() {
            None if problem.zero_if_unsure => *c = W::N::from(0.0),
            None => return Err(Undecided::Coefficient),
            _ => {}
        }
    }
    let zero = criteria.each_ref().map(|p| p.iter().all(|c| c.sign() == Some(0)));
    let (identically_zero, zero_eigenvalues) = zero_structure(zero);
    let (sequence, oscillation) = routh_sequence(zero_eigenvalues);
    let n = 4 - zero_eigenvalues;
    let mut hurwitz = Hurwitz {
        identically_zero,
        zero_eigenvalues,
        intervals: ArrayVec::new(),
        crossings: ArrayVec::new(),
    };
    if sequence.iter().any(|&k| zero[k]) {
        let same = *problem.rounded == hurwitz;
        return Ok((if same { problem.rounded.clone() } else { hurwitz }, same));
    }
    let reduced = Reduced::new(w, &criteria, &sequence);
    let mut product: Poly<W::N> = ArrayVec::from_iter([W::N::from(1.0)]);
    for &k in &sequence {
        product = multiply(&product, &reduced.polys[k]);
    }
    let (found, open) = isolate(w, product, problem.max_depth);
    let mut undecided: Vec<(f64, f64)> = open.iter().map(|&(c, d)| span(&reduced, c, d)).collect();
    let mut decided = Vec::new();
    for (c, d) in found {
        match classify(w, &reduced, &sequence, n, oscillation, (c, d), problem.max_depth) {
            Ok(b) => decided.push(b),
            Err(s) => undecided.push(s),
        }
    }
    if !undecided.is_empty() {
        undecided.sort_by(|a, b| a.0.total_cmp(&b.0));
        return Err(Undecided::Speeds(undecided));
    }
    let start: ArrayVec<i8, 5> = sequence
        .iter()
        .map(|&k| reduced.polys[k][0].sign().unwrap_or(0))
        .collect();
    let structure = |speeds: &[f64]| -> Hurwitz {
        let breakpoints: Vec<Breakpoint> = decided
            .iter()
            .zip(speeds)
            .map(|(b, &speed)| {
                let mut changes = [false; 5];
                changes[b.k] = true;
                Breakpoint {
                    speed,
                    changes,
                    w2_sign: b.w2_sign,
                    // w^2 in f64 for the frequency (0 where rounding
                    // leaves it without the sign the enclosures certify).
                    w2: oscillation.map_or(0.0, |(_, num, den)| {
                        let w2 =
                            eval(&problem.frequencies[num], speed) / eval(&problem.frequencies[den], speed);
                        if w2.is_finite() && w2 > 0.0 {
                            w2
                        } else {
                            0.0
                        }
                    }),
                    lower: b.lower,
                }
            })
            .collect();
        let (intervals, crossings) = sweep(&start, n, oscillation, zero_eigenvalues == 0, &breakpoints);
        Hurwitz {
            intervals,
            crossings,
            ..hurwitz.clone()
        }
    };
    let middles: Vec<f64> = decided
        .iter()
        .map(|b| reduced.value(2 * b.c + 1, b.d + 1))
        .collect();
    // A rounded speed stands for breakpoint i if the root is certainly
    // within SPEED_TOLERANCE of it.
    let near = |x: f64, i: usize| brackets(w, &reduced, &sequence, decided[i], x);
    if agrees(problem.rounded, &structure(&middles), &middles, near) {
        return Ok((problem.rounded.clone(), true));
    }
    let mut speeds = Vec::new();
    for b in &decided {
        let (speed, lo, hi) = refine(w, &reduced, &sequence, *b);
        if hi - lo > SPEED_TOLERANCE * speed && !problem.zero_if_unsure {
            return Err(Undecided::Coefficient);
        }
        speeds.push(speed);
    }
    hurwitz = structure(&speeds);
    Ok((hurwitz, false))
}

/// How close (relative) a reported speed is certain to be to the exact one.
pub const SPEED_TOLERANCE: f64 = 1e-12;

/// Whether the root of breakpoint `b` is certainly within
/// [`SPEED_TOLERANCE`] of the speed `v`: the polynomial changing sign there
/// has certain, opposite signs on either side of `v`.
fn brackets<W: Numbers>(w: &W, r: &Reduced<W::N>, sequence: &[usize], b: Decided, v: f64) -> bool {
    let k = sequence[b.k];
    let at = |v: f64| {
        let x = if r.even { v * v } else { v };
        let (c, e) = decompose(ldexp(x, -r.bound));
        horner(&r.polys[k], w.dyadic(c, e)).sign().filter(|s| *s != 0)
    };
    let (lo, hi) = (v * (1.0 - SPEED_TOLERANCE), v * (1.0 + SPEED_TOLERANCE));
    matches!((at(lo), at(hi)), (Some(a), Some(b)) if a != b)
}

/// `x = c 2^e` exactly, for finite `x >= 0`.
fn decompose(x: f64) -> (u128, i32) {
    if x == 0.0 {
        return (0, 0);
    }
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let frac = bits & ((1u64 << 52) - 1);
    match exp {
        0 => (u128::from(frac), -1074),
        _ => (u128::from(frac | (1u64 << 52)), exp - 1075),
    }
}

/// Whether `rounded` has the structure `certified`: the same zeros,
/// intervals and crossings, each speed `near` the breakpoint (by its
/// position in `speeds`) in its place.
fn agrees(rounded: &Hurwitz, certified: &Hurwitz, speeds: &[f64], near: impl Fn(f64, usize) -> bool) -> bool {
    let c = certified;
    let inside = |x: f64, y: f64| x == y || speeds.iter().position(|s| *s == y).is_some_and(|i| near(x, i));
    rounded.identically_zero == c.identically_zero
        && rounded.zero_eigenvalues == c.zero_eigenvalues
        && rounded.intervals.len() == c.intervals.len()
        && rounded.crossings.len() == c.crossings.len()
        && rounded.intervals.iter().zip(&c.intervals).all(|(a, b)| {
            inside(a.low, b.low)
                && match (a.high, b.high) {
                    (Some(x), Some(y)) => inside(x, y),
                    (None, None) => true,
                    _ => false,
                }
        })
        && rounded
            .crossings
            .iter()
            .zip(&c.crossings)
            .all(|(a, b)| a.mode == b.mode && a.direction == b.direction && inside(a.speed, b.speed))
}

fn multiply<N: Enclosure>(a: &Poly<N>, b: &Poly<N>) -> Poly<N> {
    if a.is_empty() || b.is_empty() {
        return Poly::new();
    }
    let mut out: Poly<N> = (0..a.len() + b.len() - 1).map(|_| N::from(0.0)).collect();
    for (i, &x) in a.iter().enumerate() {
        for (j, &y) in b.iter().enumerate() {
            out[i + j] = out[i + j] + x * y;
        }
    }
    out
}

/// The speeds (base units) of `(c / 2^d, (c + 1) / 2^d)`.
fn span<N: Enclosure>(r: &Reduced<N>, c: u128, d: u32) -> (f64, f64) {
    (r.speed(c, d, false), r.speed(c + 1, d, true))
}

/// The signs of the sequence's polynomials at `y = c / 2^d`, if all certain.
fn signs_at<W: Numbers>(w: &W, r: &Reduced<W::N>, sequence: &[usize], c: u128, d: u32) -> Option<[i8; 5]> {
    let y = w.dyadic(c, -(d as i32));
    let mut out = [0i8; 5];
    for (slot, &k) in out.iter_mut().zip(sequence) {
        *slot = horner(&r.polys[k], y).sign().filter(|s| *s != 0)?;
    }
    Some(out)
}

/// The sign of criterion `k` on the whole interval, if certain (0 when it
/// vanishes identically).
fn sign_on<W: Numbers>(w: &W, r: &Reduced<W::N>, k: usize, c: u128, d: u32) -> Option<i8> {
    if r.polys[k].is_empty() {
        return Some(0);
    }
    let y = w.hull(w.dyadic(c, -(d as i32)), w.dyadic(c + 1, -(d as i32)));
    horner(&r.polys[k], y).sign().filter(|s| *s != 0)
}

/// Halves `(c, d)` toward the root of sequence polynomial `k` (the only
/// one changing sign there), if the sign at the midpoint is certain.
fn halve_toward<W: Numbers>(
    w: &W,
    r: &Reduced<W::N>,
    sequence: &[usize],
    (c, d): (u128, u32),
) -> Option<(u128, u32)> {
    let mid = signs_at(w, r, sequence, 2 * c + 1, d + 1)?;
    let left = signs_at(w, r, sequence, c, d)?;
    let same = mid.iter().zip(&left).all(|(a, b)| a == b);
    Some(if same { (2 * c + 1, d + 1) } else { (2 * c, d + 1) })
}

/// The breakpoint isolated by `(c, d)`: which polynomial of the sequence
/// changes sign and the signs its crossings depend on, halving the
/// interval until they are certain; the undecided speeds otherwise.
fn classify<W: Numbers>(
    w: &W,
    r: &Reduced<W::N>,
    sequence: &[usize],
    n: usize,
    oscillation: Option<(usize, usize, usize)>,
    (mut c, mut d): (u128, u32),
    max_depth: u32,
) -> Result<Decided, (f64, f64)> {
    loop {
        if let Some((lo, hi)) = signs_at(w, r, sequence, c, d).zip(signs_at(w, r, sequence, c + 1, d)) {
            let changing: ArrayVec<usize, 5> = (0..sequence.len()).filter(|&i| lo[i] != hi[i]).collect();
            if changing.len() != 1 {
                return Err(span(r, c, d));
            }
            let k = changing[0];
            let w2 = match oscillation {
                Some((index, num, den)) if index == k => sign_on(w, r, num, c, d)
                    .zip(sign_on(w, r, den, c, d))
                    .map(|(a, b)| a * b),
                _ => Some(0),
            };
            // a(n-1), the coefficient before the last of a0 s^n + ... + an.
            let lower = if k == n {
                sign_on(w, r, n - 1, c, d)
            } else {
                Some(0)
            };
            if let (Some(w2_sign), Some(lower)) = (w2, lower) {
                return Ok(Decided {
                    k,
                    w2_sign,
                    lower,
                    c,
                    d,
                });
            }
        }
        if d >= max_depth {
            return Err(span(r, c, d));
        }
        (c, d) = halve_toward(w, r, sequence, (c, d)).ok_or_else(|| span(r, c, d))?;
    }
}

/// The speed of a decided breakpoint and the speeds certain to bound it,
/// its interval halved until its ends are adjacent in `f64` or the sign at
/// the midpoint is no longer certain.
fn refine<W: Numbers>(w: &W, r: &Reduced<W::N>, sequence: &[usize], b: Decided) -> (f64, f64, f64) {
    let (mut c, mut d) = (b.c, b.d);
    while d < 126 {
        let (lo, hi) = (r.value(c, d), r.value(c + 1, d));
        if hi - lo <= 2.0 * f64::EPSILON * hi {
            break;
        }
        match halve_toward(w, r, sequence, (c, d)) {
            Some(next) => (c, d) = next,
            None => break,
        }
    }
    let (lo, hi) = span(r, c, d);
    (r.value(2 * c + 1, d + 1), lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::certify::bounds::Bounds;
    use crate::certify::precise::Workspace;

    /// `A = 1, B = V, C = 2 + V^2, D = V + 4 V^3, E = e0 + 3 V^2` with
    /// their Hurwitz determinants (exact in `f64`): with `e0 = -1`, `E` and
    /// `BC - AD` both vanish at `V^2 = 1/3`, so a zero eigenvalue and the
    /// pair `+-i w` cross there at once (weave and capsize at one speed,
    /// exactly; at a speed no halving of the root bound reaches).
    fn criteria(e0: f64) -> [SpeedPolynomial; 7] {
        let mul = |a: &SpeedPolynomial, b: &SpeedPolynomial| {
            let mut out = [0.0; 7];
            for (i, x) in a.iter().enumerate() {
                for (j, y) in b.iter().enumerate() {
                    if i + j < 7 {
                        out[i + j] += x * y;
                    }
                }
            }
            out
        };
        let sub = |a: SpeedPolynomial, b: SpeedPolynomial| std::array::from_fn(|k| a[k] - b[k]);
        let a = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let b = [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let c = [2.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
        let d = [0.0, 1.0, 0.0, 4.0, 0.0, 0.0, 0.0];
        let e = [e0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0];
        let d2 = sub(mul(&b, &c), mul(&a, &d));
        let d3 = sub(
            sub(mul(&d2, &d), mul(&mul(&a, &d), &[0.0; 7])),
            mul(&mul(&b, &b), &e),
        );
        [a, b, c, d, e, d2, d3]
    }

    fn decided(e0: f64) -> Result<(Hurwitz, bool), Undecided> {
        let f = criteria(e0);
        let w = Workspace::new(256);
        let enclosed = f.map(|p| p.map(|x| w.decimal(x)));
        let rounded = crate::hurwitz::analyse(
            &crate::system::SpeedModel::new([[[[0.0; 2]; 2]; 3]; 3], [f[0], f[1], f[2], f[3], f[4]]).unwrap(),
        );
        decide(
            &&w,
            Problem {
                criteria: enclosed,
                zero_if_unsure: true,
                max_depth: MAX_DEPTH,
                frequencies: &f,
                rounded: &rounded,
            },
        )
    }

    #[test]
    fn coinciding_crossings_are_undecided_and_named_and_split_ones_are_decided() {
        let v = (1.0f64 / 3.0).sqrt();
        match decided(-1.0) {
            Err(Undecided::Speeds(s)) => {
                assert!(
                    s.iter().any(|&(lo, hi)| lo <= v && v <= hi && hi - lo < 1e-14),
                    "{s:?}"
                )
            }
            other => panic!("{other:?}"),
        }
        // E's root moved below by 2^-30: the real crossing first, then the pair.
        let (h, _) = decided(-1.0 + 2f64.powi(-30)).unwrap();
        let modes: Vec<&str> = h.crossings.iter().map(|c| c.mode.name()).collect();
        assert_eq!(modes, ["real", "oscillatory"], "{h:?}");
        assert!(h.crossings[0].speed < h.crossings[1].speed);
        assert!((h.crossings[1].speed - v).abs() < 1e-8, "{h:?}");
    }

    #[test]
    fn variations_are_counted_only_when_every_sign_agrees() {
        let p = |v: &[Bounds]| -> Poly<Bounds> { v.iter().copied().collect() };
        let (pos, neg, unsure) = (
            Bounds::point(1.0),
            Bounds::point(-1.0),
            Bounds { lo: -1.0, hi: 1.0 },
        );
        assert_eq!(variations(&p(&[pos, neg, pos])), Some(2));
        // An undecided term between two of one sign could add two.
        assert_eq!(variations(&p(&[pos, unsure, pos])), None);
        // Between two of opposite signs it cannot change the count.
        assert_eq!(variations(&p(&[pos, unsure, neg])), Some(1));
        assert_eq!(variations(&p(&[Bounds::point(0.0), pos])), Some(0));
    }
}
