//! Warnings for inputs that compute but describe no bicycle: a steering
//! axis at or past horizontal (often an angle in degrees typed into an SI
//! file), a trail longer than the wheelbase, a mass centre below the
//! ground, a part with inertia but no mass, and stability only at speeds
//! faster than sound. The numbers are still computed; each warning names
//! the parameter and the plausible range, so that a typo does not pass as a
//! result.
//!
//! The checks run in two steps: [`issues`] finds what is implausible as
//! small `Copy` values (no allocation: a map checks every design), and
//! [`Issue::warning`] words one for people.

use crate::form::Form;
use crate::generated::Parameters;
use crate::number::compact;
use crate::units::Units;
use crate::values::{Field, FormValues};
use arrayvec::ArrayVec;
use std::f64::consts::FRAC_PI_2;
use std::sync::OnceLock;

/// The speed of sound in air at 20 °C, m/s.
pub const SPEED_OF_SOUND: f64 = 343.0;

/// A part's radius of gyration beyond this many wheelbases means a mass
/// far too small for its inertia (a rider's is under half of one).
const GYRATION_WHEELBASES: f64 = 3.0;

/// Metres per inch.
const METRE_PER_INCH: f64 = 0.0254;

/// An input that is computable but implausible.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// The parameter (its field name in the file) or quantity concerned.
    pub subject: String,
    /// Its value, in the file's units.
    pub value: f64,
    /// The plausible range.
    pub plausible: String,
    /// What is implausible about it.
    pub message: String,
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} = {}: {} (plausible: {})",
            self.subject,
            compact(self.value),
            self.message,
            self.plausible
        )
    }
}

/// What kind of thing is implausible about a design.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// The steering axis at or past horizontal.
    PastHorizontal,
    /// The trail as long as the wheelbase or longer.
    LongTrail,
    /// A mass centre on or below the ground.
    BelowGround,
    /// A part with inertia but no mass.
    InertiaWithoutMass,
    /// Stable only faster than sound.
    FasterThanSound,
}

impl Kind {
    /// Every kind, in the order of [`Kinds`]' bits.
    pub const ALL: [Kind; 5] = [
        Kind::PastHorizontal,
        Kind::LongTrail,
        Kind::BelowGround,
        Kind::InertiaWithoutMass,
        Kind::FasterThanSound,
    ];

    /// Its name in machine-readable output.
    pub fn name(self) -> &'static str {
        match self {
            Kind::PastHorizontal => "past-horizontal",
            Kind::LongTrail => "long-trail",
            Kind::BelowGround => "below-ground",
            Kind::InertiaWithoutMass => "inertia-without-mass",
            Kind::FasterThanSound => "faster-than-sound",
        }
    }

    fn bit(self) -> u8 {
        1 << Kind::ALL
            .iter()
            .position(|k| *k == self)
            .expect("every kind is in ALL")
    }
}

/// A set of [`Kind`]s: what is implausible about one design of a map, in a byte.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Kinds(u8);

impl Kinds {
    /// Whether nothing is implausible.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Whether `kind` is in the set.
    pub fn contains(self, kind: Kind) -> bool {
        self.0 & kind.bit() != 0
    }

    /// The set with `kind` added.
    pub fn with(self, kind: Kind) -> Kinds {
        Kinds(self.0 | kind.bit())
    }

    /// The kinds in the set, in [`Kind::ALL`]'s order.
    pub fn iter(self) -> impl Iterator<Item = Kind> {
        Kind::ALL.into_iter().filter(move |k| self.contains(*k))
    }
}

impl FromIterator<Kind> for Kinds {
    fn from_iter<I: IntoIterator<Item = Kind>>(kinds: I) -> Kinds {
        kinds.into_iter().fold(Kinds::default(), Kinds::with)
    }
}

