//! `whipple stability` and `whipple canonical`: the thesis's program done
//! exactly, and the benchmark's canonical form (the reports' numbers and
//! JSON are built in `whipple-report`, which the Python package shares).

use crate::output;
use crate::plot;
use crate::{CanonicalFormat, CliError, StabilityFormat};
use std::path::PathBuf;
use whipple_model::hurwitz::CRITERIA;
use whipple_model::number::fixed;
use whipple_model::plausibility::Warning;
use whipple_model::system::SpeedPolynomial;
use whipple_report::canonical::CanonicalReport;
use whipple_report::eigen::{check_requested, series};
use whipple_report::json::{model_description, pretty, routh7_shift};
use whipple_report::stability::{check_speeds, Range, Stability};
use whipple_report::text;
use whipple_report::uncertainty::spread_lines;
pub use whipple_report::Source;

/// Writes a source's notes and `warnings` on stderr.
pub trait Report {
    /// The notes and `warnings` besides the parameters' own, on stderr.
    fn report(&self, warnings: &[Warning]);
    /// [`Report::report`] without the note that the file's uncertainties
    /// are ignored, for a report that propagates them.
    fn report_propagated(&self, warnings: &[Warning]);
}

impl Report for Source {
    fn report(&self, warnings: &[Warning]) {
        for line in self.diagnostics(warnings, false) {
            output::diagnostic(&line);
        }
    }

    fn report_propagated(&self, warnings: &[Warning]) {
        for line in self.diagnostics(warnings, true) {
            output::diagnostic(&line);
        }
    }
}

/// `c_k V^k` for the nonzero coefficients of `p` shifted down by `shift`
/// powers, in `order` of powers, or `0` when there are none.
fn poly(p: &SpeedPolynomial, shift: i32, descending: bool) -> String {
    let mut terms: Vec<String> = p
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != 0.0)
        .map(|(k, c)| match k as i32 - shift {
            0 => format!("{c:.8e}"),
            1 => format!("{c:.8e} V"),
            n => format!("{c:.8e} V^{n}"),
        })
        .collect();
    if descending {
        terms.reverse();
    }
    if terms.is_empty() {
        "0".into()
    } else {
        terms.join(" + ")
    }
}

/// `whipple stability`.
pub fn stability(
    source: &Source,
    range: Option<Range>,
    format: StabilityFormat,
    plot_file: Option<&PathBuf>,
) -> Result<(), CliError> {
    let report = Stability::compute(source, range)?;
    let units = source.set.units;
    let mut stdout_taken = false;
    if let Some(path) = plot_file {
        let units = source.set.units;
        let speeds: Vec<f64> = report.rows.iter().map(|r| r.0).collect();
        let data = series(
            source,
            "--plot",
            &plot::thin(&speeds),
            report.factor,
            units.table_speed(),
        )?;
        let svg = plot::stability(
            &source.name,
            &source.conversion.model,
            &report.analysis.hurwitz.intervals,
            &data,
            report.factor,
            units.table_speed(),
        )?;
        stdout_taken = plot::save(path, &svg, "stability")?;
    }
    match report.uncertainty {
        Some(_) => source.report_propagated(&report.warnings),
        None => source.report(&report.warnings),
    }
    let text = match format {
        StabilityFormat::Json => pretty(&report.json()),
        StabilityFormat::Text => {
            let spread = spread_lines(&report.uncertainty, report.factor, units.table_speed());
            stability_text(&report) + &spread.unwrap_or_default()
        }
    };
    output::report(&text, stdout_taken)?;
    Ok(report.cross_check()?)
}

