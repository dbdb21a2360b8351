//! The spacing and edge-margin limits of synthesis: no limits give the GA of the paper's fitness (rebuilt here from the public analysis), the defaults keep fingers apart and off the corners, and alternatives are distinct.
#![allow(clippy::unwrap_used)]

use fcgrasp::synth::{
    arc_between, contact_for_gene, ga, solve, Control, Evaluation, Objective, SolveSettings,
};
use fcgrasp::{analyze, Contact, Polygon, Solution};

fn rectangle() -> Polygon {
    Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]).unwrap()
}

fn square() -> Polygon {
    Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap()
}

fn sequential() -> Control<'static> {
    Control::default().with_evaluation(Evaluation::Sequential)
}

fn settings(objective: Objective, seed: u64) -> SolveSettings {
    let mut options = SolveSettings {
        objective,
        ..SolveSettings::default()
    };
    options.ga.seed = seed;
    options
}

/// The GA without limits, written from its documented parts: the objective of the
/// analysis of each gene's contact (docs/conventions.md §4 and §5), on a convex
/// polygon (no approach check), with the objective's default immigrant rate.
fn unlimited_run(polygon: &Polygon, options: &SolveSettings) -> ga::GaOutcome {
    let mut config = options.ga;
    config.immigrant_rate = Some(options.objective.default_immigrant_rate());
    let knots: Vec<f64> = (0..polygon.n_edges())
        .map(|i| polygon.perimeter_coordinate(i, 0.0))
        .chain(std::iter::once(1.0))
        .collect();
    let fingers = options.fingers;
    ga::run(fingers, &config, &knots, None, |population, fitness| {
        for (genes, value) in population.chunks(fingers).zip(fitness.iter_mut()) {
            let contacts: Vec<Contact> = genes
                .iter()
                .map(|&s| contact_for_gene(polygon, s))
                .collect();
            let a = analyze(polygon, &contacts, options.mu, &options.quality).unwrap();
            *value = match options.objective {
                Objective::Paper => a.paper_fitness,
                _ => -a.signed_epsilon,
            };
        }
    })
    .unwrap()
}

#[test]
fn zero_limits_are_the_unlimited_ga() {
    for polygon in [rectangle(), square()] {
        for objective in [Objective::Paper, Objective::Epsilon] {
            for seed in [1, 2] {
                let mut options = settings(objective, seed);
                options.ga.generations = 40;
                options.min_spacing = Some(0.0);
                options.edge_margin = Some(0.0);
                let found = solve(&polygon, &options, &sequential()).unwrap();
                let expected = unlimited_run(&polygon, &options);
                assert_eq!(found.history, expected.history, "{objective:?} seed {seed}");
                assert_eq!(found.fitness, expected.best_fitness);
                let s: Vec<f64> = expected
                    .best
                    .iter()
                    .map(|&g| contact_for_gene(&polygon, g).s)
                    .collect();
                let found_s: Vec<f64> = found.analysis.contacts.iter().map(|c| c.s).collect();
                assert_eq!(found_s, s);
            }
        }
    }
}

fn closest_pair(polygon: &Polygon, found: &Solution) -> f64 {
    let c = &found.analysis.contacts;
    let mut least = f64::INFINITY;
    for i in 0..c.len() {
        for j in i + 1..c.len() {
            least = least.min(arc_between(c[i].s, c[j].s) * polygon.perimeter());
        }
    }
    least
}

