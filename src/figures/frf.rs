//! FRF figures (paper §4–5): Fig. 2 (the FRF at three box heights with the
//! fitted Eq. 5), Fig. 3 (the same FRFs with the empty box and the added-mass
//! system) and the frequency-by-frequency M_eff(ω), C_eff(ω) beside the fits.
//! The curves are [`FigureData::frf_curves`]: the paper's three heights at
//! C = 7.6 by default, any dashpot and heights of the sweep where the
//! experiment's `figure_curves` names them.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::FigureData;
use super::legend::{Legend, Spot};
use super::style::{self, render, DrawResult, Figure, BLUE_, GREEN_, RED_};
use super::FigureError;
use crate::analysis::Numerator;
use crate::io::analysis::FrfRow;

#[derive(Clone, Copy)]
enum Marker {
    Square,
    Circle,
    Diamond,
}

/// The curves of `d.frf_curves` as (Lz, marker, colour): the first three
/// in `palette` (the paper's colours for its three heights), any more in
/// the colours after the paper's.
fn styled(d: &FigureData, palette: [RGBColor; 3]) -> Vec<(f64, Marker, RGBColor)> {
    let marks = [Marker::Square, Marker::Circle, Marker::Diamond];
    d.frf_curves.lz.iter().enumerate().map(|(i, &lz)| (lz, marks[i % 3], if i < 3 { palette[i] } else { style::SERIES[i % style::SERIES.len()] })).collect()
}

type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>;

/// How a point was obtained, for its marker.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// A DEM run whose window is steady: filled.
    Steady,
    /// A DEM run flagged not steady: filled, crossed.
    Unsteady,
    /// The rigid-bed shortcut, no DEM run: hollow.
    Rigid,
}

fn kind(r: &FrfRow) -> Kind {
    if r.point.n_periods == 0 && r.point.window_s == 0.0 {
        Kind::Rigid
    } else if r.point.steady {
        Kind::Steady
    } else {
        Kind::Unsteady
    }
}

/// The marker `m` centred at `at` (pixels), filled or outlined as `st` says
/// (a polygon is always filled, so the outlined diamond is a closed path).
fn glyph<DB: DrawingBackend>(m: Marker, at: (i32, i32), st: ShapeStyle) -> DynElement<'static, DB, (i32, i32)> {
    let (x, y) = at;
    let s = style::MARK as i32;
    let d = s + 2;
    let diamond = vec![(x, y - d), (x + d, y), (x, y + d), (x - d, y)];
    match m {
        Marker::Square => Rectangle::new([(x - s, y - s), (x + s, y + s)], st).into_dyn(),
        Marker::Circle => Circle::new((x, y), s, st).into_dyn(),
        Marker::Diamond if st.filled => Polygon::new(diamond, st).into_dyn(),
        Marker::Diamond => PathElement::new([diamond.clone(), vec![diamond[0]]].concat(), st).into_dyn(),
    }
}

/// The two strokes of the cross over an unsteady point's marker, half-size
/// `k` pixels, about (0, 0): white, inside the filled marker, so the
/// marker's colour and shape still say which curve the point is on.
fn cross(k: i32) -> (PathElement<(i32, i32)>, PathElement<(i32, i32)>) {
    let st = WHITE.stroke_width(2);
    (PathElement::new(vec![(-k, -k), (k, k)], st), PathElement::new(vec![(-k, k), (k, -k)], st))
}

/// Markers at `pts` with a legend entry: filled where a steady DEM run gave
/// the point, filled and crossed where the run was flagged not steady,
/// hollow where the rigid shortcut gave it (no DEM run).
fn markers<'a, DB: DrawingBackend + 'a>(chart: &mut Chart<'a, DB>, m: Marker, pts: &[(f64, f64, Kind)], c: RGBColor, label: String, lg: &mut Legend) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let s = style::MARK as i32;
    let mut labelled = false;
    for kind in [Kind::Rigid, Kind::Steady, Kind::Unsteady] {
        let these: Vec<(f64, f64)> = pts.iter().filter(|p| p.2 == kind).map(|p| (p.0, p.1)).collect();
        if these.is_empty() {
            continue;
        }
        lg.points(chart, these.iter().copied());
        if kind == Kind::Rigid {
            // white inside, so a hollow marker reads as hollow over others
            chart.draw_series(these.iter().map(|&p| EmptyElement::at(p) + glyph::<DB>(m, (0, 0), WHITE.filled())))?;
        }
        let st = if kind == Kind::Rigid { c.stroke_width(2) } else { c.filled() };
        let ann = chart.draw_series(these.iter().map(|&p| EmptyElement::at(p) + glyph::<DB>(m, (0, 0), st)))?;
        if !labelled {
            labelled = true;
            let fill = c.filled();
            ann.label(lg.entry(label.clone())).legend(move |(x, y)| glyph::<DB>(m, (x + 12, y), fill));
        }
        if kind == Kind::Unsteady {
            let k = s - 1;
            chart.draw_series(these.iter().map(|&p| {
                let (a, b) = cross(k);
                EmptyElement::at(p) + a + b
            }))?;
        }
    }
    Ok(())
}

