//! Names of the eigenvalues, followed continuously through speed.
//!
//! Meijaard et al. (2007) name the modes of the benchmark: *weave*, the
//! oscillatory pair; *capsize*, the slow real mode whose root crosses zero
//! at the capsize speed; *castor*, the fast, strongly damped real mode.
//! Names here are decided on a tracking grid of speeds (the requested ones
//! and a uniform grid from zero, or from the lowest requested speed if it is
//! negative, to the highest) and follow the roots between grid points:
//!
//! - the speed axis falls into *segments* of one structure: one complex
//!   pair and two real roots, four real roots, or two complex pairs. Inside
//!   a segment the real roots keep their order (two real roots can only
//!   pass each other by colliding, which ends the segment) and a lone pair
//!   stays the pair;
//! - the highest segment of one pair and two real roots whose lower real
//!   root is negative (at the segment's top speed) is the *anchor*, the
//!   benchmark's structure above the speed where the weave pair forms: the
//!   pair is the weave, the lower real root the castor, the higher the
//!   capsize;
//! - names pass from segment to segment, down and up from the anchor,
//!   across each change of structure, found by bisection to adjacent
//!   floats: where a pair splits into two real roots, the two that meet
//!   there carry the pair's name (the weave's two real roots at low speed)
//!   and the other two keep theirs in order; where two real roots merge
//!   into a pair, the pair keeps their name if they share one and is
//!   `unnamed` if they do not (a castor and a weave root merged are
//!   neither);
//! - past a segment of two complex pairs, a change of structure that
//!   bisection cannot resolve into one pair splitting or forming, and with
//!   no anchor at all, roots are `unnamed`: a name is never guessed.
//!
//! If the requested speeds hold no anchor, the grid is extended upward
//! (doubling its top, at most [`EXTENSIONS`] times) until it does.

use crate::modes::ModeName;
use crate::DynamicsError;
use arrayvec::ArrayVec;
use whipple_model::system::{Complex, SpeedModel};

/// Four eigenvalues and their names, aligned.
pub type Named = ([Complex; 4], [ModeName; 4]);

/// Uniform points of the tracking grid.
const GRID: usize = 256;

/// How often the grid's top is doubled looking for an anchor.
pub const EXTENSIONS: u32 = 12;

/// The number of real roots, the structure of a segment.
fn real_count(z: &[Complex; 4]) -> usize {
    z.iter().filter(|z| is_real(**z)).count()
}

/// Whether an eigenvalue is real: `|Im z| <= 1e-10 |z|` (its imaginary
/// part within rounding of zero). `|z|` lies between `max(|Re z|, |Im z|)`
/// and `sqrt 2` times it, which decides all but a sliver of cases without
/// the square root (this runs for every root at every grid point).
pub fn is_real(z: Complex) -> bool {
    let (re, im) = (z.re.abs(), z.im.abs());
    if im <= 1e-10 * re {
        true
    } else if im > 1.5e-10 * re.max(im) {
        false
    } else {
        im <= 1e-10 * z.norm()
    }
}

/// The indices of the real roots, in increasing order of their real parts
/// (by `total_cmp`, ties in their order in `z`): an insertion sort of at
/// most four.
fn reals_sorted(z: &[Complex; 4]) -> ArrayVec<usize, 4> {
    let mut r: ArrayVec<usize, 4> = ArrayVec::new();
    for i in (0..4).filter(|&i| is_real(z[i])) {
        let at = r
            .iter()
            .rposition(|&j| z[j].re.total_cmp(&z[i].re).is_le())
            .map_or(0, |p| p + 1);
        r.insert(at, i);
    }
    r
}

/// Names of one segment, by the structure's own positions: for one pair,
/// `[pair, lower real, higher real]`; for four real roots, in increasing
/// order.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Labels {
    Pair([ModeName; 3]),
    Real([ModeName; 4]),
}

