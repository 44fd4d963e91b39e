#![warn(missing_docs)]
//! Generates Rust source for the coefficient functions of the derived
//! equations (issue 4 fills this crate).
