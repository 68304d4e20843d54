//! Setting one number of a scenario by its dotted TOML path ([`SpecEditor`]).

use crate::{ScenarioError, ScenarioSpec, validate};
use toml::Value;

/// One segment of a dotted path: a table key or an array index.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Segment {
    Key(String),
    Index(usize),
}

/// Splits `a.b[0].c` into its segments, refusing malformed paths.
fn parse_path(key: &str) -> Result<Vec<Segment>, ScenarioError> {
    let bad =
        |why: &str| ScenarioError::invalid(key, format!("not a key path ({why}); e.g. `controller.eta`, `x0[0]`"));
    if key.is_empty() {
        return Err(bad("empty"));
    }
    let mut out = Vec::new();
    for part in key.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if name.is_empty() && (out.is_empty() || rest.is_empty()) {
            return Err(bad("an empty segment"));
        }
        if !name.is_empty() {
            if !name
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
            {
                return Err(bad("a key has characters other than letters, digits, `_` and `-`"));
            }
            out.push(Segment::Key(name.to_string()));
        }
        while !rest.is_empty() {
            let Some(close) = rest.find(']') else {
                return Err(bad("an unclosed `[`"));
            };
            let index = rest[1..close]
                .parse::<usize>()
                .map_err(|_| bad("an index that is not a whole number >= 0"))?;
            out.push(Segment::Index(index));
            rest = &rest[close + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return Err(bad("text after `]`"));
            }
        }
    }
    Ok(out)
}

/// Sets numbers of a scenario at dotted TOML paths.
///
/// Every key of a scenario file has a dotted path — the one
/// [`crate::ConfigError`] names: `controller.eta`, `x0[0]`,
/// `truth.disturbance[1].amplitude`, `integrator.dt`. A [`SpecEditor`]
/// sets numbers at such paths and gives back the checked
/// [`ScenarioSpec`], without knowing the keys in advance: it edits the
/// scenario's TOML tree, then reads it back through the same serde
/// definitions a scenario file goes through. So a key added to the spec
/// later (a sample period, a noise level) can be set the day it exists.
///
/// ```
/// use dobc_scenarios::{SpecEditor, canonical};
/// let base = canonical("pendulum-sat").unwrap();
/// let editor = SpecEditor::new(&base).unwrap();
/// assert_eq!(editor.number_at("x0[0]").unwrap(), 0.2);
/// let spec = editor.with_values(&[("x0[0]", -0.5), ("controller.eta", 2.0)]).unwrap();
/// assert_eq!(spec.x0, vec![-0.5, 0.1]);
/// // An unknown key, a key that is not a number, or a value out of bounds
/// // is an error naming the key.
/// assert!(editor.with_values(&[("controller.etaa", 1.0)]).is_err());
/// assert!(editor.with_values(&[("controller.kind", 1.0)]).is_err());
/// assert!(editor.with_values(&[("controller.eta", -1.0)]).is_err());
/// ```
#[derive(Debug, Clone)]
pub struct SpecEditor {
    base: Value,
}

impl SpecEditor {
    /// An editor starting from `spec`.
    pub fn new(spec: &ScenarioSpec) -> Result<Self, ScenarioError> {
        let base = Value::try_from(spec)
            .map_err(|e| ScenarioError::invalid("scenario", format!("cannot be written as TOML: {e}")))?;
        Ok(Self { base })
    }

    /// Whether the value at `key` in the starting scenario is a whole number
    /// (a count, a seed: set only to whole values). `false` for an absent key.
    pub fn is_whole_number(&self, key: &str) -> bool {
        let Ok(path) = parse_path(key) else { return false };
        let mut v = &self.base;
        for seg in &path {
            let next = match (seg, v) {
                (Segment::Key(k), Value::Table(t)) => t.get(k),
                (Segment::Index(i), Value::Array(a)) => a.get(*i),
                _ => None,
            };
            match next {
                Some(n) => v = n,
                None => return false,
            }
        }
        matches!(v, Value::Integer(_))
    }

