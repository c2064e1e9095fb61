//! The calculator's charts: V(t) or S(t), fixed beside rotating, or the
//! rotating curves alone at their own scale (the paper's Fig. 3 B, D).
//!
//! Each curve is one horizontal component (x or z) of the closed form. A
//! curve is sampled as a min/max envelope per pixel column (k sub-samples
//! each, enough for ≥ 24 samples per turn up to a cap), drawn as one
//! polyline that zig-zags between each column's extremes in the order they
//! occur: a 0.63 rad/s oscillation over 90 min (541 turns on a few hundred
//! pixels) shows as the band it is instead of aliasing away. The log scale
//! plots |value|. Time in s, min or h; position in m or km; velocity in m/s.

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

use super::axes::{position_unit, time_unit};
use super::frame::{render_auto, Frame, Labels, Styled};
use super::{check_scale, palette, to_svg};
use crate::error::Error;
use crate::model::closed_form;
use crate::model::nav::Quantity;
use crate::scenario::Scenario;
use crate::sim::sinks::{Curve, MinMax};

/// Which of the four charts; `scale` multiplies fonts and line widths
/// (the device pixel ratio).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ChartOptions {
    pub quantity: Quantity,
    /// Only the rotating curves, at their own scale (the paper's Fig. 3 B, D).
    pub zoom: bool,
    pub log: bool,
    pub scale: f64,
}

impl Default for ChartOptions {
    fn default() -> Self {
        ChartOptions {
            quantity: Quantity::Velocity,
            zoom: false,
            log: false,
            scale: 1.0,
        }
    }
}

/// One drawn curve: its legend label and colour.
struct Line {
    label: &'static str,
    rotating: bool,
    axis: usize,
    color: RGBColor,
}

const CURVES: [Line; 4] = [
    Line {
        label: "fixed x",
        rotating: false,
        axis: 0,
        color: palette::FIXED,
    },
    Line {
        label: "fixed z",
        rotating: false,
        axis: 2,
        color: palette::FIXED_Z,
    },
    Line {
        label: "rotating x",
        rotating: true,
        axis: 0,
        color: palette::ROTATING,
    },
    Line {
        label: "rotating z",
        rotating: true,
        axis: 2,
        color: palette::ROTATING_Z,
    },
];

/// Each curve's legend label and stroke colour (`#RRGGBB`), in drawing order.
pub fn legend() -> Vec<(&'static str, String)> {
    CURVES
        .iter()
        .map(|c| (c.label, palette::hex(c.color)))
        .collect()
}

/// Samples per pixel column are capped here (a 1e5 rad mission on 800 px
/// would otherwise need thousands).
const MAX_SUBSAMPLES: usize = 64;

/// The min/max envelopes of components `axes` of one quantity over
/// `columns` columns of [0, T], `k` samples a column (`MinMax` per column):
/// one evaluation of the closed form per sample serves every axis.
fn envelopes(
    s: &Scenario,
    omega: f64,
    quantity: Quantity,
    axes: &[usize],
    columns: usize,
    k: usize,
) -> Vec<Curve> {
    let t_end = s.duration;
    let mut out: Vec<Curve> = axes
        .iter()
        .map(|_| {
            let mut c = Curve {
                t: Vec::with_capacity(2 * columns + 1),
                v: Vec::with_capacity(2 * columns + 1),
            };
            c.t.push(0.0);
            c.v.push(0.0);
            c
        })
        .collect();
    let width = t_end / columns as f64;
    let mut buckets = vec![MinMax::EMPTY; axes.len()];
    for c in 0..columns {
        for j in 1..=k {
            let t = if c + 1 == columns && j == k {
                t_end
            } else {
                width * (c as f64 + j as f64 / k as f64)
            };
            let n = closed_form::by_source_with(s, omega, t).total();
            let q = quantity.of(&n);
            for (bucket, &axis) in buckets.iter_mut().zip(axes) {
                bucket.add(t, q[axis]);
            }
        }
        for (curve, bucket) in out.iter_mut().zip(buckets.iter_mut()) {
            bucket.flush_into(curve);
        }
    }
    out
}

/// Draws one chart on `root`, filling it.
pub fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Scenario,
    opts: &ChartOptions,
) -> Result<Frame, Error>
where
    DB::ErrorType: 'static,
{
    check_scale(opts.scale)?;
    let (w, _) = root.dim_in_pixel();
    let px = |v: f64| (v * opts.scale).round().max(1.0) as u32;
    let columns = ((w as usize).saturating_sub(px(70.0) as usize)).max(16);
    let turns = s.omega.abs() * s.duration / std::f64::consts::TAU;
    let k = ((24.0 * turns / columns as f64).ceil() as usize).clamp(1, MAX_SUBSAMPLES);
    let (t_scale, t_unit) = time_unit(s.duration);
    let (y_scale, y_label) = {
        let peak = CURVES
            .iter()
            .filter(|c| c.rotating || !opts.zoom)
            .map(|c| {
                let omega = if c.rotating { s.omega } else { 0.0 };
                let n = closed_form::by_source_with(s, omega, s.duration).total();
                opts.quantity.of(&n)[c.axis].abs()
            })
            .fold(0.0, f64::max);
        match opts.quantity {
            Quantity::Velocity => (1.0, "V (m/s)"),
            Quantity::Position => position_unit(peak),
        }
    };
    // Fixed curves, then rotating ones (CURVES' order), each group from
    // one pass over its sample times.
    let mut series: Vec<(&Line, Vec<(f64, f64)>)> = Vec::new();
    for rotating in [false, true] {
        let group: Vec<&Line> = CURVES
            .iter()
            .filter(|c| c.rotating == rotating && (c.rotating || !opts.zoom))
            .collect();
        if group.is_empty() {
            continue;
        }
        // A fixed platform's curves are smooth: one sample a column.
        let (omega, per_column) = if rotating { (s.omega, k) } else { (0.0, 1) };
        let axes: Vec<usize> = group.iter().map(|c| c.axis).collect();
        let curves = envelopes(s, omega, opts.quantity, &axes, columns, per_column);
        for (c, curve) in group.into_iter().zip(curves) {
            let pts = curve
                .t
                .iter()
                .zip(&curve.v)
                .map(|(t, v)| (t / t_scale, v * y_scale))
                .collect();
            series.push((c, pts));
        }
    }
    let title = match (opts.quantity, opts.zoom) {
        (Quantity::Velocity, false) => "Velocity error, fixed vs rotating",
        (Quantity::Velocity, true) => "Velocity error, rotating (zoomed)",
        (Quantity::Position, false) => "Position error, fixed vs rotating",
        (Quantity::Position, true) => "Position error, rotating (zoomed)",
    };
    let x_desc = format!("t ({t_unit})");
    let lines: Vec<Styled> = series
        .into_iter()
        .map(|(c, points)| Styled {
            label: c.label,
            color: c.color,
            light: false,
            points,
        })
        .collect();
    render_auto(
        root,
        0.0..s.duration / t_scale,
        lines,
        opts.log,
        &Labels {
            title,
            x_desc: &x_desc,
            y_desc: y_label,
            scale: opts.scale,
        },
        s.duration,
    )
}

/// The chart as an SVG document of `width` × `height` pixels.
pub fn svg(s: &Scenario, opts: &ChartOptions, width: u32, height: u32) -> Result<String, Error> {
    to_svg(width, height, |root| draw(root, s, opts).map(|_| ()))
}
