//! The sizing's exports: the answers, the sweeps and every sizing chart.

use js_sys::{Float64Array, Object, Reflect};
use plotters::prelude::IntoDrawingArea;
use wasm_bindgen::prelude::*;

use super::*;
use crate::error::Error;
use crate::navigation::chart;

/// `size({…scenario, requirement: {position, velocity, max_rate, max_duration}}, rates?)`:
/// the answers of `rotmod size`; `rates` false leaves the statistic's
/// band of rates to [`size_statistic_rates`] (its `rate` null).
#[wasm_bindgen]
pub fn size(input: JsValue, rates: Option<bool>) -> Result<JsValue, JsError> {
    let crate::input::Sizing {
        scenario: s,
        requirement: req,
        ins,
        scheme,
        noise,
    } = sizing_input(&input)?;
    match ins {
        Some(i) => to_js(
            &crate::models::ins::sizing::size_noisy(
                &s,
                &i,
                &req,
                scheme.as_ref(),
                noise.as_ref(),
                if rates == Some(false) {
                    crate::models::ins::sizing::Rates::Apart
                } else {
                    crate::models::ins::sizing::Rates::Scanned
                },
                &mut |_, _| crate::sim::Control::Continue,
            )
            .map_err(js_error)?,
        ),
        None => to_js(&crate::models::open_loop::sizing::size(&s, &req)),
    }
}

/// `sizeStatisticRates({…scenario, ins, requirement, simulation})`: the
/// band of rates under the requirement's statistic with the noise beside
/// it, alone (`size`'s `statistic.rate`, which `size(input, false)`
/// leaves out); null without noise or on a scheme without a rate.
#[wasm_bindgen(js_name = sizeStatisticRates)]
pub fn size_statistic_rates(input: JsValue) -> Result<JsValue, JsError> {
    let z = sizing_input(&input)?;
    match (&z.ins, &z.noise) {
        (Some(i), Some(n)) => to_js(
            &crate::models::ins::sizing::statistic_rates(
                &z.scenario,
                i,
                &z.requirement,
                z.scheme.as_ref(),
                n,
                &mut |_, _| crate::sim::Control::Continue,
            )
            .map_err(js_error)?,
        ),
        _ => Ok(JsValue::NULL),
    }
}

/// `asRandomConstants(scenario)`: the scenario with every nonzero signed
/// turn-on figure (bias, scale factor, non-orthogonality; the gyros'
/// too) as a 1σ random constant of its magnitude, `{"sigma": |v|}`
/// (`random::as_constants`): a datasheet's ± figures read as spreads.
#[wasm_bindgen(js_name = asRandomConstants)]
pub fn as_random_constants(scenario: JsValue) -> Result<JsValue, JsError> {
    let doc: serde_json::Value = from_js(&scenario, "the scenario")?;
    to_js(&crate::random::as_constants(&doc))
}

/// `sizePeaks({…scenario, requirement})`: what a comparison of sensors
/// shows of `size` — the errors at T, their peaks and whether each
/// platform meets the budget — without the answers' searches on the INS
/// model (the whole sizing on the open-loop model, which is quick).
#[wasm_bindgen(js_name = sizePeaks)]
pub fn size_peaks(input: JsValue) -> Result<JsValue, JsError> {
    let crate::input::Sizing {
        scenario: s,
        requirement: req,
        ins,
        scheme,
        ..
    } = sizing_input(&input)?;
    match ins {
        Some(i) => to_js(
            &crate::models::ins::sizing::peaks_of(&s, &i, &req, scheme.as_ref())
                .map_err(js_error)?,
        ),
        None => to_js(&crate::models::open_loop::sizing::size(&s, &req)),
    }
}

/// `sizeScheme({…scenario, ins, requirement, simulation: {rotation}})`:
/// that scheme against the budget on the INS model, as `rotmod size
/// --schemes` gives each preset: {scheme, meets, peaks, duration, rate}.
#[wasm_bindgen(js_name = sizeScheme)]
pub fn size_scheme(input: JsValue) -> Result<JsValue, JsError> {
    let crate::input::Sizing {
        scenario: s,
        requirement: req,
        ins,
        scheme,
        ..
    } = sizing_input(&input)?;
    let (Some(i), Some(scheme)) = (ins, scheme) else {
        return Err(js_error(Error::field(
            "simulation.rotation",
            "is required here, with `ins`: the scheme compared on the INS model".into(),
        )));
    };
    to_js(&crate::models::ins::sizing::verdict(&s, &i, &req, &scheme).map_err(js_error)?)
}

