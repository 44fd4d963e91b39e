//! `whipple explore`, `whipple optimize` and `whipple compare`: stability
//! maps over two parameters, the best design within bounds, and bicycles
//! side by side (the logic and drawing are in `whipple-explore`).

use crate::analysis_cmd::{Report, Source};
use crate::output::{self, Output};
use crate::{Bicycle, CliError};
use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::json;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};
use whipple_explore::compare::{self, SpeedUnit};
use whipple_explore::csv;
use whipple_explore::evaluate::{analyse_model, evaluate, Metric, Quantity, Summary};
use whipple_explore::file::parameter_file;
use whipple_explore::heatmap::{self, Labels};
use whipple_explore::map::{threads, Grid, Map, Options, Tally};
use whipple_explore::optimize::{optimize, Admit, Objective, Speeds, MAX_PARAMETERS};
use whipple_explore::settling::Scope;
use whipple_explore::sweep::{distinct, in_form_for, name_of, Bounds, Sweep};
use whipple_model::describe::axis_label;
use whipple_model::number::{compact, fixed};
use whipple_model::params::ParameterSet;
use whipple_model::presets::{preset, NAMES};
use whipple_model::units::Units;
use whipple_model::values::Template;
use whipple_report::default_range;
use whipple_report::stability::Stability;

/// A map drawn after this long shows a progress bar on a terminal.
const QUIET_FOR: Duration = Duration::from_secs(1);

/// What a map shows of each design.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MetricName {
    /// The lowest stable speed.
    MinStableSpeed,
    /// The total width of the stable speeds (up to --max-speed).
    StableWidth,
    /// The weave speed (lowest stabilizing oscillatory crossing).
    Weave,
    /// The capsize speed (lowest destabilizing real crossing).
    Capsize,
    /// The time to half amplitude of the least damped mode, ln 2 / |max Re
    /// lambda|, at --at-speed, or the longest over --over; blank unless
    /// stable there (at every speed of the range).
    SettlingTime,
    /// The largest real part of the eigenvalues at --at-speed, or the
    /// largest over --over (stable or not).
    MaxRealPart,
}

impl MetricName {
    fn metric(self) -> Metric {
        match self {
            MetricName::MinStableSpeed => Metric::MinStableSpeed,
            MetricName::StableWidth => Metric::StableWidth,
            MetricName::Weave => Metric::Weave,
            MetricName::Capsize => Metric::Capsize,
            MetricName::SettlingTime => Metric::SettlingTime,
            MetricName::MaxRealPart => Metric::MaxRealPart,
        }
    }
}

/// What `optimize` optimises.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ObjectiveName {
    /// The lowest stable speed, as low as possible.
    MinStableSpeed,
    /// The width of the stable speeds (up to --max-speed), as large as possible.
    MaxStableWidth,
    /// The time to half amplitude at --at-speed (the longest over --over),
    /// as short as possible, among designs stable there.
    SettlingTime,
    /// The largest real part of the eigenvalues at --at-speed (the largest
    /// over --over), as low as possible.
    MaxRealPart,
}

/// Formats of `explore`'s picture.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MapFormat {
    /// A PNG image.
    Png,
    /// An SVG document (text and lines as vectors, the cells one embedded image).
    Svg,
}

impl MapFormat {
    /// The format given, else the one `-o`'s extension names (`.svg`), else PNG.
    fn of(given: Option<MapFormat>, output: Option<&Path>) -> MapFormat {
        let svg = output
            .and_then(Path::extension)
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"));
        given.unwrap_or(if svg { MapFormat::Svg } else { MapFormat::Png })
    }

    fn extension(self) -> &'static str {
        match self {
            MapFormat::Png => "png",
            MapFormat::Svg => "svg",
        }
    }
}

/// Output formats of `compare`.
#[derive(Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CompareFormat {
    /// A table.
    Text,
    /// JSON.
    Json,
}

