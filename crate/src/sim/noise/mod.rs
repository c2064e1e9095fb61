//! Accelerometer noise and drift per platform axis, seeded and portable.
//!
//! Per axis i, at the sample period Δt (SI):
//! - velocity random walk: white acceleration noise of density `vrw` (m/s/√s);
//!   over one step it adds N(0, vrw²·Δt) to the velocity;
//! - bias instability: a first-order Gauss–Markov bias of stationary σ
//!   `bias_instability` (m/s²) and correlation time τ: exactly discretised,
//!   b ← e^{−Δt/τ}·b + σ·√(1 − e^{−2Δt/τ})·w, started in its stationary law;
//! - bias random walk: b ← b + q·√Δt·w, q = `bias_random_walk` (m/s²/√s).
//!
//! The figures come in SI, or as a datasheet states them ([`datasheet`]).
//! The normals that drive them: `normal`.

pub mod datasheet;
mod normal;

pub use normal::{normal, rng, Normals, Rng, Stream, SLOTS};

use serde::{Deserialize, Serialize};

use crate::error::Error;

/// The noise figures, per platform axis (SI), read from SI figures or
/// from `datasheet`, never both.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(try_from = "NoiseInput")]
pub struct Noise {
    pub vrw: [f64; 3],
    pub bias_instability: [f64; 3],
    pub correlation_time: [f64; 3],
    pub bias_random_walk: [f64; 3],
    /// The gyros' noise, for the INS model (docs/ins.md).
    #[serde(skip_serializing_if = "GyroNoise::is_zero")]
    pub gyro: GyroNoise,
}

/// The `noise` object as written: the SI figures or a datasheet's.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct NoiseInput {
    vrw: Option<[f64; 3]>,
    bias_instability: Option<[f64; 3]>,
    correlation_time: Option<[f64; 3]>,
    bias_random_walk: Option<[f64; 3]>,
    gyro: Option<GyroNoise>,
    datasheet: Option<datasheet::Datasheet>,
}

impl TryFrom<NoiseInput> for Noise {
    type Error = String;

    fn try_from(n: NoiseInput) -> Result<Noise, String> {
        let si = n.vrw.is_some()
            || n.bias_instability.is_some()
            || n.correlation_time.is_some()
            || n.bias_random_walk.is_some()
            || n.gyro.is_some();
        match n.datasheet {
            Some(_) if si => Err(crate::error::at_path(
                "datasheet",
                "cannot stand beside SI figures; allowed: the noise as a datasheet states it, or in SI (vrw, bias_instability, …), not both",
            )),
            Some(d) => d.noise(),
            None => Ok(Noise {
                vrw: n.vrw.unwrap_or_default(),
                bias_instability: n.bias_instability.unwrap_or_default(),
                correlation_time: n.correlation_time.unwrap_or_default(),
                bias_random_walk: n.bias_random_walk.unwrap_or_default(),
                gyro: n.gyro.unwrap_or_default(),
            }),
        }
    }
}

/// The gyros' noise per platform axis, the accelerometers' processes in
/// angular units: angle random walk `arw` (rad/√s: white rate noise, over
/// a step an angle N(0, arw²·Δt)), a Gauss–Markov bias of stationary σ
/// `bias_instability` (rad/s) and correlation time τ, and a rate random
/// walk `rate_random_walk` (rad/s/√s).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GyroNoise {
    pub arw: [f64; 3],
    pub bias_instability: [f64; 3],
    pub correlation_time: [f64; 3],
    pub rate_random_walk: [f64; 3],
}

impl GyroNoise {
    pub fn is_zero(&self) -> bool {
        self.arw == [0.0; 3]
            && self.bias_instability == [0.0; 3]
            && self.rate_random_walk == [0.0; 3]
    }

    /// The same processes as an accelerometer's [`Noise`] (white, Gauss–
    /// Markov, random walk), for [`Processes`].
    pub fn as_processes(&self) -> Noise {
        Noise {
            vrw: self.arw,
            bias_instability: self.bias_instability,
            correlation_time: self.correlation_time,
            bias_random_walk: self.rate_random_walk,
            gyro: GyroNoise::default(),
        }
    }
}

impl Noise {
    /// No accelerometer noise (the gyros' is the INS model's alone).
    pub fn is_zero(&self) -> bool {
        self.vrw == [0.0; 3]
            && self.bias_instability == [0.0; 3]
            && self.bias_random_walk == [0.0; 3]
    }

    pub fn validate(&self) -> Result<(), Error> {
        use crate::limits::{
            Range, ACC_INSTABILITY, ACC_WALK, ARW, GYRO_INSTABILITY, RATE_WALK, VRW,
        };
        let check = |name: &str, v: [f64; 3], range: Range| {
            range
                .check3(&format!("simulation.noise.{name}"), v)
                .map(|_| ())
        };
        check("vrw", self.vrw, VRW)?;
        check("bias_instability", self.bias_instability, ACC_INSTABILITY)?;
        check("bias_random_walk", self.bias_random_walk, ACC_WALK)?;
        check_tau(
            "simulation.noise",
            self.bias_instability,
            self.correlation_time,
        )?;
        let g = &self.gyro;
        check("gyro.arw", g.arw, ARW)?;
        check(
            "gyro.bias_instability",
            g.bias_instability,
            GYRO_INSTABILITY,
        )?;
        check("gyro.rate_random_walk", g.rate_random_walk, RATE_WALK)?;
        check_tau(
            "simulation.noise.gyro",
            g.bias_instability,
            g.correlation_time,
        )
    }
}

