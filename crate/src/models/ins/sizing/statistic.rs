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
//! last output time before the budget breaks).

use nalgebra::{Vector2, Vector3};
use serde::Serialize;

use super::bias::Kind;
use super::judge::{figures, zeroed};
use super::*;
use crate::models::ins::sim::envelope::grid_noise;
use crate::models::ins::sim::exact::exact;
use crate::models::ins::sim::Setup;
use crate::models::ins::with_constant;
use crate::sim::accuracy::Radii;
use crate::sim::montecarlo::grid_times;
use crate::sim::noise::{GyroNoise, Noise};
use crate::sim::{Method, Simulation};
use crate::sizing::Statistic;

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
    /// The answer in words, from the numbers above.
    pub verdict: String,
}

/// A 2 × 2 covariance.
type Sig = [[f64; 2]; 2];

/// The noise's covariance of the horizontal velocity and position errors
/// at every output time on `scheme`, and those times.
fn covariances(
    s: &Scenario,
    i: &Ins,
    scheme: &Scheme,
    noisy: &Noisy,
    noise: Noise,
) -> Result<(Vec<f64>, Vec<[Sig; 2]>), Error> {
    let sim = noisy.simulation(scheme.clone(), noise);
    let plan = sim.plan(s)?;
    let setup = Setup::new(s, i, &sim, &plan);
    let g = grid_noise(&setup, noisy.points);
    let block = |c: &nalgebra::SMatrix<f64, { ins::STATE }, { ins::STATE }>, k: usize| {
        [
            [c[(k, k)], c[(k, k + 1)]],
            [c[(k + 1, k)], c[(k + 1, k + 1)]],
        ]
    };
    Ok((
        grid_times(&plan, noisy.points, s.duration),
        g.covariance()
            .iter()
            .map(|c| [block(c, 3), block(c, 5)])
            .collect(),
    ))
}

/// `total += term`, time by time.
fn add(total: &mut [[Sig; 2]], term: &[[Sig; 2]]) {
    for (t, c) in total.iter_mut().zip(term) {
        for (a, b) in t.iter_mut().zip(c) {
            for (x, y) in a.iter_mut().flatten().zip(b.iter().flatten()) {
                *x += y;
            }
        }
    }
}

/// v·vᵀ.
fn outer(v: &Vector2<f64>) -> Sig {
    [[v.x * v.x, v.x * v.y], [v.y * v.x, v.y * v.y]]
}

/// A noise with one term of the given one kept, the rest zero.
type Keep = fn(&Noise) -> Noise;

/// Each noise term, named, and how to keep it alone.
const TERMS: [(&str, Keep); 6] = [
    ("the accelerometers' velocity random walk", |n| Noise {
        vrw: n.vrw,
        ..Noise::default()
    }),
    ("the accelerometers' bias instability", |n| Noise {
        bias_instability: n.bias_instability,
        correlation_time: n.correlation_time,
        ..Noise::default()
    }),
    ("the accelerometers' bias random walk", |n| Noise {
        bias_random_walk: n.bias_random_walk,
        ..Noise::default()
    }),
    ("the gyros' angle random walk", |n| Noise {
        gyro: GyroNoise {
            arw: n.gyro.arw,
            ..GyroNoise::default()
        },
        ..Noise::default()
    }),
    ("the gyros' bias instability", |n| Noise {
        gyro: GyroNoise {
            bias_instability: n.gyro.bias_instability,
            correlation_time: n.gyro.correlation_time,
            ..GyroNoise::default()
        },
        ..Noise::default()
    }),
    ("the gyros' rate random walk", |n| Noise {
        gyro: GyroNoise {
            rate_random_walk: n.gyro.rate_random_walk,
            ..GyroNoise::default()
        },
        ..Noise::default()
    }),
];

/// Each nonzero noise term alone, named.
fn terms(n: &Noise) -> Vec<(String, Noise)> {
    TERMS
        .iter()
        .map(|(name, keep)| (name.to_string(), keep(n)))
        .filter(|(_, alone)| !alone.is_zero() || !alone.gyro.is_zero())
        .collect()
}

/// The horizontal velocity and position errors of each state.
fn pairs(states: &[State]) -> Vec<[Vector2<f64>; 2]> {
    states
        .iter()
        .map(|x| [Vector2::new(x[3], x[4]), Vector2::new(x[5], x[6])])
        .collect()
}

