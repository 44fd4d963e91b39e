//! The demonstrations of the thesis's Appendix D that the linear model can
//! speak to, and the claims of Chapter V on the primitive bicycle (figures
//! 5.5-5.10), as the model computes them. Speeds in mph; the thesis's units
//! (lbm, in, s, degrees); `k_psi` in lbm in^2/s^2 per radian.

use whipple_explore::evaluate::{analyse_values, evaluate, Summary};
use whipple_explore::optimize::{optimize, Admit, Objective, Speeds};
use whipple_explore::sweep::Bounds;
use whipple_model::hurwitz::Hurwitz;
use whipple_model::presets::preset;
use whipple_model::units::Units;
use whipple_model::values::Template;

const MPH: f64 = 17.6;
/// Stable widths are counted up to the stability table's 50 mph.
const LIMIT: f64 = 50.0 * MPH;

fn template(name: &str) -> Template {
    preset(name).unwrap().set.template().unwrap()
}

/// The analysis of `t`'s base with `changes`.
fn analysis(t: &Template, changes: &[(&str, f64)]) -> Hurwitz {
    let mut v = *t.base();
    for (name, x) in changes {
        v.set(t.field(name).unwrap(), *x);
    }
    analyse_values(t, &v).unwrap()
}

/// The stable intervals in mph, `None` for unbounded.
fn intervals(h: &Hurwitz) -> Vec<(f64, Option<f64>)> {
    h.intervals
        .iter()
        .map(|iv| (iv.low / MPH, iv.high.map(|x| x / MPH)))
        .collect()
}

