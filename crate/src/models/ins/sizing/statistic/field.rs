//! One platform's picture under a statistic (module `statistic`): the
//! noise's 2 × 2 covariances of the horizontal velocity and position
//! errors at the output times, each noise term's and random constant's
//! share, and the fixed errors' vertices; the statistic over the times
//! and the first time it breaks the budgets. Units: SI.

use nalgebra::Vector2;

use super::super::judge::{figures, zeroed};
use super::super::*;
use super::Noisy;
use crate::models::ins::sim::envelope::grid_noise;
use crate::models::ins::sim::exact::exact;
use crate::models::ins::sim::Setup;
use crate::models::ins::with_constant;
use crate::sim::accuracy::Radii;
use crate::sim::montecarlo::grid_times;
use crate::sim::noise::{GyroNoise, Noise};

/// A 2 × 2 covariance.
pub(super) type Sig = [[f64; 2]; 2];

/// The noise's covariance of the horizontal velocity and position errors
/// at every output time on `scheme`, and those times.
pub(super) fn covariances(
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
pub(super) fn add(total: &mut [[Sig; 2]], term: &[[Sig; 2]]) {
    for (t, c) in total.iter_mut().zip(term) {
        for (a, b) in t.iter_mut().zip(c) {
            for (x, y) in a.iter_mut().flatten().zip(b.iter().flatten()) {
                *x += y;
            }
        }
    }
}

/// v·vᵀ.
pub(super) fn outer(v: &Vector2<f64>) -> Sig {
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
pub(super) fn terms(n: &Noise) -> Vec<(String, Noise)> {
    TERMS
        .iter()
        .map(|(name, keep)| (name.to_string(), keep(n)))
        .filter(|(_, alone)| !alone.is_zero() || !alone.gyro.is_zero())
        .collect()
}

/// The horizontal velocity and position errors of each state.
pub(super) fn pairs(states: &[State]) -> Vec<[Vector2<f64>; 2]> {
    states
        .iter()
        .map(|x| [Vector2::new(x[3], x[4]), Vector2::new(x[5], x[6])])
        .collect()
}

/// The fixed errors' candidates for the worst case at one output time, per
/// budget: `rest + β·unit` for each vertex (one, with the signs as entered).
#[derive(Clone, Default)]
pub(super) struct Vertices {
    rest: Vec<Vector2<f64>>,
    unit: Vec<Vector2<f64>>,
}

impl Vertices {
    /// From the generators of the rest (`free` signs or one as entered)
    /// and of the sized bias (`units`, signs free; empty without one).
    pub(super) fn of(rest: &[Vector2<f64>], free: bool, units: &[Vector2<f64>]) -> Vertices {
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

    pub(super) fn at(&self, k: usize, beta: f64) -> Vector2<f64> {
        self.rest[k] + self.unit[k] * beta
    }

    /// Whether the sized bias moves a vertex.
    pub(super) fn moved(&self) -> bool {
        self.unit.iter().any(|u| u.norm() > 0.0)
    }

    pub(super) fn largest_norm(&self, beta: f64) -> f64 {
        (0..self.rest.len())
            .map(|k| self.at(k, beta).norm())
            .fold(0.0, f64::max)
    }
}

/// One platform's picture under the statistic: per output time, the
/// noise's covariances and the statistic of the noise alone there.
pub(super) struct Field {
    pub(super) times: Vec<f64>,
    cov: Vec<[Sig; 2]>,
    /// q(0, Σ_j) per budget.
    alone: Vec<[f64; 2]>,
    p: f64,
}

impl Field {
    pub(super) fn new(times: Vec<f64>, cov: Vec<[Sig; 2]>, p: f64) -> Field {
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
    pub(super) fn floor(&self) -> Horizontal {
        let top = |c: usize| self.alone.iter().map(|a| a[c]).fold(0.0, f64::max);
        Horizontal {
            velocity: top(0),
            position: top(1),
        }
    }

    /// The statistic's largest value over the times, per budget `c`, with
    /// the fixed errors' vertices `v[j][c]` at `beta`.
    pub(super) fn worst(&self, v: &[[Vertices; 2]], beta: f64) -> Horizontal {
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
    pub(super) fn breaks_at(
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
    pub(super) fn first_break(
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
pub(super) fn generators(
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

/// The field of `scheme` flying `profile` (the noise's and the random
/// constants' covariances at the output times) and, with `shares`, each
/// term's and constant's own statistic's largest value over them, named.
pub(super) fn platform(
    s: &Scenario,
    i: &Ins,
    scheme: &Scheme,
    profile: &Profile,
    noisy: &Noisy,
    p: f64,
    shares: bool,
) -> Result<(Field, Vec<(String, Horizontal)>), Error> {
    let plan = noisy.simulation(scheme.clone(), Noise::default()).plan(s)?;
    let times = grid_times(&plan, noisy.points, s.duration);
    let mut cov: Vec<[Sig; 2]> = vec![[[[0.0; 2]; 2]; 2]; times.len()];
    let mut alone = Vec::new();
    // The terms are independent and the system linear: their covariances
    // add up to the noise's.
    let named = if shares {
        terms(&noisy.noise)
    } else if noisy.noise.is_zero() && noisy.noise.gyro.is_zero() {
        vec![]
    } else {
        vec![(String::new(), noisy.noise)]
    };
    for (name, n) in named {
        let (_, c) = covariances(s, i, scheme, noisy, n)?;
        add(&mut cov, &c);
        if shares {
            alone.push((name, Field::new(vec![], c, p).floor()));
        }
    }
    // A random constant's response is its figure's at σ, exactly.
    let (s0, i0) = zeroed(s, i);
    for k in &noisy.constants {
        let (ks, ki) = with_constant(&s0, &i0, k.slot, k.sigma);
        let path = pairs(&exact(&ks, &ki, profile, &times)?);
        let c: Vec<[Sig; 2]> = path.iter().map(|x| x.map(|v| outer(&v))).collect();
        add(&mut cov, &c);
        if shares {
            alone.push((
                format!("{} (a random constant, 1σ)", k.field),
                Field::new(vec![], c, p).floor(),
            ));
        }
    }
    Ok((Field::new(times, cov, p), alone))
}

/// The fixed errors' vertices at every output time of `times` on
/// `profile`, per budget.
pub(super) fn vertices(
    s: &Scenario,
    i: &Ins,
    profile: &Profile,
    times: &[f64],
    signs: Signs,
) -> Result<Vec<[Vertices; 2]>, Error> {
    let free = signs == Signs::Worst;
    Ok(generators(s, i, profile, times, signs)?
        .iter()
        .map(|g| [0, 1].map(|c| Vertices::of(&g[c], free, &[])))
        .collect())
}
