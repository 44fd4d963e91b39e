//! `whipple uncertainty`: how sure the weave and capsize speeds and the ends
//! of the stable speed range are, given the parameters' standard
//! deviations; which parameter matters most. Parses, calls
//! [`whipple_uncertainty`], formats.

use crate::analysis_cmd::{Report, Source};
use crate::{output, plot, CliError};
use clap::{ArgGroup, Args, ValueEnum};
use plotters::prelude::*;
use serde_json::{json, Value};
use std::path::PathBuf;
use whipple_model::units::Units;
use whipple_uncertainty::propagate::{linear, monte_carlo, Estimate, Propagation};
use whipple_uncertainty::sigma::Uncertainties;
use whipple_uncertainty::speeds::Speed;

/// How the uncertainty is propagated.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// Through the exact sensitivities (first order).
    Linear,
    /// By sampling the parameters and analysing each sample exactly.
    MonteCarlo,
}

/// Output formats of `uncertainty`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Human-readable plain text.
    Text,
    /// JSON.
    Json,
}

/// The arguments of `whipple uncertainty`.
#[derive(Args)]
#[command(group(ArgGroup::new("bicycle").required(true).args(["preset", "params"])))]
pub struct UncertaintyArgs {
    /// A built-in parameter set (see `stability --help`).
    #[arg(long)]
    preset: Option<String>,
    /// A parameter file; its uncertainties: `+/-` (BicycleParameters text),
    /// a `[sigma]` table (TOML) or a `sigma` object (JSON).
    #[arg(long, value_name = "FILE")]
    params: Option<PathBuf>,
    /// Linear (exact sensitivities) or Monte Carlo.
    #[arg(long, value_enum, default_value_t = Method::Linear)]
    method: Method,
    /// Monte Carlo samples (default 100000). Only with --method monte-carlo.
    #[arg(long)]
    samples: Option<usize>,
    /// Monte Carlo seed (default 1). Only with --method monte-carlo.
    #[arg(long)]
    seed: Option<u64>,
    /// A standard deviation, in the parameter's own units (repeatable;
    /// wins over the file's).
    #[arg(long, value_name = "NAME=VALUE", value_parser = parse_sigma, allow_hyphen_values = true)]
    sigma: Vec<(String, f64)>,
    /// A correlation matrix: the names on the first line, then one row per name.
    #[arg(long, value_name = "FILE")]
    correlations: Option<PathBuf>,
    /// Report the probability of being stable at this speed (mph for the
    /// thesis's units, m/s for SI).
    #[arg(long, value_name = "V", allow_hyphen_values = true)]
    at_speed: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Write a tornado chart of the largest contributions (SVG).
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
}

fn parse_sigma(s: &str) -> Result<(String, f64), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("{s:?}: expected NAME=VALUE"))?;
    let value: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("{s:?}: {value:?} is not a number"))?;
    Ok((name.trim().to_owned(), value))
}

/// Exit status 2: the command line or its input is malformed.
const BAD_INPUT: u8 = 2;

/// Runs the command: 0 success, 1 a run-time failure, 2 bad input.
pub fn main(args: &UncertaintyArgs) -> std::process::ExitCode {
    match run(args) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err((_, CliError::Closed)) => std::process::ExitCode::from(crate::EXIT_CLOSED),
        Err((code, e)) => {
            output::diagnostic(&e.to_string());
            std::process::ExitCode::from(code)
        }
    }
}

fn bad(e: impl std::fmt::Display) -> (u8, CliError) {
    (BAD_INPUT, CliError::Input(e.to_string()))
}

/// Runs the command; an error comes with its exit status.
pub fn run(args: &UncertaintyArgs) -> Result<(), (u8, CliError)> {
    // An option that does nothing is refused, not ignored.
    let sampling = [
        ("--samples", args.samples.is_some()),
        ("--seed", args.seed.is_some()),
    ];
    if let (Method::Linear, Some((option, _))) = (args.method, sampling.iter().find(|o| o.1)) {
        return Err((
            BAD_INPUT,
            CliError::Usage(format!(
                "{option}: the linear method does not sample; it goes with --method monte-carlo"
            )),
        ));
    }
    let source =
        Source::load(args.preset.as_deref(), args.params.as_deref()).map_err(|e| (BAD_INPUT, e.into()))?;
    let template = source.set.template().map_err(bad)?;
    let correlations = match &args.correlations {
        Some(path) => Some(
            whipple_model::files::read_text(path)
                .map_err(|e| bad(format!("--correlations {}: {e}", path.display())))?,
        ),
        None => None,
    };
    let u = Uncertainties::new(&template, &source.set.sigma, &args.sigma, correlations.as_deref())
        .map_err(bad)?;
    let units = source.set.units;
    let factor = units.table_speed_factor();
    let at_speed = match args.at_speed {
        Some(v) if !(v.is_finite() && v >= 0.0) => {
            return Err(bad(format!("--at-speed {v}: not a finite non-negative speed")))
        }
        v => v.map(|v| v * factor),
    };
    let result = match args.method {
        Method::Linear => linear(&template, &u, at_speed),
        Method::MonteCarlo => {
            let (samples, seed) = (args.samples.unwrap_or(100_000), args.seed.unwrap_or(1));
            monte_carlo(&template, &u, at_speed, samples, seed).map_err(bad)?
        }
    };
    let p = result.map_err(|e| (1, CliError::Input(format!("{}: {e}", source.name))))?;
    let warnings = source.conversion.warnings.clone();
    source.report_propagated(&warnings);
    if let Some(path) = &args.plot {
        let svg = tornado(&source.name, &p).map_err(|e| (1, e))?;
        plot::save(path, &svg, "uncertainty").map_err(|e| (BAD_INPUT, e))?;
    }
    let text = match args.format {
        Format::Json => {
            let mut s = serde_json::to_string_pretty(&to_json(&source, &u, &p, args)).expect("JSON");
            s.push('\n');
            s
        }
        Format::Text => to_text(&p, units),
    };
    output::print(&text).map_err(|e| (1, e))
}

