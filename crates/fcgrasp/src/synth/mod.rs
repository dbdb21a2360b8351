//! Grasp synthesis: the GA with the paper's or the epsilon objective, for one polygon or many.
//!
//! [`solve`] finds a grasp of one polygon, [`solve_many`] of many; [`Control`] says
//! whether a run can be cancelled and how it uses threads. Either way a run is fixed
//! by its seed: the GA breeds each generation before evaluating it and depends only on
//! the values.

mod alternatives;
mod evaluator;
pub mod ga;
mod limits;
mod objective;
mod options;
mod partner;
mod robust;

use crate::error::{Error, Result};
use crate::geometry::Polygon;
use crate::grasp::contact::Contact;
use crate::quality::{analyze, Analysis};
pub use alternatives::Alternative;
use alternatives::Archive;
pub use evaluator::{contact_for_gene, contact_for_gene_within};
use evaluator::{
    generation_time, Evaluator, Scratch, PARALLEL_EVALUATION_MIN, PARALLEL_GENERATION_TIME,
};
pub use ga::GaConfig;
pub use limits::{
    arc_between, check_edge_margin, check_min_spacing, default_edge_margin, default_min_spacing,
    Limits, DEFAULT_MARGIN_FRACTION, DEFAULT_SPACING_FRACTION, LIMIT_SLACK,
};
pub use options::{Approach, Objective, SolveSettings, MAX_ALTERNATIVES};
use rayon::prelude::*;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

crate::record! {
    /// The result of a synthesis run.
    #[derive(Debug, Clone, PartialEq)]
    pub struct Solution {
        /// Full analysis of the best grasp (its columns in line).
        pub analysis: Analysis => inline,
        /// The objective's value at the grasp found (the paper's fitness, or minus the signed epsilon); lower is better.
        pub fitness: f64,
        /// Best and mean fitness per generation (generations + 1, 2), starting with the initial population.
        pub history: Vec<[f64; 2]>,
        /// Generations run (fewer than asked after a stall).
        pub generations: usize,
        /// Fitness evaluations performed.
        pub evaluations: usize,
        /// The seed used: pass it back to repeat the run exactly.
        pub seed: u64,
        /// Wall time of the run, in seconds.
        pub elapsed_s: f64,
        /// Up to `alternatives` further grasps of the run, pairwise distinct and distinct from the best, best first, each with its fitness and analysis.
        pub alternatives: Vec<Alternative>,
        /// Every setting of the run, with the defaults it resolved: the immigrant rate, the elite, the approach, min_spacing and edge_margin used on this polygon.
        pub settings: SolveSettings,
    }
}

/// How a generation's fitness values are computed. The result is the same either
/// way (the search depends only on the values).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Evaluation {
    /// On the calling thread ([`solve_many`]: one shape after another).
    Sequential,
    /// [`solve`]: each generation shared with a partner thread when it is estimated
    /// to take long enough to gain from it and a core is spare (see [`solve`]);
    /// [`solve_many`]: the shapes in parallel on rayon's pool, each on one thread.
    #[default]
    Parallel,
}

/// How a run is controlled: an optional cancellation flag and the [`Evaluation`].
///
/// `Control::default()` cannot be cancelled and evaluates in parallel.
///
/// # Example
/// ```
/// use fcgrasp::synth::{Control, Evaluation};
/// use std::sync::atomic::AtomicBool;
/// let stop = AtomicBool::new(false);
/// let control = Control::cancellable(&stop).with_evaluation(Evaluation::Sequential);
/// assert!(control.cancel.is_some());
/// assert_eq!(Control::default().evaluation, Evaluation::Parallel);
/// ```
#[derive(Debug, Clone, Copy, Default)]
pub struct Control<'a> {
    /// When given, checked once per generation: soon after it is set the run stops
    /// with [`Error::Cancelled`].
    pub cancel: Option<&'a AtomicBool>,
    /// How the fitness values are computed.
    pub evaluation: Evaluation,
}

impl<'a> Control<'a> {
    /// The default control with the cancellation flag `cancel`.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::synth::{Control, Evaluation};
    /// use std::sync::atomic::AtomicBool;
    /// let stop = AtomicBool::new(false);
    /// let control = Control::cancellable(&stop);
    /// assert!(control.cancel.is_some_and(|flag| std::ptr::eq(flag, &stop)));
    /// assert_eq!(control.evaluation, Evaluation::Parallel);
    /// ```
    pub fn cancellable(cancel: &'a AtomicBool) -> Self {
        Control {
            cancel: Some(cancel),
            ..Control::default()
        }
    }

