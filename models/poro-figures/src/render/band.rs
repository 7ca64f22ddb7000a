//! A horizontal band of a larger canvas: a drawing backend that presents the full canvas size
//! but keeps only the rows `top .. top + height` of it, in an inner backend of the band's size.
//!
//! Every coordinate is moved up by `top` and handed to the inner backend, which discards what
//! falls outside it. Only the primitives the bitmap backend implements itself (pixels,
//! lines, rectangles) are forwarded; paths, circles, polygons and text are rasterised by the
//! drawing crate's shared routines on top of them, as they are on the bitmap backend, so a
//! band holds the same pixels as the same rows of the whole canvas drawn at once.

use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, DrawingBackend, DrawingErrorKind,
};

/// Rows `top ..` of a canvas of `size` pixels, kept in `inner`.
pub struct Band<B: DrawingBackend> {
    inner: B,
    top: i32,
    size: (u32, u32),
}

impl<B: DrawingBackend> Band<B> {
    /// The band of `inner`'s height starting at row `top` of a canvas of `size` pixels.
    pub fn new(inner: B, top: i32, size: (u32, u32)) -> Self {
        Self { inner, top, size }
    }

    fn shift(&self, (x, y): BackendCoord) -> BackendCoord {
        (x, y - self.top)
    }
}

impl<B: DrawingBackend> DrawingBackend for Band<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.size
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.present()
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let p = self.shift(point);
        self.inner.draw_pixel(p, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let (a, b) = (self.shift(from), self.shift(to));
        self.inner.draw_line(a, b, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let (a, b) = (self.shift(upper_left), self.shift(bottom_right));
        self.inner.draw_rect(a, b, style, fill)
    }
}
