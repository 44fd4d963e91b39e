//! The published model's notation: its symbols, what each one is in ours
//! (or ours in it), their dimensions, and the translation of expressions
//! between the two notations. Published expressions live in their own
//! context, so that a symbol of theirs may share a name with one of ours
//! (Döhring's `psi` is not Hand's).

use crate::assumptions::{specialisation, Zeroed};
use crate::derived::Derived;
use crate::dimension::{dimension, Dim, DimError};
use crate::error::DiffError;
use crate::location::Text;
use crate::schema::{Entry, PublishedModel, Side};
use rustc_hash::FxHashMap;
use std::collections::BTreeMap;
use whipple_derivation::engine::{identifiers, top_level_terms, Context, ExprId, Name, SizeBound, View};

/// What a symbol of the published notation is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A coordinate (time-dependent), linear in ours.
    Coordinate,
    /// An applied torque or unknown force, linear in ours.
    Input,
    /// A parameter.
    Parameter,
    /// A derived quantity of theirs, defined in their notation.
    Definition,
    /// A named coefficient of their equations.
    Coefficient,
    /// One of Hand's own symbols (`hand = true`).
    Hand,
}

/// A symbol of the published notation.
#[derive(Clone, Debug)]
pub struct Symbol {
    /// What it is.
    pub kind: Kind,
    /// Where it is declared.
    pub at: usize,
    /// Its value in our notation (coordinates, inputs, parameters when comparing in ours).
    pub ours: Option<ExprId>,
    /// Its value in their notation (definitions).
    pub theirs: Option<ExprId>,
    /// The bound on its value's size expanded (definitions), found once
    /// when it is resolved: a definition used by many others is not
    /// bounded again for each.
    pub size: Option<SizeBound>,
    /// Its dimension, once known.
    pub dim: Option<Dim>,
}

/// A coefficient's forms in their notation.
#[derive(Clone, Copy, Debug, Default)]
pub struct CoefficientForms {
    /// As printed (`None` when unavailable).
    pub printed: Option<ExprId>,
    /// As corrected.
    pub corrected: Option<ExprId>,
}

/// Which form of the coefficients to use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// As printed.
    Printed,
    /// As corrected where a correction is given.
    Corrected,
}

/// The published notation, resolved against ours.
pub struct Notation {
    /// Their expressions.
    pub tc: Context,
    /// Where the comparison happens.
    pub side: Side,
    /// Whether undeclared symbols are Hand's.
    pub hand: bool,
    /// Every symbol of theirs, by name.
    pub symbols: BTreeMap<String, Symbol>,
    /// Every coefficient's forms, by name.
    pub coefficients: BTreeMap<String, CoefficientForms>,
    /// Our symbols in their notation (comparing in theirs).
    pub ours: FxHashMap<ExprId, ExprId>,
    /// The specialisation of our parameters (in our context).
    pub substitution: FxHashMap<ExprId, ExprId>,
    /// The assumptions, described.
    pub assumptions: Vec<String>,
    /// The parameters the specialisation makes zero.
    pub zeroed: Vec<Zeroed>,
}

/// Rebuilds `e` of `src` in `dst`, mapping every atom with `atom`.
pub fn translate(
    src: &Context,
    e: ExprId,
    dst: &mut Context,
    memo: &mut FxHashMap<ExprId, ExprId>,
    atom: &mut dyn FnMut(&mut Context, ExprId) -> Result<ExprId, DiffError>,
) -> Result<ExprId, DiffError> {
    if let Some(&r) = memo.get(&e) {
        return Ok(r);
    }
    let r = match src.view(e) {
        View::Num(n) => dst.num(n.clone()),
        View::Sym(_) | View::Coord(..) => atom(dst, e)?,
        View::Add(ch) => {
            let mut parts = Vec::with_capacity(ch.len());
            for &c in ch {
                parts.push(translate(src, c, dst, memo, atom)?);
            }
            dst.add(&parts)
        }
        View::Mul(ch) => {
            let mut parts = Vec::with_capacity(ch.len());
            for &c in ch {
                parts.push(translate(src, c, dst, memo, atom)?);
            }
            dst.mul(&parts)
        }
        View::Pow(b, n) => {
            let n = n.clone();
            let b = translate(src, b, dst, memo, atom)?;
            dst.pow(b, n).map_err(|e| DiffError::Internal(e.to_string()))?
        }
        View::Fun(f, a) => {
            let a = translate(src, a, dst, memo, atom)?;
            dst.fun(f, a)
        }
    };
    memo.insert(e, r);
    Ok(r)
}

