//! The INS error model (docs/ins.md): the navigator's own error dynamics —
//! the Schuler loop, the Earth rate, gyro errors and alignment — driven by
//! the accelerometer and gyro errors of a platform turning about the
//! vertical. Beside the open-loop model, never instead of it.
//!
//! Frames (docs/ins.md §1): the instrument frame П has y up and x, z level;
//! at heading ψ its x points at azimuth ψ and z at ψ + 90°, so a level
//! vector maps to north and east as `N = cos ψ·v_x − sin ψ·v_z`,
//! `E = sin ψ·v_x + cos ψ·v_z`, and `D = −v_y`. The Earth rate in П is
//! `Ω^П = (Ω cos L cos ψ, Ω sin L, −Ω cos L sin ψ)`.
//!
//! Forcing (§2): the accelerometers' δA(θ) of the complete open-loop model
//! with A = (0, g, 0), and the gyros'
//! `δΩ(θ) = Ĉᵀ·(C·Ω^П + G·(C·Ω^П − θ̇·ŷ) + G0) − Ω^П`, G = G1 + Gα: the
//! same form as δA with K → G, K0 → G0 − θ̇·G·ŷ, A → Ω^П, so both are the
//! degree-2 trigonometric polynomials in θ of `rotation::Integrand`.
//!
//! Dynamics (§3), state x = (φ_N, φ_E, φ_D, δv_N, δv_E, δr_N, δr_E):
//!
//! ```text
//! φ̇_N = −Ω sin L·φ_E + δv_E/R − Ω sin L·δr_N/R − δω_N
//! φ̇_E =  Ω sin L·φ_N + Ω cos L·φ_D − δv_N/R − δω_E
//! φ̇_D = −Ω cos L·φ_E − tan L·δv_E/R − Ω cos L·δr_N/R − δω_D
//! δv̇_N =  g·φ_E − 2Ω sin L·δv_E + δf_N
//! δv̇_E = −g·φ_N + 2Ω sin L·δv_N + δf_E
//! δṙ_N = δv_N,  δṙ_E = δv_E
//! ```
//!
//! Exact solution (§4): on a constant-rate stretch the forcing is
//! `H·z(t)` with `z = (1, cos θ, sin θ, cos 2θ, sin 2θ)`, `ż = W·z`, so
//! `(x, z)` obeys a time-invariant linear system and x(T) is one matrix
//! exponential. It is taken in scaled variables — velocity in units of
//! √(gR), position in units of R — where every entry of the dynamics is a
//! rate of the order of the Schuler, Earth or platform rate, so scaling
//! and squaring sees a well-balanced matrix. Units: SI (rad, m/s, m, s).

use nalgebra::{SMatrix, SVector, Vector3};
use serde::{Deserialize, Serialize};

use super::gimbal::Frame;
use super::rotation::{Integrand, UPRIGHT};
use crate::error::Error;
use crate::scenario::{Misalignment, Model, Scenario};
use crate::sim::scheme::Profile;

pub use crate::earth::{EARTH_RADIUS, EARTH_RATE};

/// The largest attitude error (rad) the small-angle model is trusted at.
pub const SMALL_ANGLE: f64 = 0.05;

/// The warning when an attitude error of `phi` (rad, the largest of
/// `name`'s) is past [`SMALL_ANGLE`].
pub fn small_angle_warning(name: &str, phi: f64) -> Option<String> {
    (phi > SMALL_ANGLE).then(|| {
        format!(
            "{name}: the attitude error reaches {phi:.3} rad, over {SMALL_ANGLE} rad: the small-angle model no longer holds"
        )
    })
}

/// The warning when a platform repeating its turns every `period` (s)
/// does so within a factor of 3 of the Schuler period `schuler` (s) or of
/// the Earth loop's `day` (s, 2π/Ω): there rotation does not average the
/// errors out but drives the navigator's own loop near its frequency (a
/// level accelerometer bias turning at ω_s grows past its fixed-platform
/// response instead of being bounded). `name` names whose period it is.
pub fn resonance_warning(
    name: &str,
    period: f64,
    schuler: f64,
    day: Option<f64>,
) -> Option<String> {
    let near = |loop_period: f64| {
        let r = period / loop_period;
        (1.0 / 3.0..=3.0).contains(&r)
    };
    let minutes = |t: f64| format!("{:.1} min", t / 60.0);
    if period.is_finite() && near(schuler) {
        return Some(format!(
            "{name}: the rotation repeats every {}, within a factor of 3 of the Schuler period ({}): \
             near ω_s = {:.3e} rad/s turning resonates with the Schuler loop instead of modulating the errors",
            minutes(period),
            minutes(schuler),
            std::f64::consts::TAU / schuler
        ));
    }
    match day {
        Some(day) if period.is_finite() && near(day) => Some(format!(
            "{name}: the rotation repeats every {:.1} h, within a factor of 3 of the Earth loop's {:.1} h: \
             turning that slowly resonates with the Earth-rate loop instead of modulating the errors",
            period / 3600.0,
            day / 3600.0
        )),
        _ => None,
    }
}

/// The smallest specific force up (m/s²) the INS model takes.
pub const MIN_GRAVITY: f64 = 0.01;

/// The `ins` object of a scenario, as it arrives.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawIns {
    latitude: Option<f64>,
    #[serde(default)]
    heading: f64,
    #[serde(default)]
    gyro: RawGyro,
    #[serde(default)]
    initial: RawInitial,
    earth_rate: Option<f64>,
    radius: Option<f64>,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct RawGyro {
    bias: [f64; 3],
    scale_factor: [f64; 3],
    misalignment: Misalignment,
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawInitial {
    attitude: Option<[f64; 3]>,
    velocity: Option<[f64; 2]>,
    position: Option<[f64; 2]>,
    alignment: Option<Alignment>,
}

/// How the navigator starts (docs/ins.md §3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", try_from = "String")]
pub enum Alignment {
    /// Zero initial errors.
    None,
    /// Self-aligned with the platform held at the scheme's first pose,
    /// then the scheme starts.
    Static,
    /// Self-aligned while the scheme runs its first cycle (whole turns, or
    /// every position: a multi-position alignment).
    Rotating,
}

impl TryFrom<String> for Alignment {
    type Error = String;
    fn try_from(name: String) -> Result<Alignment, String> {
        crate::error::named(
            &name,
            &[
                ("none", Alignment::None),
                ("static", Alignment::Static),
                ("rotating", Alignment::Rotating),
            ],
        )
    }
}

/// The initial errors, given or left by an alignment; written as the
/// input reads them (`{"attitude", "velocity", "position"}` or
/// `{"alignment": …}`), so an export's header block reads back.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Initial {
    Given {
        /// φ_N, φ_E, φ_D (rad).
        attitude: Vector3<f64>,
        /// δv_N, δv_E (m/s).
        velocity: [f64; 2],
        /// δr_N, δr_E (m).
        position: [f64; 2],
    },
    Aligned(Alignment),
}

