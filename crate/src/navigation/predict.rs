//! A prediction on whichever model the input names: the open-loop
//! model's closed forms (`predict`) with the INS model's exact answer
//! beside them when the scenario has `ins`, and their CSV exports (one
//! row a value; the curves over [0, T]). Units: SI.

use serde::Serialize;

use crate::error::Error;
use crate::export;
use crate::input::Calculation;
use crate::models::ins::{self, Ins, InsPrediction, Rotating};
use crate::models::open_loop::predict::{self, curves, export_points, Prediction};
use crate::scenario::Scenario;
use crate::scheme::Scheme;

/// Everything `rotmod predict` reports: the open-loop model's prediction,
/// with the INS model's beside it; the JSON keys are these field names
/// (the open-loop model's at the top level).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Predicted {
    #[serde(flatten)]
    pub open_loop: Prediction,
    /// The INS model's answer (docs/ins.md), when the scenario has `ins`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ins: Option<InsPrediction>,
}

/// The full prediction, with the INS model's beside it when given (its
/// rotating platform the calculation's).
pub fn predict(c: &Calculation) -> Predicted {
    Predicted {
        open_loop: predict::predict(&c.scenario),
        ins: c
            .ins
            .as_ref()
            .map(|i| ins::predict_on(&c.scenario, i, &c.rotating)),
    }
}

/// A prediction as CSV: the header block of `s` (and `ins`), then
/// `key,value,unit`, one line per number, keyed by its path in `rotmod
/// predict`'s JSON with vectors' entries named by axis: `.x`, `.y`, `.z`
/// in the instrument frame (`rotating.position.z`), `.north`, `.east`,
/// `.down` under `ins` (`ins.rotating.position.north`); a `null` is an
/// empty value; the unit is [`export::unit_of`]'s.
pub fn csv(p: &Predicted, c: &Calculation) -> String {
    fn flatten(v: &serde_json::Value, key: &str, out: &mut String) {
        use serde_json::Value;
        let join = |k: &str| {
            if key.is_empty() {
                k.to_string()
            } else {
                format!("{key}.{k}")
            }
        };
        let axes: &[&str] = if key == "ins" || key.starts_with("ins.") {
            &["north", "east", "down"]
        } else {
            &["x", "y", "z"]
        };
        match v {
            Value::Array(xs)
                if (xs.len() == 3 || (xs.len() == 2 && axes[0] == "north"))
                    && xs.iter().all(Value::is_number) =>
            {
                for (axis, x) in axes.iter().zip(xs) {
                    let k = join(axis);
                    out.push_str(&format!("{k},{},{}\n", number(x), export::unit_of(&k)));
                }
            }
            Value::Array(xs) => {
                for (i, x) in xs.iter().enumerate() {
                    flatten(x, &join(&i.to_string()), out);
                }
            }
            Value::Object(m) => {
                for (k, x) in m {
                    flatten(x, &join(k), out);
                }
            }
            Value::Null => out.push_str(&format!("{key},,{}\n", export::unit_of(key))),
            Value::String(s) => out.push_str(&format!("{key},{s},\n")),
            Value::Bool(b) => out.push_str(&format!("{key},{b},\n")),
            other => out.push_str(&format!(
                "{key},{},{}\n",
                number(other),
                export::unit_of(key)
            )),
        }
    }
    let value = serde_json::to_value(p).expect("a prediction is plain data");
    let mut out = export::header("predict, the errors at T", &Input::of(c));
    out.push_str("key,value,unit\n");
    flatten(&value, "", &mut out);
    out
}

/// A JSON number as the CSV writes it: as JSON prints it, a zero unsigned.
fn number(x: &serde_json::Value) -> String {
    if x.as_f64() == Some(0.0) {
        "0.0".to_string()
    } else {
        x.to_string()
    }
}

/// A scenario, its INS inputs and scheme as an export's header states them.
#[derive(Serialize)]
struct Input<'a> {
    #[serde(flatten)]
    scenario: &'a Scenario,
    #[serde(skip_serializing_if = "Option::is_none")]
    ins: Option<&'a Ins>,
    #[serde(skip_serializing_if = "Option::is_none")]
    simulation: Option<Rotation<'a>>,
}

/// The scheme as the input names it (`simulation.rotation`).
#[derive(Serialize)]
struct Rotation<'a> {
    rotation: &'a Scheme,
}

impl<'a> Input<'a> {
    fn of(c: &'a Calculation) -> Input<'a> {
        Input {
            scenario: &c.scenario,
            ins: c.ins.as_ref(),
            simulation: match &c.rotating {
                Rotating::Continuous => None,
                Rotating::Scheme { scheme, .. } => Some(Rotation { rotation: scheme }),
            },
        }
    }
}

/// The curves of an export as CSV: the header block, then `t (s)`, V and
/// S per axis rotating, then fixed (`rotating Vx (m/s)` … `fixed Sz (m)`),
/// at `export_points` times; with `ins`, then the INS errors rotating and
/// fixed (`ins rotating attitude north (rad)` … `ins fixed position east
/// (m)`).
pub fn curves_csv(calc: &Calculation) -> Result<String, Error> {
    let s = &calc.scenario;
    let n = export_points(s);
    let c = curves(s, n)?;
    let inertial = calc
        .ins
        .as_ref()
        .map(|i| ins::curves_on(s, i, &calc.rotating, n));
    let mut out = export::header("the curves over [0, T]", &Input::of(calc));
    out.push_str("t (s)");
    for mode in ["rotating", "fixed"] {
        for (q, unit) in [("V", "m/s"), ("S", "m")] {
            for a in ["x", "y", "z"] {
                out.push_str(&format!(",{mode} {q}{a} ({unit})"));
            }
        }
    }
    let mut columns: Vec<&[f64]> = Vec::new();
    if let Some(ic) = &inertial {
        for (mode, series) in [("rotating", &ic.rotating), ("fixed", &ic.fixed)] {
            for (q, list) in [
                ("attitude", &series.attitude[..]),
                ("velocity", &series.velocity[..]),
                ("position", &series.position[..]),
            ] {
                for (axis, col) in ["north", "east", "down"].iter().zip(list) {
                    out.push_str(&format!(",ins {mode} {q} {axis} ({})", export::unit_of(q)));
                    columns.push(col);
                }
            }
        }
    }
    out.push('\n');
    for (i, t) in c.t.iter().enumerate() {
        out.push_str(&t.to_string());
        for series in [&c.rotating, &c.fixed] {
            for col in 0..6 {
                out.push_str(&format!(",{}", export::cell(series.column(col)[i])));
            }
        }
        for col in &columns {
            out.push_str(&format!(",{}", export::cell(col[i])));
        }
        out.push('\n');
    }
    Ok(out)
}
