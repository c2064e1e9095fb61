//! The paper's printed formulas (docs/open-loop.md §4): each misprint is exactly the
//! difference docs/open-loop.md §4 names, and with every correction the first-order formulas
//! agree with the exact closed form at whole periods.
#![cfg(not(target_arch = "wasm32"))]
mod common;

use common::{random_scenario, rng};
use nalgebra::Vector3;
use rotmod::models::open_loop::closed_form;
use rotmod::models::open_loop::paper::{self, Corrections};
use rotmod::{Model, Nav, Scenario};

/// A random scenario turned into the paper's setting: eq. (17)'s model and
/// T a whole number of periods; Δφ as given.
fn whole_periods(r: &mut rand::rngs::StdRng, phi: f64) -> Scenario {
    use rand::Rng;
    let mut s = random_scenario(r);
    s.model = Model::Paper17;
    s.omega = r.random_range(0.05..5.0) * if r.random_bool(0.5) { 1.0 } else { -1.0 };
    let n = r.random_range(1..500) as f64;
    s.duration = n * std::f64::consts::TAU / s.omega.abs();
    s.angle_error = phi;
    s
}

fn diff(a: Nav, b: Nav) -> Nav {
    Nav {
        velocity: a.velocity - b.velocity,
        position: a.position - b.position,
    }
}

fn near(got: Vector3<f64>, want: Vector3<f64>, scale: f64) {
    assert!((got - want).amax() <= 1e-12 * scale, "{got:?} vs {want:?}");
}

fn horizontal(v: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v.x, 0.0, v.z)
}

fn with(fix: fn(&mut Corrections)) -> Corrections {
    let mut c = Corrections::PRINTED;
    fix(&mut c);
    c
}

#[test]
fn eq21_misprints_are_the_named_sign_errors() {
    let mut r = rng(21);
    for _ in 0..50 {
        let s = whole_periods(&mut r, 0.01);
        let d = diff(
            paper::rotating(&s, with(|c| c.eq21 = true)).unwrap(),
            paper::rotating(&s, Corrections::PRINTED).unwrap(),
        );
        let (t, w, f, a) = (s.duration, s.omega, s.angle_error, s.specific_force);
        let (d1, al) = (s.scale_factor, s.misalignment);
        // T²/4 terms: +Δφ(α_zx − α_xz) printed, +Δφ(α_xz − α_zx) correct.
        let t2 = 2.0 * f * (al.xz - al.zx) * t * t / 4.0;
        // B's T/(4ω): Δφ(Δ1z − Δ1x) printed, Δφ(Δ1x − Δ1z) correct.
        let b = 2.0 * f * (d1.x - d1.z) * t / (4.0 * w);
        let scale = s.error_matrix().amax() * a.amax() * t * t;
        near(
            d.position,
            Vector3::new(t2 * a.x, 0.0, (t2 + b) * a.z),
            scale,
        );
        near(d.velocity, Vector3::zeros(), scale);
    }
}

#[test]
fn eq23_misprints_are_the_named_sign_errors() {
    let mut r = rng(23);
    for _ in 0..50 {
        let s = whole_periods(&mut r, 0.01);
        let d = diff(
            paper::rotating(&s, with(|c| c.eq23 = true)).unwrap(),
            paper::rotating(&s, Corrections::PRINTED).unwrap(),
        );
        let (t, w, f, a) = (s.duration, s.omega, s.angle_error, s.specific_force);
        let (d1, al) = (s.scale_factor, s.misalignment);
        // C and D: every Δφ term flips.
        let c = -2.0 * f * (d1.x + d1.z) * t * t / 4.0 - 2.0 * f * (al.xz + al.zx) * t / (4.0 * w);
        let dd = 2.0 * f * (d1.x + d1.z) * t * t / 4.0 - 2.0 * f * (al.xz + al.zx) * t / (4.0 * w);
        // (x,y): (α_zy + Δφα_zy) → −(α_zy + Δφα_xy); (z,y): (α_xy + Δφα_xy) → α_xy − Δφα_zy.
        let xy = (-(al.zy + f * al.xy) - (al.zy + f * al.zy)) * t / w;
        let zy = ((al.xy - f * al.zy) - (al.xy + f * al.xy)) * t / w;
        // (y,x): α_yz → −α_yz.
        let yx = -2.0 * al.yz * t / w;
        let want = Vector3::new(xy * a.y + c * a.z, yx * a.x, dd * a.x + zy * a.y);
        near(d.position, want, s.error_matrix().amax() * a.amax() * t * t);
    }
}

