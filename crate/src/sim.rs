//! Sampled simulation at sensor rate (SPEC §1–2 in the time domain).
//!
//! At each sample k (t_k = k·Δt, Δt = T/n, n = round(T·f_s)) the platform's
//! true angle θ_k comes from the rotation scheme; the triad outputs
//! `f = C_t·A + K·C_t·A + K0 + b_k` (platform frame, b_k the noise bias),
//! with `C_t = C(θ_k)·R` when the rotation axis is tilted by R (below); the
//! INS maps it back with `Ĉᵀ = C(θ_k)ᵀ·C(Δφ)ᵀ` and subtracts the true A:
//!
//! `δA_k = C(θ)ᵀ·[C(Δφ)ᵀ·(K·u + K0 + b_k) + (C(Δφ)ᵀ − I)·u] + (R − I)·A`, u = C(θ)·R·A,
//!
//! the last two terms only in the complete model (they are its (ĈᵀC_t − I)·A).
//! Integration is the trapezoidal rule twice, second order in Δt:
//! `V_{k+1} = V_k + Δt·(δA_k + δA_{k+1})/2 + ΔV_white`, `S_{k+1} = S_k + Δt·(V_k + V_{k+1})/2`.
//! White noise enters as a velocity increment per step, rotated like the bias.
//!
//! Tilt: the rotation axis leans from the instrument y axis by ε_x about x,
//! then ε_z about z: R = R_z(ε_z)·R_x(ε_x). The INS does not know it, so
//! `(R − I)·A` — gravity leaking into the horizontal channels, ≈ g·ε — is a
//! constant error in the instrument frame that rotation cannot modulate.
//!
//! The angle comes from a complex recurrence e^{iθ_{k+1}} = e^{iθ_k}·e^{iΔθ_k}
//! (with a chirp factor under constant acceleration), recomputed exactly
//! every 256 samples and at every segment boundary. Memory is O(output
//! points), never O(samples). Units: SI.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use serde::{Deserialize, Serialize};

use crate::closed_form::Nav;
use crate::error::Error;
use crate::noise::{self, Noise, Processes};
use crate::rotation::{Profile, Scheme, Segment};
use crate::scenario::{Model, Scenario};

/// The `simulation` object of a scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    /// Samples per second, 1 Hz to 10 kHz.
    pub sample_rate: f64,
    pub rotation: Scheme,
    #[serde(default)]
    pub noise: Noise,
    /// [ε_x, ε_z] (rad), |ε| ≤ 0.1.
    #[serde(default)]
    pub tilt: [f64; 2],
    #[serde(default)]
    pub seed: u64,
    #[serde(default = "one")]
    pub runs: usize,
    /// Points per output curve, 4 to 100 000.
    #[serde(default = "default_points")]
    pub points: usize,
    /// Schemes to compare with `rotation` on the same sensor: each runs once
    /// with `seed` (the same noise), and their errors at T are reported side by side.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub compare: Vec<Scheme>,
}

fn one() -> usize {
    1
}

fn default_points() -> usize {
    1000
}

/// Samples in one run at most (10 kHz for 27 h).
pub const MAX_SAMPLES: f64 = 1e9;
/// Samples over all runs at most.
pub const MAX_TOTAL_SAMPLES: f64 = 1e11;
pub const MAX_RUNS: usize = 100_000;
pub const MAX_POINTS: usize = 100_000;
/// Values kept for Monte Carlo statistics at most (runs × points × 6):
/// 8 bytes each, 256 MB.
pub const MAX_STORED: usize = 32_000_000;
/// Schemes one comparison may hold.
pub const MAX_COMPARED: usize = 16;

/// What a simulation needs, checked: the profile, Δt and the step count.
#[derive(Debug, Clone)]
pub struct Plan {
    pub profile: Profile,
    pub steps: u64,
    pub dt: f64,
}

impl Simulation {
    /// Checks every setting and the work it implies, before anything is
    /// allocated; errors name `simulation.*`.
    pub fn plan(&self, s: &Scenario) -> Result<Plan, Error> {
        let f = self.sample_rate;
        if !(f.is_finite() && (1.0..=1e4).contains(&f)) {
            return Err(Error::field(
                "simulation.sample_rate",
                format!("{f} is out of range; allowed: 1 ≤ value ≤ 1e4 Hz"),
            ));
        }
        let profile = self.rotation.profile()?;
        self.noise.validate()?;
        for (i, e) in self.tilt.iter().enumerate() {
            if !(e.is_finite() && e.abs() <= 0.1) {
                return Err(Error::field(
                    &format!("simulation.tilt[{i}]"),
                    format!("{e} is out of range; allowed: |value| ≤ 0.1 rad"),
                ));
            }
        }
        if !(1..=MAX_RUNS).contains(&self.runs) {
            return Err(Error::field(
                "simulation.runs",
                format!(
                    "{} is out of range; allowed: 1 ≤ runs ≤ {MAX_RUNS}",
                    self.runs
                ),
            ));
        }
        if !(4..=MAX_POINTS).contains(&self.points) {
            return Err(Error::field(
                "simulation.points",
                format!(
                    "{} is out of range; allowed: 4 ≤ points ≤ {MAX_POINTS}",
                    self.points
                ),
            ));
        }
        let samples = (s.duration * f).round().max(1.0);
        if samples > MAX_SAMPLES {
            return Err(Error::field(
                "simulation.sample_rate",
                format!("duration × sample_rate = {samples:e} samples; allowed: at most {MAX_SAMPLES:e} per run"),
            ));
        }
        if samples * self.runs as f64 > MAX_TOTAL_SAMPLES {
            return Err(Error::field(
                "simulation.runs",
                format!("{} runs × {samples:e} samples; allowed: at most {MAX_TOTAL_SAMPLES:e} samples in all", self.runs),
            ));
        }
        if self.compare.len() > MAX_COMPARED {
            return Err(Error::field(
                "simulation.compare",
                format!(
                    "{} schemes; allowed: at most {MAX_COMPARED}",
                    self.compare.len()
                ),
            ));
        }
        for (i, scheme) in self.compare.iter().enumerate() {
            scheme.profile().map_err(|e| match e {
                Error::Field { path, message } => Error::Field {
                    path: path.replacen(
                        "simulation.rotation",
                        &format!("simulation.compare[{i}]"),
                        1,
                    ),
                    message,
                },
                other => other,
            })?;
        }
        if samples * (self.runs + self.compare.len()) as f64 > MAX_TOTAL_SAMPLES {
            return Err(Error::field(
                "simulation.compare",
                format!("{} runs and {} compared schemes × {samples:e} samples; allowed: at most {MAX_TOTAL_SAMPLES:e} in all", self.runs, self.compare.len()),
            ));
        }
        if self.runs > 1 && self.runs * self.points * 6 > MAX_STORED {
            return Err(Error::field(
                "simulation.points",
                format!(
                    "{} runs × {} points keep {} values; allowed: at most {MAX_STORED}",
                    self.runs,
                    self.points,
                    self.runs * self.points * 6
                ),
            ));
        }
        let steps = samples as u64;
        Ok(Plan {
            profile,
            steps,
            dt: s.duration / steps as f64,
        })
    }
}

