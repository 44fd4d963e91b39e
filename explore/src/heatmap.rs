//! A map drawn as a heat map with plotters, as PNG or SVG: one block of
//! pixels per design coloured by the metric (viridis), designs without a
//! value in grey, implausible designs hatched, contour lines of the metric,
//! axes labelled with the parameters' symbols and units, a colour bar with
//! the metric's name and unit, the base design marked with a cross, and a
//! legend below the plot, where it covers nothing.
//!
//! The cells are one image (in the PNG copied into the picture, in the SVG
//! embedded as a PNG): a million rectangles would take a plotting backend
//! seconds and an SVG hundreds of megabytes.

use crate::chart::{draw_err, register_font, DrawError, FAMILY};
use crate::contour::{contours, Field, Polyline};
use crate::evaluate::Metric;
use crate::map::Map;
use crate::sweep::Sweep;
use base64::Engine;
use plotters::coord::ranged1d::Ranged;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A colour.
pub type Rgb = [u8; 3];

/// The smallest side of the plotting area: small grids get bigger blocks.
const MIN_PLOT: usize = 600;
/// Left of the plot: the vertical axis's ticks and label.
const LEFT: usize = 110;
/// Right of the plot: the colour bar, its ticks and label.
const RIGHT: usize = BAR_GAP + BAR_WIDTH + BAR_LABELS + 50;
/// Above the plot: the title, the subtitle and the colour bar's top note.
const TOP: usize = 90;
/// Below the plot: the horizontal axis's ticks and label, and the legend.
const BOTTOM: usize = 150;
/// The label areas of the axes.
const X_AREA: usize = 60;
const Y_AREA: usize = 90;
const BAR_GAP: usize = 30;
const BAR_WIDTH: usize = 24;
/// The colour bar's tick labels.
const BAR_LABELS: usize = 70;
/// Bands the colour bar is drawn in.
const BANDS: usize = 128;
/// About this many contour levels (and colour-bar ticks).
const LEVELS: usize = 12;
/// The size of the axes' text, and of the title.
const TEXT: f64 = 17.0;
const TITLE: f64 = 22.0;
/// Hatched pixels of implausible cells: every eighth diagonal, two wide.
const HATCH: usize = 8;

/// Designs that have no value of the metric (never stable, no such crossing).
pub const NO_VALUE: Rgb = [205, 205, 205];
/// Designs whose values are out of range or overflow.
pub const INVALID: Rgb = [110, 70, 70];
/// The colour an SVG's cells are drawn in first, to be replaced by their
/// image: no colour of the picture is this one.
const PLACEHOLDER: Rgb = [1, 2, 3];

/// What the picture says besides the cells.
#[derive(Clone, Debug, PartialEq)]
pub struct Labels {
    /// The first line of the title.
    pub title: String,
    /// The second line (units, base design).
    pub subtitle: String,
    /// The horizontal axis's label: symbol and unit, as
    /// [`whipple_model::describe::axis_label`] gives it (`c_f [in]`).
    pub x_label: String,
    /// The vertical axis's label (`λ [deg]`).
    pub y_label: String,
    /// The unit of the metric's values (mph, m/s; s for times, 1/s for rates).
    pub speed_unit: String,
    /// Base units per that unit (1 for times and rates).
    pub speed_factor: f64,
    /// The base design's `(x, y)`.
    pub base: (f64, f64),
    /// The colours saturate at this value (base units): a few designs
    /// stable only at absurd speeds would otherwise flatten the scale.
    pub saturate: f64,
}

/// Which cells are implausible designs (one flag per cell of the map, in
/// its order), when known: they are hatched and counted in the legend.
pub type Implausible<'a> = Option<&'a [bool]>;

/// viridis at 0, 0.1, ..., 1.
const VIRIDIS: [Rgb; 11] = [
    [0x44, 0x01, 0x54],
    [0x48, 0x24, 0x75],
    [0x41, 0x44, 0x87],
    [0x35, 0x5f, 0x8d],
    [0x2a, 0x78, 0x8e],
    [0x21, 0x91, 0x8c],
    [0x22, 0xa8, 0x84],
    [0x44, 0xbf, 0x70],
    [0x7a, 0xd1, 0x51],
    [0xbd, 0xdf, 0x26],
    [0xfd, 0xe7, 0x25],
];

