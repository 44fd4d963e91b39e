//! The coefficient program: the derivation's results as layers of named
//! definitions, each in terms of the previous layer, so generated code
//! computes shared quantities once.
//!
//! 1. named quantities (Hand's 3.11 and abbreviations, with `m_t h_t` and
//!    `m_t l_t` as single quantities and the wheel momenta per unit speed
//!    `H_r_V = C_r/a_r`, `H_f_V = C_f/a_f`) in the raw parameters;
//! 2. the matrices' speed coefficients `M`, `C1`, `K0`, `K2`
//!    (`C = C1 V`, `K = K0 + K2 V^2`) in named quantities;
//! 3. the velocity coefficients `a0..e2` of `det(M s^2 + C s + K)` in the
//!    matrix entries, from the determinant of symbolic matrices;
//! 4. the Routh-Hurwitz coefficients `v1, v3` (4.6) and `r0, r2, r4` (4.7a)
//!    in the velocity coefficients;
//! 5. the lateral contact forces (3.13) as coefficients of the lean and steer
//!    state, in named quantities.
//!
//! [`Program::verify`] composes the layers back and checks, symbolically,
//! that they equal the raw derivation.

use rustc_hash::FxHashMap;
use std::collections::BTreeMap;
use whipple_derivation::bicycle::characteristic::{determinant, LETTERS};
use whipple_derivation::bicycle::model::ModelDefinition;
use whipple_derivation::bicycle::named::{expand_names, named_forms, Momenta, VOCABULARY};
use whipple_derivation::bicycle::{derive, series, Derivation, DeriveError};
use whipple_derivation::engine::{Context, ExprId, View};

/// One named definition: `symbol = definition`.
#[derive(Clone, Debug)]
pub struct Definition {
    /// Identifier in generated code.
    pub name: String,
    /// The symbol standing for it.
    pub symbol: ExprId,
    /// Its value in terms of earlier definitions and inputs.
    pub value: ExprId,
}

/// Matrix names and their entry order (row-major lean, steer x chi, psi).
pub const MATRICES: [&str; 4] = ["m", "c1", "k0", "k2"];
/// Entry suffixes.
pub const ENTRIES: [&str; 4] = ["chi_chi", "chi_psi", "psi_chi", "psi_psi"];

/// The layered program.
pub struct Program {
    /// The context every expression lives in.
    pub ctx: Context,
    /// The derivation it came from.
    pub derivation: Derivation,
    /// Raw parameters: the inputs (field names of the generated `Parameters`).
    pub inputs: Vec<(String, ExprId)>,
    /// The speed `V`.
    pub speed: ExprId,
    /// Layer 1.
    pub named: Vec<Definition>,
    /// Layer 2: `m`, `c1`, `k0`, `k2`, entries row-major.
    pub matrices: Vec<[Definition; 4]>,
    /// Layer 3: `a0`, `b1`, ... in the matrix entries.
    pub velocity: Vec<Definition>,
    /// Layer 4: `v1`, `v3` (BC - AD) and `r0`, `r2`, `r4` ((4.7a)/V^2).
    pub routh: Vec<Definition>,
    /// Layer 5: rear and front lateral force, as coefficients of the state
    /// atoms `chi_r'', chi_r', chi_r, psi'', psi', psi` (each a polynomial in `V`).
    pub contact: [Vec<ExprId>; 2],
    /// The state atoms of layer 5, in order.
    pub state: Vec<ExprId>,
}

fn err(message: String) -> DeriveError {
    DeriveError::Shape {
        step: "coefficient program",
        message,
    }
}

fn parse(ctx: &mut Context, t: &str) -> Result<ExprId, DeriveError> {
    ctx.parse(t).map_err(|e| err(format!("{t:?}: {e}")))
}

/// Quantities per unit speed and the products that replace `h_t`, `l_t`.
const EXTRA: &[(&str, &str)] = &[
    ("mh_t", "m_r*h_r + m_f*h_f"),
    ("ml_t", "m_r*l_r + m_f*(c_w + l_f)"),
    ("H_r_V", "C_r/a_r"),
    ("H_f_V", "C_f/a_f"),
    ("H_t_V", "H_f_V + H_r_V"),
];