/// The speeds the settling metrics look at.
#[derive(Args)]
pub struct ScopeArgs {
    /// Settling metrics: at this speed (mph for the thesis's units, m/s for
    /// SI). Only with settling-time and max-real-part.
    #[arg(
        long,
        value_name = "SPEED",
        allow_hyphen_values = true,
        conflicts_with = "over"
    )]
    at_speed: Option<f64>,
    /// Settling metrics: over every speed from A to B (mph or m/s): stable
    /// means stable at every speed of [A, B] (exact), and the value is the
    /// worst over it. Only with settling-time and max-real-part.
    #[arg(long, value_name = "A:B", allow_hyphen_values = true)]
    over: Option<String>,
}

impl ScopeArgs {
    /// The scope in base units, checked against what the metric (named
    /// `what`) needs: see [`scope`].
    fn scope(&self, units: Units, needs: bool, what: &str) -> Result<Option<Scope>, CliError> {
        scope(self.at_speed, self.over.as_deref(), units, needs, what)
    }
}

/// The options of `explore`.
#[derive(Args)]
pub struct ExploreArgs {
    #[command(flatten)]
    bicycle: Bicycle,
    /// The horizontal axis: a parameter of the set's form (or k_psi, c_psi,
    /// H_gf, H_gr, k_chi, c_chi, g) from FROM to TO in N values.
    #[arg(long, value_name = "PARAM=FROM:TO:N", allow_hyphen_values = true)]
    x: String,
    /// The vertical axis, likewise.
    #[arg(long, value_name = "PARAM=FROM:TO:N", allow_hyphen_values = true)]
    y: String,
    /// What the colours show.
    #[arg(long, value_enum, default_value_t = MetricName::MinStableSpeed)]
    metric: MetricName,
    /// Draw the map as a heat map, PNG or SVG (atomically; never over a file this command did not write).
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    output: Option<PathBuf>,
    /// The heat map's format (default: SVG for a name ending in .svg, else PNG).
    #[arg(long, value_enum, value_name = "FORMAT")]
    format: Option<MapFormat>,
    /// Write one CSV row per design, with its exact stable intervals.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Stable widths count speeds up to this (mph for the thesis's units,
    /// m/s for SI; default 50 mph, 20 m/s).
    #[arg(long, value_name = "SPEED", allow_hyphen_values = true)]
    max_speed: Option<f64>,
    #[command(flatten)]
    scope: ScopeArgs,
    /// Let implausible designs (a mass centre below the ground, a trail
    /// longer than the wheelbase...) be the map's lowest and highest values;
    /// they are marked and counted either way.
    #[arg(long)]
    allow_implausible: bool,
}

/// The options of `optimize`.
#[derive(Args)]
pub struct OptimizeArgs {
    #[command(flatten)]
    bicycle: Bicycle,
    /// A parameter to vary and its bounds (repeat for more).
    #[arg(long, value_name = "PARAM=LO:HI", allow_hyphen_values = true, required = true)]
    vary: Vec<String>,
    /// What to optimise (--metric is another name for it).
    #[arg(long, value_enum, alias = "metric")]
    objective: ObjectiveName,
    /// Stable widths count speeds up to this (mph for the thesis's units,
    /// m/s for SI; default 50 mph, 20 m/s).
    #[arg(long, value_name = "SPEED", allow_hyphen_values = true)]
    max_speed: Option<f64>,
    /// min-stable-speed counts the lowest speed from which a design stays
    /// stable for at least this much (mph or m/s; default 1).
    #[arg(long, value_name = "SPEED", allow_hyphen_values = true)]
    min_width: Option<f64>,
    #[command(flatten)]
    scope: ScopeArgs,
    /// Let the search return an implausible design (a mass centre below
    /// the ground, a part with inertia but no mass...), with its warnings.
    #[arg(long)]
    allow_implausible: bool,
}

/// The options of `compare`.
#[derive(Args)]
pub struct CompareArgs {
    /// Bicycles: preset names or parameter files.
    #[arg(required = true, value_name = "PRESET|FILE")]
    bicycles: Vec<String>,
    /// Write the eigenvalues against speed, overlaid, as SVG.
    #[arg(long, value_name = "FILE")]
    plot: Option<PathBuf>,
    /// The plot's highest speed (mph when every bicycle is in the thesis's
    /// units, else m/s; default 30 mph, 12 m/s). Only with --plot.
    #[arg(long, value_name = "SPEED", allow_hyphen_values = true, requires = "plot", value_parser = positive_speed)]
    to: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = CompareFormat::Text)]
    format: CompareFormat,
}

