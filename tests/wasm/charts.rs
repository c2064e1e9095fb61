//! Drawing in headless Chrome: a chart on a canvas made here has ink in its
//! plot area, and the SVG export names its axes and has one path per curve.
#![cfg(target_arch = "wasm32")]

use js_sys::{Reflect, JSON};
use rotmod::wasm;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

const TABLE2: &str = r#"{"bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 5400,
                         "specific_force": [0, 9.80665, 0]}"#;

fn js(text: &str) -> JsValue {
    JSON::parse(text).unwrap()
}

fn canvas(w: u32, h: u32) -> HtmlCanvasElement {
    let doc = web_sys::window().unwrap().document().unwrap();
    let c: HtmlCanvasElement = doc.create_element("canvas").unwrap().dyn_into().unwrap();
    c.set_width(w);
    c.set_height(h);
    doc.body().unwrap().append_child(&c).unwrap();
    c
}

/// The message of the `Error` a facade call returned.
fn message(err: wasm_bindgen::JsError) -> String {
    let err: JsValue = err.into();
    String::from(err.dyn_into::<js_sys::Error>().unwrap().message())
}

fn num(v: &JsValue, key: &str) -> f64 {
    Reflect::get(v, &key.into()).unwrap().as_f64().unwrap()
}

/// Share of the plot area's pixels that are not white.
fn ink(c: &HtmlCanvasElement, frame: &JsValue) -> f64 {
    let ctx: CanvasRenderingContext2d = c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    let (x, y, w, h) = (
        num(frame, "left"),
        num(frame, "top"),
        num(frame, "width"),
        num(frame, "height"),
    );
    let data = ctx.get_image_data(x, y, w, h).unwrap().data();
    let pixels = data.len() / 4;
    let inked = data
        .chunks(4)
        .filter(|p| p[0] < 250 || p[1] < 250 || p[2] < 250)
        .count();
    inked as f64 / pixels as f64
}

