//! Transfer functions from a torque to a coordinate or its rate, and their
//! frequency responses.
//!
//! The numerators are the generated `transfer_numerators` (the adjugate of
//! `M s^2 + C s + K`, derived symbolically in step 10 of the derivation),
//! the denominator the characteristic polynomial `A s^4 + ... + E`. Both
//! are converted to the benchmark's signs: with `S = diag(1, -1)`,
//! `G_benchmark = S G_Hand S`, so the roll–steer entries change sign. A
//! rate output is the coordinate's numerator times `s`.

use crate::DynamicsError;
use std::f64::consts::PI;
use whipple_model::design::Design;
use whipple_model::system::{Complex, SpeedModel};

/// A torque that drives the bicycle.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Input {
    /// `T_phi`, about the roll axis.
    LeanTorque,
    /// `T_delta = -M_psi`, about the steering axis (right positive).
    SteerTorque,
}

impl Input {
    /// Both, in order.
    pub const ALL: [Input; 2] = [Input::LeanTorque, Input::SteerTorque];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Input::LeanTorque => "lean-torque",
            Input::SteerTorque => "steer-torque",
        }
    }

    /// The input of that name.
    pub fn from_name(name: &str) -> Option<Input> {
        Input::ALL.into_iter().find(|i| i.name() == name)
    }
}

/// A coordinate or rate that responds.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Output {
    /// Roll `phi`.
    Lean,
    /// Steer `delta`.
    Steer,
    /// `phi'`.
    LeanRate,
    /// `delta'`.
    SteerRate,
}

impl Output {
    /// All four, in the state's order.
    pub const ALL: [Output; 4] = [Output::Lean, Output::Steer, Output::LeanRate, Output::SteerRate];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Output::Lean => "lean",
            Output::Steer => "steer",
            Output::LeanRate => "lean-rate",
            Output::SteerRate => "steer-rate",
        }
    }

    /// The output of that name.
    pub fn from_name(name: &str) -> Option<Output> {
        Output::ALL.into_iter().find(|o| o.name() == name)
    }

    /// The coordinate (0 lean, 1 steer) and whether it is its rate.
    fn coordinate(self) -> (usize, bool) {
        match self {
            Output::Lean => (0, false),
            Output::Steer => (1, false),
            Output::LeanRate => (0, true),
            Output::SteerRate => (1, true),
        }
    }
}

/// One transfer function `N(s) / D(s)` at one speed.
#[derive(Clone, Debug, PartialEq)]
pub struct TransferFunction {
    /// The speed, base units.
    pub speed: f64,
    /// The torque.
    pub input: Input,
    /// The response.
    pub output: Output,
    /// `N`, descending powers of `s`, leading zeros dropped (empty if `N = 0`).
    pub numerator: Vec<f64>,
    /// `D = A s^4 + B s^3 + C s^2 + D s + E`.
    pub denominator: [f64; 5],
    /// The roots of `D`: the eigenvalues.
    pub poles: [Complex; 4],
    /// The roots of `N`.
    pub zeros: Vec<Complex>,
}

/// One frequency of a Bode plot.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct BodePoint {
    /// Hz.
    pub frequency_hz: f64,
    /// `20 log10 |G(i 2 pi f)|`.
    pub magnitude_db: f64,
    /// `arg G(i 2 pi f)`, degrees, unwrapped along the frequencies.
    pub phase_deg: f64,
}

/// `sum c_k s^(n - k)` for descending coefficients.
pub fn horner(c: &[f64], s: Complex) -> Complex {
    c.iter().fold(Complex::new(0.0, 0.0), |acc, &x| acc * s + x)
}

impl TransferFunction {
    /// The transfer function of `design` at speed `v` (base units).
    pub fn new(
        design: &Design,
        model: &SpeedModel,
        v: f64,
        input: Input,
        output: Output,
    ) -> Result<TransferFunction, DynamicsError> {
        if !v.is_finite() {
            return Err(DynamicsError::Speed(v));
        }
        let (i, rate) = output.coordinate();
        let j = input as usize;
        let sign = if i == j { 1.0 } else { -1.0 };
        let mut numerator: Vec<f64> = design.transfer_numerators(v)[i][j]
            .iter()
            .map(|c| sign * c + 0.0)
            .collect();
        if rate {
            numerator.push(0.0);
        }
        let first = numerator
            .iter()
            .position(|c| *c != 0.0)
            .unwrap_or(numerator.len());
        numerator.drain(..first);
        let denominator = model.characteristic_at(v);
        if numerator.iter().chain(&denominator).any(|c| !c.is_finite()) {
            return Err(DynamicsError::NotFinite(v));
        }
        if denominator[0] == 0.0 {
            return Err(DynamicsError::SingularMass(denominator[0]));
        }
        let poles = model.eigenvalues(v)?;
        let zeros = roots(&numerator);
        Ok(TransferFunction {
            speed: v,
            input,
            output,
            numerator,
            denominator,
            poles,
            zeros,
        })
    }

