//! Legends drawn through the backend, so a canvas measures its labels on
//! the canvas (plotters' own legend measures them through the page's DOM,
//! see `wasm::canvas`): a box in a corner of the plot area, or rows of
//! keys in a strip above it, where they hide no data.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::draw_error;
use crate::error::Error;

/// One legend row: a line sample in its series' style (a filled swatch
/// for a shaded area), then the label.
pub(crate) struct Key<'a> {
    pub label: &'a str,
    pub style: ShapeStyle,
}

impl Key<'_> {
    /// The sample of `style`, 18 px wide (× `scale`), centred on `mid`.
    fn sample<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        (x, mid): (i32, i32),
        width: i32,
        scale: f64,
    ) -> Result<(), Error>
    where
        DB::ErrorType: 'static,
    {
        if self.style.filled {
            let h = (4.0 * scale).round() as i32;
            area.draw(&Rectangle::new(
                [(x, mid - h), (x + width, mid + h)],
                self.style,
            ))
            .map_err(draw_error)
        } else {
            area.draw(&PathElement::new(
                vec![(x, mid), (x + width, mid)],
                self.style,
            ))
            .map_err(draw_error)
        }
    }
}

/// Keys laid out in rows across a strip `width` px wide: each key's
/// top-left corner (relative to the strip) and the strip's height.
pub(crate) fn rows<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    keys: &[Key],
    font: &TextStyle,
    scale: f64,
    width: i32,
) -> Result<(Vec<(i32, i32)>, i32), Error>
where
    DB::ErrorType: 'static,
{
    let px = |v: f64| (v * scale).round() as i32;
    let (gap, column) = (px(16.0), px(24.0));
    let row = (font.font.get_size() * 1.4).round() as i32;
    let (mut x, mut y) = (0, 0);
    let mut at = Vec::with_capacity(keys.len());
    for k in keys {
        let (w, _) = area.estimate_text_size(k.label, font).map_err(draw_error)?;
        let w = column + w as i32;
        if x > 0 && x + w > width {
            (x, y) = (0, y + row);
        }
        at.push((x, y));
        x += w + gap;
    }
    Ok((at, if keys.is_empty() { 0 } else { y + row }))
}

/// Draws `keys` at the places [`rows`] gave, from `origin` (backend pixels
/// of `area`).
pub(crate) fn draw_rows<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    keys: &[Key],
    at: &[(i32, i32)],
    origin: (i32, i32),
    font: &TextStyle,
    scale: f64,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    let px = |v: f64| (v * scale).round() as i32;
    let row = (font.font.get_size() * 1.4).round() as i32;
    for (k, &(dx, dy)) in keys.iter().zip(at) {
        let (x, y) = (origin.0 + dx, origin.1 + dy);
        k.sample(area, (x, y + row / 2), px(18.0), scale)?;
        let (_, th) = area.estimate_text_size(k.label, font).map_err(draw_error)?;
        area.draw(&Text::new(
            k.label,
            (x + px(24.0), y + (row - th as i32) / 2),
            font.clone(),
        ))
        .map_err(draw_error)?;
    }
    Ok(())
}

/// Where a legend sits in the plot area.
pub(crate) enum Corner {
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
        let (w, h) = area.estimate_text_size(k.label, font).map_err(draw_error)?;
        rows.push(((i as f64 * row).round() as i32, w as i32, h as i32));
    }
    let text_w = rows.iter().map(|r| r.1).max().unwrap_or(0);
    let text_h = rows.last().map_or(0, |r| r.0 + r.2);
    let (w, h) = (text_w + column + 2 * margin, text_h + 2 * margin);
    let (aw, ah) = area.dim_in_pixel();
    let (x0, y0) = match corner {
        Corner::UpperRight => (aw as i32 - w - edge, edge),
        Corner::MiddleRight => (aw as i32 - w - edge, (ah as i32 - h) / 2),
    };
    let bounds = [(x0, y0), (x0 + w, y0 + h)];
    area.draw(&Rectangle::new(bounds, WHITE.mix(0.85).filled()))
        .map_err(draw_error)?;
    area.draw(&Rectangle::new(bounds, border))
        .map_err(draw_error)?;
    for (k, &(dy, _, th)) in keys.iter().zip(&rows) {
        let (x, y) = (x0 + margin, y0 + margin + dy);
        area.draw(&Text::new(k.label, (x + column, y), font.clone()))
            .map_err(draw_error)?;
        k.sample(area, (x, y + th / 2), sample, scale)?;
    }
    Ok(())
}
