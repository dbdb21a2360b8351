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

mod fit;

use crate::error::{short, Error, Result};
use crate::geometry::Polygon;
use ::image::{GrayImage, ImageReader, Luma};
use fit::{breakpoints, fit_vertices};
use imageproc::contours::{find_contours, BorderType};
use imageproc::contrast::otsu_level;
use imageproc::filter::median_filter;
use imageproc::geometry::contour_area;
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
