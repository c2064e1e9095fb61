//! Sizing on any linear error model: what an answer needs of a model
//! ([`Sizable`]) and the searches written once over it — the largest
//! bias, the band of rates, the first crossing of the budget. The INS
//! model's answers (docs/ins.md §8) are these searches on its exact
//! response; a new model sizes by implementing [`Sizable`]. Units: SI.
//!
//! - **Largest bias.** The horizontal errors are affine in the sized bias
//!   b ∈ ℝᵈ (d = 1, 2 or 3 components): with b = 0 the rest gives E(t),
//!   and each unit component adds U_j(t). A bias β·û meets the budget B
//!   while ‖E(t) + β·Σ û_j·U_j(t)‖ ≤ B at every t; at one t that bounds β
//!   by the larger root of a quadratic ([`largest`]). The worst direction
//!   û is the one whose bound, the least over the sampled times, is
//!   smallest — searched on a grid of directions (the two signs for d = 1,
//!   the circle for d = 2, the sphere for d = 3), then refined by pattern
//!   search; along it β is solved on the model's exact peaks by regula
//!   falsi (Illinois), so feeding the answer back puts its peak on the
//!   budget.
//! - **Rate band.** [`band`]: the rates in (0, cap] at all of which the
//!   budget holds, scanned on a [`Scan`]'s rates a decade over its decades
//!   below the cap (and the cap), the widest run of meeting rates taken
//!   and its ends bisected to the scan's tolerance; beside it the rate
//!   with the least error (golden section on a log scale).
//! - **First crossing.** [`crossing`]: within a step where the budget
//!   breaks, the last time it still holds, by bisection to the last bit.

use nalgebra::Vector2;

use super::Requirement;
use crate::nav::{Horizontal, Quantity};

/// What sizing needs of a linear error model on one platform motion and
/// mission [0, T]: its horizontal errors with the sized bias set (every
/// other error as given), sampled and at their exact peaks.
pub trait Sizable {
    /// The sized bias's components, 1 to 3.
    fn dim(&self) -> usize;
    /// The horizontal (velocity, position) error vectors (m/s, m) with the
    /// sized bias `b` (its [`Sizable::dim`] components) at t = 0 and at
    /// every sub-step of at most T/n: the same times for every `b`.
    fn sampled(&self, b: &[f64], n: usize) -> Vec<[Vector2<f64>; 2]>;
    /// The peaks over [0, T] of ‖velocity‖ and ‖position‖ with the sized
    /// bias `b`, as exactly as the model knows them.
    fn peaks(&self, b: &[f64]) -> Horizontal;
}

/// The largest bias that keeps the budget.
#[derive(Debug, Clone, PartialEq)]
pub enum Bias {
    /// The other errors alone (the bias at zero) already break the budget:
    /// their peaks, and the budget they break.
    Unreachable(Horizontal, Quantity),
    /// No bias of this kind moves the errors.
    Unmoved,
    /// β, the worst-direction bias of that magnitude (its components),
    /// and the budget that binds.
    Largest {
        magnitude: f64,
        bias: Vec<f64>,
        limited_by: Quantity,
    },
}

/// The largest β ≥ 0 with ‖e + β·u‖ ≤ budget (‖e‖ ≤ budget): the larger
/// root of ‖u‖²β² + 2(e·u)β + ‖e‖² − B² = 0; ∞ where u = 0.
pub fn largest(e: Vector2<f64>, u: Vector2<f64>, budget: f64) -> f64 {
    let (a, b, c) = (
        u.norm_squared(),
        e.dot(&u),
        e.norm_squared() - budget * budget,
    );
    if a == 0.0 {
        return f64::INFINITY;
    }
    let disc = (b * b - a * c).max(0.0);
    ((-b + disc.sqrt()) / a).max(0.0)
}

/// The budgets given, each with its quantity and index in a sample (0
/// the velocity, 1 the position).
pub fn budgets(req: &Requirement) -> Vec<(Quantity, f64, usize)> {
    [
        (Quantity::Velocity, req.velocity, 0),
        (Quantity::Position, req.position, 1),
    ]
    .into_iter()
    .filter_map(|(q, b, k)| b.map(|b| (q, b, k)))
    .collect()
}

/// The unit direction of `dim` components at the angles (azimuth, and
/// elevation for three): the sign for one, the circle for two, the
/// sphere for three.
fn direction(dim: usize, (a, e): (f64, f64)) -> Vec<f64> {
    match dim {
        1 => vec![crate::math::cos(a)],
        2 => vec![crate::math::cos(a), crate::math::sin(a)],
        _ => vec![
            crate::math::cos(e) * crate::math::cos(a),
            crate::math::sin(e),
            crate::math::cos(e) * crate::math::sin(a),
        ],
    }
}