const ANCHOR: Labels = Labels::Pair([ModeName::Weave, ModeName::Castor, ModeName::Capsize]);

struct Segment {
    start: usize,
    end: usize,
    reals: usize,
    labels: Option<Labels>,
    /// Whether it starts where continuity failed (no name passes there).
    after_break: bool,
}

/// The tracking grid: `speeds` and a uniform grid over their range
/// (from zero up, or from the lowest speed if negative), sorted, distinct.
fn grid(speeds: &[f64], top: f64) -> Vec<f64> {
    let lo = speeds.iter().copied().fold(0.0, f64::min);
    let mut g: Vec<f64> = (0..=GRID)
        .map(|i| lo + (top - lo) * i as f64 / GRID as f64)
        .chain(speeds.iter().copied())
        .collect();
    g.sort_by(f64::total_cmp);
    g.dedup();
    g
}

/// The eigenvalues at each of `speeds` (sorted by real, then imaginary
/// part, as [`SpeedModel::eigenvalue_sweep`] gives them) and their names,
/// aligned. The eigenvalues come from the tracking grid's own sweep.
pub fn named_eigenvalues(model: &SpeedModel, speeds: &[f64]) -> Result<Vec<Named>, DynamicsError> {
    let mut top = speeds.iter().copied().fold(0.0, f64::max);
    if top <= 0.0 {
        top = 1.0;
    }
    let mut last = None;
    for _ in 0..=EXTENSIONS {
        let g = grid(speeds, top);
        let values = model.eigenvalue_sweep(&g)?;
        let (g, values, breaks) = refine(model, g, values)?;
        let segments = segments(model, &g, &values, &breaks)?;
        let anchored = segments.iter().any(|s| s.labels.is_some());
        let labelled = if anchored {
            label_grid(&values, &segments)
        } else {
            vec![[ModeName::Unnamed; 4]; g.len()]
        };
        last = Some((g, values, labelled));
        if anchored {
            break;
        }
        top *= 2.0;
    }
    let (g, values, labelled) = last.expect("at least one grid");
    Ok(speeds
        .iter()
        .map(|v| {
            let i = g
                .binary_search_by(|x| x.total_cmp(v))
                .expect("every speed is on the grid");
            (values[i], labelled[i])
        })
        .collect())
}

/// Whether the roots at `b` continue those at `a` without a change of
/// structure hidden between them: each root's nearest root at `b` is of
/// its kind, and the real roots keep their order.
fn continues(a: &[Complex; 4], b: &[Complex; 4]) -> bool {
    // Squared distances order the roots as distances do, without a square
    // root; the first of equals wins.
    let nearest = |z: Complex| {
        let d = b.map(|w| (w - z).norm_sqr());
        (1..4).fold(0, |best, i| if d[i] < d[best] { i } else { best })
    };
    let (ra, rb) = (reals_sorted(a), reals_sorted(b));
    if ra.len() != rb.len() {
        return true; // a visible change of structure, handled by the segments
    }
    let reals_keep_order = ra.iter().zip(&rb).all(|(&i, &j)| nearest(a[i]) == j);
    let pairs_stay_pairs = (0..4)
        .filter(|k| !ra.contains(k))
        .all(|k| !is_real(b[nearest(a[k])]));
    reals_keep_order && pairs_stay_pairs
}

/// A refined grid: speeds, their roots, and where continuity broke.
type Refined = (Vec<f64>, Vec<[Complex; 4]>, Vec<bool>);

/// The most halvings of one grid step looking for a hidden change.
const REFINEMENTS: u32 = 30;