/// The colour at `t` in `[0, 1]`, interpolated.
pub fn viridis(t: f64) -> Rgb {
    let t = t.clamp(0.0, 1.0) * 10.0;
    let k = (t.floor() as usize).min(9);
    let f = t - k as f64;
    let (a, b) = (VIRIDIS[k], VIRIDIS[k + 1]);
    std::array::from_fn(|c| (a[c] as f64 + (b[c] as f64 - a[c] as f64) * f).round() as u8)
}

/// The range of the metric's values over the map (base units), if any.
pub fn value_range(map: &Map, metric: Metric) -> Option<(f64, f64)> {
    range_of(
        map.cells
            .iter()
            .filter_map(|c| c.as_ref().ok().and_then(|s| metric.value(s))),
    )
}

/// The range of `values` (NaN passed over), if there is one.
fn range_of(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    (lo <= hi).then_some((lo, hi))
}

/// The colour scale: its ends (base units), whether any design has a value
/// and whether the top is saturated.
#[derive(Clone, Copy)]
struct Scale {
    lo: f64,
    hi: f64,
    any: bool,
    clipped: bool,
}

impl Scale {
    fn of(values: &[f64], saturate: f64) -> Scale {
        let range = range_of(values.iter().copied());
        let clipped = range.is_some_and(|(lo, hi)| hi > saturate && lo < saturate);
        let range = range.map(|(lo, hi)| if clipped { (lo, saturate) } else { (lo, hi) });
        // A single value gets a band around it.
        let (lo, hi) = match range {
            Some((lo, hi)) if hi > lo => (lo, hi),
            Some((v, _)) => (v - 0.5 * v.abs().max(1e-9), v + 0.5 * v.abs().max(1e-9)),
            None => (0.0, 1.0),
        };
        Scale {
            lo,
            hi,
            any: range.is_some(),
            clipped,
        }
    }

    /// The colours of the scale, finely enough stepped that a step is
    /// invisible: a table, as a million cells take a second otherwise.
    fn table(&self) -> Vec<Rgb> {
        (0..COLOURS)
            .map(|k| viridis(k as f64 / (COLOURS - 1) as f64))
            .collect()
    }

    /// The index into [`Scale::table`] of `v`.
    fn index(&self, v: f64) -> usize {
        let t = ((v - self.lo) / (self.hi - self.lo)).clamp(0.0, 1.0);
        (t * (COLOURS - 1) as f64).round() as usize
    }
}

/// Steps of the colour table.
const COLOURS: usize = 1024;

/// The pixel block of the plotting area and the size of each cell.
#[derive(Clone, Copy)]
struct Layout {
    kx: usize,
    ky: usize,
    width: usize,
    height: usize,
}

impl Layout {
    fn of(map: &Map) -> Layout {
        let (nx, ny) = (map.grid.x.steps, map.grid.y.steps);
        let kx = MIN_PLOT.div_ceil(nx).max(1);
        let ky = MIN_PLOT.div_ceil(ny).max(1);
        Layout {
            kx,
            ky,
            width: nx * kx,
            height: ny * ky,
        }
    }

    /// The whole picture.
    fn size(&self) -> (u32, u32) {
        (
            (LEFT + self.width + RIGHT) as u32,
            (TOP + self.height + BOTTOM) as u32,
        )
    }
}

/// Where a picture of `map` puts its cells: the pixel block `(left, top,
/// width, height)`, each cell an equal block of it, the first row at the
/// bottom.
pub fn cell_block(map: &Map) -> (usize, usize, usize, usize) {
    let l = Layout::of(map);
    (LEFT, TOP, l.width, l.height)
}

/// The size of a picture of `map` in pixels.
pub fn size(map: &Map) -> (u32, u32) {
    Layout::of(map).size()
}

