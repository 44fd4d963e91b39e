//! The root branches `compare --plot` draws as lines, against a brute-force
//! oracle: between neighbouring speeds of a fine grid each branch goes on
//! to the root the cheapest of all 24 matchings of the four roots gives it.

use whipple_explore::compare::{branches, eigenvalues, Bicycle, Series, SpeedUnit};
use whipple_model::presets::{preset, NAMES};
use whipple_model::system::Complex;

/// The eigenvalues of preset `name` at `n + 1` speeds from 0 to `top` (the
/// comparison's default top speed when not given).
fn series(name: &str, top: Option<f64>, n: usize) -> Series {
    let p = preset(name).unwrap();
    let model = p.set.convert().unwrap().model;
    let b = Bicycle::new(name.into(), p.set.units, model);
    let top = top.unwrap_or(SpeedUnit::of(std::slice::from_ref(&b)).default_top());
    let speeds: Vec<f64> = (0..=n).map(|k| top * k as f64 / n as f64).collect();
    eigenvalues(&[b], &speeds).unwrap().remove(0)
}

/// Every permutation of 0..4.
fn permutations() -> Vec<[usize; 4]> {
    let mut all = Vec::new();
    for a in 0..4 {
        for b in (0..4).filter(|&b| b != a) {
            for c in (0..4).filter(|&c| c != a && c != b) {
                all.push([a, b, c, 6 - a - b - c]);
            }
        }
    }
    all
}

/// The root at speed index `k + 1` the cheapest matching gives the root `z` at `k`.
fn matched(series: &Series, k: usize, z: Complex) -> Complex {
    let (from, to) = (&series[k].1, &series[k + 1].1);
    let best = permutations()
        .into_iter()
        .min_by(|p, q| {
            let cost = |p: &[usize; 4]| (0..4).map(|i| (from[i] - to[p[i]]).norm()).sum::<f64>();
            cost(p).total_cmp(&cost(q))
        })
        .unwrap();
    let i = (0..4)
        .min_by(|&a, &b| (from[a] - z).norm().total_cmp(&(from[b] - z).norm()))
        .unwrap();
    to[best[i]]
}

#[test]
fn branches_follow_the_cheapest_matching_and_never_mix_real_and_complex() {
    for name in NAMES {
        let s = series(name, None, 2000);
        let lines = branches(&s);
        // Every root of every speed is on one branch (a pair once, by its upper member).
        let on_branches: usize = lines.iter().map(Vec::len).sum();
        let roots: usize = s
            .iter()
            .map(|(_, z)| z.iter().filter(|z| z.im >= -1e-9 * (1.0 + z.norm())).count())
            .sum();
        assert_eq!(on_branches, roots, "{name}");
        for line in &lines {
            let real = line[0].1.im == 0.0;
            assert!(
                line.iter().all(|p| (p.1.im == 0.0) == real),
                "{name}: a branch mixes"
            );
            assert!(real || line.iter().all(|p| p.1.im > 0.0), "{name}");
            for w in line.windows(2) {
                let k = s.iter().position(|p| p.0 == w[0].0).unwrap();
                assert_eq!(s[k + 1].0, w[1].0, "{name}: consecutive speeds");
                let next = matched(&s, k, w[0].1);
                // The matching's root, or (for a pair) its conjugate.
                let d = (next - w[1].1).norm().min((next.conj() - w[1].1).norm());
                assert!(
                    d < 1e-9 * (1.0 + next.norm()),
                    "{name} at {}: {} then {}, matched {}",
                    w[0].0,
                    w[0].1,
                    w[1].1,
                    next
                );
            }
        }
    }
}

#[test]
fn the_benchmarks_weave_pair_forms_from_two_real_roots() {
    // Meijaard et al. (2007): four real roots at rest; two of them meet
    // and form the weave pair near 0.68 m/s.
    let s = series("benchmark", Some(2.0), 400);
    let lines = branches(&s);
    let pair = lines.iter().find(|l| l[0].1.im > 0.0).expect("a complex branch");
    assert!((0.6..0.8).contains(&pair[0].0), "the pair from {}", pair[0].0);
    let real_at_rest = lines.iter().filter(|l| l[0].0 == 0.0).count();
    assert_eq!(real_at_rest, 4);
}
