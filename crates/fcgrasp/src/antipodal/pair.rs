//! One pair of edges for the antipodal search: its frame, its region of antipodal grasps, the region's best grasp and record, and the parts of it the jaws reach.

use super::{limits, plane, reach, AntipodalRegion, Direction, REACH_GRID, REACH_REFINE};
use crate::error::{Error, Result};
use crate::geometry::Polygon;
use crate::grasp::{primitive_wrenches, Contact};
use plane::Pt;
use std::sync::atomic::{AtomicBool, Ordering};

pub(super) fn dot(a: Pt, b: Pt) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
pub(super) fn cross(a: Pt, b: Pt) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
pub(super) fn pt(v: nalgebra::Vector2<f64>) -> Pt {
    [v.x, v.y]
}

/// The edge pair's frame: the map `t -> d`, the normals and tangents.
pub(super) struct Pair {
    edges: [usize; 2],
    pub(super) map: limits::Map,
    normal: [Pt; 2],
    tangent: [Pt; 2],
    length: [f64; 2],
}

impl Pair {
    pub(super) fn of(polygon: &Polygon, i: usize, j: usize) -> Pair {
        let (vi, _) = polygon.edge(i);
        let (vj, _) = polygon.edge(j);
        let (li, lj) = (polygon.edge_length(i), polygon.edge_length(j));
        let (ti, tj) = (pt(polygon.edge_direction(i)), pt(polygon.edge_direction(j)));
        Pair {
            edges: [i, j],
            map: limits::Map {
                c0: [vj.x - vi.x, vj.y - vi.y],
                u: [-ti[0] * li, -ti[1] * li],
                v: [tj[0] * lj, tj[1] * lj],
            },
            normal: [pt(polygon.inward_normal(i)), pt(polygon.inward_normal(j))],
            tangent: [ti, tj],
            length: [li, lj],
        }
    }

    /// The cone axes that `d` should follow: at a, and (reversed) at b.
    pub(super) fn axes(&self, direction: Direction) -> [Pt; 2] {
        let [ni, nj] = self.normal;
        match direction {
            Direction::Close => [ni, [-nj[0], -nj[1]]],
            Direction::Open => [[-ni[0], -ni[1]], nj],
        }
    }

    /// The exact region: the box clipped by the four cone half-planes.
    pub(super) fn region(
        &self,
        direction: Direction,
        mu: f64,
        margin: f64,
        scratch: &mut Vec<Pt>,
    ) -> Vec<Pt> {
        let (mi, mj) = (margin / self.length[0], margin / self.length[1]);
        let mut ring = vec![
            [mi, mj],
            [1.0 - mi, mj],
            [1.0 - mi, 1.0 - mj],
            [mi, 1.0 - mj],
        ];
        let axes = self.axes(direction);
        for ((axis, n), t) in axes.iter().zip(self.normal).zip(self.tangent) {
            // d inside the cone around axis = ±n: |d · t| < mu (d · ±n).
            let s = dot(*axis, n);
            for sign in [1.0, -1.0] {
                let g = [mu * s * n[0] + sign * t[0], mu * s * n[1] + sign * t[1]];
                let gu = dot(g, self.map.u);
                let gv = dot(g, self.map.v);
                let gc = dot(g, self.map.c0);
                plane::clip(&mut ring, gu, gv, gc, scratch);
                if ring.len() < 3 {
                    return Vec::new();
                }
            }
        }
        ring
    }
}

