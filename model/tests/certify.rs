//! The certified crossing structure (`whipple_model::certify`) against an
//! independent 60-digit computation, on designs within 1e-13 of each kind
//! of degenerate point: a double zero eigenvalue, weave and capsize at one
//! speed, two roots of (4.7a) merging (a real pair), and two oscillatory
//! crossings merging with additions (a fold of the weave pair). Each point
//! was found by solving for one parameter at 60 digits and moved by
//! `+-1e-13` of it (then written with 17 digits): the reference structures
//! (`data/certify_reference.json`) come from `data/certify_reference.py`
//! (mpmath 1.3.0, `mp.dps = 60`), which counts unstable eigenvalues of the
//! quartic between the candidate speeds and shares only the generated
//! matrix formulas with whipple.

use serde_json::Value;
use whipple_model::benchmark::Benchmark;
use whipple_model::form::Form;
use whipple_model::hurwitz::{self, Hurwitz};
use whipple_model::params::ParameterSet;
use whipple_model::presets::{preset, NAMES};
use whipple_model::stability::analyse_certified;
use whipple_model::units::Units;

mod common;
use common::Rng;

fn reference() -> Value {
    serde_json::from_str(include_str!("data/certify_reference.json")).unwrap()
}

fn number(v: &Value) -> f64 {
    v.as_str().unwrap().parse().unwrap()
}

fn set_of(design: &Value) -> ParameterSet {
    let values: Vec<(String, f64)> = design["values"]
        .as_object()
        .unwrap()
        .iter()
        .map(|(k, v)| (k.clone(), number(v)))
        .collect();
    let refs: Vec<(&str, f64)> = values.iter().map(|(k, v)| (k.as_str(), *v)).collect();
    ParameterSet::new(Units::Si, Form::Tensor, &refs)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

/// Whether `h` has the reference structure, speeds to 1e-12.
fn matches(h: &Hurwitz, design: &Value) -> bool {
    let crossings = design["crossings"].as_array().unwrap();
    let intervals = design["stable_intervals"].as_array().unwrap();
    h.crossings.len() == crossings.len()
        && h.crossings.iter().zip(crossings).all(|(c, r)| {
            c.mode.name() == r["mode"]
                && c.direction.name() == r["direction"]
                && close(c.speed, number(&r["speed"]))
        })
        && h.intervals.len() == intervals.len()
        && h.intervals.iter().zip(intervals).all(|(iv, r)| {
            close(iv.low, number(&r[0]))
                && match (iv.high, r[1].is_null()) {
                    (None, true) => true,
                    (Some(x), false) => close(x, number(&r[1])),
                    _ => false,
                }
        })
}

#[test]
fn the_certified_structure_near_degenerate_points_is_the_60_digit_one() {
    let reference = reference();
    let designs = reference["designs"].as_array().unwrap();
    assert_eq!(designs.len(), 8, "{}", reference["provenance"]);
    let mut rounded_wrong = 0;
    for design in designs {
        let set = set_of(design);
        let conversion = set.convert().unwrap();
        let certified = set.certify(&conversion.model).unwrap();
        let what = format!("{} {}: {:?}", design["case"], design["offset"], certified);
        assert!(
            certified.precision.is_some() && certified.conditioning.is_empty(),
            "{what}"
        );
        assert!(matches(&certified.hurwitz, design), "{what}\nreference: {design}");
        // The eigenvalues do not refuse what the certified path decides.
        let analysis = analyse_certified(&conversion.model, certified.hurwitz.clone()).unwrap();
        assert!(analysis.eigenvalues_agree(), "{what}");
        rounded_wrong += usize::from(!matches(&hurwitz::analyse(&conversion.model), design));
    }
    // The rounded coefficients alone get some of them wrong: the
    // certified path is what makes these right.
    assert!(rounded_wrong > 0);
}

#[test]
fn ordinary_designs_are_certified_in_f64_intervals_with_the_rounded_answer() {
    let mut sets: Vec<ParameterSet> = NAMES.iter().map(|n| preset(n).unwrap().set).collect();
    sets.push(Benchmark::published().to_set());
    for set in sets {
        let conversion = set.convert().unwrap();
        let certified = set.certify(&conversion.model).unwrap();
        assert_eq!(certified.hurwitz, hurwitz::analyse(&conversion.model));
        assert!(certified.precision.is_some());
    }
    let benchmark = Benchmark::published().to_set();
    let model = benchmark.convert().unwrap().model;
    assert_eq!(benchmark.certify(&model).unwrap().precision, Some(53));
}

/// Random designs around the benchmark (as `crossings.rs` makes them, the
/// additions on half of them): ordinary, so the certified answer is the
/// rounded one, decided in `f64` intervals for most (89%; the rest in 256 bits).
#[test]
fn random_designs_are_certified_with_the_rounded_answer() {
    let mut rng = Rng(0x5eed_cafe);
    let (mut designs, mut in_doubles) = (0, 0);
    for i in 0..2000 {
        let mut set = Benchmark::published().to_set();
        for v in set.values.values_mut() {
            *v *= rng.uniform(0.5, 1.5);
        }
        for (k, lo, hi) in [
            ("c", -0.15, 0.2),
            ("lam", -0.5, 0.9),
            ("xB", -0.3, 1.4),
            ("zB", -1.8, -0.2),
        ] {
            set.values.insert(k.into(), rng.uniform(lo, hi));
        }
        if i % 2 == 1 {
            for (k, lo, hi) in [
                ("k_psi", -15.0, 15.0),
                ("c_psi", -1.0, 4.0),
                ("H_gf", -3.0, 3.0),
                ("k_chi", -20.0, 40.0),
            ] {
                set.values.insert(k.into(), rng.uniform(lo, hi));
            }
        }
        let Ok(conversion) = set.convert() else { continue };
        let certified = set.certify(&conversion.model).unwrap();
        assert!(certified.conditioning.is_empty(), "{:?}", set.values);
        assert_eq!(
            certified.hurwitz,
            hurwitz::analyse(&conversion.model),
            "{:?}",
            set.values
        );
        designs += 1;
        in_doubles += usize::from(certified.precision == Some(53));
    }
    assert!(
        designs > 1900 && in_doubles * 100 > designs * 85,
        "{in_doubles} of {designs}"
    );
}
