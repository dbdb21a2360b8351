//! Polygons from images: the objects' outer contours (and holes), approximated by few straight segments that never cross.
//!
//! The paper's future work: "approximate the shape of an object from its 2D image
//! with minimum number of straight lines, and the shape vertices will be
//! automatically generated". The pipeline, on an 8-bit grey image:
//!
//! 1. a 3 × 3 median filter (removes salt-and-pepper and most Gaussian noise);
//! 2. a threshold: Otsu's level by default; the object (foreground) is the pixels
//!    brighter than the level, or with `invert` those not brighter (a dark part on
//!    white paper);
//! 3. the 8-connected regions of object pixels, each cut at every pixel that its
//!    borders (Suzuki–Abe) pass twice — a one-pixel bridge or spur, a diagonal
//!    join, a one-pixel wall — keeping the largest piece, so that every border is a
//!    simple closed curve; the region with the most pixels is the object;
//! 4. breakpoints on each border: Douglas–Peucker on the two halves of the closed
//!    curve (split at the point farthest from the first), then greedy removal of
//!    every breakpoint whose neighbours' chord still stays within the tolerance of
//!    all border pixels between them — the fewest segments this finds; then, while
//!    two simplified edges cross or touch or a hole falls outside the outer ring or
//!    into another hole, the edges at fault are split again at their farthest
//!    border pixel (the topology of the borders is kept);
//! 5. each segment's line is fitted (total least squares) to its border pixels away
//!    from the corners, moved outward by half a pixel (the border runs through pixel
//!    centres, the object's edge is the pixel squares' boundary), and consecutive
//!    lines are intersected: sub-pixel vertices, even where the median filter or the
//!    pixel grid rounded a corner; if the fitted rings are not simple and nested,
//!    the breakpoints themselves are the vertices;
//! 6. the outer ring is checked with [`Polygon::new`].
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

mod fit;
mod regions;
mod simplify;

use crate::error::{short, Error, Result};
use crate::geometry::Polygon;
use ::image::{GrayImage, ImageReader, Luma};
use fit::fit_vertices;
use imageproc::contrast::otsu_level;
use imageproc::filter::median_filter;
use imageproc::point::Point;
use regions::{regions, Region};
use simplify::{simplify, Border};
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
    /// The validated polygon (the outer ring), in pixel units with y pointing up.
    pub polygon: Polygon,
    /// The holes' rings (empty unless asked for), each a simple polygon strictly
    /// inside `polygon` and disjoint from the others, in the same units.
    pub holes: Vec<Vec<[f64; 2]>>,
    /// Number of object pixels (holes excluded, after cuts at pinches).
    pub pixels: usize,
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

