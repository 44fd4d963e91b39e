//! Numerics benchmarks: the generated coefficients for one parameter set
//! (basic and augmented), exact stable intervals and crossings for a million
//! random designs (and the augmented model's, whose criteria need the exact
//! root isolation), eigenvalues at a thousand speeds by the closed-form
//! quartic and by the general matrix route, and the generated code against
//! walking the engine's expression trees for the same quantities.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use whipple_model::benchmark::Benchmark;
use whipple_model::design::{Augmentation, Design};
use whipple_model::generated::{augmented, coefficients, Parameters};
use whipple_model::hurwitz::analyse;
use whipple_model::system::SpeedModel;

fn benchmark_bicycle() -> Parameters {
    Benchmark::published().to_hand().unwrap()
}

/// Designs around the benchmark: every length, mass and inertia scaled by a
/// factor in [0.8, 1.2], the tilt by [0.5, 1.5] (xorshift, fixed seed).
fn designs(n: usize) -> Vec<Parameters> {
    let base = benchmark_bicycle();
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move |lo: f64, hi: f64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        lo + (hi - lo) * (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let mut p = base;
            for x in [
                &mut p.m_r,
                &mut p.l_r,
                &mut p.h_r,
                &mut p.R_yy,
                &mut p.R_zz,
                &mut p.C_r,
                &mut p.m_f,
                &mut p.l_f,
                &mut p.h_f,
                &mut p.F_yy,
                &mut p.F_zz,
                &mut p.C_f,
                &mut p.c_w,
                &mut p.c_f,
            ] {
                *x *= next(0.8, 1.2);
            }
            p.R_yz *= next(0.5, 1.5);
            p.F_yz *= next(0.5, 1.5);
            p.lambda *= next(0.5, 1.5);
            p
        })
        .collect()
}

fn generated(c: &mut Criterion) {
    let p = benchmark_bicycle();
    c.bench_function("generated coefficients (one parameter set)", |b| {
        b.iter(|| coefficients(black_box(&p)))
    });
    let a = Design {
        hand: p,
        augmentation: Augmentation {
            k_psi: 1.0,
            c_psi: 0.5,
            H_gf: 0.2,
            H_gr: 0.1,
            k_chi: 2.0,
            c_chi: 0.3,
        },
    }
    .augmented_parameters();
    c.bench_function("generated coefficients, augmented (one parameter set)", |b| {
        b.iter(|| augmented::coefficients(black_box(&a)))
    });
}

fn intervals(c: &mut Criterion) {
    let ds = designs(1_000_000);
    let mut group = c.benchmark_group("stable intervals");
    group.sample_size(10);
    group.bench_function(
        "1e6 random designs (coefficients + exact intervals + crossings)",
        |b| {
            b.iter(|| {
                let mut stable = 0usize;
                for p in &ds {
                    let model = SpeedModel::basic(&coefficients(p)).unwrap();
                    stable += analyse(&model).intervals.len();
                }
                stable
            })
        },
    );
    group.bench_function(
        "1e6 random designs, with rounding-error bounds (Design::speed_model)",
        |b| {
            b.iter(|| {
                let mut stable = 0usize;
                for p in &ds {
                    stable += analyse(&Design::basic(*p).speed_model().unwrap()).intervals.len();
                }
                stable
            })
        },
    );
    let augmented: Vec<Design> = ds[..10_000]
        .iter()
        .enumerate()
        .map(|(i, p)| Design {
            hand: *p,
            augmentation: Augmentation {
                k_psi: (i % 7) as f64 - 3.0,
                c_psi: 0.1 * (i % 5) as f64,
                H_gf: 0.05 * (i % 3) as f64,
                H_gr: 0.0,
                k_chi: (i % 4) as f64,
                c_chi: 0.0,
            },
        })
        .collect();
    group.bench_function(
        "1e4 augmented designs (coefficients + exact intervals + crossings)",
        |b| {
            b.iter(|| {
                let mut stable = 0usize;
                for d in &augmented {
                    stable += analyse(&d.speed_model().unwrap()).intervals.len();
                }
                stable
            })
        },
    );
    group.finish();
}

