//! The analyses in words, as the text reports print them: stable
//! intervals and crossings, numbers in fixed-width form
//! ([`whipple_model::number::fixed`]).

use whipple_model::certify::Certified;
use whipple_model::hurwitz::{self, Hurwitz};
use whipple_model::number::fixed;

/// The stable intervals in words (`8.4674 to 11.8674 mph`), or `none`.
pub fn intervals(h: &Hurwitz, factor: f64, unit: &str) -> String {
    if h.intervals.is_empty() {
        return "none".into();
    }
    h.intervals
        .iter()
        .map(|iv| match iv.high {
            Some(h) => format!("{} to {} {unit}", fixed(iv.low / factor, 4), fixed(h / factor, 4)),
            None => format!("above {} {unit}", fixed(iv.low / factor, 4)),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// How the stable speeds were certified, as a text line (speeds divided by
/// `factor`, in `unit`).
pub fn certification(c: &Certified, factor: f64, unit: &str) -> String {
    match c.precision {
        Some(53) => "  certified for the parameters as written (f64 interval arithmetic)
"
        .into(),
        Some(bits) => format!(
            "  certified for the parameters as written ({bits}-bit interval arithmetic)
"
        ),
        None => {
            let ranges: Vec<String> = c
                .conditioning
                .iter()
                .map(|r| {
                    format!(
                        "{} to {} {unit}",
                        fixed(r.low / factor, 6),
                        fixed(r.high / factor, 6)
                    )
                })
                .collect();
            format!(
                "  NOT certified: between {} the crossings coincide to about 1e-36 (a degenerate design); \
                 the answer above is exact only for the rounded coefficients there\n",
                ranges.join(", ")
            )
        }
    }
}

/// The crossings, the weave and the capsize speed, as text lines.
pub fn crossings(h: &Hurwitz, factor: f64, unit: &str) -> String {
    let mut o = String::from(
        "\nCrossings of the imaginary axis (closed form: sign changes of E and of (4.7a) with D/B > 0):\n",
    );
    if h.crossings.is_empty() {
        o += "  none at any positive speed\n";
    }
    for c in &h.crossings {
        let what = match c.mode {
            hurwitz::Mode::Oscillatory => format!("oscillatory, +-{} i rad/s", fixed(c.frequency, 6)),
            hurwitz::Mode::Real => "real, through zero".into(),
        };
        o += &format!(
            "  {:>10} {unit}  {what}, {}\n",
            fixed(c.speed / factor, 4),
            c.direction.name()
        );
    }
    let speed = |v: Option<f64>| v.map_or("none".into(), |v| format!("{} {unit}", fixed(v / factor, 4)));
    o += &format!(
        "  weave speed (lowest stabilizing oscillatory crossing): {}\n  capsize speed (lowest destabilizing real crossing): {}\n",
        speed(h.weave_speed()),
        speed(h.capsize_speed())
    );
    o
}
