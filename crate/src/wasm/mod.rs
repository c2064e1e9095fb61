//! The JavaScript facade: convert, validate, call the core, convert back.
//!
//! Inputs are plain JS objects with the CLI's JSON shape (SI units), parsed
//! by the CLI's own parser; results
//! have the same keys as `rotmod predict`. Every failure is thrown as a JS
//! `Error` carrying the CLI's message (field path, value, allowed range);
//! a panic, which would be a bug, reaches the console through
//! `console_error_panic_hook` instead of an opaque trap.

pub mod canvas;

use js_sys::{Array, Float64Array, Object, Reflect, JSON};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use plotters::prelude::IntoDrawingArea;
use web_sys::HtmlCanvasElement;

use crate::chart::{self as plot, ChartOptions};
use crate::error::Error;
use crate::model::nav::Series;
use crate::scenario::Scenario;
use canvas::Canvas;

#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

fn js_error(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

/// The first number that is not finite, with its path (JSON cannot carry one,
/// so it is reported here, before the object is turned into JSON text).
fn non_finite(v: &JsValue, path: &str, depth: usize) -> Option<(String, f64)> {
    if let Some(n) = v.as_f64() {
        return (!n.is_finite()).then(|| (path.to_string(), n));
    }
    if depth == 0 {
        return None;
    }
    if Array::is_array(v) {
        return Array::from(v)
            .iter()
            .enumerate()
            .find_map(|(i, x)| non_finite(&x, &format!("{path}[{i}]"), depth - 1));
    }
    if v.is_object() {
        return Object::entries(v.unchecked_ref()).iter().find_map(|entry| {
            let pair = Array::from(&entry);
            let key = pair.get(0).as_string().unwrap_or_default();
            let sub = if path.is_empty() {
                key
            } else {
                format!("{path}.{key}")
            };
            non_finite(&pair.get(1), &sub, depth - 1)
        });
    }
    None
}

/// The JS value as JSON text for the CLI's parser, after refusing any
/// number that is not finite (JSON cannot carry one).
fn json_text(value: &JsValue, what: &str) -> Result<String, JsError> {
    if let Some((path, n)) = non_finite(value, "", 6) {
        return Err(js_error(Error::field(
            &path,
            format!("{n} is not a finite number"),
        )));
    }
    JSON::stringify(value)
        .ok()
        .and_then(|t| t.as_string())
        .ok_or_else(|| JsError::new(&format!("(root): {what}")))
}

/// The parser's error for a JS caller: positions in text the caller never
/// wrote mean nothing to it.
fn input_error(e: Error) -> JsError {
    match e {
        Error::Field { path, message } => {
            let message = match message.rfind(" at line ") {
                Some(i) => message[..i].to_string(),
                None => message,
            };
            js_error(Error::Field { path, message })
        }
        other => js_error(other),
    }
}

/// The scenario through the very parser the CLI uses, so that unknown
/// fields and wrong types get the CLI's messages.
fn scenario(value: JsValue) -> Result<Scenario, JsError> {
    let text = json_text(&value, "the scenario must be a plain object of numbers")?;
    Scenario::from_json(&text).map_err(input_error)
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("internal: cannot convert the result: {e}")))
}

/// `predict(scenario)`: the prediction object, as `rotmod predict` prints it.
#[wasm_bindgen]
pub fn predict(scenario_js: JsValue) -> Result<JsValue, JsError> {
    let s = scenario(scenario_js)?;
    to_js(&crate::predict(&s))
}

/// `table2()`: the rows of `rotmod table2 --format json`.
#[wasm_bindgen]
pub fn table2() -> Result<JsValue, JsError> {
    to_js(&crate::model::table2::rows())
}

fn set(obj: &Object, key: &str, value: &JsValue) -> Result<(), JsError> {
    Reflect::set(obj, &JsValue::from_str(key), value)
        .map(|_| ())
        .map_err(|_| JsError::new("internal: cannot build the result object"))
}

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

