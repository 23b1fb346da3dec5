//! The speed-against-error figure of a comparison experiment (issue 6):
//! for each setting, the largest |ΔM_eff|/m_p (a) and |ΔC_eff|/C_eff (b)
//! over the checked curves against the measured core-seconds per run, with
//! the goals as dashed lines and the Pareto front of (cost, score) joined.
//! Reads `comparison.parquet` and `cost.parquet` (see
//! [`crate::experiment::compare`]).

use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::data::FigureData;
use super::labels;
use super::legend::{Legend, Spot};
use super::style::{self, render, DrawResult, Figure, BLUE_, GREY, RED_};
use super::FigureError;
use crate::experiment::compare::{pareto, GOAL_C_REL, GOAL_M_MP};

/// One setting of the comparison, as drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct SettingPoint {
    pub setting: String,
    pub role: String,
    /// Measured core-seconds per run.
    pub cost: f64,
    pub dm_mp: f64,
    pub dc_rel: f64,
    pub score: f64,
    /// It ran every checked curve (a partial setting joins no front).
    pub full: bool,
}

/// Reads the comparison tables of `dir` (None if it is not a comparison).
pub fn load(dir: &Path) -> Result<Option<Vec<SettingPoint>>, FigureError> {
    let (cp, cs) = (dir.join("comparison.parquet"), dir.join("cost.parquet"));
    if !cp.is_file() || !cs.is_file() {
        return Ok(None);
    }
    let e = |x: polars::error::PolarsError| FigureError::Tables { dir: dir.to_path_buf(), error: x.to_string() };
    let read = |p: &Path| crate::io::read_parquet(p).map_err(|x| FigureError::Tables { dir: dir.to_path_buf(), error: x.to_string() });
    let (a, b) = (read(&cp)?, read(&cs)?);
    let text = |df: &polars::prelude::DataFrame, n: &str| -> Result<Vec<String>, FigureError> {
        Ok(df.column(n).map_err(e)?.str().map_err(e)?.into_no_null_iter().map(str::to_string).collect())
    };
    let f = |df: &polars::prelude::DataFrame, n: &str| crate::io::f64_column(df, n).map_err(e);
    let (names, roles) = (text(&a, "setting")?, text(&a, "role")?);
    // settings measured against another than the reference (windows of a
    // long run, the same shortcut against longer runs) are not on this figure
    let reference = names.iter().zip(&roles).find(|(_, r)| *r == "reference").map(|(n, _)| n.clone()).unwrap_or_default();
    let against = if a.get_column_names().iter().any(|c| c.as_str() == "against") { text(&a, "against")? } else { vec![reference.clone(); names.len()] };
    let (dm, dc, score) = (f(&a, "max_abs_dm_eff_mp")?, f(&a, "max_abs_dc_eff_rel")?, f(&a, "score")?);
    let (cost_names, cost) = (text(&b, "setting")?, f(&b, "core_s_per_run")?);
    let full: Vec<bool> = a
        .column("all_curves")
        .map_err(e)?
        .bool()
        .map_err(e)?
        .into_no_null_iter()
        .collect();
    Ok(Some(
        (0..names.len())
            .filter(|&i| against[i] == reference)
            .map(|i| SettingPoint {
                setting: names[i].clone(),
                role: roles[i].clone(),
                cost: cost_names.iter().position(|n| n == &names[i]).map_or(f64::NAN, |j| cost[j]),
                dm_mp: dm[i],
                dc_rel: dc[i],
                score: score[i],
                full: full[i],
            })
            .collect(),
    ))
}

struct Pareto<'a> {
    pts: &'a [SettingPoint],
}

