//! Grasp synthesis: the GA with the paper's or the epsilon objective, for one polygon or many.

use crate::approach::blocked_count;
use crate::closure::{closure_and_equilibrium, signed_epsilon};
use crate::contact::{Contact, VERTEX_TOLERANCE};
use crate::error::{check_mu, Error, Result};
use crate::ga::{self, GaConfig};
use crate::partner;
use crate::polygon::Polygon;
use crate::quality::{analyze, fitness_from_tests, Analysis, QualityOptions, MAX_FINGERS};
use crate::wrench::WrenchFrame;
use rayon::prelude::*;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// What the GA minimises.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Objective {
    /// The paper's fitness: static penalties for failing equilibrium or force closure,
    /// plus the dynamic penalty on the mean grasping margin.
    Paper,
    /// Minus the signed Ferrari–Canny epsilon: maximises epsilon, and for grasps that
    /// are not force closure rewards getting the wrench hull closer to the origin.
    Epsilon,
}

impl Objective {
    /// Parses `"paper"` or `"epsilon"`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `objective` for any other name.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::solve::Objective;
    /// assert_eq!(Objective::parse("epsilon").unwrap(), Objective::Epsilon);
    /// assert!(Objective::parse("fast").is_err());
    /// ```
    pub fn parse(name: &str) -> Result<Objective> {
        match name {
            "paper" => Ok(Objective::Paper),
            "epsilon" => Ok(Objective::Epsilon),
            other => Err(Error::argument(
                "objective",
                format!("unknown objective {other:?}; expected \"paper\" or \"epsilon\""),
            )),
        }
    }

    /// The default share of random immigrants per generation: 0.1 for the paper's
    /// fitness, 0.3 for epsilon, whose landscape has strong local optima (e.g. all
    /// fingers at edge midpoints) away from the best grasp.
    ///
    /// # Example
    /// ```
    /// assert_eq!(fcgrasp::Objective::Epsilon.default_immigrant_rate(), 0.3);
    /// ```
    pub fn default_immigrant_rate(self) -> f64 {
        match self {
            Objective::Paper => 0.1,
            Objective::Epsilon => 0.3,
        }
    }

    /// The objective's name.
    pub fn name(self) -> &'static str {
        match self {
            Objective::Paper => "paper",
            Objective::Epsilon => "epsilon",
        }
    }
}

/// Whether the GA requires every finger to reach its contact along the outward normal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Approach {
    /// `Normal` on non-convex polygons, `Off` on convex ones (where every contact is
    /// approachable anyway).
    Auto,
    /// Penalise each contact that the finger of [`QualityOptions::finger`] cannot
    /// reach (see [`crate::approach`]), so that returned grasps are approachable
    /// whenever the GA finds such a grasp.
    Normal,
    /// No approach check.
    Off,
}

impl Approach {
    /// Parses `"auto"`, `"normal"` or `"none"`.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `approach` for any other name.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::solve::Approach;
    /// assert_eq!(Approach::parse("none").unwrap(), Approach::Off);
    /// assert!(Approach::parse("side").is_err());
    /// ```
    pub fn parse(name: &str) -> Result<Approach> {
        match name {
            "auto" => Ok(Approach::Auto),
            "normal" => Ok(Approach::Normal),
            "none" => Ok(Approach::Off),
            other => Err(Error::argument(
                "approach",
                format!("unknown approach {other:?}; expected \"normal\", \"none\" or None (normal on non-convex polygons)"),
            )),
        }
    }

    /// `Auto` made concrete for `polygon`.
    pub fn resolve(self, polygon: &Polygon) -> Approach {
        match self {
            Approach::Auto if polygon.is_convex() => Approach::Off,
            Approach::Auto => Approach::Normal,
            other => other,
        }
    }

    /// The approach's name (`"auto"`, `"normal"`, `"none"`).
    pub fn name(self) -> &'static str {
        match self {
            Approach::Auto => "auto",
            Approach::Normal => "normal",
            Approach::Off => "none",
        }
    }
}

/// Settings of a synthesis run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveOptions {
    /// Number of fingers, 2..=16 (default 3).
    pub fingers: usize,
    /// Friction coefficient (default 0.3).
    pub mu: f64,
    /// What to minimise (default the paper's fitness).
    pub objective: Objective,
    /// Penalties and empirical-measure settings.
    pub quality: QualityOptions,
    /// GA settings, including the seed.
    pub ga: GaConfig,
    /// The approach check (default [`Approach::Auto`]).
    pub approach: Approach,
}