/// The fixed errors' candidates for the worst case at one output time, per
/// budget: `rest + β·unit` for each vertex (one, with the signs as entered).
#[derive(Clone, Default)]
struct Vertices {
    rest: Vec<Vector2<f64>>,
    unit: Vec<Vector2<f64>>,
}

impl Vertices {
    /// From the generators of the rest (`free` signs or one as entered)
    /// and of the sized bias (`units`, signs free; empty without one).
    fn of(rest: &[Vector2<f64>], free: bool, units: &[Vector2<f64>]) -> Vertices {
        if !free {
            let sum = |g: &[Vector2<f64>]| g.iter().fold(Vector2::zeros(), |a, b| a + b);
            return Vertices {
                rest: vec![sum(rest)],
                unit: vec![sum(units)],
            };
        }
        let gens: Vec<Vector2<f64>> = rest.iter().chain(units).copied().collect();
        let m = rest.len();
        let mut v = Vertices::default();
        for pattern in signs::patterns(&gens) {
            let sum = |r: std::ops::Range<usize>| {
                r.fold(Vector2::zeros(), |acc, k| acc + gens[k] * pattern[k])
            };
            v.rest.push(sum(0..m));
            v.unit.push(sum(m..gens.len()));
        }
        v
    }

    fn at(&self, k: usize, beta: f64) -> Vector2<f64> {
        self.rest[k] + self.unit[k] * beta
    }

    fn largest_norm(&self, beta: f64) -> f64 {
        (0..self.rest.len())
            .map(|k| self.at(k, beta).norm())
            .fold(0.0, f64::max)
    }
}

/// One platform's picture under the statistic: per output time, the
/// noise's covariances and the statistic of the noise alone there.
struct Field {
    times: Vec<f64>,
    cov: Vec<[Sig; 2]>,
    /// q(0, Σ_j) per budget.
    alone: Vec<[f64; 2]>,
    p: f64,
}

impl Field {
    fn new(times: Vec<f64>, cov: Vec<[Sig; 2]>, p: f64) -> Field {
        let mut near = [None; 2];
        let alone = cov
            .iter()
            .map(|pair| {
                let q = [0, 1].map(|c| Radii::radius_near([0.0; 2], pair[c], p, near[c]));
                near = q.map(Some);
                q
            })
            .collect();
        Field {
            times,
            cov,
            alone,
            p,
        }
    }

    /// The largest statistic over the output times of the noise alone.
    fn floor(&self) -> Horizontal {
        let top = |c: usize| self.alone.iter().map(|a| a[c]).fold(0.0, f64::max);
        Horizontal {
            velocity: top(0),
            position: top(1),
        }
    }

    /// The statistic's largest value over the times, per budget `c`, with
    /// the fixed errors' vertices `v[j][c]` at `beta`.
    fn worst(&self, v: &[[Vertices; 2]], beta: f64) -> Horizontal {
        let top = |c: usize| {
            let mut order: Vec<(f64, usize)> = v
                .iter()
                .enumerate()
                .map(|(j, vj)| (vj[c].largest_norm(beta) + self.alone[j][c], j))
                .collect();
            order.sort_by(|a, b| b.0.total_cmp(&a.0));
            let mut best = 0.0f64;
            for (upper, j) in order {
                if upper <= best {
                    break;
                }
                let vc = &v[j][c];
                for k in 0..vc.rest.len() {
                    let m = vc.at(k, beta);
                    let (mu, sigma) = ([m.x, m.y], self.cov[j][c]);
                    // One integral tells whether its radius can beat the
                    // best so far; the root only when it does.
                    if m.norm() + self.alone[j][c] > best
                        && (best == 0.0 || Radii::within(mu, sigma, best) < self.p)
                    {
                        let r = Radii::radius_near(mu, sigma, self.p, (best > 0.0).then_some(best));
                        best = best.max(r);
                    }
                }
            }
            best
        };
        Horizontal {
            velocity: top(0),
            position: top(1),
        }
    }

    /// Whether the budgets hold at time j with the vertices at `beta`:
    /// `None` when they do, else the budget that breaks.
    fn breaks_at(
        &self,
        j: usize,
        v: &[Vertices; 2],
        beta: f64,
        budgets: &[(Quantity, f64, usize)],
    ) -> Option<Quantity> {
        for &(q, b, c) in budgets {
            let vc = &v[c];
            for k in 0..vc.rest.len() {
                let mu = vc.at(k, beta);
                let n = mu.norm();
                if n > b {
                    return Some(q);
                }
                if n + self.alone[j][c] <= b {
                    continue;
                }
                if Radii::within([mu.x, mu.y], self.cov[j][c], b) < self.p {
                    return Some(q);
                }
            }
        }
        None
    }

