#![warn(missing_docs)]
//! The reports of whipple's analyses, shared by its faces (the `whipple`
//! command line and the Python package) so that both show the same numbers
//! in the same shape: where a bicycle comes from ([`source`]), the stability
//! report and its JSON ([`stability`]), eigenvalues against speed
//! ([`eigen`]), the canonical form's report ([`canonical`]), the JSON pieces
//! and the words the reports share ([`json`], [`text`]), how the bicycle
//! moves ([`motion`]: modes, responses, simulations), the derivation's
//! result ([`derivation`]), the side view the studio draws
//! ([`side_view`]), and the propagated uncertainty of the speeds
//! ([`uncertainty`]).

pub mod canonical;
pub mod derivation;
pub mod eigen;
pub mod json;
pub mod motion;
pub mod side_view;
pub mod source;
pub mod stability;
pub mod text;
pub mod uncertainty;

pub use source::{Source, SourceError};
pub use stability::{default_range, Range, ReportError, Stability};