/// One implausible thing about a design, found without allocating; the
/// values are in the set's units (speeds in its table unit).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Issue {
    /// The steering axis at or past horizontal.
    PastHorizontal {
        /// The tilt's field and value.
        field: &'static str,
        /// Its value.
        value: f64,
        /// The units of the set.
        units: Units,
    },
    /// The trail as long as the wheelbase or longer.
    LongTrail {
        /// The trail's field.
        field: &'static str,
        /// The trail.
        value: f64,
        /// The wheelbase's field.
        wheelbase_field: &'static str,
        /// The wheelbase.
        wheelbase: f64,
        /// The units of the set.
        units: Units,
    },
    /// A mass centre on or below the ground.
    BelowGround {
        /// The field that sets the height.
        field: &'static str,
        /// Its value.
        value: f64,
        /// How far below, in the set's length unit.
        depth: f64,
        /// The condition of a plausible height.
        plausible: &'static str,
        /// The units of the set.
        units: Units,
    },
    /// A part with inertia but no mass, or too little for its inertia.
    InertiaWithoutMass {
        /// The mass's field.
        field: &'static str,
        /// The mass.
        value: f64,
        /// The inertia of the part that is largest for its mass.
        inertia: &'static str,
        /// Its value.
        inertia_value: f64,
        /// The radius of gyration it gives (infinite for no mass), length units.
        gyration: f64,
        /// The units of the set.
        units: Units,
    },
    /// Stable only faster than sound.
    FasterThanSound {
        /// The lowest stable speed, table units.
        value: f64,
        /// The units of the set.
        units: Units,
    },
}

/// What [`issues`] can find of one design: at most one issue of each part
/// of it.
pub type Issues = ArrayVec<Issue, 8>;

impl Issue {
    /// Its kind.
    pub fn kind(&self) -> Kind {
        match self {
            Issue::PastHorizontal { .. } => Kind::PastHorizontal,
            Issue::LongTrail { .. } => Kind::LongTrail,
            Issue::BelowGround { .. } => Kind::BelowGround,
            Issue::InertiaWithoutMass { .. } => Kind::InertiaWithoutMass,
            Issue::FasterThanSound { .. } => Kind::FasterThanSound,
        }
    }

    /// The warning in words.
    pub fn warning(&self) -> Warning {
        let warning = |subject: &str, value: f64, plausible: String, message: String| Warning {
            subject: subject.to_owned(),
            value,
            plausible,
            message,
        };
        match *self {
            Issue::PastHorizontal { field, value, units } => {
                let limit = units.half_turn() / 2.0;
                let mut message = format!(
                    "the steering axis is at or past horizontal ({:.1} degrees from the vertical)",
                    (value * units.angle_factor()).to_degrees()
                );
                if units == Units::Si {
                    message += "; an angle in degrees? SI files take radians";
                }
                let plausible = format!("-{limit:.4} < {field} < {limit:.4} {}", units.angle());
                warning(field, value, plausible, message)
            }
            Issue::LongTrail {
                field,
                value,
                wheelbase_field,
                wheelbase,
                units,
            } => warning(
                field,
                value,
                format!("|{field}| < {wheelbase_field} = {}", compact(wheelbase)),
                format!(
                    "the trail is as long as the wheelbase or longer ({} {})",
                    compact(value),
                    length_unit(units)
                ),
            ),
            Issue::BelowGround {
                field,
                value,
                depth,
                plausible,
                units,
            } => warning(
                field,
                value,
                format!("{plausible} (z is down in the benchmark form, heights are up otherwise)"),
                // `depth == 0.0`, not a pattern: -0.0 must match too.
                match depth == 0.0 {
                    true => "a mass centre on the ground".to_owned(),
                    false => format!(
                        "a mass centre {} {} below the ground",
                        compact(depth),
                        length_unit(units)
                    ),
                },
            ),
            Issue::InertiaWithoutMass {
                field,
                value,
                inertia,
                inertia_value,
                gyration,
                units,
            } => {
                let with = format!("{inertia} = {}", compact(inertia_value));
                // A mass of 1e-308 makes the radius overflow: no number is printed then.
                let radius = match gyration.is_finite() {
                    true => format!(
                        "a radius of gyration of {} {}",
                        compact(gyration),
                        length_unit(units)
                    ),
                    false => "a radius of gyration beyond floating point".to_owned(),
                };
                let message = match value == 0.0 {
                    true => format!("a body with inertia ({with}) but no mass"),
                    false => format!(
                        "a body with almost no mass for its inertia ({with} with {field} = {}: {radius}, more \
                         than {GYRATION_WHEELBASES} wheelbases)",
                        compact(value)
                    ),
                };
                let plausible = format!(
                    "{field} > 0 when {inertia} is not zero, the radius of gyration under {GYRATION_WHEELBASES} wheelbases"
                );
                warning(field, value, plausible, message)
            }
            Issue::FasterThanSound { value, units } => warning(
                "stable speeds",
                value,
                format!(
                    "below the speed of sound, {:.0} {}",
                    sound(units) / units.table_speed_factor(),
                    units.table_speed()
                ),
                "the bicycle is stable only faster than sound, where a model without air means nothing"
                    .into(),
            ),
        }
    }
}

