//! A real-coded genetic algorithm over perimeter coordinates, generic in its fitness.
//!
//! One gene per finger (a perimeter coordinate in `[0, 1)`, wrapping around);
//! tournament selection, wrap-aware blend crossover, multi-scale Gaussian mutation
//! and elitism. The generator is `Pcg64Mcg` seeded from [`GaConfig::seed`], so a run is
//! fixed by its seed on every machine and in every thread.

pub mod operators;

use crate::error::{Error, Result};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use std::sync::atomic::{AtomicBool, Ordering};

crate::record! {
    /// Settings of one GA run.
    #[derive(Debug, Clone, Copy, PartialEq)]
    pub struct GaConfig {
        /// Individuals per generation (at least 2).
        pub population: usize,
        /// Generations after the initial one (the paper: 100).
        pub generations: usize,
        /// Probability that a selected pair is recombined.
        pub crossover_rate: f64,
        /// Probability that a gene mutates.
        pub mutation_rate: f64,
        /// Largest mutation step, as a fraction of the perimeter.
        pub mutation_scale: f64,
        /// Best individuals copied unchanged into the next generation (None: 2, or population - 1 if smaller).
        pub elite: Option<usize>,
        /// Tournament size (drawn with replacement).
        pub tournament: usize,
        /// Share of each generation drawn at random ("immigrants"; None: 0.1 for the paper's fitness, 0.3 for epsilon).
        pub immigrant_rate: Option<f64>,
        /// Stop after this many generations without improvement (None: run every generation).
        pub stall_generations: Option<usize>,
        /// Seed of the Pcg64Mcg generator: the same seed gives the same run on every
        /// machine. Not a setting: each run is given its seed (`solve`'s argument, or
        /// `derive_seed` per shape), reported as the solution's `seed`.
        pub seed: u64 => skip,
    }
}

impl Default for GaConfig {
    fn default() -> Self {
        GaConfig {
            population: 100,
            generations: 100,
            crossover_rate: 0.9,
            mutation_rate: 0.3,
            mutation_scale: 0.1,
            elite: None,
            tournament: 3,
            immigrant_rate: None,
            stall_generations: None,
            seed: 0,
        }
    }
}

impl GaConfig {
    /// The number of elites: [`GaConfig::elite`], or by default 2 (at most
    /// `population - 1`).
    ///
    /// # Example
    /// ```
    /// use fcgrasp::synth::ga::GaConfig;
    /// assert_eq!(GaConfig::default().elite(), 2);
    /// assert_eq!(GaConfig { population: 2, ..GaConfig::default() }.elite(), 1);
    /// assert_eq!(GaConfig { elite: Some(5), ..GaConfig::default() }.elite(), 5);
    /// ```
    pub fn elite(&self) -> usize {
        self.elite
            .unwrap_or_else(|| 2.min(self.population.saturating_sub(1)))
    }

    /// Checks every setting.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming the first setting out of range.
    ///
    /// # Example
    /// ```
    /// use fcgrasp::synth::ga::GaConfig;
    /// assert!(GaConfig::default().validate().is_ok());
    /// assert!(GaConfig { population: 1, ..GaConfig::default() }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<()> {
        if self.population < 2 {
            return Err(Error::argument(
                "population",
                format!("must be at least 2, got {}", self.population),
            ));
        }
        if self.population > 1_000_000 {
            return Err(Error::argument(
                "population",
                format!("must be at most 1000000, got {}", self.population),
            ));
        }
        if self.generations > 1_000_000 {
            return Err(Error::argument(
                "generations",
                format!("must be at most 1000000, got {}", self.generations),
            ));
        }
        for (name, rate) in [
            ("crossover_rate", self.crossover_rate),
            ("mutation_rate", self.mutation_rate),
            ("immigrant_rate", self.immigrant_rate.unwrap_or(0.1)),
        ] {
            if !(0.0..=1.0).contains(&rate) {
                return Err(Error::argument(
                    name,
                    format!("must lie in [0, 1], got {rate}"),
                ));
            }
        }
        if !(self.mutation_scale > 0.0 && self.mutation_scale <= 1.0) {
            return Err(Error::argument(
                "mutation_scale",
                format!("must lie in (0, 1], got {}", self.mutation_scale),
            ));
        }
        if self.elite() >= self.population {
            return Err(Error::argument(
                "elite",
                format!(
                    "must be smaller than the population ({}), got {}",
                    self.population,
                    self.elite()
                ),
            ));
        }
        // Tournaments draw with replacement, so they may be larger than the population.
        if self.tournament < 1 || self.tournament > 1000 {
            return Err(Error::argument(
                "tournament",
                format!("must lie in 1..=1000, got {}", self.tournament),
            ));
        }
        if self.stall_generations == Some(0) {
            return Err(Error::argument(
                "stall_generations",
                "must be at least 1 (or None)",
            ));
        }
        Ok(())
    }
}

