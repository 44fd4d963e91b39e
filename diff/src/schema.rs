//! The published-model file format, version 1 (see `docs/published-models.md`),
//! read from TOML into typed values that remember where each came from.

use crate::error::DiffError;
use crate::location::{SourceFile, Text};
use toml_edit::{ImDocument, Item, TableLike, Value};
use whipple_derivation::bicycle::model::Additions;

/// The value of the `format` key.
pub const FORMAT: &str = "whipple-published-model";
/// The version this reader understands.
pub const VERSION: i64 = 1;

/// A name (a key or an identifier value) and the file offset it was read at.
#[derive(Clone, Debug)]
pub struct Name {
    /// The name.
    pub name: String,
    /// Where it stands in the file.
    pub at: usize,
}

/// A name with an expression and an optional note.
#[derive(Clone, Debug)]
pub struct Entry {
    /// The name.
    pub name: Name,
    /// The expression.
    pub value: Text,
    /// What the entry means, for readers.
    pub note: Option<String>,
}

/// A parameter of the published model: its value in our notation when
/// comparing in ours, or its dimension when comparing in theirs.
#[derive(Clone, Debug)]
pub struct Parameter {
    /// Its name in the published notation.
    pub name: Name,
    /// Its value in our notation.
    pub value: Option<Text>,
    /// Its dimension (`"M L^2 T^-1"`, `"1"`).
    pub dimension: Option<Text>,
    /// Why it has no counterpart in our notation (a symbol the publication
    /// uses but never defines); it then stays a symbol of its own.
    pub undefined: Option<String>,
    /// What it means.
    pub note: Option<String>,
}

/// Whether the coefficients were taken from the original or reconstructed
/// from what Hand's thesis reports of it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Provenance {
    /// Taken from the original publication.
    Original,
    /// Reconstructed from what another work (Hand 1988) reports of it.
    Reconstructed,
}

impl Provenance {
    /// The file's word for it.
    pub fn name(self) -> &'static str {
        match self {
            Provenance::Original => "original",
            Provenance::Reconstructed => "reconstructed",
        }
    }
}

/// The `[source]` table.
#[derive(Clone, Debug)]
pub struct SourceInfo {
    /// Authors.
    pub authors: Vec<String>,
    /// Year.
    pub year: i64,
    /// Title.
    pub title: String,
    /// Journal, book, thesis.
    pub venue: String,
    /// The equation numbers compared.
    pub equations: String,
    /// Original or reconstructed.
    pub coefficients: Provenance,
    /// Where the reconstruction's facts are reported.
    pub reported_in: Option<String>,
    /// Where the writer of the file read the coefficients: a DOI, a stable
    /// URL or "Hand 1988, eq. (3.14)", with page or equation numbers.
    pub read_from: String,
    /// Anything else a reader should know.
    pub notes: Option<String>,
}

/// Which notation the comparison is carried out in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Hand's: the published symbols are given as expressions in ours.
    Ours,
    /// The published model's: our symbols are given as expressions in theirs.
    Theirs,
}

/// The `[model]` table: which derived model, specialised how.
#[derive(Clone, Debug)]
pub struct ModelSpec {
    /// Additions to the basic bicycle.
    pub additions: Additions,
    /// Named assumptions, with where each was written.
    pub assumptions: Vec<Name>,
    /// Further substitutions of our parameters.
    pub substitute: Vec<Entry>,
}

/// The `[notation]` table.
#[derive(Clone, Debug)]
pub struct NotationSpec {
    /// Symbols not declared are Hand's own.
    pub hand: bool,
    /// Where the comparison happens.
    pub compare_in: Side,
    /// How the notation was read, for readers.
    pub description: Option<String>,
}

/// What the thesis reports about a formula that is not available.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reported {
    /// The source is reported to agree.
    Agrees,
    /// The source is reported to differ.
    Differs,
}

