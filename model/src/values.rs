//! A parameter set's values as a fixed array in its form's order, the
//! range rules of each form as data, and the arithmetic from a form's
//! values to Hand's parameters: the one conversion that both the validated
//! path ([`crate::params::ParameterSet::convert`]) and the per-design fast
//! path ([`Template`], for maps and optimisation) run.
//!
//! The array holds the form's required fields in [`Form::required`]'s
//! order, then its optional ones in [`Form::optional`]'s order, absent
//! optional fields at their defaults (`g` the units' gravity, the additions
//! zero). A [`Template`] is a set validated once with full error messages;
//! a design with some values changed then costs the range rules (no
//! allocation: a failed rule is a [`Violation`] naming the field by a
//! `&'static str`) and the arithmetic.

use crate::design::{Augmentation, Design};
use crate::error::ParameterError;
use crate::form::Form;
use crate::generated::Parameters;
use crate::number::compact;
use crate::scalar::{Dual, Scalar};
use crate::units::Units;
use arrayvec::ArrayVec;

/// Most fields a form has: the benchmark's 25 required and 9 optional.
pub const MAX_FIELDS: usize = 34;

/// The number of Hand's parameters ([`Parameters`]' fields).
pub const HAND_PARAMETERS: usize = 20;

/// A field of a form: its position in the form's array.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Field {
    index: usize,
    name: &'static str,
}

impl Field {
    /// The name, as parameter files spell it.
    pub fn name(self) -> &'static str {
        self.name
    }
}

impl Form {
    /// Every field name: required, then optional.
    pub fn fields(self) -> impl Iterator<Item = &'static str> {
        self.required().iter().chain(self.optional()).copied()
    }

    /// The field called `name`, if the form has one.
    pub fn field(self, name: &str) -> Option<Field> {
        self.fields()
            .enumerate()
            .find(|(_, n)| *n == name)
            .map(|(index, name)| Field { index, name })
    }
}

/// A range rule of a form, by field names.
#[derive(Clone, Copy, Debug)]
enum Rule {
    /// Each field `>= 0`.
    NonNegative(&'static [&'static str], &'static str),
    /// The field `> 0`.
    Positive(&'static str, &'static str),
    /// Not every one of the fields zero (a part needs mass or inertia).
    NotAllZero(&'static str, &'static [&'static str]),
    /// `[xx, xz, zz]` of a part's tensor positive semidefinite (its
    /// diagonal is checked non-negative before).
    Semidefinite(&'static str, [&'static str; 3]),
    /// Each field an angle from -180 to 180 degrees (-pi to pi radians):
    /// one direction has one value, so that a warning about it (past
    /// horizontal) and a range over it mean what they say.
    Angle(&'static [&'static str]),
}

const GRAVITY: Rule = Rule::Positive("g", "gravitational acceleration");

const APPENDIX_B_RULES: &[Rule] = &[
    GRAVITY,
    Rule::Angle(Form::AppendixB.angles()),
    Rule::NonNegative(&["m_r", "m_f"], "a mass"),
    Rule::NonNegative(&["R_yp", "R_zp", "F_yp", "F_zp"], "a principal inertia"),
    Rule::NonNegative(&["Cr_over_ar", "Cf_over_af"], "a wheel inertia over radius"),
    Rule::Positive("c_w", "the wheelbase"),
    Rule::NotAllZero("rear", &["m_r", "R_yp", "R_zp"]),
    Rule::NotAllZero("front", &["m_f", "F_yp", "F_zp"]),
];

const TENSOR_RULES: &[Rule] = &[
    GRAVITY,
    Rule::Angle(Form::Tensor.angles()),
    Rule::NonNegative(&["m_r", "m_f"], "a mass"),
    Rule::NonNegative(&["R_yy", "R_zz", "F_yy", "F_zz", "C_r", "C_f"], "an inertia"),
    Rule::Positive("c_w", "the wheelbase"),
    Rule::Positive("a_r", "a wheel radius"),
    Rule::Positive("a_f", "a wheel radius"),
    Rule::NotAllZero("rear", &["m_r", "R_yy", "R_yz", "R_zz"]),
    Rule::Semidefinite("rear", ["R_yy", "R_yz", "R_zz"]),
    Rule::NotAllZero("front", &["m_f", "F_yy", "F_yz", "F_zz"]),
    Rule::Semidefinite("front", ["F_yy", "F_yz", "F_zz"]),
];

