//! Engine benchmarks: interning, expansion, second-order series of rotation
//! products, and parse + print of a large expression.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use whipple_derivation::bicycle::vector::{rot_x, rot_y, rot_z, series_mat, series_mat_mul, Mat3};
use whipple_derivation::engine::{Context, Orders, Scale, Series};

fn interning(c: &mut Criterion) {
    // 10,000 products of pairs of 100 symbols: the first pass creates the
    // nodes, the second finds them; both are measured together per batch.
    c.bench_function("intern 10k products (create + find)", |b| {
        b.iter(|| {
            let mut ctx = Context::new();
            let syms: Vec<_> = (0..100).map(|i| ctx.symbol(&format!("x{i}"))).collect();
            for _ in 0..2 {
                for i in 0..100 {
                    for j in 0..100 {
                        black_box(ctx.mul2(syms[i], syms[j]));
                    }
                }
            }
            ctx.len()
        })
    });
}

fn expansion(c: &mut Criterion) {
    c.bench_function("expand (a+b+c+d+e)^6", |b| {
        b.iter(|| {
            let mut ctx = Context::new();
            let e = ctx.parse("(a + b + c + d + e)^6").unwrap();
            let x = ctx.expand(e);
            assert_eq!(ctx.terms(x).len(), 210);
            x
        })
    });
}

fn rotations(c: &mut Criterion) {
    c.bench_function("series to order 2 of ten 3x3 rotations", |b| {
        b.iter(|| {
            let mut ctx = Context::new();
            let mut orders = Orders::new();
            let mut product: Option<Mat3> = None;
            let mut s_rot = Vec::new();
            for i in 0..10 {
                let q = ctx.coordinate(&format!("q{i}"));
                orders.coordinate(q, Scale::Small);
                let a = ctx.coord(q, 0);
                s_rot.push(match i % 3 {
                    0 => rot_x(&mut ctx, a),
                    1 => rot_y(&mut ctx, a),
                    _ => rot_z(&mut ctx, a),
                });
            }
            let mut s = Series::new(orders);
            for r in &s_rot {
                let r = series_mat(&mut ctx, &mut s, r, 2).unwrap();
                product = Some(match product {
                    None => r,
                    Some(p) => series_mat_mul(&mut ctx, &mut s, &p, &r, 2).unwrap(),
                });
            }
            product
        })
    });
}

fn parse_print(c: &mut Criterion) {
    // A sum of 1,200 products of fresh factors: about 10,000 distinct nodes.
    let mut text = String::new();
    for i in 0..1200 {
        if i > 0 {
            text.push_str(" + ");
        }
        text.push_str(&format!("{}*a{i}*b{i}^2*sin(c{i})/d{i}", i + 1));
    }
    let mut ctx = Context::new();
    let e = ctx.parse(&text).unwrap();
    let nodes = ctx.dag_size(&[e]);
    assert!(nodes >= 10_000, "{nodes} nodes");
    c.bench_function("parse + print 10k-node expression", |b| {
        b.iter(|| {
            let mut ctx = Context::new();
            let e = ctx.parse(black_box(&text)).unwrap();
            ctx.to_text(e).len()
        })
    });
}

criterion_group!(benches, interning, expansion, rotations, parse_print);
criterion_main!(benches);