impl Initial {
    /// The given errors in state order (φ_N, φ_E, φ_D, δv_N, δv_E, δr_N,
    /// δr_E), or none for an alignment.
    pub fn given(&self) -> Option<[f64; STATE]> {
        match *self {
            Initial::Given {
                attitude,
                velocity,
                position,
            } => Some([
                attitude.x,
                attitude.y,
                attitude.z,
                velocity[0],
                velocity[1],
                position[0],
                position[1],
            ]),
            Initial::Aligned(_) => None,
        }
    }

    /// Given errors from an array in state order.
    pub fn from_given(x: [f64; STATE]) -> Initial {
        Initial::Given {
            attitude: Vector3::new(x[0], x[1], x[2]),
            velocity: [x[3], x[4]],
            position: [x[5], x[6]],
        }
    }
}

impl Serialize for Initial {
    fn serialize<S: serde::Serializer>(&self, out: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = out.serialize_map(None)?;
        match self {
            Initial::Given {
                attitude,
                velocity,
                position,
            } => {
                m.serialize_entry("attitude", attitude)?;
                m.serialize_entry("velocity", velocity)?;
                m.serialize_entry("position", position)?;
            }
            Initial::Aligned(a) => m.serialize_entry("alignment", a)?,
        }
        m.end()
    }
}

/// The gyro triad's errors, platform frame (as the accelerometers').
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Gyro {
    /// G0 (rad/s).
    pub bias: Vector3<f64>,
    /// G1's diagonal (—).
    pub scale_factor: Vector3<f64>,
    /// Gα (rad), axis i toward j.
    pub misalignment: Misalignment,
}

/// The INS settings, validated (module doc for the symbols).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Ins {
    /// L (rad), north positive.
    pub latitude: f64,
    /// ψ (rad), clockwise from north.
    pub heading: f64,
    pub gyro: Gyro,
    pub initial: Initial,
    /// Ω (rad/s).
    pub earth_rate: f64,
    /// R (m); 1e30 switches the Schuler loop off.
    pub radius: f64,
}

fn check(path: &str, v: f64, ok: impl Fn(f64) -> bool, allowed: &str) -> Result<f64, Error> {
    if v.is_finite() && ok(v) {
        Ok(v)
    } else {
        Err(Error::field(
            path,
            format!(
                "{} is out of range; allowed: {allowed}",
                crate::error::shown(v)
            ),
        ))
    }
}

fn check3(path: &str, v: [f64; 3], max: f64, unit: &str) -> Result<Vector3<f64>, Error> {
    let mut out = Vector3::zeros();
    for i in 0..3 {
        out[i] = check(
            &format!("{path}[{i}]"),
            v[i],
            |x| x.abs() <= max,
            &format!("|value| ≤ {max:e} {unit}"),
        )?;
    }
    Ok(out)
}

impl RawIns {
    pub(crate) fn validate(self, s: &Scenario) -> Result<Ins, Error> {
        let latitude = match self.latitude {
            Some(l) => check("ins.latitude", l, |x| x.abs() <= 1.5, "|value| ≤ 1.5 rad")?,
            None => {
                return Err(Error::field(
                    "ins.latitude",
                    "is required; allowed: |value| ≤ 1.5 rad".into(),
                ))
            }
        };
        let heading = check(
            "ins.heading",
            self.heading,
            |x| x.abs() <= std::f64::consts::TAU,
            "|value| ≤ 2π rad",
        )?;
        let m = self.gyro.misalignment;
        let angle = |name: &str, v: f64| {
            check(
                &format!("ins.gyro.misalignment.{name}"),
                v,
                |x| x.abs() <= 1.0,
                "|value| ≤ 1 rad",
            )
        };
        let gyro = Gyro {
            bias: check3("ins.gyro.bias", self.gyro.bias, 0.1, "rad/s")?,
            scale_factor: check3(
                "ins.gyro.scale_factor",
                self.gyro.scale_factor,
                1.0,
                "(dimensionless)",
            )?,
            misalignment: Misalignment {
                xy: angle("xy", m.xy)?,
                xz: angle("xz", m.xz)?,
                yx: angle("yx", m.yx)?,
                yz: angle("yz", m.yz)?,
                zx: angle("zx", m.zx)?,
                zy: angle("zy", m.zy)?,
            },
        };
        let earth_rate = check(
            "ins.earth_rate",
            self.earth_rate.unwrap_or(EARTH_RATE),
            |x| (0.0..=1e-2).contains(&x),
            "0 ≤ value ≤ 1e-2 rad/s",
        )?;
        let radius = check(
            "ins.radius",
            self.radius.unwrap_or(EARTH_RADIUS),
            |x| (1e3..=1e30).contains(&x),
            "1e3 ≤ value ≤ 1e30 m",
        )?;
        let r = self.initial;
        let given = r.attitude.is_some() || r.velocity.is_some() || r.position.is_some();
        let initial = match (r.alignment, given) {
            (Some(_), true) => {
                return Err(Error::field(
                    "ins.initial",
                    "either attitude, velocity and position, or an alignment; not both".into(),
                ))
            }
            (Some(a), false) => Initial::Aligned(a),
            (None, _) => {
                let two =
                    |path: &str, v: [f64; 2], max: f64, unit: &str| -> Result<[f64; 2], Error> {
                        let w = check3(path, [v[0], v[1], 0.0], max, unit)?;
                        Ok([w.x, w.y])
                    };
                Initial::Given {
                    attitude: check3(
                        "ins.initial.attitude",
                        r.attitude.unwrap_or([0.0; 3]),
                        0.5,
                        "rad",
                    )?,
                    velocity: two(
                        "ins.initial.velocity",
                        r.velocity.unwrap_or([0.0; 2]),
                        1e3,
                        "m/s",
                    )?,
                    position: two(
                        "ins.initial.position",
                        r.position.unwrap_or([0.0; 2]),
                        1e7,
                        "m",
                    )?,
                }
            }
        };
        if let Initial::Aligned(Alignment::Static | Alignment::Rotating) = initial {
            if earth_rate == 0.0 {
                return Err(Error::field(
                    "ins.earth_rate",
                    "0 is out of range for an alignment; allowed: > 0 rad/s (gyrocompassing needs the Earth rate)".into(),
                ));
            }
        }
        let a = s.specific_force;
        for (i, v) in [(0, a.x), (2, a.z)] {
            if v != 0.0 {
                return Err(Error::field(
                    &format!("specific_force[{i}]"),
                    format!("{v} is out of range with `ins`; allowed: 0 (the INS model is level: A = (0, g, 0))"),
                ));
            }
        }
        // Gravity sets the Schuler frequency √(g/R): a vanishing g would
        // stretch its period past any number.
        if a.y < MIN_GRAVITY {
            return Err(Error::field(
                "specific_force[1]",
                format!(
                    "{} is out of range with `ins`; allowed: ≥ {MIN_GRAVITY} m/s² (g, up)",
                    crate::error::shown(a.y)
                ),
            ));
        }
        Ok(Ins {
            latitude,
            heading,
            gyro,
            initial,
            earth_rate,
            radius,
        })
    }
}

