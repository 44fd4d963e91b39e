//! The `whipple` command line.

mod analysis_cmd;
mod derive_cmd;
mod diff_cmd;
mod dynamics_cmd;
mod dynamics_plot;
mod explore_cmd;
mod output;
mod plot;
mod studio_cmd;
mod uncertainty_cmd;
mod walkthrough_cmd;

use clap::{Args, Parser, Subcommand, ValueEnum};
use std::path::PathBuf;
use std::process::ExitCode;

/// whipple: the linearized dynamics of the basic (Carvallo-Whipple) bicycle,
/// derived as in R. S. Hand's 1988 thesis.
#[derive(Parser)]
#[command(name = "whipple", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Let output files (-o, --csv, --plot) replace any existing regular
    /// file, not only one the same command shows it wrote.
    #[arg(long, global = true)]
    force: bool,
}

/// Output formats of `derive`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DeriveFormat {
    /// Human-readable plain text.
    Text,
    /// LaTeX (an `align*` environment per block).
    Latex,
    /// JSON with plain-text expressions.
    Json,
}

/// Output formats of `diff`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DiffFormat {
    /// Human-readable plain text.
    Text,
    /// JSON.
    Json,
}

/// Output formats of `stability`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum StabilityFormat {
    /// Human-readable plain text: the program's criteria table.
    Text,
    /// JSON.
    Json,
}

/// Output formats of `canonical`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CanonicalFormat {
    /// JSON.
    Json,
    /// Human-readable plain text.
    Text,
}

/// Where the bicycle's parameters come from.
#[derive(Args)]
#[group(required = true, multiple = false)]
pub struct Bicycle {
    /// A built-in parameter set: primitive, primitive-wheels, negative-tilt,
    /// trail, front-offset, schwinn-varsity, no-wheels, negative-trail, benchmark.
    #[arg(long)]
    preset: Option<String>,
    /// A parameter file: TOML or JSON (keys `units`, `form` and the parameters)
    /// or a BicycleParameters `.txt` file.
    #[arg(long, value_name = "FILE")]
    params: Option<PathBuf>,
}

