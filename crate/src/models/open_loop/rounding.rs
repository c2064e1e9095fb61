//! What is zero to rounding: the one rule, for the CLI and the page.
//!
//! The closed forms reach a small error by cancelling terms as large as the
//! forcing's amplitude a (m/s²) times T (a velocity) or times T² (a
//! position). What is left below `ROUNDING` (1e-12) of that scale is
//! rounding, not a result: 1 h at 10 °/s is exactly 100 turns, and the
//! bias's V(T) comes out 3.5e-15 m/s where it is 0. Such a value is
//! reported as zero to rounding; its number is kept as computed.
//!
//! The amplitude is an upper bound of |δA(t)| on each axis, per source: the
//! sum of the magnitudes of that source's harmonic coefficients
//! (`rotation::Harmonics`). Per axis, because the vertical channel's
//! g·s_y would otherwise swamp a small horizontal bias's real result.
//! Units: SI.

use nalgebra::Vector3;
use serde::Serialize;

use super::closed_form::Source;
use crate::rotation::{Harmonics, Integrand, UPRIGHT};
use crate::scenario::{Misalignment, Model, Scenario};

/// The relative size below which a result is zero to rounding.
pub const ROUNDING: f64 = 1e-12;

/// Whether `value` is zero to rounding against `scale`, the size of the
/// terms it was computed from.
pub fn is_zero(value: f64, scale: f64) -> bool {
    value.abs() <= ROUNDING * scale
}

/// The scenario with one source alone (the others zeroed; the angle
/// error's term needs the complete model, the others are taken without it).
pub fn alone(s: &Scenario, src: Source) -> Scenario {
    let zero = Vector3::zeros();
    Scenario {
        bias: if src == Source::Bias { s.bias } else { zero },
        scale_factor: if src == Source::ScaleFactor {
            s.scale_factor
        } else {
            zero
        },
        misalignment: if src == Source::Misalignment {
            s.misalignment
        } else {
            Misalignment::default()
        },
        model: if src == Source::AngleError {
            s.model
        } else {
            Model::WITHOUT_ANGLE_TERM
        },
        ..s.clone()
    }
}

/// An upper bound of |δA(t)| (m/s²) on each axis from one source.
pub fn amplitude(s: &Scenario, src: Source) -> Vector3<f64> {
    bound(&Integrand::new(&alone(s, src), UPRIGHT).harmonics())
}

/// An upper bound of |δA(θ)| on each axis at any angle: the sum of the
/// harmonics' coefficient magnitudes.
pub fn bound(h: &Harmonics) -> Vector3<f64> {
    h.coefficients().iter().map(|c| c.abs()).sum()
}

/// `v` with each axis that is zero to rounding against `scale` set to 0:
/// for values computed by quadrature, whose rounding is no result.
pub fn snap(v: Vector3<f64>, scale: &Vector3<f64>) -> Vector3<f64> {
    Vector3::from_fn(|i, _| if is_zero(v[i], scale[i]) { 0.0 } else { v[i] })
}

/// The scales, per axis, of a velocity and a position computed over
/// [0, t] from the sources `only` (all of them for `None`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Scale {
    /// a·t (m/s).
    pub velocity: Vector3<f64>,
    /// a·t² (m).
    pub position: Vector3<f64>,
}

impl Scale {
    pub fn of(s: &Scenario, only: Option<Source>, t: f64) -> Scale {
        let a: Vector3<f64> = match only {
            Some(src) => amplitude(s, src),
            None => Source::ALL.into_iter().map(|src| amplitude(s, src)).sum(),
        };
        Scale {
            velocity: a * t,
            position: a * (t * t),
        }
    }

    /// The scale of a horizontal norm: the x and z axes' together.
    pub fn horizontal(&self) -> (f64, f64) {
        (
            self.velocity.x + self.velocity.z,
            self.position.x + self.position.z,
        )
    }
}

/// Whether a mission of `duration` at `omega` is a whole number of turns,
/// to rounding: where the modulated terms cancel exactly.
pub fn whole_turns(omega: f64, duration: f64) -> bool {
    let turns = omega.abs() * duration / std::f64::consts::TAU;
    omega != 0.0 && (turns - turns.round()).abs() <= 1e-9 * turns.max(1.0)
}
