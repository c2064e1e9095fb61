//! The simulation's exports: one run, Monte Carlo runs and their
//! statistics, the scheme comparison, their CSV and charts.

use js_sys::{Float64Array, Object, JSON};
use wasm_bindgen::prelude::*;

use super::*;
use crate::error::Error;
use crate::navigation::chart;
use crate::navigation::simulation::{self, On};

/// `schemePresets(omega)`: the ready-made rotation schemes at rate ω,
/// `[{id, label, source, scheme}]`.
#[wasm_bindgen(js_name = schemePresets)]
pub fn scheme_presets(omega: f64) -> Result<JsValue, JsError> {
    to_js(&crate::scheme::presets(omega))
}

/// `retiredSchemes()`: presets no longer offered, `[{id, label, note,
/// scheme}]`, so that an old link naming one opens its scheme as a custom one.
#[wasm_bindgen(js_name = retiredSchemes)]
pub fn retired_schemes() -> Result<JsValue, JsError> {
    to_js(&crate::scheme::retired_presets())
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
    to_js(&simulation::single(&s, on, &sim, &plan, 1, &mut reporter(&progress)).map_err(js_error)?)
}

/// A short Monte Carlo on each navigation model, for a worker to run once
/// after it starts. V8 runs WebAssembly first as baseline code and swaps in
/// its optimised code only at a function's next call, and a job is one
/// call: a worker's first `simulateRuns` ran whole in baseline code, far
/// slower than once warmed. These calls take the hot paths through the
/// swap beforehand.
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

/// `warmUp()`: runs the `WARM_UP` Monte Carlos three times each (short),
/// so that a worker's first job runs optimised code.
#[wasm_bindgen(js_name = warmUp)]
pub fn warm_up() -> Result<(), JsError> {
    let mut quiet = |_: f64, _: f64| crate::sim::Control::Continue;
    for _ in 0..3 {
        for text in WARM_UP {
            let (s, sim, ins) = crate::input::parse_simulate(text).map_err(js_error)?;
            // Both methods' hot paths.
            let samples = crate::sim::Simulation {
                method: crate::sim::Method::Samples,
                ..sim.clone()
            };
            let plan = samples.plan(&s).map_err(js_error)?;
            let on = On::of(ins.as_ref());
            simulation::runs_flat(&s, on, &samples, &plan, 0, sim.runs, &mut quiet)
                .map_err(js_error)?;
            let plan = sim.plan(&s).map_err(js_error)?;
            let on = On::of(ins.as_ref());
            simulation::runs_flat(&s, on, &sim, &plan, 0, sim.runs, &mut quiet)
                .map_err(js_error)?;
        }
    }
    Ok(())
}

/// `runGrain()`: the runs a share of a Monte Carlo starts on a multiple
/// of (`summary::CHUNK`), so that any split gives the same numbers.
#[wasm_bindgen(js_name = runGrain)]
pub fn run_grain() -> f64 {
    crate::sim::summary::CHUNK as f64
}

/// `insSchemeExact(input)`: with `ins`, the scheme's errors at T without
/// noise, exact (`{attitude, velocity, position}`), or null when it ramps.
#[wasm_bindgen(js_name = insSchemeExact)]
pub fn ins_scheme_exact(input: JsValue) -> Result<JsValue, JsError> {
    let (s, sim, _, ins) = simulation_input(&input)?;
    let Some(i) = ins else {
        return Ok(JsValue::NULL);
    };
    match crate::models::ins::sim::exact::at_end(&s, &i, &sim.rotation).map_err(js_error)? {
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
        simulation::runs_flat(&s, on, &sim, &plan, first, count, &mut report).map_err(js_error)?;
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
    let on = On::of(ins.as_ref());
    // Both lengths checked against the runs' before either is copied.
    let (values, finals) = (
        arrays::floats(&values, "values")?,
        arrays::floats(&finals, "finals")?,
    );
    crate::sim::montecarlo::check_flat(&sim, on.width(), values.len, finals.len)
        .map_err(js_error)?;
    let (values, finals) = (values.read(|_| Ok(()))?, finals.read(|_| Ok(()))?);
    let text = simulation::stats_json(&s, on, &sim, &plan, values, &finals).map_err(js_error)?;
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
    simulation::csv_of(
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
    to_js(&simulation::compare(&s, on, &sim, 1, &mut reporter(&progress)).map_err(js_error)?)
}

/// `new SimulationChart(input, result)`: a simulation's result kept in
/// WASM for its charts, read and checked once — `result` is
/// `{single: simulateOne's}` or `{stats: simulationStats'}` for the input
/// that made it — so that each redraw (a zoom, a pan, a switch) crosses
/// the boundary with its options alone. `free()` releases it.
#[wasm_bindgen]
pub struct SimulationChart {
    scenario: Scenario,
    sim: Simulation,
    ins: Option<Ins>,
    result: chart::simulation::AnySimulated,
}

#[wasm_bindgen]
impl SimulationChart {
    #[wasm_bindgen(constructor)]
    pub fn new(input: JsValue, result: JsValue) -> Result<SimulationChart, JsError> {
        let (scenario, sim, _, ins) = simulation_input(&input)?;
        let result = result_text(result)?;
        let result = chart::simulation::AnySimulated::read(On::of(ins.as_ref()), &result)
            .map_err(js_error)?;
        Ok(SimulationChart {
            scenario,
            sim,
            ins,
            result,
        })
    }

    /// `draw(canvas, options)`: the chart on the canvas; where its plot
    /// area landed. Options `{quantity, axis, log, beside, scale, window}`
    /// for the open-loop model, `{shown: position | velocity | heading,
    /// axis: 0 north | 1 east, log, beside, scale, window}` with `ins`.
    pub fn draw(&self, canvas: JsValue, options: JsValue) -> Result<JsValue, JsError> {
        let root = area(canvas).map_err(js_error)?;
        let options = options_text(&options)?;
        let on = On::of(self.ins.as_ref());
        let frame =
            chart::simulation::draw(&root, &self.scenario, on, &self.sim, &self.result, &options);
        to_js(&frame.map_err(js_error)?)
    }

    /// `svg(options, width, height)`: the same as SVG text.
    pub fn svg(&self, options: JsValue, width: u32, height: u32) -> Result<String, JsError> {
        let options = options_text(&options)?;
        let on = On::of(self.ins.as_ref());
        chart::simulation::svg(
            &self.scenario,
            on,
            &self.sim,
            &self.result,
            &options,
            width,
            height,
        )
        .map_err(js_error)
    }
}

/// `drawSimulation(canvas, input, result, options)`: one
/// [`SimulationChart`] drawn once (for a caller that keeps no handle).
#[wasm_bindgen(js_name = drawSimulation)]
pub fn draw_simulation(
    canvas: JsValue,
    input: JsValue,
    result: JsValue,
    options: JsValue,
) -> Result<JsValue, JsError> {
    SimulationChart::new(input, result)?.draw(canvas, options)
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
    SimulationChart::new(input, result)?.svg(options, width, height)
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
