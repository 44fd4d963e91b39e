#![warn(missing_docs)]
//! Generates Rust source for the coefficient functions of the derived
//! equations: mass, damping and stiffness matrices, the characteristic
//! polynomial, the velocity coefficients, the Routh–Hurwitz quantities and
//! the lateral contact forces, for the basic bicycle or the basic bicycle
//! with any combination of a steer spring, a steer damper and front and
//! rear gyrostats.
//!
//! The derivation's results are first laid out as a layered
//! [`program::Program`] (named quantities, matrix speed coefficients,
//! velocity coefficients, Routh–Hurwitz coefficients), verified symbolically
//! against the raw derivation, then emitted with `quote!`, parsed with `syn`
//! and formatted with `prettyplease`. Output is deterministic.
//!
//! Use it like prost-build, from a build script:
//!
//! ```no_run
//! // build.rs
//! use whipple_codegen::{Addition, Additions, Generator};
//! fn main() {
//!     println!("cargo:rerun-if-changed=build.rs");
//!     Generator::new()
//!         .additions(Additions::NONE.with(Addition::SteerDamper))
//!         .module_name("bicycle")
//!         .generate()
//!         .unwrap();
//! }
//! // src/lib.rs:
//! // mod bicycle { include!(concat!(env!("OUT_DIR"), "/bicycle.rs")); }
//! ```
//!
//! The generated module depends on nothing but `core`: it defines
//! `Parameters` (Hand's raw parameters, then the additions' `k_psi`,
//! `c_psi`, `H_gf`, `H_gr`, `k_chi`, `c_chi`), the coefficient structs, and the functions
//! `coefficients`, `mass_matrix`, `damping_matrix`, `stiffness_matrix`,
//! `velocity_coefficients`, `routh_coefficients`, `characteristic`,
//! (unless turned off) `lateral_contact_forces`, and (when asked,
//! [`Generator::sensitivities`]) `sensitivities`: every coefficient with its
//! exact derivatives by every parameter, and (when asked,
//! [`Generator::generic_arithmetic`]) `coefficients_in`: the arithmetic of
//! `coefficients` over any number type. The derivation is compiled
//! into this crate, so Cargo reruns a build script that uses it whenever the
//! derivation changes; the build script needs no `rerun-if-changed` line
//! for it.

pub mod emit;
pub mod factor;
mod generic;
pub mod program;
pub mod sensitivity;

use emit::{Body, BoundsBody, MagnitudeBody, Names, OperationCount};
use proc_macro2::{Ident, TokenStream};
use program::{Matrix, Program, ENTRIES, MAX_MATRIX_POWER, MAX_SPEED_POWER};
use quote::{format_ident, quote};
use rustc_hash::FxHashMap;
use std::path::{Path, PathBuf};
use whipple_derivation::bicycle::characteristic::LETTERS;
pub use whipple_derivation::bicycle::model::{Addition, Additions};
use whipple_derivation::engine::ExprId;

