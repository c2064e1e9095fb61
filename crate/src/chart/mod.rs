//! Charts of V(t) and S(t), drawn with plotters on any backend (canvas in
//! the browser, SVG for export).
//!
//! Each curve is one horizontal component (x or z) of the closed form,
//! fixed or rotating. A curve is sampled as a min/max envelope per pixel
//! column (k sub-samples each, enough for ≥ 24 samples per turn up to a cap),
//! drawn as one polyline that zig-zags between each column's extremes in the
//! order they occur: a 0.63 rad/s oscillation over 90 min (541 turns on a
//! few hundred pixels) shows as the band it is instead of aliasing away.
//! The log scale plots |value|. Axis units scale for display only: time in
//! s, min or h; position in m or km; velocity in m/s.

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::{Deserialize, Serialize};

use crate::error::Error;
use crate::model::closed_form;
use crate::scenario::Scenario;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    Velocity,
    Position,
}

/// What to draw; `scale` multiplies fonts and line widths (device pixel ratio).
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

/// Where the plot area landed, so a caller can map a pointer to time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Frame {
    /// Plot area in backend pixels.
    pub left: i32,
    pub top: i32,
    pub width: i32,
    pub height: i32,
    /// Time at the plot area's right edge (s); the left edge is 0.
    pub duration: f64,
}

/// One drawn curve: its legend label and colour.
struct Curve {
    label: &'static str,
    rotating: bool,
    axis: usize,
    color: RGBColor,
}

// Colour-blind-safe (Dark2): fixed warm, rotating cool.
const CURVES: [Curve; 4] = [
    Curve {
        label: "fixed x",
        rotating: false,
        axis: 0,
        color: RGBColor(0xd9, 0x5f, 0x02),
    },
    Curve {
        label: "fixed z",
        rotating: false,
        axis: 2,
        color: RGBColor(0xa6, 0x76, 0x1d),
    },
    Curve {
        label: "rotating x",
        rotating: true,
        axis: 0,
        color: RGBColor(0x1b, 0x9e, 0x77),
    },
    Curve {
        label: "rotating z",
        rotating: true,
        axis: 2,
        color: RGBColor(0x75, 0x70, 0xb3),
    },
];

/// Each curve's legend label and stroke colour (`#RRGGBB`), in drawing order.
pub fn legend() -> Vec<(&'static str, String)> {
    CURVES
        .iter()
        .map(|c| {
            (
                c.label,
                format!("#{:02X}{:02X}{:02X}", c.color.0, c.color.1, c.color.2),
            )
        })
        .collect()
}

/// Samples per pixel column are capped here (a 1e5 rad mission on 800 px
/// would otherwise need thousands).
const MAX_SUBSAMPLES: usize = 64;

fn time_unit(duration: f64) -> (f64, &'static str) {
    if duration < 120.0 {
        (1.0, "s")
    } else if duration < 3.0 * 3600.0 {
        (60.0, "min")
    } else {
        (3600.0, "h")
    }
}

/// The min/max envelopes of components `axes` of one quantity over
/// `columns` columns of [0, T], `k` samples a column: one evaluation of the
/// closed form per sample serves every axis.
fn envelopes(
    s: &Scenario,
    omega: f64,
    quantity: Quantity,
    axes: &[usize],
    columns: usize,
    k: usize,
) -> Vec<Vec<(f64, f64)>> {
    let t_end = s.duration;
    let mut out: Vec<Vec<(f64, f64)>> = axes
        .iter()
        .map(|_| {
            let mut v = Vec::with_capacity(2 * columns + 1);
            v.push((0.0, 0.0));
            v
        })
        .collect();
    let width = t_end / columns as f64;
    let mut extremes = vec![((0.0, 0.0), (0.0, 0.0)); axes.len()];
    for c in 0..columns {
        extremes.fill(((f64::INFINITY, 0.0), (f64::NEG_INFINITY, 0.0)));
        for j in 1..=k {
            let t = if c + 1 == columns && j == k {
                t_end
            } else {
                width * (c as f64 + j as f64 / k as f64)
            };
            let n = closed_form::by_source_with(s, omega, t).total();
            let q = match quantity {
                Quantity::Velocity => n.velocity,
                Quantity::Position => n.position,
            };
            for ((lo, hi), &axis) in extremes.iter_mut().zip(axes) {
                let v = q[axis];
                if v < lo.0 {
                    *lo = (v, t);
                }
                if v > hi.0 {
                    *hi = (v, t);
                }
            }
        }
        for (pts, &(lo, hi)) in out.iter_mut().zip(&extremes) {
            let (first, second) = if lo.1 <= hi.1 { (lo, hi) } else { (hi, lo) };
            pts.push((first.1, first.0));
            if k > 1 {
                pts.push((second.1, second.0));
            }
        }
    }
    out
}

