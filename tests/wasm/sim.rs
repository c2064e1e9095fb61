//! The simulation in headless Chrome: the same seed gives the native numbers.
#![cfg(target_arch = "wasm32")]

use js_sys::{Float64Array, Function, Reflect, JSON};
use rotmod::wasm;
use serde_json::Value;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

const INPUT: &str = include_str!("sim_input.json");
/// `rotmod simulate` natively on INPUT (see crate/tests/cli.rs): the
/// grid method's, and sample by sample.
const NATIVE: &str = include_str!("sim_native.json");
const NATIVE_SAMPLES: &str = include_str!("sim_native_samples.json");

fn samples() -> String {
    INPUT.replace("\"runs\": 3", "\"runs\": 3, \"method\": \"samples\"")
}

fn js(text: &str) -> JsValue {
    JSON::parse(text).unwrap()
}

fn quiet() -> Function {
    Function::new_no_args("")
}

fn arrays(obj: &JsValue) -> (Vec<f64>, Vec<f64>) {
    let get = |k: &str| {
        Reflect::get(obj, &k.into())
            .unwrap()
            .dyn_into::<Float64Array>()
            .unwrap()
            .to_vec()
    };
    (get("values"), get("finals"))
}

/// 1e-12 relative: libm's exp (Gauss–Markov decay) may differ from glibc's in an ulp.
fn close(a: f64, b: f64, what: &str) {
    assert!(
        (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1e-300),
        "{what}: wasm {a} vs native {b}"
    );
}

/// `simulationStats` of the flat runs, as JSON.
fn stats_of(input: &str, values: &[f64], finals: &[f64]) -> Value {
    let stats = wasm::simulation_stats(
        js(input),
        Float64Array::from(values).into(),
        Float64Array::from(finals).into(),
    )
    .unwrap();
    serde_json::from_str(&String::from(JSON::stringify(&stats).unwrap())).unwrap()
}

/// The statistics' mean, σ and envelope of S, the runs' errors at T and
/// the exact and the runs' CEP50 at T, against `native`'s.
fn same_statistics(stats: &Value, native: &Value) {
    for key in ["mean", "std", "envelope"] {
        for a in 0..3 {
            let got = stats[key]["position"][a].as_array().unwrap();
            let want = native[key]["position"][a].as_array().unwrap();
            for (g, w) in got.iter().zip(want) {
                close(
                    g.as_f64().unwrap(),
                    w.as_f64().unwrap(),
                    &format!("{key} S[{a}]"),
                );
            }
        }
    }
    let (got, want) = (
        stats["distribution"].as_array().unwrap(),
        native["distribution"].as_array().unwrap(),
    );
    assert_eq!(got.len(), want.len());
    for (r, (g, w)) in got.iter().zip(want).enumerate() {
        for q in ["velocity", "position"] {
            for a in 0..3 {
                close(
                    g[q][a].as_f64().unwrap(),
                    w[q][a].as_f64().unwrap(),
                    &format!("run {r} {q}[{a}]"),
                );
            }
        }
    }
    for key in ["at_t", "runs_at_t"] {
        close(
            stats["accuracy"][key]["cep50"].as_f64().unwrap(),
            native["accuracy"][key]["cep50"].as_f64().unwrap(),
            &format!("{key} CEP50"),
        );
    }
    assert_eq!(stats["method"], native["method"]);
}

#[wasm_bindgen_test]
fn seeded_runs_match_the_native_build() {
    let native: Value = serde_json::from_str(NATIVE_SAMPLES).unwrap();
    let input = samples();
    // Split like two workers would: runs 0..2 and 2..3.
    let (mut values, mut finals) = arrays(
        &wasm::simulate_runs(js(&input), 0.0, 2.0, quiet())
            .unwrap()
            .into(),
    );
    let (v2, f2) = arrays(
        &wasm::simulate_runs(js(&input), 2.0, 1.0, quiet())
            .unwrap()
            .into(),
    );
    values.extend(v2);
    finals.extend(f2);
    let dist = native["distribution"].as_array().unwrap();
    for (r, run) in dist.iter().enumerate() {
        for (i, q) in ["velocity", "position"].iter().enumerate() {
            for a in 0..3 {
                close(
                    finals[r * 6 + i * 3 + a],
                    run[q][a].as_f64().unwrap(),
                    &format!("run {r} {q}[{a}]"),
                );
            }
        }
    }
    same_statistics(&stats_of(&input, &values, &finals), &native);
}

/// The grid method's share in WASM, summarised, gives the native
/// statistics; a share that does not start on a chunk is refused.
#[wasm_bindgen_test]
fn grid_runs_match_the_native_build() {
    let native: Value = serde_json::from_str(NATIVE).unwrap();
    let (values, finals) = arrays(
        &wasm::simulate_runs(js(INPUT), 0.0, 3.0, quiet())
            .unwrap()
            .into(),
    );
    same_statistics(&stats_of(INPUT, &values, &finals), &native);
    let err: JsValue = wasm::simulate_runs(js(INPUT), 2.0, 1.0, quiet())
        .unwrap_err()
        .into();
    let msg = String::from(err.dyn_into::<js_sys::Error>().unwrap().message());
    assert!(msg.starts_with("first: "), "{msg}");
}

#[wasm_bindgen_test]
fn one_run_reports_progress_and_bad_settings_throw() {
    let input = INPUT
        .replace("\"runs\": 3", "\"runs\": 1")
        .replace("\"sample_rate\": 50", "\"sample_rate\": 2000");
    let calls = Function::new_with_args(
        "done, total",
        "self.__calls = (self.__calls || 0) + 1; self.__last = [done, total];",
    );
    let one = wasm::simulate_one(js(&input), calls).unwrap();
    let calls = js_sys::eval("self.__calls").unwrap().as_f64().unwrap();
    assert!(calls >= 1.0, "progress was reported {calls} times");
    let fin = Reflect::get(&one, &"final".into()).unwrap();
    assert!(Reflect::get(&fin, &"position".into()).unwrap().is_object());
    let bad = INPUT.replace("\"sample_rate\": 50", "\"sample_rate\": 1e7");
    let err: JsValue = wasm::simulate_one(js(&bad), quiet()).unwrap_err().into();
    let msg = String::from(err.dyn_into::<js_sys::Error>().unwrap().message());
    assert_eq!(
        msg,
        "simulation.sample_rate: 1e7 is out of range; allowed: 1 ≤ value ≤ 1e4 Hz"
    );
}