/// The axis of `sweep` from the outer edge of its first cell to that of its last.
fn edges(sweep: &Sweep) -> std::ops::Range<f64> {
    let half = 0.5 * (sweep.to - sweep.from) / (sweep.steps - 1) as f64;
    (sweep.from - half)..(sweep.to + half)
}

/// Everything drawn, computed once for either format.
struct Plan<'a> {
    map: &'a Map,
    metric: Metric,
    labels: &'a Labels,
    layout: Layout,
    /// The metric's value of each cell (base units), NaN where it has none.
    values: Vec<f64>,
    /// How many cells are valid designs without a value, and invalid ones.
    blank: usize,
    invalid: usize,
    scale: Scale,
    /// The contour levels, in the metric's unit.
    levels: Vec<f64>,
    /// Their lines, in the axes' values.
    lines: Vec<Polyline>,
    implausible: usize,
}

impl<'a> Plan<'a> {
    fn new(map: &'a Map, metric: Metric, labels: &'a Labels, implausible: Implausible) -> Plan<'a> {
        let layout = Layout::of(map);
        // One pass over the cells: they are large, and a million of them.
        let (mut blank, mut invalid) = (0, 0);
        let values: Vec<f64> = map
            .cells
            .iter()
            .map(|c| match c.as_ref().map(|s| metric.value(s)) {
                Ok(Some(v)) => v,
                Ok(None) => {
                    blank += 1;
                    f64::NAN
                }
                Err(_) => {
                    invalid += 1;
                    f64::NAN
                }
            })
            .collect();
        let scale = Scale::of(&values, labels.saturate);
        let f = labels.speed_factor;
        let levels = match scale.any {
            true => RangedCoordf64::from(scale.lo / f..scale.hi / f).key_points(LEVELS),
            false => Vec::new(),
        };
        let lines = contour_lines(map, &values, &levels, f, layout);
        Plan {
            map,
            metric,
            labels,
            layout,
            values,
            blank,
            invalid,
            scale,
            levels,
            lines,
            implausible: implausible.map_or(0, |m| m.iter().filter(|b| **b).count()),
        }
    }
}

/// The contour lines of the cells' `values` at `levels` (the metric's
/// unit; `f` base units each), in the axes' values, each thinned to points
/// a pixel apart.
fn contour_lines(map: &Map, values: &[f64], levels: &[f64], f: f64, layout: Layout) -> Vec<Polyline> {
    let [a, b, ..] = levels else {
        return Vec::new();
    };
    let (x, y) = (&map.grid.x, &map.grid.y);
    let field = Field {
        nx: x.steps,
        ny: y.steps,
        values,
    };
    let base: Vec<f64> = levels.iter().map(|l| l * f).collect();
    let at = |s: &Sweep, t: f64| s.from + (s.to - s.from) * t / (s.steps - 1) as f64;
    let (kx, ky) = (layout.kx as f64, layout.ky as f64);
    contours(field, &base, 2.0 * (b - a) * f)
        .into_iter()
        .flatten()
        .map(|line| {
            let mut kept: Polyline = Vec::with_capacity(line.len());
            let last = line.len() - 1;
            for (k, &(i, j)) in line.iter().enumerate() {
                let near = kept.last().is_some_and(|&(pi, pj): &(f64, f64)| {
                    ((i - pi) * kx).abs() + ((j - pj) * ky).abs() < 1.0
                });
                if !near || k == last {
                    kept.push((i, j));
                }
            }
            kept.into_iter().map(|(i, j)| (at(x, i), at(y, j))).collect()
        })
        .collect()
}

