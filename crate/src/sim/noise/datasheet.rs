//! The noise as a datasheet states it, read into the processes rotmod
//! simulates (`simulation.noise.datasheet`, docs/cli.md):
//!
//! - the white noise's density — velocity random walk (m/s/√h, µg/√Hz),
//!   angle random walk (°/√h) — is the process's own figure;
//! - the bias instability is the Allan deviation's floor B_floor at an
//!   averaging time τ_B. It is simulated as a first-order Gauss–Markov
//!   bias, whose Allan deviation peaks at [`GM_PEAK_RATIO`]·σ when
//!   τ = [`GM_PEAK_TAU`]·T_c: so σ = B_floor / 0.6174 and
//!   T_c = τ_B / 1.8926. A datasheet that gives IEEE 952's coefficient B
//!   instead (`"bias_instability_is": "ieee_b"`) means a floor of
//!   [`IEEE_B_FLOOR`]·B (a flicker floor is B·√(2 ln 2 / π));
//! - the random walk of the bias (µg/√s, °/h/√h) is its own figure.
//!
//! Each figure is a number with a unit ("0.06 m/s/√h", "0.5 deg/h"; the
//! `units` table's ids and labels), or a plain number in SI; it applies to
//! all three axes, as a datasheet's one figure does. Units: SI out.

use serde::Deserialize;

use super::{GyroNoise, Noise};
use crate::error::at_path;
use crate::limits;

/// A Gauss–Markov process's Allan deviation peaks at this ratio of its σ
/// (to the four digits datasheet practice uses).
pub const GM_PEAK_RATIO: f64 = 0.6174;
/// … at this many correlation times.
pub const GM_PEAK_TAU: f64 = 1.8926;
/// A flicker floor of the Allan deviation per unit of IEEE 952's B.
pub const IEEE_B_FLOOR: f64 = 0.664;

/// The longest averaging time of a floor: its correlation time stays
/// within the simulator's 1e9 s.
const MAX_TAU_B: f64 = 1e9 * GM_PEAK_TAU;

/// What a datasheet's bias-instability figure is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FloorIs {
    /// The Allan deviation's floor itself.
    #[default]
    Floor,
    /// IEEE 952's coefficient B.
    IeeeB,
}

/// One figure, read in SI: a number with a unit of its kind, or a plain
/// number already in SI; checked to lie in 0 ≤ value ≤ `max`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Figure(pub f64);

/// Reads a figure of `kind` (a `units` kind), at most `max` in SI.
fn figure<'de, D: serde::Deserializer<'de>>(
    d: D,
    kind: &str,
    max: f64,
    si: &str,
) -> Result<Figure, D::Error> {
    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Given {
        Number(f64),
        Text(String),
    }
    let v = match Given::deserialize(d)
        .map_err(|_| serde::de::Error::custom("must be a number with a unit, as text"))?
    {
        Given::Number(v) => v,
        Given::Text(t) => crate::units::figure(".", kind, &t).map_err(|e| match e {
            crate::error::Error::Field { message, .. } => serde::de::Error::custom(message),
            other => serde::de::Error::custom(other.to_string()),
        })?,
    };
    if !(v.is_finite() && (0.0..=max).contains(&v)) {
        return Err(serde::de::Error::custom(format!(
            "{} {si} is out of range; allowed: 0 ≤ value ≤ {} {si}",
            crate::error::shown(v),
            crate::error::shown(max)
        )));
    }
    Ok(Figure(v))
}

/// A reader of figures of one unit kind, within the SI process's limit.
macro_rules! reader {
    ($name:ident, $kind:literal, $limit:expr) => {
        fn $name<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Figure, D::Error> {
            figure(d, $kind, $limit.max, $limit.unit)
        }
    };
}

reader!(density, "density", limits::VRW);
reader!(acceleration, "acceleration", limits::ACC_INSTABILITY);
reader!(walk, "walk", limits::ACC_WALK);
reader!(arw, "arw", limits::ARW);
reader!(drift, "drift", limits::GYRO_INSTABILITY);
reader!(rrw, "rrw", limits::RATE_WALK);

fn time<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Figure>, D::Error> {
    figure(d, "time", MAX_TAU_B, "s").map(Some)
}

/// The accelerometers' noise as the datasheet gives it, and the gyros'.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Datasheet {
    #[serde(deserialize_with = "density")]
    pub vrw: Figure,
    #[serde(deserialize_with = "acceleration")]
    pub bias_instability: Figure,
    #[serde(deserialize_with = "time")]
    pub bias_instability_tau: Option<Figure>,
    pub bias_instability_is: FloorIs,
    #[serde(deserialize_with = "walk")]
    pub bias_random_walk: Figure,
    pub gyro: GyroDatasheet,
}

/// The gyros' noise as the datasheet gives it.
#[derive(Debug, Clone, Copy, PartialEq, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GyroDatasheet {
    #[serde(deserialize_with = "arw")]
    pub arw: Figure,
    #[serde(deserialize_with = "drift")]
    pub bias_instability: Figure,
    #[serde(deserialize_with = "time")]
    pub bias_instability_tau: Option<Figure>,
    pub bias_instability_is: FloorIs,
    #[serde(deserialize_with = "rrw")]
    pub rate_random_walk: Figure,
}

/// A floor and its averaging time as a Gauss–Markov σ and correlation
/// time; no process without a floor. `at` names the figures in errors.
fn gauss_markov(
    at: &str,
    figure: Figure,
    is: FloorIs,
    tau_b: Option<Figure>,
) -> Result<(f64, f64), String> {
    let floor = match is {
        FloorIs::Floor => figure.0,
        FloorIs::IeeeB => IEEE_B_FLOOR * figure.0,
    };
    if floor == 0.0 {
        return Ok((0.0, 0.0));
    }
    let tau_b = tau_b.filter(|t| t.0 > 0.0).ok_or_else(|| {
        at_path(
            &format!("{at}bias_instability_tau"),
            "is required with a bias instability: the averaging time of the Allan floor; allowed: a time of more than 0 s, such as \"100 s\"",
        )
    })?;
    Ok((floor / GM_PEAK_RATIO, tau_b.0 / GM_PEAK_TAU))
}

impl Datasheet {
    /// The processes (SI, the same on every axis); the error, for a floor
    /// without its averaging time, carries the figure's path.
    pub fn noise(&self) -> Result<Noise, String> {
        let three = |v: f64| [v; 3];
        let (sigma, tau) = gauss_markov(
            "datasheet.",
            self.bias_instability,
            self.bias_instability_is,
            self.bias_instability_tau,
        )?;
        let g = &self.gyro;
        let (g_sigma, g_tau) = gauss_markov(
            "datasheet.gyro.",
            g.bias_instability,
            g.bias_instability_is,
            g.bias_instability_tau,
        )?;
        Ok(Noise {
            vrw: three(self.vrw.0),
            bias_instability: three(sigma),
            correlation_time: three(tau),
            bias_random_walk: three(self.bias_random_walk.0),
            gyro: GyroNoise {
                arw: three(g.arw.0),
                bias_instability: three(g_sigma),
                correlation_time: three(g_tau),
                rate_random_walk: three(g.rate_random_walk.0),
            },
        })
    }
}