impl Program {
    /// Derives the basic model and builds its program.
    pub fn basic() -> Result<Program, DeriveError> {
        let mut ctx = Context::new();
        let model = ModelDefinition::basic(&mut ctx);
        let mut s = series(&ctx, &model);
        let d = derive(&mut ctx, model)?;
        let named = named_forms(&mut ctx, &mut s, &d)?;
        let speed = d.reduced.speed;

        // Layer 1. h_t and l_t only ever appear multiplied by m_t.
        let mut rename = FxHashMap::default();
        for (from, to) in [
            ("h_t", "mh_t/m_t"),
            ("l_t", "ml_t/m_t"),
            ("H_r", "H_r_V*V"),
            ("H_f", "H_f_V*V"),
            ("H_t", "H_t_V*V"),
        ] {
            let f = parse(&mut ctx, from)?;
            let t = parse(&mut ctx, to)?;
            rename.insert(f, t);
        }
        let mut layer1 = Vec::new();
        // The extra quantities use only raw parameters; they go first so
        // that every definition follows what it uses.
        let defs = EXTRA.iter().copied().chain(
            VOCABULARY
                .iter()
                .filter(|q| !matches!(q.symbol, "h_t" | "l_t" | "H_t"))
                .map(|q| (q.symbol, q.definition)),
        );
        for (name, text) in defs {
            let symbol = parse(&mut ctx, name)?;
            let value = parse(&mut ctx, text)?;
            let value = ctx.subs(value, &rename)?;
            // Keep Hand's factored form; open multiple angles (one sin and
            // one cos of lambda serve every definition).
            let value = if text.contains("2*lambda") {
                ctx.simplify(value)
            } else {
                value
            };
            layer1.push(Definition {
                name: name.to_owned(),
                symbol,
                value,
            });
        }

        // Layer 2: speed coefficients of the named matrices.
        let r = &named.reduced;
        let mut by_power: BTreeMap<(usize, u32), [ExprId; 4]> = BTreeMap::new();
        for (mi, m) in [r.mass, r.damping, r.stiffness].iter().enumerate() {
            let entries = [m[0][0], m[0][1], m[1][0], m[1][1]];
            for (ei, &e) in entries.iter().enumerate() {
                let e = ctx.subs(e, &rename)?;
                for (k, c) in ctx.collect(e, &[speed]) {
                    let slot = by_power.entry((mi, k[0])).or_insert([ctx.zero(); 4]);
                    slot[ei] = ctx.simplify(c);
                }
            }
        }
        let expected = [(0, 0), (1, 1), (2, 0), (2, 2)];
        if by_power.keys().copied().collect::<Vec<_>>() != expected {
            return Err(err(format!(
                "unexpected speed structure {:?}",
                by_power.keys().collect::<Vec<_>>()
            )));
        }
        let mut matrices = Vec::new();
        for (name, key) in MATRICES.iter().zip(expected) {
            let entries = by_power[&key];
            let defs: Vec<Definition> = ENTRIES
                .iter()
                .zip(entries)
                .map(|(e, value)| {
                    let n = format!("{name}_{e}");
                    Definition {
                        symbol: ctx.symbol(&n),
                        name: n,
                        value,
                    }
                })
                .collect();
            matrices.push(<[Definition; 4]>::try_from(defs).expect("four entries"));
        }

        // Layer 3: the determinant of symbolic matrices, by powers of s and V.
        // Zero entries stay zero; an entry equal to its transpose's uses the
        // same symbol, so the determinant collects them.
        for m in matrices.iter_mut() {
            if m[2].value == m[1].value {
                m[2].symbol = m[1].symbol;
            }
        }
        let sym_or_zero = |ctx: &Context, d: &Definition| {
            if ctx.is_zero(d.value) {
                ctx.zero()
            } else {
                d.symbol
            }
        };
        let s_var = ctx.symbol("s");
        let s2 = ctx.powi(s_var, 2);
        let v2 = ctx.powi(speed, 2);
        let mut p = Vec::with_capacity(2);
        for i in 0..2 {
            let mut row = Vec::with_capacity(2);
            for j in 0..2 {
                let k = 2 * i + j;
                let m = sym_or_zero(&ctx, &matrices[0][k]);
                let c1 = sym_or_zero(&ctx, &matrices[1][k]);
                let k0 = sym_or_zero(&ctx, &matrices[2][k]);
                let k2 = sym_or_zero(&ctx, &matrices[3][k]);
                let terms = [
                    ctx.mul2(m, s2),
                    ctx.mul(&[c1, speed, s_var]),
                    k0,
                    ctx.mul2(k2, v2),
                ];
                row.push(ctx.add(&terms));
            }
            p.push(row);
        }
        let det = determinant(&mut ctx, &p);
        let mut velocity = Vec::new();
        let ch = &d.characteristic;
        for (mono, c) in ctx.collect(det, &[s_var, speed]) {
            let letter = LETTERS[4 - mono[0] as usize].to_ascii_lowercase();
            let name = format!("{letter}{}", mono[1]);
            let symbol = ch
                .velocity_symbol(&name)
                .ok_or_else(|| err(format!("{name} is not a velocity coefficient of the derivation")))?;
            velocity.push(Definition {
                name,
                symbol,
                value: c,
            });
        }
        velocity.sort_by(|a, b| a.name.cmp(&b.name));

        // Layer 4.
        let mut routh = Vec::new();
        for (&k, &e) in &ch.routh6 {
            routh.push(Definition {
                name: format!("v{k}"),
                symbol: ctx.symbol(&format!("v{k}")),
                value: e,
            });
        }
        for k in [0, 2, 4] {
            let n = format!("r{k}");
            routh.push(Definition {
                symbol: ctx.symbol(&n),
                name: n,
                value: ch.r(&ctx, k),
            });
        }

        // Layer 5.
        let c = d.model.coords;
        let state: Vec<ExprId> = [
            (c.chi_r, 2),
            (c.chi_r, 1),
            (c.chi_r, 0),
            (c.psi, 2),
            (c.psi, 1),
            (c.psi, 0),
        ]
        .iter()
        .map(|&(q, k)| ctx.coord(q, k))
        .collect();
        let mut contact = [Vec::new(), Vec::new()];
        for (slot, f) in contact
            .iter_mut()
            .zip([r.contact_forces.rear, r.contact_forces.front])
        {
            let f = ctx.subs(f, &rename)?;
            for &a in &state {
                let coef = ctx.diff(f, a);
                slot.push(ctx.simplify(coef));
            }
        }

        // Inputs: every raw parameter the derivation's matrices use.
        let mut inputs: Vec<(String, ExprId)> = Vec::new();
        let raw = [d.reduced.mass, d.reduced.damping, d.reduced.stiffness];
        for m in raw {
            for e in m.iter().flatten() {
                for a in ctx.atoms(*e) {
                    if let View::Sym(sy) = ctx.view(a) {
                        let n = ctx.symbol_name(sy).to_owned();
                        if a != speed && !inputs.iter().any(|x| x.1 == a) {
                            inputs.push((n, a));
                        }
                    }
                }
            }
        }
        inputs.sort_by_key(|a| input_rank(&a.0));
        let program = Program {
            ctx,
            derivation: d,
            inputs,
            speed,
            named: layer1,
            matrices,
            velocity,
            routh,
            contact,
            state,
        };
        program.verify_inputs()?;
        Ok(program)
    }

