//! The horizontal position error against the mission time, rotating at the
//! scenario's rate beside the fixed platform, with the budget and T*
//! marked: from 0 to twice T (or past T*, if that is later); with `ins`
//! the INS model's exact response. Time in the display unit of its range;
//! errors in m.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::sizing_rate::MarkerOptions;
use crate::chart::axes::{significant, time_unit};
use crate::chart::xy::{draw_xy, XyChart, XyLine};
use crate::chart::{palette, to_svg};
use crate::error::Error;
use crate::models::ins::Ins;
use crate::models::open_loop::closed_form;
use crate::nav::Horizontal;
use crate::scenario::Scenario;
use crate::scheme::Profile;
use crate::sizing::Requirement;

/// Mission times on the chart.
const POINTS: usize = 600;

/// What the chart draws: its lines or bars, title and axes (the tests read it).
pub fn spec(s: &Scenario, req: &Requirement, opts: &MarkerOptions, ins: Option<&Ins>) -> XyChart {
    spec_on(s, req, opts, ins, None).expect("continuous rotation walks any mission")
}

/// [`spec`] with the rotating line on the INS model flying `rotating`
/// (continuous rotation at ω when `None`), exact at each time.
pub fn spec_on(
    s: &Scenario,
    req: &Requirement,
    opts: &MarkerOptions,
    ins: Option<&Ins>,
    rotating: Option<&Profile>,
) -> Result<XyChart, Error> {
    let t_end = (2.0 * s.duration)
        .max(opts.marker.unwrap_or(0.0) * 1.2)
        .min(crate::navigation::sweep::MAX_SWEEP_DURATION.max(s.duration));
    let (unit, name) = time_unit(t_end);
    let ts: Vec<f64> = (0..POINTS)
        .map(|i| {
            if i == POINTS - 1 {
                t_end
            } else {
                t_end * i as f64 / (POINTS - 1) as f64
            }
        })
        .collect();
    let at = |omega: f64| -> Vec<f64> {
        match ins {
            Some(i) => crate::models::ins::horizontal_at(s, i, omega, &ts, true)
                .iter()
                .map(|h| h.position)
                .collect(),
            None => ts
                .iter()
                .map(|&t| {
                    Horizontal::of(&closed_form::by_source_with(s, omega, t).total()).position
                })
                .collect(),
        }
    };
    let x: Vec<f64> = ts.iter().map(|t| t / unit).collect();
    let (label, along) = match (ins, rotating) {
        (Some(i), Some(p)) => (
            "rotating: the scheme sized".to_string(),
            crate::models::ins::sim::exact::exact(s, i, p, &ts)?
                .iter()
                .map(|x| crate::math::hypot(x[5], x[6]))
                .collect(),
        ),
        _ => (
            format!("rotating at {} rad/s", significant(s.omega.abs(), 3)),
            at(s.omega),
        ),
    };
    Ok(XyChart {
        title: "Position error against mission time".into(),
        x_desc: format!("T ({name})"),
        y_desc: "|S|ₕ (m)".into(),
        x_log: false,
        lines: vec![
            XyLine {
                label,
                color: palette::hex(palette::ROTATING),
                dashed: false,
                x: x.clone(),
                y: along,
            },
            XyLine {
                label: "fixed".into(),
                color: palette::hex(palette::FIXED),
                dashed: false,
                x,
                y: at(0.0),
            },
        ],
        budget: req.position,
        marker: opts.marker.map(|m| m / unit),
        guides: vec![],
        marker_label: opts
            .marker
            .map(|m| format!("T* = {} {name}", significant(m / unit, 3))),
        scale: opts.scale,
    })
}

pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Scenario,
    req: &Requirement,
    opts: &MarkerOptions,
    ins: Option<&Ins>,
    rotating: Option<&Profile>,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    draw_xy(root, &spec_on(s, req, opts, ins, rotating)?)
}

pub fn svg(
    s: &Scenario,
    req: &Requirement,
    opts: &MarkerOptions,
    ins: Option<&Ins>,
    rotating: Option<&Profile>,
    width: u32,
    height: u32,
) -> Result<String, Error> {
    let c = spec_on(s, req, opts, ins, rotating)?;
    to_svg(width, height, |root| draw_xy(root, &c))
}