/// The fields that play each role in a form, found once per form.
struct Roles {
    tilt: Field,
    trail: Field,
    wheelbase: Field,
    /// Each part's mass and inertias, each inertia with the power of
    /// length it carries beyond mass (2; 1 for a wheel's inertia over radius).
    parts: ArrayVec<(Field, ArrayVec<(Field, i32), 4>), 4>,
    /// The fields that set the two mass centres' heights (the benchmark's
    /// `z`, down), with the condition of a plausible height.
    heights: [(Field, &'static str); 2],
}

fn roles(form: Form) -> &'static Roles {
    static ROLES: OnceLock<[Roles; 3]> = OnceLock::new();
    let all = ROLES.get_or_init(|| [Form::AppendixB, Form::Tensor, Form::Benchmark].map(resolve));
    match form {
        Form::AppendixB => &all[0],
        Form::Tensor => &all[1],
        Form::Benchmark => &all[2],
    }
}

/// The roles of `form`'s fields by name.
fn resolve(form: Form) -> Roles {
    let field = |name: &str| form.field(name).expect("a role names a field of its form");
    let (names, parts): ([&str; 3], &[(&str, &[&str])]) = match form {
        Form::AppendixB => (
            ["lambda", "c_f", "c_w"],
            &[
                ("m_r", &["R_yp", "R_zp", "Cr_over_ar"]),
                ("m_f", &["F_yp", "F_zp", "Cf_over_af"]),
            ],
        ),
        Form::Tensor => (
            ["lambda", "c_f", "c_w"],
            &[
                ("m_r", &["R_yy", "R_yz", "R_zz", "C_r"]),
                ("m_f", &["F_yy", "F_yz", "F_zz", "C_f"]),
            ],
        ),
        Form::Benchmark => (
            ["lam", "c", "w"],
            &[
                ("mR", &["IRxx", "IRyy"]),
                ("mB", &["IBxx", "IByy", "IBzz", "IBxz"]),
                ("mH", &["IHxx", "IHyy", "IHzz", "IHxz"]),
                ("mF", &["IFxx", "IFyy"]),
            ],
        ),
    };
    let heights = match form {
        Form::Benchmark => [(field("zB"), "zB < 0"), (field("zH"), "zH < 0")],
        Form::Tensor => [(field("h_r"), "h_r > 0"), (field("h_f"), "h_f > 0")],
        // The front height is derived: (c_f + d) sin(lambda) + u cos(lambda).
        Form::AppendixB => [
            (field("h_r"), "h_r > 0"),
            (field("u"), "(c_f + d) sin(lambda) + u cos(lambda) > 0"),
        ],
    };
    Roles {
        tilt: field(names[0]),
        trail: field(names[1]),
        wheelbase: field(names[2]),
        parts: parts
            .iter()
            .map(|(mass, inertias)| {
                let power = |i: &str| if i.contains("_over_a") { 1 } else { 2 };
                (
                    field(mass),
                    inertias.iter().map(|i| (field(i), power(i))).collect(),
                )
            })
            .collect(),
        heights,
    }
}

fn length_unit(units: Units) -> &'static str {
    match units {
        Units::Thesis => "in",
        Units::Si => "m",
    }
}