/// `curves(scenario, n)`: `{t, rotating: {velocity: [x, y, z], position: [x, y, z]}, fixed: …}`,
/// every leaf a `Float64Array` of n values at evenly spaced times in [0, T].
#[wasm_bindgen]
pub fn curves(scenario_js: JsValue, n: f64) -> Result<Object, JsError> {
    let s = scenario(scenario_js)?;
    let n = crate::model::predict::points(n).map_err(js_error)?;
    let c = crate::curves(&s, n).map_err(js_error)?;
    let obj = Object::new();
    set(&obj, "t", &Float64Array::from(c.t.as_slice()))?;
    set(&obj, "rotating", &series(&c.rotating)?)?;
    set(&obj, "fixed", &series(&c.fixed)?)?;
    Ok(obj)
}

/// `presets()`: every preset with its source and notes (see `presets.rs`).
#[wasm_bindgen]
pub fn presets() -> Result<JsValue, JsError> {
    to_js(&crate::model::presets::all())
}

/// `at(scenario, t)`: `{velocity, position}` at time t (s), rotating, exact.
#[wasm_bindgen]
pub fn at(scenario_js: JsValue, t: f64) -> Result<JsValue, JsError> {
    let s = scenario(scenario_js)?;
    if !(t.is_finite() && (0.0..=s.duration).contains(&t)) {
        return Err(JsError::new(&format!(
            "t: {t} is out of range; allowed: 0 ≤ t ≤ duration ({} s)",
            s.duration
        )));
    }
    to_js(&crate::model::closed_form::at(&s, t))
}

/// A chart's options or data from JS; `what` starts the error message.
fn from_js<T: serde::de::DeserializeOwned>(value: JsValue, what: &str) -> Result<T, JsError> {
    serde_wasm_bindgen::from_value(value).map_err(|e| JsError::new(&format!("{what}: {e}")))
}

fn chart_options(value: JsValue) -> Result<ChartOptions, JsError> {
    from_js(value, "chart options")
}

fn no_context() -> JsError {
    JsError::new("chart: no 2D context")
}

/// The canvas as a plotters drawing area.
fn canvas_area(
    canvas: HtmlCanvasElement,
) -> Result<plotters::prelude::DrawingArea<Canvas, plotters::coord::Shift>, JsError> {
    Ok(Canvas::new(canvas)
        .ok_or_else(no_context)?
        .into_drawing_area())
}

/// `drawChart(canvas, scenario, options)`: draws on the canvas at its pixel
/// size and returns the plot area `{left, top, width, height, duration}`.
#[wasm_bindgen(js_name = drawChart)]
pub fn draw_chart(
    canvas: HtmlCanvasElement,
    scenario_js: JsValue,
    options: JsValue,
) -> Result<JsValue, JsError> {
    let s = scenario(scenario_js)?;
    let opts = chart_options(options)?;
    to_js(&plot::draw(&canvas_area(canvas)?, &s, &opts).map_err(js_error)?)
}

/// `chartSvg(scenario, options, width, height)`: the same chart as SVG text.
#[wasm_bindgen(js_name = chartSvg)]
pub fn chart_svg(
    scenario_js: JsValue,
    options: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    let s = scenario(scenario_js)?;
    let opts = chart_options(options)?;
    plot::svg(&s, &opts, width, height).map_err(js_error)
}

/// A scenario object with its `simulation` object, through the CLI's parser.
fn simulation_input(
    value: &JsValue,
) -> Result<(Scenario, crate::sim::Simulation, crate::sim::Plan), JsError> {
    let text = json_text(value, "the input must be a plain object")?;
    let (s, sim) = crate::sim::parse(&text).map_err(input_error)?;
    let plan = sim.plan(&s).map_err(js_error)?;
    Ok((s, sim, plan))
}

/// Calls `progress(done, total)` from inside a run (JS exceptions ignored).
fn reporter(progress: &js_sys::Function) -> impl FnMut(f64, f64) -> crate::sim::Control + '_ {
    move |done, total| {
        let _ = progress.call2(
            &JsValue::NULL,
            &JsValue::from_f64(done),
            &JsValue::from_f64(total),
        );
        crate::sim::Control::Continue
    }
}