/// e^{iθ_k} for k = 0, 1, 2, … along a profile.
struct Angles<'a> {
    profile: &'a Profile,
    dt: f64,
    k: u64,
    // The current segment, its start time and start angle; `next` indexes
    // prefix then cycle.
    seg: Segment,
    seg_start: f64,
    seg_theta: f64,
    next: usize,
    z: (f64, f64),
    w: (f64, f64),
    chirp: (f64, f64),
    exact_in: u64,
}

const RESYNC: u64 = 256;

fn mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}

fn cis(x: f64) -> (f64, f64) {
    let (s, c) = x.sin_cos();
    (c, s)
}

impl<'a> Angles<'a> {
    fn new(profile: &'a Profile, dt: f64) -> Angles<'a> {
        let mut a = Angles {
            profile,
            dt,
            k: 0,
            seg: Segment {
                duration: 0.0,
                rate: 0.0,
                acceleration: 0.0,
            },
            seg_start: 0.0,
            seg_theta: profile.start_angle,
            next: 0,
            z: (1.0, 0.0),
            w: (1.0, 0.0),
            chirp: (1.0, 0.0),
            exact_in: 0,
        };
        a.advance_segment();
        a
    }

    fn segment(&self, i: usize) -> Segment {
        let p = self.profile;
        if i < p.prefix.len() {
            p.prefix[i]
        } else {
            p.cycle[(i - p.prefix.len()) % p.cycle.len()]
        }
    }

    fn advance_segment(&mut self) {
        let old = self.seg;
        self.seg_theta +=
            old.rate * old.duration + 0.5 * old.acceleration * old.duration * old.duration;
        self.seg_start += old.duration;
        self.seg = self.segment(self.next);
        self.next += 1;
    }

    /// (cos θ_k, sin θ_k), then k += 1. Inlined into the sample loop; the
    /// exact recomputation, once every 256 samples, is not.
    #[inline(always)]
    fn next(&mut self) -> (f64, f64) {
        if self.exact_in == 0 {
            self.resync();
        }
        let out = self.z;
        self.z = mul(self.z, self.w);
        self.w = mul(self.w, self.chirp);
        self.exact_in -= 1;
        self.k += 1;
        out
    }

    fn seg_end(&self) -> f64 {
        self.seg_start + self.seg.duration
    }

    /// Moves to the segment holding t (t not before the current one).
    fn seek(&mut self, t: f64) {
        while t >= self.seg_end() {
            self.advance_segment();
        }
    }

    /// θ at t, for t in the current segment.
    fn theta_at(&self, t: f64) -> f64 {
        let (tau, s) = (t - self.seg_start, self.seg);
        self.seg_theta + s.rate * tau + 0.5 * s.acceleration * tau * tau
    }

    /// θ_k, its step and chirp factors recomputed from the profile.
    #[inline(never)]
    fn resync(&mut self) {
        let t = self.k as f64 * self.dt;
        self.seek(t);
        let (tau, seg) = (t - self.seg_start, self.seg);
        self.z = cis(self.theta_at(t));
        let dt = self.dt;
        self.w = cis((seg.rate + seg.acceleration * tau) * dt + 0.5 * seg.acceleration * dt * dt);
        self.chirp = cis(seg.acceleration * dt * dt);
        // Samples left before the segment ends (the next one past it is exact).
        let left = ((self.seg_end() - t) / dt).floor();
        self.exact_in = if left.is_finite() {
            (left as u64).clamp(1, RESYNC)
        } else {
            RESYNC
        };
    }
}

/// The per-scenario constants of δA (see the module doc).
struct Model3 {
    k: Matrix3<f64>,
    k0: Vector3<f64>,
    a_tilted: Vector3<f64>,
    leak: Vector3<f64>,
    sin_phi: f64,
    cos_phi: f64,
    versine: f64,
    complete: bool,
    /// No constant errors and no specific force: δA is the rotated noise bias alone.
    noise_only: bool,
    /// δA without the noise bias as the degree-2 trigonometric polynomial
    /// it is in θ: [mean, cos θ, sin θ, cos 2θ, sin 2θ] coefficients.
    harmonics: [Vector3<f64>; 5],
}

/// R = R_z(ε_z)·R_x(ε_x): instrument frame → tilted axis frame.
pub fn tilt_matrix(tilt: [f64; 2]) -> Matrix3<f64> {
    let (sx, cx) = tilt[0].sin_cos();
    let (sz, cz) = tilt[1].sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cx, -sx, 0.0, sx, cx);
    let rz = Matrix3::new(cz, -sz, 0.0, sz, cz, 0.0, 0.0, 0.0, 1.0);
    rz * rx
}