/// What is implausible about the design of `values` (validated) whose
/// Hand parameters are `p`, without allocating.
pub fn issues(values: &FormValues, p: &Parameters) -> Issues {
    let (form, units) = (values.form(), values.units());
    let r = roles(form);
    let mut out = Issues::new();
    if p.lambda.abs() >= FRAC_PI_2 {
        out.push(Issue::PastHorizontal {
            field: r.tilt.name(),
            value: values.get(r.tilt),
            units,
        });
    }
    let (trail, wheelbase) = (values.get(r.trail), values.get(r.wheelbase));
    if trail.abs() >= wheelbase {
        out.push(Issue::LongTrail {
            field: r.trail.name(),
            value: trail,
            wheelbase_field: r.wheelbase.name(),
            wheelbase,
            units,
        });
    }
    for ((field, plausible), height) in r.heights.into_iter().zip(heights(values, p)) {
        // A mass centre on the ground is no more a bicycle's than one under it.
        if height <= 0.0 {
            out.push(Issue::BelowGround {
                field: field.name(),
                value: values.get(field),
                depth: -height,
                plausible,
                units,
            });
        }
    }
    let limit = GYRATION_WHEELBASES * wheelbase;
    for (mass, inertias) in &r.parts {
        let m = values.get(*mass);
        // The radius of gyration of each inertia: sqrt(I/m), or (C/a)/m for
        // a wheel's inertia over its radius (a wheel's is about its radius).
        let gyration = |&(i, power): &(Field, i32)| {
            let ratio = values.get(i).abs() / m;
            (i, if power == 2 { ratio.sqrt() } else { ratio })
        };
        let worst = inertias
            .iter()
            .filter(|(i, _)| values.get(*i) != 0.0)
            .map(gyration)
            // The largest, the first of equals (every one is infinite without mass).
            .fold(None, |best: Option<(Field, f64)>, x| match best {
                Some(b) if b.1 >= x.1 => Some(b),
                _ => Some(x),
            });
        if let Some((i, k)) = worst.filter(|w| w.1 > limit) {
            out.push(Issue::InertiaWithoutMass {
                field: mass.name(),
                value: m,
                inertia: i.name(),
                inertia_value: values.get(i),
                gyration: k,
                units,
            });
        }
    }
    out
}

/// The mass centres' heights, up (Hand's heights are up, the benchmark's z
/// is down).
fn heights(values: &FormValues, p: &Parameters) -> [f64; 2] {
    let r = roles(values.form());
    match values.form() {
        Form::Benchmark => r.heights.map(|(f, _)| -values.get(f)),
        _ => [p.h_r, p.h_f],
    }
}

/// The warnings for a validated set's values and its Hand parameters.
pub fn parameters(values: &FormValues, p: &Parameters) -> Vec<Warning> {
    issues(values, p).iter().map(Issue::warning).collect()
}

/// The speed of sound in `units`' base speed unit.
fn sound(units: Units) -> f64 {
    match units {
        Units::Si => SPEED_OF_SOUND,
        Units::Thesis => SPEED_OF_SOUND / METRE_PER_INCH,
    }
}

/// The issue when the lowest stable speed `low` (base units) is faster
/// than sound: a model without air or flexible bodies says nothing about it.
pub fn faster_than_sound(low: f64, units: Units) -> Option<Issue> {
    (low >= sound(units)).then(|| Issue::FasterThanSound {
        value: low / units.table_speed_factor(),
        units,
    })
}

/// [`faster_than_sound`] in words.
pub fn lowest_stable_speed(low: f64, units: Units) -> Option<Warning> {
    faster_than_sound(low, units).map(|i| i.warning())
}
