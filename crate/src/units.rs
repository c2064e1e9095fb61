//! The units rotmod reads at its edges — the page's fields, a datasheet's
//! figures — each kind's units with their factor to SI
//! (value_SI = value × `si`), and the reading of a figure such as
//! "0.06 m/s/√h". Inside, everything is SI; this is the one table of
//! conversions (the page checks its own against it).

use serde::Serialize;

use crate::earth::STANDARD_GRAVITY as G0;
use crate::error::{printable, Error};

/// One unit: its id (ASCII, as links keep it), its label (as shown) and
/// its factor to SI.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Unit {
    pub id: &'static str,
    pub label: &'static str,
    pub si: f64,
}

const fn u(id: &'static str, label: &'static str, si: f64) -> Unit {
    Unit { id, label, si }
}

const DEG: f64 = std::f64::consts::PI / 180.0;

/// Every kind of quantity a field or a figure can be, with its units; the
/// first of each is SI itself.
pub const KINDS: [(&str, &[Unit]); 12] = [
    (
        "acceleration",
        &[
            u("m/s2", "m/s²", 1.0),
            u("mg", "mg", 1e-3 * G0),
            u("ug", "µg", 1e-6 * G0),
            u("g", "g", G0),
        ],
    ),
    (
        "ratio",
        &[u("1", "—", 1.0), u("ppm", "ppm", 1e-6), u("%", "%", 1e-2)],
    ),
    (
        "angle",
        &[
            u("rad", "rad", 1.0),
            u("mrad", "mrad", 1e-3),
            u("deg", "deg", DEG),
            u("arcsec", "arcsec", std::f64::consts::PI / 648_000.0),
        ],
    ),
    (
        "rate",
        &[
            u("rad/s", "rad/s", 1.0),
            u("deg/s", "°/s", DEG),
            u("rpm", "rpm", 2.0 * std::f64::consts::PI / 60.0),
        ],
    ),
    // Gyro errors and the Earth rate: small angular rates.
    (
        "drift",
        &[
            u("rad/s", "rad/s", 1.0),
            u("deg/h", "°/h", DEG / 3600.0),
            u("deg/s", "°/s", DEG),
            u("urad/s", "µrad/s", 1e-6),
        ],
    ),
    (
        "time",
        &[u("s", "s", 1.0), u("min", "min", 60.0), u("h", "h", 3600.0)],
    ),
    // Error budgets.
    (
        "distance",
        &[
            u("m", "m", 1.0),
            u("km", "km", 1e3),
            u("nmi", "nmi", 1852.0),
        ],
    ),
    (
        "speed",
        &[
            u("m/s", "m/s", 1.0),
            u("km/h", "km/h", 1.0 / 3.6),
            u("kn", "kn", 1852.0 / 3600.0),
        ],
    ),
    // White-noise density (velocity random walk): m/s/√s = m/s²/√Hz.
    (
        "density",
        &[
            u("m/s/rts", "m/s/√s", 1.0),
            u("m/s/rth", "m/s/√h", 1.0 / 60.0),
            u("ug/rtHz", "µg/√Hz", 1e-6 * G0),
            u("ft/s/rth", "ft/s/√h", 0.3048 / 60.0),
        ],
    ),
    // Gyro angle random walk (white rate noise): rad/√s = rad/s/√Hz.
    (
        "arw",
        &[
            u("rad/rts", "rad/√s", 1.0),
            u("deg/rth", "°/√h", DEG / 60.0),
            u("deg/s/rtHz", "°/s/√Hz", DEG),
        ],
    ),
    // Gyro rate random walk: the density of the drift's driving white noise.
    (
        "rrw",
        &[
            u("rad/s/rts", "rad/s/√s", 1.0),
            u("deg/h/rth", "°/h/√h", DEG / 3600.0 / 60.0),
        ],
    ),
    // Bias random walk: the density of the bias's driving white noise.
    (
        "walk",
        &[
            u("m/s2/rts", "m/s²/√s", 1.0),
            u("ug/rts", "µg/√s", 1e-6 * G0),
            u("m/s/h/rth", "m/s/h/√h", 1.0 / 216_000.0),
        ],
    ),
];

/// The units of `kind`, or `None` for a kind the table lacks.
pub fn of(kind: &str) -> Option<&'static [Unit]> {
    KINDS.iter().find(|(k, _)| *k == kind).map(|(_, u)| *u)
}

/// The unit of `kind` written `text`: its id or its label (µ written as
/// the micro sign or the Greek letter alike).
pub fn find(kind: &str, text: &str) -> Option<Unit> {
    let text = text.replace('μ', "µ");
    of(kind)?
        .iter()
        .find(|u| u.id == text || u.label == text)
        .copied()
}

/// The length of the plain decimal number `text` starts with (sign,
/// digits, a point, an exponent), 0 when it starts with none.
fn number_prefix(text: &str) -> usize {
    let b = text.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let digits = |i: &mut usize| {
        let start = *i;
        while *i < b.len() && b[*i].is_ascii_digit() {
            *i += 1;
        }
        *i - start
    };
    let mut n = digits(&mut i);
    if i < b.len() && b[i] == b'.' {
        i += 1;
        n += digits(&mut i);
    }
    if n == 0 {
        return 0;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        if digits(&mut j) > 0 {
            i = j;
        }
    }
    i
}

/// A figure of `kind` as a datasheet writes it — a number and a unit,
/// "0.06 m/s/√h" or "0.5 deg/h" — in SI; the error names `path`, what
/// was written and the units allowed.
pub fn figure(path: &str, kind: &str, text: &str) -> Result<f64, Error> {
    let units = of(kind).unwrap_or(&[]);
    let allowed = || units.iter().map(|u| u.label).collect::<Vec<_>>().join(", ");
    let t = text.trim();
    let n = number_prefix(t);
    let value: Option<f64> = t[..n].parse().ok();
    let unit = find(kind, t[n..].trim());
    match (value, unit) {
        (Some(v), Some(unit)) if v.is_finite() => Ok(v * unit.si),
        (Some(_), None) => Err(Error::field(
            path,
            format!(
                "\"{}\" has no unit this figure takes; allowed: a number and one of {}",
                printable(text, 40),
                allowed()
            ),
        )),
        _ => Err(Error::field(
            path,
            format!(
                "\"{}\" is not a number with a unit; allowed: a number and one of {} (as \"2 {}\")",
                printable(text, 40),
                allowed(),
                units.get(1).or(units.first()).map_or("", |u| u.label)
            ),
        )),
    }
}