/// The benchmark's parts without mass and inertia are found on the
/// combined bodies, in the arithmetic.
const BENCHMARK_RULES: &[Rule] = &[
    GRAVITY,
    Rule::Angle(Form::Benchmark.angles()),
    Rule::NonNegative(&["mR", "mB", "mH", "mF"], "a mass"),
    Rule::NonNegative(
        &[
            "IRxx", "IRyy", "IBxx", "IByy", "IBzz", "IHxx", "IHyy", "IHzz", "IFxx", "IFyy",
        ],
        "an inertia",
    ),
    Rule::Semidefinite("rear frame", ["IBxx", "IBxz", "IBzz"]),
    Rule::Semidefinite("front frame", ["IHxx", "IHxz", "IHzz"]),
    Rule::Positive("w", "the wheelbase"),
    Rule::Positive("rR", "a wheel radius"),
    Rule::Positive("rF", "a wheel radius"),
];

/// A broken range rule: what [`ParameterError`] says, without allocating.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Violation {
    /// A mass or inertia is negative.
    Negative {
        /// The field.
        field: &'static str,
        /// Mass, inertia...
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A length that must be positive is not.
    NotPositive {
        /// The field.
        field: &'static str,
        /// Wheelbase, radius...
        what: &'static str,
        /// The value.
        value: f64,
    },
    /// A part has no mass and no inertia at all.
    AllZero {
        /// Rear or front.
        part: &'static str,
    },
    /// A part's inertia tensor is not positive semidefinite.
    NotSemidefinite {
        /// Which part.
        part: &'static str,
        /// The fields `[xx, xz, zz]`.
        fields: [&'static str; 3],
        /// `xx zz - xz^2`.
        det: f64,
    },
    /// An angle beyond half a turn either way.
    Angle {
        /// The field.
        field: &'static str,
        /// The value.
        value: f64,
        /// The units it is in.
        units: Units,
    },
}

impl From<Violation> for ParameterError {
    fn from(v: Violation) -> ParameterError {
        match v {
            Violation::Negative { field, what, value } => ParameterError::Negative {
                field: field.into(),
                what,
                value,
            },
            Violation::NotPositive { field, what, value } => ParameterError::NotPositive {
                field: field.into(),
                what,
                value,
            },
            Violation::AllZero { part } => ParameterError::AllZero { part },
            Violation::NotSemidefinite {
                part,
                fields: [xx, xz, zz],
                det,
            } => ParameterError::NotSemidefinite {
                part,
                field: xz.into(),
                detail: format!(
                    "{xx}*{zz} - {xz}^2 = {} < 0: not a physical inertia tensor",
                    compact(det)
                ),
            },
            Violation::Angle { field, value, units } => ParameterError::Angle {
                field: field.into(),
                value,
                units,
            },
        }
    }
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        ParameterError::from(*self).fmt(f)
    }
}

