//! Regenerates the coefficient module from the derivation into `OUT_DIR`.

use std::time::Instant;

fn main() {
    for input in ["../derive/src", "../codegen/src", "build.rs"] {
        println!("cargo:rerun-if-changed={input}");
    }
    let start = Instant::now();
    let report = whipple_codegen::Generator::new()
        .file_name("coefficients.rs")
        .generate()
        .unwrap();
    let elapsed = start.elapsed();
    // The build script's own cost, readable with `cargo build -vv`.
    println!(
        "cargo:rustc-env=WHIPPLE_CODEGEN_MILLIS={:.1}",
        elapsed.as_secs_f64() * 1e3
    );
    let _ = report;
}
