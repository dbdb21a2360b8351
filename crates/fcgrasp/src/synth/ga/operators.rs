//! The GA's operators on perimeter-coordinate genes: tournament selection, wrap-around blend crossover and multi-scale Gaussian mutation.

use rand::RngExt;
use rand_pcg::Pcg64Mcg;

/// Signed shortest step from `a` to `b` on the unit circle of perimeter coordinates,
/// in `[-0.5, 0.5)`.
///
/// # Example
/// ```
/// use fcgrasp::synth::ga::operators::circular_difference;
/// assert!((circular_difference(0.9, 0.1) - 0.2).abs() < 1e-15);
/// assert!((circular_difference(0.1, 0.9) + 0.2).abs() < 1e-15);
/// ```
pub fn circular_difference(a: f64, b: f64) -> f64 {
    wrap(b - a + 0.5) - 0.5
}

/// Wraps a coordinate into `[0, 1)` (cheaply for the values the operators produce,
/// which are within one period).
///
/// # Example
/// ```
/// use fcgrasp::synth::ga::operators::wrap;
/// assert_eq!(wrap(0.5), 0.5);
/// assert_eq!(wrap(1.25), 0.25);
/// assert_eq!(wrap(-0.25), 0.75);
/// assert_eq!(wrap(3.5), 0.5);
/// assert_eq!(wrap(1.0), 0.0);
/// assert_eq!(wrap(-1e-20), 0.0); // not 1.0, which is outside [0, 1)
/// ```
pub fn wrap(s: f64) -> f64 {
    let w = if (0.0..1.0).contains(&s) {
        s
    } else if (-1.0..0.0).contains(&s) {
        s + 1.0
    } else if (1.0..2.0).contains(&s) {
        s - 1.0
    } else {
        s - s.floor()
    };
    // `s + 1.0` rounds to 1.0 for tiny negative `s`.
    if w >= 1.0 {
        0.0
    } else {
        w
    }
}

/// Index of the best (lowest fitness) of `size` individuals drawn with replacement.
///
/// # Example
/// ```
/// use fcgrasp::synth::ga::operators::tournament;
/// use rand::SeedableRng;
/// let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(2);
/// let fitness = [3.0, 1.0, 2.0, 5.0];
/// for _ in 0..100 {
///     // From the same generator state: the best of four draws is never worse than
///     // the first of them alone.
///     let first = tournament(&mut rng.clone(), &fitness, 1);
///     let winner = tournament(&mut rng, &fitness, 4);
///     assert!(fitness[winner] <= fitness[first]);
/// }
/// assert_eq!(tournament(&mut rng, &[4.0], 3), 0);
/// ```
pub fn tournament(rng: &mut Pcg64Mcg, fitness: &[f64], size: usize) -> usize {
    let n = fitness.len();
    let mut best = rng.random_range(0..n);
    for _ in 1..size.max(1) {
        let challenger = rng.random_range(0..n);
        // Either way about as often: a conditional move, not a branch.
        best =
            std::hint::select_unpredictable(fitness[challenger] < fitness[best], challenger, best);
    }
    best
}

/// Blend crossover on the circle: each child gene lies on the shorter arc through the
/// parents' genes, extended by a quarter of the arc at both ends (BLX-0.25), so that
/// the children of parents on either side of `s = 0` stay near them.
///
/// # Example
/// ```
/// use fcgrasp::synth::ga::operators::{blend, circular_difference};
/// use rand::SeedableRng;
/// let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(1);
/// // Gene 0: the shorter arc from 0.9 to 0.1 crosses 0; gene 1 runs from 0.2 to 0.4.
/// let (a, b) = ([0.9, 0.2], [0.1, 0.4]);
/// let (mut c, mut d) = ([0.0; 2], [0.0; 2]);
/// for _ in 0..1000 {
///     blend(&mut rng, &a, &b, &mut c, &mut d);
///     for child in [c, d] {
///         assert!(child.iter().all(|g| (0.0..1.0).contains(g)));
///         // Both arcs are 0.2 long, extended by 0.05 at both ends: within 0.15 of
///         // their middles, 0 and 0.3.
///         assert!(circular_difference(0.0, child[0]).abs() <= 0.15 + 1e-12);
///         assert!((child[1] - 0.3).abs() <= 0.15 + 1e-12);
///     }
/// }
/// ```
pub fn blend(rng: &mut Pcg64Mcg, a: &[f64], b: &[f64], child_a: &mut [f64], child_b: &mut [f64]) {
    for i in 0..a.len() {
        let d = circular_difference(a[i], b[i]);
        let alpha = 1.5 * rng.random::<f64>() - 0.25;
        let beta = 1.5 * rng.random::<f64>() - 0.25;
        child_a[i] = wrap(a[i] + alpha * d);
        child_b[i] = wrap(a[i] + beta * d);
    }
}