    /// The first output time the budgets break, and which.
    fn first_break(
        &self,
        v: &[[Vertices; 2]],
        beta: f64,
        budgets: &[(Quantity, f64, usize)],
        hint: &mut usize,
    ) -> Option<(usize, Quantity)> {
        // The time that broke last is tried first: a bisection's answers
        // mostly break where the one before did.
        if let Some(q) = self.breaks_at(*hint, &v[*hint], beta, budgets) {
            return Some((*hint, q));
        }
        for (j, vj) in v.iter().enumerate() {
            if let Some(q) = self.breaks_at(j, vj, beta, budgets) {
                *hint = j;
                return Some((j, q));
            }
        }
        None
    }
}

/// Per output time, the generators of the fixed errors (each figure
/// alone with the signs free, or the errors as entered).
fn generators(
    s: &Scenario,
    i: &Ins,
    p: &Profile,
    times: &[f64],
    signs: Signs,
) -> Result<Vec<[Vec<Vector2<f64>>; 2]>, Error> {
    let figs = match signs {
        Signs::Worst => figures(s, i),
        Signs::AsEntered => vec![(s.clone(), *i)],
    };
    let paths = figs
        .iter()
        .map(|(fs, fi)| exact(fs, fi, p, times).map(|x| pairs(&x)))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((0..times.len())
        .map(|j| [0, 1].map(|c| paths.iter().map(|path| path[j][c]).collect()))
        .collect())
}

/// The statistic's answers (module doc) for a validated scenario, INS
/// settings, requirement (its statistic a radius), the sized scheme and
/// the fixed-error answers `fixed_answers` (their bias directions).
pub(super) fn statistic_answer(
    s: &Scenario,
    i: &Ins,
    req: &Requirement,
    sized: &Sized,
    noisy: &Noisy,
    fixed_answers: &InsSizing,
    step: &mut dyn FnMut() -> Result<(), Error>,
) -> Result<StatisticAnswer, Error> {
    let statistic = req.statistic.unwrap_or(Statistic::Cep50);
    let p = statistic
        .probability()
        .expect("the statistic answers judge a radius");
    let signs = req.signs.unwrap_or(Signs::Worst);
    let free = signs == Signs::Worst;
    let budgets = crate::sizing::linear::budgets(req);
    let schemes = [Scheme::Fixed, sized.scheme.clone()];
    let profiles = [Profile::turning(0.0), sized.profile().clone()];
    let named = terms(&noisy.noise);

    let mut fields = Vec::new();
    for (scheme, profile) in schemes.iter().zip(&profiles) {
        step()?;
        // The terms are independent and the system linear: their
        // covariances add up to the noise's.
        let plan = noisy.simulation(scheme.clone(), Noise::default()).plan(s)?;
        let times = grid_times(&plan, noisy.points, s.duration);
        let mut cov: Vec<[Sig; 2]> = vec![[[[0.0; 2]; 2]; 2]; times.len()];
        let mut alone = Vec::new();
        for (name, n) in &named {
            let (_, c) = covariances(s, i, scheme, noisy, *n)?;
            add(&mut cov, &c);
            alone.push((name.clone(), Field::new(vec![], c, p).floor()));
        }
        // A random constant's response is its figure's at σ, exactly.
        let (s0, i0) = zeroed(s, i);
        for k in &noisy.constants {
            let (ks, ki) = with_constant(&s0, &i0, k.slot, k.sigma);
            let path = pairs(&exact(&ks, &ki, profile, &times)?);
            let c: Vec<[Sig; 2]> = path.iter().map(|x| x.map(|v| outer(&v))).collect();
            add(&mut cov, &c);
            alone.push((
                format!("{} (a random constant, 1σ)", k.field),
                Field::new(vec![], c, p).floor(),
            ));
        }
        fields.push((Field::new(times, cov, p), alone));
    }

    let mut out_worst = Vec::new();
    let mut out_sources = Vec::new();
    let mut out_duration = Vec::new();
    let mut out_bias = Vec::new();
    let mut out_gyro = Vec::new();
    for (k, (field, alone)) in fields.iter().enumerate() {
        step()?;
        let prof = &profiles[k];
        let gens = generators(s, i, prof, &field.times, signs)?;
        let v: Vec<[Vertices; 2]> = gens
            .iter()
            .map(|g| [0, 1].map(|c| Vertices::of(&g[c], free, &[])))
            .collect();
        let worst = field.worst(&v, 0.0);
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
        verdict,
    })
}

