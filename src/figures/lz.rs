//! Figures against the box height (paper §5): Fig. 4 (C_eff/C), Fig. 5
//! (M_eff with the lines M and M + m_p), each for both dashpots (and each
//! group of curves, see [`super::data`]) with error bars of one asymptotic
//! standard error; [`meff_panel`] also draws Fig. 6(h).

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::{fits_of, FigureData};
use crate::io::analysis::FitRow;
use super::legend::{Legend, Spot};
use super::style::{self, render, DrawResult, Figure};
use super::FigureError;

/// Colours of the lines (paper: blue 7.6, green 26.3), then more for groups.
fn colour(i: usize) -> RGBColor {
    style::SERIES[i % style::SERIES.len()]
}

#[derive(Clone, Copy, PartialEq)]
enum Quantity {
    DampingRatio,
    Mass,
}

/// One line of a panel: a group's fits at one dashpot.
struct Line<'a> {
    label: String,
    c: f64,
    fits: Vec<&'a FitRow>,
}

/// The lines of a panel: for each group (first group first), one per
/// dashpot; labelled with the group where there are several.
fn lines(d: &FigureData) -> Vec<Line<'_>> {
    let groups = d.groups();
    let named = groups.len() > 1;
    let mut out = Vec::new();
    for (name, _, fits) in groups {
        for c in d.dashpots() {
            let fits = fits_of(fits, c);
            if fits.is_empty() {
                continue;
            }
            let label = if named { format!("C = {c} N s/m, {name}") } else { format!("C = {c} N s/m") };
            out.push(Line { label, c, fits });
        }
    }
    out
}

/// The levels M and M + m_p of every group, each distinct value once; where
/// the groups differ in one, each of its levels is labelled with its value,
/// and with its group where only one group has it.
fn levels(d: &FigureData) -> (Vec<(f64, String)>, Vec<(f64, String)>) {
    let groups = d.groups();
    let mut m: Vec<(f64, Vec<&str>)> = Vec::new();
    let mut mp: Vec<(f64, Vec<&str>)> = Vec::new();
    for (name, k, _) in &groups {
        for (list, v) in [(&mut m, k.m), (&mut mp, k.m + k.mp)] {
            match list.iter_mut().find(|(x, _)| *x == v) {
                Some((_, names)) => names.push(name),
                None => list.push((v, vec![name])),
            }
        }
    }
    let label = |list: Vec<(f64, Vec<&str>)>, what: &str| {
        let one = list.len() == 1;
        list.into_iter()
            .map(|(v, names)| {
                let text = match names.as_slice() {
                    _ if one => what.to_string(),
                    [only] => format!("{what} = {v:.3} kg, {only}"),
                    _ => format!("{what} = {v:.3} kg"),
                };
                (v, text)
            })
            .collect()
    };
    (label(m, "M"), label(mp, "M + m_p"))
}

