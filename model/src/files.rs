//! Reading parameter files: TOML, JSON and BicycleParameters text, each
//! into the same list of entries with the line and column of every field.
//!
//! What a file may be is bounded before anything is parsed: at most
//! [`MAX_FILE_BYTES`] are read (a parameter file is a few hundred bytes, and
//! `/dev/zero` would otherwise be read until memory runs out), the text must
//! be UTF-8 (a leading byte-order mark is dropped), and every error message
//! quotes at most the first 100 characters of what it found. A key given
//! twice is an error in every format.

use crate::error::ParameterError;
pub use crate::error::Position;
use serde::de::{Deserialize, Deserializer, MapAccess, Visitor};
use std::collections::BTreeMap;
use std::fmt;
use std::io::Read;
use std::path::Path;

/// The largest parameter file read (1 MiB).
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// How many characters of a value or line an error message quotes.
const EXCERPT_CHARS: usize = 100;

/// The syntax of a parameter file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileFormat {
    /// TOML: `units`, `form` and one key per parameter.
    Toml,
    /// A JSON object with the same keys.
    Json,
    /// BicycleParameters' `name = value+/-uncertainty` lines (benchmark form, SI).
    BicycleParameters,
}

impl FileFormat {
    /// The format of `path` by its extension (any case), or else by its
    /// content: a JSON object starts with `{`, a BicycleParameters file has
    /// `+/-` in its values, anything else is read as TOML.
    pub fn detect(path: &Path, text: &str) -> FileFormat {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("json") => FileFormat::Json,
            Some("txt") => FileFormat::BicycleParameters,
            Some("toml") => FileFormat::Toml,
            _ if text.trim_start().starts_with('{') => FileFormat::Json,
            _ if text.lines().any(|l| uncomment(l).contains("+/-")) => FileFormat::BicycleParameters,
            _ => FileFormat::Toml,
        }
    }
}

/// Where a parameter set was read: the file, its format, and the position
/// of every key in it.
#[derive(Clone, Debug, PartialEq)]
pub struct Origin {
    /// The file name as given.
    pub file: String,
    /// Its syntax.
    pub format: FileFormat,
    /// The position of each key.
    pub positions: BTreeMap<String, Position>,
}

/// A value as a file gives it, before it is known what the key means.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Value {
    /// A number.
    Number(f64),
    /// A number literal beyond the range of `f64` (its text).
    OutOfRange(String),
    /// A string.
    Text(String),
    /// A boolean.
    Flag(bool),
    /// Anything else, by kind ("a table", "an array"...).
    Other(&'static str),
}

impl Value {
    /// What was found, for messages (strings quoted and cut at 100 characters).
    pub(crate) fn describe(&self) -> String {
        match self {
            Value::Number(x) => x.to_string(),
            Value::OutOfRange(s) => excerpt(s),
            Value::Text(s) if s.is_empty() => "nothing".to_owned(),
            Value::Text(s) => format!("the string {:?}", excerpt(s)),
            Value::Flag(b) => b.to_string(),
            Value::Other(kind) => (*kind).to_owned(),
        }
    }
}

/// One `key = value` of a file.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Entry {
    /// The key.
    pub name: String,
    /// Its value.
    pub value: Value,
    /// Where the key is.
    pub position: Position,
    /// The uncertainty the file gave with it (BicycleParameters text).
    pub uncertainty: Option<f64>,
}

/// A file's entries, in file order, every key once.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Document {
    /// The syntax it was read from.
    pub format: FileFormat,
    /// The entries.
    pub entries: Vec<Entry>,
}

/// At most the first 100 characters of `s`, marked when cut.
pub(crate) fn excerpt(s: &str) -> String {
    match s.char_indices().nth(EXCERPT_CHARS) {
        Some((i, _)) => format!("{}... ({} characters)", &s[..i], s.chars().count()),
        None => s.to_owned(),
    }
}

/// An error at `position` of `file`.
pub(crate) fn located(file: &str, position: Option<Position>, error: ParameterError) -> ParameterError {
    ParameterError::InFile {
        file: file.to_owned(),
        position,
        error: Box::new(error),
    }
}

fn syntax(file: &str, position: Option<Position>, message: impl Into<String>) -> ParameterError {
    located(
        file,
        position,
        ParameterError::Syntax {
            message: message.into(),
        },
    )
}

