//! Property tests of the engine on random expressions. Each property runs
//! 10,000 cases (`PROPTEST_CASES` overrides) from a fixed seed
//! (`WHIPPLE_PROPTEST_SEED` overrides).
//!
//! Random expressions are generated as a plain AST with its own `f64`
//! evaluator, independent of the engine, so "construction preserves value" is
//! checked against arithmetic the engine did not do.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use rustc_hash::FxHashMap;
use whipple_derivation::engine::{Context, ExprId, Orders, Scale, Series};

const NAMES: [&str; 4] = ["x", "y", "a", "b"];

#[derive(Clone, Debug)]
enum Tree {
    Var(usize),
    Int(i64),
    Add(Box<Tree>, Box<Tree>),
    Sub(Box<Tree>, Box<Tree>),
    Mul(Box<Tree>, Box<Tree>),
    Neg(Box<Tree>),
    Pow(Box<Tree>, u32),
    Sin(Box<Tree>),
    Cos(Box<Tree>),
    /// sqrt(1 + t^2): defined everywhere.
    Sqrt(Box<Tree>),
    /// 1 / (2 + t^2): defined everywhere.
    Inv(Box<Tree>),
}

fn tree() -> impl Strategy<Value = Tree> {
    let leaf = prop_oneof![
        (0..NAMES.len()).prop_map(Tree::Var),
        (-3i64..=3).prop_map(Tree::Int)
    ];
    leaf.prop_recursive(4, 24, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Add(a.into(), b.into())),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Sub(a.into(), b.into())),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Mul(a.into(), b.into())),
            inner.clone().prop_map(|a| Tree::Neg(a.into())),
            (inner.clone(), 0u32..=3).prop_map(|(a, k)| Tree::Pow(a.into(), k)),
            inner.clone().prop_map(|a| Tree::Sin(a.into())),
            inner.clone().prop_map(|a| Tree::Cos(a.into())),
            inner.clone().prop_map(|a| Tree::Sqrt(a.into())),
            inner.prop_map(|a| Tree::Inv(a.into())),
        ]
    })
}

fn eval(t: &Tree, v: &[f64]) -> f64 {
    match t {
        Tree::Var(i) => v[*i],
        Tree::Int(n) => *n as f64,
        Tree::Add(a, b) => eval(a, v) + eval(b, v),
        Tree::Sub(a, b) => eval(a, v) - eval(b, v),
        Tree::Mul(a, b) => eval(a, v) * eval(b, v),
        Tree::Neg(a) => -eval(a, v),
        Tree::Pow(a, k) => eval(a, v).powi(*k as i32),
        Tree::Sin(a) => eval(a, v).sin(),
        Tree::Cos(a) => eval(a, v).cos(),
        Tree::Sqrt(a) => (1.0 + eval(a, v).powi(2)).sqrt(),
        Tree::Inv(a) => 1.0 / (2.0 + eval(a, v).powi(2)),
    }
}

fn build(c: &mut Context, t: &Tree, atoms: &[ExprId]) -> ExprId {
    match t {
        Tree::Var(i) => atoms[*i],
        Tree::Int(n) => c.int(*n),
        Tree::Add(a, b) => {
            let (a, b) = (build(c, a, atoms), build(c, b, atoms));
            c.add2(a, b)
        }
        Tree::Sub(a, b) => {
            let (a, b) = (build(c, a, atoms), build(c, b, atoms));
            c.sub(a, b)
        }
        Tree::Mul(a, b) => {
            let (a, b) = (build(c, a, atoms), build(c, b, atoms));
            c.mul2(a, b)
        }
        Tree::Neg(a) => {
            let a = build(c, a, atoms);
            c.neg(a)
        }
        Tree::Pow(a, k) => {
            let a = build(c, a, atoms);
            c.powi(a, *k)
        }
        Tree::Sin(a) => {
            let a = build(c, a, atoms);
            c.sin(a)
        }
        Tree::Cos(a) => {
            let a = build(c, a, atoms);
            c.cos(a)
        }
        Tree::Sqrt(a) => {
            let a = build(c, a, atoms);
            let a2 = c.powi(a, 2);
            let one = c.one();
            let s = c.add2(one, a2);
            c.sqrt(s).unwrap()
        }
        Tree::Inv(a) => {
            let a = build(c, a, atoms);
            let a2 = c.powi(a, 2);
            let two = c.int(2);
            let s = c.add2(two, a2);
            c.inv(s).unwrap()
        }
    }
}

fn symbols(c: &mut Context) -> Vec<ExprId> {
    NAMES.iter().map(|n| c.symbol(n)).collect()
}

