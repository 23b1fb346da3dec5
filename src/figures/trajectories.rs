//! Fig. 6 (paper §5): over the last three steady periods of seven runs near
//! resonance (C = 7.6), the floor and ceiling of the box, the granular bed as
//! a band between its lowest and highest particle centre, and F_part; panel
//! (h) is M_eff against Lz with the seven heights marked.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::{FigureData, Series};
use super::lz::meff_panel;
use super::style::{self, render, DrawResult, Figure, BED, BLUE_};
use super::FigureError;

/// The paper's panels: (letter, Lz m, f Hz).
pub const PANELS: [(&str, f64, f64); 7] =
    [("a", 0.042, 14.5), ("b", 0.057, 14.5), ("c", 0.087, 14.5), ("d", 0.1095, 15.0), ("e", 0.1225, 15.0), ("f", 0.147, 15.5), ("g", 0.372, 15.0)];

/// Periods shown per panel.
const PERIODS: f64 = 3.0;

fn find(d: &FigureData, lz: f64, f: f64) -> Option<&Series> {
    d.series.iter().find(|s| (s.lz - lz).abs() <= 5e-3 * lz && s.f == f)
}

/// The steadiness of the run behind `s`: (steady, spread), as the series
/// records it (its own run, a dedicated longer one where
/// `publish.timeseries_duration` asks), else its FRF point's.
fn steadiness(d: &FigureData, s: &Series) -> Option<(bool, f64)> {
    s.steady.or_else(|| d.frf.iter().find(|r| r.c == s.c && r.lz == s.lz && r.point.f == s.f).map(|r| (r.point.steady, r.point.spread)))
}

fn run_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, s: &Series, letter: &str, steady: Option<(bool, f64)>) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let t_end = s.t.last().copied().unwrap_or(0.0);
    let t0 = (t_end - PERIODS / s.f).max(s.t.first().copied().unwrap_or(0.0));
    let idx: Vec<usize> = (0..s.t.len()).filter(|&i| s.t[i] >= t0).collect();
    let (top, bottom) = area.split_vertically(area.dim_in_pixel().1 * 58 / 100);
    let tr = 0.0..(t_end - t0);
    let pos: Vec<f64> = idx.iter().flat_map(|&i| [s.z[i], s.z[i] + s.lz]).collect();
    let yr = style::range(pos, 0.06);
    let mut c = ChartBuilder::on(&top)
        .caption(
            match steady {
                // the analysis's own flag: X of the window's halves differ by more than the tolerance
                Some((false, spread)) => format!("({letter}) Lz = {} m, f = {} Hz — not steady (halves differ {:.1}%)", s.lz, s.f, 100.0 * spread),
                _ => format!("({letter}) Lz = {} m, f = {} Hz", s.lz, s.f),
            },
            (style::FAMILY, style::LABEL),
        )
        .margin(8)
        .x_label_area_size(10)
        .y_label_area_size(70)
        .build_cartesian_2d(tr.clone(), yr)?;
    c.configure_mesh()
        .y_desc("z (m)")
        .x_labels(0)
        .label_style((style::FAMILY, style::TICK))
        .axis_desc_style((style::FAMILY, style::TICK))
        .y_label_formatter(&|v| style::tick(*v, 3))
        .draw()?;
    let band: Vec<(f64, f64)> = idx
        .iter()
        .map(|&i| (s.t[i] - t0, s.z[i] + s.z_high[i]))
        .chain(idx.iter().rev().map(|&i| (s.t[i] - t0, s.z[i] + s.z_low[i])))
        .collect();
    c.draw_series([Polygon::new(band, BED.mix(0.85).filled())])?;
    c.draw_series(LineSeries::new(idx.iter().map(|&i| (s.t[i] - t0, s.z[i])), BLACK.stroke_width(style::LINE)))?;
    c.draw_series(LineSeries::new(idx.iter().map(|&i| (s.t[i] - t0, s.z[i] + s.lz)), BLACK.stroke_width(style::LINE)))?;
    let fr = style::range(idx.iter().map(|&i| s.f_part[i]), 0.06);
    // about six force ticks, with no more decimals than tell them apart
    let fdec = style::decimals_for((fr.end - fr.start) / 6.0);
    let mut c = ChartBuilder::on(&bottom).margin(8).x_label_area_size(40).y_label_area_size(70).build_cartesian_2d(tr, fr)?;
    c.configure_mesh()
        .x_desc("t − t₀ (s), t₀ three periods before the end")
        .y_desc("F_part (N)")
        .y_labels(6)
        .y_label_formatter(&|v| style::tick(*v, fdec))
        .label_style((style::FAMILY, style::TICK))
        .axis_desc_style((style::FAMILY, style::TICK))
        .draw()?;
    c.draw_series(LineSeries::new(idx.iter().map(|&i| (s.t[i] - t0, s.f_part[i])), BLUE_.stroke_width(1)))?;
    Ok(())
}

struct Fig6<'a> {
    d: &'a FigureData,
}

impl Figure for Fig6<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let present: Vec<_> = PANELS.iter().filter_map(|&(l, lz, f)| find(self.d, lz, f).map(|s| (l, lz, s))).collect();
        // a key line above the grid says what every run panel draws
        let (key, grid) = root.split_vertically(KEY);
        let items: [(&str, RGBColor); 3] =
            [("floor and ceiling of the box", BLACK), ("the bed: lowest to highest particle centre", BED), ("F_part, the particles' force on the box", BLUE_)];
        let mut x = 80;
        for (text, colour) in items {
            key.draw(&Rectangle::new([(x, 14), (x + 30, 24)], colour.filled()))?;
            key.draw(&Text::new(text, (x + 38, 10), (style::FAMILY, style::TICK).into_font()))?;
            x += 40 + 9 * text.chars().count() as i32 + 40;
        }
        let cells = grid.split_evenly((rows(present.len()), 2));
        let mut marks = Vec::new();
        for (k, (letter, lz, s)) in present.iter().enumerate() {
            run_panel(&cells[k], s, letter, steadiness(self.d, s))?;
            marks.push((*lz, letter.to_string()));
        }
        // (h) in the cell after the last run panel, so no cell stays empty
        meff_panel(&cells[present.len()], self.d, "(h) M_eff against Lz; arrows: the panels", &marks)?;
        Ok(())
    }
}

/// Rows of the 2-column grid for `n` run panels and (h).
fn rows(n: usize) -> usize {
    (n + 2) / 2
}

/// Height of the key line above the grid, px.
const KEY: u32 = 36;

/// Fig. 6: the panels whose runs the experiment published (at least one),
/// and (h).
pub fn fig6(d: &FigureData, out: &Path) -> Result<Vec<PathBuf>, FigureError> {
    if !PANELS.iter().any(|&(_, lz, f)| find(d, lz, f).is_some()) {
        return Err(FigureError::MissingData {
            figure: "fig6".into(),
            what: "the time series of at least one of its runs (C = 7.6; Lz, f = 0.042, 14.5 … 0.372, 15.0)".into(),
            fix: "list them under publish.timeseries".into(),
        });
    }
    let n = PANELS.iter().filter(|&&(_, lz, f)| find(d, lz, f).is_some()).count();
    render(out, "fig6", (1400, 500 * rows(n) as u32 + KEY), &Fig6 { d })
}
