//! Horizontal accuracy as navigation specifies it: the radius that holds
//! the horizontal position error with a given probability — CEP50 (50 %),
//! R95 (95 %) — and 2DRMS = 2·√E‖e‖², for an error e = μ + Σ^½·ξ (μ the
//! noiseless offset, Σ the 2 × 2 covariance of the noise, ξ standard
//! normal), exactly, or from runs.
//!
//! Exactly: in Σ's eigenbasis e = (x₁, x₂) with x_i ~ N(m_i, s_i²)
//! independent (s₁ ≥ s₂), and
//! `P(‖e‖ ≤ r) = ∫ φ((r sin θ − m₂)/s₂)/s₂ · [Φ((r cos θ − m₁)/s₁) − Φ((−r cos θ − m₁)/s₁)] · r cos θ dθ`
//! over θ ∈ [−π/2, π/2] (x₂ = r sin θ), integrated where φ is not
//! negligible (±9 σ₂) by Gauss–Legendre on each side of x₂'s mean (the
//! integrand is smooth there: θ takes the square root out of the strip's
//! half-width √(r² − x₂²)); with s₂ = 0 it is the
//! one-dimensional closed form, with Σ = 0 a step at ‖μ‖. The radius is
//! the root of `P(‖e‖ ≤ r) = p` by Newton's iteration on P and the
//! density of ‖e‖ (from the same nodes), kept inside a bracket, to a
//! relative 1e-12 (the error a step leaves, judged from the last two
//! steps; a step that would leave the bracket bisects).
//! 2DRMS = 2·√(‖μ‖² + tr Σ). From runs: the 50 % and 95 % quantiles of
//! the runs' ‖e‖ (as the Monte Carlo's quantiles interpolate) and
//! 2·√(mean ‖e‖²). Units: those of e (m).

use serde::{Deserialize, Serialize};

use super::summary::quantile;

/// CEP50, R95 and 2DRMS of one horizontal position error (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Radii {
    pub cep50: f64,
    pub r95: f64,
    pub two_drms: f64,
}

impl Radii {
    /// Exactly, for the offset `mu` and the covariance `sigma` (symmetric,
    /// positive semi-definite).
    pub fn exact(mu: [f64; 2], sigma: [[f64; 2]; 2]) -> Radii {
        Radii::exact_near(mu, sigma, None)
    }

    /// [`Radii::exact`], the search started about `near` (the radii of a
    /// neighbouring time): the same radii, found sooner.
    pub fn exact_near(mu: [f64; 2], sigma: [[f64; 2]; 2], near: Option<&Radii>) -> Radii {
        let d = Disc::new(mu, sigma);
        Radii {
            cep50: d.radius(0.5, near.map(|r| r.cep50)),
            r95: d.radius(0.95, near.map(|r| r.r95)),
            two_drms: 2.0
                * (mu[0] * mu[0] + mu[1] * mu[1] + sigma[0][0] + sigma[1][1])
                    .max(0.0)
                    .sqrt(),
        }
    }

    /// The radius holding `mu + Σ^½·ξ` with probability `p` ∈ (0, 1), exactly.
    pub fn radius(mu: [f64; 2], sigma: [[f64; 2]; 2], p: f64) -> f64 {
        Radii::radius_near(mu, sigma, p, None)
    }

    /// [`Radii::radius`], the search started about `near` (a neighbouring
    /// time's radius): the same radius, found sooner.
    pub fn radius_near(mu: [f64; 2], sigma: [[f64; 2]; 2], p: f64, near: Option<f64>) -> f64 {
        Disc::new(mu, sigma).radius(p, near)
    }

    /// P(‖mu + Σ^½·ξ‖ ≤ r), exactly: whether a radius `r` holds the error
    /// with probability p is whether this is ≥ p, one integral and no root.
    pub fn within(mu: [f64; 2], sigma: [[f64; 2]; 2], r: f64) -> f64 {
        Disc::new(mu, sigma).cdf(r)
    }

    /// From the runs' errors (≥ 1 of them).
    pub fn of_runs(errors: &[[f64; 2]]) -> Radii {
        let mut r: Vec<f64> = errors
            .iter()
            .map(|e| crate::math::hypot(e[0], e[1]))
            .collect();
        let mean_square = r.iter().map(|x| x * x).sum::<f64>() / r.len() as f64;
        r.sort_by(f64::total_cmp);
        Radii {
            cep50: quantile(&r, 0.5),
            r95: quantile(&r, 0.95),
            two_drms: 2.0 * mean_square.sqrt(),
        }
    }
}

/// A Monte Carlo's horizontal position accuracy: exactly at each grid
/// time, from the noiseless path and the noise's covariance there; at T
/// exactly and from the runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Accuracy {
    /// CEP50 at each grid time, exact (m).
    pub cep50: Vec<f64>,
    /// R95 at each grid time, exact (m).
    pub r95: Vec<f64>,
    /// 2DRMS at each grid time, exact (m).
    pub two_drms: Vec<f64>,
    /// At T, exact.
    pub at_t: Radii,
    /// At T, from the runs.
    pub runs_at_t: Radii,
}

