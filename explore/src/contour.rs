//! Contour lines of values on a grid by marching squares: for each level,
//! the polylines along which the bilinear interpolation of the four corner
//! values of every grid square equals the level, the segments of
//! neighbouring squares joined into lines.

use rustc_hash::FxHashMap;

/// Values on a grid: `values[j * nx + i]` at column `i`, row `j`; NaN where
/// there is none (no line enters a square with a corner without a value).
#[derive(Clone, Copy, Debug)]
pub struct Field<'a> {
    /// Columns.
    pub nx: usize,
    /// Rows.
    pub ny: usize,
    /// The values, row by row.
    pub values: &'a [f64],
}

/// A line through the grid: points in fractional grid indices `(i, j)`.
pub type Polyline = Vec<(f64, f64)>;

/// An edge of the grid: horizontal from `(i, j)` to `(i + 1, j)` is
/// `2 (j nx + i)`, vertical from `(i, j)` to `(i, j + 1)` is one more.
type Edge = usize;

/// The contour lines at each of `levels`, in that order. A square whose
/// corners differ by more than `max_span` gets none: where the values jump
/// (a stable interval appearing, a crossing changing kind) lines of every
/// level in between would pile up on the jump, showing a cliff, not a slope.
pub fn contours(field: Field, levels: &[f64], max_span: f64) -> Vec<Vec<Polyline>> {
    let mut sorted: Vec<(f64, usize)> = levels.iter().copied().zip(0..).collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut segments: Vec<Vec<(Edge, Edge)>> = vec![Vec::new(); levels.len()];
    let Field { nx, ny, values } = field;
    assert_eq!(values.len(), nx * ny, "one value per grid point");
    for j in 0..ny.saturating_sub(1) {
        for i in 0..nx - 1 {
            let at = |di: usize, dj: usize| values[(j + dj) * nx + i + di];
            let corners = [at(0, 0), at(1, 0), at(1, 1), at(0, 1)];
            let lo = corners.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = corners.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            // (f64::min and max pass NaN over.)
            if corners.iter().any(|c| c.is_nan()) || hi - lo > max_span {
                continue;
            }
            let first = sorted.partition_point(|l| l.0 < lo);
            for &(level, k) in sorted[first..].iter().take_while(|l| l.0 <= hi) {
                square(&mut segments[k], (i, j), nx, corners, level);
            }
        }
    }
    segments
        .iter()
        .zip(levels)
        .map(|(s, &level)| join(s, field, level))
        .collect()
}

/// The segments of the square at `(i, j)` with `corners` (counter-clockwise
/// from `(i, j)`) at `level`, as pairs of the edges they join.
fn square(out: &mut Vec<(Edge, Edge)>, (i, j): (usize, usize), nx: usize, corners: [f64; 4], level: f64) {
    let bottom = 2 * (j * nx + i);
    let top = 2 * ((j + 1) * nx + i);
    let (left, right) = (bottom + 1, bottom + 3);
    let above = corners.map(|c| c > level);
    let case = above
        .iter()
        .enumerate()
        .fold(0, |k, (n, a)| k | (usize::from(*a) << n));
    let centre_above = corners.iter().sum::<f64>() / 4.0 > level;
    // Corners 0..3 are (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1);
    // bit n of the case is whether corner n is above the level.
    let pairs: &[(Edge, Edge)] = match case {
        0 | 15 => &[],
        1 | 14 => &[(left, bottom)],
        2 | 13 => &[(bottom, right)],
        3 | 12 => &[(left, right)],
        4 | 11 => &[(right, top)],
        6 | 9 => &[(bottom, top)],
        7 | 8 => &[(left, top)],
        // Saddles: the centre's value says which corners are connected.
        5 if centre_above => &[(left, top), (bottom, right)],
        5 => &[(left, bottom), (right, top)],
        10 if centre_above => &[(left, bottom), (right, top)],
        _ => &[(left, top), (bottom, right)],
    };
    out.extend_from_slice(pairs);
}

/// Where on `edge` the values reach `level`, in grid indices.
fn point(edge: Edge, field: Field, level: f64) -> (f64, f64) {
    let (cell, vertical) = (edge / 2, edge % 2 == 1);
    let (i, j) = (cell % field.nx, cell / field.nx);
    let other = if vertical { cell + field.nx } else { cell + 1 };
    let (a, b) = (field.values[cell], field.values[other]);
    let t = if a == b {
        0.5
    } else {
        ((level - a) / (b - a)).clamp(0.0, 1.0)
    };
    if vertical {
        (i as f64, j as f64 + t)
    } else {
        (i as f64 + t, j as f64)
    }
}

