#![allow(clippy::unwrap_used)]
use super::*;
use crate::closure::is_force_closure;
use crate::grasp::{primitive_wrenches, Contact};
use crate::test_support::{rectangle, u_shape};

fn run(polygon: &Polygon, settings: AntipodalSettings) -> AntipodalGrasps {
    antipodal_grasps(polygon, &settings, None).unwrap()
}

/// Whether `t` lies inside the counter-clockwise `ring`, `slack` from its border.
fn inside(ring: &[Pt], t: Pt, slack: f64) -> bool {
    let n = ring.len();
    let mut winding = false;
    for k in 0..n {
        let (p, q) = (ring[k], ring[(k + 1) % n]);
        if (p[1] > t[1]) != (q[1] > t[1]) {
            let x = p[0] + (t[1] - p[1]) / (q[1] - p[1]) * (q[0] - p[0]);
            if x > t[0] {
                winding = !winding;
            }
        }
    }
    winding && plane::border_distance(ring, t, [1.0, 1.0]) > slack
}

#[test]
fn a_rectangle_has_the_closed_form_bands() {
    // 2 x 1: bottom x = 2 t_0, top x = 2 (1 - t_2): |1 - t_0 - t_2| < mu / 2.
    let rect = rectangle(2.0, 1.0);
    let g = run(&rect, AntipodalSettings::default());
    assert_eq!(g.regions.len(), 2);
    let long = g.regions.iter().find(|r| r.edges == [0, 2]).unwrap();
    let k: f64 = 0.15;
    assert!((long.area - (1.0 - (1.0 - k).powi(2))).abs() < 1e-12);
    // Short sides: |1 - t_1 - t_3| < 0.3 * 2 / 1.
    let short = g.regions.iter().find(|r| r.edges == [1, 3]).unwrap();
    assert!((short.area - (1.0 - 0.4f64.powi(2))).abs() < 1e-12);
    // Best: perpendicular, in the middle of the band.
    assert!(long.angle.abs() < 1e-12 && (long.t[0] + long.t[1] - 1.0).abs() < 1e-9);
    assert!((long.t[0] - 0.5).abs() < 1e-6, "{:?}", long.t);
    assert!((long.opening - 1.0).abs() < 1e-9);
    assert!(long.required_friction < 1e-9 && long.epsilon > 0.0);
}

#[test]
fn every_region_point_is_force_closure_and_every_grasp_is_in_a_region() {
    let shapes = [
        Polygon::new(&[[0.0, 0.0], [3.0, 0.2], [2.2, 2.0], [0.4, 1.6]]).unwrap(),
        Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [0.3, 0.8]]).unwrap(),
        u_shape(),
    ];
    let mut state = 12345u64;
    let mut rand = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for polygon in &shapes {
        let settings = AntipodalSettings {
            mu: 0.4,
            direction: "both".into(),
            approach: "none".into(),
            ..Default::default()
        };
        let g = run(polygon, settings);
        let n = polygon.n_edges();
        for _ in 0..4000 {
            let (i, j) = ((rand() * n as f64) as usize, (rand() * n as f64) as usize);
            if i >= j {
                continue;
            }
            let t = [0.001 + 0.998 * rand(), 0.001 + 0.998 * rand()];
            let cs = [
                Contact::on_edge(polygon, i, t[0]).unwrap(),
                Contact::on_edge(polygon, j, t[1]).unwrap(),
            ];
            let fc = is_force_closure(&primitive_wrenches(polygon, &cs, 0.4));
            let inside_any = g
                .regions
                .iter()
                .any(|r| r.edges == [i, j] && inside(&r.polygon, t, 0.0));
            let deep = g
                .regions
                .iter()
                .any(|r| r.edges == [i, j] && inside(&r.polygon, t, 1e-7));
            if deep {
                assert!(fc, "edges {i} {j} t {t:?}");
            }
            if fc {
                assert!(inside_any, "edges {i} {j} t {t:?} missing");
            }
        }
    }
}

#[test]
fn max_opening_keeps_only_short_grasps_and_most_of_the_area() {
    let rect = rectangle(2.0, 1.0);
    let g = run(
        &rect,
        AntipodalSettings {
            max_opening: Some(1.02),
            ..Default::default()
        },
    );
    // Only the long sides (1 apart); |x_b - x_a| <= sqrt(1.02^2 - 1) = 0.201 < mu:
    // |1 - t_0 - t_2| <= 0.1005, a band cut exactly (the sides are parallel).
    assert_eq!(g.regions.len(), 1);
    let k = 1.02f64.powi(2).sub_one().sqrt() / 2.0;
    let exact = 1.0 - (1.0 - k).powi(2);
    let r = &g.regions[0];
    assert!(r.area <= exact + 1e-12 && r.area >= (1.0 - limits::AREA_LOSS) * exact);
    assert!(!r.exact);
}

trait SubOne {
    fn sub_one(self) -> f64;
}
impl SubOne for f64 {
    fn sub_one(self) -> f64 {
        self - 1.0
    }
}

