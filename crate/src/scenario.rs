//! Inputs, their units and validation: the one place that says what is allowed.
//!
//! Everything is SI: m/s² for biases and specific force, dimensionless for
//! scale factors (1 ppm = 1e-6), radians for angles, rad/s for the rotation
//! rate, seconds for the duration (docs/open-loop.md §1).
//!
//! | JSON field            | meaning                                   | allowed                  |
//! |-----------------------|-------------------------------------------|--------------------------|
//! | `bias[i]`             | K0, accelerometer bias (m/s²)             | finite, \|b\| ≤ 1e3      |
//! | `scale_factor[i]`     | K1 diagonal (—)                           | finite, \|s\| ≤ 1        |
//! | `misalignment.ij`     | Kα, angle of axis i toward j (rad)        | finite, \|m\| ≤ 1        |
//! | `angle_error`         | Δφ, platform-angle sensor error (rad)     | finite, \|Δφ\| < π       |
//! | `omega`               | ω, rotation rate about y (rad/s)          | 0, or 1e-100 ≤ \|ω\| ≤ 1e4 |
//! | `duration`            | T, mission time (s), required             | 1e-6 ≤ T ≤ 1e8           |
//! | `specific_force[i]`   | A in the instrument frame (m/s²)          | finite, \|A\| ≤ 1e4      |
//! | `model`               | `"complete"` (default) or `"paper17"`     |                          |
//!
//! Absent fields are 0 (`model` is `complete`); unknown fields are errors.
//! A negative ω turns the platform the other way.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use crate::error::Error;

use crate::earth::STANDARD_GRAVITY;

/// Which δA(t) the closed forms integrate (docs/open-loop.md §2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", try_from = "String")]
pub enum Model {
    /// δA = Ĉᵀ(C·A + ΔA_B) − A: includes the angle-sensor error misrotating A.
    #[default]
    Complete,
    /// Paper eq. (17): δA = Ĉᵀ(K1 + Kα)C·A + Ĉᵀ·K0.
    Paper17,
}

impl TryFrom<String> for Model {
    type Error = String;
    fn try_from(name: String) -> Result<Model, String> {
        crate::error::named(
            &name,
            &[("complete", Model::Complete), ("paper17", Model::Paper17)],
        )
    }
}

/// Kα's six off-diagonal angles (rad): `xy` is m_xy, axis x toward y.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Misalignment {
    pub xy: f64,
    pub xz: f64,
    pub yx: f64,
    pub yz: f64,
    pub zx: f64,
    pub zy: f64,
}

/// K = K1 + Kα: the scale factors on the diagonal, m_ij at row i, column j.
pub fn error_matrix(s: &Vector3<f64>, m: &Misalignment) -> nalgebra::Matrix3<f64> {
    nalgebra::Matrix3::new(s.x, m.xy, m.xz, m.yx, s.y, m.yz, m.zx, m.zy, s.z)
}

impl Misalignment {
    /// One angle on all six m_ij (how a datasheet's single figure is spread).
    pub fn uniform(m: f64) -> Misalignment {
        Misalignment {
            xy: m,
            xz: m,
            yx: m,
            yz: m,
            zx: m,
            zy: m,
        }
    }
}

/// A validated scenario, SI units (see the module table).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scenario {
    pub bias: Vector3<f64>,
    pub scale_factor: Vector3<f64>,
    pub misalignment: Misalignment,
    pub angle_error: f64,
    pub omega: f64,
    pub duration: f64,
    pub specific_force: Vector3<f64>,
    pub model: Model,
}

/// A field's allowed values: |v| ≤ max, |v| < max, min ≤ v ≤ max, or
/// v = 0 or min ≤ |v| ≤ max. A smallest value keeps every number the
/// closed forms give finite (ω = 1e-153 would overflow b/ω²; a 1e-300 s
/// mission, its powers of T).
#[derive(Clone, Copy)]
enum Bound {
    Abs,
    AbsBelow,
    Between(f64),
    ZeroOrAbsBetween(f64),
}

struct Range {
    bound: Bound,
    max: f64,
    unit: &'static str,
}

const fn range(bound: Bound, max: f64, unit: &'static str) -> Range {
    Range { bound, max, unit }
}

const BIAS: Range = range(Bound::Abs, 1e3, "m/s²");
const SCALE: Range = range(Bound::Abs, 1.0, "(dimensionless)");
const ANGLE: Range = range(Bound::Abs, 1.0, "rad");
const ANGLE_ERROR: Range = range(Bound::AbsBelow, std::f64::consts::PI, "rad");
const OMEGA: Range = range(Bound::ZeroOrAbsBetween(1e-100), 1e4, "rad/s");
const DURATION: Range = range(Bound::Between(1e-6), 1e8, "s");
const FORCE: Range = range(Bound::Abs, 1e4, "m/s²");