#[derive(Subcommand)]
enum Command {
    /// Derive the lean and steer equations from the model definition and print them.
    Derive {
        /// The model: basic (default), or additions to it: steer-spring,
        /// steer-damper, front-gyrostat, rear-gyrostat, lean-feedback, joined by '+'
        /// (steer-spring-damper is spring and damper, all is all five).
        #[arg(long, value_name = "MODEL")]
        variant: Option<String>,
        /// The derivation route: lagrange (Chapter III), or newton-euler
        /// (Weir's and Döhring's forms, and the proof that both agree).
        #[arg(long, value_enum, default_value_t = derive_cmd::Route::Lagrange)]
        route: derive_cmd::Route,
        /// Output format.
        #[arg(long, value_enum, default_value_t = DeriveFormat::Text)]
        format: DeriveFormat,
    },
    /// The thesis's stability program: Routh-Hurwitz criteria against speed,
    /// exact stable speed intervals, and an eigenvalue cross-check.
    Stability {
        #[command(flatten)]
        bicycle: Bicycle,
        /// Output format.
        #[arg(long, value_enum, default_value_t = StabilityFormat::Text)]
        format: StabilityFormat,
        /// First table speed (mph for the thesis's units, m/s for SI; default 0.5).
        #[arg(long, allow_hyphen_values = true)]
        from: Option<f64>,
        /// Last table speed (default 50 mph, 20 m/s).
        #[arg(long, allow_hyphen_values = true)]
        to: Option<f64>,
        /// Table step (default 0.5).
        #[arg(long, allow_hyphen_values = true)]
        step: Option<f64>,
        /// Write an SVG plot of eigenvalues and criteria against speed.
        #[arg(long, value_name = "FILE")]
        plot: Option<PathBuf>,
    },
    /// Compare a published model (a TOML file) with the derivation, term by
    /// term; exit code 0 agrees, 1 differs, 2 bad file, 3 failed write. `--all` runs every
    /// shipped model in published/.
    Diff(diff_cmd::DiffArgs),
    /// The benchmark's canonical form M, C1, K0, K2 (roll, steer; C0 and K1
    /// too for bicycles with additions), eigenvalues at the given speeds, the
    /// stable speeds, crossings, and the weave and capsize speeds (m/s).
    Canonical {
        #[command(flatten)]
        bicycle: Bicycle,
        /// Speeds in m/s, comma separated (default 0,1,...,10).
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
        speeds: Option<Vec<f64>>,
        /// Output format: JSON unless asked, unlike the other commands, as
        /// the canonical form is mostly read by programs comparing it with
        /// the benchmark's.
        #[arg(long, value_enum, default_value_t = CanonicalFormat::Json)]
        format: CanonicalFormat,
        /// Write an SVG plot of the eigenvalues against speed.
        #[arg(long, value_name = "FILE")]
        plot: Option<PathBuf>,
    },
    /// A teaching walkthrough of the derivation, every equation printed by the engine at its step.
    Walkthrough(walkthrough_cmd::WalkthroughArgs),
    /// A stability map over two design parameters, each design's stable
    /// speeds exact: a PNG heat map (-o) and a CSV of every design (--csv).
    Explore(explore_cmd::ExploreArgs),
    /// The best design within bounds (lowest stable speed, or widest stable
    /// range), printed as a parameter file the other commands read.
    Optimize(explore_cmd::OptimizeArgs),
    /// Bicycles side by side: stable speeds, weave and capsize speeds, and
    /// their eigenvalues against speed overlaid (--plot).
    Compare(explore_cmd::CompareArgs),
    /// A local web page for studying a design: parameters, side view,
    /// eigenvalues against speed, maps and comparisons (Ctrl-C stops it).
    Studio(studio_cmd::StudioArgs),
    /// The modes at each speed: eigenvalues named weave, capsize and castor
    /// (followed through speed), frequencies, damping, times to half or
    /// double, and eigenvectors (lean, steer and their rates).
    Modes(dynamics_cmd::ModesArgs),
    /// A transfer function from a torque to a coordinate at one speed, with
    /// poles, zeros, the dc gain and a Bode plot (--bode).
    Response(dynamics_cmd::ResponseArgs),
    /// The exact time response from an initial state and a pulse or step
    /// torque, or each mode's own motion (--modes).
    Simulate(dynamics_cmd::SimulateArgs),
    /// How sure the weave and capsize speeds and the stable range are: the
    /// parameters' uncertainties propagated through the exact sensitivities
    /// (or by Monte Carlo), with each parameter's share; exit 2 on bad input.
    Uncertainty(uncertainty_cmd::UncertaintyArgs),
}

