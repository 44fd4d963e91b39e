//! Parameter files: the three forms, TOML, JSON and BicycleParameters text,
//! and errors that name the field.

use whipple_model::benchmark::Benchmark;
use whipple_model::params::{ParameterError, ParameterSet};
use whipple_model::presets::{preset, NAMES};
use whipple_model::units::Units;

const SCHWINN_TOML: &str = r#"
units = "thesis"
form = "appendix-b"
m_r = 200.0
l_r = 20.0
h_r = 50.0
R_yp = 100000.0
R_zp = 20000.0
alpha_r = 60.0
c_w = 41.0
c_f = 1.0
lambda = 15.0
m_f = 10.0
d = 2.0
u = 30.0
F_yp = 50.0
F_zp = 2000.0
alpha_f = 45.0
Cr_over_ar = 50.0
Cf_over_af = 50.0
"#;

fn toml(text: &str) -> Result<whipple_model::Parameters, ParameterError> {
    ParameterSet::from_toml(text, "test.toml")?.to_hand()
}

#[test]
fn toml_reproduces_the_preset() {
    let from_file = toml(SCHWINN_TOML).unwrap();
    let preset = preset("schwinn-varsity").unwrap().set.to_hand().unwrap();
    assert_eq!(from_file, preset);
}

/// A default of the thesis's units read metres and radians as inches and
/// degrees (c_w = 1.02, lambda = 0.314) without a word: the forms other than
/// the benchmark's must say which units they are in.
#[test]
fn appendix_b_and_tensor_files_must_state_their_units() {
    let expected = |form: &str| {
        format!(
            "test.toml: field units: missing; the {form} form needs units = \"thesis\" (lbm, in, degrees) \
             or units = \"si\" (kg, m, radians)"
        )
    };
    let without = SCHWINN_TOML.replace("units = \"thesis\"\n", "");
    assert_eq!(error(&without), expected("appendix-b"));
    let no_form = without.replace("form = \"appendix-b\"\n", "");
    assert_eq!(error(&no_form), expected("appendix-b"));
    let p = preset("trail").unwrap().set.to_hand().unwrap();
    let tensor = format!(
        "{{\"form\": \"tensor\", {}}}",
        ParameterSet::from_hand(&p, Units::Thesis)
            .values
            .iter()
            .map(|(k, v)| format!("\"{k}\": {v:?}"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let e = ParameterSet::from_json(&tensor, "test.toml")
        .unwrap_err()
        .to_string();
    assert_eq!(e, expected("tensor"));
    // The benchmark form is SI by definition.
    let bench = benchmark_lines("");
    assert!(
        ParameterSet::from_toml(&format!("form = \"benchmark\"\n{bench}"), "b.toml")
            .unwrap()
            .to_hand()
            .is_ok()
    );
}

#[test]
fn json_tensor_form_round_trips_a_preset() {
    let p = preset("trail").unwrap().set.to_hand().unwrap();
    let json = format!(
        r#"{{"units": "si", "form": "tensor", "m_r": {}, "l_r": {}, "h_r": {}, "R_yy": {}, "R_yz": {}, "R_zz": {},
            "C_r": {}, "a_r": {}, "m_f": {}, "l_f": {}, "h_f": {}, "F_yy": {}, "F_yz": {}, "F_zz": {}, "C_f": {},
            "a_f": {}, "c_w": {}, "c_f": {}, "lambda": {}, "g": {}}}"#,
        p.m_r,
        p.l_r,
        p.h_r,
        p.R_yy,
        p.R_yz,
        p.R_zz,
        p.C_r,
        p.a_r,
        p.m_f,
        p.l_f,
        p.h_f,
        p.F_yy,
        p.F_yz,
        p.F_zz,
        p.C_f,
        p.a_f,
        p.c_w,
        p.c_f,
        p.lambda,
        p.g
    );
    let q = ParameterSet::from_json(&json, "test.json")
        .unwrap()
        .to_hand()
        .unwrap();
    assert_eq!(p, q);
}

#[test]
fn bicycle_parameters_text_with_uncertainties() {
    let b = Benchmark::published().to_set();
    let text: String = b
        .values
        .iter()
        .map(|(k, v)| format!("{k} = {v}+/-0.001\n"))
        .collect();
    let set = ParameterSet::from_bicycle_parameters(&text, "Benchmark.txt").unwrap();
    assert!(set
        .notes
        .iter()
        .any(|n| n.contains("uncertainties (+/-) ignored")));
    assert_eq!(set.to_hand().unwrap(), Benchmark::published().to_hand().unwrap());
}

#[test]
fn every_preset_converts() {
    for name in NAMES {
        preset(name).unwrap().set.to_hand().unwrap();
    }
    assert!(preset("tandem").is_none());
}

fn error(text: &str) -> String {
    toml(text).unwrap_err().to_string()
}

#[test]
fn errors_name_the_field_and_its_position() {
    let without = SCHWINN_TOML.replace("c_w = 41.0\n", "");
    assert_eq!(
        error(&without),
        "test.toml: missing field for the appendix-b form: c_w"
    );
    let extra = format!("{SCHWINN_TOML}rider_height = 1.8\n");
    assert_eq!(
        error(&extra),
        "test.toml:21:1: unknown field for the appendix-b form: rider_height"
    );
    let nan = SCHWINN_TOML.replace("h_r = 50.0", "h_r = nan");
    assert_eq!(error(&nan), "test.toml:6:1: field h_r: value NaN is not finite");
    let neg = SCHWINN_TOML.replace("m_f = 10.0", "m_f = -10.0");
    assert_eq!(
        error(&neg),
        "test.toml:13:1: field m_f: a mass must not be negative, got -10"
    );
    let wb = SCHWINN_TOML.replace("c_w = 41.0", "c_w = 0.0");
    assert_eq!(
        error(&wb),
        "test.toml:10:1: field c_w: the wheelbase must be positive, got 0"
    );
    let zero_front = SCHWINN_TOML
        .replace("m_f = 10.0", "m_f = 0.0")
        .replace("F_yp = 50.0", "F_yp = 0.0")
        .replace("F_zp = 2000.0", "F_zp = 0.0");
    assert!(error(&zero_front).contains("front part is all zero"));
    let units = SCHWINN_TOML.replace("units = \"thesis\"", "units = \"imperial\"");
    assert_eq!(
        error(&units),
        "test.toml:2:1: field units: \"imperial\" is not one of thesis, si"
    );
    assert!(toml("m_r = ")
        .unwrap_err()
        .to_string()
        .starts_with("test.toml:1:"));
}

#[test]
fn a_value_of_the_wrong_type_is_not_a_number_and_a_wrong_name_is_unknown() {
    for (value, found) in [
        ("\"twenty\"", "the string \"twenty\""),
        ("{ a = 1 }", "a table"),
        ("[20.0]", "an array"),
        ("true", "true"),
    ] {
        let text = SCHWINN_TOML.replace("l_r = 20.0", &format!("l_r = {value}"));
        assert_eq!(
            error(&text),
            format!("test.toml:5:1: field l_r: expected a number, found {found}")
        );
    }
    let text = format!("{SCHWINN_TOML}rider = \"Jim\"\n");
    assert_eq!(
        error(&text),
        "test.toml:21:1: unknown field for the appendix-b form: rider"
    );
    let table = format!("{SCHWINN_TOML}[rider]\nmass = 80.0\n");
    assert_eq!(
        error(&table),
        "test.toml:21:2: unknown field for the appendix-b form: rider"
    );
}

#[test]
fn zero_is_legal_where_the_thesis_uses_it() {
    // Figure 5.12: R_yp = 0, F_yp = 0 and no wheel inertia.
    preset("no-wheels").unwrap().set.to_hand().unwrap();
}

#[test]
fn unsupported_benchmark_fields_are_errors_unless_ignored() {
    let mut set = Benchmark::published().to_set();
    set.values.insert("IRzz".into(), 0.1);
    let err = set.to_hand().unwrap_err().to_string();
    assert!(err.contains("IRzz") && err.contains("axisymmetric"), "{err}");
    set.values.insert("mD".into(), 3.0);
    set.values.remove("IRzz");
    let err = set.to_hand().unwrap_err().to_string();
    assert!(err.contains("mD"), "{err}");
    set.ignore_unsupported = true;
    set.to_hand().unwrap();
}

#[test]
fn tensor_form_rejects_an_unphysical_inertia() {
    let p = preset("trail").unwrap().set.to_hand().unwrap();
    let mut set = ParameterSet::from_hand(&p, Units::Si);
    for (k, v) in [("R_yy", 1.0), ("R_yz", 5.0), ("R_zz", 1.0)] {
        set.values.insert(k.into(), v);
    }
    let err = set.to_hand().unwrap_err().to_string();
    assert!(err.contains("rear inertia") && err.contains("R_yz"), "{err}");
    set.values.insert("R_yz".into(), 0.5);
    set.to_hand().unwrap();
}

/// The benchmark bicycle as `name = value` lines (TOML and BicycleParameters alike).
fn benchmark_lines(uncertainty: &str) -> String {
    let set = Benchmark::published().to_set();
    set.values
        .iter()
        .map(|(k, v)| format!("{k} = {v:?}{uncertainty}\n"))
        .collect()
}

fn benchmark_json(extra: &str) -> String {
    let set = Benchmark::published().to_set();
    let body: Vec<String> = set
        .values
        .iter()
        .map(|(k, v)| format!("  \"{k}\": {v:?}"))
        .collect();
    format!(
        "{{\n  \"form\": \"benchmark\",\n{}{extra}\n}}\n",
        body.join(",\n")
    )
}

#[test]
fn a_key_given_twice_is_an_error_in_every_format() {
    let toml_text = format!("form = \"benchmark\"\n{}w = 2.0\n", benchmark_lines(""));
    let err = ParameterSet::from_toml(&toml_text, "bike.toml")
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("bike.toml:28:1:") && err.contains("duplicate key `w`"),
        "{err}"
    );
    let json = benchmark_json(",\n  \"w\": 2.0");
    let err = ParameterSet::from_json(&json, "bike.json")
        .unwrap_err()
        .to_string();
    assert_eq!(err, "bike.json:29:8: field w: given twice (first at 24:8)");
    let text = format!("{}w = 2.0+/-0.1\n", benchmark_lines("+/-0.0"));
    let err = ParameterSet::from_bicycle_parameters(&text, "bike.txt")
        .unwrap_err()
        .to_string();
    assert_eq!(err, "bike.txt:27:1: field w: given twice (first at 22:1)");
}