impl Default for SolveOptions {
    fn default() -> Self {
        SolveOptions {
            fingers: 3,
            mu: 0.3,
            objective: Objective::Paper,
            quality: QualityOptions::default(),
            ga: GaConfig::default(),
            approach: Approach::Auto,
        }
    }
}

impl SolveOptions {
    /// The penalty the GA adds per contact the finger cannot reach: more than the
    /// objective's whole range (`2 U_s + U_d` for the paper's fitness, `2 √2 √(1 +
    /// mu²)` bounds minus the signed epsilon), plus 1, so that a grasp with fewer
    /// blocked fingers always ranks better.
    ///
    /// # Example
    /// ```
    /// assert_eq!(fcgrasp::SolveOptions::default().blocked_finger_penalty(), 3.5);
    /// ```
    pub fn blocked_finger_penalty(&self) -> f64 {
        let range = match self.objective {
            Objective::Paper => 2.0 * self.quality.static_penalty + self.quality.dynamic_penalty,
            Objective::Epsilon => 2.0 * (2.0 * (1.0 + self.mu * self.mu)).sqrt(),
        };
        range + 1.0
    }
}

impl SolveOptions {
    /// Checks every setting.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the setting at fault; frictionless synthesis
    /// with fewer than 4 fingers is rejected, since planar force closure without
    /// friction needs at least 4 contacts.
    pub fn validate(&self) -> Result<()> {
        if !(2..=MAX_FINGERS).contains(&self.fingers) {
            return Err(Error::argument(
                "fingers",
                format!("must lie in 2..={MAX_FINGERS}, got {}", self.fingers),
            ));
        }
        check_mu(self.mu)?;
        if self.mu == 0.0 && self.fingers < 4 {
            return Err(Error::argument(
                "fingers",
                format!(
                    "frictionless (mu = 0) planar force closure needs at least 4 fingers, got {}",
                    self.fingers
                ),
            ));
        }
        self.quality.validate()?;
        self.ga.validate()
    }
}

/// The result of a synthesis run.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Full analysis of the best grasp.
    pub analysis: Analysis,
    /// The objective's value at the best grasp.
    pub fitness: f64,
    /// Per generation `[best, mean]` fitness, starting with the initial population.
    pub history: Vec<[f64; 2]>,
    /// Generations run.
    pub generations: usize,
    /// Fitness evaluations.
    pub evaluations: usize,
    /// The seed used.
    pub seed: u64,
    /// Wall time of the run in seconds.
    pub elapsed_s: f64,
    /// The settings used.
    pub options: SolveOptions,
    /// The approach check used on this polygon ([`Approach::Auto`] resolved).
    pub approach: Approach,
}

/// The contact for a gene: the boundary point at perimeter coordinate `s`, nudged off
/// a vertex when it lands within `1e-6` of an edge length of one.
///
/// # Example
/// ```
/// use fcgrasp::{solve::contact_for_gene, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let c = contact_for_gene(&square, 0.25);
/// assert_eq!(c.edge, 1);
/// assert!(c.t > 0.0 && c.t < 1e-5);
/// ```
pub fn contact_for_gene(polygon: &Polygon, s: f64) -> Contact {
    let (edge, t) = polygon.locate(s);
    let margin = 1e3 * VERTEX_TOLERANCE;
    let t = t.clamp(margin, 1.0 - margin);
    Contact {
        edge,
        t,
        s: polygon.perimeter_coordinate(edge, t),
        point: polygon.point_on_edge(edge, t),
        normal: polygon.inward_normal(edge),
        tangent: polygon.edge_direction(edge),
    }
}

/// Evaluates an objective on genes (shared by the threads of a parallel evaluation).
struct Evaluator<'a> {
    polygon: &'a Polygon,
    frame: WrenchFrame,
    options: SolveOptions,
    /// Penalty per blocked finger, 0 without the approach check.
    blocked_penalty: f64,
}

/// One thread's buffers for [`Evaluator::fitness`].
#[derive(Default)]
struct Scratch {
    contacts: Vec<Contact>,
    wrenches: Vec<nalgebra::Vector3<f64>>,
}

/// Below this many new individuals a generation is evaluated on one thread.
const PARALLEL_EVALUATION_MIN: usize = 16;

/// [`Evaluation::Parallel`] takes a partner thread only if a generation is estimated
/// to take at least this long. On the 2-core development VM a partner made the
/// default run (3 fingers, about 25 µs a generation) between 3 % slower and 15 %
/// faster for twice the CPU time, 4 fingers 13 % faster, 6 and 8 fingers (120 and
/// 280 µs) about 1.3x faster (`benches/README.md`).
const PARALLEL_GENERATION_TIME: std::time::Duration = std::time::Duration::from_micros(60);

