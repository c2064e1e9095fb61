//! The ready-made schemes (the page's list and `rotmod schemes`), each
//! with where its order comes from, and the retired ones old links name.
//! Rates in rad/s, angles in rad, times in s.

use super::{CycleFacts, Scheme, Step};
use crate::error::Error;
use crate::scheme::gimbal::Axis;

/// A preset as `rotmod schemes` lists it: the preset, its scheme as
/// `simulation.rotation` takes it, and its cycle's facts.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Listed {
    pub id: &'static str,
    pub label: &'static str,
    pub source: &'static str,
    pub rotation: Scheme,
    pub cycle: Option<CycleFacts>,
}

/// Every preset at rate `omega`, for `rotmod schemes`.
pub fn listing(omega: f64) -> Result<Vec<Listed>, Error> {
    presets(omega)
        .into_iter()
        .map(|p| {
            let cycle = p.scheme.profile()?.cycle_facts();
            Ok(Listed {
                id: p.id,
                label: p.label,
                source: p.source,
                rotation: p.scheme,
                cycle,
            })
        })
        .collect()
}

/// A ready-made scheme for the page's list and `rotmod schemes`: its id,
/// its name, where its order comes from, and the scheme itself at the
/// calculator's rate.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SchemePreset {
    pub id: &'static str,
    pub label: &'static str,
    pub source: &'static str,
    pub scheme: Scheme,
}

/// A preset no longer offered, for old links and inputs that name it: its
/// scheme opens as a custom one, with `note` saying why.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RetiredPreset {
    pub id: &'static str,
    pub label: &'static str,
    pub note: &'static str,
    pub scheme: Scheme,
}

/// A turn in the notation of the strapdown literature: a half turn about
/// the IMU's own vertical (`z`, rotmod's `y`) or its level `x`, signed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BodyTurn {
    Z(f64),
    X(f64),
}

/// Half turns given about the IMU's own axes (as PSINS writes them) as
/// rotmod's gimbal steps: an x turn is about the platform's own x, the
/// inner axis, either way; a z turn is about the outer axis, fixed to the
/// base, and the IMU's z points down while the inner gimbal is at π, so
/// there a body z+ is an outer y−.
pub fn from_body(turns: &[BodyTurn]) -> Vec<(Axis, f64)> {
    let mut flipped = false;
    turns
        .iter()
        .map(|t| match *t {
            BodyTurn::X(sign) => {
                flipped = !flipped;
                (Axis::X, sign)
            }
            BodyTurn::Z(sign) => (Axis::Y, if flipped { -sign } else { sign }),
        })
        .collect()
}

/// The 8-position order of PSINS `demos/test_RSINS_2_axis.m`, its rows 1–8.
fn psins_eight() -> Vec<BodyTurn> {
    use BodyTurn::{X, Z};
    vec![
        Z(1.0),
        X(-1.0),
        Z(1.0),
        X(-1.0),
        X(-1.0),
        Z(1.0),
        X(-1.0),
        Z(1.0),
    ]
}

/// The 16-position order, PSINS `demos/test_RSINS_2_axis.m` rows 1–16:
/// the eight, then the eight with every sign reversed.
fn psins_sixteen() -> Vec<BodyTurn> {
    let eight = psins_eight();
    let reversed = eight.iter().map(|t| match *t {
        BodyTurn::Z(s) => BodyTurn::Z(-s),
        BodyTurn::X(s) => BodyTurn::X(-s),
    });
    eight.iter().copied().chain(reversed).collect()
}

/// The improved 16-position order of the same demo: rows 9–16 taken in
/// the order 10, 9, 12, 11, 14, 13, 16, 15.
fn psins_sixteen_improved() -> Vec<BodyTurn> {
    let rows = psins_sixteen();
    let mut out = rows[..8].to_vec();
    out.extend([10, 9, 12, 11, 14, 13, 16, 15].iter().map(|&r| rows[r - 1]));
    out
}

