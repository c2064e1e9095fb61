//! The JavaScript facade: convert, call the core, convert back.
//!
//! Inputs are plain JS objects with the CLI's JSON shape (SI units), read by
//! the CLI's own parsers, so an unknown field, a wrong type or a value out
//! of range gets the CLI's message with the field's path. Results have the
//! same keys as the CLI's JSON; curves come as `Float64Array`s. Every
//! failure is thrown as a JS `Error` carrying the core's message; a panic,
//! which would be a bug, reaches the console through
//! `console_error_panic_hook` instead of an opaque trap.
//!
//! Both directions go through JSON text, on purpose: `JSON.stringify` and
//! `JSON.parse` are the browser's own, and one string crosses the boundary
//! where walking an object field by field would cross it hundreds of times.
//! (serde-wasm-bindgen's struct access reads only the fields a type names,
//! so it cannot report an unknown field as the CLI does.)
//!
//! Charts are asked for by name with domain inputs (`drawSizingRate(canvas,
//! input, options)`); what they show is decided in `crate::chart`.

pub mod arrays;
pub mod calculator;
pub mod canvas;
pub mod simulation;
pub mod sizing;

pub use calculator::*;
pub use simulation::*;
pub use sizing::*;

use js_sys::{Array, Float64Array, Object, Reflect, JSON};
use plotters::prelude::{DrawingArea, IntoDrawingArea};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use crate::error::Error;
use crate::models::ins::Ins;
use crate::nav::Series;
use crate::navigation::simulation::{self as navigation, On};
use crate::scenario::Scenario;
use crate::scheme::Profile;
use crate::sim::{Control, Plan, Simulation};
use crate::sizing::Requirement;
use canvas::Canvas;

#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