/// Reads `path` (at most [`MAX_FILE_BYTES`], UTF-8, byte-order mark dropped).
pub fn read_text(path: &Path) -> Result<String, ParameterError> {
    let name = path.display().to_string();
    let io = |e: std::io::Error| ParameterError::Io {
        path: name.clone(),
        message: e.to_string(),
        kind: e.kind(),
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(located(
            &name,
            None,
            ParameterError::TooLarge {
                limit: MAX_FILE_BYTES,
            },
        ));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        let good = e.utf8_error().valid_up_to();
        let text = String::from_utf8_lossy(&e.as_bytes()[..good]).into_owned();
        syntax(
            &name,
            Some(Position::of_offset(&text, good)),
            format!("not UTF-8 text (byte 0x{:02x})", e.as_bytes()[good]),
        )
    })?;
    Ok(strip_bom(&text).to_owned())
}

/// `text` without a leading UTF-8 byte-order mark.
pub(crate) fn strip_bom(text: &str) -> &str {
    text.strip_prefix('\u{feff}').unwrap_or(text)
}

/// Parses `text` in `format`; errors carry `file` and the position.
pub(crate) fn parse(text: &str, format: FileFormat, file: &str) -> Result<Document, ParameterError> {
    let text = strip_bom(text);
    let entries = match format {
        FileFormat::Toml => toml_entries(text, file)?,
        FileFormat::Json => json_entries(text, file)?,
        FileFormat::BicycleParameters => text_entries(text, file)?,
    };
    let mut first: BTreeMap<&str, Position> = BTreeMap::new();
    for e in &entries {
        if let Some(&p) = first.get(e.name.as_str()) {
            return Err(located(
                file,
                Some(e.position),
                ParameterError::Duplicate {
                    field: excerpt(&e.name),
                    first: p,
                },
            ));
        }
        first.insert(&e.name, e.position);
    }
    Ok(Document { format, entries })
}

/// The top-level entries of a TOML or JSON document in file order,
/// duplicates kept (so that they can be reported with both positions).
struct Entries<K, V>(Vec<(K, V)>);

impl<'de, K: Deserialize<'de>, V: Deserialize<'de>> Deserialize<'de> for Entries<K, V> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Collect<K, V>(std::marker::PhantomData<(K, V)>);
        impl<'de, K: Deserialize<'de>, V: Deserialize<'de>> Visitor<'de> for Collect<K, V> {
            type Value = Entries<K, V>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an object of parameters (`name: value` pairs)")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
                let mut out = Vec::new();
                while let Some(k) = map.next_key()? {
                    out.push((k, map.next_value()?));
                }
                Ok(Entries(out))
            }
        }
        d.deserialize_map(Collect(std::marker::PhantomData))
    }
}

fn one_line(message: &str) -> String {
    message.trim().replace('\n', "; ")
}

fn toml_entries(text: &str, file: &str) -> Result<Vec<Entry>, ParameterError> {
    type Spanned<T> = toml::Spanned<T>;
    let doc: Entries<Spanned<String>, Spanned<toml::Value>> = toml::from_str(text).map_err(|e| {
        let position = e.span().map(|s| Position::of_offset(text, s.start));
        let mut message = one_line(e.message());
        if let Some(p) = position {
            let line = text.lines().nth(p.line - 1).unwrap_or("");
            message += &format!(", at `{}`", excerpt(line.trim()));
            if line.contains("+/-") {
                message += " (a BicycleParameters `name = value+/-uncertainty` file? name it .txt)";
            }
        }
        syntax(file, position, message)
    })?;
    let mut out = Vec::new();
    for (k, v) in doc.0 {
        let position = Position::of_offset(text, k.span().start);
        if let (SIGMA, toml::Value::Table(t)) = (k.get_ref().as_str(), v.get_ref()) {
            out.extend(
                t.iter()
                    .map(|(name, s)| sigma_entry(name, toml_value(s.clone()), position)),
            );
            continue;
        }
        out.push(Entry {
            name: k.into_inner(),
            value: toml_value(v.into_inner()),
            position,
            uncertainty: None,
        });
    }
    Ok(out)
}

/// The key of the table (TOML) or object (JSON) of standard deviations.
pub(crate) const SIGMA: &str = "sigma";

/// An entry `sigma.<name>` for the standard deviation of `name`.
fn sigma_entry(name: &str, value: Value, position: Position) -> Entry {
    Entry {
        name: format!("{SIGMA}.{name}"),
        value,
        position,
        uncertainty: None,
    }
}

fn toml_value(v: toml::Value) -> Value {
    match v {
        toml::Value::Float(x) => Value::Number(x),
        toml::Value::Integer(i) => Value::Number(i as f64),
        toml::Value::String(s) => Value::Text(s),
        toml::Value::Boolean(b) => Value::Flag(b),
        toml::Value::Datetime(_) => Value::Other("a date"),
        toml::Value::Array(_) => Value::Other("an array"),
        toml::Value::Table(_) => Value::Other("a table"),
    }
}

