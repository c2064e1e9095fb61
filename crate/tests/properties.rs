//! Identities the closed forms must satisfy (docs/open-loop.md §3): continuity at ω → 0,
//! mirror symmetry, the breakdown, the whole-period consequences, and the
//! derived quantities (period mean, residual bias, peaks, curves).
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's
mod common;

use common::{close, quadrature, random_scenario, rng};
use nalgebra::Vector3;
use rotmod::models::open_loop::closed_form::{self, at};
use rotmod::scenario::Misalignment;
use rotmod::{curves, predict, Model, Nav, Scenario};

/// ω = 1e-12 and ω = 0 agree to 1e-12 norm-wise: nothing divides by ω.
/// The true change is first order in ωT times the inputs' own scale
/// M = (|b| + |K|·|A| + |Δφ|·|A|)·P_k (a term absent at ω = 0 can appear with
/// that coefficient), so T is kept ≤ 1 s (ωT ≤ 1e-12) and errors are
/// measured against M; a formula that divided by ω would be off by orders of magnitude.
#[test]
fn closed_form_is_continuous_at_zero_rate() {
    let mut r = rng(11);
    for i in 0..200 {
        let mut s = random_scenario(&mut r);
        s.duration = 0.01 + 0.99 * (i as f64 / 199.0);
        s.omega = 0.0;
        let zero = at(&s, s.duration);
        s.omega = 1e-12;
        let tiny = at(&s, s.duration);
        let a = s.specific_force.amax();
        let m = s.bias.amax() + s.error_matrix().amax() * a + s.angle_error.abs() * a;
        let t = s.duration;
        assert!(
            (tiny.velocity - zero.velocity).amax() <= 1e-12 * m * t,
            "{tiny:?} vs {zero:?}"
        );
        assert!(
            (tiny.position - zero.position).amax() <= 1e-12 * m * t * t / 2.0,
            "{tiny:?} vs {zero:?}"
        );
    }
}

fn reflect(v: Vector3<f64>) -> Vector3<f64> {
    Vector3::new(v.x, v.y, -v.z)
}

/// Reflecting z in every input and output equals negating ω and Δφ.
#[test]
fn reflecting_z_is_negating_rate_and_angle_error() {
    let mut r = rng(12);
    for _ in 0..200 {
        let s = random_scenario(&mut r);
        let m = s.misalignment;
        let mirrored = Scenario {
            bias: reflect(s.bias),
            specific_force: reflect(s.specific_force),
            misalignment: Misalignment {
                xz: -m.xz,
                zx: -m.zx,
                yz: -m.yz,
                zy: -m.zy,
                ..m
            },
            omega: -s.omega,
            angle_error: -s.angle_error,
            ..s.clone()
        };
        let a = at(&s, s.duration);
        let b = at(&mirrored, s.duration);
        assert!(
            close(&reflect(b.velocity), &a.velocity, 1e-13, 0.0),
            "{a:?} vs {b:?}"
        );
        assert!(
            close(&reflect(b.position), &a.position, 1e-13, 0.0),
            "{a:?} vs {b:?}"
        );
    }
}

fn only(s: &Scenario, keep: &str) -> Scenario {
    let mut o = s.clone();
    if keep != "bias" {
        o.bias = Vector3::zeros();
    }
    if keep != "scale_factor" {
        o.scale_factor = Vector3::zeros();
    }
    if keep != "misalignment" {
        o.misalignment = Misalignment::default();
    }
    if keep != "angle_error" {
        o.model = Model::Paper17;
    }
    o
}

