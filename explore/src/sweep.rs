//! What to vary: `PARAM=FROM:TO:N` (a map's axis) and `PARAM=LO:HI` (an
//! optimisation's bounds), by the names of the base set's form.

use whipple_model::form::Form;
use whipple_model::number::compact;
use whipple_model::params::{ParameterError, ParameterSet};
use whipple_model::units::Units;
use whipple_model::values::{Field, Template};

/// Most values along one axis of a map.
pub const MAX_STEPS: usize = 2000;

/// What is wrong with a range on the command line; `option` names it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SpecError {
    /// Not of the form `PARAM=FROM:TO:N` or `PARAM=LO:HI`.
    #[error("{option} {text:?}: expected {shape}, e.g. {example}")]
    Shape {
        /// The option.
        option: String,
        /// What was given.
        text: String,
        /// `PARAM=FROM:TO:N` or `PARAM=LO:HI`.
        shape: &'static str,
        /// An example.
        example: &'static str,
    },
    /// The parameter is not one of the form's.
    #[error("{option}: {error}")]
    Parameter {
        /// The option.
        option: String,
        /// The unknown-field error, listing the valid names.
        error: ParameterError,
    },
    /// A parameter the model ties to another.
    #[error("{option}: {field} is fixed equal to {tied} (a knife-edge wheel is axisymmetric); vary {tied}")]
    Tied {
        /// The option.
        option: String,
        /// The tied field.
        field: &'static str,
        /// The field it equals.
        tied: &'static str,
    },
    /// A number in the range is wrong.
    #[error("{option} {text:?}: {part} {found:?} {problem}")]
    Number {
        /// The option.
        option: String,
        /// What was given.
        text: String,
        /// FROM, TO, N, LO or HI.
        part: &'static str,
        /// What was found there.
        found: String,
        /// What is wrong with it.
        problem: String,
    },
    /// The same parameter twice.
    #[error("{option}: {field} is varied twice")]
    Twice {
        /// The option of the second.
        option: String,
        /// The field.
        field: &'static str,
    },
}

/// One axis of a map: `steps` values evenly from `from` to `to`, both included.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sweep {
    /// The parameter.
    pub field: Field,
    /// First value (the form's units).
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// How many values, at least 2.
    pub steps: usize,
}

impl Sweep {
    /// The `i`-th value, `0 <= i < steps`.
    pub fn value(&self, i: usize) -> f64 {
        let t = i as f64 / (self.steps - 1) as f64;
        // The last value is `to` exactly, not `from + (to - from)` rounded.
        if i + 1 == self.steps {
            self.to
        } else {
            self.from + (self.to - self.from) * t
        }
    }

    /// The fraction of the way from `from` to `to` that `v` is.
    pub fn fraction(&self, v: f64) -> f64 {
        (v - self.from) / (self.to - self.from)
    }

    /// Parses `PARAM=FROM:TO:N` given to `option`.
    pub fn parse(option: &str, text: &str, template: &Template) -> Result<Sweep, SpecError> {
        let shape = Shape {
            text: "PARAM=FROM:TO:N",
            example: "c_f=-2:4:200",
            ends: ("FROM", "TO"),
        };
        let (bounds, parts, number) = range(option, text, template, shape)?;
        let steps = parts[2]
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|n| (2..=MAX_STEPS).contains(n))
            .ok_or_else(|| {
                number.error(
                    "N",
                    parts[2],
                    format!("is not a whole number from 2 to {MAX_STEPS}"),
                )
            })?;
        Ok(Sweep {
            field: bounds.field,
            from: bounds.low,
            to: bounds.high,
            steps,
        })
    }
}

/// Bounds of one parameter in an optimisation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// The parameter.
    pub field: Field,
    /// Lowest value (the form's units).
    pub low: f64,
    /// Highest value.
    pub high: f64,
}

impl Bounds {
    /// Parses `PARAM=LO:HI` given to `option`.
    pub fn parse(option: &str, text: &str, template: &Template) -> Result<Bounds, SpecError> {
        let shape = Shape {
            text: "PARAM=LO:HI",
            example: "k_psi=-2000:0",
            ends: ("LO", "HI"),
        };
        range(option, text, template, shape).map(|r| r.0)
    }
}

/// The name before `=` of a range (all of it when there is no `=`).
pub fn name_of(range: &str) -> &str {
    range.split_once('=').map_or(range, |(name, _)| name).trim()
}

