//! Parameter sets in three forms, their validation, and their conversion to
//! Hand's raw parameters (the input of the generated coefficients).
//!
//! - `appendix-b`: the 17 inputs of the thesis's program (principal
//!   inertias at an angle, the front mass centre by `d` and `u`, wheel
//!   inertia over radius);
//! - `tensor`: Hand's raw parameters directly (tensor components);
//! - `benchmark`: the parameter set of Meijaard et al. (2007), SI.
//!
//! Files are TOML or JSON with the keys `units` (`thesis` or `si`), `form`,
//! and one key per parameter; or the `name = value+/-uncertainty` text files
//! of the BicycleParameters package (benchmark form, SI); see
//! [`crate::files`]. Validation names every missing or unknown field and
//! every value out of range, with its line and column when it came from a
//! file, and goes on to the generated coefficients: a parameter set is
//! valid only if they are finite.

pub use crate::error::ParameterError;
pub use crate::form::Form;

use crate::benchmark::Benchmark;
use crate::certify::{self, Certified};
use crate::design::{Augmentation, Design};
use crate::error::Position;
use crate::files::{self, Document, FileFormat, Origin, Value};
use crate::generated::Parameters;
use crate::number::compact;
use crate::plausibility::{self, Warning};
use crate::split_fork;
use crate::system::SpeedModel;
use crate::units::Units;
use crate::values::{FormValues, Template};
use std::collections::BTreeMap;
use std::path::Path;

/// A parameter set as read, before conversion.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterSet {
    /// Units of the values.
    pub units: Units,
    /// Which form.
    pub form: Form,
    /// Values by name.
    pub values: BTreeMap<String, f64>,
    /// Values that are not numbers (what was found, for messages); validation
    /// reports them as unknown fields or as not numbers.
    pub not_numbers: BTreeMap<String, String>,
    /// Ignore fields the model has no place for instead of failing.
    pub ignore_unsupported: bool,
    /// Remarks made while reading (ignored uncertainties).
    pub notes: Vec<String>,
    /// Standard deviations by parameter name, as the file gave them
    /// (BicycleParameters' `+/-`, a TOML `[sigma]` table, a JSON `sigma`
    /// object): each finite and `>= 0`; the names are not checked here.
    pub sigma: BTreeMap<String, f64>,
    /// The file it was read from, for the position of errors and warnings.
    pub origin: Option<Origin>,
}

/// A validated parameter set, converted.
#[derive(Clone, Debug, PartialEq)]
pub struct Conversion {
    /// Hand's raw parameters and the additions' values.
    pub design: Design,
    /// The design's coefficients as polynomials in the speed, all finite.
    pub model: SpeedModel,
    /// What was ignored or replaced on the way (reading notes first).
    pub notes: Vec<String>,
    /// Inputs that compute but look implausible.
    pub warnings: Vec<Warning>,
}

const META: &[&str] = &["units", "form", "ignore_unsupported", "name", "description"];

impl ParameterSet {
    /// A set from values (validated by [`ParameterSet::convert`]).
    pub fn new(units: Units, form: Form, values: &[(&str, f64)]) -> ParameterSet {
        ParameterSet {
            units,
            form,
            values: values.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            not_numbers: BTreeMap::new(),
            ignore_unsupported: false,
            notes: Vec::new(),
            sigma: BTreeMap::new(),
            origin: None,
        }
    }

    /// A design as a set of the tensor form in `units` (the inverse of
    /// [`ParameterSet::to_design`] for that form); additions only if nonzero.
    pub fn from_design(d: &Design, units: Units) -> ParameterSet {
        let mut set = ParameterSet::from_hand(&d.hand, units);
        if !d.augmentation.is_zero() {
            for (k, v) in Augmentation::NAMES.iter().zip(d.augmentation.values()) {
                set.values.insert(k.to_string(), v);
            }
        }
        set
    }

