//! The GA's operators on perimeter-coordinate genes: tournament selection, wrap-around
//! blend crossover and multi-scale Gaussian mutation.

use rand::RngExt;
use rand_pcg::Pcg64;

/// Signed shortest step from `a` to `b` on the unit circle of perimeter coordinates,
/// in `[-0.5, 0.5)`.
///
/// # Example
/// ```
/// use fcgrasp::ga::operators::circular_difference;
/// assert!((circular_difference(0.9, 0.1) - 0.2).abs() < 1e-15);
/// assert!((circular_difference(0.1, 0.9) + 0.2).abs() < 1e-15);
/// ```
pub fn circular_difference(a: f64, b: f64) -> f64 {
    (b - a + 0.5).rem_euclid(1.0) - 0.5
}

/// Wraps a coordinate into `[0, 1)`.
pub fn wrap(s: f64) -> f64 {
    let w = s.rem_euclid(1.0);
    if w >= 1.0 {
        0.0
    } else {
        w
    }
}

/// Index of the best (lowest fitness) of `size` individuals drawn with replacement.
pub fn tournament(rng: &mut Pcg64, fitness: &[f64], size: usize) -> usize {
    let n = fitness.len();
    let mut best = rng.random_range(0..n);
    for _ in 1..size.max(1) {
        let challenger = rng.random_range(0..n);
        if fitness[challenger] < fitness[best] {
            best = challenger;
        }
    }
    best
}

/// Blend crossover on the circle: each child gene lies on the shorter arc through the
/// parents' genes, extended by a quarter of the arc at both ends (BLX-0.25), so that
/// the children of parents on either side of `s = 0` stay near them.
pub fn blend(rng: &mut Pcg64, a: &[f64], b: &[f64], child_a: &mut [f64], child_b: &mut [f64]) {
    for i in 0..a.len() {
        let d = circular_difference(a[i], b[i]);
        let alpha: f64 = rng.random_range(-0.25..1.25);
        let beta: f64 = rng.random_range(-0.25..1.25);
        child_a[i] = wrap(a[i] + alpha * d);
        child_b[i] = wrap(a[i] + beta * d);
    }
}

/// Mutates each gene with probability `rate` by a Gaussian step whose scale is
/// log-uniform between `scale / 1024` and `scale`: coarse steps explore, fine steps
/// settle fingers precisely (e.g. on edge midpoints).
pub fn mutate(rng: &mut Pcg64, genes: &mut [f64], rate: f64, scale: f64) {
    for g in genes.iter_mut() {
        if rng.random::<f64>() < rate {
            let level: f64 = rng.random_range(0.0..10.0);
            let sigma = scale * (-level * std::f64::consts::LN_2).exp();
            *g = wrap(*g + sigma * standard_normal(rng));
        }
    }
}

/// A standard normal sample (Box–Muller), so the sequence is fixed by the generator alone.
pub fn standard_normal(rng: &mut Pcg64) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn blend_children_stay_near_parents_across_zero() {
        let mut rng = Pcg64::seed_from_u64(1);
        let (a, b) = ([0.98], [0.02]);
        let (mut c, mut d) = ([0.0], [0.0]);
        for _ in 0..1000 {
            blend(&mut rng, &a, &b, &mut c, &mut d);
            for x in [c[0], d[0]] {
                assert!((0.0..1.0).contains(&x));
                // The arc is 0.04 long; extended by 0.01 at both ends.
                assert!(circular_difference(0.0, x).abs() <= 0.03 + 1e-12, "{x}");
            }
        }
    }

    #[test]
    fn tournament_of_whole_population_prefers_the_best() {
        let mut rng = Pcg64::seed_from_u64(2);
        let fitness = [3.0, 1.0, 2.0];
        let wins = (0..3000).filter(|_| tournament(&mut rng, &fitness, 3) == 1).count();
        // P(best among 3 draws with replacement) = 1 - (2/3)^3 = 19/27 ~ 0.70.
        assert!((1900..2300).contains(&wins), "{wins}");
    }

    #[test]
    fn mutation_keeps_genes_in_range() {
        let mut rng = Pcg64::seed_from_u64(3);
        let mut genes = [0.0, 0.5, 0.999_999];
        for _ in 0..1000 {
            mutate(&mut rng, &mut genes, 1.0, 0.5);
            assert!(genes.iter().all(|g| (0.0..1.0).contains(g)));
        }
    }
}
