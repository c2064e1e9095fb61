//! The scenario: the accelerometers' errors, the rotation and the mission,
//! validated (the input layer, `input`, checks every field against its
//! table of limits before a scenario exists).
//!
//! Everything is SI: m/s² for biases and specific force, dimensionless for
//! scale factors (1 ppm = 1e-6), radians for angles, rad/s for the rotation
//! rate, seconds for the duration (docs/open-loop.md §1).

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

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

impl Model {
    /// δA without the angle-sensor error's term (ĈᵀC − I)·A: eq. (17) is
    /// exactly that, so splitting the sources turns the term off with it.
    pub const WITHOUT_ANGLE_TERM: Model = Model::Paper17;

    /// The model with the angle-sensor term kept (`on`) or left out.
    pub fn angle_term(on: bool) -> Model {
        if on {
            Model::Complete
        } else {
            Model::WITHOUT_ANGLE_TERM
        }
    }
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

/// A validated scenario, SI units (`input`'s table says what each field allows).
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

    /// A read-out's time `t` (s): within [0, T], or an error naming `t`.
    pub fn check_time(&self, t: f64) -> Result<f64, crate::error::Error> {
        if t.is_finite() && (0.0..=self.duration).contains(&t) {
            Ok(t)
        } else {
            Err(crate::error::Error::field(
                "t",
                format!(
                    "{t} is out of range; allowed: 0 ≤ t ≤ duration ({} s)",
                    self.duration
                ),
            ))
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
