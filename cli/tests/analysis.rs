//! `whipple stability` and `whipple canonical` end to end.

use std::process::Command;

fn whipple(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_whipple"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = whipple(args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("valid JSON")
}

#[test]
fn schwinn_varsity_is_stable_between_about_8_and_12_mph() {
    let v = json(&["stability", "--preset", "schwinn-varsity", "--format", "json"]);
    for key in [
        "velocity_coefficients",
        "routh6",
        "routh7",
        "stable_intervals",
        "units",
    ] {
        assert!(v.get(key).is_some(), "missing key {key}");
    }
    let iv = v["stable_intervals"].as_array().unwrap();
    assert_eq!(iv.len(), 1);
    let (lo, hi) = (iv[0][0].as_f64().unwrap(), iv[0][1].as_f64().unwrap());
    assert!(
        (8.0..9.0).contains(&lo) && (11.5..12.5).contains(&hi),
        "{lo} .. {hi}"
    );
    assert_eq!(v["units"]["table_speed"], "mph");
    assert_eq!(v["table"].as_array().unwrap().len(), 100);
    let text = String::from_utf8(whipple(&["stability", "--preset", "schwinn-varsity"]).stdout).unwrap();
    assert!(text.contains("8.4674 to 11.8674 mph"), "{text}");
}

#[test]
fn primitive_bicycle_is_reported_never_stable() {
    let v = json(&["stability", "--preset", "primitive", "--format", "json"]);
    assert_eq!(v["never_asymptotically_stable"], true);
    assert_eq!(v["identically_zero"], serde_json::json!(["E"]));
    assert_eq!(v["stable_intervals"], serde_json::json!([]));
}

#[test]
fn benchmark_canonical_form() {
    let v = json(&[
        "canonical",
        "--preset",
        "benchmark",
        "--speeds",
        "0,4.5,10",
        "--format",
        "json",
    ]);
    let w = v["weave_speed"].as_f64().unwrap();
    let c = v["capsize_speed"].as_f64().unwrap();
    assert!((w / 4.2923825363 - 1.0).abs() < 1e-9 && (c / 6.0242620154 - 1.0).abs() < 1e-9);
    assert!((v["M"][0][1].as_f64().unwrap() - 2.31941332208709).abs() < 1e-12);
    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), 3);
}

#[test]
fn plots_are_svg_files() {
    let dir = std::env::temp_dir().join(format!("whipple-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("schwinn.svg");
    let out = whipple(&[
        "stability",
        "--preset",
        "schwinn-varsity",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("eigenvalues"));
    let bad = whipple(&[
        "stability",
        "--preset",
        "benchmark",
        "--plot",
        dir.join("x.png").to_str().unwrap(),
    ]);
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("SVG"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_input_is_a_clear_error() {
    let out = whipple(&["stability", "--preset", "tandem"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown preset \"tandem\""));
    let out = whipple(&["stability"]);
    assert!(!out.status.success());
    let dir = std::env::temp_dir().join(format!("whipple-params-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("bike.toml");
    std::fs::write(&f, "units = \"si\"\nform = \"tensor\"\nm_r = 80.0\n").unwrap();
    let out = whipple(&["stability", "--params", f.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("missing fields for the tensor form") && err.contains("c_w"),
        "{err}"
    );
    let out = whipple(&["stability", "--preset", "benchmark", "--from", "5", "--to", "1"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("--from"));
    std::fs::remove_dir_all(&dir).unwrap();
}