impl Model3 {
    fn new(s: &Scenario, tilt: [f64; 2]) -> Model3 {
        let r = tilt_matrix(tilt);
        let a = s.specific_force;
        let (sin_phi, cos_phi) = s.angle_error.sin_cos();
        let half = (0.5 * s.angle_error).sin();
        let complete = s.model == Model::Complete;
        // (R − I)·A with R − I formed entry by entry (its diagonal is 1 − O(ε²)).
        let mut r_minus_i = r;
        for i in 0..3 {
            r_minus_i[(i, i)] -= 1.0;
        }
        let mut m = Model3 {
            k: s.error_matrix(),
            k0: s.bias,
            a_tilted: r * a,
            leak: if complete {
                r_minus_i * a
            } else {
                Vector3::zeros()
            },
            sin_phi,
            cos_phi,
            versine: 2.0 * half * half,
            complete,
            noise_only: s.error_matrix() == Matrix3::zeros()
                && s.bias == Vector3::zeros()
                && a == Vector3::zeros(),
            harmonics: [Vector3::zeros(); 5],
        };
        // Eight angles θ_j = jπ/4 determine a degree-2 trigonometric
        // polynomial exactly. Their cosines and sines are exact constants (no
        // libm: the same coefficients on every platform), and θ_{j+4} = θ_j + π
        // negates (cos θ, sin θ) exactly, so the sum and difference of each
        // opposite pair split the even part (mean, 2θ) from the odd part (θ)
        // with no rounding across them: a bias alone leaves a mean of exactly 0.
        let r = std::f64::consts::FRAC_1_SQRT_2;
        let cs = [(1.0, 0.0), (r, r), (0.0, 1.0), (-r, r)];
        let cs2 = [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)];
        let mut h = [Vector3::zeros(); 5];
        for (&(c, sn), &(c2, s2)) in cs.iter().zip(&cs2) {
            let (d, opposite) = (m.exact(c, sn), m.exact(-c, -sn));
            let (even, odd) = (d + opposite, d - opposite);
            h[0] += even * 0.125;
            h[1] += odd * (0.25 * c);
            h[2] += odd * (0.25 * sn);
            h[3] += even * (0.25 * c2);
            h[4] += even * (0.25 * s2);
        }
        m.harmonics = h;
        m
    }

    /// (cos, sin) of θ + Δφ from (cos θ, sin θ): C(θ)ᵀ·C(Δφ)ᵀ is the one
    /// rotation by θ + Δφ, formed once a sample and used by `to_instrument`.
    #[inline(always)]
    fn measured(&self, c: f64, s: f64) -> (f64, f64) {
        (
            c * self.cos_phi - s * self.sin_phi,
            s * self.cos_phi + c * self.sin_phi,
        )
    }

    /// C(θ)ᵀ·C(Δφ)ᵀ·v for a platform-frame vector v, with `rot` =
    /// `measured(cos θ, sin θ)`.
    #[inline(always)]
    fn to_instrument(&self, rot: (f64, f64), v: Vector3<f64>) -> Vector3<f64> {
        let (c, s) = rot;
        Vector3::new(c * v.x - s * v.z, v.y, s * v.x + c * v.z)
    }

    /// δA at the platform angle (c, s) = (cos θ, sin θ), without the noise
    /// bias (which adds `to_instrument(rot, b)`), from the harmonics.
    #[inline(always)]
    fn delta_a(&self, c: f64, s: f64) -> Vector3<f64> {
        if self.noise_only {
            return Vector3::zeros();
        }
        let h = &self.harmonics;
        let (c2, s2) = (c * c - s * s, 2.0 * c * s);
        h[0] + h[1] * c + h[2] * s + h[3] * c2 + h[4] * s2
    }

    /// δA without the noise bias, term by term from the model (SPEC §2 with
    /// the tilt): what the harmonics are computed from.
    fn exact(&self, c: f64, s: f64) -> Vector3<f64> {
        let a = self.a_tilted;
        let u = Vector3::new(c * a.x + s * a.z, a.y, -s * a.x + c * a.z);
        let f = self.k * u + self.k0;
        let gx = self.cos_phi * f.x - self.sin_phi * f.z;
        let mut gz = self.sin_phi * f.x + self.cos_phi * f.z;
        let mut gx = gx;
        if self.complete {
            // (C(Δφ)ᵀ − I)·u, with 1 − cos Δφ as a versine.
            gx += -self.versine * u.x - self.sin_phi * u.z;
            gz += self.sin_phi * u.x - self.versine * u.z;
        }
        Vector3::new(c * gx - s * gz, f.y, s * gx + c * gz) + self.leak
    }
}

/// Per-sample output: t, V, S.
pub trait Sink {
    /// False for a sink that ignores its samples: a run skips what would
    /// only feed it.
    const USED: bool = true;
    fn sample(&mut self, k: u64, t: f64, v: &Vector3<f64>, s: &Vector3<f64>);
}

/// Runs one simulation, feeding every sample to `sink`; returns V(T), S(T).
/// `cancel` is polled every 2^16 samples and stops the run when it says so.
pub fn run<S: Sink>(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    seed: u64,
    sink: &mut S,
    cancel: &mut dyn FnMut(u64) -> bool,
) -> Option<Nav> {
    run_split(scn, sim, plan, seed, sink, &mut Discard, cancel)
}

