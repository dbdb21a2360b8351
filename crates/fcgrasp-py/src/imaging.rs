//! Polygons from images: decoding and outlining with the GIL released.

use crate::error::IntoPyResult;
use crate::geometry::array_of;
use fcgrasp::imaging::{self, OutlineOptions};
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2};
use pyo3::prelude::*;

/// Decodes PNG, JPEG or BMP bytes into an `(h, w)` `uint8` grey image.
#[pyfunction]
pub fn decode_image<'py>(py: Python<'py>, data: &[u8]) -> PyResult<Bound<'py, PyArray2<u8>>> {
    let data = data.to_vec();
    let image = py.detach(|| imaging::decode(&data)).py(py)?;
    let (w, h) = image.dimensions();
    PyArray1::from_vec(py, image.into_raw()).reshape([h as usize, w as usize])
}

/// The width, height and an owned copy of an `(h, w)` `uint8` grey image's pixels.
fn owned_pixels(
    py: Python<'_>,
    pixels: &PyReadonlyArray2<'_, u8>,
) -> PyResult<(u32, u32, Vec<u8>)> {
    let view = pixels.as_array();
    let (h, w) = view.dim();
    let too_big = |n: usize| {
        u32::try_from(n).map_err(|_| {
            crate::error::to_py_err(
                py,
                fcgrasp::Error::InvalidImage(format!("the image is too large ({w} x {h} pixels)")),
            )
        })
    };
    let (w32, h32) = (too_big(w)?, too_big(h)?);
    Ok((w32, h32, view.iter().copied().collect()))
}

/// The largest object's outline in an `(h, w)` `uint8` grey image:
/// `(vertices, threshold, tolerance, border_pixels)`.
#[pyfunction]
#[pyo3(signature = (pixels, threshold=None, tolerance=None, max_vertices=None, invert=false))]
pub fn outline<'py>(
    py: Python<'py>,
    pixels: PyReadonlyArray2<'_, u8>,
    threshold: Option<f64>,
    tolerance: Option<f64>,
    max_vertices: Option<usize>,
    invert: bool,
) -> PyResult<(Bound<'py, PyArray2<f64>>, f64, f64, usize)> {
    let (w32, h32, raw) = owned_pixels(py, &pixels)?;
    let options = OutlineOptions {
        threshold,
        tolerance,
        max_vertices,
        invert,
    };
    let found = py
        .detach(|| {
            imaging::gray_image(w32, h32, raw).and_then(|img| imaging::outline(&img, &options))
        })
        .py(py)?;
    let vertices = array_of(py, found.polygon.vertices().iter().map(|p| [p.x, p.y]))?;
    Ok((
        vertices,
        found.threshold,
        found.tolerance,
        found.border_pixels,
    ))
}

/// One object's outline: `(vertices, holes, pixels, tolerance, border_pixels)`.
type PartTuple<'py> = (
    Bound<'py, PyArray2<f64>>,
    Vec<Bound<'py, PyArray2<f64>>>,
    usize,
    f64,
    usize,
);

/// Every object of at least `min_area` pixels in an `(h, w)` `uint8` grey image, most
/// pixels first: `(threshold, [(vertices, holes, pixels, tolerance, border_pixels)])`.
#[pyfunction]
#[pyo3(signature = (pixels, min_area, holes, threshold=None, tolerance=None, max_vertices=None, invert=false))]
#[allow(clippy::too_many_arguments)]
pub fn outlines<'py>(
    py: Python<'py>,
    pixels: PyReadonlyArray2<'_, u8>,
    min_area: usize,
    holes: bool,
    threshold: Option<f64>,
    tolerance: Option<f64>,
    max_vertices: Option<usize>,
    invert: bool,
) -> PyResult<(f64, Vec<PartTuple<'py>>)> {
    let (w32, h32, raw) = owned_pixels(py, &pixels)?;
    let options = OutlineOptions {
        threshold,
        tolerance,
        max_vertices,
        invert,
    };
    let found = py
        .detach(|| {
            imaging::gray_image(w32, h32, raw)
                .and_then(|img| imaging::outlines(&img, &options, min_area, holes))
        })
        .py(py)?;
    let threshold = found.first().map_or(0.0, |o| o.threshold);
    let parts = found
        .iter()
        .map(|o| {
            let vertices = array_of(py, o.polygon.vertices().iter().map(|p| [p.x, p.y]))?;
            let rings = o
                .holes
                .iter()
                .map(|ring| array_of(py, ring.iter().copied()))
                .collect::<PyResult<Vec<_>>>()?;
            Ok((vertices, rings, o.pixels, o.tolerance, o.border_pixels))
        })
        .collect::<PyResult<Vec<_>>>()?;
    Ok((threshold, parts))
}
