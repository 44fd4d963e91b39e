//! `whipple.Bicycle`: a validated bicycle, its canonical form, its
//! eigenvalues against speed and its stability.

use crate::error::Error;
use crate::stability::Stability;
use numpy::ndarray::Array2;
use numpy::{Complex64, IntoPyArray, PyArray2, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat};
use std::collections::BTreeMap;
use std::path::PathBuf;
use whipple_model::design::Augmentation;
use whipple_model::params::{Form, ParameterSet};
use whipple_model::units::Units;
use whipple_report::eigen::{self, check_requested};
use whipple_report::stability::{check_speeds, default_range, Range};
use whipple_report::Source;

/// A bicycle: its parameters validated and converted once, with the
/// standard deviations they were given with (from `uncertainties` values).
#[pyclass(module = "whipple", frozen)]
pub struct Bicycle {
    /// Where it came from, converted.
    pub(crate) source: Source,
    /// Standard deviations by parameter name (empty unless given).
    std: BTreeMap<String, f64>,
}

impl Bicycle {
    fn new(source: Source) -> Bicycle {
        Bicycle {
            source,
            std: BTreeMap::new(),
        }
    }

    fn unit_system(&self) -> Units {
        self.source.set.units
    }

    /// The speeds (m/s) of a scalar or a 1-D array, checked.
    fn speeds(speeds: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
        if let Ok(v) = speeds.extract::<f64>() {
            check_requested(&[v]).map_err(Error::from)?;
            return Ok(vec![v]);
        }
        let array = match speeds.extract::<PyReadonlyArray1<'_, f64>>() {
            Ok(a) => a,
            Err(_) => {
                let numpy = PyModule::import(speeds.py(), "numpy")?;
                let converted = numpy.call_method1("asarray", (speeds, "float64"))?;
                if converted.getattr("ndim")?.extract::<usize>()? != 1 {
                    return Err(
                        Error::Argument("speeds: expected a number or a 1-D array of speeds".into()).into(),
                    );
                }
                converted.extract::<PyReadonlyArray1<'_, f64>>()?
            }
        };
        let speeds = array.as_array().to_vec();
        check_requested(&speeds).map_err(Error::from)?;
        Ok(speeds)
    }
}

#[pymethods]
impl Bicycle {
    /// A built-in parameter set by name (`whipple.PRESETS`): the eight
    /// bicycles of the thesis's Appendix C (thesis units: lbm, in, s,
    /// degrees) and the 2007 benchmark bicycle (SI).
    #[staticmethod]
    fn from_preset(name: &str) -> PyResult<Bicycle> {
        Ok(Bicycle::new(Source::preset(name).map_err(Error::from)?))
    }

    /// A parameter file: TOML or JSON (keys `units`, `form` and the
    /// parameters) or a BicycleParameters `.txt` file (SI, benchmark form).
    /// Raises `FileNotFoundError`/`OSError` if it cannot be read and
    /// `ValueError` naming the field, line and column if it is wrong.
    #[staticmethod]
    fn from_file(path: PathBuf) -> PyResult<Bicycle> {
        Ok(Bicycle::new(Source::file(&path).map_err(Error::from)?))
    }

    /// The benchmark parameters of Meijaard et al. (2007), SI (kg, m, s,
    /// rad; `g` optional, 9.81 m/s^2), as a dict of the 25 (or 27, with
    /// `g`, `IRzz`, `IFzz`) names to floats or `uncertainties` ufloats, whose
    /// nominal values are used and standard deviations kept (`std`).
    /// `ignore_unsupported` drops parameters of bodies the model does not
    /// have (as the files' `ignore_unsupported = true`) instead of failing.
    #[staticmethod]
    #[pyo3(signature = (parameters, name = "benchmark parameters".to_owned(), ignore_unsupported = false))]
    fn from_benchmark(
        parameters: &Bound<'_, PyDict>,
        name: String,
        ignore_unsupported: bool,
    ) -> PyResult<Bicycle> {
        let mut values = Vec::new();
        let mut std = BTreeMap::new();
        for (key, value) in parameters.iter() {
            let key: String = key.extract().map_err(|_| {
                Error::Argument("parameters: every key must be a parameter name (a str)".into())
            })?;
            let (nominal, sigma) = nominal_and_std(&key, &value)?;
            if let Some(s) = sigma {
                std.insert(key.clone(), s);
            }
            values.push((key, nominal));
        }
        let pairs: Vec<(&str, f64)> = values.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        let mut set = ParameterSet::new(Units::Si, Form::Benchmark, &pairs);
        set.ignore_unsupported = ignore_unsupported;
        // The reports propagate them, as they do a file's `+/-`.
        set.sigma = std.clone();
        let description = format!("{name} (benchmark form, SI)");
        let source = Source::from_set(name, description, set).map_err(Error::from)?;
        Ok(Bicycle { source, std })
    }

