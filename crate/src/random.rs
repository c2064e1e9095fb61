//! Turn-on errors given as random constants: in place of a signed value,
//! a figure may be `{"sigma": σ}`, the 1σ of a constant drawn once per
//! run (a datasheet's bias repeatability, a scale factor's tolerance read
//! as a spread). The errors are linear in every figure, so a constant's
//! contribution to the error at time t is ξ·σ·a(t), ξ standard normal and
//! a(t) the response to that figure at 1: its covariance σ²·a(t)·a(t)ᵀ
//! joins the noise's. Units: the figure's own (SI).

use nalgebra::Vector3;
use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::Deserialize;

use crate::error::Error;
use crate::limits::Range;
use crate::scenario::Misalignment;

/// One turn-on figure as the input gives it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Figure {
    /// A signed value.
    Value(f64),
    /// A random constant's 1σ.
    Sigma(f64),
}

impl Default for Figure {
    fn default() -> Self {
        Figure::Value(0.0)
    }
}

impl Figure {
    /// The value the fixed errors take: a random constant's is 0.
    pub fn value(self) -> f64 {
        match self {
            Figure::Value(v) => v,
            Figure::Sigma(_) => 0.0,
        }
    }

    pub fn sigma(self) -> Option<f64> {
        match self {
            Figure::Value(_) => None,
            Figure::Sigma(s) => Some(s),
        }
    }
}