/// The best grasp of a region `ring` of `pair`: its `(t_i, t_j)`, angle and margin.
pub(super) fn best_grasp(pair: &Pair, direction: Direction, ring: &[Pt]) -> Option<(Pt, f64, f64)> {
    let map = &pair.map;
    // Each vertex's d and |d|, computed once.
    let ds: Vec<(Pt, f64)> = ring
        .iter()
        .map(|&t| {
            let d = map.d(t);
            (d, d[0].hypot(d[1]))
        })
        .collect();
    let scale = ds.iter().map(|&(_, len)| len).fold(0.0, f64::max);
    let mut axis = [0.0, 0.0];
    for &(d, len) in &ds {
        if len > 1e-12 * scale {
            axis = [axis[0] + d[0] / len, axis[1] + d[1] / len];
        }
    }
    let angle = |d: Pt| cross(axis, d).atan2(dot(axis, d));
    let (first, last) = ds
        .iter()
        .filter(|&&(_, len)| len > 1e-12 * scale)
        .map(|&(d, _)| angle(d))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), x| {
            (l.min(x), h.max(x))
        });
    if !(first <= last) {
        return None;
    }
    let [c1, c2] = pair.axes(direction);
    let (g1, g2) = (angle(c1), angle(c2));
    let best = (0.5 * (g1 + g2)).clamp(first, last);
    let worst = (best - g1).abs().max((best - g2).abs());
    let base = axis[1].atan2(axis[0]);
    let u = [(base + best).cos(), (base + best).sin()];
    let (p, q) = plane::chord(ring, cross(u, map.u), cross(u, map.v), cross(u, map.c0))
        .unwrap_or_else(|| {
            let k = (0..ring.len())
                .min_by(|&x, &y| {
                    (angle(ds[x].0) - best)
                        .abs()
                        .total_cmp(&(angle(ds[y].0) - best).abs())
                })
                .unwrap_or(0);
            (ring[k], ring[k])
        });
    let (mut t, mut margin) = plane::widest_on_segment(ring, p, q, pair.length);
    let size = pair.length[0].max(pair.length[1]);
    if !(margin > 1e-9 * size) {
        // The best direction only touches the region's border (at a corner): step
        // a hundredth of the way to the region's vertex mean, into force closure.
        let n = ring.len() as f64;
        let mean = ring
            .iter()
            .fold([0.0, 0.0], |s, r| [s[0] + r[0] / n, s[1] + r[1] / n]);
        t = [
            t[0] + 0.01 * (mean[0] - t[0]),
            t[1] + 0.01 * (mean[1] - t[1]),
        ];
        margin = plane::border_distance(ring, t, pair.length);
    }
    let d = map.d(t);
    let worst = if d[0].hypot(d[1]) > 0.0 {
        let between = |c: Pt| cross(c, d).atan2(dot(c, d)).abs();
        between(c1).max(between(c2))
    } else {
        worst
    };
    Some((t, worst, margin))
}

/// The region record of `ring`, with its best grasp (None when no contact can be
/// placed in it, a sliver at a vertex).
pub(super) fn region_record(
    polygon: &Polygon,
    pair: &Pair,
    direction: Direction,
    ring: Vec<Pt>,
    exact: bool,
    mu: f64,
) -> Option<AntipodalRegion> {
    let (t, angle, margin) = best_grasp(pair, direction, &ring)?;
    let [i, j] = pair.edges;
    let a = Contact::on_edge(polygon, i, t[0]).ok()?;
    let b = Contact::on_edge(polygon, j, t[1]).ok()?;
    let contacts = [a, b];
    let epsilon = crate::closure::epsilon(&primitive_wrenches(polygon, &contacts, mu));
    // Two fingers: the least friction is the two-finger cone rule of
    // `quality::required_friction`, the tan of the larger angle (tested against it).
    let required_friction = angle.tan();
    let mut ring = ring;
    if plane::twice_area(&ring) < 0.0 {
        ring.reverse();
    }
    Some(AntipodalRegion {
        edges: vec![i, j],
        direction: direction.name().to_string(),
        area: plane::area(&ring),
        polygon: ring,
        exact,
        t: t.to_vec(),
        contacts: vec![[a.point.x, a.point.y], [b.point.x, b.point.y]],
        opening: (b.point - a.point).norm(),
        angle,
        required_friction,
        epsilon,
        margin,
    })
}