/// The cells as an RGB image of the plotting area, rows from the top.
fn cells(plan: &Plan, implausible: Implausible) -> Vec<u8> {
    let Layout {
        kx,
        ky,
        width,
        height,
    } = plan.layout;
    let (nx, ny) = (plan.map.grid.x.steps, plan.map.grid.y.steps);
    let mut rgb = vec![0u8; 3 * width * height];
    let table = plan.scale.table();
    for (r, band) in rgb.chunks_mut(3 * width * ky).enumerate() {
        let j = ny - 1 - r;
        let (first, rest) = band.split_at_mut(3 * width);
        for i in 0..nx {
            let k = j * nx + i;
            let v = plan.values[k];
            let colour = match v.is_nan() {
                false => table[plan.scale.index(v)],
                true if plan.map.cells[k].is_err() => INVALID,
                true => NO_VALUE,
            };
            for p in first[3 * i * kx..3 * (i + 1) * kx].chunks_mut(3) {
                p.copy_from_slice(&colour);
            }
        }
        for row in rest.chunks_mut(3 * width) {
            row.copy_from_slice(first);
        }
        if let Some(mask) = implausible {
            hatch(band, (r, j), (nx, kx, width), mask);
        }
    }
    rgb
}

/// Hatches the implausible cells of row `j` (band `r` from the top).
fn hatch(band: &mut [u8], (r, j): (usize, usize), (nx, kx, width): (usize, usize, usize), mask: &[bool]) {
    let ky = band.len() / (3 * width);
    for i in (0..nx).filter(|&i| mask[j * nx + i]) {
        for dy in 0..ky {
            for px in i * kx..(i + 1) * kx {
                if (px + r * ky + dy) % HATCH < 2 {
                    let at = 3 * (dy * width + px);
                    let p = &mut band[at..at + 3];
                    // Dark lines on light cells, light ones on dark cells.
                    let light = 3 * p[0] as u32 + 6 * p[1] as u32 + p[2] as u32 > 1400;
                    p.copy_from_slice(if light { &[0, 0, 0] } else { &[255, 255, 255] });
                }
            }
        }
    }
}

fn style(size: f64) -> TextStyle<'static> {
    (FAMILY, size).into_font().color(&BLACK)
}

/// Draws everything but the background and the cells on `root`, whose
/// plotting area is the block of [`Layout`] at (`LEFT`, `TOP`).
fn render<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, plan: &Plan) -> Result<(), DrawError> {
    let Layout { width, height, .. } = plan.layout;
    let (x, y) = (&plan.map.grid.x, &plan.map.grid.y);
    let area = root.clone().shrink(
        ((LEFT - Y_AREA) as i32, TOP as i32),
        ((Y_AREA + width) as u32, (height + X_AREA) as u32),
    );
    let mut chart = ChartBuilder::on(&area)
        .x_label_area_size(X_AREA as u32)
        .y_label_area_size(Y_AREA as u32)
        .build_cartesian_2d(edges(x), edges(y))
        .map_err(draw_err)?;
    debug_assert_eq!(
        chart.plotting_area().get_pixel_range(),
        (
            LEFT as i32..(LEFT + width) as i32,
            TOP as i32..(TOP + height) as i32
        )
    );
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(plan.labels.x_label.as_str())
        .y_desc(plan.labels.y_label.as_str())
        .label_style(style(TEXT))
        .axis_desc_style(style(TEXT))
        .x_labels((width / 90).max(3))
        .y_labels((height / 70).max(3))
        .draw()
        .map_err(draw_err)?;
    let line = BLACK.mix(0.55).stroke_width(1);
    chart
        .draw_series(plan.lines.iter().map(|l| PathElement::new(l.clone(), line)))
        .map_err(draw_err)?;
    let frame = [
        (LEFT as i32 - 1, TOP as i32 - 1),
        ((LEFT + width) as i32, (TOP + height) as i32),
    ];
    root.draw(&Rectangle::new(frame, BLACK)).map_err(draw_err)?;
    if inside(plan.map, plan.labels.base) {
        let (bx, by) = plan.labels.base;
        let centre = chart.backend_coord(&(bx, by));
        cross(root, centre, 10).map_err(draw_err)?;
    }
    colour_bar(root, plan)?;
    titles(root, plan.labels)?;
    legend(root, plan)
}

/// Whether the base design `(x, y)` lies inside the map.
fn inside(map: &Map, (x, y): (f64, f64)) -> bool {
    let within = |s: &Sweep, v: f64| (0.0..=1.0).contains(&s.fraction(v));
    within(&map.grid.x, x) && within(&map.grid.y, y)
}

