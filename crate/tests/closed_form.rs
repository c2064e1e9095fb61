//! The closed forms (docs/open-loop.md §3) against direct quadrature of δA(t).
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::disallowed_methods)] // references with std's functions, apart from the library's
mod common;

use common::{close, quadrature, random_scenario, rng};
use rotmod::models::open_loop::closed_form;

/// ≥ 200 seeded scenarios, both models, ωT from 1e-8 to 1e5, T off whole
/// periods. Tolerance 1e-9 norm-wise: the quadrature is good to ~1e-13 and
/// the closed form loses at most ~ulp(ωT) in the phase.
#[test]
fn closed_form_matches_quadrature_on_random_scenarios() {
    let mut r = rng(20241207);
    let mut worst = 0.0f64;
    for i in 0..240 {
        let s = random_scenario(&mut r);
        let got = closed_form::at(&s, s.duration);
        let want = quadrature(&s, s.duration);
        for (g, w, what) in [
            (got.velocity, want.velocity, "V"),
            (got.position, want.position, "S"),
        ] {
            let err = (g - w).amax() / w.amax().max(1e-300);
            worst = worst.max(err);
            assert!(
                close(&g, &w, 1e-9, 1e-300),
                "scenario {i} {what}: got {g:?}, want {w:?}, rel {err:e}\n{s:?}"
            );
        }
    }
    eprintln!("worst relative error {worst:e}");
}

/// Each source alone, so a wrong table entry cannot hide behind a larger one.
#[test]
fn each_source_alone_matches_quadrature() {
    let mut r = rng(7);
    for i in 0..60 {
        let full = random_scenario(&mut r);
        let zero = rotmod::Scenario {
            bias: Default::default(),
            scale_factor: Default::default(),
            misalignment: Default::default(),
            ..full.clone()
        };
        let mut cases = vec![];
        for k in 0..3 {
            let mut s = zero.clone();
            s.bias[k] = 1e-3;
            cases.push(s.clone());
            s.bias[k] = 0.0;
            s.scale_factor[k] = 1e-4;
            cases.push(s);
        }
        for k in 0..6 {
            let mut s = zero.clone();
            let m = &mut s.misalignment;
            *[
                &mut m.xy, &mut m.xz, &mut m.yx, &mut m.yz, &mut m.zx, &mut m.zy,
            ][k] = 1e-4;
            cases.push(s);
        }
        for (j, s) in cases.iter().enumerate() {
            let got = closed_form::at(s, s.duration);
            let want = quadrature(s, s.duration);
            assert!(
                close(&got.velocity, &want.velocity, 1e-9, 1e-300),
                "{i}/{j} V {:?} vs {:?}\n{s:?}",
                got.velocity,
                want.velocity
            );
            assert!(
                close(&got.position, &want.position, 1e-9, 1e-300),
                "{i}/{j} S {:?} vs {:?}\n{s:?}",
                got.position,
                want.position
            );
        }
    }
}

/// The helpers' series branches (|x| < 1 for h, < 2 for q) against their
/// defining expressions where those lose at most a digit or two to
/// cancellation (tolerance 2e-14), and the limits at 0.
#[test]
fn helpers_match_their_definitions_around_the_thresholds() {
    use closed_form::{c2, h, q};
    for &x in &[
        0.6f64, 0.9, 0.999_999, 1.0, 1.000_001, 1.5, 3.0, 10.0, 1e3, 1e5,
    ] {
        let want = (x - x.sin()) / (x * x * x);
        assert!(
            (h(x) - want).abs() <= 2e-14 * want,
            "h({x}) = {} vs {want}",
            h(x)
        );
    }
    for &x in &[1.2f64, 1.9, 1.999_999, 2.0, 2.000_001, 3.0, 10.0, 1e3] {
        let want = (x.cos() - 1.0 + 0.5 * x * x) / x.powi(4);
        assert!(
            (q(x) - want).abs() <= 2e-14 * want,
            "q({x}) = {} vs {want}",
            q(x)
        );
    }
    for &x in &[1e-3f64, 0.5, 3.0, 1e3] {
        let want = (1.0 - x.cos()) / (x * x);
        assert!((c2(x) - want).abs() <= 1e-9 * want, "c2({x})");
    }
    assert_eq!(h(0.0), 1.0 / 6.0);
    assert_eq!(q(0.0), 1.0 / 24.0);
    assert_eq!(c2(0.0), 0.5);
    // Tiny x: the series' leading terms, where the definitions would be all rounding.
    assert!((h(1e-6) - (1.0 / 6.0 - 1e-12 / 120.0)).abs() < 1e-18);
    assert!((q(1e-6) - (1.0 / 24.0 - 1e-12 / 720.0)).abs() < 1e-18);
}
