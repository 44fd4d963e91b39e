//! Every endpoint of the API, good requests and bad: the answers, their
//! status codes and `{"error": ...}` bodies naming the field, the size
//! limit, and 50 clients at once over a real socket.
//!
//! Reference weave and capsize speeds of the BicycleParameters bicycles are
//! those of `model/tests/bicycleparameters.rs`: found with BicycleParameters
//! 1.5.2 itself (`benchmark_par_to_canonical`, `ab_matrix`, numpy's
//! `eigvals`, sign changes bisected), printed to 12 digits.

use axum::body::Body;
use axum::http::{Request, StatusCode};
use http_body_util::BodyExt;
use serde_json::{json, Value};
use tower::ServiceExt;
use whipple_dynamics::spec;
use whipple_model::presets::{preset, NAMES};
use whipple_report::canonical::CanonicalReport;
use whipple_report::motion::{Motion, SimulateRequest};
use whipple_report::Source;

/// (bicycle, weave speed, capsize speed) in m/s, from BicycleParameters.
const REFERENCE: [(&str, f64, Option<f64>); 5] = [
    ("Benchmark", 4.29238253634, Some(6.02426201539)),
    ("Browser", 4.19537563106, Some(4.35011150061)),
    ("Pista", 3.67431826505, Some(5.46524893961)),
    ("Silver", 3.98583184471, Some(7.89560995361)),
    ("Yellowrev", 3.7592036311, None),
];

async fn call(method: &str, path: &str, body: Vec<u8>) -> (StatusCode, Value) {
    let request = Request::builder()
        .method(method)
        .uri(path)
        .header("content-type", "application/json")
        .body(Body::from(body))
        .unwrap();
    let response = whipple_studio::router().oneshot(request).await.unwrap();
    let status = response.status();
    let bytes = response.into_body().collect().await.unwrap().to_bytes();
    let value = serde_json::from_slice(&bytes).unwrap_or(Value::Null);
    conforms(path, status, &value);
    (status, value)
}

/// Every JSON answer has the shape its schema in `docs/schema/` gives:
/// `studio-error` for an error, `studio-<endpoint>` otherwise.
fn conforms(path: &str, status: StatusCode, value: &Value) {
    let endpoint = path.trim_start_matches("/api/").split('?').next().unwrap_or("");
    let name = if status.is_success() {
        format!("studio-{endpoint}")
    } else {
        "studio-error".into()
    };
    let file = schemas().join(format!("{name}.json"));
    let Ok(text) = std::fs::read_to_string(&file) else {
        // A page or asset, not an API answer.
        assert!(
            !path.starts_with("/api/") || !status.is_success(),
            "{path}: no schema {}",
            file.display()
        );
        return;
    };
    let schema: Value = serde_json::from_str(&text).unwrap();
    let validator = jsonschema::draft202012::options()
        .with_retriever(SchemaFiles)
        .build(&schema)
        .unwrap();
    let errors: Vec<String> = validator
        .iter_errors(value)
        .map(|e| format!("{}: {e}", e.instance_path()))
        .collect();
    assert!(
        errors.is_empty(),
        "{path} ({status}) against {name}: {}",
        errors.join("; ")
    );
}

fn schemas() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/schema")
}

/// The other files of `docs/schema/` that a schema's `$ref` names (the
/// dynamics endpoints answer with the CLI's documents, so their schemas
/// are the CLI's).
struct SchemaFiles;

impl jsonschema::Retrieve for SchemaFiles {
    fn retrieve(
        &self,
        uri: &jsonschema::Uri<String>,
    ) -> Result<Value, Box<dyn std::error::Error + Send + Sync>> {
        let name = uri.path().as_str().rsplit('/').next().unwrap_or_default();
        let text = std::fs::read_to_string(schemas().join(name))?;
        Ok(serde_json::from_str(&text)?)
    }
}

async fn post(path: &str, body: &Value) -> (StatusCode, Value) {
    call("POST", path, serde_json::to_vec(body).unwrap()).await
}

