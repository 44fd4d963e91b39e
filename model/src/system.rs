//! The lean and steer equations of any generated model as polynomials in
//! the speed `V`: `M(V) q'' + C(V) q' + K(V) q = f` with `q = (chi_r, psi)`,
//! and the characteristic polynomial `A s^4 + B s^3 + C s^2 + D s + E` with
//! `A`..`E` polynomials in `V`. Everything numeric (stable intervals,
//! crossings, eigenvalues) works on this one model-independent form, built
//! from the `by_speed` accessors of a generated module.

use crate::generated::{augmented, basic};
use crate::quartic;
use arrayvec::ArrayVec;
use nalgebra::{Matrix2, SMatrix};

/// Coefficients of a polynomial in `V`, ascending powers `V^0..V^6`.
pub type SpeedPolynomial = [f64; SPEED_TERMS];

/// The number of coefficients of a [`SpeedPolynomial`]: every generated
/// module's `SPEED_TERMS`.
pub const SPEED_TERMS: usize = 7;

/// Highest power of `V` in a matrix entry, plus one.
pub const MATRIX_TERMS: usize = 3;

/// The highest power of `V` each characteristic coefficient `A`..`E` can
/// have, in any model: `A = det M` is constant, each later coefficient
/// takes one more factor of `C` (linear in `V`) or `K` (quadratic), and
/// `E = det K` is quartic. Reports list every power up to these, zeros too.
pub const CHARACTERISTIC_DEGREES: [usize; 5] = [0, 1, 2, 3, 4];

/// The highest power of `V` in the Routh–Hurwitz quantities `BC - AD` and
/// `BCD - AD^2 - EB^2`, from [`CHARACTERISTIC_DEGREES`].
pub const ROUTH_DEGREES: [usize; 2] = [3, 6];

/// A 2x2 matrix, rows (lean, steer), columns (chi_r, psi).
pub type Matrix = [[f64; 2]; 2];

/// A complex eigenvalue.
pub type Complex = nalgebra::Complex<f64>;

/// The first-order system matrix, state `[chi_r, psi, chi_r', psi']`.
pub type StateMatrix = SMatrix<f64, 4, 4>;

/// A coefficient of a model that is NaN or infinite.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the {what} is not finite ({value}): the parameters overflow the arithmetic")]
pub struct NonFiniteCoefficient {
    /// Which coefficient.
    pub what: String,
    /// Its value.
    pub value: f64,
}

/// What can go wrong numerically.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SystemError {
    /// The mass matrix is singular, so there is no first-order system.
    #[error(
        "the mass matrix is singular (det M = {0}): the parameters do not describe a bicycle with inertia"
    )]
    SingularMass(f64),
    /// A coefficient of the model is NaN or infinite.
    #[error(transparent)]
    NonFiniteModel(#[from] NonFiniteCoefficient),
    /// No eigenvalue method converged (it never happened in the tests).
    #[error("speed {speed}: the eigenvalue iteration did not converge")]
    NoConvergence {
        /// The speed, base units.
        speed: f64,
    },
    /// The speed, or the system at that speed, is not finite.
    #[error(
        "speed {speed}: the system matrix is not finite there (the speed is too large for these parameters)"
    )]
    NonFiniteAtSpeed {
        /// The speed, base units.
        speed: f64,
    },
}

/// The eigenvalues of `s` by a Schur decomposition with a bounded number of
/// iterations, retried on `D s D^-1` for a diagonal `D` (the same
/// eigenvalues by a different iteration path); `None` if neither converges.
pub fn schur_eigenvalues(s: &StateMatrix) -> Option<[Complex; 4]> {
    let scaled = {
        let d = nalgebra::Vector4::new(1.0, 2.0, 3.0, 5.0);
        StateMatrix::from_fn(|i, j| s[(i, j)] * d[i] / d[j])
    };
    for m in [*s, scaled] {
        if let Some(schur) = nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 4000) {
            let z = schur.complex_eigenvalues();
            return Some([z[0], z[1], z[2], z[3]]);
        }
    }
    None
}