/// The report as text: the criteria, the table, the intervals and crossings.
fn stability_text(report: &Stability) -> String {
    let (source, h) = (report.source, &report.analysis.hurwitz);
    let units = source.set.units;
    let p = source.conversion.model.criteria_polynomials();
    let mut o = format!("whipple stability: {} ({})\n", source.name, source.description);
    o += &format!(
        "units: {}; polynomials in V [{}], table speeds in {}\n",
        units.describe(),
        units.base_speed(),
        units.table_speed()
    );
    o += &format!("model: {}\n", model_description(source));
    for n in source.notes(report.uncertainty.is_some()) {
        o += &format!("note: {n}\n");
    }
    for w in &report.warnings {
        o += &format!("warning: {w}\n");
    }
    o += "\nRouth-Hurwitz criteria (Appendix B's output):\n";
    for (name, poly_k) in CRITERIA.iter().zip(&p).take(5) {
        o += &format!("  {name}   = {} > 0\n", poly(poly_k, 0, false));
    }
    o += &format!("  6th = {} > 0   (BC - AD, 4.6)\n", poly(&p[5], 0, true));
    let shift = routh7_shift(&source.conversion.model);
    o += &format!(
        "  7th = {} > 0   ((BCD - AD^2 - EB^2)/V^{shift}, 4.7a)\n",
        poly(&p[6], shift as i32, true)
    );
    o += &format!(
        "\nViolated criteria (value <= 0) against speed [{}]:\n",
        units.table_speed()
    );
    o += "     VEL  A B C D E 6 7          7th\n";
    for (s, v, bad) in &report.rows {
        let marks: Vec<&str> = CRITERIA
            .iter()
            .zip(bad)
            .map(|(n, b)| if *b { *n } else { " " })
            .collect();
        o += &format!("  {:>6}  {}  {:11.4e}\n", fixed(*s, 2), marks.join(" "), v[6]);
    }
    o += "\nStable speeds (exact: Routh's count of unstable eigenvalues between the criteria's roots):\n";
    if !h.identically_zero.is_empty() {
        o += &format!(
            "  {} vanish{} identically: a zero eigenvalue at every speed, so the bicycle is never asymptotically \
             stable, whatever floating-point eigenvalues suggest.\n",
            h.identically_zero.join(", "),
            if h.identically_zero.len() == 1 { "es" } else { "" }
        );
    }
    o += &format!("  {}\n", text::intervals(h, report.factor, units.table_speed()));
    o += &text::certification(&report.certified, report.factor, units.table_speed());
    let agree = report.analysis.eigenvalues_agree();
    o += &format!(
        "  eigenvalue check at {} speeds (inside and between the intervals): {}\n",
        report.analysis.cross_check.len(),
        if agree { "agrees" } else { "DISAGREES" }
    );
    o += &text::crossings(h, report.factor, units.table_speed());
    o
}

/// `--speeds` (default 0, 1, ..., 10 m/s): finite, non-negative, at most `MAX_SPEEDS`.
fn requested_speeds(speeds: Option<Vec<f64>>) -> Result<Vec<f64>, CliError> {
    let speeds = speeds.unwrap_or_else(|| (0..=10).map(f64::from).collect());
    check_requested(&speeds)?;
    Ok(speeds)
}

/// `whipple canonical`.
pub fn canonical(
    source: &Source,
    speeds: Option<Vec<f64>>,
    format: CanonicalFormat,
    plot_file: Option<&PathBuf>,
) -> Result<(), CliError> {
    let model = source.conversion.model;
    let units = source.set.units;
    // Speeds are in m/s; thesis units evaluate at in/s.
    let to_base = units.per_metre_per_second();
    let speeds = requested_speeds(speeds)?;
    // Only the closed form is reported here: no eigenvalue cross-check.
    let report = CanonicalReport::new(source, &speeds)?;
    let h = &report.certified.hurwitz;
    let mut stdout_taken = false;
    if let Some(path) = plot_file {
        let grid: Vec<f64> = (0..=200).map(|i| f64::from(i) * 0.05).collect();
        check_speeds(&model, "--plot", &grid, to_base, "m/s")?;
        let data = series(source, "--plot", &grid, to_base, "m/s")?;
        let svg = plot::eigenvalues_only(&source.name, &h.intervals, &data, to_base, "m/s")?;
        stdout_taken = plot::save(path, &svg, "canonical")?;
    }
    match report.uncertainty {
        Some(_) => source.report_propagated(&report.warnings),
        None => source.report(&report.warnings),
    }
    output::stream(stdout_taken, |w| match format {
        CanonicalFormat::Json => report.write_json(w),
        CanonicalFormat::Text => report.write_text(w),
    })
}