/// The grid with points inserted wherever two neighbours do not
/// [`continues`] (halving the step until they do), and where halving
/// cannot make them continue, a break (no name passes it).
fn refine(model: &SpeedModel, g: Vec<f64>, values: Vec<[Complex; 4]>) -> Result<Refined, DynamicsError> {
    let mut out = (vec![g[0]], vec![values[0]], vec![false]);
    for k in 1..g.len() {
        // A stack of pending points between the last accepted and g[k]:
        // each halving pushes one, so it never holds more than
        // REFINEMENTS + 1.
        let mut pending: ArrayVec<_, { REFINEMENTS as usize + 1 }> = ArrayVec::new();
        pending.push((g[k], values[k], 0u32));
        while let Some(&(v, z, depth)) = pending.last() {
            let (&u, &zu) = (out.0.last().expect("one"), out.1.last().expect("one"));
            let mid = 0.5 * (u + v);
            let continued = continues(&zu, &z);
            if continued || depth >= REFINEMENTS || mid <= u || mid >= v {
                out.2.push(!continued);
                out.0.push(v);
                out.1.push(z);
                pending.pop();
            } else {
                pending.push((mid, model.eigenvalues(mid)?, depth + 1));
            }
        }
    }
    Ok(out)
}

/// Whether the lower real root of one pair and two real roots can be a
/// castor: negative (a decaying mode; the primitive bicycles' lower root
/// is zero at every speed).
fn castor_below(z: &[Complex; 4]) -> bool {
    let reals = reals_sorted(z);
    reals.len() == 2 && z[reals[0]].re < 0.0
}

/// The grid's segments, labelled from the anchor outward.
fn segments(
    model: &SpeedModel,
    g: &[f64],
    values: &[[Complex; 4]],
    breaks: &[bool],
) -> Result<Vec<Segment>, DynamicsError> {
    let mut segs: Vec<Segment> = Vec::new();
    for (i, z) in values.iter().enumerate() {
        let reals = real_count(z);
        match segs.last_mut() {
            Some(s) if s.reals == reals && !breaks[i] => s.end = i,
            _ => segs.push(Segment {
                start: i,
                end: i,
                reals,
                labels: None,
                after_break: breaks[i],
            }),
        }
    }
    let Some(anchor) = segs
        .iter()
        .rposition(|s| s.reals == 2 && castor_below(&values[s.end]))
    else {
        return Ok(segs);
    };
    segs[anchor].labels = Some(ANCHOR);
    for k in (0..anchor).rev() {
        segs[k].labels = pass_on(model, g, values, &segs[k + 1], &segs[k])?;
    }
    for k in anchor + 1..segs.len() {
        segs[k].labels = pass_on(model, g, values, &segs[k - 1], &segs[k])?;
    }
    Ok(segs)
}

/// The names of segment `to` from those of its neighbour `from`, across
/// the change of structure between them; `None` (unnamed) where `from` has
/// none or the change is not one pair splitting into two real roots (or
/// two real roots merging into a pair).
fn pass_on(
    model: &SpeedModel,
    g: &[f64],
    values: &[[Complex; 4]],
    from: &Segment,
    to: &Segment,
) -> Result<Option<Labels>, DynamicsError> {
    // The boundary: the last point of one and the first of the other.
    let (a, b) = if from.start < to.start {
        (from.end, to.start)
    } else {
        (from.start, to.end)
    };
    if from.after_break && from.start > to.start || to.after_break && to.start > from.start {
        return Ok(None);
    }
    Ok(match (from.labels, from.reals, to.reals) {
        // A pair splits: the two real roots that meet are the pair's mode.
        (Some(Labels::Pair(l)), 2, 4) => split(model, (g[a], g[b]), &values[b])?.map(|m| {
            let mut out = [ModeName::Unnamed; 4];
            let others: Vec<usize> = (0..4).filter(|i| !m.contains(i)).collect();
            out[m[0]] = l[0];
            out[m[1]] = l[0];
            out[others[0]] = l[1];
            out[others[1]] = l[2];
            Labels::Real(out)
        }),
        // Two real roots merge: the pair is their mode if they share one.
        (Some(Labels::Real(l)), 4, 2) => split(model, (g[b], g[a]), &values[a])?.map(|m| {
            let others: Vec<usize> = (0..4).filter(|i| !m.contains(i)).collect();
            let pair = if l[m[0]] == l[m[1]] {
                l[m[0]]
            } else {
                ModeName::Unnamed
            };
            Labels::Pair([pair, l[others[0]], l[others[1]]])
        }),
        _ => None,
    })
}

