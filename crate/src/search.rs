//! One-dimensional searches shared by the prediction and the sizing answers:
//! the maximum of a unimodal function (golden section), a crossing between
//! two points (bisection to rounding), and the first crossing of a budget
//! along a path that ripples (a stride-or-step walk; `models::open_loop::sizing`).

/// Golden-section steps for a peak that decides a crossing: the bracket
/// shrinks by 0.618^60 ≈ 3e-13.
const PEAK_STEPS: usize = 60;

/// The maximum of `f` on [a, b], assumed unimodal there, by `steps`
/// golden-section narrowings: (x, f(x)) at the best point evaluated.
pub fn golden_max(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, steps: usize) -> (f64, f64) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..steps {
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(x1);
        }
    }
    if f1 < f2 {
        (x2, f2)
    } else {
        (x1, f1)
    }
}

/// Samples per window in [`window_max`]; the local peaks among them are then refined.
pub const WINDOW_SAMPLES: usize = 48;
/// Golden-section steps refining a sampled peak: a bracket of 2/48 of a
/// rotation period shrinks by 0.618^36 ≈ 3e-8, so the peak's value is off
/// by ~1e-14 relative.
const REFINE_STEPS: usize = 36;
/// Local sampled peaks within this fraction of the samples' range
/// (highest − lowest) of the highest are refined: with 48 samples a period
/// a sampled peak is within 0.9 % of the ripple's amplitude of its true
/// height (terms at 2ω turn by π/12 between samples).
const CANDIDATE: f64 = 0.02;

/// The maximum of `f` ≥ 0 over samples `ts` (ascending, values `ys`): the
/// highest sample, raised where a local peak near it is refined by golden
/// section between its neighbours. (t, value); a window that is zero
/// throughout (a channel nothing drives) is flat, and its peak is 0.
pub fn refine_max(f: &dyn Fn(f64) -> f64, ts: &[f64], ys: &[f64]) -> (f64, f64) {
    let n = ys.len() - 1;
    let (mut arg, mut best) = (ts[0], ys[0]);
    for (t, y) in ts.iter().zip(ys) {
        if *y > best {
            (arg, best) = (*t, *y);
        }
    }
    if best == 0.0 {
        return (arg, 0.0);
    }
    let top = best;
    // A comparison, not f64::min: that is a call in WASM.
    let low = ys.iter().fold(top, |m, &y| if y < m { y } else { m });
    for i in 0..=n {
        let left = i == 0 || ys[i] >= ys[i - 1];
        let right = i == n || ys[i] >= ys[i + 1];
        if left && right && ys[i] >= top - CANDIDATE * (top - low) {
            let (a, b) = (ts[i.saturating_sub(1)], ts[(i + 1).min(n)]);
            let (t, v) = golden_max(f, a, b, REFINE_STEPS);
            if v > best {
                (arg, best) = (t, v);
            }
        }
    }
    (arg, best)
}

/// `WINDOW_SAMPLES + 1` evenly spaced times of [lo, hi], both ends included.
pub fn window_times(lo: f64, hi: f64) -> Vec<f64> {
    let step = (hi - lo) / WINDOW_SAMPLES as f64;
    (0..=WINDOW_SAMPLES)
        .map(|i| {
            if i == WINDOW_SAMPLES {
                hi
            } else {
                lo + step * i as f64
            }
        })
        .collect()
}

/// The maximum of `f` ≥ 0 over the windows (sampled, local peaks refined):
/// (t, value).
pub fn window_max(f: &dyn Fn(f64) -> f64, windows: &[(f64, f64)]) -> (f64, f64) {
    let mut best = (windows.first().map_or(0.0, |w| w.0), 0.0);
    for &(lo, hi) in windows {
        let ts = window_times(lo, hi);
        let ys: Vec<f64> = ts.iter().map(|&t| f(t)).collect();
        let here = refine_max(f, &ts, &ys);
        if here.1 > best.1 {
            best = here;
        }
    }
    best
}

