//! A randomized run over the parameter-file loader and the CLI's numeric
//! options, part of every `cargo test`: generated files in all three formats
//! (TOML, JSON, BicycleParameters text), both unit systems and all three
//! forms, with values that include 0, -0, denormals, +-1e+-308, literals
//! beyond f64, NaN and infinity spellings, wrong types, duplicate, missing
//! and unknown keys, byte-order marks and truncation; and the options
//! `--from --to --step --speeds --format --plot` with the same kinds of values.
//!
//! Each generated file is loaded in-process (no panic, at most 2 s, an
//! error is one line starting with the file name) and run through the
//! binary (no panic, at most 2 s, exit 0 only with finite output, any other
//! exit a one-line message naming the file or an option).
//!
//! `WHIPPLE_FUZZ_SEED` picks another fixed seed (case `i` of a seed is
//! reproducible on its own), `WHIPPLE_FUZZ_CASES` the number of files
//! (default 10000); failing cases are written to the temporary directory.

use std::fmt::Write as _;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};
use whipple_model::benchmark::Benchmark;
use whipple_model::files::FileFormat;
use whipple_model::params::{Form, ParameterSet};
use whipple_model::presets::preset;
use whipple_model::units::Units;

const DEFAULT_SEED: u64 = 0x5eed_0008_2026_0001;
const DEFAULT_CASES: usize = 10_000;
const LIMIT: Duration = Duration::from_secs(2);

fn env_number(name: &str, default: u64) -> u64 {
    match std::env::var(name) {
        Ok(v) => v
            .parse()
            .unwrap_or_else(|_| panic!("{name}={v:?} is not a number")),
        Err(_) => default,
    }
}

/// xorshift64*: small, fast and the same everywhere.
struct Rng(u64);