/// The `k`-th time derivative.
pub fn dt_n(ctx: &mut Context, e: ExprId, k: u32) -> ExprId {
    (0..k).fold(e, |x, _| ctx.dt(x))
}

impl Notation {
    /// Resolves the file's notation against the derivation's.
    pub fn build(m: &PublishedModel, d: &mut Derived) -> Result<Notation, DiffError> {
        let mut n = Notation {
            tc: Context::new(),
            side: m.notation.compare_in,
            hand: m.notation.hand,
            symbols: BTreeMap::new(),
            coefficients: BTreeMap::new(),
            ours: FxHashMap::default(),
            substitution: FxHashMap::default(),
            assumptions: Vec::new(),
            zeroed: Vec::new(),
        };
        n.declare(m)?;
        n.resolve_ours(m, d)?;
        n.resolve_theirs(m, d)?;
        Ok(n)
    }

    fn declare(&mut self, m: &PublishedModel) -> Result<(), DiffError> {
        let mut add = |name: &crate::schema::Name, kind: Kind| -> Result<(), DiffError> {
            if self.symbols.contains_key(&name.name) {
                return Err(m.file.error(name.at, format!("{} is declared twice", name.name)));
            }
            self.symbols.insert(
                name.name.clone(),
                Symbol {
                    kind,
                    at: name.at,
                    ours: None,
                    theirs: None,
                    size: None,
                    dim: None,
                },
            );
            Ok(())
        };
        for e in &m.coordinates {
            add(&e.name, Kind::Coordinate)?;
        }
        for e in &m.inputs {
            add(&e.name, Kind::Input)?;
        }
        for p in &m.parameters {
            add(&p.name, Kind::Parameter)?;
        }
        for e in &m.definitions {
            add(&e.name, Kind::Definition)?;
        }
        for c in &m.coefficients {
            add(&c.name, Kind::Coefficient)?;
        }
        for e in &m.coordinates {
            self.tc.coordinate(&e.name.name);
        }
        Ok(())
    }

    /// Parses `text` in our notation, every identifier one of ours.
    pub fn parse_ours(m: &PublishedModel, d: &mut Derived, text: &Text) -> Result<ExprId, DiffError> {
        let src = &text.value;
        let names =
            identifiers(src).map_err(|e| m.file.error(text.offset(&m.file, e.position), e.to_string()))?;
        for (at, name) in names {
            if !d.is_ours(name) {
                return Err(m.file.error(
                    text.offset(&m.file, at),
                    format!("unknown symbol {name:?} of Hand's notation (this value is in ours)"),
                ));
            }
        }
        let e = d.ctx.parse(src).map_err(|e| parse_error(m, text, &e))?;
        bounded(m, text, &d.ctx.expanded_size_bound(e, &|_| None))?;
        Ok(e)
    }

    /// Parses `text` in their notation; every identifier must be declared
    /// (or be Hand's, with `hand = true`, and not a derived quantity).
    pub fn parse_theirs(
        &mut self,
        m: &PublishedModel,
        d: &mut Derived,
        text: &Text,
    ) -> Result<ExprId, DiffError> {
        self.parse_theirs_with(m, d, text, &[])
    }

    /// [`Self::parse_theirs`], where the derived quantities `allowed` (those
    /// the compared derived formula is itself written in) may stand as
    /// Hand's symbols. Anywhere else a derived quantity would be replaced by
    /// the derivation's own value, and a file could assert `E = E`.
    pub fn parse_theirs_with(
        &mut self,
        m: &PublishedModel,
        d: &mut Derived,
        text: &Text,
        allowed: &[String],
    ) -> Result<ExprId, DiffError> {
        let src = &text.value;
        let names =
            identifiers(src).map_err(|e| m.file.error(text.offset(&m.file, e.position), e.to_string()))?;
        for (at, name) in names {
            let hands = self.symbols.get(name).is_none_or(|s| s.kind == Kind::Hand);
            if hands && self.hand && d.is_derived_quantity(name) && !allowed.iter().any(|a| a == name) {
                return Err(m.file.error(
                    text.offset(&m.file, at),
                    format!(
                        "{name} is a derived quantity (a characteristic or velocity coefficient): it cannot stand \
                         for a published symbol here, where the diff would put the derivation's own value in its \
                         place; define it in [definitions] in the file's own terms"
                    ),
                ));
            }
            if self.symbols.contains_key(name) {
                continue;
            }
            if self.hand && d.is_ours(name) {
                self.adopt(d, name);
                continue;
            }
            let hint = if self.hand {
                ""
            } else {
                " (or set hand = true in [notation] to use Hand's symbols as they are)"
            };
            return Err(m.file.error(
                text.offset(&m.file, at),
                format!(
                    "unknown symbol {name:?}: declare it in [parameters], [coordinates], [inputs], \
                     [definitions] or [coefficients]{hint}"
                ),
            ));
        }
        let e = self.tc.parse(src).map_err(|e| parse_error(m, text, &e))?;
        bounded(m, text, &self.size_of(e))?;
        Ok(e)
    }