/// The parts of `ring` that the jaws certainly reach: all of it, or the rectangles
/// of certified cells of a fine grid over it (runs along rows, merged with equal
/// runs of the rows next to them), each clipped to the region. The grid has
/// [`REACH_GRID`] cells a side; a cell neither certified reachable nor certified
/// blocked ([`reach::blocked`]) is split in quarters, up to [`REACH_REFINE`] times,
/// so only cells of the finest grid that straddle the border of the blocked set
/// (or hold grasps too close to it to certify) are left out.
pub(super) fn reachable_parts(
    polygon: &Polygon,
    pair: &Pair,
    direction: Direction,
    ring: Vec<Pt>,
    jaw_width: f64,
    cancel: Option<&AtomicBool>,
) -> Result<(Vec<Vec<Pt>>, bool)> {
    let close = direction == Direction::Close;
    if reach::reachable(polygon, pair.edges, close, &ring, jaw_width) {
        return Ok((vec![ring], false));
    }
    let (lo, hi) = ring.iter().fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        },
    );
    let g = REACH_GRID << REACH_REFINE;
    let step = [(hi[0] - lo[0]) / g as f64, (hi[1] - lo[1]) / g as f64];
    let mut scratch = Vec::new();
    let cell = |c0: usize, c1: usize, r0: usize, r1: usize, scratch: &mut Vec<Pt>| {
        let mut piece = ring.clone();
        plane::clip(
            &mut piece,
            1.0,
            0.0,
            -(lo[0] + c0 as f64 * step[0]),
            scratch,
        );
        plane::clip(&mut piece, -1.0, 0.0, lo[0] + c1 as f64 * step[0], scratch);
        plane::clip(
            &mut piece,
            0.0,
            1.0,
            -(lo[1] + r0 as f64 * step[1]),
            scratch,
        );
        plane::clip(&mut piece, 0.0, -1.0, lo[1] + r1 as f64 * step[1], scratch);
        piece
    };
    // Which cells of the finest grid hold no part of the region or only certified
    // grasps (row-major), filled cell by cell of the coarse grid, refining each
    // uncertain cell in quarters.
    let mut ok = vec![false; g * g];
    let coarse = 1usize << REACH_REFINE;
    let mut pending: Vec<(usize, usize, usize)> = Vec::new(); // col0, row0, size in fine cells
    for row in 0..REACH_GRID {
        if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
            return Err(Error::Cancelled);
        }
        for col in 0..REACH_GRID {
            pending.push((col * coarse, row * coarse, coarse));
            while let Some((c0, r0, size)) = pending.pop() {
                let piece = cell(c0, c0 + size, r0, r0 + size, &mut scratch);
                let empty = piece.len() < 3 || !(plane::area(&piece) > 0.0);
                if empty || reach::reachable(polygon, pair.edges, close, &piece, jaw_width) {
                    for r in r0..r0 + size {
                        ok[r * g + c0..r * g + c0 + size].fill(true);
                    }
                } else if size > 1 && !reach::blocked(polygon, pair.edges, close, &piece) {
                    let half = size / 2;
                    for (dc, dr) in [(0, 0), (half, 0), (0, half), (half, half)] {
                        pending.push((c0 + dc, r0 + dr, half));
                    }
                }
            }
        }
    }
    // Per row, the runs of columns whose cells are fine; runs of equal columns in
    // consecutive rows merge.
    let mut rectangles: Vec<(usize, usize, usize, usize)> = Vec::new(); // col0, col1, row0, row1
    let mut open: Vec<(usize, usize, usize)> = Vec::new(); // col0, col1, row0 of the rows above
    for row in 0..g {
        let mut runs = Vec::new();
        let mut run: Option<usize> = None;
        for col in 0..=g {
            let fine = col < g && ok[row * g + col];
            match (fine, run) {
                (true, None) => run = Some(col),
                (false, Some(start)) => {
                    runs.push((start, col));
                    run = None;
                }
                _ => {}
            }
        }
        let mut next = Vec::new();
        for &(c0, c1, r0) in &open {
            if runs.contains(&(c0, c1)) {
                next.push((c0, c1, r0));
            } else {
                rectangles.push((c0, c1, r0, row));
            }
        }
        for &(c0, c1) in &runs {
            if !next.iter().any(|&(a, b, _)| (a, b) == (c0, c1)) {
                next.push((c0, c1, row));
            }
        }
        open = next;
    }
    rectangles.extend(open.into_iter().map(|(c0, c1, r0)| (c0, c1, r0, g)));
    let mut parts = Vec::new();
    for (c0, c1, r0, r1) in rectangles {
        let piece = cell(c0, c1, r0, r1, &mut scratch);
        if piece.len() >= 3 && plane::area(&piece) > 0.0 {
            parts.push(piece);
        }
    }
    Ok((parts, true))
}
