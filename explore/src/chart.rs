//! SVG charts against speed with plotters: the comparison's panels and the
//! CLI's stability plots are drawn on the same titled, labelled chart.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The family name every picture's text is set in.
pub const FAMILY: &str = "sans-serif";

/// DejaVu Sans (its licence in `fonts/LICENSE-DejaVu.txt`), shipped in the
/// crate: pictures look the same on every machine and need no system font.
const FONT: &[u8] = include_bytes!("../fonts/DejaVuSans.ttf");

/// Registers the embedded font as [`FAMILY`] with plotters, once: every
/// chart lays its text out with it (before any drawing, or plotters finds
/// no font).
pub fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let parsed = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_ok();
        assert!(parsed, "the embedded font parses");
    });
}

/// A drawing area of an SVG.
pub type Area<'b> = DrawingArea<SVGBackend<'b>, Shift>;

/// A chart with speed across.
pub type SpeedChart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A drawing failed (into a string it does not).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct DrawError(String);

/// A plotters error as a [`DrawError`].
pub fn draw_err(e: impl std::fmt::Display) -> DrawError {
    DrawError(e.to_string())
}

/// A titled chart with speed (in `unit`) across, `y_desc` up, its mesh drawn.
pub fn speed_chart<'a, 'b>(
    area: &'a Area<'b>,
    title: &str,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    unit: &str,
    y_desc: &str,
) -> Result<SpeedChart<'a, 'b>, DrawError> {
    register_font();
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FAMILY, 18))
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

/// What a legend entry shows before its text.
#[derive(Clone, Copy, Debug)]
pub enum Key {
    /// A line of this colour.
    Line(RGBColor),
    /// A dot of this colour.
    Dot(RGBColor),
    /// A shaded band of this colour.
    Band(RGBAColor),
}

/// The size of a legend's text.
const LEGEND_TEXT: u32 = 14;
/// The key's width, and the space around.
const KEY: i32 = 18;
const PAD: i32 = 8;
/// The legend's frame: a grey no series is drawn in.
pub const LEGEND_FRAME: RGBColor = RGBColor(128, 128, 128);

/// Splits `area` into a chart's area and a column right of it just wide
/// enough for a legend of `entries` (at most a third of the width): the
/// legend then covers no data, whatever the data.
pub fn beside<'b>(area: &Area<'b>, entries: &[(Key, String)]) -> Result<(Area<'b>, Area<'b>), DrawError> {
    register_font();
    let style = (FAMILY, LEGEND_TEXT).into_font().color(&BLACK);
    let mut text = 0;
    for (_, t) in entries {
        text = text.max(area.estimate_text_size(t, &style).map_err(draw_err)?.0 as i32);
    }
    let total = area.dim_in_pixel().0 as i32;
    let column = (KEY + 3 * PAD + text + 10).min(total / 3);
    Ok(area.split_horizontally(total - column))
}

/// Draws the legend of `entries` in `column` (from [`beside`]), framed,
/// its top level with that of `chart`'s plotting area.
pub fn legend_beside(column: &Area, chart: &SpeedChart, entries: &[(Key, String)]) -> Result<(), DrawError> {
    let top = chart.plotting_area().get_pixel_range().1.start - column.get_base_pixel().1;
    let style = (FAMILY, LEGEND_TEXT).into_font().color(&BLACK);
    let row = KEY + 6;
    let width = column.dim_in_pixel().0 as i32 - 10;
    for (k, (key, text)) in entries.iter().enumerate() {
        let y = top + PAD + k as i32 * row;
        let (x, mid) = (PAD, y + KEY / 2);
        match *key {
            Key::Line(c) => column.draw(&PathElement::new([(x, mid), (x + KEY, mid)], c.stroke_width(2))),
            Key::Dot(c) => column.draw(&Circle::new((x + KEY / 2, mid), 3, c.filled())),
            Key::Band(c) => column.draw(&Rectangle::new([(x, y + 2), (x + KEY, y + KEY - 2)], c.filled())),
        }
        .map_err(draw_err)?;
        let at = plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Left,
            plotters::style::text_anchor::VPos::Center,
        );
        column
            .draw(&Text::new(text.as_str(), (x + KEY + PAD, mid), style.pos(at)))
            .map_err(draw_err)?;
    }
    let bottom = top + 2 * PAD + entries.len() as i32 * row - 6;
    column
        .draw(&Rectangle::new([(1, top), (width, bottom)], LEGEND_FRAME))
        .map_err(draw_err)
}