#[test]
fn eq24_prints_the_bias_period_mean_with_the_sign_flipped() {
    let mut r = rng(24);
    for _ in 0..50 {
        let s = whole_periods(&mut r, 0.0);
        let bias_only = Scenario {
            scale_factor: Vector3::zeros(),
            misalignment: Default::default(),
            ..s.clone()
        };
        let printed = paper::rotating(&bias_only, Corrections::PRINTED).unwrap();
        let p = rotmod::predict(&s);
        let bias = p.by_source.rotating.bias;
        let (t, b) = (s.duration, s.bias);
        let period = p.period.unwrap();
        let mean = closed_form::at(&bias_only, period).position / period;
        // Printed x/z = −(period mean); the true V at whole periods is 0.
        let scale = b.amax() / s.omega.abs();
        near(horizontal(printed.velocity), -horizontal(mean), scale);
        assert!(
            horizontal(bias.velocity).amax() <= 1e-9 * scale,
            "whole-period bias velocity is 0"
        );
        // Printed y lacks T; the truth is Δ0y·T.
        assert_eq!(printed.velocity.y, b.y);
        assert!((bias.velocity.y - b.y * t).abs() <= 1e-12 * (b.y * t).abs());
        // Position: printed = −(truth) in x/z; y printed Δ0y for Δ0y·T²/2.
        near(
            horizontal(printed.position),
            -horizontal(bias.position),
            scale * t,
        );
        assert_eq!(printed.position.y, b.y);
        let fixed = paper::rotating(&bias_only, with(|c| c.eq24 = true)).unwrap();
        assert!((fixed.position.y - b.y * t * t / 2.0).abs() <= 1e-12 * (b.y * t * t).abs());
    }
}

#[test]
fn eq26_drops_the_scale_factor_off_diagonal() {
    let mut r = rng(26);
    for _ in 0..50 {
        let s = whole_periods(&mut r, 0.0);
        let exact = closed_form::by_source(&s, s.duration).scale_factor;
        let printed = paper::ideal(&s, Corrections::PRINTED).unwrap();
        let fixed = paper::ideal(&s, with(|c| c.eq26 = true)).unwrap();
        let (t, w, d1, a) = (s.duration, s.omega, s.scale_factor, s.specific_force);
        let off = (d1.x - d1.z) * t / (4.0 * w);
        near(
            fixed.position - printed.position,
            Vector3::new(off * a.z, 0.0, off * a.x),
            d1.amax() * a.amax() * t * t,
        );
        // With the bias removed, the corrected (26) is the exact scale-factor share.
        let no_bias = paper::ideal(
            &Scenario {
                bias: Vector3::zeros(),
                ..s.clone()
            },
            with(|c| c.eq26 = true),
        )
        .unwrap();
        near(
            no_bias.position,
            exact.position,
            d1.amax() * a.amax() * t * t,
        );
        near(no_bias.velocity, exact.velocity, d1.amax() * a.amax() * t);
    }
}

/// With every correction, (18)–(24) are the exact whole-period result to
/// first order in Δφ: the gap shrinks as Δφ² (×100 when Δφ ÷ 10), and is
/// rounding only at Δφ = 0. (20) and (22) need no correction.
#[test]
fn corrected_formulas_are_exact_at_whole_periods_to_first_order() {
    let mut r = rng(18);
    for _ in 0..50 {
        let base = whole_periods(&mut r, 0.0);
        let gap = |phi: f64| {
            let s = Scenario {
                angle_error: phi,
                ..base.clone()
            };
            let exact = closed_form::at(&s, s.duration);
            let corrected = paper::rotating(&s, Corrections::ALL).unwrap();
            let scale_v = (s.bias.amax() / s.omega.abs()
                + s.error_matrix().amax() * s.specific_force.amax() * s.duration)
                .max(1e-300);
            let d = diff(corrected, exact);
            (d.velocity.amax() / scale_v).max(d.position.amax() / (scale_v * s.duration))
        };
        assert!(gap(0.0) <= 1e-10, "Δφ = 0: {}", gap(0.0));
        let (g1, g2) = (gap(1e-2), gap(1e-3));
        assert!(g1 <= 1e-4 && g2 <= 1e-6, "second order: {g1:e}, {g2:e}");
        assert!(g2 <= g1 / 50.0 + 1e-10, "Δφ² scaling: {g1:e} → {g2:e}");
    }
}

/// (17) omits `(ĈᵀC − I)A`: complete − paper17 is that term, first order in Δφ.
#[test]
fn eq17_omits_the_first_order_angle_term() {
    let mut r = rng(17);
    for _ in 0..50 {
        let mut s = random_scenario(&mut r);
        s.angle_error = 1e-4;
        s.model = Model::Complete;
        let complete = closed_form::at(&s, s.duration);
        s.model = Model::Paper17;
        let paper17 = closed_form::at(&s, s.duration);
        let a = s.specific_force;
        let t = s.duration;
        let first_order = Vector3::new(-a.z, 0.0, a.x) * (1e-4 * t);
        let d = complete.velocity - paper17.velocity;
        // The term is sin Δφ·(−A_z, 0, A_x)·T − 2 sin²(Δφ/2)·(A_x, 0, A_z)·T.
        assert!(
            (d - first_order).amax() <= 1e-4 * first_order.amax() + 1e-9 * complete.velocity.amax()
        );
    }
}

/// (7)–(8) read with A (not ΔA_B) equal the exact fixed platform when Δφ = 0.
#[test]
fn eq7_8_read_with_a_are_the_exact_fixed_platform() {
    let mut r = rng(78);
    for _ in 0..50 {
        let mut s = random_scenario(&mut r);
        s.angle_error = 0.0;
        let exact = closed_form::by_source_with(&s, 0.0, s.duration).total();
        let printed = paper::fixed(&s);
        near(printed.velocity, exact.velocity, exact.velocity.amax());
        near(printed.position, exact.position, exact.position.amax());
    }
}
