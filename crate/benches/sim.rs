//! Simulation speed in samples per second: noiseless, and with every noise term.
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use rotmod::scheme::Scheme;
use rotmod::sim::noise::Noise;
use rotmod::sim::Control;
use rotmod::sim::Simulation;
use std::hint::black_box;

fn benches(c: &mut Criterion) {
    let mut s = rotmod::Scenario::table2();
    s.scale_factor = nalgebra::Vector3::new(3e-4, 2e-4, -1e-4);
    s.misalignment.xz = 1e-4;
    s.angle_error = 1e-4;
    s.duration = 100.0;
    let base = Simulation {
        sample_rate: 10_000.0,
        rotation: Scheme::Continuous {
            rate: 0.63,
            acceleration: None,
        },
        noise: Noise::default(),
        tilt: [1e-5, 0.0],
        seed: 1,
        runs: 1,
        // As many points as the page draws: the envelope and decimation
        // are paid per point.
        points: 1000,
        compare: vec![],
        method: Default::default(),
        constants: vec![],
    };
    let noisy = Simulation {
        noise: Noise {
            vrw: [1e-3; 3],
            bias_instability: [5e-4; 3],
            correlation_time: [300.0; 3],
            bias_random_walk: [1e-6; 3],
            ..Default::default()
        },
        ..base.clone()
    };
    // The same calls the WASM harness times (tests/bench/bench.js):
    // one run (simulateOne: decimated curves, and the envelope when noisy)…
    let mut g = c.benchmark_group("simulate_1M_samples");
    g.sample_size(10);
    g.throughput(Throughput::Elements(1_000_000));
    for (name, sim) in [("noiseless", &base), ("all_noise", &noisy)] {
        let plan = sim.plan(&s).unwrap();
        g.bench_function(name, |b| {
            b.iter(|| {
                rotmod::models::open_loop::report::single(
                    black_box(&s),
                    sim,
                    &plan,
                    1,
                    &mut |_, _| Control::Continue,
                )
            })
        });
    }
    // The sampled simulation alone, all noise terms (the run above without
    // its analytic envelope).
    let plan = noisy.plan(&s).unwrap();
    g.bench_function("all_noise_without_envelope", |b| {
        b.iter(|| {
            let mut dec = rotmod::sim::sinks::Decimator::new(plan.steps, noisy.points);
            rotmod::models::open_loop::integrator::run(
                black_box(&s),
                &noisy,
                &plan,
                1,
                &mut dec,
                &mut |_| false,
            )
        })
    });
    g.finish();
    // …and ten Monte Carlo runs (simulateRuns): the noiseless path once,
    // then the noise alone per run.
    let mut g = c.benchmark_group("monte_carlo_10_runs_of_1M");
    g.sample_size(10);
    g.throughput(Throughput::Elements(10_000_000));
    let mc = Simulation {
        runs: 10,
        ..noisy.clone()
    };
    let plan = mc.plan(&s).unwrap();
    g.bench_function("all_noise", |b| {
        b.iter(|| {
            let model =
                rotmod::models::open_loop::sampled::OpenLoop::new(black_box(&s), &mc, &plan);
            rotmod::sim::montecarlo::runs(&model, 0, 10, &mut |_, _| Control::Continue)
        })
    });
    g.finish();
    // The INS model (tests/bench/bench.js times the same): ten Monte Carlo
    // runs with the accelerometers' and gyros' noise, per run-sample.
    let (si, ins) = ins_case();
    let mut g = c.benchmark_group("ins_10_runs_of_1M");
    g.sample_size(10);
    g.throughput(Throughput::Elements(10_000_000));
    let mc = Simulation {
        runs: 10,
        noise: ins_noise(),
        ..base.clone()
    };
    let plan = mc.plan(&si).unwrap();
    g.bench_function("all_noise", |b| {
        b.iter(|| {
            let setup = rotmod::models::ins::sim::Setup::new(black_box(&si), &ins, &mc, &plan);
            rotmod::sim::montecarlo::runs(&setup, 0, 10, &mut |_, _| Control::Continue)
        })
    });
    g.finish();
    // The grid method, a whole Monte Carlo on one thread: 1000 runs of
    // 90 min at 100 Hz on 500 points, every noise term (tests/bench/bench.js
    // times the same in WASM).
    let mut g = c.benchmark_group("grid_1000_runs_90_min");
    g.sample_size(10);
    let long = |scn: &rotmod::Scenario| rotmod::Scenario {
        duration: 5400.0,
        ..scn.clone()
    };
    let grid = |noise: Noise| Simulation {
        sample_rate: 100.0,
        tilt: [0.0; 2],
        runs: 1000,
        points: 500,
        noise,
        ..base.clone()
    };
    let (open, open_sim) = (long(&s), grid(noisy.noise));
    let open_plan = open_sim.plan(&open).unwrap();
    g.bench_function("open_loop", |b| {
        b.iter(|| {
            let model = rotmod::models::open_loop::sampled::OpenLoop::new(
                black_box(&open),
                &open_sim,
                &open_plan,
            );
            rotmod::sim::montecarlo::monte_carlo(&model, 1, &mut |_, _| Control::Continue)
        })
    });
    let (si_long, ins_sim) = (long(&si), grid(ins_noise()));
    let ins_plan = ins_sim.plan(&si_long).unwrap();
    g.bench_function("ins", |b| {
        b.iter(|| {
            let setup = rotmod::models::ins::sim::Setup::new(
                black_box(&si_long),
                &ins,
                &ins_sim,
                &ins_plan,
            );
            rotmod::sim::montecarlo::monte_carlo(&setup, 1, &mut |_, _| Control::Continue)
        })
    });
    g.finish();
    // A noise whose map is not time-invariant under rotation (different
    // figures on x and z): the grid method's interval maps against the
    // envelope's own propagation of the same system, 90 min at 100 Hz on
    // 500 points, continuous rotation.
    let mut g = c.benchmark_group("maps_time_varying");
    g.sample_size(10);
    let mut uneven = ins_noise();
    uneven.vrw = [1e-3, 1e-3, 3e-3];
    uneven.gyro.arw = [4.4e-5, 4.4e-5, 1.3e-4];
    let uneven_sim = grid(uneven);
    let uneven_plan = uneven_sim.plan(&si_long).unwrap();
    let setup = rotmod::models::ins::sim::Setup::new(&si_long, &ins, &uneven_sim, &uneven_plan);
    g.bench_function("envelope", |b| {
        b.iter(|| rotmod::models::ins::sim::envelope::envelope(black_box(&setup), 500))
    });
    g.bench_function("interval_maps", |b| {
        b.iter(|| rotmod::models::ins::sim::envelope::grid_noise(black_box(&setup), 500))
    });
    g.finish();
    // The generator alone: 9 normals a step, as a sample's noise draws them.
    let mut g = c.benchmark_group("normals");
    g.throughput(Throughput::Elements(9 * 100_000));
    g.bench_function("9_slots_100k_steps", |b| {
        let mut r = rotmod::sim::noise::rng(1);
        let mut z = rotmod::sim::noise::Normals::new([true; rotmod::sim::noise::SLOTS], &mut r);
        b.iter(|| {
            let mut sum = 0.0;
            for _ in 0..100_000 {
                sum += z.take().iter().sum::<f64>();
            }
            black_box(sum)
        })
    });
    g.finish();
}