pub(crate) fn chart_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> Error {
    Error::field("chart", format!("cannot draw: {e}"))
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
                match opts.quantity {
                    Quantity::Velocity => n.velocity[c.axis].abs(),
                    Quantity::Position => n.position[c.axis].abs(),
                }
            })
            .fold(0.0, f64::max);
        match opts.quantity {
            Quantity::Velocity => (1.0, "V (m/s)"),
            Quantity::Position if peak >= 1e3 => (1e-3, "S (km)"),
            Quantity::Position => (1.0, "S (m)"),
        }
    };
    // Fixed curves, then rotating ones (CURVES' order), each group from
    // one pass over its sample times.
    let mut series: Vec<(&Curve, Vec<(f64, f64)>)> = Vec::new();
    for rotating in [false, true] {
        let group: Vec<&Curve> = CURVES
            .iter()
            .filter(|c| c.rotating == rotating && (c.rotating || !opts.zoom))
            .collect();
        if group.is_empty() {
            continue;
        }
        let (omega, kk) = if rotating { (s.omega, k) } else { (0.0, 1) };
        let axes: Vec<usize> = group.iter().map(|c| c.axis).collect();
        let pts = envelopes(s, omega, opts.quantity, &axes, columns, kk);
        for (c, pts) in group.into_iter().zip(pts) {
            let pts = pts
                .into_iter()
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

/// `render` on a y range that fits the lines' points (display units): with
/// `log`, their magnitudes on a log axis six decades deep at most (zeros
/// sit on its floor), the label "V (m/s)" becoming "|V| (m/s)".
fn render_auto<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    x: std::ops::Range<f64>,
    lines: Vec<Styled>,
    log: bool,
    text: &Labels,
    duration: f64,
) -> Result<Frame, Error>
where
    DB::ErrorType: 'static,
{
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for &(_, v) in lines.iter().flat_map(|l| l.points.iter()) {
        let v = if log { v.abs() } else { v };
        if log && v == 0.0 {
            continue;
        }
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        // All-zero curves: a unit range keeps the axes meaningful.
        let mid = if hi.is_finite() { hi } else { 0.0 };
        (lo, hi) = if log {
            (1e-3, 1.0)
        } else {
            (mid - 1.0, mid + 1.0)
        };
    }
    if !log {
        let pad = 0.05 * (hi - lo);
        return render(root, x, (lo - pad)..(hi + pad), &lines, text, duration);
    }
    let floor = (hi * 1e-6).max(lo);
    let lines: Vec<Styled> = lines
        .into_iter()
        .map(|l| Styled {
            points: l
                .points
                .iter()
                .map(|&(t, v)| (t, v.abs().max(floor)))
                .collect(),
            ..l
        })
        .collect();
    let y_desc = format!("|{}|{}", &text.y_desc[..1], &text.y_desc[1..]);
    let text = Labels {
        y_desc: &y_desc,
        ..*text
    };
    render(
        root,
        x,
        (floor..hi * 1.5).log_scale(),
        &lines,
        &text,
        duration,
    )
}

struct Labels<'a> {
    title: &'a str,
    x_desc: &'a str,
    y_desc: &'a str,
    scale: f64,
}

/// One drawn series: its legend label (none if empty), colour, and whether
/// it is a light line (bands, envelopes); points in display units.
struct Styled<'a> {
    label: &'a str,
    color: RGBColor,
    light: bool,
    points: Vec<(f64, f64)>,
}

/// A tick label for a log axis: 1e5 style beyond [1e-3, 1e4), else the
/// number with at most four significant digits and no trailing zeros.
pub fn log_tick(v: &f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e4).contains(&a) {
        let exp = a.log10().floor();
        let m = v / 10f64.powf(exp);
        let m = format!("{m:.2}");
        let m = m.trim_end_matches('0').trim_end_matches('.');
        format!("{m}e{exp}")
    } else {
        let digits = (3 - a.log10().floor() as i32).max(0) as usize;
        let t = format!("{v:.digits$}");
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    }
}

