//! Fig. 6 (paper §5): over the last three steady periods of each published
//! run (`publish.timeseries`, in its order: the paper's seven runs near
//! resonance at C = 7.6 in `experiments/paper.yaml`), the floor and ceiling
//! of the box, the granular bed as a band between its lowest and highest
//! particle (their surfaces: centres ∓ r, so a bed at rest touches the
//! floor line), and F_part; the last panel is M_eff against Lz with the
//! runs' heights marked ((h) for the paper's seven).

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::{FigureData, Series};
use super::lz::meff_panel;
use super::style::{self, render, DrawResult, Figure, BED, BLUE_};
use super::FigureError;

/// Periods shown per panel.
const PERIODS: f64 = 3.0;

/// The letter of panel `i`: a, b, …, z, then aa, ab, ….
fn letter(i: usize) -> String {
    let l = |k: usize| char::from(b'a' + (k % 26) as u8);
    if i < 26 {
        l(i).to_string()
    } else {
        format!("{}{}", l(i / 26 - 1), l(i))
    }
}

/// The steadiness of the run behind `s`: (steady, spread), as the series
/// records it (its own run, a dedicated longer one where
/// `publish.timeseries_duration` asks), else its FRF point's.
fn steadiness(d: &FigureData, s: &Series) -> Option<(bool, f64)> {
    s.steady.or_else(|| d.frf.iter().find(|r| r.c == s.c && r.lz == s.lz && r.point.f == s.f).map(|r| (r.point.steady, r.point.spread)))
}

fn run_panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, s: &Series, radius: f64, letter: &str, steady: Option<(bool, f64)>, with_c: bool, group: &str) -> DrawResult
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
            {
                let at = if with_c { format!("({letter}) C = {} N s/m, Lz = {} m, f = {} Hz", s.c, s.lz, s.f) } else { format!("({letter}) Lz = {} m, f = {} Hz", s.lz, s.f) };
                let at = if group.is_empty() { at } else { format!("{at}, {group}") };
                match steady {
                    // the analysis's own flag: X of the window's halves differ by more than the tolerance
                    Some((false, spread)) => format!("{at} — not steady (halves differ {:.1}%)", 100.0 * spread),
                    _ => at,
                }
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
        .map(|&i| (s.t[i] - t0, s.z[i] + s.z_high[i] + radius))
        .chain(idx.iter().rev().map(|&i| (s.t[i] - t0, s.z[i] + s.z_low[i] - radius)))
        .collect();
    c.draw_series([Polygon::new(band, BED.mix(0.85).filled())])?;
    c.draw_series(LineSeries::new(idx.iter().map(|&i| (s.t[i] - t0, s.z[i])), BLACK.stroke_width(style::LINE)))?;
    c.draw_series(LineSeries::new(idx.iter().map(|&i| (s.t[i] - t0, s.z[i] + s.lz)), BLACK.stroke_width(style::LINE)))?;
    let fr = style::range(idx.iter().map(|&i| s.f_part[i]), 0.06);
    // about six force ticks, with no more decimals than tell them apart
    let fdec = style::decimals_for((fr.end - fr.start) / 6.0);
    let mut c = ChartBuilder::on(&bottom).margin(8).x_label_area_size(40).y_label_area_size(70).build_cartesian_2d(tr, fr)?;
    c.configure_mesh()
        .x_desc("t − t_0 (s), t_0 three periods before the end")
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
        let present: Vec<(String, &Series)> = self.d.series.iter().enumerate().map(|(i, s)| (letter(i), s)).collect();
        // the dashpot in each title where the runs do not share one
        let with_c = self.d.series.iter().any(|s| s.c != self.d.series[0].c);
        // a key line above the grid says what every run panel draws
        let (key, grid) = root.split_vertically(KEY);
        let items: [(&str, RGBColor); 3] =
            [("floor and ceiling of the box", BLACK), ("the bed: lowest to highest particle (surfaces)", BED), ("F_part, the particles' force on the box", BLUE_)];
        let mut x = 80;
        for (text, colour) in items {
            key.draw(&Rectangle::new([(x, 14), (x + 30, 24)], colour.filled()))?;
            key.draw(&Text::new(text, (x + 38, 10), (style::FAMILY, style::TICK).into_font()))?;
            x += 40 + 9 * text.chars().count() as i32 + 40;
        }
        let cells = grid.split_evenly((rows(present.len()), 2));
        for (k, (letter, s)) in present.iter().enumerate() {
            run_panel(&cells[k], s, self.d.consts.radius, letter, steadiness(self.d, s), with_c, self.d.run_group(s.group.as_deref()))?;
        }
        let marks = marks(&self.d.series);
        // (h) in the cell after the last run panel, so no cell stays empty
        meff_panel(&cells[present.len()], self.d, &format!("({}) M_eff against Lz; arrows: the panels", letter(present.len())), &marks)?;
        Ok(())
    }
}

/// The arrows of the M_eff(Lz) panel: (Lz, the letters of the runs at it),
/// in the panels' order; runs at one height (two groups, or two
/// frequencies) share one arrow, "a, b".
fn marks(series: &[Series]) -> Vec<(f64, String)> {
    let mut marks: Vec<(f64, String)> = Vec::new();
    for (i, s) in series.iter().enumerate() {
        match marks.iter_mut().find(|(lz, _)| *lz == s.lz) {
            Some((_, l)) => *l = format!("{l}, {}", letter(i)),
            None => marks.push((s.lz, letter(i))),
        }
    }
    marks
}

/// Rows of the 2-column grid for `n` run panels and (h).
fn rows(n: usize) -> usize {
    (n + 2) / 2
}

/// Height of the key line above the grid, px.
const KEY: u32 = 36;

/// Fig. 6: a panel per published run (at least one), and M_eff(Lz).
pub fn fig6(d: &FigureData, out: &Path) -> Result<Vec<PathBuf>, FigureError> {
    if d.series.is_empty() {
        return Err(FigureError::MissingData {
            figure: "fig6".into(),
            what: "the time series of at least one run (the paper's: C = 7.6; Lz, f = 0.042, 14.5 … 0.372, 15.0)".into(),
            fix: "list them under publish.timeseries".into(),
        });
    }
    render(out, "fig6", (1400, 500 * rows(d.series.len()) as u32 + KEY), &Fig6 { d })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_at_one_height_share_an_arrow_and_letters_run_past_z() {
        let at = |lz: f64| Series { lz, ..Default::default() };
        let m = marks(&[at(0.03), at(0.04), at(0.03), at(0.05)]);
        assert_eq!(m, [(0.03, "a, c".to_string()), (0.04, "b".into()), (0.05, "d".into())]);
        assert_eq!((letter(0), letter(25), letter(26), letter(27)), ("a".into(), "z".into(), "aa".into(), "ab".into()));
    }
}
