//! Everything the program writes, for every command alike: reports on
//! stdout, diagnostics on stderr, and files, written atomically.
//!
//! A closed stdout (`| head -1`, `| true`) ends the program quietly with
//! the exit status of a process killed by SIGPIPE, as `cat` or `seq` do; a
//! failed write (`> /dev/full`) is an error message, never a panic. Files
//! are written atomically, and only over files the same command wrote.

use crate::CliError;
use std::io::{ErrorKind, Write};

/// Prints a report on stdout, flushed, so that a failed write is seen here.
pub fn print(text: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| match e.kind() {
            ErrorKind::BrokenPipe => CliError::Closed,
            _ => CliError::Io(e),
        })
}

/// Writes `whipple: {line}` on stderr. Nothing is left to report a failure
/// of stderr to, so one is ignored.
pub fn diagnostic(line: &str) {
    let _ = writeln!(std::io::stderr().lock(), "whipple: {line}");
}

pub use whipple_model::output::Output;

/// Writes every file of `outputs` atomically, after checking them all:
/// never over anything but a file the same command wrote
/// ([`whipple_model::output`]).
pub fn write_all(outputs: &[Output]) -> Result<(), CliError> {
    whipple_model::output::write_all(outputs).map_err(|e| CliError::Input(e.to_string()))
}