impl Rng {
    /// The generator of case `case` of `seed`: splitmix64 of both, so that
    /// nearby seeds and cases start far apart.
    fn for_case(seed: u64, case: usize) -> Rng {
        let mut z = seed.wrapping_add((case as u64 + 1).wrapping_mul(0x9e37_79b9_7f4a_7c15));
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        Rng((z ^ (z >> 31)) | 1)
    }
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn chance(&mut self, percent: usize) -> bool {
        self.below(100) < percent
    }
    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// Number literals of every awkward kind (some are not valid in every format).
fn special(rng: &mut Rng, base: f64) -> String {
    const FIXED: &[&str] = &[
        "0",
        "-0",
        "0.0",
        "-0.0",
        "5e-324",
        "-5e-324",
        "2.2250738585072014e-308",
        "1e-308",
        "-1e-308",
        "1e308",
        "-1e308",
        "1.7976931348623157e308",
        "1e309",
        "-1e400",
        "1e-400",
        "nan",
        "NaN",
        "-nan",
        "+nan",
        "inf",
        "-inf",
        "+inf",
        "Infinity",
        "-Infinity",
        "1e154",
        "1e77",
        "1e-160",
        "1",
        "-1",
    ];
    match rng.below(4) {
        0 => format!("{:?}", -base),
        1 => format!("{:?}", base * 10f64.powi(rng.below(80) as i32 - 40)),
        2 => {
            let exponent = rng.below(617) as i32 - 308;
            format!("{}e{exponent}", if rng.chance(50) { "-3.7" } else { "2.5" })
        }
        _ => rng.pick(FIXED).to_string(),
    }
}

/// A value of another type, in `format`'s syntax.
fn wrong_type(rng: &mut Rng, format: FileFormat) -> String {
    let options: &[&str] = match format {
        FileFormat::Toml => &[
            "\"abc\"",
            "true",
            "[1.0]",
            "{ a = 1 }",
            "1979-05-27",
            "\"\"",
            "'1.0'",
        ],
        FileFormat::Json => &["\"abc\"", "true", "[1.0]", "{\"a\": 1}", "null", "\"\""],
        FileFormat::BicycleParameters => &["abc", "true", "", "1.0 2.0", "0x10", "1,5"],
    };
    rng.pick(options).to_string()
}

/// A generated parameter file: its name, its text, and the keys it uses.
struct Case {
    name: String,
    text: String,
    keys: Vec<String>,
    args: Vec<String>,
}

fn base(form: Form, units: Units) -> Vec<(String, f64)> {
    let set = match form {
        Form::AppendixB => preset("schwinn-varsity").unwrap().set,
        Form::Tensor => ParameterSet::from_hand(&preset("trail").unwrap().set.to_hand().unwrap(), units),
        Form::Benchmark => Benchmark::published().to_set(),
    };
    set.values.into_iter().collect()
}

fn generate(rng: &mut Rng, dir: &Path, index: usize) -> Case {
    let format = *rng.pick(&[FileFormat::Toml, FileFormat::Json, FileFormat::BicycleParameters]);
    let form = match format {
        FileFormat::BicycleParameters => Form::Benchmark,
        _ => *rng.pick(&[Form::AppendixB, Form::Tensor, Form::Benchmark]),
    };
    let units = if form == Form::Benchmark && rng.chance(85) {
        Units::Si
    } else {
        *rng.pick(&[Units::Thesis, Units::Si])
    };
    let entries = mutated(rng, format, form, units);
    let keys: Vec<String> = entries.iter().map(|e| e.0.clone()).collect();
    let meta = meta(rng, format, form, units);
    let mut text = render(rng, format, &meta, &entries);
    if rng.chance(4) {
        let mut cut = rng.below(text.len());
        while !text.is_char_boundary(cut) {
            cut -= 1;
        }
        text.truncate(cut);
    }
    let ext = match format {
        FileFormat::Toml => *rng.pick(&[".toml", ".toml", ".TOML", ""]),
        FileFormat::Json => *rng.pick(&[".json", ".json", ".JSON", ""]),
        FileFormat::BicycleParameters => *rng.pick(&[".txt", ".txt", ".TXT", ""]),
    };
    let name = dir.join(format!("case{index}{ext}")).display().to_string();
    let args = options(rng, dir, index, &name);
    Case {
        name,
        text,
        keys,
        args,
    }
}

/// A plausible bicycle's `key = value` pairs with up to four changes:
/// awkward numbers, wrong types, a key removed, repeated or added, reordered.
fn mutated(rng: &mut Rng, format: FileFormat, form: Form, units: Units) -> Vec<(String, String)> {
    let mut entries: Vec<(String, String)> = base(form, units)
        .into_iter()
        .map(|(k, v)| (k, format!("{v:?}")))
        .collect();
    for _ in 0..rng.below(5) {
        let i = rng.below(entries.len());
        match rng.below(10) {
            0..=4 => {
                let b: f64 = entries[i].1.parse().unwrap_or(1.0);
                entries[i].1 = special(rng, b);
            }
            5 => entries[i].1 = wrong_type(rng, format),
            6 => {
                entries.remove(i);
            }
            7 => {
                let e = entries[i].clone();
                entries.push(e);
            }
            8 => {
                let name = rng
                    .pick(&["yB", "yH", "mG", "mS", "IRzz", "IFzz", "IBxy", "rider", "x", "g"])
                    .to_string();
                let value = if rng.chance(50) {
                    "0.0".to_owned()
                } else {
                    special(rng, 1.0)
                };
                entries.push((name, value));
            }
            _ => {
                let j = rng.below(entries.len());
                entries.swap(i, j);
            }
        }
    }
    entries
}

/// `units`, `form` and `ignore_unsupported`: each sometimes absent or of a
/// wrong type (the flag: whether the value is written as is, unquoted).
fn meta(rng: &mut Rng, format: FileFormat, form: Form, units: Units) -> Vec<(String, String, bool)> {
    let meta = [
        ("units", units.name().to_owned()),
        ("form", form.name().to_owned()),
        ("ignore_unsupported", "true".to_owned()),
    ];
    let mut chosen = Vec::new();
    for (k, v) in meta {
        let roll = rng.below(100);
        if k == "ignore_unsupported" && roll < 85 || k == "units" && roll < 10 {
            continue;
        }
        let raw = roll > 95 || k == "ignore_unsupported";
        let value = if roll > 95 { wrong_type(rng, format) } else { v };
        chosen.push((k.to_owned(), value, raw));
    }
    chosen
}

/// The file's text in `format` (BicycleParameters text has no meta keys).
fn render(
    rng: &mut Rng,
    format: FileFormat,
    meta: &[(String, String, bool)],
    entries: &[(String, String)],
) -> String {
    let mut text = String::new();
    if rng.chance(5) {
        text.push('\u{feff}');
    }
    let meta = meta
        .iter()
        .map(|(k, v, raw)| (k, if *raw { v.clone() } else { format!("{v:?}") }));
    match format {
        FileFormat::Toml => {
            for (k, v) in meta {
                let _ = writeln!(text, "{k} = {v}");
            }
            for (k, v) in entries {
                let _ = writeln!(text, "{k} = {v}");
            }
        }
        FileFormat::Json => {
            let parts: Vec<String> = meta
                .map(|(k, v)| format!("\"{k}\": {v}"))
                .chain(entries.iter().map(|(k, v)| format!("\"{k}\": {v}")))
                .collect();
            let _ = write!(text, "{{\n  {}\n}}\n", parts.join(",\n  "));
        }
        FileFormat::BicycleParameters => {
            for (k, v) in entries {
                let odd = *rng.pick(&["+/-0.001", "", "+/-abc", "+/-", "+/-nan"]);
                let _ = writeln!(text, "{k} = {v}{}", if rng.chance(90) { "+/-0.0" } else { odd });
            }
        }
    }
    text
}

/// A command line for the file: `stability` or `canonical`, awkward numbers included.
fn options(rng: &mut Rng, dir: &Path, index: usize, file: &str) -> Vec<String> {
    let mut args: Vec<String> = Vec::new();
    let number = |rng: &mut Rng, usual: f64| {
        if rng.chance(60) {
            format!("{usual}")
        } else {
            special(rng, usual)
        }
    };
    if rng.chance(70) {
        args.extend(["stability", "--params", file].map(String::from));
        args.extend(["--format".into(), rng.pick(&["text", "json"]).to_string()]);
        for (option, usual) in [("--from", 0.5), ("--to", 20.0), ("--step", 0.5)] {
            if rng.chance(30) {
                args.push(option.into());
                args.push(number(rng, usual));
            }
        }
    } else {
        args.extend(["canonical", "--params", file].map(String::from));
        if rng.chance(50) {
            let speeds: Vec<String> = (0..1 + rng.below(4)).map(|_| number(rng, 5.0)).collect();
            args.push(format!("--speeds={}", speeds.join(",")));
        }
    }
    if rng.chance(3) {
        args.push("--plot".into());
        args.push(dir.join(format!("case{index}.svg")).display().to_string());
    }
    args
}

/// Whether a JSON report has only finite numbers (serde writes NaN as null):
/// null only where "none" is meant.
fn finite_json(v: &serde_json::Value, key: &str) -> bool {
    use serde_json::Value;
    match v {
        // The `uncertainty` key is null without standard deviations; in its
        // estimates a spread and a reason are null where the other is given.
        Value::Null => matches!(
            key,
            "weave_speed"
                | "capsize_speed"
                | "interval_end"
                | "at"
                | "uncertainty"
                | "high"
                | "std"
                | "p05"
                | "p95"
                | "reason"
                | "error"
                | "certified_precision"
        ),
        Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
        Value::Array(items) if key == "stable_intervals" => items.iter().all(|iv| match iv {
            Value::Array(ends) => {
                ends.len() == 2 && finite_json(&ends[0], "") && finite_json(&ends[1], "interval_end")
            }
            // The `uncertainty` key's intervals: `{low, high}` estimates.
            Value::Object(ends) => ends.iter().all(|(k, x)| finite_json(x, k)),
            _ => false,
        }),
        Value::Array(items) => items.iter().all(|x| finite_json(x, key)),
        Value::Object(map) => map.iter().all(|(k, x)| finite_json(x, k)),
        _ => true,
    }
}

fn finite_text(text: &str) -> bool {
    text.split(|c: char| !c.is_ascii_alphanumeric())
        .all(|w| !matches!(w.to_ascii_lowercase().as_str(), "nan" | "inf" | "infinity"))
}

/// What is wrong with one run of the binary, if anything.
fn check_run(case: &Case) -> Result<&'static str, String> {
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_whipple"))
        .args(&case.args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| e.to_string())?;
    // Read both pipes while waiting, so that a large report cannot block the child.
    let (mut out, mut err) = (child.stdout.take().unwrap(), child.stderr.take().unwrap());
    let readers = (
        std::thread::spawn(move || std::io::read_to_string(&mut out).unwrap_or_default()),
        std::thread::spawn(move || std::io::read_to_string(&mut err).unwrap_or_default()),
    );
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            break s;
        }
        if start.elapsed() > LIMIT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("still running after {LIMIT:?}"));
        }
        std::thread::sleep(Duration::from_millis(1));
    };
    let (stdout, stderr) = (readers.0.join().unwrap(), readers.1.join().unwrap());
    if stderr.contains("panicked") || status.code() == Some(101) {
        return Err(format!("panic: {stderr}"));
    }
    match status.code() {
        Some(0) => {
            let finite = if stdout.trim_start().starts_with('{') {
                serde_json::from_str(&stdout).is_ok_and(|v| finite_json(&v, ""))
            } else {
                finite_text(&stdout)
            };
            match finite {
                true => Ok("exit 0"),
                false => Err(format!("exit 0 with non-finite output:\n{stdout}")),
            }
        }
        // 1 a run-time failure, 2 a malformed option value: both one line.
        Some(1 | 2) => {
            let lines: Vec<&str> = stderr.lines().collect();
            let last = lines.last().copied().unwrap_or("");
            let diagnostics = lines.iter().all(|l| l.starts_with("whipple: "));
            let named = last.contains(&case.name) || last.contains("--");
            match diagnostics && named && !last.is_empty() {
                true => Ok("exit 1 or 2"),
                false => Err(format!(
                    "exit 1 without a one-line message naming the file or an option:\n{stderr}"
                )),
            }
        }
        other => Err(format!("exit {other:?}: {stderr}")),
    }
}

