//! The INS model's Monte Carlo against covariance propagation: the runs'
//! σ of every error at T within 5 % of the analytic envelope (1000 runs;
//! the estimate's own relative error is ~2.2 % at 1σ) for the gyros' angle
//! random walk, Gauss–Markov bias and rate random walk and for the
//! accelerometers' noise with them, on a fixed and a turning platform; and
//! the noiseless Monte Carlo is the single run, its mean the path.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's

mod common;

use rotmod::models::ins::sim::report::{simulate, InsOutput};
use rotmod::models::ins::sim::runs::InsStats;
use rotmod::models::ins::Ins;
use rotmod::scheme::Scheme;
use rotmod::sim::noise::Noise;
use rotmod::sim::Control;
use rotmod::Scenario;
use serde_json::json;

fn mission() -> (Scenario, Ins) {
    let doc = json!({
        "bias": [1e-3, 0, 5e-4], "duration": 1200, "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "heading": 0.4, "gyro": {"bias": [1e-7, 2e-7, 1e-7]}}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    (s, i.unwrap())
}

fn monte_carlo(noise: Noise, rotation: Scheme, runs: usize) -> InsStats {
    let (s, i) = mission();
    let mut sim = common::settings(10.0, rotation);
    sim.noise = noise;
    sim.runs = runs;
    sim.points = 20;
    sim.seed = 11;
    match simulate(&s, &i, &sim, 1, &mut |_, _| Control::Continue)
        .unwrap()
        .result
    {
        InsOutput::MonteCarlo(st) => *st,
        InsOutput::Single(_) => panic!("runs > 1 is a Monte Carlo"),
    }
}

const NAMES: [&str; 7] = ["φN", "φE", "φD", "vN", "vE", "rN", "rE"];

#[test]
fn monte_carlo_spread_of_the_ins_errors_matches_covariance_propagation() {
    let gyro = |f: &dyn Fn(&mut Noise)| {
        let mut n = Noise::default();
        f(&mut n);
        n
    };
    let cases = [
        ("angle random walk", gyro(&|n| n.gyro.arw = [3e-5; 3])),
        (
            "Gauss–Markov gyro bias",
            gyro(&|n| {
                n.gyro.bias_instability = [5e-6; 3];
                n.gyro.correlation_time = [200.0; 3];
            }),
        ),
        (
            "rate random walk",
            gyro(&|n| n.gyro.rate_random_walk = [2e-7; 3]),
        ),
        (
            "accelerometers and gyros",
            gyro(&|n| {
                n.vrw = [1e-3; 3];
                n.bias_instability = [2e-4; 3];
                n.correlation_time = [100.0; 3];
                n.bias_random_walk = [1e-6; 3];
                n.gyro.arw = [1e-5; 3];
            }),
        ),
    ];
    let eight = rotmod::scheme::presets(0.63)
        .into_iter()
        .find(|p| p.id == "dual8")
        .unwrap()
        .scheme;
    for (name, noise) in cases {
        let mut schemes = vec![
            Scheme::Fixed,
            Scheme::Continuous {
                rate: 0.63,
                acceleration: None,
            },
        ];
        // And on two axes, every sensor noise at once.
        if name == "accelerometers and gyros" {
            schemes.push(eight.clone());
        }
        for rotation in schemes {
            let st = monte_carlo(noise, rotation.clone(), 1000);
            let last = st.t.len() - 1;
            for (c, name_c) in NAMES.iter().enumerate() {
                let (mc, env) = (st.std.column(c)[last], st.envelope.column(c)[last]);
                assert!(env > 0.0 && env.is_finite(), "{name}: envelope {env}");
                let ratio = mc / env;
                assert!(
                    (ratio - 1.0).abs() <= 0.05,
                    "{name} {rotation:?} {}: MC {mc} vs envelope {env}",
                    name_c
                );
                // The final spread is the grid's last point.
                let f = st.r#final.std.to_array()[c];
                assert!(
                    (f - mc).abs() <= 1e-12 * mc.abs(),
                    "{}: {f} vs {mc}",
                    name_c
                );
            }
            assert_eq!(st.distribution.len(), 1000);
        }
    }
}

/// Without noise every run is the noiseless path: no spread, an envelope
/// of zeros, and the mean is the single run's.
#[test]
fn a_noiseless_monte_carlo_is_the_single_run() {
    let rotation = Scheme::Continuous {
        rate: 0.63,
        acceleration: None,
    };
    let st = monte_carlo(Noise::default(), rotation.clone(), 3);
    let (s, i) = mission();
    let sim = common::settings(10.0, rotation);
    let one = match simulate(&s, &i, &sim, 1, &mut |_, _| Control::Continue)
        .unwrap()
        .result
    {
        InsOutput::Single(one) => *one,
        InsOutput::MonteCarlo(_) => panic!("one run"),
    };
    let (mean, single) = (st.r#final.mean.to_array(), one.r#final.to_array());
    for (c, name_c) in NAMES.iter().enumerate() {
        assert!(
            (mean[c] - single[c]).abs() <= 1e-12 * single[c].abs().max(1e-300),
            "{}: {} vs {}",
            name_c,
            mean[c],
            single[c]
        );
        assert_eq!(st.std.column(c)[st.t.len() - 1], 0.0);
        assert_eq!(st.envelope.column(c)[st.t.len() - 1], 0.0);
    }
    assert!(one.band.is_none() && one.envelope.is_none());
}

/// One noisy run carries its band: the noiseless path ∓ the envelope, and
/// the run's errors at T lie in a few σ of the path.
#[test]
fn a_noisy_single_run_has_its_band() {
    let (s, i) = mission();
    let mut sim = common::settings(10.0, Scheme::Fixed);
    sim.noise.gyro.arw = [3e-5; 3];
    let InsOutput::Single(one) = simulate(&s, &i, &sim, 1, &mut |_, _| Control::Continue)
        .unwrap()
        .result
    else {
        panic!("one run")
    };
    let band = one.band.as_ref().unwrap();
    let env = one.envelope.as_ref().unwrap();
    let last = one.envelope_t.len() - 1;
    for (c, name_c) in NAMES.iter().enumerate() {
        let (lo, hi) = (band.low.component(c), band.high.component(c));
        let n = lo.v.len() - 1;
        let mid = 0.5 * (lo.v[n] + hi.v[n]);
        let half = 0.5 * (hi.v[n] - lo.v[n]);
        assert!(
            (half - env.column(c)[last]).abs() <= 1e-9 * half,
            "{}",
            name_c
        );
        let x = one.r#final.to_array()[c];
        assert!(
            (x - mid).abs() <= 5.0 * half,
            "{}: {x} vs {mid} ± {half}",
            name_c
        );
    }
}

/// The envelope's propagation (instrument frame, whole grid intervals at a
/// time through constant-rate segments when x and z are alike) against
/// the plain dense one: the 19-state system (scaled error, Gauss–Markov and
/// random-walk biases of the six sensors) with the biases in the platform
/// frame, `P ← A·P·Aᵀ + G·Gᵀ` at every sample, A and G built from the
/// sample's turn. Schemes cover each path: fixed, constant rates, ramps,
/// reversals and indexing; noise with x and z alike and unlike.
#[test]
fn ins_envelope_equals_the_dense_covariance_propagation() {
    use nalgebra::{Matrix3, SMatrix, Vector3};
    use rotmod::models::ins::sim::{envelope::envelope, Setup};
    use rotmod::sim::montecarlo::grid_times;
    use std::f64::consts::PI;
    type M19 = SMatrix<f64, 19, 19>;
    let alike = Noise {
        vrw: [1e-3, 2e-3, 1e-3],
        bias_instability: [5e-4, 2e-4, 5e-4],
        correlation_time: [30.0, 300.0, 30.0],
        bias_random_walk: [1e-5, 3e-5, 1e-5],
        gyro: rotmod::sim::noise::GyroNoise {
            arw: [1e-5, 3e-5, 1e-5],
            bias_instability: [2e-6, 1e-6, 2e-6],
            correlation_time: [100.0, 50.0, 100.0],
            rate_random_walk: [1e-7, 2e-7, 1e-7],
        },
    };
    // All three axes alike: the two-axis gimbal's blocks by frame and turn.
    let mut round = alike;
    round.vrw = [1e-3; 3];
    round.bias_instability = [5e-4; 3];
    round.correlation_time = [30.0; 3];
    round.bias_random_walk = [1e-5; 3];
    round.gyro.arw = [1e-5; 3];
    round.gyro.bias_instability = [2e-6; 3];
    round.gyro.correlation_time = [100.0; 3];
    round.gyro.rate_random_walk = [1e-7; 3];
    let mut unlike = alike;
    unlike.vrw[2] = 5e-4;
    unlike.correlation_time[2] = 3.0;
    unlike.gyro.arw[0] = 2e-5;
    unlike.gyro.bias_instability[2] = 4e-6;
    unlike.gyro.rate_random_walk[0] = 3e-7;
    let schemes = [
        Scheme::Fixed,
        Scheme::Continuous {
            rate: 0.63,
            acceleration: None,
        },
        Scheme::Continuous {
            rate: 0.63,
            acceleration: Some(0.2),
        },
        Scheme::Reversing {
            rate: 1.1,
            turns: 2.0,
            acceleration: Some(0.5),
        },
        Scheme::Indexed {
            angles: vec![0.0, PI, 0.5 * PI, 1.5 * PI],
            dwell: 7.0,
            transition: Some(3.0),
            acceleration: None,
        },
        common::two_axis_sequence(),
    ];
    let (mut s, i) = mission();
    s.duration = 120.0;
    s.angle_error = 0.3;
    for noise in [alike, round, unlike] {
        for rotation in schemes.clone() {
            let mut sim = common::settings(10.0, rotation.clone());
            sim.noise = noise;
            sim.points = 13;
            let plan = sim.plan(&s).unwrap();
            let setup = Setup::new(&s, &i, &sim, &plan);
            let got = envelope(&setup, sim.points);
            let (h, dt) = (0.5 * plan.dt, plan.dt);
            // The sensors' per-step coefficients, accelerometers then gyros.
            let (ca, cg) = (
                rotmod::sim::noise::Coefficients::new(&noise, dt),
                rotmod::sim::noise::Coefficients::new(&noise.gyro.as_processes(), dt),
            );
            let six = |a: [f64; 3], g: [f64; 3]| {
                let mut m = SMatrix::<f64, 6, 6>::zeros();
                for j in 0..3 {
                    m[(j, j)] = a[j];
                    m[(3 + j, 3 + j)] = g[j];
                }
                m
            };
            let decay = six(ca.decay, cg.decay);
            let drive = six(ca.drive, cg.drive);
            let walk = six(ca.walk, cg.walk);
            let white = six(ca.white, cg.white);
            // Platform → instrument at sample k, (C_x(β)·C_y(α + Δφ))ᵀ, on
            // both triads, from the pose the profile gives.
            let rot = |k: usize| {
                let [a, b] = plan.profile.motion_at(k as f64 * dt).pose;
                let (sa, ca) = (a + s.angle_error).sin_cos();
                let (sb, cb) = b.sin_cos();
                let cy = Matrix3::new(ca, 0.0, sa, 0.0, 1.0, 0.0, -sa, 0.0, ca);
                let cx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cb, -sb, 0.0, sb, cb);
                let r = (cx * cy).transpose();
                let mut m = SMatrix::<f64, 6, 6>::zeros();
                m.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
                m.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
                m
            };
            // K: scaled forcing of instrument (accelerometer, gyro) vectors.
            let mut k = SMatrix::<f64, 7, 6>::zeros();
            for c in 0..6 {
                let mut v = [Vector3::zeros(), Vector3::zeros()];
                v[c / 3][c % 3] = 1.0;
                k.set_column(
                    c,
                    &setup
                        .model
                        .scaled_forcing(&setup.dynamics.to_navigation(&v[0], &v[1])),
                );
            }
            let phi = *setup.model.transition();
            let mut p = M19::zeros();
            for j in 0..3 {
                p[(7 + j, 7 + j)] = if ca.drive[j] > 0.0 {
                    noise.bias_instability[j].powi(2)
                } else {
                    0.0
                };
                p[(10 + j, 10 + j)] = if cg.drive[j] > 0.0 {
                    noise.gyro.bias_instability[j].powi(2)
                } else {
                    0.0
                };
            }
            let scale = setup
                .model
                .unscaled(&rotmod::models::ins::State::repeat(1.0));
            let sigma =
                |p: &M19| -> [f64; 7] { std::array::from_fn(|j| p[(j, j)].sqrt() * scale[j]) };
            let mut want = vec![sigma(&p)];
            for step in 0..plan.steps as usize {
                let (r0, r1) = (rot(step), rot(step + 1));
                let mut a = M19::identity();
                a.fixed_view_mut::<7, 7>(0, 0).copy_from(&phi);
                a.fixed_view_mut::<7, 6>(0, 7)
                    .copy_from(&((phi * k * r0 + k * r1 * decay) * h));
                a.fixed_view_mut::<7, 6>(0, 13)
                    .copy_from(&((phi * k * r0 + k * r1) * h));
                a.fixed_view_mut::<6, 6>(7, 7).copy_from(&decay);
                let mut g = SMatrix::<f64, 19, 18>::zeros();
                g.fixed_view_mut::<7, 6>(0, 0)
                    .copy_from(&(k * r1 * drive * h));
                g.fixed_view_mut::<7, 6>(0, 6)
                    .copy_from(&(k * r1 * walk * h));
                g.fixed_view_mut::<7, 6>(0, 12).copy_from(&(k * r0 * white));
                g.fixed_view_mut::<6, 6>(7, 0).copy_from(&drive);
                g.fixed_view_mut::<6, 6>(13, 6).copy_from(&walk);
                p = a * p * a.transpose() + g * g.transpose();
                want.push(sigma(&p));
            }
            let times = grid_times(&plan, sim.points, s.duration);
            assert_eq!(got.len(), times.len());
            for (row, t) in got.iter().zip(&times) {
                let w = &want[(t / dt).round() as usize];
                for j in 0..7 {
                    assert!(
                        (row[j] - w[j]).abs() <= 1e-9 * w[j].max(1e-300),
                        "{rotation:?} t={t} {}: {} vs {}",
                        NAMES[j],
                        row[j],
                        w[j]
                    );
                }
            }
        }
    }
}

/// Runs advanced in lockstep give each run the numbers it gets alone, to
/// the bit: the lanes share the angles and Φ, not their arithmetic.
#[test]
fn lockstep_runs_are_the_lone_runs() {
    use rotmod::models::ins::sim::Setup;
    use rotmod::sim::sinks::Grid;
    let (s, i) = mission();
    let eight = rotmod::scheme::presets(0.63)
        .into_iter()
        .find(|p| p.id == "dual8")
        .unwrap()
        .scheme;
    let mut sim = common::settings(10.0, eight);
    sim.noise = Noise {
        vrw: [1e-3; 3],
        bias_instability: [2e-4, 3e-4, 1e-4],
        correlation_time: [100.0; 3],
        bias_random_walk: [1e-6; 3],
        gyro: rotmod::sim::noise::GyroNoise {
            arw: [1e-5; 3],
            bias_instability: [1e-6; 3],
            correlation_time: [50.0; 3],
            rate_random_walk: [1e-8; 3],
        },
    };
    sim.points = 17;
    let plan = sim.plan(&s).unwrap();
    let setup = Setup::new(&s, &i, &sim, &plan);
    let seeds = [3u64, 99, 7, 12345];
    let mut grids = std::array::from_fn(|_| Grid::new(plan.steps, sim.points));
    let together = setup
        .noise_lanes::<4>(seeds, &mut grids, &mut |_| false)
        .unwrap();
    for (l, seed) in seeds.into_iter().enumerate() {
        let mut alone = [Grid::new(plan.steps, sim.points)];
        let end = setup
            .noise_lanes::<1>([seed], &mut alone, &mut |_| false)
            .unwrap();
        assert_eq!(end[0], together[l], "run {l} at T");
        assert_eq!(alone[0].values, grids[l].values, "run {l} on the grid");
        assert!(end[0].amax() > 0.0);
    }
}

/// A noisy run on two threads gives the one thread's numbers to the bit:
/// its noiseless path for the band is a second pass, run beside it.
#[test]
fn a_noisy_run_on_two_threads_is_the_run_on_one() {
    use rotmod::models::ins::sim::single;
    let (s, i) = mission();
    let mut sim = common::settings(
        50.0,
        Scheme::Continuous {
            rate: 0.63,
            acceleration: None,
        },
    );
    sim.noise = Noise {
        vrw: [1e-3; 3],
        gyro: rotmod::sim::noise::GyroNoise {
            arw: [1e-5; 3],
            ..Default::default()
        },
        ..Default::default()
    };
    let plan = sim.plan(&s).unwrap();
    let one = single(&s, &i, &sim, &plan, 1, &mut |_, _| Control::Continue).unwrap();
    assert!(one.band.is_some());
    let two = single(&s, &i, &sim, &plan, 2, &mut |_, _| Control::Continue).unwrap();
    assert_eq!(two, one);
}