/// A Gauss–Markov process's correlation time, where it has a σ.
fn check_tau(path: &str, sigma: [f64; 3], tau: [f64; 3]) -> Result<(), Error> {
    for i in 0..3 {
        let t = tau[i];
        if sigma[i] > 0.0 && !(t.is_finite() && t > 0.0 && t <= 1e9) {
            return Err(Error::field(
                &format!("{path}.correlation_time[{i}]"),
                format!(
                    "{t} is out of range; allowed: 0 < value ≤ 1e9 s where bias_instability > 0"
                ),
            ));
        }
    }
    Ok(())
}

/// The per-step coefficients, per platform axis: Gauss–Markov decay
/// e^{−Δt/τ} and drive σ·√(1 − e^{−2Δt/τ}), random-walk drive q·√Δt, and
/// the white velocity increment's σ, vrw·√Δt.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coefficients {
    pub decay: [f64; 3],
    pub drive: [f64; 3],
    pub walk: [f64; 3],
    pub white: [f64; 3],
}

impl Coefficients {
    pub fn new(noise: &Noise, dt: f64) -> Coefficients {
        let mut c = Coefficients {
            decay: [0.0; 3],
            drive: [0.0; 3],
            walk: [0.0; 3],
            white: [0.0; 3],
        };
        for i in 0..3 {
            c.white[i] = noise.vrw[i] * dt.sqrt();
            if noise.bias_instability[i] > 0.0 {
                let tau = noise.correlation_time[i];
                c.decay[i] = crate::math::exp(-dt / tau);
                // 1 − e^{−2Δt/τ} without cancellation for Δt ≪ τ.
                c.drive[i] =
                    noise.bias_instability[i] * (-crate::math::exp_m1(-2.0 * dt / tau)).sqrt();
            }
            c.walk[i] = noise.bias_random_walk[i] * dt.sqrt();
        }
        c
    }
}

/// The noise processes' state.
#[derive(Debug, Clone)]
pub struct Processes {
    pub coefficients: Coefficients,
    gm: [f64; 3],
    rw: [f64; 3],
    any_bias: bool,
    any_white: bool,
}

impl Processes {
    /// Coefficients for step `dt`; the Gauss–Markov state starts stationary.
    pub fn new(noise: &Noise, dt: f64, rng: &mut Rng) -> Processes {
        let coefficients = Coefficients::new(noise, dt);
        let mut gm = [0.0; 3];
        for (i, g) in gm.iter_mut().enumerate() {
            if coefficients.drive[i] > 0.0 {
                *g = noise.bias_instability[i] * normal(rng);
            }
        }
        Processes {
            coefficients,
            gm,
            rw: [0.0; 3],
            any_bias: coefficients
                .drive
                .iter()
                .chain(&coefficients.walk)
                .any(|&x| x > 0.0),
            any_white: coefficients.white.iter().any(|&x| x > 0.0),
        }
    }

    /// The current bias (Gauss–Markov + random walk), platform frame (m/s²).
    pub fn bias(&self) -> [f64; 3] {
        [
            self.gm[0] + self.rw[0],
            self.gm[1] + self.rw[1],
            self.gm[2] + self.rw[2],
        ]
    }

    pub fn has_bias(&self) -> bool {
        self.any_bias
    }

    pub fn has_white(&self) -> bool {
        self.any_white
    }

    /// Which of a step's `SLOTS` normals are drawn, in stream order: the
    /// three white terms, then each axis's Gauss–Markov and random-walk
    /// drive (slot 3 + 2i and 4 + 2i for axis i).
    pub fn slots(&self) -> [bool; SLOTS] {
        let c = &self.coefficients;
        let mut out = [false; SLOTS];
        for i in 0..3 {
            out[i] = c.white[i] > 0.0;
            out[3 + 2 * i] = c.drive[i] > 0.0;
            out[4 + 2 * i] = c.walk[i] > 0.0;
        }
        out
    }

    /// Advances one step with `z` (laid out as `slots`, zero where a term
    /// is off); returns the step's white velocity increment (m/s) and the
    /// new bias (m/s²), platform frame. Branch-free: an inactive term's
    /// coefficient and normal are both zero, so it adds an exact zero and
    /// the numbers are those of skipping it. (Returned, not re-read from
    /// `self`: the hot loop then keeps them in registers.)
    #[inline(always)]
    pub fn step(&mut self, z: &[f64; SLOTS]) -> ([f64; 3], [f64; 3]) {
        let c = &self.coefficients;
        let mut w = [0.0; 3];
        let mut b = [0.0; 3];
        for i in 0..3 {
            w[i] = c.white[i] * z[i];
            self.gm[i] = c.decay[i] * self.gm[i] + c.drive[i] * z[3 + 2 * i];
            self.rw[i] += c.walk[i] * z[4 + 2 * i];
            b[i] = self.gm[i] + self.rw[i];
        }
        (w, b)
    }
}