#[test]
fn bad_settings_name_the_argument() {
    let rect = rectangle(2.0, 1.0);
    let cases: [(AntipodalSettings, &str); 5] = [
        (
            AntipodalSettings {
                max_opening: Some(-1.0),
                ..Default::default()
            },
            "max_opening",
        ),
        (
            AntipodalSettings {
                min_opening: 3.0,
                max_opening: Some(2.0),
                ..Default::default()
            },
            "min_opening",
        ),
        (
            AntipodalSettings {
                jaw_width: -0.1,
                ..Default::default()
            },
            "jaw_width",
        ),
        (
            AntipodalSettings {
                edge_margin: 1.5,
                ..Default::default()
            },
            "edge 0",
        ),
        (
            AntipodalSettings {
                direction: "sideways".into(),
                ..Default::default()
            },
            "direction",
        ),
    ];
    for (settings, word) in cases {
        let err = antipodal_grasps(&rect, &settings, None)
            .unwrap_err()
            .to_string();
        assert!(err.contains(word), "{err}");
    }
}

#[test]
fn the_slot_of_a_u_holds_opening_grasps_that_closing_jaws_cannot_reach() {
    let u = u_shape();
    let open = run(
        &u,
        AntipodalSettings {
            direction: "open".into(),
            ..Default::default()
        },
    );
    // The slot walls x = 1 and x = 2 (edges 3 and 5).
    assert!(open.regions.iter().any(|r| r.edges == [3, 5]), "{open:?}");
    let close = run(&u, AntipodalSettings::default());
    assert!(!close.regions.iter().any(|r| r.edges == [3, 5]));
    let unchecked = run(
        &u,
        AntipodalSettings {
            approach: "none".into(),
            ..Default::default()
        },
    );
    // Outer wall x = 0 against the inner wall x = 1: force closure, but the jaw on
    // the inner wall would have to come through the other arm.
    // Only from high on the wall (y > 3 - tan(atan(0.3)) = 2.7) can it pass over the
    // right arm, tilted by up to atan(0.3).
    let area = |g: &AntipodalGrasps| -> f64 {
        g.regions
            .iter()
            .filter(|r| r.edges == [5, 7])
            .map(|r| r.area)
            .sum()
    };
    assert!(area(&unchecked) > 0.0);
    assert!(area(&close) < 0.1 * area(&unchecked));
    for r in close.regions.iter().filter(|r| r.edges == [5, 7]) {
        assert!(
            r.polygon.iter().all(|t| 1.0 + 2.0 * t[0] > 2.7 - 1e-9),
            "{:?}",
            r.polygon
        );
    }
}

#[test]
fn a_best_direction_at_a_corner_of_the_region_still_gives_a_contact_inside() {
    // A star polygon whose region on edges 3 and 8 has its best direction only at
    // the corner t = (0, 0), a vertex of the part.
    let v = [
        [0.5136487031959863, 0.18545964385853234],
        [0.616161957603001, 0.40151370690094834],
        [0.31619195542969775, 0.4355591187627087],
        [0.26873819385518083, 0.6534440912281722],
        [-0.15217400548148102, 0.961987142870008],
        [-0.22392572066878683, 0.7120727825912514],
        [-0.47451594893843296, -0.1957328973755822],
        [-0.2828658842418534, -0.20578719531896322],
        [-0.2619244950745846, -0.39837644561581936],
        [-0.08176962433668129, -0.6033369165367716],
        [0.3585027210706191, -0.839634149756824],
    ];
    let p = Polygon::new(&v).unwrap();
    let pair = Pair::of(&p, 3, 8);
    let mut scratch = Vec::new();
    let mu = 0.6653383654836138;
    let ring = pair.region(Direction::Close, mu, 0.0, &mut scratch);
    let r = region_record(&p, &pair, Direction::Close, ring.clone(), true, mu).unwrap();
    assert!(inside(&ring, [r.t[0], r.t[1]], 1e-6), "{:?}", r.t);
    assert!(r.epsilon > 0.0 && r.angle < mu.atan());
}

#[test]
fn the_reported_friction_is_the_cores_required_friction() {
    let polygon =
        Polygon::new(&[[0.0, 0.0], [3.0, 0.2], [2.2, 2.0], [0.4, 1.6], [-0.5, 0.7]]).unwrap();
    let g = run(
        &polygon,
        AntipodalSettings {
            mu: 0.8,
            ..Default::default()
        },
    );
    assert!(!g.regions.is_empty());
    for r in &g.regions {
        let cs = [
            Contact::on_edge(&polygon, r.edges[0], r.t[0]).unwrap(),
            Contact::on_edge(&polygon, r.edges[1], r.t[1]).unwrap(),
        ];
        let (core, _) = crate::quality::required_friction(&polygon, &cs);
        assert!(
            (core - r.required_friction).abs() <= 1e-9 * (1.0 + core),
            "{core} {r:?}"
        );
    }
}