    fn verify_inputs(&self) -> Result<(), DeriveError> {
        let names: Vec<&str> = self.inputs.iter().map(|x| x.0.as_str()).collect();
        if names != INPUT_ORDER {
            return Err(err(format!("unexpected raw parameters {names:?}")));
        }
        Ok(())
    }

    /// Factors common terms out of every definition and contact coefficient
    /// (values unchanged; [`Program::verify`] checks it).
    pub fn optimise(&mut self) {
        let ctx = &mut self.ctx;
        let layers = self
            .named
            .iter_mut()
            .chain(self.matrices.iter_mut().flatten())
            .chain(&mut self.velocity)
            .chain(&mut self.routh);
        for d in layers {
            d.value = crate::factor::factor(ctx, d.value);
        }
        for side in self.contact.iter_mut() {
            for c in side.iter_mut() {
                *c = crate::factor::factor(ctx, *c);
            }
        }
    }

    /// Every layer, in order.
    pub fn definitions(&self) -> impl Iterator<Item = &Definition> {
        self.named
            .iter()
            .chain(self.matrices.iter().flatten())
            .chain(&self.velocity)
            .chain(&self.routh)
    }

    /// Composes every layer down to raw parameters.
    pub fn to_raw(&mut self, e: ExprId) -> Result<ExprId, DeriveError> {
        let defs: Vec<(ExprId, ExprId)> = self.definitions().map(|d| (d.symbol, d.value)).collect();
        let mut out = e;
        for &(s, v) in defs.iter().rev() {
            out = self.ctx.subs1(out, s, v)?;
        }
        Ok(out)
    }

