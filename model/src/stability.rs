//! Stability of the upright, straight-ahead motion: the Routh–Hurwitz
//! criteria against speed (as Appendix B's program prints them), the exact
//! stable speed intervals, and eigenvalues as a cross-check.
//!
//! For `V > 0` every criterion reduces to a polynomial of degree at most two
//! in `x = V^2` (Chapter V): `A = a0`, `B/V = b1`, `C = c0 + c2 x`,
//! `D/V = d1 + d3 x`, `E = e0 + e2 x`, `(BC - AD)/V = v1 + v3 x` (4.6) and
//! `(BCD - AD^2 - EB^2)/V^2 = r0 + r2 x + r4 x^2` (4.7a). The stable speeds
//! are where all seven are positive: an intersection of sets bounded by
//! closed-form roots.

use crate::generated::{Coefficients, MatrixCoefficients};
use nalgebra::{Matrix2, SMatrix};

/// A complex eigenvalue.
pub type Complex = nalgebra::Complex<f64>;

/// The first-order system matrix, state `[chi_r, psi, chi_r', psi']`.
pub type StateMatrix = SMatrix<f64, 4, 4>;

/// Names of the criteria, as the thesis's program prints them.
pub const CRITERIA: [&str; 7] = ["A", "B", "C", "D", "E", "6", "7"];

/// Each criterion as a polynomial in `x = V^2` (coefficients of `x^0, x^1, x^2`).
pub fn criterion_polynomials(c: &Coefficients) -> [[f64; 3]; 7] {
    let (k, r) = (&c.velocity, &c.routh);
    [
        [k.a0, 0.0, 0.0],
        [k.b1, 0.0, 0.0],
        [k.c0, k.c2, 0.0],
        [k.d1, k.d3, 0.0],
        [k.e0, k.e2, 0.0],
        [r.v1, r.v3, 0.0],
        [r.r0, r.r2, r.r4],
    ]
}

/// The printed values of the criteria at speed `v` (base units): `A`, `B`,
/// `C`, `D`, `E`, `BC - AD`, and `(BCD - AD^2 - EB^2)/V^2` (the program's
/// ROUTH6 and ROUTH7).
pub fn criteria(c: &Coefficients, v: f64) -> [f64; 7] {
    let x = v * v;
    let p = criterion_polynomials(c);
    let q = |i: usize| p[i][0] + x * (p[i][1] + x * p[i][2]);
    [q(0), q(1) * v, q(2), q(3) * v, q(4), q(5) * v, q(6)]
}

/// Which criteria are violated (value `<= 0`, as the program tests).
pub fn violated(values: &[f64; 7]) -> [bool; 7] {
    values.map(|x| x <= 0.0)
}

/// Roots in `(0, inf)` of `p0 + p1 x + p2 x^2`, ascending.
pub fn positive_roots(p: [f64; 3]) -> Vec<f64> {
    let [c, b, a] = p;
    let mut roots = Vec::new();
    if a != 0.0 {
        let disc = b * b - 4.0 * a * c;
        if disc >= 0.0 {
            // Cancellation-free form.
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            if q != 0.0 {
                roots.push(q / a);
                roots.push(c / q);
            } else {
                roots.push(0.0);
            }
        }
    } else if b != 0.0 {
        roots.push(-c / b);
    }
    roots.retain(|&x| x > 0.0 && x.is_finite());
    roots.sort_by(f64::total_cmp);
    roots.dedup();
    roots
}

/// A speed interval `[low, high)`, `high = None` when unbounded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub low: f64,
    /// Upper end, or unbounded.
    pub high: Option<f64>,
}

/// Where a polynomial in `x` is positive for `x > 0`, as `x` intervals.
fn positive_set(p: [f64; 3]) -> Vec<(f64, f64)> {
    let roots = positive_roots(p);
    let mut cuts = vec![0.0];
    cuts.extend(&roots);
    cuts.push(f64::INFINITY);
    let value = |x: f64| p[0] + x * (p[1] + x * p[2]);
    let mut out: Vec<(f64, f64)> = Vec::new();
    for w in cuts.windows(2) {
        let mid = if w[1].is_infinite() {
            w[0] * 2.0 + 1.0
        } else {
            0.5 * (w[0] + w[1])
        };
        if value(mid) > 0.0 {
            match out.last_mut() {
                Some(last) if last.1 == w[0] => last.1 = w[1],
                _ => out.push((w[0], w[1])),
            }
        }
    }
    out
}

fn intersect(a: &[(f64, f64)], b: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for &(a0, a1) in a {
        for &(b0, b1) in b {
            let (lo, hi) = (a0.max(b0), a1.min(b1));
            if lo < hi {
                out.push((lo, hi));
            }
        }
    }
    out
}