fn lowest(t: &Template, changes: &[(&str, f64)]) -> f64 {
    analysis(t, changes).intervals[0].low / MPH
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Demonstration 1, "We will push a schwinn varsity, and show that it stays upright and
/// goes straight for speeds greater that 7mph": the model's band is 8.47 to
/// 11.87 mph (stable above 7 mph, and only up to the capsize speed).
#[test]
fn the_schwinn_varsity_is_self_stable_from_8_47_to_11_87_mph() {
    let h = analysis(&template("schwinn-varsity"), &[]);
    let iv = intervals(&h);
    assert_eq!(iv.len(), 1, "{iv:?}");
    let (low, high) = (iv[0].0, iv[0].1.unwrap());
    assert!(
        close(low, 8.4674, 5e-5) && close(high, 11.8674, 5e-5),
        "{low} to {high}"
    );
    assert!(close(h.weave_speed().unwrap() / MPH, low, 1e-12));
    assert!(close(h.capsize_speed().unwrap() / MPH, high, 1e-12));
}

/// Demonstration 3, "Increasing the inertia of the front wheel ... significantly
/// increases its stability ... slower stable speeds": the lowest stable
/// speed falls all the way from C_f/a_f = 0 to 200 lbm in, by 0.06852 mph
/// per lbm in at the Schwinn's 50 (a 10 % heavier wheel: 0.32148 mph
/// lower). The capsize speed falls faster (0.12489), so the band narrows.
/// The digits are the README's, to the last printed.
#[test]
fn a_heavier_front_wheel_lowers_the_lowest_stable_speed() {
    let t = template("schwinn-varsity");
    let speeds: Vec<f64> = [10.0, 25.0, 40.0, 50.0, 60.0, 75.0, 100.0, 150.0, 200.0]
        .iter()
        .map(|&c| lowest(&t, &[("Cf_over_af", c)]))
        .collect();
    assert!(speeds.windows(2).all(|w| w[1] < w[0]), "{speeds:?}");
    let h = 0.01;
    let slope =
        (lowest(&t, &[("Cf_over_af", 50.0 + h)]) - lowest(&t, &[("Cf_over_af", 50.0 - h)])) / (2.0 * h);
    assert!(
        close(slope, -0.068518, 5e-7),
        "d V_min / d (C_f/a_f) = {slope} mph per lbm in"
    );
    let ten_percent = lowest(&t, &[]) - lowest(&t, &[("Cf_over_af", 55.0)]);
    assert!(close(ten_percent, 0.32148, 5e-6), "{ten_percent}");
    let capsize = |c: f64| analysis(&t, &[("Cf_over_af", c)]).capsize_speed().unwrap() / MPH;
    let capsize_slope = (capsize(50.0 + h) - capsize(50.0 - h)) / (2.0 * h);
    assert!(close(capsize_slope, -0.12489, 5e-6), "{capsize_slope}");
    assert!(capsize_slope < slope, "{capsize_slope}");
}

/// Demonstration 4, "A bicycle with negative trail can be stabilized by adding a
/// negative spring": the Schwinn with c_f = -1 in is stable at no speed;
/// a steer spring makes it stable in a band for every k_psi at or below
/// -11980.9 lbm in^2/s^2 per rad and for no k_psi above (positive ones
/// included). The band rises and widens as the spring gets stronger, so
/// its widest within the table's 0-50 mph is where its top reaches 50 mph:
/// k_psi = -260193, 37.91 to 50 mph. `optimize` finds the onset, the
/// widest band, and the lowest start of a band at least 1 mph wide
/// (k_psi = -16504, 7.72 to 8.72 mph).
#[test]
fn a_negative_steer_spring_stabilizes_the_schwinn_with_negative_trail() {
    let t = template("schwinn-varsity");
    let trail = ("c_f", -1.0);
    assert!(analysis(&t, &[trail]).intervals.is_empty());
    // Not the `negative-trail` preset (Hand's figure, another bicycle): it
    // is stable above 7.61 mph.
    let other = intervals(&analysis(&template("negative-trail"), &[]));
    assert!(
        close(other[0].0, 7.6108, 5e-5) && other[0].1.is_none(),
        "{other:?}"
    );
    for k in [-11_900.0, -5000.0, 0.0, 1000.0, 1e5, 1e7] {
        assert!(
            analysis(&t, &[trail, ("k_psi", k)]).intervals.is_empty(),
            "k_psi = {k}"
        );
    }
    for k in [-11_990.0, -12_000.0, -1e5, -1e6, -1e8] {
        let iv = intervals(&analysis(&t, &[trail, ("k_psi", k)]));
        assert_eq!(iv.len(), 1, "k_psi = {k}: {iv:?}");
        assert!(iv[0].1.is_some(), "bounded by a capsize speed");
    }
    // The onset, by bisection on "stable at some speed".
    let (mut stable, mut unstable) = (-12_000.0, -11_900.0);
    while unstable - stable > 1e-6 {
        let mid = 0.5 * (stable + unstable);
        if analysis(&t, &[trail, ("k_psi", mid)]).intervals.is_empty() {
            unstable = mid;
        } else {
            stable = mid;
        }
    }
    assert!(close(stable, -11_980.86, 0.01), "onset at k_psi = {stable}");
    let onset_band = intervals(&analysis(&t, &[trail, ("k_psi", stable)]));
    assert!(close(onset_band[0].0, 5.5646, 1e-3), "{onset_band:?}");

    // optimize, over a base with the negative trail.
    let mut set = preset("schwinn-varsity").unwrap().set;
    set.values.insert("c_f".into(), -1.0);
    let t = set.template().unwrap();
    let k_psi = t.field("k_psi").unwrap();
    let bounds = [Bounds {
        field: k_psi,
        low: -1e6,
        high: 0.0,
    }];
    let speeds = |min_width: f64| Speeds {
        width_limit: LIMIT,
        min_width,
        scope: None,
    };
    let widest = optimize(
        &t,
        &bounds,
        Objective::MaxStableWidth,
        speeds(0.0),
        Admit::Plausible,
    )
    .unwrap();
    let (k, s) = (widest.values.get(k_psi), widest.summary);
    assert!(close(k, -260_193.0, 5.0), "widest band at k_psi = {k}");
    assert!(close(s.lowest.unwrap() / MPH, 37.906, 1e-3), "{s:?}");
    assert!(close(s.width / MPH, 12.094, 1e-3), "{s:?}");
    assert!(close(s.capsize.unwrap() / MPH, 50.0, 1e-3), "{s:?}");
    // The lowest stable speed, of a band of any width: the onset.
    let slowest = optimize(
        &t,
        &bounds,
        Objective::MinStableSpeed,
        speeds(0.0),
        Admit::Plausible,
    )
    .unwrap();
    let k = slowest.values.get(k_psi);
    assert!(close(k, stable, 0.01), "{k}");
    // Of a band at least 1 mph wide: a stiffer spring, a faster start.
    let wide = optimize(
        &t,
        &bounds,
        Objective::MinStableSpeed,
        speeds(MPH),
        Admit::Plausible,
    )
    .unwrap();
    let band = wide.summary;
    assert!(wide.values.get(k_psi) < stable && band.lowest.unwrap() / MPH > onset_band[0].0);
    let width = (band.capsize.unwrap() - band.lowest.unwrap()) / MPH;
    assert!(close(width, 1.0, 1e-3), "{band:?}");
    assert!(
        close(wide.values.get(k_psi), -16_503.7, 1.0),
        "{}",
        wide.values.get(k_psi)
    );
    assert!(close(band.lowest.unwrap() / MPH, 7.7152, 1e-3), "{band:?}");
}

/// Chapter V: "Because the D and E criterion are always violated the
/// primitive bicycle will never be self-stable", nor with wheels (E stays
/// zero), "the primitive bicycle with wheels could be made stable by
/// individually adding mechanical trail, c_f, negative steering axis tilt,
/// -lambda, or moving the front center of mass forward ... d" (figures
/// 5.5, 5.6, 5.8-5.10). The thesis reads negative tilt as stable "from 6.0
/// to 50+ mph"; the model: above 6.53 mph.
#[test]
fn the_primitive_bicycle_is_never_stable_and_each_change_stabilizes_it() {
    for name in ["primitive", "primitive-wheels"] {
        let h = analysis(&template(name), &[]);
        assert!(h.intervals.is_empty() && h.zero_eigenvalues == 1, "{name}");
        assert_eq!(h.identically_zero.as_slice(), ["E"], "{name}");
    }
    for (name, from) in [
        ("trail", 7.4254),
        ("negative-tilt", 6.5254),
        ("front-offset", 5.9234),
    ] {
        let iv = intervals(&analysis(&template(name), &[]));
        assert_eq!(iv.len(), 1, "{name}: {iv:?}");
        assert!(close(iv[0].0, from, 5e-5) && iv[0].1.is_none(), "{name}: {iv:?}");
    }
    // Each change alone, from the primitive bicycle with wheels: only a
    // nonzero value stabilizes.
    let t = template("primitive-wheels");
    for (field, value) in [("c_f", 1.0), ("lambda", -2.0), ("d", 2.0)] {
        assert!(
            !analysis(&t, &[(field, value)]).intervals.is_empty(),
            "{field} = {value}"
        );
        assert!(analysis(&t, &[(field, 0.0)]).intervals.is_empty(), "{field} = 0");
    }
}

/// The summaries the maps colour by agree with the analysis.
#[test]
fn summaries_are_the_analysis_reduced() {
    let t = template("schwinn-varsity");
    let s: Summary = evaluate(&t, t.base(), LIMIT, None).unwrap();
    let h = analysis(&t, &[]);
    assert_eq!(s.lowest, Some(h.intervals[0].low));
    assert_eq!(s.width, h.intervals[0].high.unwrap() - h.intervals[0].low);
    assert_eq!((s.weave, s.capsize), (h.weave_speed(), h.capsize_speed()));
    assert_eq!(t.units(), Units::Thesis);
    let open = template("trail");
    let s = evaluate(&open, open.base(), LIMIT, None).unwrap();
    assert!(
        close(s.width, LIMIT - s.lowest.unwrap(), 1e-9),
        "an open band is counted up to the limit"
    );
}
