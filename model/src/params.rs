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
//! of the BicycleParameters package (benchmark form, SI). Validation names
//! every missing or unknown field and every value out of range.

use crate::benchmark::Benchmark;
use crate::generated::Parameters;
use crate::units::Units;
use std::collections::BTreeMap;
use std::path::Path;

/// The form of a parameter set.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Form {
    /// The 17 inputs of Appendix B.
    AppendixB,
    /// Hand's tensor components.
    Tensor,
    /// Meijaard et al. (2007).
    Benchmark,
}

impl Form {
    /// Name in files.
    pub fn name(self) -> &'static str {
        match self {
            Form::AppendixB => "appendix-b",
            Form::Tensor => "tensor",
            Form::Benchmark => "benchmark",
        }
    }

    fn from_name(s: &str) -> Option<Form> {
        [Form::AppendixB, Form::Tensor, Form::Benchmark]
            .into_iter()
            .find(|f| f.name() == s)
    }

    /// Required parameter names.
    pub fn required(self) -> &'static [&'static str] {
        match self {
            Form::AppendixB => &[
                "m_r",
                "l_r",
                "h_r",
                "R_yp",
                "R_zp",
                "alpha_r",
                "c_w",
                "c_f",
                "lambda",
                "m_f",
                "d",
                "u",
                "F_yp",
                "F_zp",
                "alpha_f",
                "Cr_over_ar",
                "Cf_over_af",
            ],
            Form::Tensor => &[
                "m_r", "l_r", "h_r", "R_yy", "R_yz", "R_zz", "C_r", "a_r", "m_f", "l_f", "h_f", "F_yy",
                "F_yz", "F_zz", "C_f", "a_f", "c_w", "c_f", "lambda",
            ],
            Form::Benchmark => crate::benchmark::FIELDS,
        }
    }

    /// Optional parameter names.
    fn optional(self) -> &'static [&'static str] {
        match self {
            Form::Benchmark => &["IRzz", "IFzz"],
            _ => &["g"],
        }
    }
}

/// What is wrong with a parameter set.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParameterError {
    /// Required fields are absent.
    #[error("missing field{} for the {form} form: {}", plural(.fields), .fields.join(", "))]
    Missing {
        /// The form.
        form: &'static str,
        /// The absent fields.
        fields: Vec<String>,
    },
    /// Fields the form does not have.
    #[error("unknown field{} for the {form} form: {}", plural(.fields), .fields.join(", "))]
    Unknown {
        /// The form.
        form: &'static str,
        /// The unknown fields.
        fields: Vec<String>,
    },
    /// Fields the model has no place for (ask to ignore them with `ignore_unsupported = true`).
    #[error("the basic bicycle model has no place for {}: {reason}", .fields.join(", "))]
    Unsupported {
        /// The fields.
        fields: Vec<String>,
        /// Why.
        reason: String,
    },
    /// A value is not a number.
    #[error("field {field}: expected a number, found {found}")]
    NotANumber {
        /// The field.
        field: String,
        /// What was there.
        found: String,
    },
    /// A value is NaN or infinite.
    #[error("field {field}: value {value} is not finite")]
    NotFinite {
        /// The field.
        field: String,
        /// The value.
        value: f64,
    },
    /// A mass or inertia is negative.
    #[error("field {field}: {what} must not be negative, got {value}")]
    Negative {
        /// The field.
        field: String,
        /// Mass, inertia...
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A length that must be positive is not.
    #[error("field {field}: {what} must be positive, got {value}")]
    NotPositive {
        /// The field.
        field: String,
        /// Wheelbase, radius...
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A part has no mass and no inertia at all.
    #[error("the {part} part is all zero (mass and inertias): a bicycle needs both parts")]
    AllZero {
        /// Rear or front.
        part: &'static str,
    },
    /// An inertia tensor is not positive semidefinite.
    #[error("{part} inertia: {detail}")]
    NotSemidefinite {
        /// Which part.
        part: &'static str,
        /// The failed condition.
        detail: String,
    },
    /// `units` or `form` has an unknown value.
    #[error("field {field}: {found:?} is not one of {allowed}")]
    BadChoice {
        /// `units` or `form`.
        field: &'static str,
        /// The value found.
        found: String,
        /// The allowed values.
        allowed: &'static str,
    },
    /// The file is not valid TOML, JSON or BicycleParameters text.
    #[error("{source_name}: {message}")]
    Syntax {
        /// The file or format.
        source_name: String,
        /// The parser's message.
        message: String,
    },
    /// Reading the file failed.
    #[error("cannot read {path}: {message}")]
    Io {
        /// The path.
        path: String,
        /// Why.
        message: String,
    },
}

fn plural(v: &[String]) -> &'static str {
    if v.len() == 1 {
        ""
    } else {
        "s"
    }
}

