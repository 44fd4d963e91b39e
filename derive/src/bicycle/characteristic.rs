//! Step 9: the characteristic polynomial
//! `det(M s^2 + C s + K) = A s^4 + B s^3 + C s^2 + D s + E` (compare
//! (3.16)-(3.18)), its coefficients as polynomials in the speed `V` (the
//! velocity coefficients `a0, b1, c0, c2, d1, d3, e0, e2` of (4.1)-(4.5)), and
//! the Routh-Hurwitz quantities.
//!
//! The Hurwitz determinants are computed from the Hurwitz matrix of a
//! general quartic, not typed in: `Delta_2 = BC - AD` is (4.6) and
//! `Delta_3 = BCD - AD^2 - B^2 E` is (4.7a). With the coefficients' speed
//! dependence they become polynomials in `V` whose coefficients are products
//! of velocity coefficients: `Delta_2 = v1 V + v3 V^3`,
//! `Delta_3 = V^2 (r4 V^4 + r2 V^2 + r0)` for the basic model.

use super::elimination::ReducedEquations;
use super::DeriveError;
use crate::engine::{Context, ExprId, Rational};
use rustc_hash::FxHashMap;
use std::collections::BTreeMap;

/// A polynomial in the speed: power of `V` to coefficient.
pub type SpeedPolynomial = BTreeMap<u32, ExprId>;

/// Step 9.
#[derive(Clone, Debug)]
pub struct Characteristic {
    /// `A`..`E`, expanded in the raw parameters and `V`.
    pub coefficients: [ExprId; 5],
    /// `A`..`E` by powers of `V` (raw velocity coefficients).
    pub by_speed: [SpeedPolynomial; 5],
    /// The Hurwitz determinants `Delta_2`, `Delta_3` of a general quartic, in
    /// symbols `A`..`E`.
    pub hurwitz: [ExprId; 2],
    /// Symbols standing for the velocity coefficients (`a0`, `b1`, ...), with
    /// their raw values.
    pub velocity_symbols: Vec<(String, ExprId, ExprId)>,
    /// `Delta_2 = BC - AD` in powers of `V`, coefficients in the velocity symbols.
    pub routh6: SpeedPolynomial,
    /// `Delta_3 = BCD - AD^2 - B^2 E` in powers of `V`, coefficients in the velocity symbols.
    pub routh7: SpeedPolynomial,
}

/// The letters of the coefficients.
pub const LETTERS: [char; 5] = ['A', 'B', 'C', 'D', 'E'];

impl Characteristic {
    /// The raw velocity coefficient named like `c2` (`None` if absent: zero).
    pub fn velocity_coefficient(&self, name: &str) -> Option<ExprId> {
        self.velocity_symbols.iter().find(|v| v.0 == name).map(|v| v.2)
    }

    /// The symbol standing for the velocity coefficient `name`.
    pub fn velocity_symbol(&self, name: &str) -> Option<ExprId> {
        self.velocity_symbols.iter().find(|v| v.0 == name).map(|v| v.1)
    }

    /// Substitutes the raw velocity coefficients into an expression in the
    /// velocity symbols (a shared DAG, not expanded).
    pub fn in_raw(&self, ctx: &mut Context, e: ExprId) -> Result<ExprId, DeriveError> {
        let map: FxHashMap<ExprId, ExprId> = self.velocity_symbols.iter().map(|v| (v.1, v.2)).collect();
        Ok(ctx.subs(e, &map)?)
    }

    /// `r_k` of (4.7a), the coefficient of `V^(k+2)` in `Delta_3`.
    pub fn r(&self, ctx: &Context, k: u32) -> ExprId {
        self.routh7.get(&(k + 2)).copied().unwrap_or(ctx.zero())
    }
}