/// Legend entries (grey) for the marker kinds present in `rows`.
fn kind_key<'a, DB: DrawingBackend + 'a>(chart: &mut Chart<'a, DB>, rows: &[&FrfRow], lg: &mut Legend) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let s = style::MARK as i32;
    let g = style::GREY;
    if rows.iter().any(|r| kind(r) == Kind::Rigid) {
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
            .label(lg.entry("hollow: rigid bed, no DEM run"))
            .legend(move |(x, y)| Circle::new((x + 12, y), s, g.stroke_width(2)));
    }
    if rows.iter().any(|r| kind(r) == Kind::Unsteady) {
        chart
            .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
            .label(lg.entry("crossed: run not steady"))
            .legend(move |(x, y)| {
                let (a, b) = cross(s - 1);
                EmptyElement::at((x + 12, y)) + Circle::new((0, 0), s, g.filled()) + a + b
            });
    }
    Ok(())
}

fn missing(figure: &str, what: String) -> FigureError {
    FigureError::MissingData { figure: figure.into(), what, fix: "add it to the experiment's sweep".into() }
}

fn fine_grid(lo: f64, hi: f64) -> Vec<f64> {
    (0..=600).map(|i| lo + (hi - lo) * i as f64 / 600.0).collect()
}

struct FrfFigure<'a> {
    d: &'a FigureData,
    /// (Lz, marker, colour)
    curves: Vec<(f64, Marker, RGBColor)>,
    with_references: bool,
    caption: String,
}