/// A formula as published: its value (as printed), optionally a corrected
/// form and the explanation of the defect; or, when the printed form is not
/// available, what is reported about it.
#[derive(Clone, Debug)]
pub struct Formula {
    /// As printed.
    pub value: Option<Text>,
    /// As corrected.
    pub corrected: Option<Text>,
    /// Why the printed form is wrong, or any other remark.
    pub explanation: Option<String>,
    /// Why the printed form is not available.
    pub unavailable: Option<String>,
    /// What is reported about an unavailable formula.
    pub reported: Option<Reported>,
    /// Where the formula stands.
    pub at: usize,
}

/// A named coefficient of the published equations.
#[derive(Clone, Debug)]
pub struct Coefficient {
    /// Its name.
    pub name: Name,
    /// Its value.
    pub formula: Formula,
}

/// What a published linear form is compared with, and how.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// The derived equations it equals, with weights in the published notation.
    pub equals: Vec<(Name, Text)>,
    /// Symbols by whose powers the coefficients of one variable are told apart.
    pub separate_by: Vec<Name>,
    /// Only the coefficients written are compared.
    pub partial: bool,
    /// A remark shown with the result.
    pub explanation: Option<String>,
}

/// One published equation `lhs = rhs`, in the published notation.
#[derive(Clone, Debug)]
pub struct Equation {
    /// An identifier for combinations.
    pub id: Name,
    /// The label as printed (`"(2.37)"`).
    pub label: String,
    /// Left side.
    pub lhs: Text,
    /// Right side (`0` when absent).
    pub rhs: Option<Text>,
    /// What it is compared with.
    pub compare: Comparison,
}

/// A linear combination of published equations compared with derived ones.
#[derive(Clone, Debug)]
pub struct Combination {
    /// The label (`"(31)/l + c1 sin(sigma) (30)/l"`).
    pub label: String,
    /// Published equation ids with weights.
    pub of: Vec<(Name, Text)>,
    /// What it is compared with.
    pub compare: Comparison,
    /// Where it starts.
    pub at: usize,
}

/// A published scalar formula compared with a derived quantity.
#[derive(Clone, Debug)]
pub struct Quantity {
    /// Its name in the published notation.
    pub name: Name,
    /// The equation number as printed.
    pub label: String,
    /// The derived quantity it equals.
    pub target: Name,
    /// Its value.
    pub formula: Formula,
    /// Compare in steady motion (`Y_r' = V`, `Y_r'' = 0`).
    pub steady: bool,
}

/// A whole published-model file.
#[derive(Clone, Debug)]
pub struct PublishedModel {
    /// The file read.
    pub file: SourceFile,
    /// `[source]`.
    pub source: SourceInfo,
    /// `[model]`.
    pub model: ModelSpec,
    /// `[notation]`.
    pub notation: NotationSpec,
    /// `[coordinates]`: their coordinates in ours.
    pub coordinates: Vec<Entry>,
    /// `[inputs]`: their applied torques and unknown forces in ours.
    pub inputs: Vec<Entry>,
    /// `[parameters]`.
    pub parameters: Vec<Parameter>,
    /// `[definitions]`: their derived quantities in their notation.
    pub definitions: Vec<Entry>,
    /// `[ours]`: our symbols in theirs.
    pub ours: Vec<Entry>,
    /// `[coefficients]`.
    pub coefficients: Vec<Coefficient>,
    /// `[[equation]]`.
    pub equations: Vec<Equation>,
    /// `[[combination]]`.
    pub combinations: Vec<Combination>,
    /// `[[quantity]]`.
    pub quantities: Vec<Quantity>,
}

/// The year of Hand's thesis: only its own file may read it as an original.
const HAND_YEAR: i64 = 1988;

/// Whether a `read_from` names Hand's thesis.
fn reads_hand(read_from: &str) -> bool {
    let r = read_from.to_lowercase();
    r.contains("hand") && r.contains("1988")
}

/// Most entries of one table (`[definitions]`, `[coefficients]`, ...): a
/// model has tens, and each definition is substituted into the others.
pub const MAX_ENTRIES: usize = 2000;

struct Reader<'a> {
    file: &'a SourceFile,
}

const TOP: &[&str] = &[
    "format",
    "version",
    "source",
    "model",
    "notation",
    "coordinates",
    "inputs",
    "parameters",
    "definitions",
    "ours",
    "coefficients",
    "equation",
    "combination",
    "quantity",
];

