//! Sizing judged on a statistic of the horizontal error with noise
//! (docs/ins.md §8): the budget held by CEP50 or R95 of ‖(δv_N, δv_E)‖
//! and ‖(δr_N, δr_E)‖ at every output time on [0, T], the fixed errors and
//! the noise together. Units: SI.
//!
//! At output time t_j the error is e_j = μ_j + Σ_j^½·ξ: μ_j the fixed
//! errors' exact response (`sim::exact`), Σ_j the noise's covariance there,
//! propagated through the same interval maps the grid method draws its
//! runs from (`sim::grid`). The radius q(μ, Σ) holding e with probability
//! p is exact (`sim::accuracy`); q ≤ B is tested as P(‖e‖ ≤ B) ≥ p, one
//! integral. With the figures' signs free, μ_j ranges over a zonotope
//! (`sizing::signs`); the set {μ : q(μ, Σ) ≤ B} is convex (Prékopa: the
//! Gaussian measure of a shifted disc is log-concave in the shift), so
//! the worst sign choice is a vertex, one per arc of the generators.
//! Two bounds spare most integrals: ‖μ‖ ≤ q(μ, Σ) ≤ ‖μ‖ + q(0, Σ) for
//! p ≥ ½ (the first: ‖e‖ ≤ ‖μ‖ needs ξ on one side of a line through μ;
//! the second: ‖e‖ ≤ ‖μ‖ + ‖Σ^½ξ‖).
//!
//! Answers, each on the fixed and the rotating platform: the statistic's
//! largest value over the output times; the same of the noise alone (every
//! fixed error at zero: the least the statistic can be, whatever the
//! sensors' fixed errors) and of each source alone, the largest named;
//! the largest accelerometer and gyro bias (±β per axis with the signs
//! free, or β along the fixed-error answer's direction as entered),
//! bisected on the output times; the longest mission within [0, T] (the
//! last output time before the budget breaks); and the band of the sized
//! scheme's rates that meet the budget (`rate`).

mod bias;
mod field;
mod rate;

use nalgebra::Vector3;
use serde::Serialize;

use super::*;
use crate::sim::noise::Noise;
use crate::sim::{Method, Simulation};
use crate::sizing::Statistic;
use bias::stat_bias;
use field::{platform, vertices, Vertices};
pub use rate::{Breaks, LeastFloor, StatRate, STAT_SCAN_JUDGED};

/// The noise a statistic answer samples: its figures, the sample rate
/// its discrete model runs at, and the output times it is judged at.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Noisy {
    pub noise: Noise,
    /// Hz.
    pub sample_rate: f64,
    /// Output times on [0, T], both ends included.
    pub points: usize,
    /// The turn-on figures given as random constants (their values 0 in
    /// the scenario).
    pub constants: Vec<crate::random::Constant>,
}

impl Noisy {
    /// The simulation whose noise model the answers propagate: `noise`
    /// on `rotation`, at this sample rate and these output times.
    pub fn simulation(&self, rotation: Scheme, noise: Noise) -> Simulation {
        Simulation {
            sample_rate: self.sample_rate,
            rotation,
            noise,
            tilt: [0.0; 2],
            seed: 0,
            runs: 2,
            points: self.points,
            compare: vec![],
            method: Method::Grid,
            constants: vec![],
        }
    }
}

/// One source of error alone: its statistic's largest value over the
/// output times, and that as a share of the budget.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SourceValue {
    /// In words.
    pub source: String,
    pub errors: Horizontal,
    pub ratio: f64,
}

/// The largest bias of one kind on one platform under the statistic.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StatBias {
    /// β (m/s² or rad/s); `None` when unreachable or when no bias of this
    /// kind moves the errors.
    pub magnitude: Option<f64>,
    /// That bias, instrument axes (the worst signs, or the fixed-error
    /// answer's direction).
    pub bias: Option<Vector3<f64>>,
    pub limited_by: Option<Quantity>,
    /// The budget breaks with this bias at zero.
    pub unreachable: bool,
}

/// Whether the statistic's answers scan their band of rates or leave it
/// to [`statistic_rates`] (a page's second worker, beside the answers).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rates {
    Scanned,
    Apart,
}

/// The band of rates under the requirement's statistic (`StatRate`) of
/// `scheme` (continuous rotation at ω when `None`) with `noisy`'s noise,
/// alone: what [`Rates::Apart`] leaves out of the answers. `None` when
/// the scheme has no rate to scan.
pub fn statistic_rates(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    scheme: Option<&Scheme>,
    noisy: &Noisy,
    progress: OnProgress,
) -> Result<Option<StatRate>, Error> {
    let sized = Sized::new(s, scheme)?;
    let p = req
        .statistic
        .unwrap_or(Statistic::Cep50)
        .probability()
        .ok_or_else(|| {
            Error::field(
                "requirement.statistic",
                "the band of rates under a statistic needs \"cep50\" or \"r95\"".into(),
            )
        })?;
    let steps = 1.0 + STAT_SCAN_JUDGED;
    let mut step = stepper(progress, steps);
    rate::stat_rate(s, i, req, &sized, noisy, p, None, &mut step)
}

