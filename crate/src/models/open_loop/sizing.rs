//! Sizing on the open-loop model (docs/open-loop.md §10): from a horizontal
//! error budget at T to the sensor bias, the rotation rate and the mission
//! time that meet it, on the exact closed form. Units: SI.
//!
//! "Meets" means the budget held over the whole mission [0, T]:
//! ‖(V_x, V_z)(t)‖ ≤ velocity budget and ‖(S_x, S_z)(t)‖ ≤ position budget
//! at every t ∈ [0, T], for whichever budgets are given (SI: m/s, m). Every
//! answer uses that one criterion ([`CRITERION`]), judged on the
//! peaks of `models::open_loop::mission`.
//!
//! - **Bias.** V and S are affine in K0, and the horizontal bias enters
//!   through M(t) = [[C, −S], [S, C]] (docs/open-loop.md §3: a scaled
//!   rotation), so a bias of magnitude β adds exactly β·‖M(t)‖ whatever its
//!   direction, aligned with the other errors' E(t) in the worst direction.
//!   The largest β with ‖E(t) + β·M(t)·b̂‖ ≤ B for every direction and every
//!   t is min_t (B − ‖E(t)‖)/‖M(t)‖ (Dinkelbach's iteration on the mission
//!   peak); the answer carries the worst-direction bias at the deciding
//!   time, so feeding it back to `predict` puts the peak exactly on the
//!   budget. b_y and everything else as given.
//! - **Rate.** The smallest ω* such that every rate in [ω*, cap] meets the
//!   budget (the errors ripple in ω, so "meets at ω" alone would not be a
//!   sizing answer). Walked down from the cap; if the cap fails, the limit
//!   ω → ∞ (terms at ω and 2ω average out; what stays is the unmodulated
//!   floor: scale factor and non-orthogonality on a horizontal specific
//!   force, the angle-sensor error term, growing with t so largest at T)
//!   says whether any rate could, and names the source that dominates it.
//! - **Mission time.** The largest T* such that every t ∈ [0, T*] meets the
//!   budget (the first crossing), fixed and rotating.
//!
//! Every boundary is found by a walk that strides where a smooth upper
//! bound of the error is under the budget (see `RippleBound`), elsewhere
//! jumps as far as the error's scaling in ω (the rate) or its slope (the
//! time) proves safe, steps by a sixteenth of the fastest ripple only where
//! neither reaches that far, then bisects to the crossing: the answers are
//! on the boundary, not safe over-estimates (docs/open-loop.md §10).

use nalgebra::Vector3;
use serde::Serialize;

use crate::models::open_loop::closed_form::{self, BySource, Source};
use crate::models::open_loop::mission::Mission;
use crate::models::open_loop::predict::Modulation;
use crate::models::open_loop::rounding;
use crate::nav::{horizontal, Horizontal, Nav, Quantity};
use crate::scenario::Scenario;
use crate::search::first_crossing;
use crate::sizing::{Pair, Requirement, TimeAnswer, CRITERION};

/// Errors that no answer can remove, with the source that dominates them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Floor {
    pub errors: Horizontal,
    /// The budget the floor breaks.
    pub quantity: Quantity,
    /// The largest single source of that quantity.
    pub source: Source,
    /// That source's own horizontal error (m/s or m).
    pub source_error: f64,
}

/// The largest horizontal bias magnitude, on one platform.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BiasAnswer {
    /// β (m/s²); `None` when no bias can break the budget (the bias leaves
    /// nothing at T, e.g. the velocity at whole periods).
    pub magnitude: Option<f64>,
    /// The worst-direction bias of that magnitude, b_y as given (m/s²).
    pub bias: Option<Vector3<f64>>,
    pub limited_by: Option<Quantity>,
    /// Set when the other errors alone already break the budget (no bias meets it).
    pub unreachable: Option<Floor>,
}

/// The smallest rotation rate meeting the budget for every rate up to the cap.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RateAnswer {
    /// ω* (rad/s, the scenario's sense of rotation); 0 when even a fixed
    /// platform meets the budget and every rate up to the cap does too.
    pub omega: Option<f64>,
    pub limited_by: Option<Quantity>,
    pub max_rate: f64,
    /// The errors' peaks over [0, T] at the cap.
    pub at_max_rate: Horizontal,
    /// The ω → ∞ limit: what rotation cannot remove.
    pub floor: Horizontal,
    /// Set when the floor itself breaks the budget: no rate will do.
    pub unreachable: Option<Floor>,
}