/// State size and the forcing's: (φ_N, φ_E, φ_D, δv_N, δv_E, δr_N, δr_E)
/// and (δf_N, δf_E, δω_N, δω_E, δω_D).
pub const STATE: usize = 7;
pub const FORCING: usize = 5;
/// The harmonics z = (1, cos θ, sin θ, cos 2θ, sin 2θ).
pub const HARMONICS: usize = 5;
/// State and harmonics together.
pub(crate) const AUGMENTED: usize = STATE + HARMONICS;

pub type State = SVector<f64, STATE>;
type Forcing = SVector<f64, FORCING>;
type Harmonics = SMatrix<f64, FORCING, HARMONICS>;

/// The pieces of the model that do not change along a mission.
#[derive(Debug, Clone)]
pub struct Dynamics {
    ins: Ins,
    g: f64,
    /// √(gR): the velocity unit of the scaled state.
    v_unit: f64,
    /// The scaled dynamics F (module doc).
    f: SMatrix<f64, STATE, STATE>,
    /// Whether Δφ misrotates the Earth rate (off to split out a source).
    angle_error_on: bool,
    /// (sin ψ, cos ψ) of the heading: every forcing turns by it.
    heading: (f64, f64),
}

impl Dynamics {
    pub fn new(s: &Scenario, ins: &Ins) -> Dynamics {
        let g = s.specific_force.y;
        let (r, w) = (ins.radius, ins.earth_rate);
        let (sl, cl) = crate::math::sin_cos(ins.latitude);
        let ws = (g / r).sqrt();
        let mut f = SMatrix::<f64, STATE, STATE>::zeros();
        // φ_N, φ_E, φ_D, v_N/√(gR), v_E/√(gR), r_N/R, r_E/R.
        f[(0, 1)] = -w * sl;
        f[(0, 4)] = ws;
        f[(0, 5)] = -w * sl;
        f[(1, 0)] = w * sl;
        f[(1, 2)] = w * cl;
        f[(1, 3)] = -ws;
        f[(2, 1)] = -w * cl;
        f[(2, 4)] = -crate::math::tan(ins.latitude) * ws;
        f[(2, 5)] = -w * cl;
        f[(3, 1)] = ws;
        f[(3, 4)] = -2.0 * w * sl;
        f[(4, 0)] = -ws;
        f[(4, 3)] = 2.0 * w * sl;
        f[(5, 3)] = ws;
        f[(6, 4)] = ws;
        Dynamics {
            ins: *ins,
            g,
            v_unit: (g * r).sqrt(),
            f,
            angle_error_on: true,
            heading: crate::math::sin_cos(ins.heading),
        }
    }

    /// The gyros' G = G1 + Gα (scale factors and misalignments).
    pub fn gyro_matrix(&self) -> nalgebra::Matrix3<f64> {
        let g = &self.ins.gyro;
        crate::scenario::error_matrix(&g.scale_factor, &g.misalignment)
    }

    /// The Earth loop's period 2π/Ω (s), none without the Earth rate.
    pub fn day(&self) -> Option<f64> {
        (self.ins.earth_rate > 0.0).then(|| std::f64::consts::TAU / self.ins.earth_rate)
    }

    /// The Schuler period 2π·√(R/g) (s).
    pub fn schuler_period(&self) -> f64 {
        std::f64::consts::TAU * (self.ins.radius / self.g).sqrt()
    }

    /// The Earth rate in the instrument frame (module doc).
    pub fn earth_rate_instrument(&self) -> Vector3<f64> {
        let i = &self.ins;
        let (sl, cl) = crate::math::sin_cos(i.latitude);
        let (sp, cp) = crate::math::sin_cos(i.heading);
        i.earth_rate * Vector3::new(cl * cp, sl, -cl * sp)
    }

    /// The gyros' error as an open-loop scenario of the same form as the
    /// accelerometers' (module doc), for a platform turning at `rate` on
    /// the gimbal `frame`: the platform's own rate w (`Frame::turn_axis`
    /// times the rate) adds G·w to the bias.
    fn gyro_scenario(&self, s: &Scenario, rate: f64, frame: &Frame) -> Scenario {
        let g = &self.ins.gyro;
        let m = g.misalignment;
        let own = self.gyro_matrix() * frame.turn_axis();
        Scenario {
            bias: g.bias + own * rate,
            scale_factor: g.scale_factor,
            misalignment: m,
            specific_force: self.earth_rate_instrument(),
            model: if self.angle_error_on {
                Model::Complete
            } else {
                Model::Paper17
            },
            ..s.clone()
        }
    }

    /// The forcing's harmonic coefficients, `FORCING × HARMONICS`, on a
    /// platform turning at `rate`. The accelerometers' δA is the complete
    /// model's (`predict` passes the scenario so; splitting out the sources
    /// turns its angle term off with paper17).
    pub fn forcing_harmonics(&self, s: &Scenario, rate: f64) -> SMatrix<f64, FORCING, HARMONICS> {
        self.forcing_harmonics_in(s, rate, &Frame::UPRIGHT)
    }

    /// As [`Dynamics::forcing_harmonics`], on a segment of a two-axis
    /// gimbal: harmonics of the turning axis's angle, the other held.
    pub fn forcing_harmonics_in(
        &self,
        s: &Scenario,
        rate: f64,
        frame: &Frame,
    ) -> SMatrix<f64, FORCING, HARMONICS> {
        let acc = Integrand::framed(s, UPRIGHT, *frame)
            .harmonics()
            .coefficients();
        let gyro = Integrand::framed(&self.gyro_scenario(s, rate, frame), UPRIGHT, *frame)
            .harmonics()
            .coefficients();
        let mut h = SMatrix::<f64, FORCING, HARMONICS>::zeros();
        for k in 0..HARMONICS {
            h.set_column(k, &self.to_navigation(&acc[k], &gyro[k]));
        }
        h
    }

    /// (δf_N, δf_E, δω_N, δω_E, δω_D) from δA and δΩ in the instrument frame.
    pub fn to_navigation(&self, acc: &Vector3<f64>, gyro: &Vector3<f64>) -> Forcing {
        let (sp, cp) = self.heading;
        Forcing::from([
            cp * acc.x - sp * acc.z,
            sp * acc.x + cp * acc.z,
            cp * gyro.x - sp * gyro.z,
            sp * gyro.x + cp * gyro.z,
            -gyro.y,
        ])
    }

