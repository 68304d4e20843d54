//! Scenario files: a [`ScenarioSpec`] written as TOML, and read back.
//!
//! [`to_toml`] writes a spec in the layout a user edits (one table per
//! section, `kind = "…"` naming the variant); [`from_toml`] reads it back,
//! rejects unknown keys and bad values, and names the offending key and the
//! line it is on. `from_toml(&to_toml(&s)?)? == s` for every spec, so a
//! dumped canonical scenario loads back to the identical run.
//!
//! ```
//! use dobc_scenarios::{canonical, from_toml, to_toml};
//! let spec = canonical("pendulum-sat").unwrap();
//! let text = to_toml(&spec).unwrap();
//! assert_eq!(from_toml(&text).unwrap(), spec);
//!
//! let bad = text.replace("eta = 1.0", "eta = 1.0\netaa = 2.0");
//! let err = from_toml(&bad).unwrap_err();
//! assert_eq!(err.key.as_deref(), Some("controller.etaa"));
//! assert!(err.line.is_some());
//! ```

use crate::{ScenarioError, ScenarioSpec, validate};
use std::ops::Range;
use thiserror::Error;
use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// Why a scenario file was rejected: what is wrong, at which key, on which
/// line (1-based) of the file.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{}", self.describe())]
pub struct ConfigError {
    /// 1-based line of the offending key or value, when known.
    pub line: Option<usize>,
    /// Dotted path of the offending key (`controller.eta`,
    /// `truth.disturbance[0].amplitude`), when known.
    pub key: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl ConfigError {
    fn describe(&self) -> String {
        let mut s = String::new();
        if let Some(line) = self.line {
            s.push_str(&format!("line {line}: "));
        }
        if let Some(key) = &self.key {
            s.push_str(&format!("key `{key}`: "));
        }
        s.push_str(&self.message);
        s
    }
}

/// Writes `spec` as a TOML scenario file.
///
/// Numbers are written in Rust's shortest round-trip form, so reading the
/// file back gives the identical spec.
pub fn to_toml(spec: &ScenarioSpec) -> Result<String, ConfigError> {
    toml::to_string(spec).map_err(|e| ConfigError {
        line: None,
        key: None,
        message: format!("cannot write the scenario as TOML: {e}"),
    })
}

/// Reads a TOML scenario file and checks every value (as the runner would),
/// naming the key and line of the first problem.
pub fn from_toml(text: &str) -> Result<ScenarioSpec, ConfigError> {
    let doc = DeTable::parse(text).map_err(|e| ConfigError {
        line: e.span().map(|s| line_of(text, s.start)),
        key: None,
        message: e.message().to_string(),
    })?;
    let spec: ScenarioSpec = toml::from_str(text).map_err(|e| serde_error(text, &doc, &e))?;
    match validate(&spec) {
        Ok(()) => Ok(spec),
        Err(ScenarioError::Invalid { key, message }) => Err(ConfigError {
            line: span_of_key(doc.get_ref(), &key, false).map(|s| line_of(text, s.start)),
            key: Some(key),
            message,
        }),
        Err(e) => Err(ConfigError {
            line: None,
            key: None,
            message: e.to_string(),
        }),
    }
}

/// Reads and checks the scenario file at `path` (see [`from_toml`]).
pub fn load_toml_file(path: &std::path::Path) -> Result<ScenarioSpec, ConfigError> {
    let text = std::fs::read_to_string(path).map_err(|e| ConfigError {
        line: None,
        key: None,
        message: format!("cannot read {}: {e}", path.display()),
    })?;
    from_toml(&text)
}

/// 1-based line of byte `offset` in `text`.
fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end].iter().filter(|&&b| b == b'\n').count() + 1
}