    /// The bound on the size of `e` (their notation) expanded, with every
    /// definition it uses expanded too (by the bound each got when it was
    /// resolved).
    fn size_of(&self, e: ExprId) -> SizeBound {
        self.tc.expanded_size_bound(e, &|a| {
            let View::Sym(s) = self.tc.view(a) else {
                return None;
            };
            self.symbols.get(self.tc.symbol_name(s))?.size.clone()
        })
    }

    /// Takes one of Hand's symbols into their notation as itself.
    fn adopt(&mut self, d: &mut Derived, name: &str) {
        if let Some(Name::Coordinate(_)) = d.ctx.lookup(name) {
            self.tc.coordinate(name);
        }
        let e = d.ctx.parse(name).expect("an identifier parses");
        let dim = d.atom_dimension(e);
        self.symbols.insert(
            name.to_owned(),
            Symbol {
                kind: Kind::Hand,
                at: 0,
                ours: Some(e),
                theirs: None,
                size: None,
                dim,
            },
        );
    }

    fn resolve_ours(&mut self, m: &PublishedModel, d: &mut Derived) -> Result<(), DiffError> {
        // Hand's coordinates are coordinates in their context too.
        if self.hand {
            let ours: Vec<String> = ["X_r", "Y_r", "theta_r", "chi_r", "psi", "phi_r", "phi_f"]
                .iter()
                .filter(|n| !self.symbols.contains_key(**n))
                .map(|n| n.to_string())
                .collect();
            for name in ours {
                self.tc.coordinate(&name);
            }
        }
        let spec = specialisation(m, d)?;
        self.substitution = spec.map;
        self.assumptions = spec.described;
        self.zeroed = spec.zeroed;
        let linear: Vec<&Entry> = m.coordinates.iter().chain(&m.inputs).collect();
        for e in linear {
            let v = Notation::parse_ours(m, d, &e.value)?;
            let dim = checked(m, &e.value, &d.ctx, v, &|a| d.atom_dimension(a))?;
            let s = self.symbols.get_mut(&e.name.name).expect("declared");
            s.ours = Some(v);
            s.dim = Some(dim);
        }
        for p in &m.parameters {
            if let Some(why) = &p.undefined {
                self.undefined(m, d, p, why)?;
                continue;
            }
            match (self.side, &p.value, &p.dimension) {
                (Side::Ours, Some(value), _) => {
                    let v = Notation::parse_ours(m, d, value)?;
                    let dim = checked(m, value, &d.ctx, v, &|a| d.atom_dimension(a))?;
                    let s = self.symbols.get_mut(&p.name.name).expect("declared");
                    s.ours = Some(v);
                    s.dim = Some(dim);
                }
                (Side::Ours, None, _) => {
                    return Err(m.file.error(
                        p.name.at,
                        format!(
                            "the mapping leaves {} unmapped: give its value in Hand's notation",
                            p.name.name
                        ),
                    ))
                }
                (Side::Theirs, None, Some(dim)) => {
                    let parsed = Dim::parse(&dim.value).map_err(|e| m.file.error(dim.span.start, e))?;
                    self.symbols.get_mut(&p.name.name).expect("declared").dim = Some(parsed);
                }
                (Side::Theirs, Some(v), _) => return Err(m.file.error(
                    v.span.start,
                    "comparing in their notation, parameters take a dimension; map ours onto them in [ours]",
                )),
                (Side::Theirs, None, None) => {
                    return Err(m
                        .file
                        .error(p.name.at, format!("{} needs a dimension", p.name.name)))
                }
            }
        }
        Ok(())
    }

