//! The one palette: every chart's colours, named by what they show
//! (Dark2, colour-blind safe; fixed platform warm, rotating cool). A colour
//! may serve two roles only in charts that never show both.

use plotters::style::RGBColor;

/// The fixed platform: its x axis, and the fixed platform wherever one line stands for it.
pub const FIXED: RGBColor = RGBColor(0xd9, 0x5f, 0x02);
/// The fixed platform's z axis.
pub const FIXED_Z: RGBColor = RGBColor(0xa6, 0x76, 0x1d);
/// The rotating platform: its x axis, and the rotating platform wherever one line stands for it.
pub const ROTATING: RGBColor = RGBColor(0x1b, 0x9e, 0x77);
/// The rotating platform's z axis.
pub const ROTATING_Z: RGBColor = RGBColor(0x75, 0x70, 0xb3);
/// A closed form drawn beside a simulation.
pub const CLOSED_FORM: RGBColor = RGBColor(0x33, 0x33, 0x33);
/// A Monte Carlo 5 % / 95 % band.
pub const BAND: RGBColor = RGBColor(0xe6, 0xab, 0x02);
/// The analytic 1σ envelope of the noise.
pub const ENVELOPE: RGBColor = RGBColor(0xe7, 0x29, 0x8a);
/// The error sources, where a chart splits the total by them.
pub const BIAS: RGBColor = RGBColor(0xe7, 0x29, 0x8a);
pub const SCALE_FACTOR: RGBColor = RGBColor(0x66, 0xa6, 0x1e);
pub const MISALIGNMENT: RGBColor = RGBColor(0xe6, 0xab, 0x02);
pub const ANGLE_ERROR: RGBColor = RGBColor(0x66, 0x66, 0x66);
/// A budget's line, in every chart that draws one.
pub const BUDGET: RGBColor = RGBColor(0xd6, 0x27, 0x28);
/// A marked answer (ω*, T*): black at 60 %.
pub const MARKER: RGBColor = RGBColor(0x00, 0x00, 0x00);
/// Grid lines: minor, major; a legend box's border.
pub const GRID_LIGHT: RGBColor = RGBColor(0xee, 0xee, 0xee);
pub const GRID_BOLD: RGBColor = RGBColor(0xcc, 0xcc, 0xcc);
pub const LEGEND_BORDER: RGBColor = RGBColor(0x99, 0x99, 0x99);

/// The platform's colour on one axis (0 = x, 2 = z; y, never drawn beside
/// them, takes x's).
pub fn platform(rotating: bool, axis: usize) -> RGBColor {
    match (rotating, axis) {
        (true, 2) => ROTATING_Z,
        (true, _) => ROTATING,
        (false, 2) => FIXED_Z,
        (false, _) => FIXED,
    }
}

/// `#RRGGBB`, as SVG writes it.
pub fn hex(c: RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// The heat maps' colour for t ∈ [0, 1] (a viridis-like ramp: dark blue →
/// green → yellow).
pub fn ramp(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = t.clamp(0.0, 1.0) * 4.0;
    let i = (t.floor() as usize).min(3);
    let f = t - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |x: f64, y: f64| (x + (y - x) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}
