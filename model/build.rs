//! Regenerates the coefficient module from the derivation into `OUT_DIR`.
//! A build has no graceful recovery: failures panic with the reason.

fn main() {
    for input in ["../derive/src", "../codegen/src", "build.rs"] {
        println!("cargo:rerun-if-changed={input}");
    }
    whipple_codegen::Generator::new()
        .file_name("coefficients.rs")
        .generate()
        .unwrap();
}
