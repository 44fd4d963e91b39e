//! Generates the coefficient module of every one of the sixteen models (the
//! basic bicycle and each combination of the four additions) into
//! `OUT_DIR`, for the test that compares each with its derivation.

use whipple_codegen::{Additions, Generator};

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    // The isolation test reads the dependency graph for the platform it
    // runs on: the graph of every platform needs crates (Windows-only ones)
    // that a build here never downloads, and the test must work offline.
    let target = std::env::var("TARGET").expect("cargo sets TARGET for build scripts");
    println!("cargo:rustc-env=WHIPPLE_TARGET={target}");
    for set in Additions::every() {
        Generator::new()
            .additions(set)
            .module_name(&format!("model_{}", set.name().replace(['-', '+'], "_")))
            .generate()
            .unwrap();
    }
}
