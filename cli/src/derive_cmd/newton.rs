//! `whipple derive --route newton-euler`: Weir's four equations, Döhring's
//! pair, and the proof steps that the two routes agree.

use super::described;
use crate::{CliError, DeriveFormat};
use serde_json::{json, Map, Value};
use std::time::Duration;
use whipple_derivation::bicycle::Derivation;
use whipple_derivation::engine::{Context, ExprId};
use whipple_derivation::newton::equivalence::Equivalence;
use whipple_derivation::newton::NewtonEuler;

/// What one run computed, with its timings.
pub struct Run<'a> {
    /// The model's name.
    pub name: &'a str,
    /// The Lagrangian route (kinematics shared).
    pub lagrange: &'a Derivation,
    /// The Newton–Euler route.
    pub newton: &'a NewtonEuler,
    /// The proofs.
    pub proof: &'a Equivalence,
    /// Lagrangian route, Newton–Euler route, proofs.
    pub timings: [Duration; 3],
}

/// The atoms the equations are collected by: coordinates of the Weir form
/// (accelerations first), the unknown contact forces, the applied torques.
fn atoms(ctx: &mut Context, d: &Derivation) -> Vec<ExprId> {
    let c = d.model.coords;
    let mut out = Vec::new();
    for k in [2, 1, 0] {
        for q in [c.x_r, c.theta_r, c.chi_r, c.psi] {
            out.push(ctx.coord(q, k));
        }
    }
    let f = d.model.contact_forces;
    out.extend([
        f[0].lateral,
        f[1].lateral,
        d.model.lean_torque,
        d.model.steer_torque,
    ]);
    out
}

/// `e` as (atom, coefficient) pairs in the order of `atoms`.
fn collected(ctx: &mut Context, e: ExprId, atoms: &[ExprId]) -> Result<Vec<(ExprId, ExprId)>, CliError> {
    let groups = ctx.collect(e, atoms);
    let mut out = Vec::new();
    for (i, &a) in atoms.iter().enumerate() {
        let mut key = vec![0; atoms.len()];
        key[i] = 1;
        if let Some(&c) = groups.get(&key) {
            out.push((a, ctx.simplify(c)));
        }
    }
    if groups.len() != out.len() {
        return Err(CliError::Input(format!(
            "the Newton-Euler form {} is not linear in its coordinates and forces",
            ctx.to_text(e)
        )));
    }
    Ok(out)
}

/// The equations to print: title and expression (each `= 0`).
fn forms(n: &NewtonEuler) -> Vec<(&'static str, &'static str, ExprId)> {
    let w = n.weir;
    let p = n.dohring;
    vec![
        ("weir", "lateral_force", w.lateral_force),
        ("weir", "yaw_moment", w.yaw_moment),
        ("weir", "roll_moment", w.roll_moment),
        ("weir", "steer_moment", w.steer_moment),
        ("dohring", "roll_balance", p.roll_balance),
        ("dohring", "steering_axis", p.steering_axis),
        ("dohring", "parallel_axis", p.parallel_axis),
        ("dohring", "steering_axis_free", p.steering_axis_free),
    ]
}

fn describe(name: &str) -> &'static str {
    match name {
        "lateral_force" => "lateral force balance of the whole bicycle [A-85]",
        "yaw_moment" => "yaw moment balance about the vertical through the rear contact [A-92]",
        "roll_moment" => "roll moment balance about the rear heading line [A-99]",
        "steer_moment" => "steer moment balance of the front part about the steering axis [A-108]",
        "roll_balance" => "(30) roll balance of the whole bicycle about the ground line",
        "steering_axis" => "front part about the steering axis, F_f unknown",
        "parallel_axis" => {
            "whole bicycle about the axis through the rear contact parallel to the steering axis"
        }
        _ => "(31) = l * (steering-axis balance with F_f eliminated through the parallel axis)",
    }
}

/// Prints the run in `format`.
pub fn output(ctx: &mut Context, run: &Run, format: DeriveFormat) -> Result<String, CliError> {
    let atoms = atoms(ctx, run.lagrange);
    let mut equations = Vec::new();
    for (group, name, e) in forms(run.newton) {
        equations.push((group, name, collected(ctx, e, &atoms)?));
    }
    Ok(match format {
        DeriveFormat::Text => text(ctx, run, &equations),
        DeriveFormat::Latex => latex(ctx, run, &equations),
        DeriveFormat::Json => json_output(ctx, run, &equations),
    })
}

type Collected<'a> = [(&'a str, &'a str, Vec<(ExprId, ExprId)>)];

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