/// Everything `rotmod size` reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sizing {
    pub requirement: Requirement,
    /// What every answer holds the budget to ([`CRITERION`]).
    pub criterion: &'static str,
    /// The scenario's own errors at T.
    pub errors: Pair<Horizontal>,
    /// Their peaks over [0, T], which `meets` judges.
    pub peaks: Pair<Horizontal>,
    pub meets: Pair<bool>,
    pub bias: Pair<BiasAnswer>,
    pub rate: RateAnswer,
    pub duration: Pair<TimeAnswer>,
    /// The errors above that are not 0 but zero to rounding
    /// (`models::open_loop::rounding`), by key: `errors.rotating.velocity`,
    /// `peaks.fixed.position`, `rate.floor.position`, `rate.at_max_rate.velocity`.
    pub zero_to_rounding: Vec<String>,
}

/// The floor in `b` (the errors at one time) for the budget `quantity`,
/// or the one `b` breaks most when `None`.
fn floor_of(req: &Requirement, b: &BySource, quantity: Option<Quantity>) -> Floor {
    let total = b.total();
    let quantity = quantity.unwrap_or(req.ratio(&total).1);
    let (source, source_error) = b.dominant(quantity);
    Floor {
        errors: Horizontal::of(&total),
        quantity,
        source,
        source_error,
    }
}

/// A rate beyond which every term at ω and 2ω has averaged out to
/// rounding: the helpers take any ωT, and the terms fall as 1/(ωT).
fn limit_rate(t: f64) -> f64 {
    1e18 / t
}

/// The rotation period at `omega`; `None` on a fixed platform.
fn period(omega: f64) -> Option<f64> {
    (omega != 0.0).then(|| std::f64::consts::TAU / omega.abs())
}

/// The peaks over [0, T] of the horizontal velocity and position errors
/// of `s` turning at `omega` (`models::open_loop::mission`).
pub fn mission_peaks(s: &Scenario, omega: f64, t: f64) -> Horizontal {
    peaks_for(s, omega, t, (true, true))
}

/// The same for the quantities `wanted` (velocity, position) only; the
/// others are left 0.
fn peaks_for(s: &Scenario, omega: f64, t: f64, wanted: (bool, bool)) -> Horizontal {
    let at = |x: f64| closed_form::by_source_with(s, omega, x).total();
    let m = Mission::new(&[&at], period(omega), t);
    let peak = |on: bool, q: &dyn Fn(&Nav) -> f64| if on { m.peak(&|n| q(&n[0])).1 } else { 0.0 };
    Horizontal {
        velocity: peak(wanted.0, &|n| horizontal(&n.velocity)),
        position: peak(wanted.1, &|n| horizontal(&n.position)),
    }
}

/// Dinkelbach steps for the largest bias: each finds the time where the
/// bias of the last guess hurts most and solves there; they decrease to
/// the answer and stop when the guess holds the budget to rounding.
const BIAS_STEPS: usize = 60;

