//! The three forms a parameter set can take, and the names of their fields.

/// The form of a parameter set.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Form {
    /// The 17 inputs of Appendix B.
    AppendixB,
    /// Hand's tensor components.
    Tensor,
    /// Meijaard et al. (2007).
    Benchmark,
}

impl Form {
    /// Name in files.
    pub fn name(self) -> &'static str {
        match self {
            Form::AppendixB => "appendix-b",
            Form::Tensor => "tensor",
            Form::Benchmark => "benchmark",
        }
    }

    pub(crate) fn from_name(s: &str) -> Option<Form> {
        [Form::AppendixB, Form::Tensor, Form::Benchmark]
            .into_iter()
            .find(|f| f.name() == s)
    }

    /// Required parameter names.
    pub fn required(self) -> &'static [&'static str] {
        match self {
            Form::AppendixB => &[
                "m_r",
                "l_r",
                "h_r",
                "R_yp",
                "R_zp",
                "alpha_r",
                "c_w",
                "c_f",
                "lambda",
                "m_f",
                "d",
                "u",
                "F_yp",
                "F_zp",
                "alpha_f",
                "Cr_over_ar",
                "Cf_over_af",
            ],
            Form::Tensor => &[
                "m_r", "l_r", "h_r", "R_yy", "R_yz", "R_zz", "C_r", "a_r", "m_f", "l_f", "h_f", "F_yy",
                "F_yz", "F_zz", "C_f", "a_f", "c_w", "c_f", "lambda",
            ],
            Form::Benchmark => crate::benchmark::FIELDS,
        }
    }

    /// Optional parameter names: `g` (default [`crate::units::Units::gravity`]),
    /// the additions `k_psi`, `c_psi`, `H_gf`, `H_gr`, `k_chi`, `c_chi` (default 0), and the
    /// benchmark's wheel inertias about the vertical, which must equal those
    /// about the forward axis.
    pub fn optional(self) -> &'static [&'static str] {
        match self {
            Form::Benchmark => &[
                "g", "k_psi", "c_psi", "H_gf", "H_gr", "k_chi", "c_chi", "IRzz", "IFzz",
            ],
            _ => &["g", "k_psi", "c_psi", "H_gf", "H_gr", "k_chi", "c_chi"],
        }
    }

    /// The fields that are angles: each from -180 to 180 degrees (-pi to
    /// pi radians), in files, ranges and the fast path alike.
    pub const fn angles(self) -> &'static [&'static str] {
        match self {
            Form::AppendixB => &["alpha_r", "lambda", "alpha_f"],
            Form::Tensor => &["lambda"],
            Form::Benchmark => &["lam"],
        }
    }

    pub(crate) fn knows(self, field: &str) -> bool {
        self.required().contains(&field) || self.optional().contains(&field)
    }
}