/// The bicycle, and the set and template to vary the parameters of the
/// `ranges` in (its own form's, or the tensor form's: [`in_form_for`]).
fn load(bicycle: &Bicycle, ranges: &[&str]) -> Result<(Source, ParameterSet, Template), CliError> {
    let source = Source::load(bicycle.preset.as_deref(), bicycle.params.as_deref())?;
    source.report(&source.conversion.warnings);
    let names: Vec<&str> = ranges.iter().map(|r| name_of(r)).collect();
    let (set, note) = in_form_for(&source.set, &names).map_err(usage)?;
    if let Some(note) = note {
        output::diagnostic(&format!("note: {note}"));
    }
    let template = set.template().map_err(input)?;
    Ok((source, set, template))
}

/// A positive finite speed, for clap (a malformed one is a malformed command line).
fn positive_speed(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(format!("{text:?} is not a positive finite speed")),
    }
}

/// `--max-speed` in base units: positive and finite.
fn width_limit(max_speed: Option<f64>, units: Units) -> Result<f64, CliError> {
    let v = max_speed.unwrap_or(default_range(units).to);
    if !(v.is_finite() && v > 0.0) {
        return Err(CliError::Usage(format!(
            "--max-speed {}: not a positive finite speed",
            compact(v)
        )));
    }
    Ok(v * units.table_speed_factor())
}

fn input(e: impl std::fmt::Display) -> CliError {
    CliError::Input(e.to_string())
}

/// The scope of speeds of `--at-speed` or `--over` in base units, checked
/// against what the metric (named `what`) needs: the settling metrics need
/// one, the speed metrics count every speed and refuse one.
fn scope(
    at_speed: Option<f64>,
    over: Option<&str>,
    units: Units,
    needs: bool,
    what: &str,
) -> Result<Option<Scope>, CliError> {
    let usage = |m: String| Err(CliError::Usage(m));
    let factor = units.table_speed_factor();
    let given = if at_speed.is_some() {
        "--at-speed"
    } else {
        "--over"
    };
    match (at_speed, over) {
        (None, None) if needs => usage(format!("{what} needs --at-speed SPEED or --over A:B")),
        (None, None) => Ok(None),
        _ if !needs => usage(format!(
            "{given}: {what} counts every speed; --at-speed and --over go with settling-time and max-real-part"
        )),
        (Some(v), _) if v.is_finite() && v >= 0.0 => Ok(Some(Scope::At(v * factor))),
        (Some(v), _) => usage(format!("--at-speed {}: not a finite speed of at least 0", compact(v))),
        (None, Some(text)) => {
            let ends = text.split_once(':').and_then(|(a, b)| Some((a.trim().parse::<f64>().ok()?, b.trim().parse::<f64>().ok()?)));
            match ends {
                Some((a, b)) if a.is_finite() && b.is_finite() && 0.0 <= a && a < b => Ok(Some(Scope::Over {
                    low: a * factor,
                    high: b * factor,
                })),
                _ => usage(format!("--over {text:?}: not A:B with finite speeds 0 <= A < B")),
            }
        }
    }
}

/// The scope in words, table units.
fn scope_text(scope: Scope, units: Units) -> String {
    let (f, unit) = (units.table_speed_factor(), units.table_speed());
    match scope {
        Scope::At(v) => format!("at {} {unit}", compact(v / f)),
        Scope::Over { low, high } => format!(
            "at every speed from {} to {} {unit}",
            compact(low / f),
            compact(high / f)
        ),
    }
}

/// A metric's value in its unit: speeds in table units, times in s, rates in 1/s.
fn value_text(metric: Metric, v: Option<f64>, units: Units) -> String {
    match (metric.quantity(), v) {
        (Quantity::Speed, v) => speed(v, units),
        (_, None) => "none".into(),
        (Quantity::Time, Some(v)) => format!("{v:.4} s"),
        (Quantity::Rate, Some(v)) => format!("{v:.4} 1/s"),
    }
}

/// A malformed option value (a range that does not parse, an unknown name).
fn usage(e: impl std::fmt::Display) -> CliError {
    CliError::Usage(e.to_string())
}

