//! `whipple.explore` and `whipple.optimize`: stability maps over two
//! parameters and the best design within bounds (whipple-explore).

use crate::bicycle::Bicycle;
use crate::error::Error;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use std::collections::BTreeMap;
use whipple_explore::evaluate::{Metric, Summary};
use whipple_explore::file::parameter_file;
use whipple_explore::map::{Grid, Map, Options};
use whipple_explore::optimize::{optimize as search, Admit, Objective, Speeds, MAX_PARAMETERS};
use whipple_explore::sweep::{distinct, in_form_for, Bounds, Sweep};
use whipple_model::params::ParameterSet;
use whipple_model::units::Units;
use whipple_model::values::Template;
use whipple_report::stability::default_range;

/// The set and template to vary `names` in (the bicycle's form, or the
/// tensor form when only it has them).
fn template(bicycle: &Bicycle, names: &[&str]) -> Result<(ParameterSet, Template), Error> {
    let (set, _) = in_form_for(&bicycle.source.set, names)?;
    let template = set.template()?;
    Ok((set, template))
}

/// `max_speed` (table units; default 50 mph or 20 m/s) in base units.
fn width_limit(max_speed: Option<f64>, units: Units) -> Result<f64, Error> {
    let v = max_speed.unwrap_or(default_range(units).to);
    if !(v.is_finite() && v > 0.0) {
        return Err(Error::Argument(format!(
            "max_speed {v}: not a positive finite speed"
        )));
    }
    Ok(v * units.table_speed_factor())
}

/// `PARAM=FROM:TO:N` of a Python `(name, from, to, n)` tuple, parsed as the
/// CLI parses it.
fn sweep(option: &str, axis: (String, f64, f64, usize), template: &Template) -> Result<Sweep, Error> {
    let (name, from, to, n) = axis;
    Ok(Sweep::parse(
        option,
        &format!("{name}={from:?}:{to:?}:{n}"),
        template,
    )?)
}

fn metric(name: &str) -> Result<Metric, Error> {
    [
        Metric::MinStableSpeed,
        Metric::StableWidth,
        Metric::Weave,
        Metric::Capsize,
    ]
    .into_iter()
    .find(|m| m.name() == name)
    .ok_or_else(|| {
        Error::Argument(format!(
            "metric {name:?}: not one of min-stable-speed, stable-width, weave, capsize"
        ))
    })
}

/// A stability map over two parameters of the bicycle's form (or `k_psi`,
/// `c_psi`, `H_gf`, `H_gr`, `g`): `x` and `y` are `(name, from, to, n)`
/// in the form's units. Returns `(values, x_values, y_values)` with
/// `values[j, i]` the metric (`min-stable-speed`, `stable-width`, `weave`
/// or `capsize`, in the bicycle's speed unit) at `x_values[i]`,
/// `y_values[j]`; NaN where the design has none or cannot be analysed, and
/// where it is implausible (a mass centre below the ground, a trail longer
/// than the wheelbase...) unless `allow_implausible`, as the CLI's summary
/// leaves those out. Stable widths count speeds up to `max_speed` (default
/// 50 mph, 20 m/s).
#[pyfunction]
#[pyo3(signature = (bicycle, x, y, metric = "min-stable-speed", max_speed = None, allow_implausible = false))]
#[allow(clippy::type_complexity)]
pub fn explore<'py>(
    py: Python<'py>,
    bicycle: PyRef<'py, Bicycle>,
    x: (String, f64, f64, usize),
    y: (String, f64, f64, usize),
    metric: &str,
    max_speed: Option<f64>,
    allow_implausible: bool,
) -> PyResult<(
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
)> {
    let metric = self::metric(metric)?;
    let (_, template) = template(&bicycle, &[&x.0, &y.0])?;
    let units = template.units();
    let grid = Grid::new(sweep("x", x, &template)?, sweep("y", y, &template)?).map_err(Error::from)?;
    let limit = width_limit(max_speed, units)?;
    let options = Options {
        width_limit: limit,
        scope: None,
    };
    let map = py.detach(|| Map::compute(&template, grid, options, &|| ()));
    let factor = units.table_speed_factor();
    let value = |k: usize| match &map.cells[k] {
        Ok(s) if allow_implausible || s.implausible.is_empty() => {
            metric.value(s).map_or(f64::NAN, |v| v / factor)
        }
        _ => f64::NAN,
    };
    let (nx, ny) = (grid.x.steps, grid.y.steps);
    let values = Array2::from_shape_fn((ny, nx), |(j, i)| value(j * nx + i));
    let xs: Vec<f64> = (0..nx).map(|i| grid.x.value(i)).collect();
    let ys: Vec<f64> = (0..ny).map(|j| grid.y.value(j)).collect();
    Ok((
        values.into_pyarray(py),
        PyArray1::from_vec(py, xs),
        PyArray1::from_vec(py, ys),
    ))
}

