//! BicycleParameters' split fork: some of its bicycles were measured with
//! the handlebar (`G`) and the fork (`S`) as two bodies, and their
//! benchmark files carry both beside (or instead of) the assembled front
//! frame `H` that the benchmark form has. The basic model has one front
//! frame: `H` as given when the file has it, else `G` and `S` combined
//! exactly (masses add, the mass centre is the mass-weighted mean, each
//! inertia tensor is shifted to it by the parallel-axis theorem).

use std::collections::BTreeMap;

/// The fields of one body in the benchmark's plane: mass, mass centre
/// (x, z), and the inertia tensor's in-plane components.
const FIELDS: [&str; 7] = ["m", "x", "z", "Ixx", "Ixz", "Iyy", "Izz"];

/// The name of field `f` of body `b` (`m` + `G` is `mG`, `Ixx` + `G` is `IGxx`).
fn name(f: &str, b: char) -> String {
    match f.strip_prefix('I') {
        Some(axes) => format!("I{b}{axes}"),
        None => format!("{f}{b}"),
    }
}

/// Body `b`'s fields, if every one is in `values`.
fn body(values: &BTreeMap<String, f64>, b: char) -> Option<[f64; 7]> {
    let mut out = [0.0; 7];
    for (o, f) in out.iter_mut().zip(FIELDS) {
        *o = *values.get(&name(f, b))?;
    }
    Some(out)
}

/// `G` and `S` as one body: [m, x, z, Ixx, Ixz, Iyy, Izz] about its mass
/// centre. Tensor components (Ixz = -∫ x z dm), so the shift of Ixz by a
/// mass m at offset (dx, dz) is -m dx dz.
pub fn combine(g: [f64; 7], s: [f64; 7]) -> [f64; 7] {
    let m = g[0] + s[0];
    let x = (g[0] * g[1] + s[0] * s[1]) / m;
    let z = (g[0] * g[2] + s[0] * s[2]) / m;
    let mut out = [m, x, z, 0.0, 0.0, 0.0, 0.0];
    for p in [g, s] {
        let (dx, dz) = (p[1] - x, p[2] - z);
        out[3] += p[3] + p[0] * dz * dz;
        out[4] += p[4] - p[0] * dx * dz;
        out[5] += p[5] + p[0] * (dx * dx + dz * dz);
        out[6] += p[6] + p[0] * dx * dx;
    }
    out
}

/// Replaces a complete split fork in `values` by the front frame `H`: the
/// file's own `H` when it has every field of it, else `G` and `S`
/// combined. `None` (and nothing changed) without a complete `G` and `S`,
/// or with only part of `H` (the missing fields are then reported as
/// such). The names dropped are returned with the note saying what was done.
pub fn assemble(values: &mut BTreeMap<String, f64>) -> Option<(Vec<String>, String)> {
    let (g, s) = (body(values, 'G')?, body(values, 'S')?);
    let has_h = FIELDS.map(|f| values.contains_key(&name(f, 'H')));
    let note = if has_h.iter().all(|&h| h) {
        "the file's split fork (handlebar G and fork S) beside its front frame H: H used as given, G and S dropped"
    } else if has_h.iter().all(|&h| !h) {
        for (f, v) in FIELDS.iter().zip(combine(g, s)) {
            values.insert(name(f, 'H'), v);
        }
        "the front frame H combined from the file's split fork (handlebar G and fork S): masses added, \
         mass centre weighted, inertias shifted by the parallel-axis theorem"
    } else {
        return None;
    };
    let dropped: Vec<String> = ['G', 'S']
        .iter()
        .flat_map(|&b| FIELDS.map(|f| name(f, b)))
        .collect();
    for k in &dropped {
        values.remove(k);
    }
    Some((dropped, note.to_owned()))
}
