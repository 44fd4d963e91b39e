//! The crossing structure certified for the parameters as written.
//!
//! [`crate::hurwitz::analyse`] is exact for the rounded coefficients. Near a
//! degenerate point (a double zero eigenvalue, weave and capsize at one
//! speed, two oscillatory crossings merging, a fold of `E`) the sign of a
//! quantity of the size of the rounding decides whether a crossing exists,
//! and the rounded coefficients can show a stable interval `2e-15` m/s wide
//! that the bicycle does not have. Here the same coefficients are computed
//! again with every rounding enclosed, from the decimals as written (each
//! `f64` input stands for its shortest round-trip decimal; `pi` and the sines
//! and cosines of the angles enclosed too), by the generated
//! `coefficients_in`:
//!
//! 1. in `f64` intervals ([`bounds::Bounds`]), which costs a few
//!    microseconds; where that decides every sign the structure needs
//!    ([`structure::decide`]) and agrees with the rounded analysis, the
//!    rounded analysis is the answer, certified;
//! 2. otherwise in intervals of 256, then 1024 bits ([`precise`]), where a
//!    coefficient whose enclosure still holds zero is zero (the structural
//!    zeros of the primitive bicycles);
//! 3. a design whose breakpoints cannot be told apart with their speeds
//!    known to `2^-120` of the root bound (about `1e-36`), so degenerate to
//!    about that, gets a [`Conditioning`] note naming the speeds, and the
//!    rounded analysis, uncertified there.

pub mod bounds;
pub mod precise;
pub mod structure;

use crate::generated::{augmented, basic};
use crate::hurwitz::{self, Hurwitz};
use crate::scalar::Scalar;
use crate::system::{SpeedModel, SpeedPolynomial};
use crate::units::Units;
use crate::values::{FormValues, Violation};
use bounds::Bounds;
use precise::Workspace;
use structure::{decide, Problem, Undecided, MAX_DEPTH};

/// An enclosure of real numbers: every operation's result holds the
/// result for every choice of numbers held by the operands.
pub trait Enclosure: Scalar {
    /// The sign of every number held: `Some(0)` only for exactly zero,
    /// `None` when they differ.
    fn sign(self) -> Option<i8>;
    /// The smallest interval holding both.
    fn hull(self, other: Self) -> Self;
    /// `f64` bounds of the numbers held (outward).
    fn ends(self) -> (f64, f64);
    /// The largest magnitude held (`f64`, rounded up).
    fn magnitude(self) -> f64;
}

/// What makes the exact dyadic numbers `c 2^e` of an enclosure type (a
/// high-precision value needs its [`Workspace`]).
pub trait Numbers {
    /// The enclosure type.
    type N: Enclosure;
    /// `c 2^e`, enclosed.
    fn dyadic(&self, c: u128, e: i32) -> Self::N;
    /// The smallest interval holding both.
    fn hull(&self, a: Self::N, b: Self::N) -> Self::N {
        a.hull(b)
    }
}

/// The `f64` intervals' numbers.
pub struct Doubles;

impl Numbers for Doubles {
    type N = Bounds;
    fn dyadic(&self, c: u128, e: i32) -> Bounds {
        Bounds::dyadic(c, e)
    }
}

/// The precisions (bits) of the high-precision attempts, in order.
pub const PRECISIONS: [u32; 2] = [256, 1024];

/// How deep the `f64` intervals bisect before handing over.
const DOUBLE_DEPTH: u32 = 60;

/// Speeds (base units) between which the crossing structure is not
/// decided: breakpoints there coincide to within about `1e-36`, or a sign
/// at one is that small.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conditioning {
    /// Lower end.
    pub low: f64,
    /// Upper end.
    pub high: f64,
}

