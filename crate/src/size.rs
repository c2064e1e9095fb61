//! Sizing: from a horizontal error budget at T to the sensor bias, the
//! rotation rate and the mission time that meet it, on the exact closed form.
//!
//! "Meets" means ‖(V_x, V_z)(T)‖ ≤ velocity budget and ‖(S_x, S_z)(T)‖ ≤
//! position budget, for whichever budgets are given (SI: m/s, m).
//!
//! - **Bias.** V and S are affine in K0, and the horizontal bias enters
//!   through M = [[C, −S], [S, C]] (SPEC §3: a scaled rotation), so a bias of
//!   magnitude β adds exactly β·‖M‖ whatever its direction, aligned with the
//!   other errors' E in the worst direction b̂ = Mᵀ·E/(‖M‖·‖E‖). The largest β
//!   with ‖E + β·M·b̂‖ ≤ B for every direction is (B − ‖E‖)/‖M‖; the answer
//!   carries that worst-direction bias vector, so feeding it back to
//!   `predict` gives exactly the budget. b_y and everything else as given.
//! - **Rate.** The smallest ω* such that every rate in [ω*, cap] meets the
//!   budget (the error at T ripples in ω with period ~π/T, so "meets at ω"
//!   alone would not be a sizing answer). Walked down from the cap; if the
//!   cap fails, the limit ω → ∞ (terms at ω and 2ω average out; what stays
//!   is the unmodulated floor: scale factor and non-orthogonality on a
//!   horizontal specific force, the angle-sensor error term) says whether
//!   any rate could, and names the source that dominates it.
//! - **Mission time.** The largest T* such that every t ∈ [0, T*] meets the
//!   budget (the first crossing), fixed and rotating.
//!
//! Every boundary is found by a walk that strides where a smooth upper
//! bound of the error is under the budget and steps by a sixteenth of the
//! fastest ripple elsewhere (see `Shape`), then bisects to the crossing:
//! the answers are on the boundary, not safe over-estimates.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

pub use crate::closed_form::Horizontal;
use crate::closed_form::{self, horizontal, BySource, Nav};
use crate::error::Error;
use crate::scenario::Scenario;

/// What must hold at T; either budget may be absent, not both.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Requirement {
    /// Horizontal position error budget at T (m).
    #[serde(default)]
    pub position: Option<f64>,
    /// Horizontal velocity error budget at T (m/s).
    #[serde(default)]
    pub velocity: Option<f64>,
    /// The highest rotation rate considered (rad/s; default 2π, one turn a second).
    #[serde(default = "default_max_rate")]
    pub max_rate: f64,
    /// The longest mission time considered (s; default 30 days).
    #[serde(default = "default_max_duration")]
    pub max_duration: f64,
}

fn default_max_rate() -> f64 {
    std::f64::consts::TAU
}

fn default_max_duration() -> f64 {
    30.0 * 86400.0
}

impl Requirement {
    pub fn validate(&self) -> Result<(), Error> {
        let check = |name: &str, v: Option<f64>, max: f64, unit: &str| match v {
            Some(x) if !(x.is_finite() && x > 0.0 && x <= max) => Err(Error::field(
                &format!("requirement.{name}"),
                format!("{x} is out of range; allowed: 0 < value ≤ {max:e} {unit}"),
            )),
            _ => Ok(()),
        };
        check("position", self.position, 1e12, "m")?;
        check("velocity", self.velocity, 1e9, "m/s")?;
        check("max_rate", Some(self.max_rate), 1e4, "rad/s")?;
        check("max_duration", Some(self.max_duration), 1e8, "s")?;
        if self.position.is_none() && self.velocity.is_none() {
            return Err(Error::field(
                "requirement",
                "needs a position (m) or a velocity (m/s) budget, or both".to_string(),
            ));
        }
        Ok(())
    }

    /// The worst ratio error ÷ budget over the given budgets (≤ 1 meets),
    /// and which budget it is.
    fn ratio(&self, nav: &Nav) -> (f64, Quantity) {
        let v = self.velocity.map(|b| horizontal(&nav.velocity) / b);
        let p = self.position.map(|b| horizontal(&nav.position) / b);
        match (v, p) {
            (Some(v), Some(p)) if v > p => (v, Quantity::Velocity),
            (_, Some(p)) => (p, Quantity::Position),
            (Some(v), None) => (v, Quantity::Velocity),
            (None, None) => (0.0, Quantity::Position),
        }
    }
}

/// Which budget an answer is bound by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    Velocity,
    Position,
}

