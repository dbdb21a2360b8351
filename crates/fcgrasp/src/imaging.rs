//! Polygons from images: the largest object's outer contour, approximated by few straight segments.
//!
//! The paper's future work: "approximate the shape of an object from its 2D image
//! with minimum number of straight lines, and the shape vertices will be
//! automatically generated". The pipeline, on an 8-bit grey image:
//!
//! 1. a 3 × 3 median filter (removes salt-and-pepper and most Gaussian noise);
//! 2. a threshold: Otsu's level by default; the object (foreground) is the pixels
//!    brighter than the level, or with `invert` those not brighter (a dark part on
//!    white paper);
//! 3. the outer border of every foreground region (Suzuki–Abe, 8-connected); the
//!    region whose border encloses the largest area is the object;
//! 4. breakpoints on that border: Douglas–Peucker on the two halves of the closed
//!    curve (split at the point farthest from the first), then greedy removal of
//!    every breakpoint whose neighbours' chord still stays within the tolerance of
//!    all border pixels between them — the fewest segments this finds;
//! 5. each segment's line is fitted (total least squares) to its border pixels away
//!    from the corners, moved outward by half a pixel (the border runs through pixel
//!    centres, the object's edge is the pixel squares' boundary), and consecutive
//!    lines are intersected: sub-pixel vertices, even where the median filter or the
//!    pixel grid rounded a corner;
//! 6. the vertices are checked with [`Polygon::new`].
//!
//! Coordinates are pixels with **y pointing up**: the origin is the image's
//! bottom-left corner, the pixel in column `c` and row `r` (row 0 at the top)
//! covers `[c, c + 1] x [h - r - 1, h - r]`.
//!
//! # Example
//! ```
//! use fcgrasp::imaging::{outline, OutlineOptions};
//! use image::GrayImage;
//! // a bright 40 x 20 rectangle, columns 10..50 and rows 30..50 of an 80 x 80 image
//! let img = GrayImage::from_fn(80, 80, |x, y| {
//!     image::Luma([if (10..50).contains(&x) && (30..50).contains(&y) { 255 } else { 0 }])
//! });
//! let found = outline(&img, &OutlineOptions::default()).unwrap();
//! assert_eq!(found.polygon.n_edges(), 4);
//! assert!((found.polygon.area() - 800.0).abs() < 1e-6);
//! ```

use crate::error::{short, Error, Result};
use crate::geometry::Polygon;
use ::image::{GrayImage, ImageReader, Luma};
use imageproc::contours::{find_contours, BorderType};
use imageproc::contrast::otsu_level;
use imageproc::filter::median_filter;
use imageproc::geometry::{approximate_polygon_dp, contour_area};
use imageproc::point::Point;
use std::io::Cursor;

/// How [`outline`] finds and simplifies the object.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct OutlineOptions {
    /// Grey level in `[0, 255]` separating object and background; `None`: Otsu's.
    pub threshold: Option<f64>,
    /// Largest distance, in pixels, of the object's border pixels from the polygon;
    /// `None`: 2 % of the object's bounding-box diagonal, at least 1.5 pixels
    /// (enough to ride over the few pixels of roughness that noise leaves on a
    /// thresholded border, small enough to keep every corner of a part).
    pub tolerance: Option<f64>,
    /// At most this many vertices (at least 3): the tolerance grows until it holds.
    pub max_vertices: Option<usize>,
    /// The object is the pixels at most as bright as the threshold (dark on light).
    pub invert: bool,
}

/// A polygon found in an image, and what was used to find it.
#[derive(Debug, Clone)]
pub struct Outline {
    /// The validated polygon, in pixel units with y pointing up.
    pub polygon: Polygon,
    /// The grey level used (Otsu's when none was given).
    pub threshold: f64,
    /// The tolerance used, in pixels (grown to meet `max_vertices`).
    pub tolerance: f64,
    /// Number of pixels on the object's outer border.
    pub border_pixels: usize,
    /// Image width in pixels.
    pub width: u32,
    /// Image height in pixels.
    pub height: u32,
}