    /// Hand's parameters as a set of the tensor form in `units` (the
    /// inverse of [`ParameterSet::to_hand`] for that form).
    pub fn from_hand(p: &Parameters, units: Units) -> ParameterSet {
        let v = [
            ("m_r", p.m_r),
            ("l_r", p.l_r),
            ("h_r", p.h_r),
            ("R_yy", p.R_yy),
            ("R_yz", p.R_yz),
            ("R_zz", p.R_zz),
            ("C_r", p.C_r),
            ("a_r", p.a_r),
            ("m_f", p.m_f),
            ("l_f", p.l_f),
            ("h_f", p.h_f),
            ("F_yy", p.F_yy),
            ("F_yz", p.F_yz),
            ("F_zz", p.F_zz),
            ("C_f", p.C_f),
            ("a_f", p.a_f),
            ("c_w", p.c_w),
            ("c_f", p.c_f),
            ("lambda", p.lambda / units.angle_factor()),
            ("g", p.g),
        ];
        ParameterSet::new(units, Form::Tensor, &v)
    }

    /// Reads a file: TOML, JSON, or BicycleParameters text, by its
    /// extension (`.toml`, `.json`, `.txt`, any case) or else by its content.
    pub fn from_file(path: &Path) -> Result<ParameterSet, ParameterError> {
        let text = files::read_text(path)?;
        let format = FileFormat::detect(path, &text);
        ParameterSet::parse(&text, format, &path.display().to_string())
    }

    /// Parses `text` in `format`; `source_name` names it in errors.
    pub fn parse(text: &str, format: FileFormat, source_name: &str) -> Result<ParameterSet, ParameterError> {
        let doc = files::parse(text, format, source_name)?;
        ParameterSet::from_document(doc, source_name)
    }

    /// Parses TOML.
    pub fn from_toml(text: &str, source_name: &str) -> Result<ParameterSet, ParameterError> {
        ParameterSet::parse(text, FileFormat::Toml, source_name)
    }

    /// Parses JSON (an object).
    pub fn from_json(text: &str, source_name: &str) -> Result<ParameterSet, ParameterError> {
        ParameterSet::parse(text, FileFormat::Json, source_name)
    }

    /// Parses a BicycleParameters text file: `name = value` or
    /// `name = value+/-uncertainty` per line (the uncertainty is ignored,
    /// with a note). Benchmark form, SI.
    pub fn from_bicycle_parameters(text: &str, source_name: &str) -> Result<ParameterSet, ParameterError> {
        ParameterSet::parse(text, FileFormat::BicycleParameters, source_name)
    }

    fn from_document(doc: Document, file: &str) -> Result<ParameterSet, ParameterError> {
        let positions: BTreeMap<String, Position> =
            doc.entries.iter().map(|e| (e.name.clone(), e.position)).collect();
        let at =
            |e: ParameterError| files::located(file, e.field().and_then(|f| positions.get(f).copied()), e);
        let mut fields: BTreeMap<String, Value> = doc
            .entries
            .iter()
            .map(|e| (e.name.clone(), e.value.clone()))
            .collect();
        let (units, form, ignore_unsupported) = match doc.format {
            FileFormat::BicycleParameters => (Units::Si, Form::Benchmark, false),
            _ => meta(&mut fields).map_err(at)?,
        };
        let sigma = sigmas(&doc, &mut fields).map_err(at)?;
        let mut values = BTreeMap::new();
        let mut not_numbers = BTreeMap::new();
        for (k, v) in fields {
            match v {
                Value::Number(x) => {
                    values.insert(k, x);
                }
                Value::OutOfRange(text) => {
                    return Err(at(ParameterError::OutOfRange {
                        field: files::excerpt(&k),
                        text: files::excerpt(&text),
                    }))
                }
                other => {
                    not_numbers.insert(k, other.describe());
                }
            }
        }
        Ok(ParameterSet {
            units,
            form,
            values,
            not_numbers,
            ignore_unsupported,
            notes: uncertainty_notes(&doc),
            sigma,
            origin: Some(Origin {
                file: file.to_owned(),
                format: doc.format,
                positions,
            }),
        })
    }

    /// `file:line:column` (or `file`) of `field`, when the set came from a file.
    pub fn location(&self, field: Option<&str>) -> Option<String> {
        let origin = self.origin.as_ref()?;
        Some(match field.and_then(|f| origin.positions.get(f)) {
            Some(p) => format!("{}:{p}", origin.file),
            None => origin.file.clone(),
        })
    }

    /// `e` with the file and the position of its field, when the set came from a file.
    fn locate(&self, e: ParameterError) -> ParameterError {
        match &self.origin {
            Some(o) if !matches!(e, ParameterError::InFile { .. }) => {
                let position = e.field().and_then(|f| o.positions.get(f).copied());
                files::located(&o.file, position, e)
            }
            _ => e,
        }
    }

