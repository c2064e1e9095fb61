//! Frames and the error integrand δA (docs/open-loop.md §1–2; the axis tilt
//! of the sampled simulation, docs/open-loop.md §7).
//!
//! `C(θ) = [[cos θ, 0, sin θ], [0, 1, 0], [−sin θ, 0, cos θ]]` takes the
//! instrument frame П to the platform frame; the platform turns by the true
//! angle θ while the INS uses θ̂ = θ + Δφ, so it maps back with
//! `Ĉᵀ = C(θ)ᵀ·C(Δφ)ᵀ`. With the rotation axis tilted by R (ε_x about x,
//! then ε_z about z: R = R_z(ε_z)·R_x(ε_x)), u = C(θ)·R·A reaches the triad and
//!
//! `δA(θ) = C(θ)ᵀ·[C(Δφ)ᵀ·(K·u + K0) + (C(Δφ)ᵀ − I)·u] + (R − I)·A`, K = K1 + Kα,
//!
//! the last two terms only in the complete model (they are its
//! `(ĈᵀC − I)·A`; paper eq. 17 leaves them out). Without tilt (R = I) this
//! is the definition the closed forms integrate. On a two-axis gimbal
//! (`gimbal`) C becomes C(α, β) and the same holds with
//! `δA = Ĉᵀ·(K·u + K0) + (C(Δφ)ᵀ − I)·R·A + (R − I)·A`, u = C·R·A, as
//! `Ĉᵀ·C = C(Δφ)ᵀ` at every pose: an [`Integrand`] is made for one
//! [`Frame`], its angle that of the turning axis. [`Integrand::at`] evaluates
//! it term by term: the reference for the closed forms' tests and what
//! [`Harmonics`], the simulator's per-sample form, is built from. Units:
//! rad, s, m/s².

use nalgebra::{Matrix3, Vector3};

use crate::scenario::{Model, Scenario};
use crate::scheme::gimbal::{cx, cy, Axis, Frame};

/// C(θ): instrument frame → platform frame, a turn by θ about y.
pub fn c(theta: f64) -> Matrix3<f64> {
    let (s, c) = crate::math::sin_cos(theta);
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// No tilt: the rotation axis is the instrument's y axis.
pub const UPRIGHT: [f64; 2] = [0.0, 0.0];

/// δA at time t on a platform turning at the scenario's ω, untilted (m/s²).
pub fn delta_a(s: &Scenario, t: f64) -> Vector3<f64> {
    let (sn, c) = crate::math::sin_cos(s.omega * t);
    Integrand::new(s, UPRIGHT).at(c, sn)
}

/// δA at the platform angle θ given as (cos θ, sin θ), untilted: callers
/// that know θ better than `ω·t` in floating point (a reduced phase) pass
/// it directly.
pub fn delta_a_at(s: &Scenario, cos: f64, sin: f64) -> Vector3<f64> {
    Integrand::new(s, UPRIGHT).at(cos, sin)
}

/// The per-scenario constants of δA (module doc), for one tilt.
pub struct Integrand {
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
    /// The gimbal of a two-axis segment (`None`: the single-axis platform).
    gimbal: Option<Gimbal>,
}

/// The fixed parts of a two-axis pose (module doc): turning about y with
/// the inner gimbal held at β, `C = C_x(β)·C_y(α)`, `Ĉᵀ = C_y(α̂)ᵀ·C_x(β)ᵀ`;
/// turning about x with the outer one held at α, `C = C_x(β)·C_y(α)`,
/// `Ĉᵀ = C_y(α + Δφ)ᵀ·C_x(β)ᵀ`.
#[derive(Debug, Clone, Copy)]
struct Gimbal {
    frame: Frame,
    /// About y: C_x(β)ᵀ; about x: C_y(α + Δφ)ᵀ.
    held_back: Matrix3<f64>,
    /// The complete model's constant `(C(Δφ)ᵀ − I)·R·A + (R − I)·A`.
    leak: Vector3<f64>,
}

/// δA as the degree-2 trigonometric polynomial it is in θ:
/// `[mean, cos θ, sin θ, cos 2θ, sin 2θ]` coefficients, five multiply-adds
/// a sample instead of the matrix products of [`Integrand::at`].
pub struct Harmonics {
    h: [Vector3<f64>; 5],
    /// Every coefficient is zero (see `Integrand::noise_only`).
    zero: bool,
}

/// R = R_z(ε_z)·R_x(ε_x): instrument frame → tilted axis frame.
pub fn tilt_matrix(tilt: [f64; 2]) -> Matrix3<f64> {
    let (sx, cx) = crate::math::sin_cos(tilt[0]);
    let (sz, cz) = crate::math::sin_cos(tilt[1]);
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cx, -sx, 0.0, sx, cx);
    let rz = Matrix3::new(cz, -sz, 0.0, sz, cz, 0.0, 0.0, 0.0, 1.0);
    rz * rx
}

