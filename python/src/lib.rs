#![warn(missing_docs)]
//! The Python package `whipple`: PyO3 bindings over the whipple crates. A
//! face: it parses Python values, calls `whipple-report`,
//! `whipple-model`, `whipple-explore`, `whipple-dynamics`, `whipple-diff` and
//! `whipple-derivation`, and formats numbers as numpy arrays; it computes
//! nothing of its own. Every error is mapped once (`error::Error`).

mod bicycle;
mod dynamics;
mod error;
mod explore;
mod stability;
mod text;
mod uncertainty;

use pyo3::prelude::*;

/// The native module, re-exported by the package `whipple`.
#[pymodule]
fn _whipple(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<bicycle::Bicycle>()?;
    m.add_class::<stability::Stability>()?;
    m.add_class::<stability::Crossing>()?;
    m.add_class::<explore::Optimum>()?;
    m.add_class::<text::DiffReport>()?;
    m.add_class::<uncertainty::Uncertainty>()?;
    m.add_class::<uncertainty::Estimate>()?;
    m.add_function(wrap_pyfunction!(explore::explore, m)?)?;
    m.add_function(wrap_pyfunction!(explore::optimize, m)?)?;
    m.add_function(wrap_pyfunction!(text::derive, m)?)?;
    m.add_function(wrap_pyfunction!(text::diff, m)?)?;
    m.add("PRESETS", whipple_model::presets::NAMES.to_vec())?;
    Ok(())
}
