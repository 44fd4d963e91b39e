//! `whipple uncertainty`: how sure the weave and capsize speeds and the ends
//! of the stable speed range are, given the parameters' standard
//! deviations; which parameter matters most. Parses, calls
//! [`whipple_uncertainty`], formats.

use crate::analysis_cmd::{Report, Source};
use crate::{output, plot, CliError};
use clap::{ArgGroup, Args, ValueEnum};
use plotters::prelude::*;
use std::path::PathBuf;
use whipple_report::json::pretty;
use whipple_report::uncertainty::{self, find, propagate, Request, UncertaintyError};
use whipple_uncertainty::propagate::Propagation;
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
    let correlations = match &args.correlations {
        Some(path) => Some(
            whipple_model::files::read_text(path)
                .map_err(|e| bad(format!("--correlations {}: {e}", path.display())))?,
        ),
        None => None,
    };
    let request = Request {
        method: match args.method {
            Method::Linear => uncertainty::Method::Linear,
            Method::MonteCarlo => uncertainty::Method::MonteCarlo {
                samples: args.samples.unwrap_or(100_000),
                seed: args.seed.unwrap_or(1),
            },
        },
        sigma: &args.sigma,
        correlations: correlations.as_deref(),
        at_speed: args.at_speed,
    };
    let (u, p) = propagate(&source, &request).map_err(|e| match e {
        UncertaintyError::Input(_) => bad(e),
        UncertaintyError::Design(_) => (1, CliError::Input(e.to_string())),
    })?;
    let units = source.set.units;
    let warnings = source.conversion.warnings.clone();
    source.report_propagated(&warnings);
    if let Some(path) = &args.plot {
        let svg = tornado(&source.name, &p).map_err(|e| (1, e))?;
        plot::save(path, &svg, "uncertainty").map_err(|e| (BAD_INPUT, e))?;
    }
    let text = match args.format {
        Format::Json => pretty(&uncertainty::json(&source, &u, &p, args.at_speed)),
        Format::Text => uncertainty::text(&p, units),
    };
    output::print(&text).map_err(|e| (1, e))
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
