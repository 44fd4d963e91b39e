//! A stability map: every design of a grid over two parameters, each
//! analysed exactly, rows in parallel (rayon), with no allocation per design
//! in this crate (the kernel's own allocations aside).

use crate::csv;
use crate::evaluate::{analyse_model, Blank, Outcome, Summary};
use crate::settling::Scope;
use crate::sweep::{SpecError, Sweep};
use rayon::prelude::*;
use whipple_model::plausibility::{Kind, Kinds};
use whipple_model::values::{FormValues, Template, Violation};

/// The grid: `x` across, `y` up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// The horizontal axis.
    pub x: Sweep,
    /// The vertical axis.
    pub y: Sweep,
}

impl Grid {
    /// A grid of two different parameters.
    pub fn new(x: Sweep, y: Sweep) -> Result<Grid, SpecError> {
        crate::sweep::distinct("--y", &[x.field, y.field])?;
        Ok(Grid { x, y })
    }

    /// How many designs.
    pub fn cells(&self) -> usize {
        self.x.steps * self.y.steps
    }
}

/// How many threads a map is computed on.
pub fn threads() -> usize {
    rayon::current_num_threads()
}

/// What to compute besides the outcomes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Stable widths are counted up to this speed (base units).
    pub width_limit: f64,
    /// How fast each design settles within these speeds, when given.
    pub scope: Option<Scope>,
}

/// A computed map.
#[derive(Clone, Debug, PartialEq)]
pub struct Map {
    /// The grid.
    pub grid: Grid,
    /// The outcomes, row by row: `cells[j * x.steps + i]` is at `x.value(i)`, `y.value(j)`.
    pub cells: Vec<Outcome>,
}

/// Where a map's CSV rows go: the speeds' factor (base units per table
/// unit) and the sink that takes each row's text in order.
pub type CsvSink<'a> = (f64, &'a mut dyn FnMut(&str));

/// Rows of the grid computed (in parallel) between two hand-overs of CSV
/// text, so that the text held at once does not grow with the map.
const CSV_BLOCK_ROWS: usize = 32;

impl Map {
    /// Analyses every design of `grid`, the base set's values elsewhere;
    /// `row_done` is called once per finished row (from any thread).
    pub fn compute(template: &Template, grid: Grid, options: Options, row_done: &(dyn Fn() + Sync)) -> Map {
        Map::computed(template, grid, options, row_done, None)
    }

    /// [`Map::compute`], also handing the CSV text of each row of the grid
    /// to `sink` in order (speeds divided by `factor`, base units per table
    /// unit), a block of rows at a time ([`crate::csv::header`] is the
    /// file's first line).
    pub fn compute_with_csv(
        template: &Template,
        grid: Grid,
        options: Options,
        row_done: &(dyn Fn() + Sync),
        csv: CsvSink,
    ) -> Map {
        Map::computed(template, grid, options, row_done, Some(csv))
    }

    fn computed(
        template: &Template,
        grid: Grid,
        options: Options,
        row_done: &(dyn Fn() + Sync),
        csv: Option<CsvSink>,
    ) -> Map {
        let (nx, ny) = (grid.x.steps, grid.y.steps);
        let mut cells: Vec<Outcome> = vec![Err(Blank::Overflow); nx * ny];
        let factor = csv.as_ref().map(|c| c.0);
        let row = |j: usize, out: &mut [Outcome], text: Option<&mut String>| {
            let mut values = *template.base();
            values.set(grid.y.field, grid.y.value(j));
            let mut text = text;
            for (i, cell) in out.iter_mut().enumerate() {
                values.set(grid.x.field, grid.x.value(i));
                let analysis = analyse_model(template, &values);
                *cell = match &analysis {
                    Ok(a) => Summary::with_scope(a, options.width_limit, options.scope),
                    Err(e) => Err(*e),
                };
                if let (Some(t), Some(factor)) = (text.as_deref_mut(), factor) {
                    csv::row(
                        t,
                        grid.x.value(i),
                        grid.y.value(j),
                        analysis.as_ref(),
                        cell,
                        factor,
                    );
                }
            }
            row_done();
        };
        match csv {
            Some((_, sink)) => {
                for (b, block) in cells.chunks_mut(nx * CSV_BLOCK_ROWS).enumerate() {
                    let mut texts = vec![String::new(); block.len() / nx];
                    block
                        .par_chunks_mut(nx)
                        .zip(texts.par_iter_mut())
                        .enumerate()
                        .for_each(|(k, (out, text))| row(b * CSV_BLOCK_ROWS + k, out, Some(text)));
                    texts.iter().for_each(|t| sink(t));
                }
            }
            None => cells
                .par_chunks_mut(nx)
                .enumerate()
                .for_each(|(j, out)| row(j, out, None)),
        }
        Map { grid, cells }
    }

