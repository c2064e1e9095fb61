//! The paper's printed formulas, evaluated as printed (Chernyak & Lesiuk; docs/open-loop.md §4).
//!
//! Fixed platform, eqs. (7)–(8): `V = (K1 + Kα)·A·T + K0·T`, `S = V·T/2`.
//! Rotating platform, whole periods, first order in Δφ, eqs. (18)–(24):
//! `V = K1ᴵ·A + Kαᴵ·A + K0ᴵ`, `S = K1ᴵᴵ·A + Kαᴵᴵ·A + K0ᴵᴵ`; the ideal case
//! (Kα = 0, Δφ = 0) is eqs. (25)–(26). Units: SI; the paper's Δ1, α, Δ0 are
//! our `scale_factor`, `misalignment`, `bias`.
//!
//! Misprints (docs/open-loop.md §4), each reproduced here unless its [`Corrections`] flag is set:
//! - (7)–(8) print K1, Kα multiplying ΔA_B; it must be A_B (= A on a fixed
//!   platform). We read them with A: with ΔA_B they would be second order.
//! - (6) should read `∫₀ᵗ(t−τ)ΔA dτ`; `closed_form` integrates that.
//! - (17) omits the first-order `(ĈᵀC − I)·A` term; that is `Model::Paper17`.
//! - (21): the T²/4 terms of A and B carry `+Δφ(α_zx − α_xz)`; it must be
//!   `+Δφ(α_xz − α_zx)` as in (20). B's T/(4ω) term carries `Δφ(Δ1z − Δ1x)`;
//!   it must be `Δφ(Δ1x − Δ1z)`. Flag `eq21`.
//! - (23): every Δφ term of C and D has the wrong sign; (x,y) prints
//!   `(α_zy + Δφα_zy)T/ω` for `−(α_zy + Δφα_xy)T/ω`, (z,y) prints
//!   `(α_xy + Δφα_xy)T/ω` for `(α_xy − Δφα_zy)T/ω`, (y,x) prints `α_yzT/ω`
//!   for `−α_yzT/ω`; the label "(T²)" means T. Flag `eq23`.
//! - (24)/(25) bias velocity prints `[(Δ0z − ΔφΔ0x)/ω, Δ0y, (−Δ0x − ΔφΔ0z)/ω]`:
//!   the x/z entries are the period mean with the sign flipped, and the true
//!   value at whole periods is 0; the y entry lacks T. Flag `eq24` gives the
//!   true whole-period value `[0, Δ0y·T, 0]`.
//! - (24)/(26) bias position prints `[(Δ0z − ΔφΔ0x)T/ω, Δ0y, (−Δ0x − ΔφΔ0z)T/ω]`;
//!   the correct first-order value is `[−(Δ0z + ΔφΔ0x)T/ω, Δ0y·T²/2,
//!   (Δ0x − ΔφΔ0z)T/ω]`. Flag `eq24`.
//! - (26) drops the off-diagonal `(Δ1x − Δ1z)T/(4ω)` at (x,z) and (z,x). Flag `eq26`.
//! - (20) and (22) are correct.

use nalgebra::{Matrix3, Vector3};

use crate::nav::Nav;
use crate::scenario::Scenario;

/// Which misprints to correct; `Corrections::default()` evaluates the paper as printed.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Corrections {
    pub eq21: bool,
    pub eq23: bool,
    pub eq24: bool,
    pub eq26: bool,
}

impl Corrections {
    pub const PRINTED: Corrections = Corrections {
        eq21: false,
        eq23: false,
        eq24: false,
        eq26: false,
    };
    pub const ALL: Corrections = Corrections {
        eq21: true,
        eq23: true,
        eq24: true,
        eq26: true,
    };
}

/// Eqs. (7)–(8), read with A: the fixed platform, no Δφ.
pub fn fixed(s: &Scenario) -> Nav {
    let t = s.duration;
    let velocity = (s.error_matrix() * s.specific_force + s.bias) * t;
    Nav {
        velocity,
        position: velocity * (0.5 * t),
    }
}