/// For `stability` and `canonical` on a file with uncertainties: the
/// weave and capsize speeds with their linear spread (`factor` base speed
/// units per `unit`), or why they could not be propagated; `None` without
/// uncertainties.
pub fn spread_lines(source: &Source, factor: f64, unit: &str) -> Option<String> {
    if source.set.sigma.values().all(|s| *s == 0.0) {
        return None;
    }
    let propagated = source.set.template().map_err(|e| e.to_string()).and_then(|t| {
        let u = Uncertainties::new(&t, &source.set.sigma, &[], None).map_err(|e| e.to_string())?;
        linear(&t, &u, None).map_err(|e| e.to_string())
    });
    let mut out = String::from("with the file's uncertainties (linear, exact sensitivities):\n");
    match propagated {
        Ok(p) => {
            for (speed, label) in [(Speed::Weave, "weave speed"), (Speed::Capsize, "capsize speed")] {
                let line = find(&p, speed).map_or("none".to_owned(), |e| with_spread(e, factor, unit));
                out += &format!("  {label:<14} {line}\n");
            }
        }
        Err(e) => out += &format!("  not propagated: {e}\n"),
    }
    Some(out)
}

fn estimate_json(e: Option<&Estimate>, factor: f64) -> Value {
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

fn find(p: &Propagation, speed: Speed) -> Option<&Estimate> {
    p.estimates.iter().find(|e| e.speed == speed)
}

fn to_json(source: &Source, u: &Uncertainties, p: &Propagation, args: &UncertaintyArgs) -> Value {
    let units = source.set.units;
    let factor = units.table_speed_factor();
    let intervals: Vec<Value> = (0..p.hurwitz.intervals.len())
        .map(|i| {
            json!({
                "low": estimate_json(find(p, Speed::Low(i)), factor),
                "high": estimate_json(find(p, Speed::High(i)), factor),
            })
        })
        .collect();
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
    json!({
        "bicycle": source.name,
        "units": units.name(),
        "speed_unit": units.table_speed(),
        "method": match args.method { Method::Linear => "linear", Method::MonteCarlo => "monte-carlo" },
        "samples": sampling.map(|s| s.samples),
        "seed": sampling.map(|s| s.seed),
        "sigma": sigma,
        "weave_speed": estimate_json(find(p, Speed::Weave), factor),
        "capsize_speed": estimate_json(find(p, Speed::Capsize), factor),
        "stable_intervals": intervals,
        "contributions": contributions,
        "at_speed": args.at_speed,
        "probability_stable": p.probability_stable,
        "structure_changed": sampling.map(|s| s.structure_changed),
        "invalid_samples": sampling.map(|s| s.invalid),
    })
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

fn to_text(p: &Propagation, units: Units) -> String {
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

/// A tornado chart: the ten largest shares of the variance of the weave
/// and of the capsize speed, side by side.
fn tornado(name: &str, p: &Propagation) -> Result<String, CliError> {
    let (w, h) = (960u32, 420u32);
    plot::with_svg((w, h), |root| {
        let err = |e: DrawingAreaErrorKind<_>| CliError::Input(format!("--plot: {e}"));
        root.draw(&Text::new(
            format!("{name}: shares of the speeds' variance"),
            (20, 12),
            ("sans-serif", 18),
        ))
        .map_err(err)?;
        for (k, (speed, title)) in [(Speed::Weave, "weave speed"), (Speed::Capsize, "capsize speed")]
            .into_iter()
            .enumerate()
        {
            let x0 = 20 + k as i32 * (w as i32 / 2);
            root.draw(&Text::new(title, (x0, 44), ("sans-serif", 15)))
                .map_err(err)?;
            let shares = find(p, speed)
                .map(|e| e.contributions.clone())
                .unwrap_or_default();
            if shares.is_empty() {
                root.draw(&Text::new("no spread", (x0, 74), ("sans-serif", 13)))
                    .map_err(err)?;
            }
            for (row, (param, share)) in shares.iter().take(10).enumerate() {
                let y = 70 + row as i32 * 33;
                let len = (share.abs().min(1.0) * 300.0) as i32;
                let colour = if *share >= 0.0 {
                    BLUE.mix(0.6)
                } else {
                    RED.mix(0.6)
                };
                root.draw(&Text::new(param.to_string(), (x0, y + 6), ("sans-serif", 13)))
                    .map_err(err)?;
                root.draw(&Rectangle::new(
                    [(x0 + 70, y), (x0 + 70 + len.max(1), y + 22)],
                    colour.filled(),
                ))
                .map_err(err)?;
                root.draw(&Text::new(
                    format!("{:.1} %", 100.0 * share),
                    (x0 + 78 + len, y + 6),
                    ("sans-serif", 12),
                ))
                .map_err(err)?;
            }
        }
        Ok(())
    })
}