/// `simulateOne(input, progress)`: one run, decimated (the CLI's JSON for runs = 1).
/// Meant for a Web Worker; cancel by terminating the worker.
#[wasm_bindgen(js_name = simulateOne)]
pub fn simulate_one(input: JsValue, progress: js_sys::Function) -> Result<JsValue, JsError> {
    let (s, sim, plan) = simulation_input(&input)?;
    let one =
        crate::sim::report::single(&s, &sim, &plan, &mut reporter(&progress)).map_err(js_error)?;
    to_js(&one)
}

/// `simulateRuns(input, first, count, progress)`: Monte Carlo runs
/// first..first+count on the output grid: `{values, finals}` as
/// Float64Arrays (`montecarlo::Runs`' layout: run-major × points × 6, and
/// count × 6: V then S).
#[wasm_bindgen(js_name = simulateRuns)]
pub fn simulate_runs(
    input: JsValue,
    first: f64,
    count: f64,
    progress: js_sys::Function,
) -> Result<Object, JsError> {
    let (s, sim, plan) = simulation_input(&input)?;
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
    let runs = crate::sim::montecarlo::runs(
        &s,
        &sim,
        &plan,
        first as usize,
        count as usize,
        &mut reporter(&progress),
    )
    .map_err(js_error)?;
    let obj = Object::new();
    set(&obj, "values", &Float64Array::from(runs.values.as_slice()))?;
    set(
        &obj,
        "finals",
        &Float64Array::from(runs.flat_finals().as_slice()),
    )?;
    Ok(obj)
}

/// `simulationStats(input, values, finals)`: the Monte Carlo statistics and
/// analytic envelope from every run's `simulateRuns` output, concatenated
/// in run order (the CLI's JSON for runs > 1).
#[wasm_bindgen(js_name = simulationStats)]
pub fn simulation_stats(
    input: JsValue,
    values: Float64Array,
    finals: Float64Array,
) -> Result<JsValue, JsError> {
    let (s, sim, plan) = simulation_input(&input)?;
    let runs = crate::sim::montecarlo::Runs::from_flat(&sim, values.to_vec(), &finals.to_vec())
        .map_err(js_error)?;
    to_js(&crate::sim::montecarlo::summarise(&s, &sim, &plan, runs))
}

fn lines_chart(spec: JsValue) -> Result<plot::LinesChart, JsError> {
    from_js(spec, "chart")
}

/// `drawLines(canvas, chart)`: a chart of lines over time
/// (`{title, quantity, duration, scale, lines: [{label, color, dashed, t, v}]}`).
#[wasm_bindgen(js_name = drawLines)]
pub fn draw_lines(canvas: HtmlCanvasElement, spec: JsValue) -> Result<JsValue, JsError> {
    let chart = lines_chart(spec)?;
    to_js(&plot::draw_lines(&canvas_area(canvas)?, &chart).map_err(js_error)?)
}

/// `linesSvg(chart, width, height)`: the same as SVG text.
#[wasm_bindgen(js_name = linesSvg)]
pub fn lines_svg(spec: JsValue, width: u32, height: u32) -> Result<String, JsError> {
    plot::lines_svg(&lines_chart(spec)?, width, height).map_err(js_error)
}

/// `compareSchemes(input, progress)`: `rotation` and each of
/// `simulation.compare`, one run each on the same sensor and noise.
#[wasm_bindgen(js_name = compareSchemes)]
pub fn compare_schemes(input: JsValue, progress: js_sys::Function) -> Result<JsValue, JsError> {
    let (s, sim, _) = simulation_input(&input)?;
    to_js(&crate::sim::report::compare(&s, &sim, &mut reporter(&progress)).map_err(js_error)?)
}