/// Default tolerance as a share of the object's bounding-box diagonal.
pub const DEFAULT_TOLERANCE: f64 = 0.02;
/// Smallest default tolerance, in pixels.
pub const MIN_TOLERANCE: f64 = 1.5;

fn image_error(message: impl Into<String>) -> Error {
    Error::InvalidImage(message.into())
}

/// Decodes a PNG, JPEG or BMP file's bytes into an 8-bit grey image (the `image`
/// crate's luma conversion; an alpha channel is ignored).
///
/// # Errors
/// [`Error::InvalidImage`] when the bytes are empty, of an unknown or unsupported
/// format, or corrupt.
///
/// # Example
/// ```
/// assert!(fcgrasp::imaging::decode(b"not an image").is_err());
/// ```
pub fn decode(bytes: &[u8]) -> Result<GrayImage> {
    if bytes.is_empty() {
        return Err(image_error("the file is empty"));
    }
    let reader = ImageReader::new(Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|e| image_error(format!("cannot read the image: {e}")))?;
    let format = match reader.format() {
        Some(f) => f,
        None => {
            return Err(image_error(
                "not a PNG, JPEG or BMP image (the format is not recognised)",
            ))
        }
    };
    let image = reader.decode().map_err(|e| match e {
        ::image::ImageError::Unsupported(_) => image_error(format!(
            "{format:?} images are not supported; fcgrasp reads PNG, JPEG and BMP"
        )),
        other => image_error(format!("cannot decode the {format:?} image: {other}")),
    })?;
    Ok(image.to_luma8())
}

/// Reads and decodes an image file (see [`decode`]).
///
/// # Errors
/// [`Error::InvalidImage`] naming the path when it cannot be read or decoded.
///
/// # Example
/// ```
/// let err = fcgrasp::imaging::read("no/such/file.png").unwrap_err();
/// assert!(err.to_string().contains("no/such/file.png"));
/// ```
pub fn read(path: impl AsRef<std::path::Path>) -> Result<GrayImage> {
    let path = path.as_ref();
    let bytes = std::fs::read(path)
        .map_err(|e| image_error(format!("cannot read {}: {e}", path.display())))?;
    decode(&bytes).map_err(|e| match e {
        Error::InvalidImage(m) => image_error(format!("{}: {m}", path.display())),
        other => other,
    })
}

/// Builds a grey image from row-major pixels (row 0 at the top).
///
/// # Errors
/// [`Error::InvalidImage`] when `pixels.len() != width * height`.
///
/// # Example
/// ```
/// let img = fcgrasp::imaging::gray_image(2, 1, vec![0, 255]).unwrap();
/// assert_eq!(img.get_pixel(1, 0).0, [255]);
/// ```
pub fn gray_image(width: u32, height: u32, pixels: Vec<u8>) -> Result<GrayImage> {
    let n = pixels.len();
    GrayImage::from_raw(width, height, pixels)
        .ok_or_else(|| image_error(format!("{n} pixels do not fill a {width} x {height} image")))
}

fn check(options: &OutlineOptions) -> Result<()> {
    if let Some(t) = options.threshold {
        if !(t.is_finite() && (0.0..=255.0).contains(&t)) {
            return Err(Error::argument(
                "threshold",
                format!("must be a grey level in [0, 255], got {t}"),
            ));
        }
    }
    if let Some(t) = options.tolerance {
        if !(t.is_finite() && t > 0.0) {
            return Err(Error::argument(
                "tolerance",
                format!("must be a positive number of pixels, got {t}"),
            ));
        }
    }
    if let Some(m) = options.max_vertices {
        if m < 3 {
            return Err(Error::argument(
                "max_vertices",
                format!("a polygon needs at least 3 vertices, got {m}"),
            ));
        }
    }
    Ok(())
}