impl Accuracy {
    /// From the noiseless offsets and the covariances at the grid times
    /// (the last at T) and the runs' errors at T.
    pub fn new(mu: &[[f64; 2]], sigma: &[[[f64; 2]; 2]], runs_at_t: &[[f64; 2]]) -> Accuracy {
        let mut exact: Vec<Radii> = Vec::with_capacity(mu.len());
        for (m, s) in mu.iter().zip(sigma) {
            // The radii vary smoothly in time: the line through the last
            // two is the closer start.
            let guess = match exact.as_slice() {
                [.., a, b] => Some(Radii {
                    cep50: 2.0 * b.cep50 - a.cep50,
                    r95: 2.0 * b.r95 - a.r95,
                    two_drms: 0.0,
                }),
                [.., b] => Some(*b),
                [] => None,
            };
            let r = Radii::exact_near(*m, *s, guess.as_ref());
            exact.push(r);
        }
        Accuracy {
            cep50: exact.iter().map(|r| r.cep50).collect(),
            r95: exact.iter().map(|r| r.r95).collect(),
            two_drms: exact.iter().map(|r| r.two_drms).collect(),
            at_t: *exact.last().expect("two grid points at least"),
            runs_at_t: Radii::of_runs(runs_at_t),
        }
    }
}

/// The standard normal's cumulative distribution Φ.
fn big_phi(x: f64) -> f64 {
    0.5 * crate::math::erfc(-x * std::f64::consts::FRAC_1_SQRT_2)
}

/// e in Σ's eigenbasis (module doc).
struct Disc {
    m: [f64; 2],
    s: [f64; 2],
}

impl Disc {
    fn new(mu: [f64; 2], sigma: [[f64; 2]; 2]) -> Disc {
        let (a, b, c) = (sigma[0][0], 0.5 * (sigma[0][1] + sigma[1][0]), sigma[1][1]);
        let mean = 0.5 * (a + c);
        let half = crate::math::hypot(0.5 * (a - c), b);
        let (l1, l2) = ((mean + half).max(0.0), (mean - half).max(0.0));
        // The eigenvector of l1: (b, l1 − a) or (l1 − c, b), whichever is longer.
        let (u, v) = if (l1 - a).abs() + b.abs() >= (l1 - c).abs() + b.abs() {
            (b, l1 - a)
        } else {
            (l1 - c, b)
        };
        let n = crate::math::hypot(u, v);
        let (u1, u2) = if n > 0.0 {
            ([u / n, v / n], [-v / n, u / n])
        } else {
            ([1.0, 0.0], [0.0, 1.0])
        };
        let dot = |w: [f64; 2]| w[0] * mu[0] + w[1] * mu[1];
        Disc {
            m: [dot(u1), dot(u2)],
            s: [l1.sqrt(), l2.sqrt()],
        }
    }

    /// P(‖e‖ ≤ r).
    fn cdf(&self, r: f64) -> f64 {
        self.cdf_density(r, false).0
    }

    /// P(‖e‖ ≤ r) and, when `density`, its derivative in r (the density
    /// of ‖e‖ at r) from the same nodes: under the integral, the strip's
    /// half-width r·cos θ moves the strip's edges, and
    /// `d/dr ∫ φ₂·S(r cos θ)·r cos θ dθ = ∫ φ₂·S′(r cos θ)·r dθ` with
    /// `S′(a) = (φ((a − m₁)/s₁) + φ((a + m₁)/s₁))/s₁` (the window's own
    /// ends carry a negligible density).
    fn cdf_density(&self, r: f64, density: bool) -> (f64, f64) {
        let ([m1, m2], [s1, s2]) = (self.m, self.s);
        if r <= 0.0 {
            return (0.0, 0.0);
        }
        if s1 == 0.0 {
            let p = if crate::math::hypot(m1, m2) <= r {
                1.0
            } else {
                0.0
            };
            return (p, 0.0);
        }
        let strip = |a: f64| big_phi((a - m1) / s1) - big_phi((-a - m1) / s1);
        let edges = |a: f64| {
            let (u, v) = ((a - m1) / s1, (a + m1) / s1);
            (crate::math::exp(-0.5 * u * u) + crate::math::exp(-0.5 * v * v)) / (s1 * ROOT_TAU)
        };
        if s2 <= 1e-12 * s1 {
            if m2.abs() >= r {
                return (0.0, 0.0);
            }
            let a = (r * r - m2 * m2).sqrt();
            let d = if density { edges(a) * r / a } else { 0.0 };
            return (strip(a), d);
        }
        // Where x₂'s density is not negligible, in θ.
        let reach = 9.0 * s2;
        let (lo, hi) = ((m2 - reach) / r, (m2 + reach) / r);
        if lo >= 1.0 || hi <= -1.0 {
            return (0.0, 0.0);
        }
        let (t0, t1) = (
            crate::math::asin(lo.max(-1.0)),
            crate::math::asin(hi.min(1.0)),
        );
        let f = |t: f64| {
            let (s, c) = crate::math::sin_cos(t);
            let z = (r * s - m2) / s2;
            let across = crate::math::exp(-0.5 * z * z) / (s2 * ROOT_TAU);
            let d = if density {
                across * edges(r * c) * r
            } else {
                0.0
            };
            (across * strip(r * c) * r * c, d)
        };
        // Each side of x₂'s mode on its own rule: the bump is smooth on
        // either, and the window is ±9 σ₂ of it.
        let mid = crate::math::asin((m2 / r).clamp(-1.0, 1.0)).clamp(t0, t1);
        let (p0, d0) = gauss(&f, t0, mid);
        let (p1, d1) = gauss(&f, mid, t1);
        ((p0 + p1).clamp(0.0, 1.0), (d0 + d1).max(0.0))
    }

