//! One design of a map or an optimisation: its values converted by the
//! template, its coefficients, and the closed-form analysis
//! ([`whipple_model::hurwitz::analyse`], the one stability kernel), reduced
//! to the numbers a map colours by; with a [`Scope`] of speeds, also how
//! fast it settles there ([`crate::settling`]). Each design is also checked
//! for what is implausible about it ([`whipple_model::plausibility`]), as
//! `stability` checks its one design.

use crate::settling::{settling, Scope, Settling};
use whipple_model::design::Design;
use whipple_model::hurwitz::{analyse, Hurwitz};
use whipple_model::plausibility::{self, Issues, Kinds};
use whipple_model::system::SpeedModel;
use whipple_model::values::{FormValues, Template, Violation};

/// Why a design has no analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Blank {
    /// A value is out of its range (a negative mass, a tensor that is not
    /// physical).
    Invalid(Violation),
    /// The coefficients overflow the arithmetic.
    Overflow,
    /// The eigenvalues at this speed (base units) cannot be computed (the
    /// system is not finite there, or no iteration converged).
    NoEigenvalues(f64),
}

impl std::fmt::Display for Blank {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Blank::Invalid(v) => v.fmt(f),
            Blank::Overflow => f.write_str("the coefficients overflow the arithmetic"),
            Blank::NoEigenvalues(v) => write!(f, "no eigenvalues at speed {v} (base units)"),
        }
    }
}

/// The model of the design with `values`.
fn speed_model(template: &Template, values: &FormValues) -> Result<SpeedModel, Blank> {
    model_of(&template.design(values).map_err(Blank::Invalid)?)
}

/// The coefficients of `design` as polynomials in the speed.
fn model_of(design: &Design) -> Result<SpeedModel, Blank> {
    design.speed_model().map_err(|_| Blank::Overflow)
}

/// One design analysed: its model, the closed-form analysis, and what is
/// implausible about it (its parameters, and stability only faster than sound).
#[derive(Clone, Debug, PartialEq)]
pub struct Analysed {
    /// The coefficients as polynomials in the speed.
    pub model: SpeedModel,
    /// The closed-form analysis.
    pub hurwitz: Hurwitz,
    /// What is implausible about it.
    pub issues: Issues,
}

impl Analysed {
    /// The kinds of [`Analysed::issues`].
    pub fn implausible(&self) -> Kinds {
        self.issues.iter().map(|i| i.kind()).collect()
    }
}

/// The model of the design with `values`, its analysis and its issues.
pub fn analyse_model(template: &Template, values: &FormValues) -> Result<Analysed, Blank> {
    let design = template.design(values).map_err(Blank::Invalid)?;
    let model = model_of(&design)?;
    let hurwitz = analyse(&model);
    let mut issues = plausibility::issues(values, &design.hand);
    let lowest = hurwitz.intervals.first().map(|iv| iv.low);
    if let Some(i) = lowest.and_then(|v| plausibility::faster_than_sound(v, values.units())) {
        // At most five issues of the parameters: there is room.
        issues.push(i);
    }
    Ok(Analysed {
        model,
        hurwitz,
        issues,
    })
}

/// The analysis of the design with `values` (without moving its model
/// about: this is the Monte Carlo kernel's inner step).
pub fn analyse_values(template: &Template, values: &FormValues) -> Result<Hurwitz, Blank> {
    speed_model(template, values).map(|model| analyse(&model))
}

/// What a map keeps of one design's analysis (speeds in base units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// The lowest stable speed: the low end of the first stable interval.
    pub lowest: Option<f64>,
    /// The total length of the stable speeds up to the width's limit.
    pub width: f64,
    /// The weave speed: the lowest stabilizing oscillatory crossing.
    pub weave: Option<f64>,
    /// The capsize speed: the lowest destabilizing real crossing.
    pub capsize: Option<f64>,
    /// How fast it settles within the scope, when one was given.
    pub settling: Option<Settling>,
    /// What is implausible about it (empty for a plausible design).
    pub implausible: Kinds,
}

impl Summary {
    /// The summary of `h`, the width counted up to `limit` (so that an
    /// interval open to infinity has a finite width).
    pub fn of(h: &Hurwitz, limit: f64) -> Summary {
        let width = h
            .intervals
            .iter()
            .map(|iv| (iv.high.unwrap_or(limit).min(limit) - iv.low).max(0.0))
            .sum();
        Summary {
            lowest: h.intervals.first().map(|iv| iv.low),
            width,
            weave: h.weave_speed(),
            capsize: h.capsize_speed(),
            settling: None,
            implausible: Kinds::default(),
        }
    }

