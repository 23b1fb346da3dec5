//! Placement of point labels so that they do not cover each other (used by
//! the speed-against-error figure, where many settings crowd one corner).
//! A pure function of pixel geometry: each label tries a ring of positions
//! around its point, nearest first, and takes the first that overlaps no
//! label already placed, no point and leaves the plot area; where none is
//! free it takes the one of least overlap. Labels are placed in the order
//! given, so the caller puts the important ones first.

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
/// the same further out.
fn candidates(w: i32, h: i32, gap: i32) -> Vec<(i32, i32)> {
    let mut v = Vec::new();
    for ring in 0..4 {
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
}
