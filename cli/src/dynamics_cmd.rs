//! `whipple modes`, `whipple response` and `whipple simulate`: how the
//! bicycle moves (the `whipple-dynamics` crate), in the benchmark's
//! coordinates, speeds in the parameter set's table units (mph or m/s),
//! angles in its angle units (degrees or radians), time in seconds.

use crate::analysis_cmd::{Report, Source};
use crate::{dynamics_plot, output, plot, Bicycle, CliError};
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use whipple_dynamics::modes::Modes;
use whipple_dynamics::plant::COORDINATES;
use whipple_dynamics::response::TransferFunction;
use whipple_dynamics::simulate::Simulation;
use whipple_dynamics::{spec, DynamicsError};
use whipple_model::number::compact;
use whipple_model::plausibility::Warning;
use whipple_report::json::{model_description, pretty};
use whipple_report::motion::{Motion, SimulateRequest};
use whipple_report::Range;

/// Output formats of the dynamics commands.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// A table to read.
    Text,
    /// JSON.
    Json,
}

/// `whipple modes`.
#[derive(Args)]
pub struct ModesArgs {
    #[command(flatten)]
    bicycle: Bicycle,
    /// One speed (mph for the thesis's units, m/s for SI).
    #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["from", "to", "step"])]
    speed: Option<f64>,
    /// First speed of a range (with --to and --step).
    #[arg(long, allow_hyphen_values = true, requires_all = ["to", "step"])]
    from: Option<f64>,
    /// Last speed of the range.
    #[arg(long, allow_hyphen_values = true, requires_all = ["from", "step"])]
    to: Option<f64>,
    /// Step of the range.
    #[arg(long, allow_hyphen_values = true, requires_all = ["from", "to"])]
    step: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Write an SVG: the modes' eigenvectors as phasors (and, over a range,
    /// the named eigenvalues against speed).
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

/// `whipple response`.
#[derive(Args)]
pub struct ResponseArgs {
    #[command(flatten)]
    bicycle: Bicycle,
    /// The speed (mph for the thesis's units, m/s for SI).
    #[arg(long, allow_hyphen_values = true)]
    speed: f64,
    /// The torque: steer-torque or lean-torque.
    #[arg(long)]
    input: String,
    /// The response: lean, steer, lean-rate or steer-rate.
    #[arg(long)]
    output: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Frequencies of the frequency response, Hz: LOW:HIGH:N, log spaced.
    #[arg(long, default_value = spec::DEFAULT_FREQUENCIES, value_name = "LOW:HIGH:N")]
    frequencies: String,
    /// Write an SVG Bode plot (magnitude and phase against frequency).
    #[arg(long, value_name = "FILE.svg")]
    bode: Option<PathBuf>,
}

/// `whipple simulate`.
#[derive(Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    bicycle: Bicycle,
    /// The speed (mph for the thesis's units, m/s for SI).
    #[arg(long, allow_hyphen_values = true)]
    speed: f64,
    /// The initial state: lean=..,steer=..,lean-rate=..,steer-rate=..
    /// (degrees and deg/s for the thesis's units, rad and rad/s for SI;
    /// unnamed states start at 0).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "modes")]
    initial: Option<String>,
    /// A torque: steer-torque=pulse:AMPLITUDE:START:END or
    /// steer-torque=step:AMPLITUDE:START (or lean-torque=...); torque in
    /// the parameter set's units (N m, or lbm in^2/s^2), times in s.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "modes")]
    input: Option<String>,
    /// Simulated time, s.
    #[arg(long, allow_hyphen_values = true)]
    duration: f64,
    /// Sample instants, from 0 to the duration.
    #[arg(long, default_value_t = 1001)]
    samples: usize,
    /// One simulation per mode, each from its eigenvector (its larger
    /// angle 1 degree).
    #[arg(long)]
    modes: bool,
    /// Output format on stdout (the samples as a table, or JSON).
    #[arg(long, value_enum, default_value_t = Format::Text)]
    format: Format,
    /// Write the samples as CSV (`-` for stdout): time, lean, steer, lean_rate, steer_rate.
    #[arg(long, value_name = "FILE.csv")]
    csv: Option<PathBuf>,
    /// Write an SVG of the angles and rates against time.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
}

/// A malformed option value.
fn usage(option: &str, why: impl std::fmt::Display) -> CliError {
    CliError::Usage(format!("{option}: {why}"))
}

/// A dynamics failure that an option's value caused.
fn at_option(option: &str) -> impl Fn(DynamicsError) -> CliError + '_ {
    move |e| match e {
        DynamicsError::Option(m) => CliError::Usage(m),
        e => usage(option, e),
    }
}

/// The bicycle `bicycle` names, with its units and finite model.
fn load(bicycle: &Bicycle) -> Result<Motion, CliError> {
    let source = Source::load(bicycle.preset.as_deref(), bicycle.params.as_deref())?;
    Ok(Motion::new(source))
}

