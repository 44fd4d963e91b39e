//! Three-vectors and 3×3 matrices of expressions, exact or as truncated series.

use crate::engine::{Context, EngineError, ExprId, Series};

/// A column vector of three expressions.
pub type Vec3 = [ExprId; 3];
/// A 3×3 matrix of expressions, row-major.
pub type Mat3 = [[ExprId; 3]; 3];

/// The zero vector.
pub fn zero3(ctx: &Context) -> Vec3 {
    [ctx.zero(); 3]
}

/// `a + b`.
pub fn add3(ctx: &mut Context, a: Vec3, b: Vec3) -> Vec3 {
    [ctx.add2(a[0], b[0]), ctx.add2(a[1], b[1]), ctx.add2(a[2], b[2])]
}

/// `a - b`.
pub fn sub3(ctx: &mut Context, a: Vec3, b: Vec3) -> Vec3 {
    [ctx.sub(a[0], b[0]), ctx.sub(a[1], b[1]), ctx.sub(a[2], b[2])]
}

/// `s * a` for a scalar expression `s`.
pub fn scale3(ctx: &mut Context, s: ExprId, a: Vec3) -> Vec3 {
    [ctx.mul2(s, a[0]), ctx.mul2(s, a[1]), ctx.mul2(s, a[2])]
}

/// `a . b`.
pub fn dot3(ctx: &mut Context, a: Vec3, b: Vec3) -> ExprId {
    let t = [ctx.mul2(a[0], b[0]), ctx.mul2(a[1], b[1]), ctx.mul2(a[2], b[2])];
    ctx.add(&t)
}

/// `a x b`.
pub fn cross3(ctx: &mut Context, a: Vec3, b: Vec3) -> Vec3 {
    let p = |ctx: &mut Context, i: usize, j: usize| {
        let x = ctx.mul2(a[i], b[j]);
        let y = ctx.mul2(a[j], b[i]);
        ctx.sub(x, y)
    };
    [p(ctx, 1, 2), p(ctx, 2, 0), p(ctx, 0, 1)]
}

/// `m v`.
pub fn mat_vec(ctx: &mut Context, m: &Mat3, v: Vec3) -> Vec3 {
    [dot3(ctx, m[0], v), dot3(ctx, m[1], v), dot3(ctx, m[2], v)]
}

/// The transpose.
pub fn transpose(m: &Mat3) -> Mat3 {
    [
        [m[0][0], m[1][0], m[2][0]],
        [m[0][1], m[1][1], m[2][1]],
        [m[0][2], m[1][2], m[2][2]],
    ]
}

/// `a b`.
pub fn mat_mul(ctx: &mut Context, a: &Mat3, b: &Mat3) -> Mat3 {
    let bt = transpose(b);
    let mut out = [[ctx.zero(); 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = dot3(ctx, a[i], bt[j]);
        }
    }
    out
}

/// Rotation about the x axis by `a` (y turns toward z).
pub fn rot_x(ctx: &mut Context, a: ExprId) -> Mat3 {
    let (c, s) = (ctx.cos(a), ctx.sin(a));
    let (z, o, ns) = (ctx.zero(), ctx.one(), ctx.neg(s));
    [[o, z, z], [z, c, ns], [z, s, c]]
}

/// Rotation about the y axis by `a` (z turns toward x).
pub fn rot_y(ctx: &mut Context, a: ExprId) -> Mat3 {
    let (c, s) = (ctx.cos(a), ctx.sin(a));
    let (z, o, ns) = (ctx.zero(), ctx.one(), ctx.neg(s));
    [[c, z, s], [z, o, z], [ns, z, c]]
}

/// Rotation about the z axis by `a` (x turns toward y).
pub fn rot_z(ctx: &mut Context, a: ExprId) -> Mat3 {
    let (c, s) = (ctx.cos(a), ctx.sin(a));
    let (z, o, ns) = (ctx.zero(), ctx.one(), ctx.neg(s));
    [[c, ns, z], [s, c, z], [z, z, o]]
}