#[wasm_bindgen_test]
fn chart_on_a_canvas_has_ink_in_its_plot_area() {
    for (quantity, zoom) in [
        ("velocity", false),
        ("velocity", true),
        ("position", false),
        ("position", true),
    ] {
        let c = canvas(640, 320);
        let opts = js(&format!(
            r#"{{"quantity": "{quantity}", "zoom": {zoom}, "log": false, "scale": 1}}"#
        ));
        let frame = wasm::draw_chart(JsValue::from(c.clone()), js(TABLE2), opts).unwrap();
        assert!(
            num(&frame, "width") > 400.0 && num(&frame, "height") > 180.0,
            "plot area {quantity}: {}",
            String::from(JSON::stringify(&frame).unwrap())
        );
        // The rotating velocity opens on its first four turns, the rest on the mission.
        let end = if zoom && quantity == "velocity" {
            4.0 * std::f64::consts::TAU / 0.63
        } else {
            5400.0
        };
        assert_eq!((num(&frame, "start"), num(&frame, "end")), (0.0, end));
        let share = ink(&c, &frame);
        // Grid lines alone are light grey (≥ 0xcc); the curves add real ink.
        assert!(
            share > 0.02,
            "{quantity} zoom={zoom}: only {share} of the plot area inked"
        );
    }
    // A blank canvas has none: the measure can fail.
    let blank = canvas(640, 320);
    let ctx: CanvasRenderingContext2d = blank
        .get_context("2d")
        .unwrap()
        .unwrap()
        .dyn_into()
        .unwrap();
    ctx.set_fill_style_str("#ffffff");
    ctx.fill_rect(0.0, 0.0, 640.0, 320.0);
    let frame = js(r#"{"left": 80, "top": 40, "width": 500, "height": 220}"#);
    assert_eq!(ink(&blank, &frame), 0.0);
}

const INS_INPUT: &str = include_str!("ins_input.json");

#[wasm_bindgen_test]
fn ins_charts_ink_their_plot_area_and_export_as_svg() {
    for shown in ["position", "velocity", "heading"] {
        let c = canvas(640, 320);
        let opts = js(&format!(
            r#"{{"shown": "{shown}", "log": false, "scale": 1}}"#
        ));
        let frame = wasm::draw_ins_chart(JsValue::from(c.clone()), js(INS_INPUT), opts).unwrap();
        assert_eq!((num(&frame, "start"), num(&frame, "end")), (0.0, 5400.0));
        let share = ink(&c, &frame);
        assert!(share > 0.01, "{shown}: only {share} of the plot area inked");
    }
    let opts = js(r#"{"shown": "heading", "log": true, "scale": 1}"#);
    let svg = wasm::ins_chart_svg(js(INS_INPUT), opts, 1000, 500).unwrap();
    assert!(svg.contains("INS heading error") && svg.contains("t (min)"));
    let bad = js(r#"{"shown": "altitude"}"#);
    let msg = message(
        wasm::draw_ins_chart(JsValue::from(canvas(200, 100)), js(INS_INPUT), bad).unwrap_err(),
    );
    assert!(
        msg.starts_with("chart.shown: altitude is not one of: position, velocity, heading"),
        "{msg}"
    );
}

/// A window asked for is the window drawn; one past the mission is refused
/// with its range, as an `Error`.
#[wasm_bindgen_test]
fn a_time_window_is_drawn_or_refused() {
    let c = canvas(640, 320);
    let opts = js(r#"{"quantity": "velocity", "window": {"start": 600, "end": 660}}"#);
    let frame = wasm::draw_chart(JsValue::from(c.clone()), js(TABLE2), opts).unwrap();
    assert_eq!((num(&frame, "start"), num(&frame, "end")), (600.0, 660.0));
    assert!(ink(&c, &frame) > 0.01);
    let bad = js(r#"{"shown": "position", "window": {"start": 0, "end": 6000}}"#);
    let msg = message(wasm::draw_ins_chart(JsValue::from(c), js(INS_INPUT), bad).unwrap_err());
    assert!(
        msg.starts_with(
            "chart.window: 0 to 6000 s is out of range; allowed: 0 ≤ start < end ≤ 5400 s"
        ),
        "{msg}"
    );
}

#[wasm_bindgen_test]
fn log_scale_and_high_dpi_draw_too() {
    let c = canvas(1280, 640);
    let opts = js(r#"{"quantity": "position", "zoom": false, "log": true, "scale": 2}"#);
    let frame = wasm::draw_chart(JsValue::from(c.clone()), js(TABLE2), opts).unwrap();
    assert!(num(&frame, "width") > 900.0);
    assert!(ink(&c, &frame) > 0.005);
    let bad = js(r#"{"quantity": "position", "zoom": false, "log": false, "scale": 100}"#);
    let msg = message(wasm::draw_chart(JsValue::from(c), js(TABLE2), bad).unwrap_err());
    assert_eq!(
        msg,
        "chart.scale: 100 is out of range; allowed: 0.25 ≤ scale ≤ 8"
    );
}

#[wasm_bindgen_test]
fn svg_export_names_its_axes_and_draws_one_path_per_curve() {
    let opts = js(r#"{"quantity": "velocity", "zoom": false, "log": false, "scale": 1}"#);
    let svg = wasm::chart_svg(js(TABLE2), opts, 1000, 500).unwrap();
    assert!(svg.starts_with("<svg"));
    assert!(svg.contains("t (min)") && svg.contains("V (m/s)"));
    for entry in rotmod::models::open_loop::chart::legend() {
        let (label, color) = (&entry.label, rotmod::chart::palette::hex(entry.color));
        assert!(svg.contains(label.as_str()), "legend {label}");
        let paths = svg
            .split("<polyline")
            .filter(|p| p.contains(&format!("stroke=\"{color}\"")))
            .count();
        assert_eq!(paths, 2, "{label}: its curve and its legend sample");
    }
}

/// The heat map's cells computed apart (as the page's worker does) are the
/// native sweep over the same axes, and painting them gives the same
/// pixels as computing them in the drawing call.
#[wasm_bindgen_test]
fn heat_map_from_a_precomputed_grid_is_the_one_computed_in_place() {
    let text = r#"{"bias": [0.0074, 0.0074, 0.0074], "omega": 0.63, "duration": 7200,
                   "specific_force": [0, 9.80665, 0],
                   "requirement": {"position": 500, "max_rate": 6.283}}"#;
    let input = js(text);
    let grid = wasm::sizing_grid(input.clone()).unwrap();
    let (s, req) = rotmod::input::parse_size_open_loop(text).unwrap();
    let native = rotmod::navigation::chart::heatmap::sizing_grid(&s, &req, None).unwrap();
    let array = |k: &str| {
        Reflect::get(&grid, &k.into())
            .unwrap()
            .dyn_into::<js_sys::Float64Array>()
            .unwrap()
            .to_vec()
    };
    assert_eq!(array("omega"), native.sweep.omega);
    assert_eq!(array("duration"), native.sweep.duration);
    assert_eq!(array("position"), native.sweep.position.concat());
    assert_eq!(array("velocity"), native.sweep.velocity.concat());
    // Anything else is refused, naming the part.
    let err = wasm::draw_sizing_heatmap(
        JsValue::from(canvas(10, 10)),
        input.clone(),
        1.0,
        js(r#"{"omega": [1]}"#),
    );
    assert!(err.is_err());
    let pixels = |g: JsValue| {
        let c = canvas(500, 300);
        wasm::draw_sizing_heatmap(JsValue::from(c.clone()), input.clone(), 1.0, g).unwrap();
        let ctx: CanvasRenderingContext2d =
            c.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
        ctx.get_image_data(0.0, 0.0, 500.0, 300.0)
            .unwrap()
            .data()
            .to_vec()
    };
    let (given, computed) = (pixels(grid), pixels(JsValue::UNDEFINED));
    assert_eq!(given, computed);
    assert!(
        given.chunks(4).filter(|p| p[0] < 250 || p[2] < 250).count() > 10_000,
        "cells painted"
    );
}

/// A context whose methods throw (patched by the page) ends the drawing as
/// an error naming what it threw, every time, and leaves the instance
/// whole: hundreds of such calls later a chart draws and a prediction is
/// given as before (an exception through WASM frames once trapped the
/// instance for good near the 500th).
#[wasm_bindgen_test]
fn a_throwing_canvas_context_is_a_drawing_error_and_the_instance_lives_on() {
    let options = js(r#"{"quantity": "velocity"}"#);
    for method in ["stroke", "fillText", "measureText", "fillRect"] {
        let c = canvas(400, 200);
        let ctx = c.get_context("2d").unwrap().unwrap();
        let boom = js_sys::Function::new_no_args(&format!("throw new Error('patched {method}')"));
        Reflect::set(&ctx, &method.into(), &boom).unwrap();
        for _ in 0..200 {
            let e = message(
                wasm::draw_chart(c.clone().into(), js(TABLE2), options.clone()).unwrap_err(),
            );
            assert!(e.contains(&format!("patched {method}")), "{method}: {e}");
        }
    }
    let c = canvas(400, 200);
    let frame = wasm::draw_chart(c.clone().into(), js(TABLE2), options).unwrap();
    assert!(ink(&c, &frame) > 0.001);
    assert!(wasm::predict(js(TABLE2)).is_ok());
}
