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

pub mod canvas;

use js_sys::{Array, Float64Array, Object, Reflect, JSON};
use plotters::prelude::{DrawingArea, IntoDrawingArea};
use serde::Serialize;
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use crate::chart;
use crate::error::Error;
use crate::model::ins::Ins;
use crate::model::nav::Series;
use crate::scenario::Scenario;
use crate::sim::navigation::{self, On};
use crate::sim::scheme::Profile;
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

/// The first place in `v` (depth ≤ 8) that cannot be read or holds a
/// number JSON cannot carry (`JSON.stringify` writes NaN as `null`), with
/// what is wrong there.
fn bad_part(v: &JsValue, path: &str, depth: usize) -> Option<(String, String)> {
    let here = || {
        if path.is_empty() {
            "(root)".to_string()
        } else {
            path.to_string()
        }
    };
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
        let sub = match (list, path.is_empty()) {
            (true, _) => format!("{path}[{name}]"),
            (false, true) => name,
            (false, false) => format!("{path}.{name}"),
        };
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
    json_text_within(value, what, crate::input::MAX_INPUT_BYTES)
}

/// The largest result handed back to be drawn, as JSON (bytes): a Monte
/// Carlo's kept statistics at most, in text.
const MAX_RESULT_BYTES: usize = 512_000_000;

