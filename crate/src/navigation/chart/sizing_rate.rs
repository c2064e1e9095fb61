//! The error at T against the rotation rate (log axes), the total and each
//! error source beside it: where the modulated bias (falling as 1/ω) gives
//! way to what rotation leaves of scale factor, non-orthogonality and the
//! angle error; the fixed platform, the budget and ω* marked. With `ins`,
//! the INS model's sources: the accelerometers' bias falling with the rate
//! while the rotation-axis gyro's scale factor grows with it, and the
//! Schuler frequency ω_s = 2π/T_s marked, where turning resonates. Rates from
//! 10⁻⁴ of the requirement's cap up to it, in rad/s; errors in m.

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Deserialize;

use crate::chart::axes::significant;
use crate::chart::xy::{draw_xy, Guide, XyChart, XyLine};
use crate::chart::{palette, to_svg};
use crate::error::Error;
use crate::models::ins::Ins;
use crate::models::open_loop::closed_form;
use crate::nav::Horizontal;
use crate::navigation::sweep::{sources_over_rate, SweepAxis, MAX_SWEEP_RATE};
use crate::scenario::Scenario;
use crate::sizing::Requirement;

/// An answer to mark on the chart's x axis (ω* here, T* on the time chart),
/// and on the rate chart the band of rates that meets the budget, its
/// ends marked (rad/s; the time chart has none), SI.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MarkerOptions {
    #[serde(default)]
    pub marker: Option<f64>,
    #[serde(default)]
    pub band: Option<[f64; 2]>,
    #[serde(default = "crate::chart::unit_scale")]
    pub scale: f64,
}

/// Rates on the chart.
const POINTS: usize = 600;

/// What the chart draws: its lines or bars, title and axes (the tests read it).
pub fn spec(
    s: &Scenario,
    req: &Requirement,
    opts: &MarkerOptions,
    ins: Option<&Ins>,
) -> Result<XyChart, Error> {
    let cap = req.max_rate;
    let w0 = (cap * 1e-4).max(1e-6);
    let axis = SweepAxis::new(
        "requirement.max_rate",
        w0,
        cap,
        POINTS,
        true,
        MAX_SWEEP_RATE,
    )?;
    let (ws, sources, fixed) = match ins {
        Some(i) => ins_sources(s, i, &axis),
        None => {
            let rate = sources_over_rate(s, &axis);
            let p = rate.position;
            let fixed =
                Horizontal::of(&closed_form::by_source_with(s, 0.0, s.duration).total()).position;
            (
                rate.omega.iter().map(|w| w.abs()).collect(),
                vec![
                    (p.bias, "bias", palette::BIAS, false),
                    (p.scale_factor, "scale factor", palette::SCALE_FACTOR, false),
                    (
                        p.misalignment,
                        "non-orthogonality",
                        palette::MISALIGNMENT,
                        false,
                    ),
                    (p.angle_error, "angle error", palette::ANGLE_ERROR, false),
                    (p.total, "rotating, all sources", palette::ROTATING, false),
                ],
                fixed,
            )
        }
    };
    // The parts first, the total over them, the fixed platform last.
    let mut lines: Vec<XyLine> = sources
        .into_iter()
        .filter(|(y, _, _, _)| y.iter().any(|&v| v > 0.0))
        .map(|(y, label, color, dashed)| XyLine {
            label: label.into(),
            color: palette::hex(color),
            dashed,
            x: ws.clone(),
            y,
        })
        .collect();
    lines.push(XyLine {
        label: "fixed".into(),
        color: palette::hex(palette::FIXED),
        dashed: false,
        x: vec![w0, cap],
        y: vec![fixed, fixed],
    });
    Ok(XyChart {
        title: "Position error at T against rotation rate".into(),
        x_desc: "ω (rad/s)".into(),
        y_desc: "|S|ₕ at T (m)".into(),
        x_log: true,
        lines,
        budget: req.position,
        marker: opts.marker.map(f64::abs).filter(|&m| m > 0.0),
        marker_label: opts
            .marker
            .map(|m| format!("ω* = {} rad/s", significant(m.abs(), 3))),
        guides: band_guides(opts.band)
            .into_iter()
            .chain(ins.map(|i| {
                let ws = std::f64::consts::TAU
                    / crate::models::ins::Dynamics::new(s, i).schuler_period();
                Guide {
                    x: ws,
                    label: format!("ω_s = {} rad/s: Schuler resonance", significant(ws, 3)),
                }
            }))
            .collect(),
        scale: opts.scale,
    })
}