    /// This control with `evaluation`.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::synth::{Control, Evaluation};
    /// use std::sync::atomic::AtomicBool;
    /// let stop = AtomicBool::new(false);
    /// let control = Control::cancellable(&stop).with_evaluation(Evaluation::Sequential);
    /// assert_eq!(control.evaluation, Evaluation::Sequential);
    /// // The flag is kept.
    /// assert!(control.cancel.is_some_and(|flag| std::ptr::eq(flag, &stop)));
    /// assert!(Control::default().with_evaluation(Evaluation::Sequential).cancel.is_none());
    /// ```
    pub fn with_evaluation(self, evaluation: Evaluation) -> Self {
        Control { evaluation, ..self }
    }
}

/// Finds a grasp of `options.fingers` fingers on `polygon` with the GA.
///
/// With [`Evaluation::Parallel`], a few spread grasps are timed first; if a
/// generation would take at least 60 µs (about 5 fingers or more at the default
/// population) and the process has a core without a partner, a partner thread
/// evaluates every other individual of each generation while this one evaluates the
/// rest. The two wait for each other by spinning (a sleeping thread takes tens of µs
/// to wake on a virtual machine), so for the run's duration both cores are busy. The
/// search is the same: the GA breeds each generation before evaluating it and
/// depends only on the values.
///
/// # Errors
/// [`Error::InvalidArgument`] for invalid options (see [`SolveSettings::validate`]);
/// [`Error::Cancelled`] once `control.cancel` is set.
///
/// # Example
/// ```
/// use fcgrasp::synth::{solve, Control, Evaluation, SolveSettings};
/// use fcgrasp::{Error, Polygon};
/// use std::sync::atomic::AtomicBool;
/// let h = 3f64.sqrt() / 2.0;
/// let triangle = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [0.5, h]]).unwrap();
/// let mut options = SolveSettings::default();
/// options.ga.seed = 1;
/// let found = solve(&triangle, &options, &Control::default()).unwrap();
/// assert!(found.analysis.force_closure);
/// assert!(found.fitness < 0.01);
///
/// // 8 fingers: long enough generations for a partner thread (when a core is spare).
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let mut options = SolveSettings { fingers: 8, ..SolveSettings::default() };
/// options.ga.generations = 20;
/// let sequential = Control::default().with_evaluation(Evaluation::Sequential);
/// let one = solve(&square, &options, &sequential).unwrap();
/// let two = solve(&square, &options, &Control::default()).unwrap();
/// assert_eq!((one.fitness, one.history), (two.fitness, two.history));
///
/// let stop = AtomicBool::new(true);
/// let err = solve(&square, &options, &Control::cancellable(&stop)).unwrap_err();
/// assert_eq!(err, Error::Cancelled);
/// ```
pub fn solve(
    polygon: &Polygon,
    options: &SolveSettings,
    control: &Control<'_>,
) -> Result<Solution> {
    let parallel = control.evaluation == Evaluation::Parallel
        && options.validate().is_ok()
        && options.ga.population - options.ga.elite() >= PARALLEL_EVALUATION_MIN
        && Limits::resolve(polygon, options).is_ok_and(|limits| {
            generation_time(polygon, options, limits) >= PARALLEL_GENERATION_TIME
        });
    synthesize(polygon, options, control.cancel, parallel)
}