fn js_error(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

// Every JS operation on a caller's value goes through an import that
// catches: an exception thrown through WASM frames (a throwing getter, a
// Proxy trap) would skip their epilogues and leak the shadow stack, until
// every later call traps.
#[wasm_bindgen]
extern "C" {
    #[wasm_bindgen(catch, js_namespace = JSON, js_name = stringify)]
    fn stringify(value: &JsValue) -> Result<JsValue, JsValue>;
    #[wasm_bindgen(catch, js_namespace = Array, js_name = isArray)]
    fn is_array(value: &JsValue) -> Result<bool, JsValue>;
    #[wasm_bindgen(catch, js_namespace = Object, js_name = keys)]
    fn keys(value: &JsValue) -> Result<Array, JsValue>;
    #[wasm_bindgen(catch, js_name = String)]
    fn to_string(value: &JsValue) -> Result<js_sys::JsString, JsValue>;
}

/// What a thrown value says, as one short line (it may be anything: a
/// string, an `Error`, an object whose `toString` throws again).
fn thrown(e: &JsValue) -> String {
    let text = Reflect::get(e, &"message".into())
        .ok()
        .and_then(|m| m.as_string())
        .or_else(|| e.as_string())
        .or_else(|| to_string(e).ok().map(String::from))
        .unwrap_or_else(|| "an exception".into());
    crate::error::printable(&text, 80)
}

/// A path as a message names it: the root as `(root)`.
fn shown_path(path: &str) -> String {
    if path.is_empty() {
        "(root)".to_string()
    } else {
        path.to_string()
    }
}

/// The path of the member `name` of the list or object at `path`.
fn member(path: &str, name: String, list: bool) -> String {
    match (list, path.is_empty()) {
        (true, _) => format!("{path}[{name}]"),
        (false, true) => name,
        (false, false) => format!("{path}.{name}"),
    }
}

/// The first place in `v` (depth ≤ 8) that cannot be read or holds a
/// number JSON cannot carry (`JSON.stringify` writes NaN as `null`), with
/// what is wrong there.
fn bad_part(v: &JsValue, path: &str, depth: usize) -> Option<(String, String)> {
    let here = || shown_path(path);
    if let Some(n) = v.as_f64() {
        return (!n.is_finite()).then(|| (here(), format!("{n} is not a finite number")));
    }
    if depth == 0 || !v.is_object() {
        return None;
    }
    let unreadable = |e: JsValue| Some((here(), format!("cannot be read: {}", thrown(&e))));
    let list = match is_array(v) {
        Ok(list) => list,
        Err(e) => return unreadable(e),
    };
    let names = match keys(v) {
        Ok(k) => k,
        Err(e) => return unreadable(e),
    };
    for key in names.iter() {
        let name = key.as_string().unwrap_or_default();
        let sub = member(path, name, list);
        match Reflect::get(v, &key) {
            Ok(x) => {
                if let Some(bad) = bad_part(&x, &sub, depth - 1) {
                    return Some(bad);
                }
            }
            Err(e) => return Some((sub, format!("cannot be read: {}", thrown(&e)))),
        }
    }
    None
}

/// A JS value as JSON text for the core's parsers. A `null` in the text
/// may be a number JSON cannot carry, and a failed `JSON.stringify` a
/// getter or Proxy that throws: only then is the value walked, to name
/// the part. Text past the parsers' cap is refused before it is copied.
fn json_text(value: &JsValue, what: &str) -> Result<String, JsError> {
    let max = crate::input::MAX_INPUT_BYTES;
    let mut budget = max / 2;
    if let Some((path, message)) = oversized(value, "", 64, max, true, &mut budget) {
        return Err(js_error(Error::field(&path, message)));
    }
    json_text_within(value, what, max)
}

/// The first place in an input `v` that could never fit `max` bytes of
/// JSON or is a typed array (an input's lists are plain lists), found
/// before `JSON.stringify` spends time on it: each list's length is read
/// in constant time, and at most `budget` members are visited (an input
/// that fits has fewer values than that); a list's elements only where
/// `elements` (a result's long lists of numbers are not walked).
fn oversized(
    v: &JsValue,
    path: &str,
    depth: usize,
    max: usize,
    elements: bool,
    budget: &mut usize,
) -> Option<(String, String)> {
    if !v.is_object() || v.is_function() {
        return None;
    }
    let here = || shown_path(path);
    if arrays::is_typed(v) {
        return Some((
            here(),
            "must be a plain list or object, not a typed array".into(),
        ));
    }
    if depth == 0 {
        return None;
    }
    let list = is_array(v).ok()?;
    let names = if list {
        let n = Reflect::get(v, &"length".into()).ok()?.as_f64()?;
        if n > (max / 2) as f64 {
            return Some((
                here(),
                format!("a list of {n} values; allowed: at most {max} bytes of input in all"),
            ));
        }
        if !elements {
            return None;
        }
        (0..n as u32)
            .map(|i| JsValue::from(i.to_string()))
            .collect::<Vec<_>>()
    } else {
        keys(v).ok()?.iter().collect()
    };
    for key in names {
        if *budget == 0 {
            return Some((
                "(root)".into(),
                format!("too many values; allowed: at most {max} bytes of input"),
            ));
        }
        *budget -= 1;
        let name = key.as_string().unwrap_or_default();
        let sub = member(path, name, list);
        if let Ok(x) = Reflect::get(v, &key) {
            if let Some(bad) = oversized(&x, &sub, depth - 1, max, elements, budget) {
                return Some(bad);
            }
        }
    }
    None
}

/// The largest result handed back to be drawn, as JSON (bytes): a Monte
/// Carlo's kept statistics at most, in text.
const MAX_RESULT_BYTES: usize = 512_000_000;

/// [`json_text`] with a cap of `max` bytes.
fn json_text_within(value: &JsValue, what: &str, max: usize) -> Result<String, JsError> {
    if arrays::is_typed(value) {
        return Err(js_error(Error::field(
            "(root)",
            format!("{what}, not a typed array"),
        )));
    }
    // A result's objects (not its lists' elements) walked for a typed
    // array, which JSON.stringify would spend seconds writing as an object.
    let mut budget = 100_000;
    if let Some((path, message)) = oversized(value, "", 16, max, false, &mut budget) {
        return Err(js_error(Error::field(&path, message)));
    }
    let walk = |fallback: Error| match bad_part(value, "", 8) {
        Some((path, message)) => js_error(Error::field(&path, message)),
        None => js_error(fallback),
    };
    let text = match stringify(value) {
        Ok(t) => t,
        Err(e) => {
            return Err(walk(Error::field(
                "(root)",
                format!("cannot be read: {}", thrown(&e)),
            )))
        }
    };
    let Some(text) = text.dyn_ref::<js_sys::JsString>() else {
        return Err(js_error(Error::field("(root)", what.to_string())));
    };
    // UTF-16 units: each is at most 3 bytes of UTF-8, at least one.
    if text.length() as usize > max {
        return Err(js_error(Error::field(
            "(root)",
            format!("the input is over {max} bytes as JSON; allowed: at most {max} bytes"),
        )));
    }
    let text = String::from(text);
    if text.contains("null") {
        if let Some((path, message)) = bad_part(value, "", 8) {
            return Err(js_error(Error::field(&path, message)));
        }
    }
    Ok(text)
}

/// A scenario that may carry `ins` (as `rotmod predict` reads it).
fn scenario_with_ins(value: &JsValue) -> Result<(Scenario, Option<Ins>), JsError> {
    let text = json_text(value, "the scenario must be a plain object of numbers")?;
    crate::input::parse_predict(&text).map_err(js_error)
}

/// A calculator's input (as `rotmod predict` reads it): the scenario,
/// `ins`, and the rotating platform's scheme under `simulation.rotation`.
fn calculation(value: &JsValue) -> Result<crate::input::Calculation, JsError> {
    let text = json_text(value, "the scenario must be a plain object of numbers")?;
    crate::input::parse_calculation(&text).map_err(js_error)
}

/// A scenario with its `simulation`, checked, and the plan it makes; with
/// `ins`, the INS settings (the INS model's simulation), its kept values
/// checked at its width.
fn simulation_input(value: &JsValue) -> Result<(Scenario, Simulation, Plan, Option<Ins>), JsError> {
    let text = json_text(value, "the input must be a plain object")?;
    let (s, sim, ins) = crate::input::parse_simulate(&text).map_err(js_error)?;
    let plan = navigation::plan(&s, On::of(ins.as_ref()), &sim).map_err(js_error)?;
    Ok((s, sim, plan, ins))
}

/// A scenario with its `requirement`, and `ins` when it has one (the
/// sizing then on the INS model).
fn sizing_input(value: &JsValue) -> Result<crate::input::Sizing, JsError> {
    let text = json_text(value, "the input must be a plain object of numbers")?;
    crate::input::parse_size(&text).map_err(js_error)
}

/// A sizing chart's input and options, read, then drawn (or written) by
/// `f`, with the profile of the scheme sized on the INS model (`None`:
/// continuous rotation at ω).
fn sizing_chart<O: serde::de::DeserializeOwned, R>(
    input: &JsValue,
    options: &JsValue,
    f: impl FnOnce(&Scenario, &Requirement, &O, Option<&Ins>, Option<&Profile>) -> Result<R, Error>,
) -> Result<R, JsError> {
    let crate::input::Sizing {
        scenario: s,
        requirement: req,
        ins,
        scheme,
        ..
    } = sizing_input(input)?;
    let opts: O = from_js(options, "chart")?;
    let sized = match (&ins, &scheme) {
        (Some(_), Some(_)) => {
            Some(crate::models::ins::sizing::Sized::new(&s, scheme.as_ref()).map_err(js_error)?)
        }
        _ => None,
    };
    f(
        &s,
        &req,
        &opts,
        ins.as_ref(),
        sized.as_ref().map(|z| z.profile()),
    )
    .map_err(js_error)
}

/// A chart's options (or a result to draw) from JS; `what` names it in errors.
fn from_js<T: serde::de::DeserializeOwned>(value: &JsValue, what: &str) -> Result<T, JsError> {
    let text = json_text(value, &format!("{what} must be a plain object"))?;
    crate::error::parse_json_in(&text, what).map_err(js_error)
}

/// One of our own results back from JS, to draw it: through JSON text
/// like every input (a caller may hand anything back), with room for the
/// largest result a simulation makes.
fn result_from_js<T: serde::de::DeserializeOwned>(
    value: JsValue,
    what: &str,
) -> Result<T, JsError> {
    let text = json_text_within(
        &value,
        &format!("{what} must be a plain object"),
        MAX_RESULT_BYTES,
    )?;
    crate::error::parse_json_in(&text, what).map_err(js_error)
}

/// One of our own results handed back, as JSON text for the core to read.
fn result_text(value: JsValue) -> Result<String, JsError> {
    json_text_within(&value, "result must be a plain object", MAX_RESULT_BYTES)
}

/// A chart's options, as JSON text for the core to read.
fn options_text(value: &JsValue) -> Result<String, JsError> {
    json_text(value, "chart must be a plain object")
}

/// A result for JS: its JSON, parsed by the browser.
fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    let text = serde_json::to_string(value)
        .map_err(|e| JsError::new(&format!("internal: cannot convert the result: {e}")))?;
    JSON::parse(&text).map_err(|_| JsError::new("internal: the result is not JSON"))
}