/// A speed in table units, or `none`.
fn speed(v: Option<f64>, units: Units) -> String {
    v.map_or("none".into(), |v| {
        format!(
            "{} {}",
            fixed(v / units.table_speed_factor(), 4),
            units.table_speed()
        )
    })
}

/// `whipple explore`.
pub fn explore(args: ExploreArgs) -> Result<(), CliError> {
    let (source, _, template) = load(&args.bicycle, &[&args.x, &args.y])?;
    let units = template.units();
    let x = Sweep::parse("--x", &args.x, &template).map_err(usage)?;
    let y = Sweep::parse("--y", &args.y, &template).map_err(usage)?;
    let grid = Grid::new(x, y).map_err(usage)?;
    let metric = args.metric.metric();
    let what = format!("--metric {}", metric.name());
    let scope = args.scope.scope(units, metric.needs_scope(), &what)?;
    let limit = width_limit(args.max_speed, units)?;
    let factor = units.table_speed_factor();
    let options = Options {
        width_limit: limit,
        scope,
    };
    // The CSV is checked before the map is computed, and its rows go to
    // their file as they are computed, never held whole.
    let mut table = match &args.csv {
        Some(path) => {
            let head = csv::header(&grid, units.table_speed());
            Some(output::stage(&Output {
                option: "--csv",
                path,
                marker: csv::MARKER,
                extensions: &["csv"],
                content: &[head.as_bytes()],
            })?)
        }
        None => None,
    };
    let start = Instant::now();
    let map = with_progress(grid.y.steps as u64, |tick| match &mut table {
        Some(t) => Map::compute_with_csv(
            &template,
            grid,
            options,
            tick,
            (factor, &mut |row: &str| t.push(row.as_bytes())),
        ),
        None => Map::compute(&template, grid, options, tick),
    });
    let computed = start.elapsed();
    let base = (template.base().get(x.field), template.base().get(y.field));
    let described = format!("{} over {} and {}", source.name, x.field.name(), y.field.name());
    let admit = Admit::allowing_implausible(args.allow_implausible);
    let mut report = summary(
        &source,
        &template,
        &map,
        (metric, scope, admit),
        limit,
        base,
        computed,
    );
    let format = MapFormat::of(args.format, args.output.as_deref());
    let image = match &args.output {
        Some(_) => {
            let labels = map_labels(&source, &map, (metric, scope), units, (limit, base));
            Some(draw_map(&map, metric, &labels, format, &described)?)
        }
        None => None,
    };
    let image_pieces: Vec<&[u8]> = image.iter().map(Vec::as_slice).collect();
    let image_extension = [format.extension()];
    let outputs: Vec<Output> = args
        .output
        .iter()
        .map(|path| Output {
            option: "-o",
            path,
            marker: csv::MARKER,
            extensions: &image_extension,
            content: &image_pieces,
        })
        .collect();
    let stdout_taken = output::write_all_staged(&outputs, table.into_iter().collect())?;
    for path in [&args.output, &args.csv].into_iter().flatten() {
        if !output::is_stdout(path) {
            report += &format!("wrote {}\n", path.display());
        }
    }
    if args.output.is_none() && args.csv.is_none() {
        report += "(give -o FILE.png to draw the map, --csv FILE for every design)\n";
    }
    output::report(&report, stdout_taken)
}

/// What the heat map of `map` says besides its cells.
fn map_labels(
    source: &Source,
    map: &Map,
    (metric, scope): (Metric, Option<Scope>),
    units: Units,
    (limit, base): (f64, (f64, f64)),
) -> Labels {
    let factor = units.table_speed_factor();
    let (unit, unit_factor, saturate) = match metric.quantity() {
        Quantity::Speed => (units.table_speed(), factor, limit),
        // A design near the edge of stability takes arbitrarily long:
        // the colours saturate at ten times the quickest.
        Quantity::Time => (
            "s",
            1.0,
            10.0 * heatmap::value_range(map, metric).map_or(1.0, |r| r.0),
        ),
        Quantity::Rate => ("1/s", 1.0, f64::INFINITY),
    };
    let settled = scope.map_or(String::new(), |s| {
        format!("; eigenvalues {}", scope_text(s, units))
    });
    Labels {
        title: format!("{}: {}", source.name, metric.describe()),
        subtitle: format!(
            "{} designs, exact stable speeds (Routh-Hurwitz){settled}; {}",
            map.cells.len(),
            units.describe()
        ),
        x_label: axis_label(map.grid.x.field.name(), units),
        y_label: axis_label(map.grid.y.field.name(), units),
        speed_unit: unit.into(),
        speed_factor: unit_factor,
        base,
        saturate,
    }
}

