//! Monte Carlo over seeded runs: mean, standard deviation and 5/95 % bands
//! of V(t), S(t) at the output grid, the distribution at T, and the
//! analytic 1σ envelope of the noise beside them (docs/open-loop.md §8).
//! Run r uses `run_seed(seed, r)`, so any split of the runs among workers
//! gives the same numbers. Units: SI.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::envelope::envelope;
use super::integrator::run;
use super::lanes::{noise_lanes, LANES};
use super::sinks::{Both, Curve, Decimated, Decimator, Grid};
use super::{parallel, run_seed, Control, OnProgress, Plan, Simulation};
use crate::error::Error;
use crate::model::nav::{Nav, Series};
use crate::scenario::Scenario;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spread {
    pub mean: Nav,
    pub std: Nav,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    pub t: Vec<f64>,
    pub mean: Series,
    pub std: Series,
    pub p05: Series,
    pub p95: Series,
    /// The analytic 1σ of the noise alone, at the same times.
    pub envelope: Series,
    pub r#final: Spread,
    /// V(T), S(T) of every run.
    pub distribution: Vec<Nav>,
    /// The same statistics as plot-faithful curves (see `DecimatedStats`).
    pub curves: DecimatedStats,
}

/// A band about a path: two curves at the path's times.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Band {
    pub low: Decimated,
    pub high: Decimated,
}

/// Monte Carlo curves that keep the oscillation: at grid times alone the
/// mean of a turning platform's V aliases (hundreds of turns, a few hundred
/// points). Every run is the shared noiseless path plus its noise, and the
/// noise statistics vary slowly; so each curve is the noiseless path,
/// decimated by min/max per bucket, plus the statistic's noise part (the
/// statistic minus the noiseless path at the grid times), interpolated
/// linearly to the path's times. The envelope curves are mean ± analytic 1σ.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct DecimatedStats {
    pub mean: Decimated,
    pub p05: Decimated,
    pub p95: Decimated,
    pub envelope_low: Decimated,
    pub envelope_high: Decimated,
}

/// Monte Carlo runs on the output grid: `values` run-major, then grid
/// point, then the six components (V x, y, z, S x, y, z); `finals` each
/// run's V(T), S(T). Several shares of the runs (workers) concatenate in
/// run order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Runs {
    pub values: Vec<f64>,
    pub finals: Vec<Nav>,
}

/// Numbers per run in `Runs::flat_finals`: V then S, x, y, z each.
pub const FINAL_WIDTH: usize = 6;

impl Runs {
    /// The finals as one flat array, `FINAL_WIDTH` numbers a run.
    pub fn flat_finals(&self) -> Vec<f64> {
        self.finals
            .iter()
            .flat_map(|n| (0..FINAL_WIDTH).map(|c| n.component(c)))
            .collect()
    }

    /// The runs of `sim` back from `values` and `flat_finals`, checking
    /// that there are as many as it has runs and grid points.
    pub fn from_flat(sim: &Simulation, values: Vec<f64>, finals: &[f64]) -> Result<Runs, Error> {
        let want = (sim.runs as u64)
            .checked_mul(sim.points as u64)
            .and_then(|n| n.checked_mul(FINAL_WIDTH as u64));
        if want != Some(values.len() as u64)
            || finals.len() as u64 != sim.runs as u64 * FINAL_WIDTH as u64
        {
            return Err(Error::field(
                "runs",
                format!(
                    "{} values and {} finals for {} runs × {} points; allowed: exactly runs × points × 6 and runs × 6",
                    values.len(),
                    finals.len(),
                    sim.runs,
                    sim.points
                ),
            ));
        }
        let finals = finals
            .chunks_exact(FINAL_WIDTH)
            .map(|c| Nav {
                velocity: Vector3::new(c[0], c[1], c[2]),
                position: Vector3::new(c[3], c[4], c[5]),
            })
            .collect();
        Ok(Runs { values, finals })
    }
}

impl Runs {
    /// Shares of the runs, in run order, as one.
    pub fn concat(parts: Vec<Runs>) -> Runs {
        let mut all = Runs::default();
        for p in parts {
            all.values.extend(p.values);
            all.finals.extend(p.finals);
        }
        all
    }
}

/// Every run of `sim`, shared over up to `threads` threads
/// (`parallel::split`); the same numbers whatever the count.
pub fn all_runs(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    threads: usize,
    progress: OnProgress,
) -> Result<Runs, Error> {
    let parts = parallel::split(sim.runs, threads, LANES, progress, |first, count, p| {
        runs(scn, sim, plan, first, count, p)
    })?;
    Ok(Runs::concat(parts))
}

