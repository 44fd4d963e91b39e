//! `whipple diff`: a published model against the derivation, term by term.
//! Exit code 0 when everything agrees, 1 when something differs (by the
//! comparison, or as reported where the printed form is unavailable), 2 for
//! a bad (or unreadable) file or a malformed command line, 3 when the
//! report cannot be written (a full disk is not a bad file).

use crate::{output, CliError, DiffFormat};
use clap::Args;
use std::path::{Path, PathBuf};
use whipple_diff::{diff, FileVerdict, PublishedModel, Report};

/// Arguments of `whipple diff`.
#[derive(Args)]
pub struct DiffArgs {
    /// A published-model file (TOML; see docs/published-models.md).
    #[arg(value_name = "FILE", required_unless_present_any = ["all", "dir"], conflicts_with = "all")]
    file: Option<PathBuf>,
    /// Every shipped model: the `.toml` files of `published/`, one verdict each.
    #[arg(long)]
    all: bool,
    /// The directory `--all` reads (default: ./published, else the workspace's).
    #[arg(long, value_name = "DIR")]
    dir: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = DiffFormat::Text)]
    format: DiffFormat,
}

const AGREES: u8 = 0;
const DIFFERS: u8 = 1;
/// The exit code for a bad or unreadable file.
pub const BAD_FILE: u8 = 2;
/// The exit code when the report cannot be written.
pub const WRITE_FAILED: u8 = 3;

/// Runs the command and returns its exit code; an error only when the
/// output cannot be written.
pub fn run(args: &DiffArgs) -> Result<u8, CliError> {
    // Checked here, not by clap: its refusal prints a usage line that
    // cannot be followed (FILE and --all exclude each other).
    if args.dir.is_some() && !args.all {
        return Err(CliError::Usage("--dir needs --all".into()));
    }
    match &args.file {
        Some(path) => one(path, args.format),
        None => all(args.dir.as_deref(), args.format),
    }
}

fn compare(path: &Path) -> Result<Report, whipple_diff::DiffError> {
    let model = PublishedModel::from_path(path)?;
    diff(&model)
}

fn code_of(report: &Report) -> u8 {
    match report.verdict() {
        FileVerdict::Agrees => AGREES,
        // A difference reported by another work, not found by the
        // comparison, is still a difference the user should see.
        FileVerdict::Differs | FileVerdict::Reported => DIFFERS,
    }
}

fn one(path: &Path, format: DiffFormat) -> Result<u8, CliError> {
    match compare(path) {
        Ok(report) => {
            let text = match format {
                DiffFormat::Json => {
                    let mut s = serde_json::to_string_pretty(&report.to_json()).expect("JSON serialises");
                    s.push('\n');
                    s
                }
                DiffFormat::Text => report.to_text(),
            };
            output::print(&text)?;
            Ok(code_of(&report))
        }
        Err(e) => {
            output::diagnostic(&e.to_string());
            Ok(BAD_FILE)
        }
    }
}

/// The directory of shipped models.
fn shipped(dir: Option<&Path>) -> PathBuf {
    if let Some(d) = dir {
        return d.to_owned();
    }
    let here = PathBuf::from("published");
    if here.is_dir() {
        return here;
    }
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../published")
}

fn all(dir: Option<&Path>, format: DiffFormat) -> Result<u8, CliError> {
    let dir = shipped(dir);
    let mut files: Vec<PathBuf> = match std::fs::read_dir(&dir) {
        Ok(entries) => entries
            .filter_map(Result::ok)
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|e| e == "toml"))
            .collect(),
        Err(e) => {
            output::diagnostic(&format!("cannot read {}: {e}", dir.display()));
            return Ok(BAD_FILE);
        }
    };
    if files.is_empty() {
        output::diagnostic(&format!("--all: {} has no .toml files to compare", dir.display()));
        return Ok(BAD_FILE);
    }
    files.sort();
    let mut code = AGREES;
    let mut summaries = Vec::new();
    let mut lines = String::new();
    let width = files
        .iter()
        .filter_map(|p| p.file_name())
        .map(|f| f.to_string_lossy().chars().count())
        .max()
        .unwrap_or(0);
    for path in &files {
        match compare(path) {
            Ok(report) => {
                code = code.max(code_of(&report));
                let s = report.summary();
                let name = s.file.clone();
                let differing = report.differing();
                let detail = if differing.is_empty() {
                    String::new()
                } else {
                    format!("  {}", differing.join(", "))
                };
                lines.push_str(&format!(
                    "{name:<width$}  {:<8}  {:<13}{detail}\n",
                    report.verdict().name(),
                    report.source.coefficients.name(),
                ));
                summaries.push(s);
            }
            Err(e) => {
                output::diagnostic(&e.to_string());
                code = BAD_FILE;
            }
        }
    }
    let text = match format {
        DiffFormat::Json => {
            let mut s = serde_json::to_string_pretty(&summaries).expect("JSON serialises");
            s.push('\n');
            s
        }
        DiffFormat::Text => lines,
    };
    output::print(&text)?;
    Ok(code)
}
