//! Each result of the dynamics crate against an independent computation,
//! on the benchmark and on thousands of random designs:
//! eigenvectors against the null space of `A - lambda I` from nalgebra's
//! complex SVD; transfer functions against `C (sI - A)^-1 B` by nalgebra's
//! complex LU at random complex `s`; simulations against a Dormand–Prince
//! integrator of order 8 (ode_solvers' Dop853, sparse output) and against one mode's closed form; names
//! against the Routh–Hurwitz crossings (the weave's real part changes sign
//! at the weave speed, the capsize root at the capsize speed) and against
//! Meijaard et al. (2007), Table 2.

mod common;

use common::{design, random_design, Rng};
use nalgebra::{Complex, SMatrix, SVector};
use whipple_dynamics::modes::{modes, Kind, ModeName};
use whipple_dynamics::plant::Plant;
use whipple_dynamics::response::{Input, Output, TransferFunction};
use whipple_dynamics::simulate::{mode_start, simulate, Forcing, Shape};
use whipple_model::hurwitz;

type C4 = SMatrix<Complex<f64>, 4, 4>;

fn complex_state(p: &Plant) -> C4 {
    p.state_matrix().map(|x| Complex::new(x, 0.0))
}

/// The eigenvector of `A` for `lambda` from the SVD of `A - lambda I`: the
/// right singular vector of the smallest singular value.
fn svd_eigenvector(a: &C4, lambda: Complex<f64>) -> SVector<Complex<f64>, 4> {
    let shifted = a - C4::identity() * lambda;
    let svd = shifted.svd(false, true);
    let v_t = svd.v_t.unwrap();
    let k = (0..4)
        .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
        .unwrap();
    v_t.row(k).adjoint()
}

/// `|<u, v>| / (|u| |v|)`: 1 when equal up to scale and phase.
fn alignment(u: &SVector<Complex<f64>, 4>, v: &SVector<Complex<f64>, 4>) -> f64 {
    u.dotc(v).norm() / (u.norm() * v.norm())
}

#[test]
fn eigenvectors_agree_with_the_svd_null_space_on_random_designs() {
    let mut rng = Rng(0x5eed_0001);
    let (mut worst, mut count) = (0.0f64, 0);
    for _ in 0..1500 {
        let (d, scale) = random_design(&mut rng);
        let model = d.speed_model().unwrap();
        let speeds: Vec<f64> = (0..5).map(|_| rng.range(0.0, 10.0) * scale).collect();
        let mut sorted = speeds.clone();
        sorted.sort_by(f64::total_cmp);
        for m in modes(&model, &sorted).unwrap() {
            let plant = Plant::at(&model, m.speed).unwrap();
            let a = complex_state(&plant);
            // Well-separated eigenvalues only: near a double root the
            // eigenvector itself is ill-conditioned.
            for x in &m.modes {
                let gap = m
                    .modes
                    .iter()
                    .map(|y| (y.eigenvalue - x.eigenvalue).norm())
                    .filter(|g| *g > 0.0)
                    .fold(f64::INFINITY, f64::min);
                if gap < 1e-3 * x.eigenvalue.norm().max(1.0) {
                    continue;
                }
                let ours = SVector::<Complex<f64>, 4>::from_column_slice(&x.eigenvector);
                let theirs = svd_eigenvector(&a, x.eigenvalue);
                let err = 1.0 - alignment(&ours, &theirs);
                worst = worst.max(err);
                count += 1;
                // Normalised as promised: lean (or steer) entry 1 at phase 0.
                let k = if x.eigenvector[0] == Complex::new(1.0, 0.0) {
                    0
                } else {
                    1
                };
                assert_eq!(x.eigenvector[k], Complex::new(1.0, 0.0));
            }
        }
    }
    assert!(count > 20_000, "{count} comparisons");
    assert!(worst < 1e-9, "worst misalignment {worst:e}");
}

