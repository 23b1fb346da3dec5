//! The legend box of every chart, placed where it hides the least data:
//! each figure collects its legend's labels and the data it draws in a
//! [`Legend`], and [`Legend::draw`] tries the chart's preferred spot first,
//! then the corners and edges, and takes the first that covers the fewest
//! drawn points (as matplotlib's `loc="best"` does), so a study of other
//! heights or another damper does not get its points hidden behind it.

use plotters::coord::CoordTranslate;
use plotters::element::MultiLineText;
use plotters::prelude::*;

use super::style::{DrawResult, FAMILY, MARK, TICK};

/// Where the box goes in the plotting area; plotters' own layout of
/// [`SeriesLabelPosition`], 5 px from the edges.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spot {
    UpperRight,
    UpperLeft,
    LowerRight,
    LowerLeft,
    MiddleRight,
    MiddleLeft,
    UpperMiddle,
    LowerMiddle,
    /// The box's upper-left corner, px from the plotting area's: the
    /// positions between the named ones (see [`best_spot`]).
    At(i32, i32),
}

impl Spot {
    /// The order tried after a chart's preferred spots.
    pub const ALL: [Spot; 8] = [Spot::UpperRight, Spot::UpperLeft, Spot::LowerRight, Spot::LowerLeft, Spot::MiddleRight, Spot::MiddleLeft, Spot::UpperMiddle, Spot::LowerMiddle];

    fn position(self) -> SeriesLabelPosition {
        match self {
            Spot::UpperRight => SeriesLabelPosition::UpperRight,
            Spot::UpperLeft => SeriesLabelPosition::UpperLeft,
            Spot::LowerRight => SeriesLabelPosition::LowerRight,
            Spot::LowerLeft => SeriesLabelPosition::LowerLeft,
            Spot::MiddleRight => SeriesLabelPosition::MiddleRight,
            Spot::MiddleLeft => SeriesLabelPosition::MiddleLeft,
            Spot::UpperMiddle => SeriesLabelPosition::UpperMiddle,
            Spot::LowerMiddle => SeriesLabelPosition::LowerMiddle,
            Spot::At(x, y) => SeriesLabelPosition::Coordinate(x, y),
        }
    }

    /// The box's upper-left corner, px from the plotting area's, for a box
    /// of `size` in an area of `area` (as plotters lays it out).
    fn corner(self, size: (i32, i32), area: (i32, i32)) -> (i32, i32) {
        if let Spot::At(x, y) = self {
            return (x, y);
        }
        let x = match self {
            Spot::UpperLeft | Spot::MiddleLeft | Spot::LowerLeft => 5,
            Spot::UpperMiddle | Spot::LowerMiddle => (area.0 - size.0) / 2,
            _ => area.0 - size.0 - 5,
        };
        let y = match self {
            Spot::UpperLeft | Spot::UpperMiddle | Spot::UpperRight => 5,
            Spot::MiddleLeft | Spot::MiddleRight => (area.1 - size.1) / 2,
            _ => area.1 - size.1 - 5,
        };
        (x, y)
    }
}

/// A chart's legend entries and the drawn data, in backend pixels, that
/// the box should not hide.
#[derive(Debug, Default)]
pub struct Legend {
    labels: Vec<String>,
    avoid: Vec<(i32, i32)>,
}

impl Legend {
    /// Records a legend entry; returns its text for plotters' `.label`.
    pub fn entry(&mut self, label: impl Into<String>) -> String {
        let l = label.into();
        self.labels.push(l.clone());
        l
    }

    /// Data points (markers, error-bar ends) drawn at `pts`.
    pub fn points<DB: DrawingBackend, CT: CoordTranslate>(&mut self, chart: &ChartContext<'_, DB, CT>, pts: impl IntoIterator<Item = CT::From>) {
        self.avoid.extend(pts.into_iter().map(|p| chart.as_coord_spec().translate(&p)));
    }

    /// A line through `pts`, sampled every 4 px, so that a box across it
    /// counts as hiding it in proportion to its length under the box.
    pub fn line<DB: DrawingBackend, CT: CoordTranslate>(&mut self, chart: &ChartContext<'_, DB, CT>, pts: impl IntoIterator<Item = CT::From>) {
        let px: Vec<(i32, i32)> = pts.into_iter().map(|p| chart.as_coord_spec().translate(&p)).collect();
        for w in px.windows(2) {
            let (a, b) = (w[0], w[1]);
            let n = ((b.0 - a.0).abs().max((b.1 - a.1).abs()) / 4).max(1);
            for k in 0..n {
                self.avoid.push((a.0 + (b.0 - a.0) * k / n, a.1 + (b.1 - a.1) * k / n));
            }
        }
        self.avoid.extend(px.last());
    }

    /// Pixels (a glyph drawn relative to a data point, say).
    pub fn pixels(&mut self, px: impl IntoIterator<Item = (i32, i32)>) {
        self.avoid.extend(px);
    }