fn text(ctx: &Context, run: &Run, equations: &Collected) -> String {
    let [l, n, p] = run.timings;
    let mut o = format!(
        "whipple derive --route newton-euler: the {}; Lagrangian route {:.1} ms, \
         Newton-Euler route {:.1} ms, proofs {:.1} ms ({} expression nodes)\n",
        described(run.name),
        ms(l),
        ms(n),
        ms(p),
        ctx.len()
    );
    let loads = run.newton.balances.loads;
    o.push_str(&format!(
        "\nStatic normal forces: G_r = {}, G_f = {}\n",
        ctx.to_text(loads.rear),
        ctx.to_text(loads.front)
    ));
    o.push_str("\nRolling without slip, from the contact-point velocities (to first order):\n");
    for (atom, value) in &run.newton.rolling.rates {
        o.push_str(&format!("  {} = {}\n", ctx.to_text(*atom), ctx.to_text(*value)));
    }
    let mut last = "";
    for (group, name, terms) in equations {
        if *group != last {
            o.push_str(if *group == "weir" {
                "\nWeir's four equations (steady speed V, unconstrained coordinates; each = 0):\n"
            } else {
                "\nDöhring's pair (zero sideslip, in lean and steer; each = 0):\n"
            });
            last = group;
        }
        o.push_str(&format!("  {name}: {}\n", describe(name)));
        for (atom, c) in terms {
            o.push_str(&format!("    {:<10} {}\n", ctx.to_text(*atom), ctx.to_text(*c)));
        }
    }
    o.push_str("\nEquivalence with the Lagrangian route:\n");
    for s in &run.proof.steps {
        let mark = if s.holds { "holds" } else { "FAILS" };
        o.push_str(&format!("  {mark}  {}\n", s.claim));
        if !s.holds {
            o.push_str(&format!("         residual {}\n", ctx.to_text(s.residual)));
        }
    }
    let held = run.proof.steps.iter().filter(|s| s.holds).count();
    o.push_str(&format!("  {held} of {} steps hold.\n", run.proof.steps.len()));
    o
}

fn latex(ctx: &mut Context, run: &Run, equations: &Collected) -> String {
    let mut o = format!(
        "% whipple derive --route newton-euler --format latex: the {}\n",
        described(run.name)
    );
    for (_, name, terms) in equations {
        o.push_str(&format!("% {name}: {}\n\\begin{{align*}}\n", describe(name)));
        let mut first = true;
        for (atom, c) in terms {
            let t = ctx.mul2(*c, *atom);
            let tex = ctx.to_latex(t);
            let line = match (first, tex.strip_prefix('-')) {
                (true, _) => format!("0 &= {tex}"),
                (false, Some(rest)) => format!("&\\quad - {rest}"),
                (false, None) => format!("&\\quad + {tex}"),
            };
            o.push_str(&format!("{line} \\\\\n"));
            first = false;
        }
        o.push_str("\\end{align*}\n");
    }
    o.push_str("% equivalence with the Lagrangian route\n\\begin{itemize}\n");
    for s in &run.proof.steps {
        let mark = if s.holds { "holds" } else { "fails" };
        o.push_str(&format!("\\item {} ({mark})\n", s.claim));
    }
    o.push_str("\\end{itemize}\n");
    o
}

fn json_output(ctx: &Context, run: &Run, equations: &Collected) -> String {
    let mut root = Map::new();
    root.insert("route".into(), json!("newton-euler"));
    root.insert("model".into(), json!(run.name));
    let loads = run.newton.balances.loads;
    root.insert(
        "static_loads".into(),
        json!({"G_r": ctx.to_text(loads.rear), "G_f": ctx.to_text(loads.front)}),
    );
    let rolling: Map<String, Value> = run
        .newton
        .rolling
        .rates
        .iter()
        .map(|(a, v)| (ctx.to_text(*a), json!(ctx.to_text(*v))))
        .collect();
    root.insert("rolling".into(), Value::Object(rolling));
    for group in ["weir", "dohring"] {
        let mut forms = Map::new();
        for (g, name, terms) in equations {
            if *g != group {
                continue;
            }
            let coefficients: Map<String, Value> = terms
                .iter()
                .map(|(a, c)| (ctx.to_text(*a), json!(ctx.to_text(*c))))
                .collect();
            forms.insert(name.to_string(), Value::Object(coefficients));
        }
        root.insert(group.into(), Value::Object(forms));
    }
    let proofs: Vec<Value> = run
        .proof
        .steps
        .iter()
        .map(|s| json!({"claim": s.claim, "holds": s.holds, "residual": ctx.to_text(s.residual)}))
        .collect();
    root.insert("proofs".into(), Value::Array(proofs));
    root.insert("all_hold".into(), json!(run.proof.all_hold()));
    let [l, n, p] = run.timings;
    root.insert(
        "milliseconds".into(),
        json!({"lagrange": ms(l), "newton_euler": ms(n), "proofs": ms(p)}),
    );
    let mut text = serde_json::to_string_pretty(&Value::Object(root)).expect("JSON of strings serialises");
    text.push('\n');
    text
}