#[test]
fn a_byte_order_mark_is_dropped_and_the_format_follows_the_content() {
    let dir = std::env::temp_dir().join(format!("whipple-formats-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let want = Benchmark::published().to_hand().unwrap();
    let files = [
        ("bike.TXT", benchmark_lines("+/-0.001")),
        ("bike", benchmark_lines("+/-0.001")),
        ("bike-json", benchmark_json("")),
        (
            "bike-toml",
            format!("form = \"benchmark\"\n{}", benchmark_lines("")),
        ),
        ("bom.txt", format!("\u{feff}{}", benchmark_lines("+/-0.001"))),
        ("bom.json", format!("\u{feff}{}", benchmark_json(""))),
        (
            "bom.toml",
            format!("\u{feff}form = \"benchmark\"\n{}", benchmark_lines("")),
        ),
    ];
    for (name, text) in files {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let set = ParameterSet::from_file(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(set.to_hand().unwrap(), want, "{name}");
    }
    // A BicycleParameters file read as TOML says what it probably is.
    let path = dir.join("bike.toml");
    std::fs::write(&path, benchmark_lines("+/-0.001")).unwrap();
    let err = ParameterSet::from_file(&path).unwrap_err().to_string();
    assert!(
        err.contains("BicycleParameters") && err.contains("name it .txt"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn what_is_read_and_echoed_is_bounded() {
    let err = ParameterSet::from_file(std::path::Path::new("/dev/zero"))
        .unwrap_err()
        .to_string();
    assert_eq!(err, "/dev/zero: larger than 1048576 bytes: not a parameter file");
    let long = "x".repeat(500_000);
    let cases = [
        (
            "toml",
            SCHWINN_TOML.replace("l_r = 20.0", &format!("l_r = \"{long}\"")),
        ),
        ("toml", format!("{SCHWINN_TOML}{long} = 1\n")),
        ("toml", format!("m_r = {long}\n")),
        ("json", format!("{{\"units\": \"{long}\"}}")),
        ("txt", format!("w = {long}\n")),
        ("txt", format!("{long}\n")),
    ];
    for (format, text) in cases {
        let err = match format {
            "toml" => ParameterSet::from_toml(&text, "f").and_then(|s| s.to_hand()),
            "json" => ParameterSet::from_json(&text, "f").and_then(|s| s.to_hand()),
            _ => ParameterSet::from_bicycle_parameters(&text, "f").and_then(|s| s.to_hand()),
        }
        .unwrap_err()
        .to_string();
        assert!(
            err.len() < 300 && !err.contains('\n'),
            "{format}: {} bytes: {}",
            err.len(),
            &err[..300.min(err.len())]
        );
    }
}

#[test]
fn extra_bicycle_parameters_are_accepted_when_zero_and_explained_otherwise() {
    let zero = format!("{}yB = 0.0+/-0.0\nyH = 0.0+/-0.0\n", benchmark_lines("+/-0.0"));
    let c = ParameterSet::from_bicycle_parameters(&zero, "Silver.txt")
        .unwrap()
        .convert()
        .unwrap();
    assert_eq!(c.design.hand, Benchmark::published().to_hand().unwrap());
    assert!(c.notes.iter().any(|n| n.contains("yB, yH = 0")), "{:?}", c.notes);
    let offset = format!("{}yB = 0.01+/-0.0\n", benchmark_lines("+/-0.0"));
    let err = ParameterSet::from_bicycle_parameters(&offset, "Silver.txt")
        .unwrap()
        .to_hand()
        .unwrap_err()
        .to_string();
    assert_eq!(
        err,
        "Silver.txt:27:1: the basic bicycle model cannot represent yB = 0.01 (a sideways mass-centre offset, \
         but the model is left-right symmetric); delete its line from the file to drop it"
    );
    let rider = format!("form = \"benchmark\"\n{}mG = 3.0\n", benchmark_lines(""));
    let err = ParameterSet::from_toml(&rider, "rider.toml")
        .unwrap()
        .to_hand()
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("mG = 3") && err.contains("set ignore_unsupported = true"),
        "{err}"
    );
}

#[test]
fn ignored_and_replaced_values_are_reported() {
    let text = format!(
        "form = \"benchmark\"\nignore_unsupported = true\n{}mG = 3.0\nmS = 2.0\nIRzz = 0.5\nIFzz = 0.1405\n",
        benchmark_lines("")
    );
    let c = ParameterSet::from_toml(&text, "rider.toml")
        .unwrap()
        .convert()
        .unwrap();
    assert_eq!(c.design.hand, Benchmark::published().to_hand().unwrap());
    assert_eq!(
        c.notes,
        [
            "ignored (the basic model cannot represent them): mG = 3, mS = 2 (parameters of bodies or features \
             the model does not have)",
            "replaced IRzz = 0.5 different from IRxx = 0.0603 (a knife-edge wheel is axisymmetric) by IRxx",
        ]
    );
}

#[test]
fn benchmark_form_defaults_and_checks_like_the_others() {
    // Without `units` the benchmark form is SI, without `g` it is 9.81.
    let lines: String = benchmark_lines("")
        .lines()
        .filter(|l| !l.starts_with("g ="))
        .map(|l| format!("{l}\n"))
        .collect();
    let set = ParameterSet::from_toml(&format!("form = \"benchmark\"\n{lines}"), "b.toml").unwrap();
    assert_eq!(set.to_hand().unwrap(), Benchmark::published().to_hand().unwrap());
    let thesis = format!("units = \"thesis\"\nform = \"benchmark\"\n{lines}");
    let err = ParameterSet::from_toml(&thesis, "b.toml")
        .unwrap()
        .to_hand()
        .unwrap_err();
    assert!(err.to_string().starts_with("b.toml:1:1: field units"), "{err}");
    // An inertia tensor that is not positive semidefinite, as the tensor form rejects it.
    for (xz, value) in [("IBxz", 100.0), ("IHxz", -1.0)] {
        let mut set = Benchmark::published().to_set();
        set.values.insert(xz.into(), value);
        let err = set.to_hand().unwrap_err();
        assert_eq!(err.field(), Some(xz), "{err}");
        assert!(err.to_string().contains("not a physical inertia tensor"), "{err}");
    }
    let bad = benchmark_lines("+/-0.0").replace("w = 1.02+/-0.0", "w = 1.02+/-abc");
    let err = ParameterSet::from_bicycle_parameters(&bad, "b.txt")
        .unwrap_err()
        .to_string();
    assert_eq!(
        err,
        "b.txt:22:1: field w: expected a finite number after +/-, found \"abc\""
    );
}

/// The fast path of maps and optimisation: a changed value gives the same
/// design as a set with that value converted in full, and a value out of
/// range the error the full conversion names.
#[test]
fn a_template_converts_changed_values_as_the_full_path_does() {
    for name in NAMES {
        let set = preset(name).unwrap().set;
        let template = set.template().unwrap();
        assert_eq!(
            template.design(template.base()).unwrap(),
            set.to_design().unwrap(),
            "{name}"
        );
    }
    let set = preset("schwinn-varsity").unwrap().set;
    let template = set.template().unwrap();
    for (name, value) in [
        ("c_f", -1.0),
        ("lambda", 20.0),
        ("alpha_f", 10.0),
        ("k_psi", -300.0),
    ] {
        let mut values = *template.base();
        values.set(template.field(name).unwrap(), value);
        let mut changed = set.clone();
        changed.values.insert(name.into(), value);
        assert_eq!(
            template.design(&values).unwrap(),
            changed.to_design().unwrap(),
            "{name}"
        );
    }
    let mut values = *template.base();
    values.set(template.field("m_f").unwrap(), -1.0);
    let mut changed = set.clone();
    changed.values.insert("m_f".into(), -1.0);
    let fast = template.design(&values).unwrap_err().to_string();
    assert_eq!(fast, changed.to_design().unwrap_err().to_string());
    assert_eq!(fast, "field m_f: a mass must not be negative, got -1");
    let bench = Benchmark::published().to_set();
    let template = bench.template().unwrap();
    let mut values = *template.base();
    values.set(template.field("IBxz").unwrap(), 100.0);
    assert!(template
        .design(&values)
        .unwrap_err()
        .to_string()
        .starts_with("field IBxz: rear frame inertia"));
    let err = template.field("trail").unwrap_err().to_string();
    assert!(
        err.starts_with("unknown field for the benchmark form: trail (its parameters: w, c, lam,"),
        "{err}"
    );
}

/// BicycleParameters' Rigid bicycle: its file has the split fork (G, S)
/// beside the front frame H.
const RIGID: &str = include_str!("data/bicycleparameters/RigidBenchmark.txt");

#[test]
fn a_split_fork_beside_its_front_frame_uses_the_front_frame() {
    let c = ParameterSet::from_bicycle_parameters(RIGID, "RigidBenchmark.txt")
        .unwrap()
        .convert()
        .unwrap();
    let notes: Vec<&String> = c.notes.iter().filter(|n| n.contains("split fork")).collect();
    assert_eq!(
        notes,
        ["the file's split fork (handlebar G and fork S) beside its front frame H: H used as given, G and S dropped"]
    );
    // The same bicycle without G and S: the same design.
    let without: String = RIGID
        .lines()
        .filter(|l| !(l.contains('G') || l.contains('S')) || l.starts_with('g'))
        .map(|l| format!("{l}\n"))
        .collect();
    assert!(!without.contains("mG") && without.contains("mH"));
    let plain = ParameterSet::from_bicycle_parameters(&without, "Rigid-H.txt")
        .unwrap()
        .convert()
        .unwrap();
    assert_eq!(c.design, plain.design);
}

#[test]
fn a_split_fork_alone_is_combined_as_bicycleparameters_combines_it() {
    let without_h: String = RIGID
        .lines()
        .filter(|l| !l.contains('H'))
        .map(|l| format!("{l}\n"))
        .collect();
    let set = ParameterSet::from_bicycle_parameters(&without_h, "Rigid-GS.txt").unwrap();
    let c = set.convert().unwrap();
    assert!(
        c.notes.iter().any(|n| n
            == "the front frame H combined from the file's split fork (handlebar G and fork S): \
             masses added, mass centre weighted, inertias shifted by the parallel-axis theorem"),
        "{:?}",
        c.notes
    );
    // BicycleParameters 1.5.2 (numpy 2.4.6) on RigidBenchmark.txt's G and S:
    // com.total_com for mH, xH, zH and the sum of inertia.parallel_axis of
    // each part's tensor, as bicycleparameters.main's forkIsSplit branch.
    let reference = [
        ("mH", 5.7),
        ("xH", 0.8168421052631579),
        ("zH", -0.9906842105263158),
        ("IHxx", 0.3531838315789474),
        ("IHxz", -0.09459528421052632),
        ("IHyy", 0.3499657894736843),
        ("IHzz", 0.10388195789473684),
    ];
    let mut values = set.values.clone();
    whipple_model::split_fork::assemble(&mut values).unwrap();
    for (k, want) in reference {
        let got = values[k];
        assert!(
            (got - want).abs() <= 1e-14 * want.abs().max(1.0),
            "{k}: {got} vs {want}"
        );
    }
    // And the design is the one with that H written out.
    let mut with_h = without_h.clone();
    for (k, v) in reference {
        with_h += &format!("{k} = {v:?}\n");
    }
    let d = ParameterSet::from_bicycle_parameters(&with_h, "Rigid-H.txt")
        .unwrap()
        .convert()
        .unwrap()
        .design
        .hand;
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(1.0);
    let h = c.design.hand;
    for (a, b) in [
        (d.m_f, h.m_f),
        (d.l_f, h.l_f),
        (d.h_f, h.h_f),
        (d.F_yy, h.F_yy),
        (d.F_yz, h.F_yz),
        (d.F_zz, h.F_zz),
    ] {
        assert!(close(a, b), "{a} vs {b}");
    }
}

#[test]
fn a_name_no_body_has_is_an_unknown_field() {
    let text = format!("form = \"benchmark\"\n{}x = 3.0\n", benchmark_lines(""));
    let err = ParameterSet::from_toml(&text, "x.toml")
        .unwrap()
        .to_hand()
        .unwrap_err()
        .to_string();
    assert_eq!(err, "x.toml:28:1: unknown field for the benchmark form: x");
}
