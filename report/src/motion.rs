//! How the bicycle moves, as `whipple modes`, `whipple response` and
//! `whipple simulate` report it: one bicycle's modes, transfer function
//! and time responses (the `whipple-dynamics` crate) in the parameter
//! set's table units (speeds mph or m/s, angles degrees or radians), and
//! their JSON documents, built here once for the command line and the
//! studio. Errors are [`DynamicsError::Option`] messages that start with
//! the option (`--speed: ...`) the command line names.

use crate::json::{model_description, warnings as warnings_json};
use crate::Source;
use serde_json::{json, Value};
use whipple_dynamics::json as djson;
use whipple_dynamics::modes::{modes, Modes};
use whipple_dynamics::plant::{Plant, COORDINATES};
use whipple_dynamics::response::{weave_frequency, BodePoint, Input, Output, TransferFunction};
use whipple_dynamics::simulate::{runs, Simulation, MAX_SAMPLES};
use whipple_dynamics::spec::{forcing, initial_state};
use whipple_dynamics::DynamicsError;
use whipple_model::hurwitz;
use whipple_model::number::compact;
use whipple_model::plausibility::Warning;
use whipple_model::system::SpeedModel;
use whipple_model::units::Units;

/// A bicycle whose motion is asked for: its source, finite model and units.
pub struct Motion {
    /// Where the parameters come from.
    pub source: Source,
    /// The finite model.
    pub model: SpeedModel,
    /// The parameter set's units.
    pub units: Units,
}

/// An error naming `option`; an option's own message is kept as it is.
fn at_option(option: &str) -> impl Fn(DynamicsError) -> DynamicsError + '_ {
    move |e| match e {
        DynamicsError::Option(m) => DynamicsError::Option(m),
        e => DynamicsError::Option(format!("{option}: {e}")),
    }
}

/// A frequency response: the transfer function, its Bode points and the
/// weave's frequency at its speed (Hz, when the weave oscillates).
pub struct Response {
    /// The transfer function.
    pub transfer: TransferFunction,
    /// The frequency response at the frequencies asked for.
    pub bode: Vec<BodePoint>,
    /// The weave's frequency, Hz.
    pub weave_hz: Option<f64>,
}

/// What `whipple simulate` is asked for, in table units (see [`Motion`]).
pub struct SimulateRequest<'a> {
    /// The speed.
    pub speed: f64,
    /// Simulated time, s.
    pub duration: f64,
    /// Sample instants from 0 to `duration`.
    pub samples: usize,
    /// `lean=..,steer=..,...` (`--initial`).
    pub initial: Option<&'a str>,
    /// `steer-torque=pulse:...` (`--input`).
    pub input: Option<&'a str>,
    /// Each mode by itself (`--modes`).
    pub modes: bool,
}

impl Motion {
    /// The motion of the bicycle of `source`.
    pub fn new(source: Source) -> Motion {
        let model = source.conversion.model;
        let units = source.set.units;
        Motion { source, model, units }
    }

    /// Base speed units per table unit.
    pub fn speed_factor(&self) -> f64 {
        self.units.table_speed_factor()
    }

    /// Reported angle units per radian.
    pub fn angle_units(&self) -> f64 {
        1.0 / self.units.angle_factor()
    }