/// The best design found by `whipple.optimize`.
#[pyclass(module = "whipple", frozen, get_all)]
pub struct Optimum {
    /// The varied parameters' values, by name (the form's units).
    values: BTreeMap<String, f64>,
    /// Its lowest stable speed (speed unit of the bicycle), or None.
    lowest_stable_speed: Option<f64>,
    /// The width of its stable speeds up to `max_speed`.
    stable_width: f64,
    /// Its weave speed, or None.
    weave_speed: Option<f64>,
    /// Its capsize speed, or None.
    capsize_speed: Option<f64>,
    /// How many designs the search analysed.
    evaluated: usize,
    /// What is implausible about it, as the CLI words it (empty unless
    /// `allow_implausible`).
    warnings: Vec<String>,
    /// The design as a parameter file (TOML) the CLI and `Bicycle.from_file` read.
    parameter_file: String,
}

#[pymethods]
impl Optimum {
    fn __repr__(&self) -> String {
        format!(
            "Optimum(values={:?}, lowest_stable_speed={:?}, stable_width={}, evaluated={})",
            self.values, self.lowest_stable_speed, self.stable_width, self.evaluated
        )
    }
}

/// The best design within bounds: `vary` maps parameter names to `(low,
/// high)` (the form's units, at most 10); `objective` is
/// `min-stable-speed` (the lowest speed from which it stays stable over at
/// least `min_width`, default 1 mph or m/s) or `max-stable-width` (the widest
/// stable speeds up to `max_speed`). Implausible designs do not count
/// unless `allow_implausible` (the optimum then carries its `warnings`).
/// Raises `ValueError` when no design counts.
#[pyfunction]
#[pyo3(signature = (bicycle, vary, objective = "min-stable-speed", max_speed = None, min_width = None, allow_implausible = false))]
pub fn optimize(
    py: Python<'_>,
    bicycle: PyRef<'_, Bicycle>,
    vary: BTreeMap<String, (f64, f64)>,
    objective: &str,
    max_speed: Option<f64>,
    min_width: Option<f64>,
    allow_implausible: bool,
) -> PyResult<Optimum> {
    if vary.len() > MAX_PARAMETERS || vary.is_empty() {
        return Err(Error::Argument(format!(
            "vary: give 1 to {MAX_PARAMETERS} parameters, not {}",
            vary.len()
        ))
        .into());
    }
    let objective = match objective {
        "min-stable-speed" => Objective::MinStableSpeed,
        "max-stable-width" => Objective::MaxStableWidth,
        _ => {
            return Err(Error::Argument(format!(
                "objective {objective:?}: not one of min-stable-speed, max-stable-width"
            ))
            .into())
        }
    };
    let names: Vec<&str> = vary.keys().map(String::as_str).collect();
    let (set, template) = template(&bicycle, &names)?;
    let units = template.units();
    let bounds: Vec<Bounds> = vary
        .iter()
        .map(|(k, (lo, hi))| Bounds::parse("vary", &format!("{k}={lo:?}:{hi:?}"), &template))
        .collect::<Result<_, _>>()
        .map_err(Error::from)?;
    let fields: Vec<_> = bounds.iter().map(|b| b.field).collect();
    distinct("vary", &fields).map_err(Error::from)?;
    let factor = units.table_speed_factor();
    let given_width = min_width.is_some();
    let min_width = min_width.unwrap_or(1.0);
    if !(min_width.is_finite() && min_width >= 0.0) {
        return Err(
            Error::Argument(format!("min_width {min_width}: not a finite speed of at least 0")).into(),
        );
    }
    if given_width && objective != Objective::MinStableSpeed {
        return Err(Error::Argument(format!(
            "min_width: objective {} does not count bands; min_width goes with min-stable-speed",
            objective.name()
        ))
        .into());
    }
    let admit = Admit::allowing_implausible(allow_implausible);
    let speeds = Speeds {
        width_limit: width_limit(max_speed, units)?,
        min_width: min_width * factor,
        scope: None,
    };
    let found = py.detach(|| search(&template, &bounds, objective, speeds, admit));
    let best = found.map_err(|why| {
        Error::Argument(format!(
            "no design within the bounds counts for {}: {} designs analysed, {} stable at some speed, {} blank, \
             {} implausible (allow_implausible admits them)",
            objective.name(),
            why.evaluated,
            why.stable,
            why.blank,
            why.implausible
        ))
    })?;
    let Summary {
        lowest,
        width,
        weave,
        capsize,
        ..
    } = best.summary;
    let warnings: Vec<String> = best.issues.iter().map(|i| i.warning().to_string()).collect();
    let comments: Vec<String> = std::iter::once(format!(
        "whipple optimize (Python): {}, objective {}",
        bicycle.source.name,
        objective.name()
    ))
    .chain(warnings.iter().map(|w| format!("warning: {w}")))
    .collect();
    Ok(Optimum {
        values: bounds
            .iter()
            .map(|b| (b.field.name().to_owned(), best.values.get(b.field)))
            .collect(),
        lowest_stable_speed: lowest.map(|v| v / factor),
        stable_width: width / factor,
        weave_speed: weave.map(|v| v / factor),
        capsize_speed: capsize.map(|v| v / factor),
        evaluated: best.evaluated,
        warnings,
        parameter_file: parameter_file(&set, &best.values, &fields, &comments),
    })
}