/// A criterion's polynomial with every coefficient that is zero up to the
/// rounding of the products it is made of (`scale`) set to exactly zero.
fn clean(p: [f64; 3], scale: [f64; 3]) -> [f64; 3] {
    let mut out = p;
    for (x, s) in out.iter_mut().zip(scale) {
        if x.abs() <= 64.0 * f64::EPSILON * s {
            *x = 0.0;
        }
    }
    out
}

/// Magnitudes of the products each criterion's coefficients are sums of,
/// for deciding that a coefficient is zero up to rounding. Only `E`, which
/// the thesis shows vanishes identically for the primitive bicycles, gets a
/// rounding allowance; every other criterion must be exactly zero.
fn scales(c: &Coefficients) -> [[f64; 3]; 7] {
    let m = &c.matrices;
    let abs = |a: [[f64; 2]; 2]| a.map(|r| r.map(f64::abs));
    let (k0, k2) = (abs(m.k0), abs(m.k2));
    let mut s = [[0.0; 3]; 7];
    s[4] = [
        k0[0][0] * k0[1][1] + k0[0][1] * k0[1][0],
        k0[0][0] * k2[1][1] + k0[1][0] * k2[0][1],
        0.0,
    ];
    s
}

/// Grid speeds of the eigenvalue cross-check, besides one per interval and gap.
const GRID: usize = 40;

/// The result of [`analyse`].
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The generated coefficients.
    pub coefficients: Coefficients,
    /// Criteria that vanish for every speed (the bicycle is then never
    /// asymptotically stable).
    pub identically_zero: Vec<&'static str>,
    /// Exact stable intervals of the speed, base units.
    pub intervals: Vec<Interval>,
    /// Eigenvalue check of each interval and gap: (speed, all real parts
    /// negative, agrees with the criteria).
    pub cross_check: Vec<(f64, bool, bool)>,
}

impl Analysis {
    /// Whether the eigenvalues agreed with the criteria at every sample.
    pub fn eigenvalues_agree(&self) -> bool {
        self.cross_check.iter().all(|c| c.2)
    }
}

/// The exact stable intervals and what they were computed from.
#[derive(Clone, Debug, PartialEq)]
pub struct Intervals {
    /// Criteria that vanish for every speed.
    pub identically_zero: Vec<&'static str>,
    /// Stable speed intervals, base units.
    pub intervals: Vec<Interval>,
    /// The criteria as polynomials in `V^2`, rounding zeros cleaned.
    pub polynomials: [[f64; 3]; 7],
}

/// Stable speed intervals in closed form: the intersection of the sets
/// where each criterion's polynomial in `V^2` is positive.
pub fn stable_intervals(c: &Coefficients) -> Intervals {
    let sc = scales(c);
    let mut polys = criterion_polynomials(c);
    for (p, s) in polys.iter_mut().zip(sc) {
        *p = clean(*p, s);
    }
    let identically_zero: Vec<&'static str> = polys
        .iter()
        .zip(CRITERIA)
        .filter(|(p, _)| **p == [0.0; 3])
        .map(|(_, n)| n)
        .collect();
    let mut set = vec![(0.0, f64::INFINITY)];
    if !identically_zero.is_empty() {
        set.clear();
    }
    for p in polys {
        if set.is_empty() {
            break;
        }
        set = intersect(&set, &positive_set(p));
    }
    let intervals = set
        .iter()
        .map(|&(lo, hi)| Interval {
            low: lo.sqrt(),
            high: hi.is_finite().then(|| hi.sqrt()),
        })
        .collect();
    Intervals {
        identically_zero,
        intervals,
        polynomials: polys,
    }
}

/// Stable speed intervals in closed form, cross-checked against eigenvalues.
pub fn analyse(c: Coefficients) -> Result<Analysis, StabilityError> {
    let Intervals {
        identically_zero,
        intervals,
        polynomials: polys,
    } = stable_intervals(&c);
    // Sample inside every interval and every gap between them.
    let mut samples = Vec::new();
    let mut edges = vec![0.0];
    for iv in &intervals {
        edges.push(iv.low);
        edges.push(iv.high.unwrap_or(f64::INFINITY));
    }
    edges.push(f64::INFINITY);
    for w in edges.windows(2) {
        if w[0] >= w[1] {
            continue;
        }
        let v = if w[1].is_infinite() {
            w[0] * 1.5 + 1.0
        } else {
            0.5 * (w[0] + w[1])
        };
        if v > 0.0 {
            samples.push(v);
        }
    }
    // And a uniform grid up to twice the largest root of any criterion,
    // skipping points too close to an interval end to decide by rounding.
    let top = polys
        .iter()
        .flat_map(|p| positive_roots(*p))
        .fold(0.0f64, f64::max)
        .sqrt();
    let top = if top > 0.0 { 2.0 * top } else { 1.0 };
    for i in 1..=GRID {
        let v = top * i as f64 / GRID as f64;
        let near = intervals.iter().any(|iv| {
            let close = |x: f64| (v - x).abs() <= 1e-6 * x.max(1e-300);
            close(iv.low) || iv.high.is_some_and(close)
        });
        if !near {
            samples.push(v);
        }
    }
    let mut cross_check = Vec::new();
    for v in samples {
        let inside = intervals
            .iter()
            .any(|iv| v > iv.low && iv.high.is_none_or(|h| v < h));
        let eig = eigenvalues(&c, v)?;
        // A real part within rounding of zero is not negative: with E
        // identically zero the exact zero eigenvalue computes as +-1e-17.
        let size = eig.iter().map(|z| z.norm()).fold(1.0, f64::max);
        let stable = eig.iter().all(|z| z.re < -1e-9 * size);
        cross_check.push((v, stable, stable == inside));
    }
    Ok(Analysis {
        coefficients: c,
        identically_zero,
        intervals,
        cross_check,
    })
}