    /// Draws the box (white, framed) at the first of `preferred`, then of
    /// [`Spot::ALL`], that hides the fewest recorded points.
    pub fn draw<'a, DB, CT>(&self, chart: &mut ChartContext<'a, DB, CT>, preferred: &[Spot]) -> DrawResult
    where
        DB: DrawingBackend + 'a,
        DB::ErrorType: 'static,
        CT: CoordTranslate,
    {
        let font: TextStyle = (FAMILY, TICK).into_font().into();
        let mut text = MultiLineText::<_, &str>::new((0, 0), &font);
        for l in &self.labels {
            text.push_line(l.as_str());
        }
        let (w, h) = text.estimate_dimension().map_err(|e| format!("legend text: {e:?}"))?;
        // plotters' box: the text, 30 px of glyphs, a 10 px margin about both
        let size = (w + 30 + 20, h + 20);
        let area = chart.plotting_area();
        let (aw, ah) = area.dim_in_pixel();
        let base = area.get_base_pixel();
        let local: Vec<(i32, i32)> = self.avoid.iter().map(|p| (p.0 - base.0, p.1 - base.1)).collect();
        let spot = best_spot(size, (aw as i32, ah as i32), &local, preferred);
        chart
            .configure_series_labels()
            .position(spot.position())
            .label_font((FAMILY, TICK))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()?;
        Ok(())
    }
}

/// The spot for a box of `size` px in an area of `area` px that covers the
/// fewest of `points` (px from the area's corner; a marker's half-size of
/// margin about the box): `preferred` first, then [`Spot::ALL`], then the
/// left, middle and right of the area at ten heights between its top and
/// bottom spots, the first of the fewest winning.
pub fn best_spot(size: (i32, i32), area: (i32, i32), points: &[(i32, i32)], preferred: &[Spot]) -> Spot {
    let pad = MARK as i32 + 1;
    let covered = |s: Spot| {
        let (x, y) = s.corner(size, area);
        points.iter().filter(|p| p.0 >= x - pad && p.0 <= x + size.0 + pad && p.1 >= y - pad && p.1 <= y + size.1 + pad).count()
    };
    let mut best: Option<(usize, Spot)> = None;
    let (top, bottom) = (5, area.1 - size.1 - 5);
    let between: Vec<Spot> = (1..10)
        .flat_map(|k| {
            let y = top + (bottom - top) * k / 10;
            [area.0 - size.0 - 5, 5, (area.0 - size.0) / 2].map(|x| Spot::At(x, y))
        })
        .collect();
    for s in preferred.iter().chain(Spot::ALL.iter()).chain(&between).copied() {
        let n = covered(s);
        if best.is_none_or(|(b, _)| n < b) {
            best = Some((n, s));
        }
    }
    best.map_or(Spot::UpperRight, |b| b.1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_box_goes_to_the_preferred_spot_unless_it_hides_data_there() {
        let (size, area) = ((200, 80), (800, 500));
        // nothing drawn: the preferred spot
        assert_eq!(best_spot(size, area, &[], &[Spot::MiddleRight]), Spot::MiddleRight);
        assert_eq!(best_spot(size, area, &[], &[]), Spot::UpperRight);
        // a point under the upper right box (x 595–795, y 5–85): the next
        // free spot in order, the upper left
        assert_eq!(best_spot(size, area, &[(700, 40)], &[Spot::UpperRight]), Spot::UpperLeft);
        // within a marker's reach of the box's edge counts as hidden
        assert_eq!(best_spot(size, area, &[(590, 40)], &[Spot::UpperRight]), Spot::UpperLeft);
        assert_eq!(best_spot(size, area, &[(580, 40)], &[Spot::UpperRight]), Spot::UpperRight);
        // data everywhere along the top and the bottom: the middle right,
        // which hides the fewest
        let mut pts: Vec<(i32, i32)> = (0..800).step_by(4).flat_map(|x| [(x, 30), (x, 470)]).collect();
        pts.push((10, 250));
        assert_eq!(best_spot(size, area, &pts, &[Spot::UpperRight]), Spot::MiddleRight);
        // the named spots all hide something, a height between them nothing
        let mut pts: Vec<(i32, i32)> = [(700, 40), (100, 40), (400, 40), (700, 460), (100, 460), (400, 460), (700, 250), (100, 250)].to_vec();
        pts.extend([(400, 250)]);
        let s = best_spot(size, area, &pts, &[Spot::UpperRight]);
        let Spot::At(x, y) = s else { panic!("{s:?}") };
        assert!(x == 595 && !(y - 6..=y + 86).contains(&40) && !(y - 6..=y + 86).contains(&250), "{s:?}");
        // where spots hide as much, the first in order: a point in the upper
        // right and one in the upper left, the lower right free
        assert_eq!(best_spot(size, area, &[(700, 40), (100, 40)], &[Spot::UpperRight]), Spot::LowerRight);
    }
}
