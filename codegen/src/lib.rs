#![warn(missing_docs)]
//! Generates Rust source for the coefficient functions of the derived
//! equations: mass, damping and stiffness matrices, the characteristic
//! polynomial, the velocity coefficients, the Routh–Hurwitz quantities and
//! the lateral contact forces.
//!
//! The derivation's results are first laid out as a layered
//! [`program::Program`] (named quantities, matrix speed coefficients,
//! velocity coefficients, Routh–Hurwitz coefficients), verified symbolically
//! against the raw derivation, then emitted with `quote!`, parsed with `syn`
//! and formatted with `prettyplease`. Output is deterministic.
//!
//! ```no_run
//! // In a build script:
//! let report = whipple_codegen::Generator::new().file_name("coefficients.rs").generate().unwrap();
//! println!("{}", report.summary());
//! ```

pub mod emit;
pub mod factor;
pub mod program;

use emit::{Body, Names, OperationCount};
use proc_macro2::TokenStream;
use program::{Program, ENTRIES, MATRICES};
use quote::{format_ident, quote};
use rustc_hash::FxHashMap;
use std::path::{Path, PathBuf};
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

/// Builder for the generated module.
#[derive(Clone, Debug)]
pub struct Generator {
    out_dir: Option<PathBuf>,
    file_name: String,
}

impl Default for Generator {
    fn default() -> Self {
        Self::new()
    }
}

impl Generator {
    /// Defaults: file `coefficients.rs` in `OUT_DIR`.
    pub fn new() -> Generator {
        Generator {
            out_dir: None,
            file_name: "coefficients.rs".to_owned(),
        }
    }

    /// Writes into `dir` instead of `OUT_DIR`.
    pub fn out_dir(&mut self, dir: impl Into<PathBuf>) -> &mut Self {
        self.out_dir = Some(dir.into());
        self
    }

    /// The file name of the module.
    pub fn file_name(&mut self, name: &str) -> &mut Self {
        self.file_name = name.to_owned();
        self
    }

    /// Derives, verifies, emits and writes the module (only if it changed).
    pub fn generate(&self) -> Result<Report, CodegenError> {
        let dir = match &self.out_dir {
            Some(d) => d.clone(),
            None => std::env::var_os("OUT_DIR")
                .map(PathBuf::from)
                .ok_or(CodegenError::NoOutDir)?,
        };
        let (source, mut report) = source()?;
        let path = dir.join(&self.file_name);
        let changed = write_if_changed(&path, &source).map_err(|e| CodegenError::Io {
            path: path.clone(),
            source: e,
        })?;
        report.written = Some((path, changed));
        Ok(report)
    }
}

/// Writes `content` to `path` atomically (temporary file, then rename),
/// only when it differs from what is there. Returns whether it wrote.
pub fn write_if_changed(path: &Path, content: &str) -> std::io::Result<bool> {
    if std::fs::read_to_string(path).is_ok_and(|old| old == content) {
        return Ok(false);
    }
    let tmp = path.with_extension("rs.tmp");
    std::fs::write(&tmp, content)?;
    std::fs::rename(&tmp, path)?;
    Ok(true)
}

/// The generated module's text and its operation counts.
pub fn source() -> Result<(String, Report), CodegenError> {
    let mut program = Program::basic()?;
    program.verify()?;
    program.optimise();
    program.verify()?;
    let mut report = Report::default();
    let tokens = expand_module(&mut program, &mut report);
    let file: syn::File = syn::parse2(tokens)?;
    let body = prettyplease::unparse(&file);
    let header = "// @generated by whipple-codegen from the derivation of the basic bicycle.\n\
                  // Do not edit: `cargo build -p whipple-model` regenerates it.\n\n";
    Ok((format!("{header}{body}"), report))
}

fn names(program: &mut Program) -> Names {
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
        _ => "Parameter.",
    }
}

struct Emitted<'a> {
    program: &'a Program,
    names: Names,
    report: &'a mut Report,
}