/// What a GA run found.
#[derive(Debug, Clone, PartialEq)]
pub struct GaOutcome {
    /// Genes of the best individual ever evaluated (sorted perimeter coordinates).
    pub best: Vec<f64>,
    /// Its fitness (lower is better).
    pub best_fitness: f64,
    /// Per generation, starting with the initial population: `[best, mean]` fitness.
    pub history: Vec<[f64; 2]>,
    /// Generations actually run (fewer than configured after a stall).
    pub generations: usize,
    /// Fitness evaluations performed.
    pub evaluations: usize,
}

/// Up to this many elites are found by one pass over the scores.
const FEW_ELITES: usize = 8;

/// The indices of the `best.len()` lowest `scores` (ties by index), in that order,
/// into `best`: one pass, keeping them sorted by insertion. `scores` hold no NaN
/// ([`score`] maps it to `+inf`).
fn best_few(scores: &[f64], best: &mut [usize]) {
    let k = best.len();
    let better = |a: usize, b: usize| scores[a].total_cmp(&scores[b]).then(a.cmp(&b)).is_lt();
    let mut len = 0;
    for i in 0..scores.len() {
        // A plain comparison first (scores hold no NaN; where it says greater, so
        // does `total_cmp`): most individuals are worse than the last one kept.
        if len == k && (scores[i] > scores[best[k - 1]] || !better(i, best[k - 1])) {
            continue;
        }
        let mut j = if len == k { k - 1 } else { len };
        while j > 0 && better(i, best[j - 1]) {
            best[j] = best[j - 1];
            j -= 1;
        }
        best[j] = i;
        len = (len + 1).min(k);
    }
}

/// Sorts an individual's genes (`f64::total_cmp`: a total order, so any sort gives
/// the same genes): an insertion sort inlined for the few genes of a grasp.
#[inline]
fn sort_genes(genes: &mut [f64]) {
    if genes.len() > 16 {
        genes.sort_by(f64::total_cmp);
        return;
    }
    for i in 1..genes.len() {
        let g = genes[i];
        let mut j = i;
        while j > 0 && genes[j - 1].total_cmp(&g).is_gt() {
            genes[j] = genes[j - 1];
            j -= 1;
        }
        genes[j] = g;
    }
}

fn score(value: f64) -> f64 {
    if value.is_nan() {
        f64::INFINITY
    } else {
        value
    }
}

/// `[best, mean]` of a generation's fitness; the mean is over finite values.
fn summary(fitness: &[f64]) -> [f64; 2] {
    let best = fitness.iter().copied().fold(f64::INFINITY, f64::min);
    let (sum, count) = fitness
        .iter()
        .filter(|f| f.is_finite())
        .fold((0.0, 0usize), |(s, c), f| (s + f, c + 1));
    let mean = if count == 0 {
        f64::INFINITY
    } else {
        sum / count as f64
    };
    [best, mean]
}