/// The largest worst-direction horizontal bias for which the budget holds
/// over [0, T] at `omega`, in every direction (module doc of `sizing`).
fn bias_answer(s: &Scenario, req: &Requirement, omega: f64) -> BiasAnswer {
    let t = s.duration;
    let mut others = s.clone();
    others.bias.x = 0.0;
    others.bias.z = 0.0;
    let mut unit = s.clone();
    unit.bias = Vector3::new(1.0, 0.0, 0.0);
    let rest = |x: f64| closed_form::by_source_with(&others, omega, x).total();
    let gain = |x: f64| closed_form::by_source_with(&unit, omega, x).bias;
    let mission = Mission::new(&[&rest, &gain], period(omega), t);
    let none = BiasAnswer {
        magnitude: None,
        bias: None,
        limited_by: None,
        unreachable: None,
    };
    let mut best: Option<(f64, Quantity, f64)> = None;
    for (q, budget) in [
        (Quantity::Velocity, req.velocity),
        (Quantity::Position, req.position),
    ] {
        let Some(budget) = budget else { continue };
        let part = |n: &Nav| *q.of(n);
        let (when, worst) = mission.peak(&|n| horizontal(&part(&n[0])));
        if worst > budget {
            // The other errors where they break the budget.
            let floor = floor_of(
                req,
                &closed_form::by_source_with(&others, omega, when),
                Some(q),
            );
            return BiasAnswer {
                unreachable: Some(floor),
                limited_by: Some(q),
                ..none
            };
        }
        // Any time the bias moves the error gives an upper bound on β:
        // start where it moves it most.
        let (mut at, m) = mission.peak(&|n| horizontal(&part(&n[1])));
        if m == 0.0 {
            continue;
        }
        let solve = |at: f64| {
            let (e, g) = (rest(at), gain(at));
            (budget - horizontal(&part(&e))) / horizontal(&part(&g))
        };
        let mut beta = solve(at);
        for _ in 0..BIAS_STEPS {
            let (next, top) =
                mission.peak(&|n| horizontal(&part(&n[0])) + beta * horizontal(&part(&n[1])));
            if top <= budget * (1.0 + 1e-13) {
                break;
            }
            at = next;
            let b = solve(at);
            // No progress (or a NaN from a zero gain): the guess stands.
            if b.partial_cmp(&beta) != Some(std::cmp::Ordering::Less) {
                break;
            }
            beta = b;
        }
        if best.is_none_or(|b| beta < b.0) {
            best = Some((beta, q, at));
        }
    }
    let Some((beta, q, at)) = best else {
        return none;
    };
    // The worst direction at the time that decides β: M = m·[[c, −s], [s, c]]
    // with (c, s) = g/m maps it onto the other errors' direction Ê.
    let (e, g) = (*q.of(&rest(at)), *q.of(&gain(at)));
    let (norm, m) = (horizontal(&e), horizontal(&g));
    let (c, sn) = (g.x / m, g.z / m);
    let (ex, ez) = if norm > 0.0 {
        (e.x / norm, e.z / norm)
    } else {
        (1.0, 0.0)
    };
    let dir = Vector3::new(c * ex + sn * ez, 0.0, -sn * ex + c * ez) * beta;
    BiasAnswer {
        magnitude: Some(beta),
        bias: Some(Vector3::new(dir.x, s.bias.y, dir.z)),
        limited_by: Some(q),
        unreachable: None,
    }
}

/// The error's structure on a platform turning at rate w in a fixed sense:
/// δA(t) = r + q(w·t) with q 2π-periodic and zero-mean, so
/// `V(t) = r·t + ripple_V`, |ripple_V| ≤ mv/w, and
/// `S(t) = r·t²/2 + (dd/w)·t + ripple_S`, |ripple_S| ≤ ms/w², with r, dd,
/// mv, ms independent of w and t (horizontal parts). That gives smooth
/// upper bounds on the errors, so a walk can stride where the bound is
/// below the budget and step finely only where the ripple could reach it.
struct RippleBound {
    r: f64,
    r_vec: Vector3<f64>,
    dd: Vector3<f64>,
    mv: f64,
    ms: f64,
}

impl RippleBound {
    /// Measured at w = 1 over one period (2048 samples, maxima inflated by
    /// 2 % for what falls between them).
    fn of(s: &Scenario, sense: f64) -> RippleBound {
        let one = Scenario {
            omega: sense,
            ..s.clone()
        };
        let m = Modulation::of(&one);
        let (r, d) = (m.residual, m.drift);
        let p = std::f64::consts::TAU;
        let (mut mv, mut ms) = (0.0f64, 0.0f64);
        for i in 1..=2048 {
            let t = p * i as f64 / 2048.0;
            let n = closed_form::by_source_with(&one, sense, t).total();
            mv = mv.max(horizontal(&(n.velocity - r * t)));
            ms = ms.max(horizontal(&(n.position - r * (0.5 * t * t) - d * t)));
        }
        RippleBound {
            r: horizontal(&r),
            r_vec: r,
            dd: d,
            mv: 1.02 * mv,
            ms: 1.02 * ms,
        }
    }

    /// Upper bounds of ‖V_h‖, ‖S_h‖ at rate w > 0 over the whole of [0, t]:
    /// the smooth part of S, a·τ² + b·τ with a = r/2 and b = d/w, at its
    /// largest norm over τ ∈ [0, t] (where d/dτ of τ²·‖aτ + b‖² =
    /// 2τ(2Aτ² + 3Bτ + C) vanishes, A = a·a, B = a·b, C = b·b, or at t), plus
    /// the ripple's bound.
    fn mission_bound(&self, w: f64, t: f64) -> Nav {
        let v = self.r * t + self.mv / w;
        let (a, b) = (self.r_vec * 0.5, self.dd / w);
        let dot = |x: &Vector3<f64>, y: &Vector3<f64>| x.x * y.x + x.z * y.z;
        let (aa, ab, bb) = (dot(&a, &a), dot(&a, &b), dot(&b, &b));
        let smooth = |tau: f64| horizontal(&(a * (tau * tau) + b * tau));
        let mut top = smooth(t);
        let disc = 9.0 * ab * ab - 8.0 * aa * bb;
        if aa > 0.0 && disc >= 0.0 {
            for sign in [-1.0, 1.0] {
                let tau = (-3.0 * ab + sign * disc.sqrt()) / (4.0 * aa);
                if tau > 0.0 && tau < t {
                    top = top.max(smooth(tau));
                }
            }
        }
        let s = top + self.ms / (w * w);
        Nav {
            velocity: Vector3::new(v, 0.0, 0.0),
            position: Vector3::new(s, 0.0, 0.0),
        }
    }

