//! The INS error model (docs/ins.md) against what pins it: the Schuler
//! responses in closed form, the open-loop limit, direct numerical
//! integration of its equations with the forcing built from the matrices,
//! superposition, heading, alignment and the input's checks.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's
mod common;

use common::rng;
use nalgebra::Vector3;
use rand::Rng;
use rotmod::models::ins::{self, Dynamics, Ins, InsPrediction, InsSource, State};
use rotmod::rotation::c;
use rotmod::scenario::Misalignment;
use rotmod::{Model, Scenario};
use serde_json::{json, Value};

const G: f64 = 9.80665;

fn level(bias: [f64; 3], omega: f64, duration: f64) -> Scenario {
    Scenario {
        bias: Vector3::from(bias),
        scale_factor: Vector3::zeros(),
        misalignment: Misalignment::default(),
        angle_error: 0.0,
        omega,
        duration,
        specific_force: Vector3::new(0.0, G, 0.0),
        model: Model::Complete,
    }
}

/// A scenario document with `ins`, parsed as `rotmod predict` parses it.
fn parse(doc: Value) -> (Scenario, Ins) {
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    (s, i.expect("the document has ins"))
}

fn doc(s: &Scenario, ins: Value) -> Value {
    let mut v = serde_json::to_value(s).unwrap();
    v["ins"] = ins;
    v
}

fn predict(s: &Scenario, ins: Value) -> InsPrediction {
    let (s, i) = parse(doc(s, ins));
    ins::predict(&s, &i)
}

/// docs/ins.md §5: a north accelerometer bias on a fixed platform with no
/// Earth rate is the Schuler pendulum, δr_N = b/ω_s²·(1 − cos ω_s t).
#[test]
fn accelerometer_bias_rings_at_the_schuler_frequency() {
    let b = 1e-3;
    for t in [600.0, 2532.0, 5400.0, 86400.0] {
        let p = predict(
            &level([b, 0.0, 0.0], 0.0, t),
            json!({"latitude": 0.7, "earth_rate": 0}),
        );
        let ws = (G / ins::EARTH_RADIUS).sqrt();
        let (rn, vn) = (
            b / (ws * ws) * (1.0 - (ws * t).cos()),
            b / ws * (ws * t).sin(),
        );
        let scale = b / (ws * ws);
        assert!(
            (p.fixed.position[0] - rn).abs() <= 1e-10 * scale,
            "{t}: {} vs {rn}",
            p.fixed.position[0]
        );
        assert!(
            (p.fixed.velocity[0] - vn).abs() <= 1e-10 * b / ws,
            "{t}: {} vs {vn}",
            p.fixed.velocity[0]
        );
        assert!(p.fixed.position[1].abs() <= 1e-12 * scale);
        assert!((p.schuler_period - 5064.345577352393).abs() < 1e-6);
    }
}

/// A north gyro bias tilts the frame steadily: δr_E = R·ε·(t − sin(ω_s t)/ω_s).
#[test]
fn gyro_bias_grows_as_the_schuler_integral() {
    let eps = 4.8481368e-6; // 1 °/h
    for t in [600.0, 5400.0, 86400.0] {
        let p = predict(
            &level([0.0; 3], 0.0, t),
            json!({"latitude": -0.4, "earth_rate": 0, "gyro": {"bias": [eps, 0, 0]}}),
        );
        let ws = (G / ins::EARTH_RADIUS).sqrt();
        let want = ins::EARTH_RADIUS * eps * (t - (ws * t).sin() / ws);
        assert!(
            (p.fixed.position[1] - want).abs() <= 1e-10 * want.abs(),
            "{t}: {} vs {want}",
            p.fixed.position[1]
        );
    }
}

/// With no Earth rate and the Schuler loop switched off (R = 1e24), the INS
/// position and velocity are the open-loop model's, x → north, z → east.
#[test]
fn open_loop_limit_is_the_papers_complete_model() {
    let mut r = rng(41);
    for _ in 0..50 {
        let mut s = common::random_scenario(&mut r);
        s.specific_force = Vector3::new(0.0, s.specific_force.y, 0.0);
        s.model = Model::Complete;
        s.duration = s.duration.min(1e5);
        let p = predict(
            &s,
            json!({"latitude": 0.3, "earth_rate": 0, "radius": 1e24}),
        );
        let open = rotmod::predict(&s);
        for (got, want) in [
            (p.rotating.position, open.rotating.position),
            (p.rotating.velocity, open.rotating.velocity),
            (p.fixed.position, open.fixed.position),
        ] {
            let scale = want.x.abs().max(want.z.abs()).max(1e-300);
            assert!(
                (got[0] - want.x).abs() <= 1e-9 * scale,
                "north {} vs {}",
                got[0],
                want.x
            );
            assert!(
                (got[1] - want.z).abs() <= 1e-9 * scale,
                "east {} vs {}",
                got[1],
                want.z
            );
        }
    }
}