/// A cross of arms `arm` at pixel `(x, y)`, black on a white outline.
fn cross<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    (x, y): (i32, i32),
    arm: i32,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    for (colour, a, w) in [(WHITE, arm + 1, 2), (BLACK, arm, 1)] {
        root.draw(&Rectangle::new([(x - a, y - w), (x + a, y + w)], colour.filled()))?;
        root.draw(&Rectangle::new([(x - w, y - a), (x + w, y + a)], colour.filled()))?;
    }
    Ok(())
}

/// The colour bar right of the plot: the scale in the metric's unit, a
/// line at each contour level, the top marked when it saturates.
fn colour_bar<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, plan: &Plan) -> Result<(), DrawError> {
    let (scale, labels) = (plan.scale, plan.labels);
    let height = plan.layout.height;
    let x0 = LEFT + plan.layout.width + BAR_GAP;
    let area = root.clone().shrink(
        (x0 as i32, TOP as i32),
        ((BAR_WIDTH + BAR_LABELS) as u32, height as u32),
    );
    let f = labels.speed_factor;
    let (lo, hi) = (scale.lo / f, scale.hi / f);
    let mut bar = ChartBuilder::on(&area)
        .right_y_label_area_size(BAR_LABELS as u32)
        .build_cartesian_2d(0.0..1.0, lo..hi)
        .map_err(draw_err)?;
    let mut mesh = bar.configure_mesh();
    mesh.disable_mesh().disable_x_axis().label_style(style(TEXT));
    if scale.any {
        mesh.y_labels(LEVELS);
    } else {
        mesh.disable_y_axis();
    }
    mesh.draw().map_err(draw_err)?;
    let bands = (0..BANDS).map(|k| {
        let (a, b) = (k as f64 / BANDS as f64, (k + 1) as f64 / BANDS as f64);
        let colour = if scale.any {
            viridis(0.5 * (a + b))
        } else {
            NO_VALUE
        };
        let [r, g, b2] = colour;
        Rectangle::new(
            [(0.0, lo + a * (hi - lo)), (1.0, lo + b * (hi - lo))],
            RGBColor(r, g, b2).filled(),
        )
    });
    bar.draw_series(bands).map_err(draw_err)?;
    bar.draw_series(
        plan.levels
            .iter()
            .map(|&v| PathElement::new([(0.0, v), (1.0, v)], BLACK.mix(0.55))),
    )
    .map_err(draw_err)?;
    let (px, py) = (x0 as i32, TOP as i32);
    root.draw(&Rectangle::new(
        [(px - 1, py - 1), (px + BAR_WIDTH as i32, py + height as i32)],
        BLACK,
    ))
    .map_err(draw_err)?;
    // Read upwards, as the vertical axis's label is.
    let name = format!("{} [{}]", plan.metric.describe(), labels.speed_unit);
    let upwards = style(TEXT)
        .transform(FontTransform::Rotate270)
        .pos(Pos::new(HPos::Center, VPos::Top));
    let centre = (px + (BAR_WIDTH + BAR_LABELS + 10) as i32, py + height as i32 / 2);
    root.draw(&Text::new(name, centre, upwards)).map_err(draw_err)?;
    if scale.clipped {
        let note = format!("top: {} {} and above", label(hi), labels.speed_unit);
        let at = Pos::new(HPos::Left, VPos::Bottom);
        root.draw(&Text::new(note, (px, py - 6), style(14.0).pos(at)))
            .map_err(draw_err)?;
    }
    Ok(())
}

/// A value as a colour-bar note prints it: at most four decimals, no `-0`.
fn label(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

fn titles<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, labels: &Labels) -> Result<(), DrawError> {
    root.draw(&Text::new(labels.title.clone(), (LEFT as i32, 14), style(TITLE)))
        .map_err(draw_err)?;
    root.draw(&Text::new(
        labels.subtitle.clone(),
        (LEFT as i32, 46),
        style(14.0),
    ))
    .map_err(draw_err)
}

/// What a legend entry shows before its text.
enum Key {
    Swatch(Rgb),
    Hatched,
    Cross,
    Line,
    Nothing,
}