#[test]
fn transfer_functions_agree_with_the_state_space_form_at_random_complex_s() {
    let mut rng = Rng(0x5eed_0002);
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        let (d, scale) = random_design(&mut rng);
        let model = d.speed_model().unwrap();
        let v = rng.range(0.0, 10.0) * scale;
        let plant = Plant::at(&model, v).unwrap();
        let a = complex_state(&plant);
        let b = plant.input_matrix().map(|x| Complex::new(x, 0.0));
        for input in Input::ALL {
            for (k, output) in Output::ALL.into_iter().enumerate() {
                let tf = TransferFunction::new(&d, &model, v, input, output).unwrap();
                let s = Complex::new(rng.range(-5.0, 5.0), rng.range(-20.0, 20.0));
                let resolvent = (C4::identity() * s - a).try_inverse().unwrap();
                let want = (resolvent * b)[(k, input as usize)];
                let got = tf.at(s);
                let err = (got - want).norm() / want.norm().max(1e-300);
                worst = worst.max(err);
            }
        }
    }
    assert!(worst < 1e-10, "worst relative error {worst:e}");
}

#[test]
fn transfer_function_poles_zeros_and_gain_hold_together() {
    let d = design("benchmark");
    let model = d.speed_model().unwrap();
    let tf = TransferFunction::new(&d, &model, 5.0, Input::SteerTorque, Output::Lean).unwrap();
    for z in &tf.zeros {
        assert!(tf.at(*z).norm() < 1e-9, "{z}");
    }
    let d_of = |s: Complex<f64>| whipple_dynamics::response::horner(&tf.denominator, s);
    for p in &tf.poles {
        let size: f64 = tf
            .denominator
            .iter()
            .enumerate()
            .map(|(k, c)| c.abs() * p.norm().powi(4 - k as i32))
            .sum();
        assert!(d_of(*p).norm() < 1e-12 * size, "{p}");
    }
    let dc = tf.dc_gain().unwrap();
    assert!((tf.at(Complex::new(0.0, 0.0)).re - dc).abs() < 1e-12 * dc.abs());
    // A rate output has a zero at the origin and no static gain.
    let rate = TransferFunction::new(&d, &model, 5.0, Input::SteerTorque, Output::LeanRate).unwrap();
    assert_eq!(rate.dc_gain(), Some(0.0));
    assert!(rate.zeros.contains(&Complex::new(0.0, 0.0)));
}

/// The flag of a non-minimum-phase response against the zeros themselves,
/// and each zero against the numerator, on random designs.
#[test]
fn right_half_plane_zeros_are_exactly_the_zeros_with_positive_real_part() {
    let mut rng = Rng(0x5eed_0003);
    let mut flagged = 0;
    for _ in 0..500 {
        let (d, scale) = random_design(&mut rng);
        let model = d.speed_model().unwrap();
        let v = rng.range(0.0, 10.0) * scale;
        let tf = TransferFunction::new(&d, &model, v, Input::SteerTorque, Output::Steer).unwrap();
        let rhp = tf.right_half_plane_zeros();
        assert_eq!(rhp.len(), tf.zeros.iter().filter(|z| z.re > 0.0).count());
        flagged += usize::from(!rhp.is_empty());
        // Each zero is a root of the numerator to rounding.
        let n = &tf.numerator;
        for z in &tf.zeros {
            let r = whipple_dynamics::response::horner(n, *z).norm();
            let size: f64 = n
                .iter()
                .enumerate()
                .map(|(k, c)| c.abs() * z.norm().powi((n.len() - 1 - k) as i32))
                .sum();
            assert!(r <= 1e-9 * size, "{z}: residual {r:e} of {size:e}");
        }
    }
    assert!(
        flagged > 0,
        "no design had a right-half-plane zero: the check checked nothing"
    );
}

