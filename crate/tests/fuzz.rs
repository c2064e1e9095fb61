//! Random inputs for every command's parser and computation (issue 14's
//! fuzzing, kept): valid documents mutated at random — a leaf replaced by
//! an extreme or wrong value, a key dropped, added or written twice, the
//! text cut or extended — then read by the command's parser; what is
//! accepted is computed (when its work is small) and its output must hold
//! only finite numbers, nulls only where docs/cli.md documents them. No
//! input may panic. `ROTMOD_FUZZ_CASES` sets the inputs per command
//! (`cargo xtask fuzz` runs a million in all); the counts go to stderr.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // powf for the test's own numbers

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde_json::{json, Value};
use std::f64::consts::PI;

fn cases() -> usize {
    std::env::var("ROTMOD_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1500)
}

/// A number from every decade of f64 and both signs, with the edges.
fn extreme(rng: &mut StdRng) -> f64 {
    match rng.random_range(0..8) {
        0 => [
            0.0,
            -0.0,
            5e-324,
            1e-308,
            f64::MAX,
            f64::MIN_POSITIVE,
            1.0,
            0.63,
        ][rng.random_range(0..8)],
        1 => rng.random_range(-10.0..10.0),
        2 => (rng.random_range(0..4) as f64) * std::f64::consts::FRAC_PI_2,
        _ => {
            let e: f64 = rng.random_range(-320.0..308.0);
            let m = 10f64.powf(e);
            if rng.random_bool(0.5) {
                m
            } else {
                -m
            }
        }
    }
}

fn random_value(rng: &mut StdRng, depth: usize) -> Value {
    match rng.random_range(0..if depth > 2 { 6 } else { 9 }) {
        0..=2 => json!(extreme(rng)),
        3 => Value::Null,
        4 => {
            let names = [
                "a",
                "fixed",
                "continuous",
                "x",
                "y",
                "static",
                "paper17",
                "\u{1b}[31m\n",
            ];
            json!(names[rng.random_range(0..names.len())])
        }
        5 => json!(rng.random_range(0..5) as u64),
        6 => Value::Array(
            (0..rng.random_range(0..5))
                .map(|_| random_value(rng, depth + 1))
                .collect(),
        ),
        7 => {
            let kind =
                ["fixed", "continuous", "reversing", "indexed", "sequence"][rng.random_range(0..5)];
            json!({"kind": kind, "rate": extreme(rng), "turns": extreme(rng)})
        }
        _ => Value::Bool(rng.random_bool(0.5)),
    }
}

/// Every leaf's path in `v` (object keys and array indices).
fn leaves(v: &Value, path: Vec<Value>, out: &mut Vec<Vec<Value>>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                let mut p = path.clone();
                p.push(json!(k));
                leaves(x, p, out);
            }
        }
        Value::Array(xs) => {
            for (i, x) in xs.iter().enumerate() {
                let mut p = path.clone();
                p.push(json!(i));
                leaves(x, p, out);
            }
        }
        _ => {}
    }
    out.push(path);
}

fn at<'a>(v: &'a mut Value, path: &[Value]) -> &'a mut Value {
    path.iter().fold(v, |v, k| match k {
        Value::String(k) => &mut v[k.as_str()],
        k => &mut v[k.as_u64().unwrap() as usize],
    })
}

/// `base` changed in a few random places, as text.
fn mutate(rng: &mut StdRng, base: &Value) -> String {
    let mut v = base.clone();
    for _ in 0..if rng.random_bool(0.6) { 1 } else { 3 } {
        let mut paths = Vec::new();
        leaves(&v, vec![], &mut paths);
        let path = paths[rng.random_range(0..paths.len())].clone();
        match rng.random_range(0..10) {
            0..=5 => *at(&mut v, &path) = random_value(rng, 0),
            6 if !path.is_empty() => {
                let (last, parent) = path.split_last().unwrap();
                match (at(&mut v, parent), last) {
                    (Value::Object(m), Value::String(k)) => {
                        m.remove(k);
                    }
                    (Value::Array(xs), k) if !xs.is_empty() => {
                        xs.remove(k.as_u64().unwrap() as usize);
                    }
                    _ => {}
                }
            }
            7 => {
                if let Value::Object(m) = at(&mut v, &path) {
                    let key = [
                        "bias",
                        "rate",
                        "speed",
                        "ins",
                        "kind",
                        "\u{0}",
                        "simulation",
                    ][rng.random_range(0..7)];
                    m.insert(key.into(), random_value(rng, 1));
                }
            }
            _ => {
                let x = extreme(rng);
                *at(&mut v, &path) = json!(x);
            }
        }
    }
    let mut text = v.to_string();
    match rng.random_range(0..12) {
        0 => text.truncate(rng.random_range(0..text.len().max(1))),
        1 => text.push_str([" x", "{}", "]", " ", "\n"][rng.random_range(0..5)]),
        2 => text = text.replacen('{', "{\"duration\": 7, ", 1),
        3 => text = format!("[{text}]"),
        _ => {}
    }
    text
}

