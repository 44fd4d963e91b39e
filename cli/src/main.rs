//! The `whipple` command line.

mod derive_cmd;

use clap::{Parser, Subcommand, ValueEnum};
use std::process::ExitCode;

/// whipple: the linearized dynamics of the basic (Carvallo-Whipple) bicycle,
/// derived as in R. S. Hand's 1988 thesis.
#[derive(Parser)]
#[command(name = "whipple", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Output formats.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Human-readable plain text.
    Text,
    /// LaTeX (an `align*` environment per block).
    Latex,
    /// JSON with plain-text expressions.
    Json,
}

#[derive(Subcommand)]
enum Command {
    /// Derive the lean and steer equations from the model definition and print them.
    Derive {
        /// A variant of the basic model.
        #[arg(long, value_parser = ["steer-spring-damper", "front-gyrostat", "rear-gyrostat"])]
        variant: Option<String>,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
}

/// A failure the command reports before exiting non-zero.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The derivation failed.
    #[error("derivation failed: {0}")]
    Derive(#[from] whipple_derivation::bicycle::DeriveError),
    /// Writing the output failed.
    #[error("cannot write output: {0}")]
    Io(#[from] std::io::Error),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Derive { variant, format } => derive_cmd::run(variant.as_deref(), format),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("whipple: {e}");
            ExitCode::FAILURE
        }
    }
}
