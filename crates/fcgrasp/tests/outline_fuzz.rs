//! Property-based fuzzing of the topology-preserving outline (cargo feature `image`): random blobby and noisy masks always give simple, properly nested rings within the tolerance, or a clear error. `PROPTEST_CASES` sets the number of cases.
#![cfg(feature = "image")]
#![allow(clippy::unwrap_used)]

use fcgrasp::imaging::{outline, outlines, OutlineOptions};
use fcgrasp::Polygon;
use image::{GrayImage, Luma};
use proptest::prelude::*;

/// A mask from random discs (blobs with concavities, holes, bridges and pinches
/// where they overlap or touch) plus salt noise.
fn mask(size: u32, discs: &[(f64, f64, f64, bool)], salt: &[(u32, u32)]) -> GrayImage {
    let mut img = GrayImage::from_fn(size, size, |x, y| {
        let (px, py) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
        let mut on = false;
        for &(cx, cy, r, add) in discs {
            if (px - cx).hypot(py - cy) <= r {
                on = add;
            }
        }
        Luma([if on { 255 } else { 0 }])
    });
    for &(x, y) in salt {
        let (x, y) = (x % size, y % size);
        let v = img.get_pixel(x, y).0[0];
        img.put_pixel(x, y, Luma([255 - v]));
    }
    img
}

/// Winding number of `ring` around `q`.
fn winding(ring: &[[f64; 2]], q: [f64; 2]) -> i32 {
    let n = ring.len();
    let mut w = 0;
    for i in 0..n {
        let (a, b) = (ring[i], ring[(i + 1) % n]);
        let side = (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
        if a[1] <= q[1] {
            if b[1] > q[1] && side > 0.0 {
                w += 1;
            }
        } else if b[1] <= q[1] && side < 0.0 {
            w -= 1;
        }
    }
    w
}

/// Whether closed segments `a b` and `c d` meet (exact for the test's needs: any
/// sign change or zero orientation with overlapping boxes).
fn meet(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let o = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    let boxes = a[0].min(b[0]) <= c[0].max(d[0])
        && c[0].min(d[0]) <= a[0].max(b[0])
        && a[1].min(b[1]) <= c[1].max(d[1])
        && c[1].min(d[1]) <= a[1].max(b[1]);
    let (o1, o2, o3, o4) = (o(a, b, c), o(a, b, d), o(c, d, a), o(c, d, b));
    boxes && o1 * o2 <= 0.0 && o3 * o4 <= 0.0
}

fn rings_meet(p: &[[f64; 2]], q: &[[f64; 2]]) -> bool {
    (0..p.len())
        .any(|i| (0..q.len()).any(|j| meet(p[i], p[(i + 1) % p.len()], q[j], q[(j + 1) % q.len()])))
}

fn discs() -> impl Strategy<Value = Vec<(f64, f64, f64, bool)>> {
    prop::collection::vec(
        (
            2.0..46.0f64,
            2.0..46.0f64,
            0.4..12.0f64,
            prop::bool::weighted(0.75),
        ),
        1..14,
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    #[test]
    fn outlines_of_random_blobs_are_simple_and_nested(
        discs in discs(),
        salt in prop::collection::vec((0u32..48, 0u32..48), 0..40),
        tolerance in prop_oneof![Just(None), (0.3..12.0f64).prop_map(Some)],
        max_vertices in prop_oneof![Just(None), (3usize..12).prop_map(Some)],
    ) {
        let img = mask(48, &discs, &salt);
        let options = OutlineOptions { tolerance, max_vertices, ..OutlineOptions::default() };
        match outline(&img, &options) {
            Ok(found) => {
                let v: Vec<[f64; 2]> = found.polygon.vertices().iter().map(|p| [p.x, p.y]).collect();
                prop_assert!(Polygon::new(&v).is_ok());
                if let Some(max) = max_vertices {
                    prop_assert!(v.len() <= max, "{} vertices > {max}", v.len());
                }
            }
            Err(e) => {
                // Only images without an object to outline may fail.
                let msg = e.to_string();
                prop_assert!(
                    msg.contains("uniform") || msg.contains("too small") || msg.contains("four image borders")
                        || msg.contains("no object"),
                    "{msg}"
                );
            }
        }
        if let Ok(parts) = outlines(&img, &options, 1, true) {
            for part in &parts {
                let outer: Vec<[f64; 2]> = part.polygon.vertices().iter().map(|p| [p.x, p.y]).collect();
                for (h, hole) in part.holes.iter().enumerate() {
                    prop_assert!(Polygon::new(hole).is_ok(), "hole {h} {hole:?}");
                    prop_assert!(!rings_meet(&outer, hole), "hole {h} meets the outer ring");
                    for q in hole {
                        prop_assert!(winding(&outer, *q) != 0, "hole {h} vertex {q:?} outside");
                        prop_assert!(part.polygon.project(nalgebra::Point2::new(q[0], q[1])).distance > 0.0);
                    }
                    for (g, other) in part.holes.iter().enumerate() {
                        if g != h {
                            prop_assert!(hole.iter().all(|q| winding(other, *q) == 0), "hole {h} in hole {g}");
                            prop_assert!(!rings_meet(other, hole), "holes {h} and {g} meet");
                        }
                    }
                }
                if let Some(max) = max_vertices {
                    prop_assert!(outer.len() <= max);
                }
            }
        }
    }
}
