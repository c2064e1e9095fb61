//! Two-axis gimbal schemes against what pins them: the exact INS chain
//! (one exponential per constant-rate segment) against Runge–Kutta on the
//! equations of docs/ins.md §3 with the forcing built from the gimbal's
//! matrices along the steps as written (an independent path: its own
//! poses, its own matrices); the noiseless sampled runs of both models
//! against those references; and what the second axis is for — the
//! vertical gyro's bias, which no turn about the vertical modulates, no
//! longer drives the heading, and the vertical accelerometer's bias no
//! longer grows the open-loop vertical velocity.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's

mod common;

use common::nav::{as_scheme, close, cx, cy, Reference, TestStep};
use nalgebra::{Matrix3, Vector3};
use rotmod::models::ins::sim::{self as inertial, exact::exact};
use rotmod::models::ins::{Ins, State};
use rotmod::scheme::{presets, Scheme};
use rotmod::Scenario;
use serde_json::{json, Value};
use std::f64::consts::PI;

/// Every error source, at 40° N, heading 0.4, given initial errors.
fn case(duration: f64, initial: Value) -> (Scenario, Ins) {
    common::nav::every_source(duration, initial)
}

const MIXED: [TestStep; 5] = [
    (1, PI, 4.0, 20.0),
    (0, 0.5 * PI, 3.0, 15.0),
    (1, -PI, 2.5, 0.0),
    (0, 1.5 * PI, 5.0, 11.0),
    (0, -2.0 * PI, 6.0, 9.0),
];

/// The chain of exponentials against RK4 of the equations along the same
/// steps, to 1e-9 of each vector's largest component.
#[test]
fn exact_chain_matches_direct_integration_on_two_axes() {
    let eight: Vec<TestStep> = LITERATURE_EIGHT
        .iter()
        .map(|&(axis, sign)| (axis, sign * PI, 4.0, 30.0))
        .collect();
    let given =
        json!({"attitude": [1e-4, -2e-4, 3e-4], "velocity": [0.1, -0.2], "position": [10, -20]});
    for (steps, duration) in [(MIXED.to_vec(), 3000.0), (eight, 7200.0)] {
        let (s, i) = case(duration, given.clone());
        let profile = as_scheme(&steps).profile().unwrap();
        let got = exact(&s, &i, &profile, &[duration]).unwrap()[0];
        let x0 = State::from([1e-4, -2e-4, 3e-4, 0.1, -0.2, 10.0, -20.0]);
        let want = Reference { s, ins: i }.integrate(x0, &steps);
        close(&got, &want, 1e-9, &format!("{} steps", steps.len()));
    }
}