impl Emitted<'_> {
    /// A body computing `outputs`, and the tokens of each output.
    fn body(&mut self, name: &str, outputs: &[ExprId]) -> (Vec<TokenStream>, Vec<TokenStream>) {
        let mut body = Body::new(&self.program.ctx, &self.names, outputs);
        let outs: Vec<TokenStream> = outputs.iter().map(|&o| body.expr(o)).collect();
        self.report.functions.push((name.to_owned(), body.ops));
        (body.statements().to_vec(), outs)
    }
}

/// `name: value` or the shorthand `name` when the value is that variable.
fn field_inits(fields: &[proc_macro2::Ident], values: &[TokenStream]) -> Vec<TokenStream> {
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

fn expand_module(program: &mut Program, report: &mut Report) -> TokenStream {
    let names = names(program);
    let program: &Program = program;
    let mut em = Emitted {
        program,
        names,
        report,
    };

    let fields: Vec<TokenStream> = program
        .inputs
        .iter()
        .map(|(n, _)| {
            let f = format_ident!("{}", n);
            let doc = parameter_docs(n);
            quote! { #[doc = #doc] pub #f: f64, }
        })
        .collect();
    let matrix_syms: Vec<Vec<ExprId>> = program
        .matrices
        .iter()
        .map(|m| m.iter().map(|d| d.symbol).collect())
        .collect();
    let velocity_syms: Vec<ExprId> = program.velocity.iter().map(|d| d.symbol).collect();
    let routh_syms: Vec<ExprId> = program.routh.iter().map(|d| d.symbol).collect();
    let velocity_fields: Vec<_> = program
        .velocity
        .iter()
        .map(|d| format_ident!("{}", d.name))
        .collect();
    let routh_fields: Vec<_> = program
        .routh
        .iter()
        .map(|d| format_ident!("{}", d.name))
        .collect();
    let matrix_fields: Vec<_> = MATRICES.iter().map(|m| format_ident!("{}", m)).collect();

    // coefficients(): everything the stability program needs, in one pass.
    let mut all = Vec::new();
    for m in &matrix_syms {
        all.extend(m.iter().copied());
    }
    all.extend(&velocity_syms);
    all.extend(&routh_syms);
    let (stmts, outs) = em.body("coefficients", &all);
    let mats: Vec<TokenStream> = (0..4).map(|i| matrix_tokens(&outs[4 * i..4 * i + 4])).collect();
    let vel = field_inits(&velocity_fields, &outs[16..16 + velocity_syms.len()]);
    let rou = field_inits(&routh_fields, &outs[16 + velocity_syms.len()..]);
    let coefficients_fn = quote! {
        /// Everything the stability program needs, computed in one pass:
        /// the speed coefficients of M, C, K (3.14, 3.15), the velocity
        /// coefficients of A..E (4.1)-(4.5) and the Routh–Hurwitz
        /// coefficients of (4.6) and (4.7a).
        #[allow(non_snake_case)]
        pub fn coefficients(p: &Parameters) -> Coefficients {
            #(#stmts)*
            Coefficients {
                matrices: MatrixCoefficients { #(#matrix_fields: #mats),* },
                velocity: VelocityCoefficients { #(#vel),* },
                routh: RouthCoefficients { #(#rou),* },
            }
        }
    };

    // The matrices at speed V.
    let (m_stmts, m_outs) = em.body("mass_matrix", &matrix_syms[0]);
    let m_tok = matrix_tokens(&m_outs);
    let (c_stmts, c_outs) = em.body("damping_matrix_per_speed", &matrix_syms[1]);
    let c_tok: Vec<TokenStream> = c_outs.iter().map(|t| quote! { #t * v }).collect();
    let c_tok = matrix_tokens(&c_tok);
    let mut k_syms = matrix_syms[2].clone();
    k_syms.extend(&matrix_syms[3]);
    let (k_stmts, k_outs) = em.body("stiffness_matrix", &k_syms);
    let k_tok: Vec<TokenStream> = (0..4)
        .map(|i| {
            let (k0, k2) = (&k_outs[i], &k_outs[4 + i]);
            quote! { #k0 + #k2 * (v * v) }
        })
        .collect();
    let k_tok = matrix_tokens(&k_tok);
    let (v_stmts, v_outs) = em.body("velocity_coefficients", &velocity_syms);
    let v_outs = field_inits(&velocity_fields, &v_outs);
    let (r_stmts, r_outs) = em.body("routh_coefficients", &routh_syms);
    let r_outs = field_inits(&routh_fields, &r_outs);

    // Contact forces: coefficient of each state entry.
    let mut contact_outs = Vec::new();
    for side in &program.contact {
        contact_outs.extend(side.iter().copied());
    }
    let (f_stmts, f_outs) = em.body("lateral_contact_forces", &contact_outs);
    let force = |coefs: &[TokenStream]| -> TokenStream {
        let terms: Vec<TokenStream> = coefs
            .iter()
            .enumerate()
            .map(|(i, c)| quote! { #c * state[#i] })
            .collect();
        quote! { #(#terms)+* }
    };
    let (rear, front) = (force(&f_outs[..6]), force(&f_outs[6..]));

    let counts: Vec<TokenStream> = em
        .report
        .functions
        .iter()
        .map(|(n, c)| {
            let (a, m, d, g, k) = (c.add, c.mul, c.div, c.neg, c.call);
            quote! { (#n, OperationCount { add: #a, mul: #m, div: #d, neg: #g, call: #k }) }
        })
        .collect();

    let entry_docs = ENTRIES.join(", ");
    let matrix_doc = format!("Entries row-major: rows (lean, steer), columns (chi_r, psi): {entry_docs}.");
    quote! {
        /// The raw parameters of Hand's basic bicycle model.
        #[allow(non_snake_case)]
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct Parameters {
            #(#fields)*
        }

        /// Speed coefficients of the matrices: `M`, `C = c1 V`, `K = k0 + k2 V^2`.
        #[doc = #matrix_doc]
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct MatrixCoefficients {
            /// Mass matrix (3.14, 3.15).
            pub m: [[f64; 2]; 2],
            /// Damping per unit speed.
            pub c1: [[f64; 2]; 2],
            /// Stiffness at zero speed.
            pub k0: [[f64; 2]; 2],
            /// Stiffness per unit speed squared.
            pub k2: [[f64; 2]; 2],
        }

        /// Velocity coefficients (4.1)-(4.5): `A = a0`, `B = b1 V`,
        /// `C = c0 + c2 V^2`, `D = d1 V + d3 V^3`, `E = e0 + e2 V^2`.
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct VelocityCoefficients {
            #(#[doc = "Velocity coefficient."] pub #velocity_fields: f64,)*
        }

        /// Routh–Hurwitz coefficients: `BC - AD = v1 V + v3 V^3` (4.6) and
        /// `(BCD - AD^2 - EB^2) / V^2 = r4 V^4 + r2 V^2 + r0` (4.7a).
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct RouthCoefficients {
            #(#[doc = "Routh–Hurwitz coefficient."] pub #routh_fields: f64,)*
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

        #coefficients_fn

        /// The mass matrix (3.14, 3.15), independent of speed.
        #[allow(non_snake_case)]
        pub fn mass_matrix(p: &Parameters) -> [[f64; 2]; 2] {
            #(#m_stmts)*
            #m_tok
        }

        /// The damping matrix at speed `v` (3.14, 3.15).
        #[allow(non_snake_case)]
        pub fn damping_matrix(p: &Parameters, v: f64) -> [[f64; 2]; 2] {
            #(#c_stmts)*
            #c_tok
        }

        /// The stiffness matrix at speed `v` (3.14, 3.15).
        #[allow(non_snake_case)]
        pub fn stiffness_matrix(p: &Parameters, v: f64) -> [[f64; 2]; 2] {
            #(#k_stmts)*
            #k_tok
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
            let v2 = v * v;
            [k.a0, k.b1 * v, k.c0 + k.c2 * v2, (k.d1 + k.d3 * v2) * v, k.e0 + k.e2 * v2]
        }

        /// The lateral contact forces `[F_r, F_f]` on the rear and front
        /// wheels (3.13a, b) at speed `v`, for the lean and steer state
        /// `[chi_r'', chi_r', chi_r, psi'', psi', psi]`.
        #[allow(non_snake_case)]
        pub fn lateral_contact_forces(p: &Parameters, v: f64, state: &[f64; 6]) -> [f64; 2] {
            #(#f_stmts)*
            [#rear, #front]
        }
    }
}