/// The segments joined where they share an edge, into polylines (closed
/// ones end where they start).
fn join(segments: &[(Edge, Edge)], field: Field, level: f64) -> Vec<Polyline> {
    // Every edge is shared by at most two squares, and each square puts
    // at most one segment on an edge: at most two segments per edge.
    let mut at: FxHashMap<Edge, [usize; 2]> = FxHashMap::default();
    for (k, &(a, b)) in segments.iter().enumerate() {
        for e in [a, b] {
            at.entry(e).and_modify(|s| s[1] = k).or_insert([k, usize::MAX]);
        }
    }
    let mut used = vec![false; segments.len()];
    let mut lines = Vec::new();
    for start in 0..segments.len() {
        if used[start] {
            continue;
        }
        used[start] = true;
        let (a, b) = segments[start];
        let mut forward = walk(b, segments, &at, &mut used);
        let backward = walk(a, segments, &at, &mut used);
        let mut edges: Vec<Edge> = backward.into_iter().rev().collect();
        edges.push(a);
        edges.push(b);
        edges.append(&mut forward);
        lines.push(edges.into_iter().map(|e| point(e, field, level)).collect());
    }
    lines
}

/// The edges reached from `edge` through unused segments, in order.
fn walk(
    mut edge: Edge,
    segments: &[(Edge, Edge)],
    at: &FxHashMap<Edge, [usize; 2]>,
    used: &mut [bool],
) -> Vec<Edge> {
    let mut edges = Vec::new();
    while let Some(&k) = at[&edge].iter().find(|&&k| k != usize::MAX && !used[k]) {
        used[k] = true;
        let (a, b) = segments[k];
        edge = if a == edge { b } else { a };
        edges.push(edge);
    }
    edges
}

#[cfg(test)]
mod tests {
    use super::{contours, Field};

    /// The distance of `(x, y)` from the grid point `(cx, cy)`.
    fn cone(nx: usize, ny: usize, (cx, cy): (f64, f64)) -> Vec<f64> {
        (0..nx * ny)
            .map(|k| ((k % nx) as f64 - cx).hypot((k / nx) as f64 - cy))
            .collect()
    }

    #[test]
    fn a_cone_gives_closed_circles_through_its_level() {
        let values = cone(41, 41, (20.0, 20.0));
        let field = Field {
            nx: 41,
            ny: 41,
            values: &values,
        };
        let lines = contours(field, &[5.5, 10.5], f64::INFINITY);
        for (level, lines) in [5.5, 10.5].iter().zip(&lines) {
            assert_eq!(lines.len(), 1, "one circle at {level}");
            let circle = &lines[0];
            assert_eq!(circle.first(), circle.last(), "closed");
            for &(x, y) in circle {
                // Linear interpolation along an edge of the distance: within a
                // sixteenth of a cell of the true circle at these radii.
                let r = (x - 20.0).hypot(y - 20.0);
                assert!((r - level).abs() < 0.07, "{r} at {level}");
            }
            assert!(circle.len() > 20);
        }
    }

    #[test]
    fn a_plane_gives_one_straight_open_line() {
        let (nx, ny) = (7, 5);
        let values: Vec<f64> = (0..nx * ny).map(|k| (k % nx) as f64).collect();
        let field = Field {
            nx,
            ny,
            values: &values,
        };
        let lines = contours(field, &[2.25], 10.0);
        assert_eq!(lines[0].len(), 1);
        let line = &lines[0][0];
        assert_eq!(line.len(), ny);
        assert!(line.iter().all(|&(x, _)| (x - 2.25).abs() < 1e-12));
        let mut ys: Vec<f64> = line.iter().map(|p| p.1).collect();
        ys.sort_by(f64::total_cmp);
        assert_eq!(ys, [0.0, 1.0, 2.0, 3.0, 4.0]);
    }

    #[test]
    fn no_line_enters_a_square_without_values_or_across_a_jump() {
        let (nx, ny) = (6, 6);
        let mut values: Vec<f64> = (0..nx * ny).map(|k| (k % nx) as f64).collect();
        let plain = contours(
            Field {
                nx,
                ny,
                values: &values,
            },
            &[2.5],
            10.0,
        );
        assert_eq!(plain[0][0].len(), ny);
        values[2 * nx + 3] = f64::NAN;
        let holed = contours(
            Field {
                nx,
                ny,
                values: &values,
            },
            &[2.5],
            10.0,
        );
        // The two squares touching (3, 2) from the left, rows 1 and 2, lose
        // their segments: the line is cut in two.
        assert_eq!(holed[0].len(), 2);
        let steps: Vec<f64> = (0..nx * ny)
            .map(|k| if k % nx < 3 { 0.0 } else { 10.0 })
            .collect();
        let jumps = contours(
            Field {
                nx,
                ny,
                values: &steps,
            },
            &[2.5, 5.0],
            4.0,
        );
        assert!(jumps.iter().all(Vec::is_empty));
    }
}