/// `det M`; [`SystemError::SingularMass`] if it is zero or not finite
/// (no inverse then).
#[inline]
pub fn mass_determinant(m: Matrix) -> Result<f64, SystemError> {
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    if det == 0.0 || !det.is_finite() {
        return Err(SystemError::SingularMass(det));
    }
    Ok(det)
}

/// `M^-1` by the adjugate over [`mass_determinant`].
pub fn mass_inverse(m: Matrix) -> Result<Matrix2<f64>, SystemError> {
    let det = mass_determinant(m)?;
    Ok(Matrix2::new(m[1][1], -m[0][1], -m[1][0], m[0][0]) / det)
}

/// The first-order form of `M q'' + C q' + K q = 0` with state `[q, q']`:
/// `[[0, I], [-M^-1 K, -M^-1 C]]`, whatever the coordinates of `q` (Hand's
/// or the benchmark's); [`SystemError::SingularMass`] as [`mass_inverse`].
pub fn first_order(m: Matrix, c: Matrix, k: Matrix) -> Result<StateMatrix, SystemError> {
    let inv = mass_inverse(m)?;
    let mat = |a: Matrix| Matrix2::new(a[0][0], a[0][1], a[1][0], a[1][1]);
    let (a, b) = (-inv * mat(k), -inv * mat(c));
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

/// A linear bicycle model as polynomials in the speed. Every coefficient
/// is finite (checked when it is made).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedModel {
    matrices: [[Matrix; MATRIX_TERMS]; 3],
    characteristic: [SpeedPolynomial; 5],
    hurwitz: [SpeedPolynomial; 2],
}

/// `sum_k p[k] v^k`.
pub fn eval(p: &[f64], v: f64) -> f64 {
    p.iter().rev().fold(0.0, |acc, &c| acc * v + c)
}

/// A generated module's coefficients as dense polynomials in the speed:
/// its `MatrixCoefficients::by_speed`, `VelocityCoefficients::by_speed` and
/// `RouthCoefficients::by_speed` (or their error bounds, the same way).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedCoefficients {
    /// `[M, C, K][k]`.
    pub matrices: [[Matrix; MATRIX_TERMS]; 3],
    /// `[A, B, C, D, E]`.
    pub characteristic: [SpeedPolynomial; 5],
    /// `[BC - AD, BCD - AD^2 - B^2 E]`.
    pub hurwitz: [SpeedPolynomial; 2],
}

/// The structure every model has (M constant, C at most linear, K at most
/// quadratic in V: then A..E and the Hurwitz determinants fit a
/// SpeedPolynomial), and finite coefficients.
fn check(
    matrices: &[[Matrix; MATRIX_TERMS]; 3],
    characteristic: &[SpeedPolynomial; 5],
) -> Result<(), NonFiniteCoefficient> {
    let nonzero = |b: &Matrix| b.as_flattened().iter().any(|x| *x != 0.0);
    assert!(
        !nonzero(&matrices[0][1]) && !nonzero(&matrices[0][2]) && !nonzero(&matrices[1][2]),
        "a speed model needs M constant and C at most linear in V"
    );
    // One pass first: x * 0 is 0 for every finite x and NaN otherwise,
    // and the sum does not overflow.
    let values = matrices.as_flattened().as_flattened().as_flattened();
    let probe: f64 = values
        .iter()
        .chain(characteristic.as_flattened())
        .fold(0.0, |acc, x| acc + x * 0.0);
    if probe == 0.0 {
        return Ok(());
    }
    for (name, m) in ["mass", "damping", "stiffness"].iter().zip(matrices) {
        for (k, block) in m.iter().enumerate() {
            if let Some(&x) = block.iter().flatten().find(|x| !x.is_finite()) {
                return Err(NonFiniteCoefficient {
                    what: format!("{name} matrix (coefficient of V^{k})"),
                    value: x,
                });
            }
        }
    }
    for (letter, p) in ["A", "B", "C", "D", "E"].iter().zip(characteristic) {
        if let Some(&x) = p.iter().find(|x| !x.is_finite()) {
            return Err(NonFiniteCoefficient {
                what: format!("characteristic coefficient {letter}"),
                value: x,
            });
        }
    }
    Ok(())
}