    /// `to_navigation` of L lanes' triad errors laid out component-major,
    /// lanes innermost (`acc[i][l]`), each lane's numbers those of
    /// `to_navigation` to the bit: the forcing's rows, lanes innermost.
    #[inline(always)]
    pub fn to_navigation_lanes<const L: usize>(
        &self,
        acc: &[[f64; L]; 3],
        gyro: &[[f64; L]; 3],
    ) -> [[f64; L]; 5] {
        let (sp, cp) = self.heading;
        [
            std::array::from_fn(|l| cp * acc[0][l] - sp * acc[2][l]),
            std::array::from_fn(|l| sp * acc[0][l] + cp * acc[2][l]),
            std::array::from_fn(|l| cp * gyro[0][l] - sp * gyro[2][l]),
            std::array::from_fn(|l| sp * gyro[0][l] + cp * gyro[2][l]),
            std::array::from_fn(|l| -gyro[1][l]),
        ]
    }

    /// The initial state (SI) the scenario's `initial` gives, for a mission
    /// turning at `rate` from θ = 0 (a rotating alignment sees whole turns
    /// at that rate: [`Dynamics::seen_turning`]).
    pub fn initial(&self, s: &Scenario, rate: f64) -> State {
        let s = &Scenario {
            model: Model::Complete,
            ..s.clone()
        };
        self.initial_in(s, rate)
    }

    /// As [`Dynamics::initial`] on `s` as given (a source split out keeps
    /// its model), so that an alignment is attributed to the source it sees.
    fn initial_in(&self, s: &Scenario, rate: f64) -> State {
        self.initial_with(|kind| match kind {
            Alignment::Rotating if rate != 0.0 => self.seen_turning(s, rate, &Frame::UPRIGHT, 0.0),
            _ => self.seen_static(s, &Frame::UPRIGHT, 0.0),
        })
    }

    /// The initial state: the given errors, none, or the attitude an
    /// alignment leaves from what `seen` says it sees of the forcing.
    pub fn initial_with(&self, seen: impl FnOnce(Alignment) -> Seen) -> State {
        match self.ins.initial {
            Initial::Given { .. } => State::from(self.ins.initial.given().expect("given")),
            Initial::Aligned(Alignment::None) => State::zeros(),
            Initial::Aligned(a) => self.aligned(&seen(a)),
        }
    }

    /// The attitude a zero-velocity self-alignment leaves (docs/ins.md §3):
    /// levelling and gyrocompassing on the forcing's mean ū, then the
    /// centre of the attitude oscillation the modulated gyro errors drive,
    /// `+⟨∫₀ᵗ (δω − δω̄) dτ⟩`; velocity and position 0.
    pub fn aligned(&self, seen: &Seen) -> State {
        let i = &self.ins;
        let u = &seen.mean;
        let (sl, cl) = crate::math::sin_cos(i.latitude);
        let phi_n = u[1] / self.g;
        let phi_e = -u[0] / self.g;
        let phi_d = (u[3] - i.earth_rate * sl * phi_n) / (i.earth_rate * cl);
        let c = &seen.centre;
        State::from([phi_n + c[2], phi_e + c[3], phi_d + c[4], 0.0, 0.0, 0.0, 0.0])
    }

    /// What a static alignment sees: the forcing at rest with the turning
    /// axis of `frame` at angle `theta` (rad).
    pub fn seen_static(&self, s: &Scenario, frame: &Frame, theta: f64) -> Seen {
        Seen {
            mean: self.forcing_harmonics_in(s, 0.0, frame) * z_at(theta),
            centre: Forcing::zeros(),
        }
    }

    /// What an alignment turning at the constant `rate` on `frame` from
    /// angle θ0 sees over a turn, in closed form: per channel
    /// `u = h₀ + h₁ cos θ + h₂ sin θ + h₃ cos 2θ + h₄ sin 2θ`, the mean h₀
    /// and the turn's mean of ∫₀ᵗ (u − h₀) dτ,
    /// `(−h₁ sin θ₀ + h₂ cos θ₀ − ½h₃ sin 2θ₀ + ½h₄ cos 2θ₀)/ω`.
    pub fn seen_turning(&self, s: &Scenario, rate: f64, frame: &Frame, theta0: f64) -> Seen {
        let h = self.forcing_harmonics_in(s, rate, frame);
        let (s1, c1) = crate::math::sin_cos(theta0);
        let (s2, c2) = crate::math::sin_cos(2.0 * theta0);
        let w = SVector::<f64, HARMONICS>::from([0.0, -s1, c1, -0.5 * s2, 0.5 * c2]) / rate;
        Seen {
            mean: h.column(0).into_owned(),
            centre: h * w,
        }
    }

    pub(crate) fn scale(&self) -> State {
        let (v, r) = (self.v_unit, self.ins.radius);
        State::from([1.0, 1.0, 1.0, v, v, r, r])
    }

    /// The model on a grid of step `dt` (s), for a sampled run under any
    /// scheme whose segments turn on `frames` (the profile's): see [`Sampled`].
    pub fn sampled(&self, s: &Scenario, dt: f64, frames: &[Frame]) -> Sampled {
        let harmonics = frames
            .iter()
            .map(|f| {
                let h0 = self.forcing_harmonics_in(s, 0.0, f);
                (h0, self.forcing_harmonics_in(s, 1.0, f) - h0)
            })
            .collect();
        Sampled {
            phi: (self.f * dt).exp(),
            harmonics,
            scale: self.scale(),
            v_unit: self.v_unit,
            half: 0.5 * dt,
        }
    }

    /// x(T) on a platform turning at the constant `rate` from angle θ0,
    /// from `x0` (SI), exact (module doc).
    pub fn propagate(&self, s: &Scenario, rate: f64, theta0: f64, x0: &State, t: f64) -> State {
        let (e, scale) = self.propagator(s, rate, t);
        self.apply(&e, &scale, x0, theta0)
    }

    /// The exact propagator over `t` of a segment turning at `rate` on
    /// gimbal `frame` (module doc), for [`Dynamics::apply_segment`]: a scheme of
    /// constant-rate segments chains one per segment (docs/ins.md §4).
    pub fn segment_propagator(&self, s: &Scenario, rate: f64, frame: &Frame, t: f64) -> Propagator {
        let (m, scale) = self.system_in(s, rate, frame);
        Propagator {
            e: (m * t).exp(),
            scale,
        }
    }

    /// x at the segment's end from `x0` (SI) at its start, the turning
    /// axis at θ0 then.
    pub fn apply_segment(&self, p: &Propagator, x0: &State, theta0: f64) -> State {
        self.apply(&p.e, &p.scale, x0, theta0)
    }

    fn apply(
        &self,
        e: &SMatrix<f64, AUGMENTED, AUGMENTED>,
        scale: &State,
        x0: &State,
        theta0: f64,
    ) -> State {
        let out = e * self.augmented(x0, theta0, scale);
        out.fixed_rows::<STATE>(0).component_mul(scale)
    }

