//! The uncertainty reports: `whipple uncertainty`'s JSON and text, and the
//! `±` that `stability` and `canonical` show for a file with standard
//! deviations (the linear propagation of [`whipple_uncertainty`], computed
//! there once and only formatted here).

use crate::source::Source;
use serde_json::{json, Value};
use whipple_model::units::Units;
use whipple_uncertainty::propagate::{linear, monte_carlo, Estimate, Propagation};
use whipple_uncertainty::sigma::Uncertainties;
use whipple_uncertainty::speeds::Speed;

/// How the uncertainty is propagated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Through the exact sensitivities (first order).
    Linear,
    /// By analysing `samples` samples from `seed` exactly.
    MonteCarlo {
        /// Samples.
        samples: usize,
        /// Seed.
        seed: u64,
    },
}

/// What to propagate: standard deviations beyond the bicycle's own (which
/// they override), a correlation file's text, the speed (table units) to
/// give the probability of being stable at.
#[derive(Clone, Copy, Debug)]
pub struct Request<'a> {
    /// The method.
    pub method: Method,
    /// Standard deviations by name, winning over the bicycle's.
    pub sigma: &'a [(String, f64)],
    /// A correlation matrix in the file format of [`whipple_uncertainty::sigma`].
    pub correlations: Option<&'a str>,
    /// The speed for `probability_stable`, in the set's table speed unit.
    pub at_speed: Option<f64>,
}

/// Why a propagation was not made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum UncertaintyError {
    /// The request is malformed (a bad sigma, correlation, speed or
    /// sample count); the message names it.
    #[error("{0}")]
    Input(String),
    /// The bicycle has no analysis to propagate through.
    #[error("{0}")]
    Design(String),
}

/// The uncertainties of `request` on `source` (its set's standard
/// deviations, then the request's) and their propagation.
pub fn propagate(
    source: &Source,
    request: &Request,
) -> Result<(Uncertainties, Propagation), UncertaintyError> {
    let input = |e: &dyn std::fmt::Display| UncertaintyError::Input(e.to_string());
    let template = source.set.template().map_err(|e| input(&e))?;
    let sigma = &source.set.sigma;
    let u =
        Uncertainties::new(&template, sigma, request.sigma, request.correlations).map_err(|e| input(&e))?;
    let at_speed = match request.at_speed {
        Some(v) if !(v.is_finite() && v >= 0.0) => {
            return Err(input(&format!("--at-speed {v}: not a finite non-negative speed")))
        }
        v => v.map(|v| v * source.set.units.table_speed_factor()),
    };
    let result = match request.method {
        Method::Linear => linear(&template, &u, at_speed),
        Method::MonteCarlo { samples, seed } => {
            monte_carlo(&template, &u, at_speed, samples, seed).map_err(|e| input(&e))?
        }
    };
    let p = result.map_err(|e| UncertaintyError::Design(format!("{}: {e}", source.name)))?;
    Ok((u, p))
}

/// The linear propagation of a file's own standard deviations, or why it
/// failed; `None` when the file gives none.
pub type FileSpread = Option<Result<Propagation, String>>;

/// The linear propagation of `source`'s standard deviations (`stability`
/// and `canonical` show it beside the exact speeds).
pub fn file_spread(source: &Source) -> FileSpread {
    if source.set.sigma.values().all(|s| *s == 0.0) {
        return None;
    }
    let propagated = source.set.template().map_err(|e| e.to_string()).and_then(|t| {
        let u = Uncertainties::new(&t, &source.set.sigma, &[], None).map_err(|e| e.to_string())?;
        linear(&t, &u, None).map_err(|e| e.to_string())
    });
    Some(propagated)
}

/// One speed of a propagation: `{value, std, p05, p95, reason}`, speeds
/// divided by `factor` (base units per report unit); `std`, `p05`, `p95`
/// null and `reason` the why where there is no spread; null without the speed.
fn estimate(e: Option<&Estimate>, factor: f64) -> Value {
    let Some(e) = e else { return Value::Null };
    let spread = e.spread.as_ref().ok();
    json!({
        "value": e.value / factor,
        "std": spread.map(|s| s.std / factor),
        "p05": spread.map(|s| s.p05 / factor),
        "p95": spread.map(|s| s.p95 / factor),
        "reason": e.spread.as_ref().err(),
    })
}

/// The estimate of `speed`, if `p` has it.
pub fn find(p: &Propagation, speed: Speed) -> Option<&Estimate> {
    p.estimates.iter().find(|e| e.speed == speed)
}

/// `linear` or `monte-carlo`.
pub fn method(p: &Propagation) -> &'static str {
    match p.sampling {
        None => "linear",
        Some(_) => "monte-carlo",
    }
}