/// Rotation by `a` about the unit axis `e` (Rodrigues):
/// `cos a I + sin a [e]x + (1 - cos a) e e^T`.
pub fn rot_axis(ctx: &mut Context, e: Vec3, a: ExprId) -> Mat3 {
    let (c, s) = (ctx.cos(a), ctx.sin(a));
    let one = ctx.one();
    let omc = ctx.sub(one, c);
    let skew = [
        [ctx.zero(), ctx.neg(e[2]), e[1]],
        [e[2], ctx.zero(), ctx.neg(e[0])],
        [ctx.neg(e[1]), e[0], ctx.zero()],
    ];
    let mut out = [[ctx.zero(); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let diag = if i == j { c } else { ctx.zero() };
            let sk = ctx.mul2(s, skew[i][j]);
            let outer = ctx.mul(&[omc, e[i], e[j]]);
            out[i][j] = ctx.add(&[diag, sk, outer]);
        }
    }
    out
}

/// The axial vector of a skew-symmetric matrix `w` (`w v = omega x v`).
pub fn axial(w: &Mat3) -> Vec3 {
    [w[2][1], w[0][2], w[1][0]]
}

/// Every component of a series vector truncated at order `n` and simplified.
pub fn truncate3(ctx: &mut Context, s: &mut Series, v: Vec3, n: u32) -> Result<Vec3, EngineError> {
    let mut out = v;
    for x in out.iter_mut() {
        let y = s.truncate(ctx, *x, n)?;
        *x = ctx.simplify(y);
    }
    Ok(out)
}

/// Series of every component to order `n`.
pub fn series3(ctx: &mut Context, s: &mut Series, v: Vec3, n: u32) -> Result<Vec3, EngineError> {
    Ok([
        s.expand(ctx, v[0], n)?,
        s.expand(ctx, v[1], n)?,
        s.expand(ctx, v[2], n)?,
    ])
}

/// Series of every entry to order `n`.
pub fn series_mat(ctx: &mut Context, s: &mut Series, m: &Mat3, n: u32) -> Result<Mat3, EngineError> {
    Ok([
        series3(ctx, s, m[0], n)?,
        series3(ctx, s, m[1], n)?,
        series3(ctx, s, m[2], n)?,
    ])
}

/// Truncated product of two series matrices.
pub fn series_mat_mul(
    ctx: &mut Context,
    s: &mut Series,
    a: &Mat3,
    b: &Mat3,
    n: u32,
) -> Result<Mat3, EngineError> {
    let bt = transpose(b);
    let mut out = [[ctx.zero(); 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, cell) in row.iter_mut().enumerate() {
            *cell = series_dot(ctx, s, a[i], bt[j], n)?;
        }
    }
    Ok(out)
}

/// Truncated `m v` of series.
pub fn series_mat_vec(
    ctx: &mut Context,
    s: &mut Series,
    m: &Mat3,
    v: Vec3,
    n: u32,
) -> Result<Vec3, EngineError> {
    Ok([
        series_dot(ctx, s, m[0], v, n)?,
        series_dot(ctx, s, m[1], v, n)?,
        series_dot(ctx, s, m[2], v, n)?,
    ])
}

/// Truncated `a . b` of series.
pub fn series_dot(
    ctx: &mut Context,
    s: &mut Series,
    a: Vec3,
    b: Vec3,
    n: u32,
) -> Result<ExprId, EngineError> {
    let mut t = Vec::with_capacity(3);
    for k in 0..3 {
        t.push(s.mul(ctx, a[k], b[k], n)?);
    }
    Ok(ctx.add(&t))
}

/// Truncated `a x b` of series.
pub fn series_cross(
    ctx: &mut Context,
    s: &mut Series,
    a: Vec3,
    b: Vec3,
    n: u32,
) -> Result<Vec3, EngineError> {
    let mut out = zero3(ctx);
    for (k, (i, j)) in [(1, 2), (2, 0), (0, 1)].into_iter().enumerate() {
        let x = s.mul(ctx, a[i], b[j], n)?;
        let y = s.mul(ctx, a[j], b[i], n)?;
        out[k] = ctx.sub(x, y);
    }
    Ok(out)
}

/// Time derivative of every component.
pub fn dt3(ctx: &mut Context, v: Vec3) -> Vec3 {
    [ctx.dt(v[0]), ctx.dt(v[1]), ctx.dt(v[2])]
}

/// Time derivative of every entry.
pub fn dt_mat(ctx: &mut Context, m: &Mat3) -> Mat3 {
    [dt3(ctx, m[0]), dt3(ctx, m[1]), dt3(ctx, m[2])]
}
