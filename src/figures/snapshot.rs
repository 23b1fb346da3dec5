//! Fig. 1b: the particles in the box at the end of a run, seen from the
//! front (x–z) and the side (y–z), one scale for both axes and the spheres,
//! shaded by height; a bed of several species coloured by species, lighter
//! with height, with a legend.

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::FigureData;
use super::style::{self, render, DrawResult, Figure};
use super::FigureError;

struct Fig1b<'a> {
    d: &'a FigureData,
}

impl Figure for Fig1b<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let p = self.d.snapshot.as_ref().expect("checked");
        // the box and grains of the run's own group (a sweep of box.lx or
        // particles.radius makes groups of other sizes)
        let k = self.d.consts_of(p.group.as_deref());
        let group = match self.d.run_group(p.group.as_deref()) {
            "" => String::new(),
            g => format!(" ({g})"),
        };
        let at = if p.f.is_finite() { format!("Lz = {} m, f = {} Hz", p.lz, p.f) } else { format!("Lz = {} m", p.lz) };
        let kinds = p.species.as_ref().filter(|s| s.iter().any(|&k| k != s[0]));
        let colouring = if kinds.is_some() { "colour: species" } else { "colour: height" };
        let root = root.titled(&format!("Particles at the end of the run, {at}{group} ({colouring})"), (style::FAMILY, style::LABEL))?;
        let views = root.split_evenly((1, 2));
        for (vi, area) in views.iter().enumerate() {
            let (hor, width, name) = if vi == 0 { (&p.x, k.lx, "x (m)") } else { (&p.y, k.ly, "y (m)") };
            // one scale for both axes: probe the plotting area, then widen
            // the range of whichever axis has room to spare, the box centred
            let (w_px, h_px) = ChartBuilder::on(area)
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(70)
                .build_cartesian_2d(0.0..width, 0.0..p.lz)?
                .plotting_area()
                .dim_in_pixel();
            let scale = (w_px as f64 / width).min(h_px as f64 / p.lz); // px per m
            let (xs, zs) = (w_px as f64 / scale, h_px as f64 / scale);
            let xr = (-(xs - width) / 2.0)..(width + (xs - width) / 2.0);
            let mut c = ChartBuilder::on(area).margin(12).x_label_area_size(40).y_label_area_size(70).build_cartesian_2d(xr, 0.0..zs)?;
            c.configure_mesh()
                .x_desc(name)
                .y_desc("z above the floor (m)")
                .disable_mesh()
                .label_style((style::FAMILY, style::TICK))
                .axis_desc_style((style::FAMILY, style::LABEL))
                .x_labels(3)
                .draw()?;
            let r_px = |i: usize| (p.radius.as_ref().map_or(k.radius, |r| r[i]) * scale).round().max(1.0) as i32;
            // far spheres first so near ones are drawn over them
            let depth = if vi == 0 { &p.y } else { &p.x };
            let mut order: Vec<usize> = (0..hor.len()).collect();
            order.sort_by(|&a, &b| depth[b].total_cmp(&depth[a]).then(a.cmp(&b)));
            let zmax = p.z.iter().cloned().fold(1e-9, f64::max);
            let colour = |i: usize| {
                let h = (p.z[i] / zmax).clamp(0.0, 1.0);
                match kinds {
                    None => RGBColor((70.0 + 150.0 * h) as u8, (90.0 + 60.0 * h) as u8, (200.0 - 120.0 * h) as u8),
                    Some(k) => lighter(species_colour(k[i]), 0.55 * h),
                }
            };
            c.draw_series(order.iter().map(|&i| {
                EmptyElement::at((hor[i], p.z[i])) + Circle::new((0, 0), r_px(i), colour(i).filled()) + Circle::new((0, 0), r_px(i), BLACK.stroke_width(1))
            }))?;
            if let (Some(k), 0) = (kinds, vi) {
                // one legend entry per species, with its radius where the table gives it
                let mut seen: Vec<u32> = k.clone();
                seen.sort_unstable();
                seen.dedup();
                for s in seen {
                    let at = k.iter().position(|&x| x == s).unwrap_or(0);
                    let size = p.radius.as_ref().map_or(String::new(), |r| format!(", R = {} mm", r[at] * 1e3));
                    let col = species_colour(s);
                    c.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())?
                        .label(format!("species {s}{size}"))
                        .legend(move |(x, y)| Circle::new((x + 8, y), 6, col.filled()));
                }
                c.configure_series_labels()
                    .position(SeriesLabelPosition::UpperRight)
                    .background_style(WHITE.mix(0.9))
                    .border_style(BLACK)
                    .label_font((style::FAMILY, style::TICK))
                    .draw()?;
            }
            // the box as a path: plotters' SVG rectangles drop the stroke width
            c.draw_series([PathElement::new(vec![(0.0, 0.0), (width, 0.0), (width, p.lz), (0.0, p.lz), (0.0, 0.0)], BLACK.stroke_width(3))])?;
        }
        Ok(())
    }
}

/// The colour of species `k` (from 0): blue, orange, green, purple, grey,
/// then again.
fn species_colour(k: u32) -> RGBColor {
    const PALETTE: [RGBColor; 5] = [RGBColor(60, 90, 200), RGBColor(220, 120, 40), RGBColor(50, 150, 70), RGBColor(150, 60, 160), RGBColor(110, 110, 110)];
    PALETTE[k as usize % PALETTE.len()]
}

/// `c` moved a fraction `t` (0–1) of the way to white.
fn lighter(c: RGBColor, t: f64) -> RGBColor {
    let up = |v: u8| (v as f64 + (255.0 - v as f64) * t).round() as u8;
    RGBColor(up(c.0), up(c.1), up(c.2))
}

/// Fig. 1b from the published snapshot.
pub fn fig1b(d: &FigureData, out: &Path) -> Result<Vec<PathBuf>, FigureError> {
    let Some(p) = &d.snapshot else {
        return Err(FigureError::MissingData { figure: "fig1b".into(), what: "a particle snapshot".into(), fix: "set publish.snapshot".into() });
    };
    // the image keeps the box's aspect ratio (two views side by side)
    let h = 800u32;
    let w = ((2.0 * d.consts.lx / p.lz * (h as f64 - 120.0)) as u32 + 300).clamp(500, 1600);
    render(out, "fig1b", (w, h), &Fig1b { d })
}
