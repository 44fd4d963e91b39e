//! A 1000 x 1000 stability map (10^6 designs, exact intervals each) of the
//! Schwinn Varsity over trail and steer-axis tilt, on every core, and its
//! parts: the same designs converted and their coefficients computed with
//! no analysis (so that the kernel's share is the difference), the
//! conversion alone, and the heat map with its PNG encoding (and as SVG). Also a smaller
//! map of a bicycle with a steer spring, whose kernel is dearer, a map of
//! the benchmark bicycle's lean-feedback gains coloured by the settling
//! time (at one speed, and the worst over a range), and `optimize` over
//! four parameters (basic, and with the additions).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use rayon::prelude::*;
use std::time::Duration;
use whipple_explore::evaluate::Metric;
use whipple_explore::heatmap::{self, Labels};
use whipple_explore::map::{Grid, Map, Options};
use whipple_explore::optimize::{optimize, Admit, Objective, Speeds};
use whipple_explore::settling::Scope;
use whipple_explore::sweep::{Bounds, Sweep};
use whipple_model::presets::preset;
use whipple_model::values::Template;

const MPH: f64 = 17.6;

fn setup(x: &str, y: &str) -> (Template, Grid) {
    let t = preset("schwinn-varsity").unwrap().set.template().unwrap();
    let grid = Grid::new(
        Sweep::parse("--x", x, &t).unwrap(),
        Sweep::parse("--y", y, &t).unwrap(),
    )
    .unwrap();
    (t, grid)
}

const OPTIONS: Options = Options {
    width_limit: 50.0 * MPH,
    scope: None,
};

fn labels(t: &Template, grid: &Grid) -> Labels {
    Labels {
        title: "schwinn-varsity: lowest stable speed".into(),
        subtitle: "benchmark".into(),
        x_label: "c_f [in]".into(),
        y_label: "λ [deg]".into(),
        speed_unit: "mph".into(),
        speed_factor: MPH,
        base: (t.base().get(grid.x.field), t.base().get(grid.y.field)),
        saturate: OPTIONS.width_limit,
    }
}

/// The map's designs, rows in parallel, each passed to `f`.
fn each_design(
    t: &Template,
    grid: Grid,
    f: impl Fn(&whipple_model::values::FormValues) -> usize + Sync,
) -> usize {
    (0..grid.y.steps)
        .into_par_iter()
        .map(|j| {
            let mut v = *t.base();
            v.set(grid.y.field, grid.y.value(j));
            (0..grid.x.steps)
                .map(|i| {
                    v.set(grid.x.field, grid.x.value(i));
                    f(&v)
                })
                .sum::<usize>()
        })
        .sum()
}

fn million(c: &mut Criterion) {
    let (t, grid) = setup("c_f=-2:4:1000", "lambda=-10:30:1000");
    let mut group = c.benchmark_group("map 1000x1000");
    group.sample_size(10).measurement_time(Duration::from_secs(12));
    group.bench_function("cells + heat map + PNG", |b| {
        b.iter(|| {
            let map = Map::compute(&t, grid, OPTIONS, &|| {});
            heatmap::png(
                &map,
                Metric::MinStableSpeed,
                &labels(&t, &grid),
                None,
                "benchmark",
            )
            .unwrap()
            .len()
        })
    });
    group.bench_function("cells only", |b| {
        b.iter(|| Map::compute(&t, grid, OPTIONS, &|| {}).cells.len())
    });
    group.bench_function("conversion + coefficients, no analysis", |b| {
        b.iter(|| {
            each_design(&t, grid, |v| {
                let d = t.design(black_box(v)).unwrap();
                black_box(d.speed_model().unwrap()).characteristic().len()
            })
        })
    });
    group.bench_function("conversion only", |b| {
        b.iter(|| {
            each_design(&t, grid, |v| {
                black_box(t.design(black_box(v)).unwrap()).hand.c_w as usize
            })
        })
    });
    let map = Map::compute(&t, grid, OPTIONS, &|| {});
    group.bench_function("heat map + PNG of the computed map", |b| {
        b.iter(|| {
            heatmap::png(
                &map,
                Metric::MinStableSpeed,
                &labels(&t, &grid),
                None,
                "benchmark",
            )
            .unwrap()
            .len()
        })
    });
    group.bench_function("heat map as SVG of the computed map", |b| {
        b.iter(|| {
            heatmap::svg(
                &map,
                Metric::MinStableSpeed,
                &labels(&t, &grid),
                None,
                "benchmark",
            )
            .unwrap()
            .len()
        })
    });
    group.finish();
}

fn augmented(c: &mut Criterion) {
    let (t, grid) = setup("c_f=-2:4:200", "k_psi=-20000:5000:200");
    let mut group = c.benchmark_group("map 200x200 with a steer spring");
    group.sample_size(10);
    group.bench_function("cells only", |b| {
        b.iter(|| Map::compute(&t, grid, OPTIONS, &|| {}).cells.len())
    });
    group.finish();
}

fn settling(c: &mut Criterion) {
    let t = preset("benchmark").unwrap().set.template().unwrap();
    let grid = Grid::new(
        Sweep::parse("--x", "k_chi=-10:60:100", &t).unwrap(),
        Sweep::parse("--y", "c_chi=-5:20:100", &t).unwrap(),
    )
    .unwrap();
    let mut group = c.benchmark_group("settling-time map 100x100 of lean-feedback gains");
    group.sample_size(10);
    for (name, scope) in [
        ("at 3 m/s", Scope::At(3.0)),
        ("worst over 2 to 8 m/s", Scope::Over { low: 2.0, high: 8.0 }),
    ] {
        let options = Options {
            width_limit: 20.0,
            scope: Some(scope),
        };
        group.bench_function(name, |b| {
            b.iter(|| Map::compute(&t, grid, options, &|| {}).cells.len())
        });
    }
    group.finish();
}

fn optimum(c: &mut Criterion) {
    let speeds = Speeds {
        width_limit: 50.0 * MPH,
        min_width: MPH,
        scope: None,
    };
    let mut group = c.benchmark_group("optimize over four parameters");
    group.sample_size(10);
    for (preset_name, specs) in [
        (
            "schwinn-varsity",
            ["c_f=-2:4", "lambda=-10:30", "k_psi=-5000:5000", "m_f=1:20"],
        ),
        (
            "negative-trail",
            [
                "k_psi=-20000:5000",
                "c_psi=-3000:3000",
                "H_gf=-1000:1000",
                "lambda=-10:30",
            ],
        ),
    ] {
        let t = preset(preset_name).unwrap().set.template().unwrap();
        let bounds: Vec<Bounds> = specs
            .iter()
            .map(|s| Bounds::parse("--vary", s, &t).unwrap())
            .collect();
        group.bench_function(preset_name, |b| {
            b.iter(|| {
                optimize(&t, &bounds, Objective::MinStableSpeed, speeds, Admit::Plausible)
                    .unwrap()
                    .evaluated
            })
        });
    }
    group.finish();
}

criterion_group!(benches, million, augmented, settling, optimum);
criterion_main!(benches);
