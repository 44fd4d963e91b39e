//! `whipple walkthrough`: the teaching walkthrough of the derivation, as
//! HTML, Markdown or LaTeX.

use crate::{output, CliError};
use clap::{Args, ValueEnum};
use std::path::PathBuf;
use whipple_derivation::bicycle::model::Additions;
use whipple_walkthrough::files::{stem, write_rendered};
use whipple_walkthrough::{build, Format, DEFAULT_PRESET};

/// The document formats.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DocumentFormat {
    /// One self-contained HTML page (MathML, no script).
    Html,
    /// Markdown with LaTeX math; figures are written beside the -o file.
    Md,
    /// A LaTeX document for pdflatex.
    Tex,
}

/// The command's options.
#[derive(Args)]
pub struct WalkthroughArgs {
    /// Output format: required, unlike the other commands' text default, as
    /// the walkthrough is a document in three equally usual forms (a page,
    /// Markdown, LaTeX) and none of them is a terminal's report.
    #[arg(long, value_enum)]
    format: DocumentFormat,
    /// Write to FILE (atomically) instead of standard output (`-`).
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
    /// The model: basic (default), or additions to it: steer-spring,
    /// steer-damper, front-gyrostat, rear-gyrostat, joined by '+'.
    #[arg(long, value_name = "MODEL")]
    variant: Option<String>,
    /// The preset of the worked example (default schwinn-varsity).
    #[arg(long, value_name = "NAME")]
    preset: Option<String>,
}

/// Runs the command.
pub fn run(args: WalkthroughArgs) -> Result<(), CliError> {
    let additions = match &args.variant {
        None => Additions::NONE,
        Some(v) => Additions::from_name(v).map_err(|e| CliError::Usage(format!("--variant: {e}")))?,
    };
    let preset = args.preset.as_deref().unwrap_or(DEFAULT_PRESET);
    let w = build(additions, preset).map_err(|e| match e {
        whipple_walkthrough::WalkthroughError::Example(e) => CliError::Usage(format!("--preset: {e}")),
        other => CliError::Input(other.to_string()),
    })?;
    let format = match args.format {
        DocumentFormat::Html => Format::Html,
        DocumentFormat::Md => Format::Markdown,
        DocumentFormat::Tex => Format::Latex,
    };
    match args.output.as_deref().filter(|p| !output::is_stdout(p)) {
        Some(path) => {
            let rendered = w.render(format, &stem(path));
            let written = write_rendered(path, &rendered, format, output::replace())
                .map_err(|e| CliError::Input(e.to_string()))?;
            for p in written {
                output::diagnostic(&format!("wrote {}", p.display()));
            }
        }
        None => {
            let rendered = w.render(format, "walkthrough");
            if !rendered.companions.is_empty() {
                output::diagnostic("note: the figures are separate SVG files, written only with -o FILE");
            }
            output::print(&rendered.main)?;
        }
    }
    Ok(())
}