/// A rule with its fields resolved to positions.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Check {
    NonNegative(Field, &'static str),
    Positive(Field, &'static str),
    NotAllZero(&'static str, [Option<Field>; 4]),
    Semidefinite(&'static str, [Field; 3]),
    Angle(Field),
}

/// Most checks a form has (the benchmark's 21).
const MAX_CHECKS: usize = 24;

type Checks = ArrayVec<Check, MAX_CHECKS>;

fn checks(form: Form) -> Checks {
    let field = |name: &str| form.field(name).expect("a rule names a field of its form");
    let mut out = Checks::new();
    let rules = match form {
        Form::AppendixB => APPENDIX_B_RULES,
        Form::Tensor => TENSOR_RULES,
        Form::Benchmark => BENCHMARK_RULES,
    };
    for rule in rules {
        match *rule {
            Rule::NonNegative(names, what) => {
                out.extend(names.iter().map(|n| Check::NonNegative(field(n), what)))
            }
            Rule::Positive(name, what) => out.push(Check::Positive(field(name), what)),
            Rule::NotAllZero(part, names) => {
                let mut fields = [None; 4];
                for (slot, n) in fields.iter_mut().zip(names) {
                    *slot = Some(field(n));
                }
                out.push(Check::NotAllZero(part, fields))
            }
            Rule::Semidefinite(part, names) => out.push(Check::Semidefinite(part, names.map(field))),
            Rule::Angle(names) => out.extend(names.iter().map(|n| Check::Angle(field(n)))),
        }
    }
    out
}

/// A form's values in its order (see the module's documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FormValues {
    form: Form,
    units: Units,
    values: [f64; MAX_FIELDS],
}

impl FormValues {
    /// The values of `form` in `units` from a lookup of each field (`None`
    /// for an absent one: the optional fields' defaults).
    pub(crate) fn from_lookup(form: Form, units: Units, lookup: impl Fn(&str) -> Option<f64>) -> FormValues {
        let mut values = [0.0; MAX_FIELDS];
        for (slot, name) in values.iter_mut().zip(form.fields()) {
            *slot = lookup(name).unwrap_or(if name == "g" { units.gravity() } else { 0.0 });
        }
        FormValues { form, units, values }
    }

    /// The value of `field`.
    pub fn get(&self, field: Field) -> f64 {
        self.values[field.index]
    }

    /// Sets the value of `field`.
    pub fn set(&mut self, field: Field, value: f64) {
        self.values[field.index] = value;
    }

    /// The first `N` values (the form's required fields and `g` after them).
    fn first<const N: usize>(&self) -> [f64; N] {
        std::array::from_fn(|i| self.values[i])
    }

    /// The form.
    pub fn form(&self) -> Form {
        self.form
    }

    /// The units.
    pub fn units(&self) -> Units {
        self.units
    }

    /// The additions: the optional fields after `g`.
    pub fn augmentation(&self) -> Augmentation {
        let at = self.form.required().len() + 1;
        let [k_psi, c_psi, h_gf, h_gr, k_chi, c_chi] = std::array::from_fn(|i| self.values[at + i]);
        Augmentation {
            k_psi,
            c_psi,
            H_gf: h_gf,
            H_gr: h_gr,
            k_chi,
            c_chi,
        }
    }

    /// The first range rule the values break, in the form's order.
    fn check(&self, checks: &Checks) -> Result<(), Violation> {
        for check in checks {
            match *check {
                Check::NonNegative(f, what) if self.get(f) < 0.0 => {
                    return Err(Violation::Negative {
                        field: f.name,
                        what,
                        value: self.get(f),
                    })
                }
                Check::Positive(f, what) if self.get(f) <= 0.0 => {
                    return Err(Violation::NotPositive {
                        field: f.name,
                        what,
                        value: self.get(f),
                    })
                }
                Check::Angle(f) if self.get(f).abs() > self.units.half_turn() => {
                    return Err(Violation::Angle {
                        field: f.name,
                        value: self.get(f),
                        units: self.units,
                    })
                }
                Check::NotAllZero(part, fields) if fields.iter().flatten().all(|f| self.get(*f) == 0.0) => {
                    return Err(Violation::AllZero { part })
                }
                Check::Semidefinite(part, [xx, xz, zz]) => {
                    let (a, b, c) = (self.get(xx), self.get(xz), self.get(zz));
                    let det = a * c - b * b;
                    if det < -1e-12 * (a * c).abs().max(b * b) {
                        return Err(Violation::NotSemidefinite {
                            part,
                            fields: [xx.name, xz.name, zz.name],
                            det,
                        });
                    }
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// Checks the form's range rules.
    pub(crate) fn validate(&self) -> Result<(), Violation> {
        self.check(&checks(self.form))
    }

    /// Hand's parameters, whatever the values' ranges; only the benchmark's
    /// combination of bodies can fail (a part without mass and inertia).
    pub(crate) fn hand(&self) -> Result<Parameters, Violation> {
        self.hand_with(&Angles::NONE)
    }

    /// [`FormValues::hand`] with the sines and cosines of `known` angles.
    fn hand_with(&self, known: &Angles) -> Result<Parameters, Violation> {
        let angle = self.units.angle_factor();
        let hand = self.convert(|i| self.values[i], angle, |x| known.sin_cos(x))?;
        Ok(Parameters::from_values(&hand))
    }

    /// The one conversion, on any [`Scalar`]: `value(i)` is the `i`-th
    /// value of the array, `angle` radians per angle unit, `sin_cos` of an
    /// angle in radians.
    fn convert<T: Scalar>(
        &self,
        value: impl Fn(usize) -> T,
        angle: T,
        sin_cos: impl Fn(T) -> (T, T),
    ) -> Result<[T; HAND_PARAMETERS], Violation> {
        match self.form {
            Form::AppendixB => Ok(appendix_b(std::array::from_fn(value), angle, sin_cos)),
            Form::Tensor => Ok(tensor(std::array::from_fn(value), angle)),
            Form::Benchmark => benchmark(std::array::from_fn(value)),
        }
    }

    /// The exact derivatives of Hand's parameters (in [`Parameters`]'
    /// order) by `field`, by forward differentiation of the conversion
    /// (dual numbers: no step). Zero for the additions' fields, which pass
    /// to the design unchanged.
    pub fn hand_derivatives(&self, field: Field) -> Result<[f64; HAND_PARAMETERS], Violation> {
        let seeded = |i: usize| match i == field.index {
            true => Dual::variable(self.values[i]),
            false => Dual::from(self.values[i]),
        };
        let angle = Dual::from(self.units.angle_factor());
        Ok(self.convert(seeded, angle, Dual::sin_cos)?.map(|d| d.derivative))
    }

    /// Hand's parameters and then the additions' values, in any
    /// [`Scalar`] (enclosures of the decimals as written): `value` makes
    /// each of the form's values one, `angle` is radians per angle unit.
    pub(crate) fn parameters_in<T: Scalar>(
        &self,
        value: impl Fn(f64) -> T,
        angle: T,
    ) -> Result<([T; HAND_PARAMETERS], [T; 6]), Violation> {
        let hand = self.convert(|i| value(self.values[i]), angle, T::sin_cos)?;
        let at = self.form.required().len() + 1;
        Ok((hand, std::array::from_fn(|i| value(self.values[at + i]))))
    }

    /// Hand's parameters and the additions.
    pub(crate) fn design(&self) -> Result<Design, Violation> {
        self.design_with(&Angles::NONE)
    }

    fn design_with(&self, known: &Angles) -> Result<Design, Violation> {
        Ok(Design {
            hand: self.hand_with(known)?,
            augmentation: self.augmentation(),
        })
    }
}

/// A parameter set validated once, re-evaluated with changed values at the
/// cost of its form's range rules and arithmetic (no allocation).
#[derive(Clone, Debug, PartialEq)]
pub struct Template {
    base: FormValues,
    checks: Checks,
    /// The base's angles: most designs of a map share all or all but one.
    angles: Angles,
}

impl Template {
    /// From values that passed every check of [`crate::params::ParameterSet::convert`].
    pub(crate) fn new(base: FormValues) -> Template {
        let angles = match base.form {
            Form::AppendixB => Angles::of(appendix_b_angles(&base.first(), base.units.angle_factor())),
            _ => Angles::NONE,
        };
        Template {
            checks: checks(base.form),
            base,
            angles,
        }
    }

    /// The form.
    pub fn form(&self) -> Form {
        self.base.form
    }

    /// The units.
    pub fn units(&self) -> Units {
        self.base.units
    }

    /// The base values.
    pub fn base(&self) -> &FormValues {
        &self.base
    }

    /// The field called `name`; an error listing the valid names otherwise
    /// (and the forms that have it, if any).
    pub fn field(&self, name: &str) -> Result<Field, ParameterError> {
        let form = self.form();
        let elsewhere: Vec<&str> = [Form::AppendixB, Form::Tensor, Form::Benchmark]
            .into_iter()
            .filter(|f| *f != form && f.field(name).is_some())
            .map(Form::name)
            .collect();
        let other = match elsewhere.is_empty() {
            true => String::new(),
            false => format!(
                "a parameter of the {} form{}, not of this set's; ",
                elsewhere.join(" and "),
                if elsewhere.len() > 1 { "s" } else { "" }
            ),
        };
        form.field(name).ok_or_else(|| ParameterError::Unknown {
            form: form.name(),
            fields: vec![format!(
                "{} ({other}its parameters: {})",
                crate::files::excerpt(name),
                form.fields().collect::<Vec<_>>().join(", ")
            )],
        })
    }

    /// The design of `values` (the base's with some changed): checked by
    /// the form's range rules and converted. The values must be finite.
    pub fn design(&self, values: &FormValues) -> Result<Design, Violation> {
        debug_assert!(values.form == self.base.form && values.units == self.base.units);
        values.check(&self.checks)?;
        values.design_with(&self.angles)
    }
}

/// Angles (radians) whose sines and cosines are known: `sin_cos` of one of
/// them is a look-up, of any other angle computed (the same value either way).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Angles {
    known: [(f64, (f64, f64)); 3],
    count: usize,
}

impl Angles {
    const NONE: Angles = Angles {
        known: [(0.0, (0.0, 1.0)); 3],
        count: 0,
    };

    fn of(angles: [f64; 3]) -> Angles {
        Angles {
            known: angles.map(|a| (a, a.sin_cos())),
            count: 3,
        }
    }

    fn sin_cos(&self, x: f64) -> (f64, f64) {
        match self.known[..self.count]
            .iter()
            .find(|(a, _)| a.to_bits() == x.to_bits())
        {
            Some((_, sc)) => *sc,
            None => x.sin_cos(),
        }
    }
}

/// The angles of Appendix B's inputs in radians: the rear and front parts'
/// principal axes `alpha_r`, `alpha_f`, and the steering axis `lambda`.
fn appendix_b_angles<T: Scalar>(v: &[T; 18], angle: T) -> [T; 3] {
    let [_, _, _, _, _, alpha_r, _, _, lambda, _, _, _, _, _, alpha_f, _, _, _] = *v;
    [alpha_r * angle, alpha_f * angle, lambda * angle]
}

/// Appendix B's 17 inputs (in [`Form::required`]'s order) and `g`, with
/// `angle` radians per angle unit and `sin_cos` of an angle in radians.
fn appendix_b<T: Scalar>(v: [T; 18], angle: T, sin_cos: impl Fn(T) -> (T, T)) -> [T; HAND_PARAMETERS] {
    let [alpha_r, alpha_f, lambda] = appendix_b_angles(&v, angle);
    let [m_r, l_r, h_r, r_yp, r_zp, _, c_w, cf, _, m_f, d, u, f_yp, f_zp, _, cr_over_ar, cf_over_af, g] = v;
    // Principal inertias at angle alpha (Appendix B, corrected listing).
    let rotate = |yp: T, zp: T, alpha: T| {
        let (s, c) = sin_cos(alpha);
        (
            zp * c * c + yp * s * s,
            zp * s * s + yp * c * c,
            (zp - yp) * s * c,
        )
    };
    let (r_yy, r_zz, r_yz) = rotate(r_yp, r_zp, alpha_r);
    let (f_yy, f_zz, f_yz) = rotate(f_yp, f_zp, alpha_f);
    let (s, c) = sin_cos(lambda);
    let one = T::from(1.0);
    // Only C/a enters the equations (the derivation shows it), so the
    // wheels get unit radius and polar inertia C/a. The tensor form's
    // values, its angle already in radians:
    let l_f = (cf + d) * c - u * s;
    let h_f = (cf + d) * s + u * c;
    tensor(
        [
            m_r, l_r, h_r, r_yy, r_yz, r_zz, cr_over_ar, one, m_f, l_f, h_f, f_yy, f_yz, f_zz, cf_over_af,
            one, c_w, cf, lambda, g,
        ],
        one,
    )
}

/// Hand's tensor components (in [`Form::required`]'s order) and `g`: his
/// parameters in [`Parameters`]' order, the steering tilt in radians.
fn tensor<T: Scalar>(v: [T; 20], angle: T) -> [T; HAND_PARAMETERS] {
    let mut out = v;
    out[18] = v[18] * angle;
    out
}

/// One rigid body in the benchmark's x-z plane: mass, mass centre, inertia
/// tensor components `I_xx, I_zz, I_xz` about its mass centre.
#[derive(Clone, Copy)]
struct Body<T> {
    m: T,
    x: T,
    z: T,
    ixx: T,
    izz: T,
    ixz: T,
}

/// The combination of two bodies: mass, mass centre, and tensor components about it.
fn combine<T: Scalar>(bodies: [Body<T>; 2]) -> Body<T> {
    let [a, b] = bodies;
    let m = a.m + b.m;
    let (x, z) = if m.value() > 0.0 {
        ((a.m * a.x + b.m * b.x) / m, (a.m * a.z + b.m * b.z) / m)
    } else {
        (T::from(0.0), T::from(0.0))
    };
    let zero = T::from(0.0);
    let mut out = Body {
        m,
        x,
        z,
        ixx: zero,
        izz: zero,
        ixz: zero,
    };
    for b in &bodies {
        let (dx, dz) = (b.x - x, b.z - z);
        out.ixx = out.ixx + (b.ixx + b.m * dz * dz);
        out.izz = out.izz + (b.izz + b.m * dx * dx);
        out.ixz = out.ixz + (b.ixz - b.m * dx * dz);
    }
    out
}

/// Whether a combined part has no mass and no inertia.
fn is_empty<T: Scalar>(b: &Body<T>) -> bool {
    b.m.value() == 0.0 && b.ixx.value() == 0.0 && b.izz.value() == 0.0
}

/// The benchmark's parameters (in [`crate::benchmark::FIELDS`]' order) and
/// `g`: the rear wheel and frame combine into Hand's rear part, the
/// handlebar and front wheel into his front part (see [`crate::benchmark`]
/// for the axes).
fn benchmark<T: Scalar>(v: [T; 26]) -> Result<[T; HAND_PARAMETERS], Violation> {
    let [w, c, lam, r_r, m_r, i_rxx, i_ryy, x_b, z_b, m_b, i_bxx, _i_byy, i_bzz, i_bxz, x_h, z_h, m_h, i_hxx, _i_hyy, i_hzz, i_hxz, r_f, m_f, i_fxx, i_fyy, g] =
        v;
    let zero = T::from(0.0);
    let rear = combine([
        Body {
            m: m_r,
            x: zero,
            z: -r_r,
            ixx: i_rxx,
            izz: i_rxx,
            ixz: zero,
        },
        Body {
            m: m_b,
            x: x_b,
            z: z_b,
            ixx: i_bxx,
            izz: i_bzz,
            ixz: i_bxz,
        },
    ]);
    let front = combine([
        Body {
            m: m_h,
            x: x_h,
            z: z_h,
            ixx: i_hxx,
            izz: i_hzz,
            ixz: i_hxz,
        },
        Body {
            m: m_f,
            x: w,
            z: -r_f,
            ixx: i_fxx,
            izz: i_fxx,
            ixz: zero,
        },
    ]);
    if is_empty(&rear) {
        return Err(Violation::AllZero { part: "rear" });
    }
    if is_empty(&front) {
        return Err(Violation::AllZero { part: "front" });
    }
    // Hand's y is the benchmark's x, Hand's z is minus the benchmark's z:
    // R_yz = -integral(y z dm) = integral(x z dm) = -I_xz.
    Ok([
        rear.m,
        rear.x,
        -rear.z,
        rear.ixx,
        -rear.ixz,
        rear.izz,
        i_ryy,
        r_r,
        front.m,
        front.x - w,
        -front.z,
        front.ixx,
        -front.ixz,
        front.izz,
        i_fyy,
        r_f,
        w,
        c * lam.sin_cos().1,
        lam,
        g,
    ])
}
