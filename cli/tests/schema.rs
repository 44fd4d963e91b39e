//! Every command's JSON output, on every preset, against its JSON Schema in
//! `docs/schema/<command>.json`: the contract scripts rely on. Adding a
//! command with JSON output is one line of [`COMMANDS`]; a schema without a
//! tested command, or a command offering `--format json` without a schema,
//! fails the test.

use serde_json::Value;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;
use whipple_model::presets::NAMES;

/// The runs of one command whose JSON is validated: argument lists.
type Runs = fn(&Fixtures) -> Vec<Vec<String>>;

/// Every command with JSON output and the runs that exercise it.
const COMMANDS: &[(&str, Runs)] = &[
    ("stability", |f| {
        each_bicycle(f, &["stability", "--format", "json", "--to", "20"])
    }),
    ("canonical", |f| {
        each_bicycle(f, &["canonical", "--format", "json", "--speeds", "0,3,7"])
    }),
    ("compare", |f| {
        let mut all: Vec<String> = words(&["compare", "--format", "json"]);
        all.extend(NAMES.iter().map(|n| n.to_string()));
        all.extend(f.files.iter().map(|p| p.display().to_string()));
        vec![all, words(&["compare", "benchmark", "--format", "json"])]
    }),
    ("derive", |_| {
        let base = ["derive", "--format", "json"];
        let mut runs = vec![
            words(&base),
            words(&[&base[..], &["--route", "newton-euler"]].concat()),
        ];
        for v in ["steer-damper", "front-gyrostat+rear-gyrostat", "all"] {
            runs.push(words(&[&base[..], &["--variant", v]].concat()));
        }
        runs
    }),
    ("diff", |_| {
        let mut runs = vec![words(&[
            "diff",
            "--all",
            "--dir",
            &published().display().to_string(),
            "--format",
            "json",
        ])];
        for file in std::fs::read_dir(published()).unwrap() {
            let path = file.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                runs.push(words(&["diff", &path.display().to_string(), "--format", "json"]));
            }
        }
        runs
    }),
    ("modes", |f| {
        each_bicycle(
            f,
            &[
                "modes", "--format", "json", "--from", "0", "--to", "12", "--step", "3",
            ],
        )
    }),
    ("response", |f| {
        let mut runs = each_bicycle(
            f,
            &[
                "response",
                "--format",
                "json",
                "--speed",
                "6",
                "--input",
                "steer-torque",
                "--output",
                "lean",
            ],
        );
        runs.extend(each_bicycle(
            f,
            &[
                "response",
                "--format",
                "json",
                "--speed",
                "0.5",
                "--input",
                "lean-torque",
                "--output",
                "steer-rate",
            ],
        ));
        runs
    }),
    ("uncertainty", |_| {
        let browser = workspace().join("model/tests/data/bicycleparameters/BrowserBenchmark.txt");
        let browser = browser.display().to_string();
        vec![
            words(&[
                "uncertainty",
                "--preset",
                "benchmark",
                "--sigma",
                "c=0.005",
                "--sigma",
                "lam=0.005",
                "--format",
                "json",
            ]),
            words(&[
                "uncertainty",
                "--params",
                &browser,
                "--at-speed",
                "4.3",
                "--format",
                "json",
            ]),
            words(&[
                "uncertainty",
                "--params",
                &browser,
                "--method",
                "monte-carlo",
                "--samples",
                "2000",
                "--seed",
                "7",
                "--format",
                "json",
            ]),
            words(&[
                "uncertainty",
                "--preset",
                "schwinn-varsity",
                "--sigma",
                "c_f=0.1",
                "--format",
                "json",
            ]),
        ]
    }),
    ("simulate", |f| {
        let mut runs = each_bicycle(
            f,
            &[
                "simulate",
                "--format",
                "json",
                "--speed",
                "6",
                "--duration",
                "1",
                "--samples",
                "5",
                "--modes",
            ],
        );
        runs.extend(each_bicycle(
            f,
            &[
                "simulate",
                "--format",
                "json",
                "--speed",
                "6",
                "--duration",
                "1",
                "--samples",
                "5",
                "--input",
                "steer-torque=pulse:1:0.1:0.3",
            ],
        ));
        runs
    }),
];

/// Parameter files beyond the presets: one with every addition, one with
/// an implausible value (so that `warnings` holds an entry), one with
/// standard deviations.
struct Fixtures {
    files: Vec<PathBuf>,
}

