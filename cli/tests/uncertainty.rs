//! `whipple uncertainty` end to end: the text and JSON shapes, the plot,
//! and bad input (one line, exit 2).

use std::process::Command;

fn whipple(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_whipple"))
        .args(args)
        .output()
        .expect("the binary runs")
}

const SIGMAS: [&str; 6] = ["--sigma", "c=0.005", "--sigma", "lam=0.005", "--sigma", "mB=0.5"];

fn json(extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["uncertainty", "--preset", "benchmark", "--format", "json"];
    args.extend(SIGMAS);
    args.extend(extra);
    let out = whipple(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

#[test]
fn the_text_leads_with_the_weave_speed_and_its_spread() {
    let mut args = vec!["uncertainty", "--preset", "benchmark"];
    args.extend(SIGMAS);
    let out = whipple(&args);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let first = text.lines().next().unwrap();
    assert!(first.starts_with("weave speed    4.292 ± 0.0"), "{first}");
    assert!(first.contains(" m/s"), "{first}");
}

#[test]
fn every_key_is_present_in_both_methods() {
    let schema: serde_json::Value =
        serde_json::from_str(include_str!("../../docs/schema/uncertainty.json")).unwrap();
    let required: Vec<&str> = schema["required"]
        .as_array()
        .unwrap()
        .iter()
        .map(|k| k.as_str().unwrap())
        .collect();
    let lin = json(&["--at-speed", "5"]);
    let mc = json(&[
        "--method",
        "monte-carlo",
        "--samples",
        "2000",
        "--seed",
        "4",
        "--at-speed",
        "5",
    ]);
    for v in [&lin, &mc] {
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
        let mut want = required.clone();
        want.sort();
        assert_eq!(keys, want);
        for k in ["value", "std", "p05", "p95", "reason"] {
            assert!(v["weave_speed"].get(k).is_some(), "weave_speed.{k}");
        }
        assert_eq!(v["stable_intervals"].as_array().unwrap().len(), 1);
    }
    assert_eq!(lin["method"], "linear");
    assert_eq!(lin["samples"], serde_json::Value::Null);
    assert_eq!(mc["samples"], 2000);
    assert_eq!(mc["seed"], 4);
    let (a, b) = (
        lin["weave_speed"]["std"].as_f64().unwrap(),
        mc["weave_speed"]["std"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 0.1 * a, "{a} vs {b}");
    let shares = lin["contributions"][0]["shares"].as_array().unwrap();
    assert_eq!(lin["contributions"][0]["speed"], "weave_speed");
    assert_eq!(shares[0]["parameter"], "c");
}

#[test]
fn the_tornado_chart_is_written() {
    let dir = std::env::temp_dir().join(format!("whipple-uncertainty-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("tornado.svg");
    let mut args = vec![
        "uncertainty",
        "--preset",
        "benchmark",
        "--plot",
        path.to_str().unwrap(),
    ];
    args.extend(SIGMAS);
    assert!(whipple(&args).status.success());
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(svg.contains("<svg") && svg.contains("lam") && svg.contains("capsize speed"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    for (args, needle) in [
        (vec!["--sigma", "mB=-1"], "sigma of mB"),
        (vec!["--sigma", "m_r=1"], "sigma of m_r"),
        (vec!["--sigma", "mB=inf"], "sigma of mB"),
        (
            vec!["--sigma", "mB=1", "--method", "monte-carlo", "--samples", "0"],
            "--samples",
        ),
        (
            vec![
                "--sigma",
                "mB=1",
                "--method",
                "monte-carlo",
                "--samples",
                "100000000000",
            ],
            "--samples",
        ),
        (vec!["--sigma", "mB=1", "--at-speed", "-3"], "--at-speed"),
        (
            vec!["--sigma", "mB=1", "--correlations", "/nonexistent/c.txt"],
            "--correlations",
        ),
        (vec![], "no uncertainties"),
    ] {
        let mut all = vec!["uncertainty", "--preset", "benchmark"];
        all.extend(args.iter().copied());
        let out = whipple(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

#[test]
fn stability_and_canonical_print_the_speeds_with_their_spread_for_a_file_with_uncertainties() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../model/tests/data/bicycleparameters/BrowserBenchmark.txt"
    );
    for command in ["stability", "canonical"] {
        let out = whipple(&[command, "--params", file, "--format", "text"]);
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        assert!(text.contains("weave speed    4.195 ± 0.06"), "{command}: {text}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(!err.contains("uncertainties (+/-) ignored"), "{command}: {err}");
    }
}

#[test]
fn stability_and_canonical_json_carry_the_linear_spread_of_the_uncertainty_command() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../model/tests/data/bicycleparameters/BrowserBenchmark.txt"
    );
    let out = whipple(&["uncertainty", "--params", file, "--format", "json"]);
    let reference: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for command in ["stability", "canonical"] {
        let out = whipple(&[command, "--params", file, "--format", "json"]);
        assert!(out.status.success(), "{command}");
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let u = &v["uncertainty"];
        assert_eq!(u["method"], "linear", "{command}");
        assert_eq!(u["error"], serde_json::Value::Null, "{command}");
        for key in ["weave_speed", "capsize_speed", "stable_intervals"] {
            assert_eq!(u[key], reference[key], "{command} {key}");
        }
        assert_eq!(u["weave_speed"]["value"], v["weave_speed"], "{command}");
        assert!(u["weave_speed"]["std"].as_f64().unwrap() > 0.0);
        let notes = v["notes"].to_string();
        assert!(
            !notes.contains("uncertainties (+/-) ignored"),
            "{command}: {notes}"
        );
        // A preset has no standard deviations: the key is there, null.
        let out = whipple(&[command, "--preset", "benchmark", "--format", "json"]);
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["uncertainty"], serde_json::Value::Null, "{command}");
    }
}
