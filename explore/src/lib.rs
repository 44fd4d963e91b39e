#![warn(missing_docs)]
//! Design exploration on the exact stability analysis: stability maps over
//! two design parameters ([`map`], drawn by [`heatmap`], written as CSV by
//! [`csv`]), the best design within bounds ([`optimize`], written as a
//! parameter file by [`mod@file`]), and bicycles compared side by side
//! ([`compare`]). Every design is analysed by the closed-form kernel
//! [`whipple_model::hurwitz::analyse`]; its parameters are converted by a
//! [`whipple_model::values::Template`], validated once.
//!
//! ```
//! use whipple_explore::evaluate::Metric;
//! use whipple_explore::map::{Grid, Map, Options};
//! use whipple_explore::sweep::Sweep;
//! use whipple_model::presets::preset;
//!
//! let template = preset("schwinn-varsity").unwrap().set.template().unwrap();
//! let x = Sweep::parse("--x", "c_f=-2:4:20", &template).unwrap();
//! let y = Sweep::parse("--y", "lambda=-10:30:20", &template).unwrap();
//! let options = Options { width_limit: 50.0 * 17.6, scope: None };
//! let map = Map::compute(&template, Grid::new(x, y).unwrap(), options, &|| {});
//! let stable = map.cells.iter().filter(|c| c.as_ref().is_ok_and(|s| Metric::MinStableSpeed.value(s).is_some()));
//! assert!(stable.count() > 0);
//! ```

pub mod chart;
pub mod compare;
pub mod contour;
pub mod csv;
pub mod evaluate;
pub mod file;
pub mod heatmap;
pub mod map;
pub mod optimize;
pub mod settling;
pub mod sweep;