/// The sizing answers judged on a statistic (module doc).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StatisticAnswer {
    pub statistic: Statistic,
    /// What the answers hold, in words.
    pub criterion: String,
    pub noise: Noisy,
    /// The statistic's largest value over the output times, fixed errors
    /// and noise together.
    pub worst: Pair<Horizontal>,
    pub meets: Pair<bool>,
    /// The same for the noise alone: the least the statistic can be,
    /// whatever the fixed errors.
    pub floor: Pair<Horizontal>,
    /// Whether the noise alone meets the budget on either platform.
    pub reachable: bool,
    /// Each source alone (the fixed errors together, each noise term), the
    /// largest share of the budget first.
    pub sources: Pair<Vec<SourceValue>>,
    pub bias: Pair<StatBias>,
    pub gyro_bias: Pair<StatBias>,
    /// The last output time before the budget breaks (`None` with
    /// `searched_to` = T when it holds throughout).
    pub duration: Pair<TimeAnswer>,
    /// The band of the sized scheme's rates that meet the budget, `None`
    /// when the scheme has no rate to scan or the band was left apart
    /// ([`Rates::Apart`]).
    pub rate: Option<StatRate>,
    /// The answer in words, from the numbers above.
    pub verdict: String,
}

/// The statistic's answers (module doc) for a validated scenario, INS
/// settings, requirement (its statistic a radius), the sized scheme and
/// the fixed-error answers `fixed_answers` (their bias directions).
#[allow(clippy::too_many_arguments)]
pub(super) fn statistic_answer(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    sized: &Sized,
    noisy: &Noisy,
    fixed_answers: &InsSizing,
    rates: Rates,
    step: &mut dyn FnMut() -> Result<(), Error>,
) -> Result<StatisticAnswer, Error> {
    let statistic = req.statistic.unwrap_or(Statistic::Cep50);
    let p = statistic
        .probability()
        .expect("the statistic answers judge a radius");
    let signs = req.signs.unwrap_or(Signs::Worst);
    let budgets = crate::sizing::linear::budgets(req);
    let schemes = [Scheme::Fixed, sized.scheme.clone()];
    let profiles = [Profile::turning(0.0), sized.profile().clone()];
    let mut fields = Vec::new();
    for (scheme, profile) in schemes.iter().zip(&profiles) {
        step()?;
        fields.push(platform(s, i, scheme, profile, noisy, p, true)?);
    }

    let mut out_worst = Vec::new();
    let mut out_sources = Vec::new();
    let mut out_duration = Vec::new();
    let mut out_bias = Vec::new();
    let mut out_gyro = Vec::new();
    for (k, (field, alone)) in fields.iter().enumerate() {
        step()?;
        let prof = &profiles[k];
        let v = vertices(s, i, prof, &field.times, signs)?;
        let worst = field.worst(&v, 0.0);
        let list = sources(req, &v, alone);
        out_sources.push(list);
        let mut hint = 0;
        out_duration.push(match field.first_break(&v, 0.0, &budgets, &mut hint) {
            None => TimeAnswer {
                duration: None,
                limited_by: None,
                searched_to: Some(s.duration),
            },
            Some((j, q)) => TimeAnswer {
                duration: Some(if j == 0 { 0.0 } else { field.times[j - 1] }),
                limited_by: Some(q),
                searched_to: None,
            },
        });
        out_worst.push(worst);
        for kind in [Kind::Accelerometer, Kind::Gyro] {
            let answer = match kind {
                Kind::Accelerometer => &fixed_answers.bias,
                Kind::Gyro => &fixed_answers.gyro_bias,
            };
            let det = if k == 0 {
                answer.fixed
            } else {
                answer.rotating
            };
            let b = stat_bias(s, i, prof, field, kind, &det, signs, &budgets)?;
            match kind {
                Kind::Accelerometer => out_bias.push(b),
                Kind::Gyro => out_gyro.push(b),
            }
        }
    }
    step()?;
    let pair = |v: &[Horizontal]| Pair {
        fixed: v[0],
        rotating: v[1],
    };
    let worst = pair(&out_worst);
    let floor = Pair {
        fixed: fields[0].0.floor(),
        rotating: fields[1].0.floor(),
    };
    let meets = Pair {
        fixed: req.ratio_of(&worst.fixed).0 <= 1.0,
        rotating: req.ratio_of(&worst.rotating).0 <= 1.0,
    };
    let rate = match rates {
        Rates::Scanned => rate::stat_rate(s, i, req, sized, noisy, p, Some(meets.fixed), step)?,
        Rates::Apart => None,
    };
    let reachable = req.ratio_of(&floor.fixed).0 <= 1.0 || req.ratio_of(&floor.rotating).0 <= 1.0;
    let sources = Pair {
        rotating: out_sources.pop().expect("two platforms"),
        fixed: out_sources.pop().expect("two platforms"),
    };
    let criterion = format!(
        "{} of the horizontal {} error, the fixed errors and the noise together, within the budget at every one of {} output times on [0, T]",
        statistic.name(),
        match (req.position.is_some(), req.velocity.is_some()) {
            (true, true) => "position and velocity",
            (true, false) => "position",
            _ => "velocity",
        },
        noisy.points
    );
    let verdict = verdict(statistic, req, &worst, &meets, &floor, reachable, &sources);
    Ok(StatisticAnswer {
        statistic,
        criterion,
        noise: noisy.clone(),
        worst,
        meets,
        floor,
        reachable,
        sources,
        bias: Pair {
            fixed: out_bias[0],
            rotating: out_bias[1],
        },
        gyro_bias: Pair {
            fixed: out_gyro[0],
            rotating: out_gyro[1],
        },
        duration: Pair {
            fixed: out_duration[0],
            rotating: out_duration[1],
        },
        rate,
        verdict,
    })
}

