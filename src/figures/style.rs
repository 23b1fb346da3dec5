//! The one style of every figure — the embedded font, colours, line widths,
//! marker sizes — and [`render`], which draws one figure function into a PNG
//! and an SVG of the same size.

use std::path::{Path, PathBuf};
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::legend::Legend;
use super::FigureError;

/// DejaVu Sans (Bitstream Vera licence, see assets/fonts/DejaVu-LICENSE.txt).
static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// The family name every text element uses.
pub const FAMILY: &str = "sans-serif";

/// Registers the embedded font (once per process).
pub fn init() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        for style in [FontStyle::Normal, FontStyle::Bold, FontStyle::Italic, FontStyle::Oblique] {
            plotters::style::register_font(FAMILY, style, FONT).unwrap_or_else(|_| panic!("the embedded font is a valid TrueType file"));
        }
    });
}

pub const CAPTION: u32 = 26;
pub const LABEL: u32 = 20;
pub const TICK: u32 = 16;
pub const LINE: u32 = 2;
pub const MARK: u32 = 5;

pub const BLUE_: RGBColor = RGBColor(31, 119, 180);
pub const GREEN_: RGBColor = RGBColor(44, 160, 44);
pub const RED_: RGBColor = RGBColor(214, 39, 40);
/// The colours of successive lines of one figure (Tableau 10 order after the
/// paper's blue, green and red).
pub const SERIES: [RGBColor; 8] = [
    BLUE_,
    GREEN_,
    RED_,
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];
pub const GREY: RGBColor = RGBColor(110, 110, 110);
pub const BED: RGBColor = RGBColor(255, 187, 120);

/// The drawing signature of every figure.
pub type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// A figure: one drawing for any backend.
pub trait Figure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static;
}

/// Draws `f` into `<out>/<stem>.png` and `<out>/<stem>.svg`, `size` pixels,
/// each through a temporary file and a rename.
pub fn render(out: &Path, stem: &str, size: (u32, u32), f: &impl Figure) -> Result<Vec<PathBuf>, FigureError> {
    init();
    std::fs::create_dir_all(out).map_err(|e| FigureError::Draw { figure: stem.into(), message: format!("{}: {e}", out.display()) })?;
    let err = |e: Box<dyn std::error::Error>| FigureError::Draw { figure: stem.into(), message: e.to_string() };
    let png = out.join(format!("{stem}.png"));
    let svg = out.join(format!("{stem}.svg"));
    let tmp_png = out.join(format!(".{stem}.{}.png", std::process::id()));
    let tmp_svg = out.join(format!(".{stem}.{}.svg", std::process::id()));
    {
        let root = BitMapBackend::new(&tmp_png, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.into()))?;
        f.draw(&root).map_err(err)?;
        root.present().map_err(|e| err(e.into()))?;
    }
    {
        // text as outlines of the embedded font: no font lookup in the viewer
        let mut buf = String::new();
        let texts = super::svg_text::Texts::default();
        {
            let root = super::svg_text::OutlinedSvg::new(&mut buf, size, FONT, texts.clone()).into_drawing_area();
            root.fill(&WHITE).map_err(|e| err(e.into()))?;
            f.draw(&root).map_err(err)?;
            root.present().map_err(|e| err(e.into()))?;
        }
        std::fs::write(&tmp_svg, super::svg_text::finish(&buf, &texts.borrow()))
            .map_err(|e| FigureError::Draw { figure: stem.into(), message: format!("{}: {e}", tmp_svg.display()) })?;
    }
    for (t, p) in [(&tmp_png, &png), (&tmp_svg, &svg)] {
        std::fs::rename(t, p).map_err(|e| FigureError::Draw { figure: stem.into(), message: format!("{}: {e}", p.display()) })?;
    }
    Ok(vec![png, svg])
}

/// The reference levels M (dashed) and M + m_p (dotted), black, across
/// `x`, with legend entries that tell them apart (Fig. 5, 6(h), added mass).
pub fn mass_levels<'a, DB>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>,
    x: std::ops::Range<f64>,
    m: f64,
    mp: f64,
    lg: &mut Legend,
) -> DrawResult
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
{
    levels(chart, x, &[(m, "M".into())], &[(m + mp, "M + m_p".into())], lg)
}

/// Horizontal levels across `x`: each of `dashed` (M) and `dotted`
/// (M + m_p) with its legend label; dashed lines after the first are drawn
/// in grey, dotted lines after the first with longer gaps, so that levels
/// of several groups stay told apart.
pub fn levels<'a, DB>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>,
    x: std::ops::Range<f64>,
    dashed: &[(f64, String)],
    dotted: &[(f64, String)],
    lg: &mut Legend,
) -> DrawResult
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
{
    // legend glyphs: four segments each (the dashed one repeats its second)
    let dashed_glyph = [(0, 8), (13, 21), (13, 21), (13, 21)];
    let dotted_glyph = [(0, 2), (6, 8), (12, 14), (18, 20)];
    let wide_glyph = [(0, 2), (9, 11), (18, 20), (18, 20)];
    let lines = dashed
        .iter()
        .enumerate()
        .map(|(i, (v, n))| (*v, n, 8u32, 5u32, dashed_glyph, if i == 0 { BLACK } else { GREY }))
        .chain(dotted.iter().enumerate().map(|(i, (v, n))| (*v, n, 2, 4 + 3 * i as u32, if i == 0 { dotted_glyph } else { wide_glyph }, if i == 0 { BLACK } else { GREY })));
    for (level, name, dash, gap, segs, colour) in lines {
        lg.line(chart, [(x.start, level), (x.end, level)]);
        chart
            .draw_series(DashedLineSeries::new([(x.start, level), (x.end, level)], dash, gap, colour.stroke_width(LINE)))?
            .label(lg.entry(name.as_str()))
            .legend(move |(x0, y)| {
                let seg = |k: usize| PathElement::new(vec![(segs[k].0, 0), (segs[k].1, 0)], colour.stroke_width(LINE));
                EmptyElement::at((x0, y)) + seg(0) + seg(1) + seg(2) + seg(3)
            });
    }
    Ok(())
}

/// A tick label with `decimals` decimals, never "-0.000": a tick that rounds
/// to zero is written as zero.
pub fn tick(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    if s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.') {
        s[1..].to_string()
    } else {
        s
    }
}

/// Decimals that tell apart ticks about `step` apart (at most 6).
pub fn decimals_for(step: f64) -> usize {
    if !(step.is_finite() && step > 0.0) {
        return 3;
    }
    (-(step.log10().floor())).clamp(0.0, 6.0) as usize
}

/// A padded range over values (ignoring non-finite ones).
pub fn range(values: impl IntoIterator<Item = f64>, pad: f64) -> std::ops::Range<f64> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    let span = if hi > lo { hi - lo } else { lo.abs().max(1e-12) };
    (lo - pad * span)..(hi + pad * span)
}

#[cfg(test)]
mod tick_tests {
    use super::*;

    #[test]
    fn ticks_have_no_negative_zero_and_enough_decimals() {
        assert_eq!(tick(-0.0001, 3), "0.000");
        assert_eq!(tick(-0.02, 3), "-0.020");
        assert_eq!(tick(250.0, 0), "250");
        assert_eq!(decimals_for(200.0), 0);
        assert_eq!(decimals_for(0.02), 2);
        assert_eq!(decimals_for(0.005), 3);
    }
}
