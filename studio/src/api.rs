//! The handlers of the JSON API (`docs/studio.md`): each parses its body,
//! calls the crates below and formats their answer.

use crate::body::Body;
use crate::catalogue::{catalogue, set_json};
use crate::error::ApiError;
use axum::Json;
use serde::Deserialize;
use serde_json::value::RawValue;
use serde_json::{json, Value};
use whipple_explore::evaluate::Metric;
use whipple_explore::map::{Grid, Map, Options};
use whipple_explore::sweep::{in_form_for, name_of, Sweep};
use whipple_model::params::ParameterSet;
use whipple_report::canonical::CanonicalReport;
use whipple_report::eigen::check_requested;
use whipple_report::{json as report_json, side_view, Source};

/// The most designs one map may have.
pub const MAX_MAP_CELLS: usize = 250_000;

/// `POST /api/analyse`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalyseRequest {
    /// The design: a parameter set in the file format's JSON.
    design: Box<RawValue>,
    /// Speeds in m/s (default 0, 1, ..., 10).
    #[serde(default)]
    speeds: Option<Vec<f64>>,
    /// A name for the report (default `design`).
    #[serde(default)]
    name: Option<String>,
}

/// The design of a request, read as a parameter file named `design`.
pub(crate) fn design(raw: &RawValue) -> Result<ParameterSet, ApiError> {
    Ok(ParameterSet::from_json(raw.get(), "design")?)
}

/// `POST /api/analyse`: `whipple canonical --format json` of the design at
/// the speeds, with the Routh-Hurwitz criteria there and the side view.
pub async fn analyse(Body(req): Body<AnalyseRequest>) -> Result<Json<Value>, ApiError> {
    let set = design(&req.design)?;
    let speeds = req.speeds.unwrap_or_else(|| (0..=10).map(f64::from).collect());
    check_requested(&speeds)?;
    let name = req.name.unwrap_or_else(|| "design".into());
    let form = set.form;
    let source = Source::from_set(name, "the studio's design".into(), set)?;
    let report = CanonicalReport::new(&source, &speeds)?;
    let mut v = report.json_value();
    v["criteria"] = report_json::criteria(&source.conversion.model, &speeds, report.to_base);
    v["side_view"] = side_view::json(&source.conversion.design.hand, form);
    Ok(Json(v))
}

/// `POST /api/map`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapRequest {
    design: Box<RawValue>,
    /// `PARAM=FROM:TO:N` across.
    x: String,
    /// `PARAM=FROM:TO:N` up.
    y: String,
    /// `min-stable-speed` (default), `stable-width`, `weave` or `capsize`.
    #[serde(default)]
    metric: Option<String>,
    /// Stable widths count speeds up to this (table units; default 50 mph, 20 m/s).
    #[serde(default)]
    max_speed: Option<f64>,
}

fn metric(name: Option<&str>) -> Result<Metric, ApiError> {
    let name = name.unwrap_or("min-stable-speed");
    Metric::ALL.into_iter().find(|m| m.name() == name).ok_or_else(|| {
        let names: Vec<&str> = Metric::ALL.iter().map(|m| m.name()).collect();
        ApiError::BadRequest(format!("metric {name:?}: expected one of {}", names.join(", ")))
    })
}

/// `POST /api/map`: a stability map over two parameters, computed on a
/// blocking thread (rows in parallel) so the server stays responsive.
pub async fn map(Body(req): Body<MapRequest>) -> Result<Json<Value>, ApiError> {
    let set = design(&req.design)?;
    let metric = metric(req.metric.as_deref())?;
    let source = Source::from_set("design".into(), "the studio's design".into(), set.clone())?;
    let warnings = report_json::warnings(&source, &source.conversion.warnings);
    let (set, note) = in_form_for(&set, &[name_of(&req.x), name_of(&req.y)])?;
    let template = set.template()?;
    let units = template.units();
    let factor = units.table_speed_factor();
    let limit = match req.max_speed {
        None => {
            if units == whipple_model::units::Units::Thesis {
                50.0
            } else {
                20.0
            }
        }
        Some(v) if v.is_finite() && v > 0.0 => v,
        Some(v) => {
            return Err(ApiError::BadRequest(format!(
                "max_speed {v}: not a positive finite speed"
            )))
        }
    };
    let grid = Grid::new(
        Sweep::parse("x", &req.x, &template)?,
        Sweep::parse("y", &req.y, &template)?,
    )?;
    if grid.cells() > MAX_MAP_CELLS {
        return Err(ApiError::BadRequest(format!(
            "x, y: {} designs is too large a map (at most {MAX_MAP_CELLS})",
            grid.cells()
        )));
    }
    let options = Options {
        width_limit: limit * factor,
        scope: None,
    };
    let map = tokio::task::spawn_blocking(move || Map::compute(&template, grid, options, &|| {}))
        .await
        .map_err(|e| ApiError::Internal(e.to_string()))?;
    let values: Vec<Option<f64>> = map
        .cells
        .iter()
        .map(|c| c.as_ref().ok().and_then(|s| metric.value(s)).map(|v| v / factor))
        .collect();
    // What is implausible about each design, by kind (empty for a plausible or blank one).
    let implausible: Vec<Vec<&str>> = map
        .cells
        .iter()
        .map(|c| {
            c.as_ref()
                .map_or(Vec::new(), |s| s.implausible.iter().map(|k| k.name()).collect())
        })
        .collect();
    let axis = |s: &Sweep| json!({ "parameter": s.field.name(), "values": (0..s.steps).map(|i| s.value(i)).collect::<Vec<_>>() });
    let tally = map.tally();
    Ok(Json(json!({
        "metric": metric.name(),
        "describe": metric.describe(),
        "unit": units.table_speed(),
        "note": note,
        "warnings": warnings,
        "design": set_json(&set),
        "x": axis(&grid.x),
        "y": axis(&grid.y),
        "values": values,
        "implausible": implausible,
        "tally": { "stable": tally.stable, "never_stable": tally.never_stable, "blank": map.cells.len() - tally.stable - tally.never_stable, "implausible": tally.implausible },
    })))
}

/// `POST /api/parse`: an uploaded parameter file's text.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParseRequest {
    /// The file's name (its extension picks the format, as on the command line).
    name: String,
    /// Its text.
    text: String,
}

/// `POST /api/parse`: a parameter file (TOML, JSON or BicycleParameters
/// text) as the design JSON the other endpoints take, validated.
pub async fn parse(Body(req): Body<ParseRequest>) -> Result<Json<Value>, ApiError> {
    let format = whipple_model::files::FileFormat::detect(std::path::Path::new(&req.name), &req.text);
    let set = ParameterSet::parse(&req.text, format, &req.name)?;
    let conversion = set.convert()?;
    Ok(Json(
        json!({ "design": set_json(&set), "notes": conversion.notes }),
    ))
}

/// `GET /api/catalogue`: the presets and the BicycleParameters bicycles.
pub async fn designs() -> Json<Value> {
    Json(catalogue())
}