fn value_at(c: &Context, e: ExprId, atoms: &[ExprId], v: &[f64]) -> f64 {
    c.eval(e, &|x| atoms.iter().position(|&a| a == x).map(|i| v[i]))
}

/// An upper bound on the size of the intermediate sums of `e` at a point:
/// rounding error in evaluating `e` is relative to this, not to its value.
fn magnitude(c: &Context, e: ExprId, atoms: &[ExprId], v: &[f64]) -> f64 {
    use whipple_derivation::engine::View;
    match c.view(e) {
        View::Add(ch) => ch.iter().map(|&t| magnitude(c, t, atoms, v)).sum(),
        View::Mul(ch) => ch.iter().map(|&t| magnitude(c, t, atoms, v)).product(),
        View::Pow(b, n) if n.is_integer() && !n.is_negative() => {
            magnitude(c, b, atoms, v).powi(n.to_i64().unwrap_or(1) as i32)
        }
        _ => value_at(c, e, atoms, v).abs(),
    }
}

/// `got` agrees with `want` up to rounding relative to the magnitude `scale`.
fn close_scaled(got: f64, want: f64, scale: f64) -> bool {
    if !got.is_finite() || !want.is_finite() {
        return got.is_nan() == want.is_nan();
    }
    (got - want).abs() <= 1e-12 * scale + 1e-9 * (1.0 + want.abs())
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    if !a.is_finite() || !b.is_finite() {
        return a.is_nan() == b.is_nan();
    }
    (a - b).abs() <= rel * (1.0 + a.abs().max(b.abs()))
}

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000)
}