impl Reader<'_> {
    fn err(&self, at: usize, message: impl Into<String>) -> DiffError {
        self.file.error(at, message)
    }

    fn item_at(&self, item: &Item) -> usize {
        item.span().map_or(0, |s| s.start)
    }

    fn key_at(&self, t: &dyn TableLike, key: &str) -> usize {
        t.key(key).and_then(|k| k.span()).map_or(0, |s| s.start)
    }

    fn table<'t>(&self, item: &'t Item, what: &str) -> Result<&'t dyn TableLike, DiffError> {
        let t = item
            .as_table_like()
            .ok_or_else(|| self.err(self.item_at(item), format!("{what} must be a table")))?;
        if t.len() > MAX_ENTRIES {
            return Err(self.err(
                self.item_at(item),
                format!(
                    "{what} has {} entries: a model file has at most {MAX_ENTRIES} per table",
                    t.len()
                ),
            ));
        }
        Ok(t)
    }

    fn check_keys(&self, t: &dyn TableLike, allowed: &[&str], what: &str) -> Result<(), DiffError> {
        for (k, _) in t.iter() {
            if !allowed.contains(&k) {
                return Err(self.err(
                    self.key_at(t, k),
                    format!(
                        "unknown key {k:?} in {what}; expected one of {}",
                        allowed.join(", ")
                    ),
                ));
            }
        }
        Ok(())
    }

    fn text(&self, item: &Item, what: &str) -> Result<Text, DiffError> {
        match item.as_value() {
            Some(Value::String(s)) => Ok(Text {
                value: s.value().clone(),
                span: item.span().unwrap_or(0..0),
            }),
            _ => Err(self.err(self.item_at(item), format!("{what} must be a string"))),
        }
    }

    fn opt_text(&self, t: &dyn TableLike, key: &str, what: &str) -> Result<Option<Text>, DiffError> {
        t.get(key)
            .map(|i| self.text(i, &format!("{what}.{key}")))
            .transpose()
    }

    fn opt_string(&self, t: &dyn TableLike, key: &str, what: &str) -> Result<Option<String>, DiffError> {
        Ok(self.opt_text(t, key, what)?.map(|t| t.value))
    }

    fn string(&self, t: &dyn TableLike, key: &str, what: &str, at: usize) -> Result<String, DiffError> {
        self.opt_string(t, key, what)?
            .ok_or_else(|| self.err(at, format!("{what} needs the key {key:?}")))
    }

    fn boolean(&self, t: &dyn TableLike, key: &str, what: &str, default: bool) -> Result<bool, DiffError> {
        match t.get(key) {
            None => Ok(default),
            Some(i) => i
                .as_value()
                .and_then(Value::as_bool)
                .ok_or_else(|| self.err(self.item_at(i), format!("{what}.{key} must be true or false"))),
        }
    }

    fn strings(&self, t: &dyn TableLike, key: &str, what: &str) -> Result<Vec<Name>, DiffError> {
        let Some(item) = t.get(key) else {
            return Ok(Vec::new());
        };
        let bad = || {
            self.err(
                self.item_at(item),
                format!("{what}.{key} must be an array of strings"),
            )
        };
        let array = item.as_value().and_then(Value::as_array).ok_or_else(bad)?;
        array
            .iter()
            .map(|v| match v {
                Value::String(s) => Ok(Name {
                    name: s.value().clone(),
                    at: v.span().map_or(0, |s| s.start),
                }),
                _ => Err(bad()),
            })
            .collect()
    }

    /// A table of `name = "expression"` or `name = { value = ..., note = ... }`.
    fn entries(&self, item: Option<&Item>, what: &str) -> Result<Vec<Entry>, DiffError> {
        let Some(item) = item else {
            return Ok(Vec::new());
        };
        let t = self.table(item, what)?;
        let mut out = Vec::new();
        for (k, v) in t.iter() {
            let name = Name {
                name: k.to_owned(),
                at: self.key_at(t, k),
            };
            let (value, note) = match v.as_table_like() {
                Some(inner) => {
                    let path = format!("{what}.{k}");
                    self.check_keys(inner, &["value", "note"], &path)?;
                    let value = self
                        .opt_text(inner, "value", &path)?
                        .ok_or_else(|| self.err(name.at, format!("{path} needs a value")))?;
                    (value, self.opt_string(inner, "note", &path)?)
                }
                None => (self.text(v, &format!("{what}.{k}"))?, None),
            };
            out.push(Entry { name, value, note });
        }
        Ok(out)
    }

    fn weights(&self, t: &dyn TableLike, key: &str, what: &str) -> Result<Vec<(Name, Text)>, DiffError> {
        let Some(item) = t.get(key) else {
            return Ok(Vec::new());
        };
        let inner = self.table(item, &format!("{what}.{key}"))?;
        let mut out = Vec::new();
        for (k, v) in inner.iter() {
            let name = Name {
                name: k.to_owned(),
                at: self.key_at(inner, k),
            };
            out.push((name, self.text(v, &format!("{what}.{key}.{k}"))?));
        }
        Ok(out)
    }

    fn formula(&self, item: &Item, what: &str, at: usize) -> Result<Formula, DiffError> {
        let Some(t) = item.as_table_like() else {
            return Ok(Formula {
                value: Some(self.text(item, what)?),
                corrected: None,
                explanation: None,
                unavailable: None,
                reported: None,
                at,
            });
        };
        self.formula_in(t, what, at, &[])
    }

    fn formula_in(
        &self,
        t: &dyn TableLike,
        what: &str,
        at: usize,
        extra: &[&str],
    ) -> Result<Formula, DiffError> {
        let mut allowed = vec!["value", "corrected", "explanation", "unavailable", "reported"];
        allowed.extend_from_slice(extra);
        self.check_keys(t, &allowed, what)?;
        let reported = match self.opt_text(t, "reported", what)? {
            None => None,
            Some(r) => Some(match r.value.as_str() {
                "agrees" => Reported::Agrees,
                "differs" => Reported::Differs,
                _ => {
                    return Err(self.err(
                        r.span.start,
                        format!("{what}.reported must be \"agrees\" or \"differs\""),
                    ))
                }
            }),
        };
        let f = Formula {
            value: self.opt_text(t, "value", what)?,
            corrected: self.opt_text(t, "corrected", what)?,
            explanation: self.opt_string(t, "explanation", what)?,
            unavailable: self.opt_string(t, "unavailable", what)?,
            reported,
            at,
        };
        match (&f.value, &f.unavailable, f.reported) {
            (Some(_), None, None) => Ok(f),
            (None, Some(_), Some(_)) if f.corrected.is_none() => Ok(f),
            (None, Some(_), None) => Err(self.err(
                at,
                format!("{what} is unavailable: say what is reported about it"),
            )),
            _ => Err(self.err(
                at,
                format!("{what} needs either a value, or `unavailable` with `reported`"),
            )),
        }
    }

    fn source(&self, item: Option<&Item>) -> Result<SourceInfo, DiffError> {
        let item = item.ok_or_else(|| self.err(0, "the file needs a [source] table"))?;
        let t = self.table(item, "[source]")?;
        let keys = [
            "authors",
            "year",
            "title",
            "venue",
            "equations",
            "coefficients",
            "reported_in",
            "read_from",
            "notes",
        ];
        self.check_keys(t, &keys, "[source]")?;
        let at = self.item_at(item);
        let authors: Vec<String> = self
            .strings(t, "authors", "[source]")?
            .into_iter()
            .map(|n| n.name)
            .collect();
        if authors.is_empty() {
            return Err(self.err(at, "[source] needs a non-empty `authors` array"));
        }
        let year = match t.get("year") {
            Some(i) => i
                .as_value()
                .and_then(Value::as_integer)
                .ok_or_else(|| self.err(self.item_at(i), "[source].year must be an integer"))?,
            None => return Err(self.err(at, "[source] needs the key \"year\"")),
        };
        let coefficients = self.string(t, "coefficients", "[source]", at)?;
        let coefficients = match coefficients.as_str() {
            "original" => Provenance::Original,
            "reconstructed" => Provenance::Reconstructed,
            _ => {
                let at = t.get("coefficients").map_or(at, |i| self.item_at(i));
                return Err(self.err(
                    at,
                    "[source].coefficients must be \"original\" or \"reconstructed\"",
                ));
            }
        };
        let read_from = self.string(t, "read_from", "[source]", at)?;
        let read_at = t.get("read_from").map_or(at, |i| self.item_at(i));
        if read_from.trim().is_empty() {
            return Err(self.err(
                read_at,
                "[source].read_from must say where the coefficients were read",
            ));
        }
        let own = authors.iter().any(|a| a.contains("Hand")) && year == HAND_YEAR;
        if coefficients == Provenance::Original && !own && reads_hand(&read_from) {
            return Err(self.err(
                read_at,
                "[source].read_from names Hand's thesis, so the coefficients are not `original`: \
                 mark them \"reconstructed\" or give the publication they were read from",
            ));
        }
        Ok(SourceInfo {
            read_from,
            authors,
            year,
            title: self.string(t, "title", "[source]", at)?,
            venue: self.string(t, "venue", "[source]", at)?,
            equations: self.string(t, "equations", "[source]", at)?,
            coefficients,
            reported_in: self.opt_string(t, "reported_in", "[source]")?,
            notes: self.opt_string(t, "notes", "[source]")?,
        })
    }

    fn model(&self, item: Option<&Item>) -> Result<ModelSpec, DiffError> {
        let Some(item) = item else {
            return Ok(ModelSpec {
                additions: Additions::NONE,
                assumptions: Vec::new(),
                substitute: Vec::new(),
            });
        };
        let t = self.table(item, "[model]")?;
        self.check_keys(t, &["additions", "assumptions", "substitute"], "[model]")?;
        let additions = match self.opt_text(t, "additions", "[model]")? {
            None => Additions::NONE,
            Some(a) => Additions::from_name(&a.value)
                .map_err(|e| self.err(a.span.start, format!("[model].additions: {e}")))?,
        };
        Ok(ModelSpec {
            additions,
            assumptions: self.strings(t, "assumptions", "[model]")?,
            substitute: self.entries(t.get("substitute"), "[model.substitute]")?,
        })
    }

    fn notation(&self, item: Option<&Item>) -> Result<NotationSpec, DiffError> {
        let Some(item) = item else {
            return Ok(NotationSpec {
                hand: false,
                compare_in: Side::Ours,
                description: None,
            });
        };
        let t = self.table(item, "[notation]")?;
        self.check_keys(t, &["hand", "compare_in", "description"], "[notation]")?;
        let compare_in = match self.opt_text(t, "compare_in", "[notation]")? {
            None => Side::Ours,
            Some(c) => match c.value.as_str() {
                "ours" => Side::Ours,
                "theirs" => Side::Theirs,
                _ => {
                    return Err(self.err(
                        c.span.start,
                        "[notation].compare_in must be \"ours\" or \"theirs\"",
                    ));
                }
            },
        };
        Ok(NotationSpec {
            hand: self.boolean(t, "hand", "[notation]", false)?,
            compare_in,
            description: self.opt_string(t, "description", "[notation]")?,
        })
    }

    fn parameters(&self, item: Option<&Item>) -> Result<Vec<Parameter>, DiffError> {
        let Some(item) = item else {
            return Ok(Vec::new());
        };
        let t = self.table(item, "[parameters]")?;
        let mut out = Vec::new();
        for (k, v) in t.iter() {
            let name = Name {
                name: k.to_owned(),
                at: self.key_at(t, k),
            };
            let path = format!("[parameters].{k}");
            let p = match v.as_table_like() {
                Some(inner) => {
                    self.check_keys(inner, &["value", "dimension", "undefined", "note"], &path)?;
                    Parameter {
                        name,
                        value: self.opt_text(inner, "value", &path)?,
                        dimension: self.opt_text(inner, "dimension", &path)?,
                        undefined: self.opt_string(inner, "undefined", &path)?,
                        note: self.opt_string(inner, "note", &path)?,
                    }
                }
                None => Parameter {
                    name,
                    value: Some(self.text(v, &path)?),
                    dimension: None,
                    undefined: None,
                    note: None,
                },
            };
            out.push(p);
        }
        Ok(out)
    }

    fn coefficients(&self, item: Option<&Item>) -> Result<Vec<Coefficient>, DiffError> {
        let Some(item) = item else {
            return Ok(Vec::new());
        };
        let t = self.table(item, "[coefficients]")?;
        let mut out = Vec::new();
        for (k, v) in t.iter() {
            let at = self.key_at(t, k);
            out.push(Coefficient {
                name: Name {
                    name: k.to_owned(),
                    at,
                },
                formula: self.formula(v, &format!("[coefficients].{k}"), at)?,
            });
        }
        Ok(out)
    }

    fn array<'t>(&self, item: Option<&'t Item>, what: &str) -> Result<Vec<&'t toml_edit::Table>, DiffError> {
        let Some(item) = item else {
            return Ok(Vec::new());
        };
        item.as_array_of_tables()
            .map(|a| a.iter().collect())
            .ok_or_else(|| self.err(self.item_at(item), format!("{what} must be written [[{what}]]")))
    }

    fn table_at(&self, t: &toml_edit::Table) -> usize {
        t.iter().next().map_or(0, |(k, _)| self.key_at(t, k))
    }

    fn comparison(&self, t: &toml_edit::Table, what: &str) -> Result<Comparison, DiffError> {
        Ok(Comparison {
            equals: self.weights(t, "equals", what)?,
            separate_by: self.strings(t, "separate_by", what)?,
            partial: self.boolean(t, "partial", what, false)?,
            explanation: self.opt_string(t, "explanation", what)?,
        })
    }

    fn equation(&self, t: &toml_edit::Table) -> Result<Equation, DiffError> {
        let at = self.table_at(t);
        let keys = [
            "id",
            "label",
            "lhs",
            "rhs",
            "equals",
            "separate_by",
            "partial",
            "explanation",
        ];
        self.check_keys(t, &keys, "[[equation]]")?;
        let id = self.string(t, "id", "[[equation]]", at)?;
        let id_at = t.get("id").map_or(at, |i| self.item_at(i));
        let lhs = self
            .opt_text(t, "lhs", "[[equation]]")?
            .ok_or_else(|| self.err(at, "[[equation]] needs the key \"lhs\""))?;
        Ok(Equation {
            id: Name { name: id, at: id_at },
            label: self.string(t, "label", "[[equation]]", at)?,
            lhs,
            rhs: self.opt_text(t, "rhs", "[[equation]]")?,
            compare: self.comparison(t, "[[equation]]")?,
        })
    }

    fn combination(&self, t: &toml_edit::Table) -> Result<Combination, DiffError> {
        let at = self.table_at(t);
        let keys = ["label", "of", "equals", "separate_by", "partial", "explanation"];
        self.check_keys(t, &keys, "[[combination]]")?;
        let c = Combination {
            label: self.string(t, "label", "[[combination]]", at)?,
            of: self.weights(t, "of", "[[combination]]")?,
            compare: self.comparison(t, "[[combination]]")?,
            at,
        };
        if c.of.is_empty() || c.compare.equals.is_empty() {
            return Err(self.err(at, "[[combination]] needs non-empty `of` and `equals` tables"));
        }
        Ok(c)
    }

    fn quantity(&self, t: &toml_edit::Table) -> Result<Quantity, DiffError> {
        let at = self.table_at(t);
        let extra = ["name", "label", "target", "steady"];
        let formula = self.formula_in(t, "[[quantity]]", at, &extra)?;
        let name = self.string(t, "name", "[[quantity]]", at)?;
        let name_at = t.get("name").map_or(at, |i| self.item_at(i));
        let target = self.string(t, "target", "[[quantity]]", at)?;
        let target_at = t.get("target").map_or(at, |i| self.item_at(i));
        Ok(Quantity {
            name: Name { name, at: name_at },
            label: self.string(t, "label", "[[quantity]]", at)?,
            target: Name {
                name: target,
                at: target_at,
            },
            formula,
            steady: self.boolean(t, "steady", "[[quantity]]", true)?,
        })
    }
}