    /// The summary of the design `a`, with how fast it settles within
    /// `scope` when given.
    pub fn with_scope(a: &Analysed, limit: f64, scope: Option<Scope>) -> Outcome {
        let settling = match scope {
            None => None,
            Some(scope) => Some(
                settling(&a.model, &a.hurwitz, scope)
                    .map_err(|e| Blank::NoEigenvalues(failed_at(e, scope)))?,
            ),
        };
        Ok(Summary {
            settling,
            implausible: a.implausible(),
            ..Summary::of(&a.hurwitz, limit)
        })
    }
}

/// The speed an eigenvalue failure names, else the scope's first.
fn failed_at(e: whipple_model::system::SystemError, scope: Scope) -> f64 {
    use whipple_model::system::SystemError as E;
    match (e, scope) {
        (E::NoConvergence { speed } | E::NonFiniteAtSpeed { speed }, _) => speed,
        (_, Scope::At(v) | Scope::Over { low: v, .. }) => v,
    }
}

/// One cell of a map, or one design of an optimisation.
pub type Outcome = Result<Summary, Blank>;

/// The outcome of the design with `values`, widths counted up to `limit`,
/// how fast it settles within `scope` when given.
pub fn evaluate(template: &Template, values: &FormValues, limit: f64, scope: Option<Scope>) -> Outcome {
    Summary::with_scope(&analyse_model(template, values)?, limit, scope)
}

/// What a metric's values are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// A speed (base units).
    Speed,
    /// A time in seconds.
    Time,
    /// A rate in 1/s.
    Rate,
}

/// What a map shows of each design.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Metric {
    /// The lowest stable speed.
    MinStableSpeed,
    /// The total width of the stable speeds up to the limit.
    StableWidth,
    /// The weave speed.
    Weave,
    /// The capsize speed.
    Capsize,
    /// The time to half amplitude of the least damped mode at the scope's
    /// speed, or the longest over its range; none unless stable throughout.
    SettlingTime,
    /// The largest real part of the eigenvalues at the scope's speed, or
    /// the largest over its range (stable or not).
    MaxRealPart,
}

impl Metric {
    /// Every metric.
    pub const ALL: [Metric; 6] = [
        Metric::MinStableSpeed,
        Metric::StableWidth,
        Metric::Weave,
        Metric::Capsize,
        Metric::SettlingTime,
        Metric::MaxRealPart,
    ];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Metric::MinStableSpeed => "min-stable-speed",
            Metric::StableWidth => "stable-width",
            Metric::Weave => "weave",
            Metric::Capsize => "capsize",
            Metric::SettlingTime => "settling-time",
            Metric::MaxRealPart => "max-real-part",
        }
    }

    /// Whether it is measured within a [`Scope`] of speeds (the settling
    /// metrics), rather than over every speed (the speed metrics).
    pub fn needs_scope(self) -> bool {
        self.quantity() != Quantity::Speed
    }

    /// What its values are.
    pub fn quantity(self) -> Quantity {
        match self {
            Metric::SettlingTime => Quantity::Time,
            Metric::MaxRealPart => Quantity::Rate,
            _ => Quantity::Speed,
        }
    }

    /// What it is, for a colour bar's label.
    pub fn describe(self) -> &'static str {
        match self {
            Metric::MinStableSpeed => "lowest stable speed",
            Metric::StableWidth => "width of the stable speeds",
            Metric::Weave => "weave speed",
            Metric::Capsize => "capsize speed",
            Metric::SettlingTime => "time to half amplitude",
            Metric::MaxRealPart => "largest real part",
        }
    }

    /// The value of a summary (base units), `None` where it has none (never
    /// stable, no crossing of that kind, not stable throughout the scope, no
    /// scope given). A design that is never stable has no stable width to
    /// show either.
    pub fn value(self, s: &Summary) -> Option<f64> {
        match self {
            Metric::MinStableSpeed => s.lowest,
            Metric::StableWidth => s.lowest.map(|_| s.width),
            Metric::Weave => s.weave,
            Metric::Capsize => s.capsize,
            Metric::SettlingTime => s.settling.and_then(|t| t.time_to_half()),
            Metric::MaxRealPart => s.settling.map(|t| t.max_real_part),
        }
    }
}