fn rk_reference(plant: &Plant, x0: [f64; 4], force: Option<Forcing>, t_end: f64) -> [f64; 4] {
    use ode_solvers::dop_shared::OutputType;
    use ode_solvers::{Dop853, System, Vector4};
    // ode_solvers has its own nalgebra: plain arrays cross between them.
    #[derive(Clone, Copy)]
    struct Bike {
        a: [[f64; 4]; 4],
        b: [f64; 4],
        force: Option<Forcing>,
    }
    impl System<f64, Vector4<f64>> for Bike {
        fn system(&self, t: f64, x: &Vector4<f64>, dx: &mut Vector4<f64>) {
            let u = self.force.map_or(0.0, |f| f.shape.at(t));
            for i in 0..4 {
                dx[i] = (0..4).map(|j| self.a[i][j] * x[j]).sum::<f64>() + self.b[i] * u;
            }
        }
    }
    let b = match force {
        Some(f) => plant.input_matrix().column(f.input as usize).into_owned(),
        None => SVector::zeros(),
    };
    let a = plant.state_matrix();
    let bike = Bike {
        a: std::array::from_fn(|i| std::array::from_fn(|j| a[(i, j)])),
        b: std::array::from_fn(|i| b[i]),
        force,
    };
    let mut x = Vector4::new(x0[0], x0[1], x0[2], x0[3]);
    // Integrate piece by piece between the switches so the integrator
    // never steps across a discontinuity.
    let mut stops: Vec<f64> = match force.map(|f| f.shape) {
        Some(Shape::Pulse { start, end, .. }) => vec![start, end],
        Some(Shape::Step { start, .. }) => vec![start],
        None => vec![],
    };
    stops.retain(|s| *s > 0.0 && *s < t_end);
    stops.push(t_end);
    let mut t = 0.0;
    for s in stops {
        // Sparse output: the solution at the integrator's own steps, the
        // last exactly at `s` (its dense interpolation is not used).
        let (safety, beta, fac_min, fac_max, h_max, h0) = (0.9, 0.0, 0.333, 6.0, s - t, 0.0);
        let mut solver = Dop853::from_param(
            bike,
            t,
            s,
            s - t,
            x,
            1e-13,
            1e-15,
            safety,
            beta,
            fac_min,
            fac_max,
            h_max,
            h0,
            1_000_000,
            1000,
            OutputType::Sparse,
        );
        solver.integrate().unwrap();
        x = *solver.y_out().last().unwrap();
        t = s;
    }
    [x[0], x[1], x[2], x[3]]
}

#[test]
fn simulations_agree_with_a_dormand_prince_integrator_of_order_8() {
    let mut rng = Rng(0x5eed_0004);
    let mut worst = 0.0f64;
    for case in 0..60 {
        let (d, scale) = random_design(&mut rng);
        let model = d.speed_model().unwrap();
        let plant = Plant::at(&model, rng.range(3.0, 8.0) * scale).unwrap();
        let x0 = [
            rng.range(-0.1, 0.1),
            rng.range(-0.1, 0.1),
            rng.range(-0.5, 0.5),
            rng.range(-0.5, 0.5),
        ];
        let input = if case % 2 == 0 {
            Input::SteerTorque
        } else {
            Input::LeanTorque
        };
        let shape = if case % 3 == 0 {
            Shape::Step {
                amplitude: rng.range(-1.0, 1.0) * scale * scale,
                start: 0.37,
            }
        } else {
            Shape::Pulse {
                amplitude: rng.range(-1.0, 1.0) * scale * scale,
                start: 0.1,
                end: 0.333,
            }
        };
        let force = Some(Forcing { input, shape });
        let sim = simulate(&plant, x0, force, 1.0, 101).unwrap();
        let want = rk_reference(&plant, x0, force, 1.0);
        let got = sim.states.last().unwrap();
        let size = want.iter().map(|x| x.abs()).fold(1e-3, f64::max);
        for k in 0..4 {
            worst = worst.max((got[k] - want[k]).abs() / size);
        }
    }
    assert!(worst < 1e-8, "worst relative difference {worst:e}");
}

#[test]
fn a_mode_started_from_its_eigenvector_follows_its_closed_form() {
    let d = design("benchmark");
    let model = d.speed_model().unwrap();
    for v in [2.0, 5.0, 7.0] {
        let m = &modes(&model, &[v]).unwrap()[0];
        let plant = Plant::at(&model, v).unwrap();
        for x in &m.modes {
            let start = mode_start(&x.eigenvector, 0.01);
            let scale = start[0] / x.eigenvector[0].re.max(1e-300);
            let scale = if x.eigenvector[0].re.abs() > 0.0 {
                scale
            } else {
                start[1] / x.eigenvector[1].re
            };
            let sim = simulate(&plant, start, None, 2.0, 201).unwrap();
            for (t, state) in sim.times.iter().zip(&sim.states) {
                let e = (x.eigenvalue * *t).exp();
                for (k, (value, entry)) in state.iter().zip(&x.eigenvector).enumerate() {
                    let closed = (entry * e).re * scale;
                    let size = start.iter().map(|s| s.abs()).fold(0.0, f64::max)
                        * (x.eigenvalue.re * t).exp().max(1.0)
                        * x.eigenvalue.norm().max(1.0);
                    assert!(
                        (value - closed).abs() <= 1e-10 * size,
                        "{v} {:?} t={t} k={k}",
                        x.name
                    );
                }
            }
        }
    }
}