    /// How long errors `at` a time that meets the budget are sure to keep
    /// meeting it (s). The ripple of V at w = 1 is a trigonometric
    /// polynomial of degree 2 bounded by mv, so by Bernstein's inequality
    /// its slope is at most 2·mv, and at any rate ‖δA_h‖ ≤ L = r + 2·mv:
    /// ‖V_h‖ grows by at most L·Δ in Δ, and ‖S_h‖ by at most
    /// Δ·(‖V_h‖ + L·Δ).
    fn time_to_budget(&self, req: &Requirement, at: &Nav) -> f64 {
        let l = self.r + 2.0 * self.mv;
        let v = horizontal(&at.velocity);
        let by_v = req.velocity.map_or(f64::INFINITY, |b| (b - v) / l);
        let by_s = req.position.map_or(f64::INFINITY, |b| {
            let gap = b - horizontal(&at.position);
            2.0 * gap / (v + (v * v + 4.0 * l * gap).sqrt())
        });
        by_v.min(by_s).max(0.0)
    }

    /// Upper bounds of ‖V_h‖, ‖S_h‖ at rate w > 0 and time t.
    fn bound(&self, w: f64, t: f64) -> Nav {
        let v = self.r * t + self.mv / w;
        let s = horizontal(&(self.r_vec * (0.5 * t * t) + self.dd * (t / w))) + self.ms / (w * w);
        Nav {
            velocity: Vector3::new(v, 0.0, 0.0),
            position: Vector3::new(s, 0.0, 0.0),
        }
    }
}

fn rate_answer(s: &Scenario, req: &Requirement) -> RateAnswer {
    let t = s.duration;
    let sense = if s.omega < 0.0 { -1.0 } else { 1.0 };
    let wanted = (req.velocity.is_some(), req.position.is_some());
    // The last rate's peaks: `reach` asks for the point `excess` just took.
    let last = std::cell::Cell::new(None::<(f64, Horizontal)>);
    let peaks = |w: f64| match last.get() {
        Some((at, h)) if at == w => h,
        _ => {
            let h = peaks_for(s, sense * w, t, wanted);
            last.set(Some((w, h)));
            h
        }
    };
    let excess = |w: f64| {
        let (r, q) = req.ratio_of(&peaks(w));
        (r - 1.0, q)
    };
    // As ω → ∞ every modulated term averages out and what is left grows
    // with t: the floor's peak is its value at T.
    let limit = closed_form::by_source_with(s, sense * limit_rate(t), t);
    let cap = req.max_rate;
    let at_cap = mission_peaks(s, sense * cap, t);
    let mut answer = RateAnswer {
        omega: None,
        limited_by: None,
        max_rate: cap,
        at_max_rate: at_cap,
        floor: Horizontal::of(&limit.total()),
        unreachable: None,
    };
    if req.ratio(&limit.total()).0 > 1.0 {
        answer.unreachable = Some(floor_of(req, &limit, None));
        return answer;
    }
    if excess(cap).0 > 0.0 {
        answer.limited_by = Some(req.ratio_of(&at_cap).1);
        return answer;
    }
    let shape = RippleBound::of(s, sense);
    let bound = |w: f64| {
        if w > 0.0 {
            req.ratio(&shape.mission_bound(w, t)).0 - 1.0
        } else {
            f64::INFINITY
        }
    };
    // Slower than a rate w that meets the budget: the errors depend on the
    // angle turned only, V(t; w) = V(wt; 1)/w and S(t; w) = S(wt; 1)/w²,
    // so a peak over [0, T] at w' < w is a peak over a shorter stretch of
    // the same curves, scaled: peak_V(w') ≤ peak_V(w)·w/w' and
    // peak_S(w') ≤ peak_S(w)·(w/w')². Every w' ≥ w·max(ρ_V, √ρ_S) meets
    // it too (ρ: peak ÷ budget at w).
    let reach = |w: f64| {
        let h = peaks(w);
        let rho = |e: f64, b: Option<f64>| b.map_or(0.0, |b| e / b);
        w * rho(h.velocity, req.velocity).max(rho(h.position, req.position).sqrt())
    };
    // The fastest ripple in ω is the 2ω terms' cos 2ωT: period π/T.
    let fine = std::f64::consts::PI / (16.0 * t);
    match first_crossing(&excess, &bound, &reach, cap, 0.0, fine) {
        Some((w, q)) => {
            answer.omega = Some(sense * w);
            answer.limited_by = Some(q);
        }
        None => answer.omega = Some(0.0),
    }
    answer
}