/// The design's warnings, reported on stderr.
fn warnings(m: &Motion) -> Vec<Warning> {
    let w = m.warnings();
    m.source.report(&w);
    w
}

/// The speeds of `modes`, table units.
fn mode_speeds(a: &ModesArgs) -> Result<Vec<f64>, CliError> {
    match (a.speed, a.from, a.to, a.step) {
        (Some(v), ..) => Ok(vec![v]),
        (None, Some(from), Some(to), Some(step)) => Range { from, to, step }
            .speeds()
            .map_err(|e| CliError::Usage(e.to_string())),
        _ => Err(CliError::Usage(
            "give --speed V or --from A --to B --step S".into(),
        )),
    }
}

/// `whipple modes`.
pub fn modes_cmd(a: ModesArgs) -> Result<(), CliError> {
    let l = load(&a.bicycle)?;
    let speeds = mode_speeds(&a)?;
    let option = if a.speed.is_some() { "--speed" } else { "--from" };
    let all = l.modes(option, &speeds).map_err(at_option(option))?;
    let mut taken = false;
    if let Some(path) = &a.plot {
        let svg = dynamics_plot::modes(&l.source.name, &all, l.speed_factor(), l.units.table_speed())?;
        taken = plot::save(path, &svg, "modes")?;
    }
    let warnings = warnings(&l);
    output::report(
        &match a.format {
            Format::Json => pretty(&l.modes_json(&warnings, &all)),
            Format::Text => modes_text(&l, &all),
        },
        taken,
    )
}

fn modes_text(l: &Motion, all: &[Modes]) -> String {
    let unit = l.units.table_speed();
    let mut o = format!(
        "whipple modes: {} ({}); {}\n",
        l.source.name,
        model_description(&l.source),
        COORDINATES
    );
    o += "eigenvector: steer, lean rate and steer rate per unit lean, as magnitude and phase [deg]\n";
    for m in all {
        o += &format!("\nat {} {unit}\n", compact(m.speed / l.speed_factor()));
        o += "  mode      eigenvalue [1/s]             f [Hz]   zeta     t_half [s] t_double [s]  steer/lean         lean rate           steer rate\n";
        for x in &m.modes {
            let opt = |v: Option<f64>| v.map_or("-".to_owned(), |v| format!("{v:.4}"));
            let p = x.phasors();
            let ph = |k: usize| format!("{:>9.4} @ {:>7.2}", p[k].magnitude, p[k].phase_deg);
            o += &format!(
                "  {:<8} {:>11.5} {:>+11.5}i  {:>8.4}  {:>7}  {:>10} {:>10}  {}  {}  {}\n",
                x.name.name(),
                x.eigenvalue.re,
                x.eigenvalue.im,
                x.frequency_hz,
                opt(x.damping_ratio),
                opt(x.time_to_half),
                opt(x.time_to_double),
                ph(1),
                ph(2),
                ph(3)
            );
        }
    }
    o
}

/// `whipple response`.
pub fn response_cmd(a: ResponseArgs) -> Result<(), CliError> {
    let input = spec::input(&a.input).map_err(at_option("--input"))?;
    let output_name = spec::output(&a.output).map_err(at_option("--output"))?;
    let freqs = spec::frequencies(&a.frequencies).map_err(at_option("--frequencies"))?;
    let l = load(&a.bicycle)?;
    let r = l
        .response(a.speed, input, output_name, &freqs)
        .map_err(at_option("--speed"))?;
    let mut taken = false;
    if let Some(path) = &a.bode {
        let speed = format!("{} {}", compact(a.speed), l.units.table_speed());
        let svg = dynamics_plot::bode(&l.source.name, &speed, &r.transfer, &r.bode, r.weave_hz)?;
        taken = plot::save_as("--bode", path, &svg, "response")?;
    }
    let warnings = warnings(&l);
    output::report(
        &match a.format {
            Format::Json => pretty(&l.response_json(&warnings, &r)),
            Format::Text => response_text(&l, &r.transfer, r.weave_hz),
        },
        taken,
    )
}

fn poly_text(c: &[f64]) -> String {
    let n = c.len();
    if n == 0 {
        return "0".into();
    }
    let terms: Vec<String> = c
        .iter()
        .enumerate()
        .filter(|(_, x)| **x != 0.0)
        .map(|(k, x)| match n - 1 - k {
            0 => format!("{x:.6e}"),
            1 => format!("{x:.6e} s"),
            p => format!("{x:.6e} s^{p}"),
        })
        .collect();
    terms.join(" + ").replace("+ -", "- ")
}

