//! The grid method against the per-sample Monte Carlo, in distribution:
//! both models, continuous rotation, reversing and a dual-axis sequence
//! (and the INS model with figures that differ by axis, whose maps go
//! sample by sample), every noise term on, 2000 runs each way on
//! different seeds. At T, per component: the two σ agree within four of
//! their combined standard errors, a two-sample Kolmogorov–Smirnov test
//! does not reject at 1e-3, both σ are within 5 % of the analytic
//! envelope, and the grid runs' mean is the noiseless path. Between two
//! output times (T/2 and T): the covariance of the first horizontal
//! position component agrees between the methods and with the one
//! propagated through the maps. The per-sample runs are the sampled
//! integrator's own (`montecarlo::runs`); the grid runs are drawn from
//! the interval maps alone. On four-position indexing, whose cycles
//! repeat their ramps (their maps reused), the maps' covariance at every
//! output time is the envelope's, which walks every step.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // the test's own numbers use std's functions

use rotmod::input::parse_simulate;
use rotmod::models::ins::sim::Setup;
use rotmod::models::open_loop::sampled::OpenLoop;
use rotmod::sim::montecarlo::runs;
use rotmod::sim::sampler::Sampler;
use rotmod::sim::sinks::Grid;
use rotmod::sim::Control;

const RUNS: usize = 2000;
const POINTS: usize = 5;

/// The two-sample Kolmogorov–Smirnov statistic sup |F₁ − F₂|.
fn ks(mut a: Vec<f64>, mut b: Vec<f64>) -> f64 {
    a.sort_by(f64::total_cmp);
    b.sort_by(f64::total_cmp);
    let (mut i, mut j, mut d) = (0, 0, 0.0f64);
    while i < a.len() && j < b.len() {
        let x = a[i].min(b[j]);
        while i < a.len() && a[i] <= x {
            i += 1;
        }
        while j < b.len() && b[j] <= x {
            j += 1;
        }
        d = d.max((i as f64 / a.len() as f64 - j as f64 / b.len() as f64).abs());
    }
    d
}

fn mean_var(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    (
        m,
        x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (n - 1.0),
    )
}

fn cov(x: &[f64], y: &[f64]) -> f64 {
    let (mx, _) = mean_var(x);
    let (my, _) = mean_var(y);
    x.iter()
        .zip(y)
        .map(|(a, b)| (a - mx) * (b - my))
        .sum::<f64>()
        / (x.len() as f64 - 1.0)
}

