//! How the answers judge the errors on a profile: the peaks over [0, T]
//! and the errors at T, as entered or in the worst case over the signs of
//! every figure, each figure's response alone (`sizing/signs.rs`).

use nalgebra::Vector2;

use super::*;

/// How the answers judge the errors: the peaks over [0, T] and the
/// errors at T on a profile, as entered or in the worst case over the
/// figures' signs (each figure alone, `figures`).
pub(super) enum Judge<'a> {
    AsEntered(&'a Scenario, &'a Ins),
    Worst(Vec<(Scenario, Ins)>),
}

impl Judge<'_> {
    pub(super) fn new<'a>(s: &'a Scenario, i: &'a Ins, signs: Signs) -> Judge<'a> {
        match signs {
            Signs::AsEntered => Judge::AsEntered(s, i),
            Signs::Worst => Judge::Worst(figures(s, i)),
        }
    }

    pub(super) fn peaks(&self, p: &Profile) -> Horizontal {
        match self {
            Judge::AsEntered(s, i) => peaks(s, i, p),
            Judge::Worst(figs) => worst_peaks(figs, p),
        }
    }

    /// Whether `req`'s budget holds over [0, T] on `p`: the peaks' ratio
    /// at most 1, the worst case's walk stopped at the first sampled time
    /// that breaks it. As entered, a sampled time over the budget answers
    /// before the peaks are refined (a peak is at least every sample).
    pub(super) fn meets(&self, req: &Requirement, p: &Profile) -> bool {
        match self {
            Judge::AsEntered(s, i) => {
                let one = [((*s).clone(), **i)];
                let mut holds = true;
                along(&one, p, WORST_SAMPLES, |g| {
                    holds = req.ratio_of(&worst_of(g)).0 <= 1.0;
                    holds
                });
                holds && req.ratio_of(&self.peaks(p)).0 <= 1.0
            }
            Judge::Worst(figs) => {
                let mut holds = true;
                along(figs, p, WORST_SAMPLES, |g| {
                    holds = req.ratio_of(&worst_of(g)).0 <= 1.0;
                    holds
                });
                holds
            }
        }
    }

    pub(super) fn at_t(&self, p: &Profile) -> Horizontal {
        match self {
            Judge::AsEntered(s, i) => horizontal(&at_t(s, i, p)),
            Judge::Worst(figs) => worst_at_t(figs, p),
        }
    }

    /// The figures walked for the longest mission.
    pub(super) fn figures(&self) -> Vec<(Scenario, Ins)> {
        match self {
            Judge::AsEntered(s, i) => vec![((*s).clone(), **i)],
            Judge::Worst(figs) => figs.clone(),
        }
    }
}

pub(super) use crate::models::ins::zeroed;

pub(super) type Slot = for<'a> fn(&'a mut Misalignment) -> &'a mut f64;

pub(super) const SLOTS: [Slot; 6] = [
    |m| &mut m.xy,
    |m| &mut m.xz,
    |m| &mut m.yx,
    |m| &mut m.yz,
    |m| &mut m.zx,
    |m| &mut m.zy,
];

/// Each nonzero error figure alone, the others zero (`signs` module doc):
/// the accelerometers' and gyros' biases, scale factors and
/// non-orthogonalities per component, the angle-sensor error, and each
/// given initial error; an alignment is each figure's own.
pub(super) fn figures(s: &Scenario, i: &Ins) -> Vec<(Scenario, Ins)> {
    let (s0, i0) = zeroed(s, i);
    let mut out = Vec::new();
    let mut push = |set: &dyn Fn(&mut Scenario, &mut Ins)| {
        let (mut a, mut b) = (s0.clone(), i0);
        set(&mut a, &mut b);
        out.push((a, b));
    };
    let g = &i.gyro;
    for k in 0..3 {
        if s.bias[k] != 0.0 {
            push(&|a, _| a.bias[k] = s.bias[k]);
        }
        if s.scale_factor[k] != 0.0 {
            push(&|a, _| a.scale_factor[k] = s.scale_factor[k]);
        }
        if g.bias[k] != 0.0 {
            push(&|_, b| b.gyro.bias[k] = g.bias[k]);
        }
        if g.scale_factor[k] != 0.0 {
            push(&|_, b| b.gyro.scale_factor[k] = g.scale_factor[k]);
        }
    }
    for slot in SLOTS {
        let (mut m, mut gm) = (s.misalignment, g.misalignment);
        let (v, gv) = (*slot(&mut m), *slot(&mut gm));
        if v != 0.0 {
            push(&|a, _| *slot(&mut a.misalignment) = v);
        }
        if gv != 0.0 {
            push(&|_, b| *slot(&mut b.gyro.misalignment) = gv);
        }
    }
    if s.angle_error != 0.0 {
        push(&|a, _| a.angle_error = s.angle_error);
    }
    if let Some(given) = i.initial.given() {
        for (k, v) in given.into_iter().enumerate() {
            if v != 0.0 {
                push(&|_, b| {
                    let mut x = [0.0; ins::STATE];
                    x[k] = v;
                    b.initial = ins::Initial::from_given(x);
                });
            }
        }
    }
    out
}

