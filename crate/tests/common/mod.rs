//! Test helpers: an independent reference (quadrature of δA(t), δA built
//! here from the matrices of docs/open-loop.md) and seeded random scenarios.
#![allow(dead_code)]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's

pub mod colour;
pub mod nav;

use nalgebra::{Matrix3, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rotmod::scenario::Misalignment;
use rotmod::{Model, Nav, Scenario};

/// Gauss–Legendre nodes and weights on [−1, 1], by Newton on P_n.
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 0.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let kf = k as f64;
                let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                p0 = p1;
                p1 = p2;
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-17 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}

/// Neumaier-compensated sum of vectors.
#[derive(Default)]
struct Sum {
    s: Vector3<f64>,
    c: Vector3<f64>,
}

impl Sum {
    fn add(&mut self, v: Vector3<f64>) {
        for i in 0..3 {
            let t = self.s[i] + v[i];
            if self.s[i].abs() >= v[i].abs() {
                self.c[i] += (self.s[i] - t) + v[i];
            } else {
                self.c[i] += (v[i] - t) + self.s[i];
            }
            self.s[i] = t;
        }
    }
    fn total(&self) -> Vector3<f64> {
        self.s + self.c
    }
}

/// A turn by θ about y, given as (cos θ, sin θ): the instrument frame → the
/// platform frame (docs/open-loop.md §1).
fn turn_y(c: f64, s: f64) -> Matrix3<f64> {
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// δA at the platform angle θ = (cos, sin), from the matrices of
/// docs/open-loop.md §1–2 as written there, not from the library's
/// integrand: K = K1 + Kα with m_ij at (i, j), C = C(θ), Ĉ = C(θ + Δφ),
/// `δA = Ĉᵀ·(K·C·A + K0) + (ĈᵀC − I)·A` (the last term only in the
/// complete model). Two turns about one axis compose, ĈᵀC = C(Δφ)ᵀ: the
/// product taken so, the last term is exactly 0 without an angle error,
/// where CᵀC − I in floating point would leave rounding that integrates
/// coherently over a long mission.
pub fn delta_a(s: &Scenario, cos: f64, sin: f64) -> Vector3<f64> {
    let (m, f) = (&s.misalignment, &s.scale_factor);
    let k = Matrix3::new(f.x, m.xy, m.xz, m.yx, f.y, m.yz, m.zx, m.zy, f.z);
    let (sd, cd) = s.angle_error.sin_cos();
    let c = turn_y(cos, sin);
    let c_hat = turn_y(cos * cd - sin * sd, sin * cd + cos * sd);
    let a = s.specific_force;
    let mut d = c_hat.transpose() * (k * c * a + s.bias);
    if s.model == Model::Complete {
        d += (turn_y(cd, sd).transpose() - Matrix3::identity()) * a;
    }
    d
}

/// V(T) = ∫δA, S(T) = ∫(T − t)δA by composite 20-point Gauss–Legendre in the
/// phase u = |ω|t, on panels [kπ, (k+1)π] (the last one partial): the 2ω
/// terms turn by 2π in a panel, where the rule's error is far below 1e-20.
/// The phase of a node is kπ + v with v ∈ [0, π], so sin and cos come
/// exactly from (−1)^k·(sin v, cos v): no rounding of a large ωt, whose ulp
/// (7e-12 rad at 6e4 rad) would otherwise limit the reference to ~1e-9.
pub fn quadrature(s: &Scenario, t_end: f64) -> Nav {
    let gl = gauss_legendre(20);
    let (mut v, mut p) = (Sum::default(), Sum::default());
    let mut add = |(cos, sin): (f64, f64), t: f64, weight: f64| {
        let d = delta_a(s, cos, sin) * weight;
        v.add(d);
        p.add(d * (t_end - t));
    };
    let w = s.omega.abs();
    if w == 0.0 {
        for &(x, wt) in &gl {
            add((1.0, 0.0), 0.5 * t_end * (x + 1.0), 0.5 * t_end * wt);
        }
        return Nav {
            velocity: v.total(),
            position: p.total(),
        };
    }
    let sign = s.omega.signum();
    let u_end = w * t_end;
    let pi = std::f64::consts::PI;
    let full = (u_end / pi).floor() as usize;
    for k in 0..=full {
        let width = if k < full {
            pi
        } else {
            u_end - full as f64 * pi
        };
        if width <= 0.0 {
            continue;
        }
        let flip = if k % 2 == 0 { 1.0 } else { -1.0 };
        for &(x, wt) in &gl {
            let off = 0.5 * width * (x + 1.0);
            let (sv, cv) = off.sin_cos();
            let (sn, cs) = (sign * flip * sv, flip * cv);
            let t = (k as f64 * pi + off) / w;
            add((cs, sn), t, 0.5 * width * wt / w);
        }
    }
    Nav {
        velocity: v.total(),
        position: p.total(),
    }
}

/// |got − want| ≤ tol·max|want| (docs/open-loop.md §6: compare vectors norm-wise), with a
/// floor for an all-zero reference.
pub fn close(got: &Vector3<f64>, want: &Vector3<f64>, tol: f64, floor: f64) -> bool {
    (got - want).amax() <= tol * want.amax().max(floor)
}

fn log_uniform(rng: &mut StdRng, lo: f64, hi: f64) -> f64 {
    (rng.random_range(lo.ln()..hi.ln())).exp()
}

fn signed(rng: &mut StdRng, lo: f64, hi: f64) -> f64 {
    let m = log_uniform(rng, lo, hi);
    if rng.random_bool(0.5) {
        m
    } else {
        -m
    }
}

/// A random scenario: ωT log-uniform in [1e-8, 1e5] (almost never a whole
/// number of periods), T in [10 s, 1e5 s], each error group present or not.
pub fn random_scenario(rng: &mut StdRng) -> Scenario {
    let duration = log_uniform(rng, 10.0, 1e5);
    let wt = log_uniform(rng, 1e-8, 1e5);
    let omega = if rng.random_bool(0.5) {
        wt / duration
    } else {
        -wt / duration
    };
    let v3 = |rng: &mut StdRng, lo: f64, hi: f64, on: bool| {
        if on {
            Vector3::new(
                signed(rng, lo, hi),
                signed(rng, lo, hi),
                signed(rng, lo, hi),
            )
        } else {
            Vector3::zeros()
        }
    };
    let mut on = [
        rng.random_bool(0.8),
        rng.random_bool(0.7),
        rng.random_bool(0.7),
        rng.random_bool(0.6),
    ];
    // At least one error: an all-zero scenario has only rounding to compare.
    on[0] |= !(on[1] || on[2]);
    let bias = v3(rng, 1e-6, 1e-1, on[0]);
    let scale_factor = v3(rng, 1e-7, 1e-2, on[1]);
    let m = v3(rng, 1e-7, 1e-2, on[2]);
    let n = v3(rng, 1e-7, 1e-2, on[2]);
    let angle_error = if on[3] { signed(rng, 1e-7, 1.0) } else { 0.0 };
    let specific_force = Vector3::new(
        signed(rng, 1e-3, 5.0),
        9.80665 + rng.random_range(-1.0..1.0),
        signed(rng, 1e-3, 5.0),
    );
    Scenario {
        bias,
        scale_factor,
        misalignment: Misalignment {
            xy: m.x,
            xz: m.y,
            yx: m.z,
            yz: n.x,
            zx: n.y,
            zy: n.z,
        },
        angle_error,
        omega,
        duration,
        specific_force,
        model: if rng.random_bool(0.5) {
            Model::Complete
        } else {
            Model::Paper17
        },
    }
}

pub fn rng(seed: u64) -> StdRng {
    StdRng::seed_from_u64(seed)
}

/// A noiseless single run of `rotation` at `rate` Hz, seed 1, 200 points.
pub fn settings(rate: f64, rotation: rotmod::scheme::Scheme) -> rotmod::sim::Simulation {
    rotmod::sim::Simulation {
        sample_rate: rate,
        rotation,
        noise: rotmod::sim::noise::Noise::default(),
        tilt: [0.0; 2],
        seed: 1,
        runs: 1,
        points: 200,
        compare: vec![],
        method: Default::default(),
        constants: vec![],
    }
}

/// A two-axis sequence that takes every path of the segment walk: turns
/// about x and y by duration and by rate (ramped at 0.8 rad/s²), dwells,
/// and a turn straight into the next.
pub fn two_axis_sequence() -> rotmod::scheme::Scheme {
    use std::f64::consts::PI;
    serde_json::from_value(
        serde_json::json!({"kind": "sequence", "acceleration": 0.8, "steps": [
            {"axis": "x", "angle": PI, "duration": 3.7, "dwell": 5.0},
            {"axis": "y", "angle": 0.5 * PI, "rate": 0.9, "dwell": 4.0},
            {"axis": "x", "angle": -PI, "duration": 2.9},
            {"axis": "y", "angle": -0.5 * PI, "duration": 1.3, "dwell": 3.0}
        ]}),
    )
    .unwrap()
}

/// The gyros' G = G1 + Gα as the tests' references write it out: scale
/// factors on the diagonal, m_ij at row i, column j (docs/ins.md §2).
pub fn gyro_matrix(g: &rotmod::models::ins::Gyro) -> nalgebra::Matrix3<f64> {
    let (s, m) = (g.scale_factor, g.misalignment);
    nalgebra::Matrix3::new(s.x, m.xy, m.xz, m.yx, s.y, m.yz, m.zx, m.zy, s.z)
}

/// A position budget (m) with the default caps (2π rad/s, 30 days) and
/// `signs` as given.
pub fn position_budget(
    position: f64,
    signs: Option<rotmod::sizing::signs::Signs>,
) -> rotmod::sizing::Requirement {
    rotmod::sizing::Requirement {
        position: Some(position),
        velocity: None,
        max_rate: std::f64::consts::TAU,
        max_duration: 30.0 * 86400.0,
        signs,
        statistic: None,
    }
}
