#![warn(missing_docs)]
//! The numerics of whipple: parameters and units, the presets of the
//! thesis's Appendix C and the benchmark bicycle, the coefficient functions
//! generated from the derivation at build time, and the stability analysis.

/// The coefficient functions generated from the derivation by
/// `whipple-codegen` (a browsable copy is `model/src/generated_coefficients.rs`).
pub mod generated {
    include!(concat!(env!("OUT_DIR"), "/coefficients.rs"));
}

pub mod benchmark;
pub mod params;
pub mod presets;
pub mod stability;
pub mod units;

pub use generated::Parameters;