/// Per sampled time over [0, T] on `p` (t = 0 and every sub-step of at
/// most T/n): each figure's horizontal velocity and position error, as
/// the generators of their sign sets.
pub(super) type Generators = Vec<[Vec<Vector2<f64>>; 2]>;

pub(super) fn spread(figs: &[(Scenario, Ins)], p: &Profile, n: usize) -> Generators {
    let mut out = Vec::new();
    along(figs, p, n, |g| {
        out.push(g.clone());
        true
    });
    out
}

/// Walks every figure of `figs` along `p` side by side, handing `each`
/// their generators (velocity, position) at t = 0 and at every sub-step
/// of at most T/n, the same times for all, until `each` says stop
/// (false). Nothing is walked without figures.
pub(super) fn along(
    figs: &[(Scenario, Ins)],
    p: &Profile,
    n: usize,
    mut each: impl FnMut(&[Vec<Vector2<f64>>; 2]) -> bool,
) {
    let Some((first, _)) = figs.first() else {
        return;
    };
    let (end, h) = (first.duration, first.duration / n as f64);
    let dynamics: Vec<Dynamics> = figs.iter().map(|(s, i)| Dynamics::new(s, i)).collect();
    let starts: Vec<State> = figs
        .iter()
        .zip(&dynamics)
        .map(|((s, _), d)| d.initial_on(s, p))
        .collect();
    let forcing: Vec<Scenario> = figs.iter().map(|(s, _)| full(s)).collect();
    let mut walks: Vec<Walk> = dynamics
        .iter()
        .zip(&forcing)
        .zip(&starts)
        .map(|((d, s), x0)| Walk::new(d, s, p, x0, end, h))
        .collect();
    let mut gens = [
        Vec::with_capacity(figs.len()),
        Vec::with_capacity(figs.len()),
    ];
    let push = |gens: &mut [Vec<Vector2<f64>>; 2], x: &State| {
        gens[0].push(Vector2::new(x[3], x[4]));
        gens[1].push(Vector2::new(x[5], x[6]));
    };
    for x in &starts {
        push(&mut gens, x);
    }
    while each(&gens) {
        gens.iter_mut().for_each(Vec::clear);
        for w in &mut walks {
            let Some((_, x)) = w.advance() else { return };
            push(&mut gens, &x);
        }
    }
}

pub(super) fn worst_of(gens: &[Vec<Vector2<f64>>; 2]) -> Horizontal {
    Horizontal {
        velocity: signs::worst_norm(&gens[0]),
        position: signs::worst_norm(&gens[1]),
    }
}

/// The worst case over signs of the peaks over [0, T] (sampled).
pub(super) fn worst_peaks(figs: &[(Scenario, Ins)], p: &Profile) -> Horizontal {
    let mut top = highest(std::iter::empty());
    along(figs, p, WORST_SAMPLES, |g| {
        top = highest([top, worst_of(g)].into_iter());
        true
    });
    top
}

/// The largest velocity and the largest position error of `errors`.
pub(super) fn highest(errors: impl Iterator<Item = Horizontal>) -> Horizontal {
    errors.fold(
        Horizontal {
            velocity: 0.0,
            position: 0.0,
        },
        |a, b| Horizontal {
            velocity: a.velocity.max(b.velocity),
            position: a.position.max(b.position),
        },
    )
}

/// The worst case over signs at T.
pub(super) fn worst_at_t(figs: &[(Scenario, Ins)], p: &Profile) -> Horizontal {
    let gens = [3, 5].map(|c| {
        figs.iter()
            .map(|(s, i)| {
                let x = at_t(s, i, p);
                Vector2::new(x[c], x[c + 1])
            })
            .collect()
    });
    worst_of(&gens)
}

/// The horizontal errors at T turning continuously at `rate`, judged as
/// the sizing answers judge them: as entered, or in the worst case over
/// the figures' signs.
pub fn at_t_judged(s: &Scenario, i: &Ins, rate: f64, signs: Signs) -> Horizontal {
    at_t_judged_on(s, i, &Profile::turning(rate), signs)
}

/// [`at_t_judged`] on a mission flying `p`.
pub fn at_t_judged_on(s: &Scenario, i: &Ins, p: &Profile, signs: Signs) -> Horizontal {
    Judge::new(s, i, signs).at_t(p)
}
