//! The sizing answers on the exact closed form (module doc of `sizing`):
//! the largest bias, the smallest rate and the longest mission that meet a
//! budget. Units: SI.

use nalgebra::Vector3;
use serde::Serialize;

use super::Requirement;
use crate::model::closed_form::{self, BySource, Source};
use crate::model::nav::{horizontal, Horizontal, Nav, Quantity};
use crate::model::predict::Modulation;
use crate::scenario::Scenario;
use crate::search::first_crossing;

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
    /// The errors at the cap.
    pub at_max_rate: Horizontal,
    /// The ω → ∞ limit: what rotation cannot remove.
    pub floor: Horizontal,
    /// Set when the floor itself breaks the budget: no rate will do.
    pub unreachable: Option<Floor>,
}

/// The longest mission time meeting the budget throughout.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TimeAnswer {
    /// T* (s); `None` when the budget holds up to `max_duration`.
    pub duration: Option<f64>,
    pub limited_by: Option<Quantity>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pair<T> {
    pub fixed: T,
    pub rotating: T,
}

/// Everything `rotmod size` reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sizing {
    pub requirement: Requirement,
    /// The scenario's own errors at T.
    pub errors: Pair<Horizontal>,
    pub meets: Pair<bool>,
    pub bias: Pair<BiasAnswer>,
    pub rate: RateAnswer,
    pub duration: Pair<TimeAnswer>,
}

fn floor_of(req: &Requirement, b: &BySource) -> Floor {
    let total = b.total();
    let (_, quantity) = req.ratio(&total);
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

/// The largest worst-direction horizontal bias meeting `req` at `omega`.
fn bias_answer(s: &Scenario, req: &Requirement, omega: f64) -> BiasAnswer {
    let t = s.duration;
    let mut others = s.clone();
    others.bias.x = 0.0;
    others.bias.z = 0.0;
    let rest = closed_form::by_source_with(&others, omega, t);
    let e = rest.total();
    let mut unit = s.clone();
    unit.bias = Vector3::new(1.0, 0.0, 0.0);
    let gain = closed_form::by_source_with(&unit, omega, t).bias;
    let mut best: Option<(f64, Quantity, Vector3<f64>)> = None;
    for (q, budget, e, g) in [
        (Quantity::Velocity, req.velocity, e.velocity, gain.velocity),
        (Quantity::Position, req.position, e.position, gain.position),
    ] {
        let Some(budget) = budget else { continue };
        let norm = horizontal(&e);
        if norm > budget {
            return BiasAnswer {
                magnitude: None,
                bias: None,
                limited_by: Some(q),
                unreachable: Some(floor_of(req, &rest)),
            };
        }
        // M·(1, 0) = (g.x, g.z): M = m·[[c, −s], [s, c]] with (c, s) = g/m.
        let m = horizontal(&g);
        if m == 0.0 {
            continue;
        }
        let beta = (budget - norm) / m;
        if best.is_none_or(|b| beta < b.0) {
            let (c, sn) = (g.x / m, g.z / m);
            // Mᵀ·Ê / m, or along x when the other errors are zero.
            let (ex, ez) = if norm > 0.0 {
                (e.x / norm, e.z / norm)
            } else {
                (1.0, 0.0)
            };
            let dir = Vector3::new(c * ex + sn * ez, 0.0, -sn * ex + c * ez);
            best = Some((beta, q, dir * beta));
        }
    }
    match best {
        Some((beta, q, b)) => BiasAnswer {
            magnitude: Some(beta),
            bias: Some(Vector3::new(b.x, s.bias.y, b.z)),
            limited_by: Some(q),
            unreachable: None,
        },
        None => BiasAnswer {
            magnitude: None,
            bias: None,
            limited_by: None,
            unreachable: None,
        },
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
    let at = |w: f64| closed_form::by_source_with(s, sense * w, t);
    let excess = |w: f64| {
        let (r, q) = req.ratio(&at(w).total());
        (r - 1.0, q)
    };
    let limit = at(limit_rate(t));
    let cap = req.max_rate;
    let at_cap = at(cap).total();
    let mut answer = RateAnswer {
        omega: None,
        limited_by: None,
        max_rate: cap,
        at_max_rate: Horizontal::of(&at_cap),
        floor: Horizontal::of(&limit.total()),
        unreachable: None,
    };
    if req.ratio(&limit.total()).0 > 1.0 {
        answer.unreachable = Some(floor_of(req, &limit));
        return answer;
    }
    if excess(cap).0 > 0.0 {
        answer.limited_by = Some(req.ratio(&at_cap).1);
        return answer;
    }
    let shape = RippleBound::of(s, sense);
    let bound = |w: f64| {
        if w > 0.0 {
            req.ratio(&shape.bound(w, t)).0 - 1.0
        } else {
            f64::INFINITY
        }
    };
    // The fastest ripple in ω is the 2ω terms' cos 2ωT: period π/T.
    let fine = std::f64::consts::PI / (16.0 * t);
    match first_crossing(&excess, &bound, cap, 0.0, fine) {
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
        // A sixteenth of a turn resolves the ω and 2ω ripples.
        let fine = std::f64::consts::PI / (8.0 * w);
        first_crossing(&excess, &bound, 0.0, req.max_duration, fine)
    };
    TimeAnswer {
        duration: found.map(|f| f.0),
        limited_by: found.map(|f| f.1),
    }
}

/// All the sizing answers for a validated scenario and requirement.
pub fn size(s: &Scenario, req: &Requirement) -> Sizing {
    let t = s.duration;
    let rot = closed_form::by_source(s, t).total();
    let fix = closed_form::by_source_with(s, 0.0, t).total();
    Sizing {
        requirement: *req,
        errors: Pair {
            fixed: Horizontal::of(&fix),
            rotating: Horizontal::of(&rot),
        },
        meets: Pair {
            fixed: req.ratio(&fix).0 <= 1.0,
            rotating: req.ratio(&rot).0 <= 1.0,
        },
        bias: Pair {
            fixed: bias_answer(s, req, 0.0),
            rotating: bias_answer(s, req, s.omega),
        },
        rate: rate_answer(s, req),
        duration: Pair {
            fixed: time_answer(s, req, 0.0),
            rotating: time_answer(s, req, s.omega),
        },
    }
}
