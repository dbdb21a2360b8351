//! The objects of a thresholded mask, each with borders that are simple curves: 8-connected regions, cut at every pixel a border passes twice.
//!
//! The traced outer border of an 8-connected region runs through pixel centres and
//! is not always a simple curve: it passes a pixel twice where the region pinches to
//! one pixel (a 1-pixel bridge or spur, two parts joined only diagonally), and a hole
//! border can share pixels with the outer border where a wall is one pixel thick.
//! [`regions`] removes every such pixel from the region and keeps the largest
//! (8-connected) piece that remains, until no border passes a pixel twice. What is
//! left has borders that are simple, pairwise disjoint closed curves: consecutive
//! border points are 8-neighbours, so two border segments can only meet at a shared
//! pixel (two diagonals cannot cross: the tracer steps diagonally only past a
//! background pixel).

use ::image::{GrayImage, Luma};
use imageproc::contours::{find_contours, BorderType};
use imageproc::geometry::contour_area;
use imageproc::point::Point;
use imageproc::region_labelling::{connected_components, Connectivity};
use std::collections::{BinaryHeap, HashMap};

/// One object of the mask: its outer border and (when asked for) its holes' borders,
/// in the mask's pixel coordinates.
pub(super) struct Region {
    /// The outer border's pixels, in tracing order.
    pub(super) outer: Vec<Point<i32>>,
    /// Each hole's border pixels, in tracing order.
    pub(super) holes: Vec<Vec<Point<i32>>>,
    /// Number of object pixels (holes excluded) after the cuts.
    pub(super) pixels: usize,
    /// Bounding box of the outer border: `(x0, y0, x1, y1)`, inclusive.
    pub(super) bounds: (i32, i32, i32, i32),
}

/// Bounding box `(x0, y0, x1, y1)` of points.
fn bounds(points: &[Point<i32>]) -> (i32, i32, i32, i32) {
    points.iter().fold(
        (i32::MAX, i32::MAX, i32::MIN, i32::MIN),
        |(x0, y0, x1, y1), p| (x0.min(p.x), y0.min(p.y), x1.max(p.x), y1.max(p.y)),
    )
}

/// The objects of `mask` (non-zero pixels; the mask has a background border of at
/// least one pixel) with at least `min_pixels` pixels, most pixels first. With
/// `holes`, each object's holes that enclose at least `min_pixels` square pixels are
/// traced too (and cut at shared pixels like the outer border; smaller holes are
/// noise, ignored); without, only the outer border is kept simple.
///
/// `limit` stops after that many objects (the largest first).
pub(super) fn regions(
    mask: &GrayImage,
    min_pixels: usize,
    holes: bool,
    limit: usize,
) -> Vec<Region> {
    let min_pixels = min_pixels.max(1);
    let labels = connected_components(mask, Connectivity::Eight, Luma([0u8]));
    // Per label: pixel count and bounding box.
    let mut stats: HashMap<u32, (usize, u32, u32, u32, u32)> = HashMap::new();
    for (x, y, p) in labels.enumerate_pixels() {
        let l = p.0[0];
        if l == 0 {
            continue;
        }
        let e = stats.entry(l).or_insert((0, x, y, x, y));
        e.0 += 1;
        e.1 = e.1.min(x);
        e.2 = e.2.min(y);
        e.3 = e.3.max(x);
        e.4 = e.4.max(y);
    }
    // Candidates, most pixels first: each a crop (with one pixel of background
    // around it) holding one 8-connected piece, and the crop's offset in `mask`.
    let mut queue: BinaryHeap<Candidate> = BinaryHeap::new();
    for (label, (count, x0, y0, x1, y1)) in stats {
        if count < min_pixels {
            continue;
        }
        let mut local = GrayImage::new(x1 - x0 + 3, y1 - y0 + 3);
        for y in y0..=y1 {
            for x in x0..=x1 {
                if labels.get_pixel(x, y).0[0] == label {
                    local.put_pixel(x - x0 + 1, y - y0 + 1, Luma([255]));
                }
            }
        }
        queue.push(Candidate {
            count,
            order: label,
            local,
            offset: (x0 as i32 - 1, y0 as i32 - 1),
        });
    }
    let mut next_order = u32::MAX;
    let mut out: Vec<Region> = Vec::new();
    while let Some(candidate) = queue.pop() {
        if out.len() >= limit && out.iter().all(|r| r.pixels >= candidate.count) {
            // No candidate left can beat the regions found.
            break;
        }
        let (region, pieces) = clean(candidate.local, holes, min_pixels);
        // Pieces cut off at pinches are objects of their own.
        for (count, local) in pieces {
            next_order -= 1;
            queue.push(Candidate {
                count,
                order: next_order,
                local,
                offset: candidate.offset,
            });
        }
        if let Some(mut region) = region {
            if region.pixels < min_pixels {
                continue;
            }
            let (dx, dy) = candidate.offset;
            let shift = |p: &mut Point<i32>| {
                p.x += dx;
                p.y += dy;
            };
            region.outer.iter_mut().for_each(shift);
            region.holes.iter_mut().flatten().for_each(shift);
            region.bounds = bounds(&region.outer);
            out.push(region);
            out.sort_by_key(|r| std::cmp::Reverse(r.pixels));
            out.truncate(limit);
        }
    }
    out
}

