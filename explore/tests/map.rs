//! Maps, their ranges, CSV and PNG, and optimisation, against the full
//! conversion of a parameter set with the same values.

use whipple_explore::csv;
use whipple_explore::evaluate::{Blank, Metric};
use whipple_explore::file::parameter_file;
use whipple_explore::heatmap::{self, Labels, INVALID, NO_VALUE};
use whipple_explore::map::{Grid, Map, Options};
use whipple_explore::optimize::{optimize, Admit, Objective, Speeds, GRID_BUDGET};
use whipple_explore::sweep::{in_form_for, Bounds, SpecError, Sweep};
use whipple_model::form::Form;
use whipple_model::hurwitz::analyse;
use whipple_model::params::ParameterSet;
use whipple_model::plausibility::Kind;
use whipple_model::presets::preset;
use whipple_model::values::Template;

const MPH: f64 = 17.6;
const LIMIT: f64 = 50.0 * MPH;
const SPEEDS: Speeds = Speeds {
    width_limit: LIMIT,
    min_width: MPH,
    scope: None,
};

fn schwinn() -> (ParameterSet, Template) {
    let set = preset("schwinn-varsity").unwrap().set;
    let t = set.template().unwrap();
    (set, t)
}

fn grid(t: &Template, x: &str, y: &str) -> Grid {
    Grid::new(
        Sweep::parse("--x", x, t).unwrap(),
        Sweep::parse("--y", y, t).unwrap(),
    )
    .unwrap()
}

const OPTIONS: Options = Options {
    width_limit: LIMIT,
    scope: None,
};

fn map(t: &Template, x: &str, y: &str) -> Map {
    Map::compute(t, grid(t, x, y), OPTIONS, &|| {})
}

/// The map and its whole CSV file, as it streams out (the rows in blocks).
fn map_csv(t: &Template, x: &str, y: &str) -> (Map, String) {
    let g = grid(t, x, y);
    let mut text = csv::header(&g, "mph");
    let m = Map::compute_with_csv(t, g, OPTIONS, &|| {}, (MPH, &mut |row: &str| text.push_str(row)));
    (m, text)
}

#[test]
fn every_cell_is_the_full_conversion_of_its_values() {
    let (set, t) = schwinn();
    let m = map(&t, "c_f=-2:4:7", "lambda=-10:30:5");
    assert_eq!(m.cells.len(), 35);
    for j in 0..5 {
        for i in 0..7 {
            let mut s = set.clone();
            s.values.insert("c_f".into(), m.grid.x.value(i));
            s.values.insert("lambda".into(), m.grid.y.value(j));
            let h = analyse(&s.convert().unwrap().model);
            let cell = m.at(i, j).as_ref().unwrap();
            assert_eq!(cell.lowest, h.intervals.first().map(|iv| iv.low), "({i}, {j})");
            assert_eq!((cell.weave, cell.capsize), (h.weave_speed(), h.capsize_speed()));
        }
    }
    assert_eq!((m.grid.x.value(0), m.grid.x.value(6)), (-2.0, 4.0));
    assert_eq!(m.grid.y.value(2), 10.0);
}

#[test]
fn out_of_range_values_are_blank_cells_with_their_reason() {
    let (_, t) = schwinn();
    let (m, text) = map_csv(&t, "m_f=-5:5:11", "Cf_over_af=-10:50:7");
    let tally = m.tally();
    let blank: usize = tally.blank.iter().map(|b| b.1).sum();
    // m_f < 0 in 5 columns; Cf_over_af < 0 in one row of the other 6.
    assert_eq!(blank, 5 * 7 + 6);
    assert_eq!(tally.stable + tally.never_stable + blank, 77);
    let reasons: Vec<String> = tally.blank.iter().map(|b| b.0.to_string()).collect();
    assert_eq!(
        reasons,
        [
            "field m_f: a mass must not be negative, got -5",
            "field Cf_over_af: a wheel inertia over radius must not be negative, got -10"
        ]
    );
    assert!(matches!(m.at(0, 3), Err(Blank::Invalid(_))));
    assert!(
        text.contains("\n-5,0,invalid,,,,,,,,\"field m_f: a mass must not be negative, got -5\",\n"),
        "{text}"
    );
}

