//! The stability report (`whipple stability`): the closed-form analysis
//! with its eigenvalue cross-check, the criteria at a table of speeds, the
//! warnings, and its JSON.

use crate::json;
use crate::source::Source;
use crate::uncertainty::{file_spread, spread_json, FileSpread};
use serde_json::{json, Value};
use whipple_model::certify::Certified;
use whipple_model::finite;
use whipple_model::hurwitz::{criteria, violated, CRITERIA};
use whipple_model::number::compact;
use whipple_model::plausibility::Warning;
use whipple_model::stability::{analyse_certified, Analysis};
use whipple_model::system::{SpeedModel, SystemError, ROUTH_DEGREES};
use whipple_model::units::Units;

/// The most speeds one report evaluates (table rows, eigenvalue speeds).
pub const MAX_SPEEDS: usize = 100_000;

/// Why a report could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReportError {
    /// An option's value is wrong; the message names the option.
    #[error("{message}")]
    BadOption {
        /// The option (`--from`, `--to`, `--step`, `--speeds`, ...).
        option: &'static str,
        /// The whole message, naming it.
        message: String,
    },
    /// The system overflows at a speed an option asked for (a valid value
    /// this bicycle cannot be computed at: a run-time failure).
    #[error("{message}")]
    Overflow {
        /// The option.
        option: &'static str,
        /// The whole message, naming it.
        message: String,
    },
    /// The eigenvalues could not be computed.
    #[error("{name}: {error}")]
    System {
        /// The bicycle.
        name: String,
        /// Why.
        error: SystemError,
    },
    /// The canonical form has an entry that is not finite.
    #[error("{name}: the canonical form is not finite ({what}, with g = {})", compact(*.g))]
    NotFinite {
        /// The bicycle.
        name: String,
        /// The entry.
        what: String,
        /// The gravitational acceleration.
        g: f64,
    },
    /// The eigenvalues disagree with the closed-form criteria somewhere.
    #[error(
        "{name}: internal cross-check failed: the eigenvalues disagree with the Routh-Hurwitz criteria at {bad} of \
         {samples} speeds (first at {first:.6e} {unit}), so the stable speeds above cannot be trusted"
    )]
    CrossCheck {
        /// The bicycle.
        name: String,
        /// How many samples disagree.
        bad: usize,
        /// How many there are.
        samples: usize,
        /// The first that disagrees, in `unit`.
        first: f64,
        /// The table's speed unit.
        unit: &'static str,
    },
}

fn bad_option(option: &'static str, message: String) -> ReportError {
    ReportError::BadOption { option, message }
}

/// The speed table's range, in table units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// First speed.
    pub from: f64,
    /// Last speed (inclusive, within rounding).
    pub to: f64,
    /// Step.
    pub step: f64,
}

impl Range {
    /// The table's speeds: at most [`MAX_SPEEDS`] of them, each distinct.
    pub fn speeds(&self) -> Result<Vec<f64>, ReportError> {
        let bad = |option: &'static str, value: f64, why: &str| {
            Err(bad_option(option, format!("{option} {}: {why}", compact(value))))
        };
        for (option, value) in [("--from", self.from), ("--to", self.to), ("--step", self.step)] {
            if !value.is_finite() {
                return bad(option, value, "not a finite number");
            }
        }
        if self.from < 0.0 {
            return bad(
                "--from",
                self.from,
                "speeds must not be negative (the analysis is of riding forward)",
            );
        }
        if self.step <= 0.0 {
            return bad("--step", self.step, "the step must be positive");
        }
        if self.to < self.from {
            return bad("--to", self.to, &format!("below --from {}", compact(self.from)));
        }
        // Counted in floating point: as an integer it would overflow.
        let rows = ((self.to - self.from) / self.step + 1e-9).floor() + 1.0;
        if rows > MAX_SPEEDS as f64 {
            return Err(bad_option(
                "--step",
                format!(
                    "--from {} --to {} --step {}: {rows:.3e} rows is too many (at most {MAX_SPEEDS})",
                    compact(self.from),
                    compact(self.to),
                    compact(self.step)
                ),
            ));
        }
        if rows > 1.0 && self.step <= 1e-12 * self.to {
            return bad(
                "--step",
                self.step,
                &format!(
                    "too small for speeds near {}: the rows would not be distinct",
                    compact(self.to)
                ),
            );
        }
        Ok((0..rows as usize)
            .map(|i| self.from + i as f64 * self.step)
            .collect())
    }
}

/// Default table: 0.5 to 50 mph in 0.5 mph steps (the program's 100 rows); SI 0.5 to 20 m/s.
pub fn default_range(units: Units) -> Range {
    match units {
        Units::Thesis => Range {
            from: 0.5,
            to: 50.0,
            step: 0.5,
        },
        Units::Si => Range {
            from: 0.5,
            to: 20.0,
            step: 0.5,
        },
    }
}