/// The forcing built from the matrices, term by term, as docs/ins.md §2
/// defines it (not from the harmonic coefficients the exact solution uses).
struct Reference {
    s: Scenario,
    ins: Ins,
}

impl Reference {
    fn forcing(&self, theta: f64, rate: f64) -> [f64; 5] {
        let (s, i) = (&self.s, &self.ins);
        let k = s.error_matrix();
        let gy = &i.gyro;
        let g_mat = common::gyro_matrix(gy);
        let ct = c(theta);
        let chat_t = ct.transpose() * c(s.angle_error).transpose();
        let a = s.specific_force;
        let da = chat_t * (ct * a + k * ct * a + s.bias) - a;
        let (sl, cl) = i.latitude.sin_cos();
        let (sp, cp) = i.heading.sin_cos();
        let w = i.earth_rate * Vector3::new(cl * cp, sl, -cl * sp);
        let omega_b = ct * w - Vector3::new(0.0, rate, 0.0);
        let dw = chat_t * (ct * w + g_mat * omega_b + gy.bias) - w;
        [
            cp * da.x - sp * da.z,
            sp * da.x + cp * da.z,
            cp * dw.x - sp * dw.z,
            sp * dw.x + cp * dw.z,
            -dw.y,
        ]
    }

    /// The equations of docs/ins.md §3, in SI.
    fn derivative(&self, x: &State, theta: f64, rate: f64) -> State {
        let i = &self.ins;
        let (r, w, g) = (i.radius, i.earth_rate, self.s.specific_force.y);
        let (sl, cl) = i.latitude.sin_cos();
        let u = self.forcing(theta, rate);
        let [pn, pe, pd, vn, ve, rn, _] = [x[0], x[1], x[2], x[3], x[4], x[5], x[6]];
        State::from([
            -w * sl * pe + ve / r - w * sl * rn / r - u[2],
            w * sl * pn + w * cl * pd - vn / r - u[3],
            -w * cl * pe - i.latitude.tan() * ve / r - w * cl * rn / r - u[4],
            g * pe - 2.0 * w * sl * ve + u[0],
            -g * pn + 2.0 * w * sl * vn + u[1],
            vn,
            ve,
        ])
    }

    /// Classical Runge–Kutta at `steps` steps over [0, T], θ = rate·t.
    fn integrate(&self, x0: State, rate: f64, steps: usize) -> State {
        let h = self.s.duration / steps as f64;
        let mut x = x0;
        for k in 0..steps {
            let t = k as f64 * h;
            let f = |x: &State, t: f64| self.derivative(x, rate * t, rate);
            let k1 = f(&x, t);
            let k2 = f(&(x + k1 * (0.5 * h)), t + 0.5 * h);
            let k3 = f(&(x + k2 * (0.5 * h)), t + 0.5 * h);
            let k4 = f(&(x + k3 * h), t + h);
            x += (k1 + 2.0 * k2 + 2.0 * k3 + k4) * (h / 6.0);
        }
        x
    }
}

fn signed(r: &mut impl Rng, lo: f64, hi: f64) -> f64 {
    let m = (lo.ln() + r.random::<f64>() * (hi / lo).ln()).exp();
    if r.random_bool(0.5) {
        m
    } else {
        -m
    }
}

fn v3(r: &mut impl Rng, lo: f64, hi: f64) -> [f64; 3] {
    [signed(r, lo, hi), signed(r, lo, hi), signed(r, lo, hi)]
}

/// A level scenario with every accelerometer error source, at `rate` for `duration`.
fn random_level(r: &mut impl Rng, rate: f64, duration: f64) -> Scenario {
    let mut m = || signed(r, 1e-6, 1e-3);
    let misalignment = Misalignment {
        xy: m(),
        xz: m(),
        yx: m(),
        yz: m(),
        zx: m(),
        zy: m(),
    };
    Scenario {
        bias: Vector3::from(v3(r, 1e-5, 1e-2)),
        scale_factor: Vector3::from(v3(r, 1e-6, 1e-3)),
        misalignment,
        angle_error: signed(r, 1e-6, 1e-2),
        omega: rate,
        duration,
        specific_force: Vector3::new(0.0, G + r.random_range(-0.05..0.05), 0.0),
        model: Model::Complete,
    }
}

/// Each vector (attitude, velocity, position) within `tol` of the
/// reference's largest component.
fn close(got: &State, want: &State, tol: f64, what: &str) {
    for (lo, n) in [(0, 3), (3, 2), (5, 2)] {
        let scale = (lo..lo + n).map(|i| want[i].abs()).fold(0.0, f64::max);
        for i in lo..lo + n {
            assert!(
                (got[i] - want[i]).abs() <= tol * scale + 1e-300,
                "{what}: state[{i}] {} vs {} (scale {scale})",
                got[i],
                want[i]
            );
        }
    }
}