/// The set to vary `names` in: `set` itself when its form has them all;
/// otherwise, when Hand's tensor form has them all, `set` re-expressed in
/// it (exactly: the tensor form is Hand's parameters), with a note that
/// says so. Otherwise `set`, whose template then names the unknown one.
/// (No set can be re-expressed in the benchmark form: Hand's two parts do
/// not determine the benchmark's four bodies.)
pub fn in_form_for(
    set: &ParameterSet,
    names: &[&str],
) -> Result<(ParameterSet, Option<String>), ParameterError> {
    let has_all = |form: Form| names.iter().all(|n| form.field(n).is_some());
    if has_all(set.form) || !has_all(Form::Tensor) {
        return Ok((set.clone(), None));
    }
    let foreign: Vec<&str> = names
        .iter()
        .copied()
        .filter(|n| set.form.field(n).is_none())
        .collect();
    let note = format!(
        "{} {} of the tensor form: the {} set is varied re-expressed in that form (Hand's parameters, exactly), \
         every other value held as a tensor component",
        foreign.join(", "),
        if foreign.len() == 1 { "is a parameter" } else { "are parameters" },
        set.form.name()
    );
    Ok((
        ParameterSet::from_design(&set.to_design()?, set.units),
        Some(note),
    ))
}

/// An error that none of `fields` repeats an earlier one, for `option`.
pub fn distinct(option: &str, fields: &[Field]) -> Result<(), SpecError> {
    for (i, f) in fields.iter().enumerate() {
        if fields[..i].contains(f) {
            return Err(SpecError::Twice {
                option: option.into(),
                field: f.name(),
            });
        }
    }
    Ok(())
}

/// The form of a range on the command line.
#[derive(Clone, Copy)]
struct Shape {
    /// `PARAM=LO:HI` or the like: as many parts after `=` as it has.
    text: &'static str,
    /// An example.
    example: &'static str,
    /// The names of the first two parts, low then high.
    ends: (&'static str, &'static str),
}

/// The field named before `=` and the bounds given by the first two parts
/// after it, with all the parts and a reader of the rest.
fn range<'a>(
    option: &'a str,
    text: &'a str,
    template: &Template,
    shape: Shape,
) -> Result<(Bounds, Vec<&'a str>, Numbers<'a>), SpecError> {
    let wrong = || SpecError::Shape {
        option: option.into(),
        text: text.into(),
        shape: shape.text,
        example: shape.example,
    };
    let (name, rest) = text.split_once('=').ok_or_else(wrong)?;
    let parts: Vec<&str> = rest.split(':').collect();
    if parts.len() != shape.text.matches(':').count() + 1 || name.trim().is_empty() {
        return Err(wrong());
    }
    let name = name.trim();
    let field = template.field(name).map_err(|error| SpecError::Parameter {
        option: option.into(),
        error,
    })?;
    if let Some(tied) = tied(name) {
        return Err(SpecError::Tied {
            option: option.into(),
            field: field.name(),
            tied,
        });
    }
    let number = Numbers { option, text };
    let low = number.finite(shape.ends.0, parts[0])?;
    let high = number.finite(shape.ends.1, parts[1])?;
    number.ordered(shape.ends.1, parts[1], low, high)?;
    if template.form().angles().contains(&field.name()) {
        let units = template.units();
        for (part, found, v) in [(shape.ends.0, parts[0], low), (shape.ends.1, parts[1], high)] {
            number.within_half_turn(part, found, v, units)?;
        }
    }
    Ok((Bounds { field, low, high }, parts, number))
}

/// The benchmark's wheel inertias about the vertical equal those about the
/// forward axis: they are not parameters of their own.
fn tied(name: &str) -> Option<&'static str> {
    match name {
        "IRzz" => Some("IRxx"),
        "IFzz" => Some("IFxx"),
        _ => None,
    }
}

/// Reads the numbers of one option's text.
struct Numbers<'a> {
    option: &'a str,
    text: &'a str,
}

impl Numbers<'_> {
    fn error(&self, part: &'static str, found: &str, problem: String) -> SpecError {
        SpecError::Number {
            option: self.option.into(),
            text: self.text.into(),
            part,
            found: found.trim().into(),
            problem,
        }
    }

    fn finite(&self, part: &'static str, found: &str) -> Result<f64, SpecError> {
        found
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| self.error(part, found, "is not a finite number".into()))
    }

    /// An error unless the angle `v` is within half a turn either way, as
    /// every angle of a parameter set is.
    fn within_half_turn(
        &self,
        part: &'static str,
        found: &str,
        v: f64,
        units: Units,
    ) -> Result<(), SpecError> {
        let half = units.half_turn();
        if v.abs() <= half {
            return Ok(());
        }
        Err(self.error(
            part,
            found,
            format!(
                "is beyond half a turn: angles are given from -{} to {} {}",
                compact(half),
                compact(half),
                units.angle()
            ),
        ))
    }

    /// An error unless `low < high` (`found` is the text of `high`).
    fn ordered(&self, part: &'static str, found: &str, low: f64, high: f64) -> Result<(), SpecError> {
        if high > low && (high - low).is_finite() {
            return Ok(());
        }
        Err(self.error(
            part,
            found,
            format!("must be above {} (and the span finite)", compact(low)),
        ))
    }
}
