//! Prints the generated module and its operation counts.
//!
//! `cargo run --release -p whipple-codegen --example generate`

fn main() {
    let start = std::time::Instant::now();
    let (source, report) = whipple_codegen::source().expect("generation succeeds");
    eprintln!(
        "generated {} bytes in {:.1} ms",
        source.len(),
        start.elapsed().as_secs_f64() * 1e3
    );
    eprintln!("{}", report.summary());
    print!("{source}");
}