    /// Checks names and finiteness; drops (with a note) what the benchmark
    /// form may drop.
    fn check_fields(&mut self) -> Result<Vec<String>, ParameterError> {
        let form = self.form;
        let mut assembled = Vec::new();
        if form == Form::Benchmark {
            if let Some((dropped, note)) = split_fork::assemble(&mut self.values) {
                for k in &dropped {
                    self.sigma.remove(k);
                }
                assembled.push(note);
            }
        }
        let missing: Vec<String> = form
            .required()
            .iter()
            .filter(|k| !self.values.contains_key(**k) && !self.not_numbers.contains_key(**k))
            .map(|k| k.to_string())
            .collect();
        if !missing.is_empty() {
            return Err(ParameterError::Missing {
                form: form.name(),
                fields: missing,
            });
        }
        let unknown: Vec<String> = self
            .values
            .keys()
            .chain(self.not_numbers.keys())
            .filter(|k| !form.knows(k))
            .map(|k| files::excerpt(k))
            .collect();
        if !unknown.is_empty() && form != Form::Benchmark {
            return Err(ParameterError::Unknown {
                form: form.name(),
                fields: unknown,
            });
        }
        // Even a value about to be ignored: NaN in a file is a damaged file.
        for (k, &v) in &self.values {
            if !v.is_finite() {
                return Err(ParameterError::NotFinite {
                    field: k.clone(),
                    value: v,
                });
            }
        }
        let mut notes = assembled;
        if !unknown.is_empty() {
            notes.extend(self.extras(unknown)?);
        }
        if let Some((k, found)) = self.not_numbers.iter().next() {
            return Err(ParameterError::NotANumber {
                field: k.clone(),
                found: found.clone(),
            });
        }
        Ok(notes)
    }

    /// Fields outside the benchmark form (BicycleParameters files carry
    /// sideways offsets and extra bodies): accepted when zero, since the
    /// basic model is them at zero; otherwise dropped when asked, else an
    /// error that says what they are.
    fn extras(&mut self, names: Vec<String>) -> Result<Vec<String>, ParameterError> {
        let (zero, rest): (Vec<String>, Vec<String>) =
            names.into_iter().partition(|k| self.values.get(k) == Some(&0.0));
        let mut notes = Vec::new();
        if !zero.is_empty() {
            notes.push(format!(
                "accepted {} = 0: zero in the basic model",
                zero.join(", ")
            ));
        }
        let strangers: Vec<String> = rest.iter().filter(|k| !is_body_field(k)).cloned().collect();
        if !strangers.is_empty() {
            return Err(ParameterError::Unknown {
                form: self.form.name(),
                fields: strangers,
            });
        }
        let described = self.describe_extras(&rest);
        if !rest.is_empty() && !self.ignore_unsupported {
            return Err(ParameterError::Unsupported {
                reason: format!(
                    "{}; {}",
                    described,
                    self.drop_advice(
                        rest.len(),
                        if rest.len() == 1 {
                            "to drop it"
                        } else {
                            "to drop them"
                        }
                    )
                ),
                fields: rest,
            });
        }
        if !rest.is_empty() {
            notes.push(format!(
                "ignored (the basic model cannot represent them): {described}"
            ));
        }
        for k in zero.iter().chain(&rest) {
            self.values.remove(k);
            self.not_numbers.remove(k);
        }
        Ok(notes)
    }

    /// The fields `ks` with their values, grouped by what they are, each
    /// kind said once: "yB = 0.01 (a sideways ...); mG = 3, mS = 2 (...)".
    fn describe_extras(&self, ks: &[String]) -> String {
        let mut groups: Vec<(&str, Vec<String>)> = Vec::new();
        for k in ks {
            let value = match self.values.get(k) {
                Some(v) => compact(*v),
                None => self.not_numbers.get(k).cloned().unwrap_or_default(),
            };
            let what = extra_kind(k, ks.len() > 1);
            let item = format!("{} = {value}", files::excerpt(k));
            match groups.iter_mut().find(|g| g.0 == what) {
                Some(g) => g.1.push(item),
                None => groups.push((what, vec![item])),
            }
        }
        let parts: Vec<String> = groups
            .into_iter()
            .map(|(what, items)| format!("{} ({what})", items.join(", ")))
            .collect();
        parts.join("; ")
    }

