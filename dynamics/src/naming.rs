//! Names of the eigenvalues, followed continuously through speed.
//!
//! Meijaard et al. (2007) name the modes of the benchmark: *weave*, the
//! oscillatory pair; *capsize*, the slow real mode whose root crosses zero
//! at the capsize speed; *castor*, the fast, strongly damped real mode.
//! Names here are decided on a tracking grid of speeds (the requested ones
//! and a uniform grid from zero, or from the lowest requested speed if it is
//! negative, to the highest, where the requested ones are sparser than it)
//! and follow the roots between grid points:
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
//!   across each change of structure, bracketed by bisection until the two
//!   real roots that meet there are clearly the closest (or to adjacent
//!   floats): where a pair splits into two real roots, the two that meet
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

/// The indices of a point's real roots in increasing order; how many there
/// are is the structure of its segment.
type Reals = ArrayVec<usize, 4>;

/// The indices of the real roots, in increasing order of their real parts
/// (by `total_cmp`, ties in their order in `z`): an insertion sort of at
/// most four.
fn reals_sorted(z: &[Complex; 4]) -> Reals {
    let mut r = Reals::new();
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
/// (from zero up, or from the lowest speed if negative), sorted by
/// `total_cmp`, distinct; and where in it each of `speeds` is.
///
/// A uniform point between two requested speeds no further apart than the
/// uniform step is left out: their roots are computed anyway, and without
/// it no step of the grid is longer than the uniform one still (the step
/// from a kept point to the next is at most that long, and a gap left by
/// a dropped point is the requested speeds' own). Dense requested speeds
/// are then the grid, and their sweep is the grid's.
fn grid(speeds: &[f64], top: f64) -> (Vec<f64>, Vec<usize>) {
    let lo = speeds.iter().copied().fold(0.0, f64::min);
    let step = (top - lo) / GRID as f64;
    let mut uniform = (0..=GRID)
        .map(|i| lo + (top - lo) * i as f64 / GRID as f64)
        .peekable();
    let mut order: Vec<usize> = (0..speeds.len()).collect();
    order.sort_by(|&a, &b| speeds[a].total_cmp(&speeds[b]));
    let mut order = order.into_iter().peekable();
    let (mut g, mut at) = (Vec::with_capacity(GRID + 1 + speeds.len()), vec![0; speeds.len()]);
    // Merge the two sorted sequences, dropping repeats; `below` is the last
    // requested speed merged.
    let mut below: Option<f64> = None;
    loop {
        let (v, requested) = match (uniform.peek(), order.peek()) {
            (Some(&u), Some(&k)) if u.total_cmp(&speeds[k]).is_lt() => {
                uniform.next();
                if below.is_some_and(|b| speeds[k] - b <= step) {
                    continue;
                }
                (u, None)
            }
            (_, Some(&k)) => (speeds[order.next().expect("peeked")], Some(k)),
            (Some(_), None) => (uniform.next().expect("peeked"), None),
            (None, None) => break,
        };
        if g.last() != Some(&v) {
            g.push(v);
        }
        if let Some(k) = requested {
            at[k] = g.len() - 1;
            below = Some(v);
        }
    }
    (g, at)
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
        let (g, at) = grid(speeds, top);
        let values = model.eigenvalue_sweep(&g)?;
        let track = refine(model, &g, &values)?;
        let segments = segments(model, &track)?;
        let anchored = segments.iter().any(|s| s.labels.is_some());
        let labelled = if anchored {
            label_grid(&track, &segments)
        } else {
            vec![[ModeName::Unnamed; 4]; track.speeds.len()]
        };
        let at: Vec<usize> = at.iter().map(|&i| track.kept[i]).collect();
        last = Some((track.values, labelled, at));
        if anchored {
            break;
        }
        top *= 2.0;
    }
    let (values, labelled, at) = last.expect("at least one grid");
    Ok(at.iter().map(|&i| (values[i], labelled[i])).collect())
}

/// Whether the roots at `b` continue those at `a` without a change of
/// structure hidden between them: each root's nearest root at `b` is of
/// its kind, and the real roots keep their order.
fn continues((a, ra): (&[Complex; 4], &Reals), (b, rb): (&[Complex; 4], &Reals)) -> bool {
    // Squared distances order the roots as distances do, without a square
    // root; the first of equals wins.
    let nearest = |z: Complex| {
        let d = b.map(|w| (w - z).norm_sqr());
        (1..4).fold(0, |best, i| if d[i] < d[best] { i } else { best })
    };
    if ra.len() != rb.len() {
        return true; // a visible change of structure, handled by the segments
    }
    let reals_keep_order = ra.iter().zip(rb).all(|(&i, &j)| nearest(a[i]) == j);
    let pairs_stay_pairs = (0..4)
        .filter(|k| !ra.contains(k))
        .all(|k| !is_real(b[nearest(a[k])]));
    reals_keep_order && pairs_stay_pairs
}

/// The refined tracking grid.
struct Track {
    /// The speeds, increasing.
    speeds: Vec<f64>,
    /// Their roots.
    values: Vec<[Complex; 4]>,
    /// The roots' real ones, [`reals_sorted`].
    reals: Vec<Reals>,
    /// Whether continuity broke just below each speed.
    breaks: Vec<bool>,
    /// Where each speed of the unrefined grid is.
    kept: Vec<usize>,
}