impl<'a> Evaluator<'a> {
    fn new(polygon: &'a Polygon, options: SolveOptions) -> Self {
        Evaluator {
            polygon,
            frame: WrenchFrame::of(polygon),
            options,
            blocked_penalty: match options.approach.resolve(polygon) {
                Approach::Normal => options.blocked_finger_penalty(),
                _ => 0.0,
            },
        }
    }

    fn fitness(&self, genes: &[f64], scratch: &mut Scratch) -> f64 {
        // The same wrenches as `push_primitive_wrenches` of `contact_for_gene`, without
        // building the contacts.
        let polygon = self.polygon;
        let mu = self.options.mu;
        let margin_min = 1e3 * VERTEX_TOLERANCE;
        let wrenches = &mut scratch.wrenches;
        wrenches.clear();
        let mut margin = 0.0;
        for &s in genes {
            let (edge, t) = polygon.locate(s);
            let t = t.clamp(margin_min, 1.0 - margin_min);
            margin += (2.0 * t - 1.0).abs();
            let point = polygon.point_on_edge(edge, t);
            let normal = polygon.inward_normal(edge);
            if mu > 0.0 {
                let tangent = polygon.edge_direction(edge);
                wrenches.push(self.frame.wrench(point, normal + tangent * mu));
                wrenches.push(self.frame.wrench(point, normal - tangent * mu));
            } else {
                wrenches.push(self.frame.wrench(point, normal));
            }
        }
        let value = match self.options.objective {
            Objective::Paper => {
                let (force_closure, equilibrium) = closure_and_equilibrium(wrenches);
                let mean_margin = margin / genes.len() as f64;
                fitness_from_tests(
                    equilibrium,
                    force_closure,
                    mean_margin,
                    &self.options.quality,
                )
            }
            Objective::Epsilon => -signed_epsilon(wrenches),
        };
        if self.blocked_penalty > 0.0 {
            scratch.contacts.clear();
            scratch
                .contacts
                .extend(genes.iter().map(|&s| contact_for_gene(polygon, s)));
            let blocked = blocked_count(polygon, &scratch.contacts, &self.options.quality.finger);
            value + self.blocked_penalty * blocked as f64
        } else {
            value
        }
    }

    /// The fitness of each individual of `population` into `fitness`.
    fn evaluate_here(&self, population: &[f64], fitness: &mut [f64], scratch: &mut Scratch) {
        let genes = self.options.fingers;
        for (value, individual) in fitness.iter_mut().zip(population.chunks(genes)) {
            *value = self.fitness(individual, scratch);
        }
    }
}

/// Finds a grasp of `options.fingers` fingers on `polygon` with the GA.
///
/// # Errors
/// [`Error::InvalidArgument`] for invalid options (see [`SolveOptions::validate`]).
///
/// # Example
/// ```
/// use fcgrasp::{solve::{solve, SolveOptions}, Polygon};
/// let h = 3f64.sqrt() / 2.0;
/// let triangle = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [0.5, h]]).unwrap();
/// let mut options = SolveOptions::default();
/// options.ga.seed = 1;
/// let found = solve(&triangle, &options).unwrap();
/// assert!(found.analysis.force_closure);
/// assert!(found.fitness < 0.01);
/// ```
pub fn solve(polygon: &Polygon, options: &SolveOptions) -> Result<Solution> {
    solve_cancellable(polygon, options, &AtomicBool::new(false))
}

/// [`solve`] that stops with [`Error::Cancelled`] soon after `cancel` is set (it is
/// checked once per generation).
///
/// # Errors
/// As [`solve`], and [`Error::Cancelled`].
///
/// # Example
/// ```
/// use fcgrasp::{solve::{solve_cancellable, SolveOptions}, Error, Polygon};
/// use std::sync::atomic::AtomicBool;
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let stop = AtomicBool::new(true);
/// let err = solve_cancellable(&square, &SolveOptions::default(), &stop).unwrap_err();
/// assert_eq!(err, Error::Cancelled);
/// ```
pub fn solve_cancellable(
    polygon: &Polygon,
    options: &SolveOptions,
    cancel: &AtomicBool,
) -> Result<Solution> {
    solve_with(polygon, options, cancel, Evaluation::Parallel)
}

/// How a generation's fitness values are computed. The result is the same either
/// way (the search depends only on the values).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Evaluation {
    /// On the calling thread.
    Sequential,
    /// Each generation shared with a partner thread (see [`solve_with`]) when it is
    /// estimated to take long enough to gain from it (many fingers or a large
    /// population) and a core is spare: the default of [`solve`].
    Parallel,
}