    /// How to drop `n` fields: a text file has no `ignore_unsupported`.
    pub(crate) fn drop_advice(&self, n: usize, purpose: &str) -> String {
        let lines = if n == 1 { "its line" } else { "their lines" };
        match self.origin.as_ref().map(|o| o.format) {
            Some(FileFormat::BicycleParameters) => format!("delete {lines} from the file {purpose}"),
            _ => format!("delete {lines} or set ignore_unsupported = true {purpose}"),
        }
    }

    /// A value (present after [`ParameterSet::check_fields`]).
    pub(crate) fn get(&self, k: &str) -> f64 {
        self.values[k]
    }

    /// Validates and converts to Hand's raw parameters (see [`ParameterSet::convert`]).
    pub fn to_hand(&self) -> Result<Parameters, ParameterError> {
        self.convert().map(|c| c.design.hand)
    }

    /// Validates and converts to a design: Hand's raw parameters and the
    /// additions' values (see [`ParameterSet::convert`]).
    pub fn to_design(&self) -> Result<Design, ParameterError> {
        self.convert().map(|c| c.design)
    }

    /// Validates, converts to Hand's raw parameters and the additions, and
    /// computes the coefficients, which must be finite; errors name the
    /// field, with its position when the set came from a file.
    pub fn convert(&self) -> Result<Conversion, ParameterError> {
        let mut set = self.clone();
        let result = set.check_fields().and_then(|mut notes| {
            let (parameters, more) = set.hand()?;
            notes.splice(0..0, self.notes.iter().cloned());
            notes.extend(more);
            let design = Design {
                hand: parameters,
                augmentation: set.form_values().augmentation(),
            };
            Ok(Conversion {
                model: set.finite_model(&design)?,
                warnings: plausibility::parameters(&set.form_values(), &parameters),
                design,
                notes,
            })
        });
        result.map_err(|e| self.locate(e))
    }

    /// The crossing structure of this set's design certified for its
    /// values as written ([`crate::certify`]); `model` is the design's
    /// rounded model ([`Conversion::model`]).
    pub fn certify(&self, model: &SpeedModel) -> Result<Certified, ParameterError> {
        certify::analyse(&self.form_values(), model).map_err(|v| self.locate(v.into()))
    }

    /// The values in the form's order, absent optional ones at their defaults.
    fn form_values(&self) -> FormValues {
        FormValues::from_lookup(self.form, self.units, |k| self.values.get(k).copied())
    }

    /// A template for designs that differ from this set in some values
    /// (maps, optimisation): the set is validated and converted once here,
    /// with every error [`ParameterSet::convert`] reports.
    pub fn template(&self) -> Result<Template, ParameterError> {
        self.convert()?;
        Ok(Template::new(self.form_values()))
    }

    /// Hand's parameters of a set whose fields are checked, with notes on
    /// replaced values.
    fn hand(&self) -> Result<(Parameters, Vec<String>), ParameterError> {
        let notes = self.validate()?;
        Ok((self.build()?, notes))
    }

    /// Checks the values' ranges for the form; returns notes on replaced values.
    fn validate(&self) -> Result<Vec<String>, ParameterError> {
        if self.form == Form::Benchmark {
            Benchmark::check_units(self)?;
        }
        self.form_values().validate()?;
        match self.form {
            Form::Benchmark => Benchmark::wheel_notes(self),
            _ => Ok(Vec::new()),
        }
    }

    /// Hand's parameters, whatever the values' ranges (a part without mass
    /// and inertia has none).
    fn build(&self) -> Result<Parameters, ParameterError> {
        Ok(self.form_values().hand()?)
    }

    fn finite_model(&self, d: &Design) -> Result<SpeedModel, ParameterError> {
        d.speed_model().map_err(|e| ParameterError::Overflow {
            coefficient: e.what,
            value: e.value,
            causes: self.overflow_causes(),
        })
    }

