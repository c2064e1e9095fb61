//! Exact closed forms of the navigation errors (docs/open-loop.md §3), any T, any ω, exact in Δφ.
//!
//! `V(T) = ∫₀ᵀ δA dt`, `S(T) = ∫₀ᵀ (T − t)·δA dt`: with the weight w₁ = 1
//! (velocity, k = 1) or w₂ = T − t (position, k = 2), δA splits into constant
//! terms (weight P_k = ∫w_k), terms at ω and terms at 2ω. Every integral is
//! written with the entire helpers `sinc`, `c2`, `h`, `q` (series near 0), so
//! nothing divides by ω and ω = 0 needs no special case (docs/open-loop.md §6).
//! One function per error source; their sum is the total. Units: SI.

use nalgebra::Vector3;
use serde::Serialize;

use crate::nav::{horizontal, Nav, Quantity};
use crate::scenario::{Model, Scenario};

/// sin x / x, given sin x.
fn sinc_of(x: f64, sin_x: f64) -> f64 {
    if x == 0.0 {
        1.0
    } else {
        sin_x / x
    }
}

/// (x − sin x)/x³, given sin x; the series below |x| = 1.
fn h_of(x: f64, sin_x: f64) -> f64 {
    if x.abs() < 1.0 {
        poly(x * x, &H_SERIES)
    } else {
        (x - sin_x) / (x * x * x)
    }
}

/// (cos x − 1 + x²/2)/x⁴, given sin(x/2) (cos x − 1 = −2 sin²(x/2) avoids
/// one cancellation); the series below |x| = 2.
fn q_of(x: f64, sin_half: f64) -> f64 {
    if x.abs() < 2.0 {
        poly(x * x, &Q_SERIES)
    } else {
        let x2 = x * x;
        (0.5 * x2 - 2.0 * sin_half * sin_half) / (x2 * x2)
    }
}

/// sin x / x.
pub fn sinc(x: f64) -> f64 {
    sinc_of(x, crate::math::sin(x))
}

/// (1 − cos x)/x² = ½·sinc(x/2)².
pub fn c2(x: f64) -> f64 {
    let s = sinc(0.5 * x);
    0.5 * s * s
}

/// (x − sin x)/x³ = Σ (−1)^j x^{2j}/(2j+3)!.
pub fn h(x: f64) -> f64 {
    h_of(x, crate::math::sin(x))
}

/// (cos x − 1 + x²/2)/x⁴ = Σ (−1)^j x^{2j}/(2j+4)!.
pub fn q(x: f64) -> f64 {
    q_of(x, crate::math::sin(0.5 * x))
}

/// (−1)^j/(2j + first)! for j < N.
const fn series<const N: usize>(first: u32) -> [f64; N] {
    let mut out = [0.0; N];
    let mut fact = 1.0;
    let mut n = 2;
    while n <= first {
        fact *= n as f64;
        n += 1;
    }
    let mut j = 0;
    while j < N {
        if j > 0 {
            let n = 2 * j as u32 + first;
            fact *= (n - 1) as f64 * n as f64;
        }
        out[j] = if j % 2 == 0 { 1.0 / fact } else { -1.0 / fact };
        j += 1;
    }
    out
}

/// Terms fall below 1e-17 of h's sum by j = 8 for |x| < 1.
const H_SERIES: [f64; 9] = series(3);
/// 4^j/(2j+4)! < 1e-18 by j = 11, for q and |x| < 2.
const Q_SERIES: [f64; 12] = series(4);

/// Σ c_j u^j by Horner, from the smallest term up.
fn poly(u: f64, c: &[f64]) -> f64 {
    c.iter().rev().fold(0.0, |acc, c| acc * u + c)
}

/// The weighted integrals of one order k at time T (docs/open-loop.md §3 kernels).
///
/// With x = ωT, y = 2ωT: `p = ∫w`, `(a, b) = ∫w·(cos ωt, sin ωt)`,
/// `(icc, ics, iss) = ∫w·(cos², cos·sin, sin²)(ωt)`.
#[derive(Debug, Clone, Copy)]
struct Order {
    p: f64,
    a: f64,
    b: f64,
    icc: f64,
    ics: f64,
    iss: f64,
}