    /// (x/scale, z(θ0)).
    pub(crate) fn augmented(
        &self,
        x0: &State,
        theta0: f64,
        scale: &State,
    ) -> SVector<f64, AUGMENTED> {
        let mut y = SVector::<f64, AUGMENTED>::zeros();
        y.fixed_rows_mut::<STATE>(0)
            .copy_from(&x0.component_div(scale));
        y.fixed_rows_mut::<HARMONICS>(STATE)
            .copy_from(&z_at(theta0));
        y
    }

    /// The exact propagator of the augmented scaled system over `t`, and
    /// the state's scale.
    fn propagator(
        &self,
        s: &Scenario,
        rate: f64,
        t: f64,
    ) -> (SMatrix<f64, AUGMENTED, AUGMENTED>, State) {
        let (m, scale) = self.system(s, rate);
        ((m * t).exp(), scale)
    }

    /// The augmented scaled system's matrix M (module doc), and the state's scale.
    fn system(&self, s: &Scenario, rate: f64) -> (SMatrix<f64, AUGMENTED, AUGMENTED>, State) {
        self.system_in(s, rate, &Frame::UPRIGHT)
    }

    pub(crate) fn system_in(
        &self,
        s: &Scenario,
        rate: f64,
        frame: &Frame,
    ) -> (SMatrix<f64, AUGMENTED, AUGMENTED>, State) {
        let h = self.forcing_harmonics_in(s, rate, frame);
        let scale = self.scale();
        let mut m = SMatrix::<f64, AUGMENTED, AUGMENTED>::zeros();
        m.fixed_view_mut::<STATE, STATE>(0, 0).copy_from(&self.f);
        // B·H in scaled units: δω enters φ̇ with a minus sign, δf enters δv̇/√(gR).
        for k in 0..HARMONICS {
            m[(0, STATE + k)] = -h[(2, k)];
            m[(1, STATE + k)] = -h[(3, k)];
            m[(2, STATE + k)] = -h[(4, k)];
            m[(3, STATE + k)] = h[(0, k)] / self.v_unit;
            m[(4, STATE + k)] = h[(1, k)] / self.v_unit;
        }
        let (a, b) = (STATE + 1, STATE + 2);
        m[(a, b)] = -rate;
        m[(b, a)] = rate;
        let (c, d) = (STATE + 3, STATE + 4);
        m[(c, d)] = -2.0 * rate;
        m[(d, c)] = 2.0 * rate;
        (m, scale)
    }
}

/// What an alignment sees of the forcing u = (δf_N, δf_E, δω_N, δω_E, δω_D)
/// over the time it takes: the mean ū, and the mean over that time of
/// ∫₀ᵗ (u − ū) dτ, whose gyro rows place the attitude at the centre of the
/// oscillation the modulated gyro errors drive (0 for a static alignment).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Seen {
    pub mean: Forcing,
    pub centre: Forcing,
}

/// One constant-rate segment's exact propagator ([`Dynamics::segment_propagator`]).
#[derive(Debug, Clone)]
pub struct Propagator {
    e: SMatrix<f64, AUGMENTED, AUGMENTED>,
    scale: State,
}

/// The error dynamics ẋ = F·x + B·u(t) on a grid of step Δt, for a
/// platform whose angle θ and rate ω change along a scheme. The forcing is
/// u = (H0 + ω·H1)·z(θ): `forcing_harmonics` is affine in the rate (the
/// rate enters through the gyros' scale factor and misalignment on the
/// rotation axis), so H0 and H1 are fixed for the run, one pair per
/// gimbal frame the scheme's segments turn on (θ the turning axis's angle). A step applies the
/// exact transition Φ = e^{F·Δt} to the state and the trapezoidal rule to
/// the forcing's convolution:
///
/// `y_{k+1} = Φ·y_k + Δt/2·(Φ·b_k + b_{k+1})`, `b = B·u`,
///
/// second order in Δt, exact for the free response (the Schuler and Earth
/// oscillations). The state is scaled as the exact solution's (module doc).
#[derive(Debug, Clone)]
pub struct Sampled {
    phi: SMatrix<f64, STATE, STATE>,
    /// (H0, H1) per frame.
    harmonics: Vec<(Harmonics, Harmonics)>,
    scale: State,
    v_unit: f64,
    half: f64,
}

impl Sampled {
    /// b = B·u in scaled units on frame `frame` (an index into the frames
    /// `Dynamics::sampled` took) at the turning axis's angle (cos θ, sin θ)
    /// and rate ω, plus a forcing `extra` (δf_N, δf_E, δω_N, δω_E, δω_D)
    /// already in the navigation frame (the noise).
    #[inline]
    pub fn input(&self, frame: usize, (c, s): (f64, f64), rate: f64, extra: &Forcing) -> State {
        let z = SVector::<f64, HARMONICS>::from([1.0, c, s, c * c - s * s, 2.0 * s * c]);
        let (h0, h1) = &self.harmonics[frame];
        self.scaled_forcing(&((h0 + h1 * rate) * z + extra))
    }

    /// B·u in scaled units: δω enters φ̇ with a minus sign, δf enters δv̇.
    /// Applied to a step's white increments (δv in m/s, δθ in rad) it is
    /// their jump of the scaled state.
    #[inline]
    pub fn scaled_forcing(&self, u: &Forcing) -> State {
        State::from([
            -u[2],
            -u[3],
            -u[4],
            u[0] / self.v_unit,
            u[1] / self.v_unit,
            0.0,
            0.0,
        ])
    }

    /// One step from scaled `y` with the inputs at both ends.
    #[inline]
    pub fn step(&self, y: &State, b: &State, b_next: &State) -> State {
        self.phi * (y + b * self.half) + b_next * self.half
    }

    /// √(gR), the scaled state's velocity unit (m/s).
    pub fn velocity_unit(&self) -> f64 {
        self.v_unit
    }

    /// Φ = e^{F·Δt}, the exact transition of one step (scaled state).
    pub fn transition(&self) -> &SMatrix<f64, STATE, STATE> {
        &self.phi
    }

    /// A state in SI from its scaled form, and back.
    pub fn unscaled(&self, y: &State) -> State {
        y.component_mul(&self.scale)
    }

    pub fn scaled(&self, x: &State) -> State {
        x.component_div(&self.scale)
    }
}

/// The forcing's layout, for callers adding their own (noise).
pub type NavForcing = Forcing;

/// exp(M·τ)·y0 for 0 ≤ τ ≤ `reach`, as the refinement of a peak asks for it
/// forty times: where ‖M‖₁·reach ≤ 1, its Taylor polynomial Σ c_k·τ^k
/// with c_k = M^k·y0 / k!, whose remainder after `TAYLOR` terms is below
/// e/(TAYLOR + 1)! ≈ 1e-26 of ‖y0‖₁ (the harmonics alone make ‖y0‖₁ ≥ 1);
/// elsewhere (a gyro bias near its limit on a slow grid) one exponential
/// per call.
pub(crate) enum Local {
    Taylor(Vec<SVector<f64, AUGMENTED>>),
    Exponential(SVector<f64, AUGMENTED>),
}