/// docs/ins.md §5: the exact solution against RK4 of the equations with the
/// forcing from the matrices, on seeded scenarios with the Earth rate,
/// every error source, latitudes to ±1.3 rad, headings, initial errors and
/// alignments, fixed and turning (ωT to 300 rad here: the reference's steps
/// keep ω·h ≤ 0.004 for 1e-9).
#[test]
fn exact_solution_matches_direct_integration() {
    let mut r = rng(42);
    for n in 0..100 {
        let duration = 600.0 + r.random::<f64>() * 9400.0;
        let rate = match n % 4 {
            0 => 0.0,
            _ => signed(&mut r, 1e-3, 300.0 / duration),
        };
        let s = random_level(&mut r, rate, duration);
        let initial = match n % 3 {
            0 => {
                json!({"attitude": v3(&mut r, 1e-6, 1e-3), "velocity": [signed(&mut r, 1e-3, 1.0), signed(&mut r, 1e-3, 1.0)], "position": [signed(&mut r, 1.0, 100.0), signed(&mut r, 1.0, 100.0)]})
            }
            1 => json!({"alignment": "static"}),
            _ => json!({"alignment": "rotating"}),
        };
        let gm: Vec<f64> = (0..6).map(|_| signed(&mut r, 1e-6, 1e-3)).collect();
        let m =
            json!({"xy": gm[0], "xz": gm[1], "yx": gm[2], "yz": gm[3], "zx": gm[4], "zy": gm[5]});
        let ins_doc = json!({
            "latitude": r.random_range(-1.3..1.3),
            "heading": r.random_range(-3.0..3.0),
            "gyro": {"bias": v3(&mut r, 1e-8, 1e-5), "scale_factor": v3(&mut r, 1e-6, 1e-3), "misalignment": m},
            "initial": initial,
        });
        let (s, i) = parse(doc(&s, ins_doc));
        let d = Dynamics::new(&s, &i);
        let x0 = d.initial(&s, rate);
        let exact = d.propagate(&s, rate, 0.0, &x0, s.duration);
        let reference = Reference {
            s: s.clone(),
            ins: i,
        };
        let steps =
            ((rate.abs() * s.duration / 0.004).ceil() as usize).max((s.duration / 2.0) as usize);
        let direct = reference.integrate(x0, rate, steps);
        close(
            &exact,
            &direct,
            1e-9,
            &format!("scenario {n}, ω = {rate}, T = {}", s.duration),
        );
    }
}

/// The breakdown by source adds up to the total, and a source's share is
/// what a scenario with that source alone gives.
#[test]
fn breakdown_adds_up_and_each_share_is_its_source_alone() {
    let s = Scenario {
        scale_factor: Vector3::new(1e-4, 2e-4, -3e-4),
        misalignment: Misalignment {
            xz: 1e-4,
            zy: -2e-4,
            ..Default::default()
        },
        angle_error: 1e-3,
        ..level([1e-3, 2e-4, -5e-4], 0.63, 5400.0)
    };
    let gyro = json!({"bias": [1e-6, -2e-6, 3e-7], "scale_factor": [1e-4, 5e-4, -2e-4], "misalignment": {"xy": 1e-4, "zy": -1e-4}});
    let full =
        json!({"latitude": 0.88, "gyro": gyro, "initial": {"attitude": [1e-5, -2e-5, 3e-4]}});
    let p = predict(&s, full);
    for (total, by) in [
        (p.rotating, p.by_source.rotating),
        (p.fixed, p.by_source.fixed),
    ] {
        let parts = [
            by.accelerometer_bias,
            by.accelerometer_scale_factor,
            by.accelerometer_misalignment,
            by.angle_error,
            by.gyro_bias,
            by.gyro_scale_factor,
            by.gyro_misalignment,
            by.initial,
        ];
        for k in 0..2 {
            let sum: f64 = parts.iter().map(|n| n.position[k]).sum();
            assert!(
                (sum - total.position[k]).abs() <= 1e-12 * total.horizontal,
                "position[{k}]"
            );
        }
        let sum: Vector3<f64> = parts.iter().map(|n| n.attitude).sum();
        assert!((sum - total.attitude).amax() <= 1e-12 * total.attitude.amax());
    }
    // Alone: the gyro bias with nothing else but Δφ (which rotates it, as it
    // rotates every source; with no Earth rate Δφ adds nothing of its own on
    // a level platform), and the angle error alone (it misrotates both the
    // specific force and the Earth rate).
    let still = json!({"latitude": 0.88, "earth_rate": 0, "gyro": gyro, "initial": {"attitude": [1e-5, -2e-5, 3e-4]}});
    let q = predict(&s, still);
    let only_gyro = Scenario {
        angle_error: 1e-3,
        ..level([0.0; 3], 0.63, 5400.0)
    };
    let alone = predict(
        &only_gyro,
        json!({"latitude": 0.88, "earth_rate": 0, "gyro": {"bias": [1e-6, -2e-6, 3e-7]}}),
    );
    for k in 0..2 {
        let share = q.by_source.rotating.gyro_bias.position[k];
        assert!(
            (alone.rotating.position[k] - share).abs() <= 1e-12 * share.abs(),
            "{k}"
        );
    }
    let angle = predict(
        &Scenario {
            angle_error: 1e-3,
            ..level([0.0; 3], 0.63, 5400.0)
        },
        json!({"latitude": 0.88}),
    );
    let share = p.by_source.rotating.angle_error.position;
    for (got, want) in angle.rotating.position.iter().zip(share) {
        assert!(
            (got - want).abs() <= 1e-12 * want.abs().max(1e-300),
            "{got} vs {want}"
        );
    }
    // The rotation-axis gyro scale factor times the platform's rate: continuous
    // rotation's heading error is −s_y·ω·T (δω_D = s_y·θ̇, φ̇_D = −δω_D), and
    // it dominates the rotating platform.
    let sy = predict(
        &level([0.0; 3], 0.63, 600.0),
        json!({"latitude": 0.88, "gyro": {"scale_factor": [0, 5e-4, 0]}}),
    );
    let drift = -5e-4 * 0.63 * 600.0;
    assert!(
        (sy.rotating.attitude.z - drift).abs() <= 0.01 * drift.abs(),
        "{} vs {drift}",
        sy.rotating.attitude.z
    );
    assert_eq!(
        sy.by_source.rotating.dominant,
        Some(ins::InsSource::GyroScaleFactor)
    );
}