/// The keys under which a null is documented (docs/cli.md: `period` and the
/// paper's rotating formulas at ω = 0, `improvement` at zero, `shares`
/// when all are 0; every `Option` of `size` and of the simulation's
/// report). Any other null is a number that was not finite.
fn nulls_outside(v: &Value, allowed: &[&str], path: &str, out: &mut Vec<String>) {
    match v {
        Value::Null if !allowed.iter().any(|a| path.split('.').any(|k| k == *a)) => {
            out.push(path.to_string())
        }
        Value::Object(m) => m
            .iter()
            .for_each(|(k, x)| nulls_outside(x, allowed, &format!("{path}.{k}"), out)),
        Value::Array(xs) => xs.iter().for_each(|x| nulls_outside(x, allowed, path, out)),
        _ => {}
    }
}

/// A prediction's JSON holds nulls only where docs/cli.md says: `period`,
/// the paper's rotating formulas and `mean_velocity` at ω = 0,
/// `improvement` at zero, `shares` when every source is 0.
fn assert_prediction_finite(v: &Value, omega: f64, text: &str) {
    let mut allowed = vec!["improvement", "shares", "dominant"];
    if omega == 0.0 {
        allowed.extend(["period", "rotating", "mean_velocity"]);
    }
    let mut bad = Vec::new();
    nulls_outside(v, &allowed, "", &mut bad);
    assert!(bad.is_empty(), "{text}: null at {bad:?}");
}

#[derive(Default)]
struct Tally {
    tried: usize,
    accepted: usize,
    computed: usize,
}

impl Tally {
    /// One of `bases`, mutated: the next input tried.
    fn next(&mut self, rng: &mut StdRng, bases: &[Value]) -> String {
        self.tried += 1;
        let base = &bases[rng.random_range(0..bases.len())];
        mutate(rng, base)
    }
}

fn report(command: &str, t: &Tally) {
    eprintln!(
        "fuzz {command}: {} inputs, {} accepted ({} computed), {} refused, 0 panics, 0 non-finite",
        t.tried,
        t.accepted,
        t.computed,
        t.tried - t.accepted
    );
}

fn table2() -> Value {
    json!({"bias": [0.023, 0, 0.013], "scale_factor": [1e-4, 0, 2e-4],
        "misalignment": {"xy": 1e-4, "zx": 2e-4}, "angle_error": 1e-4, "omega": 0.63,
        "duration": 5400, "specific_force": [0, 9.80665, 0], "model": "complete"})
}

fn with_ins(mut v: Value) -> Value {
    v["ins"] = json!({"latitude": 0.87, "heading": 0.3,
        "gyro": {"bias": [1e-7, 2e-7, 3e-7], "scale_factor": [0, 1e-5, 0]},
        "initial": {"alignment": "static"}});
    v
}

#[test]
fn predict_random_inputs() {
    let mut rng = StdRng::seed_from_u64(1);
    let bases = [table2(), with_ins(table2()), json!({"duration": 60})];
    let mut t = Tally::default();
    for _ in 0..cases() {
        let text = t.next(&mut rng, &bases);
        let Ok(c) = rotmod::input::parse_calculation(&text) else {
            continue;
        };
        t.accepted += 1;
        t.computed += 1;
        let p = rotmod::navigation::predict::predict(&c);
        let v = serde_json::to_value(&p).unwrap();
        assert_prediction_finite(&v, c.scenario.omega, &text);
        let csv = rotmod::navigation::predict::csv(&p, &c);
        assert!(
            !csv.contains("NaN") && !csv.contains("inf"),
            "{text}: {csv}"
        );
    }
    report("predict", &t);
}