const TAYLOR: usize = 25;

impl Local {
    pub(crate) fn new(
        m: &SMatrix<f64, AUGMENTED, AUGMENTED>,
        y0: &SVector<f64, AUGMENTED>,
        reach: f64,
    ) -> Local {
        let norm = m.column_iter().map(|c| c.lp_norm(1)).fold(0.0, f64::max);
        if norm * reach > 1.0 {
            return Local::Exponential(*y0);
        }
        let mut c = Vec::with_capacity(TAYLOR + 1);
        c.push(*y0);
        for k in 1..=TAYLOR {
            let next = m * c[k - 1] / k as f64;
            c.push(next);
        }
        Local::Taylor(c)
    }

    pub(crate) fn at(
        &self,
        m: &SMatrix<f64, AUGMENTED, AUGMENTED>,
        tau: f64,
    ) -> SVector<f64, AUGMENTED> {
        match self {
            Local::Taylor(c) => c
                .iter()
                .rev()
                .fold(SVector::zeros(), |acc, ck| acc * tau + ck),
            Local::Exponential(y0) => (m * tau).exp() * y0,
        }
    }
}

/// z = (1, cos θ, sin θ, cos 2θ, sin 2θ).
pub fn z_at(theta: f64) -> SVector<f64, HARMONICS> {
    let (s, c) = crate::math::sin_cos(theta);
    SVector::from([1.0, c, s, c * c - s * s, 2.0 * s * c])
}

/// The errors in the navigation frame (SI): φ_N, φ_E, φ_D (rad); δv_N, δv_E
/// (m/s); δr_N, δr_E (m); and the horizontal position error ‖(δr_N, δr_E)‖.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct InsNav {
    pub attitude: Vector3<f64>,
    pub velocity: [f64; 2],
    pub position: [f64; 2],
    pub horizontal: f64,
}

impl InsNav {
    pub fn of(x: &State) -> InsNav {
        InsNav {
            attitude: Vector3::new(x[0], x[1], x[2]),
            velocity: [x[3], x[4]],
            position: [x[5], x[6]],
            horizontal: crate::math::hypot(x[5], x[6]),
        }
    }
}

/// An error source of the INS model: the accelerometers', the gyros', the
/// angle sensor's (misrotating both the specific force and the Earth rate)
/// and the initial errors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum InsSource {
    AccelerometerBias,
    AccelerometerScaleFactor,
    AccelerometerMisalignment,
    AngleError,
    GyroBias,
    GyroScaleFactor,
    GyroMisalignment,
    Initial,
}

impl InsSource {
    pub const ALL: [InsSource; 8] = [
        InsSource::AccelerometerBias,
        InsSource::AccelerometerScaleFactor,
        InsSource::AccelerometerMisalignment,
        InsSource::AngleError,
        InsSource::GyroBias,
        InsSource::GyroScaleFactor,
        InsSource::GyroMisalignment,
        InsSource::Initial,
    ];
}

/// The errors at T split by source; they add up to the total (the model is
/// linear), each the answer of that source alone.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct InsBySource {
    pub accelerometer_bias: InsNav,
    pub accelerometer_scale_factor: InsNav,
    pub accelerometer_misalignment: InsNav,
    pub angle_error: InsNav,
    pub gyro_bias: InsNav,
    pub gyro_scale_factor: InsNav,
    pub gyro_misalignment: InsNav,
    pub initial: InsNav,
    /// The source with the largest horizontal position error.
    pub dominant: Option<InsSource>,
}

impl InsBySource {
    fn slot(&mut self, src: InsSource) -> &mut InsNav {
        match src {
            InsSource::AccelerometerBias => &mut self.accelerometer_bias,
            InsSource::AccelerometerScaleFactor => &mut self.accelerometer_scale_factor,
            InsSource::AccelerometerMisalignment => &mut self.accelerometer_misalignment,
            InsSource::AngleError => &mut self.angle_error,
            InsSource::GyroBias => &mut self.gyro_bias,
            InsSource::GyroScaleFactor => &mut self.gyro_scale_factor,
            InsSource::GyroMisalignment => &mut self.gyro_misalignment,
            InsSource::Initial => &mut self.initial,
        }
    }
}

/// Fixed ÷ rotating horizontal position error, at T and of the peaks over
/// [0, T] (`None` where rotating is 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InsImprovement {
    pub position: Option<f64>,
    pub peak: Option<f64>,
}

fn ratio(fixed: f64, rotating: f64) -> Option<f64> {
    (rotating > 0.0)
        .then(|| fixed / rotating)
        .filter(|r| r.is_finite())
}

/// The largest |value| of each error over [0, T], rotating and fixed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InsPeaks {
    pub rotating: InsNav,
    pub fixed: InsNav,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InsBreakdown {
    pub rotating: InsBySource,
    pub fixed: InsBySource,
}

/// What `rotmod predict` adds under `ins`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InsPrediction {
    /// At T, turning continuously at the scenario's ω.
    pub rotating: InsNav,
    /// At T, with ω = 0.
    pub fixed: InsNav,
    /// max |·| of each error, and of the horizontal norm, over [0, T].
    pub max_abs: InsPeaks,
    pub by_source: InsBreakdown,
    pub improvement: InsImprovement,
    /// 2π·√(R/g) (s).
    pub schuler_period: f64,
    /// Where the small-angle model no longer holds, in words.
    pub warnings: Vec<String>,
}

/// Samples per rotation period (the forcing's fastest terms turn at 2ω:
/// 32 samples a period of theirs) and per Schuler period in the peak
/// search, and the most samples one search takes.
pub(crate) const PER_TURN: f64 = 64.0;
pub(crate) const PER_SCHULER: f64 = 256.0;
pub(crate) const MAX_SAMPLES: usize = 4_000_000;
/// Sampled peaks refined per series, and golden-section steps each.
pub(crate) const REFINED: usize = 8;
pub(crate) const PEAK_STEPS: usize = 40;

/// The 9 series whose peaks are wanted: the 7 state components, the
/// horizontal norm ‖(δr_N, δr_E)‖ and the velocity's ‖(δv_N, δv_E)‖.
pub(crate) fn series_of(x: &State, i: usize) -> f64 {
    match i {
        0..STATE => x[i].abs(),
        STATE => crate::math::hypot(x[5], x[6]),
        _ => crate::math::hypot(x[3], x[4]),
    }
}

/// Peaks per series of `series_of`.
pub(crate) const SERIES: usize = STATE + 2;

