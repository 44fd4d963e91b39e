//! `whipple stability` and `whipple canonical`: the thesis's program done
//! exactly, and the benchmark's canonical form.

use crate::plot;
use crate::{CliError, Format};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use whipple_model::benchmark::Canonical;
use whipple_model::generated::{coefficients, Coefficients, Parameters};
use whipple_model::params::ParameterSet;
use whipple_model::presets::{preset, NAMES};
use whipple_model::stability::{
    analyse, capsize_speed, criteria, eigenvalues, stable_intervals, violated, weave_speed, Analysis,
    Interval, CRITERIA,
};
use whipple_model::units::Units;

/// Where the parameters come from.
pub struct Source {
    /// Display name.
    pub name: String,
    /// Description.
    pub description: String,
    /// The set as read.
    pub set: ParameterSet,
}

impl Source {
    /// A preset or a file (exactly one is given; clap enforces it).
    pub fn load(preset_name: Option<&str>, file: Option<&Path>) -> Result<Source, CliError> {
        match (preset_name, file) {
            (Some(n), _) => {
                let p = preset(n).ok_or_else(|| {
                    CliError::Input(format!("unknown preset {n:?}; presets: {}", NAMES.join(", ")))
                })?;
                Ok(Source {
                    name: p.name.to_owned(),
                    description: p.source.to_owned(),
                    set: p.set,
                })
            }
            (None, Some(f)) => {
                let set = ParameterSet::from_file(f)
                    .map_err(|e| CliError::Input(format!("{}: {e}", f.display())))?;
                Ok(Source {
                    name: f.display().to_string(),
                    description: format!("parameters from {}", f.display()),
                    set,
                })
            }
            (None, None) => Err(CliError::Input("give --preset NAME or --params FILE".into())),
        }
    }

    /// Hand's raw parameters, validated.
    pub fn parameters(&self) -> Result<Parameters, CliError> {
        self.set
            .to_hand()
            .map_err(|e| CliError::Input(format!("{}: {e}", self.name)))
    }
}

/// The speed table's range, in table units.
pub struct Range {
    /// First speed.
    pub from: f64,
    /// Last speed (inclusive, within rounding).
    pub to: f64,
    /// Step.
    pub step: f64,
}

impl Range {
    fn speeds(&self) -> Result<Vec<f64>, CliError> {
        let valid_step = self.step.is_finite() && self.step > 0.0;
        if !valid_step || !self.from.is_finite() || !self.to.is_finite() || self.to < self.from {
            return Err(CliError::Input(format!(
                "speed range: need finite --from <= --to and --step > 0 (got {} to {} step {})",
                self.from, self.to, self.step
            )));
        }
        let n = ((self.to - self.from) / self.step + 1e-9).floor() as usize + 1;
        if n > 100_000 {
            return Err(CliError::Input(format!(
                "speed range: {n} rows is too many (at most 100000)"
            )));
        }
        Ok((0..n).map(|i| self.from + i as f64 * self.step).collect())
    }
}

/// Default table: 0.5 to 50 mph in 0.5 mph steps (the program's 100 rows); SI 0.5 to 20 m/s.
pub fn default_range(units: Units) -> Range {
    match units {
        Units::Thesis => Range {
            from: 0.5,
            to: 50.0,
            step: 0.5,
        },
        Units::Si => Range {
            from: 0.5,
            to: 20.0,
            step: 0.5,
        },
    }
}

fn poly(terms: &[(f64, &str)]) -> String {
    terms
        .iter()
        .map(|(c, v)| format!("{c:.8e}{v}"))
        .collect::<Vec<_>>()
        .join(" + ")
}