/// Finite Hurwitz determinants (checked before cleaning: an infinite value
/// has an infinite bound).
fn check_hurwitz(hurwitz: &[SpeedPolynomial; 2]) -> Result<(), NonFiniteCoefficient> {
    for (name, p) in ["BC - AD (4.6)", "BCD - AD^2 - B^2 E (4.7a)"].iter().zip(hurwitz) {
        if let Some(&x) = p.iter().find(|x| !x.is_finite()) {
            return Err(NonFiniteCoefficient {
                what: format!("Hurwitz determinant {name}"),
                value: x,
            });
        }
    }
    Ok(())
}

/// Sets every coefficient within its bound of zero to zero.
fn clean<const N: usize>(polys: &mut [SpeedPolynomial; N], bounds: &[SpeedPolynomial; N]) {
    for (p, b) in polys.iter_mut().zip(bounds) {
        for (c, e) in p.iter_mut().zip(b) {
            if c.abs() <= *e {
                *c = 0.0;
            }
        }
    }
}

/// Rounding allowance of a sum of products, per unit of the products'
/// magnitudes (the generated arithmetic factors and regroups them).
const ARITHMETIC: f64 = 64.0 * f64::EPSILON;

/// A value with its magnitude (sum of the absolute terms it is made of)
/// and a bound on its propagated error.
#[derive(Clone, Copy, Default)]
struct Bounded {
    v: f64,
    mag: f64,
    err: f64,
}

impl Bounded {
    fn add_product(&mut self, x: Bounded, y: Bounded, sign: f64) {
        self.v += sign * x.v * y.v;
        self.mag += x.mag * y.mag;
        self.err += x.v.abs() * y.err + y.v.abs() * x.err + x.err * y.err;
    }

    /// The bound on the error of a coefficient computed as this sum.
    fn bound(&self) -> f64 {
        self.err + ARITHMETIC * self.mag
    }
}

/// Error bounds of `A..E` as `det(M s^2 + C s + K)` from the rounding of
/// the determinant's arithmetic (the entries taken as exact).
fn characteristic_bounds(matrices: &[[Matrix; MATRIX_TERMS]; 3]) -> [SpeedPolynomial; 5] {
    // The nonzero terms of P_ij: (power of s, power of V, value).
    let entry = |i: usize, j: usize| -> ArrayVec<(usize, usize, Bounded), 9> {
        let mut t = ArrayVec::new();
        for (m, s_power) in [(0, 2), (1, 1), (2, 0)] {
            for (k, block) in matrices[m].iter().enumerate() {
                let v = block[i][j];
                if v != 0.0 {
                    t.push((
                        s_power,
                        k,
                        Bounded {
                            v,
                            mag: v.abs(),
                            err: 0.0,
                        },
                    ));
                }
            }
        }
        t
    };
    let (p00, p01, p10, p11) = (entry(0, 0), entry(0, 1), entry(1, 0), entry(1, 1));
    let mut det = [[Bounded::default(); SPEED_TERMS]; 5];
    for (x, y, sign) in [(&p00, &p11, 1.0), (&p01, &p10, -1.0)] {
        for &(a, b, u) in x {
            for &(c, d, w) in y {
                det[a + c][b + d].add_product(u, w, sign);
            }
        }
    }
    // The coefficient of s^n is letter 4 - n.
    std::array::from_fn(|letter| std::array::from_fn(|k| det[4 - letter][k].bound()))
}