#[test]
fn csv_has_one_row_per_cell_with_the_exact_intervals() {
    let (_, t) = schwinn();
    let (_, text) = map_csv(&t, "c_f=0:2:3", "lambda=5:15:3");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1 + 9);
    // The header comes first, with no comment before it (pandas, R, spreadsheets).
    assert_eq!(
        lines[0],
        "c_f,lambda,status,min_stable_speed_mph,stable_width_mph,weave_speed_mph,capsize_speed_mph,stable_intervals_mph,time_to_half_s,max_real_part_per_s,reason,warnings"
    );
    // The base design (c_f = 1, lambda = 15) is the last row's middle cell.
    let base: Vec<&str> = lines[1 + 7].split(',').collect();
    assert_eq!(&base[..3], ["1", "15", "stable"]);
    let low: f64 = base[3].parse().unwrap();
    let (a, b) = base[7].split_once('-').unwrap();
    assert_eq!(a.parse::<f64>().unwrap(), low);
    assert!((low - 8.4674).abs() < 5e-5 && (b.parse::<f64>().unwrap() - 11.8674).abs() < 5e-5);
    for l in &lines[1..] {
        // The warnings column is there, empty: every design is plausible.
        assert_eq!(l.split(',').count(), 12, "{l}");
        assert!(l.ends_with(','), "{l}");
    }
}

/// What is implausible is computed and kept, but marked in every cell of
/// the map, counted, and worded in the CSV's last column: a mass centre
/// below the ground, a trail 2.4 times the wheelbase, stable only faster
/// than sound.
#[test]
fn implausible_designs_are_marked_counted_and_warned_about_in_the_csv() {
    let (_, t) = schwinn();
    // h_r on or below zero in 3 of 5 columns; c_f = 98.4 (2.4 times c_w = 41) in 1 of 2 rows.
    let (m, text) = map_csv(&t, "h_r=-100:100:5", "c_f=0:98.4:2");
    let tally = m.tally();
    assert_eq!(tally.implausible, 3 * 2 + 2);
    assert_eq!(
        tally.implausible_by_kind,
        [(Kind::LongTrail, 5), (Kind::BelowGround, 6)]
    );
    assert!(m.implausible(0, 0).contains(Kind::BelowGround));
    assert!(!m.implausible(4, 0).contains(Kind::BelowGround) && m.implausible(4, 0).is_empty());
    assert!(m.implausible(4, 1).contains(Kind::LongTrail));
    let row = |x: &str, y: &str| {
        let start = format!("\n{x},{y},");
        let at = text.find(&start).unwrap_or_else(|| panic!("{start} in {text}"));
        text[at + 1..].lines().next().unwrap().to_owned()
    };
    assert!(row("-100", "0").ends_with("\"h_r = -100: a mass centre 100 in below the ground (plausible: h_r > 0 (z is down in the benchmark form, heights are up otherwise))\""), "{}", row("-100", "0"));
    assert!(row("100", "98.4").contains("c_f = 98.4: the trail is as long as the wheelbase or longer"));
    assert!(row("100", "0").ends_with(','));
    // A steer spring that keeps every speed below sound unstable.
    let sound = map(&t, "k_psi=-1e30:-1e29:2", "c_f=0:1:2");
    assert!(sound
        .tally()
        .implausible_by_kind
        .contains(&(Kind::FasterThanSound, 4)));
}

fn labels(t: &Template, m: &Map) -> Labels {
    Labels {
        title: "schwinn-varsity: lowest stable speed".into(),
        subtitle: "test".into(),
        x_label: "c_f [in]".into(),
        y_label: "λ [deg]".into(),
        speed_unit: "mph".into(),
        speed_factor: MPH,
        base: (t.base().get(m.grid.x.field), t.base().get(m.grid.y.field)),
        saturate: LIMIT,
    }
}

const SOFTWARE: &str = "Generated by whipple explore: test";

/// A PNG decoded: its size, RGB bytes and text chunks (keyword, text).
type Decoded = ((usize, usize), Vec<u8>, Vec<(String, String)>);

fn decode(png: &[u8]) -> Decoded {
    let mut reader = png::Decoder::new(png).read_info().unwrap();
    let mut rgb = vec![0; reader.output_buffer_size()];
    let frame = reader.next_frame(&mut rgb).unwrap();
    assert_eq!(
        (frame.color_type, frame.bit_depth),
        (png::ColorType::Rgb, png::BitDepth::Eight)
    );
    let info = reader.info();
    let texts = info
        .uncompressed_latin1_text
        .iter()
        .map(|t| (t.keyword.clone(), t.text.clone()))
        .collect();
    ((info.width as usize, info.height as usize), rgb, texts)
}

