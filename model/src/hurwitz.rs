//! The Routh–Hurwitz analysis in closed form, for any model whose
//! characteristic coefficients are polynomials in the speed `V`: the exact
//! stable speed intervals and every speed at which an eigenvalue crosses
//! the imaginary axis.
//!
//! For a characteristic polynomial `a0 s^n + a1 s^(n-1) + ... + an`
//! (`n = 4`: `A`..`E`) the number of eigenvalues in the right half plane is
//! the number of sign changes in the first column of Routh's array, whose
//! signs are those of `a0`, `a1`, `Delta2 a1`, `Delta3 Delta2`, `a4` with
//! the Hurwitz determinants `Delta2 = a1 a2 - a0 a3` (4.6) and
//! `Delta3 = Delta2 a3 - a1^2 a4` (4.7a). Each is a polynomial in `V`: its
//! positive roots are isolated exactly ([`crate::roots`]), so its sign on
//! every interval between roots is known without sampling, and so is the
//! count of unstable eigenvalues. The stable speeds are where that count is
//! zero.
//!
//! A *crossing* is a speed where an eigenvalue crosses the imaginary axis:
//! - *real*: a zero eigenvalue, at a sign change of `an` (`E`); the small
//!   eigenvalue is `s ~ -an / a(n-1)`, so it moves into the left half plane
//!   (*stabilizing*) when `an` turns to the sign of `a(n-1)`;
//! - *oscillatory*: a pair `+-i w`, at a sign change of `Delta3` where
//!   `w^2 = D/B > 0` (where `D/B < 0` the factor `s^2 + D/B` is a real pair
//!   `+-a` and nothing crosses). Its direction is the change of the unstable
//!   count across the speed: -2 stabilizing, +2 destabilizing.
//!
//! The weave speed is the lowest stabilizing oscillatory crossing, the
//! capsize speed the lowest destabilizing real one. If `E` vanishes for
//! every speed (the primitive bicycles), a zero eigenvalue persists at all
//! speeds: the bicycle is never asymptotically stable, and the crossings of
//! the other three eigenvalues are those of the cubic `A s^3 + ... + D`.

use crate::roots::{positive_roots, sign_near_zero, Roots};
use crate::system::{eval, SpeedModel, SpeedPolynomial};
use arrayvec::ArrayVec;

/// Most stable intervals, and most crossings, a model can have: its
/// criteria (`B` of degree 1, `BC - AD` 3, (4.7a) 6, `E` 4 in `V`) have at
/// most 14 positive roots between them.
pub const MAX_EVENTS: usize = 16;

/// Names of the criteria, as the thesis's program prints them: `A`..`E`,
/// `6` = `BC - AD` (4.6), `7` = `(BCD - AD^2 - B^2 E) / V^2` (4.7a; see
/// [`criteria`] for models with additions).
pub const CRITERIA: [&str; 7] = ["A", "B", "C", "D", "E", "6", "7"];

/// A speed interval `(low, high)`, `high = None` when unbounded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub low: f64,
    /// Upper end, or unbounded.
    pub high: Option<f64>,
}

impl Interval {
    /// Whether `v` lies strictly inside.
    pub fn contains(&self, v: f64) -> bool {
        v > self.low && self.high.is_none_or(|h| v < h)
    }
}

/// How an eigenvalue crosses the imaginary axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// A complex pair `+-i w` (weave-like).
    Oscillatory,
    /// A real eigenvalue through zero (capsize-like).
    Real,
}

impl Mode {
    /// `oscillatory` or `real`.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Oscillatory => "oscillatory",
            Mode::Real => "real",
        }
    }
}

/// Which way an eigenvalue crosses as the speed rises.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Into the left half plane.
    Stabilizing,
    /// Into the right half plane.
    Destabilizing,
}