    /// The outcome at column `i`, row `j`.
    pub fn at(&self, i: usize, j: usize) -> &Outcome {
        &self.cells[j * self.grid.x.steps + i]
    }

    /// The values of the design of cell `k` (`j * x.steps + i`): the base's,
    /// with the two parameters of the grid set.
    pub fn values(&self, template: &Template, k: usize) -> FormValues {
        let g = &self.grid;
        let mut values = *template.base();
        values.set(g.x.field, g.x.value(k % g.x.steps));
        values.set(g.y.field, g.y.value(k / g.x.steps));
        values
    }

    /// What is implausible about the design at column `i`, row `j` (empty
    /// for a plausible one, and for a blank one, which has no analysis):
    /// for a heat map to mark.
    pub fn implausible(&self, i: usize, j: usize) -> Kinds {
        self.at(i, j).as_ref().map_or(Kinds::default(), |s| s.implausible)
    }
}

/// How many designs of a map are stable somewhere, never stable, and
/// blank for each kind of reason.
#[derive(Clone, Debug, PartialEq)]
pub struct Tally {
    /// Stable at some speed.
    pub stable: usize,
    /// Analysed, but stable at no speed.
    pub never_stable: usize,
    /// Each reason a design is blank (its first instance) and how many are.
    pub blank: Vec<(Blank, usize)>,
    /// How many analysed designs are implausible (counted among the
    /// stable and never stable too).
    pub implausible: usize,
    /// How many are implausible for each kind of reason, in
    /// [`Kind::ALL`]'s order, kinds of no design left out.
    pub implausible_by_kind: Vec<(Kind, usize)>,
}

/// Which blank designs are counted together: the same broken rule of the
/// same field (the values differ).
fn kind(b: &Blank) -> (u8, &'static str) {
    match b {
        Blank::Invalid(Violation::Negative { field, .. }) => (0, field),
        Blank::Invalid(Violation::NotPositive { field, .. }) => (1, field),
        Blank::Invalid(Violation::AllZero { part }) => (2, part),
        Blank::Invalid(Violation::NotSemidefinite { part, .. }) => (3, part),
        Blank::Invalid(Violation::Angle { field, .. }) => (6, field),
        Blank::Overflow => (4, ""),
        Blank::NoEigenvalues(_) => (5, ""),
    }
}

impl Map {
    /// The designs counted by outcome.
    pub fn tally(&self) -> Tally {
        let mut t = Tally {
            stable: 0,
            never_stable: 0,
            blank: Vec::new(),
            implausible: 0,
            implausible_by_kind: Vec::new(),
        };
        let mut by_kind = [0; Kind::ALL.len()];
        for c in &self.cells {
            if let Ok(s) = c {
                t.implausible += usize::from(!s.implausible.is_empty());
                for (n, k) in by_kind.iter_mut().zip(Kind::ALL) {
                    *n += usize::from(s.implausible.contains(k));
                }
            }
            match c {
                Ok(s) if s.lowest.is_some() => t.stable += 1,
                Ok(_) => t.never_stable += 1,
                Err(b) => match t.blank.iter_mut().find(|(e, _)| kind(e) == kind(b)) {
                    Some((_, n)) => *n += 1,
                    None => t.blank.push((*b, 1)),
                },
            }
        }
        t.implausible_by_kind = Kind::ALL
            .into_iter()
            .zip(by_kind)
            .filter(|(_, n)| *n > 0)
            .collect();
        t
    }
}