fn json_entries(text: &str, file: &str) -> Result<Vec<Entry>, ParameterError> {
    let doc: Entries<String, &serde_json::value::RawValue> = serde_json::from_str(text).map_err(|e| {
        let position = (e.line() > 0).then_some(Position {
            line: e.line(),
            column: e.column(),
        });
        let full = e.to_string();
        let suffix = format!(" at line {} column {}", e.line(), e.column());
        syntax(
            file,
            position,
            one_line(full.strip_suffix(&suffix).unwrap_or(&full)),
        )
    })?;
    let mut out = Vec::new();
    for (name, raw) in doc.0 {
        // A raw value borrows the input, so its address gives its position.
        let offset = raw.get().as_ptr() as usize - text.as_ptr() as usize;
        let position = Position::of_offset(text, offset);
        if name == SIGMA {
            if let Ok(serde_json::Value::Object(o)) = serde_json::from_str(raw.get()) {
                out.extend(
                    o.into_iter()
                        .map(|(n, s)| sigma_entry(&n, json_value(Ok(s), ""), position)),
                );
                continue;
            }
        }
        out.push(Entry {
            name,
            value: json_value(serde_json::from_str(raw.get()), raw.get()),
            position,
            uncertainty: None,
        });
    }
    Ok(out)
}

/// A parsed JSON value (`raw` its text, for a number out of range).
fn json_value(parsed: Result<serde_json::Value, serde_json::Error>, raw: &str) -> Value {
    match parsed {
        Ok(serde_json::Value::Number(n)) => Value::Number(n.as_f64().unwrap_or(f64::NAN)),
        Ok(serde_json::Value::String(s)) => Value::Text(s),
        Ok(serde_json::Value::Bool(b)) => Value::Flag(b),
        Ok(serde_json::Value::Null) => Value::Other("null"),
        Ok(serde_json::Value::Array(_)) => Value::Other("an array"),
        Ok(serde_json::Value::Object(_)) => Value::Other("an object"),
        // The document parsed, so only a number's range, or the nesting of
        // an array or object deeper than serde_json's recursion limit, can
        // fail: its first character says which.
        Err(_) => match raw.trim_start().as_bytes().first() {
            Some(b'[') => Value::Other("an array"),
            Some(b'{') => Value::Other("an object"),
            _ => Value::OutOfRange(raw.to_owned()),
        },
    }
}

/// A line without its `#` comment.
fn uncomment(line: &str) -> &str {
    line.split('#').next().unwrap_or("")
}

/// A number as Rust reads it, except that a finite-looking literal that
/// overflows is out of range rather than infinite.
fn number(text: &str) -> Option<Value> {
    let x: f64 = text.parse().ok()?;
    let spelled_infinite = text
        .trim_start_matches(['+', '-'])
        .to_ascii_lowercase()
        .starts_with("inf");
    Some(if x.is_infinite() && !spelled_infinite {
        Value::OutOfRange(text.to_owned())
    } else {
        Value::Number(x)
    })
}

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn text_entries(text: &str, file: &str) -> Result<Vec<Entry>, ParameterError> {
    let mut entries = Vec::new();
    for (n, raw_line) in text.lines().enumerate() {
        let line = uncomment(raw_line);
        let Some(indent) = line.find(|c: char| !c.is_whitespace()) else {
            continue;
        };
        let position = Position {
            line: n + 1,
            column: line[..indent].chars().count() + 1,
        };
        let parsed = line.split_once('=').map(|(k, v)| (k.trim(), v.trim()));
        let Some((name, value)) = parsed.filter(|(k, _)| is_identifier(k)) else {
            return Err(syntax(
                file,
                Some(position),
                format!(
                    "expected `name = value` or `name = value+/-uncertainty`, found `{}`",
                    excerpt(line.trim())
                ),
            ));
        };
        let (value, uncertainty) = match value.split_once("+/-") {
            Some((v, u)) => (v.trim(), Some(u.trim())),
            None => (value, None),
        };
        if let Some(u) = uncertainty {
            if !number(u).is_some_and(|u| matches!(u, Value::Number(x) if x.is_finite())) {
                return Err(located(
                    file,
                    Some(position),
                    ParameterError::BadUncertainty {
                        field: excerpt(name),
                        found: excerpt(u),
                    },
                ));
            }
        }
        entries.push(Entry {
            name: name.to_owned(),
            value: number(value).unwrap_or_else(|| Value::Text(value.to_owned())),
            position,
            uncertainty: uncertainty.and_then(|u| u.parse().ok()),
        });
    }
    Ok(entries)
}