/// Mutates each gene with probability `rate`.
///
/// The gene takes one of `levels + 1` moves, drawn uniformly: a random step whose
/// scale is one of `scale, scale / 2, ..., scale / 2^(levels - 1)` (coarse steps
/// explore, fine steps settle fingers precisely; the step has a triangular
/// distribution of unit variance times that scale), or a jump: to a uniformly random
/// place, or (when the boundary's vertex coordinates `knots` are given, with half of
/// the jumps) to the same relative position on a random edge, which carries a finger
/// that has settled (e.g. at a midpoint) over to another edge.
///
/// `knots` are the perimeter coordinates of the vertices followed by 1
/// (`[0, s_1, ..., s_{n-1}, 1]`), or empty.
///
/// # Example
/// ```
/// use fcgrasp::synth::ga::operators::mutate;
/// use rand::SeedableRng;
/// let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(3);
/// let knots = [0.0, 0.25, 0.5, 0.75, 1.0]; // a square
/// let mut genes = [0.0, 0.125, 0.999_999];
/// for _ in 0..1000 {
///     mutate(&mut rng, &mut genes, 1.0, 0.1, 11, &knots);
///     assert!(genes.iter().all(|g| (0.0..1.0).contains(g)));
/// }
/// // At rate 0 no gene moves.
/// let before = genes;
/// mutate(&mut rng, &mut genes, 0.0, 0.1, 11, &knots);
/// assert_eq!(genes, before);
/// ```
#[inline(always)]
pub fn mutate(
    rng: &mut Pcg64Mcg,
    genes: &mut [f64],
    rate: f64,
    scale: f64,
    levels: i32,
    knots: &[f64],
) {
    for g in genes.iter_mut() {
        if rng.random::<f64>() < rate {
            let level: i32 = rng.random_range(0..levels + 1);
            if level == levels {
                *g = if knots.len() >= 2 && rng.random::<bool>() {
                    edge_jump(rng, *g, knots)
                } else {
                    rng.random::<f64>()
                };
            } else {
                let sigma = scale * half_power(level);
                *g = wrap(*g + sigma * unit_triangular(rng));
            }
        }
    }
}

/// `2^-level` for `0 <= level <= 1022`, exactly, from its bits (`powi` is a slow
/// library call on the GA's hot path).
fn half_power(level: i32) -> f64 {
    f64::from_bits(((1023 - level) as u64) << 52)
}

/// How many step scales [`mutate`] uses: at least 11 (down to `scale / 1024`), and
/// enough for the finest to be a thousandth of the shortest edge.
///
/// # Example
/// ```
/// use fcgrasp::synth::ga::operators::step_levels;
/// assert_eq!(step_levels(0.1, &[0.0, 0.25, 0.5, 0.75, 1.0]), 11);
/// let thousand: Vec<f64> = (0..=1000).map(|i| i as f64 / 1000.0).collect();
/// assert_eq!(step_levels(0.1, &thousand), 18);
/// ```
pub fn step_levels(scale: f64, knots: &[f64]) -> i32 {
    let shortest = knots
        .windows(2)
        .map(|w| w[1] - w[0])
        .fold(f64::INFINITY, f64::min);
    if !(shortest > 0.0 && shortest.is_finite()) {
        return 11;
    }
    let needed = (scale / (1e-3 * shortest)).log2().ceil() as i32 + 1;
    needed.clamp(11, 40)
}

/// Moves perimeter coordinate `s` to the same relative position on a random edge.
///
/// # Example
/// ```
/// use fcgrasp::synth::ga::operators::edge_jump;
/// use rand::SeedableRng;
/// let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(1);
/// let knots = [0.0, 0.25, 0.5, 0.75, 1.0]; // a square
/// let s = edge_jump(&mut rng, 0.125, &knots);
/// assert!([0.125, 0.375, 0.625, 0.875].iter().any(|m| (s - m).abs() < 1e-12));
/// ```
pub fn edge_jump(rng: &mut Pcg64Mcg, s: f64, knots: &[f64]) -> f64 {
    let edges = knots.len() - 1;
    let edge = knots[1..].partition_point(|&k| k <= s).min(edges - 1);
    let width = knots[edge + 1] - knots[edge];
    let t = if width > 0.0 {
        (s - knots[edge]) / width
    } else {
        0.5
    };
    let target = rng.random_range(0..edges);
    wrap(knots[target] + t * (knots[target + 1] - knots[target]))
}

/// A sample of the triangular distribution on `[-sqrt 6, sqrt 6]` (mean 0, variance 1).
///
/// # Example
/// ```
/// use fcgrasp::synth::ga::operators::unit_triangular;
/// use rand::SeedableRng;
/// let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(4);
/// let samples: Vec<f64> = (0..10_000).map(|_| unit_triangular(&mut rng)).collect();
/// assert!(samples.iter().all(|x| x.abs() <= 6f64.sqrt()));
/// // Mean 0 and variance 1, to within several standard errors (about 0.01 each).
/// let n = samples.len() as f64;
/// let mean = samples.iter().sum::<f64>() / n;
/// let variance = samples.iter().map(|x| x * x).sum::<f64>() / n;
/// assert!(mean.abs() < 0.05);
/// assert!((variance - 1.0).abs() < 0.1);
/// ```
pub fn unit_triangular(rng: &mut Pcg64Mcg) -> f64 {
    let (u1, u2): (f64, f64) = (rng.random(), rng.random());
    (u1 - u2) * 6f64.sqrt()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn blend_children_stay_near_parents_across_zero() {
        let mut rng = Pcg64Mcg::seed_from_u64(1);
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
        let mut rng = Pcg64Mcg::seed_from_u64(2);
        let fitness = [3.0, 1.0, 2.0];
        let wins = (0..3000)
            .filter(|_| tournament(&mut rng, &fitness, 3) == 1)
            .count();
        // P(best among 3 draws with replacement) = 1 - (2/3)^3 = 19/27 ~ 0.70.
        assert!((1900..2300).contains(&wins), "{wins}");
    }

    #[test]
    fn half_power_is_exact_over_the_step_levels() {
        let mut expected = 1.0;
        for level in 0..=40 {
            assert_eq!(half_power(level), expected, "level {level}");
            expected /= 2.0;
        }
    }

    #[test]
    fn mutation_keeps_genes_in_range() {
        let mut rng = Pcg64Mcg::seed_from_u64(3);
        let mut genes = [0.0, 0.5, 0.999_999];
        for _ in 0..1000 {
            mutate(&mut rng, &mut genes, 1.0, 0.5, 11, &[0.0, 0.3, 1.0]);
            assert!(genes.iter().all(|g| (0.0..1.0).contains(g)));
        }
    }
}
