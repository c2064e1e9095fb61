//! A third navigation error model, written only here, through the shared
//! Monte Carlo, scheme comparison and sizing: what a model gives the
//! simulation is `sim::sampler::Sampler`, and what it gives sizing is
//! `sizing::linear::Sizable`, and nothing else. The model is small enough to know exactly: a
//! first-order Gauss–Markov error x (correlation time τ, stationary σ)
//! and its integral y by the trapezoid,
//!
//!   x_{k+1} = a·x_k + s·ξ_k,  a = e^{−Δt/τ},  s = σ·√(1 − a²)
//!   y_{k+1} = y_k + Δt/2·(x_k + x_{k+1}),
//!
//! with x_0 = 1 as the fixed error (the noiseless path is x_k = a^k) and,
//! in a noise run, x_0 ~ N(0, σ²). The test's own numbers — the path in
//! closed form, the covariance P' = A·P·Aᵀ + B·Bᵀ of that recursion — are
//! set against what the shared code computes from the runs.
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // the test's own numbers use std's functions

use nalgebra::SMatrix;
use rand::{rngs::StdRng, Rng, SeedableRng};
use rand_distr::StandardNormal;
use rotmod::scheme::Scheme;
use rotmod::sim::grid::GridNoise;
use rotmod::sim::montecarlo::{all_runs, grid_times, runs, summarise};
use rotmod::sim::propagation::Block;
use rotmod::sim::sampler::Sampler;
use rotmod::sim::sinks::{Curve, Grid, Sink};
use rotmod::sim::{Control, Method, Plan, Simulation};

const TAU: f64 = 20.0;
const SIGMA: f64 = 0.5;
const DT: f64 = 0.05;
const STEPS: u64 = 2000;

struct Markov {
    sim: Simulation,
    plan: Plan,
}

impl Markov {
    fn new(runs: usize, points: usize, seed: u64) -> Markov {
        let sim = Simulation {
            sample_rate: 1.0 / DT,
            rotation: Scheme::Fixed,
            noise: Default::default(),
            tilt: [0.0; 2],
            seed,
            runs,
            points,
            compare: vec![],
            method: Default::default(),
            constants: vec![],
        };
        let plan = Plan {
            profile: Scheme::Fixed.profile().unwrap(),
            steps: STEPS,
            dt: DT,
        };
        Markov { sim, plan }
    }

    fn a() -> f64 {
        (-DT / TAU).exp()
    }

    /// One run of the recursion from `x0` with the normals `xi` gives
    /// (none: the noiseless path), into `sink`.
    fn walk<S: Sink<2>>(&self, x0: f64, mut xi: impl FnMut() -> f64, sink: &mut S) -> [f64; 2] {
        let (a, s) = (Self::a(), SIGMA * (1.0 - Self::a() * Self::a()).sqrt());
        let (mut x, mut y) = (x0, 0.0);
        sink.sample(0, 0.0, &[x, y]);
        for k in 1..=STEPS {
            let next = a * x + s * xi();
            y += 0.5 * DT * (x + next);
            x = next;
            sink.sample(k, k as f64 * DT, &[x, y]);
        }
        [x, y]
    }
}

impl Sampler<2> for Markov {
    /// x and y as a two-component error.
    const HORIZONTAL: [usize; 2] = [0, 1];
    type Final = [f64; 2];
    type Series = Vec<Vec<f64>>;
    type Curves = Vec<Curve>;

