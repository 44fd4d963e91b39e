//! Greedy extraction of common factors from sums, to cut multiplications:
//! `a x + a y + z` becomes `a (x + y) + z`, repeatedly, picking the factor
//! shared by most terms (ties broken by the canonical order, so the result
//! is deterministic). Values are unchanged; the engine keeps the factored
//! product as it is built.

use whipple_derivation::engine::{Context, ExprId, Rational, View};

/// The factored form of `e`.
pub fn factor(ctx: &mut Context, e: ExprId) -> ExprId {
    match ctx.view(e) {
        View::Add(terms) => {
            let terms = terms.to_vec();
            factor_sum(ctx, terms)
        }
        View::Mul(ch) => {
            let ch = ch.to_vec();
            let parts: Vec<ExprId> = ch.into_iter().map(|c| factor(ctx, c)).collect();
            ctx.mul(&parts)
        }
        View::Pow(b, n) => {
            let n = n.clone();
            let b = factor(ctx, b);
            ctx.pow(b, n).expect("rebuilding an existing power")
        }
        View::Fun(f, a) => {
            let a = factor(ctx, a);
            ctx.fun(f, a)
        }
        _ => e,
    }
}

/// The best common factor of `terms`: base, sign of its exponent, smallest
/// magnitude of that exponent, and how many terms share it.
fn best(ctx: &Context, terms: &[ExprId]) -> Option<(ExprId, bool, Rational, usize)> {
    let mut found: Vec<(ExprId, bool, Rational, usize)> = Vec::new();
    for &t in terms {
        let (_, factors) = ctx.split_coeff(t);
        for &f in factors.as_slice() {
            let (b, n) = ctx.split_pow(f);
            if !n.is_integer() {
                continue;
            }
            let positive = !n.is_negative();
            let m = if positive { n.clone() } else { n.neg() };
            match found.iter_mut().find(|x| x.0 == b && x.1 == positive) {
                Some(x) => {
                    x.3 += 1;
                    if m < x.2 {
                        x.2 = m;
                    }
                }
                None => found.push((b, positive, m, 1)),
            }
        }
    }
    found
        .into_iter()
        .filter(|x| x.3 >= 2)
        .max_by(|a, b| a.3.cmp(&b.3).then_with(|| ctx.cmp(b.0, a.0)))
}

fn factor_sum(ctx: &mut Context, terms: Vec<ExprId>) -> ExprId {
    if terms.len() < 2 {
        let parts: Vec<ExprId> = terms.into_iter().map(|t| factor(ctx, t)).collect();
        return ctx.add(&parts);
    }
    let Some((base, positive, m, _)) = best(ctx, &terms) else {
        let parts: Vec<ExprId> = terms.into_iter().map(|t| factor(ctx, t)).collect();
        return ctx.add(&parts);
    };
    let exp = if positive { m } else { m.neg() };
    let f = ctx.pow(base, exp.clone()).expect("a factor of a term is nonzero");
    let inv = ctx.pow(base, exp.neg()).expect("a factor of a term is nonzero");
    let mut with = Vec::new();
    let mut without = Vec::new();
    for t in terms {
        let (_, factors) = ctx.split_coeff(t);
        let has = factors.as_slice().iter().any(|&x| {
            let (b, n) = ctx.split_pow(x);
            b == base && n.is_integer() && n.is_negative() != positive
        });
        if has {
            with.push(ctx.mul2(t, inv));
        } else {
            without.push(t);
        }
    }
    let inner = factor_sum(ctx, with);
    let head = ctx.mul2(f, inner);
    let rest = factor_sum(ctx, without);
    ctx.add2(head, rest)
}
