//! The dynamics' inputs written as text, the same for every face
//! (`whipple simulate --initial ... --input ...`, `whipple response
//! --input ... --output ... --frequencies ...`, the Python package's
//! `Bicycle.simulate`, the studio): errors name the option.

use crate::plant::STATE;
use crate::response::{log_frequencies, Input, Output};
use crate::simulate::{Forcing, Shape};
use crate::DynamicsError;

fn usage(option: &str, why: impl std::fmt::Display) -> DynamicsError {
    DynamicsError::Option(format!("{option}: {why}"))
}

/// The initial state written `lean=..,steer=..,lean-rate=..,steer-rate=..`
/// (`--initial`), in angle units of which `angle_units` make a radian,
/// to radians; unnamed states are 0.
pub fn initial_state(text: &str, angle_units: f64) -> Result<[f64; 4], DynamicsError> {
    let mut x = [0.0; 4];
    let mut seen = [false; 4];
    for part in text.split(',').filter(|p| !p.trim().is_empty()) {
        let (name, value) = part
            .split_once('=')
            .ok_or_else(|| usage("--initial", format!("{part:?}: expected NAME=VALUE")))?;
        let name = name.trim();
        let k = STATE
            .iter()
            .position(|s| s.replace('_', "-") == name)
            .ok_or_else(|| {
                usage(
                    "--initial",
                    format!("unknown state {name:?}; states: lean, steer, lean-rate, steer-rate"),
                )
            })?;
        if std::mem::replace(&mut seen[k], true) {
            return Err(usage("--initial", format!("{name} given twice")));
        }
        let v: f64 = value
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| usage("--initial", format!("{name}={value}: expected a finite number")))?;
        x[k] = v / angle_units;
    }
    Ok(x)
}

/// A torque written `TORQUE=pulse:A:START:END` or `TORQUE=step:A:START`
/// (`--input`; TORQUE `steer-torque` or `lean-torque`), starting within
/// `0..duration` seconds.
pub fn forcing(text: &str, duration: f64) -> Result<Forcing, DynamicsError> {
    let bad = |why: String| usage("--input", format!("{text:?}: {why}"));
    let (name, shape) = text
        .split_once('=')
        .ok_or_else(|| bad("expected steer-torque=pulse:A:START:END or steer-torque=step:A:START".into()))?;
    let input = Input::from_name(name.trim())
        .ok_or_else(|| bad(format!("{name:?} is not steer-torque or lean-torque")))?;
    let parts: Vec<&str> = shape.split(':').collect();
    let nums: Result<Vec<f64>, DynamicsError> = parts[1..]
        .iter()
        .map(|p| {
            p.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(format!("{p:?} is not a finite number")))
        })
        .collect();
    let nums = nums?;
    let shape = match (parts[0], &nums[..]) {
        ("pulse", &[amplitude, start, end]) => {
            if end <= start {
                return Err(bad(format!(
                    "the pulse ends ({end} s) before it starts ({start} s)"
                )));
            }
            Shape::Pulse {
                amplitude,
                start,
                end,
            }
        }
        ("step", &[amplitude, start]) => Shape::Step { amplitude, start },
        _ => {
            return Err(bad(
                "expected pulse:AMPLITUDE:START:END or step:AMPLITUDE:START".into()
            ))
        }
    };
    let start = match shape {
        Shape::Pulse { start, .. } | Shape::Step { start, .. } => start,
    };
    if start < 0.0 || start >= duration {
        return Err(bad(format!(
            "starts at {start} s, outside the simulated 0 to {duration} s"
        )));
    }
    Ok(Forcing { input, shape })
}

/// The frequencies of a frequency response when none are asked for: `LOW:HIGH:N`.
pub const DEFAULT_FREQUENCIES: &str = "0.01:100:200";

/// The most frequencies one frequency response may have.
pub const MAX_FREQUENCIES: usize = 100_000;

/// A torque by name (`--input` of `whipple response`).
pub fn input(text: &str) -> Result<Input, DynamicsError> {
    Input::from_name(text)
        .ok_or_else(|| usage("--input", format!("{text:?} is not steer-torque or lean-torque")))
}

/// A response by name (`--output`).
pub fn output(text: &str) -> Result<Output, DynamicsError> {
    Output::from_name(text).ok_or_else(|| {
        usage(
            "--output",
            format!("{text:?} is not lean, steer, lean-rate or steer-rate"),
        )
    })
}

/// `LOW:HIGH:N` (`--frequencies`, Hz): `N` frequencies spaced evenly in log.
pub fn frequencies(text: &str) -> Result<Vec<f64>, DynamicsError> {
    let bad = |why: &str| usage("--frequencies", format!("{text:?}: {why}"));
    let parts: Vec<&str> = text.split(':').collect();
    let [lo, hi, n] = parts[..] else {
        return Err(bad("expected LOW:HIGH:N"));
    };
    let num = |s: &str| s.trim().parse::<f64>().map_err(|_| bad("expected numbers"));
    let (lo, hi) = (num(lo)?, num(hi)?);
    let n: usize = n.trim().parse().map_err(|_| bad("N must be a whole number"))?;
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
        return Err(bad("need 0 < LOW < HIGH, finite"));
    }
    if !(2..=MAX_FREQUENCIES).contains(&n) {
        return Err(bad(&format!("N must be from 2 to {MAX_FREQUENCIES}")));
    }
    Ok(log_frequencies(lo, hi, n))
}
