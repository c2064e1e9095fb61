//! The largest accelerometer and gyro biases that keep the budget over
//! [0, T] (docs/ins.md §8): as entered, the worst direction on sampled
//! times then regula falsi on the exact peaks; over the figures' signs,
//! ±β per axis on the zonotope's arcs. And what breaks a budget: the
//! source that alone peaks closest to it.

use nalgebra::{Vector2, Vector3};

use super::judge::{figures, highest, spread, worst_of, zeroed};
use super::*;

/// Samples over [0, T] for the direction searches (the answer itself is
/// solved on the exact peaks).
pub(super) const DIRECTION_SAMPLES: usize = 4000;

/// Which kind of bias an answer sizes.
#[derive(Clone, Copy)]
pub(super) enum Kind {
    Accelerometer,
    Gyro,
}

impl Kind {
    /// The components sized: instrument x and z for the accelerometers
    /// (y enters no channel), x, y and z for the gyros.
    pub(super) fn axes(self) -> &'static [usize] {
        match self {
            Kind::Accelerometer => &[0, 2],
            Kind::Gyro => &[0, 1, 2],
        }
    }

    /// (s, i) with this bias's sized components set to `b` (the rest as given).
    pub(super) fn with(self, s: &Scenario, i: &Ins, b: &Vector3<f64>) -> (Scenario, Ins) {
        let (mut s, mut i) = (s.clone(), *i);
        let target = match self {
            Kind::Accelerometer => &mut s.bias,
            Kind::Gyro => &mut i.gyro.bias,
        };
        for &a in self.axes() {
            target[a] = b[a];
        }
        (s, i)
    }
}

