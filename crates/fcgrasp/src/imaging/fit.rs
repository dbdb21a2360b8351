//! The segments of a border: breakpoints within a tolerance (Douglas–Peucker and greedy removal) and sub-pixel vertices from fitted lines.

use imageproc::geometry::approximate_polygon_dp;
use imageproc::point::Point;

/// Distance from `p` to the segment `a b`.
pub(super) fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy)
}

/// Largest distance of the border points strictly between indices `i` and `j`
/// (cyclically) from the chord `points[i] points[j]`.
fn chord_error(points: &[[f64; 2]], i: usize, j: usize) -> f64 {
    let n = points.len();
    let mut k = (i + 1) % n;
    let mut worst: f64 = 0.0;
    while k != j {
        worst = worst.max(segment_distance(points[k], points[i], points[j]));
        k = (k + 1) % n;
    }
    worst
}

/// Indices into `border` of the points in `simplified`, matched in order.
fn indices_of(border: &[Point<i32>], simplified: &[Point<i32>], offset: usize) -> Vec<usize> {
    let mut out = Vec::with_capacity(simplified.len());
    let mut from = 0;
    for q in simplified {
        if let Some(k) = border[from..].iter().position(|p| p == q) {
            out.push(offset + from + k);
            from += k;
        }
    }
    out
}

/// Breakpoint indices (in border order, at least 3) approximating the closed border
/// within `tolerance`.
pub(super) fn breakpoints(
    border: &[Point<i32>],
    points: &[[f64; 2]],
    tolerance: f64,
) -> Vec<usize> {
    let n = border.len();
    let far = (1..n)
        .max_by(|&a, &b| {
            let da = (points[a][0] - points[0][0]).hypot(points[a][1] - points[0][1]);
            let db = (points[b][0] - points[0][0]).hypot(points[b][1] - points[0][1]);
            da.total_cmp(&db)
        })
        .unwrap_or(1);
    let first = approximate_polygon_dp(&border[..=far], tolerance, false);
    let mut second_curve: Vec<Point<i32>> = border[far..].to_vec();
    second_curve.push(border[0]);
    let second = approximate_polygon_dp(&second_curve, tolerance, false);
    let mut breaks = indices_of(&border[..=far], &first, 0);
    let mut rest = indices_of(
        &border[far..],
        &second[..second.len().saturating_sub(1)],
        far,
    );
    if rest.first() == breaks.last() {
        rest.remove(0);
    }
    breaks.extend(rest);
    breaks.dedup();
    if breaks.len() < 3 {
        // Two breakpoints: add the border point farthest from their chord on each side.
        let mut with = breaks.clone();
        for w in 0..breaks.len() {
            let (i, j) = (breaks[w], breaks[(w + 1) % breaks.len()]);
            let mut k = (i + 1) % n;
            let (mut best, mut best_d) = (None, 0.0);
            while k != j {
                let d = segment_distance(points[k], points[i], points[j]);
                if d > best_d {
                    best = Some(k);
                    best_d = d;
                }
                k = (k + 1) % n;
            }
            if let Some(k) = best {
                with.push(k);
            }
        }
        with.sort_unstable();
        with.dedup();
        breaks = with;
    }
    // Greedy removal: drop the breakpoint whose removal errs least, while within
    // tolerance and at least 3 remain.
    let mut errors: Vec<f64> = (0..breaks.len())
        .map(|k| removal_error(points, &breaks, k))
        .collect();
    while breaks.len() > 3 {
        let (k, e) = errors
            .iter()
            .copied()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((0, f64::INFINITY));
        if e > tolerance {
            break;
        }
        breaks.remove(k);
        errors.remove(k);
        let m = breaks.len();
        for j in [(k + m - 1) % m, k % m] {
            errors[j] = removal_error(points, &breaks, j);
        }
    }
    breaks
}

fn removal_error(points: &[[f64; 2]], breaks: &[usize], k: usize) -> f64 {
    let m = breaks.len();
    chord_error(points, breaks[(k + m - 1) % m], breaks[(k + 1) % m])
}

/// A line `{p : normal . p = offset}` fitted to points.
#[derive(Clone, Copy)]
struct Line {
    normal: [f64; 2],
    offset: f64,
}