impl Figure for FrfFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let d = self.d;
        let k = &d.consts;
        let c0 = d.frf_curves.c;
        let pts: Vec<_> = self.curves.iter().flat_map(|&(lz, _, _)| d.curve(c0, lz)).collect();
        let fmax = pts.iter().map(|r| r.point.f).fold(0.0, f64::max).max(20.0);
        let fmin = pts.iter().map(|r| r.point.f).fold(f64::INFINITY, f64::min).min(fmax / 2.0);
        let fs = fine_grid(fmin.max(0.1), fmax);
        let empty = k.model(c0, Numerator::Primary);
        let mut ys: Vec<f64> = pts.iter().map(|r| r.point.x).collect();
        let data_top = ys.iter().cloned().fold(0.0, f64::max);
        if !self.with_references {
            // the fitted peaks, up to 1.6 times the data's top
            let model = k.model(c0, d.numerator);
            for &(lz, _, _) in &self.curves {
                if let Some(fit) = d.fit(c0, lz) {
                    let peak = fs.iter().map(|&f| model.amplitude(2.0 * std::f64::consts::PI * f, fit.fit.m_eff, fit.fit.c_eff)).fold(0.0, f64::max);
                    ys.push(peak.min(1.6 * data_top));
                }
            }
        }
        if self.with_references {
            // the references can peak far above the data; show them up to twice its top
            let top = ys.iter().cloned().fold(0.0, f64::max) * 2.0;
            ys.push(fs.iter().map(|&f| empty.amplitude(2.0 * std::f64::consts::PI * f, k.m, c0)).fold(0.0, f64::max).min(top));
        }
        let yr = 0.0..style::range(ys, 0.08).end;
        let mut chart = ChartBuilder::on(root)
            .caption(&self.caption, (style::FAMILY, style::CAPTION))
            .margin(16)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(fmin..fmax, yr.clone())?;
        chart
            .configure_mesh()
            .x_desc("drive frequency f (Hz)")
            .y_desc("response amplitude X (m)")
            .label_style((style::FAMILY, style::TICK))
            .axis_desc_style((style::FAMILY, style::LABEL))
            .y_label_formatter(&|v| format!("{v:.3}"))
            .draw()?;
        let clip = |v: f64| v.min(yr.end);
        let mut lg = Legend::default();
        if self.with_references {
            let w = |f: f64| 2.0 * std::f64::consts::PI * f;
            lg.line(&chart, fs.iter().map(|&f| (f, clip(empty.amplitude(w(f), k.m, c0)))));
            lg.line(&chart, fs.iter().map(|&f| (f, clip(empty.amplitude(w(f), k.m + k.mp, c0)))));
            chart
                .draw_series(LineSeries::new(fs.iter().map(|&f| (f, clip(empty.amplitude(w(f), k.m, c0)))), BLACK.stroke_width(style::LINE)))?
                .label(lg.entry("no particles (M, C)"))
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], BLACK.stroke_width(style::LINE)));
            chart
                .draw_series(DashedLineSeries::new(
                    fs.iter().map(|&f| (f, clip(empty.amplitude(w(f), k.m + k.mp, c0)))),
                    8,
                    5,
                    BLACK.stroke_width(style::LINE),
                ))?
                .label(lg.entry("added mass (M + m_p, C)"))
                .legend(|(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (9, 0)], BLACK.stroke_width(style::LINE))
                        + PathElement::new(vec![(15, 0), (24, 0)], BLACK.stroke_width(style::LINE))
                });
        }
        let mut unconverged = false;
        for &(lz, m, c) in &self.curves {
            let pts = d.curve(c0, lz);
            let label = format!("Lz = {lz} m");
            let xy: Vec<(f64, f64, Kind)> = pts.iter().map(|r| (r.point.f, r.point.x, kind(r))).collect();
            markers(&mut chart, m, &xy, c, label, &mut lg)?;
            if !self.with_references {
                if let Some(fit) = d.fit(c0, lz) {
                    let model = k.model(c0, d.numerator);
                    let w = |f: f64| 2.0 * std::f64::consts::PI * f;
                    let curve = fs.iter().map(|&f| (f, clip(model.amplitude(w(f), fit.fit.m_eff, fit.fit.c_eff))));
                    lg.line(&chart, curve.clone());
                    if fit.fit.converged {
                        chart.draw_series(LineSeries::new(curve, c.stroke_width(style::LINE)))?;
                    } else {
                        // the fits `pdlab run` warned of: dashed, as in Figs. 4 and 5's hollow markers
                        unconverged = true;
                        chart.draw_series(DashedLineSeries::new(curve, 6, 6, c.stroke_width(style::LINE)))?;
                    }
                }
            }
        }
        if unconverged {
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
                .label(lg.entry("dashed: the fit did not converge"))
                .legend(|(x, y)| {
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (6, 0)], BLACK.stroke_width(style::LINE))
                        + PathElement::new(vec![(12, 0), (18, 0)], BLACK.stroke_width(style::LINE))
                });
        }
        let rows: Vec<&FrfRow> = self.curves.iter().flat_map(|&(lz, _, _)| d.curve(c0, lz)).collect();
        kind_key(&mut chart, &rows, &mut lg)?;
        lg.draw(&mut chart, &[Spot::UpperRight])?;
        Ok(())
    }
}

fn check(d: &FigureData, figure: &str) -> Result<(), FigureError> {
    let c = d.frf_curves.c;
    for &lz in &d.frf_curves.lz {
        if d.curve(c, lz).is_empty() {
            return Err(missing(figure, format!("the FRF at C = {c}, Lz = {lz} m")));
        }
    }
    Ok(())
}

/// Fig. 2: the FRFs of `d.frf_curves` (the paper's Lz = 0.057, 0.1225 and
/// 0.372 m at C = 7.6 unless the experiment's `figure_curves` says otherwise)
/// with the fits.
pub fn fig2(d: &FigureData, out: &Path) -> Result<Vec<PathBuf>, FigureError> {
    check(d, "fig2")?;
    let f = FrfFigure {
        d,
        curves: styled(d, [GREEN_, BLUE_, RED_]),
        with_references: false,
        caption: format!("FRF with particle damper and Eq. 5 fits (C = {} N s/m){}", d.frf_curves.c, d.group_note()),
    };
    render(out, "fig2", (900, 650), &f)
}