/// One panel of a quantity against Lz for every group and dashpot; `marks`
/// are (Lz, letter) arrows of Fig. 6(h) on the first line.
/// `title`: the caption's size, [`style::CAPTION`] for a figure of its own,
/// [`style::LABEL`] for a panel of one.
fn panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, d: &FigureData, q: Quantity, caption: &str, title: u32, marks: &[(f64, String)]) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let value = |c: f64, v: f64| if q == Quantity::DampingRatio { v / c } else { v };
    let lines = lines(d);
    let (m_levels, mp_levels) = levels(d);
    // per line, per fit: (Lz, value, its error, converged); a fit that did
    // not converge has no meaningful error, so none is drawn or ranged
    let pts: Vec<Vec<(f64, f64, f64, bool)>> = lines
        .iter()
        .map(|l| {
            l.fits
                .iter()
                .map(|f| {
                    let (v, se) = if q == Quantity::Mass { (f.fit.m_eff, f.fit.m_eff_se) } else { (f.fit.c_eff, f.fit.c_eff_se) };
                    let se = if f.fit.converged { se } else { 0.0 };
                    (f.lz, v, se, f.fit.converged)
                })
                .collect()
        })
        .collect();
    let unconverged = pts.iter().flatten().any(|p| !p.3);
    let mut xs = Vec::new();
    let mut ys = Vec::new();
    for (l, line) in lines.iter().zip(&pts) {
        for &(lz, v, se, _) in line {
            xs.push(lz);
            ys.push(value(l.c, v - se.min(v.abs())));
            ys.push(value(l.c, v + se.min(v.abs())));
        }
    }
    if q == Quantity::Mass {
        ys.extend(m_levels.iter().chain(&mp_levels).map(|l| l.0));
    }
    let xr = style::range(xs, 0.05);
    let mut yr = style::range(ys, 0.08);
    if !marks.is_empty() {
        // room above the highest point for the arrows and their letters
        yr.end += 0.12 * (yr.end - yr.start);
    }
    // with several groups the legend has a row per group and dashpot (and
    // level): it goes to the upper right, above the data, in headroom made
    // for it (the paper's four rows fit beside the data as they are)
    let crowded = !d.others.is_empty();
    if crowded {
        let rows = lines.len() + if q == Quantity::Mass { m_levels.len() + mp_levels.len() } else { 0 } + usize::from(unconverged);
        let frac = legend_share(rows, area.dim_in_pixel().1);
        yr.end += frac / (1.0 - frac) * (yr.end - yr.start);
    }
    let mut chart = ChartBuilder::on(area)
        .caption(caption, (style::FAMILY, title))
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(75)
        .build_cartesian_2d(xr.clone(), yr)?;
    let ydesc = if q == Quantity::Mass { "effective mass M_eff (kg)" } else { "C_eff / C" };
    // one number of decimals for every Lz tick (plotters' ten or so ticks)
    let xdec = style::decimals_for((xr.end - xr.start) / 10.0);
    chart
        .configure_mesh()
        .x_desc("box height Lz (m)")
        .y_desc(ydesc)
        .x_label_formatter(&|v| style::tick(*v, xdec))
        .label_style((style::FAMILY, style::TICK))
        .axis_desc_style((style::FAMILY, style::LABEL))
        .draw()?;
    let mut lg = Legend::default();
    if q == Quantity::Mass {
        style::levels(&mut chart, xr.clone(), &m_levels, &mp_levels, &mut lg)?;
    }
    let mut all: Vec<Vec<(f64, f64, f64)>> = Vec::new();
    for (i, (l, line)) in lines.iter().zip(&pts).enumerate() {
        let col = colour(i);
        let drawn: Vec<(f64, f64, f64)> = line.iter().map(|&(lz, v, se, _)| (lz, value(l.c, v), value(l.c, se))).collect();
        let ok = |k: usize| line[k].3;
        lg.line(&chart, drawn.iter().map(|p| (p.0, p.1)));
        lg.points(&chart, drawn.iter().flat_map(|p| [(p.0, p.1 - p.2), (p.0, p.1 + p.2)]));
        chart
            .draw_series(LineSeries::new(drawn.iter().map(|p| (p.0, p.1)), col.stroke_width(style::LINE)))?
            .label(lg.entry(l.label.clone()))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], col.stroke_width(style::LINE)));
        chart.draw_series(drawn.iter().enumerate().filter(|&(k, _)| ok(k)).map(|(_, p)| ErrorBar::new_vertical(p.0, p.1 - p.2, p.1, p.1 + p.2, col.stroke_width(1), 8)))?;
        chart.draw_series(drawn.iter().enumerate().map(|(k, p)| if ok(k) { Circle::new((p.0, p.1), 3, col.filled()) } else { Circle::new((p.0, p.1), 5, col.stroke_width(2)) }))?;
        all.push(drawn);
    }
    if unconverged {
        // hollow markers: the fits `pdlab run` warned of
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
            .label(lg.entry("hollow: the fit did not converge (no error bar)"))
            .legend(|(x, y)| Circle::new((x + 12, y), 5, BLACK.stroke_width(2)));
    }
    // the arrows of Fig. 6(h): at each marked height, down onto the highest
    // of the curves' points there (error bar included), so no arrow crosses
    // a marker; drawn last, over the legend, which avoids them
    let arrows: Vec<(f64, f64, &String)> = marks
        .iter()
        .filter_map(|(lz, letter)| {
            let at = |p: &&(f64, f64, f64)| (p.0 - lz).abs() <= 5e-3 * lz;
            all.first().and_then(|first| first.iter().find(at))?;
            let top = all.iter().filter_map(|pts| pts.iter().find(at)).map(|p| p.1 + p.2).fold(f64::NEG_INFINITY, f64::max);
            Some((*lz, top, letter))
        })
        .collect();
    for &(lz, top, _) in &arrows {
        let (x, y) = chart.backend_coord(&(lz, top));
        lg.pixels((0..=52).step_by(4).map(|dy| (x, y - dy)));
    }
    // the paper's rows fit beside the data at the middle right; a crowded
    // legend goes to the headroom made for it at the upper right
    lg.draw(&mut chart, &[if q == Quantity::Mass && !crowded { Spot::MiddleRight } else { Spot::UpperRight }])?;
    for &(lz, top, letter) in &arrows {
        let style_ = TextStyle::from((style::FAMILY, style::LABEL).into_font()).color(&style::RED_);
        chart.draw_series([
            (EmptyElement::at((lz, top))
                + PathElement::new(vec![(0, -8), (0, -30)], style::RED_.stroke_width(2))
                + Polygon::new(vec![(-4, -12), (4, -12), (0, -6)], style::RED_.filled())
                + Text::new(letter.clone(), (-6, -52), style_)),
        ])?;
    }
    Ok(())
}

