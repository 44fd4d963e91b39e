//! The checked-in copies of the generated modules equal what the build
//! script produces. `UPDATE_EXPECT=1 cargo test -p whipple-model --test generated_copy`
//! rewrites the copies (and the test prints where they differ otherwise).

use std::path::Path;
use whipple_codegen::{Additions, Generator};

#[test]
fn checked_in_copies_match_the_build() {
    for (module, built) in whipple_model::GENERATED_SOURCES {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("generated/{module}.rs"));
        if std::env::var_os("UPDATE_EXPECT").is_some() {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, built).unwrap();
            continue;
        }
        let copy = std::fs::read_to_string(&path).unwrap_or_default();
        if copy != built {
            let first = copy.lines().zip(built.lines()).position(|(a, b)| a != b);
            panic!(
                "{} differs from the generated module (first differing line {:?}; {} vs {} lines). \
                 Run UPDATE_EXPECT=1 cargo test -p whipple-model --test generated_copy",
                path.display(),
                first.map(|i| i + 1),
                copy.lines().count(),
                built.lines().count()
            );
        }
    }
}

#[test]
fn generation_is_deterministic() {
    for (module, additions) in [("basic", Additions::NONE), ("augmented", Additions::ALL)] {
        let source = || {
            Generator::new()
                .additions(additions)
                .module_name(module)
                .sensitivities(true)
                .generic_arithmetic(true)
                .source()
                .unwrap()
                .0
        };
        let a = source();
        assert_eq!(a, source());
        let built = whipple_model::GENERATED_SOURCES
            .iter()
            .find(|m| m.0 == module)
            .unwrap()
            .1;
        assert_eq!(a, built);
    }
}

#[test]
fn basic_coefficients_cost_at_most_161_operations() {
    // The budget the first generated module set: generalising the
    // generator to any model must not make the basic one longer.
    let (_, count) = whipple_model::generated::basic::OPERATION_COUNTS
        .iter()
        .find(|f| f.0 == "coefficients")
        .unwrap();
    let total = count.add + count.mul + count.div + count.neg;
    assert!(total <= 161, "coefficients() costs {total} operations");
    assert!(count.call <= 2, "{} calls", count.call);
}