/// The heat map's file in `format`, marked as explore's.
fn draw_map(
    map: &Map,
    metric: Metric,
    labels: &Labels,
    format: MapFormat,
    described: &str,
) -> Result<Vec<u8>, CliError> {
    let marker = format!("{}: {described}", csv::MARKER);
    // Implausible designs are hatched, whether admitted or not.
    let mask: Vec<bool> = map
        .cells
        .iter()
        .map(|c| c.as_ref().is_ok_and(|s| !s.implausible.is_empty()))
        .collect();
    let drawn = match format {
        MapFormat::Png => heatmap::png(map, metric, labels, Some(&mask), &marker),
        MapFormat::Svg => heatmap::svg(map, metric, labels, Some(&mask), &marker).map(String::into_bytes),
    };
    drawn.map_err(|e| CliError::Input(format!("-o: {e}")))
}

/// Runs `work` with a progress bar of `rows` rows that appears only on a
/// terminal (stderr) and only once the work has taken [`QUIET_FOR`].
fn with_progress<T>(rows: u64, work: impl FnOnce(&(dyn Fn() + Sync)) -> T) -> T {
    let style =
        ProgressStyle::with_template("map {bar:40} {pos}/{len} rows, {eta} left").expect("a valid template");
    let bar = ProgressBar::with_draw_target(Some(rows), ProgressDrawTarget::hidden()).with_style(style);
    let start = Instant::now();
    let shown = AtomicBool::new(false);
    let terminal = std::io::stderr().is_terminal();
    let tick = || {
        bar.inc(1);
        if terminal && start.elapsed() > QUIET_FOR && !shown.swap(true, Ordering::Relaxed) {
            bar.set_draw_target(ProgressDrawTarget::stderr());
        }
    };
    let out = work(&tick);
    bar.finish_and_clear();
    out
}

/// The map's report: what was computed, how long it took, the counts, the
/// metric's range and the base design's value.
fn summary(
    source: &Source,
    template: &Template,
    map: &Map,
    (metric, scope, admit): (Metric, Option<Scope>, Admit),
    limit: f64,
    base: (f64, f64),
    took: Duration,
) -> String {
    let g = &map.grid;
    let units = source.set.units;
    let axis = |s: &Sweep| {
        format!(
            "{} from {} to {} ({} values)",
            s.field.name(),
            compact(s.from),
            compact(s.to),
            s.steps
        )
    };
    let mut o = format!("whipple explore: {} ({})\n", source.name, source.description);
    o += &format!(
        "map: {} across, {} up: {} designs in {:.3} s on {} threads\n",
        axis(&g.x),
        axis(&g.y),
        map.cells.len(),
        took.as_secs_f64(),
        threads()
    );
    o += &format!(
        "units: {}; speeds in {}; stable widths counted up to {}\n",
        units.describe(),
        units.table_speed(),
        speed(Some(limit), units)
    );
    let t = map.tally();
    o += &format!(
        "stable at some speed: {}; never stable: {}; blank: {}\n",
        t.stable,
        t.never_stable,
        t.blank.iter().map(|b| b.1).sum::<usize>()
    );
    for (reason, n) in &t.blank {
        o += &format!("  {n} blank, e.g. {reason}\n");
    }
    o += &implausible_lines(template, map, &t, admit);
    if let Some(s) = scope {
        let throughout = map
            .cells
            .iter()
            .filter(|c| c.as_ref().is_ok_and(|c| c.settling.is_some_and(|t| t.stable)))
            .count();
        o += &format!(
            "stable {}: {throughout} (exact; settling from the eigenvalues)\n",
            scope_text(s, units)
        );
    }
    let at = |k: usize| {
        let (i, j) = (k % g.x.steps, k / g.x.steps);
        format!(
            "{} = {}, {} = {}",
            g.x.field.name(),
            compact(g.x.value(i)),
            g.y.field.name(),
            compact(g.y.value(j))
        )
    };
    let counts = |s: &Summary| admit == Admit::Any || s.implausible.is_empty();
    let values = map.cells.iter().enumerate().filter_map(|(k, c)| {
        c.as_ref()
            .ok()
            .filter(|s| counts(s))
            .and_then(|s| metric.value(s))
            .map(|v| (k, v))
    });
    let lowest = values.clone().min_by(|a, b| a.1.total_cmp(&b.1));
    let highest = values.max_by(|a, b| a.1.total_cmp(&b.1));
    match (lowest, highest) {
        (Some(lo), Some(hi)) => {
            o += &format!(
                "{}: from {} (at {}) to {} (at {})\n",
                metric.name(),
                value_text(metric, Some(lo.1), units),
                at(lo.0),
                value_text(metric, Some(hi.1), units),
                at(hi.0)
            );
        }
        _ => o += &format!("{}: no design of the map has one\n", metric.name()),
    }
    let base_value = evaluate(template, template.base(), limit, scope);
    o += &format!(
        "base design ({} = {}, {} = {}): {}\n",
        g.x.field.name(),
        compact(base.0),
        g.y.field.name(),
        compact(base.1),
        match base_value {
            Ok(s) => value_text(metric, metric.value(&s), units),
            Err(e) => e.to_string(),
        }
    );
    o
}