/// The share of a panel `height` px tall that a legend of `rows` entries
/// takes at its top: about 21 px a row (TICK text and its spacing) and 16 px
/// of border, over the plot's height (the panel less its caption, margins
/// and axis labels, about 110 px); at most 0.6.
fn legend_share(rows: usize, height: u32) -> f64 {
    let plot = (height as f64 - 110.0).max(100.0);
    ((rows as f64 * 21.0 + 16.0) / plot).min(0.6)
}

/// Fig. 6(h) and Fig. 5's panel: M_eff against Lz with marked heights.
pub fn meff_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, d: &FigureData, caption: &str, marks: &[(f64, String)]) -> DrawResult
where
    DB::ErrorType: 'static,
{
    panel(area, d, Quantity::Mass, caption, style::LABEL, marks)
}

struct LzFigure<'a> {
    d: &'a FigureData,
    q: Quantity,
    caption: &'static str,
}

impl Figure for LzFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        panel(root, self.d, self.q, self.caption, style::CAPTION, &[])
    }
}

fn check(d: &FigureData, figure: &str) -> Result<(), FigureError> {
    if d.fits.len() < 2 {
        return Err(FigureError::MissingData {
            figure: figure.into(),
            what: "fits at two or more box heights".into(),
            fix: "sweep box.lz over several values (and drive.f over at least 3 frequencies)".into(),
        });
    }
    Ok(())
}

/// Fig. 4: C_eff/C against Lz for both C, with error bars.
pub fn fig4(d: &FigureData, out: &Path) -> Result<Vec<PathBuf>, FigureError> {
    check(d, "fig4")?;
    render(out, "fig4", (900, 650), &LzFigure { d, q: Quantity::DampingRatio, caption: "Effective damping relative to the primary dashpot" })
}

/// Fig. 5: M_eff against Lz for both C, with error bars and M, M + m_p.
pub fn fig5(d: &FigureData, out: &Path) -> Result<Vec<PathBuf>, FigureError> {
    check(d, "fig5")?;
    render(out, "fig5", (900, 650), &LzFigure { d, q: Quantity::Mass, caption: "Effective mass against box height" })
}
