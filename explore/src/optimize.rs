//! The best design within bounds: a deterministic, bounded search. A grid
//! over the bounds (about [`GRID_BUDGET`] designs) finds the stable region
//! wherever the grid resolves it. From its [`BEAM`] best points a zoom
//! refines: each level looks at a small grid of moves around every point
//! kept (all combinations of moves along the parameters, so that it follows
//! a ridge no single parameter can, such as the edge where a band is just
//! the minimum width), pools them with the points kept, and keeps the best
//! [`BEAM`]; the move's unit halves when the best does not improve, until
//! it is below a tolerance. Every design is analysed exactly, and once.
//! The settling objectives measure each design within a [`Scope`] of
//! speeds ([`crate::settling`]), its stability there decided exactly.
//! Implausible designs (a mass centre below the ground, a part with
//! inertia but no mass: [`whipple_model::plausibility`]) do not count
//! unless [`Admit::Any`] admits them: a search is drawn to the edge of the
//! bounds, where nonsense often scores best.

use crate::evaluate::{analyse_model, Analysed, Blank, Summary};
use crate::settling::{settling, Scope};
use crate::sweep::Bounds;
use rayon::prelude::*;
use rustc_hash::FxHashMap;
use whipple_model::hurwitz::Hurwitz;
use whipple_model::plausibility::{Issue, Issues};
use whipple_model::system::SpeedModel;
use whipple_model::values::{FormValues, Template};

/// About how many designs the first stage's grid has.
pub const GRID_BUDGET: usize = 100_000;
/// Most parameters one search varies (the grid has at least three values
/// along each, and each level of the zoom looks along every pair).
pub const MAX_PARAMETERS: usize = 10;
/// How many points the zoom keeps.
pub const BEAM: usize = 16;
/// Most values along one parameter of the grid.
const MAX_GRID_STEPS: usize = 201;
/// The zoom stops when every step is below this fraction of its range.
const TOLERANCE: f64 = 1e-9;
/// Above this fraction of its range a step is coarse: the zoom then looks
/// at five values either side of a point (where their combinations are
/// affordable), not three.
const COARSE: f64 = 1e-2;
/// Most combinations of moves one point of a level may have.
const MAX_NEIGHBOURS: usize = 624;
/// Most levels of the zoom.
const MAX_LEVELS: usize = 200;

/// What to optimise.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Objective {
    /// The lowest stable speed, as low as possible.
    MinStableSpeed,
    /// The width of the stable speeds (up to the width limit), as large as possible.
    MaxStableWidth,
    /// The time to half amplitude within the scope (the longest over a
    /// range), as short as possible; only designs stable throughout count.
    SettlingTime,
    /// The largest real part of the eigenvalues within the scope (the
    /// largest over a range), as low as possible; every design counts.
    MaxRealPart,
}

impl Objective {
    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Objective::MinStableSpeed => "min-stable-speed",
            Objective::MaxStableWidth => "max-stable-width",
            Objective::SettlingTime => "settling-time",
            Objective::MaxRealPart => "max-real-part",
        }
    }

    /// Whether it is measured within a [`Scope`] of speeds.
    pub fn needs_scope(self) -> bool {
        matches!(self, Objective::SettlingTime | Objective::MaxRealPart)
    }

    /// Lower is better; infinite for a design that is never stable as the
    /// objective needs (for the lowest stable speed: not for
    /// `speeds.min_width` at a stretch; for the width: at no speed below
    /// the width's limit; for the settling time: not at every speed of the
    /// scope), or whose eigenvalues fail.
    fn score(self, model: &SpeedModel, h: &Hurwitz, speeds: Speeds) -> f64 {
        let scope = speeds.scope.unwrap_or(Scope::At(0.0));
        match self {
            Objective::SettlingTime if !scope.is_stable(h) => f64::INFINITY,
            Objective::SettlingTime => settling(model, h, scope)
                .ok()
                .and_then(|s| s.time_to_half())
                .unwrap_or(f64::INFINITY),
            Objective::MaxRealPart => settling(model, h, scope).map_or(f64::INFINITY, |s| s.max_real_part),
            Objective::MinStableSpeed => h
                .intervals
                .iter()
                .find(|iv| iv.high.is_none_or(|high| high - iv.low >= speeds.min_width))
                .map_or(f64::INFINITY, |iv| iv.low),
            Objective::MaxStableWidth => match Summary::of(h, speeds.width_limit) {
                s if s.width > 0.0 => -s.width,
                _ => f64::INFINITY,
            },
        }
    }
}

