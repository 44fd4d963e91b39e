//! The pictures as a reader of a report sees them: `explore`'s heat map as
//! PNG or SVG with labelled axes, legends that cover no data in
//! `stability --plot`, and `compare --plot` drawn as lines of a bounded size.

use std::path::PathBuf;
use std::process::{Command, Output};

fn whipple(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_whipple"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn ok(args: &[&str]) {
    let out = whipple(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("whipple-pictures-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The value of attribute `name` in the element text `element`.
fn attribute<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let start = element.find(&format!(" {name}=\""))? + name.len() + 3;
    Some(&element[start..start + element[start..].find('"')?])
}

fn number(element: &str, name: &str) -> f64 {
    attribute(element, name).unwrap().parse().unwrap()
}

/// Every element `<tag ...>` of `svg`, as text.
fn elements<'a>(svg: &'a str, tag: &str) -> Vec<&'a str> {
    let open = format!("<{tag} ");
    svg.match_indices(&open)
        .map(|(at, _)| &svg[at..at + svg[at..].find('>').unwrap()])
        .collect()
}

/// The contents of the `<text>` elements.
fn texts(svg: &str) -> Vec<&str> {
    svg.split("<text")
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
        .collect()
}

/// A point in pixels.
type Point = (f64, f64);

/// A rectangle `[x0, y0, x1, y1]` in pixels.
type Box2 = [f64; 4];

/// The frames of the legends: the grey outlines only legends have.
fn legend_boxes(svg: &str) -> Vec<Box2> {
    elements(svg, "rect")
        .into_iter()
        .filter(|r| attribute(r, "stroke") == Some("#808080") && attribute(r, "fill") == Some("none"))
        .map(|r| {
            let (x, y) = (number(r, "x"), number(r, "y"));
            [x, y, x + number(r, "width"), y + number(r, "height")]
        })
        .collect()
}