async fn catalogue() -> Value {
    let (status, v) = call("GET", "/api/catalogue", Vec::new()).await;
    assert_eq!(status, StatusCode::OK);
    v
}

fn bicycle(catalogue: &Value, name: &str) -> Value {
    let all = catalogue["bicycles"]
        .as_array()
        .unwrap()
        .iter()
        .chain(catalogue["presets"].as_array().unwrap());
    all.clone().find(|b| b["name"] == name).unwrap()["design"].clone()
}

/// A 400 whose one-line error mentions `needle`.
fn refused(status: StatusCode, v: &Value, needle: &str) {
    assert_eq!(status, StatusCode::BAD_REQUEST, "{v}");
    let e = v["error"].as_str().unwrap_or_else(|| panic!("no error in {v}"));
    assert!(!e.contains('\n'), "{e:?} is more than one line");
    eprintln!("400: {e}");
    assert!(e.contains(needle), "{e:?} does not name {needle:?}");
}

#[tokio::test]
async fn the_catalogue_has_every_preset_and_bicycle_and_every_field_described() {
    let c = catalogue().await;
    assert_eq!(
        c["presets"].as_array().unwrap().len(),
        whipple_model::presets::NAMES.len()
    );
    assert_eq!(c["bicycles"].as_array().unwrap().len(), 10);
    for form in [
        whipple_model::params::Form::AppendixB,
        whipple_model::params::Form::Tensor,
        whipple_model::params::Form::Benchmark,
    ] {
        let names: Vec<&str> = c["fields"][form.name()]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f["name"].as_str().unwrap())
            .collect();
        for name in form
            .required()
            .iter()
            .chain(form.optional())
            .filter(|n| !matches!(**n, "IRzz" | "IFzz"))
        {
            assert!(names.contains(name), "{}: {name} has no description", form.name());
        }
    }
}

#[tokio::test]
async fn analyse_gives_the_canonical_report_plus_criteria_and_side_view() {
    let p = preset("benchmark").unwrap();
    let source = Source::from_set("design".into(), "the studio's design".into(), p.set).unwrap();
    let want = CanonicalReport::new(&source, &[0.0, 2.5, 5.0])
        .unwrap()
        .json_value();
    let design = bicycle(&catalogue().await, "benchmark");
    let (status, got) = post(
        "/api/analyse",
        &json!({ "design": design, "speeds": [0.0, 2.5, 5.0] }),
    )
    .await;
    assert_eq!(status, StatusCode::OK, "{got}");
    for (k, v) in want.as_object().unwrap() {
        assert_eq!(&got[k], v, "key {k}");
    }
    assert_eq!(got["criteria"]["rows"].as_array().unwrap().len(), 3);
    assert_eq!(got["criteria"]["names"].as_array().unwrap().len(), 7);
    // At 5 m/s (inside 4.29..6.02) the benchmark is stable: no criterion violated.
    assert_eq!(got["criteria"]["rows"][2]["violated"], json!([]));
    assert!(!got["criteria"]["rows"][0]["violated"]
        .as_array()
        .unwrap()
        .is_empty());
    let side = &got["side_view"];
    assert_eq!(side["wheelbase"], json!(1.02));
    assert!((side["trail"].as_f64().unwrap() - 0.08).abs() < 1e-15);
    assert_eq!(side["rear_wheel"]["radius"], json!(0.3));
    assert_eq!(side["front_wheel"]["radius"], json!(0.35));
}

#[tokio::test]
async fn analyse_matches_bicycleparameters_for_its_bicycles() {
    let c = catalogue().await;
    for (name, weave, capsize) in REFERENCE {
        let (status, got) = post(
            "/api/analyse",
            &json!({ "design": bicycle(&c, name), "speeds": [1.0] }),
        )
        .await;
        assert_eq!(status, StatusCode::OK, "{name}: {got}");
        assert!(
            (got["weave_speed"].as_f64().unwrap() - weave).abs() < 1e-9,
            "{name} weave {}",
            got["weave_speed"]
        );
        match capsize {
            Some(v) => assert!(
                (got["capsize_speed"].as_f64().unwrap() - v).abs() < 1e-9,
                "{name} capsize"
            ),
            None => assert_eq!(got["capsize_speed"], Value::Null, "{name}"),
        }
    }
}

