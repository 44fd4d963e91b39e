//! The handlers of how the bicycle moves: `POST /api/modes`,
//! `/api/response` and `/api/simulate` answer with the very JSON of
//! `whipple modes`, `response` and `simulate --format json`
//! (`whipple_report::motion`, built once for both), speeds in the design's
//! table units (mph for the thesis's units, m/s for SI) as on the command
//! line. The sizes are bounded more tightly than the command line's, since
//! a page asks for them as the designer types.

use crate::api::design;
use crate::body::Body;
use crate::error::ApiError;
use axum::Json;
use serde::Deserialize;
use serde_json::value::RawValue;
use serde_json::Value;
use whipple_dynamics::spec;
use whipple_report::motion::{Motion, SimulateRequest};
use whipple_report::Source;

/// The most speeds one `POST /api/modes` may ask for.
pub const MAX_MODE_SPEEDS: usize = 2_000;
/// The most frequencies one `POST /api/response` may ask for.
pub const MAX_FREQUENCIES: usize = 10_000;
/// The most sample instants one `POST /api/simulate` may ask for.
pub const MAX_SAMPLES: usize = 10_001;

/// The motion of a request's design, named `name` (default `design`).
fn motion(raw: &RawValue, name: Option<String>) -> Result<Motion, ApiError> {
    let set = design(raw)?;
    let name = name.unwrap_or_else(|| "design".into());
    Ok(Motion::new(Source::from_set(
        name,
        "the studio's design".into(),
        set,
    )?))
}

/// `POST /api/modes`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModesRequest {
    /// The design: a parameter set in the file format's JSON.
    design: Box<RawValue>,
    /// Speeds, table units (`whipple modes --speed`, or a range's speeds).
    speeds: Vec<f64>,
    /// A name for the report (default `design`).
    #[serde(default)]
    name: Option<String>,
}

/// `POST /api/modes`: the named modes at each speed.
pub async fn modes(Body(req): Body<ModesRequest>) -> Result<Json<Value>, ApiError> {
    let n = req.speeds.len();
    if n == 0 || n > MAX_MODE_SPEEDS {
        return Err(ApiError::BadRequest(format!(
            "speeds: {n} speeds; give from 1 to {MAX_MODE_SPEEDS}"
        )));
    }
    let m = motion(&req.design, req.name)?;
    for (k, &v) in req.speeds.iter().enumerate() {
        m.plant(&format!("--speeds[{k}]"), v)?;
    }
    let all = m.modes("--speeds", &req.speeds)?;
    Ok(Json(m.modes_json(&m.warnings(), &all)))
}

/// `POST /api/response`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ResponseRequest {
    design: Box<RawValue>,
    /// The speed, table units.
    speed: f64,
    /// `steer-torque` or `lean-torque`.
    input: String,
    /// `lean`, `steer`, `lean-rate` or `steer-rate`.
    output: String,
    /// `LOW:HIGH:N`, Hz, log spaced (default `0.01:100:200`).
    #[serde(default)]
    frequencies: Option<String>,
    #[serde(default)]
    name: Option<String>,
}

/// `POST /api/response`: the transfer function, its poles and zeros, and
/// the Bode points.
pub async fn response(Body(req): Body<ResponseRequest>) -> Result<Json<Value>, ApiError> {
    let input = spec::input(&req.input)?;
    let output = spec::output(&req.output)?;
    let text = req.frequencies.as_deref().unwrap_or(spec::DEFAULT_FREQUENCIES);
    let frequencies = spec::frequencies(text)?;
    if frequencies.len() > MAX_FREQUENCIES {
        return Err(ApiError::BadRequest(format!(
            "frequencies {text:?}: {} frequencies is too many (at most {MAX_FREQUENCIES})",
            frequencies.len()
        )));
    }
    let m = motion(&req.design, req.name)?;
    let r = m.response(req.speed, input, output, &frequencies)?;
    Ok(Json(m.response_json(&m.warnings(), &r)))
}

/// `POST /api/simulate`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulateBody {
    design: Box<RawValue>,
    /// The speed, table units.
    speed: f64,
    /// Simulated time, s.
    duration: f64,
    /// Sample instants (default 1001).
    #[serde(default)]
    samples: Option<usize>,
    /// `lean=..,steer=..,lean-rate=..,steer-rate=..` (angle units of the design).
    #[serde(default)]
    initial: Option<String>,
    /// `steer-torque=pulse:A:START:END` or `...=step:A:START`.
    #[serde(default)]
    input: Option<String>,
    /// Each mode by itself from its eigenvector (default false).
    #[serde(default)]
    modes: bool,
    #[serde(default)]
    name: Option<String>,
}

/// `POST /api/simulate`: the exact time response, at most
/// [`MAX_SAMPLES`] instants a run.
pub async fn simulate(Body(req): Body<SimulateBody>) -> Result<Json<Value>, ApiError> {
    let samples = req.samples.unwrap_or(1001);
    if !(2..=MAX_SAMPLES).contains(&samples) {
        return Err(ApiError::BadRequest(format!(
            "samples: {samples} is not from 2 to {MAX_SAMPLES}"
        )));
    }
    if req.modes && (req.initial.is_some() || req.input.is_some()) {
        return Err(ApiError::BadRequest(
            "modes: each mode starts from its eigenvector without a torque; drop initial and input".into(),
        ));
    }
    let m = motion(&req.design, req.name)?;
    let request = SimulateRequest {
        speed: req.speed,
        duration: req.duration,
        samples,
        initial: req.initial.as_deref(),
        input: req.input.as_deref(),
        modes: req.modes,
    };
    let runs = m.simulate(&request)?;
    Ok(Json(m.simulate_json(&m.warnings(), &request, &runs)))
}