impl Direction {
    /// `stabilizing` or `destabilizing`.
    pub fn name(self) -> &'static str {
        match self {
            Direction::Stabilizing => "stabilizing",
            Direction::Destabilizing => "destabilizing",
        }
    }
}

/// One crossing of the imaginary axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    /// The speed, base units.
    pub speed: f64,
    /// Oscillatory or real.
    pub mode: Mode,
    /// Stabilizing or destabilizing as the speed rises.
    pub direction: Direction,
    /// `w` of the pair `+-i w` (rad/s); 0 for a real crossing.
    pub frequency: f64,
}

/// The closed-form analysis of one model.
#[derive(Clone, Debug, PartialEq)]
pub struct Hurwitz {
    /// Criteria that vanish for every speed.
    pub identically_zero: ArrayVec<&'static str, 7>,
    /// Eigenvalues that are zero at every speed (`E`, then `D`, ...
    /// identically zero).
    pub zero_eigenvalues: usize,
    /// The stable speed intervals, base units.
    pub intervals: ArrayVec<Interval, MAX_EVENTS>,
    /// Every crossing at a positive speed, ascending.
    pub crossings: ArrayVec<Crossing, MAX_EVENTS>,
}

impl Hurwitz {
    /// The lowest stabilizing oscillatory crossing.
    pub fn weave_speed(&self) -> Option<f64> {
        self.first(Mode::Oscillatory, Direction::Stabilizing)
    }

    /// The lowest destabilizing real crossing.
    pub fn capsize_speed(&self) -> Option<f64> {
        self.first(Mode::Real, Direction::Destabilizing)
    }

    fn first(&self, mode: Mode, direction: Direction) -> Option<f64> {
        self.crossings
            .iter()
            .find(|c| c.mode == mode && c.direction == direction)
            .map(|c| c.speed)
    }

    /// Whether `v` is inside a stable interval.
    pub fn is_stable(&self, v: f64) -> bool {
        self.intervals.iter().any(|iv| iv.contains(v))
    }
}

/// The criteria at speed `v` as the thesis's program prints them: `A`,
/// `B`, `C`, `D`, `E`, `BC - AD`, and `(BCD - AD^2 - B^2 E) / V^p` with `p`
/// the power of `V` that divides it for every speed, at most 2 (2 for the
/// basic bicycle: the program's ROUTH7), so that it is finite at `V = 0`.
pub fn criteria(model: &SpeedModel, v: f64) -> [f64; 7] {
    let [a, b, c, d, e] = model.characteristic_at(v);
    let [d2, d3] = model.hurwitz();
    let (d2, d3) = (d2.as_slice(), d3.as_slice());
    let p = d3.iter().position(|x| *x != 0.0).unwrap_or(0).min(2);
    [a, b, c, d, e, eval(d2, v), eval(&d3[p..], v)]
}

/// Which criteria are violated: not positive, NaN included.
pub fn violated(values: &[f64; 7]) -> [bool; 7] {
    values.map(|x| x.is_nan() || x <= 0.0)
}

/// Signs of one polynomial between its positive roots.
struct Signs {
    roots: Roots,
    start: i8,
}

impl Signs {
    fn of(p: &SpeedPolynomial) -> Signs {
        Signs {
            roots: positive_roots(p),
            start: sign_near_zero(p),
        }
    }
}