fn set(obj: &Object, key: &str, value: &JsValue) -> Result<(), JsError> {
    Reflect::set(obj, &JsValue::from_str(key), value)
        .map(|_| ())
        .map_err(|_| JsError::new("internal: cannot build the result object"))
}

/// `{velocity: [x, y, z], position: [x, y, z]}` of Float64Arrays.
fn series(s: &Series) -> Result<JsValue, JsError> {
    let obj = Object::new();
    for (key, arrays) in [("velocity", &s.velocity), ("position", &s.position)] {
        let list = Array::new();
        for a in arrays {
            list.push(&Float64Array::from(a.as_slice()));
        }
        set(&obj, key, &list)?;
    }
    Ok(obj.into())
}

/// Calls `progress(done, total)` from inside a run (JS exceptions ignored).
fn reporter(progress: &js_sys::Function) -> impl FnMut(f64, f64) -> Control + '_ {
    move |done, total| {
        let _ = progress.call2(
            &JsValue::NULL,
            &JsValue::from_f64(done),
            &JsValue::from_f64(total),
        );
        Control::Continue
    }
}

fn area(canvas: JsValue) -> Result<DrawingArea<Canvas, plotters::coord::Shift>, Error> {
    Ok(canvas_backend(canvas)?.into_drawing_area())
}

/// The caller's canvas, checked to be one (`instanceof` cannot throw
/// through WASM: wasm-bindgen's check catches).
fn canvas_backend(canvas: JsValue) -> Result<Canvas, Error> {
    let canvas = canvas
        .dyn_into::<HtmlCanvasElement>()
        .map_err(|_| Error::field("canvas", "must be a <canvas> element".into()))?;
    Canvas::new(&canvas).map_err(|e| match e {
        canvas::NoCanvas::NoContext => Error::Draw("the canvas has no 2D context".into()),
        canvas::NoCanvas::Threw(what) => Error::Draw(format!("the canvas threw: {what}")),
    })
}

/// A text argument (a sweep's axis), checked to be text.
fn text_arg(value: &JsValue, name: &str) -> Result<String, JsError> {
    value.as_string().ok_or_else(|| {
        js_error(Error::field(
            name,
            "must be text (\"start:end:count\")".into(),
        ))
    })
}
