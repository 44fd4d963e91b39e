#![warn(missing_docs)]
//! whipple's derivation crate: a small symbolic engine ([`engine`]) and, built
//! on it, the Lagrangian derivation of the linearized equations of motion of
//! the basic (Carvallo–Whipple) bicycle as in R. S. Hand's 1988 thesis.

pub mod bicycle;
pub mod engine;