/// Turning the heading rotates the horizontal forcing of an accelerometer
/// bias, and nothing else.
#[test]
fn heading_rotates_the_horizontal_forcing() {
    let (b, psi) = ([1e-3, 0.0, -4e-4], 0.7f64);
    let (sp, cp) = psi.sin_cos();
    let turned = predict(
        &level(b, 0.0, 3600.0),
        json!({"latitude": 0.5, "heading": psi}),
    );
    let rotated = [cp * b[0] - sp * b[2], 0.0, sp * b[0] + cp * b[2]];
    let plain = predict(&level(rotated, 0.0, 3600.0), json!({"latitude": 0.5}));
    for k in 0..2 {
        assert!(
            (turned.fixed.position[k] - plain.fixed.position[k]).abs()
                <= 1e-10 * plain.fixed.horizontal
        );
    }
}

/// A fixed platform aligned at rest with an accelerometer bias alone starts
/// at rest (levelling cancels the bias), and its error then grows only
/// through the Earth rate: a hundred times less Earth rate, a hundred times
/// less error.
#[test]
fn a_static_alignment_cancels_the_accelerometer_bias_at_first() {
    let s = level([1e-3, 0.0, 5e-4], 0.0, 3600.0);
    let (s, i) = parse(doc(
        &s,
        json!({"latitude": 0.8, "initial": {"alignment": "static"}}),
    ));
    let d = Dynamics::new(&s, &i);
    let x0 = d.initial(&s, 0.0);
    let path = d.grid(&s, 0.0, &x0, 3600.0, 3600);
    let after = path[1];
    // Unaligned, the bias alone would give 1e-3 m/s after 1 s.
    assert!(
        after[3].abs().max(after[4].abs()) < 1e-7,
        "velocity after 1 s: {after:?}"
    );
    let aligned = path[3600].fixed_rows::<2>(5).amax();
    let slow = predict(
        &level([1e-3, 0.0, 5e-4], 0.0, 3600.0),
        json!({"latitude": 0.8, "earth_rate": ins::EARTH_RATE / 100.0, "initial": {"alignment": "static"}}),
    );
    let ratio = slow.fixed.horizontal / aligned;
    assert!(
        (ratio - 0.01).abs() < 0.001,
        "{} m at Ω/100 against {aligned} m",
        slow.fixed.horizontal
    );
}

/// The paper's Table 2 case at 50° N (docs/ins.md): a few km fixed, tens
/// of metres rotating, against 335 km open loop.
#[test]
fn table2_case_in_a_schuler_tuned_ins() {
    let p = predict(&Scenario::table2(), json!({"latitude": 0.88}));
    assert!(
        (p.fixed.horizontal - 4.87e3).abs() < 0.01e3,
        "{}",
        p.fixed.horizontal
    );
    assert!(
        (p.rotating.horizontal - 13.8).abs() < 0.05,
        "{}",
        p.rotating.horizontal
    );
    assert_eq!(
        p.by_source.fixed.dominant,
        Some(ins::InsSource::AccelerometerBias)
    );
    assert!(p.warnings.is_empty());
    let big = predict(
        &Scenario::table2(),
        json!({"latitude": 0.88, "gyro": {"bias": [1e-3, 0, 0]}}),
    );
    assert!(
        big.warnings.iter().any(|w| w.contains("small-angle")),
        "{:?}",
        big.warnings
    );
}

