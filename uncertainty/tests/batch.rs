//! The batched Monte Carlo kernel: the same numbers as analysing its draws
//! one by one with the maps' scalar kernel, the same result on one thread
//! as on two, and correlated draws with the requested covariance.

use std::collections::BTreeMap;
use whipple_explore::evaluate::analyse_values;
use whipple_model::presets::preset;
use whipple_model::values::Template;
use whipple_uncertainty::batch::{run, same_structure, Sampler, CHUNK, SAME, STABLE, VALID};
use whipple_uncertainty::propagate::monte_carlo;
use whipple_uncertainty::sigma::Uncertainties;
use whipple_uncertainty::speeds::Speed;

fn benchmark(fraction: f64) -> (Template, Uncertainties) {
    let template = preset("benchmark").unwrap().set.template().unwrap();
    let sigma: BTreeMap<String, f64> = template
        .form()
        .fields()
        .filter_map(|n| {
            let x = template.base().get(template.field(n).ok()?);
            (x != 0.0).then(|| (n.to_owned(), fraction * x.abs()))
        })
        .collect();
    let u = Uncertainties::new(&template, &sigma, &[], None).unwrap();
    (template, u)
}

#[test]
fn the_batched_kernel_gives_what_the_scalar_kernel_gives_for_its_draws() {
    // Large enough spreads that some samples change structure or are invalid.
    let (template, u) = benchmark(0.15);
    let nominal = analyse_values(&template, template.base()).unwrap();
    let speeds = [Speed::Weave, Speed::Capsize, Speed::Low(0), Speed::High(0)];
    let samples = 2 * CHUNK + 123;
    let sampler = Sampler::new(&template, &u, 5);
    let batched = run(&template, &sampler, &nominal, &speeds, Some(5.0), samples);
    // The scalar path: each draw analysed on its own.
    let n = sampler.columns();
    let mut columns = vec![Vec::new(); speeds.len()];
    let mut flags = Vec::new();
    for c in 0..samples.div_ceil(CHUNK) {
        let len = CHUNK.min(samples - c * CHUNK);
        let (mut z, mut x) = (vec![0.0; n * len], vec![0.0; n * len]);
        sampler.draw(c as u64, len, &mut z, &mut x);
        for i in 0..len {
            let Ok(h) = analyse_values(&template, &sampler.values(&x, len, i)) else {
                flags.push(0);
                continue;
            };
            let same = same_structure(&h, &nominal);
            flags.push(VALID | (u8::from(same) * SAME) | (u8::from(h.is_stable(5.0)) * STABLE));
            let values = [
                h.weave_speed(),
                h.capsize_speed(),
                same.then(|| h.intervals[0].low),
                same.then(|| h.intervals[0].high).flatten(),
            ];
            for (column, v) in columns.iter_mut().zip(values) {
                column.extend(v);
            }
        }
    }
    assert_eq!(batched.flags, flags);
    for (j, column) in columns.iter().enumerate() {
        assert_eq!(&batched.column(j), column, "speed {j}");
    }
    let changed = 1.0 - batched.fraction(SAME);
    assert!(changed > 0.0 && changed < 0.5, "{changed}");
}

#[test]
fn a_seed_gives_the_same_result_on_one_thread_as_on_two() {
    let (template, u) = benchmark(0.05);
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| monte_carlo(&template, &u, Some(5.0), 20 * CHUNK + 7, 42))
            .unwrap()
            .unwrap()
    };
    let one = on(1);
    assert_eq!(one, on(2));
    assert_ne!(
        one,
        monte_carlo(&template, &u, Some(5.0), 20 * CHUNK + 7, 43)
            .unwrap()
            .unwrap(),
        "another seed, other samples"
    );
}

#[test]
fn correlated_draws_have_the_requested_covariance() {
    let template = preset("benchmark").unwrap().set.template().unwrap();
    let sigma: BTreeMap<String, f64> = [
        ("c".to_owned(), 0.002),
        ("lam".to_owned(), 0.01),
        ("mB".to_owned(), 1.5),
    ]
    .into();
    let text = "c, lam, mB\n1, -0.8, 0.3\n-0.8, 1, 0\n0.3, 0, 1\n";
    let u = Uncertainties::new(&template, &sigma, &[], Some(text)).unwrap();
    let sampler = Sampler::new(&template, &u, 9);
    let n = sampler.columns();
    assert_eq!(n, 3);
    let (chunks, len) = (200, CHUNK);
    let mut sum = [0.0; 3];
    let mut products = [[0.0; 3]; 3];
    for c in 0..chunks {
        let (mut z, mut x) = (vec![0.0; n * len], vec![0.0; n * len]);
        sampler.draw(c, len, &mut z, &mut x);
        for i in 0..len {
            for a in 0..n {
                sum[a] += x[a * len + i];
                for b in 0..n {
                    products[a][b] += x[a * len + i] * x[b * len + i];
                }
            }
        }
    }
    let count = (chunks as usize * len) as f64;
    for (a, (fa, sa)) in u.fields.iter().enumerate() {
        let mean = sum[a] / count;
        let nominal = template.base().get(*fa);
        assert!(
            (mean - nominal).abs() < 5.0 * sa / count.sqrt(),
            "{}: {mean}",
            fa.name()
        );
        for (b, (_, sb)) in u.fields.iter().enumerate() {
            let cov = products[a][b] / count - mean * (sum[b] / count);
            // The sample correlation's standard error is below 1 / sqrt(N).
            let rho = cov / (sa * sb);
            assert!(
                (rho - u.correlation[a][b]).abs() < 5.0 / count.sqrt(),
                "{a} {b}: {rho}"
            );
        }
    }
}
