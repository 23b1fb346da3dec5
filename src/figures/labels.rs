//! Placement of point labels so that they do not cover each other (used by
//! the speed-against-error figure, where many settings crowd one corner).
//! A pure function of pixel geometry: each label tries a ring of positions
//! around its point, nearest first, and takes the first that overlaps no
//! label already placed, no point and leaves the plot area; where none is
//! free it takes the one of least overlap. Labels are placed in the order
//! given, so the caller puts the important ones first.

/// Rings of candidate positions around a point.
const RINGS: i32 = 9;

/// A rectangle in pixels: left, top, width, height.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rect {
    pub x: i32,
    pub y: i32,
    pub w: i32,
    pub h: i32,
}

impl Rect {
    fn overlap(&self, o: &Rect) -> i64 {
        let dx = (self.x + self.w).min(o.x + o.w) - self.x.max(o.x);
        let dy = (self.y + self.h).min(o.y + o.h) - self.y.max(o.y);
        if dx > 0 && dy > 0 {
            dx as i64 * dy as i64
        } else {
            0
        }
    }

    fn outside(&self, b: &Rect) -> i64 {
        let inside = self.overlap(b);
        self.w as i64 * self.h as i64 - inside
    }
}

/// Offsets (from each anchor, pixels, of the label's top-left corner) for
/// labels of sizes `sizes` (w, h) at `anchors`, inside `bounds`; `mark` is
/// the radius of the point marks, kept clear.
pub fn place(anchors: &[(i32, i32)], sizes: &[(i32, i32)], bounds: Rect, mark: i32) -> Vec<(i32, i32)> {
    let marks: Vec<Rect> = anchors.iter().map(|&(x, y)| Rect { x: x - mark, y: y - mark, w: 2 * mark, h: 2 * mark }).collect();
    let mut placed: Vec<Rect> = Vec::new();
    let mut out = Vec::with_capacity(anchors.len());
    for (&(ax, ay), &(w, h)) in anchors.iter().zip(sizes) {
        let gap = mark + 2;
        let mut best: Option<((i32, i32), i64)> = None;
        for (dx, dy) in candidates(w, h, gap) {
            let r = Rect { x: ax + dx, y: ay + dy, w, h };
            let cost = placed.iter().map(|p| r.overlap(p)).sum::<i64>()
                + marks.iter().map(|m| r.overlap(m)).sum::<i64>()
                + 4 * r.outside(&bounds);
            if best.map_or(true, |(_, c)| cost < c) {
                best = Some(((dx, dy), cost));
            }
            if cost == 0 {
                break;
            }
        }
        let (off, _) = best.expect("at least one candidate");
        placed.push(Rect { x: ax + off.0, y: ay + off.1, w, h });
        out.push(off);
    }
    out
}

/// Positions around a point, nearest first: right, left, above, below, then
/// the same further out (a label two rings out or more gets a leader line:
/// [`leader`]).
fn candidates(w: i32, h: i32, gap: i32) -> Vec<(i32, i32)> {
    let mut v = Vec::new();
    for ring in 0..RINGS {
        let s = ring * (h + 2);
        v.extend_from_slice(&[
            (gap, -h - s),         // right, above
            (gap, s),              // right, below
            (-gap - w, -h - s),    // left, above
            (-gap - w, s),         // left, below
            (-w / 2, -gap - h - s), // centred above
            (-w / 2, gap + s),     // centred below
        ]);
    }
    v
}

/// The leader line from a point to its label, when the label sits away from
/// its point (two rings out or more): (from, to) in pixels, to the nearest
/// point of the label's box; None where the label is next to its point.
pub fn leader(anchor: (i32, i32), offset: (i32, i32), size: (i32, i32), mark: i32) -> Option<((i32, i32), (i32, i32))> {
    let r = Rect { x: anchor.0 + offset.0, y: anchor.1 + offset.1, w: size.0, h: size.1 };
    let to = (anchor.0.clamp(r.x, r.x + r.w), anchor.1.clamp(r.y, r.y + r.h));
    let (dx, dy) = (to.0 - anchor.0, to.1 - anchor.1);
    let d2 = dx as i64 * dx as i64 + dy as i64 * dy as i64;
    let near = (mark + 2 + size.1 + 2) as i64;
    if d2 <= near * near {
        return None;
    }
    // start at the mark's edge
    let d = (d2 as f64).sqrt();
    let from = (anchor.0 + (dx as f64 * mark as f64 / d).round() as i32, anchor.1 + (dy as f64 * mark as f64 / d).round() as i32);
    Some((from, to))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crowded_labels_do_not_overlap_when_there_is_room() {
        // six points within a few pixels of each other, labels 80 x 14
        let anchors = [(300, 200), (304, 202), (298, 205), (306, 199), (301, 203), (303, 196)];
        let sizes = [(80, 14); 6];
        let bounds = Rect { x: 0, y: 0, w: 600, h: 400 };
        let off = place(&anchors, &sizes, bounds, 5);
        let rects: Vec<Rect> = anchors.iter().zip(&off).map(|(a, o)| Rect { x: a.0 + o.0, y: a.1 + o.1, w: 80, h: 14 }).collect();
        for i in 0..rects.len() {
            assert_eq!(rects[i].outside(&bounds), 0);
            for j in 0..i {
                assert_eq!(rects[i].overlap(&rects[j]), 0, "labels {i} and {j}: {:?} {:?}", rects[i], rects[j]);
            }
        }
    }

    #[test]
    fn a_label_at_the_right_edge_goes_left() {
        let bounds = Rect { x: 0, y: 0, w: 400, h: 300 };
        let off = place(&[(390, 150)], &[(100, 14)], bounds, 5);
        assert!(off[0].0 < 0, "{off:?}");
    }

    #[test]
    fn a_far_label_gets_a_leader_and_a_near_one_none() {
        assert_eq!(leader((100, 100), (7, -14), (80, 14), 5), None);
        let (from, to) = leader((100, 100), (7, -60), (80, 14), 5).unwrap();
        assert_eq!(to, (107, 100 - 60 + 14));
        assert!((from.0 - 100).abs() <= 5 && (from.1 - 100).abs() <= 5, "{from:?}");
    }

    #[test]
    fn a_crowded_row_of_points_finds_room_further_out() {
        // twelve points along a line a few pixels apart, as at the foot of panel (b)
        let anchors: Vec<(i32, i32)> = (0..12).map(|k| (200 + 6 * k, 300)).collect();
        let sizes = vec![(90, 14); 12];
        let bounds = Rect { x: 0, y: 0, w: 700, h: 420 };
        let off = place(&anchors, &sizes, bounds, 5);
        let rects: Vec<Rect> = anchors.iter().zip(&off).map(|(a, o)| Rect { x: a.0 + o.0, y: a.1 + o.1, w: 90, h: 14 }).collect();
        for i in 0..rects.len() {
            for j in 0..i {
                assert_eq!(rects[i].overlap(&rects[j]), 0, "labels {i} and {j}");
            }
        }
    }
}