/// The band's ends as guides, named as the sizing's answer (it is judged
/// on its own criterion, the peaks over [0, T] on the INS model, where the
/// lines are at T; a band reaching the chart's end has that end off the
/// chart, where the drawing leaves it out).
fn band_guides(band: Option<[f64; 2]>) -> Vec<Guide> {
    let Some([lo, hi]) = band.filter(|[lo, hi]| lo.is_finite() && hi.is_finite() && lo <= hi)
    else {
        return Vec::new();
    };
    vec![
        Guide {
            x: lo,
            label: format!(
                "band from {} rad/s (the sizing’s answer)",
                significant(lo, 3)
            ),
        },
        Guide {
            x: hi,
            label: format!("band to {} rad/s", significant(hi, 3)),
        },
    ]
}

/// The INS model's position error at T per rate, each source (coloured by
/// its kind of error; the accelerometers' dashed beside the gyros' solid)
/// and the total, and the fixed platform's.
type SourceLines = Vec<(Vec<f64>, &'static str, RGBColor, bool)>;

fn ins_sources(s: &Scenario, i: &Ins, axis: &SweepAxis) -> (Vec<f64>, SourceLines, f64) {
    use crate::models::ins::{Dynamics, InsNav, InsSource};
    let sense = if s.omega < 0.0 { -1.0 } else { 1.0 };
    let d = Dynamics::new(s, i);
    let full = Scenario {
        model: crate::scenario::Model::Complete,
        ..s.clone()
    };
    let at = |w: f64, src: Option<InsSource>| InsNav::of(&d.at_t(&full, w, src)).horizontal;
    use palette::{ANGLE_ERROR, BIAS, MISALIGNMENT, ROTATING, SCALE_FACTOR};
    let sources: [(Option<InsSource>, &str, RGBColor, bool); 8] = [
        (
            Some(InsSource::AccelerometerBias),
            "accelerometer bias",
            BIAS,
            true,
        ),
        (
            Some(InsSource::AccelerometerScaleFactor),
            "accelerometer scale factor",
            SCALE_FACTOR,
            true,
        ),
        (
            Some(InsSource::AccelerometerMisalignment),
            "accelerometer non-orthogonality",
            MISALIGNMENT,
            true,
        ),
        (Some(InsSource::GyroBias), "gyro bias", BIAS, false),
        (
            Some(InsSource::GyroScaleFactor),
            "gyro scale factor",
            SCALE_FACTOR,
            false,
        ),
        (
            Some(InsSource::GyroMisalignment),
            "gyro non-orthogonality",
            MISALIGNMENT,
            false,
        ),
        (
            Some(InsSource::AngleError),
            "angle error",
            ANGLE_ERROR,
            false,
        ),
        (None, "rotating, all sources", ROTATING, false),
    ];
    let lines = sources
        .iter()
        .map(|&(src, label, color, dashed)| {
            (
                axis.values.iter().map(|&w| at(sense * w, src)).collect(),
                label,
                color,
                dashed,
            )
        })
        .collect();
    (axis.values.clone(), lines, at(0.0, None))
}

pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Scenario,
    req: &Requirement,
    opts: &MarkerOptions,
    ins: Option<&Ins>,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    draw_xy(root, &spec(s, req, opts, ins)?)
}

pub fn svg(
    s: &Scenario,
    req: &Requirement,
    opts: &MarkerOptions,
    ins: Option<&Ins>,
    width: u32,
    height: u32,
) -> Result<String, Error> {
    let c = spec(s, req, opts, ins)?;
    to_svg(width, height, |root| draw_xy(root, &c))
}