    /// `G(s)`.
    pub fn at(&self, s: Complex) -> Complex {
        horner(&self.numerator, s) / horner(&self.denominator, s)
    }

    /// The zeros in the open right half plane (a non-minimum-phase
    /// response: the reason riders counter-steer).
    pub fn right_half_plane_zeros(&self) -> Vec<Complex> {
        self.zeros.iter().copied().filter(|z| z.re > 0.0).collect()
    }

    /// `G(0)`, the limit after cancelling common factors of `s`: `None`
    /// where it is infinite (the denominator keeps a root at zero).
    pub fn dc_gain(&self) -> Option<f64> {
        let n_zeros = self.numerator.iter().rev().take_while(|c| **c == 0.0).count();
        let d_zeros = self.denominator.iter().rev().take_while(|c| **c == 0.0).count();
        if self.numerator.is_empty() {
            return Some(0.0);
        }
        match n_zeros.cmp(&d_zeros) {
            std::cmp::Ordering::Greater => Some(0.0),
            std::cmp::Ordering::Less => None,
            std::cmp::Ordering::Equal => {
                let n = self.numerator[self.numerator.len() - 1 - n_zeros];
                let d = self.denominator[4 - d_zeros];
                Some(n / d)
            }
        }
    }

    /// The frequency response at each frequency (Hz).
    pub fn bode(&self, frequencies_hz: &[f64]) -> Vec<BodePoint> {
        let mut previous: Option<f64> = None;
        frequencies_hz
            .iter()
            .map(|&f| {
                let g = self.at(Complex::new(0.0, 2.0 * PI * f));
                let mut phase = g.arg().to_degrees();
                if let Some(p) = previous {
                    phase += 360.0 * ((p - phase) / 360.0).round();
                }
                previous = Some(phase);
                BodePoint {
                    frequency_hz: f,
                    magnitude_db: 20.0 * g.norm().log10(),
                    phase_deg: phase,
                }
            })
            .collect()
    }
}

/// The weave's frequency (Hz) at speed `v` (base units), if the weave
/// oscillates there: what a Bode plot marks.
pub fn weave_frequency(model: &SpeedModel, v: f64) -> Result<Option<f64>, DynamicsError> {
    let at = crate::modes::modes(model, &[v])?;
    Ok(at.first().and_then(|m| {
        m.modes
            .iter()
            .find(|x| x.name == crate::modes::ModeName::Weave && x.eigenvalue.im > 0.0)
            .map(|x| x.frequency_hz)
    }))
}

/// `n` frequencies spaced evenly in log from `low` to `high` Hz.
pub fn log_frequencies(low: f64, high: f64, n: usize) -> Vec<f64> {
    let (a, b) = (low.log10(), high.log10());
    (0..n)
        .map(|k| 10f64.powf(a + (b - a) * k as f64 / (n.max(2) - 1) as f64))
        .collect()
}

/// The roots of a polynomial of degree at most three whose lowest
/// coefficients may vanish (descending coefficients, leading one nonzero):
/// zero roots split off exactly, then the quadratic or linear rest in a
/// form that does not cancel.
fn roots(c: &[f64]) -> Vec<Complex> {
    let zeros = c.iter().rev().take_while(|x| **x == 0.0).count();
    let rest = &c[..c.len() - zeros];
    let mut out = vec![Complex::new(0.0, 0.0); zeros];
    match rest {
        [a, b] => out.push(Complex::new(-b / a, 0.0)),
        [a, b, d] => {
            let disc = b * b - 4.0 * a * d;
            if disc >= 0.0 {
                let q = -0.5 * (b + b.signum() * disc.sqrt());
                let (r1, r2) = if q == 0.0 { (0.0, 0.0) } else { (q / a, d / q) };
                out.extend([Complex::new(r1, 0.0), Complex::new(r2, 0.0)]);
            } else {
                let (re, im) = (-b / (2.0 * a), (-disc).sqrt() / (2.0 * a.abs()));
                out.extend([Complex::new(re, im), Complex::new(re, -im)]);
            }
        }
        _ => {}
    }
    out.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    out
}
