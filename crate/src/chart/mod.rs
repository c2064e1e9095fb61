//! What every chart rotmod draws is built from, on any plotters backend (a
//! canvas in the browser, SVG for export): titles, axis text, units and
//! colours are decided here, from one [`palette`] and one set of [`axes`]
//! units. The building blocks: [`frame`] and its [`window`] in time,
//! [`lines`], [`bars`], [`xy`], [`legend`]; [`measured`] the backends that
//! size their own text; [`simulation`] what a simulation chart draws of a
//! run on any model.
//!
//! The charts themselves are each model's (`models::open_loop::chart`,
//! `models::ins::chart`, their `sim_chart`) and, where one chart covers
//! either model, `navigation::chart`. Values arrive in SI.

pub mod axes;
pub mod bars;
pub mod frame;
pub mod legend;
pub mod lines;
pub mod measured;
pub mod palette;
pub mod simulation;
pub mod window;
pub mod xy;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::Error;

pub use frame::PlotArea;

/// A backend's failure, as the error it is (not bad input).
pub(crate) fn draw_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> Error {
    Error::Draw(e.to_string())
}

/// The default `scale` of a chart's options: one device pixel a CSS pixel.
pub(crate) fn unit_scale() -> f64 {
    1.0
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

/// Runs `paint` on an SVG canvas of `width` × `height` pixels and returns the document.
pub fn to_svg(
    width: u32,
    height: u32,
    paint: impl FnOnce(&DrawingArea<measured::Svg, Shift>) -> Result<(), Error>,
) -> Result<String, Error> {
    if !(100..=8000).contains(&width) || !(100..=8000).contains(&height) {
        return Err(Error::field(
            "chart.size",
            format!("{width} × {height} is out of range; allowed: 100 to 8000 px each way"),
        ));
    }
    let mut out = String::new();
    {
        let root = measured::Svg::with_string(&mut out, (width, height)).into_drawing_area();
        paint(&root)?;
    }
    Ok(true_font_sizes(&out))
}

/// plotters' SVG backend writes every font at its size ÷ 1.24 (its
/// estimate of a font's ascent), so an exported chart's text came out at
/// 81 % of what the chart laid out and the canvas shows (a 12 px tick
/// label at 9.7 px). Each `font-size` is put back to the size drawn.
fn true_font_sizes(svg: &str) -> String {
    const KEY: &str = "font-size=\"";
    let mut out = String::with_capacity(svg.len());
    let mut rest = svg;
    while let Some(i) = rest.find(KEY) {
        let (head, tail) = rest.split_at(i + KEY.len());
        out.push_str(head);
        let end = tail.find('"').unwrap_or(tail.len());
        match tail[..end].parse::<f64>() {
            Ok(size) => out.push_str(&format!("{}", (size * 1.24 * 1e6).round() / 1e6)),
            Err(_) => out.push_str(&tail[..end]),
        }
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
}
