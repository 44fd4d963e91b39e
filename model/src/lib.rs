#![warn(missing_docs)]
//! Parameters, presets, units and the stability numerics (issue 4 fills this crate).