#[test]
fn the_benchmark_modes_are_those_of_meijaard_et_al_table_2() {
    // Meijaard, Papadopoulos, Ruina & Schwab 2007, Table 2 (eigenvalues of
    // the benchmark at 5 m/s), named as in their figure 3.
    let model = design("benchmark").speed_model().unwrap();
    let m = &modes(&model, &[5.0]).unwrap()[0];
    // The same numbers as model/tests/benchmark.rs.
    let want = [
        (ModeName::Weave, Complex::new(-0.77534188219585, 4.46486771378823)),
        (
            ModeName::Weave,
            Complex::new(-0.77534188219585, -4.46486771378823),
        ),
        (ModeName::Capsize, Complex::new(-0.32286642900409, 0.0)),
        (ModeName::Castor, Complex::new(-14.07838969279822, 0.0)),
    ];
    for (x, (name, z)) in m.modes.iter().zip(want) {
        assert_eq!(x.name, name);
        assert!(
            (x.eigenvalue - z).norm() < 1e-12,
            "{:?}: {} vs {z}",
            x.name,
            x.eigenvalue
        );
    }
    assert_eq!(m.modes[0].kind, Kind::Oscillatory);
    assert!((m.modes[0].frequency_hz - 4.46486771378823 / std::f64::consts::TAU).abs() < 1e-12);
}

#[test]
fn names_agree_with_the_routh_hurwitz_crossings_on_random_designs() {
    let mut rng = Rng(0x5eed_0005);
    let (mut weave_checked, mut capsize_checked) = (0, 0);
    for _ in 0..2000 {
        let (d, _) = random_design(&mut rng);
        let model = d.speed_model().unwrap();
        let h = hurwitz::analyse(&model);
        for (speed, name, kind) in [
            (h.weave_speed(), ModeName::Weave, Kind::Oscillatory),
            (h.capsize_speed(), ModeName::Capsize, Kind::Real),
        ] {
            let Some(v) = speed else { continue };
            let dv = 1e-6 * v.max(1.0);
            let [below, above] = <[_; 2]>::try_from(modes(&model, &[v - dv, v + dv]).unwrap()).unwrap();
            // The root crossing zero there, on either side.
            let crossing = |m: &whipple_dynamics::modes::Modes| {
                *m.modes
                    .iter()
                    .min_by(|a, b| a.eigenvalue.re.abs().total_cmp(&b.eigenvalue.re.abs()))
                    .unwrap()
            };
            let (b, a) = (crossing(&below), crossing(&above));
            // Either named as the crossing says, or not named at all, or (a
            // real crossing below the speed where the weave pair forms, as
            // lean feedback can make) one of the weave's two real roots:
            // the capsize speed is the lowest destabilizing real crossing,
            // whichever mode's root it is.
            for (x, m) in [(b, &below), (a, &above)] {
                let weave_is_real = m
                    .modes
                    .iter()
                    .all(|y| y.name != ModeName::Weave || y.kind == Kind::Real);
                let allowed = x.name == name
                    || x.name == ModeName::Unnamed
                    || (name == ModeName::Capsize && x.name == ModeName::Weave && weave_is_real);
                assert!(allowed, "{name:?} crossing at {v} named {:?}", x.name);
                assert_eq!(x.kind, kind);
            }
            if b.name == name {
                match name {
                    ModeName::Weave => weave_checked += 1,
                    _ => capsize_checked += 1,
                }
            }
        }
    }
    assert!(
        weave_checked > 500 && capsize_checked > 500,
        "{weave_checked} {capsize_checked}"
    );
}

/// A speed, its roots and their names.
type Tracked = (f64, [Complex<f64>; 4], [ModeName; 4]);

