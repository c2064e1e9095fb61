//! The sampled INS run against the exact INS response: noiseless and
//! turning continuously (or fixed), it agrees to 1e-4 at 100 Hz and its
//! error falls as Δt² (the trapezoid's order); the curves start at the
//! alignment's errors and end at the final ones.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's

mod common;

use rotmod::models::ins::sim::{self as inertial, InsSingle};
use rotmod::models::ins::{self, Ins};
use rotmod::scheme::Scheme;
use rotmod::Scenario;
use serde_json::json;

/// The Table 2 bias on a level platform at 50° N with every gyro error,
/// a scale factor on the rotation axis, self-aligned while turning.
fn case(alignment: &str) -> (Scenario, Ins) {
    let doc = json!({
        "bias": [0.023, 0.001, 0.013], "scale_factor": [1e-4, 2e-4, 3e-4],
        "omega": 0.63, "duration": 5400, "specific_force": [0, 9.80665, 0],
        "ins": {
            "latitude": 0.8727, "heading": 0.3,
            "gyro": {"bias": [2e-6, 1e-6, 3e-6], "scale_factor": [1e-4, 5e-4, 2e-4],
                     "misalignment": {"xy": 1e-4, "zy": -2e-4, "yx": 5e-5}},
            "initial": {"alignment": alignment}
        }
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    (s, i.unwrap())
}

/// Continuous rotation at 0.63 rad/s, and reversing one turn each way at it.
fn one_way_and_back() -> [Scheme; 2] {
    [
        Scheme::Continuous {
            rate: 0.63,
            acceleration: None,
        },
        Scheme::Reversing {
            rate: 0.63,
            turns: 1.0,
            acceleration: None,
        },
    ]
}

fn sampled(s: &Scenario, i: &Ins, scheme: Scheme, sample_rate: f64) -> InsSingle {
    let sim = common::settings(sample_rate, scheme);
    let plan = sim.plan(s).unwrap();
    inertial::run(s, i, &sim, &plan, &mut |_| false).unwrap()
}

/// Largest difference over the state, relative to the largest magnitude of
/// each group (attitude, velocity, position).
fn worst(got: &InsSingle, want: &ins::InsNav) -> f64 {
    let rel = |g: &[f64], w: &[f64]| {
        let scale = w.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        g.iter()
            .zip(w)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs() / scale))
    };
    let f = &got.r#final;
    rel(&f.attitude, want.attitude.as_slice())
        .max(rel(&f.velocity, &want.velocity))
        .max(rel(&f.position, &want.position))
}

#[test]
fn continuous_rotation_sampled_agrees_with_the_exact_response() {
    for alignment in ["none", "static", "rotating"] {
        let (s, i) = case(alignment);
        let exact = ins::at(&s, &i, s.duration).unwrap();
        let continuous = Scheme::Continuous {
            rate: s.omega,
            acceleration: None,
        };
        let at100 = sampled(&s, &i, continuous.clone(), 100.0);
        let e100 = worst(&at100, &exact.rotating);
        assert!(e100 <= 1e-4, "{alignment}: {e100} at 100 Hz");
        // Second order: halving Δt quarters the error.
        let e10 = worst(&sampled(&s, &i, continuous.clone(), 10.0), &exact.rotating);
        let e20 = worst(&sampled(&s, &i, continuous, 20.0), &exact.rotating);
        let order = (e10 / e20).log2();
        assert!(
            (order - 2.0).abs() < 0.3,
            "{alignment}: order {order} ({e10} → {e20})"
        );
        // A fixed platform: the exact fixed response.
        let fixed = sampled(&s, &i, Scheme::Fixed, 20.0);
        let ef = worst(&fixed, &exact.fixed);
        assert!(ef <= 1e-5, "{alignment}: fixed {ef}");
    }
}

