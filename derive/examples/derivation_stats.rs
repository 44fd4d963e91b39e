//! Prints what one derivation costs: wall time, peak resident memory, arena
//! size and bytes per node, and the DAG size of the final coefficients.
//!
//! `cargo run --release -p whipple-derivation --example derivation_stats`

use std::time::Instant;
use whipple_derivation::bicycle::{derive, model::ModelDefinition};
use whipple_derivation::engine::Context;

fn peak_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn main() {
    let start = Instant::now();
    let mut ctx = Context::new();
    let model = ModelDefinition::basic(&mut ctx);
    let d = derive(&mut ctx, model).expect("the derivation succeeds");
    let elapsed = start.elapsed();
    let ch = &d.characteristic;
    let mut roots: Vec<_> = ch.velocity_symbols.iter().map(|v| v.2).collect();
    let r: Vec<_> = [0, 2, 4].iter().map(|&k| ch.r(&ctx, k)).collect();
    let r_raw: Vec<_> = r.iter().map(|&e| ch.in_raw(&mut ctx, e).unwrap()).collect();
    roots.extend(&r_raw);
    let m = [d.reduced.mass, d.reduced.damping, d.reduced.stiffness];
    let matrix_roots: Vec<_> = m.iter().flat_map(|x| x.iter().flatten().copied()).collect();
    println!("derivation time      {:.2} ms", elapsed.as_secs_f64() * 1e3);
    println!(
        "peak resident memory {} KiB",
        peak_rss_kib().map_or("unknown".into(), |k| k.to_string())
    );
    println!("arena nodes          {}", ctx.len());
    println!(
        "arena bytes/node     {:.1}",
        ctx.heap_bytes() as f64 / ctx.len() as f64
    );
    println!("M, C, K DAG nodes    {}", ctx.dag_size(&matrix_roots));
    println!("a0..e2, r0..r4 nodes {}", ctx.dag_size(&roots));
}