/// As `run`, and feeds `quiet` the noiseless path, integrated in the same
/// loop from the same δA without the noise (the numbers a noiseless run
/// gives, to the bit: its noise terms are exact zeros).
pub fn run_split<S: Sink, Q: Sink>(
    scn: &Scenario,
    sim: &Simulation,
    plan: &Plan,
    seed: u64,
    sink: &mut S,
    quiet: &mut Q,
    cancel: &mut dyn FnMut(u64) -> bool,
) -> Option<Nav> {
    let m = Model3::new(scn, sim.tilt);
    let dt = plan.dt;
    let mut angles = Angles::new(&plan.profile, dt);
    let mut rng = noise::rng(seed);
    let mut proc = Processes::new(&sim.noise, dt, &mut rng);
    let (has_bias, has_white) = (proc.has_bias(), proc.has_white());
    let mut normals = noise::Normals::new(proc.slots(), &mut rng);
    let (mut v, mut s) = (Vector3::zeros(), Vector3::zeros());
    let (c0, s0) = angles.next();
    let mut b = Vector3::from(proc.bias());
    let mut rot = m.measured(c0, s0);
    let noise_bias = |rot: (f64, f64), b: Vector3<f64>| {
        if has_bias {
            m.to_instrument(rot, b)
        } else {
            Vector3::zeros()
        }
    };
    let mut dq = m.delta_a(c0, s0);
    let mut d = dq + noise_bias(rot, b);
    let (mut vq, mut sq) = (v, s);
    sink.sample(0, 0.0, &v, &s);
    quiet.sample(0, 0.0, &vq, &sq);
    let half = 0.5 * dt;
    for k in 1..=plan.steps {
        if k & 0xFFFF == 0 && cancel(k) {
            return None;
        }
        let white = if has_bias || has_white {
            let (w, bias) = proc.step(normals.take());
            if has_bias {
                b = Vector3::from(bias);
            }
            if has_white {
                m.to_instrument(rot, Vector3::from(w))
            } else {
                Vector3::zeros()
            }
        } else {
            Vector3::zeros()
        };
        let (c, sn) = angles.next();
        rot = m.measured(c, sn);
        let dq_next = m.delta_a(c, sn);
        let d_next = dq_next + noise_bias(rot, b);
        let v_next = v + (d + d_next) * half + white;
        s += (v + v_next) * half;
        v = v_next;
        d = d_next;
        let t = if k == plan.steps {
            scn.duration
        } else {
            k as f64 * dt
        };
        sink.sample(k, t, &v, &s);
        if Q::USED {
            let vq_next = vq + (dq + dq_next) * half;
            sq += (vq + vq_next) * half;
            vq = vq_next;
            dq = dq_next;
            quiet.sample(k, t, &vq, &sq);
        }
    }
    Some(Nav {
        velocity: v,
        position: s,
    })
}

/// Min and max per bucket, per component: a curve of ≤ `points` points that
/// keeps every oscillation's extremes (plot-faithful decimation).
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Curve {
    pub t: Vec<f64>,
    pub v: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Curves {
    pub velocity: [Curve; 3],
    pub position: [Curve; 3],
}

pub struct Decimator {
    steps: u64,
    buckets: u64,
    current: u64,
    /// The first sample of the next bucket.
    next_start: u64,
    // per component (V x,y,z, S x,y,z): (min, t_min, max, t_max)
    acc: [(f64, f64, f64, f64); 6],
    out: [Curve; 6],
}

impl Decimator {
    /// At most `points` points a curve: the start (0, 0) and two per bucket.
    pub fn new(steps: u64, points: usize) -> Decimator {
        let buckets = (((points.max(3) - 1) / 2) as u64).min(steps.max(1));
        let start = || Curve {
            t: vec![0.0],
            v: vec![0.0],
        };
        let mut d = Decimator {
            steps,
            buckets,
            current: 0,
            next_start: 0,
            acc: [(f64::INFINITY, 0.0, f64::NEG_INFINITY, 0.0); 6],
            out: std::array::from_fn(|_| start()),
        };
        d.next_start = d.bucket_start(1);
        d
    }

    /// Samples 1..=steps split evenly into the buckets.
    fn bucket_start(&self, b: u64) -> u64 {
        1 + (b as u128 * self.steps as u128 / self.buckets as u128) as u64
    }

    fn flush(&mut self) {
        for (acc, curve) in self.acc.iter_mut().zip(self.out.iter_mut()) {
            let (lo, tl, hi, th) = *acc;
            if lo > hi {
                continue;
            }
            if tl == th {
                curve.t.push(tl);
                curve.v.push(lo);
            } else if tl < th {
                curve.t.extend([tl, th]);
                curve.v.extend([lo, hi]);
            } else {
                curve.t.extend([th, tl]);
                curve.v.extend([hi, lo]);
            }
            *acc = (f64::INFINITY, 0.0, f64::NEG_INFINITY, 0.0);
        }
    }

    pub fn finish(mut self) -> Curves {
        self.flush();
        let [vx, vy, vz, sx, sy, sz] = self.out;
        Curves {
            velocity: [vx, vy, vz],
            position: [sx, sy, sz],
        }
    }
}

impl Sink for Decimator {
    #[inline(always)]
    fn sample(&mut self, k: u64, t: f64, v: &Vector3<f64>, s: &Vector3<f64>) {
        if k == 0 {
            return; // V(0) = S(0) = 0 is the curves' first point already
        }
        if k >= self.next_start {
            self.flush();
            self.current += 1;
            self.next_start = self.bucket_start(self.current + 1);
        }
        let vals = [v.x, v.y, v.z, s.x, s.y, s.z];
        for (acc, x) in self.acc.iter_mut().zip(vals) {
            if x < acc.0 {
                acc.0 = x;
                acc.1 = t;
            }
            if x > acc.2 {
                acc.2 = x;
                acc.3 = t;
            }
        }
    }
}

/// Values at `points` evenly spaced sample indices (including 0 and n).
pub struct Grid {
    steps: u64,
    points: usize,
    next: usize,
    /// The sample index of grid point `next`.
    next_k: u64,
    pub t: Vec<f64>,
    pub values: Vec<[f64; 6]>,
}

impl Grid {
    pub fn new(steps: u64, points: usize) -> Grid {
        Grid {
            steps,
            points,
            next: 0,
            next_k: 0,
            t: Vec::with_capacity(points),
            values: Vec::with_capacity(points),
        }
    }

    fn index(&self, j: usize) -> u64 {
        (j as u128 * self.steps as u128 / (self.points as u128 - 1)) as u64
    }
}

impl Sink for Grid {
    #[inline(always)]
    fn sample(&mut self, k: u64, t: f64, v: &Vector3<f64>, s: &Vector3<f64>) {
        while self.next < self.points && self.next_k == k {
            self.t.push(t);
            self.values.push([v.x, v.y, v.z, s.x, s.y, s.z]);
            self.next += 1;
            self.next_k = if self.next < self.points {
                self.index(self.next)
            } else {
                u64::MAX
            };
        }
    }
}

/// Two sinks fed the same samples.
pub struct Both<'a, A: Sink, B: Sink>(pub &'a mut A, pub &'a mut B);

impl<A: Sink, B: Sink> Sink for Both<'_, A, B> {
    #[inline(always)]
    fn sample(&mut self, k: u64, t: f64, v: &Vector3<f64>, s: &Vector3<f64>) {
        self.0.sample(k, t, v, s);
        self.1.sample(k, t, v, s);
    }
}