/// Every check of the module doc on `model`, whose noiseless path is
/// `path` at the grid.
fn check<M: Sampler<W>, const W: usize>(model: &M, what: &str) {
    let sim = model.simulation();
    assert_eq!(sim.points, POINTS);
    // The per-sample runs, seeds `run_seed(seed, r)`.
    let per_sample = runs(model, 0, RUNS, &mut |_, _| Control::Continue).unwrap();
    let at = |r: usize, j: usize, c: usize| per_sample.values[(r * POINTS + j) * W + c];
    // The grid runs, on other seeds: the noiseless path plus each run's noise.
    let mut path = Grid::<W>::new(model.plan().steps, POINTS);
    model.path(&mut path, &mut |_| false).unwrap();
    let g = model.grid_noise(POINTS);
    let grid: Vec<Vec<[f64; W]>> = (0..RUNS)
        .map(|r| {
            g.run(sim.seed + 1_000_003, r)
                .iter()
                .zip(&path.values)
                .map(|(n, p)| std::array::from_fn(|c| n[c] + p[c]))
                .collect()
        })
        .collect();
    let envelope = model.envelope(POINTS);
    let last = POINTS - 1;
    let n = RUNS as f64;
    for c in 0..W {
        let s: Vec<f64> = (0..RUNS).map(|r| at(r, last, c)).collect();
        let q: Vec<f64> = grid.iter().map(|run| run[last][c]).collect();
        let (ms, vs) = mean_var(&s);
        let (mq, vq) = mean_var(&q);
        let (ss, sq, env) = (vs.sqrt(), vq.sqrt(), envelope[last][c]);
        let name = format!("{what}, {} {}", M::NAMES[c].0, M::NAMES[c].1);
        if env == 0.0 {
            assert!(ss == 0.0 && sq == 0.0, "{name}: no noise reaches it");
            continue;
        }
        // σ of a sample σ: σ/√(2(n − 1)).
        let se = |x: f64| x / (2.0 * (n - 1.0)).sqrt();
        assert!(
            (ss - sq).abs() <= 4.0 * (se(ss).powi(2) + se(sq).powi(2)).sqrt(),
            "{name}: σ {ss} per sample, {sq} on the grid"
        );
        assert!(
            (ss / env - 1.0).abs() <= 0.05,
            "{name}: σ {ss} per sample, envelope {env}"
        );
        assert!(
            (sq / env - 1.0).abs() <= 0.05,
            "{name}: σ {sq} on the grid, envelope {env}"
        );
        // K–S at 1e-3: c(α) = √(−ln(α/2)/2).
        let critical = (-(0.0005f64).ln() / 2.0).sqrt() * (2.0 / n).sqrt();
        let d = ks(s.clone(), q.clone());
        assert!(d <= critical, "{name}: K–S {d} over {critical}");
        let p = path.values[last][c];
        assert!(
            (mq - p).abs() <= 4.0 * env / n.sqrt(),
            "{name}: grid mean {mq}, path {p}"
        );
        assert!(
            (ms - p).abs() <= 4.0 * env / n.sqrt(),
            "{name}: per-sample mean {ms}, path {p}"
        );
    }
    // Between T/2 and T, the first horizontal position component.
    let c = M::HORIZONTAL[0];
    let half = POINTS / 2;
    let (sh, st): (Vec<f64>, Vec<f64>) =
        (0..RUNS).map(|r| (at(r, half, c), at(r, last, c))).unzip();
    let (qh, qt): (Vec<f64>, Vec<f64>) =
        grid.iter().map(|run| (run[half][c], run[last][c])).unzip();
    let (cs, cq) = (cov(&sh, &st), cov(&qh, &qt));
    let exact = g.cross_covariance(half, last)[(c, c)];
    // The standard error of a sample covariance: √((σ_a²σ_b² + c²)/n).
    let (va, vb) = (envelope[half][c].powi(2), envelope[last][c].powi(2));
    let se = ((va * vb + exact * exact) / n).sqrt();
    let name = format!("{what}, Cov({} at T/2, at T)", M::NAMES[c].1);
    assert!(
        (cs - exact).abs() <= 4.0 * se,
        "{name}: {cs} per sample, {exact} propagated"
    );
    assert!(
        (cq - exact).abs() <= 4.0 * se,
        "{name}: {cq} on the grid, {exact} propagated"
    );
    assert!(
        (cs - cq).abs() <= 4.0 * 2f64.sqrt() * se,
        "{name}: {cs} per sample, {cq} on the grid"
    );
    // The propagated covariance at T is the envelope's.
    let p = g.covariance()[last][(c, c)];
    assert!(
        (p.sqrt() / envelope[last][c] - 1.0).abs() < 1e-9,
        "{what}: maps' σ {} envelope {}",
        p.sqrt(),
        envelope[last][c]
    );
}

/// The scenario with `scheme` and every noise term, `extra` added to the
/// top level (the INS settings), the accelerometer figures `acc`.
fn input(scheme: &str, ins: bool, acc: &str) -> String {
    let gyro = if ins {
        r#", "gyro": {"arw": [2e-5, 2e-5, 2e-5], "bias_instability": [3e-6, 3e-6, 3e-6],
                     "correlation_time": [60, 60, 60], "rate_random_walk": [1e-7, 1e-7, 1e-7]}"#
    } else {
        ""
    };
    let ins = if ins {
        r#""ins": {"latitude": 0.8},"#
    } else {
        ""
    };
    format!(
        r#"{{"bias": [0.001, 0, 0.002], "omega": 0.63, "duration": 300, "specific_force": [0, 9.80665, 0], {ins}
            "simulation": {{"sample_rate": 20, "rotation": {scheme}, "runs": {RUNS}, "points": {POINTS}, "seed": 11,
              "noise": {{{acc}{gyro}}}}}}}"#
    )
}

const ACC: &str = r#""vrw": [0.002, 0.002, 0.002], "bias_instability": [3e-4, 3e-4, 3e-4],
                     "correlation_time": [40, 40, 40], "bias_random_walk": [2e-6, 2e-6, 2e-6]"#;