/// The object mask (255 for object pixels, with one pixel of background around the
/// image), the threshold used and the number of object pixels.
fn object_mask(image: &GrayImage, options: &OutlineOptions) -> Result<(GrayImage, f64)> {
    check(options)?;
    let (width, height) = image.dimensions();
    if width == 0 || height == 0 {
        return Err(image_error(format!(
            "the image is empty ({width} x {height} pixels)"
        )));
    }
    if (u64::from(width) + 2) * (u64::from(height) + 2) >= 1 << 32 {
        return Err(image_error(format!(
            "the image is too large ({width} x {height} pixels; at most 2^32 with a border)"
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
    Ok((mask, threshold))
}

/// The error for an "object" that touches all four image borders, if `region` does.
fn background_error(
    region: &Region,
    width: u32,
    height: u32,
    options: &OutlineOptions,
) -> Result<()> {
    let (x0, y0, x1, y1) = region.bounds;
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
    Ok(())
}

/// Finds the largest object in a grey image and returns its outline as a polygon.
///
/// The object is the 8-connected region of object pixels with the most pixels,
/// cut at every pixel its outer border passes twice (a one-pixel bridge or a
/// diagonal join: the larger side is kept, see `docs/conventions.md`); its holes are
/// ignored (see [`outlines`] for them). The outline is a simple polygon within the
/// tolerance of every border pixel.
///
/// # Errors
/// * [`Error::InvalidArgument`] for a threshold outside `[0, 255]`, a tolerance that
///   is not positive, or `max_vertices < 3`;
/// * [`Error::InvalidImage`] when the image is empty or uniform, no pixel is on the
///   object's side of the threshold, the object is too small or thin to outline, or
///   the "object" touches all four image borders (it is the background: the hint
///   says to invert).
///
/// # Example
/// ```
/// use fcgrasp::imaging::{outline, OutlineOptions};
/// let uniform = image::GrayImage::new(10, 10);
/// let err = outline(&uniform, &OutlineOptions::default()).unwrap_err();
/// assert!(err.to_string().contains("uniform"));
/// ```
pub fn outline(image: &GrayImage, options: &OutlineOptions) -> Result<Outline> {
    let (mask, threshold) = object_mask(image, options)?;
    let (width, height) = image.dimensions();
    let found = regions(&mask, 1, false, 1);
    let Some(region) = found.first() else {
        let count = mask.pixels().filter(|p| p.0[0] != 0).count();
        return Err(image_error(format!(
            "the object is too small or thin to outline ({count} pixels, no region encloses any area)"
        )));
    };
    background_error(region, width, height, options)?;
    trace(region, options, threshold, width, height)
}

/// Every object in a grey image with at least `min_area` pixels, most pixels first,
/// each with its holes when `holes` is set.
///
/// Objects are 8-connected regions of object pixels, cut at every pixel that a
/// border passes twice (a one-pixel bridge, a diagonal join, a one-pixel wall
/// between a hole and the outside or between two holes), keeping the larger side.
/// Every ring is simplified at the tolerance (by default 2 % of that object's
/// bounding-box diagonal) with the topology kept: the outer ring and the holes are
/// simple, the holes strictly inside the outer ring and disjoint. `max_vertices`
/// bounds each object's outer ring.
///
/// # Errors
/// As [`outline`], and [`Error::InvalidImage`] when no object has `min_area` pixels
/// (the message gives the largest object's size).
///
/// # Example
/// ```
/// use fcgrasp::imaging::{outlines, OutlineOptions};
/// // Two squares, 30 x 30 with a 10 x 10 hole and 10 x 10, in a 100 x 60 image.
/// let img = image::GrayImage::from_fn(100, 60, |x, y| {
///     let big = (10..40).contains(&x) && (10..40).contains(&y)
///         && !((20..30).contains(&x) && (20..30).contains(&y));
///     let small = (60..70).contains(&x) && (10..20).contains(&y);
///     image::Luma([if big || small { 255 } else { 0 }])
/// });
/// let parts = outlines(&img, &OutlineOptions::default(), 20, true).unwrap();
/// assert_eq!(parts.len(), 2);
/// assert_eq!(parts[0].holes.len(), 1);
/// assert!((parts[0].polygon.area() - 900.0).abs() < 1e-6);
/// assert!((parts[1].polygon.area() - 100.0).abs() < 1e-6);
/// ```
pub fn outlines(
    image: &GrayImage,
    options: &OutlineOptions,
    min_area: usize,
    holes: bool,
) -> Result<Vec<Outline>> {
    let (mask, threshold) = object_mask(image, options)?;
    let (width, height) = image.dimensions();
    let found = regions(&mask, min_area, holes, usize::MAX);
    if found.is_empty() {
        let largest = regions(&mask, 1, false, 1).first().map_or(0, |r| r.pixels);
        return Err(image_error(format!(
            "no object of at least min_area = {min_area} pixels (the largest has {largest})"
        )));
    }
    for region in &found {
        background_error(region, width, height, options)?;
    }
    found
        .iter()
        .map(|region| trace(region, options, threshold, width, height))
        .collect()
}

/// Pixel centres in y-up coordinates (undoing the mask's padding).
fn centres(border: &[Point<i32>], height: u32) -> Vec<[f64; 2]> {
    let h = f64::from(height);
    border
        .iter()
        .map(|p| [f64::from(p.x - 1) + 0.5, h - (f64::from(p.y - 1) + 0.5)])
        .collect()
}

/// The simplified, fitted rings of one region.
fn trace(
    region: &Region,
    options: &OutlineOptions,
    threshold: f64,
    width: u32,
    height: u32,
) -> Result<Outline> {
    let pixel_rings: Vec<&[Point<i32>]> = std::iter::once(region.outer.as_slice())
        .chain(region.holes.iter().map(Vec::as_slice))
        .collect();
    let point_rings: Vec<Vec<[f64; 2]>> = pixel_rings.iter().map(|r| centres(r, height)).collect();
    let borders: Vec<Border<'_>> = pixel_rings
        .iter()
        .zip(&point_rings)
        .map(|(pixels, points)| Border { pixels, points })
        .collect();
    let (x0, y0, x1, y1) = region.bounds;
    let diagonal = f64::from(x1 - x0).hypot(f64::from(y1 - y0));
    let mut tolerance = options
        .tolerance
        .unwrap_or((DEFAULT_TOLERANCE * diagonal).max(MIN_TOLERANCE));
    let not_simple = || {
        image_error(
            "the traced borders are not simple curves (an internal error: please report the image)",
        )
    };
    let mut breaks = simplify(&borders, tolerance, None).ok_or_else(not_simple)?;
    let outer_count = |b: &[Option<Vec<usize>>]| b[0].as_ref().map_or(0, Vec::len);
    if let Some(max) = options.max_vertices {
        if outer_count(&breaks) > max {
            // The smallest tolerance (to 0.1 %) whose outer ring has at most `max`
            // vertices; the count is not strictly monotone, so bisection keeps the
            // best tolerance known to satisfy the bound. The outer ring is found on
            // its own, then the holes are fitted inside it (dropping any that it cuts).
            let outer_only = &borders[..1];
            let (mut low, mut high) = (tolerance, diagonal.max(tolerance));
            let mut found = simplify(outer_only, high, None).ok_or_else(not_simple)?;
            while high - low > 1e-3 * high {
                let mid = 0.5 * (low + high);
                let b = simplify(outer_only, mid, None).ok_or_else(not_simple)?;
                if outer_count(&b) <= max {
                    high = mid;
                    found = b;
                } else {
                    low = mid;
                }
            }
            tolerance = high;
            let outer = found[0].clone().unwrap_or_default();
            breaks = simplify(&borders, tolerance, Some(&outer)).ok_or_else(not_simple)?;
        }
    }
    // Dropped holes (cut by an outer ring held to `max_vertices`) are left out.
    let kept: Vec<(usize, Vec<usize>)> = breaks
        .into_iter()
        .enumerate()
        .filter_map(|(r, b)| b.map(|b| (r, b)))
        .collect();
    let point_rings: Vec<&Vec<[f64; 2]>> = kept.iter().map(|(r, _)| &point_rings[*r]).collect();
    let breaks: Vec<Vec<usize>> = kept.into_iter().map(|(_, b)| b).collect();
    // Rounded to 1e-9 px, so that exact inputs give clean numbers.
    let fitted: Vec<Vec<[f64; 2]>> = point_rings
        .iter()
        .zip(&breaks)
        .enumerate()
        .map(|(r, (points, br))| {
            fit_vertices(points, br, tolerance, r == 0)
                .into_iter()
                .map(|p| [(p[0] * 1e9).round() / 1e9, (p[1] * 1e9).round() / 1e9])
                .collect()
        })
        .collect();
    let fitted_ok = simplify::faults(&fitted).is_empty();
    let rings: Vec<Vec<[f64; 2]>> = match (fitted_ok, Polygon::new(&fitted[0])) {
        (true, Ok(_)) if fitted[1..].iter().all(|h| Polygon::new(h).is_ok()) => fitted,
        _ => point_rings
            .iter()
            .zip(&breaks)
            .map(|(points, br)| br.iter().map(|&i| points[i]).collect())
            .collect(),
    };
    let polygon = Polygon::new(&rings[0]).map_err(|e| {
        image_error(format!(
            "the outline at tolerance {} px is not a valid polygon ({e})",
            short(tolerance)
        ))
    })?;
    Ok(Outline {
        polygon,
        holes: rings[1..].to_vec(),
        pixels: region.pixels,
        threshold,
        tolerance,
        border_pixels: region.outer.len(),
        width,
        height,
    })
}
