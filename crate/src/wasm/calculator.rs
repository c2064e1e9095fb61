//! The calculator's exports: the prediction, its curves and charts, the
//! presets and units the page lists.

use js_sys::{Array, Float64Array, Object};
use wasm_bindgen::prelude::*;

use super::*;
use crate::chart;
use crate::error::Error;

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

/// `units()`: every kind's units, `{kind: [{id, label, si}]}`, the one
/// table of conversions (the page's own is checked against it).
#[wasm_bindgen]
pub fn units() -> Result<JsValue, JsError> {
    let table: std::collections::BTreeMap<&str, &[crate::units::Unit]> =
        crate::units::KINDS.iter().copied().collect();
    to_js(&table)
}

/// `limits()`: what each number of the scenario and the INS settings may
/// be, `[{path, bound: {kind, min?}, max, unit, allowed}]` (`[]` stands
/// for each entry of an array, `*` for each name): the table every
/// refusal's words come from.
#[wasm_bindgen]
pub fn limits() -> Result<JsValue, JsError> {
    to_js(&crate::limits::schema())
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
