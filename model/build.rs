//! Regenerates the coefficient modules from the derivation into `OUT_DIR`:
//! `basic.rs` for the basic bicycle and `augmented.rs` for the basic bicycle
//! with all five additions (steer spring, steer damper, front and rear
//! gyrostats, lean feedback), each with its exact derivatives by every
//! parameter (`sensitivities`) and its arithmetic over any number type
//! (`coefficients_in`, for the certified signs). A build has no graceful recovery: failures panic with the
//! reason. The derivation is a build-dependency, so Cargo reruns this script
//! whenever it changes; only this file needs a `rerun-if-changed` line.

use whipple_codegen::{Additions, Generator};

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    for (module, additions) in [("basic", Additions::NONE), ("augmented", Additions::ALL)] {
        Generator::new()
            .additions(additions)
            .module_name(module)
            .sensitivities(true)
            .generic_arithmetic(true)
            .generate()
            .unwrap();
    }
}