pub(crate) fn check_scale(scale: f64) -> Result<(), Error> {
    if scale.is_finite() && (0.25..=8.0).contains(&scale) {
        Ok(())
    } else {
        Err(Error::field(
            "chart.scale",
            format!("{scale} is out of range; allowed: 0.25 ≤ scale ≤ 8"),
        ))
    }
}

/// The frame, axes, series and legend every line chart here shares.
fn render<DB, Y>(
    root: &DrawingArea<DB, Shift>,
    x: std::ops::Range<f64>,
    y: Y,
    series: &[Styled],
    text: &Labels,
    duration: f64,
) -> Result<Frame, Error>
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    Y: AsRangedCoord<Value = f64>,
    Y::CoordDescType: ValueFormatter<f64>,
{
    let sc = text.scale;
    let font = |size: f64| ("sans-serif", size * sc).into_font();
    root.fill(&WHITE).map_err(chart_error)?;
    let mut chart = ChartBuilder::on(root)
        .margin((10.0 * sc) as u32)
        .caption(text.title, font(16.0))
        .x_label_area_size((36.0 * sc) as u32)
        .y_label_area_size((64.0 * sc) as u32)
        .build_cartesian_2d(x, y)
        .map_err(chart_error)?;
    chart
        .configure_mesh()
        .x_desc(text.x_desc)
        .y_desc(text.y_desc)
        .label_style(font(12.0))
        .axis_desc_style(font(13.0))
        .light_line_style(RGBColor(0xee, 0xee, 0xee))
        .bold_line_style(RGBColor(0xcc, 0xcc, 0xcc))
        .draw()
        .map_err(chart_error)?;
    let mut keys = Vec::new();
    for line in series {
        let style = if line.light {
            line.color
                .mix(0.6)
                .stroke_width((1.0 * sc).round().max(1.0) as u32)
        } else {
            line.color
                .mix(1.0)
                .stroke_width((1.5 * sc).round().max(1.0) as u32)
        };
        chart
            .draw_series(LineSeries::new(line.points.iter().copied(), style))
            .map_err(chart_error)?;
        // An unlabelled line (the second side of a band) gets no legend entry.
        if !line.label.is_empty() {
            keys.push(Key {
                label: line.label,
                style,
            });
        }
    }
    draw_legend(
        &chart.plotting_area().strip_coord_spec(),
        &keys,
        Corner::UpperLeft,
        &font(12.0).into(),
        sc,
        RGBColor(0x99, 0x99, 0x99).into(),
    )?;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    root.present().map_err(chart_error)?;
    Ok(Frame {
        left: xr.start,
        top: yr.start,
        width: xr.end - xr.start,
        height: yr.end - yr.start,
        duration,
    })
}

/// One legend row: a line sample in its series' style, then the label.
pub(crate) struct Key<'a> {
    pub label: &'a str,
    pub style: ShapeStyle,
}

/// Where a legend sits in the plot area.
pub(crate) enum Corner {
    UpperLeft,
    UpperRight,
    MiddleRight,
}