/// The Hurwitz determinants of `a` (A..E with `bounds`) and their bounds.
fn hurwitz_with_bounds(
    a: &[SpeedPolynomial; 5],
    bounds: &[SpeedPolynomial; 5],
) -> ([SpeedPolynomial; 2], [SpeedPolynomial; 2]) {
    type Poly = [Bounded; SPEED_TERMS];
    let lift = |p: &SpeedPolynomial, e: &SpeedPolynomial| -> Poly {
        std::array::from_fn(|k| Bounded {
            v: p[k],
            mag: p[k].abs(),
            err: e[k],
        })
    };
    let terms = |p: &Poly| {
        p.iter()
            .rposition(|c| c.v != 0.0 || c.err != 0.0)
            .map_or(0, |k| k + 1)
    };
    // sum of sign * x * y over the pairs, as one bounded polynomial.
    let combine = |pairs: &[(&Poly, &Poly, f64)]| -> Poly {
        let mut out = [Bounded::default(); SPEED_TERMS];
        for &(x, y, sign) in pairs {
            for i in 0..terms(x) {
                for j in 0..terms(y) {
                    out[(i + j).min(SPEED_TERMS - 1)].add_product(x[i], y[j], sign);
                }
            }
        }
        out
    };
    let p: [Poly; 5] = std::array::from_fn(|i| lift(&a[i], &bounds[i]));
    let d2 = combine(&[(&p[1], &p[2], 1.0), (&p[0], &p[3], -1.0)]);
    // As factors of the next products, with their whole bounds as errors.
    let rebound = |q: Poly| -> Poly { q.map(|c| Bounded { err: c.bound(), ..c }) };
    let bb = rebound(combine(&[(&p[1], &p[1], 1.0)]));
    let d3 = combine(&[(&rebound(d2), &p[3], 1.0), (&bb, &p[4], -1.0)]);
    let values = [d2.map(|c| c.v), d3.map(|c| c.v)];
    let errs = [d2.map(|c| c.bound()), d3.map(|c| c.bound())];
    (values, errs)
}

impl SpeedModel {
    /// From the `by_speed` forms of a generated module's coefficients:
    /// `MatrixCoefficients::by_speed` and `VelocityCoefficients::by_speed`.
    /// Every coefficient must be finite. The Hurwitz determinants are
    /// computed from `A..E`; coefficients within the rounding of the
    /// determinant's own arithmetic of zero are set to zero (the primitive
    /// bicycles' `E`). [`SpeedModel::from_generated`] also knows the
    /// rounding of the generated arithmetic.
    ///
    /// # Panics
    /// If `M` depends on the speed or `C` has a `V^2` term: no derivation
    /// of these models yields that, and the characteristic coefficients
    /// would not fit a [`SpeedPolynomial`].
    pub fn new(
        matrices: [[Matrix; MATRIX_TERMS]; 3],
        characteristic: [SpeedPolynomial; 5],
    ) -> Result<SpeedModel, NonFiniteCoefficient> {
        check(&matrices, &characteristic)?;
        let mut characteristic = characteristic;
        let bounds = characteristic_bounds(&matrices);
        clean(&mut characteristic, &bounds);
        let (mut hurwitz, hurwitz_bounds) = hurwitz_with_bounds(&characteristic, &bounds);
        check_hurwitz(&hurwitz)?;
        clean(&mut hurwitz, &hurwitz_bounds);
        Ok(SpeedModel {
            matrices,
            characteristic,
            hurwitz,
        })
    }

    /// From a generated module's coefficients and their rounding-error
    /// bounds, each in `by_speed` form: every characteristic coefficient
    /// and Hurwitz coefficient within its bound of zero is set to zero.
    /// That is how an exact zero the arithmetic only approximates (the
    /// primitive bicycles' `E`, the `e0` of a bicycle with no trail and no
    /// front offset) stays zero, instead of putting a root at a
    /// meaningless speed. `a_priori` are the cheap, loose bounds
    /// (`coefficient_error_bounds_a_priori`): where every nonzero
    /// coefficient is above them, nothing can be zero to rounding and the
    /// tight running bounds (`running`, from `coefficient_error_bounds`)
    /// are not computed.
    ///
    /// # Panics
    /// As [`SpeedModel::new`].
    pub fn from_generated(
        values: &SpeedCoefficients,
        a_priori: &SpeedCoefficients,
        running: impl FnOnce() -> SpeedCoefficients,
    ) -> Result<SpeedModel, NonFiniteCoefficient> {
        check(&values.matrices, &values.characteristic)?;
        check_hurwitz(&values.hurwitz)?;
        let (mut characteristic, mut hurwitz) = (values.characteristic, values.hurwitz);
        let suspect = |polys: &[SpeedPolynomial], bounds: &[SpeedPolynomial]| {
            polys
                .as_flattened()
                .iter()
                .zip(bounds.as_flattened())
                .any(|(c, b)| *c != 0.0 && c.abs() <= *b)
        };
        if suspect(&characteristic, &a_priori.characteristic) || suspect(&hurwitz, &a_priori.hurwitz) {
            let bounds = running();
            clean(&mut characteristic, &bounds.characteristic);
            clean(&mut hurwitz, &bounds.hurwitz);
        }
        Ok(SpeedModel {
            matrices: values.matrices,
            characteristic,
            hurwitz,
        })
    }

