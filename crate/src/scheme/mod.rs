//! Rotation schemes as data, and the angle profile θ(t) each one makes
//! (docs/open-loop.md §7): fixed, continuous, reversing and indexed about
//! the vertical, and sequences of steps about either axis of a two-axis
//! gimbal ([`gimbal`]), with instantaneous rate changes or
//! constant-acceleration ramps. Rates in rad/s, angles in rad, times in s,
//! accelerations in rad/s².
//!
//! - this module: the schemes as data (what `simulation.rotation` reads);
//! - [`gimbal`]: the two-axis gimbal's poses and segment frames;
//! - `build`: the profile each scheme makes, every field checked;
//! - `profile`: the profile and what it answers at any time;
//! - `cycle`: one cycle's means and facts, by quadrature;
//! - `presets`: the ready-made schemes, with their sources;
//! - `read`: a scheme read from JSON strictly, errors at their full path.

mod build;
mod cycle;
pub mod gimbal;
mod presets;
mod profile;
mod read;

pub use build::{MAX_INDEXED_ANGLES, MAX_RATE, MAX_SEGMENTS, MAX_SEQUENCE_STEPS, MIN_RATE};
pub(crate) use cycle::pieces;
pub use cycle::{CycleFacts, CycleMeans, Excursion, NetTurns};
pub use presets::{
    from_body, listing, preset, presets, retired_presets, BodyTurn, Listed, RetiredPreset,
    SchemePreset,
};
pub use profile::{Motion, Profile, Segment};

use crate::error::{shown, Error};
use crate::scheme::gimbal::Axis;

/// A rotation scheme, described by data (JSON `{"kind": "continuous", "rate": 0.63}`).
/// Rates in rad/s, angles in rad, times in s, accelerations in rad/s².
/// `acceleration` (optional, > 0) replaces instantaneous rate changes by
/// constant-acceleration ramps.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Scheme {
    /// The platform does not turn.
    Fixed,
    /// At `rate` from t = 0 (spun up from rest when `acceleration` is given).
    Continuous {
        rate: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        acceleration: Option<f64>,
    },
    /// `turns` turns at +`rate`, then `turns` at −`rate`, repeating. With a
    /// finite acceleration the platform lingers near each reversal angle;
    /// after whole turns every reversal is at the same angle, so the bias is
    /// left unmodulated there and its velocity grows with T. A fractional
    /// number of turns is worse: each leg's cruise leaves ~|b|/ω behind.
    Reversing {
        rate: f64,
        turns: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        acceleration: Option<f64>,
    },
    /// Dwell `dwell` s at each of `angles` in turn (then back to the first),
    /// moving between them in `transition` s, or, without it, as fast as
    /// `acceleration` allows; every move accelerates for half its time and
    /// decelerates for the other half. The moves go by the signed differences
    /// of the listed angles, so a list never winds up a cable. A move leaves
    /// the bias it sweeps over unmodulated; a move back over the same angles
    /// adds to it rather than cancelling (0°, 180°, 0° grows with T), while
    /// 0°, 180°, 360°, 180° pairs every move with its opposite.
    Indexed {
        angles: Vec<f64>,
        dwell: f64,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        transition: Option<f64>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        acceleration: Option<f64>,
    },
    /// `steps` in turn, then again from the first. Each turns one gimbal
    /// axis — `y`, the vertical (outer), or `x`, the platform's level x
    /// (inner) — by its signed `angle`, at `rate` (ramping at
    /// `acceleration` when given) or in `duration` s at a constant rate,
    /// then dwells `dwell` s. A single-axis scheme leaves the vertical
    /// gyro's and accelerometer's biases unmodulated; turning about x too
    /// turns them over. With both axes each must come back to its start
    /// angle, by whole turns, once a cycle (or the poses would drift from
    /// cycle to cycle).
    Sequence {
        steps: Vec<Step>,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        acceleration: Option<f64>,
    },
    /// A preset named in the input (`{"preset": "dual8"}`), as read: the
    /// input layer replaces it by the preset's scheme at the scenario's
    /// rate ([`Scheme::resolve`]) before anything uses it.
    #[serde(skip)]
    Preset(String),
}

/// Reads `simulation.rotation` (and each of `compare`): a scheme, or
/// `{"preset": "<id>"}` naming one of [`presets`].
pub fn read<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Scheme, D::Error> {
    use serde::de::Error as _;
    use serde::Deserialize as _;
    // Read whole first, to tell a preset from a scheme; a scheme's own
    // error keeps its path inside the object.
    let v = read::Strict::deserialize(d)?.0;
    if let Some(id) = v.as_object().and_then(|o| o.get("preset")) {
        if v.as_object().is_some_and(|o| o.len() > 1) {
            return Err(D::Error::custom(
                "a preset takes no other field; allowed: {\"preset\": \"<id>\"} alone, or a scheme with its \"kind\"",
            ));
        }
        return match id.as_str() {
            Some(id) => Ok(Scheme::Preset(id.to_string())),
            None => Err(D::Error::custom(
                "a preset is named by its id, as text (rotmod schemes lists them)",
            )),
        };
    }
    read::scheme(v).map_err(D::Error::custom)
}

/// [`read`] for a list of schemes.
pub fn read_all<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<Scheme>, D::Error> {
    use serde::Deserialize as _;
    #[derive(serde::Deserialize)]
    struct One(#[serde(deserialize_with = "read")] Scheme);
    Ok(Vec::<One>::deserialize(d)?
        .into_iter()
        .map(|o| o.0)
        .collect())
}

impl Scheme {
    /// The scheme in words, its numbers SI (rad/s, s).
    pub fn describe(&self) -> String {
        match self {
            Scheme::Fixed => "a fixed platform".into(),
            Scheme::Continuous { rate, .. } => format!(
                "continuous one-way rotation about the vertical at {} rad/s",
                shown(*rate)
            ),
            Scheme::Reversing { rate, turns, .. } => format!(
                "reversing rotation about the vertical, {} {} each way at {} rad/s",
                shown(*turns),
                if *turns == 1.0 { "turn" } else { "turns" },
                shown(*rate)
            ),
            Scheme::Indexed {
                angles,
                dwell,
                transition,
                ..
            } => format!(
                "indexed about the vertical: {} positions, {} s dwells, {}",
                angles.len(),
                shown(*dwell),
                match transition {
                    Some(t) => format!("{} s moves", shown(*t)),
                    None => "moves as fast as the acceleration allows".into(),
                }
            ),
            Scheme::Sequence { steps, .. } => {
                let about = |a: Axis| steps.iter().filter(|s| s.axis == a).count();
                format!(
                    "a sequence of {} turns, {} about the vertical (y) and {} about the level x",
                    steps.len(),
                    about(Axis::Y),
                    about(Axis::X)
                )
            }
            Scheme::Preset(id) => format!("the preset {}", crate::error::printable(id, 40)),
        }
    }

    /// The scheme itself, a named preset replaced by its scheme at the
    /// calculator's rate `omega`; errors name `path`.
    pub fn resolve(self, path: &str, omega: f64) -> Result<Scheme, Error> {
        match self {
            Scheme::Preset(id) => preset(&format!("{path}.preset"), &id, omega),
            other => Ok(other),
        }
    }
}

/// One step of a [`Scheme::Sequence`]: a turn of `angle` rad about `axis`
/// at `rate` rad/s or in `duration` s (exactly one of them), then a dwell
/// of `dwell` s.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    #[serde(default)]
    pub axis: Axis,
    pub angle: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration: Option<f64>,
    #[serde(default)]
    pub dwell: f64,
}