impl Dynamics {
    /// The accelerometer scenario and gyro errors that carry one source
    /// alone (all of them for `None`), and whether the initial errors do.
    fn only(&self, s: &Scenario, src: Option<InsSource>) -> (Scenario, Dynamics, bool) {
        use InsSource::*;
        let on = |x: InsSource| src.is_none_or(|s| s == x);
        let zero3 = Vector3::zeros();
        let acc = Scenario {
            bias: if on(AccelerometerBias) { s.bias } else { zero3 },
            scale_factor: if on(AccelerometerScaleFactor) {
                s.scale_factor
            } else {
                zero3
            },
            misalignment: if on(AccelerometerMisalignment) {
                s.misalignment
            } else {
                Misalignment::default()
            },
            model: if on(AngleError) {
                Model::Complete
            } else {
                Model::Paper17
            },
            ..s.clone()
        };
        let mut d = self.clone();
        let g = &mut d.ins.gyro;
        if !on(GyroBias) {
            g.bias = zero3;
        }
        if !on(GyroScaleFactor) {
            g.scale_factor = zero3;
        }
        if !on(GyroMisalignment) {
            g.misalignment = Misalignment::default();
        }
        d.angle_error_on = on(AngleError);
        (acc, d, on(Initial))
    }

    /// x(T) at `rate` from θ = 0, from the scenario's initial errors, with
    /// one source alone (or all). An alignment is linear in the sources, so
    /// each source carries the attitude its own alignment leaves, and
    /// `initial` is only the initial errors the user gave.
    pub(crate) fn at_t(&self, s: &Scenario, rate: f64, src: Option<InsSource>) -> State {
        self.at_t_on(s, &Profile::turning(rate), src)
    }

    /// As [`Dynamics::at_t`] for a mission flying `profile`.
    pub(crate) fn at_t_on(&self, s: &Scenario, profile: &Profile, src: Option<InsSource>) -> State {
        let (acc, d, x0) = self.source(s, profile, src);
        super::walk::at_end(&d, &acc, profile, &x0, s.duration)
    }

    /// One source alone (all for `None`) on a mission flying `profile`:
    /// its scenario, dynamics and initial state.
    fn source(
        &self,
        s: &Scenario,
        profile: &Profile,
        src: Option<InsSource>,
    ) -> (Scenario, Dynamics, State) {
        let (acc, d, initial) = self.only(s, src);
        let x0 = match self.ins.initial {
            Initial::Given { .. } if !initial => State::zeros(),
            Initial::Given { .. } => self.ins.initial.given().expect("given").into(),
            Initial::Aligned(_) => super::alignment::initial_as_given(&d, &acc, profile),
        };
        (acc, d, x0)
    }

    /// The peaks over [0, T] of the horizontal velocity and position
    /// errors of one source alone on a mission flying `profile` (as
    /// [`Dynamics::horizontal_peaks_on`]).
    pub(crate) fn source_peaks_on(
        &self,
        s: &Scenario,
        profile: &Profile,
        src: InsSource,
    ) -> crate::model::nav::Horizontal {
        let (acc, d, x0) = self.source(s, profile, Some(src));
        let best = super::walk::peaks(&d, &acc, profile, &x0, s.duration);
        crate::model::nav::Horizontal {
            velocity: best[STATE + 1],
            position: best[STATE],
        }
    }

    /// The peaks over [0, T] of the horizontal velocity and position
    /// errors on a mission flying `profile`, sampled and refined as
    /// [`Dynamics::peaks`] does: what sizing judges.
    pub(crate) fn horizontal_peaks_on(
        &self,
        s: &Scenario,
        profile: &Profile,
    ) -> crate::model::nav::Horizontal {
        let full = Scenario {
            model: Model::Complete,
            ..s.clone()
        };
        let x0 = super::alignment::initial(self, s, profile);
        let best = super::walk::peaks(self, &full, profile, &x0, s.duration);
        crate::model::nav::Horizontal {
            velocity: best[STATE + 1],
            position: best[STATE],
        }
    }

    /// The initial state for a mission flying `profile` (the complete
    /// model's forcing), as [`Dynamics::initial`] for continuous rotation.
    pub(crate) fn initial_on(&self, s: &Scenario, profile: &Profile) -> State {
        super::alignment::initial(self, s, profile)
    }

    /// max |·| over [0, T] of each error and of the horizontal norm. The
    /// exact solution is sampled (at least `PER_TURN` samples a rotation
    /// period and `PER_SCHULER` a Schuler period, at most `MAX_SAMPLES`),
    /// and each series' `REFINED` highest local peaks are refined by
    /// golden-section search on the exact solution between their
    /// neighbours, those sampled within the sampling's shortfall of the
    /// highest sample (0.5 % at 32 samples a period of the fastest terms):
    /// a missed peak would need eight others that close to it.
    fn peaks(&self, s: &Scenario, rate: f64) -> InsNav {
        let best = self.peak_series(s, rate);
        let mut out = State::zeros();
        out.copy_from_slice(&best[..STATE]);
        InsNav {
            horizontal: best[STATE],
            ..InsNav::of(&out)
        }
    }

    /// max over [0, T] of each of `series_of` (see [`Dynamics::peaks`]).
    fn peak_series(&self, s: &Scenario, rate: f64) -> [f64; SERIES] {
        let full = Scenario {
            model: Model::Complete,
            ..s.clone()
        };
        self.peak_series_from(&full, rate, &self.initial(s, rate))
    }

    /// [`Dynamics::peak_series`] from the initial state `x0`, on the
    /// forcing of `s` as given (a source split out keeps its model).
    fn peak_series_from(&self, s: &Scenario, rate: f64, x0: &State) -> [f64; SERIES] {
        super::walk::peaks(self, s, &Profile::turning(rate), x0, s.duration)
    }

    /// The state at n + 1 evenly spaced times of [0, t_end] at `rate` from
    /// θ = 0: one step's exact propagator applied n times.
    pub fn grid(&self, s: &Scenario, rate: f64, x0: &State, t_end: f64, n: usize) -> Vec<State> {
        self.grid_from(s, rate, 0.0, x0, t_end, n)
    }

    /// The state at n + 1 evenly spaced times over `span` (s) from `x0`
    /// with the platform at angle θ0 (rad), turning at `rate`.
    pub fn grid_from(
        &self,
        s: &Scenario,
        rate: f64,
        theta0: f64,
        x0: &State,
        span: f64,
        n: usize,
    ) -> Vec<State> {
        let (e, scale) = self.propagator(s, rate, span / n as f64);
        let mut y = self.augmented(x0, theta0, &scale);
        let mut out = Vec::with_capacity(n + 1);
        out.push(*x0);
        for _ in 0..n {
            y = e * y;
            out.push(y.fixed_rows::<STATE>(0).component_mul(&scale));
        }
        out
    }
}

