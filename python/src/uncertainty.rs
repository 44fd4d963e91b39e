//! `whipple.Uncertainty` and `whipple.Estimate`: the propagated uncertainty
//! of a bicycle's weave, capsize and stable-interval speeds
//! (`Bicycle.uncertainty`), as `whipple uncertainty` reports it.

use crate::bicycle::Bicycle;
use crate::error::Error;
use pyo3::prelude::*;
use std::collections::BTreeMap;
use whipple_report::json::pretty;
use whipple_report::uncertainty::{self, find, Method, Request};
use whipple_uncertainty::propagate::{Estimate as Spread, Propagation};
use whipple_uncertainty::sigma::Uncertainties;
use whipple_uncertainty::speeds::Speed;

/// One speed with its spread, in the bicycle's table speed unit.
#[pyclass(module = "whipple", frozen, get_all)]
#[derive(Clone)]
pub struct Estimate {
    /// The nominal design's value.
    value: f64,
    /// The standard deviation, or None where the speed has no derivative
    /// (or no sample has it); `reason` says why.
    std: Option<f64>,
    /// The 5 % point, or None.
    p05: Option<f64>,
    /// The 95 % point, or None.
    p95: Option<f64>,
    /// Why there is no spread, or None.
    reason: Option<String>,
}

impl Estimate {
    fn of(e: &Spread, factor: f64) -> Estimate {
        let s = e.spread.as_ref().ok();
        Estimate {
            value: e.value / factor,
            std: s.map(|s| s.std / factor),
            p05: s.map(|s| s.p05 / factor),
            p95: s.map(|s| s.p95 / factor),
            reason: e.spread.as_ref().err().cloned(),
        }
    }
}

#[pymethods]
impl Estimate {
    fn __repr__(&self) -> String {
        let opt = |v: Option<f64>| v.map_or("None".into(), |v| v.to_string());
        format!(
            "Estimate(value={}, std={}, p05={}, p95={})",
            self.value,
            opt(self.std),
            opt(self.p05),
            opt(self.p95)
        )
    }
}

/// The uncertainty of a bicycle's speeds (`Bicycle.uncertainty`); speeds
/// in `speed_unit`, `to_dict()` the JSON of `whipple uncertainty`.
#[pyclass(module = "whipple", frozen)]
pub struct Uncertainty {
    bicycle: Py<Bicycle>,
    u: Uncertainties,
    p: Propagation,
    at_speed: Option<f64>,
    factor: f64,
}

impl Uncertainty {
    fn estimate(&self, speed: Speed) -> Option<Estimate> {
        find(&self.p, speed).map(|e| Estimate::of(e, self.factor))
    }
}

#[pymethods]
impl Uncertainty {
    /// `"linear"` or `"monte-carlo"`.
    #[getter]
    fn method(&self) -> &'static str {
        uncertainty::method(&self.p)
    }

    /// The unit of every speed here (`"mph"` or `"m/s"`).
    #[getter]
    fn speed_unit(&self) -> &'static str {
        self.bicycle.get().source.set.units.table_speed()
    }

    /// The weave speed with its spread, or None without a weave speed.
    #[getter]
    fn weave_speed(&self) -> Option<Estimate> {
        self.estimate(Speed::Weave)
    }

    /// The capsize speed with its spread, or None without a capsize speed.
    #[getter]
    fn capsize_speed(&self) -> Option<Estimate> {
        self.estimate(Speed::Capsize)
    }

    /// Each stable interval's ends, `(low, high)`; `high` None when unbounded.
    #[getter]
    fn stable_intervals(&self) -> Vec<(Option<Estimate>, Option<Estimate>)> {
        (0..self.p.hurwitz.intervals.len())
            .map(|i| (self.estimate(Speed::Low(i)), self.estimate(Speed::High(i))))
            .collect()
    }

    /// For each speed (`weave_speed`, `capsize_speed`,
    /// `stable_intervals[0].low`, ...), every uncertain parameter's share of
    /// its linear variance,
    /// largest first, as `(parameter, share)` pairs: a dict by speed.
    #[getter]
    fn contributions(&self) -> BTreeMap<String, Vec<(&'static str, f64)>> {
        self.p
            .estimates
            .iter()
            .map(|e| (e.speed.name(), e.contributions.clone()))
            .collect()
    }

    /// The probability of being stable at `at_speed`, or None without it.
    #[getter]
    fn probability_stable(&self) -> Option<f64> {
        self.p.probability_stable
    }

    /// Monte Carlo's fraction of samples whose crossing structure differs
    /// from the nominal design's (None for the linear method).
    #[getter]
    fn structure_changed(&self) -> Option<f64> {
        self.p.sampling.map(|s| s.structure_changed)
    }

    /// The JSON of `whipple uncertainty --format json` with the same
    /// options, as a dict: the same Rust code builds both.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let source = &self.bicycle.get().source;
        let text = pretty(&uncertainty::json(source, &self.u, &self.p, self.at_speed));
        PyModule::import(py, "json")?.call_method1("loads", (text,))
    }

    /// The text of `whipple uncertainty` (speeds first, `4.292 ± 0.031 m/s`).
    fn __str__(&self) -> String {
        uncertainty::text(&self.p, self.bicycle.get().source.set.units)
    }

    fn __repr__(&self) -> String {
        let opt = |e: Option<Estimate>| e.map_or("None".into(), |e| e.__repr__());
        format!(
            "Uncertainty(method={:?}, weave_speed={}, capsize_speed={}, speed_unit={:?})",
            self.method(),
            opt(self.weave_speed()),
            opt(self.capsize_speed()),
            self.speed_unit()
        )
    }
}

/// The correlation file's text from `(names, matrix)` (rows of numbers);
/// the parsing and every check are the file's.
fn correlation_text(names: &[String], matrix: &[Vec<f64>]) -> String {
    let mut text = names.join(", ") + "\n";
    for row in matrix {
        let cells: Vec<String> = row.iter().map(f64::to_string).collect();
        text += &(cells.join(", ") + "\n");
    }
    text
}

/// `Bicycle.uncertainty`'s work: the bicycle's own standard deviations
/// (its file's, its `uncertainties` values'), then `sigma`'s, propagated by `method` (`linear`, `monte-carlo`).
#[allow(clippy::too_many_arguments)]
pub fn uncertainty(
    bicycle: &Bound<'_, Bicycle>,
    method: &str,
    samples: usize,
    seed: u64,
    sigma: Vec<(String, f64)>,
    correlations: Option<(Vec<String>, Vec<Vec<f64>>)>,
    at_speed: Option<f64>,
) -> PyResult<Uncertainty> {
    let method = match method {
        "linear" => Method::Linear,
        "monte-carlo" => Method::MonteCarlo { samples, seed },
        other => {
            return Err(Error::Argument(format!(
                "method: {other:?} is not one of \"linear\", \"monte-carlo\""
            ))
            .into())
        }
    };
    let text = correlations.map(|(names, matrix)| correlation_text(&names, &matrix));
    let request = Request {
        method,
        sigma: &sigma,
        correlations: text.as_deref(),
        at_speed,
    };
    let b = bicycle.get();
    let (u, p) = bicycle
        .py()
        .detach(|| uncertainty::propagate(&b.source, &request))
        .map_err(Error::from)?;
    Ok(Uncertainty {
        bicycle: bicycle.clone().unbind(),
        u,
        p,
        at_speed,
        factor: b.source.set.units.table_speed_factor(),
    })
}
