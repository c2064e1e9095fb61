//! A turn-on figure given as a random constant in the INS model's Monte
//! Carlo: each run draws it once, so at T the runs spread as the figure's
//! response at σ — measured here on the sampled integrator's noiseless run
//! of the same figure as a signed value — times a standard normal.
#![cfg(not(target_arch = "wasm32"))]

use rotmod::sim::Control;
use serde_json::{json, Value};

fn simulate(d: &Value) -> Value {
    let (s, sim, ins) = rotmod::input::parse_simulate(&d.to_string()).unwrap();
    let on = rotmod::navigation::simulation::On::of(ins.as_ref());
    let out =
        rotmod::navigation::simulation::simulate(&s, on, &sim, 2, &mut |_, _| Control::Continue)
            .unwrap();
    serde_json::to_value(&out).unwrap()
}

fn doc(gyro_bias: Value, simulation: Value) -> Value {
    json!({
        "duration": 1800, "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "gyro": {"bias": [gyro_bias, 0, 0]}},
        "simulation": simulation
    })
}

#[test]
fn each_run_draws_the_constant_once() {
    let sigma = 1e-7;
    let runs = 4000;
    let mc = simulate(&doc(
        json!({"sigma": sigma}),
        json!({"sample_rate": 10, "points": 31, "runs": runs, "seed": 3,
               "rotation": {"kind": "fixed"}}),
    ));
    let one = simulate(&doc(
        json!(sigma),
        json!({"sample_rate": 10, "points": 31, "rotation": {"kind": "fixed"}}),
    ));
    let a = one["final"]["position"].as_array().unwrap()[1]
        .as_f64()
        .unwrap();
    assert!(a.abs() > 100.0, "the figure moves the east position: {a}");
    let east: Vec<f64> = mc["distribution"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["position"][1].as_f64().unwrap())
        .collect();
    let n = east.len() as f64;
    let mean = east.iter().sum::<f64>() / n;
    let sd = (east.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    // The standard deviation of a sample standard deviation of 4000
    // normals is 1.1 % of it; the mean's 1.6 % of σ.
    assert!((sd / a.abs() - 1.0).abs() < 0.045, "sd {sd} vs |a| {a}");
    assert!(mean.abs() < 0.064 * a.abs(), "mean {mean}");
    // A standard normal: 68.27 % within 1σ (binomial error 0.74 %).
    let inside = east.iter().filter(|x| x.abs() <= a.abs()).count() as f64 / n;
    assert!((inside - 0.6827).abs() < 0.03, "{inside}");
    // The analytic 1σ at T is the response itself.
    let env = mc["envelope"]["position"][1].as_array().unwrap();
    let last = env.last().unwrap().as_f64().unwrap();
    assert!(
        (last / a.abs() - 1.0).abs() < 1e-3,
        "envelope {last} vs {a}"
    );
}

#[test]
fn a_random_constant_needs_the_grid_methods_monte_carlo() {
    let err = |sim: Value| {
        rotmod::input::parse_simulate(&doc(json!({"sigma": 1e-7}), sim).to_string())
            .unwrap_err()
            .to_string()
    };
    let e = err(json!({"sample_rate": 10, "rotation": {"kind": "fixed"}}));
    assert!(
        e.starts_with("ins.gyro.bias[0]") && e.contains("runs"),
        "{e}"
    );
    let e = err(
        json!({"sample_rate": 10, "runs": 10, "method": "samples", "rotation": {"kind": "fixed"}}),
    );
    assert!(e.contains("grid method"), "{e}");
    let mut open = doc(
        json!(0),
        json!({"sample_rate": 10, "runs": 10, "rotation": {"kind": "fixed"}}),
    );
    open.as_object_mut().unwrap().remove("ins");
    open["bias"] = json!([{"sigma": 1e-3}, 0, 0]);
    let e = rotmod::input::parse_simulate(&open.to_string())
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("bias[0]") && e.contains("INS model"), "{e}");
}

/// `as_constants` reads every nonzero signed turn-on figure as a random
/// constant of its magnitude: the parser then finds exactly those, at
/// their own fields, every one's value zero; zeros and a figure already
/// random stay as they were.
#[test]
fn signed_figures_become_random_constants_of_their_magnitude() {
    let d = json!({
        "duration": 600, "specific_force": [0, 9.80665, 0],
        "bias": [0.01, 0, -0.02], "scale_factor": [0, 3e-4, 0],
        "misalignment": {"xy": -1e-3, "zy": 2e-3},
        "ins": {"latitude": 0.8, "gyro": {"bias": [0, {"sigma": 5e-7}, -1e-6],
                "scale_factor": [-5e-4, 0, 0], "misalignment": {"yx": 4e-4}}},
        "simulation": {"sample_rate": 10, "points": 5, "runs": 2, "rotation": {"kind": "fixed"}}
    });
    let want = [
        ("bias[0]", 0.01),
        ("bias[2]", 0.02),
        ("scale_factor[1]", 3e-4),
        ("misalignment.xy", 1e-3),
        ("misalignment.zy", 2e-3),
        ("ins.gyro.bias[1]", 5e-7),
        ("ins.gyro.bias[2]", 1e-6),
        ("ins.gyro.scale_factor[0]", 5e-4),
        ("ins.gyro.misalignment.yx", 4e-4),
    ];
    let converted = rotmod::random::as_constants(&d);
    let (s, sim, ins) = rotmod::input::parse_simulate(&converted.to_string()).unwrap();
    let mut got: Vec<(String, f64)> = sim
        .constants
        .iter()
        .map(|c| (c.field.clone(), c.sigma))
        .collect();
    got.sort_by(|a, b| a.0.cmp(&b.0));
    let mut want: Vec<(String, f64)> = want.iter().map(|(f, v)| (f.to_string(), *v)).collect();
    want.sort_by(|a, b| a.0.cmp(&b.0));
    assert_eq!(got, want);
    let g = ins.unwrap().gyro;
    assert_eq!(s.bias.norm() + s.scale_factor.norm(), 0.0);
    assert_eq!(g.bias.norm() + g.scale_factor.norm(), 0.0);
    // Everything else is the document's own.
    let mut back = converted.clone();
    for (path, v) in [
        ("/bias/0", 0.01),
        ("/bias/2", -0.02),
        ("/scale_factor/1", 3e-4),
    ] {
        *back.pointer_mut(path).unwrap() = json!(v);
    }
    assert_eq!(back["simulation"], d["simulation"]);
    assert_eq!(back["bias"], d["bias"]);
    assert_eq!(back["ins"]["latitude"], d["ins"]["latitude"]);
}
