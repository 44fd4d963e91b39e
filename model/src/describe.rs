//! What each parameter is: its kind of quantity, its unit in each unit
//! system, a plausible range for a bicycle with a rider (a hint, not a
//! rule: [`crate::plausibility`] decides what is warned about), a
//! description, and the symbol pictures label it with. The one place the
//! units of a field are written down: the studio's page and the maps'
//! axes both read them here.

use crate::units::Units;

/// The kinds of quantity a parameter is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A mass.
    Mass,
    /// A length that is not negative.
    Length,
    /// A position that may be negative (a mass centre's offset).
    Offset,
    /// An angle.
    Angle,
    /// A moment of inertia.
    Inertia,
    /// A product of inertia, of either sign.
    Product,
    /// A wheel's polar inertia over its radius.
    InertiaPerRadius,
    /// The gravitational acceleration.
    Gravity,
    /// A torque per angle (a spring, a feedback gain).
    Stiffness,
    /// A torque per angular rate.
    Damping,
    /// An angular momentum (a gyrostat).
    Momentum,
}

impl Kind {
    /// The unit in `units`, as the page and the pictures print it.
    pub fn unit(self, units: Units) -> &'static str {
        let (si, thesis) = match self {
            Kind::Mass => ("kg", "lbm"),
            Kind::Length | Kind::Offset => ("m", "in"),
            Kind::Angle => ("rad", "deg"),
            Kind::Inertia | Kind::Product => ("kg m^2", "lbm in^2"),
            Kind::InertiaPerRadius => ("kg m", "lbm in"),
            Kind::Gravity => ("m/s^2", "in/s^2"),
            Kind::Stiffness => ("N m/rad", "lbm in^2/s^2/rad"),
            Kind::Damping => ("N m s/rad", "lbm in^2/s/rad"),
            Kind::Momentum => ("kg m^2/s", "lbm in^2/s"),
        };
        match units {
            Units::Si => si,
            Units::Thesis => thesis,
        }
    }

    /// A plausible range in `units` for a bicycle with a rider.
    pub fn plausible(self, units: Units) -> [f64; 2] {
        let (si, thesis) = match self {
            Kind::Mass => ([0.0, 150.0], [0.0, 330.0]),
            Kind::Length => ([0.0, 2.0], [0.0, 80.0]),
            Kind::Offset => ([-2.0, 2.0], [-80.0, 80.0]),
            Kind::Angle => ([-0.2, 0.8], [-10.0, 45.0]),
            Kind::Inertia => ([0.0, 30.0], [0.0, 100_000.0]),
            Kind::Product => ([-10.0, 10.0], [-35_000.0, 35_000.0]),
            Kind::InertiaPerRadius => ([0.0, 2.0], [0.0, 200.0]),
            Kind::Gravity => ([9.7, 9.9], [381.0, 390.0]),
            Kind::Stiffness => ([-100.0, 100.0], [-350_000.0, 350_000.0]),
            Kind::Damping => ([-20.0, 20.0], [-70_000.0, 70_000.0]),
            Kind::Momentum => ([-10.0, 10.0], [-35_000.0, 35_000.0]),
        };
        match units {
            Units::Si => si,
            Units::Thesis => thesis,
        }
    }
}

/// What a field is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Description {
    /// Its kind of quantity (and so its unit).
    pub kind: Kind,
    /// What it is, in words.
    pub what: &'static str,
}