#[tokio::test]
async fn analyse_refuses_bad_requests_naming_the_field() {
    let design = bicycle(&catalogue().await, "benchmark");
    let (s, v) = call("POST", "/api/analyse", b"{\"design\": ".to_vec()).await;
    refused(s, &v, "design: EOF");
    let (s, v) = post("/api/analyse", &json!({ "design": design, "spedes": [1] })).await;
    refused(s, &v, "spedes");
    let (s, v) = post("/api/analyse", &json!({ "speeds": [1] })).await;
    refused(s, &v, "design");
    let mut unknown = design.clone();
    unknown["wheelbase"] = json!(1.0);
    let (s, v) = post("/api/analyse", &json!({ "design": unknown })).await;
    refused(s, &v, "wheelbase");
    let mut missing = design.clone();
    missing.as_object_mut().unwrap().remove("rF");
    let (s, v) = post("/api/analyse", &json!({ "design": missing })).await;
    refused(s, &v, "rF");
    let mut negative = design.clone();
    negative["mB"] = json!(-85.0);
    let (s, v) = post("/api/analyse", &json!({ "design": negative })).await;
    refused(s, &v, "mB");
    let huge = format!("{{\"design\": {design}, \"speeds\": [1, 1e999]}}");
    let (s, v) = call("POST", "/api/analyse", huge.into_bytes()).await;
    refused(s, &v, "speeds[1]");
    let huge = serde_json::to_string(&design)
        .unwrap()
        .replacen("\"w\":1.02", "\"w\":1e999", 1);
    let (s, v) = call(
        "POST",
        "/api/analyse",
        format!("{{\"design\": {huge}}}").into_bytes(),
    )
    .await;
    refused(s, &v, "w");
    let (s, v) = post("/api/analyse", &json!({ "design": design, "speeds": [-1.0] })).await;
    refused(s, &v, "speeds");
    let (s, v) = post("/api/analyse", &json!({ "design": design, "speeds": "fast" })).await;
    refused(s, &v, "speeds");
    let (s, v) = post("/api/analyse", &json!([1, 2])).await;
    refused(s, &v, "malformed");
    for odd in [json!(5), json!(null), json!("x"), json!([])] {
        let (s, v) = post("/api/analyse", &json!({ "design": odd })).await;
        refused(s, &v, "design");
    }
    let (s, v) = post("/api/analyse", &json!({ "design": design, "name": 5 })).await;
    refused(s, &v, "name");
    let (s, v) = post("/api/analyse", &json!({ "design": design, "speeds": [] })).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["eigenvalues"], json!([]));
}

#[tokio::test]
async fn a_body_over_one_mebibyte_is_413_and_the_next_request_is_fine() {
    let design = bicycle(&catalogue().await, "benchmark");
    let speeds: Vec<f64> = vec![1.0; (1 << 20) / 4 + 10];
    let (s, v) = post("/api/analyse", &json!({ "design": design, "speeds": speeds })).await;
    assert_eq!(s, StatusCode::PAYLOAD_TOO_LARGE, "{v}");
    assert!(v["error"].as_str().unwrap().contains("1048576"), "{v}");
    let (s, _) = post("/api/analyse", &json!({ "design": design })).await;
    assert_eq!(s, StatusCode::OK);
}

#[tokio::test]
async fn unknown_paths_and_methods_are_refused() {
    let (s, v) = call("GET", "/api/nothing", Vec::new()).await;
    assert_eq!(s, StatusCode::NOT_FOUND);
    assert!(v["error"].as_str().unwrap().contains("/api/nothing"));
    let (s, v) = call("GET", "/api/analyse", Vec::new()).await;
    assert_eq!(s, StatusCode::METHOD_NOT_ALLOWED);
    assert!(v["error"].as_str().unwrap().contains("GET /api/analyse"), "{v}");
}

