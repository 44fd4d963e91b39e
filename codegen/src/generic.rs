//! `coefficients_in`: the arithmetic of `coefficients` over any number type,
//! for the numerics that need more than `f64` can give (interval
//! enclosures in `f64` and in high precision, which decide the signs the
//! rounded coefficients leave in doubt).

use crate::emit::Body;
use crate::program::{Matrix, Program, MAX_MATRIX_POWER, MAX_SPEED_POWER};
use crate::{names, Report};
use proc_macro2::TokenStream;
use quote::quote;
use whipple_derivation::bicycle::characteristic::LETTERS;
use whipple_derivation::engine::ExprId;

/// `coefficients_in(p, sin, cos)`: every coefficient `coefficients`
/// computes, by the same arithmetic on `T`, laid out as the `by_speed`
/// methods lay them out.
pub(crate) fn expand_generic(program: &Program, report: &mut Report) -> TokenStream {
    let mut names = names(program);
    for (i, (_, e)) in program.inputs.iter().enumerate() {
        names.atoms.insert(*e, quote! { p[#i] });
    }
    let mut all: Vec<ExprId> = Vec::new();
    for b in &program.matrices {
        all.extend(b.entries.iter().map(|d| d.symbol));
    }
    all.extend(program.velocity.iter().map(|d| d.symbol));
    all.extend(program.routh.iter().map(|d| d.symbol));
    let mut body = Body::generic(&program.ctx, &names, &all);
    let outs: Vec<TokenStream> = all.iter().map(|&o| body.operand(o)).collect();
    let stmts = body.statements().to_vec();
    report.functions.push(("coefficients_in".to_owned(), body.ops));
    let (matrices, letters, hurwitz) = layout(program, &outs);
    let count = program.inputs.len();
    let terms = (MAX_MATRIX_POWER + 1) as usize;
    quote! {
        /// Everything [`coefficients`] computes, by the same arithmetic in
        /// any number type `T` (intervals, high precision): `p` holds
        /// Hand's parameters in the order of [`PARAMETERS`], `sin` and
        /// `cos` are those of `T`. The result is laid out as the `by_speed`
        /// methods lay out [`coefficients`]: `[M, C, K][k]`,
        /// `[A, B, C, D, E][k]` and `[BC - AD, BCD - AD^2 - B^2 E][k]`.
        #[allow(non_snake_case, clippy::all)]
        pub fn coefficients_in<T>(
            p: &[T; #count],
            sin: impl Fn(T) -> T,
            cos: impl Fn(T) -> T,
        ) -> ([[[[T; 2]; 2]; #terms]; 3], [[T; SPEED_TERMS]; 5], [[T; SPEED_TERMS]; 2])
        where
            T: Copy
                + From<f64>
                + core::ops::Add<Output = T>
                + core::ops::Sub<Output = T>
                + core::ops::Mul<Output = T>
                + core::ops::Div<Output = T>
                + core::ops::Neg<Output = T>,
        {
            let z = T::from(0.0);
            #(#stmts)*
            (#matrices, #letters, #hurwitz)
        }
    }
}

/// The `by_speed` layout of `outs` (one operand per matrix entry, velocity
/// and Routh–Hurwitz coefficient, in `coefficients`' order), `z` for zero.
fn layout(program: &Program, outs: &[TokenStream]) -> (TokenStream, TokenStream, TokenStream) {
    let zero = quote! { z };
    let zeros = quote! { [[z; 2]; 2] };
    let matrices: Vec<TokenStream> = Matrix::ALL
        .iter()
        .map(|&m| {
            let powers: Vec<TokenStream> = (0..=MAX_MATRIX_POWER)
                .map(|k| {
                    match program
                        .matrices
                        .iter()
                        .position(|b| b.matrix == m && b.power == k)
                    {
                        Some(i) => {
                            let e = &outs[4 * i..4 * i + 4];
                            let (a, b, c, d) = (&e[0], &e[1], &e[2], &e[3]);
                            quote! { [[#a, #b], [#c, #d]] }
                        }
                        None => zeros.clone(),
                    }
                })
                .collect();
            quote! { [#(#powers),*] }
        })
        .collect();
    let nb = 4 * program.matrices.len();
    let nv = program.velocity.len();
    let find = |defs: &[crate::program::Definition], at: usize, name: String| -> TokenStream {
        match defs.iter().position(|d| d.name == name) {
            Some(i) => outs[at + i].clone(),
            None => zero.clone(),
        }
    };
    let letters: Vec<TokenStream> = LETTERS
        .iter()
        .map(|l| {
            let l = l.to_ascii_lowercase();
            let powers: Vec<TokenStream> = (0..=MAX_SPEED_POWER)
                .map(|k| find(&program.velocity, nb, format!("{l}{k}")))
                .collect();
            quote! { [#(#powers),*] }
        })
        .collect();
    let routh = |prefix: char, shift: u32| -> TokenStream {
        let powers: Vec<TokenStream> = (0..=MAX_SPEED_POWER)
            .map(|k| match k.checked_sub(shift) {
                Some(j) => find(&program.routh, nb + nv, format!("{prefix}{j}")),
                None => zero.clone(),
            })
            .collect();
        quote! { [#(#powers),*] }
    };
    let (delta2, delta3) = (routh('v', 0), routh('r', program.routh7_power));
    (
        quote! { [#(#matrices),*] },
        quote! { [#(#letters),*] },
        quote! { [#delta2, #delta3] },
    )
}
