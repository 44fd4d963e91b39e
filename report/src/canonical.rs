//! The benchmark's canonical form with eigenvalues at chosen speeds, the
//! exact stable speeds and crossings: what `whipple canonical` prints and
//! what the studio's `POST /api/analyse` answers.

use crate::eigen;
use crate::json::{self, model_description, pretty};
use crate::stability::check_speeds;
use crate::text;
use crate::uncertainty::{file_spread, spread_json, spread_lines, FileSpread};
use crate::{ReportError, Source};
use serde_json::{json, Value};
use std::io::Write;
use whipple_model::benchmark::Canonical;
use whipple_model::certify::Certified;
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
    /// The closed-form analysis, certified (no eigenvalue cross-check),
    /// and how it was certified.
    pub certified: Certified,
    /// Base speed units per m/s.
    pub to_base: f64,
    /// The parameters' warnings and the analysis's.
    pub warnings: Vec<Warning>,
    /// The file's standard deviations propagated to the speeds (linear).
    pub uncertainty: FileSpread,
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
        Ok(CanonicalReport {
            source,
            canonical,
            eigenvalues,
            warnings: source.warnings(&certified.hurwitz.intervals),
            certified,
            to_base,
            uncertainty: file_spread(source),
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
        let mut v = self.json_without_eigenvalues();
        v["eigenvalues"] = self.eigenvalues.iter().map(eigenvalues_at).collect();
        v
    }

    /// Every key of [`Self::json_value`], the eigenvalues an empty array.
    fn json_without_eigenvalues(&self) -> Value {
        let (source, h) = (self.source, &self.certified.hurwitz);
        let units = source.set.units;
        let m = |a: [[f64; 2]; 2]| json!([a[0], a[1]]);
        let mut v = json!({
            "name": source.name,
            "model": model_description(source),
            "coordinates": "roll phi (= chi_r, right positive), steer delta (= -psi, right positive)",
            "form": "M q'' + (C0 + V C1) q' + (g K0 + V K1 + V^2 K2) q = f (C0, K1 zero without additions)",
            "units": { "system": units.name(), "parameters": units.describe(), "speeds": "m/s", "eigenvalues": "1/s" },
            "notes": source.notes(self.uncertainty.is_some()).collect::<Vec<_>>(),
            "warnings": json::warnings(source, &self.warnings),
            "g": source.conversion.design.hand.g,
            "eigenvalues": [],
            "stable_intervals": json::intervals(&h.intervals, self.to_base),
            "crossings": json::crossings(&h.crossings, self.to_base),
            "weave_speed": h.weave_speed().map(|w| w / self.to_base),
            "capsize_speed": h.capsize_speed().map(|w| w / self.to_base),
            "uncertainty": spread_json(&self.uncertainty, self.to_base),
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
        let mut out = Vec::new();
        self.write_json(&mut out).expect("writing to memory");
        String::from_utf8(out).expect("JSON is UTF-8")
    }

    /// Writes [`Self::json`] to `w` a speed at a time: the bytes of
    /// [`crate::json::pretty`] of [`Self::json_value`], in memory that does
    /// not grow with the number of speeds (the value of 10^5 speeds took
    /// 0.8 GB).
    pub fn write_json(&self, w: &mut dyn Write) -> std::io::Result<()> {
        let whole = pretty(&self.json_without_eigenvalues());
        let (head, tail) = whole
            .split_once(EMPTY_EIGENVALUES)
            .expect("the top-level eigenvalues key, sorted among the others");
        w.write_all(head.as_bytes())?;
        if self.eigenvalues.is_empty() {
            w.write_all(EMPTY_EIGENVALUES.as_bytes())?;
        } else {
            w.write_all(b"\n  \"eigenvalues\": [")?;
            for (i, e) in self.eigenvalues.iter().enumerate() {
                let item =
                    serde_json::to_string_pretty(&eigenvalues_at(e)).expect("JSON of numbers serialises");
                w.write_all(if i == 0 { b"\n" } else { b",\n" })?;
                for (k, line) in item.lines().enumerate() {
                    if k > 0 {
                        w.write_all(b"\n")?;
                    }
                    write!(w, "    {line}")?;
                }
            }
            w.write_all(b"\n  ],")?;
        }
        w.write_all(tail.as_bytes())
    }

    /// The report as text.
    pub fn text(&self) -> String {
        let mut out = Vec::new();
        self.write_text(&mut out).expect("writing to memory");
        String::from_utf8(out).expect("text is UTF-8")
    }

    /// Writes [`Self::text`] to `w`, a line of eigenvalues at a time.
    pub fn write_text(&self, w: &mut dyn Write) -> std::io::Result<()> {
        let (source, h) = (self.source, &self.certified.hurwitz);
        let mut o = format!("whipple canonical: {} ({})\n", source.name, source.description);
        o += &format!(
            "model: {}; roll phi (= chi_r) and steer delta (= -psi), right positive; SI form\n\
             M q'' + (C0 + V C1) q' + (g K0 + V K1 + V^2 K2) q = f, speeds in m/s\n",
            model_description(source)
        );
        for n in source.notes(self.uncertainty.is_some()) {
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
        w.write_all(o.as_bytes())?;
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
            writeln!(w, "  {:>6} m/s: {}", fixed(*s, 2), parts.join(", "))?;
        }
        let mut o = String::from("\nStable speeds (exact):\n");
        o += &format!("  {}\n", text::intervals(h, self.to_base, "m/s"));
        o += &text::certification(&self.certified, self.to_base, "m/s");
        o += &text::crossings(h, self.to_base, "m/s");
        o += &spread_lines(&self.uncertainty, self.to_base, "m/s").unwrap_or_default();
        w.write_all(o.as_bytes())
    }
}

/// The top-level `eigenvalues` key, empty, as [`crate::json::pretty`] prints it.
const EMPTY_EIGENVALUES: &str = "\n  \"eigenvalues\": [],";

/// The JSON of the eigenvalues at one speed.
fn eigenvalues_at((s, z): &(f64, [Complex; 4])) -> Value {
    json!({ "speed": s, "eigenvalues": z.iter().map(|z| json!({ "re": z.re, "im": z.im })).collect::<Vec<_>>() })
}