    /// The inputs that make the coefficients overflow: the values of most
    /// extreme magnitude, set to unit size one after another until the
    /// coefficients are finite. Empty when that never happens.
    fn overflow_causes(&self) -> Vec<(String, f64)> {
        let candidates = self.by_extremeness();
        // Unit size may violate a range (a diagonal inertia of 1 with a
        // larger product): the trial skips validation.
        let mut trial = self.clone();
        for (n, (k, x)) in candidates.iter().enumerate() {
            trial.values.insert(k.clone(), x.signum());
            let finite = trial
                .form_values()
                .design()
                .is_ok_and(|d| d.speed_model().is_ok());
            if finite {
                return candidates[..=n].to_vec();
            }
        }
        Vec::new()
    }

    /// The values at least ten times from unit size either way, the
    /// farthest (in orders of magnitude) first.
    fn by_extremeness(&self) -> Vec<(String, f64)> {
        let extremeness = |x: f64| x.abs().log10().abs();
        let mut out: Vec<(String, f64)> = self
            .values
            .iter()
            .filter(|(_, x)| **x != 0.0 && extremeness(**x) >= 1.0)
            .map(|(k, x)| (k.clone(), *x))
            .collect();
        out.sort_by(|a, b| extremeness(b.1).total_cmp(&extremeness(a.1)));
        out
    }

    /// The value farthest from unit size in orders of magnitude (at least
    /// ten times), for messages about numbers too large or small to compute with.
    pub fn most_extreme(&self) -> Option<(String, f64)> {
        self.by_extremeness().into_iter().next()
    }
}

/// The keys that are not parameters, taken out of `fields`: units, form and
/// `ignore_unsupported`. The benchmark form is SI, so a file of it need not
/// say so; the other forms must say which units they are in.
fn meta(fields: &mut BTreeMap<String, Value>) -> Result<(Units, Form, bool), ParameterError> {
    let units = choice(fields.remove("units"), "units", "thesis, si", Units::from_name)?;
    let form = choice(
        fields.remove("form"),
        "form",
        "appendix-b, tensor, benchmark",
        Form::from_name,
    )?
    .unwrap_or(Form::AppendixB);
    // A default would read metres and radians as inches and degrees
    // without a word: only the benchmark form, SI by definition, has one.
    let units = match (units, form) {
        (Some(u), _) => u,
        (None, Form::Benchmark) => Units::Si,
        (None, _) => return Err(ParameterError::NoUnits { form: form.name() }),
    };
    let ignore = match fields.remove("ignore_unsupported") {
        None => false,
        Some(Value::Flag(b)) => b,
        Some(other) => {
            return Err(ParameterError::BadChoice {
                field: "ignore_unsupported",
                found: other.describe(),
                allowed: "true, false",
            })
        }
    };
    for m in META {
        fields.remove(*m);
    }
    Ok((units, form, ignore))
}

/// The standard deviations of a document: its entries' `+/-` and the
/// `sigma.<name>` entries of its `sigma` table or object (taken out of
/// `fields`).
fn sigmas(
    doc: &Document,
    fields: &mut BTreeMap<String, Value>,
) -> Result<BTreeMap<String, f64>, ParameterError> {
    let prefix = format!("{}.", files::SIGMA);
    let mut out: BTreeMap<String, f64> = doc
        .entries
        .iter()
        .filter_map(|e| Some((e.name.clone(), e.uncertainty?)))
        .collect();
    let keys: Vec<String> = fields
        .keys()
        .filter(|k| k.starts_with(&prefix))
        .cloned()
        .collect();
    for key in keys {
        let name = key[prefix.len()..].to_owned();
        match fields.remove(&key) {
            Some(Value::Number(x)) => {
                out.insert(name, x);
            }
            other => {
                return Err(ParameterError::BadSigma {
                    field: files::excerpt(&name),
                    found: other.map(|v| v.describe()).unwrap_or_default(),
                })
            }
        }
    }
    match out.iter().find(|(_, s)| !(s.is_finite() && **s >= 0.0)) {
        Some((name, s)) => Err(ParameterError::BadSigma {
            field: files::excerpt(name),
            found: s.to_string(),
        }),
        None => Ok(out),
    }
}

/// How the note that a file's uncertainties are ignored starts (commands
/// that propagate them leave it out).
pub const UNCERTAINTIES_IGNORED: &str = "uncertainties (+/-) ignored";

