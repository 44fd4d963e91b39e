//! Stability of the upright, straight-ahead motion: the closed-form
//! analysis of [`crate::hurwitz`] (exact stable intervals, crossings, weave
//! and capsize speeds) cross-checked against eigenvalues computed by the
//! independent matrix route ([`SpeedModel::eigenvalues_general`]) inside
//! every interval, in every gap, and on a uniform grid.

use crate::hurwitz::{self, Hurwitz};
use crate::roots::positive_roots;
use crate::system::{SpeedModel, SystemError};

/// Grid speeds of the eigenvalue cross-check, besides one per interval and gap.
const GRID: usize = 40;

/// One eigenvalue sample of the cross-check.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample {
    /// The speed, base units.
    pub speed: f64,
    /// Whether every eigenvalue's real part is negative there.
    pub stable: bool,
    /// Whether that agrees with the closed-form intervals (a real part
    /// within rounding of zero agrees with either).
    pub agrees: bool,
}

/// The closed-form analysis and its eigenvalue cross-check.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The closed-form analysis.
    pub hurwitz: Hurwitz,
    /// The eigenvalue samples.
    pub cross_check: Vec<Sample>,
}

impl Analysis {
    /// Whether the eigenvalues agreed with the criteria at every sample.
    pub fn eigenvalues_agree(&self) -> bool {
        self.cross_check.iter().all(|c| c.agrees)
    }
}

/// The speeds to sample: one inside every interval and every gap, and a
/// uniform grid up to twice the largest root of any criterion, skipping
/// points too close to an interval end to decide by rounding.
fn samples(model: &SpeedModel, h: &Hurwitz) -> Vec<f64> {
    let mut out = Vec::new();
    let mut edges = vec![0.0];
    for iv in &h.intervals {
        edges.push(iv.low);
        edges.push(iv.high.unwrap_or(f64::INFINITY));
    }
    edges.push(f64::INFINITY);
    for w in edges.windows(2) {
        if w[0] >= w[1] {
            continue;
        }
        let v = if w[1].is_infinite() {
            w[0] * 1.5 + 1.0
        } else {
            0.5 * (w[0] + w[1])
        };
        if v > 0.0 {
            out.push(v);
        }
    }
    let top = model
        .criteria_polynomials()
        .iter()
        .flat_map(|p| positive_roots(p))
        .map(|r| r.x)
        .fold(0.0f64, f64::max);
    let top = if top > 0.0 { 2.0 * top } else { 1.0 };
    for i in 1..=GRID {
        let v = top * i as f64 / GRID as f64;
        let near = h.intervals.iter().any(|iv| {
            let close = |x: f64| (v - x).abs() <= 1e-6 * x.max(1e-300);
            close(iv.low) || iv.high.is_some_and(close)
        });
        if !near {
            out.push(v);
        }
    }
    out
}

/// The closed-form analysis, cross-checked against eigenvalues.
pub fn analyse(model: &SpeedModel) -> Result<Analysis, SystemError> {
    analyse_certified(model, hurwitz::analyse(model))
}

/// `hurwitz`, the analysis of `model` (certified: [`crate::certify`]),
/// cross-checked against eigenvalues. An eigenvalue whose real part is
/// within `1e-9` of the largest modulus of zero decides nothing: the
/// eigenvalues are not certain of its sign (with `E` identically zero the
/// exact zero eigenvalue computes as `+-1e-17`; a certified stable
/// interval can have a margin of `1e-9`), so a sample disagrees only where
/// the eigenvalues are clearly on the other side.
pub fn analyse_certified(model: &SpeedModel, hurwitz: Hurwitz) -> Result<Analysis, SystemError> {
    let mut cross_check = Vec::new();
    for speed in samples(model, &hurwitz) {
        let inside = hurwitz.is_stable(speed);
        let eig = model.eigenvalues_general(speed)?;
        let size = eig.iter().map(|z| z.norm()).fold(1.0, f64::max);
        let largest = eig.iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max);
        let tolerance = 1e-9 * size;
        let stable = largest < -tolerance;
        let agrees = match inside {
            true => largest <= tolerance,
            false => largest >= -tolerance,
        };
        cross_check.push(Sample {
            speed,
            stable,
            agrees,
        });
    }
    Ok(Analysis { hurwitz, cross_check })
}