#[test]
fn the_heat_map_colours_cells_marks_the_base_and_is_deterministic() {
    let (_, t) = schwinn();
    let m = map(&t, "c_f=-2:4:100", "lambda=-10:30:50");
    let png = heatmap::png(&m, Metric::MinStableSpeed, &labels(&t, &m), None, SOFTWARE).unwrap();
    let ((w, h), rgb, texts) = decode(&png);
    // 100 columns of 6 pixels, 50 rows of 12, and the margins.
    let (left, top, pw, ph) = heatmap::cell_block(&m);
    assert_eq!((pw, ph), (600, 600));
    assert_eq!((w as u32, h as u32), heatmap::size(&m));
    assert!(
        w > left + pw + 100 && h > top + ph + 100,
        "room for the colour bar and legend"
    );
    let pixel = |x: usize, y: usize| {
        let at = 3 * (y * w + x);
        [rgb[at], rgb[at + 1], rgb[at + 2]]
    };
    // The bottom left cell (c_f = -2, lambda = -10) is never stable: grey.
    assert_eq!(pixel(left + 2, top + ph - 3), NO_VALUE);
    // The bottom right cell (c_f = 4, lambda = -10) has a colour.
    let c = pixel(left + pw - 3, top + ph - 3);
    assert!(c != NO_VALUE && c != INVALID && c != [255, 255, 255], "{c:?}");
    // The base design's cross (c_f = 1, lambda = 15) is black at its centre.
    let px = left + ((1.0 + 2.0) / 6.0 * 99.0 * 6.0 + 3.0) as usize;
    let py = top + ph - ((15.0 + 10.0) / 40.0 * 49.0 * 12.0 + 6.0) as usize;
    assert_eq!(pixel(px, py), [0, 0, 0]);
    // Text was drawn with the embedded font: the title's row has dark pixels
    // left of the plot, where no cell or axis is.
    assert!((0..w).any(|x| (14..40).any(|y| pixel(x, y) == [0, 0, 0])));
    assert!(texts.iter().any(|(k, v)| k == "Software" && v == SOFTWARE));
    let again = heatmap::png(&m, Metric::MinStableSpeed, &labels(&t, &m), None, SOFTWARE).unwrap();
    assert!(png == again, "deterministic");
}

#[test]
fn a_name_outside_latin_1_is_written_in_the_png_as_question_marks() {
    let (_, t) = schwinn();
    let m = map(&t, "c_f=-2:4:4", "lambda=-10:30:3");
    let png = heatmap::png(
        &m,
        Metric::Weave,
        &labels(&t, &m),
        None,
        "Generated by whipple explore: 自転車.toml",
    )
    .unwrap();
    let (_, _, texts) = decode(&png);
    assert_eq!(
        texts,
        [(
            "Software".to_string(),
            "Generated by whipple explore: ???.toml".to_string()
        )]
    );
}

#[test]
fn implausible_cells_are_hatched_and_a_mask_must_fit_the_map() {
    let (_, t) = schwinn();
    let m = map(&t, "c_f=-2:4:100", "lambda=-10:30:50");
    let (left, top, pw, ph) = heatmap::cell_block(&m);
    // The right half of the top row (c_f >= 1, lambda = 30) is implausible.
    let mut mask = vec![false; m.cells.len()];
    mask[49 * 100 + 50..].iter_mut().for_each(|b| *b = true);
    let draw =
        |mask: Option<&[bool]>| heatmap::png(&m, Metric::MinStableSpeed, &labels(&t, &m), mask, SOFTWARE);
    let (plain, hatched) = (decode(&draw(None).unwrap()), decode(&draw(Some(&mask)).unwrap()));
    let w = plain.0 .0;
    let differs = |x: usize, y: usize| {
        let at = 3 * (y * w + x);
        plain.1[at..at + 3] != hatched.1[at..at + 3]
    };
    // Within the marked cells some pixels change, outside none do.
    let marked = (left + pw / 2 + 2..left + pw - 2).flat_map(|x| (top + 2..top + 10).map(move |y| (x, y)));
    assert!(marked.filter(|&(x, y)| differs(x, y)).count() > 100);
    let below = (left..left + pw).flat_map(|x| (top + 14..top + ph).map(move |y| (x, y)));
    assert_eq!(below.filter(|&(x, y)| differs(x, y)).count(), 0);
    let short = vec![false; 10];
    let e = draw(Some(&short)).unwrap_err().to_string();
    assert_eq!(e, "10 implausibility flags for 5000 designs");
}