/// Draws a legend box in `area` (the plot area), laid out as plotters lays
/// out series labels (5 px from the edges, a 10 px margin, a 30 px column
/// for the samples, rows 1.25 font sizes apart; lengths × `scale`), with
/// labels measured through the backend: plotters' own legend measures them
/// through the page's DOM on a canvas (see the `canvas` module).
pub(crate) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    keys: &[Key],
    corner: Corner,
    font: &TextStyle,
    scale: f64,
    border: RGBAColor,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    if keys.is_empty() {
        return Ok(());
    }
    let px = |v: f64| (v * scale).round() as i32;
    let (edge, margin, column, sample) = (px(5.0), px(10.0), px(30.0), px(18.0));
    let row = font.font.get_size() * 1.25;
    let mut rows = Vec::with_capacity(keys.len());
    for (i, k) in keys.iter().enumerate() {
        let (w, h) = area
            .estimate_text_size(k.label, font)
            .map_err(chart_error)?;
        rows.push(((i as f64 * row).round() as i32, w as i32, h as i32));
    }
    let text_w = rows.iter().map(|r| r.1).max().unwrap_or(0);
    let text_h = rows.last().map_or(0, |r| r.0 + r.2);
    let (w, h) = (text_w + column + 2 * margin, text_h + 2 * margin);
    let (aw, ah) = area.dim_in_pixel();
    let (x0, y0) = match corner {
        Corner::UpperLeft => (edge, edge),
        Corner::UpperRight => (aw as i32 - w - edge, edge),
        Corner::MiddleRight => (aw as i32 - w - edge, (ah as i32 - h) / 2),
    };
    let bounds = [(x0, y0), (x0 + w, y0 + h)];
    area.draw(&Rectangle::new(bounds, WHITE.mix(0.85).filled()))
        .map_err(chart_error)?;
    area.draw(&Rectangle::new(bounds, border))
        .map_err(chart_error)?;
    for (k, &(dy, _, th)) in keys.iter().zip(&rows) {
        let (x, y) = (x0 + margin, y0 + margin + dy);
        area.draw(&Text::new(k.label, (x + column, y), font.clone()))
            .map_err(chart_error)?;
        let mid = y + th / 2;
        area.draw(&PathElement::new(
            vec![(x, mid), (x + sample, mid)],
            k.style,
        ))
        .map_err(chart_error)?;
    }
    Ok(())
}

/// The chart as an SVG document of `width` × `height` pixels.
pub fn svg(s: &Scenario, opts: &ChartOptions, width: u32, height: u32) -> Result<String, Error> {
    to_svg(width, height, |root| draw(root, s, opts).map(|_| ()))
}

/// Runs `paint` on an SVG canvas of `width` × `height` pixels and returns the document.
pub(crate) fn to_svg(
    width: u32,
    height: u32,
    paint: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> Result<(), Error>,
) -> Result<String, Error> {
    if !(100..=8000).contains(&width) || !(100..=8000).contains(&height) {
        return Err(Error::field(
            "chart.size",
            format!("{width} × {height} is out of range; allowed: 100 to 8000 px each way"),
        ));
    }
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (width, height)).into_drawing_area();
        paint(&root)?;
    }
    Ok(out)
}

/// One line of a general chart: times (s) and values (SI), a label, and a
/// colour as `#RRGGBB`; `dashed` draws it lighter and thinner (envelopes, bands).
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

/// A chart of lines over time: the simulation's paths, bands and envelopes.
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
    #[serde(default = "unit_scale")]
    pub scale: f64,
}

fn unit_scale() -> f64 {
    1.0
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
        Quantity::Position if peak >= 1e3 => (1e-3, "S (km)"),
        Quantity::Position => (1.0, "S (m)"),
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

/// Bars on a log scale, in labelled groups of one bar per series: the
/// scheme comparison (one series), the sensor comparison (fixed and
/// rotating per sensor).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BarsChart {
    pub title: String,
    pub quantity: Quantity,
    /// One label per group.
    pub labels: Vec<String>,
    /// Group-major: `values[g · k + s]` is series s of group g (k series).
    pub values: Vec<f64>,
    /// The series' names, in the legend; none for a single unnamed series.
    #[serde(default)]
    pub series: Vec<String>,
    #[serde(default = "unit_scale")]
    pub scale: f64,
    /// A budget drawn across the bars (SI), if any.
    #[serde(default)]
    pub budget: Option<f64>,
}

/// The most bars one chart holds.
pub const MAX_BARS: usize = 32;

/// The most series a bar chart holds (one colour each).
pub const MAX_SERIES: usize = 4;

/// Series colours: the fixed platform's and the rotating one's as in the
/// other charts, then two more.
const BAR_COLORS: [RGBColor; MAX_SERIES] = [
    RGBColor(0x75, 0x70, 0xb3),
    RGBColor(0x1b, 0x9e, 0x77),
    RGBColor(0xd9, 0x5f, 0x02),
    RGBColor(0xe7, 0x29, 0x8a),
];

/// A budget's line, in every chart that draws one.
pub(crate) const BUDGET: RGBColor = RGBColor(0xd6, 0x27, 0x28);

/// The one colour of a chart with a single unnamed series.
const BAR_COLOR: RGBColor = RGBColor(0x1b, 0x9e, 0x77);

