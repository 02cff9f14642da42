//! Named algorithm parameters with ranges (OMPL's `declareParam`): one table per algorithm drives
//! validation, defaults and the `/v1/algorithms` description, so they cannot drift apart.

use serde::Serialize;
use serde_json::{Map, Value};

/// The type and range of a parameter.
#[derive(Clone, Copy, Debug, Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Kind {
    /// A real number in `[min, max]`.
    Number {
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// An integer in `[min, max]`.
    Integer {
        /// Smallest allowed value.
        min: i64,
        /// Largest allowed value.
        max: i64,
    },
    /// `true` or `false`.
    Bool,
    /// One of a fixed set of strings.
    Choice {
        /// The allowed values.
        values: &'static [&'static str],
    },
}

/// A parameter value.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum ParamValue {
    /// Numbers and integers.
    Num(f64),
    /// Flags.
    Bool(bool),
    /// Choices.
    Choice(&'static str),
}

/// One declared parameter.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct ParamInfo {
    /// Name as used in requests.
    pub name: &'static str,
    /// Type and range.
    #[serde(flatten)]
    pub kind: Kind,
    /// Default value.
    pub default: ParamValue,
    /// What it does, with its source.
    pub description: &'static str,
}

/// A parameter that could not be accepted.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// Parameter name as given.
    pub name: String,
    /// What is wrong, naming the limit.
    pub detail: String,
}

/// A complete, validated set of parameter values for one table.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamSet {
    values: Vec<(&'static str, ParamValue)>,
}

impl ParamSet {
    /// The defaults of `table`.
    pub fn defaults(table: &[ParamInfo]) -> Self {
        Self {
            values: table.iter().map(|p| (p.name, p.default)).collect(),
        }
    }

    /// Defaults overridden by `given`; unknown names, wrong types and out-of-range values are errors.
    pub fn resolve(
        table: &[ParamInfo],
        given: &Map<String, Value>,
    ) -> Result<Self, Vec<ParamError>> {
        let mut set = Self::defaults(table);
        let mut errors = Vec::new();
        for (name, v) in given {
            let Some((i, info)) = table.iter().enumerate().find(|(_, p)| p.name == name) else {
                let known: Vec<&str> = table.iter().map(|p| p.name).collect();
                errors.push(ParamError {
                    name: name.clone(),
                    detail: format!("unknown parameter `{name}`; known: {}", known.join(", ")),
                });
                continue;
            };
            match parse(info, v) {
                Ok(pv) => set.values[i].1 = pv,
                Err(detail) => errors.push(ParamError {
                    name: name.clone(),
                    detail,
                }),
            }
        }
        if errors.is_empty() {
            Ok(set)
        } else {
            Err(errors)
        }
    }

    fn get(&self, name: &str) -> ParamValue {
        self.values
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v)
            .unwrap_or_else(|| panic!("parameter `{name}` not declared"))
    }
    /// A number parameter.
    pub fn num(&self, name: &str) -> f64 {
        match self.get(name) {
            ParamValue::Num(v) => v,
            other => panic!("parameter `{name}` is not a number: {other:?}"),
        }
    }
    /// A flag parameter.
    pub fn flag(&self, name: &str) -> bool {
        match self.get(name) {
            ParamValue::Bool(v) => v,
            other => panic!("parameter `{name}` is not a flag: {other:?}"),
        }
    }
    /// A choice parameter.
    pub fn choice(&self, name: &str) -> &'static str {
        match self.get(name) {
            ParamValue::Choice(v) => v,
            other => panic!("parameter `{name}` is not a choice: {other:?}"),
        }
    }
    /// The values as a JSON object (echoed in results).
    pub fn to_json(&self) -> Map<String, Value> {
        self.values
            .iter()
            .map(|(n, v)| {
                (
                    n.to_string(),
                    serde_json::to_value(v).expect("param value serialises"),
                )
            })
            .collect()
    }
}