impl Integrand {
    /// δA of the single-axis platform (module doc).
    pub fn new(s: &Scenario, tilt: [f64; 2]) -> Integrand {
        Integrand::framed(s, tilt, Frame::UPRIGHT)
    }

    /// δA on a segment of a two-axis gimbal (module doc, `gimbal`); the
    /// angle `at` and `measured` take is the turning axis's.
    pub fn framed(s: &Scenario, tilt: [f64; 2], frame: Frame) -> Integrand {
        let r = tilt_matrix(tilt);
        let a = s.specific_force;
        let (sin_phi, cos_phi) = crate::math::sin_cos(s.angle_error);
        let half = crate::math::sin(0.5 * s.angle_error);
        let complete = s.model == Model::Complete;
        // (R − I)·A with R − I formed entry by entry (its diagonal is 1 − O(ε²)).
        let mut r_minus_i = r;
        for i in 0..3 {
            r_minus_i[(i, i)] -= 1.0;
        }
        let a_tilted = r * a;
        let gimbal = (!frame.upright()).then(|| {
            let held = crate::scheme::gimbal::cis(frame.held);
            let held_back = match frame.axis {
                Axis::Y => cx(held).transpose(),
                Axis::X => cy((
                    held.0 * cos_phi - held.1 * sin_phi,
                    held.1 * cos_phi + held.0 * sin_phi,
                ))
                .transpose(),
            };
            let versine = 2.0 * half * half;
            let leak = if complete {
                let u = a_tilted;
                Vector3::new(
                    -versine * u.x - sin_phi * u.z,
                    0.0,
                    sin_phi * u.x - versine * u.z,
                ) + r_minus_i * a
            } else {
                Vector3::zeros()
            };
            Gimbal {
                frame,
                held_back,
                leak,
            }
        });
        Integrand {
            gimbal,
            k: s.error_matrix(),
            k0: s.bias,
            a_tilted,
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
        }
    }

    /// No constant errors and no specific force: δA is zero and a run's
    /// error is the rotated noise bias alone.
    pub fn noise_only(&self) -> bool {
        self.noise_only
    }

    /// (cos, sin) of θ + Δφ from (cos θ, sin θ): C(θ)ᵀ·C(Δφ)ᵀ is the one
    /// rotation by θ + Δφ, formed once a sample and used by `to_instrument`.
    #[inline(always)]
    pub fn measured(&self, c: f64, s: f64) -> (f64, f64) {
        if let Some(Gimbal {
            frame: Frame { axis: Axis::X, .. },
            ..
        }) = self.gimbal
        {
            // The inner angle is read exactly (module doc of `gimbal`).
            return (c, s);
        }
        (
            c * self.cos_phi - s * self.sin_phi,
            s * self.cos_phi + c * self.sin_phi,
        )
    }

    /// C(θ)ᵀ·C(Δφ)ᵀ·v for a platform-frame vector v, with `rot` =
    /// `measured(cos θ, sin θ)`.
    #[inline(always)]
    pub fn to_instrument(&self, rot: (f64, f64), v: Vector3<f64>) -> Vector3<f64> {
        let (c, s) = rot;
        match self.gimbal {
            None => Vector3::new(c * v.x - s * v.z, v.y, s * v.x + c * v.z),
            Some(g) => match g.frame.axis {
                Axis::Y => {
                    let v = g.held_back * v;
                    Vector3::new(c * v.x - s * v.z, v.y, s * v.x + c * v.z)
                }
                Axis::X => g.held_back * Vector3::new(v.x, c * v.y + s * v.z, -s * v.y + c * v.z),
            },
        }
    }

    /// `to_instrument` of L vectors laid out component-major, lanes
    /// innermost (`v[i][l]`: component i of lane l), each lane's numbers
    /// those of `to_instrument` to the bit; the upright frame's in loops
    /// over the lanes that the compiler can pair.
    #[inline(always)]
    pub fn to_instrument_lanes<const L: usize>(
        &self,
        rot: (f64, f64),
        v: &[[f64; L]; 3],
    ) -> [[f64; L]; 3] {
        let (c, s) = rot;
        if self.gimbal.is_none() {
            return [
                std::array::from_fn(|l| c * v[0][l] - s * v[2][l]),
                v[1],
                std::array::from_fn(|l| s * v[0][l] + c * v[2][l]),
            ];
        }
        let mut out = [[0.0; L]; 3];
        for l in 0..L {
            let x = self.to_instrument(rot, Vector3::new(v[0][l], v[1][l], v[2][l]));
            for i in 0..3 {
                out[i][l] = x[i];
            }
        }
        out
    }