#[test]
fn bad_ins_input_names_the_field() {
    let s = Scenario::table2();
    for (ins_doc, want) in [
        (
            json!({}),
            "ins.latitude: is required; allowed: |value| ≤ 1.5 rad",
        ),
        (
            json!({"latitude": 2}),
            "ins.latitude: 2 is out of range; allowed: |value| ≤ 1.5 rad",
        ),
        (
            json!({"latitude": 0.5, "radius": 10}),
            "ins.radius: 10 is out of range; allowed: 1e3 ≤ value ≤ 1e30 m",
        ),
        (
            json!({"latitude": 0.5, "gyro": {"bias": [0, 1, 0]}}),
            "ins.gyro.bias[1]: 1 is out of range; allowed: |value| ≤ 0.1 rad/s",
        ),
        (
            json!({"latitude": 0.5, "initial": {"alignment": "static", "velocity": [1, 0]}}),
            "ins.initial: either attitude, velocity and position, or an alignment; not both",
        ),
        (
            json!({"latitude": 0.5, "earth_rate": 0, "initial": {"alignment": "rotating"}}),
            "ins.earth_rate: 0 is out of range for an alignment",
        ),
        (
            json!({"latitude": 0.5, "typo": 1}),
            "ins.typo: not a known field here",
        ),
    ] {
        let err = rotmod::input::split_ins(doc(&s, ins_doc))
            .unwrap_err()
            .to_string();
        assert!(err.starts_with(want), "{err}\nwanted {want}");
    }
    let tilted = Scenario {
        specific_force: Vector3::new(0.1, G, 0.0),
        ..Scenario::table2()
    };
    let err = rotmod::input::split_ins(doc(&tilted, json!({"latitude": 0.5})))
        .unwrap_err()
        .to_string();
    assert!(
        err.starts_with("specific_force[0]: 0.1 is out of range with `ins`"),
        "{err}"
    );
    // Without `ins` nothing changes: the same prediction as ever.
    let (plain, none) = rotmod::input::split_ins(serde_json::to_value(&s).unwrap()).unwrap();
    assert!(none.is_none());
    assert_eq!(rotmod::predict(&plain), rotmod::predict(&s));
}

/// The curves are the exact solution at every time: they start at the
/// initial errors and end at the prediction's values at T.
#[test]
fn curves_run_from_the_initial_errors_to_the_values_at_t() {
    let s = Scenario::table2();
    let (s, i) = parse(doc(
        &s,
        json!({"latitude": 0.88, "gyro": {"bias": [1e-6, 0, 0]}, "initial": {"alignment": "static"}}),
    ));
    let p = ins::predict(&s, &i);
    let c = ins::curves(&s, &i, 301);
    assert_eq!((c.t.len(), c.t[300]), (301, 5400.0));
    let x0 = Dynamics::new(&s, &i).initial(&s, 0.0);
    assert_eq!(c.fixed.attitude[1][0], x0[1]);
    for (series, end) in [(&c.rotating, &p.rotating), (&c.fixed, &p.fixed)] {
        for k in 0..2 {
            let got = series.position[k][300];
            assert!(
                (got - end.position[k]).abs() <= 1e-9 * end.horizontal,
                "{got} vs {}",
                end.position[k]
            );
        }
    }
    // The fixed platform's north error swings with the Schuler period.
    let north = &c.fixed.position[0];
    let turns = north
        .windows(3)
        .filter(|w| (w[1] - w[0]) * (w[2] - w[1]) < 0.0)
        .count();
    assert!((1..=3).contains(&turns), "{turns} turning points in 90 min");
}

/// The peaks over [0, T] (docs/ins.md): for the Table 2 case, 34.2 km fixed
/// and 33.8 m rotating; and never below any point of a grid six times
/// finer than the search's, nor above its highest by more than that grid's
/// sampling error.
#[test]
fn peaks_are_the_largest_errors_over_the_mission() {
    let (s, i) = parse(doc(&Scenario::table2(), json!({"latitude": 0.88})));
    let p = ins::predict(&s, &i);
    assert!(
        (p.max_abs.fixed.horizontal - 34.2e3).abs() < 0.05e3,
        "{}",
        p.max_abs.fixed.horizontal
    );
    assert!(
        (p.max_abs.rotating.horizontal - 33.8).abs() < 0.05,
        "{}",
        p.max_abs.rotating.horizontal
    );
    assert!(p.max_abs.rotating.horizontal >= p.rotating.horizontal);
    let d = Dynamics::new(&s, &i);
    for (rate, peaks) in [(0.63, &p.max_abs.rotating), (0.0, &p.max_abs.fixed)] {
        // 200 samples a 10 s turn: a sampled peak within 1.3e-4 of the true one.
        let path = d.grid(&s, rate, &State::zeros(), s.duration, 108_000);
        let finest = |f: &dyn Fn(&State) -> f64| path.iter().map(f).fold(0.0, f64::max);
        for (got, want, what) in [
            (
                peaks.horizontal,
                finest(&|x: &State| x[5].hypot(x[6])),
                "horizontal",
            ),
            (
                peaks.velocity[0],
                finest(&|x: &State| x[3].abs()),
                "velocity north",
            ),
            (peaks.attitude.z, finest(&|x: &State| x[2].abs()), "heading"),
        ] {
            assert!(
                got >= want * (1.0 - 1e-12),
                "{rate} {what}: {got} below the grid's {want}"
            );
            assert!(
                got <= want * (1.0 + 1.3e-4),
                "{rate} {what}: {got} above the grid's {want}"
            );
        }
    }
    assert!(p.improvement.peak.unwrap() > 1000.0);
}