/// The most halvings of one grid step looking for a hidden change.
const REFINEMENTS: u32 = 30;

impl Track {
    /// An empty track with room for `n` points.
    fn with_capacity(n: usize) -> Track {
        Track {
            speeds: Vec::with_capacity(n),
            values: Vec::with_capacity(n),
            reals: Vec::with_capacity(n),
            breaks: Vec::with_capacity(n),
            kept: Vec::with_capacity(n),
        }
    }

    /// Appends a point, `broke` if continuity broke just below it.
    fn push(&mut self, v: f64, z: [Complex; 4], reals: Reals, broke: bool) {
        self.speeds.push(v);
        self.values.push(z);
        self.reals.push(reals);
        self.breaks.push(broke);
    }
}

/// The grid with points inserted wherever two neighbours do not
/// [`continues`] (halving the step until they do), and where halving
/// cannot make them continue, a break (no name passes it).
fn refine(model: &SpeedModel, g: &[f64], values: &[[Complex; 4]]) -> Result<Track, DynamicsError> {
    let mut t = Track::with_capacity(g.len());
    t.push(g[0], values[0], reals_sorted(&values[0]), false);
    t.kept.push(0);
    for k in 1..g.len() {
        // A stack of pending points between the last accepted and g[k]:
        // each halving pushes one, so it never holds more than
        // REFINEMENTS + 1.
        let mut pending: ArrayVec<_, { REFINEMENTS as usize + 1 }> = ArrayVec::new();
        pending.push((g[k], values[k], reals_sorted(&values[k]), 0u32));
        while let Some((v, z, rz, depth)) = pending.last().cloned() {
            let last = t.speeds.len() - 1;
            let u = t.speeds[last];
            let mid = 0.5 * (u + v);
            let continued = continues((&t.values[last], &t.reals[last]), (&z, &rz));
            if continued || depth >= REFINEMENTS || mid <= u || mid >= v {
                t.push(v, z, rz, !continued);
                pending.pop();
            } else {
                let zm = model.eigenvalues(mid)?;
                pending.push((mid, zm, reals_sorted(&zm), depth + 1));
            }
        }
        t.kept.push(t.speeds.len() - 1);
    }
    Ok(t)
}

/// Whether the lower real root of one pair and two real roots can be a
/// castor: negative (a decaying mode; the primitive bicycles' lower root
/// is zero at every speed).
fn castor_below(z: &[Complex; 4], reals: &Reals) -> bool {
    reals.len() == 2 && z[reals[0]].re < 0.0
}

/// The grid's segments, labelled from the anchor outward.
fn segments(model: &SpeedModel, t: &Track) -> Result<Vec<Segment>, DynamicsError> {
    let mut segs: Vec<Segment> = Vec::new();
    for (i, (r, &broke)) in t.reals.iter().zip(&t.breaks).enumerate() {
        match segs.last_mut() {
            Some(s) if s.reals == r.len() && !broke => s.end = i,
            _ => segs.push(Segment {
                start: i,
                end: i,
                reals: r.len(),
                labels: None,
                after_break: broke,
            }),
        }
    }
    let Some(anchor) = segs
        .iter()
        .rposition(|s| s.reals == 2 && castor_below(&t.values[s.end], &t.reals[s.end]))
    else {
        return Ok(segs);
    };
    segs[anchor].labels = Some(ANCHOR);
    for k in (0..anchor).rev() {
        segs[k].labels = pass_on(model, t, &segs[k + 1], &segs[k])?;
    }
    for k in anchor + 1..segs.len() {
        segs[k].labels = pass_on(model, t, &segs[k - 1], &segs[k])?;
    }
    Ok(segs)
}