fn time_answer(s: &Scenario, req: &Requirement, omega: f64) -> TimeAnswer {
    let excess = |t: f64| {
        let (r, q) = req.ratio(&closed_form::by_source_with(s, omega, t).total());
        (r - 1.0, q)
    };
    let found = if omega == 0.0 {
        // δA is constant: ‖V_h‖ = c·t and ‖S_h‖ = c·t²/2 exactly.
        let c = horizontal(&closed_form::by_source_with(s, 0.0, 1.0).total().velocity);
        let mut best: Option<(f64, Quantity)> = None;
        for (q, t) in [
            (Quantity::Velocity, req.velocity.map(|b| b / c)),
            (
                Quantity::Position,
                req.position.map(|b| (2.0 * b / c).sqrt()),
            ),
        ] {
            if let Some(t) = t.filter(|&t| t <= req.max_duration) {
                if best.is_none_or(|b| t < b.0) {
                    best = Some((t, q));
                }
            }
        }
        best
    } else {
        let w = omega.abs();
        let shape = RippleBound::of(s, omega.signum());
        let bound = |t: f64| req.ratio(&shape.bound(w, t)).0 - 1.0;
        let reach = |t: f64| {
            t + shape.time_to_budget(req, &closed_form::by_source_with(s, omega, t).total())
        };
        // A sixteenth of a turn resolves the ω and 2ω ripples.
        let fine = std::f64::consts::PI / (8.0 * w);
        first_crossing(&excess, &bound, &reach, 0.0, req.max_duration, fine)
    };
    TimeAnswer {
        duration: found.map(|f| f.0),
        limited_by: found.map(|f| f.1),
        searched_to: None,
    }
}

/// All the sizing answers for a validated scenario and requirement.
pub fn size(s: &Scenario, req: &Requirement) -> Sizing {
    let t = s.duration;
    let rot = closed_form::by_source(s, t).total();
    let fix = closed_form::by_source_with(s, 0.0, t).total();
    let peaks = Pair {
        fixed: mission_peaks(s, 0.0, t),
        rotating: mission_peaks(s, s.omega, t),
    };
    let rate = rate_answer(s, req);
    let (scale_v, scale_s) = rounding::Scale::of(s, None, t).horizontal();
    let mut zero = Vec::new();
    let errors = Pair {
        fixed: Horizontal::of(&fix),
        rotating: Horizontal::of(&rot),
    };
    for (key, h) in [
        ("errors.fixed", &errors.fixed),
        ("errors.rotating", &errors.rotating),
        ("peaks.fixed", &peaks.fixed),
        ("peaks.rotating", &peaks.rotating),
        ("rate.floor", &rate.floor),
        ("rate.at_max_rate", &rate.at_max_rate),
    ] {
        for (q, v, scale) in [
            ("velocity", h.velocity, scale_v),
            ("position", h.position, scale_s),
        ] {
            if v != 0.0 && rounding::is_zero(v, scale) {
                zero.push(format!("{key}.{q}"));
            }
        }
    }
    Sizing {
        requirement: *req,
        criterion: CRITERION,
        meets: Pair {
            fixed: req.ratio_of(&peaks.fixed).0 <= 1.0,
            rotating: req.ratio_of(&peaks.rotating).0 <= 1.0,
        },
        errors,
        peaks,
        bias: Pair {
            fixed: bias_answer(s, req, 0.0),
            rotating: bias_answer(s, req, s.omega),
        },
        rate,
        duration: Pair {
            fixed: time_answer(s, req, 0.0),
            rotating: time_answer(s, req, s.omega),
        },
        zero_to_rounding: zero,
    }
}
