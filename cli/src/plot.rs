//! SVG plots: eigenvalues (real and imaginary parts) against speed with the
//! stable range shaded, and the Routh–Hurwitz criteria against speed.

use crate::{output, CliError};
use plotters::prelude::*;
use std::path::Path;
use whipple_explore::chart::{self, Area, Key};
use whipple_model::hurwitz::{criteria, Interval, CRITERIA};
use whipple_model::system::{Complex, SpeedModel};

/// Writes a drawn plot to `path` (only `.svg` names, or `-` for stdout),
/// atomically, marked as written by `command` (and only over a plot that
/// command wrote): whether it took stdout ([`output::write_all`]).
pub fn save(path: &Path, svg: &str, command: &str) -> Result<bool, CliError> {
    save_as("--plot", path, svg, command)
}

/// [`save`] for a plot named by another option (`--bode`).
pub fn save_as(option: &str, path: &Path, svg: &str, command: &str) -> Result<bool, CliError> {
    let marker = format!("{}{command}", whipple_model::output::PREFIX);
    let content = whipple_model::output::marked_xml(&marker, svg);
    output::write_all(&[output::Output {
        option,
        path,
        marker: &marker,
        extensions: &["svg"],
        content: &[content.as_bytes()],
    }])
}

/// Draws into a white SVG canvas of `size`, returned as text.
pub(crate) fn with_svg(
    size: (u32, u32),
    draw: impl FnOnce(&Area) -> Result<(), CliError>,
) -> Result<String, CliError> {
    chart::register_font();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        draw(&root)?;
        root.present().map_err(draw_err)?;
    }
    Ok(svg)
}

pub(crate) fn draw_err(e: impl std::fmt::Display) -> CliError {
    CliError::Input(format!("--plot: {e}"))
}

/// An axis range covering the finite `values` with a `margin` (a fraction
/// of their span) each side, of nonzero finite width: the axis ticks of an
/// empty, infinite or NaN range never finish computing. An error when there
/// is nothing finite to draw.
pub(crate) fn axis(
    values: impl IntoIterator<Item = f64>,
    what: &str,
    margin: f64,
) -> Result<std::ops::Range<f64>, CliError> {
    let (lo, hi) = values
        .into_iter()
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        });
    if lo > hi {
        return Err(CliError::Input(format!("--plot: no finite {what} to draw")));
    }
    // A single value gets a unit-wide (or relatively as wide) axis.
    let pad = if hi > lo {
        margin * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    let range = (lo - pad)..(hi + pad);
    if !(range.end - range.start).is_finite() {
        return Err(CliError::Input(format!(
            "--plot: the {what} span {lo:e} to {hi:e}, too wide to draw"
        )));
    }
    Ok(range)
}

/// The most speeds a plot draws: more points than the 900-pixel width
/// shows nothing more and makes a file of tens of megabytes.
const MAX_POINTS: usize = 1000;

/// `speeds` thinned evenly to at most [`MAX_POINTS`], first and last kept.
pub fn thin(speeds: &[f64]) -> Vec<f64> {
    if speeds.len() <= MAX_POINTS {
        return speeds.to_vec();
    }
    let last = speeds.len() - 1;
    (0..MAX_POINTS)
        .map(|i| speeds[i * last / (MAX_POINTS - 1)])
        .collect()
}

/// Eigenvalues against speed: (speed in display units, eigenvalues).
pub type Series = [(f64, [Complex; 4])];

fn eigen_panel(
    area: &Area,
    title: &str,
    intervals: &[Interval],
    data: &Series,
    factor: f64,
    unit: &str,
) -> Result<(), CliError> {
    let x = axis(data.iter().map(|d| d.0), "speeds", 0.0)?;
    let y = axis(
        data.iter().flat_map(|(_, z)| z.iter().flat_map(|w| [w.re, w.im])),
        "eigenvalues",
        0.05,
    )?;
    let (lo, hi, ymin, ymax) = (x.start, x.end, y.start, y.end);
    let bands: Vec<(f64, f64)> = intervals
        .iter()
        .map(|iv| {
            (
                (iv.low / factor).max(lo),
                iv.high.map_or(hi, |h| (h / factor).min(hi)),
            )
        })
        .filter(|(x0, x1)| x0 < x1)
        .collect();
    let mut entries = vec![
        (Key::Dot(BLUE), "real part".to_string()),
        (Key::Dot(RED), "imaginary part".to_string()),
    ];
    if !bands.is_empty() {
        entries.insert(0, (Key::Band(GREEN.mix(0.3)), "stable".to_string()));
    }
    let (area, column) = chart::beside(area, &entries).map_err(draw_err)?;
    let mut chart = chart::speed_chart(&area, title, x, y, unit, "eigenvalue [1/s]").map_err(draw_err)?;
    let shaded = bands
        .iter()
        .map(|&(x0, x1)| Rectangle::new([(x0, ymin), (x1, ymax)], GREEN.mix(0.15).filled()));
    chart.draw_series(shaded).map_err(draw_err)?;
    chart
        .draw_series(LineSeries::new([(lo, 0.0), (hi, 0.0)], BLACK.mix(0.5)))
        .map_err(draw_err)?;
    for k in 0..4 {
        let re = data
            .iter()
            .map(|(s, z)| Circle::new((*s, z[k].re), 2, BLUE.filled()));
        chart.draw_series(re).map_err(draw_err)?;
        let im = data
            .iter()
            .map(|(s, z)| Circle::new((*s, z[k].im), 2, RED.filled()));
        chart.draw_series(im).map_err(draw_err)?;
    }
    chart::legend_beside(&column, &chart, &entries).map_err(draw_err)
}