#[tokio::test]
async fn the_map_is_the_explore_kernels() {
    use whipple_explore::evaluate::Metric;
    use whipple_explore::map::{Grid, Map, Options};
    use whipple_explore::sweep::Sweep;
    let design = bicycle(&catalogue().await, "schwinn-varsity");
    let (x, y) = ("c_f=-2:4:30", "lambda=-10:30:20");
    let (s, got) = post(
        "/api/map",
        &json!({ "design": design, "x": x, "y": y, "metric": "weave" }),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{got}");
    let template = preset("schwinn-varsity").unwrap().set.template().unwrap();
    let grid = Grid::new(
        Sweep::parse("x", x, &template).unwrap(),
        Sweep::parse("y", y, &template).unwrap(),
    )
    .unwrap();
    let options = Options {
        width_limit: 50.0 * 17.6,
        scope: None,
    };
    let map = Map::compute(&template, grid, options, &|| {});
    let values = got["values"].as_array().unwrap();
    assert_eq!(values.len(), 600);
    let mut some = 0;
    for (cell, v) in map.cells.iter().zip(values) {
        let want = cell
            .as_ref()
            .ok()
            .and_then(|s| Metric::Weave.value(s))
            .map(|v| v / 17.6);
        assert_eq!(v.as_f64(), want);
        some += usize::from(want.is_some());
    }
    assert!(some > 0 && some < 600, "{some} cells with a weave speed");
    assert_eq!(got["x"]["values"].as_array().unwrap().len(), 30);
    assert_eq!(got["y"]["values"][19], json!(30.0));
    assert_eq!(got["unit"], json!("mph"));
    assert_eq!(got["warnings"], json!([]));
    // An implausible base design is warned about in the map too.
    let mut odd = design.clone();
    odd["c_f"] = json!(100.0);
    let (s, got) = post("/api/map", &json!({ "design": odd, "x": "d=-1:1:3", "y": y })).await;
    assert_eq!(s, StatusCode::OK, "{got}");
    assert_eq!(got["warnings"][0]["subject"], json!("c_f"), "{got}");
    // ... and every design of it is marked and counted.
    let cells = got["implausible"].as_array().unwrap();
    assert_eq!(cells.len(), got["values"].as_array().unwrap().len());
    assert!(
        cells
            .iter()
            .all(|c| c.as_array().unwrap().contains(&json!("long-trail"))),
        "{got}"
    );
    assert_eq!(got["tally"]["implausible"], json!(cells.len()));
    // A plausible map marks none.
    let (_, plain) = post("/api/map", &json!({ "design": design, "x": "d=-1:1:3", "y": y })).await;
    assert!(
        plain["implausible"]
            .as_array()
            .unwrap()
            .iter()
            .all(|c| c == &json!([])),
        "{plain}"
    );
    assert_eq!(plain["tally"]["implausible"], json!(0));
}

#[tokio::test]
async fn the_map_refuses_bad_axes_and_too_large_maps() {
    let design = bicycle(&catalogue().await, "benchmark");
    let map = |x: &str, y: &str| json!({ "design": design, "x": x, "y": y });
    let (s, v) = post("/api/map", &map("c=0:0.2:600", "lam=0:0.5:600")).await;
    refused(s, &v, "too large");
    let (s, v) = post("/api/map", &map("c=0:0.2", "lam=0:0.5:10")).await;
    refused(s, &v, "x");
    let (s, v) = post("/api/map", &map("trail=0:0.2:10", "lam=0:0.5:10")).await;
    refused(s, &v, "trail");
    let (s, v) = post("/api/map", &map("c=0:0.2:10", "c=0:0.5:10")).await;
    refused(s, &v, "twice");
    let (s, v) = post(
        "/api/map",
        &json!({ "design": design, "x": "c=0:0.2:10", "y": "lam=0:0.5:10", "metric": "speed" }),
    )
    .await;
    refused(s, &v, "metric");
    let (s, v) = post(
        "/api/map",
        &json!({ "design": design, "x": "c=0:0.2:10", "y": "lam=0:0.5:10", "max_speed": -1.0 }),
    )
    .await;
    refused(s, &v, "max_speed");
}

#[tokio::test]
async fn parse_reads_the_three_file_formats() {
    let text = include_str!("../../model/tests/data/bicycleparameters/PistaBenchmark.txt");
    let (s, v) = post("/api/parse", &json!({ "name": "Pista.txt", "text": text })).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["design"]["form"], json!("benchmark"));
    assert_eq!(v["design"]["units"], json!("si"));
    let toml = "units = \"thesis\"\nform = \"appendix-b\"\nm_r = 200\n";
    let (s, v) = post("/api/parse", &json!({ "name": "bike.toml", "text": toml })).await;
    refused(s, &v, "missing");
    let (s, v) = post("/api/parse", &json!({ "name": "bike.toml", "text": "m_r = = 2" })).await;
    refused(s, &v, "bike.toml");
    let design = bicycle(&catalogue().await, "schwinn-varsity");
    let (s, v) = post(
        "/api/parse",
        &json!({ "name": "s.json", "text": design.to_string() }),
    )
    .await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["design"], design, "a downloaded design reads back unchanged");
}

