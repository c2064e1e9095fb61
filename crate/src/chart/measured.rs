//! A plotters backend that sizes text itself, and the SVG backend every
//! export draws on.
//!
//! plotters sizes a label through the backend's `estimate_text_size`, whose
//! default asks the font: natively a fixed estimate, compiled to WASM a
//! `<span>` appended to `window.document` and measured — which lays out the
//! whole page for every label on a canvas, and panics (a trap) where there
//! is no `window` (a worker, Node, an embedding without a page).
//! [`Measured`] draws exactly as the backend it wraps and answers
//! `estimate_text_size` from its own [`Measure`]: the browser's canvas
//! measures on its 2D context (`wasm::canvas`), and [`Svg`] takes
//! plotters' native estimate on every target ([`Estimate`]) — an SVG's
//! text is laid out by whatever later shows it, so a measurement on this
//! page would be no truer, and the document is the same natively and in
//! WASM, with or without a DOM.

use plotters::prelude::{DrawingBackend, SVGBackend};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};

/// The font a label is drawn in, as plotters names it.
pub struct Font<'a> {
    /// "normal", "bold", "italic", "oblique".
    pub style: &'a str,
    /// px.
    pub size: f64,
    pub family: &'a str,
}

/// How a [`Measured`] backend sizes a label: (width, height) in whole px.
pub trait Measure {
    fn text_size(&self, text: &str, font: &Font) -> Result<(u32, u32), MeasureError>;
}

/// A measurement the text's measurer refused.
#[derive(Debug)]
pub struct MeasureError(pub String);

impl std::fmt::Display for MeasureError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "cannot measure text: {}", self.0)
    }
}

impl std::error::Error for MeasureError {}

/// plotters' native font estimate (em = size/1.24², 0.7 em a byte of the
/// label, 1.24 em high, each rounded as plotters rounds it).
pub struct Estimate;

impl Measure for Estimate {
    fn text_size(&self, text: &str, font: &Font) -> Result<(u32, u32), MeasureError> {
        let em = font.size / 1.24 / 1.24;
        let width = (em * 0.7 * text.len() as f64).round();
        let height = (em * 0.24).round() + em.round();
        Ok((width.max(0.0) as u32, height.max(0.0) as u32))
    }
}

/// The backend `B`, its text sized by `M` (module doc).
pub struct Measured<B, M> {
    pub(crate) inner: B,
    pub(crate) measure: M,
}

/// An SVG document being drawn (module doc).
pub type Svg<'a> = Measured<SVGBackend<'a>, Estimate>;

impl<'a> Svg<'a> {
    /// Draws into `out`, `size` pixels.
    pub fn with_string(out: &'a mut String, size: (u32, u32)) -> Self {
        Measured {
            inner: SVGBackend::with_string(out, size),
            measure: Estimate,
        }
    }
}

type Failure<B> = DrawingErrorKind<<B as DrawingBackend>::ErrorType>;

impl<B: DrawingBackend, M: Measure> DrawingBackend for Measured<B, M> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), Failure<B>> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), Failure<B>> {
        self.inner.present()
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<(), Failure<B>> {
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), Failure<B>> {
        self.inner.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), Failure<B>> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), Failure<B>> {
        self.inner.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), Failure<B>> {
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), Failure<B>> {
        self.inner.fill_polygon(vert, style)
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), Failure<B>> {
        self.inner.draw_text(text, style, pos)
    }

    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), Failure<B>> {
        let (face, family) = (style.style(), style.family());
        let font = Font {
            style: face.as_str(),
            size: style.size(),
            family: family.as_str(),
        };
        self.measure
            .text_size(text, &font)
            .map_err(|e| DrawingErrorKind::FontError(Box::new(e)))
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), Failure<B>> {
        self.inner.blit_bitmap(pos, size, src)
    }
}
