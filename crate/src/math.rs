//! The elementary functions the library uses, from one implementation on
//! every target: the `libm` crate, a Rust port of musl's. std's f64
//! methods call the platform's C library natively (glibc's, whose last bit
//! differs from musl's now and then) and a port of musl's in WASM, so the
//! CLI and the page would print different last digits for the same seed.
//! Through here they give the same bits. `sqrt`, `abs`, `floor` and the
//! like are exact IEEE operations everywhere and stay std's; the matrix
//! exponential is nalgebra's (plain arithmetic). `clippy.toml` refuses
//! std's versions in the library.

/// sin x and cos x (x in rad).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

/// The angle of (x, y) from the x axis, in (−π, π].
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// eˣ − 1, accurate for small x.
#[inline]
pub fn exp_m1(x: f64) -> f64 {
    libm::expm1(x)
}

/// The natural logarithm.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

#[inline]
pub fn log10(x: f64) -> f64 {
    libm::log10(x)
}

/// xʸ.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// √(x² + y²) without overflow.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// The complementary error function, erfc x = 1 − erf x, accurate in the
/// tails.
#[inline]
pub fn erfc(x: f64) -> f64 {
    libm::erfc(x)
}

/// arcsin x (rad), x in [−1, 1].
#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// x rounded to `digits` significant digits (0, ±∞ and NaN as they are).
pub fn round_significant(x: f64, digits: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let e = 10f64.powi(digits - 1 - log10(x.abs()).floor() as i32);
    (x * e).round() / e
}