#[tokio::test]
async fn the_page_is_served_and_asks_nothing_of_other_hosts() {
    for (path, mime) in [
        ("/", "text/html"),
        ("/app.js", "text/javascript"),
        ("/style.css", "text/css"),
    ] {
        let response = whipple_studio::router()
            .oneshot(Request::get(path).body(Body::empty()).unwrap())
            .await
            .unwrap();
        assert_eq!(response.status(), StatusCode::OK);
        assert!(response.headers()["content-type"]
            .to_str()
            .unwrap()
            .starts_with(mime));
        let text =
            String::from_utf8(response.into_body().collect().await.unwrap().to_bytes().to_vec()).unwrap();
        // The one URL in the assets is the SVG namespace, an identifier that is never fetched.
        let urls = text.matches("http://").count() + text.matches("https://").count();
        assert_eq!(
            urls,
            text.matches("http://www.w3.org/2000/svg").count(),
            "{path} names another host"
        );
        if path == "/" {
            for id in ["weave-speed", "capsize-speed", "stable-range"] {
                assert!(text.contains(&format!("id=\"{id}\"")), "{id}");
            }
        }
    }
}

/// 50 clients at once over a real socket, each with its own bicycle (some
/// with a bad request among them): every answer is its own.
#[tokio::test(flavor = "multi_thread", worker_threads = 4)]
async fn fifty_clients_at_once_get_their_own_answers() {
    use hyper_util::client::legacy::Client;
    use hyper_util::rt::TokioExecutor;
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
    let addr = listener.local_addr().unwrap();
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let server = tokio::spawn(whipple_studio::serve(listener, async {
        let _ = stopped.await;
    }));
    let c = catalogue().await;
    let client: Client<_, Body> = Client::builder(TokioExecutor::new()).build_http();
    let tasks: Vec<_> = (0..50)
        .map(|k| {
            let (name, weave, _) = REFERENCE[k % REFERENCE.len()];
            let bad = k % 7 == 3;
            let mut design = bicycle(&c, name);
            if bad {
                design["mF"] = json!("heavy");
            }
            let body = json!({ "design": design, "speeds": (0..200).map(|i| f64::from(i) * 0.05).collect::<Vec<_>>() });
            let (client, uri) = (client.clone(), format!("http://{addr}/api/analyse"));
            tokio::spawn(async move {
                let request = Request::post(uri).header("content-type", "application/json").body(Body::from(body.to_string())).unwrap();
                let response = client.request(request).await.unwrap();
                let status = response.status();
                let v: Value = serde_json::from_slice(&response.into_body().collect().await.unwrap().to_bytes()).unwrap();
                if bad {
                    refused(status, &v, "mF");
                } else {
                    assert_eq!(status, StatusCode::OK);
                    assert!((v["weave_speed"].as_f64().unwrap() - weave).abs() < 1e-9, "{name}");
                    assert_eq!(v["eigenvalues"].as_array().unwrap().len(), 200);
                }
            })
        })
        .collect();
    for t in tasks {
        t.await.unwrap();
    }
    stop.send(()).unwrap();
    server.await.unwrap().unwrap();
}