/// The largest bias magnitude of `m`'s sized kind that keeps the budget
/// over [0, T], and its worst direction: the direction searched on `n`
/// sub-steps of the mission, β solved along it on the exact peaks.
pub fn largest_bias(m: &impl Sizable, req: &Requirement, n: usize) -> Bias {
    let dim = m.dim();
    let zero = vec![0.0; dim];
    let rest_peaks = m.peaks(&zero);
    let (ratio, q) = req.ratio_of(&rest_peaks);
    if ratio > 1.0 {
        return Bias::Unreachable(rest_peaks, q);
    }
    // The rest and each unit bias's response on the sampled times.
    let rest = m.sampled(&zero, n);
    let units: Vec<Vec<[Vector2<f64>; 2]>> = (0..dim)
        .map(|j| {
            let mut e = zero.clone();
            e[j] = 1.0;
            m.sampled(&e, n)
                .iter()
                .zip(&rest)
                .map(|(x, r)| [x[0] - r[0], x[1] - r[1]])
                .collect()
        })
        .collect();
    let budgets = budgets(req);
    // The bound on β in direction û: the least over times and budgets.
    let bound = |d: &[f64]| {
        let mut best = (f64::INFINITY, Quantity::Position);
        for &(q, budget, c) in &budgets {
            for (k, r) in rest.iter().enumerate() {
                let mut u = Vector2::zeros();
                for (j, dj) in d.iter().enumerate() {
                    u += units[j][k][c] * *dj;
                }
                let b = largest(r[c], u, budget);
                if b < best.0 {
                    best = (b, q);
                }
            }
        }
        best
    };
    // A grid of directions, then a local refinement of the best.
    let (na, ne) = match dim {
        1 => (2, 1),
        2 => (72, 1),
        _ => (36, 17),
    };
    let angle = |ia: f64, ie: f64| {
        (
            std::f64::consts::TAU * ia / na as f64,
            if ne > 1 {
                std::f64::consts::PI * (ie / (ne - 1) as f64 - 0.5)
            } else {
                0.0
            },
        )
    };
    let mut best = (f64::INFINITY, (0.0, 0.0));
    for ia in 0..na {
        for ie in 0..ne {
            let a = angle(ia as f64, ie as f64);
            let b = bound(&direction(dim, a)).0;
            if b < best.0 {
                best = (b, a);
            }
        }
    }
    if !best.0.is_finite() {
        return Bias::Unmoved;
    }
    let mut step = (
        std::f64::consts::TAU / na as f64,
        std::f64::consts::PI / 16.0,
    );
    let tries: &[(f64, f64)] = if ne > 1 {
        &[(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)]
    } else {
        &[(1.0, 0.0), (-1.0, 0.0)]
    };
    for _ in 0..30 {
        let (a, e) = best.1;
        let mut moved = false;
        for &(da, de) in tries {
            let at = (
                a + da * step.0,
                (e + de * step.1).clamp(-0.5 * std::f64::consts::PI, 0.5 * std::f64::consts::PI),
            );
            let b = bound(&direction(dim, at)).0;
            if b < best.0 {
                best = (b, at);
                moved = true;
            }
        }
        if !moved {
            step = (0.5 * step.0, 0.5 * step.1);
        }
    }
    let d = direction(dim, best.1);
    let along = |beta: f64| d.iter().map(|x| x * beta).collect::<Vec<f64>>();
    // β along û on the exact peaks: f(0) ≤ 0 and f(β_sampled) ≥ 0 (the
    // sampled times are some of the mission's); regula falsi (Illinois).
    let excess = |beta: f64| {
        let (r, q) = req.ratio_of(&m.peaks(&along(beta)));
        (r - 1.0, q)
    };
    let (mut lo, mut hi) = ((0.0, ratio - 1.0), (best.0, excess(best.0).0));
    let mut limited = bound(&d).1;
    for _ in 0..60 {
        if hi.1 <= 0.0 || hi.0 - lo.0 <= 1e-15 * hi.0 {
            break;
        }
        let x = hi.0 - hi.1 * (hi.0 - lo.0) / (hi.1 - lo.1);
        let x = if x > lo.0 && x < hi.0 {
            x
        } else {
            0.5 * (lo.0 + hi.0)
        };
        let (fx, q) = excess(x);
        if fx.abs() <= 1e-13 {
            lo = (x, fx);
            limited = q;
            break;
        }
        if fx > 0.0 {
            hi = (x, fx);
            lo.1 *= 0.5;
        } else {
            lo = (x, fx);
            limited = q;
            hi.1 *= 0.5;
        }
    }
    let beta = if hi.1 <= 0.0 { hi.0 } else { lo.0 };
    Bias::Largest {
        magnitude: beta,
        bias: along(beta),
        limited_by: limited,
    }
}