fn sweep_of(
    scenario_js: &JsValue,
    omega: &JsValue,
    duration: &JsValue,
) -> Result<crate::navigation::sweep::Sweep, JsError> {
    use crate::navigation::sweep::{sweep, sweep_ins, SweepAxis};
    let (s, ins) = scenario_with_ins(scenario_js)?;
    let omega = SweepAxis::omega("omega", &text_arg(omega, "omega")?).map_err(js_error)?;
    let duration =
        SweepAxis::duration("duration", &text_arg(duration, "duration")?).map_err(js_error)?;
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
        Some(i) => crate::navigation::sweep::csv_ins(&sw, &s, &i),
        None => crate::navigation::sweep::csv(&sw, &s),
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
    let crate::input::Sizing {
        scenario: s,
        requirement: req,
        ins,
        ..
    } = sizing_input(&input)?;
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
    use super::arrays::{between, exactly, floats};
    if !v.is_object() {
        return Err(js_error(Error::field(
            "grid",
            "must be sizingGrid's object".into(),
        )));
    }
    let part = |k: &str| -> Result<JsValue, JsError> {
        Reflect::get(v, &k.into()).map_err(|e| {
            js_error(Error::field(
                &format!("grid.{k}"),
                format!("cannot be read: {}", super::thrown(&e)),
            ))
        })
    };
    let names =
        ["omega", "duration", "velocity", "position", "fixed", "here"].map(|k| format!("grid.{k}"));
    let values: Vec<JsValue> = ["omega", "duration", "velocity", "position", "fixed", "here"]
        .iter()
        .map(|k| part(k))
        .collect::<Result<_, _>>()?;
    let arrays: Vec<_> = values
        .iter()
        .zip(&names)
        .map(|(a, n)| floats(a, n))
        .collect::<Result<_, _>>()?;
    let [omega, duration, velocity, position, fixed, here]: [_; 6] = arrays
        .try_into()
        .map_err(|_| JsError::new("internal: the grid's parts"))?;
    let axis = crate::navigation::sweep::MAX_AXIS;
    let omega = omega.read(between(1, axis))?;
    let duration = duration.read(between(1, axis))?;
    let (n, m) = (omega.len(), duration.len());
    let rows = |a: super::arrays::Floats| -> Result<Vec<Vec<f64>>, JsError> {
        Ok(a.read(exactly(n * m, "durations × rates"))?
            .chunks(n)
            .map(|r| r.to_vec())
            .collect())
    };
    let (velocity, position) = (rows(velocity)?, rows(position)?);
    let fixed = fixed.read(exactly(2 * m, "2 × durations"))?;
    let here = here.read(exactly(2, "(ω, T)"))?;
    let here = [here[0], here[1]];
    let axes = part("axes")?;
    Ok(chart::heatmap::SizingGrid {
        axes: from_js(&axes, "grid.axes")?,
        log: Reflect::get(v, &"log".into())
            .ok()
            .and_then(|l| l.as_bool())
            .unwrap_or(false),
        here,
        sweep: crate::navigation::sweep::Sweep {
            omega,
            duration,
            velocity,
            position,
            fixed: fixed
                .chunks(2)
                .map(|p| crate::nav::Horizontal {
                    velocity: p[0],
                    position: p[1],
                })
                .collect(),
        },
    })
}

/// `new SizingHeatmap({…scenario, requirement}, grid?)`: the (ω, T) heat
/// map's cells kept in WASM, read and checked once — from `grid`
/// (`sizingGrid`'s, a worker's) when given, else computed here — so that
/// each redraw and each export crosses the boundary with its size alone.
/// `free()` releases it.
#[wasm_bindgen]
pub struct SizingHeatmap {
    req: crate::sizing::Requirement,
    grid: chart::heatmap::SizingGrid,
}

#[wasm_bindgen]
impl SizingHeatmap {
    #[wasm_bindgen(constructor)]
    pub fn new(input: JsValue, grid: JsValue) -> Result<SizingHeatmap, JsError> {
        let crate::input::Sizing {
            scenario: s,
            requirement: req,
            ins,
            ..
        } = sizing_input(&input)?;
        let grid = if grid.is_undefined() || grid.is_null() {
            chart::heatmap::sizing_grid(&s, &req, ins.as_ref()).map_err(js_error)?
        } else {
            grid_from_js(&grid)?
        };
        Ok(SizingHeatmap { req, grid })
    }

    /// `draw(canvas, scale)`: the map with the budget contour (the cells go
    /// onto the canvas as one image); its axes `{omega, duration}` as
    /// `rotmod sweep` takes them.
    pub fn draw(&self, canvas: JsValue, scale: f64) -> Result<JsValue, JsError> {
        use wasm_bindgen::Clamped;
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
            &self.grid,
            &self.req,
            scale,
            Some(&mut paint),
        )
        .map_err(js_error)?;
        to_js(&self.grid.axes)
    }

    /// `svg(width, height)`: the same map as SVG, from the kept cells.
    pub fn svg(&self, width: u32, height: u32) -> Result<String, JsError> {
        chart::heatmap::grid_svg(&self.grid, &self.req, width, height).map_err(js_error)
    }
}

/// `drawSizingHeatmap(canvas, {…scenario, requirement}, scale, grid?)`: one
/// [`SizingHeatmap`] drawn once (for a caller that keeps no handle).
#[wasm_bindgen(js_name = drawSizingHeatmap)]
pub fn draw_sizing_heatmap(
    canvas: JsValue,
    input: JsValue,
    scale: f64,
    grid: JsValue,
) -> Result<JsValue, JsError> {
    SizingHeatmap::new(input, grid)?.draw(canvas, scale)
}

/// `sizingHeatmapSvg(input, width, height)`: the heat map as SVG.
#[wasm_bindgen(js_name = sizingHeatmapSvg)]
pub fn sizing_heatmap_svg(input: JsValue, width: u32, height: u32) -> Result<String, JsError> {
    SizingHeatmap::new(input, JsValue::UNDEFINED)?.svg(width, height)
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
