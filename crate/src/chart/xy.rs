//! An x–y chart on a log y axis (x linear or log), with an optional budget
//! (horizontal line) and marker (vertical line, e.g. ω*): the building
//! block of the sizing charts. Values in SI.

use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};

use super::axes::{log_tick, range_of};
use super::legend::{draw_legend, Corner, Key};
use super::lines::line_colors;
use super::{check_scale, draw_error, palette, to_svg};
use crate::error::Error;

/// One line of an x–y chart (SI values); non-positive values are skipped
/// on log axes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct XyLine {
    pub label: String,
    pub color: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
}

/// An x–y chart on log–log (or lin–log) axes, with an optional budget
/// (horizontal line) and marker (vertical line, e.g. ω*).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct XyChart {
    pub title: String,
    pub x_desc: String,
    pub y_desc: String,
    #[serde(default)]
    pub x_log: bool,
    pub lines: Vec<XyLine>,
    #[serde(default)]
    pub budget: Option<f64>,
    #[serde(default)]
    pub marker: Option<f64>,
    #[serde(default = "super::unit_scale")]
    pub scale: f64,
}

/// The most points all lines of one x–y chart may hold together.
pub const MAX_XY_POINTS: usize = 200_000;

/// Draws an `XyChart`, filling `root` (y always on a log axis: errors span decades).
pub fn draw_xy<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &XyChart,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    check_scale(chart.scale)?;
    let shape: Vec<(&str, usize, usize)> = chart
        .lines
        .iter()
        .map(|l| (l.color.as_str(), l.x.len(), l.y.len()))
        .collect();
    let colors = line_colors(&shape, ("x values", "y values"), MAX_XY_POINTS)?;
    let (x0, x1) = range_of(chart.lines.iter().flat_map(|l| l.x.iter()), chart.x_log);
    let (y0, y1) = range_of(
        chart
            .lines
            .iter()
            .flat_map(|l| l.y.iter())
            .chain(chart.budget.iter()),
        true,
    );
    let (y0, y1) = (y0 / 2.0, y1 * 2.0);
    let sc = chart.scale;
    let font = |size: f64| ("sans-serif", size * sc).into_font();
    root.fill(&WHITE).map_err(draw_error)?;
    let mut b = ChartBuilder::on(root);
    b.margin((10.0 * sc) as u32)
        .caption(&chart.title, font(16.0))
        .x_label_area_size((40.0 * sc) as u32)
        .y_label_area_size((64.0 * sc) as u32);
    let stroke = (1.5 * sc).max(1.0) as u32;
    macro_rules! body {
        ($c:expr) => {{
            let mut c = $c;
            c.configure_mesh()
                .x_desc(chart.x_desc.as_str())
                .y_desc(chart.y_desc.as_str())
                .y_label_formatter(&log_tick)
                .x_label_formatter(&log_tick)
                .label_style(font(11.0))
                .axis_desc_style(font(13.0))
                .draw()
                .map_err(draw_error)?;
            let mut keys = Vec::new();
            for (l, color) in chart.lines.iter().zip(&colors) {
                let pts = l
                    .x
                    .iter()
                    .zip(&l.y)
                    .filter(|(x, y)| {
                        x.is_finite() && y.is_finite() && **y > 0.0 && (!chart.x_log || **x > 0.0)
                    })
                    .map(|(&x, &y)| (x, y));
                let style = color.stroke_width(stroke);
                c.draw_series(LineSeries::new(pts, style))
                    .map_err(draw_error)?;
                keys.push(Key {
                    label: l.label.as_str(),
                    style,
                });
            }
            if let Some(bud) = chart.budget {
                let style = palette::BUDGET.stroke_width(stroke);
                c.draw_series(LineSeries::new([(x0, bud), (x1, bud)], style))
                    .map_err(draw_error)?;
                keys.push(Key {
                    label: "budget",
                    style,
                });
            }
            if let Some(m) = chart.marker.filter(|m| *m > x0 && *m < x1) {
                c.draw_series(LineSeries::new(
                    [(m, y0), (m, y1)],
                    palette::MARKER.mix(0.6).stroke_width(stroke),
                ))
                .map_err(draw_error)?;
            }
            draw_legend(
                &c.plotting_area().strip_coord_spec(),
                &keys,
                Corner::MiddleRight,
                &font(11.0).into(),
                sc,
                BLACK.mix(0.3),
            )?;
        }};
    }
    if chart.x_log {
        body!(b
            .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
            .map_err(draw_error)?);
    } else {
        body!(b
            .build_cartesian_2d(x0..x1, (y0..y1).log_scale())
            .map_err(draw_error)?);
    }
    root.present().map_err(draw_error)
}

/// An `XyChart` as SVG text.
pub fn xy_svg(chart: &XyChart, width: u32, height: u32) -> Result<String, Error> {
    to_svg(width, height, |root| draw_xy(root, chart))
}