/// The colour of criterion `k`.
fn criterion_colour(k: usize) -> RGBColor {
    let (r, g, b) = Palette99::pick(k).rgb();
    RGBColor(r, g, b)
}

/// Eigenvalues and criteria against speed, one SVG with two panels.
pub fn stability(
    name: &str,
    model: &SpeedModel,
    intervals: &[Interval],
    data: &Series,
    factor: f64,
    unit: &str,
) -> Result<String, CliError> {
    with_svg((900, 900), |root| {
        let (top, bottom) = root.split_vertically(450);
        eigen_panel(
            &top,
            &format!("{name}: eigenvalues"),
            intervals,
            data,
            factor,
            unit,
        )?;
        // Criteria, each scaled by its largest magnitude over the range.
        let speeds: Vec<f64> = data.iter().map(|d| d.0).collect();
        let values: Vec<[f64; 7]> = speeds.iter().map(|&s| criteria(model, s * factor)).collect();
        let x = axis(speeds.iter().copied(), "speeds", 0.0)?;
        let (lo, hi) = (x.start, x.end);
        let title = format!("{name}: Routh-Hurwitz criteria (each / max |value|)");
        let shown: Vec<(usize, f64)> = (0..CRITERIA.len())
            .map(|k| (k, values.iter().map(|v| v[k].abs()).fold(0.0, f64::max)))
            .filter(|(_, max)| *max != 0.0 && max.is_finite())
            .collect();
        let entries: Vec<(Key, String)> = shown
            .iter()
            .map(|&(k, _)| (Key::Line(criterion_colour(k)), CRITERIA[k].to_string()))
            .collect();
        let (bottom, column) = chart::beside(&bottom, &entries).map_err(draw_err)?;
        let mut chart = chart::speed_chart(
            &bottom,
            &title,
            x,
            -1.05..1.05,
            unit,
            "criterion (positive = met)",
        )
        .map_err(draw_err)?;
        chart
            .draw_series(LineSeries::new([(lo, 0.0), (hi, 0.0)], BLACK.mix(0.5)))
            .map_err(draw_err)?;
        for &(k, max) in &shown {
            chart
                .draw_series(LineSeries::new(
                    speeds.iter().zip(&values).map(|(s, v)| (*s, v[k] / max)),
                    criterion_colour(k).stroke_width(2),
                ))
                .map_err(draw_err)?;
        }
        chart::legend_beside(&column, &chart, &entries).map_err(draw_err)
    })
}

/// Eigenvalues against speed (the benchmark's figure), stable range shaded.
pub fn eigenvalues_only(
    name: &str,
    intervals: &[Interval],
    data: &Series,
    factor: f64,
    unit: &str,
) -> Result<String, CliError> {
    with_svg((900, 500), |root| {
        eigen_panel(
            root,
            &format!("{name}: eigenvalues"),
            intervals,
            data,
            factor,
            unit,
        )
    })
}

#[cfg(test)]
mod tests {
    use super::{axis, thin, MAX_POINTS};

    #[test]
    fn long_tables_are_thinned_for_plotting() {
        let speeds: Vec<f64> = (0..100_000).map(f64::from).collect();
        let t = thin(&speeds);
        assert_eq!((t.len(), t[0], t[MAX_POINTS - 1]), (MAX_POINTS, 0.0, 99_999.0));
        assert!(t.windows(2).all(|w| w[1] > w[0]));
        assert_eq!(thin(&speeds[..10]), &speeds[..10]);
    }

    #[test]
    fn axes_are_finite_and_never_empty() {
        assert_eq!(axis([0.0, 10.0], "x", 0.0).unwrap(), 0.0..10.0);
        assert_eq!(
            axis([2.0, f64::NAN, 4.0, f64::INFINITY], "x", 0.5).unwrap(),
            1.0..5.0
        );
        assert_eq!(axis([5.0], "x", 0.05).unwrap(), 2.5..7.5);
        assert_eq!(axis([0.0], "x", 0.05).unwrap(), -0.5..0.5);
        for bad in [
            vec![],
            vec![f64::NAN],
            vec![f64::NEG_INFINITY, f64::INFINITY],
            vec![-1e308, 1e308],
        ] {
            assert!(axis(bad.clone(), "x", 0.05).is_err(), "{bad:?}");
        }
    }
}