    /// Checks every layer against the raw derivation: the matrices, the
    /// velocity coefficients and the contact forces compose back to the
    /// derived expressions; the Routh layer is the derivation's own.
    pub fn verify(&mut self) -> Result<(), DeriveError> {
        let raw = [
            self.derivation.reduced.mass,
            self.derivation.reduced.damping,
            self.derivation.reduced.stiffness,
        ];
        for (mi, m) in raw.iter().enumerate() {
            for (ei, &want) in [m[0][0], m[0][1], m[1][0], m[1][1]].iter().enumerate() {
                let mut terms = Vec::new();
                for (li, (src, power)) in [(0, 0u32), (1, 1), (2, 0), (2, 2)].iter().enumerate() {
                    if *src == mi {
                        let sym = self.matrices[li][ei].symbol;
                        let vk = self.ctx.powi(self.speed, *power);
                        terms.push(self.ctx.mul2(sym, vk));
                    }
                }
                let got = self.ctx.add(&terms);
                let got = self.to_raw(got)?;
                if !self.ctx.equal_simplified(got, want) {
                    return Err(err(format!("matrix {mi} entry {ei} does not compose back")));
                }
            }
        }
        let ch = self.derivation.characteristic.clone();
        for d in self.velocity.clone() {
            let got = self.to_raw(d.symbol)?;
            let want = ch.velocity_coefficient(&d.name).expect("checked when built");
            if !self.ctx.equal_simplified(got, want) {
                return Err(err(format!(
                    "velocity coefficient {} does not compose back",
                    d.name
                )));
            }
        }
        let forces = [
            self.derivation.reduced.contact_forces.rear,
            self.derivation.reduced.contact_forces.front,
        ];
        for (side, &want) in forces.iter().enumerate() {
            let mut terms = Vec::new();
            for (i, &a) in self.state.clone().iter().enumerate() {
                let c = self.contact[side][i];
                terms.push(self.ctx.mul2(c, a));
            }
            let got = self.ctx.add(&terms);
            let got = self.to_raw(got)?;
            let got = expand_names(&mut self.ctx, got, Momenta::Constrained)?;
            if !self.ctx.equal_simplified(got, want) {
                return Err(err(format!("contact force {side} does not compose back")));
            }
        }
        Ok(())
    }
}

/// The raw parameters in the order of the generated `Parameters` struct.
pub const INPUT_ORDER: [&str; 20] = [
    "m_r", "l_r", "h_r", "R_yy", "R_yz", "R_zz", "C_r", "a_r", "m_f", "l_f", "h_f", "F_yy", "F_yz", "F_zz",
    "C_f", "a_f", "c_w", "c_f", "lambda", "g",
];

fn input_rank(name: &str) -> usize {
    INPUT_ORDER.iter().position(|n| *n == name).unwrap_or(usize::MAX)
}