/// `drawBars(canvas, {title, quantity, labels, values, series, budget, scale})`:
/// bars on a log scale, one group per label, one bar per series in each.
#[wasm_bindgen(js_name = drawBars)]
pub fn draw_bars(canvas: HtmlCanvasElement, spec: JsValue) -> Result<(), JsError> {
    let chart: plot::BarsChart = from_js(spec, "chart")?;
    plot::draw_bars(&canvas_area(canvas)?, &chart).map_err(js_error)
}

/// `barsSvg(spec, width, height)`: the same chart as SVG text.
#[wasm_bindgen(js_name = barsSvg)]
pub fn bars_svg(spec: JsValue, width: u32, height: u32) -> Result<String, JsError> {
    let chart: plot::BarsChart = from_js(spec, "chart")?;
    plot::bars_svg(&chart, width, height).map_err(js_error)
}

/// A scenario with one more member (`requirement`), through the CLI's parser.
fn sizing_input(value: JsValue) -> Result<(Scenario, crate::sizing::Requirement), JsError> {
    let text = json_text(&value, "the input must be a plain object of numbers")?;
    crate::sizing::parse(&text).map_err(input_error)
}

/// `size({…scenario, requirement: {position, velocity, max_rate, max_duration}})`:
/// the answers of `rotmod size`.
#[wasm_bindgen]
pub fn size(input: JsValue) -> Result<JsValue, JsError> {
    let (s, req) = sizing_input(input)?;
    to_js(&crate::sizing::size(&s, &req))
}

fn sweep_of(
    scenario_js: JsValue,
    omega: &str,
    duration: &str,
) -> Result<(crate::sizing::sweep::Sweep, bool), JsError> {
    let s = scenario(scenario_js)?;
    let omega = crate::sizing::sweep::Axis::omega("omega", omega).map_err(js_error)?;
    let duration = crate::sizing::sweep::Axis::duration("duration", duration).map_err(js_error)?;
    let sw = crate::sizing::sweep::sweep(&s, &omega, &duration).map_err(js_error)?;
    Ok((sw, omega.log))
}

/// The sweep for JS: `{omega, duration: Float64Array, velocity, position:
/// Float64Array row-major by duration, fixed: {velocity, position}}`.
fn sweep_js(sw: &crate::sizing::sweep::Sweep) -> Result<JsValue, JsError> {
    let obj = Object::new();
    set(&obj, "omega", &Float64Array::from(sw.omega.as_slice()))?;
    set(
        &obj,
        "duration",
        &Float64Array::from(sw.duration.as_slice()),
    )?;
    for (key, grid) in [("velocity", &sw.velocity), ("position", &sw.position)] {
        let flat: Vec<f64> = grid.iter().flatten().copied().collect();
        set(&obj, key, &Float64Array::from(flat.as_slice()))?;
    }
    let fixed = Object::new();
    let fv: Vec<f64> = sw.fixed.iter().map(|h| h.velocity).collect();
    let fp: Vec<f64> = sw.fixed.iter().map(|h| h.position).collect();
    set(&fixed, "velocity", &Float64Array::from(fv.as_slice()))?;
    set(&fixed, "position", &Float64Array::from(fp.as_slice()))?;
    set(&obj, "fixed", &fixed)?;
    Ok(obj.into())
}

/// `sweep(scenario, "a:b:n", "a:b:n")`: horizontal errors over rates × times
/// (the `rotmod sweep` grid).
#[wasm_bindgen]
pub fn sweep(scenario_js: JsValue, omega: &str, duration: &str) -> Result<JsValue, JsError> {
    sweep_js(&sweep_of(scenario_js, omega, duration)?.0)
}

/// `sweepCsv(scenario, "a:b:n", "a:b:n")`: the grid as `rotmod sweep
/// --format csv` prints it.
#[wasm_bindgen(js_name = sweepCsv)]
pub fn sweep_csv(scenario_js: JsValue, omega: &str, duration: &str) -> Result<String, JsError> {
    Ok(crate::sizing::sweep::csv(
        &sweep_of(scenario_js, omega, duration)?.0,
    ))
}