    /// A `bicycleparameters.Bicycle`, read through its benchmark parameters
    /// (`bicycle.parameters['Benchmark']`, ufloats whose standard
    /// deviations are kept); `ignore_unsupported` as for `from_benchmark`.
    #[staticmethod]
    #[pyo3(signature = (bicycle, ignore_unsupported = false))]
    fn from_bicycleparameters(bicycle: &Bound<'_, PyAny>, ignore_unsupported: bool) -> PyResult<Bicycle> {
        let parameters = bicycle.getattr("parameters")?.get_item("Benchmark")?;
        let parameters = parameters.cast_into::<PyDict>().map_err(PyErr::from)?;
        let name = match bicycle.getattr("bicycleName") {
            Ok(n) => n.extract::<String>()?,
            Err(_) => "bicycleparameters bicycle".into(),
        };
        Bicycle::from_benchmark(&parameters, name, ignore_unsupported)
    }

    /// The same bicycle with a steer spring `k_psi` (steer torque per
    /// radian), a steer damper `c_psi` (per rad/s), front and rear
    /// gyrostats' angular momenta `H_gf`, `H_gr`, and lean feedback to the
    /// steer torque `k_chi` (per radian of lean) and `c_chi` (per rad/s),
    /// in the bicycle's units and Hand's signs (positive gains steer into
    /// the lean); the additions not given keep their values.
    #[pyo3(signature = (*, k_psi = None, c_psi = None, H_gf = None, H_gr = None, k_chi = None, c_chi = None))]
    #[allow(non_snake_case)]
    fn with_additions(
        &self,
        k_psi: Option<f64>,
        c_psi: Option<f64>,
        H_gf: Option<f64>,
        H_gr: Option<f64>,
        k_chi: Option<f64>,
        c_chi: Option<f64>,
    ) -> PyResult<Bicycle> {
        let mut set = self.source.set.clone();
        for (name, value) in Augmentation::NAMES
            .iter()
            .zip([k_psi, c_psi, H_gf, H_gr, k_chi, c_chi])
        {
            if let Some(v) = value {
                set.values.insert(name.to_string(), v);
            }
        }
        let s = &self.source;
        let source = Source::from_set(s.name.clone(), s.description.clone(), set).map_err(Error::from)?;
        Ok(Bicycle {
            source,
            std: self.std.clone(),
        })
    }

    /// The bicycle's name.
    #[getter]
    fn name(&self) -> &str {
        &self.source.name
    }

    /// Where its parameters came from.
    #[getter]
    fn description(&self) -> &str {
        &self.source.description
    }