/// The largest bias of `kind` on `prof` under the statistic: bisected on
/// the output times from the fixed-error answer `det` (an upper bound:
/// the statistic is at least the fixed errors' norm).
#[allow(clippy::too_many_arguments)]
fn stat_bias(
    s: &Scenario,
    i: &Ins,
    prof: &Profile,
    field: &Field,
    kind: Kind,
    det: &InsBiasAnswer,
    signs: Signs,
    budgets: &[(Quantity, f64, usize)],
) -> Result<StatBias, Error> {
    let none = StatBias {
        magnitude: None,
        bias: None,
        limited_by: None,
        unreachable: false,
    };
    let free = signs == Signs::Worst;
    let (rs, ri) = kind.with(s, i, &Vector3::zeros());
    let rest = generators(&rs, &ri, prof, &field.times, signs)?;
    // The sized bias's generators: a unit bias on each axis (signs free),
    // or the fixed-error answer's direction (as entered).
    let (s0, i0) = zeroed(s, i);
    let units: Vec<(Scenario, Ins)> = if free {
        kind.axes()
            .iter()
            .map(|&a| {
                let mut e = Vector3::zeros();
                e[a] = 1.0;
                kind.with(&s0, &i0, &e)
            })
            .collect()
    } else {
        match (det.bias, det.magnitude) {
            (Some(b), Some(m)) if m > 0.0 => vec![kind.with(&s0, &i0, &(b / m))],
            _ => vec![],
        }
    };
    let unit_paths = units
        .iter()
        .map(|(us, ui)| exact(us, ui, prof, &field.times).map(|x| pairs(&x)))
        .collect::<Result<Vec<_>, _>>()?;
    let v: Vec<[Vertices; 2]> = rest
        .iter()
        .enumerate()
        .map(|(j, r)| {
            [0, 1].map(|c| {
                let u: Vec<Vector2<f64>> = unit_paths.iter().map(|p| p[j][c]).collect();
                Vertices::of(&r[c], free, &u)
            })
        })
        .collect();
    let mut hint = 0;
    if field.first_break(&v, 0.0, budgets, &mut hint).is_some() {
        return Ok(StatBias {
            unreachable: true,
            ..none
        });
    }
    let moved = v
        .iter()
        .any(|x| x.iter().any(|c| c.unit.iter().any(|u| u.norm() > 0.0)));
    if !moved {
        return Ok(none);
    }
    let mut hi = det.magnitude.filter(|m| *m > 0.0).unwrap_or(1e-9);
    let mut lo = 0.0;
    let mut broke = None;
    for _ in 0..200 {
        match field.first_break(&v, hi, budgets, &mut hint) {
            Some((_, q)) => {
                broke = Some(q);
                break;
            }
            None => {
                lo = hi;
                hi *= 2.0;
            }
        }
    }
    let Some(mut limited) = broke else {
        return Ok(none);
    };
    while hi - lo > 1e-6 * hi {
        let mid = 0.5 * (lo + hi);
        match field.first_break(&v, mid, budgets, &mut hint) {
            Some((_, q)) => {
                hi = mid;
                limited = q;
            }
            None => lo = mid,
        }
    }
    let mut bias = Vector3::zeros();
    match (free, det.bias, det.magnitude) {
        (true, Some(b), _) => {
            for &a in kind.axes() {
                bias[a] = lo * b[a].signum();
            }
        }
        (true, None, _) => {
            for &a in kind.axes() {
                bias[a] = lo;
            }
        }
        (false, Some(b), Some(m)) if m > 0.0 => bias = b * (lo / m),
        _ => {}
    }
    Ok(StatBias {
        magnitude: Some(lo),
        bias: Some(bias),
        limited_by: Some(limited),
        unreachable: false,
    })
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
        (true, true) => format!(
            "met on both platforms ({} fixed, {} rotating at most)",
            shown(&worst.fixed),
            shown(&worst.rotating)
        ),
        (false, true) => format!(
            "met on the rotating platform ({} at most), not on the fixed ({})",
            shown(&worst.rotating),
            shown(&worst.fixed)
        ),
        (true, false) => format!(
            "met on the fixed platform ({} at most), not on the rotating ({})",
            shown(&worst.fixed),
            shown(&worst.rotating)
        ),
        (false, false) => format!(
            "not met ({} fixed, {} rotating at most)",
            shown(&worst.fixed),
            shown(&worst.rotating)
        ),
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