/// Brute force: a dense sweep from 0 to `top`. The highest speed whose
/// roots are one pair and two real ones, the lower negative, names them
/// (the pair weave, the lower root castor, the higher capsize); from
/// there, down and up, each speed's roots are matched to the previous
/// speed's by the permutation of least total distance.
fn brute_force_names(model: &whipple_model::system::SpeedModel, top: f64, n: usize) -> Option<Vec<Tracked>> {
    let speeds: Vec<f64> = (0..=n).map(|i| top * i as f64 / n as f64).collect();
    let eig = model.eigenvalue_sweep(&speeds).unwrap();
    let real = |z: Complex<f64>| z.im.abs() <= 1e-10 * z.norm();
    let sorted_reals = |z: &[Complex<f64>; 4]| {
        let mut r: Vec<usize> = (0..4).filter(|&k| real(z[k])).collect();
        r.sort_by(|&a, &b| z[a].re.total_cmp(&z[b].re));
        r
    };
    let anchor = (0..=n).rev().find(|&i| {
        let r = sorted_reals(&eig[i]);
        r.len() == 2 && eig[i][r[0]].re < 0.0
    })?;
    let r = sorted_reals(&eig[anchor]);
    let mut names = vec![[ModeName::Unnamed; 4]; n + 1];
    names[anchor] = [ModeName::Weave; 4];
    names[anchor][r[0]] = ModeName::Castor;
    names[anchor][r[1]] = ModeName::Capsize;
    let perms: Vec<[usize; 4]> = (0..24)
        .map(|mut k| {
            let mut pool = vec![0, 1, 2, 3];
            let mut p = [0; 4];
            for (i, slot) in p.iter_mut().enumerate() {
                let f = (1..=3 - i).product::<usize>();
                *slot = pool.remove(k / f);
                k %= f;
            }
            p
        })
        .collect();
    let step = |from: usize, to: usize, names: &mut Vec<[ModeName; 4]>| {
        let (z, prev) = (&eig[to], &eig[from]);
        let cost = |p: &[usize; 4]| (0..4).map(|k| (z[p[k]] - prev[k]).norm()).sum::<f64>();
        let best = perms.iter().min_by(|a, b| cost(a).total_cmp(&cost(b))).unwrap();
        for k in 0..4 {
            names[to][best[k]] = names[from][k];
        }
    };
    for i in (0..anchor).rev() {
        step(i + 1, i, &mut names);
    }
    for i in anchor + 1..=n {
        step(i - 1, i, &mut names);
    }
    Some((0..=n).map(|i| (speeds[i], eig[i], names[i])).collect())
}

#[test]
fn names_agree_with_a_brute_force_sweep_on_random_designs() {
    let mut rng = Rng(0x5eed_0006);
    let (mut compared, mut named) = (0, 0);
    for _ in 0..200 {
        let (d, scale) = random_design(&mut rng);
        let model = d.speed_model().unwrap();
        let top = 10.0 * scale;
        let Some(brute) = brute_force_names(&model, top, 20_000) else {
            continue;
        };
        let picks: Vec<f64> = brute.iter().step_by(997).map(|b| b.0).collect();
        let mut sorted = picks.clone();
        sorted.sort_by(f64::total_cmp);
        let ours = modes(&model, &sorted).unwrap();
        for m in &ours {
            let b = brute.iter().find(|b| b.0 == m.speed).unwrap();
            for x in &m.modes {
                let k = (0..4)
                    .min_by(|&i, &j| {
                        (b.1[i] - x.eigenvalue)
                            .norm()
                            .total_cmp(&(b.1[j] - x.eigenvalue).norm())
                    })
                    .unwrap();
                compared += 1;
                if x.name != ModeName::Unnamed {
                    named += 1;
                    assert_eq!(x.name, b.2[k], "speed {} eigenvalue {}", m.speed, x.eigenvalue);
                }
            }
        }
    }
    assert!(named > compared / 2, "{named} of {compared} named");
}

/// Names do not depend on the other speeds asked for: in a dense sweep the
/// requested speeds are the whole tracking grid, asked for with only the
/// top speed the uniform grid is; each speed's roots get the same names
/// (and eigenvalues within rounding) either way.
#[test]
fn names_do_not_depend_on_the_other_speeds_asked_for() {
    let mut rng = Rng(0x5eed_0007);
    let mut named = 0;
    for _ in 0..100 {
        let (d, scale) = random_design(&mut rng);
        let model = d.speed_model().unwrap();
        let top = 10.0 * scale;
        let dense: Vec<f64> = (0..=2000).map(|i| top * i as f64 / 2000.0).collect();
        let sweep = modes(&model, &dense).unwrap();
        for i in (0..=2000).step_by(97) {
            let alone = modes(&model, &[dense[i], top]).unwrap()[0];
            for (x, y) in sweep[i].modes.iter().zip(&alone.modes) {
                assert_eq!((x.name, x.kind), (y.name, y.kind), "speed {}", dense[i]);
                assert!((x.eigenvalue - y.eigenvalue).norm() <= 1e-12 * x.eigenvalue.norm().max(1.0));
                named += usize::from(x.name != ModeName::Unnamed);
            }
        }
    }
    assert!(named > 4000, "{named} named");
}