    /// The r with P(‖e‖ ≤ r) = p: Newton's iteration on the probability
    /// and its density, kept inside a bracket that every evaluation
    /// narrows (a step that leaves it bisects instead), from `guess` (a
    /// neighbouring time's radius) or from the circular radius
    /// √(‖μ‖² + tr Σ·ln(1/(1 − p))), exact when μ = 0 and Σ = σ²I.
    fn radius(&self, p: f64, guess: Option<f64>) -> f64 {
        let ([m1, m2], [s1, s2]) = (self.m, self.s);
        let norm = crate::math::hypot(m1, m2);
        if s1 == 0.0 {
            return norm;
        }
        let top = norm + 10.0 * s1;
        let (mut a, mut b) = (0.0, top);
        let circular = (norm * norm - (s1 * s1 + s2 * s2) * crate::math::ln(1.0 - p)).sqrt();
        let mut r = guess
            .filter(|g| g.is_finite() && *g > 0.0 && *g < top)
            .unwrap_or(circular)
            .min(top);
        // The last Newton step, whose ratio to the next one says how fast
        // the iteration converges.
        let mut last_step: Option<f64> = None;
        for _ in 0..200 {
            let (cdf, density) = self.cdf_density(r, true);
            let f = cdf - p;
            if f == 0.0 {
                return r;
            }
            if f < 0.0 {
                a = r;
            } else {
                b = r;
            }
            let newton = r - f / density;
            let inside = density > 0.0 && newton >= a && newton <= b;
            let next = if inside { newton } else { 0.5 * (a + b) };
            // The error left after a Newton step, were the iteration to
            // converge no faster than over its last two: the step times
            // their ratio (tiny once Newton's squaring sets in). After a
            // bisection, the step itself.
            let step = (next - r).abs();
            let left = match last_step {
                Some(l) if inside => step * (step / l).min(1.0),
                _ => step,
            };
            if left <= 1e-12 * next || b - a <= 1e-12 * next {
                return next;
            }
            last_step = inside.then_some(step);
            r = next;
        }
        0.5 * (a + b)
    }
}

/// √(2π).
const ROOT_TAU: f64 = 2.5066282746310002;

/// Nodes of the Gauss–Legendre rule on each half of the window.
const NODES: usize = 32;

/// The `NODES`-point Gauss–Legendre rule on [−1, 1]: nodes and weights,
/// by Newton's iteration on the Legendre polynomial (computed once).
fn legendre() -> &'static ([f64; NODES], [f64; NODES]) {
    static RULE: std::sync::OnceLock<([f64; NODES], [f64; NODES])> = std::sync::OnceLock::new();
    RULE.get_or_init(|| {
        let n = NODES;
        let (mut x, mut w) = ([0.0; NODES], [0.0; NODES]);
        for i in 0..n {
            let mut z =
                crate::math::cos(std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5));
            let mut dp = 1.0;
            for _ in 0..100 {
                // P_n(z) and P_n'(z) by the three-term recurrence.
                let (mut p0, mut p1) = (1.0, z);
                for k in 2..=n {
                    let k = k as f64;
                    (p0, p1) = (p1, ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k);
                }
                dp = n as f64 * (z * p1 - p0) / (z * z - 1.0);
                let dz = p1 / dp;
                z -= dz;
                if dz.abs() < 1e-16 {
                    break;
                }
            }
            x[i] = z;
            w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        }
        (x, w)
    })
}

/// ∫ₐᵇ f by the Gauss–Legendre rule, for both of f's values at once.
fn gauss(f: &dyn Fn(f64) -> (f64, f64), a: f64, b: f64) -> (f64, f64) {
    let (x, w) = legendre();
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let (mut s0, mut s1) = (0.0, 0.0);
    for (x, w) in x.iter().zip(w) {
        let (u, v) = f(c + h * x);
        s0 += w * u;
        s1 += w * v;
    }
    (h * s0, h * s1)
}
