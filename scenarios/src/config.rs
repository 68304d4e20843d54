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

use crate::{
    BasisKind, CONTROLLER_KINDS, ControllerSpec, DisturbanceTerm, InputUncertaintySpec, IntegratorSpec, MatrixSpec,
    ModelErrorSpec, NodesSpec, OBSERVER_KINDS, ObserverSpec, PlantSpec, ReferenceSpec, RegressorSpec, SWITCHING_KINDS,
    ScenarioError, ScenarioSpec, SwitchingSpec, controller_kind, observer_kind, switching_kind, validate,
};
use dobc_io::check_record_name;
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
///
/// Every key carries a trailing comment with its meaning and unit, and the
/// `kind` keys list the alternatives; comments do not change what the file
/// loads back to.
pub fn to_toml(spec: &ScenarioSpec) -> Result<String, ConfigError> {
    let plain = toml::to_string(spec).map_err(|e| ConfigError {
        line: None,
        key: None,
        message: format!("cannot write the scenario as TOML: {e}"),
    })?;
    Ok(annotate(&plain))
}

/// The comment block at the top of a dumped file.
const HEADER: &str = "\
# dobc scenario file. Run it with `dobc run --config FILE.toml`, check its
# claim with `dobc verify --config FILE.toml`. Units are SI (s, m, kg, rad);
# unknown keys and out-of-range values are refused with their key and line.
";

/// `(section, key, comment)`: the comment written after `key = …` in the
/// table `[section]` (array indices dropped; "" is the top level), for the
/// keys that name no enum variant ([`ENUM_KEYS`]) and are not an
/// observer's, a controller's or a switching law's (their registries hold
/// those: [`OBSERVER_KINDS`], [`CONTROLLER_KINDS`], [`SWITCHING_KINDS`]).
const COMMENTS: &[(&str, &str, &str)] = &[
    (
        "sampling",
        "period",
        "sample period Ts (s) of the sampled-data loop: observer and controller run once a sample, u held between; the plant is integrated by [integrator] in ceil(Ts/dt) substeps a sample",
    ),
    (
        "sampling",
        "u_max",
        "actuator magnitude limit |u| <= u_max (units of u); omit for none",
    ),
    (
        "sampling",
        "u_rate_max",
        "actuator rate limit |du/dt| <= u_rate_max (units of u per s); omit for none",
    ),
    (
        "sampling",
        "noise_std",
        "std. deviation of Gaussian noise on every measured state (units of x); 0 = none",
    ),
    (
        "sampling",
        "quantum",
        "measured x rounded to a multiple of this (units of x), after the noise; omit for none",
    ),
    (
        "sampling",
        "seed",
        "noise seed, 0 .. 2^63-1: the same seed gives the same run on every machine",
    ),
    (
        "sampling",
        "delay_samples",
        "0, or 1: the u computed at a sample is applied from the next one",
    ),
    ("", "name", "record file stem: the run writes DIR/NAME.csv"),
    ("", "description", "one line on what the scenario shows"),
    (
        "",
        "x0",
        "initial plant state x(0) = [x1, ..., xn] (pendulum: rad, rad/s; arm: q, dq/dt, d2q/dt2)",
    ),
    (
        "",
        "d_hat0",
        "initial disturbance estimate d_hat(0) (ignored without observer)",
    ),
    ("", "t_end", "horizon (s)"),
    ("plant", "gravity", "g (m/s^2)"),
    ("plant", "cart_mass", "cart mass m_c (kg)"),
    ("plant", "pole_mass", "pole mass m (kg)"),
    ("plant", "half_length", "half pole length l (m)"),
    ("plant", "alpha_sq", "alpha^2 (1/s^2)"),
    ("plant", "c1", "linear damping c1 (1/s)"),
    ("plant", "c2", "cubic damping c2 (s/rad^2)"),
    ("plant", "rotor_inertia", "motor rotor inertia J (kg m^2)"),
    ("plant", "link_mass", "link mass m (kg)"),
    ("plant", "load_mass", "load mass M0 at the tip (kg)"),
    ("plant", "link_length", "link length L0 (m)"),
    ("plant", "load_radius", "load radius R0 (m)"),
    ("plant", "viscous_friction", "joint viscous friction B0 (N m s/rad)"),
    ("plant", "inductance", "armature inductance L (H)"),
    ("plant", "resistance", "armature resistance R (Ohm)"),
    ("plant", "back_emf", "back-emf constant K_B (V s/rad)"),
    ("plant", "torque_constant", "torque constant K_tau (N m/A)"),
    ("truth.disturbance", "value", "d = value (units of the input)"),
    ("truth.disturbance", "slope", "d = slope t (units of the input per s)"),
    ("truth.disturbance", "amplitude", "amplitude (units of the input)"),
    ("truth.disturbance", "omega", "angular frequency (rad/s)"),
    ("truth.disturbance", "phase", "phase (rad)"),
    ("truth.model_error", "a", "Delta f2 = (a sin x1 + b cos x1) x2: a (1/s)"),
    ("truth.model_error", "b", "b (1/s)"),
    ("truth.model_error", "beta", "Delta f2 = beta sin x1: beta (1/s^2)"),
    (
        "truth.input_uncertainty",
        "a",
        "Delta u = a cos(t) x1^2 + b sin(t) x2^2: a",
    ),
    ("truth.input_uncertainty", "b", "b"),
    ("reference", "state", "constant x_d = [x1d, x2d]"),
    (
        "reference",
        "amplitude",
        "x1d = offset + amplitude sin(omega t + phase): amplitude",
    ),
    ("reference", "omega", "angular frequency (rad/s)"),
    ("reference", "phase", "phase (rad)"),
    ("reference", "offset", "offset"),
    ("integrator", "dt", "RK4 step (s)"),
    ("integrator", "atol", "absolute tolerance"),
    ("integrator", "rtol", "relative tolerance"),
    ("integrator", "h_initial", "first step (s)"),
    ("integrator", "h_min", "smallest step (s)"),
    ("integrator", "h_max", "largest step (s)"),
];

