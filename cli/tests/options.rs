//! Every command validates every option whether or not it is used, and
//! refuses an option that would do nothing: one table, each row a command
//! line that must be refused as malformed (exit 2) with a message naming
//! the option, and beside each a line that differs only where the refusal
//! is and must succeed (so a row cannot pass by refusing everything).

use std::process::{Command, Output};

fn whipple(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_whipple"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// (refused command line, what its message names, a line that works).
type Row = (&'static [&'static str], &'static str, &'static [&'static str]);

const SCHWINN: &str = "schwinn-varsity";

const ROWS: &[Row] = &[
    // compare: --to is validated without --plot, and does nothing without it.
    (
        &["compare", SCHWINN, "--to", "NaN"],
        "--to",
        &["compare", SCHWINN],
    ),
    (&["compare", SCHWINN, "--to", "-1"], "--to", &["compare", SCHWINN]),
    (&["compare", SCHWINN, "--to", "0"], "--to", &["compare", SCHWINN]),
    (
        &["compare", SCHWINN, "--to", "20"],
        "--plot",
        &["compare", SCHWINN, "--plot", "-", "--to", "20"],
    ),
    // optimize: --min-width counts bands of min-stable-speed only.
    (
        &[
            "optimize",
            "--preset",
            SCHWINN,
            "--vary",
            "c_f=0:1",
            "--objective",
            "max-stable-width",
            "--min-width",
            "2",
        ],
        "--min-width",
        &[
            "optimize",
            "--preset",
            SCHWINN,
            "--vary",
            "c_f=0:1",
            "--objective",
            "min-stable-speed",
            "--min-width",
            "2",
        ],
    ),
    (
        &[
            "optimize",
            "--preset",
            SCHWINN,
            "--vary",
            "c_f=0:1",
            "--objective",
            "max-stable-width",
            "--min-width",
            "NaN",
        ],
        "--min-width",
        &[
            "optimize",
            "--preset",
            SCHWINN,
            "--vary",
            "c_f=0:1",
            "--objective",
            "max-stable-width",
        ],
    ),
    (
        &[
            "optimize",
            "--preset",
            SCHWINN,
            "--vary",
            "c_f=0:1",
            "--objective",
            "settling-time",
            "--at-speed",
            "10",
            "--min-width",
            "1",
        ],
        "--min-width",
        &[
            "optimize",
            "--preset",
            SCHWINN,
            "--vary",
            "c_f=0:1",
            "--objective",
            "settling-time",
            "--at-speed",
            "10",
        ],
    ),
    // The speed metrics count every speed: a scope does nothing.
    (
        &[
            "optimize",
            "--preset",
            SCHWINN,
            "--vary",
            "c_f=0:1",
            "--objective",
            "min-stable-speed",
            "--over",
            "1:2",
        ],
        "--over",
        &[
            "optimize",
            "--preset",
            SCHWINN,
            "--vary",
            "c_f=0:1",
            "--objective",
            "max-real-part",
            "--over",
            "1:2",
        ],
    ),
    (
        &[
            "explore",
            "--preset",
            SCHWINN,
            "--x",
            "c_f=0:1:3",
            "--y",
            "d=0:1:3",
            "--at-speed",
            "10",
        ],
        "--at-speed",
        &[
            "explore",
            "--preset",
            SCHWINN,
            "--x",
            "c_f=0:1:3",
            "--y",
            "d=0:1:3",
            "--metric",
            "max-real-part",
            "--at-speed",
            "10",
        ],
    ),
    // Angles are given within half a turn, in ranges as in files.
    (
        &[
            "explore",
            "--preset",
            SCHWINN,
            "--x",
            "lambda=80:1000:20",
            "--y",
            "d=0:1:3",
        ],
        "half a turn",
        &[
            "explore",
            "--preset",
            SCHWINN,
            "--x",
            "lambda=80:180:20",
            "--y",
            "d=0:1:3",
        ],
    ),
    (
        &[
            "optimize",
            "--preset",
            SCHWINN,
            "--vary",
            "alpha_f=-200:10",
            "--objective",
            "min-stable-speed",
        ],
        "half a turn",
        &[
            "optimize",
            "--preset",
            SCHWINN,
            "--vary",
            "alpha_f=-180:10",
            "--objective",
            "min-stable-speed",
        ],
    ),
    (
        &[
            "explore",
            "--preset",
            "benchmark",
            "--x",
            "lam=0:3.2:5",
            "--y",
            "c=0:0.1:3",
        ],
        "half a turn",
        &[
            "explore",
            "--preset",
            "benchmark",
            "--x",
            "lam=0:3.1:5",
            "--y",
            "c=0:0.1:3",
        ],
    ),
    // uncertainty: the linear method does not sample.
    (
        &[
            "uncertainty",
            "--preset",
            "benchmark",
            "--sigma",
            "c=0.001",
            "--samples",
            "100",
        ],
        "--samples",
        &[
            "uncertainty",
            "--preset",
            "benchmark",
            "--sigma",
            "c=0.001",
            "--samples",
            "100",
            "--method",
            "monte-carlo",
        ],
    ),
    (
        &[
            "uncertainty",
            "--preset",
            "benchmark",
            "--sigma",
            "c=0.001",
            "--seed",
            "7",
        ],
        "--seed",
        &[
            "uncertainty",
            "--preset",
            "benchmark",
            "--sigma",
            "c=0.001",
            "--seed",
            "7",
            "--samples",
            "100",
            "--method",
            "monte-carlo",
        ],
    ),
    // modes: a range needs all three of its ends; one speed excludes them.
    (
        &["modes", "--preset", SCHWINN, "--from", "1"],
        "--to",
        &[
            "modes", "--preset", SCHWINN, "--from", "1", "--to", "2", "--step", "1",
        ],
    ),
    (
        &["modes", "--preset", SCHWINN, "--speed", "5", "--from", "1"],
        "--from",
        &["modes", "--preset", SCHWINN, "--speed", "5"],
    ),
    // simulate: a mode's own motion has no initial state or input.
    (
        &[
            "simulate",
            "--preset",
            SCHWINN,
            "--speed",
            "5",
            "--duration",
            "1",
            "--modes",
            "--initial",
            "lean=0.1",
        ],
        "--initial",
        &[
            "simulate",
            "--preset",
            SCHWINN,
            "--speed",
            "5",
            "--duration",
            "1",
            "--modes",
        ],
    ),
];

#[test]
fn options_that_would_do_nothing_or_are_malformed_are_refused_whether_used_or_not() {
    for (refused, names, works) in ROWS {
        let out = whipple(refused);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{refused:?}: {err}");
        assert!(out.stdout.is_empty(), "{refused:?}");
        assert!(err.contains(names), "{refused:?} should name {names}: {err}");
        // One line, whether the command or clap refused it.
        assert!(
            err.starts_with("whipple: ") && err.lines().count() == 1,
            "{refused:?}: {err}"
        );
        let out = whipple(works);
        assert!(
            out.status.success(),
            "{works:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}