/// The count of implausible designs, one line per kind with its first
/// design's warning, and whether they count among the metric's range.
fn implausible_lines(template: &Template, map: &Map, t: &Tally, admit: Admit) -> String {
    let mut o = format!("implausible: {}", t.implausible);
    o += match (t.implausible, admit) {
        (0, _) => "\n",
        (_, Admit::Any) => " (admitted by --allow-implausible)\n",
        (_, Admit::Plausible) => " (left out of the range below; --allow-implausible admits them)\n",
    };
    for (kind, n) in &t.implausible_by_kind {
        let first = map
            .cells
            .iter()
            .position(|c| c.as_ref().is_ok_and(|s| s.implausible.contains(*kind)));
        let example = first
            .and_then(|k| analyse_model(template, &map.values(template, k)).ok())
            .and_then(|a| a.issues.into_iter().find(|i| i.kind() == *kind));
        match example {
            Some(i) => o += &format!("  {n} {}, e.g. {}\n", kind.name(), i.warning()),
            None => o += &format!("  {n} {}\n", kind.name()),
        }
    }
    o
}

/// `whipple optimize`: the best design, printed as a parameter file.
pub fn optimize_cmd(args: OptimizeArgs) -> Result<(), CliError> {
    if args.vary.len() > MAX_PARAMETERS {
        return Err(CliError::Usage(format!(
            "--vary given {} times: a search varies at most {MAX_PARAMETERS} parameters",
            args.vary.len()
        )));
    }
    let ranges: Vec<&str> = args.vary.iter().map(String::as_str).collect();
    let (source, set, template) = load(&args.bicycle, &ranges)?;
    let units = template.units();
    let bounds: Vec<Bounds> = args
        .vary
        .iter()
        .map(|v| Bounds::parse("--vary", v, &template))
        .collect::<Result<_, _>>()
        .map_err(usage)?;
    let fields: Vec<_> = bounds.iter().map(|b| b.field).collect();
    distinct("--vary", &fields).map_err(usage)?;
    let limit = width_limit(args.max_speed, units)?;
    let min_width = args.min_width.unwrap_or(1.0);
    if !(min_width.is_finite() && min_width >= 0.0) {
        return Err(CliError::Usage(format!(
            "--min-width {}: not a finite speed of at least 0",
            compact(min_width)
        )));
    }
    let objective = match args.objective {
        ObjectiveName::MinStableSpeed => Objective::MinStableSpeed,
        ObjectiveName::MaxStableWidth => Objective::MaxStableWidth,
        ObjectiveName::SettlingTime => Objective::SettlingTime,
        ObjectiveName::MaxRealPart => Objective::MaxRealPart,
    };
    if args.min_width.is_some() && objective != Objective::MinStableSpeed {
        return Err(CliError::Usage(format!(
            "--min-width: --objective {} does not count bands; --min-width goes with min-stable-speed",
            objective.name()
        )));
    }
    let admit = Admit::allowing_implausible(args.allow_implausible);
    let what = format!("--objective {}", objective.name());
    let scope = args.scope.scope(units, objective.needs_scope(), &what)?;
    let speeds = Speeds {
        width_limit: limit,
        min_width: min_width * units.table_speed_factor(),
        scope,
    };
    let start = Instant::now();
    let found = optimize(&template, &bounds, objective, speeds, admit);
    let took = start.elapsed().as_secs_f64();
    let ranges: Vec<String> = bounds
        .iter()
        .map(|b| format!("{} in [{}, {}]", b.field.name(), compact(b.low), compact(b.high)))
        .collect();
    let best = found.map_err(|why| {
        let ranges = ranges.join(", ");
        let n = why.evaluated;
        let unit = units.table_speed();
        CliError::Input(match (why.stable, why.first_blank) {
            (0, _) if why.implausible > 0 => format!(
                "no plausible design with {ranges} is stable at any speed ({n} designs analysed; {} of the \
                 grid's skipped as implausible, the first because {}; --allow-implausible admits them)",
                why.implausible,
                why.first_implausible.map_or(String::new(), |i| i.warning().to_string())
            ),
            (0, Some(blank)) if why.blank == n => {
                format!("no design with {ranges} can be analysed (the first: {blank}; {n} designs analysed)")
            }
            (0, Some(blank)) => format!(
                "no design with {ranges} is stable at any speed ({n} designs analysed; {} of the grid's \
                 could not be analysed, the first because {blank})",
                why.blank
            ),
            (0, None) => format!("no design with {ranges} is stable at any speed ({n} designs analysed)"),
            (stable, _) => match objective {
                Objective::MinStableSpeed => format!(
                    "{stable} designs with {ranges} are stable at some speed, but none over a band at least \
                     {} {unit} wide (--min-width; {n} designs analysed)",
                    compact(min_width)
                ),
                Objective::MaxStableWidth => format!(
                    "{stable} designs with {ranges} are stable at some speed, but none below {} {unit} \
                     (--max-speed; {n} designs analysed)",
                    compact(limit / units.table_speed_factor())
                ),
                Objective::SettlingTime | Objective::MaxRealPart => format!(
                    "{stable} designs with {ranges} are stable at some speed, but none {} ({n} designs analysed)",
                    scope.map_or(String::new(), |s| format!("stable {}", scope_text(s, units)))
                ),
            },
        })
    })?;
    let base = evaluate(&template, template.base(), limit, scope).ok();
    let comments = vec![
        format!(
            "whipple optimize: {}, objective {}{}, {}",
            source.name,
            objective.name(),
            match objective {
                Objective::MinStableSpeed => format!(
                    " (of a band at least {} wide)",
                    speed(Some(speeds.min_width), units)
                ),
                Objective::MaxStableWidth => String::new(),
                Objective::SettlingTime | Objective::MaxRealPart => {
                    format!(" ({})", scope.map_or(String::new(), |s| scope_text(s, units)))
                }
            },
            ranges.join(", ")
        ),
        format!("evaluated {} designs in {took:.3} s", best.evaluated),
        format!("best: {}", describe(&best.summary, limit, units)),
        format!(
            "base: {}",
            base.map_or("not stable".into(), |s| describe(&s, limit, units))
        ),
    ];
    let warnings: Vec<String> = best
        .issues
        .iter()
        .map(|i| format!("warning: {}", i.warning()))
        .collect();
    for w in &warnings {
        output::diagnostic(&format!("{w} (the optimum, admitted by --allow-implausible)"));
    }
    let comments: Vec<String> = comments.into_iter().chain(warnings).collect();
    output::print(&parameter_file(&set, &best.values, &fields, &comments))
}

