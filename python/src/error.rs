//! Every error of the crates below, mapped once to the Python exception a
//! Python user expects: `FileNotFoundError`, `PermissionError` and `OSError`
//! for files; `ValueError` for bad values, naming the field or option as the
//! CLI does; `RuntimeError` for a failed internal check.

use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyPermissionError, PyRuntimeError, PyValueError};
use pyo3::PyErr;
use std::io::ErrorKind;
use whipple_model::params::ParameterError;
use whipple_report::{ReportError, SourceError};

/// What can go wrong below the package, in one type.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Loading the bicycle failed.
    #[error(transparent)]
    Source(#[from] SourceError),
    /// A report could not be made.
    #[error(transparent)]
    Report(#[from] ReportError),
    /// A map's or an optimisation's range is wrong.
    #[error(transparent)]
    Spec(#[from] whipple_explore::sweep::SpecError),
    /// The parameters cannot be varied as asked.
    #[error(transparent)]
    Parameters(#[from] ParameterError),
    /// A published model could not be compared.
    #[error(transparent)]
    Diff(#[from] whipple_diff::DiffError),
    /// The derivation failed.
    #[error("derivation failed: {0}")]
    Derive(#[from] whipple_derivation::bicycle::DeriveError),
    /// A dynamics computation failed (a bad speed or option, an overflow).
    #[error(transparent)]
    Dynamics(#[from] whipple_dynamics::DynamicsError),
    /// A model name is not known.
    #[error("variant: {0}")]
    Variant(#[from] whipple_derivation::bicycle::model::UnknownModel),
    /// An uncertainty could not be propagated.
    #[error(transparent)]
    Uncertainty(#[from] whipple_report::uncertainty::UncertaintyError),
    /// An argument of a Python call is wrong; the message names it.
    #[error("{0}")]
    Argument(String),
}

/// The exception for a failed read of `kind`.
fn io(kind: ErrorKind, message: String) -> PyErr {
    match kind {
        ErrorKind::NotFound => PyFileNotFoundError::new_err(message),
        ErrorKind::PermissionDenied => PyPermissionError::new_err(message),
        _ => PyOSError::new_err(message),
    }
}

impl From<Error> for PyErr {
    fn from(e: Error) -> PyErr {
        let message = e.to_string();
        match e {
            Error::Source(SourceError::Parameters(ParameterError::Io { kind, .. }))
            | Error::Parameters(ParameterError::Io { kind, .. })
            | Error::Diff(whipple_diff::DiffError::Io { kind, .. }) => io(kind, message),
            Error::Report(ReportError::CrossCheck { .. })
            | Error::Derive(_)
            | Error::Uncertainty(whipple_report::uncertainty::UncertaintyError::Design(_))
            | Error::Diff(whipple_diff::DiffError::Derive(_) | whipple_diff::DiffError::Internal(_)) => {
                PyRuntimeError::new_err(message)
            }
            _ => PyValueError::new_err(message),
        }
    }
}
