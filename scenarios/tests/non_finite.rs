//! The scenario builder and runner (which the CLI and reproduce use) on
//! wild values: an error naming a key, never a panic. (Moved here from
//! dobc-validation's fuzz tests, which no longer depend on the scenarios.)
#![allow(clippy::unwrap_used, clippy::expect_used)]

use dobc_scenarios::{CANONICAL_NAMES, ScenarioError, canonical};

/// Every numeric value of every canonical scenario, replaced by a wild one:
/// the scenario builder and runner (which the CLI and reproduce use) must
/// refuse a non-finite value with an error naming a key, and never panic.
#[test]
fn scenario_builder_refuses_every_non_finite_value() {
    fn float_paths(v: &toml::Value, path: String, out: &mut Vec<String>) {
        match v {
            toml::Value::Float(_) => out.push(path),
            toml::Value::Table(t) => t.iter().for_each(|(k, v)| float_paths(v, format!("{path}/{k}"), out)),
            toml::Value::Array(a) => a
                .iter()
                .enumerate()
                .for_each(|(i, v)| float_paths(v, format!("{path}/{i}"), out)),
            _ => {}
        }
    }
    fn at<'a>(v: &'a mut toml::Value, path: &str) -> &'a mut toml::Value {
        path.split('/').filter(|s| !s.is_empty()).fold(v, |v, seg| match v {
            toml::Value::Table(t) => t.get_mut(seg).unwrap(),
            toml::Value::Array(a) => &mut a[seg.parse::<usize>().unwrap()],
            _ => unreachable!("paths lead through tables and arrays"),
        })
    }
    let mut checked = 0;
    for name in CANONICAL_NAMES {
        let spec = canonical(name).unwrap();
        let value = toml::Value::try_from(&spec).unwrap();
        let mut paths = Vec::new();
        float_paths(&value, String::new(), &mut paths);
        for path in &paths {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MAX, 5e-324, -1e300] {
                let mut v = value.clone();
                *at(&mut v, path) = toml::Value::Float(bad);
                let Ok(mut s) = v.try_into::<dobc_scenarios::ScenarioSpec>() else {
                    continue;
                };
                let long = path == "/t_end" || path.starts_with("/integrator");
                if !long {
                    s.t_end = 0.01;
                }
                let validated = dobc_scenarios::validate(&s);
                if !bad.is_finite() {
                    let e = validated.as_ref().err().map(ToString::to_string).unwrap_or_default();
                    assert!(
                        matches!(validated, Err(ScenarioError::Invalid { .. })),
                        "{name}: {path} = {bad} accepted"
                    );
                    assert!(e.contains('`'), "{name}: {path}: the error names a key: {e}");
                }
                if validated.is_ok() && !long {
                    let r = dobc_scenarios::run(&s, 1, &mut ());
                    let _ = r;
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 500, "{checked} mutations");
}