/// A parameter set as read, before conversion.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterSet {
    /// Units of the values.
    pub units: Units,
    /// Which form.
    pub form: Form,
    /// Values by name.
    pub values: BTreeMap<String, f64>,
    /// Ignore fields the model has no place for instead of failing.
    pub ignore_unsupported: bool,
    /// Remarks made while reading (ignored uncertainties, ignored fields).
    pub notes: Vec<String>,
}

const META: &[&str] = &["units", "form", "ignore_unsupported", "name", "description"];

impl ParameterSet {
    /// A set from values (validated by [`ParameterSet::to_hand`]).
    pub fn new(units: Units, form: Form, values: &[(&str, f64)]) -> ParameterSet {
        ParameterSet {
            units,
            form,
            values: values.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            ignore_unsupported: false,
            notes: Vec::new(),
        }
    }

    /// Reads a file: `.toml`, `.json`, or BicycleParameters `.txt`.
    pub fn from_file(path: &Path) -> Result<ParameterSet, ParameterError> {
        let text = std::fs::read_to_string(path).map_err(|e| ParameterError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        let name = path.display().to_string();
        match path.extension().and_then(|e| e.to_str()) {
            Some("json") => ParameterSet::from_json(&text, &name),
            Some("txt") => ParameterSet::from_bicycle_parameters(&text, &name),
            _ => ParameterSet::from_toml(&text, &name),
        }
    }

    /// Parses TOML.
    pub fn from_toml(text: &str, source_name: &str) -> Result<ParameterSet, ParameterError> {
        let table: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| ParameterError::Syntax {
                source_name: source_name.into(),
                message: e.to_string(),
            })?;
        let mut fields = BTreeMap::new();
        for (k, v) in table {
            let value = match v {
                toml::Value::String(s) => Field::Text(s),
                toml::Value::Float(f) => Field::Number(f),
                toml::Value::Integer(i) => Field::Number(i as f64),
                toml::Value::Boolean(b) => Field::Flag(b),
                other => Field::Other(other.to_string()),
            };
            fields.insert(k, value);
        }
        ParameterSet::from_fields(fields)
    }

    /// Parses JSON (an object).
    pub fn from_json(text: &str, source_name: &str) -> Result<ParameterSet, ParameterError> {
        let v: serde_json::Value = serde_json::from_str(text).map_err(|e| ParameterError::Syntax {
            source_name: source_name.into(),
            message: e.to_string(),
        })?;
        let serde_json::Value::Object(obj) = v else {
            return Err(ParameterError::Syntax {
                source_name: source_name.into(),
                message: "expected a JSON object".into(),
            });
        };
        let mut fields = BTreeMap::new();
        for (k, v) in obj {
            let value = match v {
                serde_json::Value::String(s) => Field::Text(s),
                serde_json::Value::Number(n) => Field::Number(n.as_f64().unwrap_or(f64::NAN)),
                serde_json::Value::Bool(b) => Field::Flag(b),
                other => Field::Other(other.to_string()),
            };
            fields.insert(k, value);
        }
        ParameterSet::from_fields(fields)
    }

    /// Parses a BicycleParameters text file: `name = value` or
    /// `name = value+/-uncertainty` per line (the uncertainty is ignored,
    /// with a note). Benchmark form, SI.
    pub fn from_bicycle_parameters(text: &str, source_name: &str) -> Result<ParameterSet, ParameterError> {
        let mut values = BTreeMap::new();
        let mut uncertain = Vec::new();
        for (n, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let Some((name, value)) = line.split_once('=') else {
                return Err(ParameterError::Syntax {
                    source_name: source_name.into(),
                    message: format!("line {}: expected `name = value`, found {line:?}", n + 1),
                });
            };
            let name = name.trim();
            let (value, unc) = match value.split_once("+/-") {
                Some((v, u)) => (v.trim(), Some(u.trim())),
                None => (value.trim(), None),
            };
            let x: f64 = value.parse().map_err(|_| ParameterError::NotANumber {
                field: name.into(),
                found: value.into(),
            })?;
            if unc.is_some() {
                uncertain.push(name.to_owned());
            }
            values.insert(name.to_owned(), x);
        }
        let mut notes = Vec::new();
        if !uncertain.is_empty() {
            notes.push(format!("uncertainties ignored for {}", uncertain.join(", ")));
        }
        Ok(ParameterSet {
            units: Units::Si,
            form: Form::Benchmark,
            values,
            ignore_unsupported: false,
            notes,
        })
    }

