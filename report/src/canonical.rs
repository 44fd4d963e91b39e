//! The benchmark's canonical form with eigenvalues at chosen speeds, the
//! exact stable speeds and crossings: what `whipple canonical` prints and
//! what the studio's `POST /api/analyse` answers.

use crate::eigen;
use crate::json::{self, model_description, pretty};
use crate::stability::check_speeds;
use crate::text;
use crate::{ReportError, Source};
use serde_json::{json, Value};
use whipple_model::benchmark::Canonical;
use whipple_model::certify::Certified;
use whipple_model::hurwitz::Hurwitz;
use whipple_model::number::fixed;
use whipple_model::plausibility::Warning;
use whipple_model::system::Complex;

/// Whether a canonical matrix block is present (nonzero).
fn present(a: &[[f64; 2]; 2]) -> bool {
    a.iter().flatten().any(|x| *x != 0.0)
}

/// What `whipple canonical` reports.
pub struct CanonicalReport<'a> {
    /// The bicycle.
    pub source: &'a Source,
    /// M, C0, C1, K0, K1, K2 (roll, steer).
    pub canonical: Canonical,
    /// The eigenvalues at each requested speed (m/s).
    pub eigenvalues: Vec<(f64, [Complex; 4])>,
    /// The closed-form analysis, certified (no eigenvalue cross-check).
    pub hurwitz: Hurwitz,
    /// How it was certified (its `hurwitz` is the one above).
    pub certified: Certified,
    /// Base speed units per m/s.
    pub to_base: f64,
    /// The parameters' warnings and the analysis's.
    pub warnings: Vec<Warning>,
}

impl<'a> CanonicalReport<'a> {
    /// The report of `source` with eigenvalues at `speeds` (m/s, checked
    /// with [`crate::eigen::check_requested`]); errors name `--speeds`.
    pub fn new(source: &'a Source, speeds: &[f64]) -> Result<CanonicalReport<'a>, ReportError> {
        let model = source.conversion.model;
        let canonical = eigen::canonical(source)?;
        let to_base = source.set.units.per_metre_per_second();
        check_speeds(&model, "--speeds", speeds, to_base, "m/s")?;
        let eigenvalues = eigen::series(source, "--speeds", speeds, to_base, "m/s")?;
        let certified = source.certified();
        let hurwitz = certified.hurwitz.clone();
        Ok(CanonicalReport {
            source,
            canonical,
            eigenvalues,
            warnings: source.warnings(&hurwitz.intervals),
            hurwitz,
            certified,
            to_base,
        })
    }

    /// The blocks: M, C1, K0, K2 always; C0 and K1 when nonzero or `all`
    /// (JSON keeps every key, zeros too).
    fn blocks(&self, all: bool) -> Vec<(&'static str, [[f64; 2]; 2])> {
        let c = &self.canonical;
        [
            ("M", c.m, true),
            ("C0", c.c0, present(&c.c0)),
            ("C1", c.c1, true),
            ("K0", c.k0, true),
            ("K1", c.k1, present(&c.k1)),
            ("K2", c.k2, true),
        ]
        .into_iter()
        .filter(|b| all || b.2)
        .map(|b| (b.0, b.1))
        .collect()
    }

    /// The JSON of `whipple canonical`, as a value.
    pub fn json_value(&self) -> Value {
        let (source, h) = (self.source, &self.hurwitz);
        let units = source.set.units;
        let m = |a: [[f64; 2]; 2]| json!([a[0], a[1]]);
        let eig: Vec<Value> = self
            .eigenvalues
            .iter()
            .map(|(s, z)| json!({ "speed": s, "eigenvalues": z.iter().map(|z| json!({ "re": z.re, "im": z.im })).collect::<Vec<_>>() }))
            .collect();
        let mut v = json!({
            "name": source.name,
            "model": model_description(source),
            "coordinates": "roll phi (= chi_r, right positive), steer delta (= -psi, right positive)",
            "form": "M q'' + (C0 + V C1) q' + (g K0 + V K1 + V^2 K2) q = f (C0, K1 zero without additions)",
            "units": { "system": units.name(), "parameters": units.describe(), "speeds": "m/s", "eigenvalues": "1/s" },
            "notes": source.conversion.notes,
            "warnings": json::warnings(source, &self.warnings),
            "g": source.conversion.design.hand.g,
            "eigenvalues": eig,
            "stable_intervals": json::intervals(&h.intervals, self.to_base),
            "crossings": json::crossings(&h.crossings, self.to_base),
            "weave_speed": h.weave_speed().map(|w| w / self.to_base),
            "capsize_speed": h.capsize_speed().map(|w| w / self.to_base),
        });
        for (name, a) in self.blocks(true) {
            v[name] = m(a);
        }
        for (key, value) in json::certification(&self.certified, self.to_base) {
            v[key] = value;
        }
        v
    }

    /// The JSON of `whipple canonical`, pretty-printed.
    pub fn json(&self) -> String {
        pretty(&self.json_value())
    }

    /// The report as text.
    pub fn text(&self) -> String {
        let (source, h) = (self.source, &self.hurwitz);
        let mut o = format!("whipple canonical: {} ({})\n", source.name, source.description);
        o += &format!(
            "model: {}; roll phi (= chi_r) and steer delta (= -psi), right positive; SI form\n\
             M q'' + (C0 + V C1) q' + (g K0 + V K1 + V^2 K2) q = f, speeds in m/s\n",
            model_description(source)
        );
        for n in &source.conversion.notes {
            o += &format!("note: {n}\n");
        }
        for w in &self.warnings {
            o += &format!("warning: {w}\n");
        }
        o += &format!("g = {}\n", source.conversion.design.hand.g);
        for (name, a) in self.blocks(false) {
            o += &format!(
                "{name:>2} = [{:>20} {:>20}]\n     [{:>20} {:>20}]\n",
                fixed(a[0][0], 14),
                fixed(a[0][1], 14),
                fixed(a[1][0], 14),
                fixed(a[1][1], 14)
            );
        }
        o += "\nEigenvalues [1/s]:\n";
        for (s, z) in &self.eigenvalues {
            let parts: Vec<String> = z
                .iter()
                .map(|z| {
                    let re = fixed(z.re, 10);
                    match z.im {
                        0.0 => re,
                        im => format!(
                            "{re} {}{}i",
                            if im < 0.0 { '-' } else { '+' },
                            fixed(im.abs(), 10)
                        ),
                    }
                })
                .collect();
            o += &format!("  {:>6} m/s: {}\n", fixed(*s, 2), parts.join(", "));
        }
        o += "\nStable speeds (exact):\n";
        o += &format!("  {}\n", text::intervals(h, self.to_base, "m/s"));
        o += &text::certification(&self.certified, self.to_base, "m/s");
        o += &text::crossings(h, self.to_base, "m/s");
        o
    }
}