/// The speeds (base units) the objectives count with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Speeds {
    /// Stable widths are counted up to this speed.
    pub width_limit: f64,
    /// The lowest stable speed is that of the first stable interval at
    /// least this wide: a band that has shrunk to nothing stabilizes nothing.
    pub min_width: f64,
    /// The speeds the settling objectives look at (required by them).
    pub scope: Option<Scope>,
}

/// Which designs count.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Admit {
    /// Only plausible designs.
    Plausible,
    /// Every design, implausible ones too.
    Any,
}

impl Admit {
    /// [`Admit::Any`] when implausible designs are allowed, else [`Admit::Plausible`].
    pub fn allowing_implausible(allow: bool) -> Admit {
        match allow {
            true => Admit::Any,
            false => Admit::Plausible,
        }
    }
}

/// The best design found.
#[derive(Clone, Debug, PartialEq)]
pub struct Optimum {
    /// Its values (the base's, with the varied ones set).
    pub values: FormValues,
    /// Its analysis.
    pub summary: Summary,
    /// What is implausible about it (empty unless [`Admit::Any`]).
    pub issues: Issues,
    /// How many designs the search analysed.
    pub evaluated: usize,
}

/// The search over `bounds` (distinct parameters) from `template`'s base
/// values among the designs `admit` lets count; when none the search
/// analysed counts, what it saw.
pub fn optimize(
    template: &Template,
    bounds: &[Bounds],
    objective: Objective,
    speeds: Speeds,
    admit: Admit,
) -> Result<Optimum, NotFound> {
    let search = Search {
        template,
        bounds,
        objective,
        speeds,
        admit,
    };
    assert!(
        bounds.len() <= MAX_PARAMETERS,
        "at most {MAX_PARAMETERS} parameters: the caller checks"
    );
    assert!(
        !objective.needs_scope() || speeds.scope.is_some(),
        "a settling objective needs a scope: the caller checks"
    );
    let d = bounds.len().max(1) as f64;
    let n = ((GRID_BUDGET as f64).powf(1.0 / d).floor() as usize).clamp(3, MAX_GRID_STEPS);
    let total = n.pow(bounds.len() as u32);
    let assessed: Vec<(f64, Assessment)> = (0..total)
        .into_par_iter()
        .map(|k| search.assess(&search.grid_point(k, n)))
        .collect();
    let mut ranked: Vec<(f64, usize)> = assessed
        .iter()
        .enumerate()
        .filter(|(_, a)| a.0.is_finite())
        .map(|(k, a)| (a.0, k))
        .collect();
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let beam: Vec<Point> = ranked
        .iter()
        .take(BEAM)
        .map(|&(score, k)| (score, search.grid_point(k, n)))
        .collect();
    let steps: Vec<f64> = bounds.iter().map(|b| (b.high - b.low) / (n - 1) as f64).collect();
    let (best, zoomed) = search.zoom(beam, steps);
    let evaluated = total + zoomed;
    let Some((_, point)) = best else {
        let blank = assessed
            .iter()
            .filter(|a| matches!(a.1, Assessment::Blank(_)))
            .count();
        return Err(NotFound {
            evaluated,
            blank,
            first_blank: assessed.iter().find_map(|a| match a.1 {
                Assessment::Blank(b) => Some(b),
                _ => None,
            }),
            stable: assessed.iter().filter(|a| a.1 == Assessment::Stable).count(),
            implausible: assessed
                .iter()
                .filter(|a| matches!(a.1, Assessment::Implausible(_)))
                .count(),
            first_implausible: assessed.iter().find_map(|a| match a.1 {
                Assessment::Implausible(i) => Some(Box::new(i)),
                _ => None,
            }),
        });
    };
    let values = search.values(&point);
    let analysed = analyse_model(template, &values).expect("the best design was analysed, so valid");
    let summary = Summary::with_scope(&analysed, speeds.width_limit, speeds.scope)
        .expect("the best design was analysed, so valid");
    Ok(Optimum {
        values,
        summary,
        issues: analysed.issues,
        evaluated,
    })
}