/// [`solve_cancellable`] with the choice of [`Evaluation`] ([`solve_many`] solves its
/// shapes in parallel, each with [`Evaluation::Sequential`]).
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
/// As [`solve_cancellable`].
///
/// # Example
/// ```
/// use fcgrasp::solve::{solve_with, Evaluation, SolveOptions};
/// use fcgrasp::Polygon;
/// use std::sync::atomic::AtomicBool;
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// // 8 fingers: long enough generations for a partner thread (when a core is spare).
/// let mut options = SolveOptions { fingers: 8, ..SolveOptions::default() };
/// options.ga.generations = 20;
/// let go = AtomicBool::new(false);
/// let one = solve_with(&square, &options, &go, Evaluation::Sequential).unwrap();
/// let two = solve_with(&square, &options, &go, Evaluation::Parallel).unwrap();
/// assert_eq!((one.fitness, one.history), (two.fitness, two.history));
/// ```
pub fn solve_with(
    polygon: &Polygon,
    options: &SolveOptions,
    cancel: &AtomicBool,
    evaluation: Evaluation,
) -> Result<Solution> {
    let parallel = evaluation == Evaluation::Parallel
        && options.validate().is_ok()
        && options.ga.population - options.ga.elite >= PARALLEL_EVALUATION_MIN
        && generation_time(polygon, options) >= PARALLEL_GENERATION_TIME;
    synthesize(polygon, options, cancel, parallel)
}

/// The time one generation's evaluation is likely to take, from a few individuals
/// with their fingers spread evenly over the boundary, like the grasps a run settles
/// on (a measurement: it does not touch the search).
fn generation_time(polygon: &Polygon, options: &SolveOptions) -> std::time::Duration {
    const SAMPLE: usize = 8;
    let evaluator = Evaluator::new(polygon, *options);
    let genes = options.fingers;
    let population: Vec<f64> = (0..SAMPLE)
        .flat_map(|j| {
            (0..genes).map(move |i| (i as f64 + (j as f64 + 0.5) / SAMPLE as f64) / genes as f64)
        })
        .collect();
    let (mut fitness, mut scratch) = ([0.0; SAMPLE], Scratch::default());
    // The faster of two timings: the first also warms the caches and the buffers.
    let sample = (0..2)
        .map(|_| {
            let started = Instant::now();
            evaluator.evaluate_here(&population, &mut fitness, &mut scratch);
            started.elapsed()
        })
        .min()
        .unwrap_or_default();
    sample * (options.ga.population as u32).div_ceil(SAMPLE as u32)
}