impl Order {
    /// Velocity (k = 1) and position (k = 2) kernels at time t. One sin_cos
    /// of x/2 gives every sine needed: sin x = 2 sin(x/2)cos(x/2),
    /// sin y = 2 sin x cos x, and y/2 = x.
    fn both(omega: f64, t: f64) -> (Order, Order) {
        let x = omega * t;
        let y = 2.0 * x;
        let (sh, ch) = crate::math::sin_cos(0.5 * x);
        let sin_x = 2.0 * sh * ch;
        let cos_x = (ch - sh) * (ch + sh);
        let sin_y = 2.0 * sin_x * cos_x;
        let c2x = {
            let s = sinc_of(0.5 * x, sh);
            0.5 * s * s
        };
        let sinc_x = sinc_of(x, sin_x);
        let c2y = 0.5 * sinc_x * sinc_x;
        let hy = h_of(y, sin_y);
        let (half, t2) = (0.5 * t, t * t);
        let velocity = Order {
            p: t,
            a: t * sinc_x,
            b: t * x * c2x,
            icc: half * (1.0 + sinc_of(y, sin_y)),
            ics: half * y * c2y,
            iss: half * y * y * hy,
        };
        let half2 = 0.5 * t2;
        let position = Order {
            p: half2,
            a: t2 * c2x,
            b: t2 * x * h_of(x, sin_x),
            icc: half2 * (0.5 + c2y),
            ics: half2 * y * hy,
            iss: half2 * y * y * q_of(y, sin_x),
        };
        (velocity, position)
    }

    /// The mean over one rotation period per unit time: the weight's
    /// integral is 1, the ω terms vanish and cos², sin² average to ½.
    fn period_mean() -> Order {
        Order {
            p: 1.0,
            a: 0.0,
            b: 0.0,
            icc: 0.5,
            ics: 0.0,
            iss: 0.5,
        }
    }

    /// ∫w·cos(ωt + φ), ∫w·sin(ωt + φ): the kernels C_k(φ), S_k(φ).
    fn cs(&self, ph: &Phase) -> (f64, f64) {
        (
            ph.cos * self.a - ph.sin * self.b,
            ph.sin * self.a + ph.cos * self.b,
        )
    }
}

/// sin Δφ, cos Δφ and 1 − cos Δφ = 2 sin²(Δφ/2) (no cancellation), once per evaluation.
struct Phase {
    sin: f64,
    cos: f64,
    versine: f64,
}

impl Phase {
    fn of(phi: f64) -> Phase {
        let (sin, cos) = crate::math::sin_cos(phi);
        let half = crate::math::sin(0.5 * phi);
        Phase {
            sin,
            cos,
            versine: 2.0 * half * half,
        }
    }
}

/// The 2ω products with Δφ = φ: ∫w·cos(θ+φ)cos θ, …cos(θ+φ)sin θ, …sin(θ+φ)cos θ, …sin(θ+φ)sin θ.
struct Products {
    cc: f64,
    cs: f64,
    sc: f64,
    ss: f64,
}

impl Products {
    fn new(k: &Order, ph: &Phase) -> Products {
        let (s, c) = (ph.sin, ph.cos);
        Products {
            cc: c * k.icc - s * k.ics,
            cs: c * k.ics - s * k.iss,
            sc: s * k.icc + c * k.ics,
            ss: s * k.ics + c * k.iss,
        }
    }
}

/// The total split by error source; `total()` is their sum.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct BySource {
    pub bias: Nav,
    pub scale_factor: Nav,
    pub misalignment: Nav,
    /// The complete model's `(ĈᵀC − I)·A` term; zero under paper eq. 17.
    pub angle_error: Nav,
}

/// An error source of the open-loop model, as [`BySource`] splits them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Source {
    Bias,
    ScaleFactor,
    Misalignment,
    AngleError,
}

impl Source {
    pub const ALL: [Source; 4] = [
        Source::Bias,
        Source::ScaleFactor,
        Source::Misalignment,
        Source::AngleError,
    ];
}

impl BySource {
    pub fn total(&self) -> Nav {
        self.bias + self.scale_factor + self.misalignment + self.angle_error
    }

    pub fn get(&self, source: Source) -> &Nav {
        match source {
            Source::Bias => &self.bias,
            Source::ScaleFactor => &self.scale_factor,
            Source::Misalignment => &self.misalignment,
            Source::AngleError => &self.angle_error,
        }
    }

