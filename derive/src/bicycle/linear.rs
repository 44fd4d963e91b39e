//! Gaussian elimination over truncated series (or exact expressions, with
//! truncation order 0 for order-0 systems). Pivots must have an order-0 part
//! that does not vanish; their inverses are taken as series.

use super::DeriveError;
use crate::engine::{Context, ExprId, Rational, Series};

/// Solves `a x = b` for `x`, every product truncated at order `n`.
pub fn solve(
    ctx: &mut Context,
    s: &mut Series,
    mut a: Vec<Vec<ExprId>>,
    mut b: Vec<ExprId>,
    n: u32,
    step: &'static str,
) -> Result<Vec<ExprId>, DeriveError> {
    let size = b.len();
    let mut inverses = Vec::with_capacity(size);
    for col in 0..size {
        let mut pivot = None;
        for (r, row) in a.iter().enumerate().skip(col) {
            let p0 = s.part(ctx, row[col], 0)?;
            let p0 = ctx.simplify(p0);
            if !ctx.is_zero(p0) {
                pivot = Some(r);
                break;
            }
        }
        let Some(p) = pivot else {
            return Err(DeriveError::Shape {
                step,
                message: format!("the linear system is singular in column {col}"),
            });
        };
        a.swap(col, p);
        b.swap(col, p);
        let inv = ctx.pow(a[col][col], Rational::integer(-1))?;
        let inv = s.expand(ctx, inv, n)?;
        for r in col + 1..size {
            let f = s.mul(ctx, a[r][col], inv, n)?;
            let f = ctx.simplify(f);
            if ctx.is_zero(f) {
                continue;
            }
            let pivot_row = a[col].clone();
            for (c, &pc) in pivot_row.iter().enumerate().skip(col) {
                let t = s.mul(ctx, f, pc, n)?;
                let v = ctx.sub(a[r][c], t);
                a[r][c] = ctx.simplify(v);
            }
            let t = s.mul(ctx, f, b[col], n)?;
            let v = ctx.sub(b[r], t);
            b[r] = ctx.simplify(v);
        }
        inverses.push(inv);
    }
    let mut x = vec![ctx.zero(); size];
    for row in (0..size).rev() {
        let mut acc = vec![b[row]];
        for c in row + 1..size {
            let t = s.mul(ctx, a[row][c], x[c], n)?;
            acc.push(ctx.neg(t));
        }
        let rhs = ctx.add(&acc);
        let v = s.mul(ctx, inverses[row], rhs, n)?;
        x[row] = ctx.simplify(v);
    }
    Ok(x)
}