/// The note that uncertainties (BicycleParameters' `+/-`) were ignored.
fn uncertainty_notes(doc: &Document) -> Vec<String> {
    let uncertain: Vec<&str> = doc
        .entries
        .iter()
        .filter(|e| e.uncertainty.is_some())
        .map(|e| e.name.as_str())
        .collect();
    match uncertain.len() {
        0 => Vec::new(),
        n if n == doc.entries.len() => vec![format!("{UNCERTAINTIES_IGNORED}: the model takes the values")],
        _ => vec![format!("{UNCERTAINTIES_IGNORED} for {}", uncertain.join(", "))],
    }
}

/// `units` or `form`: absent, or a string naming one of `allowed`.
fn choice<T>(
    value: Option<Value>,
    field: &'static str,
    allowed: &'static str,
    lookup: impl Fn(&str) -> Option<T>,
) -> Result<Option<T>, ParameterError> {
    let bad = |found: String| ParameterError::BadChoice {
        field,
        found,
        allowed,
    };
    match value {
        None => Ok(None),
        Some(Value::Text(s)) => lookup(&s)
            .map(Some)
            .ok_or_else(|| bad(format!("{:?}", files::excerpt(&s)))),
        Some(other) => Err(bad(other.describe())),
    }
}

/// The benchmark form as parameter sets: its checks live here with the
/// other forms', so that the benchmark module knows nothing of files.
impl Benchmark {
    /// As a parameter set (benchmark form, SI).
    pub fn to_set(&self) -> ParameterSet {
        let pairs: Vec<(&str, f64)> = self.values.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        ParameterSet::new(Units::Si, Form::Benchmark, &pairs)
    }

    /// The benchmark form is SI.
    fn check_units(set: &ParameterSet) -> Result<(), ParameterError> {
        if set.units != Units::Si {
            return Err(ParameterError::BadChoice {
                field: "units",
                found: format!("{:?}", set.units.name()),
                allowed: "si (the benchmark form is SI)",
            });
        }
        Ok(())
    }

    /// The wheels' inertias about the vertical, which must equal those
    /// about the forward axis (knife-edge wheels are axisymmetric): notes
    /// on those replaced when asked, an error otherwise.
    fn wheel_notes(set: &ParameterSet) -> Result<Vec<String>, ParameterError> {
        let mut notes = Vec::new();
        for (zz, xx) in [("IRzz", "IRxx"), ("IFzz", "IFxx")] {
            let Some(&v) = set.values.get(zz) else {
                continue;
            };
            let what = format!(
                "{zz} = {} different from {xx} = {} (a knife-edge wheel is axisymmetric)",
                compact(v),
                compact(set.get(xx))
            );
            if v == set.get(xx) {
                continue;
            } else if set.ignore_unsupported {
                notes.push(format!("replaced {what} by {xx}"));
            } else {
                return Err(ParameterError::Unsupported {
                    fields: vec![zz.into()],
                    reason: format!("{what}; {}", set.drop_advice(1, &format!("to use {xx}"))),
                });
            }
        }
        Ok(notes)
    }
}

/// Whether `k` is named like a field of a BicycleParameters body (`mG`,
/// `yB`, `IGxy`): one the basic model lacks, as opposed to a name no
/// body has, which is an unknown field.
fn is_body_field(k: &str) -> bool {
    let b = k.as_bytes();
    let body = |c: u8| c.is_ascii_uppercase();
    match b {
        [m, c] => b"mxyz".contains(m) && body(*c),
        [b'I', c, a1, a2] => body(*c) && b"xyz".contains(a1) && b"xyz".contains(a2),
        _ => false,
    }
}

/// What the extra field `k` is, for a message; `many` for the plural.
fn extra_kind(k: &str, many: bool) -> &'static str {
    let sideways = k.len() == 2 && k.starts_with('y');
    let product = k.starts_with('I') && (k.ends_with("xy") || k.ends_with("yz"));
    match (sideways, product, many) {
        (true, _, false) => "a sideways mass-centre offset, but the model is left-right symmetric",
        (true, _, true) => "sideways mass-centre offsets, but the model is left-right symmetric",
        (_, true, false) => {
            "an inertia product with the sideways axis, but the model is left-right symmetric"
        }
        (_, true, true) => "inertia products with the sideways axis, but the model is left-right symmetric",
        (_, _, false) => "a parameter of a body or feature the model does not have",
        (_, _, true) => "parameters of bodies or features the model does not have",
    }
}
