//! Zero to rounding (models::open_loop::rounding): at whole turns the modulated terms
//! cancel, and what the closed form leaves is rounding, reported as such
//! — never as a result, nor as the divisor of an improvement factor.
#![cfg(not(target_arch = "wasm32"))]
mod common;

use common::quadrature;
use nalgebra::Vector3;
use rotmod::Scenario;
use rotmod::{models::open_loop::rounding, presets};

/// ADIS16488A, 1 h at 10 °/s: exactly 100 turns.
fn adis_whole_turns(duration: f64) -> Scenario {
    let base = Scenario {
        omega: 10.0f64.to_radians(),
        duration,
        ..Scenario::table2()
    };
    presets::find("adis16488").unwrap().sensor_on(&base)
}

#[test]
fn at_whole_turns_the_rotating_velocity_is_zero_to_rounding() {
    let s = adis_whole_turns(3600.0);
    let p = rotmod::predict(&s);
    assert!(p.whole_turns);
    let zero = |key: &str| p.zero_to_rounding.iter().any(|k| k == key);
    // The horizontal velocity left at T is rounding: the quadrature, a
    // separate computation, finds it as small, and far below the scale.
    let scale = rounding::Scale::of(&s, None, s.duration);
    let q = quadrature(&s, s.duration);
    for (axis, i) in [("x", 0), ("z", 2)] {
        assert!(
            zero(&format!("rotating.velocity.{axis}")),
            "{:?}",
            p.zero_to_rounding
        );
        assert!(zero(&format!("by_source.rotating.bias.velocity.{axis}")));
        assert!(p.rotating.velocity[i].abs() <= 1e-12 * scale.velocity[i]);
        assert!(
            q.velocity[i].abs() <= 1e-11 * scale.velocity[i],
            "{}",
            q.velocity[i]
        );
        // Kept as computed: the number is not replaced by 0.
        assert!(!zero(&format!("fixed.velocity.{axis}")));
        assert!(!zero(&format!("rotating.position.{axis}")));
    }
    // The vertical channel is never modulated: a result, not rounding.
    assert!(!zero("rotating.velocity.y"));
    // No factor from a zero; the one on the peak is there, and is what it says.
    assert_eq!(p.improvement.velocity, None);
    let peak = p.max_abs.velocity.x.max(p.max_abs.velocity.z);
    let fixed = p.fixed.velocity.x.abs().max(p.fixed.velocity.z.abs());
    assert_eq!(p.improvement.peak_velocity, Some(fixed / peak));
    assert!(p.improvement.position.is_some());
}

#[test]
fn off_whole_turns_nothing_is_flagged_and_small_real_values_stay() {
    let s = adis_whole_turns(3601.0);
    let p = rotmod::predict(&s);
    assert!(!p.whole_turns);
    assert!(
        !p.zero_to_rounding
            .iter()
            .any(|k| k.starts_with("rotating.")),
        "{:?}",
        p.zero_to_rounding
    );
    assert!(p.improvement.velocity.is_some());
    // A tiny bias beside a large scale factor: its own share is judged on
    // its own scale, so a real 1e-9 m/s² is not called rounding.
    let tiny = Scenario {
        bias: Vector3::new(1e-9, 0.0, 0.0),
        scale_factor: Vector3::new(1e-2, 1e-2, 1e-2),
        ..Scenario::table2()
    };
    let p = rotmod::predict(&tiny);
    assert!(p.by_source.rotating.bias.velocity.x.abs() > 1e-11);
    assert!(!p
        .zero_to_rounding
        .iter()
        .any(|k| k == "by_source.rotating.bias.velocity.x"));
    // A source that is absent is exactly 0: that needs no word.
    assert_eq!(p.by_source.rotating.misalignment.position.x, 0.0);
    assert!(p.zero_to_rounding.is_empty(), "{:?}", p.zero_to_rounding);
}