impl Range {
    fn check(&self, path: &str, v: f64) -> Result<f64, Error> {
        let ok = v.is_finite()
            && match self.bound {
                Bound::Abs => v.abs() <= self.max,
                Bound::AbsBelow => v.abs() < self.max,
                Bound::Between(min) => v >= min && v <= self.max,
                Bound::ZeroOrAbsBetween(min) => v == 0.0 || (v.abs() >= min && v.abs() <= self.max),
            };
        if ok {
            return Ok(v);
        }
        let allowed = match self.bound {
            Bound::Abs => format!("|value| ≤ {:e} {}", self.max, self.unit),
            Bound::AbsBelow => format!("|value| < π {}", self.unit),
            Bound::Between(min) => format!("{min:e} ≤ value ≤ {:e} {}", self.max, self.unit),
            Bound::ZeroOrAbsBetween(min) => {
                format!("0, or {min:e} ≤ |value| ≤ {:e} {}", self.max, self.unit)
            }
        };
        Err(Error::field(
            path,
            format!("{} is out of range; allowed: {allowed}", show(v)),
        ))
    }

    fn check3(&self, path: &str, v: [f64; 3]) -> Result<Vector3<f64>, Error> {
        let mut out = Vector3::zeros();
        for (i, x) in v.into_iter().enumerate() {
            out[i] = self.check(&format!("{path}[{i}]"), x)?;
        }
        Ok(out)
    }
}

fn show(v: f64) -> String {
    crate::error::shown(v)
}

/// A scenario's fields as read, before validation (absent ones 0, and no
/// duration when none was given).
pub(crate) struct Raw {
    pub bias: [f64; 3],
    pub scale_factor: [f64; 3],
    pub misalignment: Misalignment,
    pub angle_error: f64,
    pub omega: f64,
    pub duration: Option<f64>,
    pub specific_force: [f64; 3],
    pub model: Model,
}

/// Checks a document's scenario fields against the module table; the
/// error names the first offending field by its JSON path.
pub(crate) fn validate(raw: &Raw) -> Result<Scenario, Error> {
    let m = raw.misalignment;
    let misalignment = Misalignment {
        xy: ANGLE.check("misalignment.xy", m.xy)?,
        xz: ANGLE.check("misalignment.xz", m.xz)?,
        yx: ANGLE.check("misalignment.yx", m.yx)?,
        yz: ANGLE.check("misalignment.yz", m.yz)?,
        zx: ANGLE.check("misalignment.zx", m.zx)?,
        zy: ANGLE.check("misalignment.zy", m.zy)?,
    };
    let duration = match raw.duration {
        Some(t) => DURATION.check("duration", t)?,
        None => {
            return Err(Error::field(
                "duration",
                "is required; allowed: 1e-6 ≤ value ≤ 1e8 s".to_string(),
            ))
        }
    };
    Ok(Scenario {
        bias: BIAS.check3("bias", raw.bias)?,
        scale_factor: SCALE.check3("scale_factor", raw.scale_factor)?,
        misalignment,
        angle_error: ANGLE_ERROR.check("angle_error", raw.angle_error)?,
        omega: OMEGA.check("omega", raw.omega)?,
        duration,
        specific_force: FORCE.check3("specific_force", raw.specific_force)?,
        model: raw.model,
    })
}

impl Scenario {
    /// The same scenario on a platform that does not turn (docs/open-loop.md §2).
    pub fn fixed(&self) -> Scenario {
        Scenario {
            omega: 0.0,
            ..self.clone()
        }
    }

    /// The same platform and Δφ with no constant errors and no specific
    /// force: what is left of δA is the noise alone. The model is linear, so
    /// a run is this scenario's noisy run plus the full one's noiseless run.
    pub fn noise_only(&self) -> Scenario {
        Scenario {
            bias: Vector3::zeros(),
            scale_factor: Vector3::zeros(),
            misalignment: Misalignment::default(),
            specific_force: Vector3::zeros(),
            ..self.clone()
        }
    }

    /// The error matrix K = K1 + Kα (platform frame).
    pub fn error_matrix(&self) -> nalgebra::Matrix3<f64> {
        error_matrix(&self.scale_factor, &self.misalignment)
    }

    /// The paper's Table 2 case (docs/open-loop.md §5): STIM300 biases Δ0x = 0.023 m/s²,
    /// Δ0z = 0.013 m/s², ω = 0.63 rad/s, T = 90 min, level cruising (A = (0, g, 0)).
    pub fn table2() -> Scenario {
        Scenario {
            bias: Vector3::new(0.023, 0.0, 0.013),
            scale_factor: Vector3::zeros(),
            misalignment: Misalignment::default(),
            angle_error: 0.0,
            omega: 0.63,
            duration: 5400.0,
            specific_force: Vector3::new(0.0, STANDARD_GRAVITY, 0.0),
            model: Model::Complete,
        }
    }
}