impl Fixtures {
    fn new() -> Fixtures {
        let dir = std::env::temp_dir().join(format!("whipple-schema-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let base = "units = \"thesis\"\nform = \"appendix-b\"\nm_r = 200\nl_r = 20\nR_yp = 0\nR_zp = 12500\n\
                    alpha_r = 45\nc_w = 40\nc_f = 2\nlambda = 10\nm_f = 5\nd = 0\nu = 10\nF_yp = 0\nF_zp = 5000\n\
                    alpha_f = 5\nCr_over_ar = 30\nCf_over_af = 30\n";
        let files = [
            (
                "augmented.toml",
                "h_r = 40\nk_psi = -2000\nc_psi = 300\nH_gf = 1000\nH_gr = 500\n",
            ),
            ("implausible.toml", "h_r = -5\n"),
            // Standard deviations: stability's and canonical's `uncertainty` is an object.
            ("uncertain.toml", "h_r = 40\n[sigma]\nm_r = 2\nc_f = 0.05\n"),
        ]
        .iter()
        .map(|(name, extra)| {
            let path = dir.join(name);
            std::fs::write(&path, format!("{base}{extra}")).unwrap();
            path
        })
        .collect();
        Fixtures { files }
    }
}

impl Drop for Fixtures {
    fn drop(&mut self) {
        if let Some(dir) = self.files.first().and_then(|f| f.parent()) {
            let _ = std::fs::remove_dir_all(dir);
        }
    }
}

fn words(args: &[&str]) -> Vec<String> {
    args.iter().map(|a| a.to_string()).collect()
}

/// `args` with `--preset NAME` for every preset, then `--params FILE` for
/// every fixture.
fn each_bicycle(f: &Fixtures, args: &[&str]) -> Vec<Vec<String>> {
    let presets = NAMES.iter().map(|n| vec!["--preset".to_string(), n.to_string()]);
    let files = f
        .files
        .iter()
        .map(|p| vec!["--params".to_string(), p.display().to_string()]);
    presets
        .chain(files)
        .map(|bicycle| [words(args), bicycle].concat())
        .collect()
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn published() -> PathBuf {
    workspace().join("published")
}

fn schema_dir() -> PathBuf {
    workspace().join("docs/schema")
}

fn whipple(args: &[String]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_whipple"))
        .args(args)
        .output()
        .expect("the binary runs")
}

#[test]
fn every_commands_json_matches_its_schema() {
    let fixtures = Fixtures::new();
    let mut failures = Vec::new();
    let mut runs = 0;
    for (command, cases) in COMMANDS {
        let path = schema_dir().join(format!("{command}.json"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let schema: Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let validator =
            jsonschema::draft202012::new(&schema).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        for args in cases(&fixtures) {
            runs += 1;
            let out = whipple(&args);
            // diff exits 1 when a model differs: a verdict, not a failure.
            let verdict = *command == "diff" && out.status.code() == Some(1);
            if !(out.status.success() || verdict) {
                failures.push(format!(
                    "{args:?}: exit {:?}: {}",
                    out.status.code(),
                    String::from_utf8_lossy(&out.stderr)
                ));
                continue;
            }
            let value: Value = match serde_json::from_slice(&out.stdout) {
                Ok(v) => v,
                Err(e) => {
                    failures.push(format!("{args:?}: not JSON: {e}"));
                    continue;
                }
            };
            for error in validator.iter_errors(&value).take(3) {
                failures.push(format!("{args:?}: at {}: {error}", error.instance_path()));
            }
        }
    }
    assert!(runs > 40, "every preset of every command: {runs} runs");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_schema_exists_exactly_for_every_command_with_json_output() {
    let schemas: BTreeSet<String> = std::fs::read_dir(schema_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        // The studio's API answers, validated by studio/tests/api.rs.
        .filter(|name| !name.starts_with("studio-"))
        .collect();
    let tested: BTreeSet<String> = COMMANDS.iter().map(|c| c.0.to_string()).collect();
    assert_eq!(
        schemas, tested,
        "docs/schema/ holds a schema per tested command, no other"
    );
    let offering_json: BTreeSet<String> = subcommands().into_iter().filter(|c| offers_json(c)).collect();
    assert!(offering_json.contains("stability"), "{offering_json:?}");
    assert_eq!(
        offering_json, tested,
        "every command offering --format json is tested against a schema"
    );
}

/// The subcommands `whipple -h` lists (not `help`).
fn subcommands() -> Vec<String> {
    let help = String::from_utf8(whipple(&words(&["-h"])).stdout).unwrap();
    help.lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_owned)
        .collect()
}

/// Whether `whipple <command> -h` lists `json` among an option's values.
fn offers_json(command: &str) -> bool {
    let help = String::from_utf8(whipple(&words(&[command, "-h"])).stdout).unwrap();
    help.lines().any(|l| {
        l.split_once("[possible values: ")
            .is_some_and(|(_, values)| values.split([',', ']']).any(|v| v.trim() == "json"))
    })
}
