//! A long randomized run of the parser (outside CI): random bytes and random
//! token soups, each parsed; a panic or an input taking over a second (a hang) fails
//! the run, and every successful parse must print and parse back to the
//! same id.
//!
//! `cargo run --release -p whipple-derivation --example fuzz_parser -- [inputs] [seed]`

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};
use whipple_derivation::engine::Context;

const TOKENS: &[&str] = &[
    "x", "y", "q", "m_r", "lambda", "0", "1", "2", "3/4", "0.5", "1e3", "1e400", "+", "-", "*", "/", "^",
    "(", ")", "'", "sin(", "cos(", "sqrt(", "dot(", "^(-1)", "^(1/2)", "^1000000", " ", "((", "))", "--",
    "x'", "q''",
];

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// A random well-formed expression.
fn valid(rng: &mut Rng, depth: usize) -> String {
    const LEAVES: &[&str] = &[
        "x", "y", "q'", "q''", "m_r", "lambda", "2", "3/4", "0.25", "1e3", "7",
    ];
    if depth == 0 || rng.below(3) == 0 {
        return LEAVES[rng.below(LEAVES.len())].to_owned();
    }
    let a = valid(rng, depth - 1);
    let b = valid(rng, depth - 1);
    match rng.below(9) {
        0 => format!("{a} + {b}"),
        1 => format!("{a} - {b}"),
        2 => format!("({a})*({b})"),
        3 => format!("({a})/(1 + ({b})^2)"),
        4 => format!("({a})^{}", rng.below(5)),
        5 => format!("sin({a})"),
        6 => format!("cos({a})"),
        7 => format!("sqrt(2 + ({a})^2)"),
        _ => format!("-({a})"),
    }
}

fn input(rng: &mut Rng) -> String {
    match rng.below(4) {
        3 => valid(rng, 5),
        0 => {
            let n = rng.below(40);
            let bytes: Vec<u8> = (0..n).map(|_| rng.next() as u8).collect();
            String::from_utf8_lossy(&bytes).into_owned()
        }
        _ => {
            let n = 1 + rng.below(30);
            (0..n).map(|_| TOKENS[rng.below(TOKENS.len())]).collect()
        }
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let count: u64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(1_000_000);
    let seed: u64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(0x5eed);
    let mut rng = Rng(seed | 1);
    let mut ok = 0u64;
    let mut slowest = (Duration::ZERO, String::new());
    let start = Instant::now();
    let mut ctx = Context::new();
    for i in 0..count {
        if i % 10_000 == 0 {
            ctx = Context::new(); // keep the arena small
        }
        let text = input(&mut rng);
        let t0 = Instant::now();
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            ctx.parse(&text).ok().map(|e| {
                let printed = ctx.to_text(e);
                let back = ctx.parse(&printed);
                assert_eq!(
                    back.as_ref().ok(),
                    Some(&e),
                    "{text:?} printed as {printed:?} parsed as {back:?}"
                );
            })
        }));
        let dt = t0.elapsed();
        if dt > slowest.0 {
            slowest = (dt, text.clone());
        }
        match outcome {
            Ok(Some(())) => ok += 1,
            Ok(None) => {}
            Err(_) => panic!("panic on input {text:?}"),
        }
        assert!(dt < Duration::from_secs(1), "input {text:?} took {dt:?}");
    }
    println!(
        "{count} inputs ({ok} parsed and round-tripped, {} rejected) in {:.1} s; no panic, no hang; slowest {:?}: {:?}",
        count - ok,
        start.elapsed().as_secs_f64(),
        slowest.0,
        slowest.1
    );
}