/// Runs `first..first + count` (checked by `Simulation::check_share`),
/// each sampled on the grid.
pub fn runs(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    first: usize,
    count: usize,
    progress: OnProgress,
) -> Result<Runs, Error> {
    sim.check_share(first as u64, count as u64)?;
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
    let det_end = run(scn, &quiet, plan, 0, &mut det, &mut |k| {
        progress(k as f64, total) == Control::Cancel
    })
    .ok_or(Error::Cancelled)?;
    let noise_scn = scn.noise_only();
    let mut values = Vec::with_capacity(count * sim.points * 6);
    let mut finals = Vec::with_capacity(count);
    let mut keep = |grids: &[Grid], ends: &[Nav]| {
        for (g, end) in grids.iter().zip(ends) {
            for (noise, base) in g.values.iter().zip(&det.values) {
                values.extend(noise.iter().zip(base).map(|(n, b)| n + b));
            }
            finals.push(Nav {
                velocity: end.velocity + det_end.velocity,
                position: end.position + det_end.position,
            });
        }
    };
    // LANES runs a loop while that many are left, then one by one: a run's
    // numbers are the same either way (`lanes`).
    let mut r = 0;
    while r < count {
        let done = (r + 1) as f64 * steps;
        let n = if count - r >= LANES { LANES } else { 1 };
        // k samples of n lanes: n·k run-samples done.
        let mut cancel = |k: u64| progress(done + (n as u64 * k) as f64, total) == Control::Cancel;
        let seed = |l: usize| run_seed(sim.seed, first + r + l);
        if n == LANES {
            let mut grids = std::array::from_fn(|_| Grid::new(plan.steps, sim.points));
            let seeds = std::array::from_fn(seed);
            let ends = noise_lanes::<LANES>(&noise_scn, sim, plan, seeds, &mut grids, &mut cancel)
                .ok_or(Error::Cancelled)?;
            keep(&grids, &ends);
        } else {
            let mut grids = [Grid::new(plan.steps, sim.points)];
            let ends = noise_lanes::<1>(&noise_scn, sim, plan, [seed(0)], &mut grids, &mut cancel)
                .ok_or(Error::Cancelled)?;
            keep(&grids, &ends);
        }
        r += n;
        if progress(r as f64 * steps + steps, total) == Control::Cancel {
            return Err(Error::Cancelled);
        }
    }
    Ok(Runs { values, finals })
}

/// The mean and the sample standard deviation of `xs` (n ≥ 1; 0 for one),
/// the mean shifted by the first value: identical values (no noise) give
/// themselves and a spread of exactly 0, not rounding's 1e-17.
pub(crate) fn mean_std(xs: &[f64]) -> (f64, f64) {
    let n = xs.len();
    let x0 = xs[0];
    let m = x0 + xs.iter().map(|x| x - x0).sum::<f64>() / n as f64;
    let var = if n > 1 {
        xs.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1) as f64
    } else {
        0.0
    };
    (m, var.sqrt())
}

