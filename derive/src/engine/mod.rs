//! The symbolic engine: a hash-consed arena of canonical expressions with
//! exact rational coefficients, and the operations the derivation needs
//! (expansion, differentiation, time derivatives, substitution, evaluation,
//! trigonometric normal form, truncated series, implicit solving, parsing and
//! printing). It knows nothing about bicycles.
//!
//! ```
//! use whipple_derivation::engine::Context;
//! let mut ctx = Context::new();
//! let e = ctx.parse("sin(2*a) - 2*sin(a)*cos(a)").unwrap();
//! let s = ctx.simplify(e);
//! assert!(ctx.is_zero(s));
//! let x = ctx.parse("x").unwrap();
//! let xx = ctx.parse("x*x").unwrap();
//! let d = ctx.diff(xx, x);
//! assert_eq!(d, ctx.parse("2*x").unwrap());
//! ```

mod arena;
mod construct;
mod error;
mod ops;
mod parse;
mod print;
mod rational;
mod series;
mod size;
mod trig;

pub use arena::{Context, CoordId, ExprId, Factors, Func, Name, SymbolId, View};
pub use error::EngineError;
pub use ops::Monomial;
pub use parse::{identifiers, top_level_terms, ParseError};
pub use print::{DisplayLine, Layout, Mark};
pub use rational::Rational;
pub use series::{Orders, Scale, Series};
pub use size::{Shape, SizeBound};