/// docs/ins.md §5 at large ωT (1e4 to 1e6 rad), by a second method: each
/// harmonic's particular solution Re(P·e^{iνt}) from the complex solve
/// (iν − F)·P = B·(h_c − i·h_s), and the slow rest — the constant forcing
/// and the homogeneous correction — by Runge–Kutta of the §3 equations in SI
/// (steps of 2 s: nothing fast is left in them). The exact solution is one
/// matrix exponential of the whole; the two agree to 1e-9.
#[test]
fn exact_solution_matches_harmonic_balance_at_large_rotation_angles() {
    let mut r = rng(43);
    for n in 0..20 {
        let duration = 1e3 + r.random::<f64>() * 2e4;
        let omega_t = 10f64.powf(4.0 + 2.0 * n as f64 / 19.0);
        let rate = if n % 2 == 0 { 1.0 } else { -1.0 } * omega_t / duration;
        let s = random_level(&mut r, rate, duration);
        let ins_doc = json!({
            "latitude": r.random_range(-1.3..1.3),
            "heading": r.random_range(-3.0..3.0),
            "gyro": {"bias": v3(&mut r, 1e-8, 1e-5), "scale_factor": v3(&mut r, 1e-7, 1e-5),
                     "misalignment": {"xy": signed(&mut r, 1e-6, 1e-4), "zy": signed(&mut r, 1e-6, 1e-4), "xz": 1e-5}},
            "initial": {"attitude": v3(&mut r, 1e-6, 1e-4), "velocity": [0.1, -0.2], "position": [10, -5]},
        });
        harmonic_balance(&s, ins_doc, &format!("scenario {n}, ωT = {omega_t:e}"));
        // Modulated sources alone (level biases of both triads): all of the
        // forcing is at ω, so the particular solutions carry the answer.
        let level_only = Scenario {
            bias: Vector3::new(s.bias.x, 0.0, s.bias.z),
            scale_factor: Vector3::zeros(),
            misalignment: Misalignment::default(),
            angle_error: 0.0,
            ..s.clone()
        };
        let gyro = json!({"latitude": 0.6, "gyro": {"bias": [3e-6, 0, -2e-6]}});
        harmonic_balance(
            &level_only,
            gyro,
            &format!("scenario {n}, level biases, ωT = {omega_t:e}"),
        );
    }
}

