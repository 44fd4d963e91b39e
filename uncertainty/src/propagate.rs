//! The uncertainty of the speeds, two ways:
//! - *linear*: the exact gradients ([`crate::speeds`]) and the parameters'
//!   covariance give each speed's variance `g^T S g`; the 5 % and 95 %
//!   points are those of the normal distribution with it. Each
//!   parameter's share of the variance is `g_i (S g)_i / g^T S g` (with
//!   independent parameters, `(g_i sigma_i)^2 / var`).
//! - *Monte Carlo*: samples of the parameters (normal, correlated through
//!   the Cholesky factor of the correlation matrix), each analysed exactly
//!   by the same kernel as the maps, in parallel chunks ([`crate::batch`]);
//!   the spread and the 5 % and 95 % points are the samples'.
//!   A stable-interval end is taken only from samples whose crossing
//!   structure (the stable intervals and the modes and directions of the
//!   crossings) is the nominal design's; the fraction that differs is
//!   reported. The shares of the variance are the linear ones.
//!
//! Chunk `c` of the samples draws from its own generator seeded by
//! `(seed, c)`, so the result does not depend on the number of threads.

use crate::batch::{self, Sampler, SAME, STABLE, VALID};
use crate::sigma::Uncertainties;
use crate::speeds::{gradients, DesignError, Speed, SpeedGradient};
use whipple_model::hurwitz::Hurwitz;
use whipple_model::values::Template;

/// The standard normal's 95 % point.
const Z95: f64 = 1.644_853_626_951_472_2;

/// A speed's spread.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// Standard deviation, base speed units.
    pub std: f64,
    /// The 5 % point.
    pub p05: f64,
    /// The 95 % point.
    pub p95: f64,
}

/// One speed's uncertainty.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimate {
    /// Which speed.
    pub speed: Speed,
    /// The nominal design's value, base speed units.
    pub value: f64,
    /// Its spread, or why there is none (no derivative, no sample).
    pub spread: Result<Spread, String>,
    /// Each uncertain parameter's share of the linear variance, largest
    /// first (empty without a derivative).
    pub contributions: Vec<(&'static str, f64)>,
}

/// What the Monte Carlo method adds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// Samples drawn.
    pub samples: usize,
    /// The seed.
    pub seed: u64,
    /// Fraction of the samples whose crossing structure differs from the
    /// nominal design's (invalid samples included).
    pub structure_changed: f64,
    /// Fraction of the samples outside their form's ranges or overflowing.
    pub invalid: f64,
}

/// The uncertainty of one design's speeds.
#[derive(Clone, Debug, PartialEq)]
pub struct Propagation {
    /// The nominal analysis.
    pub hurwitz: Hurwitz,
    /// The weave and capsize speeds (where they exist), then each finite
    /// stable-interval end.
    pub estimates: Vec<Estimate>,
    /// The probability that the design is stable at the requested speed.
    pub probability_stable: Option<f64>,
    /// Monte Carlo's counts, `None` for the linear method.
    pub sampling: Option<Sampling>,
}

/// Why a Monte Carlo run is refused.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum SampleError {
    /// No samples.
    #[error("--samples: 0 samples; give at least 1")]
    Zero,
    /// The samples' speeds would not fit in memory.
    #[error(
        "--samples: {samples} samples need {bytes} bytes of results; at most {MAX_RESULT_BYTES} are allowed"
    )]
    TooMany {
        /// Requested.
        samples: usize,
        /// What they would need.
        bytes: u128,
    },
}

/// Most memory the samples' results may take.
pub const MAX_RESULT_BYTES: u128 = 2 << 30;

/// The linear propagation at the nominal values of `template`.
pub fn linear(
    template: &Template,
    u: &Uncertainties,
    at_speed: Option<f64>,
) -> Result<Propagation, DesignError> {
    let g = gradients(template, template.base())?;
    let estimates: Vec<Estimate> = g.speeds.iter().map(|s| linear_estimate(u, s)).collect();
    let probability_stable = at_speed.and_then(|v| linear_probability(&g.hurwitz, &estimates, v));
    Ok(Propagation {
        hurwitz: g.hurwitz,
        estimates,
        probability_stable,
        sampling: None,
    })
}