fn synthesize(
    polygon: &Polygon,
    options: &SolveSettings,
    cancel: Option<&AtomicBool>,
    parallel: bool,
) -> Result<Solution> {
    options.validate()?;
    let started = Instant::now();
    let limits = Limits::resolve(polygon, options)?;
    let mut options = *options;
    options.ga.immigrant_rate = Some(
        options
            .ga
            .immigrant_rate
            .unwrap_or(options.objective.default_immigrant_rate()),
    );
    let options = &options;
    let evaluator = Evaluator::new(polygon, *options, limits);
    let knots: Vec<f64> = (0..polygon.n_edges())
        .map(|i| polygon.perimeter_coordinate(i, 0.0))
        .chain(std::iter::once(1.0))
        .collect();
    let locate = |s: f64| {
        let c = contact_for_gene_within(polygon, s, limits.edge_margin);
        (c.edge, c.s)
    };
    // One more than asked: the best grasp itself is among the best distinct ones.
    let mut archive = Archive::new(
        options.alternatives + usize::from(options.alternatives > 0),
        limits.min_spacing / polygon.perimeter(),
        &locate,
    );
    let mut run = |evaluate: &mut dyn FnMut(&[f64], &mut [f64])| {
        ga::run(
            options.fingers,
            &options.ga,
            &knots,
            cancel,
            |population, fitness| {
                evaluate(population, fitness);
                archive.offer(population, fitness);
            },
        )
    };
    // Fresh buffers per half generation: two small allocations against ~10 µs of work.
    let fitness_of = |population: &[f64], fitness: &mut [f64]| {
        evaluator.evaluate_here(population, fitness, &mut Scratch::default());
    };
    let outcome = if parallel {
        partner::with_partner(options.fingers, PARALLEL_EVALUATION_MIN, &fitness_of, run)?
    } else {
        let mut scratch = Scratch::default();
        run(&mut |population, fitness| evaluator.evaluate_here(population, fitness, &mut scratch))?
    };
    let contacts: Vec<Contact> = outcome
        .best
        .iter()
        .map(|&s| contact_for_gene_within(polygon, s, limits.edge_margin))
        .collect();
    let analysis = analyze_as_approached(polygon, &contacts, options)?;
    let mut best = Archive::new(1, limits.min_spacing / polygon.perimeter(), &locate);
    best.offer(&outcome.best, &[outcome.best_fitness]);
    let alternatives = archive
        .into_kept()
        .into_iter()
        .filter(|candidate| !best.is_known(&candidate.genes))
        .take(options.alternatives)
        .map(|candidate| {
            let contacts: Vec<Contact> = candidate
                .genes
                .iter()
                .map(|&s| contact_for_gene_within(polygon, s, limits.edge_margin))
                .collect();
            Ok(Alternative {
                fitness: candidate.fitness,
                analysis: analyze_as_approached(polygon, &contacts, options)?,
            })
        })
        .collect::<Result<Vec<_>>>()?;
    let mut settings = *options;
    settings.ga.elite = Some(options.ga.elite());
    settings.approach = options.approach.resolve(polygon);
    settings.min_spacing = Some(limits.min_spacing);
    settings.edge_margin = Some(limits.edge_margin);
    Ok(Solution {
        analysis,
        fitness: outcome.best_fitness,
        history: outcome.history,
        generations: outcome.generations,
        evaluations: outcome.evaluations,
        seed: options.ga.seed,
        elapsed_s: started.elapsed().as_secs_f64(),
        alternatives,
        settings,
    })
}