/// How much closer than any other adjacent pair the two meeting real roots
/// must be for [`split`] to name them.
const CLEAR: f64 = 100.0;

/// How much closer than any other adjacent pair two real roots must be for
/// [`split`] to stop bisecting early: ten times [`CLEAR`].
const CLEAR_EARLY: f64 = 1000.0;

/// Where a pair splits into two real roots between speeds `(pair side,
/// real side)`: bisects towards the split and returns the positions, in
/// the increasing order of the real roots at the real side, of the two that
/// meet (the closest adjacent pair there, if it is clearly the closest);
/// `None` if the change is not one pair splitting.
///
/// The speed of the split is not reported, only which roots meet, so the
/// bisection stops as soon as one adjacent pair is [`CLEAR_EARLY`] times
/// closer than the others: the meeting pair's gap only shrinks towards the
/// split (like the square root of the distance in speed) while the others
/// stay apart, so bisecting on cannot change the pair. That spares the
/// last few dozen steps, where the roots cluster and each costs a Schur
/// decomposition. Otherwise it bisects to adjacent floats.
fn split(
    model: &SpeedModel,
    (mut p, mut r): (f64, f64),
    at_r: &[Complex; 4],
) -> Result<Option<[usize; 2]>, DynamicsError> {
    let mut z = *at_r;
    for _ in 0..80 {
        if closest_gap(&z).is_some_and(|(_, gap, next)| next > CLEAR_EARLY * gap) {
            break;
        }
        let mid = 0.5 * (p + r);
        if mid == p || mid == r {
            break;
        }
        let zm = model.eigenvalues(mid)?;
        match real_count(&zm) {
            4 => (r, z) = (mid, zm),
            2 => p = mid,
            _ => return Ok(None),
        }
    }
    Ok(closest_gap(&z).and_then(|(k, gap, next)| (next > CLEAR * gap).then_some([k, k + 1])))
}

/// For four real roots, the rank `k` of the closest adjacent pair (ranks
/// `k` and `k + 1` in increasing order), its gap and the next smallest
/// gap; `None` unless all four roots are real.
fn closest_gap(z: &[Complex; 4]) -> Option<(usize, f64, f64)> {
    let order = reals_sorted(z);
    if order.len() != 4 {
        return None;
    }
    let gaps: [f64; 3] = std::array::from_fn(|k| z[order[k + 1]].re - z[order[k]].re);
    let k = (1..3).fold(0, |best, j| if gaps[j] < gaps[best] { j } else { best });
    let next = (0..3).filter(|&j| j != k).map(|j| gaps[j]).fold(f64::INFINITY, f64::min);
    Some((k, gaps[k], next))
}

/// Every grid point's names, aligned with its eigenvalues.
fn label_grid(values: &[[Complex; 4]], segs: &[Segment]) -> Vec<[ModeName; 4]> {
    let mut out = vec![[ModeName::Unnamed; 4]; values.len()];
    for s in segs {
        let Some(labels) = s.labels else {
            continue;
        };
        for i in s.start..=s.end {
            let z = &values[i];
            let reals = reals_sorted(z);
            match labels {
                Labels::Pair(l) => {
                    for k in (0..4).filter(|k| !reals.contains(k)) {
                        out[i][k] = l[0];
                    }
                    out[i][reals[0]] = l[1];
                    out[i][reals[1]] = l[2];
                }
                Labels::Real(l) => {
                    for (rank, &k) in reals.iter().enumerate() {
                        out[i][k] = l[rank];
                    }
                }
            }
        }
    }
    out
}