/// Each source's share is the whole answer of the scenario with only that
/// source (linearity, checked against quadrature), and the shares add up.
#[test]
fn breakdown_sums_to_total_and_each_share_is_its_source_alone() {
    let mut r = rng(13);
    for _ in 0..60 {
        let mut s = random_scenario(&mut r);
        s.model = Model::Complete;
        let p = predict(&s);
        let b = p.by_source.rotating;
        let shares = [
            (b.bias, "bias"),
            (b.scale_factor, "scale_factor"),
            (b.misalignment, "misalignment"),
        ];
        for (share, name) in shares {
            let alone = only(&s, name);
            let q = quadrature(&alone, s.duration);
            let scale = p.rotating.velocity.amax().max(q.velocity.amax());
            assert!(
                (share.velocity - q.velocity).amax() <= 1e-9 * scale,
                "{name} V"
            );
            let scale = p.rotating.position.amax().max(q.position.amax());
            assert!(
                (share.position - q.position).amax() <= 1e-9 * scale,
                "{name} S"
            );
        }
        // The angle-error term alone: complete minus paper17 with no K, K0.
        let no_errors = Scenario {
            model: Model::Complete,
            ..only(&s, "angle_error")
        };
        let q = quadrature(&no_errors, s.duration);
        assert!(close(&b.angle_error.velocity, &q.velocity, 1e-9, 1e-300));
        assert!(close(&b.angle_error.position, &q.position, 1e-9, 1e-300));
        // The four shares add up to the whole scenario's quadrature (not to
        // `total()`, which is the same sum): nothing is left out or counted twice.
        let sum = b.bias + b.scale_factor + b.misalignment + b.angle_error;
        let whole = quadrature(&s, s.duration);
        assert!(
            close(&sum.velocity, &whole.velocity, 1e-9, 1e-300),
            "V: {sum:?} vs {whole:?}"
        );
        assert!(
            close(&sum.position, &whole.position, 1e-9, 1e-300),
            "S: {sum:?} vs {whole:?}"
        );
    }
}

fn bias_only(bx: f64, bz: f64, omega: f64, phi: f64, duration: f64) -> Scenario {
    Scenario {
        bias: Vector3::new(bx, 0.0, bz),
        scale_factor: Vector3::zeros(),
        misalignment: Misalignment::default(),
        angle_error: phi,
        omega,
        duration,
        specific_force: Vector3::zeros(),
        model: Model::Complete,
    }
}

/// docs/open-loop.md §3 whole-period consequences for a bias: V(nP) = 0, the period mean,
/// the constant amplitude |b|/ω about it, and S(nP) = V̄·nP.
#[test]
fn bias_whole_period_identities() {
    let mut r = rng(14);
    use rand::Rng;
    for _ in 0..100 {
        let (bx, bz): (f64, f64) = (r.random_range(-0.05..0.05), r.random_range(-0.05..0.05));
        let omega: f64 = r.random_range(0.01..10.0) * if r.random_bool(0.5) { 1.0 } else { -1.0 };
        let phi: f64 = r.random_range(-0.5..0.5);
        let n = r.random_range(1..2000) as f64;
        let period = std::f64::consts::TAU / omega.abs();
        let s = bias_only(bx, bz, omega, phi, n * period);
        let amp = bx.hypot(bz) / omega.abs();
        let end = at(&s, s.duration);
        // V(nP) is zero up to the rounding of nP itself (~n·ulp(P)·|b|).
        assert!(
            end.velocity.amax() <= 1e-12 * n * amp,
            "V(nP) = {:?}",
            end.velocity
        );
        let (c, sn) = (phi.cos(), phi.sin());
        let mean = Vector3::new(-(bz * c + bx * sn) / omega, 0.0, (bx * c - bz * sn) / omega);
        let p = predict(&s);
        assert!(close(&p.mean_velocity.unwrap(), &mean, 1e-12, 0.0));
        assert!(close(&end.position, &(mean * s.duration), 1e-10, 0.0));
        for k in 0..10 {
            let v = at(&s, s.duration * (k as f64 + 0.37) / 10.0).velocity - mean;
            assert!((v.x.hypot(v.z) - amp).abs() <= 1e-9 * amp, "amplitude");
        }
        assert!(
            p.residual_bias.amax() <= 1e-14 * bx.abs().max(bz.abs()),
            "bias is modulated away"
        );
    }
}

/// Scale factor is not compensated: the horizontal diagonal becomes (s_x + s_z)/2.
#[test]
fn scale_factor_whole_period_diagonal() {
    let omega = 0.7;
    let t = 300.0 * std::f64::consts::TAU / omega;
    let s = Scenario {
        scale_factor: Vector3::new(3e-4, 5e-4, -1e-4),
        specific_force: Vector3::new(2.0, 9.8, 0.0),
        ..bias_only(0.0, 0.0, omega, 0.0, t)
    };
    let end = at(&s, t);
    let diag = (3e-4 - 1e-4) / 2.0;
    assert!((end.velocity.x - diag * 2.0 * t).abs() <= 1e-10 * diag * 2.0 * t);
    assert!((end.position.x - diag * 2.0 * t * t / 2.0).abs() <= 1e-10 * diag * t * t);
    // The rotation axis is never compensated.
    assert!((end.velocity.y - 5e-4 * 9.8 * t).abs() <= 1e-12 * 5e-4 * 9.8 * t);
    // (x,z) couples through (s_x − s_z)/(4ω)·T: with A_z = 0 it shows in S_z.
    let want_z = (3e-4 + 1e-4) * t / (4.0 * omega) * 2.0;
    assert!(
        (end.position.z - want_z).abs() <= 1e-8 * want_z,
        "{} vs {want_z}",
        end.position.z
    );
}

