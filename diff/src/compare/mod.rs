//! The comparison itself: every published equation, combination and
//! formula against the derived model, specialised the same way.
//!
//! An equation's coefficients are told apart by the variable they multiply
//! (and, with `separate_by`, by powers of the given symbols). The derived
//! side is rewritten in the published variables (the inverse of the
//! `[coordinates]` and `[inputs]` maps), combined as `equals` says and
//! collected the same way; each published coefficient is then compared
//! with the derived coefficient of its variable, exactly (as rational
//! functions), and broken into terms when they differ.

mod quantity;
mod repair;
mod variables;

use crate::breakdown::{breakdown, Counterparts, Pair, Vocabulary};
use crate::derived::{self, Derived, EQUATIONS};
use crate::dimension::{dimension, Dim};
use crate::error::DiffError;
use crate::location::Text;
use crate::notation::{checked, Kind, Notation, Variant};
use crate::report::{How, Item, Report, Section, Term, Unclaimed, Verdict};
use crate::schema::{Comparison, PublishedModel, Reported, Side};
use rustc_hash::{FxHashMap, FxHashSet};
use whipple_derivation::engine::{Context, ExprId, Monomial, View};

/// Compares a published model with the derivation.
pub fn diff(m: &PublishedModel) -> Result<Report, DiffError> {
    let names = m
        .equations
        .iter()
        .flat_map(|e| &e.compare.equals)
        .chain(m.combinations.iter().flat_map(|c| &c.compare.equals))
        .map(|(n, _)| n.name.as_str());
    let quantities = m.quantities.iter().map(|q| q.target.name.as_str());
    let newton =
        names.clone().any(derived::is_newtonian) || quantities.clone().any(|q| q == "G_r" || q == "G_f");
    let mut d = Derived::new(m.model.additions, newton)?;
    let n = Notation::build(m, &mut d)?;
    let mut c = Comparer::new(m, d, n)?;
    c.check_references()?;
    let mut sections = Vec::new();
    for eq in &m.equations {
        if !eq.compare.equals.is_empty() {
            sections.push(c.equation(eq)?);
        }
    }
    for comb in &m.combinations {
        sections.push(c.combination(comb)?);
    }
    if !m.quantities.is_empty() {
        let mut items = Vec::new();
        for q in &m.quantities {
            items.push(c.quantity(q)?);
        }
        sections.push(Section {
            title: "Formulas compared with derived quantities".into(),
            explanation: None,
            items,
            unclaimed: Vec::new(),
        });
    }
    let computed = sections
        .iter()
        .flat_map(|s| &s.items)
        .any(|i| i.verdict.how() == How::Computed);
    if !computed {
        return Err(m.file.error(
            m.file.text.len(),
            "nothing to compare: every item of the file is reported, none can be compared with the derivation",
        ));
    }
    let mut model = vec![format!("model: {}", m.model.additions.name())];
    model.extend(c.n.assumptions.iter().cloned());
    Ok(Report {
        file: m.file.name.clone(),
        source: m.source.clone(),
        side: m.notation.compare_in,
        model,
        sections,
    })
}

/// A published linear form (`lhs - rhs`, or a combination of such) and
/// what it is compared with.
struct Linear<'a> {
    label: String,
    /// The text the slots are listed in the order of (the left side).
    text: Option<&'a str>,
    /// The same, with its place in the file.
    source: Option<&'a Text>,
    form: ExprId,
    compare: &'a Comparison,
    at: usize,
}

/// The derived side of one comparison, combined.
struct Combined {
    raw: ExprId,
    named: ExprId,
    title: String,
    /// The derived equations unspecialised, raw, in our context.
    unspecialised: ExprId,
    /// For a partial equation: its terms in Hand's variables that none of
    /// the published ones maps to.
    dropped: Vec<Unclaimed>,
}