#[test]
fn size_random_inputs() {
    let mut rng = StdRng::seed_from_u64(2);
    let mut a = table2();
    a["requirement"] =
        json!({"position": 1000, "velocity": 5, "max_rate": 6.3, "max_duration": 36000});
    let mut b = with_ins(table2());
    b["requirement"] = json!({"position": 1000});
    b["duration"] = json!(600);
    let mut c = b.clone();
    c["simulation"] =
        json!({"rotation": {"kind": "reversing", "rate": 0.63, "turns": 1, "acceleration": 2}});
    let bases = [a, b, c];
    let mut t = Tally::default();
    for _ in 0..cases() {
        let text = t.next(&mut rng, &bases);
        let Ok(rotmod::input::Sizing {
            scenario: s,
            requirement: req,
            ins,
            scheme,
            ..
        }) = rotmod::input::parse_size(&text)
        else {
            continue;
        };
        t.accepted += 1;
        if ins.is_some() && (s.duration > 1e5 || req.max_duration > 1e5) {
            continue;
        }
        t.computed += 1;
        let v = match &ins {
            Some(i) => {
                let go = &mut |_, _| rotmod::sim::Control::Continue;
                match rotmod::models::ins::sizing::size_with(&s, i, &req, scheme.as_ref(), go) {
                    Ok(out) => serde_json::to_value(out).unwrap(),
                    // A scheme with too many moves over the mission is
                    // refused, naming it.
                    Err(e) => {
                        assert!(e.to_string().contains("simulation.rotation"), "{text}: {e}");
                        continue;
                    }
                }
            }
            None => {
                serde_json::to_value(rotmod::models::open_loop::sizing::size(&s, &req)).unwrap()
            }
        };
        // A magnitude is there whenever what limits it is, unless the
        // budget is out of reach (another source already exceeds it).
        let mut bad = Vec::new();
        for side in ["fixed", "rotating"] {
            let b = &v["bias"][side];
            if !b["limited_by"].is_null() && b["magnitude"].is_null() && b["unreachable"].is_null()
            {
                bad.push(format!("bias.{side}.magnitude"));
            }
        }
        nulls_outside(
            &v,
            &[
                "velocity",
                "position",
                "unreachable",
                "limited_by",
                "omega",
                "band",
                "best",
                "magnitude",
                "bias",
                "duration",
                "limit",
                "gyro",
                "fixed",
                "rotating",
                "floor",
                "at_max_rate",
                "time",
                "rate",
            ],
            "",
            &mut bad,
        );
        assert!(bad.is_empty(), "{text}: null at {bad:?}\n{v}");
    }
    report("size", &t);
}

/// One scheme of every kind, the simulation fuzz targets' seeds.
fn schemes() -> [Value; 4] {
    [
        json!({"kind": "continuous", "rate": 0.63, "acceleration": 1}),
        json!({"kind": "reversing", "rate": 1, "turns": 1}),
        json!({"kind": "indexed", "angles": [0, PI], "dwell": 5, "transition": 1}),
        json!({"kind": "sequence", "steps": [{"angle": PI, "rate": 1, "dwell": 2}, {"axis": "x", "angle": 2.0 * PI, "duration": 3}, {"angle": PI, "rate": 1}]}),
    ]
}

#[test]
fn simulate_random_inputs() {
    let mut rng = StdRng::seed_from_u64(3);
    let sim = |rotation: Value| {
        json!({"sample_rate": 20, "rotation": rotation, "runs": 3, "points": 8, "seed": 5,
            "noise": {"vrw": [1e-3, 0, 0], "bias_instability": [0, 0, 1e-4], "correlation_time": [0, 0, 60]}})
    };
    let mut bases = Vec::new();
    for rotation in schemes() {
        let mut v =
            json!({"bias": [0.01, 0, 0.02], "duration": 120, "specific_force": [0, 9.8, 0]});
        v["simulation"] = sim(rotation);
        bases.push(v.clone());
        let mut i = with_ins(v);
        i["simulation"]["noise"]["gyro"] =
            json!({"arw": [1e-6, 0, 0], "rate_random_walk": [0, 0, 1e-8]});
        bases.push(i);
    }
    let mut t = Tally::default();
    for _ in 0..cases() {
        let text = t.next(&mut rng, &bases);
        let (s, sim, ins) = match rotmod::input::parse_simulate(&text) {
            Ok(parsed) => parsed,
            Err(e) => {
                scheme_refusal_names_its_place(&e, &text);
                continue;
            }
        };
        let Ok(plan) = sim.plan(&s) else { continue };
        t.accepted += 1;
        let work = sim.work_of(&plan, ins.is_some());
        if work.run + work.compare > 20_000 || sim.runs * sim.points > 20_000 {
            continue;
        }
        t.computed += 1;
        let quiet = &mut |_, _| rotmod::sim::Control::Continue;
        let (v, csv) = match &ins {
            Some(i) => match rotmod::models::ins::sim::report::simulate(&s, i, &sim, 1, quiet) {
                Ok(out) => (
                    serde_json::to_value(&out).unwrap(),
                    rotmod::models::ins::sim::report::csv(&out, &s, &sim, i),
                ),
                Err(e) => panic!("{text}: accepted by plan, then {e}"),
            },
            None => match rotmod::models::open_loop::report::simulate(&s, &sim, 1, quiet) {
                Ok(out) => (
                    serde_json::to_value(&out).unwrap(),
                    rotmod::models::open_loop::report::csv(&out, &s, &sim),
                ),
                Err(e) => panic!("{text}: accepted by plan, then {e}"),
            },
        };
        let mut bad = Vec::new();
        // Without noise a single run has no envelope and no band (docs/cli.md).
        let mut allowed = vec![
            "exact",
            "analytic",
            "limit",
            "warning",
            "warnings",
            "closed_form",
        ];
        if sim.runs == 1 && !sim.noisy() {
            allowed.extend(["band", "envelope", "envelope_t"]);
        }
        nulls_outside(&v, &allowed, "", &mut bad);
        assert!(bad.is_empty(), "{text}: null at {bad:?}");
        assert!(!csv.contains("NaN") && !csv.contains(",inf"), "{text}");
    }
    report("simulate", &t);
}