    /// A symbol the publication never defines: it stays a symbol of its
    /// own in our notation too, of the declared dimension.
    fn undefined(
        &mut self,
        m: &PublishedModel,
        d: &mut Derived,
        p: &crate::schema::Parameter,
        why: &str,
    ) -> Result<(), DiffError> {
        let name = &p.name.name;
        let Some(dim) = &p.dimension else {
            return Err(m
                .file
                .error(p.name.at, format!("the undefined {name} needs a dimension")));
        };
        if p.value.is_some() {
            return Err(m.file.error(
                p.name.at,
                format!("{name} is undefined ({why}): it cannot have a value"),
            ));
        }
        if d.ctx.lookup(name).is_some() {
            return Err(m.file.error(
                p.name.at,
                format!("{name} is a name of Hand's notation; call the undefined symbol otherwise"),
            ));
        }
        let parsed = Dim::parse(&dim.value).map_err(|e| m.file.error(dim.span.start, e))?;
        let ours = d.ctx.symbol(name);
        d.declare(ours, parsed.clone());
        let s = self.symbols.get_mut(name).expect("declared");
        s.ours = Some(ours);
        s.dim = Some(parsed);
        Ok(())
    }

    fn resolve_theirs(&mut self, m: &PublishedModel, d: &mut Derived) -> Result<(), DiffError> {
        // Definitions may use one another; resolve in dependency order.
        let remaining: Vec<&Entry> = m.definitions.iter().collect();
        let mut parsed = Vec::new();
        for e in &remaining {
            parsed.push(self.parse_theirs(m, d, &e.value)?);
        }
        let mut values: Vec<(usize, ExprId)> = parsed.into_iter().enumerate().collect();
        while !values.is_empty() {
            let before = values.len();
            let mut next = Vec::new();
            for (i, v) in values {
                let e = remaining[i];
                let dims = |a: ExprId| self.their_atom_dimension(a);
                match dimension(&self.tc, v, &dims) {
                    Err(DimError::Unknown(_)) => next.push((i, v)),
                    Err(err) => return Err(dim_error(m, &e.value, &self.tc, err)),
                    Ok(dim) => {
                        let size = self.size_of(v);
                        let s = self.symbols.get_mut(&e.name.name).expect("declared");
                        s.theirs = Some(v);
                        s.dim = Some(dim);
                        s.size = Some(size);
                    }
                }
            }
            if next.len() == before {
                let (i, _) = next[0];
                return Err(m.file.error(
                    remaining[i].name.at,
                    format!("the definition of {} depends on itself", remaining[i].name.name),
                ));
            }
            values = next;
        }
        for c in &m.coefficients {
            let f = &c.formula;
            let printed = f.value.as_ref().map(|t| self.parse_theirs(m, d, t)).transpose()?;
            let corrected = f
                .corrected
                .as_ref()
                .map(|t| self.parse_theirs(m, d, t))
                .transpose()?;
            // The form a comparison relies on must be consistent; a printed
            // form with a correction may be inconsistent (a finding).
            let (checked_text, checked_expr) = match (&f.corrected, corrected, &f.value, printed) {
                (Some(t), Some(e), _, _) => (Some(t), Some(e)),
                (_, _, Some(t), Some(e)) => (Some(t), Some(e)),
                _ => (None, None),
            };
            if let (Some(t), Some(e)) = (checked_text, checked_expr) {
                let dims = |a: ExprId| self.their_atom_dimension(a);
                let dim = checked(m, t, &self.tc, e, &dims)?;
                self.symbols.get_mut(&c.name.name).expect("declared").dim = Some(dim);
            }
            self.coefficients
                .insert(c.name.name.clone(), CoefficientForms { printed, corrected });
        }
        if self.side == Side::Theirs {
            for e in &m.ours {
                if !d.is_ours(&e.name.name) {
                    return Err(m.file.error(
                        e.name.at,
                        format!("{} is not a symbol of Hand's notation", e.name.name),
                    ));
                }
                let v = self.parse_theirs(m, d, &e.value)?;
                let dims = |a: ExprId| self.their_atom_dimension(a);
                let dim = checked(m, &e.value, &self.tc, v, &dims)?;
                let ours = d.ctx.parse(&e.name.name).expect("an identifier parses");
                let want = d.atom_dimension(ours);
                if want.as_ref().is_some_and(|w| *w != dim) {
                    return Err(m.file.error(
                        e.value.span.start,
                        format!(
                            "dimensionally inconsistent: {} has {} but this value has {dim}",
                            e.name.name,
                            want.expect("checked")
                        ),
                    ));
                }
                self.ours.insert(ours, v);
            }
        } else if let Some(e) = m.ours.first() {
            return Err(m.file.error(e.name.at, "[ours] is for compare_in = \"theirs\""));
        }
        Ok(())
    }