/// The legend's entries.
fn entries(plan: &Plan) -> Vec<(Key, String)> {
    let (map, metric) = (plan.map, plan.metric);
    let no_value = match metric {
        Metric::MinStableSpeed | Metric::StableWidth => "never stable",
        Metric::Weave => "no weave speed",
        Metric::Capsize => "no capsize speed",
        Metric::SettlingTime => "not stable throughout",
        Metric::MaxRealPart => "no eigenvalues",
    };
    let mut entries = Vec::new();
    let (blank, invalid) = (plan.blank, plan.invalid);
    if blank > 0 {
        entries.push((Key::Swatch(NO_VALUE), format!("{no_value} ({blank})")));
    }
    if invalid > 0 {
        entries.push((Key::Swatch(INVALID), format!("invalid parameters ({invalid})")));
    }
    if plan.implausible > 0 {
        entries.push((Key::Hatched, format!("implausible design ({})", plan.implausible)));
    }
    if let [a, b, ..] = plan.levels[..] {
        if !plan.lines.is_empty() {
            let step = label(b - a);
            entries.push((
                Key::Line,
                format!("contours every {step} {}", plan.labels.speed_unit),
            ));
        }
    }
    entries.push(match inside(map, plan.labels.base) {
        true => (Key::Cross, "base design".into()),
        false => (Key::Nothing, "base design outside the map".into()),
    });
    entries
}

/// The legend below the plot, wrapped to the picture's width.
fn legend<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, plan: &Plan) -> Result<(), DrawError> {
    const KEY: i32 = 18;
    let (width, _) = plan.layout.size();
    let margin = 12;
    let (mut x, mut y) = (margin, (TOP + plan.layout.height + X_AREA + 24) as i32);
    for (key, text) in entries(plan) {
        let keyed = if matches!(key, Key::Nothing) { 0 } else { KEY + 8 };
        let (w, _) = root.estimate_text_size(&text, &style(TEXT)).map_err(draw_err)?;
        let span = keyed + w as i32;
        if x > margin && x + span > width as i32 - margin {
            (x, y) = (margin, y + KEY + 14);
        }
        let square = [(x, y), (x + KEY, y + KEY)];
        let result = match key {
            Key::Swatch([r, g, b]) => root
                .draw(&Rectangle::new(square, RGBColor(r, g, b).filled()))
                .and_then(|_| root.draw(&Rectangle::new(square, BLACK))),
            Key::Hatched => hatched_key(root, square),
            Key::Cross => cross(root, (x + KEY / 2, y + KEY / 2), KEY / 2),
            Key::Line => root.draw(&PathElement::new(
                [(x, y + KEY / 2), (x + KEY, y + KEY / 2)],
                BLACK.mix(0.55),
            )),
            Key::Nothing => Ok(()),
        };
        result.map_err(draw_err)?;
        root.draw(&Text::new(text, (x + keyed, y + 1), style(TEXT)))
            .map_err(draw_err)?;
        x += span + 30;
    }
    Ok(())
}

/// The legend's key of implausible cells: a mid colour, hatched.
fn hatched_key<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    [(x0, y0), (x1, y1)]: [(i32, i32); 2],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let [r, g, b] = viridis(0.5);
    root.draw(&Rectangle::new([(x0, y0), (x1, y1)], RGBColor(r, g, b).filled()))?;
    for k in (-(y1 - y0)..(x1 - x0)).step_by(HATCH) {
        // The diagonal x - x0 + y - y0 = k + (y1 - y0), clipped to the square.
        let s = k + (y1 - y0);
        let a = (x0 + s.min(x1 - x0), y0 + (s - (x1 - x0)).max(0));
        let b = (x0 + (s - (y1 - y0)).max(0), y0 + s.min(y1 - y0));
        root.draw(&PathElement::new([a, b], WHITE.stroke_width(2)))?;
    }
    root.draw(&Rectangle::new([(x0, y0), (x1, y1)], BLACK))
}