/// Each source alone on one platform, the largest share of the budget
/// first: the fixed errors together (their vertices `v`) and each noise
/// term and random constant (`alone`).
fn sources(
    req: &Requirement,
    v: &[[Vertices; 2]],
    alone: &[(String, Horizontal)],
) -> Vec<SourceValue> {
    let fixed_only = Horizontal {
        velocity: v.iter().map(|x| x[0].largest_norm(0.0)).fold(0.0, f64::max),
        position: v.iter().map(|x| x[1].largest_norm(0.0)).fold(0.0, f64::max),
    };
    let mut list: Vec<SourceValue> = std::iter::once((
        "the fixed errors (every signed figure)".to_string(),
        fixed_only,
    ))
    .chain(alone.iter().cloned())
    .filter(|(_, e)| e.velocity > 0.0 || e.position > 0.0)
    .map(|(name, e)| SourceValue {
        source: name.to_string(),
        errors: e,
        ratio: req.ratio_of(&e).0,
    })
    .collect();
    // Shares equal but for rounding keep the order they are listed in.
    let key = |v: &SourceValue| -crate::math::round_significant(v.ratio, 9);
    list.sort_by(|a, b| key(a).total_cmp(&key(b)));
    list
}

/// The answer in words, from the numbers.
fn verdict(
    statistic: Statistic,
    req: &Requirement,
    worst: &Pair<Horizontal>,
    meets: &Pair<bool>,
    floor: &Pair<Horizontal>,
    reachable: bool,
    sources: &Pair<Vec<SourceValue>>,
) -> String {
    let name = statistic.name();
    let shown = |h: &Horizontal| {
        let (_, q) = req.ratio_of(h);
        match q {
            Quantity::Position => format!(
                "{} m",
                crate::error::shown(crate::math::round_significant(h.position, 4))
            ),
            Quantity::Velocity => format!(
                "{} m/s",
                crate::error::shown(crate::math::round_significant(h.velocity, 4))
            ),
        }
    };
    let budget = match (req.position, req.velocity) {
        (Some(p), None) => format!("{name} ≤ {} m", crate::error::shown(p)),
        (None, Some(v)) => format!("{name} ≤ {} m/s", crate::error::shown(v)),
        (Some(p), Some(v)) => format!(
            "{name} ≤ {} m and ≤ {} m/s",
            crate::error::shown(p),
            crate::error::shown(v)
        ),
        (None, None) => name.to_string(),
    };
    let met = match (meets.fixed, meets.rotating) {
        (true, true) | (false, false) => format!(
            "{} ({} fixed, {} rotating at most)",
            if meets.fixed {
                "met on both platforms"
            } else {
                "not met"
            },
            shown(&worst.fixed),
            shown(&worst.rotating)
        ),
        (fixed, _) => {
            let (yes, no) = if fixed {
                (("fixed", &worst.fixed), ("rotating", &worst.rotating))
            } else {
                (("rotating", &worst.rotating), ("fixed", &worst.fixed))
            };
            format!(
                "met on the {} platform ({} at most), not on the {} ({})",
                yes.0,
                shown(yes.1),
                no.0,
                shown(no.1)
            )
        }
    };
    let best_floor = if req.ratio_of(&floor.rotating).0 <= req.ratio_of(&floor.fixed).0 {
        (&floor.rotating, "rotating", &sources.rotating)
    } else {
        (&floor.fixed, "fixed", &sources.fixed)
    };
    let top = best_floor
        .2
        .iter()
        .find(|s| !s.source.starts_with("the fixed errors"));
    if reachable {
        let rest = if meets.fixed || meets.rotating {
            String::new()
        } else {
            format!(
                "; the noise alone leaves {} ({}), so smaller fixed errors would meet it",
                shown(best_floor.0),
                best_floor.1
            )
        };
        format!("{budget} over [0, T]: {met}{rest}")
    } else {
        let cause = top.map_or(String::new(), |t| {
            format!(": {} alone gives {}", t.source, shown(&t.errors))
        });
        format!(
            "{budget} over [0, T] is not reachable with this noise{cause}; the least {name} the noise leaves is {} ({}), whatever the fixed errors",
            shown(best_floor.0),
            best_floor.1
        )
    }
}