/// A design's stable speeds, and how fast it settles within the scope, in words.
fn describe(s: &Summary, limit: f64, units: Units) -> String {
    let settling = s.settling.map_or(String::new(), |t| {
        format!(
            "; time to half amplitude {}, largest real part {}",
            value_text(Metric::SettlingTime, t.time_to_half(), units),
            value_text(Metric::MaxRealPart, Some(t.max_real_part), units)
        )
    });
    stable_speeds(s, limit, units) + &settling
}

/// A design's stable speeds, in words.
fn stable_speeds(s: &Summary, limit: f64, units: Units) -> String {
    match s.lowest {
        None => "never stable".into(),
        Some(low) => format!(
            "lowest stable speed {}, stable width {} (up to {}), weave {}, capsize {}",
            speed(Some(low), units),
            speed(Some(s.width), units),
            speed(Some(limit), units),
            speed(s.weave, units),
            speed(s.capsize, units)
        ),
    }
}

/// A bicycle named on `compare`'s command line: a preset, else a file.
fn bicycle(name: &str) -> Result<Source, CliError> {
    if preset(name).is_some() {
        return Ok(Source::load(Some(name), None)?);
    }
    let path = Path::new(name);
    if !path.exists() {
        return Err(CliError::Input(format!(
            "{name:?} is neither a preset ({}) nor an existing file",
            NAMES.join(", ")
        )));
    }
    Ok(Source::load(None, Some(path))?)
}