/// How finely a band of rates is searched.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scan {
    /// Rates a decade.
    pub per_decade: usize,
    /// Decades below the cap.
    pub decades: usize,
    /// The relative width an end is bisected to.
    pub tolerance: f64,
    /// Golden-section steps refining the best rate (0: the best scanned).
    pub refine: usize,
}

impl Scan {
    /// The fixed-error answers' scan: each meets-or-not is cheap.
    pub const FINE: Scan = Scan {
        per_decade: 24,
        decades: 4,
        tolerance: 1e-9,
        refine: 60,
    };

    /// The rates scanned below `cap`, slowest first, and the cap itself.
    pub fn rates(&self, cap: f64) -> Vec<f64> {
        let count = self.per_decade * self.decades;
        (0..=count)
            .map(|j| {
                if j == count {
                    cap
                } else {
                    cap * crate::math::powf(
                        10f64,
                        -(self.decades as f64) + j as f64 / self.per_decade as f64,
                    )
                }
            })
            .collect()
    }
}

/// One end of a band of rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum End {
    /// Bisected between the scanned rates: the last meeting rate and the
    /// first failing one just outside it (rad/s, magnitudes).
    Bisected { good: f64, bad: f64 },
    /// The scan's own end: its slowest rate below, the cap above.
    Scan(f64),
}

/// The scanned band of rates: the widest run of meeting rates and the
/// least error at T over the rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    /// [lower end, upper end], `None` when no scanned rate meets it.
    pub ends: Option<[End; 2]>,
    /// The rate with the least `at_t`, and that value.
    pub best: (f64, f64),
    /// The rates scanned.
    pub scanned: usize,
}

/// The band of rates in (0, `cap`] at all of which `meets` holds, and the
/// rate of least `at_t` (see the module's comment), searched as `scan`
/// says.
pub fn band(cap: f64, scan: &Scan, meets: impl Fn(f64) -> bool, at_t: impl Fn(f64) -> f64) -> Band {
    let rates = scan.rates(cap);
    let ok: Vec<bool> = rates.iter().map(|&w| meets(w)).collect();
    // The widest run of meeting rates (in rad/s).
    let mut run: Option<(usize, usize)> = None;
    let mut j = 0;
    while j < rates.len() {
        if ok[j] {
            let start = j;
            while j + 1 < rates.len() && ok[j + 1] {
                j += 1;
            }
            if run.is_none_or(|(a, b)| rates[j] - rates[start] > rates[b] - rates[a]) {
                run = Some((start, j));
            }
        }
        j += 1;
    }
    // (the last meeting rate, the first failing one) of a band's end.
    let edge = |good: f64, bad: f64| {
        let (mut good, mut bad) = (good, bad);
        for _ in 0..60 {
            let mid = 0.5 * (good + bad);
            if (bad - good).abs() <= scan.tolerance * good.abs().max(bad.abs()) {
                break;
            }
            if meets(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        End::Bisected { good, bad }
    };
    let ends = run.map(|(a, b)| {
        [
            if a > 0 {
                edge(rates[a], rates[a - 1])
            } else {
                End::Scan(rates[0])
            },
            if b + 1 < rates.len() {
                edge(rates[b], rates[b + 1])
            } else {
                End::Scan(cap)
            },
        ]
    });
    // The least error at T: the best scanned rate, refined by golden
    // section between its neighbours (on a log scale).
    let errs: Vec<f64> = rates.iter().map(|&w| at_t(w)).collect();
    let k = (0..rates.len())
        .min_by(|&a, &b| errs[a].total_cmp(&errs[b]))
        .unwrap_or(0);
    let (la, lb) = (
        crate::math::ln(rates[k.saturating_sub(1)]),
        crate::math::ln(rates[(k + 1).min(rates.len() - 1)]),
    );
    let (x, v) = if scan.refine == 0 {
        (0.0, -f64::INFINITY)
    } else {
        crate::search::golden_max(&|x: f64| -at_t(crate::math::exp(x)), la, lb, scan.refine)
    };
    let best = if -v < errs[k] {
        (crate::math::exp(x), -v)
    } else {
        (rates[k], errs[k])
    };
    Band {
        ends,
        best,
        scanned: rates.len(),
    }
}

/// The last time in [0, `dt`] of a step at which `broken` is still false
/// (it is false at 0 and true at `dt`), and the first at which it is
/// true, bisected until they are adjacent floats.
pub fn crossing(dt: f64, broken: impl Fn(f64) -> bool) -> (f64, f64) {
    let (mut good, mut bad) = (0.0, dt);
    for _ in 0..200 {
        let mid = 0.5 * (good + bad);
        if mid == good || mid == bad {
            break;
        }
        if broken(mid) {
            bad = mid;
        } else {
            good = mid;
        }
    }
    (good, bad)
}