/// A sink that does nothing (for benchmarks and final values only).
pub struct Discard;

impl Sink for Discard {
    const USED: bool = false;
    fn sample(&mut self, _: u64, _: f64, _: &Vector3<f64>, _: &Vector3<f64>) {}
}

/// The seed of run r: runs are independent of how they are split among workers.
pub fn run_seed(seed: u64, run: usize) -> u64 {
    // SplitMix64's increment keeps neighbouring runs' streams unrelated.
    seed.wrapping_add((run as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15))
}

/// The covariance of one channel's noise state between steps: V and S (N
/// axes each), and per axis the Gauss–Markov bias g and the random-walk
/// bias r. The biases are driven by their own independent noises and never
/// by V or S, so their own covariances stay diagonal (`gg`, `rr`); only the
/// blocks that involve V or S are carried as matrices. Propagating these
/// blocks costs a tenth of the dense 4N × 4N product `F·P·Fᵀ + G·Gᵀ`, and
/// gives the same numbers (a test holds it to the dense form).
struct Channel<const N: usize> {
    vv: SMatrix<f64, N, N>,
    vs: SMatrix<f64, N, N>,
    ss: SMatrix<f64, N, N>,
    vg: SMatrix<f64, N, N>,
    vr: SMatrix<f64, N, N>,
    sg: SMatrix<f64, N, N>,
    sr: SMatrix<f64, N, N>,
    gg: SVector<f64, N>,
    rr: SVector<f64, N>,
}

/// m·diag(v), by scaling columns (a full product would multiply the zeros).
#[inline(always)]
fn cols<const N: usize>(m: &SMatrix<f64, N, N>, v: &SVector<f64, N>) -> SMatrix<f64, N, N> {
    let mut out = *m;
    for (j, x) in v.iter().enumerate() {
        out.column_mut(j).scale_mut(*x);
    }
    out
}

/// One channel's per-step noise coefficients (see `noise::Coefficients`).
struct Drive<const N: usize> {
    decay: SVector<f64, N>,
    drive: SVector<f64, N>,
    walk: SVector<f64, N>,
    white: SVector<f64, N>,
}

impl<const N: usize> Channel<N> {
    fn new(gm_sigma: SVector<f64, N>) -> Channel<N> {
        let z = SMatrix::<f64, N, N>::zeros();
        Channel {
            vv: z,
            vs: z,
            ss: z,
            vg: z,
            vr: z,
            sg: z,
            sr: z,
            gg: gm_sigma.component_mul(&gm_sigma),
            rr: SVector::zeros(),
        }
    }

