//! Monte Carlo over seeded runs: mean, standard deviation and 5/95 % bands
//! of V(t), S(t) at the output grid, the distribution at T, and the
//! analytic 1σ envelope of the noise beside them. Run r uses
//! `sim::run_seed(seed, r)`, so any split of the runs among workers gives
//! the same numbers. Units: SI.

use serde::Serialize;

pub use crate::closed_form::Horizontal;
use crate::closed_form::Nav;
use crate::error::Error;
use crate::scenario::Scenario;
use crate::sim::{self, Curve, Curves, Decimator, Grid, Plan, Simulation};

/// Six series over the grid: V x, y, z then S x, y, z.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Series6 {
    pub velocity: [Vec<f64>; 3],
    pub position: [Vec<f64>; 3],
}

impl Series6 {
    /// Component c: V x, y, z then S x, y, z.
    pub fn column(&self, c: usize) -> &[f64] {
        if c < 3 {
            &self.velocity[c]
        } else {
            &self.position[c - 3]
        }
    }

    fn from_rows(rows: &[[f64; 6]]) -> Series6 {
        let col = |c: usize| rows.iter().map(|r| r[c]).collect::<Vec<f64>>();
        Series6 {
            velocity: [col(0), col(1), col(2)],
            position: [col(3), col(4), col(5)],
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spread {
    pub mean: Nav,
    pub std: Nav,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Stats {
    pub t: Vec<f64>,
    pub mean: Series6,
    pub std: Series6,
    pub p05: Series6,
    pub p95: Series6,
    /// The analytic 1σ of the noise alone, at the same times.
    pub envelope: Series6,
    #[serde(rename = "final")]
    pub at_end: Spread,
    /// V(T), S(T) of every run.
    pub distribution: Vec<Nav>,
    /// The same statistics as plot-faithful curves (see `Faithful`).
    pub curves: Faithful,
}

/// A band about a path: two curves at the path's times.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Band {
    pub low: Curves,
    pub high: Curves,
}

/// Monte Carlo curves that keep the oscillation: at grid times alone the
/// mean of a turning platform's V aliases (hundreds of turns, a few hundred
/// points). Every run is the shared noiseless path plus its noise, and the
/// noise statistics vary slowly; so each curve is the noiseless path,
/// decimated by min/max per bucket, plus the statistic's noise part (the
/// statistic minus the noiseless path at the grid times), interpolated
/// linearly to the path's times. The envelope curves are mean ± analytic 1σ.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Faithful {
    pub mean: Curves,
    pub p05: Curves,
    pub p95: Curves,
    pub envelope_low: Curves,
    pub envelope_high: Curves,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Single {
    pub curves: Curves,
    /// The noise's analytic 1σ at `envelope_t` (empty without noise).
    pub envelope_t: Vec<f64>,
    pub envelope: Series6,
    /// The noiseless path ∓ 1σ as plot-faithful curves (with noise only):
    /// where the sample path should stay about two thirds of the time.
    pub band: Option<Band>,
    #[serde(rename = "final")]
    pub at_end: Nav,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Output {
    Single(Box<Single>),
    MonteCarlo(Box<Stats>),
}

/// One compared scheme's errors at T, and their horizontal (x–z) norms.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Compared {
    pub rotation: crate::rotation::Scheme,
    #[serde(rename = "final")]
    pub at_end: Nav,
    pub horizontal: Horizontal,
}

/// What `rotmod simulate` prints: the main result and, when asked, the comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    #[serde(flatten)]
    pub result: Output,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub comparison: Option<Vec<Compared>>,
}

/// Called with (samples done, samples in all); returning true cancels.
pub type Progress<'a> = &'a mut dyn FnMut(f64, f64) -> bool;

fn cancelled() -> Error {
    Error::field("simulation", "cancelled".into())
}

/// One run, decimated for plotting.
pub fn single(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    progress: Progress,
) -> Result<Single, Error> {
    let total = plan.steps as f64;
    let mut dec = Decimator::new(plan.steps, sim.points);
    let mut cancel = |k: u64| progress(k as f64, total);
    // A noisy run also integrates its noiseless path, in the same loop, for
    // the band.
    let (end, path) = if sim.noise.is_zero() {
        let end = sim::run(scn, sim, plan, sim.seed, &mut dec, &mut cancel);
        (end, None)
    } else {
        let mut path = Decimator::new(plan.steps, sim.points);
        let end = sim::run_split(scn, sim, plan, sim.seed, &mut dec, &mut path, &mut cancel);
        (end, Some(path.finish()))
    };
    let end = end.ok_or_else(cancelled)?;
    let (envelope_t, envelope, band) = match path {
        None => (vec![], Series6::from_rows(&[]), None),
        Some(path) => {
            let n = sim.points.min(1000);
            let t = grid_times(plan, n, scn.duration);
            let rows = sim::envelope(scn, sim, plan, n);
            // ±1σ about the noiseless path, decimated like the sample path.
            let low = along(&path, &t, &|j, c| -rows[j][c]);
            let high = along(&path, &t, &|j, c| rows[j][c]);
            (t, Series6::from_rows(&rows), Some(Band { low, high }))
        }
    };
    Ok(Single {
        curves: dec.finish(),
        envelope_t,
        envelope,
        band,
        at_end: end,
    })
}

/// Runs `first..first + count`, each sampled on the grid: the values
/// (run-major, then grid point, then the six components) and each V(T), S(T).
pub fn runs(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    first: usize,
    count: usize,
    progress: Progress,
) -> Result<(Vec<f64>, Vec<Nav>), Error> {
    // The model is linear in the noise: integrate the noiseless path once
    // and, per run, only the noise (`Scenario::noise_only`), which skips the
    // deterministic δA; a run is their sum.
    let steps = plan.steps as f64;
    let total = steps * (count + 1) as f64;
    let mut det = Grid::new(plan.steps, sim.points);
    let quiet = Simulation {
        noise: Default::default(),
        ..sim.clone()
    };
    let det_end = sim::run(scn, &quiet, plan, 0, &mut det, &mut |k| {
        progress(k as f64, total)
    })
    .ok_or_else(cancelled)?;
    let noise_scn = scn.noise_only();
    let mut values = Vec::with_capacity(count * sim.points * 6);
    let mut finals = Vec::with_capacity(count);
    for r in 0..count {
        let mut g = Grid::new(plan.steps, sim.points);
        let done = (r + 1) as f64 * steps;
        let end = sim::run(
            &noise_scn,
            sim,
            plan,
            sim::run_seed(sim.seed, first + r),
            &mut g,
            &mut |k| progress(done + k as f64, total),
        )
        .ok_or_else(cancelled)?;
        for (noise, base) in g.values.iter().zip(&det.values) {
            values.extend(noise.iter().zip(base).map(|(n, b)| n + b));
        }
        finals.push(Nav {
            velocity: end.velocity + det_end.velocity,
            position: end.position + det_end.position,
        });
        if progress(done + steps, total) {
            return Err(cancelled());
        }
    }
    Ok((values, finals))
}

/// The grid's times (the same for every run).
pub fn grid_times(plan: &Plan, points: usize, duration: f64) -> Vec<f64> {
    (0..points)
        .map(|j| {
            let k = (j as u128 * plan.steps as u128 / (points as u128 - 1)) as u64;
            if k == plan.steps {
                duration
            } else {
                k as f64 * plan.dt
            }
        })
        .collect()
}

/// The statistics of `runs`' output: runs the noiseless path once more (at
/// the grid and decimated), propagates the analytic envelope, and builds the
/// grid statistics and their plot-faithful curves.
pub fn summarise(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    values: &[f64],
    finals: Vec<Nav>,
) -> Stats {
    let envelope = sim::envelope(scn, sim, plan, sim.points);
    let t = grid_times(plan, sim.points, scn.duration);
    let quiet = Simulation {
        noise: Default::default(),
        ..sim.clone()
    };
    let (mut grid, mut dec) = (
        Grid::new(plan.steps, sim.points),
        Decimator::new(plan.steps, sim.points),
    );
    // Cannot be cancelled (the closure never asks), so it always ends.
    let _ = sim::run(
        scn,
        &quiet,
        plan,
        0,
        &mut sim::Both(&mut grid, &mut dec),
        &mut |_| false,
    );
    let mut st = statistics(t, values, finals, sim.points, &envelope);
    st.curves = faithful(&st, &grid.values, &dec.finish());
    st
}

/// The decimated path moved at each of its times by `offset(j, c)`, a
/// slowly varying quantity known at the grid times `t` (≥ 2 of them;
/// component c: V x, y, z, S x, y, z), interpolated linearly in between.
fn along(path: &Curves, t: &[f64], offset: &dyn Fn(usize, usize) -> f64) -> Curves {
    let curve = |c: usize, p: &Curve| {
        let v =
            p.t.iter()
                .zip(&p.v)
                .map(|(&x, &v)| {
                    // The grid bucket holding x (grid times ascend from 0 to T).
                    let j = t.partition_point(|&g| g <= x).clamp(1, t.len() - 1) - 1;
                    let span = t[j + 1] - t[j];
                    let f = if span > 0.0 {
                        ((x - t[j]) / span).clamp(0.0, 1.0)
                    } else {
                        0.0
                    };
                    v + offset(j, c) + f * (offset(j + 1, c) - offset(j, c))
                })
                .collect();
        Curve { t: p.t.clone(), v }
    };
    Curves {
        velocity: std::array::from_fn(|a| curve(a, &path.velocity[a])),
        position: std::array::from_fn(|a| curve(3 + a, &path.position[a])),
    }
}

/// `Faithful` from the grid statistics, the noiseless path at the grid and
/// the decimated noiseless path.
fn faithful(st: &Stats, det: &[[f64; 6]], path: &Curves) -> Faithful {
    let shifted = |stat: &Series6, sigma: f64| {
        along(path, &st.t, &|j, c| {
            stat.column(c)[j] + sigma * st.envelope.column(c)[j] - det[j][c]
        })
    };
    Faithful {
        mean: shifted(&st.mean, 0.0),
        p05: shifted(&st.p05, 0.0),
        p95: shifted(&st.p95, 0.0),
        envelope_low: shifted(&st.mean, -1.0),
        envelope_high: shifted(&st.mean, 1.0),
    }
}

/// Mean, sample standard deviation and the 5 / 95 % quantiles (linear
/// interpolation between order statistics) per grid point and component;
/// the plot-faithful curves are left empty (`summarise` fills them).
pub fn statistics(
    t: Vec<f64>,
    values: &[f64],
    finals: Vec<Nav>,
    points: usize,
    envelope: &[[f64; 6]],
) -> Stats {
    let runs = finals.len();
    let (mut mean, mut std, mut p05, mut p95) = (
        vec![[0.0; 6]; points],
        vec![[0.0; 6]; points],
        vec![[0.0; 6]; points],
        vec![[0.0; 6]; points],
    );
    let mut column = Vec::with_capacity(runs);
    for j in 0..points {
        for c in 0..6 {
            column.clear();
            column.extend((0..runs).map(|r| values[(r * points + j) * 6 + c]));
            let m = column.iter().sum::<f64>() / runs as f64;
            let var = if runs > 1 {
                column.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (runs - 1) as f64
            } else {
                0.0
            };
            column.sort_by(|a, b| a.total_cmp(b));
            let q = |p: f64| {
                let h = p * (runs - 1) as f64;
                let (lo, frac) = (h.floor() as usize, h - h.floor());
                column[lo] + frac * (column[(lo + 1).min(runs - 1)] - column[lo])
            };
            mean[j][c] = m;
            std[j][c] = var.sqrt();
            p05[j][c] = q(0.05);
            p95[j][c] = q(0.95);
        }
    }
    let spread = |f: fn(&Nav) -> nalgebra::Vector3<f64>| {
        let m = finals.iter().map(f).sum::<nalgebra::Vector3<f64>>() / runs as f64;
        let v = if runs > 1 {
            finals
                .iter()
                .map(|n| (f(n) - m).map(|x| x * x))
                .sum::<nalgebra::Vector3<f64>>()
                / (runs - 1) as f64
        } else {
            nalgebra::Vector3::zeros()
        };
        (m, v.map(f64::sqrt))
    };
    let (vm, vs) = spread(|n| n.velocity);
    let (sm, ss) = spread(|n| n.position);
    Stats {
        t,
        mean: Series6::from_rows(&mean),
        std: Series6::from_rows(&std),
        p05: Series6::from_rows(&p05),
        p95: Series6::from_rows(&p95),
        envelope: Series6::from_rows(envelope),
        at_end: Spread {
            mean: Nav {
                velocity: vm,
                position: sm,
            },
            std: Nav {
                velocity: vs,
                position: ss,
            },
        },
        distribution: finals,
        curves: Faithful::default(),
    }
}

/// `rotation` then each of `compare`, one run each with `seed`.
pub fn compare(
    scn: &Scenario,
    sim: &Simulation,
    progress: Progress,
) -> Result<Vec<Compared>, Error> {
    let mut out = Vec::with_capacity(sim.compare.len() + 1);
    let schemes: Vec<_> = std::iter::once(&sim.rotation)
        .chain(&sim.compare)
        .cloned()
        .collect();
    let n = schemes.len() as f64;
    for (i, rotation) in schemes.into_iter().enumerate() {
        let one = Simulation {
            rotation: rotation.clone(),
            runs: 1,
            compare: vec![],
            ..sim.clone()
        };
        let plan = one.plan(scn)?;
        let steps = plan.steps as f64;
        let end = sim::run(scn, &one, &plan, sim.seed, &mut sim::Discard, &mut |k| {
            progress(i as f64 * steps + k as f64, n * steps)
        })
        .ok_or_else(cancelled)?;
        out.push(Compared {
            rotation,
            horizontal: Horizontal::of(&end),
            at_end: end,
        });
    }
    Ok(out)
}

/// The whole simulation, checked first: one decimated run or Monte Carlo
/// statistics, and the scheme comparison when `compare` lists schemes.
pub fn simulate(scn: &Scenario, sim: &Simulation, progress: Progress) -> Result<Report, Error> {
    let result = simulate_main(scn, sim, progress)?;
    let comparison = if sim.compare.is_empty() {
        None
    } else {
        Some(compare(scn, sim, progress)?)
    };
    Ok(Report { result, comparison })
}

fn simulate_main(scn: &Scenario, sim: &Simulation, progress: Progress) -> Result<Output, Error> {
    let plan = sim.plan(scn)?;
    if sim.runs == 1 {
        return single(scn, sim, &plan, progress).map(|one| Output::Single(Box::new(one)));
    }
    let (values, finals) = runs(scn, sim, &plan, 0, sim.runs, progress)?;
    Ok(Output::MonteCarlo(Box::new(summarise(
        scn, sim, &plan, &values, finals,
    ))))
}

/// A scenario file with its `simulation` object (the scenario as for
/// `predict`; its `omega` is not used, the rotation scheme sets the motion).
pub fn parse(text: &str) -> Result<(Scenario, Simulation), Error> {
    let (scenario, sim) = Scenario::with_member(
        text,
        "simulation",
        "{\"sample_rate\": Hz, \"rotation\": {\"kind\": …}, …}",
    )?;
    let sim = crate::error::from_value::<Simulation>(sim, "simulation")?;
    Ok((scenario, sim))
}

/// CSV: one run as `quantity,axis,t,value` rows (each component has its own
/// decimated times); Monte Carlo as one row per grid time with the mean,
/// σ, 5 % and 95 % of each component and the analytic σ.
pub fn csv(report: &Report) -> String {
    let out = &report.result;
    use std::fmt::Write;
    let mut text = String::new();
    let names = [
        ("velocity", 'x'),
        ("velocity", 'y'),
        ("velocity", 'z'),
        ("position", 'x'),
        ("position", 'y'),
        ("position", 'z'),
    ];
    match out {
        Output::Single(one) => {
            text.push_str("quantity,axis,t_s,value_si\n");
            let curves = one.curves.velocity.iter().chain(one.curves.position.iter());
            for ((q, a), c) in names.iter().zip(curves) {
                for (t, v) in c.t.iter().zip(&c.v) {
                    let _ = writeln!(text, "{q},{a},{t},{v}");
                }
            }
        }
        Output::MonteCarlo(st) => {
            text.push_str("t_s");
            for (q, a) in names {
                for stat in ["mean", "std", "p05", "p95", "envelope"] {
                    let _ = write!(text, ",{q}_{a}_{stat}");
                }
            }
            text.push('\n');
            for (j, t) in st.t.iter().enumerate() {
                let _ = write!(text, "{t}");
                for c in 0..6 {
                    for s in [&st.mean, &st.std, &st.p05, &st.p95, &st.envelope] {
                        let _ = write!(text, ",{}", s.column(c)[j]);
                    }
                }
                text.push('\n');
            }
        }
    }
    if let Some(rows) = &report.comparison {
        text.push_str("\nscheme,velocity_horizontal,position_horizontal\n");
        for r in rows {
            let scheme = serde_json::to_string(&r.rotation)
                .unwrap_or_default()
                .replace('"', "\"\"");
            let _ = writeln!(
                text,
                "\"{scheme}\",{},{}",
                r.horizontal.velocity, r.horizontal.position
            );
        }
    }
    text
}