#[test]
fn the_svg_heat_map_has_labelled_axes_contours_and_one_image_of_cells() {
    let (_, t) = schwinn();
    let m = map(&t, "c_f=-2:4:100", "lambda=-10:30:50");
    let svg = heatmap::svg(&m, Metric::MinStableSpeed, &labels(&t, &m), None, SOFTWARE).unwrap();
    assert!(svg.starts_with("<!-- Generated by whipple explore: test -->\n<svg"));
    let texts: Vec<&str> = svg
        .split("<text")
        .skip(1)
        .map(|t| {
            t.split_once('>')
                .unwrap()
                .1
                .split("</text>")
                .next()
                .unwrap()
                .trim()
        })
        .collect();
    for text in [
        "c_f [in]",
        "λ [deg]",
        "lowest stable speed [mph]",
        "never stable (1427)",
        "base design",
    ] {
        assert!(texts.contains(&text), "{text} in {texts:?}");
    }
    assert_eq!(svg.matches("<image ").count(), 1);
    assert!(svg.contains(r#"href="data:image/png;base64,"#));
    assert!(
        !svg.to_lowercase().contains("#010203"),
        "the placeholder is replaced"
    );
    // Contour lines (grey polylines of more than two points) run through the map.
    let contours = svg
        .split("<polyline")
        .filter(|p| p.contains(r#"opacity="0.55""#) && p.split(',').count() > 3)
        .count();
    assert!(contours >= 2, "{contours}");
    assert!(svg.len() < 400_000, "{}", svg.len());
    assert_eq!(
        svg,
        heatmap::svg(&m, Metric::MinStableSpeed, &labels(&t, &m), None, SOFTWARE).unwrap()
    );
}

#[test]
fn ranges_and_names_are_checked_with_clear_errors() {
    let (_, t) = schwinn();
    let bench = preset("benchmark").unwrap().set.template().unwrap();
    let err = |r: Result<Sweep, SpecError>| r.unwrap_err().to_string();
    let e = err(Sweep::parse("--x", "trail=0:1:10", &t));
    assert!(
        e.starts_with("--x: unknown field for the appendix-b form: trail (its parameters: m_r, l_r,"),
        "{e}"
    );
    assert!(
        e.contains("Cf_over_af, g, k_psi, c_psi, H_gf, H_gr, k_chi, c_chi)"),
        "{e}"
    );
    for (text, expected) in [
        ("c_f", "--x \"c_f\": expected PARAM=FROM:TO:N, e.g. c_f=-2:4:200"),
        (
            "c_f=0:1",
            "--x \"c_f=0:1\": expected PARAM=FROM:TO:N, e.g. c_f=-2:4:200",
        ),
        (
            "c_f=a:1:10",
            "--x \"c_f=a:1:10\": FROM \"a\" is not a finite number",
        ),
        (
            "c_f=0:inf:10",
            "--x \"c_f=0:inf:10\": TO \"inf\" is not a finite number",
        ),
        (
            "c_f=1:1:10",
            "--x \"c_f=1:1:10\": TO \"1\" must be above 1 (and the span finite)",
        ),
        (
            "c_f=0:1:1",
            "--x \"c_f=0:1:1\": N \"1\" is not a whole number from 2 to 2000",
        ),
        (
            "c_f=0:1:2001",
            "--x \"c_f=0:1:2001\": N \"2001\" is not a whole number from 2 to 2000",
        ),
        (
            "c_f=-1e308:1e308:10",
            "--x \"c_f=-1e308:1e308:10\": TO \"1e308\" must be above -1e308 (and the span finite)",
        ),
    ] {
        assert_eq!(err(Sweep::parse("--x", text, &t)), expected);
    }
    assert_eq!(
        err(Sweep::parse("--y", "IFzz=0:1:10", &bench)),
        "--y: IFzz is fixed equal to IFxx (a knife-edge wheel is axisymmetric); vary IFxx"
    );
    Sweep::parse("--y", "lam=0:1:10", &bench).unwrap();
    Sweep::parse("--y", "k_psi=-10:10:10", &bench).unwrap();
    let x = Sweep::parse("--x", "c_f=0:1:10", &t).unwrap();
    assert_eq!(
        Grid::new(x, x).unwrap_err().to_string(),
        "--y: c_f is varied twice"
    );
    let b = Bounds::parse("--vary", "k_psi=-2000:0", &t).unwrap();
    assert_eq!((b.low, b.high, b.field.name()), (-2000.0, 0.0, "k_psi"));
    assert_eq!(
        Bounds::parse("--vary", "k_psi=-2000:0:5", &t)
            .unwrap_err()
            .to_string(),
        "--vary \"k_psi=-2000:0:5\": expected PARAM=LO:HI, e.g. k_psi=-2000:0"
    );
}

fn bounds(t: &Template, specs: &[&str]) -> Vec<Bounds> {
    specs
        .iter()
        .map(|s| Bounds::parse("--vary", s, t).unwrap())
        .collect()
}

/// A search is drawn to the edge of its bounds, where nonsense scores
/// best: implausible designs do not count unless admitted, and an admitted
/// one carries what is implausible about it.
#[test]
fn the_search_skips_implausible_designs_unless_admitted() {
    let (_, t) = schwinn();
    let cases: [(&[&str], Kind, &str); 2] = [
        (&["h_r=-100:100", "m_r=0:300"], Kind::BelowGround, "h_r"),
        (&["m_f=0:100"], Kind::InertiaWithoutMass, "m_f"),
    ];
    for (specs, kind, field) in cases {
        let b = bounds(&t, specs);
        let f = t.field(field).unwrap();
        let admitted = optimize(&t, &b, Objective::MinStableSpeed, SPEEDS, Admit::Any).unwrap();
        assert!(
            admitted.summary.implausible.contains(kind),
            "{specs:?}: {admitted:?}"
        );
        assert!(admitted.issues.iter().any(|i| i.kind() == kind), "{specs:?}");
        let best = optimize(&t, &b, Objective::MinStableSpeed, SPEEDS, Admit::Plausible).unwrap();
        assert!(
            best.summary.implausible.is_empty() && best.issues.is_empty(),
            "{specs:?}: {best:?}"
        );
        assert!(
            best.values.get(f) > 0.0,
            "{specs:?}: {field} = {}",
            best.values.get(f)
        );
        assert!(best.summary.lowest > admitted.summary.lowest, "{specs:?}");
    }
    // Nothing plausible within the bounds: the search says so.
    let b = bounds(&t, &["h_r=-100:-1"]);
    let why = optimize(&t, &b, Objective::MinStableSpeed, SPEEDS, Admit::Plausible).unwrap_err();
    assert!(
        why.implausible > 0
            && why
                .first_implausible
                .is_some_and(|i| i.kind() == Kind::BelowGround)
    );
}

#[test]
fn the_optimum_is_deterministic_and_its_parameter_file_reproduces_it() {
    let (set, t) = schwinn();
    let b = bounds(&t, &["c_f=0:3", "lambda=5:30", "d=0:4", "Cf_over_af=30:80"]);
    let best = optimize(&t, &b, Objective::MinStableSpeed, SPEEDS, Admit::Plausible).unwrap();
    assert_eq!(
        best,
        optimize(&t, &b, Objective::MinStableSpeed, SPEEDS, Admit::Plausible).unwrap()
    );
    // The grid (17^4 designs for four parameters) and the zoom.
    assert!(
        best.evaluated > 17usize.pow(4) && best.evaluated < 5 * GRID_BUDGET,
        "{}",
        best.evaluated
    );
    let base = analyse(&set.convert().unwrap().model).intervals[0].low;
    assert!(best.summary.lowest.unwrap() < 0.7 * base, "{:?}", best.summary);
    let fields: Vec<_> = b.iter().map(|b| b.field).collect();
    let text = parameter_file(&set, &best.values, &fields, &["best design".into()]);
    assert!(
        text.starts_with("# best design\nunits = \"thesis\"\nform = \"appendix-b\"\n"),
        "{text}"
    );
    let read = ParameterSet::from_toml(&text, "best.toml").unwrap();
    let h = analyse(&read.convert().unwrap().model);
    assert_eq!(h.intervals[0].low, best.summary.lowest.unwrap());
    // A design the bounds cannot make stable: how many were tried.
    let primitive = preset("primitive").unwrap().set.template().unwrap();
    let tried = optimize(
        &primitive,
        &bounds(&primitive, &["m_f=1:20"]),
        Objective::MaxStableWidth,
        SPEEDS,
        Admit::Plausible,
    );
    let why = tried.unwrap_err();
    assert_eq!((why.evaluated, why.blank, why.stable), (201, 0, 0));
}

/// The objective by brute force: the lowest speed of the first stable
/// band at least `SPEEDS.min_width` wide, over a dense grid of `n` values
/// per parameter.
fn dense_grid_best(t: &Template, b: &[Bounds], n: usize) -> f64 {
    let total = n.pow(b.len() as u32);
    (0..total)
        .map(|mut k| {
            let mut v = *t.base();
            for bound in b {
                let x = bound.low + (bound.high - bound.low) * (k % n) as f64 / (n - 1) as f64;
                k /= n;
                v.set(bound.field, x);
            }
            let Ok(design) = t.design(&v) else {
                return f64::INFINITY;
            };
            let Ok(model) = design.speed_model() else {
                return f64::INFINITY;
            };
            analyse(&model)
                .intervals
                .iter()
                .find(|iv| iv.high.is_none_or(|high| high - iv.low >= SPEEDS.min_width))
                .map_or(f64::INFINITY, |iv| iv.low)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The search is no worse than a dense grid of many more designs over the
/// same bounds, where the best lies on the edge at which the band is just
/// the minimum width (a ridge along no single parameter).
#[test]
fn the_search_is_no_worse_than_a_dense_grid() {
    let (_, t) = schwinn();
    for (specs, n) in [
        (&["c_f=-2:4", "lambda=-10:30"][..], 501),
        (
            &["c_f=-2:4", "lambda=-10:30", "k_psi=-5000:5000", "m_f=1:20"][..],
            25,
        ),
    ] {
        let b = bounds(&t, specs);
        let best = optimize(&t, &b, Objective::MinStableSpeed, SPEEDS, Admit::Plausible).unwrap();
        let found = best.summary.lowest.unwrap();
        let dense = dense_grid_best(&t, &b, n);
        assert!(
            found <= dense,
            "{specs:?}: the search found {} mph in {} designs, a grid of {n}^{} finds {} mph",
            found / MPH,
            best.evaluated,
            b.len(),
            dense / MPH
        );
    }
}

#[test]
fn a_monotone_objective_ends_at_its_bound() {
    let (_, t) = schwinn();
    let best = optimize(
        &t,
        &bounds(&t, &["Cf_over_af=10:200"]),
        Objective::MinStableSpeed,
        SPEEDS,
        Admit::Plausible,
    )
    .unwrap();
    assert_eq!(best.values.get(t.field("Cf_over_af").unwrap()), 200.0);
    assert!((best.summary.lowest.unwrap() / MPH - 4.6572).abs() < 1e-4);
}

#[test]
fn a_parameter_of_the_tensor_form_varies_the_set_re_expressed_in_it() {
    let (set, _) = schwinn();
    let (same, note) = in_form_for(&set, &["c_f", "lambda"]).unwrap();
    assert_eq!((same, note), (set.clone(), None));
    let (tensor, note) = in_form_for(&set, &["R_yy", "c_f"]).unwrap();
    assert_eq!(tensor.form, Form::Tensor);
    assert!(note
        .unwrap()
        .starts_with("R_yy is a parameter of the tensor form: the appendix-b set is varied"));
    assert_eq!(tensor.to_design().unwrap(), set.to_design().unwrap());
    let t = tensor.template().unwrap();
    let m = map(&t, "R_yy=50000:150000:3", "c_f=0:2:3");
    let mut changed = tensor.clone();
    changed.values.insert("R_yy".into(), 150_000.0);
    changed.values.insert("c_f".into(), 2.0);
    let h = analyse(&changed.convert().unwrap().model);
    assert_eq!(m.at(2, 2).as_ref().unwrap().lowest, Some(h.intervals[0].low));
    // No set is re-expressed in the benchmark form: the name is unknown, and
    // the message says whose it is.
    let (kept, note) = in_form_for(&set, &["w"]).unwrap();
    assert_eq!((kept.form, note), (Form::AppendixB, None));
    let e = Sweep::parse("--x", "w=1:2:3", &kept.template().unwrap())
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("--x: unknown field for the appendix-b form: w (a parameter of the benchmark form, not of this set's; its parameters: m_r,"), "{e}");
}

#[test]
fn csv_rows_stream_in_grid_order_across_blocks() {
    let (_, t) = schwinn();
    // 70 rows: more than one block of rows is handed over.
    let (m, text) = map_csv(&t, "c_f=0:2:3", "lambda=5:15:70");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 1 + m.cells.len());
    let g = &m.grid;
    for (k, line) in lines[1..].iter().enumerate() {
        let (i, j) = (k % g.x.steps, k / g.x.steps);
        let mut cols = line.split(',');
        let x: f64 = cols.next().unwrap().parse().unwrap();
        let y: f64 = cols.next().unwrap().parse().unwrap();
        assert_eq!((x, y), (g.x.value(i), g.y.value(j)), "row {k}: {line}");
    }
}
