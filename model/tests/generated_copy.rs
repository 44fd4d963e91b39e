//! The checked-in copy of the generated module equals what the build script
//! produces. `UPDATE_EXPECT=1 cargo test -p whipple-model --test generated_copy`
//! rewrites the copy (and prints a diff summary otherwise).

use std::path::Path;

#[test]
fn checked_in_copy_matches_the_build() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("generated/coefficients.rs");
    let built = whipple_model::GENERATED_SOURCE;
    if std::env::var_os("UPDATE_EXPECT").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, built).unwrap();
        return;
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

#[test]
fn generation_is_deterministic() {
    let a = whipple_codegen::source().unwrap().0;
    let b = whipple_codegen::source().unwrap().0;
    assert_eq!(a, b);
    assert_eq!(a, whipple_model::GENERATED_SOURCE);
}