/// The crossing between `good` (excess ≤ 0) and `bad` (> 0), bisected to
/// rounding: the last good point, and the tag `excess` gives at the bad one.
pub fn bisect<T>(excess: &dyn Fn(f64) -> (f64, T), mut good: f64, mut bad: f64) -> (f64, T) {
    for _ in 0..200 {
        let mid = 0.5 * (good + bad);
        if mid == good || mid == bad {
            break;
        }
        if excess(mid).0 > 0.0 {
            bad = mid;
        } else {
            good = mid;
        }
    }
    (good, excess(bad).1)
}

/// The most evaluations one walk may take finely (a few tenths of a
/// second natively): beyond it the walk strides on regardless.
const MAX_FINE_STEPS: usize = 4_000_000;

/// Walks p from `start` (which meets the budget) toward `end` and returns
/// the boundary before the first point that does not, with the budget it
/// breaks; `None` if `end` is reached. `excess(p)` is error ÷ budget − 1
/// (> 0 breaks); `bound(p)` the same for an upper bound that varies
/// smoothly in p. Where the bound is below the budget at both ends and the
/// middle of a stride (0.2 % of |p|), the stride is safe. Elsewhere the
/// walk evaluates the error itself: `reach(p)`, called right after
/// `excess(p)` at a point that meets the budget, is the farthest point
/// toward `end` that is proven to meet it too (p when nothing is known);
/// the walk jumps there when that is more than `fine` (a sixteenth of the
/// fastest ripple) and steps by `fine` otherwise. The crossing is then
/// bisected to rounding.
pub fn first_crossing<T: Copy>(
    excess: &dyn Fn(f64) -> (f64, T),
    bound: &dyn Fn(f64) -> f64,
    reach: &dyn Fn(f64) -> f64,
    start: f64,
    end: f64,
    fine: f64,
) -> Option<(f64, T)> {
    let dir = (end - start).signum();
    let clamp = |p: f64| if (end - p) * dir > 0.0 { p } else { end };
    let (mut p, mut fine_steps) = (start, 0usize);
    // The last two fine samples (point, excess), to catch a ripple peak
    // that crosses the budget between samples.
    let mut behind: Option<(f64, f64)> = None;
    // The excess at p, taken only when a fine step needs it (a stride
    // lands where the bound, hence the excess, is below the budget).
    let mut here: Option<f64> = None;
    while (end - p) * dir > 0.0 {
        let stride = 2e-3 * p.abs();
        if stride > fine {
            let next = clamp(p + dir * stride);
            if [p, 0.5 * (p + next), next].iter().all(|&x| bound(x) < 0.0) {
                p = next;
                here = None;
                behind = None;
                continue;
            }
        }
        let here_v = here.unwrap_or_else(|| excess(p).0);
        // A NaN proves nothing (an infinite reach is a budget nothing moves).
        let far = match reach(p) {
            x if x.is_nan() => p,
            x => clamp(x),
        };
        if (far - p) * dir > fine {
            p = far;
            here = None;
            behind = None;
            continue;
        }
        let step = if fine_steps < MAX_FINE_STEPS {
            fine
        } else {
            stride.max(fine)
        };
        fine_steps += 1;
        let next = clamp(p + dir * step);
        let e = excess(next).0;
        if e > 0.0 {
            return Some(bisect(excess, p, next));
        }
        if let Some((b, eb)) = behind {
            if here_v > eb && here_v >= e {
                // A local maximum near p: refine it; over the budget, the
                // crossing is on its rising side.
                let (top, et) = golden_max(&|x| excess(x).0, b, next, PEAK_STEPS);
                if et > 0.0 {
                    return Some(bisect(excess, b, top));
                }
            }
        }
        behind = Some((p, here_v));
        p = next;
        here = Some(e);
    }
    None
}