/// The INS section of a prediction (module doc).
pub fn predict(s: &Scenario, ins: &Ins) -> InsPrediction {
    let d = Dynamics::new(s, ins);
    let breakdown = |rate: f64| {
        let mut b = InsBySource::default();
        let mut top = (None, 0.0);
        for src in InsSource::ALL {
            let n = InsNav::of(&d.at_t(s, rate, Some(src)));
            if n.horizontal > top.1 {
                top = (Some(src), n.horizontal);
            }
            *b.slot(src) = n;
        }
        b.dominant = top.0;
        b
    };
    let rotating = InsNav::of(&d.at_t(s, s.omega, None));
    let fixed = InsNav::of(&d.at_t(s, 0.0, None));
    let peaks = InsPeaks {
        rotating: d.peaks(s, s.omega),
        fixed: d.peaks(s, 0.0),
    };
    // The peaks hold the largest attitude error on the way.
    let mut warnings: Vec<String> = [(&peaks.rotating, "rotating"), (&peaks.fixed, "fixed")]
        .into_iter()
        .filter_map(|(peak, name)| small_angle_warning(name, peak.attitude.amax()))
        .collect();
    if s.omega != 0.0 {
        warnings.extend(resonance_warning(
            "rotating",
            std::f64::consts::TAU / s.omega.abs(),
            d.schuler_period(),
            d.day(),
        ));
    }
    InsPrediction {
        rotating,
        fixed,
        by_source: InsBreakdown {
            rotating: breakdown(s.omega),
            fixed: breakdown(0.0),
        },
        improvement: InsImprovement {
            position: ratio(fixed.horizontal, rotating.horizontal),
            peak: ratio(peaks.fixed.horizontal, peaks.rotating.horizontal),
        },
        max_abs: peaks,
        schuler_period: d.schuler_period(),
        warnings,
    }
}

/// The INS errors over time (SI): attitude N, E, D; velocity and position N, E.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct InsSeries {
    pub attitude: [Vec<f64>; 3],
    pub velocity: [Vec<f64>; 2],
    pub position: [Vec<f64>; 2],
}

impl InsSeries {
    fn of(path: &[State]) -> InsSeries {
        let rows: Vec<[f64; STATE]> = path.iter().map(|x| (*x).into()).collect();
        InsSeries::from_rows(&rows)
    }

    /// Rows of the seven components in state order, one a time.
    pub fn from_rows(rows: &[[f64; STATE]]) -> InsSeries {
        let col = |i: usize| rows.iter().map(|x| x[i]).collect::<Vec<f64>>();
        InsSeries {
            attitude: [col(0), col(1), col(2)],
            velocity: [col(3), col(4)],
            position: [col(5), col(6)],
        }
    }

    /// Component c in state order.
    pub fn column(&self, c: usize) -> &[f64] {
        match c {
            0..=2 => &self.attitude[c],
            3 | 4 => &self.velocity[c - 3],
            _ => &self.position[c - 5],
        }
    }
}

/// The INS errors at `n` evenly spaced times of [0, T], rotating and fixed.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct InsCurves {
    pub t: Vec<f64>,
    pub rotating: InsSeries,
    pub fixed: InsSeries,
}

/// The state at `n` ≥ 2 evenly spaced times of [0, T] on a platform turning
/// at `rate` from θ = 0, from the scenario's initial errors, each exact: one
/// grid step's propagator applied repeatedly. `n` is the caller's to bound
/// (`predict::points`, or a chart's columns).
pub fn path(s: &Scenario, ins: &Ins, rate: f64, n: usize) -> Vec<State> {
    let d = Dynamics::new(s, ins);
    let full = Scenario {
        model: Model::Complete,
        ..s.clone()
    };
    d.grid(&full, rate, &d.initial(s, rate), s.duration, n.max(2) - 1)
}

/// The states at `n` ≥ 2 evenly spaced times of [t0, t1] ⊂ [0, T] at
/// `rate`, exact: the state at t0 by one propagation from the initial
/// errors, then [`path`]'s one-step propagator.
pub fn path_between(s: &Scenario, ins: &Ins, rate: f64, t0: f64, t1: f64, n: usize) -> Vec<State> {
    let d = Dynamics::new(s, ins);
    let full = Scenario {
        model: Model::Complete,
        ..s.clone()
    };
    let x0 = d.propagate(&full, rate, 0.0, &d.initial(s, rate), t0);
    d.grid_from(&full, rate, rate * t0, &x0, t1 - t0, n.max(2) - 1)
}

/// The horizontal errors ‖(δv_N, δv_E)‖, ‖(δr_N, δr_E)‖ at each of the
/// ascending `times` (each ≥ 0) at `rate`, from the initial errors as a
/// mission of that length starts (the alignment does not depend on T).
/// `evenly`: the times are a + k·Δ (a linear axis) and one propagator of Δ
/// steps along them; else each is propagated from the start.
pub fn horizontal_at(
    s: &Scenario,
    ins: &Ins,
    rate: f64,
    times: &[f64],
    evenly: bool,
) -> Vec<crate::model::nav::Horizontal> {
    let d = Dynamics::new(s, ins);
    let full = Scenario {
        model: Model::Complete,
        ..s.clone()
    };
    let x0 = d.initial(s, rate);
    let h = |x: &State| crate::model::nav::Horizontal {
        velocity: crate::math::hypot(x[3], x[4]),
        position: crate::math::hypot(x[5], x[6]),
    };
    let n = times.len();
    if evenly && n >= 2 {
        let step = (times[n - 1] - times[0]) / (n - 1) as f64;
        let first = d.propagate(&full, rate, 0.0, &x0, times[0]);
        let rest = d.grid_from(
            &full,
            rate,
            rate * times[0],
            &first,
            step * (n - 1) as f64,
            n - 1,
        );
        rest.iter().map(h).collect()
    } else {
        times
            .iter()
            .map(|&t| h(&d.propagate(&full, rate, 0.0, &x0, t)))
            .collect()
    }
}

/// `n` ≥ 2 points (checked by `predict::points`), each exact ([`path`]).
pub fn curves(s: &Scenario, ins: &Ins, n: usize) -> InsCurves {
    let steps = n.max(2) - 1;
    let t = (0..=steps)
        .map(|k| {
            if k == steps {
                s.duration
            } else {
                s.duration * k as f64 / steps as f64
            }
        })
        .collect();
    InsCurves {
        t,
        rotating: InsSeries::of(&path(s, ins, s.omega, n)),
        fixed: InsSeries::of(&path(s, ins, 0.0, n)),
    }
}

/// The errors at one time, rotating and fixed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InsAt {
    pub rotating: InsNav,
    pub fixed: InsNav,
}

/// The errors at time `t` (s), 0 ≤ t ≤ T, exact: the chart's read-out.
pub fn at(s: &Scenario, ins: &Ins, t: f64) -> Result<InsAt, Error> {
    let t = super::predict::check_time(s, t)?;
    let d = Dynamics::new(s, ins);
    let full = Scenario {
        model: Model::Complete,
        ..s.clone()
    };
    let one = |rate: f64| InsNav::of(&d.propagate(&full, rate, 0.0, &d.initial(s, rate), t));
    Ok(InsAt {
        rotating: one(s.omega),
        fixed: one(0.0),
    })
}