/// An error source, as `BySource` splits them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Source {
    Bias,
    ScaleFactor,
    Misalignment,
    AngleError,
}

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

/// The largest source of the horizontal `q` error.
fn dominant(b: &BySource, q: Quantity) -> (Source, f64) {
    let pick = |n: &Nav| match q {
        Quantity::Velocity => horizontal(&n.velocity),
        Quantity::Position => horizontal(&n.position),
    };
    [
        (Source::Bias, pick(&b.bias)),
        (Source::ScaleFactor, pick(&b.scale_factor)),
        (Source::Misalignment, pick(&b.misalignment)),
        (Source::AngleError, pick(&b.angle_error)),
    ]
    .into_iter()
    .fold(
        (Source::Bias, -1.0),
        |best, x| if x.1 > best.1 { x } else { best },
    )
}

fn floor_of(req: &Requirement, b: &BySource) -> Floor {
    let total = b.total();
    let (_, quantity) = req.ratio(&total);
    let (source, source_error) = dominant(b, quantity);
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
struct Shape {
    r: f64,
    r_vec: Vector3<f64>,
    dd: Vector3<f64>,
    mv: f64,
    ms: f64,
}

impl Shape {
    /// Measured at w = 1 over one period (2048 samples, maxima inflated by
    /// 2 % for what falls between them).
    fn of(s: &Scenario, sense: f64) -> Shape {
        let one = Scenario {
            omega: sense,
            ..s.clone()
        };
        let m = crate::predict::Modulation::of(&one);
        let (r, d) = (m.residual, m.drift);
        let p = std::f64::consts::TAU;
        let (mut mv, mut ms) = (0.0f64, 0.0f64);
        for i in 1..=2048 {
            let t = p * i as f64 / 2048.0;
            let n = closed_form::by_source_with(&one, sense, t).total();
            mv = mv.max(horizontal(&(n.velocity - r * t)));
            ms = ms.max(horizontal(&(n.position - r * (0.5 * t * t) - d * t)));
        }
        Shape {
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

/// The most closed-form evaluations one walk may take (a few tenths of a
/// second natively): beyond it the walk strides on regardless.
const MAX_FINE_STEPS: usize = 4_000_000;

/// Walks p from `start` (which meets the budget) toward `end` and returns
/// the boundary before the first point that does not, with the budget it
/// breaks; `None` if `end` is reached. `excess(p)` is error ÷ budget − 1
/// (> 0 breaks); `bound(p)` the same for an upper bound that varies
/// smoothly in p. Where the bound is below the budget at both ends and the
/// middle of a stride (0.2 % of |p|), the stride is safe; elsewhere the walk
/// steps by `fine` (a sixteenth of the fastest ripple) and evaluates the
/// error itself. The crossing is then bisected to rounding.
fn first_crossing(
    excess: &dyn Fn(f64) -> (f64, Quantity),
    bound: &dyn Fn(f64) -> f64,
    start: f64,
    end: f64,
    fine: f64,
) -> Option<(f64, Quantity)> {
    let dir = (end - start).signum();
    let clamp = |p: f64| if (end - p) * dir > 0.0 { p } else { end };
    let (mut p, mut fine_steps) = (start, 0usize);
    // The last two fine samples (point, excess), to catch a ripple peak
    // that crosses the budget between samples.
    let mut behind: Option<(f64, f64)> = None;
    let mut here = excess(start).0;
    while (end - p) * dir > 0.0 {
        let stride = 2e-3 * p.abs();
        if stride > fine {
            let next = clamp(p + dir * stride);
            if [p, 0.5 * (p + next), next].iter().all(|&x| bound(x) < 0.0) {
                p = next;
                here = excess(p).0;
                behind = None;
                continue;
            }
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
            if here > eb && here >= e {
                // A local maximum near p: refine it; over the budget, the
                // crossing is on its rising side.
                let (top, et) = peak(excess, b, next);
                if et > 0.0 {
                    return Some(bisect(excess, b, top));
                }
            }
        }
        behind = Some((p, here));
        p = next;
        here = e;
    }
    None
}

/// The maximum of `excess` between a and b (golden-section search).
fn peak(excess: &dyn Fn(f64) -> (f64, Quantity), a: f64, b: f64) -> (f64, f64) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (a, b);
    let (mut c, mut d) = (b - g * (b - a), a + g * (b - a));
    let (mut fc, mut fd) = (excess(c).0, excess(d).0);
    for _ in 0..60 {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = excess(c).0;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = excess(d).0;
        }
    }
    if fc > fd {
        (c, fc)
    } else {
        (d, fd)
    }
}

/// The crossing between `good` (excess ≤ 0) and `bad` (> 0), to rounding.
fn bisect(excess: &dyn Fn(f64) -> (f64, Quantity), mut good: f64, mut bad: f64) -> (f64, Quantity) {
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
    let shape = Shape::of(s, sense);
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
        let shape = Shape::of(s, omega.signum());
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

/// A grid axis `a:b:n`, spaced logarithmically (`a:b:n:log`, the default
/// for rates when a > 0) or linearly (`:lin`).
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub values: Vec<f64>,
    pub log: bool,
}

/// The most points one sweep axis may have, and the most grid cells.
pub const MAX_AXIS: usize = 2000;
pub const MAX_CELLS: usize = 1_000_000;

/// The largest rate (rad/s) and mission time (s) a sweep axis may reach.
pub const MAX_SWEEP_RATE: f64 = 1e4;
pub const MAX_SWEEP_DURATION: f64 = 1e8;

impl Axis {
    /// A rotation-rate axis (log by default, up to `MAX_SWEEP_RATE`).
    pub fn omega(name: &str, text: &str) -> Result<Axis, Error> {
        Axis::parse(name, text, true, MAX_SWEEP_RATE)
    }

    /// A mission-time axis (linear by default, up to `MAX_SWEEP_DURATION`).
    pub fn duration(name: &str, text: &str) -> Result<Axis, Error> {
        Axis::parse(name, text, false, MAX_SWEEP_DURATION)
    }

    /// Parses `a:b:n[:log|:lin]`; `name` (the flag) goes in the error.
    pub fn parse(name: &str, text: &str, default_log: bool, max: f64) -> Result<Axis, Error> {
        let bad = |why: String| Error::field(name, format!("{text:?}: {why}"));
        let parts: Vec<&str> = text.split(':').collect();
        if !(3..=4).contains(&parts.len()) {
            return Err(bad("expected a:b:n or a:b:n:log or a:b:n:lin".into()));
        }
        let num = |s: &str, what: &str| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| bad(format!("{what} {s:?} is not a number")))
        };
        let (a, b) = (num(parts[0], "start")?, num(parts[1], "end")?);
        let n: usize = parts[2]
            .trim()
            .parse()
            .map_err(|_| bad(format!("count {:?} is not a whole number", parts[2])))?;
        let log = match parts.get(3).map(|s| s.trim()) {
            None => default_log && a > 0.0,
            Some("log") => true,
            Some("lin") => false,
            Some(other) => return Err(bad(format!("spacing {other:?}: allowed log or lin"))),
        };
        Axis::new(name, a, b, n, log, max)
    }

    /// n values from a to b inclusive; checks 0 ≤ a < b ≤ max (0 < a for
    /// log), 2 ≤ n ≤ MAX_AXIS; or a single value `a:a:1`.
    pub fn new(name: &str, a: f64, b: f64, n: usize, log: bool, max: f64) -> Result<Axis, Error> {
        let lo = if log { f64::MIN_POSITIVE } else { 0.0 };
        let single = n == 1 && a == b;
        if !(a >= lo && (a < b || single) && b <= max) {
            let low = if log { "0 <" } else { "0 ≤" };
            return Err(Error::field(
                name,
                format!("{a}:{b} is out of range; allowed: {low} start < end ≤ {max:e} (or start:start:1)"),
            ));
        }
        if !(single || (2..=MAX_AXIS).contains(&n)) {
            return Err(Error::field(
                name,
                format!(
                    "{n} points is out of range; allowed: 2 ≤ n ≤ {MAX_AXIS} (1 when start = end)"
                ),
            ));
        }
        if single {
            return Ok(Axis {
                values: vec![a],
                log,
            });
        }
        let values = (0..n)
            .map(|i| {
                let f = i as f64 / (n - 1) as f64;
                if i == n - 1 {
                    b
                } else if log {
                    a * (b / a).powf(f)
                } else {
                    a + (b - a) * f
                }
            })
            .collect();
        Ok(Axis { values, log })
    }
}