/// Determinant of a square matrix by cofactor expansion along the first row.
pub fn determinant(ctx: &mut Context, m: &[Vec<ExprId>]) -> ExprId {
    let n = m.len();
    if n == 1 {
        return m[0][0];
    }
    let mut terms = Vec::with_capacity(n);
    for j in 0..n {
        if ctx.is_zero(m[0][j]) {
            continue;
        }
        let minor: Vec<Vec<ExprId>> = m[1..]
            .iter()
            .map(|row| {
                row.iter()
                    .enumerate()
                    .filter(|&(k, _)| k != j)
                    .map(|(_, &x)| x)
                    .collect()
            })
            .collect();
        let d = determinant(ctx, &minor);
        let t = ctx.mul2(m[0][j], d);
        terms.push(if j % 2 == 0 { t } else { ctx.neg(t) });
    }
    ctx.add(&terms)
}

/// The Hurwitz determinants `Delta_2`, `Delta_3` of `A s^4 + B s^3 + C s^2 + D s + E`.
pub fn hurwitz(ctx: &mut Context, coeffs: [ExprId; 5]) -> [ExprId; 2] {
    let [a, b, c, d, e] = coeffs;
    let z = ctx.zero();
    let h = [
        vec![b, d, z, z],
        vec![a, c, e, z],
        vec![z, b, d, z],
        vec![z, a, c, e],
    ];
    let minor = |ctx: &mut Context, k: usize| {
        let m: Vec<Vec<ExprId>> = h[..k].iter().map(|r| r[..k].to_vec()).collect();
        let det = determinant(ctx, &m);
        ctx.expand(det)
    };
    [minor(ctx, 2), minor(ctx, 3)]
}

fn by_power(ctx: &mut Context, e: ExprId, v: ExprId) -> SpeedPolynomial {
    let mut out = BTreeMap::new();
    for (k, c) in ctx.collect(e, &[v]) {
        let c = ctx.simplify(c);
        if !ctx.is_zero(c) {
            out.insert(k[0], c);
        }
    }
    out
}

/// Step 9.
pub fn characteristic(ctx: &mut Context, r: &ReducedEquations) -> Result<Characteristic, DeriveError> {
    let s = ctx.symbol("s");
    let s2 = ctx.powi(s, 2);
    let p: Vec<Vec<ExprId>> = (0..2)
        .map(|i| {
            (0..2)
                .map(|j| {
                    let m = ctx.mul2(r.mass[i][j], s2);
                    let c = ctx.mul2(r.damping[i][j], s);
                    ctx.add(&[m, c, r.stiffness[i][j]])
                })
                .collect()
        })
        .collect();
    let det = determinant(ctx, &p);
    let by_s = ctx.collect(det, &[s]);
    let mut coefficients = [ctx.zero(); 5];
    for (k, c) in by_s {
        let power = k[0] as usize;
        if power > 4 {
            return Err(DeriveError::Shape {
                step: "characteristic polynomial",
                message: format!("degree {power} in s"),
            });
        }
        coefficients[4 - power] = ctx.simplify(c);
    }
    let v = r.speed;
    let by_speed = coefficients.map(|c| by_power(ctx, c, v));

    // Symbols for the velocity coefficients, and A..E as polynomials in V over them.
    let mut velocity_symbols = Vec::new();
    let mut in_symbols = [ctx.zero(); 5];
    for (i, poly) in by_speed.iter().enumerate() {
        let mut terms = Vec::new();
        for (&k, &raw) in poly {
            let name = format!("{}{k}", LETTERS[i].to_ascii_lowercase());
            let sym = ctx.symbol(&name);
            velocity_symbols.push((name, sym, raw));
            let vk = ctx.pow(v, Rational::integer(k as i64))?;
            terms.push(ctx.mul2(sym, vk));
        }
        in_symbols[i] = ctx.add(&terms);
    }
    let generic = LETTERS.map(|l| ctx.symbol(&l.to_string()));
    let hurwitz = hurwitz(ctx, generic);
    let mut map = FxHashMap::default();
    for i in 0..5 {
        map.insert(generic[i], in_symbols[i]);
    }
    let mut routh = [BTreeMap::new(), BTreeMap::new()];
    for (slot, &h) in routh.iter_mut().zip(&hurwitz) {
        let e = ctx.subs(h, &map)?;
        *slot = by_power(ctx, e, v);
    }
    let [routh6, routh7] = routh;
    Ok(Characteristic {
        coefficients,
        by_speed,
        hurwitz,
        velocity_symbols,
        routh6,
        routh7,
    })
}
