#![warn(missing_docs)]
//! The formulas of R. S. Hand's thesis (Cornell, 1988) as printed, with their
//! equation numbers, in the engine's plain-text syntax. They exist to be
//! compared against: the derivation never uses this crate (a test in
//! `tests/` fails if it does).
//!
//! Formulas are entered *as printed*, including the defects of the text we
//! have; each known defect is stated in the formula's `note`, and the tests
//! record the disagreement and show which form is right.
//!
//! Named quantities (3.11) and the abbreviations `m_t, l_t, h_t, nu, d` are
//! symbols here; [`Reference::raw`] substitutes their definitions (the
//! vocabulary of `whipple_derivation::bicycle::named`). The wheel
//! momenta `H_r, H_f` mean `C phi'` in the unconstrained equations (3.10) and
//! `C V / a` once the rolling constraints are applied (3.14 onward).

use whipple_derivation::bicycle::named;
use whipple_derivation::engine::{Context, ExprId, ParseError};

/// One printed formula.
#[derive(Clone, Copy, Debug)]
pub struct Formula {
    /// Equation number as printed (`"3.10e"`), or a label for unnumbered ones.
    pub number: &'static str,
    /// What the formula gives (the left-hand side).
    pub quantity: &'static str,
    /// The right-hand side in the engine's syntax.
    pub text: &'static str,
    /// Known defects or conventions; empty when none.
    pub note: &'static str,
}

pub use whipple_derivation::bicycle::named::Momenta;

macro_rules! f {
    ($n:expr, $q:expr, $t:expr) => {
        Formula {
            number: $n,
            quantity: $q,
            text: $t,
            note: "",
        }
    };
    ($n:expr, $q:expr, $t:expr, $note:expr) => {
        Formula {
            number: $n,
            quantity: $q,
            text: $t,
            note: $note,
        }
    };
}