    /// The dimension of an atom of their notation.
    pub fn their_atom_dimension(&self, atom: ExprId) -> Option<Dim> {
        let name = match self.tc.view(atom) {
            View::Sym(s) => self.tc.symbol_name(s),
            View::Coord(c, _) => self.tc.coord_name(c),
            _ => return None,
        };
        self.symbols.get(name).and_then(|s| s.dim.clone())
    }

    /// The symbol an atom of their context names.
    pub fn symbol_of(&self, atom: ExprId) -> Option<(&str, &Symbol)> {
        let name = match self.tc.view(atom) {
            View::Sym(s) => self.tc.symbol_name(s),
            View::Coord(c, _) => self.tc.coord_name(c),
            _ => return None,
        };
        self.symbols.get_key_value(name).map(|(k, v)| (k.as_str(), v))
    }

    /// A coefficient's form in `variant` (the printed one where no correction exists).
    pub fn coefficient(&self, name: &str, variant: Variant) -> Option<ExprId> {
        let c = self.coefficients.get(name)?;
        match variant {
            Variant::Corrected => c.corrected.or(c.printed),
            Variant::Printed => c.printed,
        }
    }

    /// Their expression `e` in our notation (comparing in ours): definitions
    /// and coefficients by their values, then coordinates, inputs and
    /// parameters by their values in ours. Our named quantities are kept.
    pub fn to_ours(&mut self, d: &mut Derived, e: ExprId, variant: Variant) -> Result<ExprId, DiffError> {
        let e = self.expand_theirs(e, variant, true)?;
        let symbols = &self.symbols;
        let tc = &self.tc;
        let mut memo = FxHashMap::default();
        let mut atom = |ours: &mut Context, a: ExprId| -> Result<ExprId, DiffError> {
            let (name, order) = match tc.view(a) {
                View::Coord(c, k) => (tc.coord_name(c), k),
                View::Sym(s) => (tc.symbol_name(s), 0),
                _ => return Err(DiffError::Internal(format!("{} is not an atom", tc.to_text(a)))),
            };
            let value = symbols
                .get(name)
                .and_then(|s| s.ours)
                .ok_or_else(|| DiffError::Internal(format!("{name} has no value in Hand's notation")))?;
            Ok(dt_n(ours, value, order))
        };
        translate(tc, e, &mut d.ctx, &mut memo, &mut atom)
    }

    /// `e` of their context with every coefficient (and, if `definitions`,
    /// every definition) replaced by its value (comparing in theirs).
    pub fn expand_theirs(
        &mut self,
        e: ExprId,
        variant: Variant,
        definitions: bool,
    ) -> Result<ExprId, DiffError> {
        let mut current = e;
        for _ in 0..=self.symbols.len() {
            let mut map = FxHashMap::default();
            for a in self.tc.atoms(current) {
                let Some((name, s)) = self.symbol_of(a) else {
                    continue;
                };
                let value = match s.kind {
                    Kind::Definition if definitions => s.theirs,
                    Kind::Coefficient => self.coefficient(name, variant),
                    _ => None,
                };
                if let Some(v) = value {
                    map.insert(a, v);
                }
            }
            if map.is_empty() {
                return Ok(current);
            }
            current = self
                .tc
                .subs(current, &map)
                .map_err(|e| DiffError::Internal(e.to_string()))?;
        }
        Err(DiffError::Internal("definitions do not terminate".into()))
    }

    /// Our expression `e` in their notation (comparing in theirs): our
    /// parameters by `[ours]`, placeholders `their:q` by their variables.
    pub fn to_theirs(&mut self, m: &PublishedModel, d: &Derived, e: ExprId) -> Result<ExprId, DiffError> {
        let mut memo = FxHashMap::default();
        let ours = &self.ours;
        let mut atom = |tc: &mut Context, a: ExprId| -> Result<ExprId, DiffError> {
            if let Some(&v) = ours.get(&a) {
                return Ok(v);
            }
            let text = d.ctx.to_text(a);
            match d.ctx.view(a) {
                View::Coord(c, k) => {
                    if let Some(name) = d.ctx.coord_name(c).strip_prefix(PLACEHOLDER) {
                        let q = tc.coordinate(name);
                        return Ok(tc.coord(q, k));
                    }
                    Err(m.file.error(
                        0,
                        format!(
                            "the derived side involves the coordinate {text}, which none of yours maps to"
                        ),
                    ))
                }
                View::Sym(s) => {
                    if let Some(name) = d.ctx.symbol_name(s).strip_prefix(PLACEHOLDER) {
                        return Ok(tc.symbol(name));
                    }
                    Err(m.file.error(
                        m.ours.first().map_or(0, |e| e.name.at),
                        format!("[ours] gives no value for {text}, which the derived equations need"),
                    ))
                }
                _ => Err(DiffError::Internal(format!("{text} is not an atom"))),
            }
        };
        translate(&d.ctx, e, &mut self.tc, &mut memo, &mut atom)
    }
}

