//! Property-based fuzzing of polygon validation, force closure and epsilon: arbitrary
//! inputs (NaN, infinities, huge, tiny and repeated values) never panic or hang, and
//! the answers are consistent. `PROPTEST_CASES` sets the number of cases (`make fuzz`).

use fcgrasp::closure::{epsilon, is_equilibrium, is_force_closure, min_norm_point, signed_epsilon};
use fcgrasp::{analyze, grasp::contacts_at_points, Contact, Polygon, QualitySettings};
use nalgebra::Vector3;
use proptest::prelude::*;

fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0..10.0f64,
        1 => Just(0.0),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(-f64::INFINITY),
        1 => Just(1e300),
        1 => Just(1e-300),
        1 => any::<f64>(),
    ]
}

fn vertices() -> impl Strategy<Value = Vec<[f64; 2]>> {
    prop::collection::vec([coordinate(), coordinate()], 0..9).prop_flat_map(|v| {
        let n = v.len();
        // Sometimes repeat a vertex.
        (Just(v), 0..n.max(1), 0..n.max(1), any::<bool>()).prop_map(|(mut v, a, b, repeat)| {
            if repeat && a < v.len() && b < v.len() {
                v[a] = v[b];
            }
            v
        })
    })
}

fn wrenches() -> impl Strategy<Value = Vec<Vector3<f64>>> {
    prop::collection::vec(
        prop_oneof![
            8 => (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(|(x, y, z)| Vector3::new(x, y, z)),
            1 => (coordinate(), coordinate(), coordinate()).prop_map(|(x, y, z)| Vector3::new(x, y, z)),
            1 => (-2.0..2.0f64, -2.0..2.0f64).prop_map(|(x, y)| Vector3::new(x, y, 1e-13 * x)),
        ],
        0..33,
    )
}

proptest! {
    #[test]
    fn polygon_validation_never_panics(v in vertices()) {
        if let Ok(p) = Polygon::new(&v) {
            prop_assert!(p.area() > 0.0 && p.rho().is_finite() && p.perimeter().is_finite());
            let c = p.centroid();
            prop_assert!(c.x.is_finite() && c.y.is_finite());
        }
    }

    #[test]
    fn closure_tests_are_consistent(w in wrenches()) {
        let fc = is_force_closure(&w);
        let eq = is_equilibrium(&w);
        let eps = epsilon(&w);
        let signed = signed_epsilon(&w);
        let nearest = min_norm_point(&w);
        let finite = w.iter().all(|x| x.iter().all(|c| c.is_finite()));
        if finite {
            prop_assert!(!fc || eq, "force closure without equilibrium");
            prop_assert!(eps >= 0.0);
            prop_assert_eq!(eps > 0.0, fc);
            if !w.is_empty() {
                prop_assert!(!signed.is_nan());
                prop_assert!((nearest.weights.iter().sum::<f64>() - 1.0).abs() < 1e-9);
                prop_assert!(nearest.weights.iter().all(|&l| l >= 0.0));
            }
        }
    }

    #[test]
    fn analysis_of_random_contacts_never_panics(
        n in 3usize..10,
        radius in prop_oneof![Just(1e-9), Just(1.0), Just(1e9)],
        s in prop::collection::vec(0.0..1.0f64, 1..7),
        mu in prop_oneof![Just(0.0), 0.0..2.0f64, Just(1e6)],
    ) {
        let v: Vec<[f64; 2]> = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                [radius * a.cos(), radius * a.sin()]
            })
            .collect();
        let p = Polygon::new(&v).expect("regular polygons are valid");
        let points: Vec<[f64; 2]> = s.iter().map(|&x| {
            let q = p.point_at(x);
            [q.x, q.y]
        }).collect();
        if let Ok(cs) = contacts_at_points(&p, &points) {
            let a = analyze(&p, &cs, mu, &QualitySettings::default()).expect("valid arguments");
            prop_assert!(!a.force_closure || a.equilibrium);
            prop_assert!(a.required_friction >= 0.0);
        }
        for &x in &s {
            let _ = Contact::at_perimeter(&p, x);
        }
    }
}