/// A piece of the mask still to be cleaned.
struct Candidate {
    count: usize,
    /// Ties are broken by this (label order, then cut-off pieces).
    order: u32,
    local: GrayImage,
    offset: (i32, i32),
}

impl PartialEq for Candidate {
    fn eq(&self, other: &Self) -> bool {
        (self.count, self.order) == (other.count, other.order)
    }
}
impl Eq for Candidate {}
impl PartialOrd for Candidate {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Candidate {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.count
            .cmp(&other.count)
            .then(other.order.cmp(&self.order))
    }
}

/// Keeps the largest piece of `local` (one component, background border) and cuts it
/// at repeated border pixels until none is left: the region (`None` when nothing
/// with area is left), and the pieces of at least `min_pixels` pixels cut off on the
/// way (with their pixel counts).
fn clean(
    mut local: GrayImage,
    holes: bool,
    min_pixels: usize,
) -> (Option<Region>, Vec<(usize, GrayImage)>) {
    let mut pieces = Vec::new();
    loop {
        let Some(pixels) = keep_largest_piece(&mut local, min_pixels, &mut pieces) else {
            return (None, pieces);
        };
        let contours = find_contours::<i32>(&local);
        let Some(outer_index) = contours
            .iter()
            .position(|c| c.border_type == BorderType::Outer && c.parent.is_none())
        else {
            return (None, pieces);
        };
        let mut rings: Vec<&Vec<Point<i32>>> = vec![&contours[outer_index].points];
        if holes {
            rings.extend(
                contours
                    .iter()
                    .filter(|c| {
                        c.border_type == BorderType::Hole
                            && c.parent == Some(outer_index)
                            && contour_area(&c.points) >= min_pixels as f64
                    })
                    .map(|c| &c.points),
            );
        }
        if rings[0].len() < 3 {
            return (None, pieces);
        }
        let mut seen: HashMap<(i32, i32), u32> = HashMap::new();
        for ring in &rings {
            for p in ring.iter() {
                *seen.entry((p.x, p.y)).or_insert(0) += 1;
            }
        }
        let mut cut: Vec<(i32, i32)> = seen
            .iter()
            .filter(|(_, &n)| n > 1)
            .map(|(&p, _)| p)
            .collect();
        // A hole ring of fewer than 3 pixels is a pinch too.
        for ring in &rings[1..] {
            if ring.len() < 3 {
                cut.extend(ring.iter().map(|p| (p.x, p.y)));
            }
        }
        if cut.is_empty() {
            let outer = rings[0].clone();
            let hole_rings: Vec<Vec<Point<i32>>> =
                rings[1..].iter().map(|r| (*r).clone()).collect();
            let b = bounds(&outer);
            return (
                Some(Region {
                    outer,
                    holes: hole_rings,
                    pixels,
                    bounds: b,
                }),
                pieces,
            );
        }
        for (x, y) in cut {
            local.put_pixel(x as u32, y as u32, Luma([0]));
        }
    }
}

