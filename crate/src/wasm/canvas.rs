//! A plotters backend for an HTML canvas that measures text on the canvas.
//!
//! Drawing is `plotters_canvas::CanvasBackend`'s, unchanged. Only text
//! measurement differs (`chart::measured`): plotters' web font code sizes a
//! label by appending a `<span>` to the document and reading its offset box,
//! which makes the browser lay out the whole page for every axis label
//! (dozens a chart; the first after the page's tables changed took long on
//! a cold page, on the main thread). Here a label's width is the 2D
//! context's `measureText(text).width` and its height the font's ascent +
//! descent (`fontBoundingBoxAscent + fontBoundingBoxDescent`), the same line
//! box the span had; both are rounded to whole pixels, as offset sizes are.
//! No layout is forced.
//!
//! Chart legends are drawn by [`crate::chart::legend`], which measures through
//! the backend too (plotters' own legend measures through the span).

use plotters_canvas::CanvasBackend;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

use crate::chart::measured::{Font, Measure, MeasureError, Measured};

/// Text measured on a canvas's 2D context.
pub struct Context(CanvasRenderingContext2d);

impl Measure for Context {
    fn text_size(&self, text: &str, font: &Font) -> Result<(u32, u32), MeasureError> {
        // The font string CanvasBackend::draw_text sets before filling.
        self.0
            .set_font(&format!("{} {}px {}", font.style, font.size, font.family));
        let m = self
            .0
            .measure_text(text)
            .map_err(|e| MeasureError(format!("{e:?}")))?;
        let height = m.font_bounding_box_ascent() + m.font_bounding_box_descent();
        Ok((m.width().round() as u32, height.round() as u32))
    }
}

/// A canvas and its 2D context; see the module doc.
pub type Canvas = Measured<CanvasBackend, Context>;

impl Canvas {
    /// `None` when the canvas gives no 2D context.
    pub fn new(canvas: HtmlCanvasElement) -> Option<Self> {
        let context = canvas.get_context("2d").ok()??.dyn_into().ok()?;
        let inner = CanvasBackend::with_canvas_object(canvas)?;
        Some(Measured {
            inner,
            measure: Context(context),
        })
    }

    /// The canvas's 2D context, for what plotters does not draw (images).
    pub fn context(&self) -> &CanvasRenderingContext2d {
        &self.measure.0
    }
}
