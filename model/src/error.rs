//! What can be wrong with a parameter set, and where in its file.

use crate::number::compact;
use crate::units::Units;
use std::fmt;

/// A line and column in a file, both counted from 1 (columns in characters).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Position {
    /// Line, from 1.
    pub line: usize,
    /// Column in characters, from 1.
    pub column: usize,
}

impl Position {
    /// The position of byte `offset` of `text`.
    pub fn of_offset(text: &str, offset: usize) -> Position {
        let mut end = offset.min(text.len());
        while !text.is_char_boundary(end) {
            end -= 1;
        }
        let before = &text[..end];
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        Position {
            line: before.matches('\n').count() + 1,
            column: before[line_start..].chars().count() + 1,
        }
    }
}

impl fmt::Display for Position {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.column)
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
    /// Values the basic model cannot represent (extra bodies, sideways
    /// offsets, wheels that are not axisymmetric).
    #[error("the basic bicycle model cannot represent {reason}")]
    Unsupported {
        /// The fields.
        fields: Vec<String>,
        /// What each is, and how to drop them.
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
    /// A number literal beyond the range of a 64-bit float.
    #[error("field {field}: {text} is beyond the range of a 64-bit float (about 1.8e308)")]
    OutOfRange {
        /// The field.
        field: String,
        /// The literal.
        text: String,
    },
    /// A BicycleParameters uncertainty (after `+/-`) is not a finite number.
    #[error("field {field}: expected a finite number after +/-, found {found:?}")]
    BadUncertainty {
        /// The field.
        field: String,
        /// What was there.
        found: String,
    },
    /// A standard deviation (`+/-`, or in the `sigma` table or object) is
    /// negative, not finite, or not a number.
    #[error("sigma of {field}: expected a finite number >= 0, found {found}")]
    BadSigma {
        /// The parameter it is for.
        field: String,
        /// What was there.
        found: String,
    },
    /// A value is NaN or infinite.
    #[error("field {field}: value {} is not finite", compact(*.value))]
    NotFinite {
        /// The field.
        field: String,
        /// The value.
        value: f64,
    },
    /// A mass or inertia is negative.
    #[error("field {field}: {what} must not be negative, got {}", compact(*.value))]
    Negative {
        /// The field.
        field: String,
        /// Mass, inertia...
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A length that must be positive is not.
    #[error("field {field}: {what} must be positive, got {}", compact(*.value))]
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
    #[error("field {field}: {part} inertia: {detail}")]
    NotSemidefinite {
        /// Which part.
        part: &'static str,
        /// The off-diagonal component that is too large.
        field: String,
        /// The failed condition.
        detail: String,
    },
    /// An angle beyond half a turn either way (180 degrees, pi radians).
    #[error("{}", angle_message(.field, *.value, *.units))]
    Angle {
        /// The field.
        field: String,
        /// The value.
        value: f64,
        /// The units of the set.
        units: Units,
    },
    /// A form that needs `units` does not say which.
    #[error(
        "field units: missing; the {form} form needs units = \"thesis\" (lbm, in, degrees) or units = \"si\" \
         (kg, m, radians)"
    )]
    NoUnits {
        /// The form.
        form: &'static str,
    },
    /// `units` or `form` has an unknown value.
    #[error("field {field}: {found} is not one of {allowed}")]
    BadChoice {
        /// `units` or `form`.
        field: &'static str,
        /// What was found.
        found: String,
        /// The allowed values.
        allowed: &'static str,
    },
    /// A key is given twice.
    #[error("field {field}: given twice (first at {first})")]
    Duplicate {
        /// The key.
        field: String,
        /// Where it was first given.
        first: Position,
    },
    /// The coefficients of the equations are not finite.
    #[error("{}", overflow_message(.coefficient, *.value, .causes))]
    Overflow {
        /// The first coefficient that is not finite.
        coefficient: String,
        /// Its value.
        value: f64,
        /// The inputs that make it so (empty when no few of them do).
        causes: Vec<(String, f64)>,
    },
    /// The file is not valid TOML, JSON or BicycleParameters text.
    #[error("{message}")]
    Syntax {
        /// The parser's message.
        message: String,
    },
    /// The file is larger than any parameter file.
    #[error("larger than {limit} bytes: not a parameter file")]
    TooLarge {
        /// The limit.
        limit: u64,
    },
    /// Reading the file failed.
    #[error("cannot read {path}: {message}")]
    Io {
        /// The path.
        path: String,
        /// Why.
        message: String,
        /// The kind of failure (not found, permission denied, ...).
        kind: std::io::ErrorKind,
    },
    /// An error in a file, with where it is.
    #[error("{file}{}: {error}", .position.map(|p| format!(":{p}")).unwrap_or_default())]
    InFile {
        /// The file name.
        file: String,
        /// The line and column, when the error is about one place.
        position: Option<Position>,
        /// The error.
        error: Box<ParameterError>,
    },
}

fn plural(v: &[String]) -> &'static str {
    if v.len() == 1 {
        ""
    } else {
        "s"
    }
}

/// Why an angle is refused, and the same direction within half a turn.
fn angle_message(field: &str, value: f64, units: Units) -> String {
    let (half, unit) = (units.half_turn(), units.angle());
    let turn = 2.0 * half;
    // Rounded for the message: 359.6 - 360 is -0.39999999999997726.
    let same = value - turn * ((value + half) / turn).floor();
    let same = (same * 1e9).round() / 1e9;
    let mut out = format!(
        "field {field}: {} {unit} is beyond half a turn; angles are given from -{} to {} {unit} \
         (the same direction: {})",
        compact(value),
        compact(half),
        compact(half),
        compact(same)
    );
    if units == Units::Si && value.abs() <= 360.0 {
        out += "; an angle in degrees? SI files take radians";
    }
    out
}

fn overflow_message(coefficient: &str, value: f64, causes: &[(String, f64)]) -> String {
    let at = format!(
        "the equations' coefficients overflow ({coefficient} = {})",
        compact(value)
    );
    if causes.is_empty() {
        return format!("{at}: the parameters' magnitudes combine beyond floating point");
    }
    let list: Vec<String> = causes
        .iter()
        .map(|(k, v)| format!("{k} = {}", compact(*v)))
        .collect();
    format!(
        "field{} {}: {at}; with {} of ordinary size they are finite: no bicycle has such values",
        plural(&list),
        list.join(", "),
        if causes.len() == 1 { "it" } else { "them" }
    )
}

impl ParameterError {
    /// The field the error is about, if it is about one.
    pub fn field(&self) -> Option<&str> {
        use ParameterError as E;
        match self {
            E::Unknown { fields, .. } | E::Unsupported { fields, .. } => fields.first().map(String::as_str),
            E::NotANumber { field, .. }
            | E::OutOfRange { field, .. }
            | E::BadUncertainty { field, .. }
            | E::NotFinite { field, .. }
            | E::Angle { field, .. }
            | E::Negative { field, .. }
            | E::NotPositive { field, .. }
            | E::NotSemidefinite { field, .. }
            | E::Duplicate { field, .. } => Some(field),
            E::BadChoice { field, .. } => Some(field),
            E::NoUnits { .. } => Some("units"),
            E::Overflow { causes, .. } => causes.first().map(|c| c.0.as_str()),
            E::InFile { error, .. } => error.field(),
            E::Missing { .. }
            | E::AllZero { .. }
            | E::Syntax { .. }
            | E::TooLarge { .. }
            | E::Io { .. }
            | E::BadSigma { .. } => None,
        }
    }
}