/// The weave and capsize speeds and each stable interval's ends.
fn speeds(p: &Propagation, factor: f64) -> [(&'static str, Value); 3] {
    let intervals: Vec<Value> = (0..p.hurwitz.intervals.len())
        .map(|i| {
            json!({
                "low": estimate(find(p, Speed::Low(i)), factor),
                "high": estimate(find(p, Speed::High(i)), factor),
            })
        })
        .collect();
    [
        ("weave_speed", estimate(find(p, Speed::Weave), factor)),
        ("capsize_speed", estimate(find(p, Speed::Capsize), factor)),
        ("stable_intervals", Value::Array(intervals)),
    ]
}

/// The `uncertainty` key of `stability` and `canonical`: null without
/// standard deviations in the file, else the method, the speeds with their
/// spread (`factor` base units per report unit) and `error` (null, or why
/// nothing could be propagated, the speeds then null and empty).
pub fn spread_json(spread: &FileSpread, factor: f64) -> Value {
    let Some(result) = spread else {
        return Value::Null;
    };
    let mut out = serde_json::Map::new();
    out.insert("method".into(), json!("linear"));
    match result {
        Ok(p) => {
            out.extend(speeds(p, factor).map(|(k, v)| (k.to_owned(), v)));
            out.insert("error".into(), Value::Null);
        }
        Err(e) => {
            out.insert("weave_speed".into(), Value::Null);
            out.insert("capsize_speed".into(), Value::Null);
            out.insert("stable_intervals".into(), json!([]));
            out.insert("error".into(), json!(e));
        }
    }
    Value::Object(out)
}

/// The text lines of `stability` and `canonical` on a file with standard
/// deviations: the weave and capsize speeds with their spread (`factor`
/// base units per `unit`), or why they could not be propagated.
pub fn spread_lines(spread: &FileSpread, factor: f64, unit: &str) -> Option<String> {
    let result = spread.as_ref()?;
    let mut out = String::from("with the file's uncertainties (linear, exact sensitivities):\n");
    match result {
        Ok(p) => {
            for (speed, label) in [(Speed::Weave, "weave speed"), (Speed::Capsize, "capsize speed")] {
                let line = find(p, speed).map_or("none".to_owned(), |e| with_spread(e, factor, unit));
                out += &format!("  {label:<14} {line}\n");
            }
        }
        Err(e) => out += &format!("  not propagated: {e}\n"),
    }
    Some(out)
}

/// The JSON of `whipple uncertainty` (`docs/schema/uncertainty.json`):
/// `u` propagated as `p`, `at_speed` in the set's table speed unit.
pub fn json(source: &Source, u: &Uncertainties, p: &Propagation, at_speed: Option<f64>) -> Value {
    let units = source.set.units;
    let factor = units.table_speed_factor();
    let contributions: Vec<Value> = p
        .estimates
        .iter()
        .map(|e| {
            let shares: Vec<Value> = e
                .contributions
                .iter()
                .map(|(n, s)| json!({"parameter": n, "share": s}))
                .collect();
            json!({"speed": e.speed.name(), "shares": shares})
        })
        .collect();
    let sigma: serde_json::Map<String, Value> = u
        .fields
        .iter()
        .map(|(f, s)| (f.name().to_owned(), json!(s)))
        .collect();
    let sampling = p.sampling;
    let mut out = json!({
        "bicycle": source.name,
        "units": units.name(),
        "speed_unit": units.table_speed(),
        "method": method(p),
        "samples": sampling.map(|s| s.samples),
        "seed": sampling.map(|s| s.seed),
        "sigma": sigma,
        "contributions": contributions,
        "at_speed": at_speed,
        "probability_stable": p.probability_stable,
        "structure_changed": sampling.map(|s| s.structure_changed),
        "invalid_samples": sampling.map(|s| s.invalid),
    });
    for (key, value) in speeds(p, factor) {
        out[key] = value;
    }
    out
}

/// `4.292 ± 0.031 m/s`, or the value and why it has no spread.
fn with_spread(e: &Estimate, factor: f64, unit: &str) -> String {
    match &e.spread {
        Ok(s) => format!(
            "{:.3} ± {:.3} {unit} (5-95 %: {:.3} to {:.3})",
            e.value / factor,
            s.std / factor,
            s.p05 / factor,
            s.p95 / factor
        ),
        Err(reason) => format!("{:.3} {unit} (no spread: {reason})", e.value / factor),
    }
}

/// The text of `whipple uncertainty`: the two speeds first, then the
/// stable intervals' ends, the probability, the sampling and the largest
/// shares of each speed's variance.
pub fn text(p: &Propagation, units: Units) -> String {
    let (factor, unit) = (units.table_speed_factor(), units.table_speed());
    let mut out = String::new();
    for (speed, label) in [(Speed::Weave, "weave speed"), (Speed::Capsize, "capsize speed")] {
        let line = match find(p, speed) {
            Some(e) => with_spread(e, factor, unit),
            None => "none".to_owned(),
        };
        out += &format!("{label:<14} {line}\n");
    }
    for (i, iv) in p.hurwitz.intervals.iter().enumerate() {
        let low = find(p, Speed::Low(i)).map(|e| with_spread(e, factor, unit));
        let high = match iv.high {
            Some(_) => find(p, Speed::High(i)).map(|e| with_spread(e, factor, unit)),
            None => Some("no upper end".to_owned()),
        };
        out += &format!(
            "stable from    {}\n          to   {}\n",
            low.unwrap_or_default(),
            high.unwrap_or_default()
        );
    }
    if p.hurwitz.intervals.is_empty() {
        out += "stable at no speed\n";
    }
    if let Some(prob) = p.probability_stable {
        out += &format!("probability of being stable at the given speed: {:.4}\n", prob);
    }
    if let Some(s) = p.sampling {
        out += &format!(
            "Monte Carlo: {} samples (seed {}); crossing structure differs from nominal in {:.2} %, {:.2} % invalid\n",
            s.samples,
            s.seed,
            100.0 * s.structure_changed,
            100.0 * s.invalid
        );
    }
    for e in &p.estimates {
        let top: Vec<String> = e
            .contributions
            .iter()
            .take(5)
            .map(|(n, s)| format!("{n} {:.1} %", 100.0 * s))
            .collect();
        if !top.is_empty() {
            out += &format!(
                "largest shares of the variance of {}: {}\n",
                e.speed.name(),
                top.join(", ")
            );
        }
    }
    out
}