/// The preset schemes at rate `omega` (rad/s; the reversing scheme turns
/// at 0.63 rad/s when `omega` is 0). The indexed ones dwell 30 s and move
/// in 4 s; the dual-axis ones turn each half turn in 4 s and dwell 30 s.
pub fn presets(omega: f64) -> Vec<SchemePreset> {
    use std::f64::consts::PI;
    let indexed = |angles: Vec<f64>| Scheme::Indexed {
        angles,
        dwell: 30.0,
        transition: Some(4.0),
        acceleration: None,
    };
    let reversing_rate = if omega == 0.0 { 0.63 } else { omega.abs() };
    vec![
        SchemePreset {
            id: "continuous",
            label: "Continuous at the calculator’s ω",
            source: "one way about the vertical, at the calculator's rate",
            scheme: Scheme::Continuous {
                rate: omega,
                acceleration: None,
            },
        },
        SchemePreset {
            id: "reversing",
            label: "Reversing: 1 turn each way",
            source: "one turn at +ω, one at −ω, about the vertical",
            scheme: Scheme::Reversing {
                rate: reversing_rate,
                turns: 1.0,
                acceleration: None,
            },
        },
        SchemePreset {
            id: "two",
            label: "Two-position 0°/180° (back and forth)",
            source: "indexed about the vertical, 30 s dwells, 4 s moves",
            scheme: indexed(vec![0.0, PI]),
        },
        SchemePreset {
            id: "two_balanced",
            label: "Two-position 0°/180°/360°/180°",
            source: "indexed about the vertical, every move paired with its opposite",
            scheme: indexed(vec![0.0, PI, 2.0 * PI, PI]),
        },
        SchemePreset {
            id: "four",
            label: "Four-position 0°/180°/90°/270°",
            source: "indexed about the vertical, 30 s dwells, 4 s moves",
            scheme: indexed(vec![0.0, PI, 0.5 * PI, 1.5 * PI]),
        },
        SchemePreset {
            id: "dual8",
            label: "Dual-axis 8-position (PSINS)",
            source: concat!(
                "PSINS toolbox (Yan Gongmin, Northwestern Polytechnical University), demos/test_RSINS_2_axis.m, ",
                "rows 1–8, about the IMU's axes: z+ x− z+ x− x− z+ x− z+"
            ),
            scheme: dual(&from_body(&psins_eight())),
        },
        SchemePreset {
            id: "dual16",
            label: "Dual-axis 16-position (Yuan et al. 2012)",
            source: concat!(
                "the 16-position order (Yuan et al., 2012) as PSINS toolbox demos/test_RSINS_2_axis.m lists it, ",
                "rows 1–16: z+ x− z+ x− x− z+ x− z+ z− x+ z− x+ x+ z− x+ z−"
            ),
            scheme: dual(&from_body(&psins_sixteen())),
        },
        SchemePreset {
            id: "dual16i",
            label: "Dual-axis improved 16-position (PSINS)",
            source: concat!(
                "PSINS toolbox, demos/test_RSINS_2_axis.m, the improved 16-position order (rows 9–16 as ",
                "10, 9, 12, 11, 14, 13, 16, 15): z+ x− z+ x− x− z+ x− z+ x+ z− x+ z− z− x+ z− x+"
            ),
            scheme: dual(&from_body(&psins_sixteen_improved())),
        },
        SchemePreset {
            id: "fixed",
            label: "Fixed",
            source: "the platform does not turn",
            scheme: Scheme::Fixed,
        },
    ]
}

/// The presets no longer offered: rotmod's own dual-axis orders, which
/// the literature's beat on the gyros' non-orthogonality and scale
/// factors (docs/ins.md, the dual-axis schemes).
pub fn retired_presets() -> Vec<RetiredPreset> {
    use Axis::{X, Y};
    let eight = [
        (X, 1.0),
        (Y, 1.0),
        (X, 1.0),
        (Y, 1.0),
        (X, -1.0),
        (Y, -1.0),
        (X, -1.0),
        (Y, -1.0),
    ];
    let swapped = eight.iter().map(|&(axis, sign)| {
        let other = if axis == Y { X } else { Y };
        (other, sign)
    });
    let sixteen: Vec<_> = eight.iter().copied().chain(swapped).collect();
    vec![
        RetiredPreset {
            id: "eight",
            label: "Dual-axis 8-position (x and y, 180° each)",
            note: "an order of rotmod's own (x+ y+ x+ y+ x− y− x− y−), no longer offered: it leaves what the gyros' non-orthogonality makes of the turns; the literature's 8-position (dual8) cancels it",
            scheme: dual(&eight),
        },
        RetiredPreset {
            id: "sixteen",
            label: "Dual-axis 16-position (x and y, 180° each)",
            note: "an order of rotmod's own (its 8-position, then again with the axes swapped), no longer offered: the literature's orders (dual8, dual16, dual16i) do better on the gyros' scale factors and non-orthogonality",
            scheme: dual(&sixteen),
        },
    ]
}

/// The scheme a preset id names at rate `omega`; a retired id gives its
/// old sequence. The error names `path` and the ids allowed.
pub fn preset(path: &str, id: &str, omega: f64) -> Result<Scheme, Error> {
    if let Some(p) = presets(omega).into_iter().find(|p| p.id == id) {
        return Ok(p.scheme);
    }
    if let Some(p) = retired_presets().into_iter().find(|p| p.id == id) {
        return Ok(p.scheme);
    }
    let ids: Vec<&str> = presets(omega).iter().map(|p| p.id).collect();
    Err(Error::field(
        path,
        format!(
            "\"{}\" is not a preset; allowed: {}",
            crate::error::printable(id, 40),
            ids.join(", ")
        ),
    ))
}

/// A dual-axis preset: each half turn in 4 s at a constant rate, then a
/// 30 s dwell (as the indexed presets).
fn dual(turns: &[(Axis, f64)]) -> Scheme {
    Scheme::Sequence {
        steps: turns
            .iter()
            .map(|&(axis, sign)| Step {
                axis,
                angle: sign * std::f64::consts::PI,
                rate: None,
                duration: Some(4.0),
                dwell: 30.0,
            })
            .collect(),
        acceleration: None,
    }
}
