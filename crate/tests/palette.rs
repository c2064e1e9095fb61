//! The colour check itself: CIEDE2000 against Sharma, Wu & Dalal's
//! published test pairs, the simulated deficiencies against what they
//! must do, and the check failing on a pair of the palette it replaced.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::colour::{assert_distinct, closest, difference, seen, READERS};
use palette::white_point::D65;
use palette::Lab;
use plotters::style::RGBColor;
use rotmod::chart::legend::{Entry, Stroke};

/// Pairs 1, 7, 17 and 25 of Sharma, Wu & Dalal (2005), Table 1: L*a*b*
/// of each sample and ΔE00 to four decimals.
#[test]
fn ciede2000_is_the_published_test_data() {
    let pairs = [
        ((50.0, 2.6772, -79.7751), (50.0, 0.0, -82.7485), 2.0425),
        ((50.0, 0.0, 0.0), (50.0, -1.0, 2.0), 2.3669),
        ((50.0, 2.5, 0.0), (56.0, -27.0, -3.0), 31.9030),
        (
            (60.2574, -34.0099, 36.2677),
            (60.4626, -34.1751, 39.4387),
            1.2644,
        ),
    ];
    for (a, b, want) in pairs {
        let d = difference(Lab::<D65, f64>::new(a.0, a.1, a.2), Lab::new(b.0, b.1, b.2));
        assert!((d - want).abs() < 5e-5, "{a:?} {b:?}: {d} against {want}");
    }
}

/// Greys stay grey for every reader (each matrix's rows sum to one); red
/// and green, far apart in normal vision, come close under protanopia and
/// deuteranopia, while blue and yellow stay apart.
#[test]
fn the_simulated_deficiencies_confuse_red_and_green_only() {
    for (name, m) in &READERS {
        for row in m {
            assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-3, "{name}");
        }
        let g = seen((128, 128, 128), m);
        assert!(
            g.a.abs() < 1.0 && g.b.abs() < 1.0,
            "{name}: grey seen as {g:?}"
        );
    }
    let d = |a, b, m| difference(seen(a, m), seen(b, m));
    let (red, green, blue, yellow) = ((200, 40, 40), (40, 160, 40), (30, 60, 220), (230, 210, 40));
    assert!(d(red, green, &READERS[0].1) > 50.0);
    for (name, m) in &READERS[1..] {
        assert!(
            d(red, green, m) < 0.4 * d(red, green, &READERS[0].1),
            "{name}"
        );
        assert!(d(blue, yellow, m) > 40.0, "{name}");
    }
}

/// The palette before: its fixed platform's x and z axes, both solid,
/// differ by about 2 for a reader with deuteranopia — the check fails
/// on them, and a dash between them is what it allows.
#[test]
fn the_check_fails_on_the_old_palettes_fixed_axes() {
    let entry = |label: &str, color, stroke| Entry {
        label: label.into(),
        color,
        stroke,
    };
    let old = [
        entry("fixed x", RGBColor(0xd9, 0x5f, 0x02), Stroke::Solid),
        entry("fixed z", RGBColor(0xa6, 0x76, 0x1d), Stroke::Solid),
    ];
    let (d, _, _, _) = closest(&old).unwrap();
    assert!(d < 5.0, "{d}");
    assert!(std::panic::catch_unwind(|| assert_distinct("old", &old)).is_err());
    let dashed = [
        old[0].clone(),
        Entry {
            stroke: Stroke::Dashed,
            ..old[1].clone()
        },
    ];
    assert_distinct("dashed", &dashed);
}