/// The exact solution of `s` with `ins_doc` against the harmonic balance
/// (see the test above), to 1e-9 of each vector's largest component.
fn harmonic_balance(s: &Scenario, ins_doc: Value, what: &str) {
    use nalgebra::{Complex, SMatrix};
    type C = Complex<f64>;
    let rate = s.omega;
    let (s, i) = parse(doc(s, ins_doc));
    let d = Dynamics::new(&s, &i);
    let x0 = d.initial(&s, rate);
    let exact = d.propagate(&s, rate, 0.0, &x0, s.duration);
    // F and B of §3 in SI.
    let (w, rr, g) = (i.earth_rate, i.radius, s.specific_force.y);
    let (sl, cl) = i.latitude.sin_cos();
    let mut f = SMatrix::<f64, 7, 7>::zeros();
    f[(0, 1)] = -w * sl;
    f[(0, 4)] = 1.0 / rr;
    f[(0, 5)] = -w * sl / rr;
    f[(1, 0)] = w * sl;
    f[(1, 2)] = w * cl;
    f[(1, 3)] = -1.0 / rr;
    f[(2, 1)] = -w * cl;
    f[(2, 4)] = -i.latitude.tan() / rr;
    f[(2, 5)] = -w * cl / rr;
    f[(3, 1)] = g;
    f[(3, 4)] = -2.0 * w * sl;
    f[(4, 0)] = -g;
    f[(4, 3)] = 2.0 * w * sl;
    f[(5, 3)] = 1.0;
    f[(6, 4)] = 1.0;
    let b = |u: &[f64; 5]| State::from([-u[2], -u[3], -u[4], u[0], u[1], 0.0, 0.0]);
    let h = d.forcing_harmonics(&s, rate);
    let col = |k: usize| [h[(0, k)], h[(1, k)], h[(2, k)], h[(3, k)], h[(4, k)]];
    let c0 = b(&col(0));
    // Particular solutions at ν = ω (columns 1, 2) and 2ω (3, 4).
    let mut parts = Vec::new();
    for (nu, kc, ks) in [(rate, 1, 2), (2.0 * rate, 3, 4)] {
        let (bc, bs) = (b(&col(kc)), b(&col(ks)));
        let rhs = SVector7C::from_fn(|j, _| C::new(bc[j], -bs[j]));
        let a =
            SMatrix::<C, 7, 7>::from_fn(|j, k| C::new(-f[(j, k)], if j == k { nu } else { 0.0 }));
        parts.push((nu, a.lu().solve(&rhs).expect("ν is far from F's spectrum")));
    }
    let particular = |t: f64| {
        let mut x = State::zeros();
        for (nu, p) in &parts {
            let e = C::new((nu * t).cos(), (nu * t).sin());
            for j in 0..7 {
                x[j] += (p[j] * e).re;
            }
        }
        x
    };
    let mut x = x0 - particular(0.0);
    let steps = (s.duration / 2.0).ceil() as usize;
    let dt = s.duration / steps as f64;
    let deriv = |x: &State| f * x + c0;
    for _ in 0..steps {
        let k1 = deriv(&x);
        let k2 = deriv(&(x + k1 * (0.5 * dt)));
        let k3 = deriv(&(x + k2 * (0.5 * dt)));
        let k4 = deriv(&(x + k3 * dt));
        x += (k1 + 2.0 * k2 + 2.0 * k3 + k4) * (dt / 6.0);
    }
    let reference = x + particular(s.duration);
    close(&exact, &reference, 1e-9, what);
}

type SVector7C = nalgebra::SVector<nalgebra::Complex<f64>, 7>;

/// The presets' gyro figures in SI (the datasheet's °/h, °/√h and ppm
/// converted by hand here), one mapping rule for all: an Allan floor is
/// noise, never a constant error; and a preset's gyros drive the INS model.
#[test]
fn presets_carry_their_gyros_in_si_and_drive_the_ins_model() {
    use rotmod::presets;
    let stim = presets::find("stim300").unwrap().fields;
    let g = stim.gyro.as_ref().unwrap();
    // 5 °/h = 5 · π/180 / 3600 rad/s; 0.15 °/√h = 0.15 · π/180 / 60 rad/√s.
    let pi = std::f64::consts::PI;
    for (got, want) in [
        (g.bias[0], 5.0 * pi / 180.0 / 3600.0),
        (g.arw.unwrap(), 0.15 * pi / 180.0 / 60.0),
        (g.bias_instability.unwrap(), 0.5 * pi / 180.0 / 3600.0),
    ] {
        assert!((got - want).abs() <= 1e-15 * want, "{got} vs {want}");
    }
    assert!((g.bias[0] - 2.4240684e-5).abs() < 1e-12, "5 °/h in rad/s");
    assert_eq!(g.scale_factor, [5e-4; 3]);
    // The MTi-300's 15 µg and 10 °/h are floors: simulation noise only.
    let mti = presets::find("mti300").unwrap().fields;
    assert_eq!(mti.bias, [0.0; 3]);
    assert!((mti.bias_instability.unwrap() - 15e-6 * G).abs() < 1e-18);
    assert_eq!(mti.gyro.as_ref().unwrap().bias, [0.0; 3]);
    for p in presets::all() {
        let gyro_note = p.notes.iter().any(|n| n.contains("gyro"));
        assert!(gyro_note, "{}: say what became of the gyros", p.id);
    }
    // The STIM300's gyros on the paper's mission at 50°: on a fixed
    // platform the gyro bias dominates, by name.
    let m = &g.misalignment;
    let doc = json!({
        "bias": stim.bias, "scale_factor": stim.scale_factor, "omega": 0.63, "duration": 5400,
        "specific_force": [0, G, 0],
        "misalignment": {"xy": stim.misalignment.xy, "xz": stim.misalignment.xz, "yx": stim.misalignment.yx,
                         "yz": stim.misalignment.yz, "zx": stim.misalignment.zx, "zy": stim.misalignment.zy},
        "ins": {"latitude": 0.88, "gyro": {"bias": g.bias, "scale_factor": g.scale_factor,
                "misalignment": {"xy": m.xy, "xz": m.xz, "yx": m.yx, "yz": m.yz, "zx": m.zx, "zy": m.zy}}}
    });
    let (s, i) = parse(doc);
    let p = ins::predict(&s, &i);
    assert_eq!(p.by_source.fixed.dominant, Some(InsSource::GyroBias));
}

