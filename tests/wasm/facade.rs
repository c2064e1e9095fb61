//! The WASM facade in headless Chrome: the same numbers as the native build
//! for Table 2, curves as typed arrays, and bad input thrown as a JS `Error`.
#![cfg(target_arch = "wasm32")]

use js_sys::{Float64Array, Object, Reflect, JSON};
use rotmod::wasm;
use serde_json::Value;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

/// Written by the native `rotmod predict` (see crate/tests/cli.rs).
const NATIVE: &str = include_str!("table2_prediction.json");
const TABLE2: &str = r#"{"bias": [0.023, 0, 0.013], "omega": 0.63, "duration": 5400,
                         "specific_force": [0, 9.80665, 0]}"#;

fn js(text: &str) -> JsValue {
    JSON::parse(text).unwrap()
}

fn to_json(v: &JsValue) -> Value {
    serde_json::from_str(&String::from(JSON::stringify(v).unwrap())).unwrap()
}

/// Every number equal to 1e-13 relative (WASM's libm may differ from glibc
/// in the last ulp of a sine); every key and null in the same place.
fn same(a: &Value, b: &Value, path: &str) {
    within(a, b, path, 1e-13)
}

/// `same` to `tol` relative.
fn within(a: &Value, b: &Value, path: &str, tol: f64) {
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            assert_eq!(
                x.keys().collect::<Vec<_>>(),
                y.keys().collect::<Vec<_>>(),
                "keys at {path}"
            );
            for (k, v) in x {
                within(v, &y[k], &format!("{path}.{k}"), tol);
            }
        }
        (Value::Array(x), Value::Array(y)) => {
            assert_eq!(x.len(), y.len(), "length at {path}");
            for (i, (p, q)) in x.iter().zip(y).enumerate() {
                within(p, q, &format!("{path}[{i}]"), tol);
            }
        }
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            assert!(
                (x - y).abs() <= tol * x.abs().max(y.abs()),
                "{path}: {x} vs {y}"
            );
        }
        _ => assert_eq!(a, b, "at {path}"),
    }
}

#[wasm_bindgen_test]
fn predict_returns_the_native_numbers_for_table2() {
    let got = to_json(&wasm::predict(js(TABLE2)).unwrap());
    let native: Value = serde_json::from_str(NATIVE).unwrap();
    same(&got, &native, "prediction");
    // And the paper's case itself, docs/open-loop.md §5.
    let vx = got["rotating"]["velocity"][0].as_f64().unwrap();
    let sz = got["rotating"]["position"][2].as_f64().unwrap();
    assert!(
        (vx + 0.0277).abs() < 5e-5 && (sz - 197.2).abs() < 0.05,
        "{vx} {sz}"
    );
}

/// Written by the native `rotmod predict` of ins_input.json (crate/tests/cli.rs).
const INS_INPUT: &str = include_str!("ins_input.json");
const INS_NATIVE: &str = include_str!("ins_prediction.json");

#[wasm_bindgen_test]
fn predict_with_ins_returns_the_native_ins_section() {
    let got = to_json(&wasm::predict(js(INS_INPUT)).unwrap());
    let native: Value = serde_json::from_str(INS_NATIVE).unwrap();
    // 1e-12: the matrix exponential sums many products of libm's sines.
    within(&got, &native, "prediction", 1e-12);
    assert!(got["ins"]["fixed"]["horizontal"].as_f64().unwrap() > 1e4);
    let bad = INS_INPUT.replace("\"latitude\": 0.88", "\"latitude\": 9");
    assert_eq!(
        thrown(wasm::predict(js(&bad))),
        "ins.latitude: 9 is out of range; allowed: |value| ≤ 1.5 rad"
    );
}

#[wasm_bindgen_test]
fn curves_with_ins_end_at_the_ins_values_at_t() {
    let c: JsValue = wasm::curves(js(INS_INPUT), 201.0).unwrap().into();
    let native: Value = serde_json::from_str(INS_NATIVE).unwrap();
    let ins = get(&c, "ins");
    for mode in ["rotating", "fixed"] {
        let pos = js_sys::Array::from(&get(&get(&ins, mode), "position"));
        for k in 0..2 {
            let arr: Float64Array = pos.get(k).dyn_into().unwrap();
            assert_eq!(arr.length(), 201);
            let want = native["ins"][mode]["position"][k as usize]
                .as_f64()
                .unwrap();
            let scale = native["ins"][mode]["horizontal"].as_f64().unwrap();
            assert!(
                (arr.get_index(200) - want).abs() <= 1e-9 * scale,
                "{mode} {k}"
            );
        }
    }
}