/// The residual bias is the mean of δA over one period; V̄ the mean of V.
#[test]
fn residual_bias_and_mean_velocity_are_period_means() {
    let mut r = rng(15);
    for _ in 0..100 {
        let mut s = random_scenario(&mut r);
        if s.omega == 0.0 {
            continue;
        }
        let p = predict(&s);
        let period = p.period.unwrap();
        // Over one period: ∫δA = V(P) by quadrature; ∫V = S(P) by quadrature.
        s.duration = period;
        let q = quadrature(&s, period);
        assert!(close(
            &(p.residual_bias * period),
            &q.velocity,
            1e-9,
            1e-300
        ));
        assert!(close(
            &(p.mean_velocity.unwrap() * period),
            &q.position,
            1e-9,
            1e-300
        ));
    }
}

/// max |V|, |S| over [0, T] against dense sampling (which can only be lower).
#[test]
fn peaks_match_dense_sampling() {
    let mut r = rng(16);
    for i in 0..60 {
        let s = random_scenario(&mut r);
        let turns = s.omega.abs() * s.duration / std::f64::consts::TAU;
        if turns > 2000.0 {
            continue; // keeps the dense reference affordable
        }
        let n = 200 + (turns * 200.0) as usize;
        let mut dense = Nav::default();
        for k in 0..=n {
            let v = at(&s, s.duration * k as f64 / n as f64);
            dense.velocity = dense.velocity.zip_map(&v.velocity, |a, b| a.max(b.abs()));
            dense.position = dense.position.zip_map(&v.position, |a, b| a.max(b.abs()));
        }
        let p = predict(&s).max_abs;
        for (got, want, what) in [
            (p.velocity, dense.velocity, "V"),
            (p.position, dense.position, "S"),
        ] {
            for k in 0..3 {
                // Sampling 200 points a turn misses a peak by < (π/200)²/2 ≈ 1.3e-4 relative.
                assert!(
                    got[k] >= want[k] * (1.0 - 1e-12),
                    "{i} {what}[{k}]: {} < sampled {}",
                    got[k],
                    want[k]
                );
                assert!(
                    got[k] <= want[k] * (1.0 + 2e-4) + 1e-300,
                    "{i} {what}[{k}]: {} ≫ sampled {}",
                    got[k],
                    want[k]
                );
            }
        }
    }
}

#[test]
fn curves_are_the_closed_form_on_a_grid_and_check_their_size() {
    let s = Scenario::table2();
    let c = curves(&s, 1001).unwrap();
    assert_eq!(c.t.len(), 1001);
    assert_eq!(c.t[1000], s.duration);
    for k in [0, 1, 500, 999, 1000] {
        let want = at(&s, c.t[k]);
        assert_eq!(c.rotating.velocity[0][k], want.velocity.x);
        assert_eq!(c.rotating.position[2][k], want.position.z);
        let fixed = closed_form::by_source_with(&s, 0.0, c.t[k]).total();
        assert_eq!(c.fixed.position[0][k], fixed.position.x);
    }
    assert!(curves(&s, 1)
        .unwrap_err()
        .to_string()
        .starts_with("points: 1 is out of range"));
    assert!(curves(&s, 1_000_001).is_err());
}

#[test]
fn improvement_is_fixed_over_rotating_horizontal_norms() {
    let p = predict(&Scenario::table2());
    let want = p.fixed.position.x.hypot(p.fixed.position.z)
        / p.rotating.position.x.hypot(p.rotating.position.z);
    assert_eq!(p.improvement.position, Some(want));
    assert!(want > 1000.0);
    let mut s = Scenario::table2();
    s.omega = 0.0;
    let p = predict(&s);
    assert_eq!(p.improvement.position, Some(1.0));
    assert_eq!(p.mean_velocity, None);
    assert_eq!(p.period, None);
    assert!(p.paper.rotating.is_none());
}
