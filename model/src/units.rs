//! Unit systems.
//!
//! The thesis's units are pound-mass, inch, second and degree, with
//! `g = 386.4 in/s^2`; speeds in tables are miles per hour, and
//! `V[in/s] = 17.6 V[mph]`. The equations are homogeneous in mass, so
//! pound-mass is a consistent unit. SI uses kilogram, metre, second and
//! radian, with `g = 9.81 m/s^2` unless the parameters say otherwise.

/// A unit system for parameters and speeds.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Units {
    /// lbm, in, s, degrees; table speeds in mph.
    Thesis,
    /// kg, m, s, radians; speeds in m/s.
    Si,
}

impl Units {
    /// Looks a unit system up by its name in parameter files (`thesis`, `si`).
    pub fn from_name(name: &str) -> Option<Units> {
        match name {
            "thesis" => Some(Units::Thesis),
            "si" | "SI" => Some(Units::Si),
            _ => None,
        }
    }

    /// The name used in files and JSON.
    pub fn name(self) -> &'static str {
        match self {
            Units::Thesis => "thesis",
            Units::Si => "si",
        }
    }

    /// Default gravitational acceleration in the base units.
    pub fn gravity(self) -> f64 {
        match self {
            Units::Thesis => 386.4,
            Units::Si => 9.81,
        }
    }

    /// Base speed units per table speed unit (17.6 in/s per mph; 1 for SI).
    pub fn table_speed_factor(self) -> f64 {
        match self {
            Units::Thesis => 5280.0 * 12.0 / 3600.0,
            Units::Si => 1.0,
        }
    }

    /// Base speed units per metre per second (the canonical form's and
    /// the eigenvalues' speeds are m/s whatever the units).
    pub fn per_metre_per_second(self) -> f64 {
        match self {
            Units::Thesis => 1.0 / 0.0254,
            Units::Si => 1.0,
        }
    }

    /// Radians per angle unit of the parameter files.
    pub fn angle_factor(self) -> f64 {
        match self {
            Units::Thesis => std::f64::consts::PI / 180.0,
            Units::Si => 1.0,
        }
    }

    /// Half a turn in the angle unit: 180 degrees, or pi radians (the
    /// largest magnitude an angle may have).
    pub fn half_turn(self) -> f64 {
        match self {
            Units::Thesis => 180.0,
            Units::Si => std::f64::consts::PI,
        }
    }

    /// The angle unit's name.
    pub fn angle(self) -> &'static str {
        match self {
            Units::Thesis => "degrees",
            Units::Si => "radians",
        }
    }

    /// The base speed unit (`in/s`, `m/s`), in which polynomial coefficients are given.
    pub fn base_speed(self) -> &'static str {
        match self {
            Units::Thesis => "in/s",
            Units::Si => "m/s",
        }
    }

    /// The table speed unit (`mph`, `m/s`).
    pub fn table_speed(self) -> &'static str {
        match self {
            Units::Thesis => "mph",
            Units::Si => "m/s",
        }
    }

    /// Length, mass and angle units, for reports.
    pub fn describe(self) -> &'static str {
        match self {
            Units::Thesis => "lbm, in, s, degrees (g = 386.4 in/s^2)",
            Units::Si => "kg, m, s, radians",
        }
    }
}
