//! The largest accelerometer and gyro biases that keep the budget over
//! [0, T] (docs/ins.md §8): as entered, the worst direction on sampled
//! times then regula falsi on the exact peaks; over the figures' signs,
//! ±β per axis on the zonotope's arcs. And what breaks a budget: the
//! source that alone peaks closest to it.

use nalgebra::{Vector2, Vector3};

use super::judge::{figures, highest, spread, worst_of, zeroed};
use super::*;
use crate::sizing::linear::{budgets, largest, largest_bias, Bias, Sizable};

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

/// One kind of bias of the INS model on one profile, as the shared
/// searches see it: its sized components set, the rest as given.
struct Kinded<'a> {
    s: &'a Scenario,
    i: &'a Ins,
    p: &'a Profile,
    kind: Kind,
}

impl Kinded<'_> {
    /// (s, i) with the sized components `b` (in the order of `axes`).
    fn with(&self, b: &[f64]) -> (Scenario, Ins) {
        let mut full = Vector3::zeros();
        for (&a, x) in self.kind.axes().iter().zip(b) {
            full[a] = *x;
        }
        self.kind.with(self.s, self.i, &full)
    }
}

impl Sizable for Kinded<'_> {
    fn dim(&self) -> usize {
        self.kind.axes().len()
    }

    fn sampled(&self, b: &[f64], n: usize) -> Vec<[Vector2<f64>; 2]> {
        let (s, i) = self.with(b);
        path(&s, &i, self.p, n)
            .iter()
            .map(|x| [Vector2::new(x[3], x[4]), Vector2::new(x[5], x[6])])
            .collect()
    }

    fn peaks(&self, b: &[f64]) -> Horizontal {
        let (s, i) = self.with(b);
        peaks(&s, &i, self.p)
    }
}

/// The largest bias of `kind` on `p` with the signs as entered: the
/// shared search ([`largest_bias`]) on the exact INS response.
pub(super) fn bias_answer(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    p: &Profile,
    kind: Kind,
) -> InsBiasAnswer {
    let m = Kinded { s, i, p, kind };
    match largest_bias(&m, req, DIRECTION_SAMPLES) {
        Bias::Unmoved => InsBiasAnswer::NONE,
        Bias::Unreachable(errors, _) => {
            let (rs, ri) = kind.with(s, i, &Vector3::zeros());
            floor_answer(&rs, &ri, req, p, errors).expect("the rest breaks the budget")
        }
        Bias::Largest {
            magnitude,
            bias,
            limited_by,
        } => {
            let (bs, bi) = m.with(&bias);
            InsBiasAnswer {
                magnitude: Some(magnitude),
                bias: Some(match kind {
                    Kind::Accelerometer => bs.bias,
                    Kind::Gyro => bi.gyro.bias,
                }),
                limited_by: Some(limited_by),
                unreachable: None,
            }
        }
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