/// The INS benchmarks' mission: the Table 2 biases with the STIM300's gyro
/// errors at 50° N, 100 s (1 M samples at 10 kHz).
fn ins_case() -> (rotmod::Scenario, rotmod::models::ins::Ins) {
    let doc = serde_json::json!({
        "bias": [0.023, 0, 0.013], "scale_factor": [3e-4, 2e-4, -1e-4], "omega": 0.63,
        "duration": 100, "specific_force": [0, 9.80665, 0],
        "ins": {"latitude": 0.8727, "gyro": {"bias": [2.4e-5, 2.4e-5, 2.4e-5], "scale_factor": [5e-4, 5e-4, 5e-4]},
                "initial": {"alignment": "static"}}
    });
    let (s, i) = rotmod::input::split_ins(doc).unwrap();
    (s, i.unwrap())
}

/// Every noise term of a STIM300, accelerometers and gyros (SI).
fn ins_noise() -> Noise {
    Noise {
        vrw: [1e-3; 3],
        bias_instability: [8e-4; 3],
        correlation_time: [300.0; 3],
        bias_random_walk: [1e-6; 3],
        gyro: rotmod::sim::noise::GyroNoise {
            arw: [4.4e-5; 3],
            bias_instability: [3.9e-6; 3],
            correlation_time: [300.0; 3],
            rate_random_walk: [1e-8; 3],
        },
    }
}

criterion_group!(simulate, benches);
criterion_main!(simulate);