#[test]
fn the_curves_run_from_the_alignment_to_the_final_errors() {
    let (s, i) = case("static");
    let run = sampled(
        &s,
        &i,
        Scheme::Continuous {
            rate: s.omega,
            acceleration: None,
        },
        20.0,
    );
    let d = ins::Dynamics::new(&s, &i);
    let x0 = d.initial(&s, s.omega);
    // The last bucket (of 99, 200 points a curve) holds T: its extremes
    // bound the final value.
    let last_bucket = |c: &rotmod::sim::sinks::Curve, end: f64, what: &str| {
        let n = c.t.len();
        assert!(n <= 201, "{what}: {n} points");
        let from = s.duration * (1.0 - 1.0 / 99.0) - 1.0;
        let tail: Vec<f64> = (0..n).filter(|&j| c.t[j] >= from).map(|j| c.v[j]).collect();
        let (lo, hi) = tail
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        assert!(lo <= end && end <= hi, "{what}: {end} outside {lo}..{hi}");
    };
    for (k, c) in run.curves.attitude.iter().enumerate() {
        assert_eq!(c.v[0], x0[k], "attitude {k} starts at the alignment's");
        last_bucket(c, run.r#final.attitude[k], "attitude");
    }
    for (k, c) in run.curves.position.iter().enumerate() {
        assert_eq!(c.v[0], 0.0);
        last_bucket(c, run.r#final.position[k], "position");
    }
    // The heading error drifts: the vertical gyro's bias is not modulated.
    assert!(run.r#final.attitude[2].abs() > 1e-4);
}

/// The rotation-axis gyro's scale factor s senses the platform's own rate:
/// turning continuously it is a drift s·ω about the vertical, and the
/// heading error grows as s·ω·T; a scheme that turns back (reversing, four
/// positions out and back) cancels it and the heading stays bounded.
#[test]
fn continuous_rotation_turns_the_scale_factor_into_heading_drift_and_reversals_cancel_it() {
    let doc = json!({
        "omega": 0.63, "duration": 3600, "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "gyro": {"scale_factor": [0, 1e-3, 0]}}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    let i = i.unwrap();
    let drift = 1e-3 * 0.63 * 3600.0;
    let heading = |scheme: Scheme| sampled(&s, &i, scheme, 20.0).r#final.attitude[2].abs();
    let continuous = heading(Scheme::Continuous {
        rate: 0.63,
        acceleration: None,
    });
    assert!(
        (continuous / drift - 1.0).abs() < 0.1,
        "continuous: {continuous} vs s·ω·T = {drift}"
    );
    let reversing = heading(Scheme::Reversing {
        rate: 0.63,
        turns: 1.0,
        acceleration: None,
    });
    let pi = std::f64::consts::PI;
    let four = heading(Scheme::Indexed {
        angles: vec![0.0, pi, 2.0 * pi, pi],
        dwell: 30.0,
        transition: Some(4.0),
        acceleration: None,
    });
    for (name, h) in [("reversing", reversing), ("four positions", four)] {
        assert!(h < 0.01 * drift, "{name}: {h} rad against {drift}");
    }
}

/// Gyro angle random walk alone on a fixed platform: the heading error is
/// a random walk, var φ_D(T) = arw²·T (the Earth rate's coupling adds
/// well under a per cent over 10 min); the same seed gives the same run.
#[test]
fn gyro_angle_random_walk_spreads_the_heading_as_its_density() {
    let doc = json!({
        "duration": 600, "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    let i = i.unwrap();
    let arw = 1e-4;
    let noisy = |seed: u64, gyro: bool, vrw: f64| {
        let mut sim = common::settings(10.0, Scheme::Fixed);
        sim.seed = seed;
        sim.noise.vrw = [vrw; 3];
        if gyro {
            sim.noise.gyro.arw = [arw; 3];
        }
        let plan = sim.plan(&s).unwrap();
        inertial::run(&s, &i, &sim, &plan, &mut |_| false)
            .unwrap()
            .r#final
    };
    let runs = 400;
    let heading: Vec<f64> = (0..runs).map(|r| noisy(r, true, 0.0).attitude[2]).collect();
    let mean = heading.iter().sum::<f64>() / runs as f64;
    let var = heading.iter().map(|h| (h - mean).powi(2)).sum::<f64>() / (runs - 1) as f64;
    let want = arw * arw * s.duration;
    assert!(
        (var / want - 1.0).abs() < 0.2,
        "var φ_D {var} vs arw²·T {want}"
    );
    assert_eq!(
        noisy(7, true, 1e-3),
        noisy(7, true, 1e-3),
        "a seed, one run"
    );
    let (a, b) = (noisy(7, false, 1e-3), noisy(7, true, 1e-3));
    assert_ne!(a, b, "the gyros' noise moves the errors");
    // Without gyro noise the heading moves only through the couplings.
    assert!(a.attitude[2].abs() < 0.1 * (arw * arw * s.duration).sqrt());
}

/// The scheme comparison on the INS model: per scheme the horizontal
/// norms and the heading at T, each scheme's own sampled run's (to the
/// bit); with a rotation-axis scale factor continuous rotation's heading
/// is s·ω·T and reversing and four-position indexing stay below 1 % of it;
/// with noise and runs each row carries its runs' spread.
#[test]
fn the_comparison_reports_position_and_heading_per_scheme() {
    use rotmod::models::ins::sim::report::compare;
    use rotmod::sim::Control;
    let doc = json!({
        "bias": [1e-3, 0, 1e-3], "omega": 0.63, "duration": 3600,
        "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "gyro": {"scale_factor": [0, 1e-3, 0]}}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    let i = i.unwrap();
    let pi = std::f64::consts::PI;
    let [one_way, back] = one_way_and_back();
    let schemes = [
        one_way,
        back,
        Scheme::Indexed {
            angles: vec![0.0, pi, 2.0 * pi, pi],
            dwell: 30.0,
            transition: Some(4.0),
            acceleration: None,
        },
        Scheme::Fixed,
    ];
    let mut sim = common::settings(20.0, schemes[0].clone());
    sim.compare = schemes[1..].to_vec();
    let rows = compare(&s, &i, &sim, 1, &mut |_, _| Control::Continue).unwrap();
    assert_eq!(rows.len(), 4);
    for (row, scheme) in rows.iter().zip(&schemes) {
        let one = sampled(&s, &i, scheme.clone(), 20.0).r#final;
        assert_eq!(row.r#final, one, "{scheme:?}");
        assert_eq!(row.heading, one.attitude[2]);
        // std's hypot beside the library's libm one: the same to an ulp.
        let norm = one.position[0].hypot(one.position[1]);
        assert!((row.horizontal.position - norm).abs() <= 2.0 * f64::EPSILON * norm);
        assert!(row.spread.is_none());
    }
    let drift = 1e-3 * 0.63 * 3600.0;
    assert!(
        (rows[0].heading.abs() / drift - 1.0).abs() < 0.1,
        "{}",
        rows[0].heading
    );
    for r in &rows[1..3] {
        assert!(
            r.heading.abs() < 0.01 * drift,
            "{:?}: {}",
            r.rotation,
            r.heading
        );
    }
    // Runs with noise: the runs' mean and spread per scheme.
    sim.runs = 40;
    sim.sample_rate = 5.0;
    sim.noise.gyro.arw = [1e-5; 3];
    let rows = compare(&s, &i, &sim, 1, &mut |_, _| Control::Continue).unwrap();
    for r in &rows {
        let (sp, h) = (r.spread.as_ref().unwrap(), r.heading_spread.unwrap());
        assert_eq!(sp.runs, 40);
        assert_eq!(r.horizontal, sp.mean);
        assert_eq!(r.heading, h.mean);
        assert!(h.std > 0.0 && h.p05 < h.mean && h.mean < h.p95);
    }
    assert!((rows[0].heading.abs() / drift - 1.0).abs() < 0.1);
}

/// Each comparison row's breakdown by source at T adds up to its own
/// noiseless sampled run (the sampled integrator converges to the exact
/// response), and splits as the physics says: continuous rotation's
/// heading is its rotation-axis scale factor's s·ω·T, reversing leaves
/// that part under 1 % of it, and the fixed platform's parts are the
/// same in every row and the fixed scheme's own; the prediction's preset
/// schemes at T are the same runs' errors.
#[test]
fn each_rows_sources_add_up_to_its_run() {
    use rotmod::models::ins::sim::report::compare;
    use rotmod::models::ins::{InsBySource, InsNav};
    use rotmod::sim::Control;
    let (s, i) = case("static");
    let [one_way, back] = one_way_and_back();
    let schemes = [one_way, back, Scheme::Fixed];
    let mut sim = common::settings(50.0, schemes[0].clone());
    sim.compare = schemes[1..].to_vec();
    let rows = compare(&s, &i, &sim, 1, &mut |_, _| Control::Continue).unwrap();
    let parts = |b: &InsBySource| -> [InsNav; 8] {
        [
            b.accelerometer_bias,
            b.accelerometer_scale_factor,
            b.accelerometer_misalignment,
            b.angle_error,
            b.gyro_bias,
            b.gyro_scale_factor,
            b.gyro_misalignment,
            b.initial,
        ]
    };
    for r in &rows {
        let p = parts(&r.by_source.rotating);
        let sum = |f: &dyn Fn(&InsNav) -> f64| p.iter().map(f).sum::<f64>();
        let f = &r.r#final;
        let groups: [(Vec<f64>, Vec<f64>); 3] = [
            (
                (0..3).map(|k| sum(&|n| n.attitude[k])).collect(),
                f.attitude.to_vec(),
            ),
            (
                (0..2).map(|k| sum(&|n| n.velocity[k])).collect(),
                f.velocity.to_vec(),
            ),
            (
                (0..2).map(|k| sum(&|n| n.position[k])).collect(),
                f.position.to_vec(),
            ),
        ];
        for (got, want) in groups {
            let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for (g, w) in got.iter().zip(&want) {
                assert!(
                    (g - w).abs() <= 1e-3 * scale,
                    "{:?}: {got:?} vs {want:?}",
                    r.rotation
                );
            }
        }
        assert_eq!(r.by_source.fixed, rows[2].by_source.fixed);
    }
    let drift = 5e-4 * 0.63 * s.duration;
    let sf = |r: usize| rows[r].by_source.rotating.gyro_scale_factor.attitude[2];
    assert!((sf(0).abs() / drift - 1.0).abs() < 0.1, "{}", sf(0));
    assert!(sf(1).abs() < 0.01 * drift, "{}", sf(1));
    assert_eq!(rows[2].by_source.rotating, rows[2].by_source.fixed);
    // The prediction's preset schemes at T are these runs' errors there.
    let predicted = ins::predict(&s, &i);
    for (id, r) in [("continuous", 0), ("reversing", 1), ("fixed", 2)] {
        let at = predicted.schemes.iter().find(|x| x.id == id).unwrap();
        let run = rows[r].horizontal.position;
        assert!(
            (at.horizontal / run - 1.0).abs() < 1e-3,
            "{id}: {} vs {run}",
            at.horizontal
        );
    }
}

/// A run whose attitude error leaves the small-angle model says so: the
/// STIM300's 500 ppm rotation-axis scale factor turning continuously for
/// 90 min drifts the heading by over a radian; the same gyro reversing
/// stays inside it and says nothing.
#[test]
fn a_run_past_the_small_angle_model_says_so() {
    use rotmod::models::ins::sim::report::{compare, simulate, InsOutput};
    use rotmod::sim::Control;
    let doc = json!({
        "omega": 0.63, "duration": 5400, "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "gyro": {"scale_factor": [0, 5e-4, 0]}}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    let i = i.unwrap();
    let mut sim = common::settings(
        5.0,
        Scheme::Continuous {
            rate: 0.63,
            acceleration: None,
        },
    );
    sim.compare = vec![Scheme::Reversing {
        rate: 0.63,
        turns: 1.0,
        acceleration: None,
    }];
    let out = simulate(&s, &i, &sim, 1, &mut |_, _| Control::Continue).unwrap();
    let InsOutput::Single(one) = &out.result else {
        panic!("one run")
    };
    assert_eq!(one.warnings.len(), 1, "{:?}", one.warnings);
    assert!(one.warnings[0].starts_with("the run: the attitude error reaches 1."));
    assert!(one.warnings[0].ends_with("the small-angle model no longer holds"));
    let rows = compare(&s, &i, &sim, 1, &mut |_, _| Control::Continue).unwrap();
    assert!(rows[0].warnings[0].starts_with("at T: the attitude error reaches 1."));
    assert!(rows[1].warnings.is_empty(), "{:?}", rows[1].warnings);
}