/// The points of a polyline.
fn points(polyline: &str) -> Vec<(f64, f64)> {
    attribute(polyline, "points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

fn inside([x0, y0, x1, y1]: Box2, (x, y): (f64, f64)) -> bool {
    (x0..=x1).contains(&x) && (y0..=y1).contains(&y)
}

/// Whether the segment from `a` to `b` passes through the box (sampled
/// every half pixel).
fn crosses(bx: Box2, a: (f64, f64), b: (f64, f64)) -> bool {
    let n = ((b.0 - a.0).hypot(b.1 - a.1) * 2.0).ceil().max(1.0) as usize;
    (0..=n).any(|k| {
        let t = k as f64 / n as f64;
        inside(bx, (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)))
    })
}

/// The data of a plot: its dots (radius 2, a legend's are 3) and its lines
/// of more than two points (a legend's keys have two).
fn data(svg: &str) -> (Vec<Point>, Vec<Vec<Point>>) {
    let dots = elements(svg, "circle")
        .into_iter()
        .filter(|c| attribute(c, "r") == Some("2"))
        .map(|c| (number(c, "cx"), number(c, "cy")))
        .collect();
    let lines = elements(svg, "polyline")
        .into_iter()
        .map(points)
        .filter(|p| p.len() > 2)
        .collect();
    (dots, lines)
}

/// No dot and no line of the plot in `svg` enters any of its legends, of
/// which there are `legends`; returns how many dots and lines there were.
fn assert_legends_cover_nothing(svg: &str, legends: usize) -> (usize, usize) {
    let boxes = legend_boxes(svg);
    assert_eq!(boxes.len(), legends);
    let (dots, lines) = data(svg);
    for bx in &boxes {
        assert!(
            !dots.iter().any(|&d| inside(*bx, d)),
            "a dot under the legend {bx:?}"
        );
        for line in &lines {
            assert!(
                !line.windows(2).any(|w| crosses(*bx, w[0], w[1])),
                "a line under the legend {bx:?}"
            );
        }
    }
    (dots.len(), lines.len())
}

#[test]
fn the_stability_plots_legends_cover_no_data() {
    let dir = scratch("stability");
    for (preset, to) in [
        ("schwinn-varsity", "30"),
        ("benchmark", "10"),
        ("negative-trail", "60"),
    ] {
        let svg = dir.join(format!("{preset}.svg"));
        ok(&[
            "stability",
            "--preset",
            preset,
            "--to",
            to,
            "--plot",
            svg.to_str().unwrap(),
        ]);
        let text = std::fs::read_to_string(&svg).unwrap();
        let (dots, lines) = assert_legends_cover_nothing(&text, 2);
        assert!(dots > 100 && lines >= 3, "{preset}: {dots} dots, {lines} lines");
        for entry in ["real part", "imaginary part", "A", "E"] {
            assert!(texts(&text).contains(&entry), "{preset}: {entry}");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn compare_draws_lines_and_stable_bands_in_a_small_file() {
    let dir = scratch("compare");
    let svg = dir.join("c.svg");
    let bicycles = ["schwinn-varsity", "benchmark", "negative-trail", "primitive"];
    let mut args = vec!["compare"];
    args.extend(bicycles);
    args.extend(["--plot", svg.to_str().unwrap()]);
    ok(&args);
    let text = std::fs::read_to_string(&svg).unwrap();
    // 920 KB of dots for two bicycles before; lines now.
    assert!(text.len() < 160_000, "{} bytes", text.len());
    assert!(elements(&text, "circle").is_empty());
    let (_, lines) = assert_legends_cover_nothing(&text, 1);
    // At least the four roots' real parts of each bicycle, in its colour.
    assert!(lines >= 4 * bicycles.len(), "{lines}");
    for name in bicycles {
        assert!(texts(&text).contains(&name), "{name}");
    }
    // Each stable band, shaded at low opacity in both panels: the three
    // bicycles stable somewhere (the primitive one is never stable).
    let bands = elements(&text, "rect")
        .into_iter()
        .filter(|r| attribute(r, "opacity") == Some("0.12"))
        .count();
    assert_eq!(bands, 2 * 3, "{bands}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn explore_draws_svg_by_extension_or_format_and_png_by_default() {
    let dir = scratch("explore");
    let map = |out: &PathBuf, extra: &[&str]| {
        let mut args = vec![
            "explore",
            "--preset",
            "schwinn-varsity",
            "--x",
            "c_f=-2:4:40",
            "--y",
            "lambda=-10:30:30",
            "-o",
            out.to_str().unwrap(),
        ];
        args.extend(extra);
        whipple(&args)
    };
    let svg = dir.join("map.svg");
    assert!(map(&svg, &[]).status.success());
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.starts_with("<!-- Generated by whipple explore: schwinn-varsity over c_f and lambda -->\n<svg")
    );
    for label in ["c_f [in]", "λ [deg]", "lowest stable speed [mph]"] {
        assert!(texts(&text).contains(&label), "{label}");
    }
    // Written again over its own file, identically.
    assert!(map(&svg, &["--format", "svg"]).status.success());
    assert_eq!(std::fs::read_to_string(&svg).unwrap(), text);
    let png = dir.join("map.png");
    assert!(map(&png, &[]).status.success());
    let bytes = std::fs::read(&png).unwrap();
    let info = png::Decoder::new(bytes.as_slice()).read_info().unwrap();
    let (w, h) = (info.info().width, info.info().height);
    // 40 columns of 15 pixels, 30 rows of 20, and the margins.
    assert!(w > 600 && h > 600 && w < 1000 && h < 1000, "{w}x{h}");
    // A format the name's extension contradicts is refused, naming the format.
    let out = map(&png, &["--format", "svg"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.ends_with("map.png: the output is SVG: give a file name ending in .svg\n"),
        "{err}"
    );
    let out = map(&png, &["--format", "jpeg"]);
    assert_eq!(out.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).unwrap();
}