/// Keeps only the largest 8-connected piece of `local`, moving every other piece of
/// at least `min_pixels` pixels into `pieces` (as an image of the same size); the
/// kept piece's pixel count, or `None` when `local` is empty.
fn keep_largest_piece(
    local: &mut GrayImage,
    min_pixels: usize,
    pieces: &mut Vec<(usize, GrayImage)>,
) -> Option<usize> {
    let labels = connected_components(&*local, Connectivity::Eight, Luma([0u8]));
    let mut counts: HashMap<u32, usize> = HashMap::new();
    for p in labels.pixels() {
        if p.0[0] != 0 {
            *counts.entry(p.0[0]).or_insert(0) += 1;
        }
    }
    let (&best, &count) = counts
        .iter()
        .max_by(|a, b| a.1.cmp(b.1).then(b.0.cmp(a.0)))?;
    if counts.len() > 1 {
        let (w, h) = local.dimensions();
        let mut others: HashMap<u32, GrayImage> = counts
            .iter()
            .filter(|&(&l, &n)| l != best && n >= min_pixels)
            .map(|(&l, _)| (l, GrayImage::new(w, h)))
            .collect();
        for (x, y, p) in labels.enumerate_pixels() {
            let l = p.0[0];
            if l != best && l != 0 {
                local.put_pixel(x, y, Luma([0]));
                if let Some(img) = others.get_mut(&l) {
                    img.put_pixel(x, y, Luma([255]));
                }
            }
        }
        let mut others: Vec<(u32, GrayImage)> = others.into_iter().collect();
        others.sort_by_key(|(l, _)| *l);
        pieces.extend(others.into_iter().map(|(l, img)| (counts[&l], img)));
    }
    Some(count)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn mask(rows: &[&str]) -> GrayImage {
        let h = rows.len() as u32 + 2;
        let w = rows[0].len() as u32 + 2;
        let mut m = GrayImage::new(w, h);
        for (y, row) in rows.iter().enumerate() {
            for (x, c) in row.chars().enumerate() {
                if c == '#' {
                    m.put_pixel(x as u32 + 1, y as u32 + 1, Luma([255]));
                }
            }
        }
        m
    }

    fn distinct(ring: &[Point<i32>]) -> bool {
        let mut v: Vec<(i32, i32)> = ring.iter().map(|p| (p.x, p.y)).collect();
        v.sort_unstable();
        v.windows(2).all(|w| w[0] != w[1])
    }

    #[test]
    fn one_pixel_bridge_is_cut_and_the_larger_side_kept() {
        let m = mask(&[
            "####.....",
            "####.....",
            "#########",
            "####..###",
            "####..###",
        ]);
        let r = regions(&m, 1, false, 1);
        assert_eq!(r.len(), 1);
        assert!(distinct(&r[0].outer));
        // The 4 x 5 block (20 pixels) outweighs the 3 x 3 one; the bridge is cut.
        assert_eq!(r[0].pixels, 20);
        // Asked for every object, the cut-off side is one too.
        let all = regions(&m, 1, false, 10);
        assert!(all.len() >= 2 && all.iter().all(|r| distinct(&r.outer)));
        assert_eq!(all[1].pixels, 9);
    }

    #[test]
    fn diagonal_join_is_cut() {
        let m = mask(&["###...", "###...", "###...", "...###", "...###"]);
        let r = regions(&m, 1, false, 10);
        assert!(distinct(&r[0].outer));
        assert!(r[0].pixels <= 9);
    }

    #[test]
    fn holes_are_traced_and_separate_objects_ranked() {
        let m = mask(&[
            "######....##",
            "######....##",
            "##..##......",
            "######......",
            "######......",
        ]);
        let r = regions(&m, 1, true, 10);
        assert_eq!(r.len(), 2);
        assert_eq!(r[0].pixels, 28);
        assert_eq!(r[0].holes.len(), 1);
        assert_eq!(r[1].pixels, 4);
        assert!(r[1].holes.is_empty());
        let only = regions(&m, 5, true, 10);
        assert_eq!(only.len(), 1);
        // A one-pixel wall between the hole and the outside is cut: the hole opens.
        let thin = mask(&["#####", "#..##", "#####"]);
        let r = regions(&thin, 1, true, 10);
        assert!(r[0].holes.is_empty() && distinct(&r[0].outer));
    }
}
