//! The peak of an error over the whole mission [0, T], from one period.
//!
//! On a platform turning at a constant rate (period P = 2π/|ω|), the error
//! integrand is δA(t) = r + q(t) with q P-periodic and zero-mean
//! (docs/open-loop.md §4), so with V(0) = S(0) = 0 and t = θ + kP,
//! θ ∈ [0, P), k a whole number:
//!
//! ```text
//! V(θ + kP) = V(θ) + r·kP
//! S(θ + kP) = S(θ) + r·(kPθ + k²P²/2) + d·kP,   d = S(P)/P − r·P/2
//! ```
//!
//! exactly (r = V(P)/P). Every value of the mission is one period's exact
//! value carried by a polynomial in k, so the peak of any error q(V, S)
//! over [0, T] is the peak over the phases θ of the peak over k at that
//! phase. Over k the carried values are smooth (no ripple): a few samples
//! and a golden-section refinement find it; over θ the ripple is one
//! period's, sampled and refined as `search::refine_max` does.
//!
//! On a fixed platform (ω = 0) δA is constant: V = δA·t, S = δA·t²/2, and
//! every norm (and sum of norms) of them grows with t: the peak is at T.
//! Units: SI (s, m/s, m).

use nalgebra::Vector3;

use crate::nav::Nav;
use crate::search::{golden_max, refine_max, window_times};

/// Samples of k at one phase; with no ripple in k, the local peaks among
/// them are the true ones' neighbourhoods.
const K_SAMPLES: usize = 32;
/// Golden steps on k: the bracket (2/32 of the mission) shrinks by
/// 0.618^50 ≈ 4e-11 of it, well under one period for any accepted input.
const K_STEPS: usize = 50;

/// The most parts a mission adds up (the sizing's bias answer needs two:
/// the other errors and a unit bias's).
const MAX_PARTS: usize = 2;

/// The error sources of one mission: each a function of t, with the
/// secular rates that carry one period's values to any other.
pub struct Mission<'a> {
    parts: Vec<Part<'a>>,
    period: Option<f64>,
    duration: f64,
}

struct Part<'a> {
    at: &'a dyn Fn(f64) -> Nav,
    r: Vector3<f64>,
    d: Vector3<f64>,
}

impl<'a> Mission<'a> {
    /// `parts`: the error of each part at t (for one or several scenarios
    /// turning at the same rate); `period` `None` on a fixed platform.
    pub fn new(parts: &[&'a dyn Fn(f64) -> Nav], period: Option<f64>, duration: f64) -> Self {
        assert!(parts.len() <= MAX_PARTS, "at most {MAX_PARTS} parts");
        let parts = parts
            .iter()
            .map(|&at| match period {
                Some(p) => {
                    let one = at(p);
                    let r = one.velocity / p;
                    Part {
                        at,
                        r,
                        d: one.position / p - r * (0.5 * p),
                    }
                }
                None => Part {
                    at,
                    r: Vector3::zeros(),
                    d: Vector3::zeros(),
                },
            })
            .collect();
        Mission {
            parts,
            period,
            duration,
        }
    }

    /// The largest value of `q` (≥ 0, continuous in t) over [0, T], given
    /// the parts' errors at t: (t, value).
    pub fn peak(&self, q: &dyn Fn(&[Nav]) -> f64) -> (f64, f64) {
        let t_end = self.duration;
        let Some(p) = self.period.filter(|&p| p < t_end) else {
            return match self.period {
                // Within one period: every t is a phase of its own.
                Some(_) => {
                    let f = |t: f64| q(&self.navs(t));
                    let ts = window_times(0.0, t_end);
                    let ys: Vec<f64> = ts.iter().map(|&t| f(t)).collect();
                    refine_max(&f, &ts, &ys)
                }
                None => (t_end, q(&self.navs(t_end))),
            };
        };
        // Phases θ ≤ T − nP reach k = n, the later ones n − 1: two windows,
        // on each of which the peak over k is continuous in θ.
        let n = (t_end / p).floor();
        let split = (t_end - n * p).clamp(0.0, p);
        let mut best = (0.0, 0.0);
        for (lo, hi, k_max) in [(0.0, split, n), (split, p, n - 1.0)] {
            if hi <= lo || k_max < 0.0 {
                continue;
            }
            let at_phase = |theta: f64| self.over_k(q, theta, p, k_max);
            let f = |theta: f64| at_phase(theta).1;
            let ts = window_times(lo, hi);
            let ys: Vec<f64> = ts.iter().map(|&t| f(t)).collect();
            let (theta, v) = refine_max(&f, &ts, &ys);
            if v > best.1 {
                best = (at_phase(theta).0, v);
            }
        }
        best
    }

    fn navs(&self, t: f64) -> Vec<Nav> {
        self.parts.iter().map(|part| (part.at)(t)).collect()
    }

    /// The peak over whole k ∈ [0, k_max] at phase θ: (t, value).
    fn over_k(&self, q: &dyn Fn(&[Nav]) -> f64, theta: f64, p: f64, k_max: f64) -> (f64, f64) {
        let base = self.navs(theta);
        let carried = |k: f64| -> f64 {
            let mut navs = [Nav::default(); MAX_PARTS];
            for ((out, part), n) in navs.iter_mut().zip(&self.parts).zip(&base) {
                let kp = k * p;
                *out = Nav {
                    velocity: n.velocity + part.r * kp,
                    position: n.position + part.r * (kp * theta + 0.5 * kp * kp) + part.d * kp,
                };
            }
            q(&navs[..self.parts.len()])
        };
        let whole = |k: f64| (theta + k * p, carried(k));
        if k_max <= K_SAMPLES as f64 {
            return (0..=k_max as usize).map(|k| whole(k as f64)).fold(
                (theta, f64::NEG_INFINITY),
                |a, b| if b.1 > a.1 { b } else { a },
            );
        }
        let ks: Vec<f64> = (0..=K_SAMPLES)
            .map(|i| (k_max * i as f64 / K_SAMPLES as f64).round())
            .collect();
        let ys: Vec<f64> = ks.iter().map(|&k| carried(k)).collect();
        let mut best = (theta, f64::NEG_INFINITY);
        for i in 0..=K_SAMPLES {
            // Strictly above its left neighbour: a flat run (a part that
            // does not grow) has its peak at its ends, already candidates.
            let left = i == 0 || ys[i] > ys[i - 1];
            let right = i == K_SAMPLES || ys[i] >= ys[i + 1];
            if !(left && right) {
                continue;
            }
            let mut k = ks[i];
            if i > 0 && i < K_SAMPLES {
                // An interior peak: refine over real k, then the whole k
                // either side of it.
                let (top, _) = golden_max(&carried, ks[i - 1], ks[i + 1], K_STEPS);
                let (lo, hi) = (top.floor(), top.ceil().min(k_max));
                k = if carried(hi) > carried(lo) { hi } else { lo };
            }
            let here = whole(k);
            if here.1 > best.1 {
                best = here;
            }
        }
        best
    }
}