impl<'de> Deserialize<'de> for Figure {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Figure, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Figure;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number, or {\"sigma\": x} for a random constant's 1σ")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Figure, E> {
                Ok(Figure::Value(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Figure, E> {
                Ok(Figure::Value(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Figure, E> {
                Ok(Figure::Value(v as f64))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Figure, A::Error> {
                let mut sigma = None;
                while let Some(key) = m.next_key::<String>()? {
                    if key != "sigma" || sigma.is_some() {
                        return Err(de::Error::custom(format!(
                            "`{}` is not a field of a random constant; allowed: {{\"sigma\": x}} alone",
                            crate::error::printable(&key, 40)
                        )));
                    }
                    sigma = Some(m.next_value::<f64>()?);
                }
                sigma
                    .map(Figure::Sigma)
                    .ok_or_else(|| de::Error::custom("a random constant needs its \"sigma\""))
            }
        }
        d.deserialize_any(V)
    }
}

/// Which figure a random constant is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case", tag = "kind", content = "axis")]
pub enum Slot {
    /// The accelerometers' bias, axis 0–2.
    Bias(usize),
    ScaleFactor(usize),
    /// Non-orthogonality, in the order xy, xz, yx, yz, zx, zy.
    Misalignment(usize),
    GyroBias(usize),
    GyroScaleFactor(usize),
    GyroMisalignment(usize),
}

/// The non-orthogonality angles' names, in [`Slot`]'s order.
pub const ANGLES: [&str; 6] = ["xy", "xz", "yx", "yz", "zx", "zy"];

impl Slot {
    /// Every figure that may be a random constant: the accelerometers'
    /// bias, scale factor and non-orthogonality, then the gyros'.
    pub fn all() -> Vec<Slot> {
        let three = |f: fn(usize) -> Slot| (0..3).map(f).collect::<Vec<_>>();
        let six = |f: fn(usize) -> Slot| (0..6).map(f).collect::<Vec<_>>();
        [
            three(Slot::Bias),
            three(Slot::ScaleFactor),
            six(Slot::Misalignment),
            three(Slot::GyroBias),
            three(Slot::GyroScaleFactor),
            six(Slot::GyroMisalignment),
        ]
        .concat()
    }

    /// Where the input document gives this figure, as a JSON pointer.
    pub fn pointer(self) -> String {
        match self {
            Slot::Bias(k) => format!("/bias/{k}"),
            Slot::ScaleFactor(k) => format!("/scale_factor/{k}"),
            Slot::Misalignment(k) => format!("/misalignment/{}", ANGLES[k]),
            Slot::GyroBias(k) => format!("/ins/gyro/bias/{k}"),
            Slot::GyroScaleFactor(k) => format!("/ins/gyro/scale_factor/{k}"),
            Slot::GyroMisalignment(k) => format!("/ins/gyro/misalignment/{}", ANGLES[k]),
        }
    }
}

/// A scenario document with every nonzero signed turn-on figure read as
/// a datasheet's ± tolerance: a random constant whose 1σ is the figure's
/// magnitude (`{"sigma": |v|}`); zeros, figures already random and
/// everything else as they are.
pub fn as_constants(doc: &serde_json::Value) -> serde_json::Value {
    let mut out = doc.clone();
    for slot in Slot::all() {
        let value = out.pointer(&slot.pointer()).and_then(|v| v.as_f64());
        if let Some(x) = value.filter(|x| *x != 0.0) {
            put(&mut out, slot, x.abs());
        }
    }
    out
}

/// `doc` with the figure at `slot` written as the random constant of 1σ
/// `sigma`, as the input gives one (`{"sigma": σ}`), where `doc` has it.
pub fn put(doc: &mut serde_json::Value, slot: Slot, sigma: f64) {
    if let Some(v) = doc.pointer_mut(&slot.pointer()) {
        *v = serde_json::json!({ "sigma": sigma });
    }
}

/// One random constant: its field (the input's JSON path), which figure,
/// and its 1σ.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Constant {
    pub field: String,
    pub slot: Slot,
    pub sigma: f64,
}

/// A 1σ read from `field`: finite and within `0 ≤ σ ≤` the figure's own
/// largest value.
fn check(field: &str, sigma: f64, range: &Range) -> Result<f64, Error> {
    if sigma.is_finite() && sigma >= 0.0 && range.allows(sigma) {
        Ok(sigma)
    } else {
        Err(Error::field(
            &format!("{field}.sigma"),
            format!(
                "{} is out of range; allowed: a 1σ ≥ 0 with {}",
                crate::error::shown(sigma),
                range.allowed()
            ),
        ))
    }
}

/// One figure read at `field`: its value checked against `range` (a
/// random constant's value is 0), its 1σ pushed onto `out` as `slot`.
pub fn read(
    field: &str,
    f: Figure,
    range: &Range,
    slot: Slot,
    out: &mut Vec<Constant>,
) -> Result<f64, Error> {
    match f {
        Figure::Value(v) => range.check(field, v),
        Figure::Sigma(s) => {
            let sigma = check(field, s, range)?;
            if sigma > 0.0 {
                out.push(Constant {
                    field: field.to_string(),
                    slot,
                    sigma,
                });
            }
            Ok(0.0)
        }
    }
}

/// Three figures at `path[i]`.
pub fn read3(
    path: &str,
    f: [Figure; 3],
    range: &Range,
    slot: fn(usize) -> Slot,
    out: &mut Vec<Constant>,
) -> Result<Vector3<f64>, Error> {
    let mut v = Vector3::zeros();
    for (k, x) in f.into_iter().enumerate() {
        v[k] = read(&format!("{path}[{k}]"), x, range, slot(k), out)?;
    }
    Ok(v)
}

/// Kα's six angles as the input gives them, each a value or a random
/// constant.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RawMisalignment {
    pub xy: Figure,
    pub xz: Figure,
    pub yx: Figure,
    pub yz: Figure,
    pub zx: Figure,
    pub zy: Figure,
}

impl RawMisalignment {
    /// The six angles at `path.ij`.
    pub fn read(
        &self,
        path: &str,
        range: &Range,
        slot: fn(usize) -> Slot,
        out: &mut Vec<Constant>,
    ) -> Result<Misalignment, Error> {
        let f = [self.xy, self.xz, self.yx, self.yz, self.zx, self.zy];
        let mut v = [0.0; 6];
        for (k, x) in f.into_iter().enumerate() {
            v[k] = read(&format!("{path}.{}", ANGLES[k]), x, range, slot(k), out)?;
        }
        Ok(Misalignment {
            xy: v[0],
            xz: v[1],
            yx: v[2],
            yz: v[3],
            zx: v[4],
            zy: v[5],
        })
    }
}

/// The error for random constants where a command takes none.
pub fn refuse(constants: &[Constant]) -> Result<(), Error> {
    match constants.first() {
        None => Ok(()),
        Some(c) => Err(Error::field(
            &c.field,
            "a random constant ({\"sigma\": …}) is taken by `rotmod size` (on CEP50 or R95) and by the INS model's Monte Carlo; allowed here: a number".into(),
        )),
    }
}