/// The printed results, by equation number.
pub const FORMULAS: &[Formula] = &[
    // Relations between generalized coordinates and auxiliary variables.
    f!("3.1a", "X_f - X_r", "-c_w*theta_r + c_f*psi"),
    f!("3.1b", "Y_f - Y_r", "c_w"),
    f!("3.1c", "chi_f - chi_r", "-psi*sin(lambda)"),
    f!("3.1d", "theta_f - theta_r", "psi*cos(lambda)"),
    f!("3.1b'", "Y_f - Y_r", "c_w*(1 - theta_r^2/2) + c_f*psi^2/2*cos(lambda)",
        "second order; omits the yaw-steer term c_f*psi*theta_r and the wheel-radius terms"),
    // Rolling constraints.
    f!("3.2a", "phi_r''", "Y_r''/a_r", "printed as Y_r'' = a_r*phi_r''"),
    f!("3.2b", "phi_f''", "Y_r''/a_f", "printed as Y_r'' = a_f*phi_f''"),
    f!("3.2c", "theta_r'", "c_f/c_w*psi' + psi*Y_r'*cos(lambda)/c_w"),
    f!("3.2d", "theta_r''", "c_f/c_w*psi'' + psi*Y_r''*cos(lambda)/c_w + psi*Y_r'*cos(lambda)/c_w",
        "the last term prints psi*Y_r' where psi'*Y_r' belongs (compare A.8g)"),
    f!("3.2e", "X_r''", "-Y_r''*theta_r - c_f/c_w*Y_r'*psi' - psi*Y_r'^2*cos(lambda)/c_w"),
    f!("A.8a", "phi_r'", "Y_r'/a_r", "printed as Y_r' = a_r*phi_r'"),
    f!("A.8b", "phi_f'", "Y_r'/a_f", "printed as Y_r' = a_f*phi_f'"),
    f!("A.8c", "theta_r'", "c_f/c_w*psi' + psi*Y_r'*cos(lambda)/c_w"),
    f!("A.8d", "X_r'", "-Y_r'*theta_r"),
    f!("A.8g", "theta_r''", "c_f/c_w*psi'' + psi'*Y_r'*cos(lambda)/c_w"),
    f!("A.8h", "X_r''", "-Y_r''*theta_r - c_f/c_w*Y_r'*psi' - psi*Y_r'^2*cos(lambda)/c_w"),
    // Positions of the rear mass centre.
    f!("A.15a", "X_r (mass centre)", "X_r - l_r*theta_r + h_r*chi_r"),
    f!("A.15b", "Y_r (mass centre)",
        "Y_r + l_r*(1 - theta_r^2/2) + h_r*theta_r*chi_r + (psi^2/2*sin(lambda) - chi_r*psi)*c_f/c_w*(h_r - a_r)"),
    f!("A.15c", "Z_r (mass centre)", "h_r*(1 - chi_r^2/2)",
        "with the rear frame held at zero pitch; Section 4 adds the pitch separately in the potential energy"),
    // Kinetic energy, contributing parts.
    f!("3.3", "KE_r^+",
        "1/2*m_r*(X_r' - l_r*theta_r' + h_r*chi_r')^2 + 1/2*m_r*Y_r'^2 \
         + 1/2*(R_yy*chi_r'^2 + 2*R_yz*chi_r'*theta_r' + R_zz*theta_r'^2) \
         + C_r*phi_r'*chi_r*theta_r' + 1/2*C_r*phi_r'^2"),
    f!("3.5", "KE_f^++",
        "1/2*m_f*(X_r' - (c_w + l_f)*theta_r' + h_f*chi_r' - d*psi')^2 + 1/2*m_f*Y_r'^2 \
         + 1/2*(F_yy*(chi_r' - psi'*sin(lambda))^2 + 2*F_yz*(chi_r' - psi'*sin(lambda))*(theta_r' + psi'*cos(lambda)) \
         + F_zz*(theta_r' + psi'*cos(lambda))^2) \
         + C_f*phi_f'*(chi_r*theta_r' - theta_r'*psi*sin(lambda) + chi_r*psi'*cos(lambda)) + 1/2*C_f*phi_f'^2"),
    // Potential energy.
    f!("A.20a", "PE_t",
        "m_r*g*h_r + m_f*g*h_f - g/2*m_t*h_t*chi_r^2 - g*m_f*d/2*(psi^2*sin(lambda) - 2*chi_r*psi) \
         - g*l_t*m_t*c_f/(2*c_w)*(psi^2*sin(lambda) - 2*chi_r*psi)"),
    f!("3.8", "PE_t^+", "-g/2*(m_t*h_t*chi_r^2 - 2*psi*chi_r*nu + psi^2*nu*sin(lambda))"),
    // Generalized forces.
    f!("3.9a", "Q_Y_r", "-D_f - D_r"),
    f!("3.9b", "Q_phi_r", "D_r*a_r"),
    f!("3.9c", "Q_phi_f", "D_f*a_f"),
    f!("3.9d", "Q_X_r", "F_f + F_r"),
    f!("3.9e", "Q_theta_r", "-F_f*c_w"),
    f!("3.9f", "Q_chi_r", "M_chi", "the OCR text prints the subscript X_r for chi_r"),
    f!("3.9g", "Q_psi", "M_psi + c_f*F_f"),
    // Lagrange's equations.
    f!("3.10a", "L_Y_r", "m_t*Y_r''"),
    f!("3.10b", "L_phi_r", "C_r*phi_r''"),
    f!("3.10c", "L_phi_f", "C_f*phi_f''"),
    f!("3.10d", "L_X_r", "m_t*X_r'' - m_t*l_t*theta_r'' + m_t*h_t*chi_r'' - m_f*d*psi''"),
    f!("3.10e", "L_theta_r",
        "-m_t*l_t*X_r'' + T_zz*theta_r'' + T_yz*chi_r'' + H_t*chi_r' + F_lz*psi'' - H_f*sin(lambda)*psi'"),
    f!("3.10f", "L_chi_r",
        "m_t*h_t*X_r'' + T_yz*theta_r'' - H_t*theta_r' + T_yy*chi_r'' - g*m_t*h_t*chi_r + F_ly*psi'' \
         - H_f*cos(lambda)*psi' + g*nu*psi"),
    f!("3.10g", "L_psi",
        "-m_f*d*X_r'' + F_lz*theta_r'' + H_f*sin(lambda)*theta_r' + F_ly*chi_r'' + H_f*cos(lambda)*chi_r' \
         + g*nu*chi_r + F_ll*psi'' - g*nu*sin(lambda)*psi"),
    // Lean and steer coefficients (the list after 3.15 and the matrices).
    f!("3.14", "M_chi_chi", "T_yy"),
    f!("3.14", "C_chi_chi", "0"),
    f!("3.14", "K_chi_chi", "-g*m_t*h_t"),
    f!("3.14", "M_chi_psi", "F_ly + c_f/c_w*T_yz"),
    f!("3.14", "C_chi_psi", "-(H_f*cos(lambda) + c_f/c_w*H_t) + V*(T_yz*cos(lambda)/c_w - c_f/c_w*m_t*h_t)"),
    f!("3.14", "K_chi_psi", "g*nu - H_t*V*cos(lambda)/c_w - V^2*cos(lambda)/c_w*m_t*h_t"),
    f!("3.15", "M_psi_psi", "F_ll + 2*c_f/c_w*F1_lz + c_f^2/c_w^2*T_zz",
        "the coefficient list writes F'_lambda-z (F1_lz, defined nowhere) where the matrix writes F''_lambda-z"),
    f!("3.15 matrix", "M_psi_psi", "F_ll + 2*c_f/c_w*F_lz + c_f^2/c_w^2*T_zz"),
    f!("3.15", "C_psi_psi", "V*(cos(lambda)/c_w*(F_lz + c_f/c_w*T_zz) + c_f/c_w*nu)"),
    f!("3.15", "K_psi_psi", "-g*nu*sin(lambda) + V*H_f*sin(lambda)*cos(lambda)/c_w + V^2*nu*cos(lambda)/c_w"),
    f!("3.15", "M_psi_chi", "F_ly + c_f/c_w*T_yz"),
    f!("3.15", "C_psi_chi", "H_f*cos(lambda) + c_f/c_w*H_t"),
    f!("3.15", "K_psi_chi", "g*nu"),
    // Characteristic polynomial from the matrices (the * product of 3.16a).
    f!("3.18a", "A", "M_chi_chi*M_psi_psi - M_chi_psi*M_psi_chi"),
    f!("3.18b", "B", "M_chi_chi*C_psi_psi + M_psi_psi*C_chi_chi - M_chi_psi*C_psi_chi - M_psi_chi*C_chi_psi"),
    f!("3.18c", "C",
        "M_chi_chi*K_psi_psi + M_psi_psi*K_chi_chi - M_chi_psi*K_psi_chi - M_psi_chi*K_chi_psi \
         + C_chi_chi*C_psi_psi - C_chi_psi*C_psi_chi"),
    f!("3.18d", "D", "K_chi_chi*C_psi_psi + K_psi_psi*C_chi_chi - K_chi_psi*C_psi_chi - K_psi_chi*C_chi_psi"),
    f!("3.18e", "E", "K_chi_chi*K_psi_psi - K_chi_psi*K_psi_chi"),
    // Velocity coefficients.
    f!("4.1b", "a0",
        "T_yy*F_ll - F_ly^2 + 2*c_f/c_w*(T_yy*F_lz - F_ly*T_yz) + (c_f/c_w)^2*(T_yy*T_zz - T_yz^2)"),
    f!("4.2c", "b1",
        "cos(lambda)/c_w*(T_yy*F_lz - T_yz*F_ly) + cos(lambda)/c_w*c_f/c_w*(T_yy*T_zz - T_yz^2) \
         + c_f/c_w*(T_yy*m_f*d + F_ly*m_t*h_t) + (c_f/c_w)^2*(T_yy*m_t*l_t + T_yz*m_t*h_t)"),
    f!("4.5b", "E",
        "V*g*cos(lambda)/c_w*(H_t*nu - m_t*h_t*H_f*sin(lambda)) + g^2*nu*(m_t*h_t*sin(lambda) - nu)"),
    // Routh-Hurwitz.
    f!("4.6", "Delta_2", "B*C - A*D"),
    f!("4.7a", "Delta_3", "B*C*D - A*D^2 - E*B^2"),
    f!("4.8", "r4", "b1*c2*d3 - a0*d3^2"),
    f!("4.9", "r2", "b1*c0*d3 + b1*c2*d1 - 2*a0*d1*d3 - e2*b1^2"),
    f!("4.10", "r0", "b1*c0 - a0*d1",
        "misprint: the program of Appendix B computes b1*c0*d1 - a0*d1^2 - e0*b1^2"),
    // The primitive bicycle of Chapter V (lambda = c_f = d = 0, no wheel momenta).
    f!("5.5 A", "A", "T_yy*F_zz - F_yz^2"),
    f!("5.5 B", "B",
        "V/c_w*((R_yy + m_r*h_r^2 + m_f*h_f^2)*F_zz + (-R_yz + m_r*h_r*l_r + m_f*h_f*(l_f + c_w))*F_yz + F_yy*F_zz - F_yz^2)",
        "the OCR text places det F outside the bracket"),
    f!("5.5 C", "C", "V^2/c_w*F_yz*m_t*h_t - F_zz*g*m_t*h_t"),
    f!("5.5 D", "D", "-V/c_w*g*m_t*h_t*F_zz"),
    f!("5.5 E", "E", "0"),
];