fn linear_estimate(u: &Uncertainties, s: &SpeedGradient) -> Estimate {
    let (spread, contributions) = match &s.gradient {
        Err(reason) => (Err(reason.to_string()), Vec::new()),
        Ok(gradient) => {
            let g = u.restrict(gradient);
            let (var, sg) = u.variance(&g);
            let mut shares: Vec<(&'static str, f64)> = u
                .fields
                .iter()
                .zip(g.iter().zip(&sg))
                .map(|((f, _), (a, b))| (f.name(), if var > 0.0 { a * b / var } else { 0.0 }))
                .collect();
            shares.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
            let std = var.sqrt();
            let spread = Spread {
                std,
                p05: s.value - Z95 * std,
                p95: s.value + Z95 * std,
            };
            (Ok(spread), shares)
        }
    };
    Estimate {
        speed: s.speed,
        value: s.value,
        spread,
        contributions,
    }
}

/// `P(low < v < high)` summed over the stable intervals, each end normal
/// with its linear spread: the events `low >= v` and `high <= v` exclude
/// each other, so it is `1 - P(low >= v) - P(high <= v)`.
fn linear_probability(h: &Hurwitz, estimates: &[Estimate], v: f64) -> Option<f64> {
    let end = |speed: Speed| estimates.iter().find(|e| e.speed == speed);
    let below = |e: &Estimate| -> Option<f64> {
        let s = e.spread.as_ref().ok()?;
        Some(match s.std > 0.0 {
            true => normal_cdf((v - e.value) / s.std),
            false => f64::from(u8::from(v > e.value)),
        })
    };
    let mut p = 0.0;
    for (i, iv) in h.intervals.iter().enumerate() {
        let low_below = below(end(Speed::Low(i))?)?;
        let high_above = match iv.high {
            Some(_) => 1.0 - below(end(Speed::High(i))?)?,
            None => 1.0,
        };
        p += (low_below + high_above - 1.0).max(0.0);
    }
    Some(p.min(1.0))
}

/// The standard normal distribution function, from `erfc` (relative error
/// below 1.2e-7 everywhere: Chebyshev fit of W. H. Press et al.).
pub fn normal_cdf(x: f64) -> f64 {
    let z = (x / std::f64::consts::SQRT_2).abs();
    let t = 1.0 / (1.0 + 0.5 * z);
    const C: [f64; 10] = [
        -1.265_512_23,
        1.000_023_68,
        0.374_091_96,
        0.096_784_18,
        -0.186_288_06,
        0.278_868_07,
        -1.135_203_98,
        1.488_515_87,
        -0.822_152_23,
        0.170_872_77,
    ];
    let poly = C.iter().rev().fold(0.0, |acc, c| acc * t + c);
    let erfc = t * (-z * z + poly).exp();
    if x >= 0.0 {
        1.0 - 0.5 * erfc
    } else {
        0.5 * erfc
    }
}

/// The Monte Carlo propagation with `samples` samples from `seed`.
pub fn monte_carlo(
    template: &Template,
    u: &Uncertainties,
    at_speed: Option<f64>,
    samples: usize,
    seed: u64,
) -> Result<Result<Propagation, DesignError>, SampleError> {
    if samples == 0 {
        return Err(SampleError::Zero);
    }
    let nominal = match linear(template, u, at_speed) {
        Ok(p) => p,
        Err(e) => return Ok(Err(e)),
    };
    let k = nominal.estimates.len().max(1);
    let bytes = samples as u128 * (k as u128 * 8 + 1);
    if bytes > MAX_RESULT_BYTES {
        return Err(SampleError::TooMany { samples, bytes });
    }
    let speeds: Vec<Speed> = nominal.estimates.iter().map(|e| e.speed).collect();
    let sampler = Sampler::new(template, u, seed);
    let drawn = batch::run(template, &sampler, &nominal.hurwitz, &speeds, at_speed, samples);
    let mut estimates = nominal.estimates;
    for (j, e) in estimates.iter_mut().enumerate() {
        e.spread = spread(&mut drawn.column(j)).ok_or_else(|| "no sample has this speed".to_owned());
    }
    Ok(Ok(Propagation {
        hurwitz: nominal.hurwitz,
        estimates,
        probability_stable: at_speed.map(|_| drawn.fraction(STABLE)),
        sampling: Some(Sampling {
            samples,
            seed,
            structure_changed: 1.0 - drawn.fraction(SAME),
            invalid: 1.0 - drawn.fraction(VALID),
        }),
    }))
}

/// Standard deviation and 5 % and 95 % points (nearest rank) of `x`.
fn spread(x: &mut [f64]) -> Option<Spread> {
    if x.is_empty() {
        return None;
    }
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / (n - 1.0).max(1.0);
    let last = x.len() - 1;
    let rank = |q: f64| ((q * (n - 1.0)).round() as usize).min(last);
    let mut at = |q: f64| *x.select_nth_unstable_by(rank(q), f64::total_cmp).1;
    let (p05, p95) = (at(0.05), at(0.95));
    Some(Spread {
        std: var.sqrt(),
        p05,
        p95,
    })
}

#[cfg(test)]
mod tests {
    use super::normal_cdf;

    #[test]
    fn the_normal_distribution_function_matches_known_values() {
        // Phi(1) and Phi(-1.959964) from tables.
        assert!((normal_cdf(1.0) - 0.841_344_746).abs() < 2e-7);
        assert!((normal_cdf(-1.959_964) - 0.025).abs() < 2e-7);
        assert!((normal_cdf(0.0) - 0.5).abs() < 1e-7);
    }
}