/// `whipple compare`.
pub fn compare_cmd(args: CompareArgs) -> Result<(), CliError> {
    let mut bicycles = Vec::new();
    let mut checked = Vec::new();
    let mut cross_checks = Vec::new();
    for name in &args.bicycles {
        let source = bicycle(name)?;
        // As `stability` analyses, warns and cross-checks against eigenvalues.
        let report = Stability::compute(&source, None)?;
        source.report(&report.warnings);
        let warnings = whipple_report::json::warnings(&source, &report.warnings);
        let agree = report.analysis.eigenvalues_agree();
        checked.push(
            json!({ "notes": source.conversion.notes, "warnings": warnings, "eigenvalues_agree": agree }),
        );
        cross_checks.push(report.cross_check());
        bicycles.push(compare::Bicycle::new(
            source.name.clone(),
            source.set.units,
            source.conversion.model,
        ));
    }
    let unit = SpeedUnit::of(&bicycles);
    let mut stdout_taken = false;
    if let Some(path) = &args.plot {
        let top = args.to.unwrap_or(unit.default_top());
        let speeds: Vec<f64> = (0..=400).map(|k| top * f64::from(k) / 400.0).collect();
        let series = compare::eigenvalues(&bicycles, &speeds)
            .map_err(|(name, e)| CliError::Input(format!("--plot: {name}: {e}")))?;
        let svg = compare::plot(&bicycles, &series).map_err(input)?;
        stdout_taken = output::write_all(&[Output {
            option: "--plot",
            path,
            marker: compare::MARKER,
            extensions: &["svg"],
            content: &[svg.as_bytes()],
        }])?;
    }
    let text = match args.format {
        CompareFormat::Text => compare::table(&bicycles),
        CompareFormat::Json => compare_json(&bicycles, &checked, unit),
    };
    output::report(&text, stdout_taken)?;
    // After the table, as `stability` fails after its report.
    Ok(cross_checks.into_iter().collect::<Result<(), _>>()?)
}

/// The table as JSON; `checked` holds each bicycle's `notes`, `warnings`
/// and `eigenvalues_agree`.
fn compare_json(bicycles: &[compare::Bicycle], checked: &[serde_json::Value], unit: SpeedUnit) -> String {
    let rows: Vec<serde_json::Value> = bicycles
        .iter()
        .zip(checked)
        .map(|(b, c)| {
            let f = unit.factor(b.units);
            let h = &b.hurwitz;
            json!({
                "name": b.name,
                "notes": c["notes"],
                "warnings": c["warnings"],
                "eigenvalues_agree": c["eigenvalues_agree"],
                "stable_intervals": h.intervals.iter().map(|iv| json!([iv.low / f, iv.high.map(|v| v / f)])).collect::<Vec<_>>(),
                "weave_speed": h.weave_speed().map(|v| v / f),
                "capsize_speed": h.capsize_speed().map(|v| v / f),
            })
        })
        .collect();
    let mut s = serde_json::to_string_pretty(&json!({ "speeds": unit.name(), "bicycles": rows }))
        .expect("JSON of numbers serialises");
    s.push('\n');
    s
}