/// The description of the field called `name` (of any form), if it is one.
pub fn describe(name: &str) -> Option<Description> {
    let (kind, what) = match name {
        "m_r" | "mB" => (Kind::Mass, "rear frame and rider mass"),
        "m_f" => (Kind::Mass, "front assembly mass"),
        "mR" => (Kind::Mass, "rear wheel mass"),
        "mH" => (Kind::Mass, "front frame (fork, handlebar) mass"),
        "mF" => (Kind::Mass, "front wheel mass"),
        "l_r" | "xB" | "xH" => (Kind::Offset, "mass centre, forward position"),
        "h_r" | "h_f" => (Kind::Length, "mass centre height"),
        "l_f" => (Kind::Offset, "front mass centre ahead of the front contact"),
        "zB" | "zH" => (
            Kind::Offset,
            "mass centre, z (down positive: negative above ground)",
        ),
        "d" => (Kind::Offset, "front mass centre ahead of the steering axis"),
        "u" => (Kind::Offset, "front mass centre along the steering axis"),
        "c_w" | "w" => (Kind::Length, "wheelbase"),
        "c_f" => (Kind::Offset, "trail, normal to the steering axis"),
        "c" => (Kind::Offset, "trail along the ground"),
        "lambda" | "lam" => (Kind::Angle, "steering axis tilt from vertical"),
        "alpha_r" | "alpha_f" => (Kind::Angle, "principal inertia axis angle"),
        "rR" | "rF" | "a_r" | "a_f" => (Kind::Length, "wheel radius"),
        "R_yp" | "R_zp" | "F_yp" | "F_zp" => (Kind::Inertia, "principal moment of inertia"),
        "R_yy" | "R_zz" | "F_yy" | "F_zz" => (Kind::Inertia, "moment of inertia"),
        "R_yz" | "F_yz" => (Kind::Product, "inertia tensor component yz"),
        "C_r" | "C_f" => (Kind::Inertia, "wheel polar moment of inertia"),
        "Cr_over_ar" | "Cf_over_af" => (Kind::InertiaPerRadius, "wheel polar inertia over radius"),
        "IRxx" | "IFxx" | "IBxx" | "IHxx" => (Kind::Inertia, "moment of inertia about x"),
        "IRyy" | "IFyy" | "IByy" | "IHyy" => (Kind::Inertia, "moment of inertia about y"),
        "IBzz" | "IHzz" | "IRzz" | "IFzz" => (Kind::Inertia, "moment of inertia about z"),
        "IBxz" | "IHxz" => (Kind::Product, "product of inertia xz"),
        "g" => (Kind::Gravity, "gravitational acceleration"),
        "k_psi" => (Kind::Stiffness, "steer spring stiffness (addition)"),
        "c_psi" => (Kind::Damping, "steer damper (addition)"),
        "H_gf" => (Kind::Momentum, "front gyrostat angular momentum (addition)"),
        "H_gr" => (Kind::Momentum, "rear gyrostat angular momentum (addition)"),
        "k_chi" => (
            Kind::Stiffness,
            "lean feedback: steer torque into the lean per radian of lean (addition)",
        ),
        "c_chi" => (
            Kind::Damping,
            "lean feedback: steer torque into the lean per rad/s of lean rate (addition)",
        ),
        _ => return None,
    };
    Some(Description { kind, what })
}

/// The symbol a picture labels the field `name` with: Greek letters for
/// the angles, a fraction for the wheels' inertia over radius, else the
/// name as files spell it.
pub fn symbol(name: &str) -> &str {
    match name {
        "lambda" | "lam" => "λ",
        "alpha_r" => "α_r",
        "alpha_f" => "α_f",
        "Cr_over_ar" => "C_r/a_r",
        "Cf_over_af" => "C_f/a_f",
        _ => name,
    }
}

/// An axis label for the field `name` in `units`: `λ [deg]`, `c_f [in]`,
/// `k_chi [N m/rad]`; the bare symbol for a name this module does not know.
pub fn axis_label(name: &str, units: Units) -> String {
    match describe(name) {
        Some(d) => format!("{} [{}]", symbol(name), d.kind.unit(units)),
        None => symbol(name).to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::{axis_label, describe};
    use crate::form::Form;
    use crate::units::Units;

    #[test]
    fn every_field_of_every_form_has_a_unit() {
        for form in [Form::AppendixB, Form::Tensor, Form::Benchmark] {
            for name in form.required().iter().chain(form.optional()) {
                assert!(describe(name).is_some(), "{} of {}", name, form.name());
            }
        }
    }

    #[test]
    fn axis_labels_carry_symbols_and_units() {
        assert_eq!(axis_label("lambda", Units::Thesis), "λ [deg]");
        assert_eq!(axis_label("lam", Units::Si), "λ [rad]");
        assert_eq!(axis_label("c_f", Units::Thesis), "c_f [in]");
        assert_eq!(axis_label("k_chi", Units::Si), "k_chi [N m/rad]");
        assert_eq!(axis_label("Cf_over_af", Units::Thesis), "C_f/a_f [lbm in]");
        assert_eq!(axis_label("v", Units::Si), "v");
    }
}
