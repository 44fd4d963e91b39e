//! Step 7: the rolling constraints (A.3a-d) linearized (compare (A.8), (3.2)).
//!
//! The residuals of the model definition are written in each wheel's contact
//! coordinates; the front ones are auxiliary, replaced here by their series
//! in the generalized coordinates (step 3). Truncated at first order, the
//! four residuals are linear in the rates; they are solved for the dependent
//! rates `X_r', theta_r', phi_r', phi_f'` in terms of `Y_r', chi_r', psi'`,
//! and differentiated once for the accelerations.

use super::kinematics::AuxiliaryRelations;
use super::linear::solve;
use super::model::ModelDefinition;
use super::DeriveError;
use crate::engine::{Context, CoordId, ExprId, Series};
use rustc_hash::FxHashMap;

/// Step 7.
#[derive(Clone, Debug)]
pub struct LinearConstraints {
    /// The nonlinear residuals with the auxiliary coordinates substituted.
    pub nonlinear: Vec<ExprId>,
    /// The residuals to first order.
    pub linearized: Vec<ExprId>,
    /// The dependent coordinates, whose rates are eliminated.
    pub dependent: Vec<CoordId>,
    /// `q' = ...` for each dependent coordinate (compare (A.8a-d), (3.2c)).
    pub rates: Vec<(ExprId, ExprId)>,
    /// `q'' = ...` for each dependent coordinate (compare (A.8e-h), (3.2a,b,d,e)).
    pub accelerations: Vec<(ExprId, ExprId)>,
}

impl LinearConstraints {
    /// The substitution of every dependent rate and acceleration.
    pub fn substitution(&self) -> FxHashMap<ExprId, ExprId> {
        self.rates.iter().chain(&self.accelerations).copied().collect()
    }
}

/// Step 7.
pub fn linearize(
    ctx: &mut Context,
    s: &mut Series,
    model: &ModelDefinition,
    aux: &AuxiliaryRelations,
) -> Result<LinearConstraints, DeriveError> {
    let c = model.coords;
    let mut subs = FxHashMap::default();
    for (q, e) in [(c.x_f, aux.x_f), (c.y_f, aux.y_f), (c.theta_f, aux.theta_f)] {
        let q0 = ctx.coord(q, 0);
        let q1 = ctx.coord(q, 1);
        let d = ctx.dt(e);
        let d = s.truncate(ctx, d, 2)?;
        subs.insert(q0, e);
        subs.insert(q1, d);
    }
    let mut nonlinear = Vec::new();
    let mut linearized = Vec::new();
    for rc in &model.rolling {
        for &r in &rc.residuals {
            let e = ctx.subs(r, &subs)?;
            nonlinear.push(e);
            let l = s.expand(ctx, e, 1)?;
            linearized.push(ctx.simplify(l));
        }
    }
    let dependent = vec![c.x_r, c.theta_r, c.phi_r, c.phi_f];
    let rate_atoms: Vec<ExprId> = dependent.iter().map(|&q| ctx.coord(q, 1)).collect();
    // Residuals are linear in the rates: split off the dependent-rate part.
    let mut a = Vec::new();
    let mut b = Vec::new();
    for &r in &linearized {
        let mut row = Vec::new();
        let mut rest = r;
        for &u in &rate_atoms {
            let coef = ctx.diff(r, u);
            let coef = ctx.simplify(coef);
            let part = ctx.mul2(coef, u);
            rest = ctx.sub(rest, part);
            row.push(coef);
        }
        let rest = ctx.simplify(rest);
        a.push(row);
        b.push(ctx.neg(rest));
    }
    let solution = solve(ctx, s, a, b, 1, "rolling constraints")?;
    let rates: Vec<(ExprId, ExprId)> = rate_atoms.iter().copied().zip(solution).collect();
    let rate_map: FxHashMap<ExprId, ExprId> = rates.iter().copied().collect();
    let mut accelerations = Vec::new();
    for (i, &q) in dependent.iter().enumerate() {
        let d = ctx.dt(rates[i].1);
        let d = ctx.subs(d, &rate_map)?;
        let d = s.truncate(ctx, d, 1)?;
        accelerations.push((ctx.coord(q, 2), ctx.simplify(d)));
    }
    Ok(LinearConstraints {
        nonlinear,
        linearized,
        dependent,
        rates,
        accelerations,
    })
}