/// Eqs. (18)–(24) at T = duration, as printed (or with `fix` applied).
/// `None` when ω = 0: the printed formulas divide by ω.
pub fn rotating(s: &Scenario, fix: Corrections) -> Option<Nav> {
    let w = s.omega;
    if w == 0.0 {
        return None;
    }
    let t = s.duration;
    let f = s.angle_error;
    let (d1, al, d0) = (s.scale_factor, s.misalignment, s.bias);
    let a = s.specific_force;

    let flip = |fixed: bool| if fixed { -1.0 } else { 1.0 };

    // (20)
    let k1_diag = (d1.x + d1.z - f * (al.zx - al.xz)) * 0.5 * t;
    let k1_v = Matrix3::from_diagonal(&Vector3::new(k1_diag, d1.y * t, k1_diag));
    // (21)
    let t2q = (d1.x + d1.z + flip(fix.eq21) * f * (al.zx - al.xz)) * 0.25 * t * t;
    let big_a = t2q - (al.xz + al.zx + f * (d1.x - d1.z)) * t / (4.0 * w);
    let big_b = t2q + (al.xz + al.zx + flip(fix.eq21) * f * (d1.z - d1.x)) * t / (4.0 * w);
    let k1_s = Matrix3::from_diagonal(&Vector3::new(big_a, d1.y * 0.5 * t * t, big_b));
    // (22)
    let ka_v = Matrix3::new(
        0.0,
        0.0,
        (al.xz - al.zx - f * (d1.x + d1.z)) * 0.5 * t,
        0.0,
        0.0,
        0.0,
        (al.zx - al.xz + f * (d1.x + d1.z)) * 0.5 * t,
        0.0,
        0.0,
    );
    // (23)
    let g = flip(fix.eq23);
    let big_c = (al.xz - al.zx + g * f * (d1.x + d1.z)) * 0.25 * t * t
        + (d1.x - d1.z + g * f * (al.xz + al.zx)) * t / (4.0 * w);
    let big_d = (al.zx - al.xz - g * f * (d1.x + d1.z)) * 0.25 * t * t
        + (d1.x - d1.z + g * f * (al.xz + al.zx)) * t / (4.0 * w);
    let (xy, zy, yx) = if fix.eq23 {
        (-(al.zy + f * al.xy), al.xy - f * al.zy, -al.yz)
    } else {
        (al.zy + f * al.zy, al.xy + f * al.xy, al.yz)
    };
    let ka_s = Matrix3::new(
        0.0,
        xy * t / w,
        big_c,
        yx * t / w,
        0.0,
        al.yx * t / w,
        big_d,
        zy * t / w,
        0.0,
    );
    // (24)
    let (k0_v, k0_s) = if fix.eq24 {
        (
            Vector3::new(0.0, d0.y * t, 0.0),
            Vector3::new(
                -(d0.z + f * d0.x) * t / w,
                d0.y * 0.5 * t * t,
                (d0.x - f * d0.z) * t / w,
            ),
        )
    } else {
        (
            Vector3::new((d0.z - f * d0.x) / w, d0.y, (-d0.x - f * d0.z) / w),
            Vector3::new((d0.z - f * d0.x) * t / w, d0.y, (-d0.x - f * d0.z) * t / w),
        )
    };
    Some(Nav {
        velocity: (k1_v + ka_v) * a + k0_v,
        position: (k1_s + ka_s) * a + k0_s,
    })
}

/// Eqs. (25)–(26), the ideal case Kα = 0, Δφ = 0 (those inputs are ignored).
pub fn ideal(s: &Scenario, fix: Corrections) -> Option<Nav> {
    let w = s.omega;
    if w == 0.0 {
        return None;
    }
    let t = s.duration;
    let (d1, d0, a) = (s.scale_factor, s.bias, s.specific_force);
    let h = (d1.x + d1.z) * 0.5 * t;
    let mut v = Matrix3::from_diagonal(&Vector3::new(h, d1.y * t, h)) * a;
    let mut p =
        Matrix3::from_diagonal(&Vector3::new(h * 0.5 * t, d1.y * 0.5 * t * t, h * 0.5 * t)) * a;
    if fix.eq26 {
        let off = (d1.x - d1.z) * t / (4.0 * w);
        p += Vector3::new(off * a.z, 0.0, off * a.x);
    }
    if fix.eq24 {
        v += Vector3::new(0.0, d0.y * t, 0.0);
        p += Vector3::new(-d0.z * t / w, d0.y * 0.5 * t * t, d0.x * t / w);
    } else {
        v += Vector3::new(d0.z / w, d0.y, -d0.x / w);
        p += Vector3::new(d0.z * t / w, d0.y, -d0.x * t / w);
    }
    Some(Nav {
        velocity: v,
        position: p,
    })
}

/// One row of the paper's Table 2: analytic and experimental columns.
#[derive(Debug, Clone, Copy)]
pub struct Table2Row {
    pub quantity: &'static str,
    pub unit: &'static str,
    pub fixed_analytic: f64,
    pub rotating_analytic: f64,
    pub fixed_experiment: f64,
    pub rotating_experiment: f64,
}

/// The paper's Table 2 as printed (V in m/s, S in km).
pub const TABLE2: [Table2Row; 4] = [
    Table2Row {
        quantity: "V_x",
        unit: "m/s",
        fixed_analytic: 124.0,
        rotating_analytic: 0.02,
        fixed_experiment: 125.0,
        rotating_experiment: 0.16,
    },
    Table2Row {
        quantity: "V_z",
        unit: "m/s",
        fixed_analytic: 70.0,
        rotating_analytic: 0.04,
        fixed_experiment: 70.0,
        rotating_experiment: 0.22,
    },
    Table2Row {
        quantity: "S_x",
        unit: "km",
        fixed_analytic: 335.0,
        rotating_analytic: 0.1,
        fixed_experiment: 342.0,
        rotating_experiment: 0.2,
    },
    Table2Row {
        quantity: "S_z",
        unit: "km",
        fixed_analytic: 190.0,
        rotating_analytic: 0.2,
        fixed_experiment: 188.0,
        rotating_experiment: 0.6,
    },
];