    fn from_fields(mut fields: BTreeMap<String, Field>) -> Result<ParameterSet, ParameterError> {
        let text = |f: Option<Field>, field: &'static str| -> Result<Option<String>, ParameterError> {
            match f {
                None => Ok(None),
                Some(Field::Text(s)) => Ok(Some(s)),
                Some(other) => Err(ParameterError::BadChoice {
                    field,
                    found: other.describe(),
                    allowed: "a string",
                }),
            }
        };
        let units = match text(fields.remove("units"), "units")? {
            None => Units::Thesis,
            Some(s) => Units::from_name(&s).ok_or(ParameterError::BadChoice {
                field: "units",
                found: s,
                allowed: "thesis, si",
            })?,
        };
        let form = match text(fields.remove("form"), "form")? {
            None => Form::AppendixB,
            Some(s) => Form::from_name(&s).ok_or(ParameterError::BadChoice {
                field: "form",
                found: s,
                allowed: "appendix-b, tensor, benchmark",
            })?,
        };
        let ignore_unsupported = match fields.remove("ignore_unsupported") {
            None => false,
            Some(Field::Flag(b)) => b,
            Some(other) => {
                return Err(ParameterError::BadChoice {
                    field: "ignore_unsupported",
                    found: other.describe(),
                    allowed: "true, false",
                })
            }
        };
        let mut values = BTreeMap::new();
        for (k, v) in fields {
            if META.contains(&k.as_str()) {
                continue;
            }
            match v {
                Field::Number(x) => {
                    values.insert(k, x);
                }
                other => {
                    return Err(ParameterError::NotANumber {
                        field: k,
                        found: other.describe(),
                    })
                }
            }
        }
        Ok(ParameterSet {
            units,
            form,
            values,
            ignore_unsupported,
            notes: Vec::new(),
        })
    }

    fn check_fields(&mut self) -> Result<(), ParameterError> {
        let required = self.form.required();
        let optional = self.form.optional();
        let missing: Vec<String> = required
            .iter()
            .filter(|k| !self.values.contains_key(**k))
            .map(|k| k.to_string())
            .collect();
        if !missing.is_empty() {
            return Err(ParameterError::Missing {
                form: self.form.name(),
                fields: missing,
            });
        }
        let unknown: Vec<String> = self
            .values
            .keys()
            .filter(|k| !required.contains(&k.as_str()) && !optional.contains(&k.as_str()))
            .cloned()
            .collect();
        if !unknown.is_empty() {
            if self.form == Form::Benchmark && self.ignore_unsupported {
                self.notes.push(format!(
                    "ignored fields the model has no place for: {}",
                    unknown.join(", ")
                ));
                for k in &unknown {
                    self.values.remove(k);
                }
            } else if self.form == Form::Benchmark {
                return Err(ParameterError::Unsupported {
                    fields: unknown,
                    reason: "the benchmark form has no such parameter (extra bodies are not modelled); \
                             set ignore_unsupported = true to drop them"
                        .into(),
                });
            } else {
                return Err(ParameterError::Unknown {
                    form: self.form.name(),
                    fields: unknown,
                });
            }
        }
        for (k, &v) in &self.values {
            if !v.is_finite() {
                return Err(ParameterError::NotFinite {
                    field: k.clone(),
                    value: v,
                });
            }
        }
        Ok(())
    }

    /// A value (present after [`ParameterSet::check_fields`]).
    pub(crate) fn get(&self, k: &str) -> f64 {
        self.values[k]
    }

    pub(crate) fn non_negative(&self, fields: &[&str], what: &'static str) -> Result<(), ParameterError> {
        for &f in fields {
            let v = self.get(f);
            if v < 0.0 {
                return Err(ParameterError::Negative {
                    field: f.into(),
                    what,
                    value: v,
                });
            }
        }
        Ok(())
    }

    pub(crate) fn positive(&self, field: &str, what: &'static str) -> Result<(), ParameterError> {
        let v = self.get(field);
        if v <= 0.0 {
            return Err(ParameterError::NotPositive {
                field: field.into(),
                what,
                value: v,
            });
        }
        Ok(())
    }

    fn gravity(&self) -> Result<f64, ParameterError> {
        match self.values.get("g") {
            Some(_) => {
                self.positive("g", "gravitational acceleration")?;
                Ok(self.get("g"))
            }
            None => Ok(self.units.gravity()),
        }
    }

    /// Validates and converts to Hand's raw parameters.
    pub fn to_hand(&self) -> Result<Parameters, ParameterError> {
        let mut set = self.clone();
        set.check_fields()?;
        match set.form {
            Form::AppendixB => set.appendix_b(),
            Form::Tensor => set.tensor(),
            Form::Benchmark => Benchmark::from_set(&set)?.to_hand(),
        }
    }

    fn appendix_b(&self) -> Result<Parameters, ParameterError> {
        self.non_negative(&["m_r", "m_f"], "a mass")?;
        self.non_negative(&["R_yp", "R_zp", "F_yp", "F_zp"], "a principal inertia")?;
        self.non_negative(&["Cr_over_ar", "Cf_over_af"], "a wheel inertia over radius")?;
        self.positive("c_w", "the wheelbase")?;
        if self.get("m_r") == 0.0 && self.get("R_yp") == 0.0 && self.get("R_zp") == 0.0 {
            return Err(ParameterError::AllZero { part: "rear" });
        }
        if self.get("m_f") == 0.0 && self.get("F_yp") == 0.0 && self.get("F_zp") == 0.0 {
            return Err(ParameterError::AllZero { part: "front" });
        }
        let a = self.units.angle_factor();
        // Principal inertias at angle alpha (Appendix B, corrected listing).
        let rotate = |yp: f64, zp: f64, alpha: f64| {
            let (s, c) = (alpha * a).sin_cos();
            (
                zp * c * c + yp * s * s,
                zp * s * s + yp * c * c,
                (zp - yp) * s * c,
            )
        };
        let (r_yy, r_zz, r_yz) = rotate(self.get("R_yp"), self.get("R_zp"), self.get("alpha_r"));
        let (f_yy, f_zz, f_yz) = rotate(self.get("F_yp"), self.get("F_zp"), self.get("alpha_f"));
        let lambda = self.get("lambda") * a;
        let (s, c) = lambda.sin_cos();
        let (cf, d, u) = (self.get("c_f"), self.get("d"), self.get("u"));
        // Only C/a enters the equations (the derivation shows it), so the
        // wheels get unit radius and polar inertia C/a.
        Ok(Parameters {
            m_r: self.get("m_r"),
            l_r: self.get("l_r"),
            h_r: self.get("h_r"),
            R_yy: r_yy,
            R_yz: r_yz,
            R_zz: r_zz,
            C_r: self.get("Cr_over_ar"),
            a_r: 1.0,
            m_f: self.get("m_f"),
            l_f: (cf + d) * c - u * s,
            h_f: (cf + d) * s + u * c,
            F_yy: f_yy,
            F_yz: f_yz,
            F_zz: f_zz,
            C_f: self.get("Cf_over_af"),
            a_f: 1.0,
            c_w: self.get("c_w"),
            c_f: cf,
            lambda,
            g: self.gravity()?,
        })
    }

    fn tensor(&self) -> Result<Parameters, ParameterError> {
        self.non_negative(&["m_r", "m_f"], "a mass")?;
        self.non_negative(&["R_yy", "R_zz", "F_yy", "F_zz", "C_r", "C_f"], "an inertia")?;
        self.positive("c_w", "the wheelbase")?;
        self.positive("a_r", "a wheel radius")?;
        self.positive("a_f", "a wheel radius")?;
        for (part, p) in [("rear", "R"), ("front", "F")] {
            let (yy, yz, zz) = (
                self.get(&format!("{p}_yy")),
                self.get(&format!("{p}_yz")),
                self.get(&format!("{p}_zz")),
            );
            let m = self.get(if p == "R" { "m_r" } else { "m_f" });
            if m == 0.0 && yy == 0.0 && yz == 0.0 && zz == 0.0 {
                return Err(ParameterError::AllZero { part });
            }
            let det = yy * zz - yz * yz;
            if det < -1e-12 * (yy * zz).abs().max(yz * yz) {
                return Err(ParameterError::NotSemidefinite {
                    part,
                    detail: format!("{p}_yy*{p}_zz - {p}_yz^2 = {det} < 0: not a physical inertia tensor"),
                });
            }
        }
        let a = self.units.angle_factor();
        Ok(Parameters {
            m_r: self.get("m_r"),
            l_r: self.get("l_r"),
            h_r: self.get("h_r"),
            R_yy: self.get("R_yy"),
            R_yz: self.get("R_yz"),
            R_zz: self.get("R_zz"),
            C_r: self.get("C_r"),
            a_r: self.get("a_r"),
            m_f: self.get("m_f"),
            l_f: self.get("l_f"),
            h_f: self.get("h_f"),
            F_yy: self.get("F_yy"),
            F_yz: self.get("F_yz"),
            F_zz: self.get("F_zz"),
            C_f: self.get("C_f"),
            a_f: self.get("a_f"),
            c_w: self.get("c_w"),
            c_f: self.get("c_f"),
            lambda: self.get("lambda") * a,
            g: self.gravity()?,
        })
    }
}

/// A field as read from TOML or JSON.
enum Field {
    Number(f64),
    Text(String),
    Flag(bool),
    Other(String),
}

impl Field {
    fn describe(&self) -> String {
        match self {
            Field::Number(x) => x.to_string(),
            Field::Text(s) => format!("{s:?}"),
            Field::Flag(b) => b.to_string(),
            Field::Other(s) => s.clone(),
        }
    }
}