fn synthesize(
    polygon: &Polygon,
    options: &SolveOptions,
    cancel: &AtomicBool,
    parallel: bool,
) -> Result<Solution> {
    options.validate()?;
    let started = Instant::now();
    let mut options = *options;
    options.ga.immigrant_rate = Some(
        options
            .ga
            .immigrant_rate
            .unwrap_or(options.objective.default_immigrant_rate()),
    );
    let options = &options;
    let evaluator = Evaluator::new(polygon, *options);
    let knots: Vec<f64> = (0..polygon.n_edges())
        .map(|i| polygon.perimeter_coordinate(i, 0.0))
        .chain(std::iter::once(1.0))
        .collect();
    let run = |evaluate: &mut dyn FnMut(&[f64], &mut [f64])| {
        ga::run_on_boundary_batched(options.fingers, &options.ga, &knots, Some(cancel), evaluate)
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
        .map(|&s| contact_for_gene(polygon, s))
        .collect();
    let analysis = analyze(polygon, &contacts, options.mu, &options.quality)?;
    Ok(Solution {
        analysis,
        fitness: outcome.best_fitness,
        history: outcome.history,
        generations: outcome.generations,
        evaluations: outcome.evaluations,
        seed: options.ga.seed,
        elapsed_s: started.elapsed().as_secs_f64(),
        options: *options,
        approach: options.approach.resolve(polygon),
    })
}

/// The seed of shape `index` in a batch run with base seed `base` (SplitMix64 of
/// `base + index * golden ratio`), so each shape's search is independent and can be
/// repeated alone with `solve`.
///
/// # Example
/// ```
/// use fcgrasp::solve::derive_seed;
/// assert_ne!(derive_seed(1, 0), derive_seed(1, 1));
/// assert_eq!(derive_seed(1, 5), derive_seed(1, 5));
/// ```
pub fn derive_seed(base: u64, index: u64) -> u64 {
    let mut z = base.wrapping_add(index.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Solves many polygons in parallel (rayon), shape `i` with seed `seeds[i]`; each
/// result equals `solve` of that polygon with that seed.
///
/// # Errors
/// [`Error::InvalidArgument`] for invalid options or when `seeds` and `polygons`
/// differ in length.
///
/// # Example
/// ```
/// use fcgrasp::{solve::{solve, solve_many, SolveOptions}, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let options = SolveOptions { ga: fcgrasp::ga::GaConfig { generations: 10, ..Default::default() }, ..Default::default() };
/// let many = solve_many(&[square.clone(), square.clone()], &options, &[3, 4]).unwrap();
/// let mut one = options;
/// one.ga.seed = 4;
/// let alone = solve(&square, &one).unwrap();
/// assert_eq!((&many[1].analysis.contacts, many[1].fitness), (&alone.analysis.contacts, alone.fitness));
/// ```
pub fn solve_many(
    polygons: &[Polygon],
    options: &SolveOptions,
    seeds: &[u64],
) -> Result<Vec<Solution>> {
    solve_many_cancellable(polygons, options, seeds, &AtomicBool::new(false))
}

/// [`solve_many`] that stops with [`Error::Cancelled`] soon after `cancel` is set.
///
/// # Errors
/// As [`solve_many`], and [`Error::Cancelled`].
pub fn solve_many_cancellable(
    polygons: &[Polygon],
    options: &SolveOptions,
    seeds: &[u64],
    cancel: &AtomicBool,
) -> Result<Vec<Solution>> {
    options.validate()?;
    if seeds.len() != polygons.len() {
        return Err(Error::argument(
            "seeds",
            format!("got {} seeds for {} polygons", seeds.len(), polygons.len()),
        ));
    }
    polygons
        .par_iter()
        .zip(seeds.par_iter())
        .map(|(polygon, &seed)| {
            let mut one = *options;
            one.ga.seed = seed;
            solve_with(polygon, &one, cancel, Evaluation::Sequential)
        })
        .collect()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::approach::tests::u_shape;

    fn regular(n: usize) -> Polygon {
        let v: Vec<[f64; 2]> = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                [a.cos(), a.sin()]
            })
            .collect();
        Polygon::new(&v).unwrap()
    }

    #[test]
    fn paper_objective_reaches_midpoints_on_a_square() {
        let options = SolveOptions {
            ga: GaConfig {
                seed: 9,
                ..GaConfig::default()
            },
            ..SolveOptions::default()
        };
        let found = solve(&regular(4), &options).unwrap();
        assert!(found.analysis.force_closure);
        assert!(found.fitness <= 0.005, "{}", found.fitness);
        assert_eq!(found.fitness, found.analysis.paper_fitness);
    }

    #[test]
    fn epsilon_objective_finds_force_closure() {
        let options = SolveOptions {
            objective: Objective::Epsilon,
            ga: GaConfig {
                seed: 2,
                ..GaConfig::default()
            },
            ..SolveOptions::default()
        };
        let found = solve(&regular(6), &options).unwrap();
        assert!(found.analysis.force_closure);
        assert!((found.fitness + found.analysis.epsilon).abs() < 1e-12);
    }

    #[test]
    fn frictionless_with_three_fingers_is_rejected() {
        let options = SolveOptions {
            mu: 0.0,
            ..SolveOptions::default()
        };
        let err = solve(&regular(4), &options).unwrap_err();
        assert!(
            err.to_string().contains("needs at least 4 fingers"),
            "{err}"
        );
    }

    #[test]
    fn frictionless_four_fingers_find_force_closure_on_a_square() {
        let options = SolveOptions {
            mu: 0.0,
            fingers: 4,
            ..SolveOptions::default()
        };
        for seed in 0..5 {
            let found = solve(
                &regular(4),
                &SolveOptions {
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
            let options = SolveOptions {
                ga: GaConfig {
                    seed,
                    ..GaConfig::default()
                },
                ..SolveOptions::default()
            };
            let found = solve(&u, &options).unwrap();
            assert_eq!(found.approach, Approach::Normal);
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
        let go = AtomicBool::new(false);

        for polygon in [regular(7), u_shape()] {
            for objective in [Objective::Paper, Objective::Epsilon] {
                for approach in [Approach::Off, Approach::Normal] {
                    let mut options = SolveOptions {
                        objective,
                        approach,
                        fingers: 10,
                        ..SolveOptions::default()
                    };
                    options.ga.seed = 5;
                    options.ga.population = 150;
                    options.ga.generations = 10;
                    let one = solve_with(&polygon, &options, &go, Evaluation::Sequential).unwrap();
                    let many = solve_with(&polygon, &options, &go, Evaluation::Parallel).unwrap();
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
