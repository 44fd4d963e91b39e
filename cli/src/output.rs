//! Everything the program writes, for every command alike: reports on
//! stdout, diagnostics on stderr, and files, written atomically.
//!
//! A closed stdout (`| head -1`, `| true`) ends the program quietly with
//! the exit status of a process killed by SIGPIPE, as `cat` or `seq` do; a
//! failed write (`> /dev/full`) is an error message, never a panic. Files
//! are written atomically, all or none, and only over files the same
//! command wrote unless `--force` was given; a file named `-` is standard
//! output, and then the command's report goes to stderr.

use crate::CliError;
use std::io::{ErrorKind, Write};
use std::path::Path;
use std::sync::OnceLock;
use whipple_model::output::{Replace, Staged};

/// The file name that stands for standard output (`-o -`, `--csv -`).
pub const STDOUT: &str = "-";

/// Which existing files outputs may replace, set once from `--force`.
static REPLACE: OnceLock<Replace> = OnceLock::new();

/// Records `--force` for every output of this run.
pub fn set_force(force: bool) {
    let _ = REPLACE.set(if force { Replace::Any } else { Replace::Ours });
}

/// Which existing files outputs may replace (`--force`: any regular file).
pub fn replace() -> Replace {
    REPLACE.get().copied().unwrap_or(Replace::Ours)
}

/// Whether `path` names standard output.
pub fn is_stdout(path: &Path) -> bool {
    path.as_os_str() == STDOUT
}

/// Prints a report on stdout, flushed, so that a failed write is seen here.
pub fn print(text: &str) -> Result<(), CliError> {
    print_bytes(&[text.as_bytes()])
}

/// Writes `whipple: {line}` on stderr. Nothing is left to report a failure
/// of stderr to, so one is ignored.
pub fn diagnostic(line: &str) {
    let _ = writeln!(std::io::stderr().lock(), "whipple: {line}");
}

pub use whipple_model::output::Output;

/// Writes every file of `outputs` atomically and all or none, after
/// checking them all: never over anything but a file the same command
/// wrote, unless `--force` ([`whipple_model::output`]). The one named `-`
/// (at most one) goes to stdout, after the files: whether one did, so that
/// the report goes to stderr instead ([`report`]).
pub fn write_all(outputs: &[Output]) -> Result<bool, CliError> {
    write_all_staged(outputs, Vec::new())
}

/// Begins a table that is written while it is computed
/// ([`whipple_model::output::Staged`]): checked now, put in place by
/// [`write_all_staged`]; for stdout (`-`) it waits in a scratch file.
pub fn stage(output: &Output) -> Result<Staged, CliError> {
    match is_stdout(output.path) {
        true => Staged::scratch(output),
        false => Staged::begin(output, replace()),
    }
    .map_err(|e| CliError::Input(e.to_string()))
}

/// [`write_all`] with tables already `staged` ([`stage`]): every file put
/// in place or none, then whatever goes to stdout; whether stdout was taken.
pub fn write_all_staged(outputs: &[Output], staged: Vec<Staged>) -> Result<bool, CliError> {
    let (scratch, staged): (Vec<Staged>, Vec<Staged>) = staged.into_iter().partition(Staged::is_scratch);
    // In the order of the command line's outputs: the files, then tables.
    let piped: Vec<String> = outputs
        .iter()
        .filter(|o| is_stdout(o.path))
        .map(|o| o.option.to_owned())
        .chain(scratch.iter().map(|s| s.option().to_owned()))
        .collect();
    let files: Vec<Output> = outputs.iter().filter(|o| !is_stdout(o.path)).copied().collect();
    if let [first, second, ..] = piped.as_slice() {
        return Err(CliError::Usage(format!(
            "{second} -: stdout is already the output of {first}: give one of them a file name"
        )));
    }
    whipple_model::output::write_all_staged(&files, staged, replace())
        .map_err(|e| CliError::Input(e.to_string()))?;
    for table in scratch {
        let mut out = std::io::stdout().lock();
        table
            .copy_to(&mut out)
            .and_then(|()| out.flush())
            .map_err(stdout_error)?;
    }
    for o in outputs.iter().filter(|o| is_stdout(o.path)) {
        print_bytes(o.content)?;
    }
    Ok(!piped.is_empty())
}

/// Prints a command's report: on stdout, or on stderr when an output
/// took stdout.
pub fn report(text: &str, stdout_taken: bool) -> Result<(), CliError> {
    if stdout_taken {
        let _ = std::io::stderr().lock().write_all(text.as_bytes());
        return Ok(());
    }
    print(text)
}

/// Streams a command's report (see [`report`]) through a buffer, so that
/// a long one is never held whole in memory.
pub fn stream(
    stdout_taken: bool,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), CliError> {
    if stdout_taken {
        let mut err = std::io::BufWriter::new(std::io::stderr().lock());
        let _ = write(&mut err).and_then(|()| err.flush());
        return Ok(());
    }
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    write(&mut out).and_then(|()| out.flush()).map_err(stdout_error)
}

/// Writes pieces on stdout, flushed.
fn print_bytes(pieces: &[&[u8]]) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    pieces
        .iter()
        .try_for_each(|p| out.write_all(p))
        .and_then(|()| out.flush())
        .map_err(stdout_error)
}

fn stdout_error(e: std::io::Error) -> CliError {
    match e.kind() {
        ErrorKind::BrokenPipe => CliError::Closed,
        _ => CliError::Io(e),
    }
}