    /// The number at `key` in the starting scenario (an error if the key is
    /// absent or not a number).
    pub fn number_at(&self, key: &str) -> Result<f64, ScenarioError> {
        let path = parse_path(key)?;
        let mut v = &self.base;
        for (depth, seg) in path.iter().enumerate() {
            let next = match (seg, v) {
                (Segment::Key(k), Value::Table(t)) => t.get(k),
                (Segment::Index(i), Value::Array(a)) => a.get(*i),
                _ => None,
            };
            v = next.ok_or_else(|| missing(key, &path[..=depth]))?;
        }
        match v {
            Value::Float(x) => Ok(*x),
            Value::Integer(i) => Ok(*i as f64),
            other => Err(not_a_number(key, other)),
        }
    }

    /// The starting scenario with the number at each `(key, value)` set,
    /// read back and checked as a scenario file is
    /// ([`crate::validate`]).
    ///
    /// A key whose table exists but which is absent (an optional key left
    /// out) is added; absent tables on the way are created. Whether the
    /// result is a scenario is then up to the scenario's own definition: an
    /// unknown key, a whole-number key given a fraction, or a value out of
    /// bounds is an error naming the key.
    pub fn with_values(&self, values: &[(&str, f64)]) -> Result<ScenarioSpec, ScenarioError> {
        let mut doc = self.base.clone();
        for &(key, value) in values {
            set(&mut doc, key, value)?;
        }
        let keys = values.iter().map(|(k, _)| *k).collect::<Vec<_>>().join(", ");
        let spec: ScenarioSpec = doc.try_into().map_err(|e: toml::de::Error| {
            ScenarioError::invalid(
                keys.clone(),
                format!("not a scenario with this key set: {}", e.message()),
            )
        })?;
        validate(&spec)?;
        Ok(spec)
    }
}

fn missing(key: &str, upto: &[Segment]) -> ScenarioError {
    ScenarioError::invalid(key, format!("the scenario has no `{}`", join(upto)))
}

fn not_a_number(key: &str, v: &Value) -> ScenarioError {
    ScenarioError::invalid(key, format!("is a {}, not a number", v.type_str()))
}

