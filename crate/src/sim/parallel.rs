//! Work split over threads: items `0..count` (Monte Carlo runs, compared
//! schemes) cut into contiguous shares, one scoped thread each, the
//! answers returned in share order. A share's numbers depend only on its
//! items (each run seeds its own streams from its index), so the merged
//! result is the same whatever the thread count.
//!
//! The caller's progress callback is not `Send`: the threads publish their
//! counts through atomics and the calling thread, which only waits, reports
//! their sum every [`TICK`] and passes a cancellation back to all of them.
//! On `wasm32` (no threads; the page uses workers instead) and for one
//! thread the work runs inline.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Duration;

use super::{Control, OnProgress};
use crate::error::Error;

/// How often the calling thread reports the shares' progress.
pub const TICK: Duration = Duration::from_millis(50);

/// Threads to use by default: every core the system offers.
pub fn available() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The shares of `0..count` among `threads` (at least one, at most one per
/// `grain` items): contiguous `(first, count)` pairs whose bounds are
/// multiples of `grain` except the last, so a lockstep loop of `grain`
/// lanes fills its lanes.
pub fn shares(count: usize, threads: usize, grain: usize) -> Vec<(usize, usize)> {
    let grain = grain.max(1);
    let units = count.div_ceil(grain);
    let n = threads.clamp(1, units.max(1));
    (0..n)
        .map(|i| {
            let a = (i * units / n * grain).min(count);
            let b = ((i + 1) * units / n * grain).min(count);
            (a, b - a)
        })
        .filter(|&(_, c)| c > 0)
        .collect()
}

/// `work(first, count, progress)` on each share of `0..count` (see
/// [`shares`]), on up to `threads` threads; the answers in share order,
/// or the first share's error in share order (a cancellation stops all).
pub fn split<T, F>(
    count: usize,
    threads: usize,
    grain: usize,
    progress: OnProgress,
    work: F,
) -> Result<Vec<T>, Error>
where
    T: Send,
    F: Fn(usize, usize, OnProgress) -> Result<T, Error> + Sync,
{
    let parts = shares(count, threads, grain);
    if parts.len() <= 1 || cfg!(target_arch = "wasm32") {
        return parts
            .into_iter()
            .map(|(first, n)| work(first, n, progress))
            .collect();
    }
    // Each share's (done, total) as f64 bits; total starts unknown.
    let counts: Vec<[AtomicU64; 2]> = parts
        .iter()
        .map(|_| [AtomicU64::new(0), AtomicU64::new(f64::INFINITY.to_bits())])
        .collect();
    let cancel = AtomicBool::new(false);
    let (tx, rx) = std::sync::mpsc::channel::<()>();
    std::thread::scope(|scope| {
        let handles: Vec<_> = parts
            .iter()
            .zip(&counts)
            .map(|(&(first, n), count)| {
                let (work, cancel, tx) = (&work, &cancel, tx.clone());
                scope.spawn(move || {
                    let mut report = |done: f64, total: f64| {
                        count[0].store(done.to_bits(), Ordering::Relaxed);
                        count[1].store(total.to_bits(), Ordering::Relaxed);
                        if cancel.load(Ordering::Relaxed) {
                            Control::Cancel
                        } else {
                            Control::Continue
                        }
                    };
                    let out = work(first, n, &mut report);
                    // The receiver outlives the scope; a failed send cannot happen.
                    let _ = tx.send(());
                    out
                })
            })
            .collect();
        drop(tx);
        let mut finished = 0;
        while finished < parts.len() {
            match rx.recv_timeout(TICK) {
                Ok(()) => finished += 1,
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {}
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => break,
            }
            let sum = |i: usize| {
                counts
                    .iter()
                    .map(|c| f64::from_bits(c[i].load(Ordering::Relaxed)))
                    .sum::<f64>()
            };
            if progress(sum(0), sum(1)) == Control::Cancel {
                cancel.store(true, Ordering::Relaxed);
            }
        }
        handles
            .into_iter()
            .map(|h| match h.join() {
                Ok(out) => out,
                // A share's panic is the library's bug: pass it on as one.
                Err(panic) => std::panic::resume_unwind(panic),
            })
            .collect()
    })
}

/// `f(item, progress)` for each of `items`, shared over up to `threads`
/// threads as [`split`] shares them; the answers in item order, each
/// item's progress a part of its share's.
pub fn map<T, R, F>(
    items: &[T],
    threads: usize,
    progress: OnProgress,
    f: F,
) -> Result<Vec<R>, Error>
where
    T: Sync,
    R: Send,
    F: Fn(&T, OnProgress) -> Result<R, Error> + Sync,
{
    let parts = split(items.len(), threads, 1, progress, |first, count, p| {
        items[first..first + count]
            .iter()
            .enumerate()
            .map(|(k, item)| {
                let mut share = |done: f64, total: f64| p(k as f64 + done / total, count as f64);
                f(item, &mut share)
            })
            .collect::<Result<Vec<_>, _>>()
    })?;
    Ok(parts.into_iter().flatten().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shares_cover_every_item_once_in_order_on_grain_bounds() {
        for count in [1, 3, 4, 5, 7, 8, 9, 100, 1001] {
            for threads in [1, 2, 3, 8, 2000] {
                let s = shares(count, threads, 4);
                assert!(!s.is_empty() && s.len() <= threads);
                let mut next = 0;
                for (i, &(first, n)) in s.iter().enumerate() {
                    assert_eq!(first, next);
                    assert!(n > 0);
                    if i + 1 < s.len() {
                        assert_eq!((first + n) % 4, 0, "{count} {threads}");
                    }
                    next = first + n;
                }
                assert_eq!(next, count);
            }
        }
        // Balanced: two threads over 1000 runs take 500 each.
        assert_eq!(shares(1000, 2, 4), vec![(0, 500), (500, 500)]);
    }

    #[test]
    fn split_returns_the_shares_answers_in_order_and_sums_progress() {
        let mut last = (0.0, 0.0);
        let out = split(
            10,
            3,
            1,
            &mut |d, t| {
                last = (d, t);
                Control::Continue
            },
            |first, n, p| {
                for k in 0..n {
                    p(k as f64, n as f64);
                }
                p(n as f64, n as f64);
                Ok((first..first + n).collect::<Vec<_>>())
            },
        )
        .unwrap();
        assert_eq!(out.concat(), (0..10).collect::<Vec<_>>());
        // The last report is after every share finished: all done.
        assert_eq!(last, (10.0, 10.0));
    }

    #[test]
    fn a_cancel_reaches_every_share() {
        let out = split(4, 4, 1, &mut |_, _| Control::Cancel, |_, _, p| {
            // Each share waits until the caller's answer reaches it.
            for _ in 0..10_000 {
                if p(0.0, 1.0) == Control::Cancel {
                    return Err(Error::Cancelled);
                }
                std::thread::sleep(Duration::from_millis(1));
            }
            Ok(())
        });
        assert!(matches!(out, Err(Error::Cancelled)));
    }
}