    /// The reported angle unit.
    pub fn angle_name(&self) -> &'static str {
        match self.units {
            Units::Thesis => "deg",
            Units::Si => "rad",
        }
    }

    /// The plant at table speed `v`, given by `option`.
    pub fn plant(&self, option: &str, v: f64) -> Result<Plant, DynamicsError> {
        if !v.is_finite() {
            return Err(DynamicsError::Option(format!(
                "{option}: {} is not a finite speed",
                compact(v)
            )));
        }
        Plant::at(&self.model, v * self.speed_factor()).map_err(at_option(option))
    }

    /// The named modes at each of `speeds` (table units, given by `option`).
    pub fn modes(&self, option: &str, speeds: &[f64]) -> Result<Vec<Modes>, DynamicsError> {
        for &v in speeds {
            self.plant(option, v)?;
        }
        let base: Vec<f64> = speeds.iter().map(|v| v * self.speed_factor()).collect();
        modes(&self.model, &base).map_err(at_option(option))
    }

    /// The transfer function from `input` to `output` at table speed
    /// `speed` (`--speed`) with its Bode points at `frequencies` (Hz).
    pub fn response(
        &self,
        speed: f64,
        input: Input,
        output: Output,
        frequencies: &[f64],
    ) -> Result<Response, DynamicsError> {
        let plant = self.plant("--speed", speed)?;
        let design = &self.source.conversion.design;
        let transfer = TransferFunction::new(design, &self.model, plant.speed, input, output)
            .map_err(at_option("--speed"))?;
        let bode = transfer.bode(frequencies);
        let weave_hz = weave_frequency(&self.model, plant.speed).map_err(at_option("--speed"))?;
        Ok(Response {
            transfer,
            bode,
            weave_hz,
        })
    }

    /// The runs of `whipple simulate` (each named: `response`, or a mode's name).
    pub fn simulate(&self, r: &SimulateRequest) -> Result<Vec<(String, Simulation)>, DynamicsError> {
        let bad = |option: &str, why: String| DynamicsError::Option(format!("{option}: {why}"));
        if !(r.duration.is_finite() && r.duration > 0.0) {
            let why = format!("{} is not a positive finite time", compact(r.duration));
            return Err(bad("--duration", why));
        }
        if !(2..=MAX_SAMPLES).contains(&r.samples) {
            let why = format!("{} is not from 2 to {MAX_SAMPLES}", r.samples);
            return Err(bad("--samples", why));
        }
        let initial = r
            .initial
            .map(|t| initial_state(t, self.angle_units()))
            .transpose()?;
        let force = r.input.map(|t| forcing(t, r.duration)).transpose()?;
        let plant = self.plant("--speed", r.speed)?;
        let start = initial.unwrap_or_default();
        runs(&self.model, &plant, start, force, r.modes, r.duration, r.samples)
            .map_err(at_option("--duration"))
    }

    /// The design's warnings, with one for stable speeds faster than sound.
    pub fn warnings(&self) -> Vec<Warning> {
        self.source.warnings(&hurwitz::analyse(&self.model).intervals)
    }

    /// The keys every dynamics document starts with.
    fn envelope(&self, warnings: &[Warning]) -> Value {
        json!({
            "name": self.source.name,
            "model": model_description(&self.source),
            "coordinates": COORDINATES,
            "units": {
                "system": self.units.name(),
                "speed": self.units.table_speed(),
                "angle": self.angle_name(),
                "time": "s",
                "torque": match self.units { Units::Thesis => "lbm in^2/s^2", Units::Si => "N m" },
                "eigenvalues": "1/s",
            },
            "notes": self.source.conversion.notes,
            "warnings": warnings_json(&self.source, warnings),
        })
    }

    /// The envelope with `body`'s keys after it.
    fn document(&self, warnings: &[Warning], body: Value) -> Value {
        let mut out = self.envelope(warnings);
        if let (Some(o), Value::Object(b)) = (out.as_object_mut(), body) {
            o.extend(b);
        }
        out
    }

    /// `whipple modes --format json`.
    pub fn modes_json(&self, warnings: &[Warning], all: &[Modes]) -> Value {
        let speeds = djson::modes(all, self.speed_factor());
        self.document(warnings, json!({ "speeds": speeds }))
    }

    /// `whipple response --format json`.
    pub fn response_json(&self, warnings: &[Warning], r: &Response) -> Value {
        let mut body = djson::transfer(&r.transfer, self.speed_factor(), &r.bode);
        body["weave_frequency_hz"] = json!(r.weave_hz);
        self.document(warnings, body)
    }

    /// `whipple simulate --format json`.
    pub fn simulate_json(
        &self,
        warnings: &[Warning],
        r: &SimulateRequest,
        runs: &[(String, Simulation)],
    ) -> Value {
        let runs = djson::runs(runs, self.angle_units());
        let body = json!({ "speed": r.speed, "duration": r.duration, "samples": r.samples, "runs": runs });
        self.document(warnings, body)
    }
}
