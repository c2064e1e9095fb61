//! Reading a scheme from JSON strictly, every error at its full path
//! inside the scheme (`steps[0].bogus`, `turns`, `steps[1].dwell` given
//! twice). A scheme is told by its `kind`, which may come anywhere in the
//! object, so the object is read whole first — refusing a key given twice
//! where it stands — and then as the named kind's own fields, each kind
//! refusing a field it does not take (the fixed platform takes none).

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Value};

use super::{Scheme, Step};
use crate::error::at_path;

/// The kinds, as `kind` names them.
const KINDS: [&str; 5] = ["fixed", "continuous", "reversing", "indexed", "sequence"];

/// A JSON value read whole, with a key given twice refused by its path.
pub(super) struct Strict(pub Value);

impl<'de> Deserialize<'de> for Strict {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Strict, D::Error> {
        d.deserialize_any(Whole).map(Strict)
    }
}

struct Whole;

impl<'de> Visitor<'de> for Whole {
    type Value = Value;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("a JSON value")
    }

    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }

    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::from(v))
    }

    fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
        Ok(Value::from(v))
    }

    fn visit_f64<E>(self, v: f64) -> Result<Value, E> {
        Ok(Value::from(v))
    }

    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_string()))
    }

    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }

    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        Strict::deserialize(d).map(|s| s.0)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut out = Vec::new();
        while let Some(v) = seq.next_element::<Strict>()? {
            out.push(v.0);
        }
        Ok(Value::Array(out))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut out = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            let v = map.next_value::<Strict>()?;
            if out.contains_key(&key) {
                return Err(de::Error::custom(format!("duplicate field `{key}`")));
            }
            out.insert(key, v.0);
        }
        Ok(Value::Object(out))
    }
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Continuous {
    rate: f64,
    #[serde(default)]
    acceleration: Option<f64>,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Reversing {
    rate: f64,
    turns: f64,
    #[serde(default)]
    acceleration: Option<f64>,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Indexed {
    angles: Vec<f64>,
    dwell: f64,
    #[serde(default)]
    transition: Option<f64>,
    #[serde(default)]
    acceleration: Option<f64>,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Sequence {
    steps: Vec<Step>,
    #[serde(default)]
    acceleration: Option<f64>,
}

/// `fields` (the object without its `kind`) as a `T`, an error at its
/// path inside the object.
fn fields<T: serde::de::DeserializeOwned>(fields: Map<String, Value>) -> Result<T, String> {
    serde_path_to_error::deserialize(Value::Object(fields)).map_err(|e| {
        let path = e.path().to_string();
        at_path(&path, &e.into_inner().to_string())
    })
}

/// The scheme a whole JSON value describes; the error as [`at_path`]
/// writes it, for the member's own path to be put before it.
pub(super) fn scheme(v: Value) -> Result<Scheme, String> {
    let Value::Object(mut o) = v else {
        return Err(format!(
            "invalid type: {}, expected a scheme object with its \"kind\"",
            what(&v)
        ));
    };
    let kind = match o.remove("kind") {
        None => return Err("missing field `kind`".into()),
        Some(Value::String(k)) => k,
        Some(other) => {
            return Err(at_path(
                "kind",
                &format!("invalid type: {}, expected a string", what(&other)),
            ))
        }
    };
    Ok(match kind.as_str() {
        "fixed" => match o.keys().next() {
            Some(k) => {
                return Err(at_path(
                    k,
                    &format!("unknown field `{k}`, expected one of `kind`"),
                ))
            }
            None => Scheme::Fixed,
        },
        "continuous" => {
            let f: Continuous = fields(o)?;
            Scheme::Continuous {
                rate: f.rate,
                acceleration: f.acceleration,
            }
        }
        "reversing" => {
            let f: Reversing = fields(o)?;
            Scheme::Reversing {
                rate: f.rate,
                turns: f.turns,
                acceleration: f.acceleration,
            }
        }
        "indexed" => {
            let f: Indexed = fields(o)?;
            Scheme::Indexed {
                angles: f.angles,
                dwell: f.dwell,
                transition: f.transition,
                acceleration: f.acceleration,
            }
        }
        "sequence" => {
            let f: Sequence = fields(o)?;
            Scheme::Sequence {
                steps: f.steps,
                acceleration: f.acceleration,
            }
        }
        other => {
            return Err(at_path(
                "kind",
                &format!(
                    "unknown variant `{other}`, expected one of {}",
                    KINDS.map(|k| format!("`{k}`")).join(", ")
                ),
            ))
        }
    })
}

/// A JSON value in serde's words ("string \"abc\"", "integer `3`").
fn what(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("boolean `{b}`"),
        Value::Number(n) if n.is_f64() => format!("floating point `{n}`"),
        Value::Number(n) => format!("integer `{n}`"),
        Value::String(s) => format!("string {s:?}"),
        Value::Array(_) => "sequence".into(),
        Value::Object(_) => "map".into(),
    }
}

impl<'de> Deserialize<'de> for Scheme {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Scheme, D::Error> {
        scheme(Strict::deserialize(d)?.0).map_err(de::Error::custom)
    }
}
