//! Polygons from images (cargo feature `image`): outlines of drawn shapes, noise, inversion and the errors.
#![cfg(feature = "image")]
#![allow(clippy::unwrap_used)]

use fcgrasp::imaging::*;
use fcgrasp::Polygon;
use image::{GrayImage, Luma};
use std::io::Cursor;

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
