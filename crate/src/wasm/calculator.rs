//! The calculator's exports: the prediction, its curves and charts, the
//! presets and units the page lists.

use js_sys::{Array, Float64Array, Object};
use wasm_bindgen::prelude::*;

use super::*;
use crate::chart;
use crate::error::Error;
use crate::navigation::chart::prediction::{self, PredictionChart};

/// `predict(scenario)`: the prediction object, as `rotmod predict` prints
/// it (with its `ins` section when the scenario has `ins`).
#[wasm_bindgen]
pub fn predict(scenario_js: JsValue) -> Result<JsValue, JsError> {
    to_js(&crate::navigation::predict::predict(&calculation(
        &scenario_js,
    )?))
}

/// `predictionCsv(scenario)`: the prediction as `rotmod predict --format csv` prints it.
#[wasm_bindgen(js_name = predictionCsv)]
pub fn prediction_csv(scenario_js: JsValue) -> Result<String, JsError> {
    let c = calculation(&scenario_js)?;
    Ok(crate::navigation::predict::csv(
        &crate::navigation::predict::predict(&c),
        &c,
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
    to_js(&crate::models::open_loop::table2::rows())
}

/// `presets()`: every preset with its source and notes.
#[wasm_bindgen]
pub fn presets() -> Result<JsValue, JsError> {
    to_js(&crate::presets::all())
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
    let p = crate::presets::find(&id)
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
    let crate::input::Calculation {
        scenario: s,
        ins,
        rotating,
    } = calculation(&scenario_js)?;
    let n = crate::models::open_loop::predict::points(n).map_err(js_error)?;
    let c = crate::curves(&s, n).map_err(js_error)?;
    let obj = Object::new();
    set(&obj, "t", &Float64Array::from(c.t.as_slice()))?;
    set(&obj, "rotating", &series(&c.rotating)?)?;
    set(&obj, "fixed", &series(&c.fixed)?)?;
    if let Some(ins) = ins {
        let ic = crate::models::ins::curves_on(&s, &ins, &rotating, n);
        let part = |p: &crate::models::ins::InsSeries| -> Result<JsValue, JsError> {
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
    crate::navigation::predict::curves_csv(&calculation(&scenario_js)?).map_err(js_error)
}

/// `new Prediction(scenario)`: a scenario (with `ins`, the INS model's
/// settings) read and checked once and kept in WASM, so that each redraw
/// (a zoom, a pan, the cursor's read-out) crosses the boundary with its
/// options alone. `free()` releases it.
#[wasm_bindgen]
pub struct Prediction {
    c: crate::input::Calculation,
}

#[wasm_bindgen]
impl Prediction {
    #[wasm_bindgen(constructor)]
    pub fn new(scenario_js: JsValue) -> Result<Prediction, JsError> {
        Ok(Prediction {
            c: calculation(&scenario_js)?,
        })
    }

    /// `result()`: what `predict` gives for the scenario.
    pub fn result(&self) -> Result<JsValue, JsError> {
        to_js(&crate::navigation::predict::predict(&self.c))
    }

    /// `draw(canvas, options)`: one of the calculator's charts — the open-loop
    /// model's `{quantity, zoom, log, scale, window}` or, with `ins`, the INS
    /// model's `{shown: "position" | "velocity" | "heading", log, scale,
    /// window}`; returns the plot area `{left, top, width, height, start, end}`.
    pub fn draw(&self, canvas: JsValue, options: JsValue) -> Result<JsValue, JsError> {
        self.draw_with(canvas, chart_of(&options, false)?)
    }

    /// `svg(options, width, height)`: the same chart as SVG text.
    pub fn svg(&self, options: JsValue, width: u32, height: u32) -> Result<String, JsError> {
        self.svg_with(chart_of(&options, false)?, width, height)
    }

    /// `at(t)`: `{velocity, position}` at time t (s), rotating, exact.
    pub fn at(&self, t: f64) -> Result<JsValue, JsError> {
        to_js(&crate::models::open_loop::predict::at(&self.c.scenario, t).map_err(js_error)?)
    }

    /// `insAt(t)`: `{rotating, fixed}` INS errors at time t (s), exact.
    #[wasm_bindgen(js_name = insAt)]
    pub fn ins_at(&self, t: f64) -> Result<JsValue, JsError> {
        let c = &self.c;
        let ins = crate::models::ins::required(c.ins.as_ref()).map_err(js_error)?;
        to_js(&crate::models::ins::at_on(&c.scenario, ins, &c.rotating, t).map_err(js_error)?)
    }
}

impl Prediction {
    fn draw_with(&self, canvas: JsValue, chart: PredictionChart) -> Result<JsValue, JsError> {
        let root = area(canvas).map_err(js_error)?;
        to_js(&prediction::draw(&root, &self.c, &chart).map_err(js_error)?)
    }

    fn svg_with(&self, chart: PredictionChart, width: u32, height: u32) -> Result<String, JsError> {
        prediction::svg(&self.c, &chart, width, height).map_err(js_error)
    }
}

/// A calculator chart's options from JS: an INS chart's where `ins`, else
/// by their own fields ([`PredictionChart::read`]).
fn chart_of(options: &JsValue, ins: bool) -> Result<PredictionChart, JsError> {
    let text = options_text(options)?;
    if ins {
        crate::error::parse_json_in(&text, "chart")
            .map(PredictionChart::Ins)
            .map_err(js_error)
    } else {
        PredictionChart::read(&text).map_err(js_error)
    }
}

/// `at(scenario, t)`: `{velocity, position}` at time t (s), rotating, exact.
#[wasm_bindgen]
pub fn at(scenario_js: JsValue, t: f64) -> Result<JsValue, JsError> {
    Prediction::new(scenario_js)?.at(t)
}

/// `drawChart(canvas, scenario, options)`: one [`Prediction`]'s chart
/// drawn once (for a caller that keeps no handle); the plot area.
#[wasm_bindgen(js_name = drawChart)]
pub fn draw_chart(
    canvas: JsValue,
    scenario_js: JsValue,
    options: JsValue,
) -> Result<JsValue, JsError> {
    Prediction::new(scenario_js)?.draw(canvas, options)
}

/// `chartSvg(scenario, options, width, height)`: the same chart as SVG text.
#[wasm_bindgen(js_name = chartSvg)]
pub fn chart_svg(
    scenario_js: JsValue,
    options: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    Prediction::new(scenario_js)?.svg(options, width, height)
}

/// `insAt(scenario, t)`: `{rotating, fixed}` INS errors at time t (s), exact
/// (`rotating.position` is [N, E], as in `predict`'s `ins`).
#[wasm_bindgen(js_name = insAt)]
pub fn ins_at(scenario_js: JsValue, t: f64) -> Result<JsValue, JsError> {
    Prediction::new(scenario_js)?.ins_at(t)
}

/// `drawInsChart(canvas, scenario, {shown, log, scale, window})`: an INS
/// chart, fixed vs rotating, drawn once; the plot area.
#[wasm_bindgen(js_name = drawInsChart)]
pub fn draw_ins_chart(
    canvas: JsValue,
    scenario_js: JsValue,
    options: JsValue,
) -> Result<JsValue, JsError> {
    Prediction::new(scenario_js)?.draw_with(canvas, chart_of(&options, true)?)
}

/// `insChartSvg(scenario, options, width, height)`: the same chart as SVG text.
#[wasm_bindgen(js_name = insChartSvg)]
pub fn ins_chart_svg(
    scenario_js: JsValue,
    options: JsValue,
    width: u32,
    height: u32,
) -> Result<String, JsError> {
    Prediction::new(scenario_js)?.svg_with(chart_of(&options, true)?, width, height)
}