/// The seed of shape `index` in a batch run with base seed `base` (the top 53 bits of
/// SplitMix64 of `base + index * golden ratio`), so each shape's search is
/// independent and can be repeated alone with [`solve`]. Below `2^53`, so that it
/// survives JSON readers that hold numbers as doubles (JavaScript, pandas' float
/// columns).
///
/// # Example
/// ```
/// use fcgrasp::synth::derive_seed;
/// assert_ne!(derive_seed(1, 0), derive_seed(1, 1));
/// assert_eq!(derive_seed(1, 5), derive_seed(1, 5));
/// assert!(derive_seed(u64::MAX, 7) < 1 << 53);
/// ```
pub fn derive_seed(base: u64, index: u64) -> u64 {
    let mut z = base.wrapping_add(index.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    (z ^ (z >> 31)) >> 11
}

/// Solves many polygons, shape `i` with seed `seeds[i]`; each result equals [`solve`]
/// of that polygon with that seed. With [`Evaluation::Parallel`] the shapes are
/// solved in parallel on rayon's pool, each on one thread; with
/// [`Evaluation::Sequential`] one after another on the calling thread.
///
/// # Errors
/// [`Error::InvalidArgument`] for invalid options or when `seeds` and `polygons`
/// differ in length; [`Error::Cancelled`] once `control.cancel` is set.
///
/// # Example
/// ```
/// use fcgrasp::synth::{solve, solve_many, Control, GaConfig, SolveSettings};
/// use fcgrasp::Polygon;
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let options = SolveSettings { ga: GaConfig { generations: 10, ..Default::default() }, ..Default::default() };
/// let control = Control::default();
/// let many = solve_many(&[square.clone(), square.clone()], &options, &[3, 4], &control).unwrap();
/// let mut one = options;
/// one.ga.seed = 4;
/// let alone = solve(&square, &one, &control).unwrap();
/// assert_eq!((&many[1].analysis.contacts, many[1].fitness), (&alone.analysis.contacts, alone.fitness));
/// ```
pub fn solve_many(
    polygons: &[Polygon],
    options: &SolveSettings,
    seeds: &[u64],
    control: &Control<'_>,
) -> Result<Vec<Solution>> {
    options.validate()?;
    if seeds.len() != polygons.len() {
        return Err(Error::argument(
            "seeds",
            format!("got {} seeds for {} polygons", seeds.len(), polygons.len()),
        ));
    }
    let each = Control {
        cancel: control.cancel,
        evaluation: Evaluation::Sequential,
    };
    let solve_one = |(polygon, &seed): (&Polygon, &u64)| {
        let mut one = *options;
        one.ga.seed = seed;
        solve(polygon, &one, &each)
    };
    match control.evaluation {
        Evaluation::Parallel => polygons
            .par_iter()
            .zip(seeds.par_iter())
            .map(solve_one)
            .collect(),
        Evaluation::Sequential => polygons.iter().zip(seeds).map(solve_one).collect(),
    }
}

/// [`analyze`], with `approachable` judged as the run's approach reaches the
/// contacts (from above for [`Approach::Top`]).
fn analyze_as_approached(
    polygon: &Polygon,
    contacts: &[Contact],
    options: &SolveSettings,
) -> Result<Analysis> {
    let mut analysis = analyze(polygon, contacts, options.mu, &options.quality)?;
    if options.approach == Approach::Top {
        analysis.approachable =
            crate::approach::reachable_from_above(polygon, contacts, &options.quality.finger);
    }
    Ok(analysis)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::test_support::{regular, u_shape};

    /// [`solve`] with the default control.
    fn solve_plain(polygon: &Polygon, options: &SolveSettings) -> Result<Solution> {
        solve(polygon, options, &Control::default())
    }

    #[test]
    fn paper_objective_reaches_midpoints_on_a_square() {
        let options = SolveSettings {
            ga: GaConfig {
                seed: 9,
                ..GaConfig::default()
            },
            ..SolveSettings::default()
        };
        let found = solve_plain(&regular(4), &options).unwrap();
        assert!(found.analysis.force_closure);
        assert!(found.fitness <= 0.005, "{}", found.fitness);
        assert_eq!(found.fitness, found.analysis.paper_fitness);
    }

    #[test]
    fn epsilon_objective_finds_force_closure() {
        let options = SolveSettings {
            objective: Objective::Epsilon,
            ga: GaConfig {
                seed: 2,
                ..GaConfig::default()
            },
            ..SolveSettings::default()
        };
        let found = solve_plain(&regular(6), &options).unwrap();
        assert!(found.analysis.force_closure);
        assert!((found.fitness + found.analysis.epsilon).abs() < 1e-12);
    }

    #[test]
    fn frictionless_with_three_fingers_is_rejected() {
        let options = SolveSettings {
            mu: 0.0,
            ..SolveSettings::default()
        };
        let err = solve_plain(&regular(4), &options).unwrap_err();
        assert!(
            err.to_string().contains("needs at least 4 fingers"),
            "{err}"
        );
    }

    #[test]
    fn frictionless_four_fingers_find_force_closure_on_a_square() {
        let options = SolveSettings {
            mu: 0.0,
            fingers: 4,
            ..SolveSettings::default()
        };
        for seed in 0..5 {
            let found = solve_plain(
                &regular(4),
                &SolveSettings {
                    ga: GaConfig {
                        seed,
                        ..GaConfig::default()
                    },
                    ..options
                },
            )
            .unwrap();
            assert!(found.analysis.force_closure, "seed {seed}");
        }
    }

    #[test]
    fn approach_check_keeps_fingers_out_of_the_u_slot_walls() {
        // The inner walls of the slot (edges 3 and 5) face each other: blocked.
        let u = u_shape();
        for seed in 0..5 {
            let options = SolveSettings {
                ga: GaConfig {
                    seed,
                    ..GaConfig::default()
                },
                ..SolveSettings::default()
            };
            let found = solve_plain(&u, &options).unwrap();
            assert_eq!(found.settings.approach, Approach::Normal);
            assert!(
                found.analysis.approachable.iter().all(|&a| a),
                "seed {seed}"
            );
            assert!(found
                .analysis
                .contacts
                .iter()
                .all(|c| c.edge != 3 && c.edge != 5));
        }
    }

    #[test]
    fn parallel_evaluation_gives_the_sequential_result() {
        // Ten fingers and 150 individuals: a generation takes well over the split
        // threshold, so (when a core is spare) a partner thread evaluates half of each
        // one; the search must not notice, for either objective and with the approach
        // penalty. (`partner`'s own tests check the split itself.)
        let sequential = Control::default().with_evaluation(Evaluation::Sequential);
        for polygon in [regular(7), u_shape()] {
            for objective in [Objective::Paper, Objective::Epsilon] {
                for approach in [Approach::Off, Approach::Normal] {
                    let mut options = SolveSettings {
                        objective,
                        approach,
                        fingers: 10,
                        ..SolveSettings::default()
                    };
                    options.ga.seed = 5;
                    options.ga.population = 150;
                    options.ga.generations = 10;
                    let one = solve(&polygon, &options, &sequential).unwrap();
                    let many = solve(&polygon, &options, &Control::default()).unwrap();
                    assert_eq!(one.history, many.history, "{objective:?} {approach:?}");
                    assert_eq!(one.fitness, many.fitness);
                    assert_eq!(one.analysis.contacts, many.analysis.contacts);
                    assert_eq!(one.evaluations, many.evaluations);
                }
            }
        }
    }

    #[test]
    fn derived_seeds_are_distinct() {
        let seeds: std::collections::HashSet<u64> = (0..1000).map(|i| derive_seed(42, i)).collect();
        assert_eq!(seeds.len(), 1000);
    }
}