/// The read-out at T is the prediction at T; the CSV is the CLI's, keyed by
/// axis name; a scenario without `ins` is refused where one is needed.
#[wasm_bindgen_test]
fn ins_read_out_and_csv_agree_with_the_native_prediction() {
    let native: Value = serde_json::from_str(INS_NATIVE).unwrap();
    let at = to_json(&wasm::ins_at(js(INS_INPUT), 5400.0).unwrap());
    for mode in ["rotating", "fixed"] {
        within(&at[mode], &native["ins"][mode], mode, 1e-12);
    }
    let csv = wasm::prediction_csv(js(INS_INPUT)).unwrap();
    let row = |key: &str| -> f64 {
        let line = csv
            .lines()
            .find(|l| l.starts_with(&format!("{key},")))
            .unwrap_or_else(|| panic!("no {key}"));
        let (value, unit) = line[key.len() + 1..].split_once(',').unwrap();
        assert_eq!(unit, "rad", "{key}");
        value.parse().unwrap()
    };
    let want = native["ins"]["rotating"]["attitude"][2].as_f64().unwrap();
    assert!((row("ins.rotating.attitude.down") - want).abs() <= 1e-12 * want.abs());
    let curves = wasm::curves_csv(js(INS_INPUT)).unwrap();
    assert!(curves
        .lines()
        .find(|l| !l.starts_with('#'))
        .unwrap()
        .ends_with(",ins fixed position north (m),ins fixed position east (m)"));
    assert_eq!(
        thrown(wasm::ins_at(js(TABLE2), 1.0)),
        "ins: is required here; allowed: the INS settings object (see docs/cli.md)"
    );
    assert!(thrown(wasm::ins_at(js(INS_INPUT), 6000.0)).starts_with("t: 6000 is out of range"));
}

#[wasm_bindgen_test]
fn table2_rows_come_through() {
    let rows = to_json(&wasm::table2().unwrap());
    assert_eq!(rows.as_array().unwrap().len(), 4);
    assert!((rows[0]["exact_fixed"].as_f64().unwrap() - 124.2).abs() < 1e-9);
    assert!((rows[1]["max_rotating"].as_f64().unwrap() - 0.0784).abs() < 5e-5);
}

fn get(obj: &JsValue, key: &str) -> JsValue {
    Reflect::get(obj, &JsValue::from_str(key)).unwrap()
}

#[wasm_bindgen_test]
fn curves_are_float64_arrays_of_the_closed_form() {
    let c: JsValue = wasm::curves(js(TABLE2), 101.0).unwrap().into();
    let t: Float64Array = get(&c, "t").dyn_into().unwrap();
    assert_eq!(t.length(), 101);
    assert_eq!(t.get_index(100), 5400.0);
    let pos = js_sys::Array::from(&get(&get(&c, "rotating"), "position"));
    let sz: Float64Array = pos.get(2).dyn_into().unwrap();
    let native: Value = serde_json::from_str(NATIVE).unwrap();
    let want = native["rotating"]["position"][2].as_f64().unwrap();
    assert!((sz.get_index(100) - want).abs() <= 1e-13 * want.abs());
    let fixed = js_sys::Array::from(&get(&get(&c, "fixed"), "velocity"));
    let fx: Float64Array = fixed.get(0).dyn_into().unwrap();
    assert!((fx.get_index(50) - 0.023 * 2700.0).abs() < 1e-12);
}

#[track_caller]
fn thrown(result: Result<impl Into<JsValue>, wasm_bindgen::JsError>) -> String {
    let err: JsValue = match result {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.into(),
    };
    let err: js_sys::Error = err.dyn_into().expect("a JS Error object");
    String::from(err.message())
}

#[wasm_bindgen_test]
fn bad_input_throws_a_js_error_with_the_cli_message() {
    assert_eq!(
        thrown(wasm::predict(js(r#"{"duration": -1}"#))),
        "duration: -1 is out of range; allowed: 1e-6 ≤ value ≤ 1e8 s"
    );
    let e = thrown(wasm::predict(js(r#"{"duration": 1, "bias": [0, "x", 0]}"#)));
    assert!(e.starts_with("bias[1]: not a number"), "{e}");
    let e = thrown(wasm::predict(js(r#"{"duration": 1, "typo": 0}"#)));
    assert!(e.contains("typo: not a known field here"), "{e}");
    // NaN cannot be written in JSON, but a page can send it.
    let obj = Object::new();
    Reflect::set(&obj, &"duration".into(), &JsValue::from_f64(f64::NAN)).unwrap();
    assert_eq!(
        thrown(wasm::predict(obj.into())),
        "duration: NaN is not a finite number"
    );
    let e = thrown(wasm::predict(js(
        r#"{"duration": 1, "bias": [0, 1e999, 0]}"#,
    )));
    assert_eq!(e, "bias[1]: inf is not a finite number");
    assert_eq!(
        thrown(wasm::curves(js(TABLE2), 1.5)),
        "points: 1.5 is not a whole number"
    );
    let e = thrown(wasm::curves(js(TABLE2), 1e12));
    assert!(
        e.starts_with("points: 1000000000000 is out of range"),
        "{e}"
    );
    let e = thrown(wasm::predict(JsValue::from_str("nope")));
    assert_eq!(
        e,
        "(root): must be an object ({\"duration\": …}), not the text \"nope\""
    );
    assert_eq!(
        thrown(wasm::predict(JsValue::UNDEFINED)),
        "(root): the scenario must be a plain object of numbers"
    );
}
