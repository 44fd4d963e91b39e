//! The eight verification runs of Appendix C, and the benchmark bicycle.
//!
//! Appendix B's 17 inputs, in the thesis's units, with the corrections
//! recomputed from the printed coefficients: figures 5.11 and 5.13 used
//! `R_yp = 100000` (the tables read 10000.0), and figure 5.12's garbled table
//! is `m_r 200, l_r 20, h_r 70, R_yp 0, R_zp 12500, alpha_r 45, c_w 40, c_f 0,
//! lambda -1, m_f 5, d -0.6, u 10, F_yp 0, F_zp 5000, alpha_f 5`, no wheel
//! inertia.

use crate::benchmark::Benchmark;
use crate::params::{Form, ParameterSet};
use crate::units::Units;

/// A named parameter set.
#[derive(Clone, Debug)]
pub struct Preset {
    /// Name on the command line.
    pub name: &'static str,
    /// Where it comes from.
    pub source: &'static str,
    /// The parameters.
    pub set: ParameterSet,
}

/// Names of all presets.
pub const NAMES: [&str; 9] = [
    "primitive",
    "primitive-wheels",
    "negative-tilt",
    "trail",
    "front-offset",
    "schwinn-varsity",
    "no-wheels",
    "negative-trail",
    "benchmark",
];

/// Appendix B's order: m_r l_r h_r R_yp R_zp alpha_r c_w c_f lambda m_f d u F_yp F_zp alpha_f Cr/ar Cf/af.
fn appendix_b(v: [f64; 17]) -> ParameterSet {
    let names = Form::AppendixB.required();
    let pairs: Vec<(&str, f64)> = names.iter().copied().zip(v).collect();
    ParameterSet::new(Units::Thesis, Form::AppendixB, &pairs)
}

/// The preset called `name`.
pub fn preset(name: &str) -> Option<Preset> {
    let base = |cf: f64, lambda: f64, d: f64, ryp: f64, wheels: f64| {
        appendix_b([
            200.0, 20.0, 50.0, ryp, 20000.0, 60.0, 41.0, cf, lambda, 10.0, d, 30.0, 50.0, 2000.0, 45.0,
            wheels, wheels,
        ])
    };
    let (source, set) = match name {
        "primitive" => (
            "Hand (1988) fig. 5.5: the primitive bicycle",
            base(0.0, 0.0, 0.0, 100000.0, 0.0),
        ),
        "primitive-wheels" => (
            "Hand (1988) fig. 5.6: the primitive bicycle with wheels",
            base(0.0, 0.0, 0.0, 100000.0, 50.0),
        ),
        "negative-tilt" => (
            "Hand (1988) fig. 5.8: negative steering-axis tilt",
            base(0.0, -2.0, 0.0, 100000.0, 50.0),
        ),
        "trail" => (
            "Hand (1988) fig. 5.9: positive trail",
            base(1.0, 0.0, 0.0, 100000.0, 50.0),
        ),
        "front-offset" => (
            "Hand (1988) fig. 5.10: front mass centre ahead of the axis",
            base(0.0, 0.0, 2.0, 100000.0, 50.0),
        ),
        "schwinn-varsity" => (
            "Hand (1988) fig. 5.11: a Schwinn Varsity and rider",
            base(1.0, 15.0, 2.0, 100000.0, 50.0),
        ),
        "no-wheels" => (
            "Hand (1988) fig. 5.12: a bicycle with no wheel inertia",
            appendix_b([
                200.0, 20.0, 70.0, 0.0, 12500.0, 45.0, 40.0, 0.0, -1.0, 5.0, -0.6, 10.0, 0.0, 5000.0, 5.0,
                0.0, 0.0,
            ]),
        ),
        "negative-trail" => (
            "Hand (1988) fig. 5.13: negative trail",
            base(-1.0, -2.0, 2.0, 100000.0, 50.0),
        ),
        "benchmark" => (
            "Meijaard, Papadopoulos, Ruina & Schwab (2007), the benchmark bicycle",
            Benchmark::published().to_set(),
        ),
        _ => return None,
    };
    let name = NAMES.iter().copied().find(|n| *n == name).expect("listed");
    Some(Preset { name, source, set })
}