fn intervals_text(a: &Analysis, factor: f64, unit: &str) -> String {
    if a.intervals.is_empty() {
        return "none".into();
    }
    a.intervals
        .iter()
        .map(|iv| match iv.high {
            Some(h) => format!("{:.4} to {:.4} {unit}", iv.low / factor, h / factor),
            None => format!("above {:.4} {unit}", iv.low / factor),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// `whipple stability`.
pub fn stability(
    source: &Source,
    range: Option<Range>,
    format: Format,
    plot_file: Option<&PathBuf>,
) -> Result<(), CliError> {
    let p = source.parameters()?;
    let units = source.set.units;
    let c = coefficients(&p);
    let a = analyse(c).map_err(|e| CliError::Input(format!("{}: {e}", source.name)))?;
    let factor = units.table_speed_factor();
    let range = range.unwrap_or_else(|| default_range(units));
    let speeds = range.speeds()?;
    let rows: Vec<(f64, [f64; 7], [bool; 7])> = speeds
        .iter()
        .map(|&s| {
            let v = criteria(&c, s * factor);
            (s, v, violated(&v))
        })
        .collect();
    let weave = weave_speed(&c).map(|v| v / factor);
    let capsize = capsize_speed(&c).map(|v| v / factor);
    if let Some(path) = plot_file {
        plot::stability(
            path,
            &source.name,
            &c,
            &a.intervals,
            &speeds,
            factor,
            units.table_speed(),
        )?;
    }
    let out = match format {
        Format::Json => stability_json(source, &c, &a, &rows, factor, weave, capsize),
        _ => stability_text(source, &c, &a, &rows, factor),
    };
    print!("{out}");
    Ok(())
}

fn stability_text(
    source: &Source,
    c: &Coefficients,
    a: &Analysis,
    rows: &[(f64, [f64; 7], [bool; 7])],
    factor: f64,
) -> String {
    let units = source.set.units;
    let (k, r) = (&c.velocity, &c.routh);
    let mut o = format!("whipple stability: {} ({})\n", source.name, source.description);
    o += &format!(
        "units: {}; polynomials in V [{}], table speeds in {}\n",
        units.describe(),
        units.base_speed(),
        units.table_speed()
    );
    for n in &source.set.notes {
        o += &format!("note: {n}\n");
    }
    o += "\nRouth-Hurwitz criteria (Appendix B's output):\n";
    o += &format!("  A   = {} > 0\n", poly(&[(k.a0, "")]));
    o += &format!("  B   = {} > 0\n", poly(&[(k.b1, " V")]));
    o += &format!("  C   = {} > 0\n", poly(&[(k.c0, ""), (k.c2, " V^2")]));
    o += &format!("  D   = {} > 0\n", poly(&[(k.d1, " V"), (k.d3, " V^3")]));
    o += &format!("  E   = {} > 0\n", poly(&[(k.e0, ""), (k.e2, " V^2")]));
    o += &format!(
        "  6th = {} > 0   (BC - AD, 4.6)\n",
        poly(&[(r.v3, " V^3"), (r.v1, " V")])
    );
    o += &format!(
        "  7th = {} > 0   ((BCD - AD^2 - EB^2)/V^2, 4.7a)\n",
        poly(&[(r.r4, " V^4"), (r.r2, " V^2"), (r.r0, "")])
    );
    o += &format!(
        "\nViolated criteria (value <= 0) against speed [{}]:\n",
        units.table_speed()
    );
    o += "     VEL  A B C D E 6 7          7th\n";
    for (s, v, bad) in rows {
        let marks: Vec<&str> = CRITERIA
            .iter()
            .zip(bad)
            .map(|(n, b)| if *b { *n } else { " " })
            .collect();
        o += &format!("  {s:6.2}  {}  {:11.4e}\n", marks.join(" "), v[6]);
    }
    o += "\nStable speeds (closed-form roots of E and (4.7a), with A-D and 4.6):\n";
    if !a.identically_zero.is_empty() {
        o += &format!(
            "  {} vanish{} identically: a zero eigenvalue at every speed, so the bicycle is never asymptotically \
             stable, whatever floating-point eigenvalues suggest.\n",
            a.identically_zero.join(", "),
            if a.identically_zero.len() == 1 { "es" } else { "" }
        );
    }
    o += &format!("  {}\n", intervals_text(a, factor, units.table_speed()));
    let agree = a.eigenvalues_agree();
    o += &format!(
        "  eigenvalue check at {} speeds (inside and between the intervals): {}\n",
        a.cross_check.len(),
        if agree { "agrees" } else { "DISAGREES" }
    );
    o
}

fn interval_json(intervals: &[Interval], factor: f64) -> Value {
    Value::Array(
        intervals
            .iter()
            .map(|iv| json!([iv.low / factor, iv.high.map(|h| h / factor)]))
            .collect(),
    )
}

fn stability_json(
    source: &Source,
    c: &Coefficients,
    a: &Analysis,
    rows: &[(f64, [f64; 7], [bool; 7])],
    factor: f64,
    weave: Option<f64>,
    capsize: Option<f64>,
) -> String {
    let units = source.set.units;
    let (k, r) = (&c.velocity, &c.routh);
    let table: Vec<Value> = rows
        .iter()
        .map(|(s, v, bad)| {
            let names: Vec<&str> = CRITERIA.iter().zip(bad).filter(|x| *x.1).map(|x| *x.0).collect();
            json!({ "speed": s, "violated": names, "criteria": v.to_vec(), "routh7": v[6] })
        })
        .collect();
    let v = json!({
        "name": source.name,
        "source": source.description,
        "units": {
            "system": units.name(),
            "parameters": units.describe(),
            "polynomial_speed": units.base_speed(),
            "table_speed": units.table_speed(),
            "speeds": units.table_speed(),
        },
        "notes": source.set.notes,
        "velocity_coefficients": { "a0": k.a0, "b1": k.b1, "c0": k.c0, "c2": k.c2, "d1": k.d1, "d3": k.d3, "e0": k.e0, "e2": k.e2 },
        "routh6": { "v1": r.v1, "v3": r.v3 },
        "routh7": { "r0": r.r0, "r2": r.r2, "r4": r.r4 },
        "identically_zero": a.identically_zero,
        "never_asymptotically_stable": !a.identically_zero.is_empty(),
        "stable_intervals": interval_json(&a.intervals, factor),
        "weave_speed": weave,
        "capsize_speed": capsize,
        "eigenvalue_check": {
            "agrees": a.eigenvalues_agree(),
            "samples": a.cross_check.iter().map(|(s, stable, ok)| json!({ "speed": s / factor, "stable": stable, "agrees": ok })).collect::<Vec<_>>(),
        },
        "table": table,
    });
    let mut s = serde_json::to_string_pretty(&v).expect("JSON of numbers serialises");
    s.push('\n');
    s
}

/// `whipple canonical`.
pub fn canonical(
    source: &Source,
    speeds: Option<Vec<f64>>,
    plot_file: Option<&PathBuf>,
) -> Result<(), CliError> {
    let p = source.parameters()?;
    let units = source.set.units;
    let c = coefficients(&p);
    let can = Canonical::from_hand(&c.matrices, p.g);
    // Speeds are in m/s; thesis units evaluate at in/s.
    let to_base = match units {
        Units::Si => 1.0,
        Units::Thesis => 1.0 / 0.0254,
    };
    let speeds = speeds.unwrap_or_else(|| (0..=10).map(f64::from).collect());
    if let Some(bad) = speeds.iter().find(|s| !s.is_finite() || **s < 0.0) {
        return Err(CliError::Input(format!(
            "--speeds: {bad} is not a finite non-negative speed"
        )));
    }
    let mut eig = Vec::new();
    for &s in &speeds {
        let z = eigenvalues(&c, s * to_base).map_err(|e| CliError::Input(format!("{}: {e}", source.name)))?;
        eig.push(json!({ "speed": s, "eigenvalues": z.iter().map(|z| json!({ "re": z.re, "im": z.im })).collect::<Vec<_>>() }));
    }
    // Only the intervals are reported here: no eigenvalue cross-check.
    let intervals = stable_intervals(&c).intervals;
    if let Some(path) = plot_file {
        let grid: Vec<f64> = (0..=200).map(|i| f64::from(i) * 0.05).collect();
        plot::eigenvalues_only(path, &source.name, &c, &intervals, &grid, to_base, "m/s")?;
    }
    let m = |a: [[f64; 2]; 2]| json!([a[0], a[1]]);
    let v = json!({
        "name": source.name,
        "coordinates": "roll phi (= chi_r, right positive), steer delta (= -psi, right positive)",
        "units": { "system": units.name(), "parameters": units.describe(), "speeds": "m/s", "eigenvalues": "1/s" },
        "M": m(can.m),
        "C1": m(can.c1),
        "K0": m(can.k0),
        "K2": m(can.k2),
        "g": p.g,
        "eigenvalues": eig,
        "weave_speed": weave_speed(&c).map(|w| w / to_base),
        "capsize_speed": capsize_speed(&c).map(|w| w / to_base),
        "stable_intervals": interval_json(&intervals, to_base),
    });
    let mut s = serde_json::to_string_pretty(&v).expect("JSON of numbers serialises");
    s.push('\n');
    print!("{s}");
    Ok(())
}