/// A deserialisation error, with the dotted path of the key it points at
/// (and the unknown or missing field the message names).
fn serde_error(text: &str, doc: &Spanned<DeTable<'_>>, e: &toml::de::Error) -> ConfigError {
    let message = e.message().to_string();
    let Some(span) = e.span() else {
        return ConfigError {
            line: None,
            key: None,
            message,
        };
    };
    let mut path = Vec::new();
    path_at(doc.get_ref(), &span, &mut path);
    let mut at = span;
    // A message naming a field (`unknown field `x``, `missing field `x``)
    // completes the path. An internally tagged section reports it at the
    // section (even at an enclosing one): find the field itself below it.
    if let Some(field) = quoted_field(&message)
        && path.last().map(String::as_str) != Some(field)
    {
        let mut all = Vec::new();
        flatten(doc.get_ref(), &[], &mut all);
        let below = all
            .into_iter()
            .find(|(p, _)| p.len() > path.len() && p.starts_with(&path) && p.last().map(String::as_str) == Some(field));
        match below {
            Some((p, r)) => {
                path = p;
                at = r;
            }
            None => path.push(field.to_string()),
        }
    }
    ConfigError {
        line: Some(line_of(text, at.start)),
        key: (!path.is_empty()).then(|| join_path(&path)),
        message,
    }
}

/// The field named by a serde message `unknown field `x`…` or `missing field `x``.
fn quoted_field(message: &str) -> Option<&str> {
    let rest = message
        .strip_prefix("unknown field `")
        .or_else(|| message.strip_prefix("missing field `"))?;
    rest.split('`').next()
}

fn join_path(path: &[String]) -> String {
    let mut s = String::new();
    for p in path {
        if !s.is_empty() && !p.starts_with('[') {
            s.push('.');
        }
        s.push_str(p);
    }
    s
}

/// Every key in the document with its dotted path and the range from the
/// start of the key to the end of its value.
fn flatten(table: &DeTable<'_>, prefix: &[String], out: &mut Vec<(Vec<String>, Range<usize>)>) {
    for (key, value) in table.iter() {
        let mut path = prefix.to_vec();
        path.push(key.get_ref().to_string());
        let (k, v) = (key.span(), value.span());
        out.push((path.clone(), k.start.min(v.start)..k.end.max(v.end)));
        flatten_value(value, &path, out);
    }
}

fn flatten_value(value: &Spanned<DeValue<'_>>, path: &[String], out: &mut Vec<(Vec<String>, Range<usize>)>) {
    match value.get_ref() {
        DeValue::Table(t) => flatten(t, path, out),
        DeValue::Array(items) => {
            for (i, item) in items.iter().enumerate() {
                let mut p = path.to_vec();
                p.push(format!("[{i}]"));
                out.push((p.clone(), item.span()));
                flatten_value(item, &p, out);
            }
        }
        _ => {}
    }
}

/// The dotted path of the smallest key-and-value range of the document that
/// contains `span` (the deepest, on a tie).
fn path_at(table: &DeTable<'_>, span: &Range<usize>, path: &mut Vec<String>) {
    let mut all = Vec::new();
    flatten(table, &[], &mut all);
    let best = all
        .into_iter()
        .filter(|(_, r)| r.start <= span.start && span.end <= r.end.max(r.start + 1))
        .min_by_key(|(p, r)| (r.end - r.start, usize::MAX - p.len()));
    if let Some((p, _)) = best {
        *path = p;
    }
}

/// The span of the value at dotted `key` (`a.b[0].c`), or (unless `exact`)
/// of the deepest part of it that exists. An index into an array of tables
/// is 0-based; an index into an array of numbers resolves to the array.
fn span_of_key(root: &DeTable<'_>, key: &str, exact: bool) -> Option<Range<usize>> {
    let mut table = Some(root);
    let mut best = None;
    for segment in key.split('.') {
        let (name, index) = match segment.split_once('[') {
            Some((n, rest)) => (n, rest.trim_end_matches(']').parse::<usize>().ok()),
            None => (segment, None),
        };
        let found = table.and_then(|t| t.iter().find(|(k, _)| k.get_ref() == name));
        let Some((k, v)) = found else {
            return if exact { None } else { best };
        };
        best = Some(if matches!(v.get_ref(), DeValue::Table(_)) {
            k.span()
        } else {
            v.span()
        });
        table = None;
        match (v.get_ref(), index) {
            (DeValue::Table(inner), None) => table = Some(inner),
            (DeValue::Array(items), Some(i)) => {
                if let Some(item) = items.get(i)
                    && let DeValue::Table(inner) = item.get_ref()
                {
                    best = Some(item.span());
                    table = Some(inner);
                }
            }
            _ => {}
        }
    }
    best
}