    /// `[M, C, K][k]`: the coefficient of `V^k` in each matrix.
    pub fn matrices(&self) -> &[[Matrix; MATRIX_TERMS]; 3] {
        &self.matrices
    }

    /// `[A, B, C, D, E]`, each a polynomial in `V`.
    pub fn characteristic(&self) -> &[SpeedPolynomial; 5] {
        &self.characteristic
    }

    /// The seven criteria as polynomials in `V`: `A`, `B`, `C`, `D`, `E`,
    /// `BC - AD`, `BCD - AD^2 - B^2 E`.
    pub fn criteria_polynomials(&self) -> [SpeedPolynomial; 7] {
        let [a, b, c, d, e] = self.characteristic;
        let [d2, d3] = self.hurwitz;
        [a, b, c, d, e, d2, d3]
    }

    /// The basic bicycle's generated coefficients.
    pub fn basic(c: &basic::Coefficients) -> Result<SpeedModel, NonFiniteCoefficient> {
        SpeedModel::new(c.matrices.by_speed(), c.velocity.by_speed())
    }

    /// The augmented bicycle's generated coefficients.
    pub fn augmented(c: &augmented::Coefficients) -> Result<SpeedModel, NonFiniteCoefficient> {
        SpeedModel::new(c.matrices.by_speed(), c.velocity.by_speed())
    }

    /// The basic bicycle at `p`, its coefficients' rounding bounded (see
    /// [`SpeedModel::from_generated`]).
    pub fn basic_at(p: &basic::Parameters) -> Result<SpeedModel, NonFiniteCoefficient> {
        let by_speed = |c: basic::Coefficients| SpeedCoefficients {
            matrices: c.matrices.by_speed(),
            characteristic: c.velocity.by_speed(),
            hurwitz: c.routh.by_speed(),
        };
        SpeedModel::from_generated(
            &by_speed(basic::coefficients(p)),
            &by_speed(basic::coefficient_error_bounds_a_priori(p)),
            || by_speed(basic::coefficient_error_bounds(p)),
        )
    }

    /// The augmented bicycle at `p`, its coefficients' rounding bounded
    /// (see [`SpeedModel::from_generated`]).
    pub fn augmented_at(p: &augmented::Parameters) -> Result<SpeedModel, NonFiniteCoefficient> {
        let by_speed = |c: augmented::Coefficients| SpeedCoefficients {
            matrices: c.matrices.by_speed(),
            characteristic: c.velocity.by_speed(),
            hurwitz: c.routh.by_speed(),
        };
        SpeedModel::from_generated(
            &by_speed(augmented::coefficients(p)),
            &by_speed(augmented::coefficient_error_bounds_a_priori(p)),
            || by_speed(augmented::coefficient_error_bounds(p)),
        )
    }

    /// `M`, `C`, `K` at speed `v`.
    pub fn matrices_at(&self, v: f64) -> [Matrix; 3] {
        self.matrices.map(|powers| {
            let mut out = [[0.0; 2]; 2];
            for block in powers.iter().rev() {
                for i in 0..2 {
                    for j in 0..2 {
                        out[i][j] = out[i][j] * v + block[i][j];
                    }
                }
            }
            out
        })
    }

    /// `[A, B, C, D, E]` at speed `v`.
    pub fn characteristic_at(&self, v: f64) -> [f64; 5] {
        self.characteristic.map(|p| eval(&p, v))
    }