    /// One step of the simulator's recurrence in the platform frame of
    /// sample k, `e` = R_kᵀ·R_{k+1} the turn over it:
    /// u = Δt/2·(b_k + E·b_{k+1}) + w (b_{k+1} = D·b_k + drive),
    /// V' = V + u, S' = S + Δt·V + Δt/2·u; then re-expressed in the frame
    /// of sample k + 1 (V and S turned by Eᵀ).
    #[inline(always)]
    fn advance(&mut self, e: &SMatrix<f64, N, N>, d: &Drive<N>, dt: f64) {
        let h = 0.5 * dt;
        let i = SMatrix::<f64, N, N>::identity();
        let (r1, fg, fr) = (e, (i + cols(e, &d.decay)) * h, (i + e) * h);
        let drive2 = d.drive.component_mul(&d.drive);
        let walk2 = d.walk.component_mul(&d.walk);
        let white2 = d.white.component_mul(&d.white);
        // Cov(u, u): the biases through F, and the three drives.
        let noise = cols(r1, &((drive2 + walk2) * (h * h))) * r1.transpose()
            + SMatrix::from_diagonal(&white2);
        let uu =
            cols(&fg, &self.gg) * fg.transpose() + cols(&fr, &self.rr) * fr.transpose() + noise;
        let vu = self.vg * fg.transpose() + self.vr * fr.transpose();
        let su = self.sg * fg.transpose() + self.sr * fr.transpose();
        // Cov(u, g'), Cov(u, r').
        let ug = cols(&fg, &self.gg.component_mul(&d.decay)) + cols(r1, &(drive2 * h));
        let ur = cols(&fr, &self.rr) + cols(r1, &(walk2 * h));
        let vv = self.vv + vu + vu.transpose() + uu;
        let vs = self.vs + self.vv * dt + vu * h + su.transpose() + vu.transpose() * dt + uu * h;
        let ss = self.ss
            + self.vv * (dt * dt)
            + uu * (h * h)
            + (self.vs + self.vs.transpose()) * dt
            + (su + su.transpose()) * h
            + (vu + vu.transpose()) * (dt * h);
        self.sg = cols(&(self.sg + self.vg * dt), &d.decay) + ug * h;
        self.sr = self.sr + self.vr * dt + ur * h;
        self.vg = cols(&self.vg, &d.decay) + ug;
        self.vr += ur;
        self.vv = vv;
        self.vs = vs;
        self.ss = ss;
        self.gg = self.gg.component_mul(&d.decay).component_mul(&d.decay) + drive2;
        self.rr += walk2;
        self.rotate(&e.transpose());
    }

    /// Re-expresses V and S (and their cross-covariances) by `q`.
    #[inline(always)]
    fn rotate(&mut self, q: &SMatrix<f64, N, N>) {
        let qt = q.transpose();
        self.vv = q * self.vv * qt;
        self.vs = q * self.vs * qt;
        self.ss = q * self.ss * qt;
        self.vg = q * self.vg;
        self.vr = q * self.vr;
        self.sg = q * self.sg;
        self.sr = q * self.sr;
    }

    /// The full covariance of (V, S, g, r), M = 4N.
    fn to_dense<const M: usize>(&self) -> SMatrix<f64, M, M> {
        assert_eq!(M, 4 * N);
        let mut p = SMatrix::<f64, M, M>::zeros();
        let mut put = |r: usize, c: usize, b: &SMatrix<f64, N, N>| {
            p.fixed_view_mut::<N, N>(r * N, c * N).copy_from(b);
            p.fixed_view_mut::<N, N>(c * N, r * N)
                .copy_from(&b.transpose());
        };
        put(0, 0, &self.vv);
        put(0, 1, &self.vs);
        put(1, 1, &self.ss);
        put(0, 2, &self.vg);
        put(0, 3, &self.vr);
        put(1, 2, &self.sg);
        put(1, 3, &self.sr);
        put(2, 2, &SMatrix::from_diagonal(&self.gg));
        put(3, 3, &SMatrix::from_diagonal(&self.rr));
        p
    }

    /// The blocks back from `to_dense`'s layout. The biases' own blocks are
    /// diagonal and their cross block zero in every product of the maps
    /// below (they hold exact zeros), so nothing is dropped.
    fn from_dense<const M: usize>(p: &SMatrix<f64, M, M>) -> Channel<N> {
        assert_eq!(M, 4 * N);
        let b = |r: usize, c: usize| p.fixed_view::<N, N>(r * N, c * N).into_owned();
        Channel {
            vv: b(0, 0),
            vs: b(0, 1),
            ss: b(1, 1),
            vg: b(0, 2),
            vr: b(0, 3),
            sg: b(1, 2),
            sr: b(1, 3),
            gg: b(2, 2).diagonal(),
            rr: b(3, 3).diagonal(),
        }
    }
}

/// The covariance map of m steps, `P ↦ Φ·P·Φᵀ + Q`.
#[derive(Clone, Copy)]
struct Block<const M: usize> {
    phi: SMatrix<f64, M, M>,
    q: SMatrix<f64, M, M>,
}

impl<const M: usize> Block<M> {
    /// One step in the platform frame of its start, then re-expressed in
    /// the frame of its end (`e` = R_kᵀ·R_{k+1}, the turn over the step);
    /// the same recurrence as `Channel::step`, as matrices. State order
    /// (V, S, g, r), each N axes.
    fn step<const N: usize>(e: &SMatrix<f64, N, N>, d: &Drive<N>, dt: f64) -> Block<M> {
        assert_eq!(M, 4 * N);
        let h = 0.5 * dt;
        let (i, et) = (SMatrix::<f64, N, N>::identity(), e.transpose());
        let diag = |v: &SVector<f64, N>| SMatrix::<f64, N, N>::from_diagonal(v);
        let ug = (i + e * diag(&d.decay)) * h;
        let ur = (i + e) * h;
        let mut phi = SMatrix::<f64, M, M>::zeros();
        let mut put = |r: usize, c: usize, b: SMatrix<f64, N, N>| {
            phi.fixed_view_mut::<N, N>(r * N, c * N).copy_from(&b);
        };
        put(0, 0, et);
        put(0, 2, et * ug);
        put(0, 3, et * ur);
        put(1, 0, et * dt);
        put(1, 1, et);
        put(1, 2, et * ug * h);
        put(1, 3, et * ur * h);
        put(2, 2, diag(&d.decay));
        put(3, 3, i);
        // Q = Σ_j G_j·G_jᵀ over the three drives (Gauss–Markov, random
        // walk, white), G_j the state's response to that unit normal.
        let mut q = SMatrix::<f64, M, M>::zeros();
        let drives = [
            (e * diag(&d.drive) * h, Some((2, diag(&d.drive)))),
            (e * diag(&d.walk) * h, Some((3, diag(&d.walk)))),
            (diag(&d.white), None),
        ];
        for (u, bias) in drives {
            let mut g = SMatrix::<f64, M, N>::zeros();
            g.fixed_view_mut::<N, N>(0, 0).copy_from(&(et * u));
            g.fixed_view_mut::<N, N>(N, 0).copy_from(&(et * u * h));
            if let Some((row, b)) = bias {
                g.fixed_view_mut::<N, N>(row * N, 0).copy_from(&b);
            }
            q += g * g.transpose();
        }
        Block { phi, q }
    }

