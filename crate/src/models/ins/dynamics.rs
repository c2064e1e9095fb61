//! The INS error dynamics (docs/ins.md §3–4): the 7-state matrix in
//! scaled units, the forcing's harmonics on any gimbal frame, the
//! alignment's attitude, and the exact propagators of the augmented
//! system — one constant-rate stretch, or a grid for the sampled runs.
//! Units: SI.

use super::*;

/// State size and the forcing's: (φ_N, φ_E, φ_D, δv_N, δv_E, δr_N, δr_E)
/// and (δf_N, δf_E, δω_N, δω_E, δω_D).
pub const STATE: usize = 7;

pub const FORCING: usize = 5;

/// The harmonics z = (1, cos θ, sin θ, cos 2θ, sin 2θ).
pub const HARMONICS: usize = 5;

/// State and harmonics together.
pub(crate) const AUGMENTED: usize = STATE + HARMONICS;

pub type State = SVector<f64, STATE>;

pub(super) type Forcing = SVector<f64, FORCING>;

pub(super) type Harmonics = SMatrix<f64, FORCING, HARMONICS>;

/// The pieces of the model that do not change along a mission.
#[derive(Debug, Clone)]
pub struct Dynamics {
    pub(super) ins: Ins,
    pub(super) g: f64,
    /// √(gR): the velocity unit of the scaled state.
    pub(super) v_unit: f64,
    /// The scaled dynamics F (module doc).
    pub(super) f: SMatrix<f64, STATE, STATE>,
    /// Whether Δφ misrotates the Earth rate (off to split out a source).
    pub(super) angle_error_on: bool,
    /// (sin ψ, cos ψ) of the heading: every forcing turns by it.
    pub(super) heading: (f64, f64),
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
    pub(super) fn gyro_scenario(&self, s: &Scenario, rate: f64, frame: &Frame) -> Scenario {
        let g = &self.ins.gyro;
        let m = g.misalignment;
        let own = self.gyro_matrix() * frame.turn_axis();
        Scenario {
            bias: g.bias + own * rate,
            scale_factor: g.scale_factor,
            misalignment: m,
            specific_force: self.earth_rate_instrument(),
            model: Model::angle_term(self.angle_error_on),
            ..s.clone()
        }
    }

    /// The forcing's harmonic coefficients, `FORCING × HARMONICS`, on a
    /// platform turning at `rate`. The accelerometers' δA is the complete
    /// model's (`predict` passes the scenario so; splitting out the sources
    /// turns its angle term off, `Model::WITHOUT_ANGLE_TERM`).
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
    pub(super) fn initial_in(&self, s: &Scenario, rate: f64) -> State {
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

    pub(super) fn apply(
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
    pub(super) fn propagator(
        &self,
        s: &Scenario,
        rate: f64,
        t: f64,
    ) -> (SMatrix<f64, AUGMENTED, AUGMENTED>, State) {
        let (m, scale) = self.system(s, rate);
        ((m * t).exp(), scale)
    }

    /// The augmented scaled system's matrix M (module doc), and the state's scale.
    pub(super) fn system(
        &self,
        s: &Scenario,
        rate: f64,
    ) -> (SMatrix<f64, AUGMENTED, AUGMENTED>, State) {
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

pub(super) const TAYLOR: usize = 25;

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