/// Horizontal errors over a grid of rates and mission times.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sweep {
    /// Rates (rad/s, the scenario's sense).
    pub omega: Vec<f64>,
    /// Mission times (s).
    pub duration: Vec<f64>,
    /// ‖V_h‖ at each (duration i, rate j), row-major by duration (m/s).
    pub velocity: Vec<Vec<f64>>,
    /// ‖S_h‖ likewise (m).
    pub position: Vec<Vec<f64>>,
    /// The fixed platform's errors per duration.
    pub fixed: Vec<Horizontal>,
}

/// The sweep; the cell count is checked by the caller through `Axis`'s
/// limits (≤ MAX_AXIS² cells would be 4e6: `sweep` refuses above MAX_CELLS).
pub fn sweep(s: &Scenario, omega: &Axis, duration: &Axis) -> Result<Sweep, Error> {
    let cells = omega.values.len() * duration.values.len();
    if cells > MAX_CELLS {
        return Err(Error::field(
            "sweep",
            format!("{cells} cells is out of range; allowed: ≤ {MAX_CELLS} (rates × durations)"),
        ));
    }
    let sense = if s.omega < 0.0 { -1.0 } else { 1.0 };
    let omegas: Vec<f64> = omega.values.iter().map(|w| sense * w).collect();
    let mut velocity = Vec::with_capacity(duration.values.len());
    let mut position = Vec::with_capacity(duration.values.len());
    let mut fixed = Vec::with_capacity(duration.values.len());
    for &t in &duration.values {
        let (mut v, mut p) = (
            Vec::with_capacity(omegas.len()),
            Vec::with_capacity(omegas.len()),
        );
        for &w in &omegas {
            let h = Horizontal::of(&closed_form::by_source_with(s, w, t).total());
            v.push(h.velocity);
            p.push(h.position);
        }
        velocity.push(v);
        position.push(p);
        fixed.push(Horizontal::of(
            &closed_form::by_source_with(s, 0.0, t).total(),
        ));
    }
    Ok(Sweep {
        omega: omegas,
        duration: duration.values.clone(),
        velocity,
        position,
        fixed,
    })
}