fn least_clearance(polygon: &Polygon, found: &Solution) -> f64 {
    found
        .analysis
        .contacts
        .iter()
        .map(|c| {
            let (a, b) = polygon.edge(c.edge);
            (c.point - a).norm().min((c.point - b).norm())
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn the_rectangle_no_longer_gets_two_fingers_on_one_spot() {
    // Without limits the paper's fitness is happy with two of three fingers at the
    // midpoint of the top (docs/conventions.md §4: F = 0 there too).
    let polygon = rectangle();
    let mut options = settings(Objective::Paper, 1);
    let found = solve(&polygon, &options, &sequential()).unwrap();
    let spacing = found.settings.min_spacing.unwrap();
    assert!((spacing - 0.06).abs() < 1e-15, "1 % of the perimeter 6");
    assert!(closest_pair(&polygon, &found) >= spacing);
    assert!(found.analysis.force_closure);
    options.min_spacing = Some(0.0);
    options.edge_margin = Some(0.0);
    let old = solve(&polygon, &options, &sequential()).unwrap();
    assert!(closest_pair(&polygon, &old) < 1e-3);
}

#[test]
fn the_epsilon_corner_grasp_of_a_square_moves_inward_with_the_margin() {
    // Epsilon pulls the four fingers of a square towards its corners (a pinwheel):
    // with a margin m each contact sits on the margin, to the GA's resolution, so the
    // grasp moves inward as m grows; the margin only shrinks the admissible grasps,
    // so epsilon cannot grow with it.
    let polygon = square();
    let mut mean_clearance = Vec::new();
    let mut epsilon = Vec::new();
    for margin in [0.0, 0.1, 0.2] {
        let mut options = settings(Objective::Epsilon, 3);
        options.fingers = 4;
        options.edge_margin = Some(margin);
        options.min_spacing = Some(0.0);
        let found = solve(&polygon, &options, &sequential()).unwrap();
        assert!(found.analysis.force_closure);
        assert!(least_clearance(&polygon, &found) >= margin);
        let clearances: Vec<f64> = found
            .analysis
            .contacts
            .iter()
            .map(|c| c.t.min(1.0 - c.t))
            .collect();
        let mean = clearances.iter().sum::<f64>() / 4.0;
        assert!(mean < margin + 0.06, "margin {margin}: {clearances:?}");
        mean_clearance.push(mean);
        epsilon.push(found.analysis.epsilon);
    }
    assert!(
        mean_clearance.windows(2).all(|w| w[1] > w[0]),
        "{mean_clearance:?}"
    );
    assert!(epsilon.windows(2).all(|w| w[1] < w[0]), "{epsilon:?}");
}

#[test]
fn alternatives_are_distinct_from_the_best_and_each_other() {
    let polygon =
        Polygon::new(&[[0.0, 0.0], [3.0, 0.0], [3.0, 1.0], [1.0, 2.0], [0.0, 1.5]]).unwrap();
    let mut options = settings(Objective::Paper, 4);
    options.alternatives = 5;
    let found = solve(&polygon, &options, &sequential()).unwrap();
    assert_eq!(found.alternatives.len(), 5);
    let tolerance = found.settings.min_spacing.unwrap() / polygon.perimeter();
    let key = |contacts: &[Contact]| {
        let mut k: Vec<(usize, f64)> = contacts.iter().map(|c| (c.edge, c.s)).collect();
        k.sort_by(|a, b| a.1.total_cmp(&b.1));
        k
    };
    let mut grasps = vec![key(&found.analysis.contacts)];
    grasps.extend(found.alternatives.iter().map(|a| key(&a.analysis.contacts)));
    for i in 0..grasps.len() {
        for j in i + 1..grasps.len() {
            let (a, b) = (&grasps[i], &grasps[j]);
            let mut ea: Vec<usize> = a.iter().map(|x| x.0).collect();
            let mut eb: Vec<usize> = b.iter().map(|x| x.0).collect();
            ea.sort_unstable();
            eb.sort_unstable();
            let far = a
                .iter()
                .zip(b)
                .any(|(x, y)| arc_between(x.1, y.1) > tolerance);
            assert!(
                ea != eb || far,
                "grasps {i} and {j} are the same: {a:?} {b:?}"
            );
        }
    }
    // Best first, none better than the best, each with its own analysis.
    let fitness: Vec<f64> = found.alternatives.iter().map(|a| a.fitness).collect();
    assert!(fitness.windows(2).all(|w| w[0] <= w[1]), "{fitness:?}");
    assert!(fitness[0] >= found.fitness);
    for alternative in &found.alternatives {
        assert!(alternative.analysis.force_closure);
        assert_eq!(alternative.fitness, alternative.analysis.paper_fitness);
    }
    // Asking for alternatives does not change the run.
    options.alternatives = 0;
    let alone = solve(&polygon, &options, &sequential()).unwrap();
    assert_eq!(
        (alone.history, alone.fitness),
        (found.history, found.fitness)
    );
    assert!(alone.alternatives.is_empty());
}