fn eigen(c: &mut Criterion) {
    let model = SpeedModel::basic(&coefficients(&benchmark_bicycle())).unwrap();
    let speeds: Vec<f64> = (0..1000).map(|i| i as f64 * 0.01).collect();
    c.bench_function("eigenvalues at 1000 speeds (closed-form quartic)", |b| {
        b.iter(|| {
            speeds
                .iter()
                .map(|&v| model.eigenvalues(v).unwrap()[3].re)
                .sum::<f64>()
        })
    });
    c.bench_function(
        "eigenvalues at 1000 speeds (sweep: tracked from speed to speed)",
        |b| b.iter(|| model.eigenvalue_sweep(black_box(&speeds)).unwrap()[999][3].re),
    );
    c.bench_function("eigenvalues at 1000 speeds (nalgebra Schur, polished)", |b| {
        b.iter(|| {
            speeds
                .iter()
                .map(|&v| model.eigenvalues_general(v).unwrap()[3].re)
                .sum::<f64>()
        })
    });
}

fn tree_walk(c: &mut Criterion) {
    // The same 29 quantities (speed coefficients of M, C, K; a0..e2; v1, v3,
    // r0, r2, r4) evaluated by walking the derivation's expression DAG.
    use whipple_derivation::bicycle::{derive, model::ModelDefinition};
    use whipple_derivation::engine::Context;
    let mut ctx = Context::new();
    let model = ModelDefinition::basic(&mut ctx);
    let d = derive(&mut ctx, model).unwrap();
    let ch = &d.characteristic;
    let v = ctx.symbol("V");
    let mut roots = Vec::new();
    for m in [d.reduced.mass, d.reduced.damping, d.reduced.stiffness] {
        for e in m.iter().flatten() {
            for (_, coef) in ctx.collect(*e, &[v]) {
                roots.push(coef);
            }
        }
    }
    for (_, _, raw) in &ch.velocity_symbols {
        roots.push(*raw);
    }
    for e in ch
        .routh6
        .values()
        .chain(ch.routh7.values())
        .copied()
        .collect::<Vec<_>>()
    {
        roots.push(ch.in_raw(&mut ctx, e).unwrap());
    }
    let p = benchmark_bicycle();
    let value = |name: &str| -> Option<f64> {
        Some(match name {
            "m_r" => p.m_r,
            "l_r" => p.l_r,
            "h_r" => p.h_r,
            "R_yy" => p.R_yy,
            "R_yz" => p.R_yz,
            "R_zz" => p.R_zz,
            "C_r" => p.C_r,
            "a_r" => p.a_r,
            "m_f" => p.m_f,
            "l_f" => p.l_f,
            "h_f" => p.h_f,
            "F_yy" => p.F_yy,
            "F_yz" => p.F_yz,
            "F_zz" => p.F_zz,
            "C_f" => p.C_f,
            "a_f" => p.a_f,
            "c_w" => p.c_w,
            "c_f" => p.c_f,
            "lambda" => p.lambda,
            "g" => p.g,
            _ => return None,
        })
    };
    let ctx = &ctx;
    c.bench_function("tree walk of the same coefficients", |b| {
        b.iter(|| {
            roots
                .iter()
                .map(|&r| ctx.eval_named(r, &|n, _| value(n)))
                .sum::<f64>()
        })
    });
}

/// `stability`'s analysis of the benchmark bicycle with and without the
/// certification (`whipple_model::certify`), and the certification alone:
/// what an ordinary design pays for certified signs.
fn certified(c: &mut Criterion) {
    let set = whipple_model::benchmark::Benchmark::published().to_set();
    let model = set.convert().unwrap().model;
    let mut group = c.benchmark_group("stability analysis of the benchmark bicycle");
    group.bench_function("rounded (hurwitz::analyse + eigenvalue cross-check)", |b| {
        b.iter(|| whipple_model::stability::analyse(black_box(&model)).unwrap())
    });
    group.bench_function("certified (certify + the same cross-check)", |b| {
        b.iter(|| {
            let certified = set.certify(black_box(&model)).unwrap();
            whipple_model::stability::analyse_certified(&model, certified.hurwitz).unwrap()
        })
    });
    group.bench_function("certification alone (f64 intervals)", |b| {
        b.iter(|| set.certify(black_box(&model)).unwrap())
    });
    group.finish();
    let preset = whipple_model::presets::preset("negative-tilt").unwrap().set;
    let tilt = preset.convert().unwrap().model;
    c.bench_function("certification needing 256 bits (negative-tilt: e0 zero)", |b| {
        b.iter(|| preset.certify(black_box(&tilt)).unwrap())
    });
}

criterion_group!(benches, generated, intervals, eigen, tree_walk, certified);
criterion_main!(benches);
