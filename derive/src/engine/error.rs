//! Errors of the symbolic engine.

use thiserror::Error;

/// What can go wrong in symbolic manipulation.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum EngineError {
    /// `x^k` with `x == 0` and `k < 0`.
    #[error("division by zero")]
    DivisionByZero,
    /// A series was asked for a function with no expansion about the point.
    #[error("no series expansion: {0}")]
    NoExpansion(String),
    /// An exact number would exceed the size limit.
    #[error("number too large: {0}")]
    TooLarge(String),
    /// An implicit equation could not be solved order by order.
    #[error("implicit solve failed: {0}")]
    ImplicitSolve(String),
}