fn parse(info: &ParamInfo, v: &Value) -> Result<ParamValue, String> {
    let name = info.name;
    match info.kind {
        Kind::Number { min, max } => {
            let x = v
                .as_f64()
                .ok_or_else(|| format!("`{name}` must be a number, got {v}"))?;
            if !(x >= min && x <= max) {
                return Err(format!("`{name}` = {x} is outside [{min}, {max}]"));
            }
            Ok(ParamValue::Num(x))
        }
        Kind::Integer { min, max } => {
            let x = v
                .as_i64()
                .ok_or_else(|| format!("`{name}` must be an integer, got {v}"))?;
            if x < min || x > max {
                return Err(format!("`{name}` = {x} is outside [{min}, {max}]"));
            }
            Ok(ParamValue::Num(x as f64))
        }
        Kind::Bool => v
            .as_bool()
            .map(ParamValue::Bool)
            .ok_or_else(|| format!("`{name}` must be true or false, got {v}")),
        Kind::Choice { values } => {
            let s = v
                .as_str()
                .ok_or_else(|| format!("`{name}` must be a string, one of {values:?}"))?;
            values
                .iter()
                .find(|c| **c == s)
                .map(|c| ParamValue::Choice(c))
                .ok_or_else(|| format!("`{name}` = \"{s}\" is not one of {values:?}"))
        }
    }
}

/// Shorthand for a number parameter in a table.
pub const fn number(
    name: &'static str,
    default: f64,
    min: f64,
    max: f64,
    description: &'static str,
) -> ParamInfo {
    ParamInfo {
        name,
        kind: Kind::Number { min, max },
        default: ParamValue::Num(default),
        description,
    }
}
/// Shorthand for an integer parameter in a table.
pub const fn integer(
    name: &'static str,
    default: i64,
    min: i64,
    max: i64,
    description: &'static str,
) -> ParamInfo {
    ParamInfo {
        name,
        kind: Kind::Integer { min, max },
        default: ParamValue::Num(default as f64),
        description,
    }
}
/// Shorthand for a flag in a table.
pub const fn flag(name: &'static str, default: bool, description: &'static str) -> ParamInfo {
    ParamInfo {
        name,
        kind: Kind::Bool,
        default: ParamValue::Bool(default),
        description,
    }
}
/// Shorthand for a choice in a table.
pub const fn choice(
    name: &'static str,
    default: &'static str,
    values: &'static [&'static str],
    description: &'static str,
) -> ParamInfo {
    ParamInfo {
        name,
        kind: Kind::Choice { values },
        default: ParamValue::Choice(default),
        description,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    const T: &[ParamInfo] = &[
        number("k", 0.1, 0.0, 1.0, "k"),
        flag("f", false, "f"),
        choice("c", "a", &["a", "b"], "c"),
    ];

    #[test]
    fn unknown_wrong_type_and_out_of_range_parameters_are_each_named() {
        let given: Map<String, Value> =
            serde_json::from_str(r#"{"k": 2.0, "f": 1, "zz": 0, "c": "q"}"#).unwrap();
        let e = ParamSet::resolve(T, &given).unwrap_err();
        let names: Vec<&str> = e.iter().map(|e| e.name.as_str()).collect();
        assert_eq!(names.len(), 4, "{e:?}");
        assert!(e
            .iter()
            .any(|e| e.name == "k" && e.detail.contains("[0, 1]")));
        assert!(e
            .iter()
            .any(|e| e.name == "zz" && e.detail.contains("unknown")));
    }

    #[test]
    fn given_values_override_defaults() {
        let given: Map<String, Value> = serde_json::from_str(r#"{"k": 0.5, "c": "b"}"#).unwrap();
        let s = ParamSet::resolve(T, &given).unwrap();
        assert_eq!((s.num("k"), s.flag("f"), s.choice("c")), (0.5, false, "b"));
    }
}