/// The largest β ≥ 0 with ‖e + β·u‖ ≤ budget (‖e‖ ≤ budget): the larger
/// root of ‖u‖²β² + 2(e·u)β + ‖e‖² − B² = 0; ∞ where u = 0.
pub(super) fn largest(e: Vector2<f64>, u: Vector2<f64>, budget: f64) -> f64 {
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

/// The direction's components from its angles (one for a pair of axes, two
/// for three).
pub(super) fn direction(kind: Kind, angles: (f64, f64)) -> Vector3<f64> {
    let (a, e) = angles;
    match kind {
        Kind::Accelerometer => Vector3::new(crate::math::cos(a), 0.0, crate::math::sin(a)),
        Kind::Gyro => Vector3::new(
            crate::math::cos(e) * crate::math::cos(a),
            crate::math::sin(e),
            crate::math::cos(e) * crate::math::sin(a),
        ),
    }
}

/// The budgets given, each with its quantity and index (0 the velocity,
/// 1 the position).
fn budgets(req: &Requirement) -> Vec<(Quantity, f64, usize)> {
    [
        (Quantity::Velocity, req.velocity, 0),
        (Quantity::Position, req.position, 1),
    ]
    .into_iter()
    .filter_map(|(q, b, k)| b.map(|b| (q, b, k)))
    .collect()
}

pub(super) fn bias_answer(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    p: &Profile,
    kind: Kind,
) -> InsBiasAnswer {
    let none = InsBiasAnswer::NONE;
    let (rs, ri) = kind.with(s, i, &Vector3::zeros());
    let rest_peaks = peaks(&rs, &ri, p);
    if let Some(floor) = floor_answer(&rs, &ri, req, p, rest_peaks) {
        return floor;
    }
    let (ratio, _) = req.ratio_of(&rest_peaks);
    // The rest and each unit bias's response on the sampled times.
    let n = DIRECTION_SAMPLES;
    let rest = path(&rs, &ri, p, n);
    let units: Vec<Vec<State>> = kind
        .axes()
        .iter()
        .map(|&a| {
            let mut e = Vector3::zeros();
            e[a] = 1.0;
            let (us, ui) = kind.with(s, i, &e);
            path(&us, &ui, p, n)
                .iter()
                .zip(&rest)
                .map(|(x, r)| x - r)
                .collect()
        })
        .collect();
    // The budgets given, on the state's velocity (3, 4) and position (5, 6).
    let budgets: Vec<(Quantity, f64, usize)> = budgets(req)
        .into_iter()
        .map(|(q, b, k)| (q, b, 3 + 2 * k))
        .collect();
    // The bound on β in direction û: the least over times and budgets.
    let bound = |d: &Vector3<f64>| {
        let mut best = (f64::INFINITY, Quantity::Position);
        for &(q, budget, c) in &budgets {
            for (k, r) in rest.iter().enumerate() {
                let pick = |x: &State| Vector2::new(x[c], x[c + 1]);
                let mut u = Vector2::zeros();
                for (j, &a) in kind.axes().iter().enumerate() {
                    u += pick(&units[j][k]) * d[a];
                }
                let b = largest(pick(r), u, budget);
                if b < best.0 {
                    best = (b, q);
                }
            }
        }
        best
    };
    // A grid of directions, then a local refinement of the best.
    let (na, ne) = match kind {
        Kind::Accelerometer => (72, 1),
        Kind::Gyro => (36, 17),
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
            let b = bound(&direction(kind, a)).0;
            if b < best.0 {
                best = (b, a);
            }
        }
    }
    if !best.0.is_finite() {
        return none;
    }
    let mut step = (
        std::f64::consts::TAU / na as f64,
        std::f64::consts::PI / 16.0,
    );
    for _ in 0..30 {
        let (a, e) = best.1;
        let mut moved = false;
        let tries: &[(f64, f64)] = match kind {
            Kind::Accelerometer => &[(1.0, 0.0), (-1.0, 0.0)],
            Kind::Gyro => &[(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)],
        };
        for &(da, de) in tries {
            let at = (
                a + da * step.0,
                (e + de * step.1).clamp(-0.5 * std::f64::consts::PI, 0.5 * std::f64::consts::PI),
            );
            let b = bound(&direction(kind, at)).0;
            if b < best.0 {
                best = (b, at);
                moved = true;
            }
        }
        if !moved {
            step = (0.5 * step.0, 0.5 * step.1);
        }
    }
    let d = direction(kind, best.1);
    // β along û on the exact peaks: f(0) ≤ 0 and f(β_sampled) ≥ 0 (the
    // sampled times are some of the mission's); regula falsi (Illinois).
    let excess = |beta: f64| {
        let (bs, bi) = kind.with(s, i, &(d * beta));
        let (r, q) = req.ratio_of(&peaks(&bs, &bi, p));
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
    let (bs, bi) = kind.with(s, i, &(d * beta));
    InsBiasAnswer {
        magnitude: Some(beta),
        bias: Some(match kind {
            Kind::Accelerometer => bs.bias,
            Kind::Gyro => bi.gyro.bias,
        }),
        limited_by: Some(limited),
        unreachable: None,
    }
}

/// The source that alone comes closest to breaking the budget on `p`,
/// on the answers' own criterion: the largest peak over [0, T] of its
/// horizontal velocity or position error, as a share of the budget.
pub(super) fn dominant(s: &Scenario, i: &Ins, req: &Requirement, p: &Profile) -> Option<InsSource> {
    let d = Dynamics::new(s, i);
    let mut top = (None, 0.0);
    for src in InsSource::ALL {
        let (r, _) = req.ratio_of(&d.source_peaks_on(&full(s), p, src));
        if r > top.1 {
            top = (Some(src), r);
        }
    }
    top.0
}

/// The answer when the errors other than the sized bias (`rs`, `ri`, whose
/// peaks are `rest`) already break the budget: unreachable, naming the
/// source; none otherwise.
pub(super) fn floor_answer(
    rs: &Scenario,
    ri: &Ins,
    req: &Requirement,
    p: &Profile,
    rest: Horizontal,
) -> Option<InsBiasAnswer> {
    let (ratio, q) = req.ratio_of(&rest);
    (ratio > 1.0).then(|| InsBiasAnswer {
        magnitude: None,
        bias: None,
        unreachable: Some(InsFloor {
            errors: rest,
            quantity: q,
            source: dominant(rs, ri, req, p),
        }),
        limited_by: Some(q),
    })
}

/// The largest bias per axis, ±β on each sized axis with the other
/// figures' signs all free: at each sampled time, on every arc of the
/// joint generators (the rest's and the unit biases', whose arcs do not
/// depend on β), ‖v_s + β·w_s‖ ≤ B bounds β by a root of a quadratic; the
/// least bound over arcs, times and budgets is the answer, and its arc's
/// signs give the worst bias.
pub(super) fn worst_bias_answer(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    p: &Profile,
    kind: Kind,
) -> InsBiasAnswer {
    let none = InsBiasAnswer::NONE;
    let (rs, ri) = kind.with(s, i, &Vector3::zeros());
    let figs = figures(&rs, &ri);
    let rest = spread(&figs, p, WORST_SAMPLES);
    let rest_peaks = highest(rest.iter().map(worst_of));
    if let Some(floor) = floor_answer(&rs, &ri, req, p, rest_peaks) {
        return floor;
    }
    let (s0, i0) = zeroed(s, i);
    let units: Vec<(Scenario, Ins)> = kind
        .axes()
        .iter()
        .map(|&a| {
            let mut e = Vector3::zeros();
            e[a] = 1.0;
            kind.with(&s0, &i0, &e)
        })
        .collect();
    let unit = spread(&units, p, WORST_SAMPLES);
    let budgets = budgets(req);
    let mut best: (f64, Vec<f64>, Quantity) = (f64::INFINITY, vec![], Quantity::Position);
    for (r, u) in rest.iter().zip(&unit) {
        for &(q, budget, c) in &budgets {
            let gens: Vec<Vector2<f64>> = r[c].iter().chain(&u[c]).copied().collect();
            let m = r[c].len();
            for pattern in signs::patterns(&gens) {
                let sum = |range: std::ops::Range<usize>| {
                    range.fold(Vector2::zeros(), |acc, k| acc + gens[k] * pattern[k])
                };
                let b = largest(sum(0..m), sum(m..gens.len()), budget);
                if b < best.0 {
                    best = (b, pattern[m..].to_vec(), q);
                }
            }
        }
    }
    if !best.0.is_finite() {
        return none;
    }
    let mut b = Vector3::zeros();
    for (j, &a) in kind.axes().iter().enumerate() {
        b[a] = best.0 * best.1[j];
    }
    InsBiasAnswer {
        magnitude: Some(best.0),
        bias: Some(b),
        limited_by: Some(best.2),
        unreachable: None,
    }
}
