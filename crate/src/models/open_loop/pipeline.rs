//! One long noiseless run on two cores (docs/open-loop.md §7): one thread
//! computes V's increments — the angles, δA, Δt·(δA_k + δA_{k+1})/2 —
//! (`Increments`), the other sums them in sample order and feeds the
//! sink (`Sums`), the two halves of the one-thread block loop costing
//! about the same. Batches of [`BATCH`] samples go from the first to the
//! second and back for reuse through channels. Every operation is the
//! one-thread run's on the same values, so the numbers are, to the bit.
//!
//! A split in time stretches instead (each thread a stretch) would have to
//! run every sample before its stretch to know V and S there exactly, and
//! a run without a sink costs 0.9 of one with the decimator: two threads
//! would gain 10 %.

use std::sync::mpsc;

use super::blocks::{Increments, Sums};
use crate::nav::Nav;
use crate::sim::sinks::Sink;

/// Runs shorter than this many samples stay on one thread: below it the
/// thread's start and the batches' hand-overs cost about what the split
/// saves.
pub const MIN_SAMPLES: u64 = 1 << 20;

/// Samples a batch: a hand-over that finds the other thread asleep is
/// slow on a virtual machine, so a batch is long enough to hide it (the
/// smaller batches tried were slower); the four in flight stay in the
/// third-level cache.
pub const BATCH: usize = 32_768;

/// Batches in flight: one being filled, one being summed, two waiting.
const IN_FLIGHT: usize = 4;

/// Axis i's increments in `inc[i][..len]`.
struct Batch {
    inc: [Vec<f64>; 3],
    len: usize,
}

/// `increments` on a second thread, `sums` on this one into `sink`;
/// `cancel` polled as on one thread. Returns V, S at T, or None if
/// cancelled.
pub(crate) fn run<S: Sink>(
    mut increments: Increments,
    mut sums: Sums,
    sink: &mut S,
    cancel: &mut dyn FnMut(u64) -> bool,
) -> Option<Nav> {
    std::thread::scope(|scope| {
        // Both ends are dropped when this closure returns (ended or
        // cancelled), before the scope waits for the thread, which then
        // finds its channel closed and stops.
        let (full, filled) = mpsc::sync_channel::<Batch>(IN_FLIGHT);
        let (empty, reuse) = mpsc::channel::<Batch>();
        for _ in 0..IN_FLIGHT {
            let inc = std::array::from_fn(|_| vec![0.0; BATCH]);
            empty
                .send(Batch { inc, len: 0 })
                .expect("the receiver is here");
        }
        scope.spawn(move || {
            while let Ok(mut batch) = reuse.recv() {
                let [i0, i1, i2] = &mut batch.inc;
                batch.len = increments.fill([i0, i1, i2]);
                let last = batch.len == 0;
                if full.send(batch).is_err() || last {
                    return;
                }
            }
        });
        loop {
            let batch = filled.recv().expect("the thread sends until the end");
            let n = batch.len;
            if n == 0 {
                return Some(sums.nav());
            }
            let inc = [&batch.inc[0][..n], &batch.inc[1][..n], &batch.inc[2][..n]];
            if !sums.add(inc, sink, cancel) {
                return None;
            }
            // The thread may have stopped after its last batch.
            let _ = empty.send(batch);
        }
    })
}
