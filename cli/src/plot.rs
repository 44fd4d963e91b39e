//! SVG plots: eigenvalues (real and imaginary parts) against speed with the
//! stable range shaded, and the Routh–Hurwitz criteria against speed.

use crate::CliError;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use std::path::Path;
use whipple_model::generated::Coefficients;
use whipple_model::stability::{criteria, eigenvalues, Interval, CRITERIA};

/// Draws into a white SVG canvas of `size` at `path` (only `.svg` names).
fn with_svg(
    path: &Path,
    size: (u32, u32),
    draw: impl FnOnce(&Area) -> Result<(), CliError>,
) -> Result<(), CliError> {
    if path.extension().and_then(|e| e.to_str()) != Some("svg") {
        return Err(CliError::Input(format!(
            "--plot {}: only SVG output is supported (use a .svg file name)",
            path.display()
        )));
    }
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(draw_err)?;
    draw(&root)?;
    root.present().map_err(draw_err)
}

fn draw_err(e: impl std::fmt::Display) -> CliError {
    CliError::Input(format!("plot: {e}"))
}

/// Eigenvalues at each speed, in display units (`factor` base units per display unit).
fn eigen_series(
    c: &Coefficients,
    speeds: &[f64],
    factor: f64,
) -> Vec<(f64, [whipple_model::stability::Complex; 4])> {
    speeds
        .iter()
        .filter_map(|&s| eigenvalues(c, s * factor).ok().map(|z| (s, z)))
        .collect()
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A titled chart with speed on the horizontal axis and its mesh drawn.
fn speed_chart<'a, 'b>(
    area: &'a Area<'b>,
    title: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    unit: &str,
    y_desc: &str,
) -> Result<Chart<'a, 'b>, CliError> {
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(55)
        .build_cartesian_2d(x, y)
        .map_err(draw_err)?;
    chart
        .configure_mesh()
        .x_desc(format!("speed [{unit}]"))
        .y_desc(y_desc)
        .draw()
        .map_err(draw_err)?;
    Ok(chart)
}

/// The legend of the series drawn so far.
fn legend<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>) -> Result<(), CliError> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(draw_err)
}

fn eigen_panel(
    area: &Area,
    title: &str,
    c: &Coefficients,
    intervals: &[Interval],
    speeds: &[f64],
    factor: f64,
    unit: &str,
) -> Result<(), CliError> {
    let data = eigen_series(c, speeds, factor);
    let (lo, hi) = (
        speeds.first().copied().unwrap_or(0.0),
        speeds.last().copied().unwrap_or(1.0),
    );
    let mut ymin = f64::INFINITY;
    let mut ymax = f64::NEG_INFINITY;
    for (_, z) in &data {
        for w in z {
            ymin = ymin.min(w.re).min(w.im);
            ymax = ymax.max(w.re).max(w.im);
        }
    }
    let span = (ymax - ymin).max(1e-9);
    let (ymin, ymax) = (ymin - 0.05 * span, ymax + 0.05 * span);
    let mut chart = speed_chart(area, title, lo..hi, ymin..ymax, unit, "eigenvalue [1/s]")?;
    for iv in intervals {
        let x0 = (iv.low / factor).max(lo);
        let x1 = iv.high.map_or(hi, |h| (h / factor).min(hi));
        if x0 < x1 {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x0, ymin), (x1, ymax)],
                    GREEN.mix(0.15).filled(),
                )))
                .map_err(draw_err)?
                .label("stable")
                .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 15, y + 5)], GREEN.mix(0.3).filled()));
        }
    }
    chart
        .draw_series(LineSeries::new([(lo, 0.0), (hi, 0.0)], BLACK.mix(0.5)))
        .map_err(draw_err)?;
    for k in 0..4 {
        let re: Vec<(f64, f64)> = data.iter().map(|(s, z)| (*s, z[k].re)).collect();
        let im: Vec<(f64, f64)> = data.iter().map(|(s, z)| (*s, z[k].im)).collect();
        let s = chart
            .draw_series(re.iter().map(|&p| Circle::new(p, 2, BLUE.filled())))
            .map_err(draw_err)?;
        if k == 0 {
            s.label("real part")
                .legend(|(x, y)| Circle::new((x + 7, y), 3, BLUE.filled()));
        }
        let s = chart
            .draw_series(im.iter().map(|&p| Circle::new(p, 2, RED.filled())))
            .map_err(draw_err)?;
        if k == 0 {
            s.label("imaginary part")
                .legend(|(x, y)| Circle::new((x + 7, y), 3, RED.filled()));
        }
    }
    legend(&mut chart)
}

/// Eigenvalues and criteria against speed, one SVG with two panels.
pub fn stability(
    path: &Path,
    name: &str,
    c: &Coefficients,
    intervals: &[Interval],
    speeds: &[f64],
    factor: f64,
    unit: &str,
) -> Result<(), CliError> {
    with_svg(path, (900, 900), |root| {
        let (top, bottom) = root.split_vertically(450);
        eigen_panel(
            &top,
            &format!("{name}: eigenvalues"),
            c,
            intervals,
            speeds,
            factor,
            unit,
        )?;
        // Criteria, each scaled by its largest magnitude over the range.
        let values: Vec<[f64; 7]> = speeds.iter().map(|&s| criteria(c, s * factor)).collect();
        let (lo, hi) = (
            speeds.first().copied().unwrap_or(0.0),
            speeds.last().copied().unwrap_or(1.0),
        );
        let title = format!("{name}: Routh-Hurwitz criteria (each / max |value|)");
        let mut chart = speed_chart(
            &bottom,
            &title,
            lo..hi,
            -1.05..1.05,
            unit,
            "criterion (positive = met)",
        )?;
        chart
            .draw_series(LineSeries::new([(lo, 0.0), (hi, 0.0)], BLACK.mix(0.5)))
            .map_err(draw_err)?;
        for (k, label) in CRITERIA.iter().enumerate() {
            let max = values.iter().map(|v| v[k].abs()).fold(0.0, f64::max);
            if max == 0.0 {
                continue;
            }
            let color = Palette99::pick(k).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    speeds.iter().zip(&values).map(|(s, v)| (*s, v[k] / max)),
                    color.stroke_width(2),
                ))
                .map_err(draw_err)?
                .label(*label)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 15, y)], color.stroke_width(2)));
        }
        legend(&mut chart)
    })
}

/// Eigenvalues against speed (the benchmark's figure), stable range shaded.
pub fn eigenvalues_only(
    path: &Path,
    name: &str,
    c: &Coefficients,
    intervals: &[Interval],
    speeds: &[f64],
    factor: f64,
    unit: &str,
) -> Result<(), CliError> {
    with_svg(path, (900, 500), |root| {
        eigen_panel(
            root,
            &format!("{name}: eigenvalues"),
            c,
            intervals,
            speeds,
            factor,
            unit,
        )
    })
}