/// Every speed (base units) finite to evaluate at, or an error for `option`
/// naming the speed (in `unit`, `factor` base units each) and what overflows.
pub fn check_speeds(
    model: &SpeedModel,
    option: &'static str,
    speeds: &[f64],
    factor: f64,
    unit: &str,
) -> Result<(), ReportError> {
    for &s in speeds {
        if let Some(bad) = finite::at_speed(model, s * factor) {
            let largest = finite::largest_finite_speed(model)
                .map(|v| {
                    format!(
                        "; the largest computable speed for this bicycle is about {:.3e} {unit}",
                        v / factor
                    )
                })
                .unwrap_or_default();
            return Err(ReportError::Overflow {
                option,
                message: format!("{option}: at {} {unit}, {bad} overflows{largest}", compact(s)),
            });
        }
    }
    Ok(())
}

/// One row of the criteria table: table speed, values, violated.
pub type Row = (f64, [f64; 7], [bool; 7]);

/// What `whipple stability` reports.
#[derive(Clone, Debug)]
pub struct Stability<'a> {
    /// The bicycle.
    pub source: &'a Source,
    /// The closed-form analysis (certified) and its eigenvalue cross-check.
    pub analysis: Analysis,
    /// How the analysis was certified (its `hurwitz` is `analysis.hurwitz`).
    pub certified: Certified,
    /// The criteria at the table's speeds.
    pub rows: Vec<Row>,
    /// Base speed units per table speed unit.
    pub factor: f64,
    /// The parameters' warnings and the stable speeds'.
    pub warnings: Vec<Warning>,
    /// The file's standard deviations propagated to the speeds (linear).
    pub uncertainty: FileSpread,
}

impl<'a> Stability<'a> {
    /// The report over `range` (default [`default_range`]), table units.
    pub fn compute(source: &'a Source, range: Option<Range>) -> Result<Stability<'a>, ReportError> {
        let units = source.set.units;
        let model = source.conversion.model;
        let factor = units.table_speed_factor();
        let speeds = range.unwrap_or_else(|| default_range(units)).speeds()?;
        let option = if speeds.len() > 1 { "--to" } else { "--from" };
        check_speeds(&model, option, &speeds, factor, units.table_speed())?;
        let certified = source.certified();
        let analysis =
            analyse_certified(&model, certified.hurwitz.clone()).map_err(|error| ReportError::System {
                name: source.name.clone(),
                error,
            })?;
        let rows = speeds
            .iter()
            .map(|&s| {
                let v = criteria(&model, s * factor);
                (s, v, violated(&v))
            })
            .collect();
        Ok(Stability {
            source,
            warnings: source.warnings(&analysis.hurwitz.intervals),
            analysis,
            certified,
            rows,
            factor,
            uncertainty: file_spread(source),
        })
    }

    /// An error when the eigenvalues disagree with the criteria anywhere.
    pub fn cross_check(&self) -> Result<(), ReportError> {
        let check = &self.analysis.cross_check;
        let mut bad = check.iter().filter(|c| !c.agrees).map(|c| c.speed / self.factor);
        match bad.next() {
            None => Ok(()),
            Some(first) => Err(ReportError::CrossCheck {
                name: self.source.name.clone(),
                bad: 1 + bad.count(),
                samples: check.len(),
                first,
                unit: self.source.set.units.table_speed(),
            }),
        }
    }

    /// The report as JSON (`docs/schema/stability.json`).
    pub fn json(&self) -> Value {
        let (source, h, factor) = (self.source, &self.analysis.hurwitz, self.factor);
        let units = source.set.units;
        let model = &source.conversion.model;
        let table: Vec<Value> = self
            .rows
            .iter()
            .map(|(s, v, bad)| {
                let names: Vec<&str> = CRITERIA.iter().zip(bad).filter(|x| *x.1).map(|x| *x.0).collect();
                json!({ "speed": s, "violated": names, "criteria": v.to_vec(), "routh7": v[6] })
            })
            .collect();
        let shift = json::routh7_shift(model);
        let mut v = json!({
            "name": source.name,
            "source": source.description,
            "model": json::model_description(source),
            "units": {
                "system": units.name(),
                "parameters": units.describe(),
                "polynomial_speed": units.base_speed(),
                "table_speed": units.table_speed(),
                "speeds": units.table_speed(),
            },
            "notes": source.notes(self.uncertainty.is_some()).collect::<Vec<_>>(),
            "warnings": json::warnings(source, &self.warnings),
            "velocity_coefficients": json::velocity_coefficients(model),
            "routh6": json::keyed(&model.hurwitz()[0], "v", 0, ROUTH_DEGREES[0] + 1),
            "routh7": json::keyed(&model.hurwitz()[1], "r", shift, ROUTH_DEGREES[1] + 1),
            "routh7_divided_by": format!("V^{shift}"),
            "identically_zero": h.identically_zero.as_slice(),
            "never_asymptotically_stable": h.zero_eigenvalues > 0,
            "stable_intervals": json::intervals(&h.intervals, factor),
            "crossings": json::crossings(&h.crossings, factor),
            "weave_speed": h.weave_speed().map(|v| v / factor),
            "capsize_speed": h.capsize_speed().map(|v| v / factor),
            "uncertainty": spread_json(&self.uncertainty, factor),
            "eigenvalue_check": {
                "agrees": self.analysis.eigenvalues_agree(),
                "samples": self.analysis.cross_check.iter().map(|c| json!({ "speed": c.speed / factor, "stable": c.stable, "agrees": c.agrees })).collect::<Vec<_>>(),
            },
            "table": table,
        });
        for (key, value) in json::certification(&self.certified, factor) {
            v[key] = value;
        }
        v
    }
}