/// A fixed seed keeps CI reproducible; `WHIPPLE_PROPTEST_SEED` explores others.
fn config() -> Config {
    let seed = std::env::var("WHIPPLE_PROPTEST_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0x3d1e_2b07);
    Config {
        cases: cases(),
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

fn point() -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(-1.5f64..1.5, NAMES.len())
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn construction_preserves_value(t in tree(), v in point()) {
        let mut c = Context::new();
        let atoms = symbols(&mut c);
        let e = build(&mut c, &t, &atoms);
        prop_assert!(close(value_at(&c, e, &atoms, &v), eval(&t, &v), 1e-9));
    }

    #[test]
    fn expand_and_simplify_preserve_value(t in tree(), v in point()) {
        let mut c = Context::new();
        let atoms = symbols(&mut c);
        let e = build(&mut c, &t, &atoms);
        let want = eval(&t, &v);
        let x = c.expand(e);
        let scale = magnitude(&c, x, &atoms, &v);
        prop_assert!(close_scaled(value_at(&c, x, &atoms, &v), want, scale), "expand: {}", c.to_text(x));
        let s = c.simplify(e);
        let scale = magnitude(&c, s, &atoms, &v);
        prop_assert!(close_scaled(value_at(&c, s, &atoms, &v), want, scale), "simplify: {}", c.to_text(s));
    }

    #[test]
    fn substitution_preserves_value(t in tree(), u in tree(), v in point()) {
        let mut c = Context::new();
        let atoms = symbols(&mut c);
        let e = build(&mut c, &t, &atoms);
        let ue = build(&mut c, &u, &atoms);
        let mut map = FxHashMap::default();
        map.insert(atoms[0], ue);
        let s = c.subs(e, &map).unwrap();
        let mut w = v.clone();
        w[0] = eval(&u, &v);
        prop_assert!(close(value_at(&c, s, &atoms, &v), eval(&t, &w), 1e-8));
    }

    #[test]
    fn derivative_matches_central_difference(t in tree(), v in point()) {
        let mut c = Context::new();
        let atoms = symbols(&mut c);
        let e = build(&mut c, &t, &atoms);
        let d = c.diff(e, atoms[0]);
        let h = 1e-5;
        let (mut vp, mut vm) = (v.clone(), v.clone());
        vp[0] += h;
        vm[0] -= h;
        let (fp, fm) = (eval(&t, &vp), eval(&t, &vm));
        let fd = (fp - fm) / (2.0 * h);
        // The difference quotient's own rounding: eps |f| / h.
        let rounding = 64.0 * f64::EPSILON * (fp.abs() + fm.abs()) / (2.0 * h);
        let got = value_at(&c, d, &atoms, &v);
        prop_assume!(fd.is_finite() && fd.abs() < 1e4);
        prop_assert!(
            (got - fd).abs() <= 1e-4 * (1.0 + got.abs().max(fd.abs())) + rounding,
            "d/dx {} = {} vs {}",
            c.to_text(e),
            got,
            fd
        );
    }

    #[test]
    fn series_matches_numeric_taylor(t in tree(), v in point()) {
        // x and y are small (order 1), a and b are order-0 parameters.
        let mut c = Context::new();
        let x = c.coordinate("x");
        let y = c.coordinate("y");
        let atoms = vec![c.coord(x, 0), c.coord(y, 0), c.symbol("a"), c.symbol("b")];
        let e = build(&mut c, &t, &atoms);
        let mut orders = Orders::new();
        orders.coordinate(x, Scale::Small).coordinate(y, Scale::Small);
        let mut s = Series::new(orders);
        let series = s.expand(&mut c, e, 2).unwrap();
        let along = |tt: f64| vec![tt * v[0], tt * v[1], v[2], v[3]];
        // The series is a quadratic in t along the ray; read off its coefficients exactly.
        let p = |tt: f64| value_at(&c, series, &atoms, &along(tt));
        let (p0, p1, pm) = (p(0.0), p(1.0), p(-1.0));
        let (c0, c1, c2) = (p0, (p1 - pm) / 2.0, (p1 + pm) / 2.0 - p0);
        let g = |tt: f64| eval(&t, &along(tt));
        // Central differences with one Richardson step (error O(h^4)), halving
        // h until two successive estimates agree.
        let g0 = g(0.0);
        let first = |h: f64| (g(h) - g(-h)) / (2.0 * h);
        let second = |h: f64| (g(h) - 2.0 * g0 + g(-h)) / (h * h);
        let richardson = |h: f64| {
            (
                (4.0 * first(h / 2.0) - first(h)) / 3.0,
                (4.0 * second(h / 2.0) - second(h)) / 3.0,
            )
        };
        let mut h = 5e-2;
        let mut est = richardson(h);
        let mut converged = false;
        for _ in 0..8 {
            h /= 2.0;
            let next = richardson(h);
            let agree = close(next.0, est.0, 1e-7) && close(next.1, est.1, 1e-6);
            est = next;
            if agree {
                converged = true;
                break;
            }
        }
        let (d1, d2) = est;
        prop_assume!(converged && d1.abs() < 1e3 && d2.abs() < 1e3);
        prop_assert!(close(c0, g0, 1e-9));
        prop_assert!(close(c1, d1, 1e-4), "first-order coefficient {} vs {}", c1, d1);
        prop_assert!(close(2.0 * c2, d2, 1e-4), "second-order coefficient {} vs {}", 2.0 * c2, d2);
    }

    #[test]
    fn reorderings_canonicalise_to_one_id(ts in proptest::collection::vec(tree(), 1..6), seed in any::<u64>()) {
        let mut c = Context::new();
        let atoms = symbols(&mut c);
        let parts: Vec<ExprId> = ts.iter().map(|t| build(&mut c, t, &atoms)).collect();
        let mut shuffled = parts.clone();
        let mut state = seed | 1;
        for i in (1..shuffled.len()).rev() {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            shuffled.swap(i, (state % (i as u64 + 1)) as usize);
        }
        prop_assert_eq!(c.add(&parts), c.add(&shuffled));
        prop_assert_eq!(c.mul(&parts), c.mul(&shuffled));
        // Grouping does not matter either.
        let (left, right) = shuffled.split_at(shuffled.len() / 2);
        let (l, r) = (c.add(left), c.add(right));
        prop_assert_eq!(c.add(&parts), c.add2(l, r));
        let (l, r) = (c.mul(left), c.mul(right));
        prop_assert_eq!(c.mul(&parts), c.mul2(l, r));
    }

    #[test]
    fn difference_with_itself_is_literally_zero(t in tree()) {
        let mut c = Context::new();
        let atoms = symbols(&mut c);
        let e = build(&mut c, &t, &atoms);
        let again = build(&mut c, &t, &atoms);
        let d = c.sub(e, again);
        prop_assert!(c.is_zero(d));
        let x = c.expand(e);
        let s = c.simplify(e);
        let (dx, ds) = (c.sub(x, x), c.sub(s, s));
        prop_assert!(c.is_zero(dx) && c.is_zero(ds));
    }

    #[test]
    fn print_then_parse_returns_the_same_id(t in tree()) {
        let mut c = Context::new();
        let atoms = symbols(&mut c);
        let e = build(&mut c, &t, &atoms);
        let forms = [e, c.expand(e), c.simplify(e)];
        for form in forms {
            let text = c.to_text(form);
            let back = c.parse(&text);
            prop_assert_eq!(back.clone().ok(), Some(form), "{} -> {:?}", text, back);
        }
    }
}
