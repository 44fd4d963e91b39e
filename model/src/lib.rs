#![warn(missing_docs)]
//! The numerics of whipple: parameters and units, the presets of the
//! thesis's Appendix C and the benchmark bicycle, the coefficient functions
//! generated from the derivation at build time, and the stability analysis.

/// The coefficient functions generated from the derivation by
/// `whipple-codegen` at build time (browsable copies, checked by a test, are
/// in `model/generated/`).
pub mod generated {
    /// The basic bicycle.
    pub mod basic {
        include!(concat!(env!("OUT_DIR"), "/basic.rs"));
    }

    /// The basic bicycle with all five additions: steer spring `k_psi`,
    /// steer damper `c_psi`, front and rear gyrostats `H_gf`, `H_gr`, and
    /// lean feedback `k_chi`, `c_chi`.
    pub mod augmented {
        include!(concat!(env!("OUT_DIR"), "/augmented.rs"));
    }

    pub use basic::{coefficients, Coefficients, MatrixCoefficients, Parameters};
}

/// The text of each generated module, as the build script wrote it: (module, source).
pub const GENERATED_SOURCES: [(&str, &str); 2] = [
    ("basic", include_str!(concat!(env!("OUT_DIR"), "/basic.rs"))),
    (
        "augmented",
        include_str!(concat!(env!("OUT_DIR"), "/augmented.rs")),
    ),
];

pub mod benchmark;
pub mod certify;
pub mod describe;
pub mod design;
pub mod error;
pub mod files;
pub mod finite;
pub mod form;
pub mod hurwitz;
pub mod number;
pub mod output;
pub mod params;
pub mod plausibility;
pub mod presets;
pub mod quartic;
pub mod roots;
pub mod scalar;
pub mod sensitivity;
pub mod split_fork;
pub mod stability;
pub mod system;
pub mod units;
pub mod values;

pub use generated::Parameters;
