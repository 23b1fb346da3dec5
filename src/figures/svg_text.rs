//! SVG whose text is drawn as glyph outlines of the embedded font, so an SVG
//! renders the same on any viewer, with or without that font installed (a
//! `<text font-family=…>` element would fall back to whatever the viewer has).
//! [`OutlinedSvg`] wraps plotters' SVG backend: every call goes through
//! unchanged except `draw_text`, which leaves a numbered placeholder `<text>`
//! in the document (so the drawing order is kept) and the glyph outlines
//! beside it; [`finish`] swaps each placeholder for its `<path>`.
//! The layout — advance widths, kerning, the anchor, the rotation, the
//! baseline at half the font size below the anchor point — is that of the
//! bitmap backend, so the PNG and the SVG of a figure put text in the same
//! place. Used by [`super::style::render`].

use ab_glyph::{Font, FontRef, OutlineCurve, ScaleFont};
use plotters::prelude::*;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontTransform};

/// An SVG backend writing into a string, text as outlines.
pub struct OutlinedSvg<'a> {
    inner: SVGBackend<'a>,
    font: FontRef<'static>,
    /// Path data and fill of each text drawn so far, by placeholder number
    /// (shared with the caller: the drawing area owns the backend).
    texts: Texts,
}

/// The outlines of the texts of one figure, for [`finish`].
pub type Texts = std::rc::Rc<std::cell::RefCell<Vec<(String, BackendColor)>>>;

const OPEN: char = '\u{E000}';
const CLOSE: char = '\u{E001}';

impl<'a> OutlinedSvg<'a> {
    /// Writes into `buf` (complete once the backend is dropped); the texts'
    /// outlines go to `texts`.
    pub fn new(buf: &'a mut String, size: (u32, u32), font: &'static [u8], texts: Texts) -> Self {
        OutlinedSvg {
            inner: SVGBackend::with_string(buf, size),
            font: FontRef::try_from_slice(font).expect("the embedded font is a valid TrueType file"),
            texts,
        }
    }

    /// The pixel-space SVG path of `text` at `size` px, anchored at `pos`.
    fn outline(&self, text: &str, size: f64, h: HPos, v: VPos, trans: FontTransform, pos: BackendCoord) -> String {
        let font = self.font.as_scaled(size as f32);
        let (sx, sy) = (font.h_scale_factor() as f64, font.v_scale_factor() as f64);
        // the layout box of plotters' ab_glyph font: advances and kerning wide,
        // size / 1.24 high
        let mut width = 0f32;
        let mut prev = None;
        for c in text.chars() {
            let id = font.glyph_id(c);
            width += font.h_advance(id);
            if let Some(p) = prev {
                width += font.kern(p, id);
            }
            prev = Some(id);
        }
        let (w, ht) = (width as i32, (size / 1.24) as i32);
        let dx = match h {
            HPos::Left => 0,
            HPos::Right => -w,
            HPos::Center => -w / 2,
        } as f64;
        let dy = match v {
            VPos::Top => 0,
            VPos::Center => -ht / 2,
            VPos::Bottom => -ht,
        } as f64;
        let place = |x: f64, y: f64| -> (f64, f64) {
            let (x, y) = (x + dx, y + dy);
            let (x, y) = match trans {
                FontTransform::None => (x, y),
                FontTransform::Rotate90 => (-y, x),
                FontTransform::Rotate180 => (-x, -y),
                FontTransform::Rotate270 => (y, -x),
            };
            (pos.0 as f64 + x, pos.1 as f64 + y)
        };
        let mut d = String::new();
        let mut x_shift = 0f64;
        let mut prev = None;
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(p) = prev {
                x_shift += font.kern(p, id) as f64;
            }
            prev = Some(id);
            if let Some(o) = self.font.outline(id) {
                // font units, y up → pixels, y down, baseline at size/2
                let px = |p: ab_glyph::Point| place(x_shift + p.x as f64 * sx, size / 2.0 - p.y as f64 * sy);
                let mut last: Option<ab_glyph::Point> = None;
                for curve in &o.curves {
                    let (start, end) = match *curve {
                        OutlineCurve::Line(a, b) | OutlineCurve::Quad(a, _, b) | OutlineCurve::Cubic(a, _, _, b) => (a, b),
                    };
                    if last != Some(start) {
                        if last.is_some() {
                            d.push('Z');
                        }
                        let (x, y) = px(start);
                        d += &format!("M{x:.2} {y:.2}");
                    }
                    match *curve {
                        OutlineCurve::Line(_, b) => {
                            let (x, y) = px(b);
                            d += &format!("L{x:.2} {y:.2}");
                        }
                        OutlineCurve::Quad(_, c1, b) => {
                            let ((x1, y1), (x, y)) = (px(c1), px(b));
                            d += &format!("Q{x1:.2} {y1:.2} {x:.2} {y:.2}");
                        }
                        OutlineCurve::Cubic(_, c1, c2, b) => {
                            let ((x1, y1), (x2, y2), (x, y)) = (px(c1), px(c2), px(b));
                            d += &format!("C{x1:.2} {y1:.2} {x2:.2} {y2:.2} {x:.2} {y:.2}");
                        }
                    }
                    last = Some(end);
                }
                if last.is_some() {
                    d.push('Z');
                }
            }
            x_shift += font.h_advance(id) as f64;
        }
        d
    }
}

