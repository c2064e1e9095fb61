//! Axis units and tick labels shared by every chart: time in s, min or h;
//! position in m or km; log-axis ticks as short numbers. Values arrive in
//! SI; only the axes scale them, for display.

/// The display unit of a time axis reaching `duration` (s): its length in
/// seconds and its name. s below 2 min, min below 3 h, then h.
pub fn time_unit(duration: f64) -> (f64, &'static str) {
    let u = TIME_UNITS
        .iter()
        .rev()
        .find(|u| duration >= u.from)
        .unwrap_or(&TIME_UNITS[0]);
    (u.seconds, u.name)
}

/// A display unit of time and the magnitude (s) from which it is used.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TimeUnit {
    pub name: &'static str,
    pub seconds: f64,
    pub from: f64,
}

/// The one rule for showing a time, on the charts' axes and in the page's
/// text (the facade's `timeUnits()`): s below 2 min, min below 3 h, then h.
pub const TIME_UNITS: [TimeUnit; 3] = [
    TimeUnit {
        name: "s",
        seconds: 1.0,
        from: 0.0,
    },
    TimeUnit {
        name: "min",
        seconds: 60.0,
        from: 120.0,
    },
    TimeUnit {
        name: "h",
        seconds: 3600.0,
        from: 3.0 * 3600.0,
    },
];

/// The display unit of a position axis whose largest magnitude is `peak`
/// (m): its scale from metres and the axis label.
pub fn position_unit(peak: f64) -> (f64, &'static str) {
    if peak >= 1e3 {
        (1e-3, "S (km)")
    } else {
        (1.0, "S (m)")
    }
}

/// A display unit of angle and the magnitude (rad) from which it is used.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct AngleUnit {
    pub name: &'static str,
    pub radians: f64,
    pub from: f64,
}

const DEGREE: f64 = std::f64::consts::PI / 180.0;

/// The one rule for showing an attitude error, on the INS charts' axes and
/// in the page's text (the facade's `angleUnits()`): arcsec below 1
/// arcmin, arcmin below 1°, then degrees.
pub const ANGLE_UNITS: [AngleUnit; 3] = [
    AngleUnit {
        name: "arcsec",
        radians: DEGREE / 3600.0,
        from: 0.0,
    },
    AngleUnit {
        name: "arcmin",
        radians: DEGREE / 60.0,
        from: DEGREE / 60.0,
    },
    AngleUnit {
        name: "°",
        radians: DEGREE,
        from: DEGREE,
    },
];

/// The display unit of an angle axis whose largest magnitude is `peak`
/// (rad): the scale from radians to it, and its name.
pub fn angle_unit(peak: f64) -> (f64, &'static str) {
    let u = ANGLE_UNITS
        .iter()
        .rev()
        .find(|u| peak >= u.from)
        .unwrap_or(&ANGLE_UNITS[0]);
    (1.0 / u.radians, u.name)
}

/// A tick label for a log axis: 1e5 style beyond [1e-3, 1e4), else the
/// number with at most four significant digits and no trailing zeros.
pub fn log_tick(v: &f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e4).contains(&a) {
        let exp = crate::math::log10(a).floor();
        let m = v / crate::math::powf(10f64, exp);
        let m = format!("{m:.2}");
        let m = m.trim_end_matches('0').trim_end_matches('.');
        format!("{m}e{exp}")
    } else {
        let digits = (3 - crate::math::log10(a).floor() as i32).max(0) as usize;
        let t = format!("{v:.digits$}");
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    }
}

/// A tick label on a linear axis `span` long (about ten ticks): the
/// value with as many decimals as the tick step needs, trailing zeros
/// dropped (0, 15, 30, 45; 2.5, 5, 7.5), never "-0".
pub fn round_tick(v: f64, span: f64) -> String {
    if !(v.is_finite() && span.is_finite() && span > 0.0) {
        return format!("{v}");
    }
    let a = v.abs();
    if a != 0.0 && !(1e-4..1e9).contains(&a) && a > span {
        return log_tick(&v);
    }
    let decimals = (1.0 - crate::math::log10(span / 10.0).floor()).clamp(0.0, 15.0) as usize;
    let t = format!("{v:.decimals$}");
    let t = if t.contains('.') {
        t.trim_end_matches('0').trim_end_matches('.')
    } else {
        t.as_str()
    };
    if t == "-0" {
        "0".into()
    } else {
        t.to_string()
    }
}

/// The finite range of `values` (the positive ones on a log axis), or a
/// unit range when there is none.
pub fn range_of<'a>(values: impl Iterator<Item = &'a f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && (!log || **v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return if log { (1e-3, 1.0) } else { (0.0, 1.0) };
    }
    if hi <= lo {
        return if log {
            (lo / 2.0, hi * 2.0)
        } else {
            (lo - 1.0, hi + 1.0)
        };
    }
    (lo, hi)
}

/// `x` to `digits` significant digits, trailing zeros dropped (0.63, 1.26,
/// 10.5), in exponent form outside [1e-3, 1e7): how legends write a rate.
pub fn significant(x: f64, digits: usize) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if !(1e-3..1e7).contains(&a) {
        return format!("{x:.*e}", digits.saturating_sub(1));
    }
    let decimals = (digits as i32 - 1 - crate::math::log10(a).floor() as i32).max(0) as usize;
    let t = format!("{x:.decimals$}");
    if t.contains('.') {
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        t
    }
}