/// Finds the largest object in a grey image and returns its outline as a polygon.
///
/// # Errors
/// * [`Error::InvalidArgument`] for a threshold outside `[0, 255]`, a tolerance that
///   is not positive, or `max_vertices < 3`;
/// * [`Error::InvalidImage`] when the image is empty or uniform, no pixel is on the
///   object's side of the threshold, the object is too small or thin to outline, the
///   "object" touches all four image borders (it is the background: the hint says to
///   invert), or no simple polygon approximates it.
///
/// # Example
/// ```
/// use fcgrasp::imaging::{outline, OutlineOptions};
/// let uniform = image::GrayImage::new(10, 10);
/// let err = outline(&uniform, &OutlineOptions::default()).unwrap_err();
/// assert!(err.to_string().contains("uniform"));
/// ```
pub fn outline(image: &GrayImage, options: &OutlineOptions) -> Result<Outline> {
    check(options)?;
    let (width, height) = image.dimensions();
    if width == 0 || height == 0 {
        return Err(image_error(format!(
            "the image is empty ({width} x {height} pixels)"
        )));
    }
    let (lo, hi) = image.pixels().fold((u8::MAX, u8::MIN), |(lo, hi), p| {
        (lo.min(p.0[0]), hi.max(p.0[0]))
    });
    if lo == hi {
        return Err(image_error(format!(
            "the image is uniform (every pixel is {lo}): there is no object to find"
        )));
    }
    let smooth = median_filter(image, 1, 1);
    let threshold = options
        .threshold
        .unwrap_or_else(|| f64::from(otsu_level(&smooth)));
    let is_object = |v: u8| (f64::from(v) > threshold) != options.invert;
    // One pixel of background around the image, so that objects touching its border
    // get a closed outer contour too.
    let mut mask = GrayImage::new(width + 2, height + 2);
    let mut count = 0usize;
    for (x, y, p) in smooth.enumerate_pixels() {
        if is_object(p.0[0]) {
            mask.put_pixel(x + 1, y + 1, Luma([255]));
            count += 1;
        }
    }
    if count == 0 {
        let side = if options.invert {
            "at most as bright as"
        } else {
            "brighter than"
        };
        return Err(image_error(format!(
            "no object: no pixel is {side} the threshold {} (the pixels range over {lo}..{hi}{})",
            short(threshold),
            if options.threshold.is_none() {
                ", after a 3 x 3 median filter"
            } else {
                ""
            }
        )));
    }
    let contours = find_contours::<i32>(&mask);
    let best = contours
        .iter()
        .filter(|c| c.border_type == BorderType::Outer)
        .map(|c| (contour_area(&c.points), c))
        .max_by(|a, b| a.0.total_cmp(&b.0));
    let border = match best {
        Some((area, c)) if area > 0.0 && c.points.len() >= 3 => &c.points,
        _ => {
            return Err(image_error(format!(
                "the object is too small or thin to outline ({count} pixels, no region encloses any area)"
            )))
        }
    };
    let (mut x0, mut x1, mut y0, mut y1) = (i32::MAX, i32::MIN, i32::MAX, i32::MIN);
    for p in border {
        x0 = x0.min(p.x);
        x1 = x1.max(p.x);
        y0 = y0.min(p.y);
        y1 = y1.max(p.y);
    }
    if x0 == 1 && y0 == 1 && x1 == width as i32 && y1 == height as i32 && width > 2 && height > 2 {
        let other = if options.invert { "brighter" } else { "darker" };
        let flag = if options.invert {
            "invert=False"
        } else {
            "invert=True"
        };
        return Err(image_error(format!(
            "the object touches all four image borders, so it is probably the background; \
             if the object is {other} than its background, pass {flag} (--invert on the command line)"
        )));
    }
    // Pixel centres in y-up coordinates (undoing the padding).
    let h = f64::from(height);
    let points: Vec<[f64; 2]> = border
        .iter()
        .map(|p| [f64::from(p.x - 1) + 0.5, h - (f64::from(p.y - 1) + 0.5)])
        .collect();
    let diagonal = f64::from(x1 - x0).hypot(f64::from(y1 - y0));
    let mut tolerance = options
        .tolerance
        .unwrap_or((DEFAULT_TOLERANCE * diagonal).max(MIN_TOLERANCE));
    let mut breaks = breakpoints(border, &points, tolerance);
    if let Some(max) = options.max_vertices {
        if breaks.len() > max {
            // The smallest tolerance (to 0.1 %) whose approximation has at most `max`
            // vertices; the count is not strictly monotone, so bisection keeps the
            // best tolerance known to satisfy the bound.
            let (mut low, mut high) = (tolerance, diagonal.max(tolerance));
            let mut found = breakpoints(border, &points, high);
            while high - low > 1e-3 * high {
                let mid = 0.5 * (low + high);
                let b = breakpoints(border, &points, mid);
                if b.len() <= max {
                    high = mid;
                    found = b;
                } else {
                    low = mid;
                }
            }
            tolerance = high;
            breaks = found;
        }
    }
    // Rounded to 1e-9 px, so that exact inputs give clean numbers.
    let fitted: Vec<[f64; 2]> = fit_vertices(&points, &breaks, tolerance)
        .into_iter()
        .map(|p| [(p[0] * 1e9).round() / 1e9, (p[1] * 1e9).round() / 1e9])
        .collect();
    let polygon = match Polygon::new(&fitted) {
        Ok(p) => p,
        Err(_) => {
            let raw: Vec<[f64; 2]> = breaks.iter().map(|&i| points[i]).collect();
            Polygon::new(&raw).map_err(|e| {
                image_error(format!(
                    "the outline at tolerance {} px is not a simple polygon ({e}); try a smaller tolerance",
                    short(tolerance)
                ))
            })?
        }
    };
    Ok(Outline {
        polygon,
        threshold,
        tolerance,
        border_pixels: points.len(),
        width,
        height,
    })
}