/// The largest published-model file read (1 MiB, as for parameter files):
/// the shipped ones are under 20 KiB.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

impl PublishedModel {
    /// Reads a file.
    pub fn from_path(path: &std::path::Path) -> Result<PublishedModel, DiffError> {
        use std::io::Read;
        let io = |message: String, kind: std::io::ErrorKind| DiffError::Io {
            path: path.display().to_string(),
            message,
            kind,
        };
        // Read at most one byte past the cap: `/dev/zero` costs nothing.
        let mut bytes = Vec::new();
        std::fs::File::open(path)
            .and_then(|f| f.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes))
            .map_err(|e| io(e.to_string(), e.kind()))?;
        if bytes.len() as u64 > MAX_FILE_BYTES {
            return Err(io(
                format!(
                    "larger than {} KiB (a published model is a few KiB)",
                    MAX_FILE_BYTES >> 10
                ),
                std::io::ErrorKind::InvalidData,
            ));
        }
        let text = String::from_utf8(bytes)
            .map_err(|e| io(format!("not UTF-8 text: {e}"), std::io::ErrorKind::InvalidData))?;
        PublishedModel::parse(&path.display().to_string(), text)
    }

    /// Parses the text of a file called `name`.
    pub fn parse(name: &str, text: String) -> Result<PublishedModel, DiffError> {
        let file = SourceFile {
            name: name.to_owned(),
            text,
        };
        let doc = ImDocument::parse(file.text.clone()).map_err(|e| {
            let at = e.span().map_or(0, |s| s.start);
            // toml_edit's message spans lines ("invalid table header\nexpected ..."):
            // one line, its parts joined.
            let lines: Vec<&str> = e
                .message()
                .lines()
                .map(str::trim)
                .filter(|l| !l.is_empty())
                .collect();
            let message = lines.join("; ");
            file.error(at, format!("not valid TOML: {message}"))
        })?;
        let r = Reader { file: &file };
        let root = doc.as_table();
        r.check_keys(root, TOP, "the file")?;
        let format = r.opt_text(root, "format", "")?;
        match &format {
            Some(f) if f.value == FORMAT => {}
            Some(f) => return Err(r.err(f.span.start, format!("format must be {FORMAT:?}"))),
            None => return Err(r.err(0, format!("the file needs `format = {FORMAT:?}`"))),
        }
        match root.get("version") {
            Some(v) if v.as_value().and_then(Value::as_integer) == Some(VERSION) => {}
            Some(v) => {
                return Err(r.err(
                    r.item_at(v),
                    format!("this whipple reads version {VERSION} of the format"),
                ))
            }
            None => return Err(r.err(0, format!("the file needs `version = {VERSION}`"))),
        }
        let model = PublishedModel {
            source: r.source(root.get("source"))?,
            model: r.model(root.get("model"))?,
            notation: r.notation(root.get("notation"))?,
            coordinates: r.entries(root.get("coordinates"), "[coordinates]")?,
            inputs: r.entries(root.get("inputs"), "[inputs]")?,
            parameters: r.parameters(root.get("parameters"))?,
            definitions: r.entries(root.get("definitions"), "[definitions]")?,
            ours: r.entries(root.get("ours"), "[ours]")?,
            coefficients: r.coefficients(root.get("coefficients"))?,
            equations: r
                .array(root.get("equation"), "equation")?
                .into_iter()
                .map(|t| r.equation(t))
                .collect::<Result<_, _>>()?,
            combinations: r
                .array(root.get("combination"), "combination")?
                .into_iter()
                .map(|t| r.combination(t))
                .collect::<Result<_, _>>()?,
            quantities: r
                .array(root.get("quantity"), "quantity")?
                .into_iter()
                .map(|t| r.quantity(t))
                .collect::<Result<_, _>>()?,
            file: file.clone(),
        };
        if model.equations.is_empty() && model.quantities.is_empty() {
            return Err(r.err(
                file.text.len(),
                "nothing to compare: the file has no [[equation]] and no [[quantity]] (is it cut short?)",
            ));
        }
        Ok(model)
    }
}
