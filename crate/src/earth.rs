//! The constants of the Earth that the models and the edges share, SI:
//! standard gravity (m/s², the unit conversions at the edges and the
//! presets' specific force), and the rotation rate (rad/s) and mean radius
//! (m) the INS model takes unless the input gives its own.

/// Standard gravity g₀ (m/s²).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// The Earth's rotation rate Ω (rad/s, sidereal).
pub const EARTH_RATE: f64 = 7.292115e-5;

/// The Earth's mean radius R (m).
pub const EARTH_RADIUS: f64 = 6_371_000.0;
