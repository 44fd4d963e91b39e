//! The whole derivation, model definition to r0..r4.

use criterion::{criterion_group, criterion_main, Criterion};
use whipple_derivation::bicycle::{derive, model::ModelDefinition};
use whipple_derivation::engine::Context;

fn derivation(c: &mut Criterion) {
    c.bench_function("derive basic bicycle to r0..r4", |b| {
        b.iter(|| {
            let mut ctx = Context::new();
            let model = ModelDefinition::basic(&mut ctx);
            let d = derive(&mut ctx, model).unwrap();
            d.characteristic.routh7.len()
        })
    });
}

criterion_group!(benches, derivation);
criterion_main!(benches);