/// The Routh sequence of a model with `zero_eigenvalues` zero eigenvalues
/// at every speed, as indices into [`CRITERIA`] (`A`..`E` 0..5, (4.6) 5,
/// (4.7a) 6), and the oscillation `(position in the sequence, numerator,
/// denominator)`: an oscillatory crossing is at a sign change of the
/// sequence's polynomial at that position, with `w^2 = a[num] / a[den]`.
///
/// `P(s) = s^z (a0 s^n + ... + an)`: the first column of Routh's array has
/// the signs of a0, a1, Delta2 a1, Delta3 Delta2, a4 (n = 4), of a0, a1,
/// Delta2 a1, a3 (n = 3), of a0, a1, a2 (n = 2); Delta2 is the same
/// polynomial for n = 3 and 4.
pub fn routh_sequence(zero_eigenvalues: usize) -> (ArrayVec<usize, 5>, Option<(usize, usize, usize)>) {
    match 4 - zero_eigenvalues.min(4) {
        4 => ([0, 1, 5, 6, 4].into(), Some((3, 3, 1))),
        3 => (ArrayVec::from_iter([0, 1, 5, 3]), Some((2, 2, 0))),
        2 => (ArrayVec::from_iter([0, 1, 2]), Some((1, 2, 0))),
        1 => (ArrayVec::from_iter([0, 1]), None),
        _ => (ArrayVec::from_iter([0]), None),
    }
}

/// A speed where polynomials of the Routh sequence change sign, with what
/// the crossings there depend on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Breakpoint {
    /// The speed, base units.
    pub speed: f64,
    /// Which polynomials of the sequence change sign there.
    pub changes: [bool; 5],
    /// The sign of `w^2 = a[num] / a[den]` there (the oscillation's).
    pub w2_sign: i8,
    /// `w^2` itself, for the frequency.
    pub w2: f64,
    /// The sign of `a(n-1)` there, the last coefficient but one.
    pub lower: i8,
}

/// The stable intervals and crossings from the signs of the Routh sequence
/// just above zero (`start`) and its breakpoints, ascending: the unstable
/// count between breakpoints from Routh's first column, zero in a stable
/// interval. Shared by the `f64` analysis and the certified one.
pub fn sweep(
    start: &[i8],
    n: usize,
    oscillation: Option<(usize, usize, usize)>,
    stable_possible: bool,
    breakpoints: &[Breakpoint],
) -> (ArrayVec<Interval, MAX_EVENTS>, ArrayVec<Crossing, MAX_EVENTS>) {
    let len = start.len();
    let mut current = [0i8; 5];
    current[..len].copy_from_slice(start);
    // counts[0]: below the first breakpoint; counts[i + 1]: just above breakpoint i.
    let mut counts: ArrayVec<usize, 33> = ArrayVec::new();
    counts.push(routh_count(&current[..len]));
    for b in breakpoints {
        for (slot, change) in current[..len].iter_mut().zip(b.changes) {
            if change {
                *slot *= -1;
            }
        }
        counts.push(routh_count(&current[..len]));
    }
    let mut intervals = ArrayVec::new();
    if stable_possible {
        for (i, &count) in counts.iter().enumerate() {
            if count == 0 {
                let low = if i == 0 { 0.0 } else { breakpoints[i - 1].speed };
                intervals.push(Interval {
                    low,
                    high: breakpoints.get(i).map(|b| b.speed),
                });
            }
        }
    }
    let mut crossings = ArrayVec::new();
    if n == 0 || len <= n {
        return (intervals, crossings);
    }
    // The sign of the last polynomial just above each breakpoint.
    let mut last = start[n];
    for (i, b) in breakpoints.iter().enumerate() {
        let change = counts[i + 1] as i64 - counts[i] as i64;
        let mut rest = change;
        if b.changes[n] {
            last = -last;
            // s ~ -an / a(n-1): stabilizing when an turns to a(n-1)'s sign.
            let direction = if b.lower != 0 {
                if (last > 0) == (b.lower > 0) {
                    Direction::Stabilizing
                } else {
                    Direction::Destabilizing
                }
            } else if change < 0 {
                Direction::Stabilizing
            } else {
                Direction::Destabilizing
            };
            rest -= if direction == Direction::Stabilizing {
                -1
            } else {
                1
            };
            crossings.push(Crossing {
                speed: b.speed,
                mode: Mode::Real,
                direction,
                frequency: 0.0,
            });
        }
        if let Some((index, _, _)) = oscillation {
            if b.changes[index] && b.w2_sign > 0 && rest != 0 {
                crossings.push(Crossing {
                    speed: b.speed,
                    mode: Mode::Oscillatory,
                    direction: if rest < 0 {
                        Direction::Stabilizing
                    } else {
                        Direction::Destabilizing
                    },
                    frequency: b.w2.sqrt(),
                });
            }
        }
    }
    (intervals, crossings)
}