/// A failure the command reports before exiting non-zero.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The derivation failed.
    #[error("derivation failed: {0}")]
    Derive(#[from] whipple_derivation::bicycle::DeriveError),
    /// The input (parameter file, design) is wrong.
    #[error("{0}")]
    Input(String),
    /// The bicycle could not be loaded (preset, parameter file).
    #[error("{0}")]
    Source(#[from] whipple_report::SourceError),
    /// A report could not be made (a bad option, a failed cross-check).
    #[error("{0}")]
    Report(#[from] whipple_report::ReportError),
    /// The command line is malformed: an option's value is not one it
    /// takes (an unknown preset or variant, a non-finite number, a range
    /// that does not parse). Exit status 2, like clap's own refusals.
    #[error("{0}")]
    Usage(String),
    /// Writing the output failed.
    #[error("cannot write output: {0}")]
    Io(#[from] std::io::Error),
    /// Whoever read stdout has closed it: nothing more to say, to anyone.
    #[error("stdout closed")]
    Closed,
}

/// The exit status of a process killed by SIGPIPE (128 + 13), which a
/// shell reports for a writer whose reader went away.
const EXIT_CLOSED: u8 = 141;
/// The exit status of a malformed command line (clap's too).
const EXIT_USAGE: u8 = 2;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        // Help and version go to stdout through the same writer as every report.
        Err(e) if !e.use_stderr() => return exit(output::print(&e.render().to_string())),
        Err(e) => {
            output::diagnostic(&one_line(&e));
            return ExitCode::from(EXIT_USAGE);
        }
    };
    output::set_force(cli.force);
    match cli.command {
        // diff has its own exit codes: 0 agrees, 1 differs, 2 bad file, 3 failed write.
        Command::Diff(args) => match diff_cmd::run(&args) {
            Ok(code) => ExitCode::from(code),
            Err(CliError::Closed) => ExitCode::from(EXIT_CLOSED),
            // A failed write is not the file's fault: its own code, not 2.
            Err(e @ CliError::Io(_)) => {
                output::diagnostic(&e.to_string());
                ExitCode::from(diff_cmd::WRITE_FAILED)
            }
            Err(e) => {
                output::diagnostic(&e.to_string());
                ExitCode::from(diff_cmd::BAD_FILE)
            }
        },
        Command::Uncertainty(args) => uncertainty_cmd::main(&args),
        command => exit(run(command)),
    }
}

/// clap's refusal as one line, as every error is: its message with the
/// parts clap puts on lines of their own joined (a tip after `;`), without
/// the usage and the pointer to `--help`.
fn one_line(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let joined = text
        .split("\n\n")
        .filter(|p| !p.starts_with("Usage:") && !p.starts_with("For more information"))
        .map(|p| p.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|p| !p.is_empty())
        .collect::<Vec<_>>()
        .join("; ");
    joined.strip_prefix("error: ").unwrap_or(&joined).to_owned()
}

/// Every command but `diff`.
fn run(command: Command) -> Result<(), CliError> {
    match command {
        Command::Diff(args) => diff_cmd::run(&args).map(|_| ()),
        Command::Derive {
            variant,
            route,
            format,
        } => derive_cmd::run(variant.as_deref(), route, format),
        Command::Stability {
            bicycle,
            format,
            from,
            to,
            step,
            plot,
        } => analysis_cmd::Source::load(bicycle.preset.as_deref(), bicycle.params.as_deref())
            .map_err(CliError::from)
            .and_then(|source| {
                let range = (from.is_some() || to.is_some() || step.is_some()).then(|| {
                    let d = whipple_report::default_range(source.set.units);
                    whipple_report::Range {
                        from: from.unwrap_or(d.from),
                        to: to.unwrap_or(d.to),
                        step: step.unwrap_or(d.step),
                    }
                });
                analysis_cmd::stability(&source, range, format, plot.as_ref())
            }),
        Command::Canonical {
            bicycle,
            speeds,
            format,
            plot,
        } => analysis_cmd::Source::load(bicycle.preset.as_deref(), bicycle.params.as_deref())
            .map_err(CliError::from)
            .and_then(|source| analysis_cmd::canonical(&source, speeds, format, plot.as_ref())),
        Command::Walkthrough(args) => walkthrough_cmd::run(args),
        Command::Explore(args) => explore_cmd::explore(args),
        Command::Optimize(args) => explore_cmd::optimize_cmd(args),
        Command::Compare(args) => explore_cmd::compare_cmd(args),
        Command::Studio(args) => studio_cmd::run(args),
        Command::Modes(args) => dynamics_cmd::modes_cmd(args),
        Command::Response(args) => dynamics_cmd::response_cmd(args),
        Command::Simulate(args) => dynamics_cmd::simulate_cmd(args),
        Command::Uncertainty(args) => uncertainty_cmd::run(&args).map_err(|(_, e)| e),
    }
}

impl CliError {
    /// Whether the command line was malformed (exit status 2): a bad
    /// option value, an unknown preset, no bicycle named.
    fn is_usage(&self) -> bool {
        match self {
            CliError::Usage(_) => true,
            CliError::Source(e) => e.is_usage(),
            CliError::Report(e) => matches!(e, whipple_report::ReportError::BadOption { .. }),
            _ => false,
        }
    }
}

/// The exit status of a result, its error reported.
fn exit(result: Result<(), CliError>) -> ExitCode {
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Closed) => ExitCode::from(EXIT_CLOSED),
        Err(e) => {
            output::diagnostic(&e.to_string());
            if e.is_usage() {
                ExitCode::from(EXIT_USAGE)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