/// A key whose value names an enum variant (`kind = "…"`, `basis = "…"`):
/// its comment lists the names the parser accepts, each with its note.
struct EnumKey {
    /// The table (array indices dropped).
    section: &'static str,
    /// The key.
    key: &'static str,
    /// Text before the list ("" for none).
    prefix: &'static str,
    /// The names the parser accepts, in declaration order.
    accepted: fn() -> Vec<String>,
    /// The note after a name ("" for none).
    note: fn(&str) -> &'static str,
}

/// The note of `name` in a `(name, note)` table, "" if it has none.
fn note_in(table: &[(&str, &'static str)], name: &str) -> &'static str {
    table.iter().find(|(n, _)| *n == name).map_or("", |(_, note)| note)
}

fn no_note(_: &str) -> &'static str {
    ""
}

/// Every enum-valued key of a scenario file.
const ENUM_KEYS: &[EnumKey] = &[
    EnumKey {
        section: "plant",
        key: "kind",
        prefix: "",
        accepted: || accepted_names::<PlantSpec>(true),
        note: |n| {
            note_in(
                &[
                    ("pendulum", "(eq. 39)"),
                    ("gyro", "(eq. 41)"),
                    ("arm", "(3 states, method 6.1)"),
                ],
                n,
            )
        },
    },
    EnumKey {
        section: "truth.disturbance",
        key: "kind",
        prefix: "one term of d(t, x): ",
        accepted: || accepted_names::<DisturbanceTerm>(true),
        note: no_note,
    },
    EnumKey {
        section: "truth.model_error",
        key: "kind",
        prefix: "Delta f: ",
        accepted: || accepted_names::<ModelErrorSpec>(true),
        note: no_note,
    },
    EnumKey {
        section: "truth.input_uncertainty",
        key: "kind",
        prefix: "Delta u: ",
        accepted: || accepted_names::<InputUncertaintySpec>(true),
        note: no_note,
    },
    EnumKey {
        section: "observer",
        key: "kind",
        prefix: "",
        accepted: || accepted_names::<ObserverSpec>(true),
        note: |n| observer_kind(n).map_or("", |k| k.kind_note),
    },
    EnumKey {
        section: "controller",
        key: "kind",
        prefix: "",
        accepted: || accepted_names::<ControllerSpec>(true),
        note: |n| controller_kind(n).map_or("", |k| k.kind_note),
    },
    EnumKey {
        section: "controller.switching",
        key: "kind",
        prefix: "",
        accepted: || accepted_names::<SwitchingSpec>(true),
        note: |n| switching_kind(n).map_or("", |k| k.kind_note),
    },
    EnumKey {
        section: "controller.approximator",
        key: "basis",
        prefix: "",
        accepted: || accepted_names::<BasisKind>(false),
        note: |n| note_in(&[("gaussian", "(eq. 22)")], n),
    },
    EnumKey {
        section: "controller.approximator.nodes",
        key: "kind",
        prefix: "",
        accepted: || accepted_names::<NodesSpec>(true),
        note: no_note,
    },
    EnumKey {
        section: "controller.weight_law.gamma",
        key: "kind",
        prefix: "Gamma of eq. 26: ",
        accepted: || accepted_names::<MatrixSpec>(true),
        note: no_note,
    },
    EnumKey {
        section: "controller.bound_estimator.regressor",
        key: "kind",
        prefix: "psi(x) of eq. 28: ",
        accepted: || accepted_names::<RegressorSpec>(true),
        note: no_note,
    },
    EnumKey {
        section: "controller.bound_estimator.lambda",
        key: "kind",
        prefix: "Lambda of eq. 28: ",
        accepted: || accepted_names::<MatrixSpec>(true),
        note: no_note,
    },
    EnumKey {
        section: "reference",
        key: "kind",
        prefix: "x_d(t): ",
        accepted: || accepted_names::<ReferenceSpec>(true),
        note: no_note,
    },
    EnumKey {
        section: "integrator",
        key: "kind",
        prefix: "",
        accepted: || accepted_names::<IntegratorSpec>(true),
        note: |n| {
            note_in(
                &[
                    ("rk4", "(fixed step)"),
                    ("dormand-prince45", "(adaptive)"),
                    ("dop853", "(adaptive, 8th order)"),
                ],
                n,
            )
        },
    },
];

/// The variant names the parser accepts for `T`: read from its refusal of
/// a name no variant has (serde lists the expected ones), so that the list
/// is the parser's own. `tagged`: `T` is a table with `kind = "…"`;
/// otherwise a plain string.
fn accepted_names<T: serde::de::DeserializeOwned>(tagged: bool) -> Vec<String> {
    const PROBE: &str = "\u{1}";
    let value = if tagged {
        let mut t = toml::Table::new();
        t.insert("kind".into(), toml::Value::String(PROBE.into()));
        toml::Value::Table(t)
    } else {
        toml::Value::String(PROBE.into())
    };
    let message = match T::deserialize(value) {
        Ok(_) => return Vec::new(),
        Err(e) => e.to_string(),
    };
    // "unknown variant `\u{1}`, expected one of `a`, `b`" (or "`a` or `b`",
    // or "`a`"), maybe followed by where ("for key `kind`"): the
    // back-quoted names after "expected" while list separators join them.
    let Some((_, expected)) = message.split_once("expected") else {
        return Vec::new();
    };
    let mut names = Vec::new();
    let mut pieces = expected.split('`');
    let mut separator = pieces.next().unwrap_or_default();
    while let Some(name) = pieces.next() {
        if !names.is_empty() && !matches!(separator, ", " | " or " | ", or ") {
            break;
        }
        names.push(name.to_string());
        separator = pieces.next().unwrap_or_default();
    }
    names
}

/// The comment of an enum-valued key: its prefix, then every accepted
/// name, quoted, with its note.
fn enum_comment(e: &EnumKey) -> String {
    let names: Vec<String> = (e.accepted)()
        .iter()
        .map(|n| match (e.note)(n) {
            "" => format!("\"{n}\""),
            note => format!("\"{n}\" {note}"),
        })
        .collect();
    format!("{}{}", e.prefix, names.join(" | "))
}

/// The comment after `key` in table `section`: an enum-valued key's list,
/// an observer's, switching law's or controller's key comment from its
/// registry entry (a controller's sub-table keys by their dotted path
/// below `controller`), or [`COMMENTS`].
fn comment_for(section: &str, key: &str) -> Option<String> {
    if let Some(e) = ENUM_KEYS.iter().find(|e| e.section == section && e.key == key) {
        return Some(enum_comment(e));
    }
    if section == "observer" {
        return registered(OBSERVER_KINDS.iter().flat_map(|k| k.keys), key);
    }
    if section == "controller.switching" {
        return registered(SWITCHING_KINDS.iter().flat_map(|k| k.keys), key);
    }
    if section == "controller" {
        return registered(CONTROLLER_KINDS.iter().flat_map(|k| k.keys), key);
    }
    if let Some(below) = section.strip_prefix("controller.") {
        let path = format!("{below}.{key}");
        return registered(CONTROLLER_KINDS.iter().flat_map(|k| k.keys), &path);
    }
    COMMENTS
        .iter()
        .find(|(s, k, _)| *s == section && *k == key)
        .map(|(_, _, c)| c.to_string())
}

/// The comment of `key` among a registry's `(key, comment)` pairs (the
/// first entry that has it; the registries' tests check that every entry
/// with a shared key gives it the same comment).
fn registered<'a>(mut keys: impl Iterator<Item = &'a (&'static str, &'static str)>, key: &str) -> Option<String> {
    keys.find(|(k, _)| *k == key).map(|(_, c)| c.to_string())
}

/// Adds [`HEADER`] and the comments ([`comment_for`]) to a TOML text
/// written by `toml`.
fn annotate(plain: &str) -> String {
    let mut out = String::with_capacity(plain.len() * 2);
    out.push_str(HEADER);
    out.push('\n');
    let mut section = String::new();
    let mut in_array = 0i32;
    for line in plain.lines() {
        let trimmed = line.trim();
        if in_array == 0 && trimmed.starts_with('[') && !trimmed.contains('=') {
            section = trimmed.trim_matches(|c| c == '[' || c == ']').to_string();
            out.push_str(line);
            out.push('\n');
            continue;
        }
        let key = (in_array == 0)
            .then(|| trimmed.split_once(" = ").map(|(k, _)| k))
            .flatten();
        out.push_str(line);
        if let Some(comment) = key.and_then(|k| comment_for(&section, k)) {
            out.push_str("  # ");
            out.push_str(&comment);
        }
        out.push('\n');
        // A value spread over several lines (an array of arrays) is not
        // annotated inside.
        in_array += bracket_balance(line);
    }
    out
}

/// Opening minus closing brackets of `line` outside strings.
fn bracket_balance(line: &str) -> i32 {
    let mut balance = 0;
    let mut quote = None;
    let mut escaped = false;
    for c in line.chars() {
        match quote {
            Some(q) => {
                if escaped {
                    escaped = false;
                } else if c == '\\' && q == '"' {
                    escaped = true;
                } else if c == q {
                    quote = None;
                }
            }
            None => match c {
                '"' | '\'' => quote = Some(c),
                '[' => balance += 1,
                ']' => balance -= 1,
                '#' => break,
                _ => {}
            },
        }
    }
    balance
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
    match check_record_name(&spec.name)
        .map_err(ScenarioError::from)
        .and_then(|()| validate(&spec))
    {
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
    // Every key of the document with its range, read once for the searches below.
    let mut all = Vec::new();
    flatten(doc.get_ref(), &[], &mut all);
    let mut path = path_at(&all, &span);
    // A missing field is missing from a table: a path that ends at a plain
    // value (the first key of the file, for a field missing at the top)
    // names where the report points, not the table that lacks the field.
    if message.starts_with("missing field `") {
        while !path.is_empty() && !all.iter().any(|(p, _)| p.len() > path.len() && p.starts_with(&path)) {
            path.pop();
        }
    }
    let mut at = span;
    // A message naming a field (`unknown field `x``, `missing field `x``)
    // completes the path. An internally tagged section reports it at the
    // section (even at an enclosing one): find the field itself below it.
    if let Some(field) = quoted_field(&message)
        && path.last().map(String::as_str) != Some(field)
    {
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
    // A type error inside an internally tagged section is reported at the
    // section too: find the value the message quotes below it.
    else if let Some((p, r)) = mistyped_value_below(text, all, &path, &message) {
        path = p;
        at = r;
    }
    ConfigError {
        line: Some(line_of(text, at.start)),
        key: (!path.is_empty()).then(|| join_path(&path)),
        message,
    }
}

/// For `invalid type: string "1.0", expected f64` (or `invalid value: …`)
/// reported at the section `path`: the key below it (among `all`, the
/// document's [`flatten`]ed keys) whose value is the one quoted — its
/// source text, or (when none is quoted) its kind.
fn mistyped_value_below(
    text: &str,
    all: Vec<(Vec<String>, Range<usize>)>,
    path: &[String],
    message: &str,
) -> Option<(Vec<String>, Range<usize>)> {
    let rest = message
        .strip_prefix("invalid type: ")
        .or_else(|| message.strip_prefix("invalid value: "))?;
    let what = rest.split(", expected").next()?;
    // `string "1.0"`, `integer `-1``, `boolean `true``, `floating point `1.5``,
    // or a bare kind (`sequence`, `map`).
    let literal = what.find(['"', '`']).map(|i| what[i..].trim_matches('`').to_string());
    let kind = what.split([' ', '`', '"']).next().unwrap_or_default();
    let below: Vec<(Vec<String>, Range<usize>)> = all
        .into_iter()
        .filter(|(p, _)| p.len() > path.len() && p.starts_with(path))
        .filter(|(p, _)| !p.last().is_some_and(|l| l.starts_with('[')))
        .collect();
    let value_text = |r: &Range<usize>| {
        let raw = text.get(r.clone()).unwrap_or_default();
        raw.split_once('=').map(|(_, v)| v.trim()).unwrap_or(raw).to_string()
    };
    let by_literal = literal.as_ref().and_then(|lit| {
        below
            .iter()
            .find(|(_, r)| &value_text(r) == lit || value_text(r).trim_matches('\'') == lit.trim_matches('"'))
    });
    let by_kind = || {
        below.iter().find(|(_, r)| {
            let v = value_text(r);
            match kind {
                "string" => v.starts_with('"') || v.starts_with('\''),
                "boolean" => v == "true" || v == "false",
                "sequence" => v.starts_with('['),
                "map" => v.starts_with('{'),
                _ => false,
            }
        })
    };
    by_literal.or_else(by_kind).cloned()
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

/// The dotted path of the smallest key-and-value range among `all` (the
/// document's [`flatten`]ed keys) that contains `span` (the deepest, on a
/// tie); empty when none does.
fn path_at(all: &[(Vec<String>, Range<usize>)], span: &Range<usize>) -> Vec<String> {
    all.iter()
        .filter(|(_, r)| r.start <= span.start && span.end <= r.end.max(r.start + 1))
        .min_by_key(|(p, r)| (r.end - r.start, usize::MAX - p.len()))
        .map(|(p, _)| p.clone())
        .unwrap_or_default()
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

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    /// The quoted names of an enum key's comment.
    fn listed(comment: &str) -> Vec<String> {
        comment.split('"').skip(1).step_by(2).map(str::to_string).collect()
    }

    #[test]
    fn every_enum_key_lists_exactly_what_the_parser_accepts() {
        for e in ENUM_KEYS {
            let accepted = (e.accepted)();
            assert!(!accepted.is_empty(), "{}.{}: no names read", e.section, e.key);
            assert_eq!(listed(&enum_comment(e)), accepted, "{}.{}", e.section, e.key);
        }
        // The integrator's list of issue 22: dop853 was left out.
        let integrator = ENUM_KEYS.iter().find(|e| e.section == "integrator").unwrap();
        assert_eq!(
            enum_comment(integrator),
            "\"rk4\" (fixed step) | \"dormand-prince45\" (adaptive) | \"dop853\" (adaptive, 8th order)"
        );
    }

    #[test]
    fn the_names_read_from_the_parser_are_the_ones_it_accepts() {
        // Each listed name passes the variant check: what fails next is a
        // missing field (or nothing), never an unknown variant.
        for e in ENUM_KEYS {
            for name in (e.accepted)() {
                let text = if e.key == "kind" {
                    format!("kind = {name:?}")
                } else {
                    format!("{} = {name:?}", e.key)
                };
                let refused = match e.section {
                    "plant" => toml::from_str::<PlantSpec>(&text).err(),
                    "observer" => toml::from_str::<ObserverSpec>(&text).err(),
                    "integrator" => toml::from_str::<IntegratorSpec>(&text).err(),
                    _ => None,
                };
                if let Some(err) = refused {
                    assert!(!err.to_string().contains("unknown variant"), "{name}: {err}");
                }
            }
        }
    }

    #[test]
    fn every_note_belongs_to_an_accepted_name() {
        // A note table naming a variant that no longer exists would be a
        // silent stale entry: every noted name is among the accepted ones.
        let noted = [
            ("plant", &["pendulum", "gyro", "arm"][..]),
            ("controller.approximator", &["gaussian"]),
            ("integrator", &["rk4", "dormand-prince45", "dop853"]),
        ];
        for (section, names) in noted {
            let e = ENUM_KEYS.iter().find(|e| e.section == section).unwrap();
            let accepted = (e.accepted)();
            for n in names {
                assert!(accepted.iter().any(|a| a == n), "{section}: {n}");
                assert!(!(e.note)(n).is_empty(), "{section}: {n}");
            }
        }
    }

    #[test]
    fn the_observer_kinds_are_the_parsers_and_the_registrys_alike() {
        let accepted = accepted_names::<ObserverSpec>(true);
        let mut registry: Vec<String> = OBSERVER_KINDS.iter().map(|k| k.name.to_string()).collect();
        let mut parser = accepted.clone();
        registry.sort();
        parser.sort();
        assert_eq!(registry, parser);
    }

    /// The registry's names and the parser's for the tagged enum `T`, both
    /// sorted.
    fn both_sorted<T: serde::de::DeserializeOwned>(registry: impl Iterator<Item = &'static str>) -> [Vec<String>; 2] {
        let mut registry: Vec<String> = registry.map(str::to_string).collect();
        let mut parser = accepted_names::<T>(true);
        registry.sort();
        parser.sort();
        [registry, parser]
    }

    #[test]
    fn the_controller_and_switching_kinds_are_the_parsers_and_the_registrys_alike() {
        let [registry, parser] = both_sorted::<ControllerSpec>(CONTROLLER_KINDS.iter().map(|k| k.name));
        assert_eq!(registry, parser);
        let [registry, parser] = both_sorted::<SwitchingSpec>(SWITCHING_KINDS.iter().map(|k| k.name));
        assert_eq!(registry, parser);
        // The notes of the dumped `kind` comments are the registries'.
        let comment = |section: &str| enum_comment(ENUM_KEYS.iter().find(|e| e.section == section).unwrap());
        assert!(comment("controller").contains("\"smc\" (eq. 14)"));
        assert!(comment("controller").contains("\"adaptive\" (eq. 25)"));
        assert!(comment("controller.switching").contains("\"saturation\" (eq. 40)"));
    }

    #[test]
    fn an_unknown_controller_or_switching_kind_names_every_registered_kind() {
        let text = to_toml(&crate::canonical("pendulum-sat").unwrap()).unwrap();
        let cases: [(&str, &str, Vec<&str>); 2] = [
            (
                "kind = \"smc\"",
                "kind = \"pidd\"",
                CONTROLLER_KINDS.iter().map(|k| k.name).collect(),
            ),
            (
                "kind = \"saturation\"",
                "kind = \"satur\"",
                SWITCHING_KINDS.iter().map(|k| k.name).collect(),
            ),
        ];
        for (from, to, names) in cases {
            let bad = text.replacen(from, to, 1);
            assert_ne!(bad, text);
            let err = from_toml(&bad).unwrap_err();
            assert!(err.message.contains("unknown variant"), "{err}");
            for n in names {
                assert!(err.message.contains(&format!("`{n}`")), "{n}: {err}");
            }
        }
    }

    #[test]
    fn controller_and_switching_keys_are_commented_from_the_registries() {
        for k in CONTROLLER_KINDS {
            for (path, comment) in k.keys {
                // `weight_law.gamma.scale` is `scale` in `[controller.weight_law.gamma]`.
                let (section, key) = match path.rsplit_once('.') {
                    Some((below, key)) => (format!("controller.{below}"), key),
                    None => ("controller".to_string(), *path),
                };
                assert_eq!(
                    comment_for(&section, key).as_deref(),
                    Some(*comment),
                    "{}: {path}",
                    k.name
                );
            }
        }
        for k in SWITCHING_KINDS {
            for (key, comment) in k.keys {
                assert_eq!(
                    comment_for("controller.switching", key).as_deref(),
                    Some(*comment),
                    "{}",
                    k.name
                );
            }
        }
        // The adaptive scenario writes every kind of sub-table: each of its
        // value lines carries a comment.
        let text = to_toml(&crate::canonical("pendulum-adaptive").unwrap()).unwrap();
        let mut section = String::new();
        for line in text.lines() {
            if line.starts_with('[') {
                section = line.trim_matches(|c| c == '[' || c == ']').to_string();
            } else if section.starts_with("controller") && line.contains(" = ") && !line.starts_with('#') {
                assert!(line.contains("  # "), "[{section}] {line}");
            }
        }
    }

    #[test]
    fn an_unknown_observer_kind_names_every_registered_kind() {
        let text = to_toml(&crate::canonical("pendulum-sat").unwrap()).unwrap();
        let bad = text.replacen("kind = \"ndo\"", "kind = \"luenberger\"", 1);
        assert_ne!(bad, text);
        let err = from_toml(&bad).unwrap_err();
        assert!(err.message.contains("unknown variant `luenberger`"), "{err}");
        for k in OBSERVER_KINDS {
            assert!(err.message.contains(&format!("`{}`", k.name)), "{}: {err}", k.name);
        }
    }

    #[test]
    fn observer_keys_are_commented_from_the_registry() {
        for k in OBSERVER_KINDS {
            for (key, comment) in k.keys {
                assert_eq!(comment_for("observer", key).as_deref(), Some(*comment), "{}", k.name);
            }
        }
        let mut spec = crate::canonical("pendulum-tracking").unwrap();
        spec.observer = ObserverSpec::Ude { time_constant: 0.5 };
        let text = to_toml(&spec).unwrap();
        assert!(
            text.contains("kind = \"ude\"  # \"none\" | \"ndo\" (eqs. 9-12, p(x) = l . x) |"),
            "{text}"
        );
        assert!(
            text.contains("time_constant = 0.5  # UDE filter time constant"),
            "{text}"
        );
        assert_eq!(from_toml(&text).unwrap(), spec);
    }
}