/// Replaces each placeholder `<text>` element of `svg` by the `<path>` of its
/// outlines (fill as the text's colour).
pub fn finish(svg: &str, texts: &[(String, BackendColor)]) -> String {
    let mut out = String::with_capacity(svg.len() + texts.iter().map(|t| t.0.len() + 64).sum::<usize>());
    let mut rest = svg;
    while let Some(a) = rest.find("<text") {
        let Some(len) = rest[a..].find("</text>") else { break };
        let element = &rest[a..a + len + "</text>".len()];
        out += &rest[..a];
        let k = element.find(OPEN).and_then(|i| {
            let tail = &element[i + OPEN.len_utf8()..];
            tail.find(CLOSE).and_then(|j| tail[..j].parse::<usize>().ok())
        });
        match k.and_then(|k| texts.get(k)) {
            Some((d, c)) => {
                let (r, g, b) = c.rgb;
                out += &format!("<path d=\"{d}\" fill=\"#{r:02X}{g:02X}{b:02X}\" fill-opacity=\"{}\" fill-rule=\"nonzero\"/>", c.alpha);
            }
            None => out += element,
        }
        rest = &rest[a + element.len()..];
    }
    out += rest;
    out
}

impl DrawingBackend for OutlinedSvg<'_> {
    type ErrorType = <SVGBackend<'static> as DrawingBackend>::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.present()
    }
    fn draw_pixel(&mut self, p: BackendCoord, c: BackendColor) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_pixel(p, c)
    }
    fn draw_line<S: BackendStyle>(&mut self, a: BackendCoord, b: BackendCoord, s: &S) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_line(a, b, s)
    }
    fn draw_rect<S: BackendStyle>(&mut self, a: BackendCoord, b: BackendCoord, s: &S, fill: bool) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_rect(a, b, s, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, path: I, s: &S) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_path(path, s)
    }
    fn draw_circle<S: BackendStyle>(&mut self, c: BackendCoord, r: u32, s: &S, fill: bool) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_circle(c, r, s, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(&mut self, vert: I, s: &S) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.fill_polygon(vert, s)
    }
    fn blit_bitmap(&mut self, pos: BackendCoord, (iw, ih): (u32, u32), src: &[u8]) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.blit_bitmap(pos, (iw, ih), src)
    }
    fn draw_text<S: BackendTextStyle>(&mut self, text: &str, style: &S, pos: BackendCoord) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 || text.is_empty() {
            return Ok(());
        }
        let a = style.anchor();
        let d = self.outline(text, style.size(), a.h_pos, a.v_pos, style.transform(), pos);
        let k = self.texts.borrow().len();
        self.texts.borrow_mut().push((d, color));
        self.inner.draw_text(&format!("{OPEN}{k}{CLOSE}"), style, pos)
    }
}