    /// `self`, then `next`.
    fn then(&self, next: &Block<M>) -> Block<M> {
        Block {
            phi: next.phi * self.phi,
            q: next.phi * self.q * next.phi.transpose() + next.q,
        }
    }

    fn apply(&self, p: &SMatrix<f64, M, M>) -> SMatrix<f64, M, M> {
        self.phi * p * self.phi.transpose() + self.q
    }
}

/// Steps of one constant turn per step: a time-invariant system, so m
/// steps compose from the powers Φ^(2^j) by binary expansion, exactly (to
/// rounding). A few composed blocks are kept, as the grid's intervals
/// repeat two lengths.
struct Blocks<const M: usize> {
    /// The turn per step's bits, identifying the table.
    key: u64,
    powers: Vec<Block<M>>,
    kept: Vec<(u64, Block<M>)>,
    slot: usize,
}

const KEPT_BLOCKS: usize = 4;

impl<const M: usize> Blocks<M> {
    fn new(key: u64, one: Block<M>) -> Blocks<M> {
        Blocks {
            key,
            powers: vec![one],
            kept: Vec::with_capacity(KEPT_BLOCKS),
            slot: 0,
        }
    }

    fn block(&mut self, m: u64) -> Block<M> {
        if let Some((_, b)) = self.kept.iter().find(|(n, _)| *n == m) {
            return *b;
        }
        let bits = 64 - m.leading_zeros() as usize;
        while self.powers.len() < bits {
            let last = self.powers[self.powers.len() - 1];
            self.powers.push(last.then(&last));
        }
        let mut out: Option<Block<M>> = None;
        for (j, p) in self.powers.iter().enumerate().take(bits) {
            if m >> j & 1 == 1 {
                out = Some(out.map_or(*p, |o| o.then(p)));
            }
        }
        let out = out.expect("m ≥ 1");
        if self.kept.len() < KEPT_BLOCKS {
            self.kept.push((m, out));
        } else {
            self.kept[self.slot] = (m, out);
            self.slot = (self.slot + 1) % KEPT_BLOCKS;
        }
        out
    }
}

/// The last sample k ≤ `steps` with k·Δt < `end` (as the simulator
/// assigns samples to segments), or `steps` when the segment outlasts T.
fn last_sample(end: f64, dt: f64, steps: u64) -> u64 {
    if end.is_nan() || end / dt > steps as f64 {
        return steps;
    }
    let mut last = ((end / dt).ceil() as u64).saturating_sub(1);
    while last > 0 && last as f64 * dt >= end {
        last -= 1;
    }
    while last < steps && ((last + 1) as f64 * dt) < end {
        last += 1;
    }
    last
}

/// The envelope's output: σ at the grid's samples, the y channel advanced
/// there in one block (it never turns).
struct Recorder<'a, F: Fn((f64, f64)) -> SMatrix<f64, 2, 2>> {
    grid: Grid,
    out: Vec<[f64; 6]>,
    y: SMatrix<f64, 4, 4>,
    y_at: u64,
    y_blocks: Blocks<4>,
    rot: &'a F,
}

impl<F: Fn((f64, f64)) -> SMatrix<f64, 2, 2>> Recorder<'_, F> {
    /// Records sample k if it is a grid point (θ its platform angle).
    fn record(&mut self, k: u64, theta: f64, xz: &Channel<2>) {
        if self.grid.next_k != k {
            return;
        }
        if k > self.y_at {
            self.y = self.y_blocks.block(k - self.y_at).apply(&self.y);
            self.y_at = k;
        }
        let r = (self.rot)(cis(theta));
        let (vv, ss) = (r * xz.vv * r.transpose(), r * xz.ss * r.transpose());
        let before = self.grid.values.len();
        self.grid
            .sample(k, 0.0, &Vector3::zeros(), &Vector3::zeros());
        for _ in before..self.grid.values.len() {
            self.out.push([
                vv[(0, 0)].sqrt(),
                self.y[(0, 0)].sqrt(),
                vv[(1, 1)].sqrt(),
                ss[(0, 0)].sqrt(),
                self.y[(1, 1)].sqrt(),
                ss[(1, 1)].sqrt(),
            ]);
        }
    }
}