/// The `p` quantile of `sorted` (ascending, n ≥ 1), interpolated linearly
/// between order statistics.
pub(crate) fn quantile(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    let h = p * (n - 1) as f64;
    let (lo, frac) = (h.floor() as usize, h - h.floor());
    sorted[lo] + frac * (sorted[(lo + 1).min(n - 1)] - sorted[lo])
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
pub fn summarise(scn: &Scenario, sim: &Simulation, plan: &Plan, runs: Runs) -> Stats {
    let Runs { values, finals } = runs;
    let envelope = envelope(scn, sim, plan, sim.points);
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
    let _ = run(
        scn,
        &quiet,
        plan,
        0,
        &mut Both(&mut grid, &mut dec),
        &mut |_| false,
    );
    let mut st = statistics(t, &values, finals, sim.points, &envelope);
    st.curves = decimated_stats(&st, &grid.values, &dec.finish());
    st
}

/// A decimated curve moved at each of its times by `offset(j)`, a slowly
/// varying quantity known at the grid times `t` (≥ 2 of them), interpolated
/// linearly in between.
pub(crate) fn shifted(path: &Curve, t: &[f64], offset: &dyn Fn(usize) -> f64) -> Curve {
    let v = path
        .t
        .iter()
        .zip(&path.v)
        .map(|(&x, &v)| {
            // The grid bucket holding x (grid times ascend from 0 to T).
            let j = t.partition_point(|&g| g <= x).clamp(1, t.len() - 1) - 1;
            let span = t[j + 1] - t[j];
            let f = if span > 0.0 {
                ((x - t[j]) / span).clamp(0.0, 1.0)
            } else {
                0.0
            };
            v + offset(j) + f * (offset(j + 1) - offset(j))
        })
        .collect();
    Curve {
        t: path.t.clone(),
        v,
    }
}

/// The decimated path, component c (V x, y, z, S x, y, z) moved by
/// `offset(j, c)` as [`shifted`] moves one curve.
pub(crate) fn along(
    path: &Decimated,
    t: &[f64],
    offset: &dyn Fn(usize, usize) -> f64,
) -> Decimated {
    let curve = |c: usize| shifted(path.component(c), t, &|j| offset(j, c));
    Decimated {
        velocity: std::array::from_fn(curve),
        position: std::array::from_fn(|a| curve(3 + a)),
    }
}

/// `DecimatedStats` from the grid statistics, the noiseless path at the grid and
/// the decimated noiseless path.
fn decimated_stats(st: &Stats, det: &[[f64; 6]], path: &Decimated) -> DecimatedStats {
    let shifted = |stat: &Series, sigma: f64| {
        along(path, &st.t, &|j, c| {
            stat.column(c)[j] + sigma * st.envelope.column(c)[j] - det[j][c]
        })
    };
    DecimatedStats {
        mean: shifted(&st.mean, 0.0),
        p05: shifted(&st.p05, 0.0),
        p95: shifted(&st.p95, 0.0),
        envelope_low: shifted(&st.mean, -1.0),
        envelope_high: shifted(&st.mean, 1.0),
    }
}

/// Per grid point and component: the runs' mean, σ and 5 / 95 % quantiles.
pub(crate) struct Columns<const W: usize> {
    pub mean: Vec<[f64; W]>,
    pub std: Vec<[f64; W]>,
    pub p05: Vec<[f64; W]>,
    pub p95: Vec<[f64; W]>,
}

/// [`Columns`] of `values` (run-major, then grid point, then W components)
/// for `runs` runs: [`mean_std`] and [`quantile`] of each column.
pub(crate) fn columns<const W: usize>(values: &[f64], runs: usize, points: usize) -> Columns<W> {
    let mut out = Columns {
        mean: vec![[0.0; W]; points],
        std: vec![[0.0; W]; points],
        p05: vec![[0.0; W]; points],
        p95: vec![[0.0; W]; points],
    };
    let mut column = Vec::with_capacity(runs);
    for j in 0..points {
        for c in 0..W {
            column.clear();
            column.extend((0..runs).map(|r| values[(r * points + j) * W + c]));
            let (m, sd) = mean_std(&column);
            column.sort_by(|a, b| a.total_cmp(b));
            out.mean[j][c] = m;
            out.std[j][c] = sd;
            out.p05[j][c] = quantile(&column, 0.05);
            out.p95[j][c] = quantile(&column, 0.95);
        }
    }
    out
}

/// The mean and σ per component of each run's final values ([`mean_std`]).
pub(crate) fn final_spread<const W: usize>(finals: &[[f64; W]]) -> ([f64; W], [f64; W]) {
    let mut column = Vec::with_capacity(finals.len());
    let (mut mean, mut std) = ([0.0; W], [0.0; W]);
    for c in 0..W {
        column.clear();
        column.extend(finals.iter().map(|f| f[c]));
        (mean[c], std[c]) = mean_std(&column);
    }
    (mean, std)
}

/// Mean (shifted by the first run, so that runs that agree have exactly
/// their value and no spread), sample standard deviation and the 5 / 95 % quantiles (linear
/// interpolation between order statistics) per grid point and component;
/// the plot-faithful curves are left empty (`summarise` fills them).
pub fn statistics(
    t: Vec<f64>,
    values: &[f64],
    finals: Vec<Nav>,
    points: usize,
    envelope: &[[f64; 6]],
) -> Stats {
    let cols = columns::<6>(values, finals.len(), points);
    let flat: Vec<[f64; 6]> = finals
        .iter()
        .map(|n| std::array::from_fn(|c| n.component(c)))
        .collect();
    let (m, sd) = final_spread(&flat);
    let nav = |x: [f64; 6]| Nav {
        velocity: Vector3::new(x[0], x[1], x[2]),
        position: Vector3::new(x[3], x[4], x[5]),
    };
    Stats {
        t,
        mean: Series::from_rows(&cols.mean),
        std: Series::from_rows(&cols.std),
        p05: Series::from_rows(&cols.p05),
        p95: Series::from_rows(&cols.p95),
        envelope: Series::from_rows(envelope),
        r#final: Spread {
            mean: nav(m),
            std: nav(sd),
        },
        distribution: finals,
        curves: DecimatedStats::default(),
    }
}