/// A preset through the command line's own path (`--preset NAME`).
fn cli(name: &str) -> Motion {
    Motion::new(Source::preset(name).unwrap())
}

/// `v` without its warnings' file positions (the command line's name the
/// preset, the studio's the posted design) to compare the rest exactly.
fn unplaced(mut v: Value) -> Value {
    for w in v["warnings"].as_array_mut().unwrap() {
        w["at"] = Value::Null;
    }
    v
}

#[tokio::test]
async fn modes_are_the_command_lines_json_for_every_preset() {
    let c = catalogue().await;
    let speeds = [0.5, 5.0, 12.0]; // table units: m/s or mph
    for name in NAMES {
        let m = cli(name);
        let want = m.modes_json(&m.warnings(), &m.modes("--speed", &speeds).unwrap());
        let body = json!({ "design": bicycle(&c, name), "speeds": speeds, "name": name });
        let (s, got) = post("/api/modes", &body).await;
        assert_eq!(s, StatusCode::OK, "{name}: {got}");
        assert_eq!(unplaced(got), unplaced(want), "{name}");
    }
    // The benchmark's weave at 5 m/s, Meijaard et al. (2007), Table 2.
    let body = json!({ "design": bicycle(&c, "benchmark"), "speeds": [5.0] });
    let (_, got) = post("/api/modes", &body).await;
    let weave = &got["speeds"][0]["modes"][0];
    assert_eq!(weave["mode"], "weave");
    assert!((weave["eigenvalue"]["re"].as_f64().unwrap() + 0.77534188219585).abs() < 1e-10);
    assert!((weave["eigenvalue"]["im"].as_f64().unwrap().abs() - 4.46486771378823).abs() < 1e-10);
}

#[tokio::test]
async fn modes_refuse_bad_speeds_naming_the_field() {
    let design = bicycle(&catalogue().await, "benchmark");
    let (s, v) = post("/api/modes", &json!({ "design": design, "speeds": [] })).await;
    refused(s, &v, "speeds");
    let many = vec![1.0; whipple_studio::MAX_MODE_SPEEDS + 1];
    let (s, v) = post("/api/modes", &json!({ "design": design, "speeds": many })).await;
    refused(s, &v, "speeds");
    let (s, v) = post("/api/modes", &json!({ "design": design, "speeds": [1.0, 1e200] })).await;
    refused(s, &v, "speeds[1]: at speed");
    let nan = format!("{{\"design\": {design}, \"speeds\": [1, NaN]}}");
    let (s, v) = call("POST", "/api/modes", nan.into_bytes()).await;
    refused(s, &v, "speeds[1]");
    let (s, v) = post("/api/modes", &json!({ "design": design })).await;
    refused(s, &v, "speeds");
    let (s, v) = post(
        "/api/modes",
        &json!({ "design": design, "speeds": [1], "speed": 1 }),
    )
    .await;
    refused(s, &v, "speed");
}

#[tokio::test]
async fn the_response_is_the_command_lines_json_with_its_bode_points() {
    let c = catalogue().await;
    for (name, speed) in [("benchmark", 5.0), ("schwinn-varsity", 12.0), ("benchmark", 0.5)] {
        for (input, output) in [("steer-torque", "lean"), ("lean-torque", "steer-rate")] {
            let m = cli(name);
            let freqs = spec::frequencies(spec::DEFAULT_FREQUENCIES).unwrap();
            let (i, o) = (spec::input(input).unwrap(), spec::output(output).unwrap());
            let want = m.response_json(&m.warnings(), &m.response(speed, i, o, &freqs).unwrap());
            let body = json!({ "design": bicycle(&c, name), "speed": speed, "input": input, "output": output, "name": name });
            let (s, got) = post("/api/response", &body).await;
            assert_eq!(s, StatusCode::OK, "{name}: {got}");
            assert_eq!(got["bode"].as_array().unwrap().len(), 200);
            assert_eq!(unplaced(got), unplaced(want), "{name} {input} {output}");
        }
    }
    let body = json!({ "design": bicycle(&c, "benchmark"), "speed": 5.0, "input": "steer-torque", "output": "steer", "frequencies": "0.1:10:50" });
    let (s, got) = post("/api/response", &body).await;
    assert_eq!(s, StatusCode::OK, "{got}");
    assert_eq!(got["bode"].as_array().unwrap().len(), 50);
    assert_eq!(got["bode"][49]["frequency_hz"], json!(10.0));
    let weave = got["weave_frequency_hz"].as_f64().unwrap();
    assert!(
        (weave - 4.46486771378823 / std::f64::consts::TAU).abs() < 1e-12,
        "{weave}"
    );
}