struct Search<'a> {
    template: &'a Template,
    bounds: &'a [Bounds],
    objective: Objective,
    speeds: Speeds,
    admit: Admit,
}

impl Search<'_> {
    fn values(&self, point: &[f64]) -> FormValues {
        let mut values = *self.template.base();
        for (b, &x) in self.bounds.iter().zip(point) {
            values.set(b.field, x);
        }
        values
    }

    fn score(&self, point: &[f64]) -> f64 {
        self.assess(point).0
    }

    /// The score of the design at `point`, and what it is.
    fn assess(&self, point: &[f64]) -> (f64, Assessment) {
        let score = |a: &Analysed| self.objective.score(&a.model, &a.hurwitz, self.speeds);
        match analyse_model(self.template, &self.values(point)) {
            Err(blank) => (f64::INFINITY, Assessment::Blank(blank)),
            Ok(a) if self.admit == Admit::Plausible && !a.issues.is_empty() => {
                (f64::INFINITY, Assessment::Implausible(a.issues[0]))
            }
            // Every design has a largest real part, stable or not.
            Ok(a) if self.objective == Objective::MaxRealPart => {
                let kind = if a.hurwitz.intervals.is_empty() {
                    Assessment::NeverStable
                } else {
                    Assessment::Stable
                };
                (score(&a), kind)
            }
            Ok(a) if a.hurwitz.intervals.is_empty() => (f64::INFINITY, Assessment::NeverStable),
            Ok(a) => (score(&a), Assessment::Stable),
        }
    }

    /// The `k`-th point of the grid of `n` values per parameter.
    fn grid_point(&self, k: usize, n: usize) -> Vec<f64> {
        let mut rest = k;
        self.bounds
            .iter()
            .map(|b| {
                let i = rest % n;
                rest /= n;
                if i + 1 == n {
                    b.high
                } else {
                    b.low + (b.high - b.low) * i as f64 / (n - 1) as f64
                }
            })
            .collect()
    }

    /// The zoom from the points of `beam`, a grid of `steps` apart: the
    /// best point and its score (the first of equals, in the grid's order:
    /// deterministic), and how many designs it analysed. Each level moves
    /// by whole units; the unit starts at half the grid's step, is kept
    /// while the best point improves (so that the search can travel) and
    /// halves when it does not.
    fn zoom(&self, mut beam: Vec<Point>, steps: Vec<f64>) -> (Option<Point>, usize) {
        let d = self.bounds.len();
        let (fine, coarse) = (neighbours(d, 1), neighbours(d, 2));
        let mut units: Vec<f64> = steps.iter().map(|s| s / 2.0).collect();
        let mut evaluated = 0;
        for _ in 0..MAX_LEVELS {
            let above = |limit: f64| {
                units
                    .iter()
                    .zip(self.bounds)
                    .any(|(s, b)| *s > limit * (b.high - b.low))
            };
            let Some(best) = beam.first().map(|p| p.0) else {
                break;
            };
            if !above(TOLERANCE) {
                break;
            }
            let moves = match &coarse {
                Some(coarse) if above(COARSE) => coarse,
                _ => fine
                    .as_ref()
                    .expect("a unit either way along each parameter and pair is always affordable"),
            };
            let candidates: Vec<Vec<f64>> = beam
                .iter()
                .flat_map(|(_, p)| moves.iter().map(|m| self.moved(p, m, &units)))
                .filter(|c| !beam.iter().any(|(_, p)| p == c))
                .collect();
            // The points kept lie a few units apart, so their neighbourhoods
            // overlap: each distinct candidate is analysed once.
            let mut first: FxHashMap<Vec<u64>, usize> = FxHashMap::default();
            let distinct: Vec<&Vec<f64>> = candidates
                .iter()
                .filter(|c| {
                    let next = first.len();
                    *first.entry(bits(c)).or_insert(next) == next
                })
                .collect();
            evaluated += distinct.len();
            let scores: Vec<f64> = distinct.into_par_iter().map(|c| self.score(c)).collect();
            let scored: Vec<Point> = candidates
                .into_iter()
                .map(|c| (scores[first[&bits(&c)]], c))
                .collect();
            let mut pool: Vec<Point> = beam
                .into_iter()
                .chain(scored)
                .filter(|c| c.0.is_finite())
                .collect();
            pool.sort_by(|a, b| a.0.total_cmp(&b.0));
            pool.dedup_by(|a, b| a.1 == b.1);
            pool.truncate(BEAM);
            beam = pool;
            if beam[0].0 >= best {
                units.iter_mut().for_each(|s| *s *= 0.5);
            }
        }
        (beam.into_iter().next(), evaluated)
    }

    /// `point` moved by `offsets` steps, within the bounds.
    fn moved(&self, point: &[f64], offsets: &[i8], steps: &[f64]) -> Vec<f64> {
        self.bounds
            .iter()
            .zip(point.iter().zip(offsets.iter().zip(steps)))
            .map(|(b, (&x, (&o, &s)))| (x + f64::from(o) * s).clamp(b.low, b.high))
            .collect()
    }
}