pub fn draw_bars<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &BarsChart,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    let k = chart.series.len().max(1);
    if chart.series.len() > MAX_SERIES {
        return Err(Error::field(
            "chart.series",
            format!(
                "{} series; allowed: at most {MAX_SERIES}",
                chart.series.len()
            ),
        ));
    }
    let n = chart.values.len();
    let groups = chart.labels.len();
    if n == 0 || n > MAX_BARS || n != groups * k {
        return Err(Error::field(
            "chart.values",
            format!(
                "{n} values for {groups} labels × {k} series; allowed: 1 to {MAX_BARS}, one per label and series"
            ),
        ));
    }
    check_scale(chart.scale)?;
    let positive = chart
        .values
        .iter()
        .chain(chart.budget.iter())
        .filter(|v| v.is_finite() && **v > 0.0);
    let (lo, hi) = positive.fold((f64::INFINITY, 0.0f64), |(a, b), &v| (a.min(v), b.max(v)));
    let (lo, hi) = if hi > 0.0 {
        (lo / 3.0, hi * 3.0)
    } else {
        (1e-3, 1.0)
    };
    let y_label = match chart.quantity {
        Quantity::Velocity => "|V|ₕ at T (m/s)",
        Quantity::Position => "|S|ₕ at T (m)",
    };
    let sc = chart.scale;
    let font = |size: f64| ("sans-serif", size * sc).into_font();
    root.fill(&WHITE).map_err(chart_error)?;
    // Groups are the unit-wide slots [g, g + 1) of a plain axis, labelled
    // at their middles.
    let mut c = ChartBuilder::on(root)
        .margin((10.0 * sc) as u32)
        .caption(&chart.title, font(16.0))
        .x_label_area_size((48.0 * sc) as u32)
        .y_label_area_size((64.0 * sc) as u32)
        .build_cartesian_2d(0.0..groups as f64, (lo..hi).log_scale())
        .map_err(chart_error)?;
    let labels = chart.labels.clone();
    c.configure_mesh()
        .disable_x_mesh()
        .y_desc(y_label)
        .y_label_formatter(&log_tick)
        .x_labels(0)
        .label_style(font(11.0))
        .axis_desc_style(font(13.0))
        .draw()
        .map_err(chart_error)?;
    for (g, label) in labels.iter().enumerate() {
        let (x, y) = c.backend_coord(&(g as f64 + 0.5, lo));
        root.draw(&Text::new(
            label.as_str(),
            (x, y + (8.0 * sc) as i32),
            TextStyle::from(font(11.0)).pos(Pos::new(HPos::Center, VPos::Top)),
        ))
        .map_err(chart_error)?;
    }
    let color = |s: usize| {
        if chart.series.is_empty() {
            BAR_COLOR
        } else {
            BAR_COLORS[s]
        }
    };
    // Bars fill the middle 80 % of their group's slot.
    let width = 0.8 / k as f64;
    c.draw_series(
        chart
            .values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite() && **v > 0.0)
            .map(|(i, &v)| {
                let x = (i / k) as f64 + 0.1 + (i % k) as f64 * width;
                Rectangle::new([(x, lo), (x + width, v)], color(i % k).mix(0.85).filled())
            }),
    )
    .map_err(chart_error)?;
    let mut keys: Vec<Key> = chart
        .series
        .iter()
        .enumerate()
        .map(|(s, name)| Key {
            label: name.as_str(),
            style: color(s)
                .filled()
                .stroke_width((8.0 * sc).round().max(1.0) as u32),
        })
        .collect();
    if let Some(b) = chart.budget.filter(|b| b.is_finite() && *b > 0.0) {
        let style = BUDGET.stroke_width((2.0 * sc).max(1.0) as u32);
        c.draw_series(LineSeries::new([(0.0, b), (groups as f64, b)], style))
            .map_err(chart_error)?;
        if !keys.is_empty() {
            keys.push(Key {
                label: "budget",
                style,
            });
        }
    }
    draw_legend(
        &c.plotting_area().strip_coord_spec(),
        &keys,
        Corner::UpperRight,
        &font(11.0).into(),
        sc,
        BLACK.mix(0.3),
    )?;
    root.present().map_err(chart_error)
}

/// A `BarsChart` as SVG text.
pub fn bars_svg(chart: &BarsChart, width: u32, height: u32) -> Result<String, Error> {
    to_svg(width, height, |root| draw_bars(root, chart))
}
pub mod sizing;