/// 1σ of V and S from the noise alone, by propagating the covariance of the
/// discrete system the simulator integrates (state: V, S, Gauss–Markov and
/// random-walk biases; the y channel apart, as rotation about y never mixes
/// it), at the grid's times.
///
/// The horizontal state is carried in the platform frame of the current
/// sample, where one step depends only on the turn Δθ over it, not on θ:
/// through a constant-rate segment (fixed, continuous, a dwell, a cruise)
/// the system is time-invariant and advances a whole grid interval at once
/// (`Blocks`); only accelerating segments and the steps that straddle a
/// segment boundary go sample by sample. At each grid point the blocks are
/// turned back to the navigation frame by R(θ_k).
pub fn envelope(scn: &Scenario, sim: &Simulation, plan: &Plan, points: usize) -> Vec<[f64; 6]> {
    let dt = plan.dt;
    let n = &sim.noise;
    let c = noise::Coefficients::new(n, dt);
    let pick2 = |v: [f64; 3]| SVector::<f64, 2>::new(v[0], v[2]);
    let pick1 = |v: [f64; 3]| SVector::<f64, 1>::new(v[1]);
    let (horizontal, vertical) = (
        Drive {
            decay: pick2(c.decay),
            drive: pick2(c.drive),
            walk: pick2(c.walk),
            white: pick2(c.white),
        },
        Drive {
            decay: pick1(c.decay),
            drive: pick1(c.drive),
            walk: pick1(c.walk),
            white: pick1(c.white),
        },
    );
    let mut xz = Channel::new(pick2(n.bias_instability));
    let (sp, cp) = scn.angle_error.sin_cos();
    // Platform → instrument on (x, z) at θ: C(θ)ᵀ·C(Δφ)ᵀ.
    let rot = |(c, s): (f64, f64)| {
        SMatrix::<f64, 2, 2>::new(
            c * cp - s * sp,
            -(c * sp + s * cp),
            s * cp + c * sp,
            c * cp - s * sp,
        )
    };
    // The turn by Δθ (R(θ)ᵀ·R(θ + Δθ), whatever Δφ).
    let turn = |d: f64| {
        let (s, c) = d.sin_cos();
        SMatrix::<f64, 2, 2>::new(c, -s, s, c)
    };

    let mut rec = Recorder {
        grid: Grid::new(plan.steps, points),
        out: Vec::with_capacity(points),
        y: Channel::new(pick1(n.bias_instability)).to_dense::<4>(),
        y_at: 0,
        y_blocks: Blocks::new(
            0,
            Block::step(&SMatrix::<f64, 1, 1>::identity(), &vertical, dt),
        ),
        rot: &rot,
    };
    // Walked segment by segment, not sample by sample.
    let mut walk = Angles::new(&plan.profile, dt);
    let mut tables: Vec<Blocks<8>> = Vec::new();
    let mut k = 0u64;
    rec.record(0, walk.theta_at(0.0), &xz);
    while k < plan.steps {
        let seg = walk.seg;
        // The last sample in this segment (samples at t_k = k·Δt as the
        // simulator counts them), and at most the last one.
        let end = walk.seg_end();
        let last = last_sample(end, dt, plan.steps).max(k);
        if seg.acceleration == 0.0 {
            let d = seg.rate * dt;
            let key = d.to_bits();
            let table = match tables.iter().position(|t| t.key == key) {
                Some(i) => i,
                None => {
                    tables.push(Blocks::new(key, Block::step(&turn(d), &horizontal, dt)));
                    tables.len() - 1
                }
            };
            while k < last {
                let stop = last.min(rec.grid.next_k);
                let mut p = xz.to_dense::<8>();
                p = tables[table].block(stop - k).apply(&p);
                xz = Channel::from_dense(&p);
                k = stop;
                rec.record(k, walk.theta_at(k as f64 * dt), &xz);
            }
        } else {
            while k < last {
                let (t0, t1) = (k as f64 * dt, (k + 1) as f64 * dt);
                xz.advance(
                    &turn(walk.theta_at(t1) - walk.theta_at(t0)),
                    &horizontal,
                    dt,
                );
                k += 1;
                rec.record(k, walk.theta_at(t1), &xz);
            }
        }
        if k == plan.steps {
            break;
        }
        // The step out of the segment, by the exact turn across the boundary.
        let (t0, t1) = (k as f64 * dt, (k + 1) as f64 * dt);
        let theta0 = walk.theta_at(t0);
        walk.seek(t1);
        xz.advance(&turn(walk.theta_at(t1) - theta0), &horizontal, dt);
        k += 1;
        rec.record(k, walk.theta_at(t1), &xz);
    }
    rec.out
}

/// (cos θ_k, sin θ_k) for k < count, as the simulator generates them (for
/// checking the recurrence against the profile, and for previews).
pub fn platform_angles(profile: &Profile, dt: f64, count: usize) -> Vec<(f64, f64)> {
    let mut a = Angles::new(profile, dt);
    (0..count).map(|_| a.next()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The harmonics reproduce the term-by-term δA at any angle, tilted,
    /// with Δφ, both models, to rounding.
    #[test]
    fn harmonics_equal_the_model_at_every_angle() {
        let mut s = Scenario::table2();
        s.scale_factor = Vector3::new(3e-4, -2e-4, 1e-4);
        s.misalignment.xz = 1e-4;
        s.misalignment.zy = -3e-4;
        s.misalignment.yx = 2e-4;
        s.angle_error = 0.2;
        s.specific_force = Vector3::new(0.3, 9.8, -0.4);
        for model in [Model::Complete, Model::Paper17] {
            s.model = model;
            let m = Model3::new(&s, [1e-3, -2e-3]);
            let scale = (0..64)
                .map(|j| m.exact((j as f64).cos(), (j as f64).sin()).amax())
                .fold(0.0, f64::max);
            for j in 0..1000 {
                let th = j as f64 * 0.0137 - 3.0;
                let (sn, c) = th.sin_cos();
                let err = (m.delta_a(c, sn) - m.exact(c, sn)).amax();
                assert!(err <= 1e-14 * scale, "θ = {th}: {err} against {scale}");
            }
        }
        // A bias alone is all first harmonic: its mean is exactly zero.
        let b = Scenario {
            angle_error: 0.3,
            ..Scenario::table2()
        };
        let m = Model3::new(&b, [0.0; 2]);
        assert_eq!((m.harmonics[0].x, m.harmonics[0].z), (0.0, 0.0));
    }
}