/// One quantity's horizontal error at T per rate: the total and each source.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct SourceLines {
    pub total: Vec<f64>,
    pub bias: Vec<f64>,
    pub scale_factor: Vec<f64>,
    pub misalignment: Vec<f64>,
    pub angle_error: Vec<f64>,
}

impl SourceLines {
    fn push(&mut self, b: &BySource, pick: impl Fn(&Nav) -> f64) {
        self.total.push(pick(&b.total()));
        self.bias.push(pick(&b.bias));
        self.scale_factor.push(pick(&b.scale_factor));
        self.misalignment.push(pick(&b.misalignment));
        self.angle_error.push(pick(&b.angle_error));
    }
}

/// The horizontal errors at the scenario's T against the rate, split by
/// source: where the modulated bias (falling as 1/ω) gives way to what
/// rotation leaves of scale factor, non-orthogonality and the angle error.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SourceSweep {
    pub omega: Vec<f64>,
    pub velocity: SourceLines,
    pub position: SourceLines,
}

pub fn sources_over_rate(s: &Scenario, omega: &Axis) -> SourceSweep {
    let sense = if s.omega < 0.0 { -1.0 } else { 1.0 };
    let mut out = SourceSweep {
        omega: omega.values.iter().map(|w| sense * w).collect(),
        velocity: SourceLines::default(),
        position: SourceLines::default(),
    };
    for &w in &out.omega {
        let b = closed_form::by_source_with(s, w, s.duration);
        out.velocity.push(&b, |n| horizontal(&n.velocity));
        out.position.push(&b, |n| horizontal(&n.position));
    }
    out
}

/// `sweep` as CSV: one row per cell, SI units.
pub fn sweep_csv(sw: &Sweep) -> String {
    let mut out = String::from(
        "omega_rad_s,duration_s,velocity_m_s,position_m,fixed_velocity_m_s,fixed_position_m\n",
    );
    for (i, t) in sw.duration.iter().enumerate() {
        for (j, w) in sw.omega.iter().enumerate() {
            out.push_str(&format!(
                "{w},{t},{},{},{},{}\n",
                sw.velocity[i][j], sw.position[i][j], sw.fixed[i].velocity, sw.fixed[i].position
            ));
        }
    }
    out
}

/// Parses a `size` document: a scenario plus its `"requirement"`.
pub fn parse(text: &str) -> Result<(Scenario, Requirement), Error> {
    let (scenario, req) = Scenario::with_member(
        text,
        "requirement",
        "{\"position\": m, \"velocity\": m/s} (either may be absent)",
    )?;
    let req = crate::error::from_value::<Requirement>(req, "requirement")?;
    req.validate()?;
    Ok((scenario, req))
}