/// The analysis, with how it was certified.
#[derive(Clone, Debug, PartialEq)]
pub struct Certified {
    /// The stable intervals and crossings: those of
    /// [`crate::hurwitz::analyse`] where they agree with the certified
    /// structure (the same intervals and crossings, each rounded speed
    /// inside its certified enclosure), else the certified ones.
    pub hurwitz: Hurwitz,
    /// The bits of the arithmetic that decided it (53: `f64` intervals);
    /// `None` when nothing did (see [`Certified::conditioning`]).
    pub precision: Option<u32>,
    /// Where the structure is not decided (empty when certified).
    pub conditioning: Vec<Conditioning>,
}

impl Certified {
    /// `hurwitz` taken as it is, certified by nothing.
    pub fn uncertified(hurwitz: Hurwitz) -> Certified {
        Certified {
            hurwitz,
            precision: None,
            conditioning: Vec::new(),
        }
    }
}

/// The seven criteria (`A`..`E`, (4.6), (4.7a)) of `values` in the
/// enclosures `value` makes of each input, `angle` radians per angle unit.
fn criteria_in<N: Enclosure>(
    values: &FormValues,
    value: impl Fn(f64) -> N,
    angle: N,
) -> Result<[[N; 7]; 7], Violation> {
    let (hand, additions) = values.parameters_in(value, angle)?;
    let sin = |x: N| x.sin_cos().0;
    let cos = |x: N| x.sin_cos().1;
    let (_, a, h) = if values.augmentation().is_zero() {
        basic::coefficients_in(&hand, sin, cos)
    } else {
        let all: [N; 26] = std::array::from_fn(|i| if i < 20 { hand[i] } else { additions[i - 20] });
        augmented::coefficients_in(&all, sin, cos)
    };
    Ok([a[0], a[1], a[2], a[3], a[4], h[0], h[1]])
}

/// The certified answer from a decided structure.
fn certified(hurwitz: Hurwitz, bits: u32) -> Certified {
    Certified {
        hurwitz,
        precision: Some(bits),
        conditioning: Vec::new(),
    }
}

/// The crossing structure of the design `values` describes, certified for
/// its values as written; `model` is its rounded model (the
/// [`crate::params::Conversion`]'s).
pub fn analyse(values: &FormValues, model: &SpeedModel) -> Result<Certified, Violation> {
    let rounded = hurwitz::analyse(model);
    let frequencies: [SpeedPolynomial; 7] = model.criteria_polynomials();
    let degree = Bounds {
        lo: std::f64::consts::PI,
        hi: bounds::up(std::f64::consts::PI),
    } / Bounds::from(180.0);
    let angle = match values.units() {
        Units::Thesis => degree,
        Units::Si => Bounds::from(1.0),
    };
    let fast = criteria_in(values, Bounds::around, angle)?;
    let problem = |criteria, zero_if_unsure, max_depth| Problem {
        criteria,
        zero_if_unsure,
        max_depth,
        frequencies: &frequencies,
        rounded: &rounded,
    };
    if let Ok((h, _)) = decide(&Doubles, problem(fast, false, DOUBLE_DEPTH)) {
        return Ok(certified(h, 53));
    }
    let mut open = Vec::new();
    for bits in PRECISIONS {
        let w = Workspace::new(bits);
        let angle = match values.units() {
            Units::Thesis => w.radians_per_degree(),
            Units::Si => w.decimal(1.0),
        };
        let enclosed = criteria_in(values, |x| w.decimal(x), angle)?;
        let problem = Problem {
            criteria: enclosed,
            zero_if_unsure: true,
            max_depth: MAX_DEPTH,
            frequencies: &frequencies,
            rounded: &rounded,
        };
        match decide(&&w, problem) {
            Ok((h, _)) => return Ok(certified(h, bits)),
            Err(Undecided::Speeds(speeds)) => open = speeds,
            Err(Undecided::Coefficient) => {}
        }
    }
    Ok(Certified {
        hurwitz: rounded,
        precision: None,
        conditioning: open
            .into_iter()
            .map(|(low, high)| Conditioning { low, high })
            .collect(),
    })
}

/// `m 2^e` ([`crate::roots::ldexp`]).
pub(crate) fn ldexp(m: f64, e: i32) -> f64 {
    crate::roots::ldexp(m, e.into())
}