/// The noiseless sampled INS run on two axes converges to the exact chain
/// at the trapezoid's order (≤ 1e-4 at 100 Hz, also with reversals
/// between samples), and the open-loop run to the quadrature of δA along
/// the same poses.
#[test]
fn sampled_runs_converge_to_the_references_on_two_axes() {
    let (s, i) = case(1800.0, json!({"alignment": "static"}));
    let scheme = as_scheme(&MIXED);
    let profile = scheme.profile().unwrap();
    let want = exact(&s, &i, &profile, &[s.duration]).unwrap()[0];
    let mut errors = Vec::new();
    for rate in [50.0, 100.0, 200.0] {
        let sim = common::settings(rate, scheme.clone());
        let plan = sim.plan(&s).unwrap();
        let run = inertial::run(&s, &i, &sim, &plan, &mut |_| false).unwrap();
        let got = State::from(run.r#final.to_array());
        let err = (0..7)
            .map(|k| (got[k] - want[k]).abs() / want.amax())
            .fold(0.0, f64::max);
        errors.push(err);
        if rate == 100.0 {
            close(&got, &want, 1e-4, "sampled at 100 Hz");
        }
    }
    // Second order: the rate's jumps at the dwells' ends enter by the
    // share of the step they hold.
    assert!(
        errors[0] / errors[1] > 3.5 && errors[1] / errors[2] > 3.5,
        "the error falls as Δt²: {errors:?}"
    );
    // Reversals between samples (legs of 1.3 turns at 0.63 rad/s).
    let reversing: Scheme =
        serde_json::from_value(json!({"kind": "reversing", "rate": 0.63, "turns": 1.3})).unwrap();
    let want = exact(&s, &i, &reversing.profile().unwrap(), &[s.duration]).unwrap()[0];
    let sim = common::settings(100.0, reversing);
    let plan = sim.plan(&s).unwrap();
    let run = inertial::run(&s, &i, &sim, &plan, &mut |_| false).unwrap();
    close(
        &State::from(run.r#final.to_array()),
        &want,
        1e-4,
        "reversing at 100 Hz",
    );

    // Open loop: V(T) against the trapezoid of δA at 20 kHz with the matrices.
    let sim = common::settings(100.0, scheme);
    let plan = sim.plan(&s).unwrap();
    let got = rotmod::models::open_loop::integrator::run(
        &s,
        &sim,
        &plan,
        0,
        &mut rotmod::sim::sinks::Discard,
        &mut |_| false,
    )
    .unwrap();
    let mut v = Vector3::zeros();
    for p in common::nav::repeat(&common::nav::cycle_of_steps(&MIXED), s.duration) {
        let d = p.duration;
        let n = (d * 2e4).ceil() as usize;
        let h = d / n as f64;
        let da = |tau: f64| {
            let (a, b) = (p.pose[0] + p.rate[0] * tau, p.pose[1] + p.rate[1] * tau);
            let c = cx(b) * cy(a);
            let chat_t = (cx(b) * cy(a + s.angle_error)).transpose();
            let acc = s.specific_force;
            chat_t * (c * acc + s.error_matrix() * c * acc + s.bias) - acc
        };
        for j in 0..n {
            v += (da(j as f64 * h) + da((j + 1) as f64 * h)) * (0.5 * h);
        }
    }
    let err = (got.velocity - v).amax() / v.amax();
    assert!(err < 1e-3, "open-loop V {} vs {v}: {err}", got.velocity);
}

/// What the second axis is for: a vertical gyro bias, which no turn
/// about the vertical modulates, swings the heading error with the Earth
/// loop (24 h) and grows the position error (longitude) without bound
/// under single-axis schemes; the 8- and 16-position sequences turn the
/// gyro over and bound both. The same for the vertical accelerometer's
/// bias in the open-loop vertical velocity.
#[test]
fn two_axes_bound_what_the_vertical_axis_leaves() {
    let doc = json!({
        "bias": [0, 0, 0], "omega": 0.63, "duration": 86400, "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.7, "gyro": {"bias": [0, 4.85e-8, 0]}, "initial": {"alignment": "none"}}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    let i = i.unwrap();
    let times: Vec<f64> = (1..=48).map(|k| k as f64 * 1800.0).collect();
    // (|φ_D|, horizontal position error) on the grid.
    let errors = |scheme: &Scheme| -> Vec<(f64, f64)> {
        let p = scheme.profile().unwrap();
        exact(&s, &i, &p, &times)
            .unwrap()
            .iter()
            .map(|x| (x[2].abs(), x[5].hypot(x[6])))
            .collect()
    };
    let peak =
        |e: &[(f64, f64)], pick: fn(&(f64, f64)) -> f64| e.iter().map(pick).fold(0.0, f64::max);
    let all = presets(0.63);
    let pick = |id: &str| all.iter().find(|p| p.id == id).unwrap().scheme.clone();
    // Four-position 0°/180°/90°/270° about the vertical, turning at a
    // constant rate (the chain takes no ramps).
    let four = as_scheme(&[
        (0, PI, 4.0, 30.0),
        (0, -0.5 * PI, 2.0, 30.0),
        (0, PI, 4.0, 30.0),
        (0, -1.5 * PI, 6.0, 30.0),
    ]);
    let mut single = Vec::new();
    for scheme in [pick("continuous"), four] {
        let e = errors(&scheme);
        // 0.01 °/h: the heading swings by ~ε/Ω·… ≈ 6.6e-4 rad, the
        // position error grows through the day, to ~10 km.
        assert!(peak(&e, |v| v.0) > 5e-4, "{scheme:?}: {e:?}");
        assert!(
            e[47].1 > 1.2 * e[23].1 && e[47].1 > 5e3,
            "{scheme:?}: {e:?}"
        );
        single.push(e);
    }
    for id in ["dual8", "dual16", "dual16i"] {
        let e = errors(&pick(id));
        let (heading, position) = (peak(&e, |v| v.0), peak(&e, |v| v.1));
        assert!(
            heading < 0.02 * peak(&single[0], |v| v.0),
            "{id}: heading peak {heading}: {e:?}"
        );
        assert!(
            position < 0.02 * single[0][47].1,
            "{id}: position peak {position} against {}: {e:?}",
            single[0][47].1
        );
        // Bounded: the second half of the day no worse than the first.
        let half = |r: std::ops::Range<usize>| e[r].iter().map(|v| v.1).fold(0.0, f64::max);
        assert!(half(24..48) < 1.5 * half(0..24), "{id}: {e:?}");
    }

    // Open loop, the vertical accelerometer bias: V_y = b·T about the
    // vertical only, bounded by about b × (a turn's time) with x turns.
    let s = Scenario {
        bias: Vector3::new(0.0, 1e-3, 0.0),
        duration: 3600.0,
        ..Scenario::table2()
    };
    for (id, bounded) in [
        ("four", false),
        ("dual8", true),
        ("dual16", true),
        ("dual16i", true),
    ] {
        let sim = common::settings(20.0, pick(id));
        let plan = sim.plan(&s).unwrap();
        let v = rotmod::models::open_loop::integrator::run(
            &s,
            &sim,
            &plan,
            0,
            &mut rotmod::sim::sinks::Discard,
            &mut |_| false,
        )
        .unwrap()
        .velocity;
        let bt = 1e-3 * s.duration;
        if bounded {
            assert!(v.amax() < 0.02 * bt, "{id}: {v} against b·T = {bt}");
        } else {
            assert!((v.y - bt).abs() < 1e-9 * bt, "{id}: {v}");
        }
    }
}

/// A sequence's steps are checked before any work, each error naming its field.
#[test]
fn bad_sequences_name_the_field() {
    for (steps, field) in [
        (json!([]), "simulation.rotation.steps"),
        (
            json!([{"axis": "x", "angle": 1.0}]),
            "simulation.rotation.steps[0]",
        ),
        (
            json!([{"angle": 1.0, "rate": 1.0, "duration": 2.0}]),
            "simulation.rotation.steps[0]",
        ),
        (
            json!([{"angle": 1.0, "rate": -1.0}]),
            "simulation.rotation.steps[0].rate",
        ),
        (
            json!([{"angle": 1.0, "duration": 0.0}]),
            "simulation.rotation.steps[0].duration",
        ),
        (
            json!([{"angle": 1.0, "duration": 1.0, "dwell": -1.0}]),
            "simulation.rotation.steps[0].dwell",
        ),
        (
            json!([{"angle": 0.0, "duration": 1.0}]),
            "simulation.rotation.steps[0]",
        ),
        (
            json!([{"axis": "x", "angle": 1e9, "duration": 1.0}]),
            "simulation.rotation.steps[0].angle",
        ),
        // Both axes, the x turns not whole: each cycle would start elsewhere.
        (
            json!([{"axis": "x", "angle": 1.0, "duration": 1.0}, {"axis": "y", "angle": 2.0 * PI, "duration": 1.0}]),
            "simulation.rotation.steps",
        ),
    ] {
        let scheme: Scheme =
            serde_json::from_value(json!({"kind": "sequence", "steps": steps})).unwrap();
        let err = scheme.profile().unwrap_err().to_string();
        assert!(err.starts_with(&format!("{field}:")), "{steps}: {err}");
    }
    let unknown = serde_json::from_value::<Scheme>(
        json!({"kind": "sequence", "steps": [{"axis": "z", "angle": 1.0, "duration": 1.0}]}),
    );
    assert!(unknown.is_err());
}

/// The literature's 8-position order (PSINS `test_RSINS_2_axis.m`, rows
/// 1–8, about the IMU's axes z+ x− z+ x− x− z+ x− z+) on rotmod's gimbal,
/// written out by hand: the outer y turns flip sign while the IMU is
/// upside down. As (axis: 0 = y, 1 = x; sign).
const LITERATURE_EIGHT: [(usize, f64); 8] = [
    (0, 1.0),
    (1, -1.0),
    (0, -1.0),
    (1, -1.0),
    (1, -1.0),
    (0, -1.0),
    (1, -1.0),
    (0, 1.0),
];

/// One cycle's moments from the test's own matrices (turns of 4 s, dwells
/// of 30 s, midpoint nodes): net turns (y, x), max |mean Ĉᵀ|, max over
/// G = E_ij of |∫Ĉᵀ·G·w dt| at the cycle's end, and the largest
/// |∫₀ᵗ Ĉᵀ·G·w dτ| on the way, for i = j and for i ≠ j.
fn moments(turns: &[(usize, f64)]) -> ([f64; 2], f64, f64, [f64; 2]) {
    let (mut a, mut b) = (0.0f64, 0.0f64);
    let mut mean = Matrix3::<f64>::zeros();
    let mut drift = [[Vector3::<f64>::zeros(); 3]; 3];
    let mut swing = [0.0f64; 2];
    let n = 2000;
    let period = turns.len() as f64 * 34.0;
    for &(axis, sign) in turns {
        let rate = sign * PI / 4.0;
        for k in 0..n {
            let th = sign * PI * (k as f64 + 0.5) / n as f64;
            let (aa, bb, w) = if axis == 0 {
                (a + th, b, -(cx(b) * Vector3::y()) * rate)
            } else {
                (a, b + th, -Vector3::x() * rate)
            };
            let ct = (cx(bb) * cy(aa)).transpose();
            mean += ct * (4.0 / n as f64 / period);
            for (i, row) in drift.iter_mut().enumerate() {
                for (j, d) in row.iter_mut().enumerate() {
                    *d += ct.column(i) * (w[j] * 4.0 / n as f64);
                    let g = usize::from(i != j);
                    swing[g] = swing[g].max(d.norm());
                }
            }
        }
        if axis == 0 {
            a += sign * PI;
        } else {
            b += sign * PI;
        }
        mean += (cx(b) * cy(a)).transpose() * (30.0 / period);
    }
    let left = drift.iter().flatten().map(|d| d.amax()).fold(0.0, f64::max);
    ([a / (2.0 * PI), b / (2.0 * PI)], mean.amax(), left, swing)
}

fn steps_of(scheme: &Scheme) -> Vec<(usize, f64)> {
    match scheme {
        Scheme::Sequence { steps, .. } => steps
            .iter()
            .map(|s| (s.axis.index(), s.angle.signum()))
            .collect(),
        other => panic!("not a sequence: {other:?}"),
    }
}

/// Why the dual-axis presets are the literature's: from the test's own
/// matrices, every one averages Ĉᵀ to zero over a cycle (every constant
/// bias modulated) and cancels ∫Ĉᵀ·G·w, what the gyros' scale factors and
/// non-orthogonality make of the turns, for any G; the retired orders of
/// rotmod's own did not (the 8-position leaves it). The 8-position is the
/// PSINS order written out by hand; each preset's facts (net turns, what it
/// cancels, the excursion: π per unit scale factor, 4 per unit
/// non-orthogonality) are the library's `cycle_facts` too.
#[test]
fn presets_cancel_what_they_are_for() {
    let all = presets(0.63);
    let pick = |id: &str| all.iter().find(|p| p.id == id).unwrap().scheme.clone();
    assert_eq!(steps_of(&pick("dual8")), LITERATURE_EIGHT.to_vec());
    for (id, net) in [
        ("dual8", [0.0, -2.0]),
        ("dual16", [0.0, 0.0]),
        ("dual16i", [0.0, 0.0]),
    ] {
        let scheme = pick(id);
        let (turns, mean, left, swing) = moments(&steps_of(&scheme));
        assert!(
            (turns[0] - net[0]).abs() < 1e-12 && (turns[1] - net[1]).abs() < 1e-12,
            "{id}: {turns:?}"
        );
        assert!(
            mean < 1e-9 && left < 1e-9,
            "{id}: mean Ĉᵀ {mean}, turn errors {left}"
        );
        assert!(
            (swing[0] - PI).abs() < 1e-5 && (swing[1] - 4.0).abs() < 1e-5,
            "{id}: {swing:?}"
        );
        let facts = scheme.profile().unwrap().cycle_facts().unwrap();
        assert!(
            facts.cancels_biases && facts.cancels_turn_errors,
            "{id}: {facts:?}"
        );
        assert_eq!(
            [facts.net_turns.y, facts.net_turns.x].map(f64::round),
            net,
            "{id}"
        );
        let e = facts.excursion;
        assert!(
            (e.scale_factor - swing[0]).abs() < 1e-4
                && (e.non_orthogonality - swing[1]).abs() < 1e-4,
            "{id}: {e:?}"
        );
    }
    let retired = rotmod::scheme::retired_presets();
    let old = |id: &str| retired.iter().find(|p| p.id == id).unwrap().scheme.clone();
    let (_, mean, left, _) = moments(&steps_of(&old("eight")));
    assert!(mean < 1e-9 && left > 1.0, "the old eight: {mean}, {left}");
    let facts = old("eight").profile().unwrap().cycle_facts().unwrap();
    assert!(facts.cancels_biases && !facts.cancels_turn_errors);
}

/// The runs of the issue that replaced the presets: noiseless, 50 Hz,
/// 40° N, 90 min, no initial errors; every gyro non-orthogonality at +20″,
/// then scale factors of 100, 200, 300 ppm. The literature's 8-position
/// leaves 105 m and 169 m where rotmod's own order left 181 km and
/// 1.07 km; the improved 16-position is no worse than the 8; the plain
/// 16-position is as good on non-orthogonality and 1.17× the 8 on the
/// scale factors. Both retired orders are far worse on both.
#[test]
fn the_literatures_schemes_beat_rotmods_own() {
    let run = |gyro: Value, scheme: Scheme| -> f64 {
        let doc = json!({
            "bias": [0, 0, 0], "omega": 0.63, "duration": 5400, "specific_force": [0, 9.80665, 0],
            "ins": {"latitude": 40f64.to_radians(), "gyro": gyro}
        });
        let (s, i) = rotmod::input::split_ins(doc).unwrap();
        let sim = common::settings(50.0, scheme);
        let plan = sim.plan(&s).unwrap();
        let r = inertial::run(&s, &i.unwrap(), &sim, &plan, &mut |_| false).unwrap();
        r.r#final.horizontal_position()
    };
    let arcsec = PI / 648_000.0;
    let m = 20.0 * arcsec;
    let lean = json!({"misalignment": {"xy": m, "xz": m, "yx": m, "yz": m, "zx": m, "zy": m}});
    let scale = json!({"scale_factor": [1e-4, 2e-4, 3e-4]});
    let all = presets(0.63);
    let pick = |id: &str| all.iter().find(|p| p.id == id).unwrap().scheme.clone();
    let retired = rotmod::scheme::retired_presets();
    for (gyro, eight, old) in [(lean, 105.0, 181e3), (scale, 169.0, 1.07e3)] {
        let lit = run(gyro.clone(), pick("dual8"));
        assert!((lit / eight - 1.0).abs() < 0.05, "{gyro}: dual8 {lit}");
        let was = run(gyro.clone(), retired[0].scheme.clone());
        assert!(
            (was / old - 1.0).abs() < 0.05,
            "{gyro}: the old eight {was}"
        );
        let improved = run(gyro.clone(), pick("dual16i"));
        assert!(improved < 1.1 * lit, "{gyro}: dual16i {improved} vs {lit}");
        let sixteen = run(gyro.clone(), pick("dual16"));
        assert!(sixteen < 1.2 * lit, "{gyro}: dual16 {sixteen} vs {lit}");
        let was = run(gyro.clone(), retired[1].scheme.clone());
        assert!(
            was > 2.0 * lit.max(sixteen),
            "{gyro}: the old sixteen {was}"
        );
    }
}

/// `simulate`'s `exact`: the scheme's response at T without noise, for a
/// scheme of constant rates (here the 16-position preset, to which the
/// sampled run agrees at 100 Hz), and none for a ramped one.
#[test]
fn the_report_carries_the_schemes_exact_response() {
    let (s, i) = case(3600.0, json!({"alignment": "rotating"}));
    let all = presets(0.63);
    let pick = |id: &str| all.iter().find(|p| p.id == id).unwrap().scheme.clone();
    let scheme = pick("dual16i");
    let got = inertial::exact::at_end(&s, &i, &scheme).unwrap().unwrap();
    let sim = common::settings(100.0, scheme);
    let plan = sim.plan(&s).unwrap();
    let run = inertial::run(&s, &i, &sim, &plan, &mut |_| false).unwrap();
    close(
        &State::from(got.to_array()),
        &State::from(run.r#final.to_array()),
        1e-4,
        "16-position at 100 Hz",
    );
    assert_eq!(
        inertial::exact::at_end(&s, &i, &pick("four")).unwrap(),
        None
    );
}

/// The errors at T that sizing judges, which take the whole cycles of a
/// scheme at once (one cycle's map raised to their number), against the
/// chain walked segment by segment (held to Runge–Kutta above), over
/// thousands of cycles: short steps of every kind, the literature's
/// eight-position sequence, and the reversing preset at its fastest.
#[test]
fn whole_cycles_at_once_agree_with_the_chain_walked_through() {
    use rotmod::models::ins::sizing::at_t_judged_on;
    use rotmod::sizing::signs::Signs;
    let short: Vec<TestStep> = MIXED
        .iter()
        .map(|&(axis, angle, turn, dwell)| (axis, angle, 0.1 * turn, 0.1 * dwell))
        .collect();
    let eight: Vec<TestStep> = LITERATURE_EIGHT
        .iter()
        .map(|&(axis, sign)| (axis, sign * PI, 2.0, 1.0))
        .collect();
    let given =
        json!({"attitude": [1e-4, -2e-4, 3e-4], "velocity": [0.1, -0.2], "position": [10, -20]});
    let reversing = presets(2.0 * PI)
        .into_iter()
        .find(|p| p.id == "reversing")
        .unwrap()
        .scheme;
    for (name, scheme) in [
        ("short steps", as_scheme(&short)),
        ("eight", as_scheme(&eight)),
        ("reversing", reversing),
    ] {
        let (s, i) = case(7200.0, given.clone());
        let profile = scheme.profile().unwrap();
        let walked = exact(&s, &i, &profile, &[s.duration]).unwrap()[0];
        let got = at_t_judged_on(&s, &i, &profile, Signs::AsEntered);
        for (g, w, what) in [
            (got.velocity, walked[3].hypot(walked[4]), "velocity"),
            (got.position, walked[5].hypot(walked[6]), "position"),
        ] {
            assert!((g - w).abs() <= 1e-9 * w, "{name}, {what}: {g} against {w}");
        }
    }
}