/// The map coloured by `metric` as a PNG file with a `Software` text chunk
/// `software`.
pub fn png(
    map: &Map,
    metric: Metric,
    labels: &Labels,
    implausible: Implausible,
    software: &str,
) -> Result<Vec<u8>, DrawError> {
    check(map, implausible)?;
    register_font();
    let plan = Plan::new(map, metric, labels, implausible);
    let (w, h) = plan.layout.size();
    let mut rgb = vec![255u8; 3 * w as usize * h as usize];
    // The cells, straight into the picture: plotters draws the rest over them.
    let image = cells(&plan, implausible);
    let row = 3 * plan.layout.width;
    for (k, src) in image.chunks(row).enumerate() {
        let at = 3 * ((TOP + k) * w as usize + LEFT);
        rgb[at..at + row].copy_from_slice(src);
    }
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        render(&root, &plan)?;
        root.present().map_err(draw_err)?;
    }
    Ok(encode(&rgb, (w, h), Some(software)))
}

/// The map coloured by `metric` as an SVG document headed by `marker`; its
/// cells are one embedded PNG image.
pub fn svg(
    map: &Map,
    metric: Metric,
    labels: &Labels,
    implausible: Implausible,
    marker: &str,
) -> Result<String, DrawError> {
    check(map, implausible)?;
    register_font();
    let plan = Plan::new(map, metric, labels, implausible);
    let Layout { width, height, .. } = plan.layout;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, plan.layout.size()).into_drawing_area();
        root.fill(&WHITE).map_err(draw_err)?;
        let [r, g, b] = PLACEHOLDER;
        let block = [
            (LEFT as i32, TOP as i32),
            ((LEFT + width) as i32, (TOP + height) as i32),
        ];
        root.draw(&Rectangle::new(block, RGBColor(r, g, b).filled()))
            .map_err(draw_err)?;
        render(&root, &plan)?;
        root.present().map_err(draw_err)?;
    }
    let png = encode(&cells(&plan, implausible), (width as u32, height as u32), None);
    let image = format!(
        r#"<image x="{LEFT}" y="{TOP}" width="{width}" height="{height}" image-rendering="optimizeSpeed" preserveAspectRatio="none" href="data:image/png;base64,{}"/>"#,
        base64::engine::general_purpose::STANDARD.encode(png)
    );
    let svg = replace_placeholder(&svg, &image)
        .ok_or_else(|| draw_err("the cells' place in the SVG was not found"))?;
    Ok(whipple_model::output::marked_xml(marker, &svg))
}

/// `svg` with the rectangle filled with [`PLACEHOLDER`] replaced by `element`.
fn replace_placeholder(svg: &str, element: &str) -> Option<String> {
    let [r, g, b] = PLACEHOLDER;
    let fill = format!("fill=\"#{r:02X}{g:02X}{b:02X}\"");
    let at = svg.find(&fill).or_else(|| svg.find(&fill.to_lowercase()))?;
    let start = svg[..at].rfind("<rect")?;
    let end = at + svg[at..].find("/>")? + 2;
    Some(format!("{}{element}{}", &svg[..start], &svg[end..]))
}

/// A mask of another length than the map is a caller's error, said here
/// rather than as a panic in the middle of drawing.
fn check(map: &Map, implausible: Implausible) -> Result<(), DrawError> {
    match implausible {
        Some(m) if m.len() != map.cells.len() => Err(draw_err(format!(
            "{} implausibility flags for {} designs",
            m.len(),
            map.cells.len()
        ))),
        _ => Ok(()),
    }
}

/// The PNG file of an RGB image, with a `Software` text chunk when given.
fn encode(rgb: &[u8], (w, h): (u32, u32), software: Option<&str>) -> Vec<u8> {
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Fast);
        if let Some(software) = software {
            // A tEXt chunk holds Latin-1 only (a file named 自転車.toml).
            let latin1: String = software
                .chars()
                .map(|c| if u32::from(c) < 256 { c } else { '?' })
                .collect();
            encoder
                .add_text_chunk("Software".into(), latin1)
                .expect("a Latin-1 keyword and text");
        }
        let mut writer = encoder.write_header().expect("writing to memory");
        writer.write_image_data(rgb).expect("writing to memory");
    }
    out
}