    /// The source with the largest horizontal `q` error, and that error
    /// (the first of equals, in `Source::ALL`'s order).
    pub fn dominant(&self, q: Quantity) -> (Source, f64) {
        Source::ALL
            .into_iter()
            .map(|src| (src, horizontal(q.of(self.get(src)))))
            .fold(
                (Source::Bias, -1.0),
                |best, x| if x.1 > best.1 { x } else { best },
            )
    }
}

/// Biases K0: `Ĉᵀ·K0` integrated.
fn bias(s: &Scenario, k: &Order, ph: &Phase) -> Vector3<f64> {
    let b = s.bias;
    let (c, sn) = k.cs(ph);
    Vector3::new(b.x * c - b.z * sn, b.y * k.p, b.x * sn + b.z * c)
}

/// Scale factors K1: the x–z block at 2ω, the y axis uncompensated.
fn scale_factor(s: &Scenario, k: &Order, ph: &Phase) -> Vector3<f64> {
    let (sf, a) = (s.scale_factor, s.specific_force);
    let p = Products::new(k, ph);
    Vector3::new(
        sf.x * (p.cc * a.x + p.cs * a.z) + sf.z * (p.ss * a.x - p.sc * a.z),
        sf.y * k.p * a.y,
        sf.x * (p.sc * a.x + p.ss * a.z) + sf.z * (-p.cs * a.x + p.cc * a.z),
    )
}

/// Non-orthogonality Kα: x–z pair at 2ω, the y column and y row at ω.
fn misalignment(s: &Scenario, k: &Order, ph: &Phase) -> Vector3<f64> {
    let (m, a) = (s.misalignment, s.specific_force);
    let p = Products::new(k, ph);
    let (c, sn) = k.cs(ph);
    let (c0, s0) = (k.a, k.b);
    Vector3::new(
        m.xz * (-p.cs * a.x + p.cc * a.z) + m.zx * (-p.sc * a.x - p.ss * a.z) + m.xy * a.y * c
            - m.zy * a.y * sn,
        m.yx * (a.x * c0 + a.z * s0) + m.yz * (-a.x * s0 + a.z * c0),
        m.xz * (-p.ss * a.x + p.sc * a.z)
            + m.zx * (p.cc * a.x + p.cs * a.z)
            + m.xy * a.y * sn
            + m.zy * a.y * c,
    )
}

/// The complete model's `(ĈᵀC − I)·A = (R_y(Δφ)ᵀ − I)·A`, constant in time.
fn angle_error(s: &Scenario, k: &Order, ph: &Phase) -> Vector3<f64> {
    if s.model != Model::Complete {
        return Vector3::zeros();
    }
    let a = s.specific_force;
    Vector3::new(
        -ph.versine * a.x - ph.sin * a.z,
        0.0,
        ph.sin * a.x - ph.versine * a.z,
    ) * k.p
}

/// The errors at time t, by source, on a platform turning at `omega`.
pub fn by_source_with(s: &Scenario, omega: f64, t: f64) -> BySource {
    let (kv, kp) = Order::both(omega, t);
    let ph = Phase::of(s.angle_error);
    let nav = |f: fn(&Scenario, &Order, &Phase) -> Vector3<f64>| Nav {
        velocity: f(s, &kv, &ph),
        position: f(s, &kp, &ph),
    };
    BySource {
        bias: nav(bias),
        scale_factor: nav(scale_factor),
        misalignment: nav(misalignment),
        angle_error: nav(angle_error),
    }
}

/// The mean of δA over one rotation period (m/s²), for ω ≠ 0:
/// the terms rotation leaves unmodulated. Built from the same per-source
/// formulas with the period-mean kernel, so a modulated term is exactly 0
/// rather than the rounding of V(P)/P.
pub fn period_mean(s: &Scenario) -> Vector3<f64> {
    let (k, ph) = (Order::period_mean(), Phase::of(s.angle_error));
    bias(s, &k, &ph) + scale_factor(s, &k, &ph) + misalignment(s, &k, &ph) + angle_error(s, &k, &ph)
}

/// The errors at time t by source, at the scenario's own ω.
pub fn by_source(s: &Scenario, t: f64) -> BySource {
    by_source_with(s, s.omega, t)
}

/// V(t), S(t) at the scenario's ω.
pub fn at(s: &Scenario, t: f64) -> Nav {
    by_source(s, t).total()
}