/// A refusal inside a scheme names the place inside it: a field's wrong
/// type, an unknown or repeated key, a value not among the allowed is
/// never reported at the scheme object itself (`simulation.rotation`,
/// `simulation.compare[i]`), only what is wrong with the object as a
/// whole (not an object, no kind, a preset with more).
fn scheme_refusal_names_its_place(e: &rotmod::Error, text: &str) {
    let rotmod::Error::Field { path, message } = e else {
        return;
    };
    let at_object = path == "simulation.rotation"
        || (path.starts_with("simulation.compare[")
            && path.ends_with(']')
            && !path["simulation.compare[".len()..].contains('['));
    let inner = [
        "not a number",
        "not a known field",
        "appears twice",
        "is not one of",
    ];
    assert!(
        !(at_object && inner.iter().any(|w| message.contains(w))),
        "{text}: {path}: {message}"
    );
}

/// The accepted noiseless open-loop inputs of `simulate_random_inputs`,
/// run on two threads (one computing V's increments, the other summing
/// them): the one-thread run's curves and V, S at T to the bit, whatever
/// the profile (runs of a few samples, windows cut short by segment ends,
/// more points than samples).
#[test]
fn random_runs_on_two_threads_are_the_run() {
    use rotmod::sim::sinks::{Decimator, Discard};
    let mut rng = StdRng::seed_from_u64(6);
    let mut bases = Vec::new();
    for rotation in schemes() {
        bases.push(json!({"bias": [0.01, 0, 0.02], "scale_factor": [1e-4, 0, 2e-4], "duration": 120,
            "specific_force": [0, 9.8, 0], "simulation": {"sample_rate": 20, "rotation": rotation, "points": 8}}));
    }
    let mut t = Tally::default();
    for _ in 0..cases() {
        let text = t.next(&mut rng, &bases);
        let Ok((s, mut sim, None)) = rotmod::input::parse_simulate(&text) else {
            continue;
        };
        sim.noise = Default::default();
        sim.runs = 1;
        let Ok(plan) = sim.plan(&s) else { continue };
        t.accepted += 1;
        if plan.steps > 20_000 || sim.points > 20_000 {
            continue;
        }
        t.computed += 1;
        let mut dec = Decimator::new(plan.steps, sim.points);
        let end =
            rotmod::models::open_loop::integrator::run(&s, &sim, &plan, 1, &mut dec, &mut |_| {
                false
            })
            .unwrap();
        let mut two = Decimator::new(plan.steps, sim.points);
        let got = rotmod::models::open_loop::integrator::run_on(
            &s,
            &sim,
            &plan,
            1,
            2,
            &mut two,
            &mut Discard,
            &mut |_| false,
        )
        .unwrap_or_else(|| panic!("{text}: not cancelled"));
        assert_eq!(got, end, "{text}: two threads, V, S at T");
        assert!(
            two.finish() == dec.finish(),
            "{text}: two threads, the curves"
        );
    }
    report("two threads", &t);
}