/// The criteria identically zero, and the count of eigenvalues zero at
/// every speed (`E`, then `D`, ... identically zero), from which of the
/// seven criteria vanish.
pub fn zero_structure(zero: [bool; 7]) -> (ArrayVec<&'static str, 7>, usize) {
    let identically_zero = CRITERIA
        .iter()
        .zip(zero)
        .filter(|(_, z)| *z)
        .map(|(n, _)| *n)
        .collect();
    let zero_eigenvalues = zero[..5].iter().rev().take_while(|z| **z).count().min(4);
    (identically_zero, zero_eigenvalues)
}

/// The closed-form analysis of `model`. Allocates nothing.
pub fn analyse(model: &SpeedModel) -> Hurwitz {
    // Coefficients zero to rounding are exactly zero already (the model
    // cleans them when it is made).
    let criteria = model.criteria_polynomials();
    let zero = criteria.map(|p| p.iter().all(|c| *c == 0.0));
    let (identically_zero, zero_eigenvalues) = zero_structure(zero);
    let (sequence, oscillation) = routh_sequence(zero_eigenvalues);
    let n = 4 - zero_eigenvalues;
    let signs: ArrayVec<Signs, 5> = sequence.iter().map(|&k| Signs::of(&criteria[k])).collect();
    let degenerate = sequence.iter().any(|&k| zero[k]);

    // Breakpoints: every positive root of a polynomial of the sequence.
    let mut events: ArrayVec<(f64, usize, bool), 32> = ArrayVec::new();
    for (k, x) in signs.iter().enumerate() {
        events.extend(x.roots.iter().map(|r| (r.x, k, r.sign_change)));
    }
    events.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let a = model.characteristic();
    let mut breakpoints: ArrayVec<Breakpoint, 32> = ArrayVec::new();
    let mut i = 0;
    while i < events.len() {
        let v = events[i].0;
        let mut changes = [false; 5];
        while i < events.len() && events[i].0 == v {
            changes[events[i].1] ^= events[i].2;
            i += 1;
        }
        let sign = |x: f64| (x > 0.0) as i8 - (x < 0.0) as i8;
        let w2 = oscillation.map_or(0.0, |(_, num, den)| eval(&a[num], v) / eval(&a[den], v));
        breakpoints.push(Breakpoint {
            speed: v,
            changes,
            w2_sign: sign(w2),
            w2,
            lower: if n > 0 { sign(eval(&a[n - 1], v)) } else { 0 },
        });
    }
    let start: ArrayVec<i8, 5> = signs.iter().map(|s| s.start).collect();
    let (intervals, crossings) = if degenerate {
        (ArrayVec::new(), ArrayVec::new())
    } else {
        sweep(&start, n, oscillation, zero_eigenvalues == 0, &breakpoints)
    };
    Hurwitz {
        identically_zero,
        zero_eigenvalues,
        intervals,
        crossings,
    }
}

/// Sign changes of the first column of Routh's array, from the signs of
/// the sequence `a0, a1, Delta2, Delta3, ..., an`: the column's entries are
/// `a0, a1, Delta2/a1, Delta3/Delta2, an` (for `n = 4`).
fn routh_count(s: &[i8]) -> usize {
    let n = s.len() - 1;
    let mut count = 0;
    let mut previous = s[0];
    for k in 1..=n {
        let entry = match (n, k) {
            (4, 2) | (3, 2) => s[2] * s[1],
            (4, 3) => s[3] * s[2],
            _ => s[k],
        };
        if previous * entry < 0 {
            count += 1;
        }
        previous = entry;
    }
    count
}
