//! The JSON pieces the reports share: intervals, crossings, warnings, the
//! model's description; every key always present, absent things `null`.

use crate::source::Source;
use serde_json::{json, Value};
use whipple_model::certify::Certified;
use whipple_model::design::Augmentation;
use whipple_model::hurwitz::{Crossing, Interval};
use whipple_model::number::compact;
use whipple_model::plausibility::Warning;
use whipple_model::system::{SpeedModel, SpeedPolynomial, CHARACTERISTIC_DEGREES};

/// The crossings, speeds divided by `factor` (base units per report unit).
pub fn crossings(crossings: &[Crossing], factor: f64) -> Value {
    crossings
        .iter()
        .map(|c| {
            json!({
                "speed": c.speed / factor,
                "mode": c.mode.name(),
                "direction": c.direction.name(),
                "frequency": c.frequency,
            })
        })
        .collect()
}

/// Where the certified analysis could not decide (`conditioning`: speed
/// ranges `{low, high}` divided by `factor`, empty when certified) and the
/// bits of the arithmetic that decided it (`certified_precision`, null when
/// nothing did): two keys every report with stable speeds has.
pub fn certification(c: &Certified, factor: f64) -> [(&'static str, Value); 2] {
    let ranges: Vec<Value> = c
        .conditioning
        .iter()
        .map(|r| json!({ "low": r.low / factor, "high": r.high / factor }))
        .collect();
    [
        ("conditioning", Value::Array(ranges)),
        ("certified_precision", json!(c.precision)),
    ]
}

/// The stable intervals as `[low, high]` pairs (`high` null when unbounded).
pub fn intervals(intervals: &[Interval], factor: f64) -> Value {
    Value::Array(
        intervals
            .iter()
            .map(|iv| json!([iv.low / factor, iv.high.map(|h| h / factor)]))
            .collect(),
    )
}

/// The warnings, each with the file position of its subject (or null).
pub fn warnings(source: &Source, warnings: &[Warning]) -> Value {
    warnings
        .iter()
        .map(|w| {
            json!({
                "subject": w.subject,
                "value": w.value,
                "plausible": w.plausible,
                "message": w.message,
                "at": source.set.location(Some(&w.subject)),
            })
        })
        .collect()
}

/// The velocity coefficients by name (`a0`, `b0`, `b1`, ..., `e4`): every
/// one a model can have ([`CHARACTERISTIC_DEGREES`]), zeros too, so that
/// the keys never depend on the design.
pub fn velocity_coefficients(model: &SpeedModel) -> Value {
    let mut map = serde_json::Map::new();
    for ((letter, p), degree) in ["a", "b", "c", "d", "e"]
        .iter()
        .zip(model.characteristic())
        .zip(CHARACTERISTIC_DEGREES)
    {
        map.extend(keyed(p, letter, 0, degree + 1));
    }
    Value::Object(map)
}

/// `name_k` for `k` in `0..terms`: the coefficient of `V^(k + shift)` in
/// `p`, every key present (0 where zero); higher coefficients are zero by
/// the degree bounds ([`CHARACTERISTIC_DEGREES`], [`whipple_model::system::ROUTH_DEGREES`]).
pub fn keyed(p: &SpeedPolynomial, name: &str, shift: usize, terms: usize) -> serde_json::Map<String, Value> {
    debug_assert!(p[(terms + shift).min(p.len())..].iter().all(|c| *c == 0.0));
    (0..terms)
        .map(|k| {
            (
                format!("{name}{k}"),
                json!(p.get(k + shift).copied().unwrap_or(0.0)),
            )
        })
        .collect()
}

/// The power of `V` the 7th criterion is divided by: the lowest in (4.7a),
/// at most 2 (as [`whipple_model::hurwitz::criteria`] does).
pub fn routh7_shift(model: &SpeedModel) -> usize {
    model.hurwitz()[1]
        .iter()
        .position(|c| *c != 0.0)
        .unwrap_or(0)
        .min(2)
}

/// `basic`, or the additions with their values.
pub fn model_description(source: &Source) -> String {
    let a = &source.conversion.design.augmentation;
    if a.is_zero() {
        return "basic".into();
    }
    let parts: Vec<String> = Augmentation::NAMES
        .iter()
        .zip(a.values())
        .map(|(n, v)| format!("{n} = {}", compact(v)))
        .collect();
    format!("basic with additions ({})", parts.join(", "))
}

/// `v` pretty-printed, with a final newline.
pub fn pretty(v: &Value) -> String {
    let mut s = serde_json::to_string_pretty(v).expect("JSON of numbers serialises");
    s.push('\n');
    s
}

/// The seven Routh–Hurwitz criteria at each of `speeds` (m/s; `factor`
/// base units each): their values and which are violated.
pub fn criteria(model: &SpeedModel, speeds: &[f64], factor: f64) -> Value {
    let rows: Vec<Value> = speeds
        .iter()
        .map(|&s| {
            let v = whipple_model::hurwitz::criteria(model, s * factor);
            let bad = whipple_model::hurwitz::violated(&v);
            let names: Vec<&str> = whipple_model::hurwitz::CRITERIA
                .iter()
                .zip(bad)
                .filter(|x| x.1)
                .map(|x| *x.0)
                .collect();
            json!({ "speed": s, "values": v.to_vec(), "violated": names })
        })
        .collect();
    json!({ "names": whipple_model::hurwitz::CRITERIA, "rows": rows })
}