/// [`json_text`] with a cap of `max` bytes.
fn json_text_within(value: &JsValue, what: &str, max: usize) -> Result<String, JsError> {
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

fn scenario(value: &JsValue) -> Result<Scenario, JsError> {
    let text = json_text(value, "the scenario must be a plain object of numbers")?;
    crate::input::scenario(&text).map_err(js_error)
}

/// A scenario that may carry `ins` (as `rotmod predict` reads it).
fn scenario_with_ins(value: &JsValue) -> Result<(Scenario, Option<Ins>), JsError> {
    let text = json_text(value, "the scenario must be a plain object of numbers")?;
    crate::input::predict(&text).map_err(js_error)
}

/// A scenario that must carry `ins`: the INS charts and read-out.
fn scenario_and_ins(value: &JsValue) -> Result<(Scenario, Ins), JsError> {
    match scenario_with_ins(value)? {
        (s, Some(i)) => Ok((s, i)),
        (_, None) => Err(js_error(Error::field(
            "ins",
            "is required here; allowed: the INS settings object (see docs/cli.md)".into(),
        ))),
    }
}

/// A scenario with its `simulation`, checked, and the plan it makes; with
/// `ins`, the INS settings (the INS model's simulation), its kept values
/// checked at its width.
fn simulation_input(value: &JsValue) -> Result<(Scenario, Simulation, Plan, Option<Ins>), JsError> {
    let text = json_text(value, "the input must be a plain object")?;
    let (s, sim, ins) = crate::input::simulate(&text).map_err(js_error)?;
    let plan = navigation::plan(&s, On::of(ins.as_ref()), &sim).map_err(js_error)?;
    Ok((s, sim, plan, ins))
}

/// A scenario with its `requirement`, and `ins` when it has one (the
/// sizing then on the INS model).
fn sizing_input(value: &JsValue) -> Result<crate::input::Sizing, JsError> {
    let text = json_text(value, "the input must be a plain object of numbers")?;
    crate::input::size(&text).map_err(js_error)
}

/// A sizing chart's input and options, read, then drawn (or written) by
/// `f`, with the profile of the scheme sized on the INS model (`None`:
/// continuous rotation at ω).
fn sizing_chart<O: serde::de::DeserializeOwned, R>(
    input: &JsValue,
    options: &JsValue,
    f: impl FnOnce(&Scenario, &Requirement, &O, Option<&Ins>, Option<&Profile>) -> Result<R, Error>,
) -> Result<R, JsError> {
    let (s, req, ins, scheme) = sizing_input(input)?;
    let opts: O = from_js(options, "chart")?;
    let sized = match (&ins, &scheme) {
        (Some(_), Some(_)) => {
            Some(crate::sizing::inertial::Sized::new(&s, scheme.as_ref()).map_err(js_error)?)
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
    Canvas::new(canvas).ok_or_else(|| Error::Draw("the canvas has no 2D context".into()))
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

/// A Float64Array argument, checked to be one.
fn floats_arg(value: JsValue, name: &str) -> Result<Float64Array, JsError> {
    value
        .dyn_into::<Float64Array>()
        .map_err(|_| js_error(Error::field(name, "must be a Float64Array".into())))
}

// --- the calculator ---------------------------------------------------------

/// `predict(scenario)`: the prediction object, as `rotmod predict` prints
/// it (with its `ins` section when the scenario has `ins`).
#[wasm_bindgen]
pub fn predict(scenario_js: JsValue) -> Result<JsValue, JsError> {
    let (s, ins) = scenario_with_ins(&scenario_js)?;
    to_js(&crate::model::predict::predict_with(&s, ins.as_ref()))
}

/// `predictionCsv(scenario)`: the prediction as `rotmod predict --format csv` prints it.
#[wasm_bindgen(js_name = predictionCsv)]
pub fn prediction_csv(scenario_js: JsValue) -> Result<String, JsError> {
    let (s, ins) = scenario_with_ins(&scenario_js)?;
    Ok(crate::model::predict::csv(
        &crate::model::predict::predict_with(&s, ins.as_ref()),
        &s,
        ins.as_ref(),
    ))
}

/// `timeUnits()`: how a time is shown, `[{name, seconds, from}]` (the
/// charts' rule, for the page's text).
#[wasm_bindgen(js_name = timeUnits)]
pub fn time_units() -> Result<JsValue, JsError> {
    to_js(&chart::axes::TIME_UNITS)
}

/// `angleUnits()`: how an attitude error is shown, `[{name, radians, from}]`
/// (the INS charts' rule, for the page's text).
#[wasm_bindgen(js_name = angleUnits)]
pub fn angle_units() -> Result<JsValue, JsError> {
    to_js(&chart::axes::ANGLE_UNITS)
}

/// `table2()`: the rows of `rotmod table2 --format json`.
#[wasm_bindgen]
pub fn table2() -> Result<JsValue, JsError> {
    to_js(&crate::model::table2::rows())
}

/// `presets()`: every preset with its source and notes.
#[wasm_bindgen]
pub fn presets() -> Result<JsValue, JsError> {
    to_js(&crate::model::presets::all())
}

/// `withPreset(scenario, id)`: the scenario with the preset's sensor errors
/// and everything else as given.
#[wasm_bindgen(js_name = withPreset)]
pub fn with_preset(scenario_js: JsValue, id: JsValue) -> Result<JsValue, JsError> {
    let (s, ins) = scenario_with_ins(&scenario_js)?;
    let id = id.as_string().ok_or_else(|| {
        js_error(Error::field(
            "preset",
            "must be text (a preset's id)".into(),
        ))
    })?;
    let p = crate::model::presets::find(&id)
        .ok_or_else(|| js_error(Error::field("preset", format!("{id:?} is not a preset"))))?;
    let mut out = serde_json::to_value(p.sensor_on(&s))
        .map_err(|e| JsError::new(&format!("internal: {e}")))?;
    if let (Some(i), Some(m)) = (ins, out.as_object_mut()) {
        // The preset's gyros too, where it has figures for them.
        let gyros = serde_json::to_value(p.gyros_on(&i))
            .map_err(|e| JsError::new(&format!("internal: {e}")))?;
        m.insert("ins".into(), gyros);
    }
    to_js(&out)
}

/// `curves(scenario, n)`: `{t, rotating: {velocity: [x, y, z], position: [x, y, z]}, fixed: …}`,
/// every leaf a `Float64Array` of n values at evenly spaced times in [0, T];
/// with `ins`, also `ins: {rotating: {attitude: [N, E, D], velocity: [N, E],
/// position: [N, E]}, fixed: …}` at the same times.
#[wasm_bindgen]
pub fn curves(scenario_js: JsValue, n: f64) -> Result<Object, JsError> {
    let (s, ins) = scenario_with_ins(&scenario_js)?;
    let n = crate::model::predict::points(n).map_err(js_error)?;
    let c = crate::curves(&s, n).map_err(js_error)?;
    let obj = Object::new();
    set(&obj, "t", &Float64Array::from(c.t.as_slice()))?;
    set(&obj, "rotating", &series(&c.rotating)?)?;
    set(&obj, "fixed", &series(&c.fixed)?)?;
    if let Some(ins) = ins {
        let ic = crate::model::ins::curves(&s, &ins, n);
        let part = |p: &crate::model::ins::InsSeries| -> Result<JsValue, JsError> {
            let o = Object::new();
            let arrays = |xs: &[Vec<f64>]| {
                let list = Array::new();
                for a in xs {
                    list.push(&Float64Array::from(a.as_slice()));
                }
                list
            };
            set(&o, "attitude", &arrays(&p.attitude))?;
            set(&o, "velocity", &arrays(&p.velocity))?;
            set(&o, "position", &arrays(&p.position))?;
            Ok(o.into())
        };
        let i = Object::new();
        set(&i, "rotating", &part(&ic.rotating)?)?;
        set(&i, "fixed", &part(&ic.fixed)?)?;
        set(&obj, "ins", &i)?;
    }
    Ok(obj)
}

/// `curvesCsv(scenario)`: the curves' export, enough points to resolve the oscillation.
#[wasm_bindgen(js_name = curvesCsv)]
pub fn curves_csv(scenario_js: JsValue) -> Result<String, JsError> {
    let (s, ins) = scenario_with_ins(&scenario_js)?;
    crate::model::predict::curves_csv(&s, ins.as_ref()).map_err(js_error)
}

/// `at(scenario, t)`: `{velocity, position}` at time t (s), rotating, exact.
#[wasm_bindgen]
pub fn at(scenario_js: JsValue, t: f64) -> Result<JsValue, JsError> {
    let s = scenario(&scenario_js)?;
    to_js(&crate::model::predict::at(&s, t).map_err(js_error)?)
}

/// `drawChart(canvas, scenario, {quantity, zoom, log, scale})`: one of the
/// calculator's charts at the canvas's pixel size; returns the plot area
/// `{left, top, width, height, start, end}` (the window drawn, s).
#[wasm_bindgen(js_name = drawChart)]
pub fn draw_chart(
    canvas: JsValue,
    scenario_js: JsValue,
    options: JsValue,
) -> Result<JsValue, JsError> {
    let s = scenario(&scenario_js)?;
    let opts: chart::calculator::ChartOptions = from_js(&options, "chart")?;
    to_js(&chart::calculator::draw(&area(canvas).map_err(js_error)?, &s, &opts).map_err(js_error)?)
}

/// `chartSvg(scenario, options, width, height)`: the same chart as SVG text.
#[wasm_bindgen(js_name = chartSvg)]
pub fn chart_svg(
    scenario_js: JsValue,
    options: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    let s = scenario(&scenario_js)?;
    let opts: chart::calculator::ChartOptions = from_js(&options, "chart")?;
    chart::calculator::svg(&s, &opts, width, height).map_err(js_error)
}

/// `insAt(scenario, t)`: `{rotating, fixed}` INS errors at time t (s), exact
/// (`rotating.position` is [N, E], as in `predict`'s `ins`).
#[wasm_bindgen(js_name = insAt)]
pub fn ins_at(scenario_js: JsValue, t: f64) -> Result<JsValue, JsError> {
    let (s, i) = scenario_and_ins(&scenario_js)?;
    to_js(&crate::model::ins::at(&s, &i, t).map_err(js_error)?)
}

/// `drawInsChart(canvas, scenario, {shown: "position" | "velocity" |
/// "heading", log, scale})`: an INS chart, fixed vs rotating; returns the
/// plot area `{left, top, width, height, start, end}` (the window drawn, s).
#[wasm_bindgen(js_name = drawInsChart)]
pub fn draw_ins_chart(
    canvas: JsValue,
    scenario_js: JsValue,
    options: JsValue,
) -> Result<JsValue, JsError> {
    let (s, i) = scenario_and_ins(&scenario_js)?;
    let opts: chart::ins::InsChartOptions = from_js(&options, "chart")?;
    to_js(&chart::ins::draw(&area(canvas).map_err(js_error)?, &s, &i, &opts).map_err(js_error)?)
}

/// `insChartSvg(scenario, options, width, height)`: the same chart as SVG text.
#[wasm_bindgen(js_name = insChartSvg)]
pub fn ins_chart_svg(
    scenario_js: JsValue,
    options: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    let (s, i) = scenario_and_ins(&scenario_js)?;
    let opts: chart::ins::InsChartOptions = from_js(&options, "chart")?;
    chart::ins::svg(&s, &i, &opts, width, height).map_err(js_error)
}

// --- the simulation -----------------------------------------------------------

/// `schemePresets(omega)`: the ready-made rotation schemes at rate ω,
/// `[{id, label, source, scheme}]`.
#[wasm_bindgen(js_name = schemePresets)]
pub fn scheme_presets(omega: f64) -> Result<JsValue, JsError> {
    to_js(&crate::sim::scheme::presets(omega))
}

/// `retiredSchemes()`: presets no longer offered, `[{id, label, note,
/// scheme}]`, so that an old link naming one opens its scheme as a custom one.
#[wasm_bindgen(js_name = retiredSchemes)]
pub fn retired_schemes() -> Result<JsValue, JsError> {
    to_js(&crate::sim::scheme::retired_presets())
}

/// `simulationWork(input)`: `{run, compare}`, the integration steps the run
/// (or Monte Carlo) and a scheme comparison of the input take, checked as
/// they would be: the page's time estimate before it starts.
#[wasm_bindgen(js_name = simulationWork)]
pub fn simulation_work(input: JsValue) -> Result<JsValue, JsError> {
    let (_, sim, plan, ins) = simulation_input(&input)?;
    to_js(&sim.work_of(&plan, ins.is_some()))
}

/// `simulateOne(input, progress)`: one run, decimated (the CLI's JSON for
/// runs = 1, the INS model's with `ins`). Meant for a Web Worker; cancel
/// by terminating the worker.
#[wasm_bindgen(js_name = simulateOne)]
pub fn simulate_one(input: JsValue, progress: js_sys::Function) -> Result<JsValue, JsError> {
    let (s, sim, plan, ins) = simulation_input(&input)?;
    let on = On::of(ins.as_ref());
    to_js(&navigation::single(&s, on, &sim, &plan, 1, &mut reporter(&progress)).map_err(js_error)?)
}

/// A short Monte Carlo on each navigation model, for a worker to run once
/// after it starts. V8 runs WebAssembly first as baseline code and swaps in
/// its optimised code only at a function's next call, and a job is one
/// call: a worker's first `simulateRuns` ran whole in baseline code (1000
/// INS runs of docs/performance.md's benchmark in the page: 52 s, against 35 s once
/// warmed). These calls take the hot paths through the swap beforehand.
const WARM_UP: [&str; 2] = [
    r#"{"bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 30, "specific_force": [0, 9.80665, 0],
        "simulation": {"sample_rate": 100, "rotation": {"kind": "continuous", "rate": 0.63},
          "runs": 8, "points": 10, "seed": 1,
          "noise": {"vrw": [1e-3, 1e-3, 1e-3], "bias_instability": [1e-4, 1e-4, 1e-4],
                    "correlation_time": [50, 50, 50]}}}"#,
    r#"{"bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 30, "specific_force": [0, 9.80665, 0], "ins": {"latitude": 0.87},
        "simulation": {"sample_rate": 100, "rotation": {"kind": "continuous", "rate": 0.63},
          "runs": 8, "points": 10, "seed": 1,
          "noise": {"vrw": [1e-3, 1e-3, 1e-3], "bias_instability": [1e-4, 1e-4, 1e-4],
                    "correlation_time": [50, 50, 50],
                    "gyro": {"arw": [1e-5, 1e-5, 1e-5], "bias_instability": [1e-6, 1e-6, 1e-6],
                             "correlation_time": [50, 50, 50]}}}}"#,
];

/// `warmUp()`: runs the `WARM_UP` Monte Carlos three times each (about
/// 40 ms in Node), so that a worker's first job runs optimised code.
#[wasm_bindgen(js_name = warmUp)]
pub fn warm_up() -> Result<(), JsError> {
    let mut quiet = |_: f64, _: f64| crate::sim::Control::Continue;
    for _ in 0..3 {
        for text in WARM_UP {
            let (s, sim, ins) = crate::input::simulate(text).map_err(js_error)?;
            let plan = sim.plan(&s).map_err(js_error)?;
            let on = On::of(ins.as_ref());
            navigation::runs_flat(&s, on, &sim, &plan, 0, sim.runs, &mut quiet)
                .map_err(js_error)?;
        }
    }
    Ok(())
}

/// `insSchemeExact(input)`: with `ins`, the scheme's errors at T without
/// noise, exact (`{attitude, velocity, position}`), or null when it ramps.
#[wasm_bindgen(js_name = insSchemeExact)]
pub fn ins_scheme_exact(input: JsValue) -> Result<JsValue, JsError> {
    let (s, sim, _, ins) = simulation_input(&input)?;
    let Some(i) = ins else {
        return Ok(JsValue::NULL);
    };
    match crate::sim::inertial::exact::at_end(&s, &i, &sim.rotation).map_err(js_error)? {
        Some(x) => to_js(&x),
        None => Ok(JsValue::NULL),
    }
}

/// `simulateRuns(input, first, count, progress)`: Monte Carlo runs
/// first..first+count on the output grid: `{values, finals}` as
/// Float64Arrays, run-major × points × W and count × W: W = 6 (V then S,
/// x y z each, `montecarlo::Runs`) or with `ins` 7 (the INS state:
/// attitude N E D, velocity N E, position N E).
#[wasm_bindgen(js_name = simulateRuns)]
pub fn simulate_runs(
    input: JsValue,
    first: f64,
    count: f64,
    progress: js_sys::Function,
) -> Result<Object, JsError> {
    let (s, sim, plan, ins) = simulation_input(&input)?;
    let whole = |name: &str, v: f64| {
        if v.is_finite() && v.fract() == 0.0 && (0.0..=u32::MAX as f64).contains(&v) {
            Ok(v as u64)
        } else {
            Err(js_error(Error::field(
                name,
                format!("{v} is not a whole number of runs"),
            )))
        }
    };
    let (first, count) = (whole("first", first)?, whole("count", count)?);
    sim.check_share(first, count).map_err(js_error)?;
    let (first, count) = (first as usize, count as usize);
    let mut report = reporter(&progress);
    let on = On::of(ins.as_ref());
    let (values, finals) =
        navigation::runs_flat(&s, on, &sim, &plan, first, count, &mut report).map_err(js_error)?;
    let obj = Object::new();
    set(&obj, "values", &Float64Array::from(values.as_slice()))?;
    set(&obj, "finals", &Float64Array::from(finals.as_slice()))?;
    Ok(obj)
}

/// `simulationStats(input, values, finals)`: the Monte Carlo statistics and
/// analytic envelope from every run's `simulateRuns` output, concatenated
/// in run order (the CLI's JSON for runs > 1).
#[wasm_bindgen(js_name = simulationStats)]
pub fn simulation_stats(
    input: JsValue,
    values: JsValue,
    finals: JsValue,
) -> Result<JsValue, JsError> {
    let (s, sim, plan, ins) = simulation_input(&input)?;
    let (values, finals) = (floats_arg(values, "values")?, floats_arg(finals, "finals")?);
    let on = On::of(ins.as_ref());
    let text = navigation::stats_json(&s, on, &sim, &plan, values.to_vec(), &finals.to_vec())
        .map_err(js_error)?;
    JSON::parse(&text).map_err(|_| JsError::new("internal: the result is not JSON"))
}

/// `simulationCsv(input, result, comparison?)`: `rotmod simulate --format
/// csv` of what the page ran: `result` is `simulateOne`'s or
/// `simulationStats`' object (or null for a comparison alone), `comparison`
/// `compareSchemes`' rows (or null).
#[wasm_bindgen(js_name = simulationCsv)]
pub fn simulation_csv(
    input: JsValue,
    result: JsValue,
    comparison: JsValue,
) -> Result<String, JsError> {
    let (s, sim, _, ins) = simulation_input(&input)?;
    let given = |v: JsValue, what: &str| -> Result<Option<String>, JsError> {
        if v.is_null() || v.is_undefined() {
            return Ok(None);
        }
        json_text_within(
            &v,
            &format!("{what} must be a plain object"),
            MAX_RESULT_BYTES,
        )
        .map(Some)
    };
    let (result, comparison) = (given(result, "result")?, given(comparison, "comparison")?);
    navigation::csv_of(
        &s,
        On::of(ins.as_ref()),
        &sim,
        result.as_deref(),
        comparison.as_deref(),
    )
    .map_err(js_error)
}

/// `compareSchemes(input, progress)`: `rotation` and each of
/// `simulation.compare`, one run each on the same sensor and noise.
#[wasm_bindgen(js_name = compareSchemes)]
pub fn compare_schemes(input: JsValue, progress: js_sys::Function) -> Result<JsValue, JsError> {
    let (s, sim, _, ins) = simulation_input(&input)?;
    let on = On::of(ins.as_ref());
    to_js(&navigation::compare(&s, on, &sim, 1, &mut reporter(&progress)).map_err(js_error)?)
}

/// `drawSimulation(canvas, input, result, options)`: the simulation chart
/// of `result` (`{single: simulateOne's}` or `{stats: simulationStats'}`)
/// for the input that made it: options `{quantity, axis, log, beside,
/// scale, window}` for the open-loop model, `{shown: position | velocity |
/// heading, axis: 0 north | 1 east, log, beside, scale, window}` with `ins`.
#[wasm_bindgen(js_name = drawSimulation)]
pub fn draw_simulation(
    canvas: JsValue,
    input: JsValue,
    result: JsValue,
    options: JsValue,
) -> Result<JsValue, JsError> {
    let (s, sim, _, ins) = simulation_input(&input)?;
    let root = area(canvas).map_err(js_error)?;
    let (result, options) = (result_text(result)?, options_text(&options)?);
    let on = On::of(ins.as_ref());
    to_js(&chart::simulation::draw(&root, &s, on, &sim, &result, &options).map_err(js_error)?)
}

/// `simulationSvg(input, result, options, width, height)`: the same as SVG text.
#[wasm_bindgen(js_name = simulationSvg)]
pub fn simulation_svg(
    input: JsValue,
    result: JsValue,
    options: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    let (s, sim, _, ins) = simulation_input(&input)?;
    let (result, options) = (result_text(result)?, options_text(&options)?);
    let on = On::of(ins.as_ref());
    chart::simulation::svg(&s, on, &sim, &result, &options, width, height).map_err(js_error)
}

/// `drawSchemes(canvas, comparison, {labels, scale})`: the scheme
/// comparison (`compareSchemes`' rows) as bars.
#[wasm_bindgen(js_name = drawSchemes)]
pub fn draw_schemes(canvas: JsValue, rows: JsValue, options: JsValue) -> Result<(), JsError> {
    let rows: Vec<chart::schemes::SchemeBar> = result_from_js(rows, "comparison")?;
    let opts: chart::schemes::SchemesOptions = from_js(&options, "chart")?;
    chart::schemes::draw(&area(canvas).map_err(js_error)?, &rows, &opts).map_err(js_error)
}

/// `schemesSvg(comparison, options, width, height)`: the same as SVG text.
#[wasm_bindgen(js_name = schemesSvg)]
pub fn schemes_svg(
    rows: JsValue,
    options: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    let rows: Vec<chart::schemes::SchemeBar> = result_from_js(rows, "comparison")?;
    let opts: chart::schemes::SchemesOptions = from_js(&options, "chart")?;
    chart::schemes::svg(&rows, &opts, width, height).map_err(js_error)
}

// --- sizing -------------------------------------------------------------------

/// `size({…scenario, requirement: {position, velocity, max_rate, max_duration}})`:
/// the answers of `rotmod size`.
#[wasm_bindgen]
pub fn size(input: JsValue) -> Result<JsValue, JsError> {
    let (s, req, ins, scheme) = sizing_input(&input)?;
    match ins {
        Some(i) => to_js(
            &crate::sizing::inertial::size_with(&s, &i, &req, scheme.as_ref(), &mut |_, _| {
                crate::sim::Control::Continue
            })
            .map_err(js_error)?,
        ),
        None => to_js(&crate::sizing::size(&s, &req)),
    }
}

/// `sizeScheme({…scenario, ins, requirement, simulation: {rotation}})`:
/// that scheme against the budget on the INS model, as `rotmod size
/// --schemes` gives each preset: {scheme, meets, peaks, duration, rate}.
#[wasm_bindgen(js_name = sizeScheme)]
pub fn size_scheme(input: JsValue) -> Result<JsValue, JsError> {
    let (s, req, ins, scheme) = sizing_input(&input)?;
    let (Some(i), Some(scheme)) = (ins, scheme) else {
        return Err(js_error(Error::field(
            "simulation.rotation",
            "is required here, with `ins`: the scheme compared on the INS model".into(),
        )));
    };
    to_js(&crate::sizing::inertial::verdict(&s, &i, &req, &scheme).map_err(js_error)?)
}

fn sweep_of(
    scenario_js: &JsValue,
    omega: &JsValue,
    duration: &JsValue,
) -> Result<crate::sizing::sweep::Sweep, JsError> {
    use crate::sizing::sweep::{sweep, sweep_ins, Axis};
    let (s, ins) = scenario_with_ins(scenario_js)?;
    let omega = Axis::omega("omega", &text_arg(omega, "omega")?).map_err(js_error)?;
    let duration =
        Axis::duration("duration", &text_arg(duration, "duration")?).map_err(js_error)?;
    match ins {
        Some(i) => sweep_ins(&s, &i, &omega, &duration),
        None => sweep(&s, &omega, &duration),
    }
    .map_err(js_error)
}

/// `sweep(scenario, "a:b:n", "a:b:n")`: horizontal errors over rates × times
/// (the `rotmod sweep` grid): `{omega, duration, velocity, position,
/// fixed: {velocity, position}}`, grids row-major by duration, every leaf a
/// Float64Array.
#[wasm_bindgen]
pub fn sweep(scenario_js: JsValue, omega: JsValue, duration: JsValue) -> Result<JsValue, JsError> {
    let sw = sweep_of(&scenario_js, &omega, &duration)?;
    let obj = Object::new();
    let arr = |v: &[f64]| Float64Array::from(v);
    set(&obj, "omega", &arr(&sw.omega))?;
    set(&obj, "duration", &arr(&sw.duration))?;
    for (key, grid) in [("velocity", &sw.velocity), ("position", &sw.position)] {
        let flat: Vec<f64> = grid.iter().flatten().copied().collect();
        set(&obj, key, &arr(&flat))?;
    }
    let fixed = Object::new();
    let fv: Vec<f64> = sw.fixed.iter().map(|h| h.velocity).collect();
    let fp: Vec<f64> = sw.fixed.iter().map(|h| h.position).collect();
    set(&fixed, "velocity", &arr(&fv))?;
    set(&fixed, "position", &arr(&fp))?;
    set(&obj, "fixed", &fixed)?;
    Ok(obj.into())
}

/// `sweepCsv(scenario, "a:b:n", "a:b:n")`: the grid as `rotmod sweep
/// --format csv` prints it.
#[wasm_bindgen(js_name = sweepCsv)]
pub fn sweep_csv(
    scenario_js: JsValue,
    omega: JsValue,
    duration: JsValue,
) -> Result<String, JsError> {
    let (s, ins) = scenario_with_ins(&scenario_js)?;
    let sw = sweep_of(&scenario_js, &omega, &duration)?;
    Ok(match ins {
        Some(i) => crate::sizing::sweep::csv_ins(&sw, &s, &i),
        None => crate::sizing::sweep::csv(&sw, &s),
    })
}

/// `drawSizingRate(canvas, {…scenario, requirement}, {marker, scale})`: the
/// error at T against the rate, by source, with the budget and ω* (`marker`).
#[wasm_bindgen(js_name = drawSizingRate)]
pub fn draw_sizing_rate(canvas: JsValue, input: JsValue, options: JsValue) -> Result<(), JsError> {
    sizing_chart(&input, &options, |s, req, opts, ins, _| {
        chart::sizing_rate::draw(&area(canvas)?, s, req, opts, ins)
    })
}

/// `sizingRateSvg(input, options, width, height)`.
#[wasm_bindgen(js_name = sizingRateSvg)]
pub fn sizing_rate_svg(
    input: JsValue,
    options: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    sizing_chart(&input, &options, |s, req, opts, ins, _| {
        chart::sizing_rate::svg(s, req, opts, ins, width, height)
    })
}

/// `drawSizingTime(canvas, {…scenario, requirement}, {marker, scale})`: the
/// error against the mission time, with the budget and T* (`marker`).
#[wasm_bindgen(js_name = drawSizingTime)]
pub fn draw_sizing_time(canvas: JsValue, input: JsValue, options: JsValue) -> Result<(), JsError> {
    sizing_chart(&input, &options, |s, req, opts, ins, p| {
        chart::sizing_time::draw(&area(canvas)?, s, req, opts, ins, p)
    })
}

/// `sizingTimeSvg(input, options, width, height)`.
#[wasm_bindgen(js_name = sizingTimeSvg)]
pub fn sizing_time_svg(
    input: JsValue,
    options: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    sizing_chart(&input, &options, |s, req, opts, ins, p| {
        chart::sizing_time::svg(s, req, opts, ins, p, width, height)
    })
}

/// `sizingGrid({…scenario, requirement})`: the heat map's cells, for a
/// worker to compute and `drawSizingHeatmap` to paint: `{axes, log, omega,
/// duration, velocity, position, fixed, here}`, the last six `Float64Array`s
/// (cells row-major by duration; `fixed` as (velocity, position) pairs per
/// duration; `here` the scenario's (ω, T), marked on the map), so that
/// passing them between threads is a copy, not a parse.
#[wasm_bindgen(js_name = sizingGrid)]
pub fn sizing_grid(input: JsValue) -> Result<JsValue, JsError> {
    let (s, req, ins, _) = sizing_input(&input)?;
    let g = chart::heatmap::sizing_grid(&s, &req, ins.as_ref()).map_err(js_error)?;
    let obj = Object::new();
    let put = |k: &str, v: &JsValue| Reflect::set(&obj, &k.into(), v).map(|_| ());
    let flat = |rows: &[Vec<f64>]| Float64Array::from(rows.concat().as_slice());
    let fixed: Vec<f64> = g
        .sweep
        .fixed
        .iter()
        .flat_map(|h| [h.velocity, h.position])
        .collect();
    let fail = |_| JsError::new("cannot build the heat map's grid");
    put("axes", &to_js(&g.axes)?).map_err(fail)?;
    put("log", &g.log.into()).map_err(fail)?;
    put("here", &Float64Array::from(g.here.as_slice())).map_err(fail)?;
    put("omega", &Float64Array::from(g.sweep.omega.as_slice())).map_err(fail)?;
    put("duration", &Float64Array::from(g.sweep.duration.as_slice())).map_err(fail)?;
    put("velocity", &flat(&g.sweep.velocity)).map_err(fail)?;
    put("position", &flat(&g.sweep.position)).map_err(fail)?;
    put("fixed", &Float64Array::from(fixed.as_slice())).map_err(fail)?;
    Ok(obj.into())
}

/// A grid `sizingGrid` made, read back; any other value is refused with
/// the part that is wrong named.
fn grid_from_js(v: &JsValue) -> Result<chart::heatmap::SizingGrid, JsError> {
    let array = |k: &str| -> Result<Vec<f64>, JsError> {
        Reflect::get(v, &k.into())
            .ok()
            .and_then(|a| a.dyn_into::<Float64Array>().ok())
            .map(|a| a.to_vec())
            .ok_or_else(|| {
                JsError::new(&format!(
                    "grid.{k}: must be a Float64Array (from sizingGrid)"
                ))
            })
    };
    let (omega, duration) = (array("omega")?, array("duration")?);
    let (n, m) = (omega.len(), duration.len());
    let rows = |k: &str| -> Result<Vec<Vec<f64>>, JsError> {
        let a = array(k)?;
        if n.checked_mul(m) != Some(a.len()) || n == 0 {
            return Err(JsError::new(&format!(
                "grid.{k}: {} values; allowed: {m} × {n}",
                a.len()
            )));
        }
        Ok(a.chunks(n).map(|r| r.to_vec()).collect())
    };
    let (velocity, position) = (rows("velocity")?, rows("position")?);
    let fixed = array("fixed")?;
    if fixed.len() != 2 * m {
        return Err(JsError::new(&format!(
            "grid.fixed: {} values; allowed: 2 × {m}",
            fixed.len()
        )));
    }
    let axes = Reflect::get(v, &"axes".into()).map_err(|_| JsError::new("grid.axes: missing"))?;
    let here = array("here")?;
    let here: [f64; 2] = here.try_into().map_err(|h: Vec<f64>| {
        JsError::new(&format!("grid.here: {} values; allowed: 2 (ω, T)", h.len()))
    })?;
    Ok(chart::heatmap::SizingGrid {
        axes: from_js(&axes, "grid.axes")?,
        log: Reflect::get(v, &"log".into())
            .ok()
            .and_then(|l| l.as_bool())
            .unwrap_or(false),
        here,
        sweep: crate::sizing::sweep::Sweep {
            omega,
            duration,
            velocity,
            position,
            fixed: fixed
                .chunks(2)
                .map(|p| crate::model::nav::Horizontal {
                    velocity: p[0],
                    position: p[1],
                })
                .collect(),
        },
    })
}

/// `drawSizingHeatmap(canvas, {…scenario, requirement}, scale, grid?)`: the
/// (ω, T) heat map with the budget contour (the cells go onto the canvas
/// as one image), from `grid` (`sizingGrid`'s) when given, else computed
/// here; returns its axes `{omega, duration}` as `rotmod sweep` takes them.
#[wasm_bindgen(js_name = drawSizingHeatmap)]
pub fn draw_sizing_heatmap(
    canvas: JsValue,
    input: JsValue,
    scale: f64,
    grid: JsValue,
) -> Result<JsValue, JsError> {
    use wasm_bindgen::Clamped;
    let (s, req, ins, _) = sizing_input(&input)?;
    let grid: chart::heatmap::SizingGrid = if grid.is_undefined() || grid.is_null() {
        chart::heatmap::sizing_grid(&s, &req, ins.as_ref()).map_err(js_error)?
    } else {
        grid_from_js(&grid)?
    };
    let backend = canvas_backend(canvas).map_err(js_error)?;
    let ctx = backend.context().clone();
    let mut paint = |x: i32, y: i32, w: u32, h: u32, rgba: &[u8]| -> Result<(), Error> {
        let cannot = |_| Error::Draw("cannot paint the heat map's cells".to_string());
        let img = web_sys::ImageData::new_with_u8_clamped_array_and_sh(Clamped(rgba), w, h)
            .map_err(cannot)?;
        ctx.put_image_data(&img, x as f64, y as f64).map_err(cannot)
    };
    chart::heatmap::draw_sizing_grid(
        &backend.into_drawing_area(),
        &grid,
        &req,
        scale,
        Some(&mut paint),
    )
    .map_err(js_error)?;
    to_js(&grid.axes)
}

/// `sizingHeatmapSvg(input, width, height)`: the heat map as SVG.
#[wasm_bindgen(js_name = sizingHeatmapSvg)]
pub fn sizing_heatmap_svg(input: JsValue, width: u32, height: u32) -> Result<String, JsError> {
    let (s, req, ins, _) = sizing_input(&input)?;
    chart::heatmap::sizing_svg(&s, &req, ins.as_ref(), width, height).map_err(js_error)
}

/// `drawSensors(canvas, {…scenario, requirement}, {sensors, scale})`: the
/// sensors (`"entered"` or preset ids) compared on the scenario's mission.
#[wasm_bindgen(js_name = drawSensors)]
pub fn draw_sensors(canvas: JsValue, input: JsValue, options: JsValue) -> Result<(), JsError> {
    sizing_chart(&input, &options, |s, req, opts, ins, p| {
        chart::sensors::draw(&area(canvas)?, s, req, opts, ins, p)
    })
}

/// `sensorsSvg(input, options, width, height)`.
#[wasm_bindgen(js_name = sensorsSvg)]
pub fn sensors_svg(
    input: JsValue,
    options: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    sizing_chart(&input, &options, |s, req, opts, ins, p| {
        chart::sensors::svg(s, req, opts, ins, p, width, height)
    })
}