/// Looking a formula up failed.
#[derive(Debug, thiserror::Error)]
pub enum ReferenceError {
    /// No formula has that number and quantity.
    #[error("no reference formula {0}")]
    Unknown(String),
    /// Expanding the named quantities failed.
    #[error("named quantities: {0}")]
    Names(String),
    /// A formula's text does not parse (a defect of this crate).
    #[error("formula {number}: {source}")]
    Parse {
        /// The formula.
        number: String,
        /// Why.
        source: ParseError,
    },
}

/// Parses formulas into a context.
pub struct Reference;

impl Reference {
    /// The formula with this number (and quantity, when several share a number).
    pub fn find(number: &str, quantity: Option<&str>) -> Result<&'static Formula, ReferenceError> {
        FORMULAS
            .iter()
            .find(|f| f.number == number && quantity.is_none_or(|q| f.quantity == q))
            .ok_or_else(|| ReferenceError::Unknown(format!("{number} {}", quantity.unwrap_or(""))))
    }

    /// The formula as printed, named quantities kept as symbols.
    pub fn named(ctx: &mut Context, f: &Formula) -> Result<ExprId, ReferenceError> {
        ctx.parse(f.text).map_err(|source| ReferenceError::Parse {
            number: f.number.to_owned(),
            source,
        })
    }

    /// The formula in raw parameters: named quantities replaced by their
    /// definitions, wheel momenta as `momenta` says.
    pub fn raw(ctx: &mut Context, f: &Formula, momenta: Momenta) -> Result<ExprId, ReferenceError> {
        let e = Reference::named(ctx, f)?;
        named::expand_names(ctx, e, momenta).map_err(|e| ReferenceError::Names(e.to_string()))
    }
}
