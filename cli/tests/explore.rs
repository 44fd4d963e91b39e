//! `whipple explore`, `optimize` and `compare` end to end: files written
//! and never over a user's, parameter names and ranges checked, the
//! optimum's parameter file read back by `stability`.

use std::path::PathBuf;
use std::process::{Command, Output};

fn whipple(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_whipple"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn ok(args: &[&str]) -> String {
    let out = whipple(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The one-line message of a failing command (exit status 1).
fn fails(args: &[&str]) -> String {
    let out = whipple(args);
    assert_eq!(out.status.code(), Some(1), "{args:?}");
    assert!(out.stdout.is_empty());
    String::from_utf8(out.stderr).unwrap()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("whipple-explore-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn a_map_is_drawn_and_tabulated_and_replaces_only_its_own_files() {
    let dir = scratch("map");
    let (png, csv) = (dir.join("map.png"), dir.join("map.csv"));
    let args = [
        "explore",
        "--preset",
        "schwinn-varsity",
        "--x",
        "c_f=-2:4:40",
        "--y",
        "lambda=-10:30:30",
        "-o",
        png.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
    ];
    let out = whipple(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // Quick and not on a terminal: no progress bar, nothing on stderr.
    assert!(out.stderr.is_empty(), "{}", String::from_utf8_lossy(&out.stderr));
    let report = String::from_utf8(out.stdout).unwrap();
    assert!(report.contains("1200 designs in"), "{report}");
    assert!(
        report.contains("base design (c_f = 1, lambda = 15): 8.4674 mph"),
        "{report}"
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let table = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(table.lines().count(), 2 + 1200);
    // Again: its own files are replaced.
    assert!(whipple(&args).status.success());
    // A file it did not write is not.
    std::fs::write(&png, b"my holiday photo").unwrap();
    let err = fails(&args);
    assert!(
        err.contains("exists and was not written by whipple; not overwriting it"),
        "{err}"
    );
    assert_eq!(std::fs::read(&png).unwrap(), b"my holiday photo");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn parameter_names_and_ranges_are_checked() {
    let err = fails(&[
        "explore",
        "--preset",
        "benchmark",
        "--x",
        "c_f=0:1:10",
        "--y",
        "lam=0:1:10",
    ]);
    let valid =
        "whipple: --x: unknown field for the benchmark form: c_f (a parameter of the appendix-b and tensor \
                 forms, not of this set's; its parameters: w, c, lam, rR,";
    assert!(err.starts_with(valid), "{err}");
    let err = fails(&["compare", "schwinn-varsity", "no-such-bike"]);
    assert!(
        err.contains("\"no-such-bike\" is neither a preset (primitive, "),
        "{err}"
    );
    let map = |extra: &[&'static str]| {
        let mut args = vec!["explore", "--preset", "trail", "--x", "c_f=0:1:10"];
        args.extend(extra);
        args
    };
    let optimize = |preset: &'static str, extra: &[&'static str]| {
        let mut args = vec!["optimize", "--preset", preset, "--objective", "min-stable-speed"];
        args.extend(extra);
        args
    };
    for (args, expected) in [
        (
            map(&["--y", "lambda=1:0:10"]),
            "--y \"lambda=1:0:10\": TO \"0\" must be above 1 (and the span finite)",
        ),
        (map(&["--y", "c_f=1:2:10"]), "--y: c_f is varied twice"),
        (
            map(&["--y", "lambda=0:1:10", "--max-speed", "-1"]),
            "--max-speed -1: not a positive finite speed",
        ),
        (
            optimize("trail", &["--vary", "c_f=0:1", "--vary", "c_f=1:2"]),
            "--vary: c_f is varied twice",
        ),
        (
            optimize("primitive", &["--vary", "m_f=1:2"]),
            "no design with m_f in [1, 2] is stable at any speed (201 designs analysed)",
        ),
        (
            optimize(
                "trail",
                &[
                    "--vary",
                    "m_r=1:2",
                    "--vary",
                    "l_r=1:2",
                    "--vary",
                    "h_r=1:2",
                    "--vary",
                    "c_w=1:2",
                    "--vary",
                    "c_f=1:2",
                    "--vary",
                    "lambda=1:2",
                    "--vary",
                    "m_f=1:2",
                    "--vary",
                    "d=1:2",
                    "--vary",
                    "u=1:2",
                    "--vary",
                    "F_yp=1:2",
                    "--vary",
                    "F_zp=1:2",
                ],
            ),
            "--vary given 11 times: a search varies at most 10 parameters",
        ),
    ] {
        assert_eq!(fails(&args), format!("whipple: {expected}\n"), "{args:?}");
    }
}

#[test]
fn the_optimum_is_a_parameter_file_that_stability_reads_back() {
    let dir = scratch("optimize");
    let text = ok(&[
        "optimize",
        "--preset",
        "schwinn-varsity",
        "--vary",
        "c_f=0:3",
        "--vary",
        "lambda=5:30",
        "--vary",
        "d=0:4",
        "--vary",
        "Cf_over_af=30:80",
        "--objective",
        "min-stable-speed",
    ]);
    let evaluated = text.lines().nth(1).unwrap();
    assert!(
        evaluated.starts_with("# evaluated ") && evaluated.contains(" designs in "),
        "{text}"
    );
    let best = text.lines().nth(2).unwrap();
    let speed = best
        .strip_prefix("# best: lowest stable speed ")
        .and_then(|s| s.split(" mph").next())
        .unwrap_or_else(|| panic!("{text}"));
    let file = dir.join("best.toml");
    std::fs::write(&file, &text).unwrap();
    let report = ok(&["stability", "--params", file.to_str().unwrap()]);
    assert!(
        report.contains(&format!("  {speed} to ")) || report.contains(&format!("above {speed} mph")),
        "{speed}\n{report}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bicycles_are_compared_in_one_unit_with_an_overlaid_plot() {
    let dir = scratch("compare");
    let svg = dir.join("c.svg");
    let table = ok(&[
        "compare",
        "schwinn-varsity",
        "benchmark",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(
        table,
        "whipple compare: 2 bicycles, speeds in m/s (exact: closed-form Routh-Hurwitz)\n\
         bicycle           stable speeds   weave   capsize\n\
         schwinn-varsity   3.79 to 5.31    3.79    5.31\n\
         benchmark         4.29 to 6.02    4.29    6.02\n"
    );
    let plot = std::fs::read_to_string(&svg).unwrap();
    assert!(plot.starts_with("<!-- Generated by whipple compare -->"));
    for text in [
        "schwinn-varsity",
        "benchmark",
        "real part [1/s]",
        "imaginary part [1/s]",
        "speed [m/s]",
    ] {
        assert!(plot.contains(text), "{text}");
    }
    let mph = ok(&["compare", "schwinn-varsity", "primitive", "trail"]);
    assert!(
        mph.contains("speeds in mph") && mph.contains("never stable") && mph.contains("above 7.43"),
        "{mph}"
    );
    // A file is named by its path: the Schwinn's values compare equal.
    let file = dir.join("schwinn.toml");
    let values = "m_r = 200\nl_r = 20\nh_r = 50\nR_yp = 100000\nR_zp = 20000\nalpha_r = 60\nc_w = 41\nc_f = 1\n\
                  lambda = 15\nm_f = 10\nd = 2\nu = 30\nF_yp = 50\nF_zp = 2000\nalpha_f = 45\nCr_over_ar = 50\n\
                  Cf_over_af = 50\n";
    std::fs::write(
        &file,
        format!("units = \"thesis\"\nform = \"appendix-b\"\n{values}"),
    )
    .unwrap();
    let both = ok(&["compare", "schwinn-varsity", file.to_str().unwrap()]);
    let rows: Vec<&str> = both
        .lines()
        .skip(2)
        .map(|l| l.split_once("   ").unwrap().1.trim())
        .collect();
    assert_eq!(rows, ["8.47 to 11.87   8.47    11.87"; 2], "{both}");
    let json: serde_json::Value =
        serde_json::from_str(&ok(&["compare", "benchmark", "--format", "json"])).unwrap();
    let weave = json["bicycles"][0]["weave_speed"].as_f64().unwrap();
    assert!((weave - 4.2924).abs() < 1e-4, "{weave}");
    std::fs::remove_dir_all(&dir).unwrap();
}