struct Comparer<'a> {
    m: &'a PublishedModel,
    d: Derived,
    n: Notation,
    vocabulary: Vocabulary,
    counterparts: Counterparts,
    steady: FxHashMap<ExprId, ExprId>,
}

fn internal(e: impl std::fmt::Display) -> DiffError {
    DiffError::Internal(e.to_string())
}

impl<'a> Comparer<'a> {
    fn new(m: &'a PublishedModel, mut d: Derived, mut n: Notation) -> Result<Comparer<'a>, DiffError> {
        let (vocabulary, counterparts) = match n.side {
            Side::Ours => {
                let products: Vec<ExprId> = ["m_t*l_t", "m_t*h_t", "m_f*d"]
                    .iter()
                    .map(|t| d.ctx.parse(t).expect("products parse"))
                    .collect();
                let v = Vocabulary::new(
                    &mut d.ctx,
                    d.vocabulary.clone(),
                    &products,
                    n.substitution.clone(),
                );
                let mut pairs = Vec::new();
                for (name, s) in &n.symbols {
                    if matches!(s.kind, Kind::Parameter | Kind::Input) {
                        if let Some(v) = s.ours {
                            pairs.push((v, n.tc.symbol(name)));
                        }
                    }
                }
                (v, counterparts(&d.ctx, pairs, &n, true))
            }
            Side::Theirs => {
                let defs: Vec<(ExprId, ExprId)> = n
                    .symbols
                    .iter()
                    .filter(|(_, s)| s.kind == Kind::Definition)
                    .filter_map(|(name, s)| s.theirs.map(|v| (name.clone(), v)))
                    .map(|(name, v)| (n.tc.symbol(&name), v))
                    .collect();
                let v = Vocabulary::new(&mut n.tc, defs, &[], FxHashMap::default());
                let mut pairs = Vec::new();
                for (&ours, &theirs) in &n.ours {
                    let name = d.ctx.to_text(ours);
                    pairs.push((theirs, d.ctx.symbol(&name)));
                }
                (v, counterparts(&n.tc, pairs, &n, false))
            }
        };
        let steady = quantity::steady_map(&mut d)?;
        Ok(Comparer {
            m,
            d,
            n,
            vocabulary,
            counterparts,
            steady,
        })
    }

    fn err(&self, at: usize, message: impl Into<String>) -> DiffError {
        self.m.file.error(at, message)
    }

    fn check_references(&self) -> Result<(), DiffError> {
        let prescribed = self
            .m
            .model
            .assumptions
            .iter()
            .any(|a| a.name == "steer-prescribed");
        let mut ids = FxHashSet::default();
        for eq in &self.m.equations {
            if !ids.insert(eq.id.name.as_str()) {
                return Err(self.err(eq.id.at, format!("equation id {:?} is used twice", eq.id.name)));
            }
        }
        let known: Vec<&str> = EQUATIONS.iter().map(|e| e.0).collect();
        let all = self.m.equations.iter().flat_map(|e| &e.compare.equals);
        for (name, _) in all.chain(self.m.combinations.iter().flat_map(|c| &c.compare.equals)) {
            if !known.contains(&name.name.as_str()) {
                return Err(self.err(
                    name.at,
                    format!("no derived equation {:?}; known: {}", name.name, known.join(", ")),
                ));
            }
            if prescribed && name.name.starts_with("steer") {
                return Err(self.err(
                    name.at,
                    "with the steer prescribed (steer-prescribed) there is no steer equation to compare",
                ));
            }
        }
        for c in &self.m.combinations {
            for (id, _) in &c.of {
                if !ids.contains(id.name.as_str()) {
                    return Err(self.err(id.at, format!("no equation with id {:?}", id.name)));
                }
            }
        }
        Ok(())
    }

    // ----- contexts ----------------------------------------------------

    fn compared(&mut self) -> &mut Context {
        match self.n.side {
            Side::Ours => &mut self.d.ctx,
            Side::Theirs => &mut self.n.tc,
        }
    }

    fn specialise(&mut self, e: ExprId) -> Result<ExprId, DiffError> {
        let e = self.d.ctx.subs(e, &self.n.substitution).map_err(internal)?;
        Ok(self.d.ctx.simplify(e))
    }

    /// A published expression (their context) in the compared notation:
    /// raw (exact) and named (for presentation).
    fn published(&mut self, e: ExprId, variant: Variant) -> Result<(ExprId, ExprId), DiffError> {
        match self.n.side {
            Side::Ours => {
                let named = self.n.to_ours(&mut self.d, e, variant)?;
                let named = self.specialise(named)?;
                let raw = self.d.expand_named(named)?;
                let raw = self.specialise(raw)?;
                Ok((raw, named))
            }
            Side::Theirs => {
                let raw = self.n.expand_theirs(e, variant, true)?;
                let raw = self.n.tc.simplify(raw);
                let named = self.n.expand_theirs(e, variant, false)?;
                Ok((raw, named))
            }
        }
    }

    // ----- variables -----------------------------------------------------

    fn equation(&mut self, eq: &'a crate::schema::Equation) -> Result<Section, DiffError> {
        let lhs = self.n.parse_theirs(self.m, &mut self.d, &eq.lhs)?;
        let rhs = match &eq.rhs {
            Some(t) => self.n.parse_theirs(self.m, &mut self.d, t)?,
            None => self.n.tc.zero(),
        };
        self.check_sides(&eq.lhs, lhs, eq.rhs.as_ref(), rhs)?;
        let form = self.n.tc.sub(lhs, rhs);
        self.linear(Linear {
            label: eq.label.clone(),
            text: Some(&eq.lhs.value),
            source: Some(&eq.lhs),
            form,
            compare: &eq.compare,
            at: eq.lhs.span.start,
        })
    }

    /// Both sides of an equation have one dimension.
    fn check_sides(
        &mut self,
        lt: &Text,
        lhs: ExprId,
        rt: Option<&Text>,
        rhs: ExprId,
    ) -> Result<(), DiffError> {
        let unavailable = self.n.tc.atoms(lhs).into_iter().any(|a| {
            self.n
                .symbol_of(a)
                .is_some_and(|(_, s)| s.kind == Kind::Coefficient && s.dim.is_none())
        });
        if unavailable {
            return Ok(());
        }
        let n = &self.n;
        let dims = |a: ExprId| n.their_atom_dimension(a);
        // A term at fault through its coefficient is reported at the coefficient.
        if let Err(crate::dimension::DimError::Inconsistent { b, dims: pair, .. }) =
            dimension(&n.tc, lhs, &dims)
        {
            let coefficients: Vec<&str> =
                n.tc.atoms(b)
                    .into_iter()
                    .filter_map(|a| n.symbol_of(a))
                    .filter(|(_, s)| s.kind == Kind::Coefficient)
                    .map(|(name, _)| name)
                    .collect();
            if let [name] = coefficients.as_slice() {
                let c = self
                    .m
                    .coefficients
                    .iter()
                    .find(|c| c.name.name == *name)
                    .expect("declared");
                let at = c
                    .formula
                    .corrected
                    .as_ref()
                    .or(c.formula.value.as_ref())
                    .map_or(c.name.at, |t| t.span.start);
                return Err(self.err(
                    at,
                    format!(
                        "dimensionally inconsistent: coefficient {name} makes its term {} {} where the equation's other terms have {}",
                        n.tc.to_text(b),
                        pair[1],
                        pair[0]
                    ),
                ));
            }
        }
        let dl = checked(self.m, lt, &n.tc, lhs, &dims)?;
        if let Some(rt) = rt {
            let dr = checked(self.m, rt, &n.tc, rhs, &dims)?;
            if !n.tc.is_zero(rhs) && dr != dl {
                return Err(self.err(
                    rt.span.start,
                    format!("dimensionally inconsistent: the left side has {dl} but the right side {dr}"),
                ));
            }
        }
        Ok(())
    }

    /// A weight (in `of` or `equals`) of the equation `of`, parsed; zero is
    /// refused, as it would drop that equation and let a published one
    /// "agree" with nothing.
    fn weight(&mut self, w: &Text, of: &str) -> Result<ExprId, DiffError> {
        let weight = self.n.parse_theirs(self.m, &mut self.d, w)?;
        let expanded = self.n.tc.expand(weight);
        if self.n.tc.is_zero(expanded) {
            return Err(self.err(w.span.start, format!("the weight of {of} is zero")));
        }
        Ok(weight)
    }

    fn combination(&mut self, c: &'a crate::schema::Combination) -> Result<Section, DiffError> {
        let mut parts = Vec::new();
        for (id, w) in &c.of {
            let eq = self
                .m
                .equations
                .iter()
                .find(|e| e.id.name == id.name)
                .expect("checked");
            let lhs = self.n.parse_theirs(self.m, &mut self.d, &eq.lhs)?;
            let rhs = match &eq.rhs {
                Some(t) => self.n.parse_theirs(self.m, &mut self.d, t)?,
                None => self.n.tc.zero(),
            };
            let weight = self.weight(w, &id.name)?;
            let f = self.n.tc.sub(lhs, rhs);
            parts.push(self.n.tc.mul2(weight, f));
        }
        let form = self.n.tc.add(&parts);
        self.linear(Linear {
            label: c.label.clone(),
            text: None,
            source: None,
            form,
            compare: &c.compare,
            at: c.at,
        })
    }

    fn linear(&mut self, l: Linear) -> Result<Section, DiffError> {
        let vars = self.variables(l.form);
        let inv = self.inversion(&vars, l.at)?;
        let combined = self.combination_of_derived(&l, &inv)?;
        let (atoms, their_atoms) = self.atoms(&vars);
        let (seps, their_seps) = self.separators(&l.compare.separate_by)?;
        let mut all = atoms.clone();
        all.extend(&seps);
        let ctx = self.compared();
        let derived_raw = ctx.collect(combined.raw, &all);
        let derived_named = ctx.collect(combined.named, &all);
        let mut their_all = their_atoms;
        their_all.extend(&their_seps);
        let published = self.n.tc.collect(l.form, &their_all);
        let mut items = Vec::new();
        let mut claimed = FxHashSet::default();
        // In the order the coefficients are written, else the variables are
        // declared, accelerations first.
        let mut published: Vec<(Monomial, ExprId)> = published.into_iter().collect();
        let written = |c: &Self, key: &Monomial, slot: ExprId| -> usize {
            let (name, _) = c.slot_name(&l.label, key, &their_all, Some(slot));
            let word = name.split(" in ").next().unwrap_or(&name);
            l.text.and_then(|t| word_at(t, word)).unwrap_or(usize::MAX)
        };
        let mut keyed: Vec<(usize, Monomial, ExprId)> = published
            .drain(..)
            .map(|(k, s)| (written(self, &k, s), k, s))
            .collect();
        keyed.sort_by_key(|(at, key, _)| {
            (
                *at,
                key.iter().position(|&k| k > 0),
                std::cmp::Reverse(key.clone()),
            )
        });
        let published: Vec<(Monomial, ExprId)> = keyed.into_iter().map(|(_, k, s)| (k, s)).collect();
        for (key, _) in &published {
            self.check_linear(&l, key, atoms.len(), &their_all)?;
        }
        let zeroed = self.zeroed_by_variable(combined.unspecialised, &vars);
        let not_compared = |key: &Monomial| zeroed.get(&key[..atoms.len()]).cloned().unwrap_or_default();
        for (key, slot) in &published {
            claimed.insert(key.clone());
            let d_raw = derived_raw.get(key).copied();
            let d_named = derived_named.get(key).copied().or(d_raw);
            let mut item = self.slot(&l.label, key, &their_all, *slot, d_raw, d_named)?;
            item.not_compared = not_compared(key);
            items.push(item);
        }
        let mut unclaimed = Vec::new();
        for (key, &d_raw) in &derived_raw {
            if claimed.contains(key) {
                continue;
            }
            let d_named = derived_named.get(key).copied().unwrap_or(d_raw);
            if l.compare.partial {
                let (name, _) = self.slot_name(&l.label, key, &their_all, None);
                let variable = name.split(" in ").next().unwrap_or(&name).to_owned();
                let derived = self.compared().to_text(d_named);
                unclaimed.push(Unclaimed { variable, derived });
            } else {
                let mut item = self.unclaimed(&l.label, key, &their_all, d_raw, d_named)?;
                item.not_compared = not_compared(key);
                items.push(item);
            }
        }
        unclaimed.extend(combined.dropped);
        Ok(Section {
            title: format!("{} = {}", l.label, combined.title),
            explanation: l.compare.explanation.clone(),
            items,
            unclaimed,
        })
    }

    /// The derived equations `l` equals, weighted, in the published
    /// variables and the compared notation; dimensions checked against the
    /// published form.
    fn combination_of_derived(
        &mut self,
        l: &Linear,
        inv: &FxHashMap<ExprId, ExprId>,
    ) -> Result<Combined, DiffError> {
        let mut raw_parts = Vec::new();
        let mut named_parts = Vec::new();
        let mut title_parts = Vec::new();
        let mut unspecialised = Vec::new();
        let mut dropped = Vec::new();
        let mut derived_dim: Option<Dim> = None;
        for (name, w) in &l.compare.equals {
            let form = self.d.equation(&name.name)?.expect("checked");
            let weight = self.weight(w, &name.name)?;
            let wd = {
                let n = &self.n;
                let dims = |a: ExprId| n.their_atom_dimension(a);
                checked(self.m, w, &n.tc, weight, &dims)?
            };
            let ed = self
                .d
                .dimension(form.raw)
                .map_err(|e| internal(e.describe(&self.d.ctx)))?;
            let total = wd.mul(&ed);
            match &derived_dim {
                Some(d0) if *d0 != total => {
                    return Err(self.err(
                        w.span.start,
                        format!("dimensionally inconsistent: this weight makes {total}, the others {d0}"),
                    ))
                }
                _ => derived_dim = Some(total),
            }
            let t = self.derived_in_theirs(form, inv, l.compare.partial, &name.name, l.at)?;
            unspecialised.push(t.unspecialised);
            dropped.extend(t.dropped.into_iter().map(|u| Unclaimed {
                variable: format!("{} (Hand's, in the {} equation)", u.variable, name.name),
                derived: u.derived,
            }));
            let (wr, wn) = self.published(weight, Variant::Printed)?;
            let ctx = self.compared();
            raw_parts.push(ctx.mul2(wr, t.raw));
            named_parts.push(ctx.mul2(wn, t.named));
            let description = EQUATIONS.iter().find(|e| e.0 == name.name).map_or("", |e| e.1);
            title_parts.push(if w.value.trim() == "1" {
                description.to_owned()
            } else {
                format!("({}) * {description}", w.value.trim())
            });
        }
        let published_dim = {
            let n = &self.n;
            let dims = |a: ExprId| n.their_atom_dimension(a);
            dimension(&n.tc, l.form, &dims).ok()
        };
        if let (Some(p), Some(d)) = (&published_dim, &derived_dim) {
            if p != d {
                return Err(self.err(
                    l.at,
                    format!("dimensionally inconsistent: this equation has {p} but what it equals has {d}"),
                ));
            }
        }
        let ctx = self.compared();
        let raw = ctx.add(&raw_parts);
        let raw = ctx.simplify(raw);
        let named = ctx.add(&named_parts);
        Ok(Combined {
            raw,
            named,
            title: title_parts.join(" + "),
            unspecialised: self.d.ctx.add(&unspecialised),
            dropped,
        })
    }

    /// Every term of a published linear form has exactly one variable: a
    /// term of second or higher order in the state (or one with none) is an
    /// error at the printed term that holds it, never dropped.
    fn check_linear(
        &mut self,
        l: &Linear,
        key: &Monomial,
        atoms: usize,
        vars: &[ExprId],
    ) -> Result<(), DiffError> {
        let degree: u32 = key[..atoms].iter().sum();
        if degree == 1 {
            return Ok(());
        }
        let product = variables::monomial_text(&self.n.tc, &key[..atoms], &vars[..atoms]);
        let at = l
            .source
            .and_then(|t| self.term_at(t, &key[..atoms], &vars[..atoms]))
            .unwrap_or(l.at);
        let message = if degree == 0 {
            "the equation must be linear in its variables: this term has none".to_owned()
        } else {
            format!(
                "a term of order {degree} in the state ({product}) in a linearized equation: each term must be one coefficient times one variable"
            )
        };
        Err(self.err(at, message))
    }

    /// Where, in `text`, the printed top-level term holding the monomial
    /// `key` of `vars` starts.
    fn term_at(&mut self, text: &Text, key: &[u32], vars: &[ExprId]) -> Option<usize> {
        let terms = whipple_derivation::engine::top_level_terms(&text.value).ok()?;
        for r in terms {
            let Ok(e) = self.n.tc.parse(&text.value[r.clone()]) else {
                continue;
            };
            if self.n.tc.collect(e, vars).keys().any(|k| k.as_slice() == key) {
                return Some(text.offset(&self.m.file, term_start(&text.value, r.start)));
            }
        }
        None
    }

    /// For each monomial of the published variables, the derived terms the
    /// specialisation makes zero (by parameter and assumption).
    fn zeroed_by_variable(
        &mut self,
        unspecialised: ExprId,
        vars: &[(String, bool)],
    ) -> FxHashMap<Monomial, Vec<String>> {
        let placeholders = self.placeholders(vars);
        let collected = self.d.ctx.collect(unspecialised, &placeholders);
        let mut out = FxHashMap::default();
        for (key, c) in collected {
            let notes = self.zeroed_in(c);
            if !notes.is_empty() {
                out.insert(key, notes);
            }
        }
        out
    }

    /// The parameters the specialisation makes zero that `e` (ours, raw)
    /// involves, described.
    fn zeroed_in(&mut self, e: ExprId) -> Vec<String> {
        let mut out = Vec::new();
        for z in &self.n.zeroed {
            let p = self.d.ctx.parse(&z.vanishing()).expect("a parameter parses");
            if contains_factor(&self.d.ctx, e, p) {
                out.push(z.describe());
            }
        }
        out
    }

    /// The name of a slot: its coefficient, or its variable.
    fn slot_name(
        &self,
        label: &str,
        key: &Monomial,
        atoms: &[ExprId],
        slot: Option<ExprId>,
    ) -> (String, Vec<String>) {
        let names: Vec<String> = slot
            .map(|s| {
                self.n
                    .tc
                    .atoms(s)
                    .into_iter()
                    .filter_map(|a| self.n.symbol_of(a))
                    .filter(|(_, s)| s.kind == Kind::Coefficient)
                    .map(|(n, _)| n.to_owned())
                    .collect()
            })
            .unwrap_or_default();
        if names.len() == 1 {
            return (names[0].clone(), names);
        }
        let product = variables::monomial_text(&self.n.tc, key, atoms);
        (format!("{product} in {label}"), names)
    }

    #[allow(clippy::too_many_arguments)]
    fn slot(
        &mut self,
        label: &str,
        key: &Monomial,
        atoms: &[ExprId],
        slot: ExprId,
        d_raw: Option<ExprId>,
        d_named: Option<ExprId>,
    ) -> Result<Item, DiffError> {
        let (name, names) = self.slot_name(label, key, atoms, Some(slot));
        let zero = self.compared().zero();
        let d_raw = d_raw.unwrap_or(zero);
        let d_named = d_named.unwrap_or(zero);
        let coefficients: Vec<&crate::schema::Coefficient> = names
            .iter()
            .filter_map(|n| self.m.coefficients.iter().find(|c| &c.name.name == n))
            .collect();
        let published_text = match coefficients.as_slice() {
            [c] => c.formula.value.as_ref().map(|t| t.value.clone()),
            _ => Some(self.n.tc.to_text(slot)),
        };
        let derived_text = self.compared().to_text(d_named);
        let explanation = match coefficients.as_slice() {
            [c] => c.formula.explanation.clone(),
            _ => None,
        };
        let mut notes = Vec::new();
        let reported: Vec<&crate::schema::Coefficient> = coefficients
            .iter()
            .copied()
            .filter(|c| c.formula.unavailable.is_some())
            .collect();
        if let Some(c) = reported.first() {
            let f = &c.formula;
            notes.push(format!(
                "printed form unavailable: {}",
                f.unavailable.as_deref().unwrap_or("")
            ));
            return Ok(Item {
                name,
                published: None,
                derived: derived_text,
                verdict: match f.reported {
                    Some(Reported::Agrees) => Verdict::ReportedAgrees,
                    _ => Verdict::ReportedDiffers,
                },
                terms: Vec::new(),
                explanation,
                corrected: None,
                notes,
                not_compared: Vec::new(),
            });
        }
        let corrections = coefficients.iter().any(|c| c.formula.corrected.is_some());
        for c in &coefficients {
            if c.formula.corrected.is_some() && c.formula.value.is_some() {
                let e = self
                    .n
                    .coefficient(&c.name.name, Variant::Printed)
                    .expect("printed");
                let n = &self.n;
                let dims = |a: ExprId| n.their_atom_dimension(a);
                if let Err(err) = dimension(&n.tc, e, &dims) {
                    notes.push(format!("as printed, {}", err.describe(&n.tc)));
                }
            }
        }
        let (p_raw, p_named) = self.published(slot, Variant::Printed)?;
        let corrected = if corrections {
            let (c_raw, _) = self.published(slot, Variant::Corrected)?;
            Some(self.compared().equal_fractions(c_raw, d_raw))
        } else {
            None
        };
        let single = match coefficients.as_slice() {
            [c] if self.n.tc.symbol(&c.name.name) == slot => c.formula.value.clone(),
            _ => None,
        };
        let pair = Pair {
            published: p_named,
            derived: d_named,
            published_raw: p_raw,
            derived_raw: d_raw,
        };
        let (agrees, terms) = self.judge(pair, &mut |c| match &single {
            Some(text) => c.repair(text, p_raw, d_raw),
            None => Ok(None),
        })?;
        Ok(Item {
            name,
            published: published_text,
            derived: derived_text,
            verdict: if agrees { Verdict::Agrees } else { Verdict::Differs },
            terms,
            explanation,
            corrected,
            notes,
            not_compared: Vec::new(),
        })
    }

    fn unclaimed(
        &mut self,
        label: &str,
        key: &Monomial,
        atoms: &[ExprId],
        d_raw: ExprId,
        d_named: ExprId,
    ) -> Result<Item, DiffError> {
        let (name, _) = self.slot_name(label, key, atoms, None);
        let text = self.compared().to_text(d_named);
        let zero = self.compared().zero();
        let terms = self.terms(Pair {
            published: zero,
            derived: d_named,
            published_raw: zero,
            derived_raw: d_raw,
        });
        Ok(Item {
            name,
            published: None,
            derived: text,
            verdict: Verdict::Differs,
            terms,
            explanation: Some("the published equation has no term in this variable".into()),
            corrected: None,
            notes: Vec::new(),
            not_compared: Vec::new(),
        })
    }

    /// Whether the published form agrees with the derived one, exactly;
    /// if not, the findings: the exact repair when `repair` finds one, else
    /// the term breakdown.
    fn judge(
        &mut self,
        pair: Pair,
        repair: &mut dyn FnMut(&mut Comparer<'a>) -> Result<Option<Term>, DiffError>,
    ) -> Result<(bool, Vec<Term>), DiffError> {
        if self
            .compared()
            .equal_fractions(pair.published_raw, pair.derived_raw)
        {
            return Ok((true, Vec::new()));
        }
        let terms = match repair(self)? {
            Some(t) => vec![t],
            None => self.terms(pair),
        };
        Ok((false, terms))
    }

    fn terms(&mut self, pair: Pair) -> Vec<Term> {
        let side = self.n.side;
        let counterparts = &self.counterparts;
        let (ctx, other_ctx) = match side {
            Side::Ours => (&mut self.d.ctx, &mut self.n.tc),
            Side::Theirs => (&mut self.n.tc, &mut self.d.ctx),
        };
        let mut other = |ctx: &mut Context, t: ExprId| -> Option<String> {
            let x = counterparts.translate(ctx, other_ctx, t)?;
            Some(other_ctx.to_text(x))
        };
        breakdown(ctx, &self.vocabulary, pair, &mut other)
    }

    // ----- quantities --------------------------------------------------
}

/// Where the term starting at `start` of `src` (a range of
/// `top_level_terms`) shows itself: past a joining `+` and blanks.
pub(super) fn term_start(src: &str, start: usize) -> usize {
    let rest = &src[start..];
    let trimmed = rest.trim_start_matches(|c: char| c == '+' || c.is_whitespace());
    start + rest.len() - trimmed.len()
}

/// Whether `x` occurs in `e` as a factor of a term (not only inside a
/// function such as `cos(lambda)`, which the substitution does not zero).
fn contains_factor(ctx: &Context, e: ExprId, x: ExprId) -> bool {
    if e == x {
        return true;
    }
    match ctx.view(e) {
        View::Add(ch) | View::Mul(ch) => ch.iter().any(|&c| contains_factor(ctx, c, x)),
        View::Pow(b, _) => contains_factor(ctx, b, x),
        _ => false,
    }
}

/// Where `name` first stands in `text` as a whole identifier.
fn word_at(text: &str, name: &str) -> Option<usize> {
    let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    text.match_indices(name).map(|(i, _)| i).find(|&i| {
        let before = text[..i].chars().next_back().is_none_or(|c| !ident(c));
        let after = text[i + name.len()..].chars().next().is_none_or(|c| !ident(c));
        before && after
    })
}

/// The counterparts table: every published symbol whose value (in `from`)
/// is a monomial, multi-factor ones first; Hand's own symbols as themselves.
fn counterparts(
    from: &Context,
    pairs: Vec<(ExprId, ExprId)>,
    n: &Notation,
    hand_identity: bool,
) -> Counterparts {
    let mut entries: Vec<(ExprId, ExprId)> = pairs
        .into_iter()
        .filter(|(mono, _)| {
            let (c, f) = from.split_coeff(*mono);
            c.is_one()
                && !f.as_slice().is_empty()
                && f.as_slice()
                    .iter()
                    .all(|&x| matches!(from.view(from.split_pow(x).0), View::Sym(_) | View::Fun(..)))
        })
        .collect();
    entries.sort_by_key(|(mono, _)| std::cmp::Reverse(from.split_coeff(*mono).1.as_slice().len()));
    let identity = if hand_identity && n.hand {
        n.symbols
            .iter()
            .filter(|(_, s)| s.kind == Kind::Hand)
            .map(|(k, _)| k.clone())
            .collect()
    } else {
        FxHashSet::default()
    };
    Counterparts { entries, identity }
}
