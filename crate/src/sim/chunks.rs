//! One long noiseless run on several cores (docs/open-loop.md §7): the
//! samples cut into time stretches, each on a thread of its own, the
//! numbers those of the run on one thread to the bit.
//!
//! A stretch starts at a sample where the angle recurrence is recomputed
//! exactly from the profile (`Angles::from_resync`), so its angles are
//! the whole run's; the state there (V, S) comes from running the samples
//! before it with no sink, the same operations in the same order, so its
//! numbers are too. The stretches' decimations are joined in time order
//! ([`Decimator::join`]), the bucket two of them share merged.
//!
//! A run without sinks costs about half of one feeding the decimator
//! (measured: 0.13 against 0.26 s for the Table 2 case at 2 kHz, callgrind
//! 0.69 of the instructions), so thread i, which first runs the i earlier
//! stretches without sinks, gets a shorter stretch: with r = 1/2 the
//! stretch lengths x_i = x_0 − r·Σ_{j<i} x_j keep every thread equally
//! busy, and two cores run the whole in 1/(2 − r) = 2/3 of the time.
//! Noisy runs are not split: their streams would have to be drawn again
//! up to each stretch, the greater part of a noisy sample's cost.

use super::angles::Angles;
use super::integrator::{run_from, Start};
use super::sinks::{Decimated, Decimator, Discard};
use super::{parallel, Control, OnProgress, Plan, Simulation};
use crate::error::Error;
use crate::model::nav::Nav;
use crate::scenario::Scenario;

/// The cost of a sample without sinks, as a fraction of one with the
/// decimator (the module doc's measurement).
const BARE: f64 = 0.5;

/// Runs shorter than this many samples stay on one thread: below it the
/// threads' start costs about what the split saves.
pub const MIN_SAMPLES: u64 = 1 << 20;

/// How many stretches a noiseless run of `plan` is cut into on `threads`.
pub fn stretches(sim: &Simulation, plan: &Plan, threads: usize) -> usize {
    if !sim.noise.is_zero() || plan.steps < MIN_SAMPLES || cfg!(target_arch = "wasm32") {
        1
    } else {
        threads.clamp(1, 8)
    }
}

/// The first samples of `n` stretches of `plan` (the first 0), balanced as
/// the module doc says and moved to the next exact recomputation of the
/// angles; fewer where stretches would be empty.
fn starts(plan: &Plan, n: usize) -> Vec<u64> {
    let mut x = vec![1.0];
    for _ in 1..n {
        let before: f64 = x.iter().sum();
        x.push(1.0 - BARE * before);
    }
    let whole: f64 = x.iter().sum();
    let mut out = vec![0];
    let mut at = 0.0;
    for xi in &x[..n - 1] {
        at += xi / whole;
        let want = (at * plan.steps as f64) as u64;
        let (_, k) = Angles::from_resync(&plan.profile, plan.dt, want);
        if k > *out.last().unwrap() && k < plan.steps {
            out.push(k);
        }
    }
    out
}

/// The noiseless run of `sim` (its noise zero) in `n` stretches on up to
/// `threads` threads: its decimated curves and V, S at T, the numbers of
/// the run on one thread to the bit.
pub fn run(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    n: usize,
    threads: usize,
    progress: OnProgress,
) -> Result<(Decimated, Nav), Error> {
    let starts = starts(plan, n.max(1));
    let ends: Vec<u64> = starts[1..].iter().copied().chain([plan.steps]).collect();
    let parts = parallel::split(starts.len(), threads, 1, progress, |first, count, p| {
        (first..first + count)
            .map(|i| stretch(scn, sim, plan, starts[i], ends[i], p))
            .collect::<Result<Vec<_>, Error>>()
    })?;
    let mut parts = parts.into_iter().flatten();
    let (mut dec, mut end) = parts.next().expect("one stretch at least");
    for (later, e) in parts {
        dec = dec.join(later);
        end = e;
    }
    Ok((dec.finish(), end))
}

/// Samples `from..=to`: the state at `from` by a run without sinks, then
/// the stretch into its own decimator; progress counts both.
fn stretch(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    from: u64,
    to: u64,
    progress: OnProgress,
) -> Result<(Decimator, Nav), Error> {
    let total = from as f64 * BARE + (to - from) as f64;
    // The state at `from` (the run's start for the first stretch), and a
    // decimator for the samples after it.
    let (state, mut dec) = if from == 0 {
        (Nav::default(), Decimator::new(plan.steps, sim.points))
    } else {
        let state = run_from(
            scn,
            sim,
            plan,
            sim.seed,
            Start::default(),
            from,
            &mut Discard,
            &mut Discard,
            &mut |k| progress(k as f64 * BARE, total) == Control::Cancel,
        )
        .ok_or(Error::Cancelled)?;
        (state, Decimator::from(plan.steps, sim.points, from + 1))
    };
    let done = from as f64 * BARE;
    let end = run_from(
        scn,
        sim,
        plan,
        sim.seed,
        Start { k: from, state },
        to,
        &mut dec,
        &mut Discard,
        &mut |k| progress(done + (k - from) as f64, total) == Control::Cancel,
    )
    .ok_or(Error::Cancelled)?;
    Ok((dec, end))
}