/// What can go wrong numerically.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StabilityError {
    /// The mass matrix is singular, so there is no first-order system.
    #[error(
        "the mass matrix is singular (det M = {0}): the parameters do not describe a bicycle with inertia"
    )]
    SingularMass(f64),
}

/// The 4x4 system matrix at speed `v`: `[[0, I], [-M^-1 K, -M^-1 C]]`.
pub fn state_matrix(m: &MatrixCoefficients, v: f64) -> Result<StateMatrix, StabilityError> {
    let mm = Matrix2::from_fn(|i, j| m.m[i][j]);
    let c = Matrix2::from_fn(|i, j| m.c1[i][j] * v);
    let k = Matrix2::from_fn(|i, j| m.k0[i][j] + m.k2[i][j] * v * v);
    let det = mm.determinant();
    let inv = mm
        .try_inverse()
        .filter(|_| det != 0.0)
        .ok_or(StabilityError::SingularMass(det))?;
    let (a, b) = (-inv * k, -inv * c);
    let mut s = StateMatrix::zeros();
    s[(0, 2)] = 1.0;
    s[(1, 3)] = 1.0;
    for i in 0..2 {
        for j in 0..2 {
            s[(2 + i, j)] = a[(i, j)];
            s[(2 + i, 2 + j)] = b[(i, j)];
        }
    }
    Ok(s)
}

/// The characteristic coefficients `[A, B, C, D, E]` at speed `v`.
pub fn characteristic(c: &Coefficients, v: f64) -> [f64; 5] {
    let k = &c.velocity;
    let x = v * v;
    [
        k.a0,
        k.b1 * v,
        k.c0 + k.c2 * x,
        (k.d1 + k.d3 * x) * v,
        k.e0 + k.e2 * x,
    ]
}

/// Eigenvalues at speed `v` from the 4x4 system (nalgebra), each polished by
/// Newton steps on the characteristic polynomial; sorted by real, then
/// imaginary part.
pub fn eigenvalues(c: &Coefficients, v: f64) -> Result<[Complex; 4], StabilityError> {
    let s = state_matrix(&c.matrices, v)?;
    let raw = s.complex_eigenvalues();
    let p = characteristic(c, v);
    let mut out = [Complex::new(0.0, 0.0); 4];
    for (slot, z) in out.iter_mut().zip(raw.iter()) {
        *slot = polish(&p, *z);
    }
    out.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    Ok(out)
}

/// Newton's method on `p` from `z`, keeping each step only while it
/// reduces `|p|` (one polynomial evaluation per step).
fn polish(p: &[f64; 5], mut z: Complex) -> Complex {
    let eval = |z: Complex| {
        let mut f = Complex::new(p[0], 0.0);
        let mut df = Complex::new(0.0, 0.0);
        for &c in &p[1..] {
            df = df * z + f;
            f = f * z + c;
        }
        (f, df)
    };
    let (mut f, mut df) = eval(z);
    for _ in 0..3 {
        if df.norm_sqr() == 0.0 {
            break;
        }
        let next = z - f / df;
        let (fn_, dfn) = eval(next);
        if fn_.norm_sqr() >= f.norm_sqr() {
            break;
        }
        (z, f, df) = (next, fn_, dfn);
    }
    if z.im.abs() <= 1e-12 * z.re.abs().max(1e-300) {
        z.im = 0.0;
    }
    z
}

/// The weave speed: the lowest positive speed where `(4.7a)` changes sign
/// (a complex pair crosses the imaginary axis). Base units.
pub fn weave_speed(c: &Coefficients) -> Option<f64> {
    let r = &c.routh;
    positive_roots([r.r0, r.r2, r.r4]).first().map(|x| x.sqrt())
}

/// The capsize speed: the positive speed where `E` changes sign (a real
/// eigenvalue crosses zero). Base units.
pub fn capsize_speed(c: &Coefficients) -> Option<f64> {
    let k = &c.velocity;
    positive_roots([k.e0, k.e2, 0.0]).first().map(|x| x.sqrt())
}
