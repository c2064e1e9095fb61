//! Lines over time (times in s, values in SI) on the common frame, linear
//! or on a log scale of magnitudes: the building block of the simulation
//! chart. Each line's colour and style come from the chart that builds it.

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

use super::axes::{position_unit, time_unit};
use super::frame::{render_auto, Frame, Labels, Styled};
use super::{check_scale, to_svg};
use crate::error::Error;
use crate::model::nav::Quantity;

/// One line: times (s) and values (SI), a label, and a colour as
/// `#RRGGBB`; `dashed` draws it lighter and thinner (envelopes, bands).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Line {
    pub label: String,
    pub color: String,
    #[serde(default)]
    pub dashed: bool,
    pub t: Vec<f64>,
    pub v: Vec<f64>,
}

/// Lines over time on the common frame: what `simulation` draws.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinesChart {
    pub title: String,
    pub quantity: Quantity,
    pub duration: f64,
    pub lines: Vec<Line>,
    /// Magnitudes on a log axis, as the calculator's charts' log scale.
    #[serde(default)]
    pub log: bool,
    #[serde(default = "super::unit_scale")]
    pub scale: f64,
}

/// The most points all lines of one chart may hold together.
pub const MAX_LINE_POINTS: usize = 2_000_000;

/// Checks a chart's lines, given as (colour, abscissae, values): as many of
/// each (`names` says what they are called), a #RRGGBB colour, and at most
/// `max` points in all; returns the colours.
pub(crate) fn line_colors(
    lines: &[(&str, usize, usize)],
    names: (&str, &str),
    max: usize,
) -> Result<Vec<RGBColor>, Error> {
    let total: usize = lines.iter().map(|l| l.1).sum();
    if total > max {
        return Err(Error::field(
            "chart.lines",
            format!("{total} points; allowed: at most {max}"),
        ));
    }
    lines
        .iter()
        .enumerate()
        .map(|(i, &(color, a, b))| {
            if a != b {
                return Err(Error::field(
                    &format!("chart.lines[{i}]"),
                    format!("{a} {} but {b} {}", names.0, names.1),
                ));
            }
            parse_color(color).ok_or_else(|| {
                Error::field(
                    &format!("chart.lines[{i}].color"),
                    format!("{color:?} is not #RRGGBB"),
                )
            })
        })
        .collect()
}

pub(crate) fn parse_color(c: &str) -> Option<RGBColor> {
    let hex = c.strip_prefix('#')?;
    if hex.len() != 6 {
        return None;
    }
    let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
    Some(RGBColor(byte(0)?, byte(2)?, byte(4)?))
}

/// Draws a `LinesChart`, filling `root`.
pub fn draw_lines<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &LinesChart,
) -> Result<Frame, Error>
where
    DB::ErrorType: 'static,
{
    check_scale(chart.scale)?;
    if !(chart.duration.is_finite() && chart.duration > 0.0) {
        return Err(Error::field(
            "chart.duration",
            format!("{} is out of range; allowed: > 0 s", chart.duration),
        ));
    }
    let shape: Vec<(&str, usize, usize)> = chart
        .lines
        .iter()
        .map(|l| (l.color.as_str(), l.t.len(), l.v.len()))
        .collect();
    let colors = line_colors(&shape, ("times", "values"), MAX_LINE_POINTS)?;
    let peak = chart
        .lines
        .iter()
        .flat_map(|l| l.v.iter())
        .filter(|v| v.is_finite())
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let (y_scale, y_label) = match chart.quantity {
        Quantity::Velocity => (1.0, "V (m/s)"),
        Quantity::Position => position_unit(peak),
    };
    let (t_scale, t_unit) = time_unit(chart.duration);
    let lines: Vec<Styled> = chart
        .lines
        .iter()
        .zip(colors)
        .map(|(l, color)| Styled {
            label: &l.label,
            color,
            light: l.dashed,
            points: l
                .t
                .iter()
                .zip(&l.v)
                .filter(|(_, v)| v.is_finite())
                .map(|(&t, &v)| (t / t_scale, v * y_scale))
                .collect(),
        })
        .collect();
    let x_desc = format!("t ({t_unit})");
    render_auto(
        root,
        0.0..chart.duration / t_scale,
        lines,
        chart.log,
        &Labels {
            title: &chart.title,
            x_desc: &x_desc,
            y_desc: y_label,
            scale: chart.scale,
        },
        chart.duration,
    )
}

/// A `LinesChart` as SVG text.
pub fn lines_svg(chart: &LinesChart, width: u32, height: u32) -> Result<String, Error> {
    to_svg(width, height, |root| draw_lines(root, chart).map(|_| ()))
}