/// What is wrong with loading the case in-process, if anything.
fn check_load(case: &Case) -> Result<(), String> {
    let start = Instant::now();
    let format = FileFormat::detect(Path::new(&case.name), &case.text);
    let result = std::panic::catch_unwind(|| {
        ParameterSet::parse(&case.text, format, &case.name).and_then(|s| s.convert())
    })
    .map_err(|_| "panic while loading".to_owned())?;
    if start.elapsed() > LIMIT {
        return Err(format!("loading took {:?}", start.elapsed()));
    }
    match result {
        Ok(c)
            if c.model.characteristic().iter().flatten().any(|x| !x.is_finite())
                || c.model
                    .matrices()
                    .iter()
                    .flatten()
                    .flatten()
                    .flatten()
                    .any(|x| !x.is_finite()) =>
        {
            Err("converted to non-finite coefficients".into())
        }
        Ok(_) => Ok(()),
        Err(e) => {
            let m = e.to_string();
            let field = e
                .field()
                .is_none_or(|f| case.keys.iter().any(|k| k == f) || m.contains(f));
            match m.starts_with(&case.name) && !m.contains('\n') && field {
                true => Ok(()),
                false => Err(format!("loader error not one line naming the file: {m}")),
            }
        }
    }
}

/// One case's outcome: its index, what happened (or what is wrong), seconds.
type Outcome = (usize, Result<&'static str, String>, f64);

/// Generates, writes and checks case `i`; a failing case's file stays, with
/// a `.failure` report beside it.
fn run_case(seed: u64, i: usize, dir: &Path) -> Outcome {
    let mut rng = Rng::for_case(seed, i);
    let case = generate(&mut rng, dir, i);
    std::fs::write(&case.name, &case.text).unwrap();
    let t = Instant::now();
    let outcome = check_load(&case).and_then(|()| check_run(&case));
    let seconds = t.elapsed().as_secs_f64();
    match &outcome {
        Err(why) => {
            let report = format!("args: {:?}\n{why}\n--- file ---\n{}", case.args, case.text);
            std::fs::write(format!("{}.failure", case.name), report).unwrap();
        }
        Ok(_) => {
            let _ = std::fs::remove_file(&case.name);
        }
    }
    (i, outcome, seconds)
}

#[test]
fn generated_files_and_options_never_hang_panic_or_print_non_finite_numbers() {
    let seed = env_number("WHIPPLE_FUZZ_SEED", DEFAULT_SEED);
    let cases = env_number("WHIPPLE_FUZZ_CASES", DEFAULT_CASES as u64) as usize;
    let dir = std::env::temp_dir().join(format!("whipple-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let start = Instant::now();
    // The machine (and CI's) has two cores.
    let workers = 2;
    let results: Vec<Outcome> = std::thread::scope(|scope| {
        let dir = &dir;
        let handles: Vec<_> = (0..workers)
            .map(|w| {
                scope.spawn(move || {
                    (w..cases)
                        .step_by(workers)
                        .map(|i| run_case(seed, i, dir))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    let mut times: Vec<f64> = results.iter().map(|r| r.2).collect();
    times.sort_by(f64::total_cmp);
    let slowest = results
        .iter()
        .max_by(|a, b| a.2.total_cmp(&b.2))
        .map_or(0, |r| r.0);
    let count = |what: &str| {
        results
            .iter()
            .filter(|r| r.1.as_ref().is_ok_and(|o| *o == what))
            .count()
    };
    let failures: Vec<String> = results
        .iter()
        .filter_map(|(i, r, _)| r.as_ref().err().map(|why| format!("case {i}: {why}")))
        .collect();
    eprintln!(
        "fuzz: seed {seed:#x}, {cases} files in {:.1} s on {workers} workers: {} exit 0, {} exit 1 or 2, {} failures; \
         per case median {:.1} ms, max {:.1} ms (case {slowest})",
        start.elapsed().as_secs_f64(),
        count("exit 0"),
        count("exit 1 or 2"),
        failures.len(),
        1e3 * times[times.len() / 2],
        1e3 * times[times.len() - 1],
    );
    assert!(
        failures.is_empty(),
        "{} of {cases} cases failed (files in {}):\n{}",
        failures.len(),
        dir.display(),
        failures[..failures.len().min(5)].join("\n")
    );
    // Both outcomes must be exercised, or the generator has gone blind.
    assert!(count("exit 0") > cases / 20 && count("exit 1 or 2") > cases / 20);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A value for an option: usually a plausible one, sometimes an awkward
/// number or plain garbage.
fn value(rng: &mut Rng, usual: &[&str]) -> String {
    match rng.below(10) {
        0 => special(rng, 5.0),
        1 => rng
            .pick(&["", "abc", "-", "1:2:3:4", "x=", "=1", "nan:1", "0:0:0", "é"])
            .to_string(),
        _ => rng.pick(usual).to_string(),
    }
}

/// A bicycle: a preset (sometimes unknown) or one of the case's files.
fn bicycle(rng: &mut Rng, file: &str) -> Vec<String> {
    match rng.below(3) {
        0 => vec!["--params".into(), file.into()],
        _ => vec![
            "--preset".into(),
            value(
                rng,
                &[
                    "benchmark",
                    "schwinn-varsity",
                    "trail",
                    "primitive",
                    "negative-trail",
                    "nope",
                ],
            ),
        ],
    }
}

/// Options of every command but `studio` (a server), with their usual values.
fn command_line(rng: &mut Rng, dir: &Path, index: usize, file: &str, model: &str) -> Vec<String> {
    let out = |ext: &str| dir.join(format!("out{index}.{ext}")).display().to_string();
    let (name, options): (&str, Vec<(&str, Vec<String>)>) = match rng.below(13) {
        0 => (
            "derive",
            vec![
                (
                    "--variant",
                    vec![
                        "steer-damper".into(),
                        "all".into(),
                        "lean-feedback+front-gyrostat".into(),
                        "nope".into(),
                    ],
                ),
                ("--route", vec!["lagrange".into(), "newton-euler".into()]),
                ("--format", vec!["text".into(), "json".into(), "latex".into()]),
            ],
        ),
        1 => (
            "walkthrough",
            vec![
                ("--format", vec!["html".into(), "markdown".into(), "latex".into()]),
                ("--variant", vec!["basic".into(), "steer-spring".into()]),
                ("--preset", vec!["benchmark".into(), "nope".into()]),
                ("-o", vec![out("html"), out("md")]),
            ],
        ),
        2 => (
            "explore",
            vec![
                (
                    "--x",
                    vec![
                        "c_f=0:2:4".into(),
                        "lambda=0:30:3".into(),
                        "c_f=a:b:c".into(),
                        "c_f=0:2:100000".into(),
                    ],
                ),
                (
                    "--y",
                    vec![
                        "lambda=0:20:3".into(),
                        "Cf_over_af=10:90:2".into(),
                        "k_psi=-1e4:0:3".into(),
                    ],
                ),
                (
                    "--metric",
                    vec![
                        "min-stable-speed".into(),
                        "stable-width".into(),
                        "settling-time".into(),
                    ],
                ),
                ("--max-speed", vec!["50".into(), "0".into(), "1e300".into()]),
                ("--at-speed", vec!["5".into(), "-1".into()]),
                ("--over", vec!["2:8".into(), "8:2".into()]),
                ("--csv", vec![out("csv")]),
                ("-o", vec![out("png")]),
            ],
        ),
        3 => (
            "optimize",
            vec![
                (
                    "--vary",
                    vec![
                        "c_f=0:3".into(),
                        "lambda=0:40".into(),
                        "m_f=0:100".into(),
                        "c_f=3:0".into(),
                    ],
                ),
                (
                    "--objective",
                    vec!["min-stable-speed".into(), "max-stable-width".into()],
                ),
                ("--max-speed", vec!["50".into(), "1e300".into()]),
                ("--min-width", vec!["1".into(), "-1".into()]),
            ],
        ),
        4 => (
            "compare",
            vec![
                ("--to", vec!["10".into(), "0".into(), "1e300".into()]),
                ("--format", vec!["text".into(), "json".into()]),
                ("--plot", vec![out("svg")]),
            ],
        ),
        5 => (
            "modes",
            vec![
                ("--speed", vec!["5".into(), "0".into(), "1e200".into()]),
                ("--from", vec!["1".into(), "30".into()]),
                ("--to", vec!["10".into(), "-5".into()]),
                ("--step", vec!["1".into(), "0".into(), "1e-300".into()]),
                ("--format", vec!["text".into(), "json".into()]),
                ("--plot", vec![out("svg")]),
            ],
        ),
        6 => (
            "response",
            vec![
                ("--speed", vec!["5".into(), "0".into()]),
                (
                    "--input",
                    vec!["steer-torque".into(), "lean-torque".into(), "nope".into()],
                ),
                ("--output", vec!["steer".into(), "lean".into(), "nope".into()]),
                (
                    "--frequencies",
                    vec!["0.1:100:50".into(), "100:0.1:5".into(), "0:1:1".into()],
                ),
                ("--format", vec!["text".into(), "json".into()]),
                ("--bode", vec![out("svg")]),
            ],
        ),
        7 => (
            "simulate",
            vec![
                ("--speed", vec!["5".into(), "0".into()]),
                (
                    "--initial",
                    vec!["lean=0.1".into(), "steer-rate=1".into(), "nope=1".into()],
                ),
                (
                    "--input",
                    vec![
                        "steer-torque=pulse:1:0.1:0.3".into(),
                        "lean-torque=step:1".into(),
                        "x=y".into(),
                    ],
                ),
                ("--duration", vec!["5".into(), "0".into(), "1e9".into()]),
                ("--samples", vec!["100".into(), "0".into(), "100000000".into()]),
                ("--format", vec!["text".into(), "json".into(), "csv".into()]),
                ("--csv", vec![out("csv")]),
                ("--plot", vec![out("svg")]),
            ],
        ),
        8 => (
            "uncertainty",
            vec![
                ("--method", vec!["linear".into(), "monte-carlo".into()]),
                ("--samples", vec!["200".into(), "0".into(), "1000000000".into()]),
                ("--seed", vec!["1".into()]),
                (
                    "--sigma",
                    vec![
                        "c=0.005".into(),
                        "lam=0.005".into(),
                        "mB=-1".into(),
                        "zz=1".into(),
                    ],
                ),
                ("--at-speed", vec!["5".into()]),
                ("--format", vec!["text".into(), "json".into()]),
                ("--plot", vec![out("svg")]),
            ],
        ),
        9 => (
            "stability",
            vec![
                ("--from", vec!["0.5".into(), "30".into()]),
                ("--to", vec!["20".into()]),
                ("--step", vec!["0.5".into()]),
                ("--format", vec!["text".into(), "json".into()]),
            ],
        ),
        10 => (
            "canonical",
            vec![
                ("--speeds", vec!["0,2,4".into(), "5".into()]),
                ("--format", vec!["text".into(), "json".into()]),
            ],
        ),
        _ => ("diff", vec![("--format", vec!["text".into(), "json".into()])]),
    };
    let mut args = vec![name.to_string()];
    match name {
        "derive" | "walkthrough" => {}
        "diff" => args.push(model.into()),
        "compare" => {
            for _ in 0..1 + rng.below(2) {
                let pick = value(rng, &["benchmark", "trail", "schwinn-varsity", file]);
                args.push(pick);
            }
        }
        _ => args.extend(bicycle(rng, file)),
    }
    // Half the cases are clean (each option's first, valid value, and the
    // options that exclude each other not together), to reach the reports.
    let clean = rng.chance(50);
    // (`--samples` and `--seed` are refused with the linear method.)
    let excluded = |o: &str| {
        clean
            && (matches!(o, "--from" | "--to" | "--step" | "--over") && name != "stability"
                || matches!(o, "--samples" | "--seed") && name == "uncertainty")
    };
    for (option, usual) in &options {
        // Required options (clap's or the command's): nearly always given.
        let required = matches!(
            (name, *option),
            (_, "--x" | "--y" | "--vary")
                | ("walkthrough", "--format")
                | ("modes" | "response" | "simulate", "--speed")
                | ("response", "--input" | "--output")
                | ("simulate", "--duration")
        );
        if !excluded(option) && rng.chance(if required { 95 } else { 30 }) {
            let usual: Vec<&str> = usual.iter().map(String::as_str).collect();
            args.push(option.to_string());
            args.push(if clean {
                usual[0].to_owned()
            } else {
                value(rng, &usual)
            });
        }
    }
    if clean && name != "diff" && args.iter().any(|a| a == "--params") && rng.chance(50) {
        // A preset, for a report whatever the file holds.
        let at = args.iter().position(|a| a == "--params").unwrap();
        args[at] = "--preset".into();
        args[at + 1] = "benchmark".into();
    }
    args
}

/// A published-model file for `diff`: a shipped one, perhaps damaged.
fn model_file(rng: &mut Rng, dir: &Path, index: usize) -> String {
    let shipped = [
        "carvallo-1901.toml",
        "meijaard-2007.toml",
        "bower-1915.toml",
        "weir-1972.toml",
    ];
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../published")
        .join(rng.pick(&shipped));
    let mut text = std::fs::read_to_string(&path).unwrap();
    match rng.below(5) {
        0 => return path.display().to_string(),
        1 => {
            let mut at = rng.below(text.len());
            while !text.is_char_boundary(at) {
                at -= 1;
            }
            text.truncate(at);
        }
        2 => {
            // A line's value replaced by an awkward expression.
            let awkward = [
                "(c + w)^400",
                "((((a))))",
                "1/0",
                "c_w^-1000000",
                "0*0^0",
                "sin(",
                "m_r**2",
                "1e999",
                "\u{0}",
            ];
            let lines: Vec<&str> = text.lines().collect();
            let k = rng.below(lines.len());
            let key = lines[k].split('=').next().unwrap_or("").trim();
            let line = format!("{key} = \"{}\"", rng.pick(&awkward));
            text = lines
                .iter()
                .enumerate()
                .map(|(i, l)| if i == k { line.as_str() } else { l })
                .collect::<Vec<_>>()
                .join("\n");
        }
        3 => {
            let at = rng.below(text.len());
            let byte = *rng.pick(&["[", "]", "\"", "=", "\n", "{", "#"]);
            if text.is_char_boundary(at) {
                text.insert_str(at, byte);
            }
        }
        _ => text = text.replace("1", "0"),
    }
    let file = dir.join(format!("model{index}.toml"));
    std::fs::write(&file, text).unwrap();
    file.display().to_string()
}

/// Runs `args` under a 2 GB address-space limit and `limit`: its exit
/// code (None when killed or timed out), stdout and stderr.
fn run_bounded(args: &[String], limit: Duration) -> (Option<i32>, String, String, bool) {
    let start = Instant::now();
    let quoted: Vec<String> = args
        .iter()
        .map(|a| format!("'{}'", a.replace('\'', "'\\''")))
        .collect();
    let script = format!(
        "ulimit -v 2000000; exec {} {}",
        env!("CARGO_BIN_EXE_whipple"),
        quoted.join(" ")
    );
    let mut child = Command::new("sh")
        .args(["-c", &script])
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let (mut out, mut err) = (child.stdout.take().unwrap(), child.stderr.take().unwrap());
    let readers = (
        std::thread::spawn(move || std::io::read_to_string(&mut out).unwrap_or_default()),
        std::thread::spawn(move || std::io::read_to_string(&mut err).unwrap_or_default()),
    );
    let mut timed_out = false;
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            timed_out = true;
            break child.wait().unwrap();
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    (
        status.code(),
        readers.0.join().unwrap(),
        readers.1.join().unwrap(),
        timed_out,
    )
}

/// What is wrong with one run of a command line, `malformed` when it was
/// made malformed on purpose (an unknown option, an enum value that is none).
fn check_command(args: &[String], malformed: bool) -> Result<i32, String> {
    let (code, stdout, stderr, timed_out) = run_bounded(args, Duration::from_secs(20));
    if timed_out {
        return Err("still running after 20 s".into());
    }
    if stderr.contains("panicked") || code == Some(101) {
        return Err(format!("panic: {stderr}"));
    }
    let Some(code) = code else {
        return Err(format!("killed (memory?): {stderr}"));
    };
    let diff = args[0] == "diff";
    if malformed {
        return match code {
            2 => Ok(2),
            _ => Err(format!("a malformed command line exited {code}: {stderr}")),
        };
    }
    let report = code == 0 || (diff && code == 1);
    if report {
        let json_ok = !stdout.trim_start().starts_with('{')
            || serde_json::from_str::<serde_json::Value>(&stdout).is_ok();
        return match json_ok && finite_text(&stdout) {
            true => Ok(code),
            false => Err(format!(
                "exit {code} with non-finite or broken output:\n{}",
                &stdout[..stdout.len().min(2000)]
            )),
        };
    }
    let last = stderr.lines().last().unwrap_or("");
    // clap's own refusals are several lines (usage and a hint): exit 2.
    let clap = code == 2 && stderr.starts_with("error:");
    let one_line = stderr.lines().all(|l| l.starts_with("whipple: ")) && !last.is_empty();
    match (code, one_line || clap) {
        (1..=3, true) => Ok(code),
        _ => Err(format!("exit {code} without one-line messages:\n{stderr}")),
    }
}

#[test]
fn every_command_takes_random_options_and_files_without_panic_hang_or_non_finite_output() {
    let seed = env_number("WHIPPLE_FUZZ_SEED", DEFAULT_SEED);
    let cases = env_number("WHIPPLE_FUZZ_COMMANDS", 300) as usize;
    let dir = std::env::temp_dir().join(format!("whipple-fuzz-commands-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = |i: usize| -> Result<(String, i32), String> {
        let mut rng = Rng::for_case(seed ^ 0xc0de, i);
        let case = generate(&mut rng, &dir, i);
        std::fs::write(&case.name, &case.text).unwrap();
        let model = model_file(&mut rng, &dir, i);
        let mut args = command_line(&mut rng, &dir, i, &case.name, &model);
        let malformed = rng.chance(15);
        if malformed {
            // At the end, where it cannot be taken for another option's value.
            args.push(rng.pick(&["--no-such-option", "--format=nope"]).to_string());
        }
        check_command(&args, malformed)
            .map(|code| (args[0].clone(), code))
            .map_err(|why| format!("case {i}: {args:?}: {why}"))
    };
    let results: Vec<Result<(String, i32), String>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..2)
            .map(|w| scope.spawn(move || (w..cases).step_by(2).map(run).collect::<Vec<_>>()))
            .collect();
        handles.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    let failures: Vec<&String> = results.iter().filter_map(|r| r.as_ref().err()).collect();
    let mut tally: std::collections::BTreeMap<(String, i32), usize> = Default::default();
    for (command, code) in results.iter().filter_map(|r| r.as_ref().ok()) {
        *tally.entry((command.clone(), *code)).or_default() += 1;
    }
    eprintln!("fuzz of every command: seed {seed:#x}, {cases} runs, (command, exit): count {tally:?}");
    let failed: Vec<&str> = failures.iter().take(8).map(|s| s.as_str()).collect();
    assert!(
        failures.is_empty(),
        "{} of {cases} failed:\n{}",
        failures.len(),
        failed.join("\n")
    );
    // Every command must have run to a report at least once, and been
    // refused at least once, or the generator has gone blind to it.
    for command in [
        "derive",
        "walkthrough",
        "explore",
        "optimize",
        "compare",
        "modes",
        "response",
        "simulate",
        "uncertainty",
        "stability",
        "canonical",
        "diff",
    ] {
        let ran = |ok: bool| {
            tally
                .iter()
                .any(|((c, code), _)| c == command && (*code == 0) == ok)
        };
        assert!(ran(true) && ran(false), "{command}: {tally:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