/// What can go wrong while generating.
#[derive(Debug, thiserror::Error)]
pub enum CodegenError {
    /// The derivation or the program's verification failed.
    #[error(transparent)]
    Derive(#[from] whipple_derivation::bicycle::DeriveError),
    /// The emitted tokens are not a valid Rust file (a generator bug).
    #[error("emitted code does not parse: {0}")]
    Syntax(#[from] syn::Error),
    /// Writing the output failed.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// No output directory was given and `OUT_DIR` is not set.
    #[error("no output directory: set one or run from a build script (OUT_DIR)")]
    NoOutDir,
    /// The module name is not a Rust identifier.
    #[error("module name {0:?} is not a Rust identifier (letters, digits, '_', not starting with a digit)")]
    ModuleName(String),
}

/// Operation counts of the generated functions.
#[derive(Clone, Debug, Default)]
pub struct Report {
    /// Per function, in emission order.
    pub functions: Vec<(String, OperationCount)>,
    /// Where the module was written, and whether its content changed.
    pub written: Option<(PathBuf, bool)>,
}

impl Report {
    /// The count of one function.
    pub fn function(&self, name: &str) -> Option<OperationCount> {
        self.functions.iter().find(|f| f.0 == name).map(|f| f.1)
    }

    /// One line per function.
    pub fn summary(&self) -> String {
        self.functions
            .iter()
            .map(|(n, c)| {
                format!(
                    "{n}: {} arithmetic ({} add, {} mul, {} div, {} neg), {} calls",
                    c.arithmetic(),
                    c.add,
                    c.mul,
                    c.div,
                    c.neg,
                    c.call
                )
            })
            .collect::<Vec<_>>()
            .join("\n")
    }
}

/// Builder for one generated module.
#[derive(Clone, Debug)]
pub struct Generator {
    additions: Additions,
    out_dir: Option<PathBuf>,
    module_name: String,
    contact_forces: bool,
    sensitivities: bool,
    generic: bool,
}

impl Default for Generator {
    fn default() -> Self {
        Self::new()
    }
}

impl Generator {
    /// Defaults: the basic bicycle, module `coefficients` (file
    /// `coefficients.rs`) in `OUT_DIR`, with the contact forces.
    pub fn new() -> Generator {
        Generator {
            additions: Additions::NONE,
            out_dir: None,
            module_name: "coefficients".to_owned(),
            contact_forces: true,
            sensitivities: false,
            generic: false,
        }
    }

    /// The model: the basic bicycle with these additions (steer spring
    /// `k_psi`, steer damper `c_psi`, gyrostats `H_gf`, `H_gr`), derived
    /// from scratch.
    pub fn additions(&mut self, additions: Additions) -> &mut Self {
        self.additions = additions;
        self
    }

    /// Writes into `dir` instead of `OUT_DIR`.
    pub fn out_dir(&mut self, dir: impl Into<PathBuf>) -> &mut Self {
        self.out_dir = Some(dir.into());
        self
    }

    /// The module's name; the file is `<name>.rs`.
    pub fn module_name(&mut self, name: &str) -> &mut Self {
        self.module_name = name.to_owned();
        self
    }

    /// Whether to emit `lateral_contact_forces` (default true).
    pub fn contact_forces(&mut self, emit: bool) -> &mut Self {
        self.contact_forces = emit;
        self
    }

    /// Whether to emit `sensitivities`: every coefficient with its exact
    /// derivatives by every parameter (default false).
    pub fn sensitivities(&mut self, emit: bool) -> &mut Self {
        self.sensitivities = emit;
        self
    }

    /// Whether to emit `coefficients_in`: the arithmetic of `coefficients`
    /// over any number type (`Copy`, `From<f64>` and the operators), for
    /// interval or high-precision enclosures (default false).
    pub fn generic_arithmetic(&mut self, emit: bool) -> &mut Self {
        self.generic = emit;
        self
    }

    /// The file the module is written to.
    pub fn file_name(&self) -> String {
        format!("{}.rs", self.module_name)
    }

    /// Derives, verifies, emits and writes the module (only if it changed).
    pub fn generate(&self) -> Result<Report, CodegenError> {
        let dir = match &self.out_dir {
            Some(d) => d.clone(),
            None => std::env::var_os("OUT_DIR")
                .map(PathBuf::from)
                .ok_or(CodegenError::NoOutDir)?,
        };
        let (source, mut report) = self.source()?;
        let path = dir.join(self.file_name());
        let changed = write_if_changed(&path, &source).map_err(|e| CodegenError::Io {
            path: path.clone(),
            source: e,
        })?;
        report.written = Some((path, changed));
        Ok(report)
    }

    /// The module's text and its operation counts, without writing.
    pub fn source(&self) -> Result<(String, Report), CodegenError> {
        let valid = self
            .module_name
            .chars()
            .next()
            .is_some_and(|c| c.is_alphabetic() || c == '_')
            && self.module_name.chars().all(|c| c.is_alphanumeric() || c == '_')
            && syn::parse_str::<Ident>(&self.module_name).is_ok();
        if !valid {
            return Err(CodegenError::ModuleName(self.module_name.clone()));
        }
        let mut program = Program::new(self.additions)?;
        program.verify()?;
        program.optimise();
        program.verify()?;
        let mut report = Report::default();
        let mut tokens = expand_module(&program, self.contact_forces, &mut report);
        if self.sensitivities {
            tokens.extend(expand_sensitivities(&mut program, &mut report));
        }
        if self.generic {
            tokens.extend(generic::expand_generic(&program, &mut report));
        }
        let mut file: syn::File = syn::parse2(tokens)?;
        allow_unused(&mut file);
        let body = prettyplease::unparse(&file);
        let header = format!(
            "// @generated by whipple-codegen from the derivation of the {} bicycle.\n\
             // Do not edit: the build script that calls whipple_codegen::Generator regenerates it.\n\n",
            self.additions.name()
        );
        Ok((format!("{header}{body}"), report))
    }
}

/// Marks every top-level item `#[allow(dead_code)]`, as generated code
/// conventionally is: a crate that includes the module privately and uses
/// part of it builds without warnings. (An inner `#![allow]` would be
/// refused inside `include!`.)
fn allow_unused(file: &mut syn::File) {
    for item in &mut file.items {
        let attrs = match item {
            syn::Item::Const(i) => &mut i.attrs,
            syn::Item::Fn(i) => &mut i.attrs,
            syn::Item::Struct(i) => &mut i.attrs,
            syn::Item::Impl(i) => &mut i.attrs,
            syn::Item::Enum(i) => &mut i.attrs,
            syn::Item::Static(i) => &mut i.attrs,
            syn::Item::Type(i) => &mut i.attrs,
            syn::Item::Mod(i) => &mut i.attrs,
            _ => continue,
        };
        attrs.push(syn::parse_quote!(#[allow(dead_code)]));
    }
}

/// Writes `content` to `path` atomically (temporary file, then rename),
/// only when it differs from what is there. Returns whether it wrote.
pub fn write_if_changed(path: &Path, content: &str) -> std::io::Result<bool> {
    if std::fs::read_to_string(path).is_ok_and(|old| old == content) {
        return Ok(false);
    }
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(format!(".tmp{}", std::process::id()));
    let tmp = PathBuf::from(tmp);
    std::fs::write(&tmp, content)?;
    std::fs::rename(&tmp, path).inspect_err(|_| {
        let _ = std::fs::remove_file(&tmp);
    })?;
    Ok(true)
}

fn names(program: &Program) -> Names {
    let mut atoms: FxHashMap<ExprId, TokenStream> = FxHashMap::default();
    for (name, e) in &program.inputs {
        let f = format_ident!("{}", name);
        atoms.insert(*e, quote! { p.#f });
    }
    atoms.insert(program.speed, quote! { v });
    for (i, &a) in program.state.iter().enumerate() {
        atoms.insert(a, quote! { state[#i] });
    }
    let mut definitions: Vec<(ExprId, String, ExprId)> = Vec::new();
    for d in program.definitions() {
        // An aliased entry (equal to its transpose) is not defined twice.
        if !definitions.iter().any(|x| x.0 == d.symbol) {
            definitions.push((d.symbol, d.name.clone(), d.value));
        }
    }
    Names { atoms, definitions }
}

fn parameter_docs(name: &str) -> &'static str {
    match name {
        "m_r" => "Mass of the rear part (frame, rider, rear wheel).",
        "l_r" => "Forward distance of the rear mass centre from the rear contact.",
        "h_r" => "Height of the rear mass centre.",
        "R_yy" => "Rear inertia tensor component about the forward axis (mass centre).",
        "R_yz" => "Rear inertia tensor component yz (`-integral(y z dm)`, not a product of inertia).",
        "R_zz" => "Rear inertia tensor component about the vertical axis.",
        "C_r" => "Polar moment of inertia of the rear wheel.",
        "a_r" => "Rear wheel radius.",
        "m_f" => "Mass of the front part (fork, handlebar, front wheel).",
        "l_f" => "Forward distance of the front mass centre from the front contact.",
        "h_f" => "Height of the front mass centre.",
        "F_yy" => "Front inertia tensor component about the forward axis (mass centre).",
        "F_yz" => "Front inertia tensor component yz (`-integral(y z dm)`).",
        "F_zz" => "Front inertia tensor component about the vertical axis.",
        "C_f" => "Polar moment of inertia of the front wheel.",
        "a_f" => "Front wheel radius.",
        "c_w" => "Wheelbase.",
        "c_f" => "Mechanical trail, normal to the steering axis.",
        "lambda" => "Steering-axis tilt from the vertical, toward the rider (radians).",
        "g" => "Gravitational acceleration.",
        "k_psi" => "Steer spring stiffness: torque `-k_psi psi` on the front frame about the steering axis (torque per radian).",
        "c_psi" => "Steer damper coefficient: torque `-c_psi psi'` on the front frame about the steering axis (torque per rad/s).",
        "H_gf" => "Angular momentum of the front gyrostat about the front frame's lateral axis, positive in the sense of a forward-rolling wheel (mass length^2 / time).",
        "H_gr" => "Angular momentum of the rear gyrostat about the rear frame's lateral axis, positive in the sense of a forward-rolling wheel (mass length^2 / time).",
        "k_chi" => "Lean feedback gain: steer torque `-k_chi chi_r` on the front frame about the steering axis, steering into the lean for positive gains (torque per radian).",
        "c_chi" => "Lean-rate feedback gain: steer torque `-c_chi chi_r'` on the front frame about the steering axis (torque per rad/s).",
        _ => "Parameter.",
    }
}

/// Emits function bodies and records their operation counts.
struct Emitter<'a> {
    program: &'a Program,
    names: Names,
    report: &'a mut Report,
}

impl Emitter<'_> {
    /// A body computing `outputs`: its statements, and each output as an
    /// operand (parenthesised if it is a sum).
    fn body(&mut self, name: &str, outputs: &[ExprId]) -> (Vec<TokenStream>, Vec<TokenStream>) {
        let mut body = Body::new(&self.program.ctx, &self.names, outputs);
        let outs: Vec<TokenStream> = outputs.iter().map(|&o| body.operand(o)).collect();
        self.report.functions.push((name.to_owned(), body.ops));
        (body.statements().to_vec(), outs)
    }

    fn is_zero(&self, e: ExprId) -> bool {
        self.program.ctx.is_zero(e)
    }
}

/// `name: value` or the shorthand `name` when the value is that variable.
fn field_inits(fields: &[Ident], values: &[TokenStream]) -> Vec<TokenStream> {
    fields
        .iter()
        .zip(values)
        .map(|(f, v)| {
            if *f == v.to_string() {
                quote! { #f }
            } else {
                quote! { #f: #v }
            }
        })
        .collect()
}

fn matrix_tokens(v: &[TokenStream]) -> TokenStream {
    let (a, b, c, d) = (&v[0], &v[1], &v[2], &v[3]);
    quote! { [[#a, #b], [#c, #d]] }
}

/// `sum_k c_k v^k` in Horner form over the present powers, `0.0` if none.
fn horner(terms: &[(u32, TokenStream)]) -> TokenStream {
    let mut sorted: Vec<&(u32, TokenStream)> = terms.iter().collect();
    sorted.sort_by_key(|t| std::cmp::Reverse(t.0));
    let Some(&&(top, ref first)) = sorted.first() else {
        return quote! { 0.0 };
    };
    // The accumulator and whether it is a sum (needs parentheses before `*`).
    let times_v = |acc: TokenStream, sum: bool, n: u32| -> TokenStream {
        if n == 0 {
            return acc;
        }
        let base = if sum {
            quote! { (#acc) }
        } else {
            acc
        };
        (0..n).fold(base, |a, _| quote! { #a * v })
    };
    let (mut acc, mut sum, mut power) = (first.clone(), false, top);
    for &&(k, ref c) in sorted.iter().skip(1) {
        let scaled = times_v(acc, sum, power - k);
        acc = quote! { #scaled + #c };
        sum = true;
        power = k;
    }
    times_v(acc, sum, power)
}

/// `transfer_numerators(p, v)`: the entries of `adj(M s^2 + C s + K)` by
/// descending powers of `s` (layer 6).
fn expand_transfer(em: &mut Emitter) -> TokenStream {
    let outputs: Vec<ExprId> = em.program.transfer.as_flattened().as_flattened().to_vec();
    let (stmts, outs) = em.body("transfer_numerators", &outputs);
    let poly = |i: usize| {
        let c = &outs[3 * i..3 * i + 3];
        let (a, b, d) = (&c[0], &c[1], &c[2]);
        quote! { [#a, #b, #d] }
    };
    let entries: Vec<TokenStream> = (0..4).map(poly).collect();
    let (e00, e01, e10, e11) = (&entries[0], &entries[1], &entries[2], &entries[3]);
    quote! {
        /// The numerators of the transfer functions at speed `v`: entry
        /// `[output][input]` of `adj(M s^2 + C s + K)`, which maps the
        /// forcing of equation `input` (0: the lean torque `M_chi`, 1: the
        /// steer torque `M_psi`) to coordinate `output` (0: `chi_r`, 1:
        /// `psi`), as its coefficients of `s^2, s, 1`. The denominator is
        /// `characteristic(p, v)`; Hand's signs.
        #[allow(non_snake_case)]
        pub fn transfer_numerators(p: &Parameters, v: f64) -> [[[f64; 3]; 2]; 2] {
            #(#stmts)*
            [[#e00, #e01], [#e10, #e11]]
        }
    }
}

fn expand_module(program: &Program, contact_forces: bool, report: &mut Report) -> TokenStream {
    let mut em = Emitter {
        program,
        names: names(program),
        report,
    };
    let block_syms: Vec<Vec<ExprId>> = program
        .matrices
        .iter()
        .map(|b| b.entries.iter().map(|d| d.symbol).collect())
        .collect();
    let velocity_syms: Vec<ExprId> = program.velocity.iter().map(|d| d.symbol).collect();
    let routh_syms: Vec<ExprId> = program.routh.iter().map(|d| d.symbol).collect();
    let velocity_fields: Vec<Ident> = program
        .velocity
        .iter()
        .map(|d| format_ident!("{}", d.name))
        .collect();
    let routh_fields: Vec<Ident> = program
        .routh
        .iter()
        .map(|d| format_ident!("{}", d.name))
        .collect();
    let block_fields: Vec<Ident> = program
        .matrices
        .iter()
        .map(|b| format_ident!("{}", b.name()))
        .collect();

    // coefficients(): everything the stability program needs, in one pass.
    let mut all: Vec<ExprId> = block_syms.iter().flatten().copied().collect();
    all.extend(&velocity_syms);
    all.extend(&routh_syms);
    let (stmts, outs) = em.body("coefficients", &all);
    let nb = 4 * block_syms.len();
    let mats: Vec<TokenStream> = (0..block_syms.len())
        .map(|i| matrix_tokens(&outs[4 * i..4 * i + 4]))
        .collect();
    let vel = field_inits(&velocity_fields, &outs[nb..nb + velocity_syms.len()]);
    let rou = field_inits(&routh_fields, &outs[nb + velocity_syms.len()..]);

    // The matrices at speed V, each from its own nonzero entries only.
    let mut matrix_fns = Vec::new();
    for (matrix, fname, doc) in [
        (
            Matrix::Mass,
            "mass_matrix",
            "The mass matrix (3.14, 3.15); it does not depend on the speed.",
        ),
        (
            Matrix::Damping,
            "damping_matrix",
            "The damping matrix (3.14, 3.15) at speed `v`.",
        ),
        (
            Matrix::Stiffness,
            "stiffness_matrix",
            "The stiffness matrix (3.14, 3.15) at speed `v`.",
        ),
    ] {
        // (entry, power, symbol) of every nonzero coefficient.
        let parts: Vec<(usize, u32, ExprId)> = program
            .matrices
            .iter()
            .filter(|b| b.matrix == matrix)
            .flat_map(|b| {
                b.entries
                    .iter()
                    .enumerate()
                    .filter(|(_, d)| !program.ctx.is_zero(d.value))
                    .map(move |(e, d)| (e, b.power, d.symbol))
            })
            .collect();
        let syms: Vec<ExprId> = parts.iter().map(|x| x.2).collect();
        let (st, out) = em.body(fname, &syms);
        let entries: Vec<TokenStream> = (0..4)
            .map(|e| {
                let terms: Vec<(u32, TokenStream)> = parts
                    .iter()
                    .zip(&out)
                    .filter(|(x, _)| x.0 == e)
                    .map(|(x, t)| (x.1, t.clone()))
                    .collect();
                horner(&terms)
            })
            .collect();
        let value = matrix_tokens(&entries);
        let ident = format_ident!("{}", fname);
        let signature = if matrix == Matrix::Mass {
            quote! { pub fn #ident(p: &Parameters) -> [[f64; 2]; 2] }
        } else {
            quote! { pub fn #ident(p: &Parameters, v: f64) -> [[f64; 2]; 2] }
        };
        matrix_fns.push(quote! {
            #[doc = #doc]
            #[allow(non_snake_case)]
            #signature {
                #(#st)*
                #value
            }
        });
    }

    // coefficient_error_bounds(): the rounding-error bound of every output
    // of coefficients().
    let mut bounds = BoundsBody::new(&program.ctx, &em.names, &all);
    let errors: Vec<TokenStream> = all
        .iter()
        .map(|&b| {
            let e = bounds.error(b);
            // Twice the first-order bound covers the second-order terms.
            quote! { 2.0 * #e }
        })
        .collect();
    let bound_stmts = bounds.statements().to_vec();
    let bound_mats: Vec<TokenStream> = (0..block_syms.len())
        .map(|i| matrix_tokens(&errors[4 * i..4 * i + 4]))
        .collect();
    let bound_vel = field_inits(&velocity_fields, &errors[nb..nb + velocity_syms.len()]);
    let bound_rou = field_inits(&routh_fields, &errors[nb + velocity_syms.len()..]);

    // coefficient_error_bounds_a_priori(): the cheap, looser bounds.
    let mut magnitudes = MagnitudeBody::new(&program.ctx, &em.names, &all);
    let prior: Vec<TokenStream> = all.iter().map(|&b| magnitudes.error(b)).collect();
    let prior_stmts = magnitudes.statements().to_vec();
    let prior_mats: Vec<TokenStream> = (0..block_syms.len())
        .map(|i| matrix_tokens(&prior[4 * i..4 * i + 4]))
        .collect();
    let prior_vel = field_inits(&velocity_fields, &prior[nb..nb + velocity_syms.len()]);
    let prior_rou = field_inits(&routh_fields, &prior[nb + velocity_syms.len()..]);

    let (v_stmts, v_outs) = em.body("velocity_coefficients", &velocity_syms);
    let v_outs = field_inits(&velocity_fields, &v_outs);
    let (r_stmts, r_outs) = em.body("routh_coefficients", &routh_syms);
    let r_outs = field_inits(&routh_fields, &r_outs);

    // characteristic(): A..E at speed v from the velocity coefficients.
    let letters: Vec<TokenStream> = LETTERS
        .iter()
        .map(|l| {
            let l = l.to_ascii_lowercase();
            let terms: Vec<(u32, TokenStream)> = program
                .velocity
                .iter()
                .filter(|d| d.name.starts_with(l))
                .map(|d| {
                    let k: u32 = d.name[1..]
                        .parse()
                        .expect("velocity coefficient names end in a power");
                    let f = format_ident!("{}", d.name);
                    (k, quote! { k.#f })
                })
                .collect();
            horner(&terms)
        })
        .collect();

    let contact_fn = contact_forces.then(|| {
        let mut contact_outs = Vec::new();
        for side in &program.contact {
            contact_outs.extend(side.iter().copied());
        }
        let (f_stmts, f_outs) = em.body("lateral_contact_forces", &contact_outs);
        let force = |side: usize| -> TokenStream {
            let terms: Vec<TokenStream> = (0..6)
                .filter(|&i| !em.is_zero(program.contact[side][i]))
                .map(|i| {
                    let c = &f_outs[6 * side + i];
                    quote! { #c * state[#i] }
                })
                .collect();
            if terms.is_empty() {
                quote! { 0.0 }
            } else {
                quote! { #(#terms)+* }
            }
        };
        let (rear, front) = (force(0), force(1));
        quote! {
            /// The lateral contact forces `[F_r, F_f]` on the rear and front
            /// wheels (3.13a, b) at speed `v`, for the lean and steer state
            /// `[chi_r'', chi_r', chi_r, psi'', psi', psi]`.
            #[allow(non_snake_case)]
            pub fn lateral_contact_forces(p: &Parameters, v: f64, state: &[f64; 6]) -> [f64; 2] {
                #(#f_stmts)*
                [#rear, #front]
            }
        }
    });

    let transfer_fn = expand_transfer(&mut em);

    let counts: Vec<TokenStream> = em
        .report
        .functions
        .iter()
        .map(|(n, c)| {
            let (a, m, d, g, k) = (c.add, c.mul, c.div, c.neg, c.call);
            quote! { (#n, OperationCount { add: #a, mul: #m, div: #d, neg: #g, call: #k }) }
        })
        .collect();

    let types = expand_types(program);
    let by_speed = expand_by_speed(program);
    let model = program.additions.name();
    let parameters: Vec<String> = program.inputs.iter().map(|(n, _)| n.clone()).collect();
    let routh7_power = program.routh7_power;
    let speed_terms = (MAX_SPEED_POWER + 1) as usize;
    quote! {
        /// The model this module was generated for (`basic`, or the additions
        /// to it joined by `+`).
        pub const MODEL: &str = #model;

        /// The names of the [`Parameters`] fields, in order.
        pub const PARAMETERS: &[&str] = &[#(#parameters),*];

        /// The number of coefficients of every speed polynomial returned by
        /// the `by_speed` methods (powers `V^0` up to `V^(SPEED_TERMS - 1)`).
        pub const SPEED_TERMS: usize = #speed_terms;

        /// The power `p` of `V` factored out of (4.7a): the Routh–Hurwitz
        /// coefficients `r_k` are those of `(BCD - AD^2 - B^2 E) / V^p`.
        pub const ROUTH7_SPEED_POWER: u32 = #routh7_power;

        #types

        /// Arithmetic in one generated function, as counted by the generator.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub struct OperationCount {
            /// Additions and subtractions.
            pub add: u32,
            /// Multiplications.
            pub mul: u32,
            /// Divisions.
            pub div: u32,
            /// Negations.
            pub neg: u32,
            /// Calls of `sin`, `cos`, `sqrt`.
            pub call: u32,
        }

        /// The operation count of each generated function.
        pub const OPERATION_COUNTS: &[(&str, OperationCount)] = &[#(#counts),*];

        /// Everything the stability program needs, computed in one pass:
        /// the speed coefficients of M, C, K (3.14, 3.15), the velocity
        /// coefficients of A..E (4.1)-(4.5) and the Routh–Hurwitz
        /// coefficients of (4.6) and (4.7a).
        #[allow(non_snake_case)]
        pub fn coefficients(p: &Parameters) -> Coefficients {
            #(#stmts)*
            Coefficients {
                matrices: MatrixCoefficients { #(#block_fields: #mats),* },
                velocity: VelocityCoefficients { #(#vel),* },
                routh: RouthCoefficients { #(#rou),* },
            }
        }

        #(#matrix_fns)*

        /// The unit roundoff of `f64`.
        const UNIT_ROUNDOFF: f64 = f64::EPSILON / 2.0;

        /// Bounds on the absolute rounding error of everything
        /// [`coefficients`] computes, by running error analysis of the same
        /// arithmetic, each parameter taken with a relative error of one unit
        /// roundoff (they are often computed themselves). A coefficient
        /// whose magnitude is below its bound is zero to rounding.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn coefficient_error_bounds(p: &Parameters) -> Coefficients {
            #(#bound_stmts)*
            Coefficients {
                matrices: MatrixCoefficients { #(#block_fields: #bound_mats),* },
                velocity: VelocityCoefficients { #(#bound_vel),* },
                routh: RouthCoefficients { #(#bound_rou),* },
            }
        }

        /// A priori bounds on the absolute rounding error of everything
        /// [`coefficients`] computes (the absolute-value evaluation times
        /// `gamma_n`, `n` the roundings on the longest path, each parameter
        /// with one): looser than [`coefficient_error_bounds`] and several
        /// times cheaper. Where every coefficient is above this bound, the
        /// running bounds cannot reach any of them.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn coefficient_error_bounds_a_priori(p: &Parameters) -> Coefficients {
            #(#prior_stmts)*
            Coefficients {
                matrices: MatrixCoefficients { #(#block_fields: #prior_mats),* },
                velocity: VelocityCoefficients { #(#prior_vel),* },
                routh: RouthCoefficients { #(#prior_rou),* },
            }
        }

        /// The velocity coefficients of A..E (4.1)-(4.5).
        #[allow(non_snake_case)]
        pub fn velocity_coefficients(p: &Parameters) -> VelocityCoefficients {
            #(#v_stmts)*
            VelocityCoefficients { #(#v_outs),* }
        }

        /// The Routh–Hurwitz coefficients of (4.6) and (4.7a).
        #[allow(non_snake_case)]
        pub fn routh_coefficients(p: &Parameters) -> RouthCoefficients {
            #(#r_stmts)*
            RouthCoefficients { #(#r_outs),* }
        }

        /// The characteristic polynomial's coefficients `[A, B, C, D, E]` at
        /// speed `v` (3.17), `A s^4 + B s^3 + C s^2 + D s + E`.
        pub fn characteristic(p: &Parameters, v: f64) -> [f64; 5] {
            let k = velocity_coefficients(p);
            [#(#letters),*]
        }

        #contact_fn

        #transfer_fn

        #by_speed
    }
}

/// The parameter and coefficient structs.
fn expand_types(program: &Program) -> TokenStream {
    let fields: Vec<TokenStream> = program
        .inputs
        .iter()
        .map(|(n, _)| {
            let f = format_ident!("{}", n);
            let doc = parameter_docs(n);
            quote! { #[doc = #doc] pub #f: f64, }
        })
        .collect();
    let count = program.inputs.len();
    let field_idents: Vec<Ident> = program
        .inputs
        .iter()
        .map(|(n, _)| format_ident!("{}", n))
        .collect();
    let from_values: Vec<TokenStream> = field_idents
        .iter()
        .enumerate()
        .map(|(i, f)| quote! { #f: v[#i] })
        .collect();
    let blocks: Vec<TokenStream> = program
        .matrices
        .iter()
        .map(|b| {
            let f = format_ident!("{}", b.name());
            let what = match b.matrix {
                Matrix::Mass => "Mass matrix",
                Matrix::Damping => "Damping matrix",
                Matrix::Stiffness => "Stiffness matrix",
            };
            let doc = format!("{what}: coefficient of `V^{}`.", b.power);
            quote! { #[doc = #doc] pub #f: [[f64; 2]; 2], }
        })
        .collect();
    let velocity: Vec<TokenStream> = program
        .velocity
        .iter()
        .map(|d| {
            let f = format_ident!("{}", d.name);
            let doc = format!(
                "Coefficient of `V^{}` in `{}`.",
                &d.name[1..],
                d.name[..1].to_ascii_uppercase()
            );
            quote! { #[doc = #doc] pub #f: f64, }
        })
        .collect();
    let p = program.routh7_power;
    let routh: Vec<TokenStream> = program
        .routh
        .iter()
        .map(|d| {
            let f = format_ident!("{}", d.name);
            let doc = if d.name.starts_with('v') {
                format!("Coefficient of `V^{}` in `BC - AD` (4.6).", &d.name[1..])
            } else {
                format!(
                    "Coefficient of `V^{}` in `(BCD - AD^2 - B^2 E) / V^{p}` (4.7a).",
                    &d.name[1..]
                )
            };
            quote! { #[doc = #doc] pub #f: f64, }
        })
        .collect();
    let entry_docs = ENTRIES.join(", ");
    let matrix_doc = format!(
        "Speed coefficients of the matrices, one block per power of `V` the derivation yields. \
         Entries row-major: rows (lean, steer), columns (chi_r, psi): {entry_docs}."
    );
    quote! {
        /// The raw parameters of Hand's basic bicycle model, then those of
        /// the additions to it.
        #[allow(non_snake_case)]
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Parameters {
            #(#fields)*
        }

        impl Parameters {
            /// From values in the order of [`PARAMETERS`].
            pub fn from_values(v: &[f64; #count]) -> Parameters {
                Parameters { #(#from_values),* }
            }

            /// The values in the order of [`PARAMETERS`].
            pub fn values(&self) -> [f64; #count] {
                [#(self.#field_idents),*]
            }
        }

        #[doc = #matrix_doc]
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct MatrixCoefficients {
            #(#blocks)*
        }

        /// Velocity coefficients (4.1)-(4.5): `A`..`E` as polynomials in `V`.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct VelocityCoefficients {
            #(#velocity)*
        }

        /// Routh–Hurwitz coefficients: `BC - AD = sum v_k V^k` (4.6) and
        /// `(BCD - AD^2 - EB^2) / V^p = sum r_k V^k` (4.7a), `p` =
        /// [`ROUTH7_SPEED_POWER`].
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct RouthCoefficients {
            #(#routh)*
        }

        /// Everything [`coefficients`] computes.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Coefficients {
            /// Speed coefficients of M, C, K.
            pub matrices: MatrixCoefficients,
            /// Velocity coefficients of A..E.
            pub velocity: VelocityCoefficients,
            /// Routh–Hurwitz coefficients.
            pub routh: RouthCoefficients,
        }
    }
}

/// `by_speed` accessors: the coefficients as dense polynomials in `V`, the
/// model-independent form the stability program works on.
fn expand_by_speed(program: &Program) -> TokenStream {
    let terms = (MAX_MATRIX_POWER + 1) as usize;
    let matrices: Vec<TokenStream> = Matrix::ALL
        .iter()
        .map(|&m| {
            let powers: Vec<TokenStream> = (0..terms as u32)
                .map(|k| match program.block(m, k) {
                    Some(b) => {
                        let f = format_ident!("{}", b.name());
                        quote! { self.#f }
                    }
                    None => quote! { [[0.0; 2]; 2] },
                })
                .collect();
            quote! { [#(#powers),*] }
        })
        .collect();
    let letters: Vec<TokenStream> = LETTERS
        .iter()
        .map(|l| {
            let l = l.to_ascii_lowercase();
            let powers: Vec<TokenStream> = (0..=MAX_SPEED_POWER)
                .map(|k| {
                    let name = format!("{l}{k}");
                    if program.velocity.iter().any(|d| d.name == name) {
                        let f = format_ident!("{}", name);
                        quote! { self.#f }
                    } else {
                        quote! { 0.0 }
                    }
                })
                .collect();
            quote! { [#(#powers),*] }
        })
        .collect();
    let routh = |prefix: char, shift: u32| -> Vec<TokenStream> {
        (0..=MAX_SPEED_POWER)
            .map(|k| {
                let name = k.checked_sub(shift).map(|j| format!("{prefix}{j}"));
                match name {
                    Some(n) if program.routh.iter().any(|d| d.name == n) => {
                        let f = format_ident!("{}", n);
                        quote! { self.#f }
                    }
                    _ => quote! { 0.0 },
                }
            })
            .collect()
    };
    let delta2 = routh('v', 0);
    let delta3 = routh('r', program.routh7_power);
    quote! {
        impl MatrixCoefficients {
            /// `[M, C, K][k]`: the coefficient of `V^k` in each matrix.
            pub fn by_speed(&self) -> [[[[f64; 2]; 2]; #terms]; 3] {
                [#(#matrices),*]
            }
        }

        impl VelocityCoefficients {
            /// `[A, B, C, D, E][k]`: the coefficient of `V^k` in each.
            pub fn by_speed(&self) -> [[f64; SPEED_TERMS]; 5] {
                [#(#letters),*]
            }
        }

        impl RouthCoefficients {
            /// `[BC - AD, BCD - AD^2 - B^2 E][k]`: the coefficient of `V^k`
            /// in each (the `r_k` shifted back by [`ROUTH7_SPEED_POWER`]).
            pub fn by_speed(&self) -> [[f64; SPEED_TERMS]; 2] {
                [[#(#delta2),*], [#(#delta3),*]]
            }
        }
    }
}

/// The symbols of everything `coefficients()` returns, in its order:
/// matrix blocks, velocity coefficients, Routh–Hurwitz coefficients.
fn coefficient_symbols(program: &Program) -> Vec<ExprId> {
    let mut all: Vec<ExprId> = program
        .matrices
        .iter()
        .flat_map(|b| b.entries.iter().map(|d| d.symbol))
        .collect();
    all.extend(program.velocity.iter().map(|d| d.symbol));
    all.extend(program.routh.iter().map(|d| d.symbol));
    all
}

/// A `Coefficients` literal from one operand per coefficient symbol.
fn coefficients_literal(program: &Program, outs: &[TokenStream]) -> TokenStream {
    let nb = 4 * program.matrices.len();
    let nv = program.velocity.len();
    let blocks: Vec<Ident> = program
        .matrices
        .iter()
        .map(|b| format_ident!("{}", b.name()))
        .collect();
    let mats: Vec<TokenStream> = (0..program.matrices.len())
        .map(|i| matrix_tokens(&outs[4 * i..4 * i + 4]))
        .collect();
    let fields = |defs: &[program::Definition]| -> Vec<Ident> {
        defs.iter().map(|d| format_ident!("{}", d.name)).collect()
    };
    let vel = field_inits(&fields(&program.velocity), &outs[nb..nb + nv]);
    let rou = field_inits(&fields(&program.routh), &outs[nb + nv..]);
    quote! {
        Coefficients {
            matrices: MatrixCoefficients { #(#blocks: #mats),* },
            velocity: VelocityCoefficients { #(#vel),* },
            routh: RouthCoefficients { #(#rou),* },
        }
    }
}

/// `sensitivities()`: the coefficients and their derivatives by every
/// parameter, in one body that shares subexpressions between them.
fn expand_sensitivities(program: &mut Program, report: &mut Report) -> TokenStream {
    let all = coefficient_symbols(program);
    let derivatives = sensitivity::derivatives(program, &all);
    let mut names = names(program);
    names.definitions.extend(
        derivatives
            .definitions
            .iter()
            .map(|d| (d.symbol, d.name.clone(), d.value)),
    );
    let mut outputs = all.clone();
    outputs.extend(
        derivatives
            .by_parameter
            .iter()
            .flatten()
            .filter(|e| !program.ctx.is_zero(**e)),
    );
    let mut body = Body::new(&program.ctx, &names, &outputs);
    let values: Vec<TokenStream> = all.iter().map(|&o| body.operand(o)).collect();
    let value = coefficients_literal(program, &values);
    let per_parameter: Vec<TokenStream> = derivatives
        .by_parameter
        .iter()
        .map(|row| {
            let outs: Vec<TokenStream> = row.iter().map(|&o| body.operand(o)).collect();
            coefficients_literal(program, &outs)
        })
        .collect();
    let stmts = body.statements().to_vec();
    report.functions.push(("sensitivities".to_owned(), body.ops));
    let count = program.inputs.len();
    quote! {
        /// Everything [`coefficients`] computes, and its exact derivatives
        /// by each parameter in the order of [`PARAMETERS`] (the engine
        /// differentiated the derivation's layers; the derivatives reuse
        /// the values' subexpressions).
        #[allow(non_snake_case, clippy::all)]
        pub fn sensitivities(p: &Parameters) -> (Coefficients, [Coefficients; #count]) {
            #(#stmts)*
            (#value, [#(#per_parameter),*])
        }
    }
}