fn response_text(l: &Motion, tf: &TransferFunction, weave: Option<f64>) -> String {
    let mut o = format!(
        "whipple response: {} ({}), {} to {} at {} {}\n{}\n\n",
        l.source.name,
        model_description(&l.source),
        tf.input.name(),
        tf.output.name(),
        compact(tf.speed / l.speed_factor()),
        l.units.table_speed(),
        COORDINATES
    );
    o += &format!("  numerator:   {}\n", poly_text(&tf.numerator));
    o += &format!("  denominator: {}\n", poly_text(&tf.denominator));
    let z = |v: &[whipple_model::system::Complex]| {
        v.iter()
            .map(|z| format!("{:.6} {:+.6}i", z.re, z.im))
            .collect::<Vec<_>>()
            .join(", ")
    };
    o += &format!("  poles: {}\n", z(&tf.poles));
    o += &format!(
        "  zeros: {}\n",
        if tf.zeros.is_empty() {
            "none".into()
        } else {
            z(&tf.zeros)
        }
    );
    let rhp = tf.right_half_plane_zeros();
    if !rhp.is_empty() {
        o += &format!(
            "  right-half-plane zeros: {} (non-minimum phase: the response first goes the wrong way, as in counter-steering)\n",
            z(&rhp)
        );
    }
    o += &format!(
        "  dc gain: {}\n",
        tf.dc_gain()
            .map_or("infinite (a pole at zero)".into(), |g| format!("{g:.6e}"))
    );
    o += &format!(
        "  weave frequency: {}\n",
        weave.map_or("none (no oscillatory weave at this speed)".into(), |f| format!(
            "{f:.4} Hz"
        ))
    );
    o
}

/// `whipple simulate`.
pub fn simulate_cmd(a: SimulateArgs) -> Result<(), CliError> {
    let request = SimulateRequest {
        speed: a.speed,
        duration: a.duration,
        samples: a.samples,
        initial: a.initial.as_deref(),
        input: a.input.as_deref(),
        modes: a.modes,
    };
    let l = load(&a.bicycle)?;
    let runs = l.simulate(&request).map_err(at_option("--duration"))?;
    let taken = write_simulation_files(&a, &l, &runs)?;
    let warnings = warnings(&l);
    output::report(
        &match a.format {
            Format::Json => pretty(&l.simulate_json(&warnings, &request, &runs)),
            Format::Text => simulation_text(&l, &runs),
        },
        taken,
    )
}

/// CSV text of one or more runs (a `run` column when there are several).
fn csv_text(runs: &[(String, Simulation)], angle_units: f64) -> String {
    let several = runs.len() > 1;
    let mut o = String::from(if several {
        "run,time,lean,steer,lean_rate,steer_rate\n"
    } else {
        "time,lean,steer,lean_rate,steer_rate\n"
    });
    for (name, s) in runs {
        for (t, x) in s.times.iter().zip(&s.states) {
            if several {
                o += name;
                o += ",";
            }
            let x = x.map(|v| v * angle_units);
            o += &format!("{t},{},{},{},{}\n", x[0], x[1], x[2], x[3]);
        }
    }
    o
}

fn simulation_text(l: &Motion, runs: &[(String, Simulation)]) -> String {
    let unit = l.angle_name();
    let mut o = format!(
        "whipple simulate: {} ({}); {}\n",
        l.source.name,
        model_description(&l.source),
        COORDINATES
    );
    for (name, s) in runs {
        o += &format!(
            "\n{name}\n  {:>10} {:>14} {:>14} {:>16} {:>16}\n",
            "time [s]",
            format!("lean [{unit}]"),
            format!("steer [{unit}]"),
            format!("lean rate [{unit}/s]"),
            format!("steer rate [{unit}/s]")
        );
        for (t, x) in s.times.iter().zip(&s.states) {
            let x = x.map(|v| v * l.angle_units());
            o += &format!(
                "  {t:>10.4} {:>14.6e} {:>14.6e} {:>16.6e} {:>16.6e}\n",
                x[0], x[1], x[2], x[3]
            );
        }
    }
    o
}

/// The plot and the CSV, all or none; whether one took stdout.
fn write_simulation_files(
    a: &SimulateArgs,
    l: &Motion,
    runs: &[(String, Simulation)],
) -> Result<bool, CliError> {
    let marker = format!("{}simulate", whipple_model::output::PREFIX);
    let svg = match &a.plot {
        Some(_) => {
            let svg = dynamics_plot::simulation(&l.source.name, runs, l.angle_units(), l.angle_name())?;
            Some(whipple_model::output::marked_xml(&marker, &svg))
        }
        None => None,
    };
    let table = a.csv.as_ref().map(|_| csv_text(runs, l.angle_units()));
    let mut outputs = Vec::new();
    for (option, path, extensions, content) in [
        ("--plot", &a.plot, &["svg"][..], &svg),
        ("--csv", &a.csv, &["csv"][..], &table),
    ] {
        if let (Some(path), Some(content)) = (path, content) {
            outputs.push((option, path, extensions, [content.as_bytes()]));
        }
    }
    let outputs: Vec<output::Output> = outputs
        .iter()
        .map(|(option, path, extensions, content)| output::Output {
            option,
            path,
            marker: &marker,
            extensions,
            content,
        })
        .collect();
    output::write_all(&outputs)
}
