//! Implausible but computable inputs are computed, with a warning that
//! names the parameter and the plausible range.

use whipple_model::benchmark::Benchmark;
use whipple_model::params::ParameterSet;
use whipple_model::plausibility::lowest_stable_speed;
use whipple_model::presets::{preset, NAMES};
use whipple_model::units::Units;

fn warned(set: &ParameterSet) -> Vec<String> {
    let c = set.convert().unwrap_or_else(|e| panic!("{e}"));
    c.warnings.iter().map(|w| w.subject.clone()).collect()
}

fn with(mut set: ParameterSet, changes: &[(&str, f64)]) -> ParameterSet {
    for (k, v) in changes {
        set.values.insert(k.to_string(), *v);
    }
    set
}

#[test]
fn the_presets_are_plausible() {
    for name in NAMES {
        assert_eq!(warned(&preset(name).unwrap().set), Vec::<String>::new(), "{name}");
    }
}

#[test]
fn implausible_inputs_are_computed_with_a_warning_naming_the_parameter() {
    let bench = || Benchmark::published().to_set();
    let schwinn = || preset("schwinn-varsity").unwrap().set;
    let cases: Vec<(ParameterSet, &[&str])> = vec![
        // 2 typed in degrees into an SI file, and a horizontal axis in degrees.
        (with(bench(), &[("lam", 2.0)]), &["lam"]),
        (with(schwinn(), &[("lambda", 90.0)]), &["lambda"]),
        (with(schwinn(), &[("lambda", -120.0)]), &["lambda", "u"]),
        (with(schwinn(), &[("lambda", 180.0)]), &["lambda", "u"]),
        // Trail longer than the wheelbase.
        (with(bench(), &[("c", 1.5)]), &["c"]),
        (with(schwinn(), &[("c_f", -50.0)]), &["c_f"]),
        // Mass centres below the ground (the benchmark's z is down).
        (with(bench(), &[("zB", 0.2), ("zH", 0.1)]), &["zB", "zH"]),
        (with(schwinn(), &[("h_r", -5.0)]), &["h_r"]),
        (with(schwinn(), &[("u", -40.0)]), &["u"]),
        // Masses zero while inertias are not.
        (with(schwinn(), &[("m_r", 0.0), ("m_f", 0.0)]), &["m_r", "m_f"]),
        (with(bench(), &[("mB", 0.0)]), &["mB"]),
        // A mass far too small for its inertia: R_yp = 100000 lbm in^2 with
        // 1e-6 lbm is a radius of gyration of 5 miles.
        (with(schwinn(), &[("m_r", 1e-6)]), &["m_r"]),
        (
            with(schwinn(), &[("m_f", 1e-6), ("F_yp", 0.0), ("F_zp", 0.0)]),
            &["m_f"],
        ),
    ];
    for (set, subjects) in cases {
        assert_eq!(warned(&set), *subjects, "{:?}", set.values);
    }
    let set = with(bench(), &[("lam", 2.0)]);
    let w = &set.convert().unwrap().warnings[0];
    assert_eq!(w.value, 2.0);
    assert!(
        w.plausible.contains("1.5708")
            && w.message.contains("degrees?")
            && w.message.contains("114.6 degrees"),
        "{w}"
    );
}

/// A mass so small that the radius of gyration overflows is warned about
/// without printing a number that is not finite.
#[test]
fn a_vanishing_mass_is_warned_about_in_finite_words() {
    let set = with(
        preset("schwinn-varsity").unwrap().set,
        &[("m_r", 2.2250738585072014e-308)],
    );
    let w = &set.convert().unwrap().warnings[0];
    assert_eq!(w.subject, "m_r");
    assert!(
        w.to_string().contains("beyond floating point") && !w.to_string().contains("inf"),
        "{w}"
    );
    let gone = with(preset("schwinn-varsity").unwrap().set, &[("m_r", 0.0)]);
    let w = &gone.convert().unwrap().warnings[0];
    // The first inertia of the part names it, when there is no mass at all.
    assert!(
        w.to_string()
            .contains("a body with inertia (R_yp = 100000) but no mass"),
        "{w}"
    );
}

/// Angles are refused beyond half a turn either way, in every form and in
/// every angle of a form, so that 359.6 degrees is not "past horizontal".
#[test]
fn angles_beyond_half_a_turn_are_refused_naming_the_field_and_the_same_direction() {
    let bench = || Benchmark::published().to_set();
    let schwinn = || preset("schwinn-varsity").unwrap().set;
    let tensor = || ParameterSet::from_hand(&schwinn().to_hand().unwrap(), Units::Thesis);
    let cases = [
        (with(schwinn(), &[("lambda", 359.6)]), "lambda", "-0.4"),
        (with(schwinn(), &[("alpha_r", -190.0)]), "alpha_r", "170"),
        (with(schwinn(), &[("alpha_f", 180.5)]), "alpha_f", "-179.5"),
        (with(tensor(), &[("lambda", 540.0)]), "lambda", "180"),
        (with(bench(), &[("lam", 18.0)]), "lam", "degrees?"),
    ];
    for (set, field, says) in cases {
        let e = set.convert().expect_err(field);
        assert_eq!(e.field(), Some(field), "{e}");
        assert!(
            e.to_string().contains("beyond half a turn") && e.to_string().contains(says),
            "{e}"
        );
    }
    for (set, v) in [(schwinn(), 180.0), (schwinn(), -180.0)] {
        assert!(with(set, &[("alpha_r", v)]).convert().is_ok());
    }
    assert!(with(bench(), &[("lam", std::f64::consts::PI)]).convert().is_ok());
}

#[test]
fn stability_only_faster_than_sound_is_implausible() {
    assert!(lowest_stable_speed(300.0, Units::Si).is_none());
    let w = lowest_stable_speed(400.0, Units::Si).unwrap();
    assert!(w.plausible.contains("343 m/s"), "{w}");
    // 343 m/s is 13504 in/s, 767 mph.
    assert!(lowest_stable_speed(13000.0, Units::Thesis).is_none());
    let w = lowest_stable_speed(14000.0, Units::Thesis).unwrap();
    assert!(
        w.plausible.contains("767 mph") && (w.value - 14000.0 / 17.6).abs() < 1e-9,
        "{w}"
    );
}