fn panel<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, pts: &[SettingPoint], mass: bool, caption: &str) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let err = |p: &SettingPoint| if mass { p.dm_mp } else { p.dc_rel };
    let goal = if mass { GOAL_M_MP } else { GOAL_C_REL };
    let shown: Vec<&SettingPoint> = pts.iter().filter(|p| p.cost.is_finite() && err(p).is_finite()).collect();
    let costs: Vec<f64> = shown.iter().map(|p| p.cost).collect();
    let lo = costs.iter().copied().fold(f64::INFINITY, f64::min).max(1e-3) / 1.6;
    let hi = costs.iter().copied().fold(0.0, f64::max).max(lo * 4.0) * 1.6;
    let ymax = shown.iter().map(|p| err(p)).fold(2.0 * goal, f64::max) * 1.15;
    let mut chart = ChartBuilder::on(area)
        .caption(caption, (style::FAMILY, style::CAPTION))
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(75)
        .build_cartesian_2d((lo..hi).log_scale(), 0.0..ymax)?;
    chart
        .configure_mesh()
        .x_desc("measured cost per run (core-seconds, log)")
        .x_labels(6)
        .x_label_formatter(&|v| if *v >= 10.0 { format!("{v:.0}") } else if *v >= 1.0 { format!("{v:.1}") } else { format!("{v:.2}") })
        .y_desc(if mass { "max |ΔM_eff| / m_p" } else { "max |ΔC_eff| / C_eff" })
        .label_style((style::FAMILY, style::TICK))
        .axis_desc_style((style::FAMILY, style::LABEL))
        .draw()?;
    let mut lg = Legend::default();
    lg.line(&chart, [(lo, goal), (hi, goal)]);
    chart
        .draw_series(DashedLineSeries::new([(lo, goal), (hi, goal)], 6, 4, BLACK.stroke_width(1)))?
        .label(lg.entry(format!("goal {goal}, or twice a curve's scatter where larger")))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], BLACK.stroke_width(1)));
    let items: Vec<(f64, f64)> = shown.iter().map(|p| if p.role == "shortcut" && p.full { (p.cost, p.score) } else { (f64::NAN, f64::NAN) }).collect();
    let front = pareto(&items);
    let mut line: Vec<(f64, f64)> = shown.iter().zip(&front).filter(|(_, &f)| f).map(|(p, _)| (p.cost, err(p))).collect();
    line.sort_by(|a, b| a.0.total_cmp(&b.0));
    lg.line(&chart, line.iter().copied());
    chart
        .draw_series(LineSeries::new(line, RED_.stroke_width(style::LINE)))?
        .label(lg.entry("Pareto front (cost, score)"))
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], RED_.stroke_width(style::LINE)));
    // labels placed so that they do not cover each other: the reference and
    // the front first, then by cost
    let mut order: Vec<usize> = (0..shown.len()).collect();
    order.sort_by_key(|&i| (!(shown[i].role == "reference" || front[i]), (shown[i].cost * 1e3) as i64));
    let names: Vec<String> =
        shown.iter().map(|p| if p.full { p.setting.clone() } else { format!("{} (partial)", p.setting) }).collect();
    let plot = chart.plotting_area();
    let (xr, yr) = plot.get_pixel_range();
    let bounds = labels::Rect { x: xr.start, y: yr.start, w: xr.end - xr.start, h: yr.end - yr.start };
    let font = TextStyle::from((style::FAMILY, style::TICK).into_font());
    let mut anchors = Vec::new();
    let mut sizes = Vec::new();
    for &i in &order {
        anchors.push(chart.backend_coord(&(shown[i].cost, err(shown[i]))));
        let (w, h) = plot.estimate_text_size(&names[i], &font).unwrap_or((8 * names[i].len() as u32, style::TICK));
        sizes.push((w as i32, h as i32));
    }
    let offsets = labels::place(&anchors, &sizes, bounds, style::MARK as i32);
    // the markers and their name labels (each label's box, sampled)
    for ((a, o), s) in anchors.iter().zip(&offsets).zip(&sizes) {
        lg.pixels([*a]);
        let (x0, y0) = (a.0 + o.0, a.1 + o.1);
        lg.pixels((0..=s.0).step_by(6).flat_map(|dx| [(x0 + dx, y0), (x0 + dx, y0 + s.1)]));
    }
    for (k, &i) in order.iter().enumerate() {
        let p = shown[i];
        let col = match p.role.as_str() {
            "reference" => BLACK,
            "scatter" => GREY,
            _ if front[i] => RED_,
            _ => BLUE_,
        };
        let at = (p.cost, err(p));
        let font = font.clone().color(&col);
        // a setting that ran only some curves: hollow, and named so
        let fill = if p.full { col.filled() } else { col.stroke_width(2) };
        if let Some((from, to)) = labels::leader(anchors[k], offsets[k], sizes[k], style::MARK as i32) {
            let rel = |q: (i32, i32)| (q.0 - anchors[k].0, q.1 - anchors[k].1);
            chart.draw_series([EmptyElement::at(at) + PathElement::new(vec![rel(from), rel(to)], col.mix(0.5).stroke_width(1))])?;
        }
        chart.draw_series([EmptyElement::at(at) + Circle::new((0, 0), style::MARK, fill) + Text::new(names[i].clone(), offsets[k], font)])?;
    }
    lg.draw(&mut chart, &[Spot::UpperRight])?;
    Ok(())
}

impl Figure for Pareto<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        let (a, b) = root.split_horizontally(root.dim_in_pixel().0 / 2);
        panel(&a, self.pts, true, "(a) effective mass error against cost")?;
        panel(&b, self.pts, false, "(b) effective damping error against cost")?;
        Ok(())
    }
}

/// The speed-against-error figure (`speed-error`): black is the reference
/// (zero error by definition, drawn for its cost), grey its own scatter
/// (another seed), red the Pareto front of the shortcuts, blue the others;
/// hollow marks ran only some of the checked curves and join no front. Only
/// the settings measured against the reference are drawn.
pub fn speed_error(d: &FigureData, out: &Path) -> Result<Vec<PathBuf>, FigureError> {
    let Some(pts) = &d.comparison else {
        return Err(FigureError::MissingData {
            figure: "speed-error".into(),
            what: "the tables of a comparison".into(),
            fix: "add a `compare` section with settings to the experiment".into(),
        });
    };
    render(out, "speed-error", (1400, 560), &Pareto { pts })
}