const SCHEMES: [(&str, &str); 3] = [
    ("continuous", r#"{"kind": "continuous", "rate": 0.63}"#),
    (
        "reversing",
        r#"{"kind": "reversing", "rate": 0.63, "turns": 1.5, "acceleration": 1.0}"#,
    ),
    ("dual-axis", r#"{"preset": "dual8"}"#),
];

#[test]
fn open_loop_grid_runs_are_the_per_sample_runs_in_distribution() {
    for (name, scheme) in SCHEMES {
        let (s, sim, _) = parse_simulate(&input(scheme, false, ACC)).unwrap();
        let plan = sim.plan(&s).unwrap();
        check(
            &OpenLoop::new(&s, &sim, &plan),
            &format!("open loop, {name}"),
        );
    }
}

#[test]
fn ins_grid_runs_are_the_per_sample_runs_in_distribution() {
    for (name, scheme) in SCHEMES {
        let (s, sim, ins) = parse_simulate(&input(scheme, true, ACC)).unwrap();
        let plan = sim.plan(&s).unwrap();
        check(
            &Setup::new(&s, ins.as_ref().unwrap(), &sim, &plan),
            &format!("INS, {name}"),
        );
    }
}

/// Figures that differ between x and z: a turning platform's step maps
/// differ sample to sample, and the maps are composed one step at a time.
#[test]
fn ins_grid_runs_hold_with_figures_that_differ_by_axis() {
    let acc = r#""vrw": [0.002, 0.001, 0.004], "bias_instability": [3e-4, 1e-4, 1e-4],
                 "correlation_time": [40, 40, 80]"#;
    let (s, sim, ins) = parse_simulate(&input(SCHEMES[0].1, true, acc)).unwrap();
    let plan = sim.plan(&s).unwrap();
    check(
        &Setup::new(&s, ins.as_ref().unwrap(), &sim, &plan),
        "INS, continuous, by axis",
    );
}

/// A share's runs are the lone runs: the summary's finals are `run`'s
/// values at T, and shares split on whole chunks merge into the same
/// statistics bit for bit.
#[test]
fn shares_are_the_lone_runs_and_merge_exactly() {
    use rotmod::sim::summary::{Summary, CHUNK};
    let (s, sim, ins) =
        parse_simulate(&input(SCHEMES[1].1, true, ACC).replace("\"points\": 5", "\"points\": 40"))
            .unwrap();
    let plan = sim.plan(&s).unwrap();
    let model = Setup::new(&s, ins.as_ref().unwrap(), &sim, &plan);
    let g = model.grid_noise(sim.points);
    let quiet = &mut |_: f64, _: f64| Control::Continue;
    let all = g.share(sim.seed, 0, 300, 300, quiet).unwrap();
    for r in [0, 1, 63, 64, 299] {
        assert_eq!(
            all.finals[r],
            *g.run(sim.seed, r).last().unwrap(),
            "run {r}"
        );
    }
    let parts = vec![
        g.share(sim.seed, 0, 2 * CHUNK, 300, quiet).unwrap(),
        g.share(sim.seed, 2 * CHUNK, CHUNK, 300, quiet).unwrap(),
        g.share(sim.seed, 3 * CHUNK, 300 - 3 * CHUNK, 300, quiet)
            .unwrap(),
    ];
    assert_eq!(Summary::merge(parts).noise_columns(), all.noise_columns());
    // A share that does not start on a chunk is refused, naming the field.
    let e = g
        .share(sim.seed, 10, 20, 300, quiet)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("first:"), "{e}");
}

/// Whether the maps' σ at every output time is the envelope's, to 1e-10.
fn maps_are_the_envelope<M: Sampler<W>, const W: usize>(m: &M, points: usize, what: &str) {
    let env = m.envelope(points);
    let cov = m.grid_noise(points).covariance().to_vec();
    let mut compared = 0;
    for (j, (e, p)) in env.iter().zip(&cov).enumerate() {
        for (k, e) in e.iter().enumerate() {
            if *e > 0.0 {
                compared += 1;
                let s = p[(k, k)].sqrt();
                assert!(
                    (s / e - 1.0).abs() < 1e-10,
                    "{what}: point {j}, component {k}: maps' σ {s} envelope {e}"
                );
            }
        }
    }
    assert!(compared > 0, "{what}: nothing compared");
}

/// A cycled scheme whose cycle is a whole number of samples repeats its
/// ramps, and the maps take a ramp's composed map from the cycle before
/// (`propagation::Ramps`): at every output time the covariance through
/// the maps is the envelope's, whose walk takes every step of every ramp
/// one by one.
#[test]
fn repeated_ramps_keep_the_maps_those_of_every_step() {
    // Few points (whole ramps inside the intervals) and many (ramps cut).
    for points in [4, 8, 57] {
        for ins in [false, true] {
            let text = input(r#"{"preset": "four"}"#, ins, ACC)
                .replace("\"points\": 5", &format!("\"points\": {points}"))
                .replace("\"duration\": 300", "\"duration\": 700");
            let (s, sim, settings) = parse_simulate(&text).unwrap();
            let plan = sim.plan(&s).unwrap();
            let what = format!("four-position, {points} points, INS {ins}");
            match settings {
                Some(i) => maps_are_the_envelope(&Setup::new(&s, &i, &sim, &plan), points, &what),
                None => maps_are_the_envelope(&OpenLoop::new(&s, &sim, &plan), points, &what),
            }
        }
    }
}