    /// The Hurwitz determinants `BC - AD` (4.6) and `BCD - AD^2 - B^2 E`
    /// (4.7a) as polynomials in `V`.
    pub fn hurwitz(&self) -> &[SpeedPolynomial; 2] {
        &self.hurwitz
    }

    /// The first-order system matrix at speed `v`: `[[0, I], [-M^-1 K, -M^-1 C]]`
    /// ([`first_order`]).
    pub fn state_matrix(&self, v: f64) -> Result<StateMatrix, SystemError> {
        let [m, c, k] = self.matrices_at(v);
        let s = first_order(m, c, k)?;
        if s.iter().any(|x| !x.is_finite()) {
            return Err(SystemError::NonFiniteAtSpeed { speed: v });
        }
        Ok(s)
    }

    /// Eigenvalues at speed `v` from the 4x4 system matrix (nalgebra's
    /// Schur decomposition), each polished by Newton steps on the
    /// characteristic polynomial; sorted by real, then imaginary part. The
    /// reference path, independent of the closed-form one. nalgebra's
    /// unbounded iteration does not converge for some finite matrices, so
    /// the iteration is bounded, retried on a similar (diagonally scaled)
    /// matrix, and as a last resort replaced by the Aberth iteration on the
    /// characteristic polynomial.
    pub fn eigenvalues_general(&self, v: f64) -> Result<[Complex; 4], SystemError> {
        let s = self.state_matrix(v)?;
        let p = self.characteristic_at(v);
        let Some(raw) = schur_eigenvalues(&s) else {
            return quartic::aberth(&p).ok_or(SystemError::NoConvergence { speed: v });
        };
        let mut out = [Complex::new(0.0, 0.0); 4];
        for (slot, z) in out.iter_mut().zip(raw) {
            let z = quartic::polish(&p, z);
            *slot = if z.im.abs() <= 1e-12 * z.re.abs().max(1e-300) {
                Complex::new(z.re, 0.0)
            } else {
                z
            };
        }
        out.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        Ok(out)
    }

    /// Eigenvalues at each of `speeds`, as [`SpeedModel::eigenvalues`] gives
    /// them, faster along a sweep: each speed starts Newton's method from
    /// the line through the previous two speeds' eigenvalues, and falls back
    /// to the closed form (then the matrix route) where that cannot vouch for
    /// the result.
    pub fn eigenvalue_sweep(&self, speeds: &[f64]) -> Result<Vec<[Complex; 4]>, SystemError> {
        let mut out: Vec<[Complex; 4]> = Vec::with_capacity(speeds.len());
        for (k, &v) in speeds.iter().enumerate() {
            // From the line through the previous two speeds' eigenvalues
            // (Newton then needs a step fewer), or from the previous ones.
            let start = match (k.checked_sub(2), out.last()) {
                (Some(j), Some(previous)) if speeds[j] != speeds[k - 1] => {
                    let t = (v - speeds[k - 1]) / (speeds[k - 1] - speeds[j]);
                    Some(std::array::from_fn(|i| {
                        previous[i] + (previous[i] - out[j][i]) * t
                    }))
                }
                (_, previous) => previous.copied(),
            };
            let tracked = match start {
                Some(start) if v.is_finite() => quartic::refine(&self.characteristic_at(v), &start),
                _ => None,
            };
            out.push(match tracked {
                Some(z) => z,
                None => self.eigenvalues(v)?,
            });
        }
        Ok(out)
    }

    /// Eigenvalues at speed `v`, sorted by real, then imaginary part: the
    /// characteristic quartic in closed form with Newton polishing, or
    /// [`SpeedModel::eigenvalues_general`] where its roots cluster.
    pub fn eigenvalues(&self, v: f64) -> Result<[Complex; 4], SystemError> {
        if !v.is_finite() {
            return Err(SystemError::NonFiniteAtSpeed { speed: v });
        }
        match quartic::roots(&self.characteristic_at(v)) {
            Some(z) => Ok(z),
            None => self.eigenvalues_general(v),
        }
    }
}