/// A point's coordinates as bits, to recognise a point met before.
fn bits(point: &[f64]) -> Vec<u64> {
    point.iter().map(|x| x.to_bits()).collect()
}

/// What a design of the search is.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Assessment {
    /// Out of range, or overflowing.
    Blank(Blank),
    /// Implausible, and not admitted: the first thing wrong with it.
    Implausible(Issue),
    /// Stable at no speed.
    NeverStable,
    /// Stable at some speed (its score says whether as the objective needs).
    Stable,
}

/// Why the search found no design: what its grid saw.
#[derive(Clone, Debug, PartialEq)]
pub struct NotFound {
    /// How many designs it analysed.
    pub evaluated: usize,
    /// How many of the grid's were blank (out of range, or overflowing).
    pub blank: usize,
    /// The first blank design's reason.
    pub first_blank: Option<Blank>,
    /// How many of the grid's were stable at some speed, though not as the
    /// objective needs (no band at least `min_width` wide, or none below
    /// the width's limit).
    pub stable: usize,
    /// How many of the grid's were implausible and not admitted.
    pub implausible: usize,
    /// The first of them's first issue (boxed: it is rare, and large).
    pub first_implausible: Option<Box<Issue>>,
}

/// A point of the search and its score.
type Point = (f64, Vec<f64>);

/// The moves of one zoom level among `d` parameters, up to `reach` steps
/// either way: every combination when there are at most
/// [`MAX_NEIGHBOURS`] of them; otherwise, for one step, each parameter
/// alone and each pair together; otherwise none (`None`).
fn neighbours(d: usize, reach: i8) -> Option<Vec<Vec<i8>>> {
    let per = 2 * reach as usize + 1;
    if per.checked_pow(d as u32).is_some_and(|n| n - 1 <= MAX_NEIGHBOURS) {
        let all = (0..per.pow(d as u32))
            .map(|mut k| {
                (0..d)
                    .map(|_| {
                        let o = (k % per) as i8 - reach;
                        k /= per;
                        o
                    })
                    .collect::<Vec<i8>>()
            })
            .filter(|m| m.iter().any(|&o| o != 0))
            .collect();
        return Some(all);
    }
    if reach != 1 {
        return None;
    }
    let mut moves = Vec::with_capacity(2 * d * d);
    for k in 0..d {
        for a in [-1, 1] {
            let mut m = vec![0; d];
            m[k] = a;
            moves.push(m);
        }
        for l in k + 1..d {
            for (a, b) in [(-1, -1), (-1, 1), (1, -1), (1, 1)] {
                let mut m = vec![0; d];
                m[k] = a;
                m[l] = b;
                moves.push(m);
            }
        }
    }
    Some(moves)
}