    /// `"thesis"` (lbm, in, s, degrees; speeds in mph) or `"si"` (kg, m, s,
    /// rad; speeds in m/s): the units of the parameters and of `stability`.
    #[getter]
    fn units(&self) -> &'static str {
        self.unit_system().name()
    }

    /// The unit of the speeds `stability` reports: `"mph"` or `"m/s"`.
    #[getter]
    fn speed_unit(&self) -> &'static str {
        self.unit_system().table_speed()
    }

    /// `"basic"`, or the additions with their values.
    #[getter]
    fn model(&self) -> String {
        whipple_report::json::model_description(&self.source)
    }

    /// The parameters as given, by name (in the bicycle's units).
    #[getter]
    fn parameters(&self) -> BTreeMap<String, f64> {
        self.source.set.values.clone()
    }

    /// The standard deviations the parameters were given with, by name
    /// (empty when none were).
    #[getter]
    fn std(&self) -> BTreeMap<String, f64> {
        self.std.clone()
    }

    /// Remarks made while reading and converting (ignored uncertainties,
    /// replaced values).
    #[getter]
    fn notes(&self) -> Vec<String> {
        self.source.conversion.notes.clone()
    }

    /// Warnings about implausible inputs, as the CLI prints them.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.source
            .conversion
            .warnings
            .iter()
            .map(ToString::to_string)
            .collect()
    }

    /// The canonical form of Meijaard et al. in roll and steer (right
    /// positive), SI: `M q'' + (C0 + v C1) q' + (g K0 + v K1 + v^2 K2) q = f`
    /// with v in m/s; a dict of 2x2 arrays `M`, `C0`, `C1`, `K0`, `K1`, `K2`
    /// (`C0` and `K1` are zero for the basic bicycle) and the float `g`.
    fn canonical<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let c = eigen::canonical(&self.source).map_err(Error::from)?;
        let out = PyDict::new(py);
        for (name, m) in [
            ("M", c.m),
            ("C0", c.c0),
            ("C1", c.c1),
            ("K0", c.k0),
            ("K1", c.k1),
            ("K2", c.k2),
        ] {
            let a = Array2::from_shape_fn((2, 2), |(i, j)| m[i][j]);
            out.set_item(name, a.into_pyarray(py))?;
        }
        out.set_item("g", self.source.conversion.design.hand.g)?;
        Ok(out)
    }

    /// The 4x4 state matrix at `speed` (m/s) of the state (lean chi_r,
    /// steer psi, their rates) in Hand's signs and the bicycle's units
    /// (1/s, 1/s^2); its eigenvalues are those of `eigenvalues`.
    fn state_matrix<'py>(&self, py: Python<'py>, speed: f64) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let model = &self.source.conversion.model;
        check_requested(&[speed]).map_err(Error::from)?;
        let factor = self.unit_system().per_metre_per_second();
        check_speeds(model, "--speeds", &[speed], factor, "m/s").map_err(Error::from)?;
        let s = model.state_matrix(speed * factor).map_err(|error| {
            Error::Report(whipple_report::ReportError::System {
                name: self.source.name.clone(),
                error,
            })
        })?;
        Ok(Array2::from_shape_fn((4, 4), |(i, j)| s[(i, j)]).into_pyarray(py))
    }

    /// The eigenvalues (1/s) at each speed (m/s; a number or a 1-D array),
    /// as a complex array of shape (n, 4).
    fn eigenvalues<'py>(
        &self,
        py: Python<'py>,
        speeds: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<Complex64>>> {
        let speeds = Bicycle::speeds(speeds)?;
        let factor = self.unit_system().per_metre_per_second();
        let model = &self.source.conversion.model;
        let series = py.detach(|| {
            check_speeds(model, "--speeds", &speeds, factor, "m/s")?;
            eigen::series(&self.source, "--speeds", &speeds, factor, "m/s")
        });
        let series = series.map_err(Error::from)?;
        let flat: Vec<Complex64> = series
            .iter()
            .flat_map(|(_, z)| z.iter().map(|z| Complex64::new(z.re, z.im)))
            .collect();
        let array = Array2::from_shape_vec((series.len(), 4), flat).expect("four eigenvalues per speed");
        Ok(array.into_pyarray(py))
    }

    /// The exact stability analysis: stable speed intervals, crossings of
    /// the imaginary axis, weave and capsize speeds, in the bicycle's table
    /// speed unit (`speed_unit`: mph for the thesis's units, m/s for SI).
    /// `low`, `high` and `step` are the criteria table's speeds of
    /// `to_dict()` (as the CLI's `--from`, `--to`, `--step`; default 0.5 to
    /// 50 mph or 20 m/s in steps of 0.5); the analysis covers every speed.
    #[pyo3(signature = (low = None, high = None, step = None))]
    fn stability(
        slf: &Bound<'_, Self>,
        low: Option<f64>,
        high: Option<f64>,
        step: Option<f64>,
    ) -> PyResult<Stability> {
        let this = slf.get();
        let units = this.unit_system();
        let range = (low.is_some() || high.is_some() || step.is_some()).then(|| {
            let d = default_range(units);
            Range {
                from: low.unwrap_or(d.from),
                to: high.unwrap_or(d.to),
                step: step.unwrap_or(d.step),
            }
        });
        // The table is checked here, its overflow by to_dict(), which uses it.
        if let Some(r) = range {
            r.speeds().map_err(Error::from)?;
        }
        let factor = units.table_speed_factor();
        Ok(Stability::new(
            slf.clone().unbind(),
            this.source.certified().hurwitz,
            range,
            factor,
            units.table_speed(),
        ))
    }

    /// The stable intervals and crossings in m/s, for plots against speed
    /// in m/s (`plot_eigenvalues`).
    fn _stability_si(slf: &Bound<'_, Self>) -> Stability {
        let this = slf.get();
        let factor = this.unit_system().per_metre_per_second();
        Stability::new(
            slf.clone().unbind(),
            this.source.certified().hurwitz,
            None,
            factor,
            "m/s",
        )
    }

    /// The modes at each speed (the bicycle's `speed_unit`, as the CLI's
    /// `modes --speed`): per speed, `{"speed", "modes": [...]}` with each
    /// mode's name (weave, capsize, castor, followed through speed),
    /// eigenvalue (1/s), frequency (Hz), damping ratio, times to half or
    /// double (s) and eigenvector (lean phi, steer delta, their rates): the
    /// `speeds` of `whipple modes --format json`.
    fn modes<'py>(&self, py: Python<'py>, speeds: Vec<f64>) -> PyResult<Bound<'py, PyAny>> {
        crate::dynamics::modes(self, py, speeds)
    }

    /// The transfer function at `speed` (`speed_unit`) from `input`
    /// (`steer-torque`, `lean-torque`) to `output` (`lean`, `steer`,
    /// `lean-rate`, `steer-rate`): numerator and denominator in s, poles,
    /// zeros, dc gain, and Bode points at `n` log-spaced frequencies from
    /// `low` to `high` Hz, as `whipple response --format json` has them.
    #[pyo3(signature = (speed, input = "steer-torque", output = "steer", low = 0.01, high = 100.0, n = 200))]
    #[allow(clippy::too_many_arguments)]
    fn response<'py>(
        &self,
        py: Python<'py>,
        speed: f64,
        input: &str,
        output: &str,
        low: f64,
        high: f64,
        n: usize,
    ) -> PyResult<Bound<'py, PyAny>> {
        crate::dynamics::response(self, py, speed, input, output, low, high, n)
    }

    /// The exact time response at `speed` (`speed_unit`) for `duration`
    /// seconds sampled at `samples` instants, from `initial`
    /// (`"lean=..,steer=..,lean-rate=..,steer-rate=.."` in the bicycle's
    /// angle units) under `input` (`"steer-torque=pulse:A:START:END"` or
    /// `"steer-torque=step:A:START"`, torque in the parameter set's units),
    /// or each mode alone (`modes=True`): the runs of `whipple simulate
    /// --format json`.
    #[pyo3(signature = (speed, duration, samples = 1001, initial = None, input = None, modes = false))]
    #[allow(clippy::too_many_arguments)]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        speed: f64,
        duration: f64,
        samples: usize,
        initial: Option<&str>,
        input: Option<&str>,
        modes: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        crate::dynamics::simulate(self, py, speed, duration, samples, initial, input, modes)
    }

    /// The uncertainty of the weave and capsize speeds and of the stable
    /// intervals' ends (in `speed_unit`): the bicycle's standard deviations
    /// (a file's `+/-` or `[sigma]`, `uncertainties` values) and `sigma`'s
    /// (a dict by parameter name, in its units; these win), independent
    /// unless `correlations = (names, matrix)` correlates them; propagated
    /// `"linear"`ly through the exact sensitivities or by `"monte-carlo"`
    /// (`samples` samples from `seed`, each analysed exactly), with the
    /// probability of being stable at `at_speed` when given. `to_dict()` is
    /// `whipple uncertainty --format json`. Bad input raises ValueError
    /// naming it, as the CLI exits 2.
    #[pyo3(signature = (method = "linear", samples = 100_000, seed = 1, sigma = None, correlations = None, at_speed = None))]
    #[allow(clippy::too_many_arguments)]
    fn uncertainty(
        slf: &Bound<'_, Self>,
        method: &str,
        samples: i64,
        seed: u64,
        sigma: Option<BTreeMap<String, f64>>,
        correlations: Option<(Vec<String>, Vec<Vec<f64>>)>,
        at_speed: Option<f64>,
    ) -> PyResult<crate::uncertainty::Uncertainty> {
        let samples = usize::try_from(samples)
            .map_err(|_| Error::Argument(format!("samples: {samples} is not a count of samples")))?;
        let sigma = sigma.unwrap_or_default().into_iter().collect();
        crate::uncertainty::uncertainty(slf, method, samples, seed, sigma, correlations, at_speed)
    }

    fn __repr__(&self) -> String {
        format!(
            "Bicycle({:?}, {}, {})",
            self.source.name,
            self.unit_system().name(),
            self.model()
        )
    }
}

/// A value as (nominal, standard deviation): a number, or an
/// `uncertainties` value (`nominal_value`, `std_dev`).
fn nominal_and_std(key: &str, value: &Bound<'_, PyAny>) -> PyResult<(f64, Option<f64>)> {
    if value.is_instance_of::<PyFloat>()
        || value.extract::<f64>().is_ok() && !value.hasattr("nominal_value")?
    {
        return Ok((value.extract()?, None));
    }
    let bad = || {
        Error::Argument(format!(
            "field {key}: expected a number or an uncertainties value"
        ))
    };
    let nominal = value.getattr("nominal_value").map_err(|_| bad())?;
    let std = value.getattr("std_dev").map_err(|_| bad())?;
    Ok((
        nominal.extract().map_err(|_| bad())?,
        Some(std.extract().map_err(|_| bad())?),
    ))
}