/// The names of segment `to` from those of its neighbour `from`, across
/// the change of structure between them; `None` (unnamed) where `from` has
/// none or the change is not one pair splitting into two real roots (or
/// two real roots merging into a pair).
fn pass_on(
    model: &SpeedModel,
    t: &Track,
    from: &Segment,
    to: &Segment,
) -> Result<Option<Labels>, DynamicsError> {
    let (g, values) = (&t.speeds, &t.values);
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
        (Some(Labels::Pair(l)), 2, 4) => split(model, (g[a], g[b]), &values[b], CLEAR_EARLY)?.map(|m| {
            let mut out = [ModeName::Unnamed; 4];
            let others: Vec<usize> = (0..4).filter(|i| !m.contains(i)).collect();
            out[m[0]] = l[0];
            out[m[1]] = l[0];
            out[others[0]] = l[1];
            out[others[1]] = l[2];
            Labels::Real(out)
        }),
        // Two real roots merge: the pair is their mode if they share one.
        (Some(Labels::Real(l)), 4, 2) => split(model, (g[b], g[a]), &values[a], CLEAR_EARLY)?.map(|m| {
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
///
/// `early` is [`CLEAR_EARLY`]; the tests also bisect all the way (`early`
/// infinite) to check that stopping early changes nothing.
fn split(
    model: &SpeedModel,
    (mut p, mut r): (f64, f64),
    at_r: &[Complex; 4],
    early: f64,
) -> Result<Option<[usize; 2]>, DynamicsError> {
    let mut z = *at_r;
    for _ in 0..80 {
        if closest_gap(&z).is_some_and(|(_, gap, next)| next > early * gap) {
            break;
        }
        let mid = 0.5 * (p + r);
        if mid == p || mid == r {
            break;
        }
        let zm = model.eigenvalues(mid)?;
        match reals_sorted(&zm).len() {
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
    let next = (0..3)
        .filter(|&j| j != k)
        .map(|j| gaps[j])
        .fold(f64::INFINITY, f64::min);
    Some((k, gaps[k], next))
}

/// Every grid point's names, aligned with its eigenvalues.
fn label_grid(t: &Track, segs: &[Segment]) -> Vec<[ModeName; 4]> {
    let mut out = vec![[ModeName::Unnamed; 4]; t.values.len()];
    for s in segs {
        let Some(labels) = s.labels else {
            continue;
        };
        let points = out[s.start..=s.end].iter_mut().zip(&t.reals[s.start..=s.end]);
        for (names, reals) in points {
            match labels {
                Labels::Pair(l) => {
                    for k in (0..4).filter(|k| !reals.contains(k)) {
                        names[k] = l[0];
                    }
                    names[reals[0]] = l[1];
                    names[reals[1]] = l[2];
                }
                Labels::Real(l) => {
                    for (rank, &k) in reals.iter().enumerate() {
                        names[k] = l[rank];
                    }
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::{grid, named_eigenvalues, refine, split, CLEAR_EARLY, GRID};
    use whipple_model::presets::{preset, NAMES};

    /// The grid holds each requested speed where `at` says, increases, spans
    /// zero (or the lowest speed) to the top, and has no step longer than
    /// the uniform one, however sparse, dense, uneven or repeated the
    /// requested speeds; dense ones are the whole grid.
    #[test]
    fn no_grid_step_is_longer_than_the_uniform_one() {
        let dense: Vec<f64> = (0..1000).map(|i| i as f64 * 0.01).collect();
        let uneven: Vec<f64> = (0..60).map(|i| (i * i) as f64 * 0.003).collect();
        let cases = [
            vec![5.0],
            vec![10.0, 0.0, 10.0],
            dense.clone(),
            uneven,
            vec![-3.0, 2.0, 2.0, 1.0, -0.5],
        ];
        for speeds in cases {
            let top = speeds.iter().copied().fold(f64::MIN, f64::max);
            let lo = speeds.iter().copied().fold(0.0, f64::min);
            let (g, at) = grid(&speeds, top);
            assert_eq!((g[0], g[g.len() - 1]), (lo, top), "{speeds:?}");
            let step = (top - lo) / GRID as f64;
            assert!(
                g.windows(2)
                    .all(|w| w[0] < w[1] && w[1] - w[0] <= step * (1.0 + 1e-12)),
                "{speeds:?}"
            );
            assert!(speeds.iter().zip(&at).all(|(v, &i)| g[i] == *v), "{speeds:?}");
        }
        assert_eq!(grid(&dense, 9.99).0.len(), dense.len());
    }

    /// A speed asked for as both -0 and 0 is one point of the grid (-0
    /// sorts first and 0 repeats it), with one answer.
    #[test]
    fn minus_zero_and_zero_are_one_speed() {
        let design = preset("benchmark").unwrap().set.convert().unwrap().design;
        let named = named_eigenvalues(&design.speed_model().unwrap(), &[0.0, -0.0, 1.0]).unwrap();
        assert_eq!(named.len(), 3);
        assert_eq!(named[0], named[1]);
    }

    /// Every split of a pair into two real roots on every preset, over
    /// speed ranges that put it in different grid steps: the bisection
    /// stopped early names the same two roots as the one carried to
    /// adjacent floats.
    #[test]
    fn stopping_the_split_bisection_early_names_the_same_roots() {
        let mut checked = 0;
        for name in NAMES {
            let design = preset(name).unwrap().set.convert().unwrap().design;
            let model = design.speed_model().unwrap();
            for top in [1.0, 3.0, 7.0, 10.0, 40.0, 400.0] {
                let (g, _) = grid(&[top], top);
                let t = refine(&model, &g, &model.eigenvalue_sweep(&g).unwrap()).unwrap();
                for i in 1..t.speeds.len() {
                    let (pair, real) = match (t.reals[i - 1].len(), t.reals[i].len()) {
                        (2, 4) => (i - 1, i),
                        (4, 2) => (i, i - 1),
                        _ => continue,
                    };
                    let sides = (t.speeds[pair], t.speeds[real]);
                    let early = split(&model, sides, &t.values[real], CLEAR_EARLY).unwrap();
                    let full = split(&model, sides, &t.values[real], f64::INFINITY).unwrap();
                    assert_eq!(early, full, "{name} between {sides:?}");
                    checked += usize::from(full.is_some());
                }
            }
        }
        assert!(checked >= 20, "{checked} splits checked");
    }
}