/// The file error for a parse failure inside `text`.
fn parse_error(m: &PublishedModel, text: &Text, e: &whipple_derivation::engine::ParseError) -> DiffError {
    m.file.error(
        text.offset(&m.file, e.position),
        format!(
            "cannot parse the expression: expected {}, found {}",
            e.expected, e.found
        ),
    )
}

/// The prefix of placeholder atoms standing, in our context, for their
/// variables (it cannot occur in a parsed identifier).
pub const PLACEHOLDER: &str = "their:";

/// The dimension of `e`, or an error at the offending term of `text`.
pub fn checked(
    m: &PublishedModel,
    text: &Text,
    ctx: &Context,
    e: ExprId,
    atom: &dyn Fn(ExprId) -> Option<Dim>,
) -> Result<Dim, DiffError> {
    dimension(ctx, e, atom).map_err(|err| dim_error(m, text, ctx, err))
}

/// The file error for a dimensional failure of `text`, at the top-level
/// term responsible when one is.
fn dim_error(m: &PublishedModel, text: &Text, ctx: &Context, err: DimError) -> DiffError {
    let message = err.describe(ctx);
    let at = culprit(text, ctx, &err).unwrap_or(0);
    m.file.error(text.offset(&m.file, at), message)
}

/// The byte offset (in the value) of the top-level term that contains the
/// failing sub-expression, found by printing each term's parse.
fn culprit(text: &Text, ctx: &Context, err: &DimError) -> Option<usize> {
    let target = match err {
        DimError::Inconsistent { b, .. } => *b,
        DimError::Argument { arg, .. } => *arg,
        DimError::Unknown(a) => *a,
    };
    let wanted = ctx.to_text(target);
    let terms = top_level_terms(&text.value).ok()?;
    let mut scratch = Context::new();
    for r in &terms {
        let piece = &text.value[r.clone()];
        if let Ok(p) = scratch.parse(piece) {
            let printed = scratch.to_text(p);
            if printed.contains(&wanted) || wanted.contains(&printed) {
                return Some(r.start);
            }
        }
    }
    terms.first().map(|r| r.start)
}

/// Most terms an expression may have once expanded over a common
/// denominator (by [`Context::expanded_size_bound`]): the shipped models'
/// largest is under a thousand.
pub const MAX_EXPANDED_TERMS: f64 = 1e7;

/// Most products of two terms expanding one expression may take (by
/// [`Context::expanded_size_bound`]): expanding `(h + a + b)^50` takes
/// 1.3e5 of them and 0.7 s, `(h + a + b)^100` 1.9e6 and 30 s (the big
/// multinomial coefficients), and memory grows with them.
pub const MAX_EXPANSION_PRODUCTS: f64 = 1e6;

/// An error at `text` when the expression bounded by `size` is too large
/// to compare, naming the item (the key on its line).
fn bounded(m: &PublishedModel, text: &Text, size: &SizeBound) -> Result<(), DiffError> {
    let terms = size.terms();
    let why = if terms > MAX_EXPANDED_TERMS {
        format!(
            "expanded over a common denominator (definitions included) it could have {terms:.1e} terms, and at \
             most {MAX_EXPANDED_TERMS:.0e} are compared"
        )
    } else if size.products > MAX_EXPANSION_PRODUCTS {
        format!(
            "expanding it (definitions included) takes about {:.1e} products of terms, and at most \
             {MAX_EXPANSION_PRODUCTS:.0e} are done",
            size.products
        )
    } else {
        return Ok(());
    };
    let start = m.file.text[..text.span.start].rfind('\n').map_or(0, |k| k + 1);
    let key = m.file.text[start..text.span.start]
        .split('=')
        .next()
        .unwrap_or("")
        .trim();
    let item = match key.is_empty() {
        true => String::new(),
        false => format!("{key}: "),
    };
    Err(m
        .file
        .error(text.span.start, format!("{item}too large to compare: {why}")))
}