#[test]
fn sweep_random_axes() {
    let mut rng = StdRng::seed_from_u64(4);
    let mut t = Tally::default();
    let s = rotmod::Scenario::table2();
    let piece = |rng: &mut StdRng| -> String {
        match rng.random_range(0..4) {
            0 => format!("{}", extreme(rng)),
            1 => format!("{}", rng.random_range(0..200)),
            2 => ["", "x", "-1", "1e400", "NaN", "inf", "lin", "log", ":"][rng.random_range(0..9)]
                .to_string(),
            _ => format!("{}", rng.random_range(0.0..100.0)),
        }
    };
    for _ in 0..cases() {
        let axis = |rng: &mut StdRng| {
            let n = if rng.random_bool(0.7) {
                3
            } else {
                rng.random_range(1..6)
            };
            let mut parts: Vec<String> = (0..n).map(|_| piece(rng)).collect();
            if n >= 3 && rng.random_bool(0.7) {
                // Mostly the shape it takes: start:end:count.
                let a: f64 = rng.random_range(0.0..50.0);
                parts[0] = format!("{a}");
                parts[1] = format!("{}", a + rng.random_range(0.0..1e4));
                parts[2] = format!("{}", rng.random_range(1..30));
            }
            parts.join(":")
        };
        let (a, b) = (axis(&mut rng), axis(&mut rng));
        t.tried += 1;
        let (Ok(omega), Ok(duration)) = (
            rotmod::navigation::sweep::SweepAxis::omega("--omega", &a),
            rotmod::navigation::sweep::SweepAxis::duration("--duration", &b),
        ) else {
            continue;
        };
        t.accepted += 1;
        let Ok(sw) = rotmod::navigation::sweep::sweep(&s, &omega, &duration) else {
            continue;
        };
        t.computed += 1;
        let csv = rotmod::navigation::sweep::csv(&sw, &s);
        assert!(!csv.contains("NaN") && !csv.contains(",inf"), "{a} {b}");
    }
    report("sweep", &t);
}

/// A magnitude log-uniform over [lo, hi], either sign when `signed`.
fn log_uniform(rng: &mut StdRng, lo: f64, hi: f64, signed: bool) -> f64 {
    let v = 10f64.powf(rng.random_range(lo.log10()..=hi.log10()));
    if signed && rng.random_bool(0.5) {
        -v
    } else {
        v
    }
}

/// Over the whole accepted range — every field at any decade its range
/// allows, down to the smallest |ω| and T — every number `predict` and
/// `size` promise is finite: nulls only where docs/cli.md says.
#[test]
fn the_whole_accepted_range_gives_finite_answers() {
    let mut rng = StdRng::seed_from_u64(5);
    let mut t = Tally::default();
    for _ in 0..(cases() / 10).max(300) {
        let r = &mut rng;
        let mut three = |lo: f64, hi: f64| -> Vec<f64> {
            (0..3)
                .map(|_| {
                    if r.random_bool(0.2) {
                        0.0
                    } else {
                        log_uniform(r, lo, hi, true)
                    }
                })
                .collect()
        };
        let (bias, scale, force) = (three(1e-12, 1e3), three(1e-12, 1.0), three(1e-6, 1e4));
        let omega = if rng.random_bool(0.1) {
            0.0
        } else {
            log_uniform(&mut rng, 1e-100, 1e4, true)
        };
        let duration = log_uniform(&mut rng, 1e-6, 1e8, false);
        let m = log_uniform(&mut rng, 1e-12, 1.0, true);
        let doc = json!({"bias": bias, "scale_factor": scale, "specific_force": force,
            "misalignment": {"xy": m, "zx": -m, "yz": m}, "angle_error": log_uniform(&mut rng, 1e-12, 3.0, true),
            "omega": omega, "duration": duration,
            "model": if rng.random_bool(0.5) { "complete" } else { "paper17" }});
        let text = doc.to_string();
        let s = rotmod::input::parse_scenario(&text).unwrap_or_else(|e| panic!("{text}: {e}"));
        t.tried += 1;
        t.accepted += 1;
        let v = serde_json::to_value(rotmod::predict(&s)).unwrap();
        assert_prediction_finite(&v, s.omega, &text);
        let mut sized = doc.clone();
        sized["requirement"] = json!({"position": log_uniform(&mut rng, 1e-6, 1e12, false)});
        let rotmod::input::Sizing {
            scenario: s,
            requirement: req,
            ..
        } = rotmod::input::parse_size(&sized.to_string()).unwrap();
        let v = serde_json::to_value(rotmod::models::open_loop::sizing::size(&s, &req)).unwrap();
        for side in ["fixed", "rotating"] {
            let b = &v["bias"][side];
            assert!(
                b["limited_by"].is_null()
                    || !b["magnitude"].is_null()
                    || !b["unreachable"].is_null(),
                "{sized}: bias.{side}: {b}"
            );
        }
        assert!(!v["rate"]["floor"].is_null(), "{sized}: rate.floor is null");
        t.computed += 1;
    }
    report("the accepted range (predict and size)", &t);
}