/// Total-least-squares line through `pts` (at least 2 distinct points).
fn fit_line(pts: &[[f64; 2]]) -> Option<Line> {
    let n = pts.len() as f64;
    if pts.len() < 2 {
        return None;
    }
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |(x, y), p| (x + p[0], y + p[1]));
    let (mx, my) = (mx / n, my / n);
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for p in pts {
        let (dx, dy) = (p[0] - mx, p[1] - my);
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    if sxx + syy <= 0.0 {
        return None;
    }
    // Direction of largest spread: angle of the principal axis.
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let normal = [-angle.sin(), angle.cos()];
    Some(Line {
        normal,
        offset: normal[0] * mx + normal[1] * my,
    })
}

fn intersect(a: Line, b: Line) -> Option<[f64; 2]> {
    let det = a.normal[0] * b.normal[1] - a.normal[1] * b.normal[0];
    if det.abs() < 1e-9 {
        return None;
    }
    Some([
        (a.offset * b.normal[1] - b.offset * a.normal[1]) / det,
        (a.normal[0] * b.offset - b.normal[0] * a.offset) / det,
    ])
}

/// Sub-pixel vertices: each segment's fitted line, moved outward by half a pixel,
/// intersected with the next one; the breakpoint itself (moved outward) where that
/// is ill-conditioned.
///
/// `material_inside`: the object is inside the ring (an outer border), else outside
/// it (a hole's border), which decides which side is outward.
pub(super) fn fit_vertices(
    points: &[[f64; 2]],
    breaks: &[usize],
    tolerance: f64,
    material_inside: bool,
) -> Vec<[f64; 2]> {
    let n = points.len();
    let m = breaks.len();
    let corners: Vec<[f64; 2]> = breaks.iter().map(|&i| points[i]).collect();
    let twice_area: f64 = (0..m)
        .map(|k| {
            let (a, b) = (corners[k], corners[(k + 1) % m]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum();
    // Outward is to the right of travel for a counter-clockwise polygon.
    let outward_sign = if (twice_area > 0.0) == material_inside {
        -1.0
    } else {
        1.0
    };
    let lines: Vec<Option<Line>> = (0..m)
        .map(|k| {
            let (i, j) = (breaks[k], breaks[(k + 1) % m]);
            let (a, b) = (points[i], points[j]);
            let chord = (b[0] - a[0]).hypot(b[1] - a[1]);
            if chord <= 0.0 {
                return None;
            }
            // Left normal of the chord, turned outward.
            let out = [
                -(b[1] - a[1]) / chord * outward_sign,
                (b[0] - a[0]) / chord * outward_sign,
            ];
            let trim = 2.5f64.min(0.25 * chord);
            let mut inner = Vec::new();
            let mut k = i;
            loop {
                let p = points[k];
                let da = (p[0] - a[0]).hypot(p[1] - a[1]);
                let db = (p[0] - b[0]).hypot(p[1] - b[1]);
                if da >= trim && db >= trim {
                    inner.push(p);
                }
                if k == j {
                    break;
                }
                k = (k + 1) % n;
            }
            if inner.len() < 2 {
                inner = vec![a, b];
            }
            let mut line = fit_line(&inner)?;
            // Orient the normal outward, then move the line half a pixel out.
            if line.normal[0] * out[0] + line.normal[1] * out[1] < 0.0 {
                line.normal = [-line.normal[0], -line.normal[1]];
                line.offset = -line.offset;
            }
            line.offset += 0.5;
            Some(line)
        })
        .collect();
    let reach = (2.0 * tolerance).max(3.0);
    (0..m)
        .map(|k| {
            let before = lines[(k + m - 1) % m];
            let after = lines[k];
            let corner = corners[k];
            let fallback = || {
                let shift = |l: Option<Line>| l.map_or([0.0, 0.0], |l| l.normal);
                let (u, v) = (shift(before), shift(after));
                let (sx, sy) = (u[0] + v[0], u[1] + v[1]);
                let len = sx.hypot(sy);
                if len > 0.0 {
                    [corner[0] + 0.5 * sx / len, corner[1] + 0.5 * sy / len]
                } else {
                    corner
                }
            };
            match (before, after) {
                (Some(a), Some(b)) => match intersect(a, b) {
                    Some(p) if (p[0] - corner[0]).hypot(p[1] - corner[1]) <= reach => p,
                    _ => fallback(),
                },
                _ => fallback(),
            }
        })
        .collect()
}