fn join(path: &[Segment]) -> String {
    let mut s = String::new();
    for seg in path {
        match seg {
            Segment::Key(k) => {
                if !s.is_empty() {
                    s.push('.');
                }
                s.push_str(k);
            }
            Segment::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

/// Sets the number at `key` in `doc`.
fn set(doc: &mut Value, key: &str, value: f64) -> Result<(), ScenarioError> {
    if !value.is_finite() {
        return Err(ScenarioError::invalid(key, format!("{value} is not finite")));
    }
    let path = parse_path(key)?;
    let mut v = doc;
    for (depth, seg) in path.iter().enumerate() {
        let last = depth + 1 == path.len();
        v = match (seg, v) {
            (Segment::Key(k), Value::Table(t)) => {
                if !t.contains_key(k) {
                    // An absent optional key or section: add it, and let the
                    // scenario's definition say whether it exists.
                    let fresh = if last {
                        Value::Float(value)
                    } else if matches!(path[depth + 1], Segment::Index(_)) {
                        return Err(missing(key, &path[..=depth]));
                    } else {
                        Value::Table(toml::Table::new())
                    };
                    t.insert(k.clone(), fresh);
                }
                match t.get_mut(k) {
                    Some(next) => next,
                    // Inserted just above when absent.
                    None => return Err(missing(key, &path[..=depth])),
                }
            }
            (Segment::Index(i), Value::Array(a)) => {
                let len = a.len();
                match a.get_mut(*i) {
                    Some(next) => next,
                    None => {
                        return Err(ScenarioError::invalid(
                            key,
                            format!("`{}` has {len} entries (indices from 0)", join(&path[..depth])),
                        ));
                    }
                }
            }
            (_, other) => {
                return Err(ScenarioError::invalid(
                    key,
                    format!("`{}` is a {}", join(&path[..depth]), other.type_str()),
                ));
            }
        };
    }
    match v {
        Value::Float(x) => *x = value,
        Value::Integer(_) => {
            if value.fract() != 0.0 || value.abs() > 9.007_199_254_740_992e15 {
                return Err(ScenarioError::invalid(
                    key,
                    format!("is a whole number; {value} is not one"),
                ));
            }
            *v = Value::Integer(value as i64);
        }
        other => return Err(not_a_number(key, other)),
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{DisturbanceTerm, canonical};

    fn editor(name: &str) -> SpecEditor {
        let Some(spec) = canonical(name) else {
            panic!("{name} is canonical")
        };
        match SpecEditor::new(&spec) {
            Ok(e) => e,
            Err(e) => panic!("{e}"),
        }
    }

    fn message(r: Result<ScenarioSpec, ScenarioError>) -> String {
        match r {
            Ok(s) => panic!("accepted: {s:?}"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn paths_reach_arrays_tables_and_tagged_sections() -> Result<(), ScenarioError> {
        let e = editor("pendulum-tracking");
        let s = e.with_values(&[
            ("x0[1]", 0.25),
            ("truth.disturbance[1].amplitude", 0.7),
            ("plant.pole_mass", 0.2),
            ("integrator.dt", 2e-3),
        ])?;
        assert_eq!(s.x0, vec![0.0, 0.25]);
        assert_eq!(
            s.truth.disturbance[1],
            DisturbanceTerm::Sinusoid {
                amplitude: 0.7,
                omega: 2.0,
                phase: 0.0
            }
        );
        assert_eq!(e.number_at("plant.pole_mass")?, 0.1);
        assert_eq!(e.number_at("truth.disturbance[0].value")?, 0.5);
        Ok(())
    }

    #[test]
    fn an_absent_optional_key_is_added_and_checked() -> Result<(), ScenarioError> {
        let e = editor("pendulum-adaptive");
        let s = e.with_values(&[("controller.weight_law.leakage", 0.01)])?;
        let crate::ControllerSpec::Adaptive { weight_law, .. } = &s.controller else {
            panic!("adaptive")
        };
        assert_eq!(weight_law.leakage, Some(0.01));
        let m = message(e.with_values(&[("controller.weight_law.leakge", 0.01)]));
        assert!(m.contains("unknown field `leakge`"), "{m}");
        Ok(())
    }

    #[test]
    fn bad_keys_and_values_name_the_key() {
        let e = editor("pendulum-sat");
        for (key, value, expect) in [
            ("x0[2]", 0.0, "has 2 entries"),
            ("controller.kind", 1.0, "is a string, not a number"),
            ("controller.eta", -1.0, "controller.eta"),
            ("plant.pole_mass", f64::NAN, "not finite"),
            ("x0[", 0.0, "unclosed"),
            ("x0[a]", 0.0, "whole number"),
            ("", 0.0, "empty"),
            ("truth.disturbance[5].amplitude", 0.0, "has 1 entries"),
            ("nothing[0]", 0.0, "has no `nothing`"),
        ] {
            let m = message(e.with_values(&[(key, value)]));
            assert!(m.contains(expect), "{key}: {m}");
        }
        let ad = editor("pendulum-adaptive");
        let m = message(ad.with_values(&[("controller.approximator.nodes.count", 2.5)]));
        assert!(m.contains("whole number"), "{m}");
        assert!(ad.number_at("controller.approximator.nodes.count").is_ok());
        assert!(ad.is_whole_number("controller.approximator.nodes.count"));
        assert!(!ad.is_whole_number("controller.eta") && !ad.is_whole_number("nothing"));
    }

    #[test]
    fn setting_the_same_values_gives_the_same_spec() -> Result<(), ScenarioError> {
        let Some(base) = canonical("gyro-adaptive") else {
            panic!("canonical")
        };
        let e = SpecEditor::new(&base)?;
        assert_eq!(e.with_values(&[])?, base);
        assert_eq!(e.with_values(&[("x0[0]", e.number_at("x0[0]")?)])?, base);
        Ok(())
    }
}