/// Distance from `p` to the segment `a b`.
fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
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
fn breakpoints(border: &[Point<i32>], points: &[[f64; 2]], tolerance: f64) -> Vec<usize> {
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
fn fit_vertices(points: &[[f64; 2]], breaks: &[usize], tolerance: f64) -> Vec<[f64; 2]> {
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
    let outward_sign = if twice_area > 0.0 { -1.0 } else { 1.0 };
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

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn draw(width: u32, height: u32, inside: impl Fn(f64, f64) -> bool) -> GrayImage {
        // Pixel (c, r) is object when its centre, in y-up coordinates, is inside.
        GrayImage::from_fn(width, height, |c, r| {
            let x = f64::from(c) + 0.5;
            let y = f64::from(height) - (f64::from(r) + 0.5);
            Luma([if inside(x, y) { 220 } else { 30 }])
        })
    }

    fn near(found: &Polygon, expected: &[[f64; 2]], within: f64) {
        let v = found.vertices();
        assert_eq!(v.len(), expected.len(), "vertices {v:?}");
        for e in expected {
            let d = v
                .iter()
                .map(|p| (p.x - e[0]).hypot(p.y - e[1]))
                .fold(f64::INFINITY, f64::min);
            assert!(d <= within, "no vertex within {within} of {e:?}: {v:?}");
        }
    }

    #[test]
    fn axis_aligned_rectangle_is_exact() {
        let img = draw(100, 80, |x, y| {
            (20.0..70.0).contains(&x) && (10.0..50.0).contains(&y)
        });
        let found = outline(&img, &OutlineOptions::default()).unwrap();
        near(
            &found.polygon,
            &[[20.0, 10.0], [70.0, 10.0], [70.0, 50.0], [20.0, 50.0]],
            1e-9,
        );
    }

    #[test]
    fn rotated_noisy_triangle_within_a_pixel_and_a_half() {
        // Triangle (60, 40), (230, 70), (110, 170) in y-up pixels, rotated by 0.4 rad
        // about (150, 110), drawn with 4 x 4 supersampling and +-40 grey levels of
        // deterministic pseudo-random noise.
        let (c, s) = (0.4f64.cos(), 0.4f64.sin());
        let rot = |p: [f64; 2]| {
            let (x, y) = (p[0] - 150.0, p[1] - 110.0);
            [150.0 + c * x - s * y, 110.0 + s * x + c * y]
        };
        let tri = [rot([60.0, 40.0]), rot([230.0, 70.0]), rot([110.0, 170.0])];
        let inside = |x: f64, y: f64| {
            (0..3).all(|i| {
                let (a, b) = (tri[i], tri[(i + 1) % 3]);
                (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]) > 0.0
            })
        };
        let (w, h) = (300u32, 220u32);
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let img = GrayImage::from_fn(w, h, |col, row| {
            let mut hits = 0;
            for i in 0..4 {
                for j in 0..4 {
                    let x = f64::from(col) + (f64::from(i) + 0.5) / 4.0;
                    let y = f64::from(h) - f64::from(row) - (f64::from(j) + 0.5) / 4.0;
                    hits += u32::from(inside(x, y));
                }
            }
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let noise = (state % 81) as f64 - 40.0;
            let level = 40.0 + 170.0 * f64::from(hits) / 16.0 + noise;
            Luma([level.clamp(0.0, 255.0) as u8])
        });
        let found = outline(&img, &OutlineOptions::default()).unwrap();
        near(&found.polygon, &tri, 1.5);
    }

    #[test]
    fn object_touching_the_border_is_closed() {
        let img = draw(60, 40, |x, y| x < 30.0 && y < 25.0);
        let found = outline(&img, &OutlineOptions::default()).unwrap();
        near(
            &found.polygon,
            &[[0.0, 0.0], [30.0, 0.0], [30.0, 25.0], [0.0, 25.0]],
            1e-9,
        );
    }

    #[test]
    fn dark_object_needs_invert_and_says_so() {
        let img = draw(60, 40, |x, y| {
            !((10.0..40.0).contains(&x) && (10.0..30.0).contains(&y))
        });
        let err = outline(&img, &OutlineOptions::default()).unwrap_err();
        assert!(err.to_string().contains("invert=True"), "{err}");
        let found = outline(
            &img,
            &OutlineOptions {
                invert: true,
                ..Default::default()
            },
        )
        .unwrap();
        near(
            &found.polygon,
            &[[10.0, 10.0], [40.0, 10.0], [40.0, 30.0], [10.0, 30.0]],
            1e-9,
        );
    }

    #[test]
    fn max_vertices_caps_a_circle() {
        let img = draw(120, 120, |x, y| (x - 60.0).hypot(y - 60.0) < 45.0);
        let free = outline(&img, &OutlineOptions::default()).unwrap();
        assert!(free.polygon.n_edges() > 8);
        let capped = outline(
            &img,
            &OutlineOptions {
                max_vertices: Some(6),
                ..Default::default()
            },
        )
        .unwrap();
        assert!(capped.polygon.n_edges() <= 6 && capped.polygon.n_edges() >= 3);
        assert!(capped.tolerance > free.tolerance);
    }

    #[test]
    fn bad_options_name_the_argument() {
        let img = draw(10, 10, |x, _| x < 5.0);
        for (opts, name) in [
            (
                OutlineOptions {
                    threshold: Some(300.0),
                    ..Default::default()
                },
                "threshold",
            ),
            (
                OutlineOptions {
                    tolerance: Some(0.0),
                    ..Default::default()
                },
                "tolerance",
            ),
            (
                OutlineOptions {
                    max_vertices: Some(2),
                    ..Default::default()
                },
                "max_vertices",
            ),
        ] {
            let err = outline(&img, &opts).unwrap_err();
            assert!(err.to_string().contains(name), "{err}");
        }
    }

    #[test]
    fn threshold_above_every_pixel_finds_no_object() {
        let img = draw(20, 20, |x, _| x < 5.0);
        let err = outline(
            &img,
            &OutlineOptions {
                threshold: Some(250.0),
                ..Default::default()
            },
        )
        .unwrap_err();
        assert!(err.to_string().contains("no object"), "{err}");
    }

    #[test]
    fn decode_rejects_garbage_and_truncated_png() {
        assert!(decode(b"").unwrap_err().to_string().contains("empty"));
        let mut png = Vec::new();
        draw(16, 16, |x, _| x < 8.0)
            .write_to(&mut Cursor::new(&mut png), ::image::ImageFormat::Png)
            .unwrap();
        assert_eq!(decode(&png).unwrap().dimensions(), (16, 16));
        let err = decode(&png[..png.len() / 2]).unwrap_err();
        assert!(err.to_string().contains("Png"), "{err}");
    }
}
