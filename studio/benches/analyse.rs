//! The studio's hot paths through the router (parse, computation, JSON),
//! what every edit on the page costs the server: `POST /api/analyse` at
//! 1000 speeds (the design tab), `POST /api/modes` at the 201 speeds of the
//! modes tab's plot, and `POST /api/response` with its 200 Bode points.

use axum::body::Body;
use axum::http::Request;
use criterion::{criterion_group, criterion_main, Criterion};
use http_body_util::BodyExt;
use serde_json::{json, Value};
use tower::ServiceExt;
use whipple_model::presets::preset;

/// The benchmark bicycle as the page posts it.
fn design() -> Value {
    let set = preset("benchmark").unwrap().set;
    let mut design = json!({ "units": "si", "form": "benchmark" });
    for (k, v) in &set.values {
        design[k] = json!(v);
    }
    design
}

/// `n` speeds from 0 to 10 m/s.
fn speeds(n: u32) -> Vec<f64> {
    (0..n).map(|i| 10.0 * f64::from(i) / f64::from(n - 1)).collect()
}

fn endpoints(c: &mut Criterion) {
    let runtime = tokio::runtime::Builder::new_current_thread().build().unwrap();
    let router = whipple_studio::router();
    let d = design();
    let cases = [
        (
            "studio POST /api/analyse, 1000 speeds",
            "/api/analyse",
            json!({ "design": d, "speeds": speeds(1000) }),
        ),
        (
            "studio POST /api/modes, 201 speeds",
            "/api/modes",
            json!({ "design": d, "speeds": speeds(201) }),
        ),
        (
            "studio POST /api/response, 200 frequencies",
            "/api/response",
            json!({ "design": d, "speed": 5.0, "input": "steer-torque", "output": "lean" }),
        ),
    ];
    for (name, path, body) in cases {
        let body = body.to_string();
        c.bench_function(name, |b| {
            b.iter(|| {
                runtime.block_on(async {
                    let request = Request::post(path).body(Body::from(body.clone())).unwrap();
                    let response = router.clone().oneshot(request).await.unwrap();
                    assert!(response.status().is_success());
                    response.into_body().collect().await.unwrap().to_bytes().len()
                })
            })
        });
    }
}

criterion_group!(benches, endpoints);
criterion_main!(benches);