#[tokio::test]
async fn the_response_refuses_bad_requests_naming_the_field() {
    let design = bicycle(&catalogue().await, "benchmark");
    let base = json!({ "design": design, "speed": 5.0, "input": "steer-torque", "output": "lean" });
    let with = |key: &str, value: Value| {
        let mut b = base.clone();
        b[key] = value;
        b
    };
    for (body, needle) in [
        (with("input", json!("knee")), "input: \"knee\""),
        (with("output", json!("yaw")), "output: \"yaw\""),
        (with("frequencies", json!("1:0.1:10")), "frequencies"),
        (with("frequencies", json!("0.01:100:20000")), "frequencies"),
        (with("speed", json!(1e200)), "speed: at speed"),
        (with("speed", json!("fast")), "speed"),
        (with("spede", json!(5)), "spede"),
    ] {
        let (s, v) = post("/api/response", &body).await;
        refused(s, &v, needle);
    }
    let mut missing = base.clone();
    missing.as_object_mut().unwrap().remove("speed");
    let (s, v) = post("/api/response", &missing).await;
    refused(s, &v, "speed");
}

#[tokio::test]
async fn simulate_is_the_command_lines_json_and_bounded() {
    let c = catalogue().await;
    let design = bicycle(&c, "benchmark");
    for (initial, input, modes) in [
        (None, Some("steer-torque=pulse:1:0.1:0.3"), false),
        (Some("lean=0.01"), None, false),
        (None, None, true),
    ] {
        let request = SimulateRequest {
            speed: 5.0,
            duration: 3.0,
            samples: 301,
            initial,
            input,
            modes,
        };
        let m = cli("benchmark");
        let want = m.simulate_json(&m.warnings(), &request, &m.simulate(&request).unwrap());
        let body = json!({ "design": design, "speed": 5.0, "duration": 3.0, "samples": 301, "initial": initial, "input": input, "modes": modes, "name": "benchmark" });
        let (s, got) = post("/api/simulate", &body).await;
        assert_eq!(s, StatusCode::OK, "{got}");
        assert_eq!(got, want);
        assert_eq!(got["runs"][0]["time"].as_array().unwrap().len(), 301);
    }
    let base = json!({ "design": design, "speed": 5.0, "duration": 3.0 });
    let with = |key: &str, value: Value| {
        let mut b = base.clone();
        b[key] = value;
        b
    };
    let (s, v) = post("/api/simulate", &base).await;
    assert_eq!(s, StatusCode::OK, "{v}");
    assert_eq!(v["samples"], json!(1001));
    for (body, needle) in [
        (with("samples", json!(whipple_studio::MAX_SAMPLES + 1)), "samples"),
        (with("samples", json!(1)), "samples"),
        (with("duration", json!(-1.0)), "duration"),
        (with("input", json!("steer-torque=ramp:1:0.5")), "input"),
        (with("initial", json!("yaw=1")), "initial"),
        (with("speed", json!(1e200)), "speed: at speed"),
        (
            json!({ "design": design, "speed": 5.0, "duration": 3.0, "modes": true, "input": "steer-torque=step:1:0" }),
            "modes",
        ),
    ] {
        let (s, v) = post("/api/simulate", &body).await;
        refused(s, &v, needle);
    }
}