    /// `to_instrument` at `rot` as a matrix: Ĉᵀ, platform → instrument.
    pub fn turn_matrix(&self, rot: (f64, f64)) -> Matrix3<f64> {
        Matrix3::from_columns(&[
            self.to_instrument(rot, Vector3::x()),
            self.to_instrument(rot, Vector3::y()),
            self.to_instrument(rot, Vector3::z()),
        ])
    }

    /// δA at the platform angle (c, s) = (cos θ, sin θ), term by term from
    /// the module doc's formula (the sampled simulation adds its noise bias
    /// as `to_instrument(rot, b)`).
    pub fn at(&self, c: f64, s: f64) -> Vector3<f64> {
        if let Some(g) = self.gimbal {
            let u = g.frame.c((c, s)) * self.a_tilted;
            return self.to_instrument(self.measured(c, s), self.k * u + self.k0) + g.leak;
        }
        let a = self.a_tilted;
        let u = Vector3::new(c * a.x + s * a.z, a.y, -s * a.x + c * a.z);
        let f = self.k * u + self.k0;
        let mut gx = self.cos_phi * f.x - self.sin_phi * f.z;
        let mut gz = self.sin_phi * f.x + self.cos_phi * f.z;
        if self.complete {
            // (C(Δφ)ᵀ − I)·u, with 1 − cos Δφ as a versine.
            gx += -self.versine * u.x - self.sin_phi * u.z;
            gz += self.sin_phi * u.x - self.versine * u.z;
        }
        Vector3::new(c * gx - s * gz, f.y, s * gx + c * gz) + self.leak
    }

    /// The coefficients of δA's trigonometric polynomial in θ.
    pub fn harmonics(&self) -> Harmonics {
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
            let (d, opposite) = (self.at(c, sn), self.at(-c, -sn));
            let (even, odd) = (d + opposite, d - opposite);
            h[0] += even * 0.125;
            h[1] += odd * (0.25 * c);
            h[2] += odd * (0.25 * sn);
            h[3] += even * (0.25 * c2);
            h[4] += even * (0.25 * s2);
        }
        Harmonics {
            h,
            zero: self.noise_only,
        }
    }
}

impl Harmonics {
    /// δA at (cos θ, sin θ), equal to `Integrand::at` to rounding.
    #[inline(always)]
    pub fn at(&self, c: f64, s: f64) -> Vector3<f64> {
        if self.zero {
            return Vector3::zeros();
        }
        let h = &self.h;
        let (c2, s2) = (c * c - s * s, 2.0 * c * s);
        h[0] + h[1] * c + h[2] * s + h[3] * c2 + h[4] * s2
    }

    /// `[mean, cos θ, sin θ, cos 2θ, sin 2θ]` coefficients.
    pub fn coefficients(&self) -> [Vector3<f64>; 5] {
        if self.zero {
            [Vector3::zeros(); 5]
        } else {
            self.h
        }
    }

    /// The mean coefficient: the part of δA no rotation about y modulates.
    pub fn mean(&self) -> Vector3<f64> {
        self.h[0]
    }
}

#[cfg(test)]
// References with std's functions, apart from the library's.
#[allow(clippy::disallowed_methods)]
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
            let m = Integrand::new(&s, [1e-3, -2e-3]);
            let h = m.harmonics();
            let scale = (0..64)
                .map(|j| m.at((j as f64).cos(), (j as f64).sin()).amax())
                .fold(0.0, f64::max);
            for j in 0..1000 {
                let th = j as f64 * 0.0137 - 3.0;
                let (sn, c) = th.sin_cos();
                let err = (h.at(c, sn) - m.at(c, sn)).amax();
                assert!(err <= 1e-14 * scale, "θ = {th}: {err} against {scale}");
            }
        }
        // A bias alone is all first harmonic: its mean is exactly zero.
        let b = Scenario {
            angle_error: 0.3,
            ..Scenario::table2()
        };
        let m = Integrand::new(&b, UPRIGHT).harmonics().mean();
        assert_eq!((m.x, m.z), (0.0, 0.0));
    }
}