/// Fig. 3: the same FRFs with the empty box and the added-mass system.
pub fn fig3(d: &FigureData, out: &Path) -> Result<Vec<PathBuf>, FigureError> {
    check(d, "fig3")?;
    let f = FrfFigure {
        d,
        curves: styled(d, [RED_, GREEN_, BLUE_]),
        with_references: true,
        caption: format!("FRF against the empty box and the added mass (C = {} N s/m){}", d.frf_curves.c, d.group_note()),
    };
    render(out, "fig3", (900, 650), &f)
}

struct AddedMass<'a> {
    d: &'a FigureData,
}

impl Figure for AddedMass<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let d = self.d;
        let (m, mp) = (d.consts.m, d.consts.mp);
        let c0 = d.frf_curves.c;
        let panels = root.split_evenly((2, 1));
        let curves = styled(d, [GREEN_, BLUE_, RED_]);
        let pts: Vec<_> = curves.iter().flat_map(|&(lz, _, _)| d.curve(c0, lz)).collect();
        let fr = style::range(pts.iter().map(|r| r.point.f), 0.04);
        for (pi, area) in panels.iter().enumerate() {
            let value = |r: &crate::io::analysis::FrfRow| if pi == 0 { m + r.point.m_add } else { (c0 + r.point.c_add) / c0 };
            let fitted = |f: &crate::io::analysis::FitRow| if pi == 0 { f.fit.m_eff } else { f.fit.c_eff / c0 };
            let mut ys: Vec<f64> = pts.iter().map(|r| value(r)).collect();
            ys.extend(curves.iter().filter_map(|&(lz, _, _)| d.fit(c0, lz)).map(fitted));
            if pi == 0 {
                ys.extend([m, m + mp]);
            }
            let yr = style::range(ys, 0.08);
            let (cap, ydesc) = if pi == 0 {
                (format!("Frequency-by-frequency M + m_add (markers) and the fitted M_eff (lines), C = {c0} N s/m{}", d.group_note()), "effective mass (kg)")
            } else {
                ("(C + c_add)/C (markers) and the fitted C_eff/C (lines)".to_string(), "C_eff / C")
            };
            let mut chart = ChartBuilder::on(area)
                .caption(&cap, (style::FAMILY, style::LABEL))
                .margin(14)
                .x_label_area_size(45)
                .y_label_area_size(75)
                .build_cartesian_2d(fr.clone(), yr)?;
            chart
                .configure_mesh()
                .x_desc("drive frequency f (Hz)")
                .y_desc(ydesc)
                .label_style((style::FAMILY, style::TICK))
                .axis_desc_style((style::FAMILY, style::LABEL))
                .draw()?;
            let mut lg = Legend::default();
            for &(lz, mk, c) in &curves {
                let cp = d.curve(c0, lz);
                let xy: Vec<(f64, f64, Kind)> = cp.iter().map(|r| (r.point.f, value(r), kind(r))).collect();
                markers(&mut chart, mk, &xy, c, format!("Lz = {lz} m"), &mut lg)?;
                if let Some(f) = d.fit(c0, lz) {
                    let v = fitted(f);
                    lg.line(&chart, [(fr.start, v), (fr.end, v)]);
                    chart.draw_series(LineSeries::new([(fr.start, v), (fr.end, v)], c.stroke_width(style::LINE)))?;
                }
            }
            let g = style::GREY;
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
                .label(lg.entry(if pi == 0 { "lines: fitted M_eff (Eq. 5), Lz's colour" } else { "lines: fitted C_eff / C (Eq. 5), Lz's colour" }))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], g.stroke_width(style::LINE)));
            // the levels over the fitted lines, so M stays visible where a
            // fitted M_eff lies on it
            if pi == 0 {
                style::mass_levels(&mut chart, fr.clone(), m, mp, &mut lg)?;
            }
            if pi == 0 {
                let rows: Vec<&FrfRow> = curves.iter().flat_map(|&(lz, _, _)| d.curve(c0, lz)).collect();
                kind_key(&mut chart, &rows, &mut lg)?;
            }
            lg.draw(&mut chart, &[if pi == 0 { Spot::MiddleRight } else { Spot::UpperRight }])?;
        }
        Ok(())
    }
}

/// The frequency-by-frequency added mass and damping of the three Lz of
/// Fig. 2, beside the fitted M_eff and C_eff.
pub fn added_mass(d: &FigureData, out: &Path) -> Result<Vec<PathBuf>, FigureError> {
    check(d, "added-mass")?;
    render(out, "added-mass", (900, 1000), &AddedMass { d })
}