    const NAMES: [(&'static str, &'static str, &'static str); 2] =
        [("bias", "x", "m/s²"), ("velocity", "x", "m/s")];

    fn simulation(&self) -> &Simulation {
        &self.sim
    }

    fn plan(&self) -> &Plan {
        &self.plan
    }

    fn duration(&self) -> f64 {
        STEPS as f64 * DT
    }

    fn path<S: Sink<2>>(&self, sink: &mut S, _: &mut dyn FnMut(u64) -> bool) -> Option<[f64; 2]> {
        Some(self.walk(1.0, || 0.0, sink))
    }

    fn run<S: Sink<2>>(
        &self,
        seed: u64,
        sink: &mut S,
        _: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[f64; 2]> {
        let mut rng = StdRng::seed_from_u64(seed);
        let x0 = 1.0 + SIGMA * rng.sample::<f64, _>(StandardNormal);
        Some(self.walk(x0, || rng.sample(StandardNormal), sink))
    }

    fn noise_lanes<const L: usize>(
        &self,
        seeds: [u64; L],
        grids: &mut [Grid<2>; L],
        _: &mut dyn FnMut(u64) -> bool,
    ) -> Option<[[f64; 2]; L]> {
        let mut ends = [[0.0; 2]; L];
        for l in 0..L {
            let mut rng = StdRng::seed_from_u64(seeds[l]);
            let x0 = SIGMA * rng.sample::<f64, _>(StandardNormal);
            ends[l] = self.walk(x0, || rng.sample(StandardNormal), &mut grids[l]);
        }
        Some(ends)
    }

    fn envelope(&self, points: usize) -> Vec<[f64; 2]> {
        let a = Self::a();
        let s2 = SIGMA * SIGMA * (1.0 - a * a);
        let h = 0.5 * DT;
        // P = [[pxx, pxy], [pxy, pyy]]; A = [[a, 0], [h(1 + a), 1]]; B = [1, h]·s.
        let (mut pxx, mut pxy, mut pyy) = (SIGMA * SIGMA, 0.0, 0.0);
        let mut grid = Grid::<2>::new(STEPS, points);
        let mut record = |k: u64, pxx: f64, pyy: f64| {
            grid.sample(k, k as f64 * DT, &[pxx.sqrt(), pyy.sqrt()]);
        };
        record(0, pxx, pyy);
        for k in 1..=STEPS {
            let c = h * (1.0 + a);
            let nxx = a * a * pxx + s2;
            let nxy = a * (c * pxx + pxy) + h * s2;
            let nyy = c * c * pxx + 2.0 * c * pxy + pyy + h * h * s2;
            (pxx, pxy, pyy) = (nxx, nxy, nyy);
            record(k, pxx, pyy);
        }
        grid.values
    }

    /// The test's own interval maps: A^m and Σ A^i·B·Bᵀ·A^iᵀ between the
    /// grid's samples, step by step.
    fn grid_noise(&self, points: usize) -> GridNoise<2> {
        let a = Self::a();
        let (s, h) = (SIGMA * (1.0 - a * a).sqrt(), 0.5 * DT);
        let step = SMatrix::<f64, 2, 2>::new(a, 0.0, h * (1.0 + a), 1.0);
        let b = SMatrix::<f64, 2, 1>::new(s, h * s);
        let k = |j: usize| (j as u64 * STEPS) / (points as u64 - 1);
        let maps: Vec<Block<2>> = (1..points)
            .map(|j| {
                let (mut phi, mut q) = (
                    SMatrix::<f64, 2, 2>::identity(),
                    SMatrix::<f64, 2, 2>::zeros(),
                );
                for _ in k(j - 1)..k(j) {
                    phi = step * phi;
                    q = step * q * step.transpose() + b * b.transpose();
                }
                Block { phi, q }
            })
            .collect();
        let p0 = SMatrix::<f64, 2, 2>::new(SIGMA * SIGMA, 0.0, 0.0, 0.0);
        GridNoise::new(&p0, &maps, &vec![SMatrix::<f64, 2, 2>::identity(); points])
    }

    fn final_of(x: &[f64; 2]) -> [f64; 2] {
        *x
    }

    fn series(rows: &[[f64; 2]]) -> Vec<Vec<f64>> {
        (0..2)
            .map(|c| rows.iter().map(|r| r[c]).collect())
            .collect()
    }

    fn curves(c: [Curve; 2]) -> Vec<Curve> {
        c.into()
    }

    fn warnings(&self, _: &Vec<Curve>, _: &Vec<Curve>) -> Option<Vec<String>> {
        None
    }
}

/// The noiseless path at step k, in closed form: x = a^k and y its
/// trapezoid sum, Δt/2·(1 + a)·(1 − a^k)/(1 − a).
fn path_at(k: u64) -> [f64; 2] {
    let a = Markov::a();
    let ak = a.powi(k as i32);
    [ak, 0.5 * DT * (1.0 + a) * (1.0 - ak) / (1.0 - a)]
}

fn go(_: f64, _: f64) -> Control {
    Control::Continue
}

#[test]
fn the_shared_monte_carlo_gives_the_third_models_mean_and_sigma() {
    let n = 4000;
    let model = Markov::new(n, 11, 7);
    let st = summarise(&model, all_runs(&model, 2, &mut go).unwrap());
    let t = grid_times(&model.plan, 11, model.duration());
    assert_eq!(st.t, t);
    let sigma = model.envelope(11);
    for (j, &tj) in t.iter().enumerate() {
        let want = path_at((tj / DT).round() as u64);
        for c in 0..2 {
            let (mean, sd, env) = (st.mean[c][j], st.std[c][j], sigma[j][c]);
            // The mean within 4 standard errors of the path.
            assert!(
                (mean - want[c]).abs() <= 4.0 * env / (n as f64).sqrt() + 1e-12,
                "mean {c} at {tj}: {mean} against {}",
                want[c]
            );
            if env > 0.0 {
                // σ's standard error is σ/√(2(n − 1)).
                assert!(
                    (sd / env - 1.0).abs() < 4.0 / (2.0 * n as f64).sqrt(),
                    "σ {c} at {tj}: {sd} against {env}"
                );
                // Gaussian runs: the 5 and 95 % points at ∓1.645σ about the mean.
                let z = 1.644_853_6;
                for (p, sign) in [(st.p05[c][j], -1.0), (st.p95[c][j], 1.0)] {
                    assert!((p - (mean + sign * z * env)).abs() < 0.1 * env);
                }
            } else {
                assert_eq!(sd, 0.0);
            }
        }
    }
    // The spread at T is the last grid point's.
    assert_eq!(st.distribution.len(), n);
    assert_eq!(st.r#final.mean, [st.mean[0][10], st.mean[1][10]]);
}

#[test]
fn the_third_models_runs_are_the_same_however_they_are_shared() {
    let model = Markov::new(9, 5, 3);
    let one = all_runs(&model, 1, &mut go).unwrap();
    let three = all_runs(&model, 3, &mut go).unwrap();
    assert_eq!(one, three);
    // A worker's share is the same runs as the whole.
    let tail = runs(&model, 4, 5, &mut go).unwrap();
    assert_eq!(tail.finals, one.finals[4..]);
    assert_eq!(tail.values, one.values[4 * 5 * 2..]);
    // Each value is the path plus that run's noise: run 0's final is the
    // path at T plus the noise-only run from its seed.
    let seed = rotmod::sim::run_seed(3, 0);
    let mut grids = [Grid::<2>::new(STEPS, 5)];
    let noise = model
        .noise_lanes::<1>([seed], &mut grids, &mut |_| false)
        .unwrap()[0];
    let path = path_at(STEPS);
    for c in 0..2 {
        assert!((one.finals[0][c] - (path[c] + noise[c])).abs() < 1e-12);
    }
}

#[test]
fn a_cancelled_third_model_stops() {
    // Progress is told after each lockstep group: cancelled at the first.
    let model = Markov::new(64, 5, 1);
    let mut calls = 0;
    let out = all_runs(&model, 1, &mut |_, _| {
        calls += 1;
        if calls > 1 {
            Control::Cancel
        } else {
            Control::Continue
        }
    });
    assert!(matches!(out, Err(rotmod::Error::Cancelled)));
    assert_eq!(calls, 2);
}

/// The shared scheme comparison drives the third model as the other two:
/// each listed scheme's simulation alone, one run each without noise or
/// with one run, else its Monte Carlo on the same seeds.
#[test]
fn the_shared_comparison_runs_the_third_model() {
    use rotmod::sim::compare::{at_t, compare};
    let scn = rotmod::Scenario {
        duration: STEPS as f64 * DT,
        ..rotmod::Scenario::table2()
    };
    let mut sim = Markov::new(6, 5, 9).sim;
    sim.compare = vec![Scheme::Continuous {
        rate: 0.63,
        acceleration: None,
    }];
    let rows = |sim: &Simulation, noisy: bool| {
        compare(&scn, sim, noisy, 2, &mut go, |row, share| {
            assert_eq!((row.plan.steps, row.plan.dt), (STEPS, DT));
            let model = Markov {
                sim: row.sim.clone(),
                plan: row.plan.clone(),
            };
            Ok((row.single, at_t(&model, &row, noisy, share)?.0))
        })
        .unwrap()
    };
    // With noise and runs: each scheme's Monte Carlo, the runs all_runs
    // gives sample by sample, or the grid method's (the noiseless path at
    // T plus each run's noise drawn from the maps).
    sim.method = Method::Samples;
    let mc = rows(&sim, true);
    assert_eq!(mc.len(), 2);
    let whole = all_runs(&Markov::new(6, 4, 9), 1, &mut go).unwrap();
    for (single, ends) in &mc {
        assert!(!single);
        assert_eq!(ends, &whole.finals);
    }
    sim.method = Method::Grid;
    let grid = Markov::new(6, 4, 9);
    let noise = grid.grid_noise(4);
    let end = Markov::a().powi(STEPS as i32);
    for (single, ends) in &rows(&sim, true) {
        assert!(!single);
        for (r, e) in ends.iter().enumerate() {
            let n = noise.run(9, r)[3];
            assert!(
                (e[0] - (end + n[0])).abs() < 1e-12,
                "run {r}: {} {}",
                e[0],
                end + n[0]
            );
        }
    }
    // Without noise: one run each, the path at T (x0 = 1 and no noise).
    let quiet = rows(&sim, false);
    for (single, ends) in &quiet {
        assert!(single);
        assert_eq!(ends.len(), 1);
    }
    // One run with the seed: what `run` gives for it.
    sim.runs = 1;
    let one = rows(&sim, true);
    let want = Markov::new(1, 4, 9).run(9, &mut rotmod::sim::sinks::Discard, &mut |_| false);
    assert_eq!(one[0].1[0], want.unwrap());
}

/// The third model sized: its error x, as the test's accelerometer error
/// along north, and a bias b = (b_1, b_2) of the instrument's two
/// horizontal axes on a platform turning at ω about the vertical, so the
/// bias reaches the navigation frame as R(ωt)·b. Velocity and position
/// are their integrals, in closed form:
///
///   v(t) = x0·τ(1 − e^{−t/τ})·n̂ + M(t)·b,  M = [[m1, −m2], [m2, m1]],
///   m1 = sin ωt/ω, m2 = (1 − cos ωt)/ω;
///   r(t) = x0·(τt − τ²(1 − e^{−t/τ}))·n̂ + N(t)·b,  N = [[n1, −n2], [n2, n1]],
///   n1 = (1 − cos ωt)/ω², n2 = t/ω − sin ωt/ω².
struct Turning {
    omega: f64,
    duration: f64,
    x0: f64,
}

impl Turning {
    fn at(&self, b: &[f64], t: f64) -> [nalgebra::Vector2<f64>; 2] {
        let w = self.omega;
        let decay = 1.0 - (-t / TAU).exp();
        let (mv, mp) = (
            self.x0 * TAU * decay,
            self.x0 * (TAU * t - TAU * TAU * decay),
        );
        let (m1, m2, n1, n2) = if w == 0.0 {
            (t, 0.0, 0.5 * t * t, 0.0)
        } else {
            let (s, c) = (w * t).sin_cos();
            (
                s / w,
                (1.0 - c) / w,
                (1.0 - c) / (w * w),
                t / w - s / (w * w),
            )
        };
        [
            nalgebra::Vector2::new(mv + m1 * b[0] - m2 * b[1], m2 * b[0] + m1 * b[1]),
            nalgebra::Vector2::new(mp + n1 * b[0] - n2 * b[1], n2 * b[0] + n1 * b[1]),
        ]
    }

    /// The largest of ‖v‖ and ‖r‖ on `n + 1` even times of [0, T].
    fn sampled_peaks(&self, b: &[f64], n: usize) -> Horizontal {
        let mut top = Horizontal {
            velocity: 0.0,
            position: 0.0,
        };
        for k in 0..=n {
            let [v, r] = self.at(b, self.duration * k as f64 / n as f64);
            top.velocity = top.velocity.max(v.norm());
            top.position = top.position.max(r.norm());
        }
        top
    }
}

use rotmod::nav::Horizontal;
use rotmod::sizing::linear::{band, crossing, largest_bias, Bias, End, Scan, Sizable};
use rotmod::sizing::Requirement;

impl Sizable for Turning {
    fn dim(&self) -> usize {
        2
    }

    fn sampled(&self, b: &[f64], n: usize) -> Vec<[nalgebra::Vector2<f64>; 2]> {
        (0..=n)
            .map(|k| self.at(b, self.duration * k as f64 / n as f64))
            .collect()
    }

    /// The best of 4096 samples, each refined by golden section between
    /// its neighbours.
    fn peaks(&self, b: &[f64]) -> Horizontal {
        let n: usize = 4096;
        let h = self.duration / n as f64;
        let refine = |c: usize| {
            let f = |t: f64| self.at(b, t.clamp(0.0, self.duration))[c].norm();
            let k = (0..=n)
                .max_by(|&i, &j| f(i as f64 * h).total_cmp(&f(j as f64 * h)))
                .unwrap();
            let (lo, hi) = (k.saturating_sub(1) as f64 * h, (k + 1).min(n) as f64 * h);
            rotmod::search::golden_max(&f, lo, hi, 80)
                .1
                .max(f(k as f64 * h))
        };
        Horizontal {
            velocity: refine(0),
            position: refine(1),
        }
    }
}

fn velocity_budget(b: f64) -> Requirement {
    Requirement {
        position: None,
        velocity: Some(b),
        max_rate: std::f64::consts::TAU,
        max_duration: 86400.0,
        signs: None,
        statistic: None,
    }
}

/// Without the Markov part the velocity is M(t)·b, of norm
/// 2‖b‖·|sin(ωt/2)|/ω whatever b's direction: the largest bias for a
/// budget B over a mission of at least half a turn is B·ω/2 exactly.
#[test]
fn the_shared_bias_search_sizes_the_third_model() {
    let m = Turning {
        omega: 0.05,
        duration: 600.0,
        x0: 0.0,
    };
    let Bias::Largest {
        magnitude, bias, ..
    } = largest_bias(&m, &velocity_budget(2.0), 4000)
    else {
        panic!("a bias is sized");
    };
    assert!(
        (magnitude / (2.0 * 0.05 / 2.0) - 1.0).abs() < 1e-9,
        "{magnitude}"
    );
    assert!(((bias[0].hypot(bias[1])) / magnitude - 1.0).abs() < 1e-12);
    // With the Markov error along north the worst direction matters: at
    // the answer's magnitude no direction of 720 breaks the budget (on a
    // finer grid than the search's), and the answer's own direction
    // meets it to the sampling.
    let m = Turning { x0: 1e-3, ..m };
    let Bias::Largest {
        magnitude, bias, ..
    } = largest_bias(&m, &velocity_budget(2.0), 4000)
    else {
        panic!("a bias is sized");
    };
    let worst = (0..720)
        .map(|j| {
            let a = std::f64::consts::TAU * j as f64 / 720.0;
            m.sampled_peaks(&[magnitude * a.cos(), magnitude * a.sin()], 20_000)
                .velocity
        })
        .fold(0.0, f64::max);
    assert!(worst <= 2.0 * (1.0 + 1e-6), "{worst}");
    assert!(worst >= 2.0 * (1.0 - 1e-4), "{worst}");
    let own = m.sampled_peaks(&bias, 200_000).velocity;
    assert!((own / 2.0 - 1.0).abs() < 1e-6, "{own}");
    // The Markov error alone over the budget: unreachable.
    let m = Turning { x0: 1.0, ..m };
    assert!(matches!(
        largest_bias(&m, &velocity_budget(2.0), 4000),
        Bias::Unreachable(_, rotmod::nav::Quantity::Velocity)
    ));
}

/// With the bias b as given, the budget holds at ω iff 2‖b‖/ω ≤ B (half
/// a turn within T): the band is [2‖b‖/B, cap], its lower end bisected.
#[test]
fn the_shared_rate_band_sizes_the_third_model() {
    let (b, budget, duration) = ([0.03, -0.04], 1.0, 3600.0);
    let at = |w: f64| Turning {
        omega: w,
        duration,
        x0: 0.0,
    };
    let meets = |w: f64| at(w).peaks(&b).velocity <= budget;
    let v_t = |w: f64| at(w).at(&b, duration)[0].norm();
    let scan = band(1.0, &Scan::FINE, meets, v_t);
    let Some([End::Bisected { good, bad }, End::Scan(hi)]) = scan.ends else {
        panic!(
            "a band from a bisected lower end to the cap: {:?}",
            scan.ends
        );
    };
    let want = 2.0 * 0.05 / budget;
    assert!(
        (good / want - 1.0).abs() < 1e-8 && good >= want * (1.0 - 1e-8),
        "{good}"
    );
    assert!(bad < good && (bad / want - 1.0).abs() < 1e-8);
    assert_eq!(hi, 1.0);
    // The least velocity at T: where sin(ωT/2) = 0, so nearly none.
    let (w, v) = scan.best;
    assert_eq!(v, v_t(w));
    assert!(v < 1e-6 * 2.0 * 0.05 / w, "{v} at {w}");
    // A coarse scan bisects its end to its own tolerance and takes the
    // best scanned rate as it is.
    let coarse = Scan {
        per_decade: 4,
        decades: 4,
        tolerance: 0.02,
        refine: 0,
    };
    let scan = band(1.0, &coarse, meets, v_t);
    let Some([End::Bisected { good, bad }, End::Scan(_)]) = scan.ends else {
        panic!("a bisected lower end: {:?}", scan.ends);
    };
    assert!(
        bad < want && want <= good && good - bad <= 0.02 * good,
        "{bad} {good}"
    );
    assert!(
        bad > want / 10f64.powf(0.25),
        "bisected from the rate below: {bad}"
    );
    assert!(coarse.rates(1.0).contains(&scan.best.0) && scan.scanned == 17);
}

/// On a platform turning slower than the budget allows, ‖v(t)‖ first
/// reaches B at t* = (2/ω)·asin(B·ω/(2‖b‖)): the shared crossing finds
/// it within the step of a sampled walk where the budget breaks.
#[test]
fn the_shared_crossing_gives_the_third_models_longest_mission() {
    let (b, budget, w) = ([0.03, 0.04], 1.0, 0.02);
    let m = Turning {
        omega: w,
        duration: 600.0,
        x0: 0.0,
    };
    let n = 600;
    let h = m.duration / n as f64;
    let path = m.sampled(&b, n);
    let k = path.iter().position(|[v, _]| v.norm() > budget).unwrap();
    let (good, bad) = crossing(h, |tau| {
        m.at(&b, (k - 1) as f64 * h + tau)[0].norm() > budget
    });
    let t = (k - 1) as f64 * h + good;
    let want = 2.0 / w * (budget * w / (2.0 * 0.05)).asin();
    assert!((t / want - 1.0).abs() < 1e-12, "{t} against {want}");
    assert!(bad > good && bad - good <= 2.0 * f64::EPSILON * t);
}