/// `drawHeatmap(canvas, scenario, omega, duration, {position, budget, scale})`:
/// computes the sweep and draws it as a heat map with the budget contour, in
/// one call (no round trip of the grid through JS).
#[wasm_bindgen(js_name = drawHeatmap)]
pub fn draw_heatmap(
    canvas: HtmlCanvasElement,
    scenario_js: JsValue,
    omega: &str,
    duration: &str,
    opts: JsValue,
) -> Result<(), JsError> {
    use wasm_bindgen::Clamped;
    let opts: crate::chart::sizing::HeatOptions = from_js(opts, "options")?;
    let (sw, log) = sweep_of(scenario_js, omega, duration)?;
    let backend = Canvas::new(canvas).ok_or_else(no_context)?;
    let ctx = backend.context().clone();
    let mut paint = |x: i32, y: i32, w: u32, h: u32, rgba: &[u8]| -> Result<(), Error> {
        let cannot = |_| Error::field("chart", "cannot draw the heat map's cells".to_string());
        let img = web_sys::ImageData::new_with_u8_clamped_array_and_sh(Clamped(rgba), w, h)
            .map_err(cannot)?;
        ctx.put_image_data(&img, x as f64, y as f64).map_err(cannot)
    };
    crate::chart::sizing::draw_heatmap(
        &backend.into_drawing_area(),
        &sw,
        log,
        &opts,
        Some(&mut paint),
    )
    .map_err(js_error)
}

/// `heatmapSvg(scenario, omega, duration, options, width, height)`: the heat map as SVG.
#[wasm_bindgen(js_name = heatmapSvg)]
pub fn heatmap_svg(
    scenario_js: JsValue,
    omega: &str,
    duration: &str,
    opts: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    let opts: crate::chart::sizing::HeatOptions = from_js(opts, "options")?;
    let (sw, log) = sweep_of(scenario_js, omega, duration)?;
    crate::chart::sizing::heatmap_svg(&sw, log, &opts, width, height).map_err(js_error)
}

/// `drawXy(canvas, {title, x_desc, y_desc, x_log, lines: [{label, color, x, y}], budget, marker, scale})`.
#[wasm_bindgen(js_name = drawXy)]
pub fn draw_xy(canvas: HtmlCanvasElement, spec: JsValue) -> Result<(), JsError> {
    let chart: crate::chart::sizing::XyChart = from_js(spec, "chart")?;
    crate::chart::sizing::draw_xy(&canvas_area(canvas)?, &chart).map_err(js_error)
}

/// `xySvg(spec, width, height)`: the same chart as SVG text.
#[wasm_bindgen(js_name = xySvg)]
pub fn xy_svg(spec: JsValue, width: u32, height: u32) -> Result<String, JsError> {
    let chart: crate::chart::sizing::XyChart = from_js(spec, "chart")?;
    crate::chart::sizing::xy_svg(&chart, width, height).map_err(js_error)
}

/// `rateSources(scenario, "a:b:n")`: the horizontal errors at T against the
/// rate, total and by source: `{omega, velocity: {total, bias, scale_factor,
/// misalignment, angle_error}, position: {…}}`, every leaf a Float64Array.
#[wasm_bindgen(js_name = rateSources)]
pub fn rate_sources(scenario_js: JsValue, omega: &str) -> Result<JsValue, JsError> {
    let s = scenario(scenario_js)?;
    let omega = crate::sizing::sweep::Axis::omega("omega", omega).map_err(js_error)?;
    let sw = crate::sizing::sweep::sources_over_rate(&s, &omega);
    let obj = Object::new();
    set(&obj, "omega", &Float64Array::from(sw.omega.as_slice()))?;
    for (key, lines) in [("velocity", &sw.velocity), ("position", &sw.position)] {
        let q = Object::new();
        for (name, v) in [
            ("total", &lines.total),
            ("bias", &lines.bias),
            ("scale_factor", &lines.scale_factor),
            ("misalignment", &lines.misalignment),
            ("angle_error", &lines.angle_error),
        ] {
            set(&q, name, &Float64Array::from(v.as_slice()))?;
        }
        set(&obj, key, &q)?;
    }
    Ok(obj.into())
}