/// Minimises a fitness over `genes` perimeter coordinates of a polygon's boundary:
/// `knots` are the perimeter coordinates of its vertices followed by 1, which lets
/// mutation carry a finger to another edge (empty: no edges). The fitness is taken a
/// generation at a time: `evaluate(population, fitness)` fills `fitness[i]` with the
/// fitness of `population[i * genes..(i + 1) * genes]`. When `cancel` is given, it is
/// checked once per generation.
///
/// Genes are kept sorted within an individual (finger order does not matter to a
/// grasp), which lets crossover pair each finger with its counterpart.
///
/// The run depends only on the values, not on the order or the thread in which
/// they are computed, so `evaluate` may compute them in parallel: a generation is
/// bred first (all of its random draws, in the same order as one individual at a
/// time) and evaluated after.
///
/// # Errors
/// [`Error::InvalidArgument`] for an invalid configuration or `genes == 0`, and
/// [`Error::Cancelled`] once `cancel` is set.
///
/// # Example
/// ```
/// use fcgrasp::synth::ga::{run, GaConfig};
/// // Put two genes at 0.25 and 0.75.
/// let cfg = GaConfig { seed: 7, ..GaConfig::default() };
/// let out = run(2, &cfg, &[], None, |genes, fitness| {
///     for (g, f) in genes.chunks(2).zip(fitness.iter_mut()) {
///         *f = (g[0] - 0.25).abs() + (g[1] - 0.75).abs();
///     }
/// })
/// .unwrap();
/// assert!(out.best_fitness < 1e-3);
/// assert_eq!(out.history.len(), 101);
/// ```
pub fn run<E: FnMut(&[f64], &mut [f64])>(
    genes: usize,
    config: &GaConfig,
    knots: &[f64],
    cancel: Option<&AtomicBool>,
    mut evaluate: E,
) -> Result<GaOutcome> {
    config.validate()?;
    if genes == 0 {
        return Err(Error::argument("fingers", "must be at least 1"));
    }
    let size = config.population;
    let elite = config.elite();
    let levels = operators::step_levels(config.mutation_scale, knots);
    let mut rng = Pcg64Mcg::seed_from_u64(config.seed);
    let mut population: Vec<f64> = (0..size * genes).map(|_| rng.random::<f64>()).collect();
    for individual in population.chunks_mut(genes) {
        sort_genes(individual);
    }
    let mut scores = vec![0.0; size];
    evaluate(&population, &mut scores);
    scores.iter_mut().for_each(|value| *value = score(*value));
    let mut evaluations = size;
    let mut history = vec![summary(&scores)];
    let mut best_so_far = history[0][0];
    let first = (0..size)
        .min_by(|&a, &b| scores[a].total_cmp(&scores[b]))
        .unwrap_or(0);
    let mut best_genes = population[first * genes..(first + 1) * genes].to_vec();
    let mut last_improvement = 0;
    let mut generations = 0;
    let mut next = vec![0.0; size * genes];
    let mut next_scores = vec![0.0; size];
    let mut order: Vec<usize> = (0..size).collect();
    let mut spare = vec![0.0; genes];
    for generation in 1..=config.generations {
        if cancel.is_some_and(|flag| flag.load(Ordering::Relaxed)) {
            return Err(Error::Cancelled);
        }
        // Only the `elite` best need ordering: by score, then index (a total order,
        // so the `elite` first are the same however they are found).
        if elite > 0 && elite <= FEW_ELITES {
            best_few(&scores, &mut order[..elite]);
        } else if elite > 0 {
            order.select_nth_unstable_by(elite - 1, |&a, &b| {
                scores[a].total_cmp(&scores[b]).then(a.cmp(&b))
            });
            order[..elite].sort_by(|&a, &b| scores[a].total_cmp(&scores[b]).then(a.cmp(&b)));
        }
        for (slot, &i) in order.iter().take(elite).enumerate() {
            next[slot * genes..(slot + 1) * genes]
                .copy_from_slice(&population[i * genes..(i + 1) * genes]);
            next_scores[slot] = scores[i];
        }
        let mut filled = elite;
        let immigrants =
            ((size - elite) as f64 * config.immigrant_rate.unwrap_or(0.1)).round() as usize;
        for _ in 0..immigrants {
            let child = &mut next[filled * genes..(filled + 1) * genes];
            child.iter_mut().for_each(|g| *g = rng.random::<f64>());
            sort_genes(child);
            filled += 1;
        }
        while filled < size {
            let a = operators::tournament(&mut rng, &scores, config.tournament);
            let b = operators::tournament(&mut rng, &scores, config.tournament);
            let (pa, pb) = (
                &population[a * genes..(a + 1) * genes],
                &population[b * genes..(b + 1) * genes],
            );
            // The children are bred in their slots of the next generation (the second
            // in a spare when only one slot is left), not in buffers copied there
            // afterwards: one copy (a `memcpy` call) a child less.
            let pair = (size - filled).min(2);
            let slots = &mut next[filled * genes..(filled + pair) * genes];
            let (first_child, second_child) = if pair == 2 {
                slots.split_at_mut(genes)
            } else {
                (slots, &mut spare[..])
            };
            if rng.random::<f64>() < config.crossover_rate {
                operators::blend(&mut rng, pa, pb, first_child, second_child);
            } else {
                first_child.copy_from_slice(pa);
                second_child.copy_from_slice(pb);
            }
            for child in [first_child, second_child].into_iter().take(pair) {
                operators::mutate(
                    &mut rng,
                    child,
                    config.mutation_rate,
                    config.mutation_scale,
                    levels,
                    knots,
                );
                sort_genes(child);
            }
            filled += pair;
        }
        // The elites keep their fitness; the new individuals are evaluated together.
        let fresh = &mut next_scores[elite..];
        evaluate(&next[elite * genes..], fresh);
        fresh.iter_mut().for_each(|value| *value = score(*value));
        evaluations += size - elite;
        std::mem::swap(&mut population, &mut next);
        std::mem::swap(&mut scores, &mut next_scores);
        let row = summary(&scores);
        history.push(row);
        generations = generation;
        if row[0] < best_so_far {
            best_so_far = row[0];
            last_improvement = generation;
            let i = (0..size)
                .min_by(|&a, &b| scores[a].total_cmp(&scores[b]))
                .unwrap_or(0);
            best_genes.copy_from_slice(&population[i * genes..(i + 1) * genes]);
        }
        if let Some(stall) = config.stall_generations {
            if generation - last_improvement >= stall {
                break;
            }
        }
    }
    // The best individual ever evaluated (without elitism it may have been lost).
    Ok(GaOutcome {
        best: best_genes,
        best_fitness: best_so_far,
        history,
        generations,
        evaluations,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// [`run`] with the fitness of one individual at a time, off any polygon.
    fn run_each<F: FnMut(&[f64]) -> f64>(
        genes: usize,
        config: &GaConfig,
        mut fitness: F,
    ) -> Result<GaOutcome> {
        run(genes, config, &[], None, |population, scores| {
            for (individual, value) in population.chunks(genes).zip(scores.iter_mut()) {
                *value = fitness(individual);
            }
        })
    }

    fn target(g: &[f64]) -> f64 {
        g.iter()
            .zip([0.1, 0.4, 0.8])
            .map(|(a, b)| (a - b).abs())
            .sum()
    }

    #[test]
    fn same_seed_same_run_and_different_seeds_differ() {
        let cfg = GaConfig {
            seed: 11,
            generations: 20,
            ..GaConfig::default()
        };
        let a = run_each(3, &cfg, target).unwrap();
        let b = run_each(3, &cfg, target).unwrap();
        assert_eq!(a, b);
        let c = run_each(3, &GaConfig { seed: 12, ..cfg }, target).unwrap();
        assert_ne!(a.history, c.history);
    }

    #[test]
    fn elitism_makes_best_fitness_monotone() {
        let cfg = GaConfig {
            seed: 5,
            ..GaConfig::default()
        };
        let out = run_each(3, &cfg, target).unwrap();
        for w in out.history.windows(2) {
            assert!(w[1][0] <= w[0][0]);
        }
        assert!(out.best_fitness < 1e-3, "{}", out.best_fitness);
        assert_eq!(out.evaluations, 100 + 100 * 98);
    }

    #[test]
    fn stall_stops_early() {
        let cfg = GaConfig {
            seed: 5,
            stall_generations: Some(3),
            generations: 1000,
            ..GaConfig::default()
        };
        let out = run_each(1, &cfg, |_| 1.0).unwrap();
        assert_eq!(out.generations, 3);
        assert_eq!(out.history.len(), 4);
    }

    #[test]
    fn zero_generations_is_the_initial_population() {
        let cfg = GaConfig {
            seed: 5,
            generations: 0,
            ..GaConfig::default()
        };
        let out = run_each(2, &cfg, target).unwrap();
        assert_eq!(
            (out.generations, out.history.len(), out.evaluations),
            (0, 1, 100)
        );
    }

    #[test]
    fn best_few_are_the_sorted_first_by_score_then_index() {
        let scores = [3.0, 1.0, f64::INFINITY, 1.0, -0.0, 0.0, 2.0, 1.0];
        let mut all: Vec<usize> = (0..scores.len()).collect();
        all.sort_by(|&a, &b| scores[a].total_cmp(&scores[b]).then(a.cmp(&b)));
        for k in 1..=scores.len() {
            let mut best = vec![0; k];
            best_few(&scores, &mut best);
            assert_eq!(best, all[..k], "k = {k}");
        }
    }

    #[test]
    fn nan_fitness_ranks_last() {
        let cfg = GaConfig {
            seed: 1,
            generations: 5,
            ..GaConfig::default()
        };
        let out = run_each(1, &cfg, |g| if g[0] < 0.5 { f64::NAN } else { g[0] }).unwrap();
        assert!(out.best_fitness.is_finite() && out.best[0] >= 0.5);
    }
}