/// Turning near the Schuler frequency is resonance, not modulation: a
/// north accelerometer bias turning at ω_s = √(g/R) ends a 2-h mission
/// more than twice as far off as on a fixed platform, and `predict` and
/// a simulated run say why; at 0.63 rad/s the same bias is bounded and
/// nothing is said. A rotation repeating near a day warns of the Earth loop.
#[test]
fn turning_near_the_schuler_frequency_resonates_and_says_so() {
    let ws = (9.80665f64 / 6_371_000.0).sqrt();
    let case = |omega: f64| {
        let doc = json!({
            "bias": [1e-3, 0, 0], "omega": omega, "duration": 7200, "specific_force": [0, 9.80665, 0],
            "ins": {"latitude": 0.7}
        });
        let (s, i) = rotmod::input::split_ins(doc).unwrap();
        (s, i.unwrap())
    };
    let (s, i) = case(ws);
    let p = ins::predict(&s, &i);
    assert!(
        p.rotating.horizontal > 2.0 * p.fixed.horizontal,
        "{} vs {}",
        p.rotating.horizontal,
        p.fixed.horizontal
    );
    assert!(
        p.warnings.iter().any(|w| w.contains("Schuler period")),
        "{:?}",
        p.warnings
    );
    let sim = rotmod::sim::Simulation {
        rotation: rotmod::scheme::Scheme::Continuous {
            rate: ws,
            acceleration: None,
        },
        ..common::settings(10.0, rotmod::scheme::Scheme::Fixed)
    };
    let plan = sim.plan(&s).unwrap();
    let run = rotmod::models::ins::sim::run(&s, &i, &sim, &plan, &mut |_| false).unwrap();
    assert!(
        run.warnings.iter().any(|w| w.contains("Schuler period")),
        "{:?}",
        run.warnings
    );
    // A Monte Carlo of the same scheme says it too (noise: its runs differ).
    let mut mc = rotmod::sim::Simulation {
        runs: 4,
        points: 16,
        ..sim.clone()
    };
    mc.noise.gyro.arw = [1e-6; 3];
    let report = rotmod::models::ins::sim::report::simulate(&s, &i, &mc, 1, &mut |_, _| {
        rotmod::sim::Control::Continue
    })
    .unwrap();
    let said = serde_json::to_value(&report).unwrap().to_string();
    assert!(
        said.contains("within a factor of 3 of the Schuler period"),
        "{said:.300}"
    );
    let (s, i) = case(0.63);
    let p = ins::predict(&s, &i);
    assert!(p.rotating.horizontal < 0.1 * p.fixed.horizontal);
    assert!(p.warnings.is_empty(), "{:?}", p.warnings);
    let (s, i) = case(std::f64::consts::TAU / 50_000.0);
    let p = ins::predict(&s, &i);
    assert!(
        p.warnings.iter().any(|w| w.contains("Earth loop")),
        "{:?}",
        p.warnings
    );
}

/// A preset without gyro figures (the automotive ASM330LHH) is compared
/// on what it has: its gyros error-free, not the navigation-grade ones
/// entered for another sensor, and its name says so; a preset with gyro
/// figures brings its own.
#[test]
fn a_preset_without_gyro_figures_is_compared_on_its_accelerometers() {
    use rotmod::presets;
    let (s, i) = parse(json!({
        "bias": [1e-4, 0, 1e-4], "omega": 0.63, "duration": 5400, "specific_force": [0, G, 0],
        "ins": {"latitude": 0.88, "gyro": {"bias": [1e-8, 2e-8, 3e-8], "scale_factor": [1e-6, 1e-6, 1e-6]}}
    }));
    let asm = presets::find("asm330lhh").unwrap();
    let g = asm.gyros_on(&i).gyro;
    assert_eq!(g.bias, Vector3::zeros());
    assert_eq!(g.scale_factor, Vector3::zeros());
    assert_eq!(g.misalignment, Misalignment::default());
    assert_eq!(
        asm.compared_name(true),
        "Automotive MEMS: ST ASM330LHH (accelerometers only)"
    );
    assert_eq!(asm.compared_name(false), "Automotive MEMS: ST ASM330LHH");
    // Its comparison is its accelerometers' error alone.
    let compared = ins::predict(&asm.sensor_on(&s), &asm.gyros_on(&i));
    let alone = ins::predict(&asm.sensor_on(&s), &Ins { gyro: g, ..i });
    assert_eq!(compared.rotating.horizontal, alone.rotating.horizontal);
    let stim = presets::find("stim300").unwrap();
    assert_eq!(stim.compared_name(true), "Safran Sensonor STIM300");
    assert_eq!(
        stim.gyros_on(&i).gyro.bias,
        Vector3::from(stim.fields.gyro.unwrap().bias)
    );
}
