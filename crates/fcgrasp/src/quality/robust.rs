//! Grasp quality under uncertainty: Monte Carlo over where the fingers land (sliding along the boundary, across vertices) and over the friction coefficient.

use super::analyze::check_finger_count;
use crate::closure::epsilon;
use crate::error::{check_mu, short, Error, Result};
use crate::geometry::Polygon;
use crate::grasp::contact::{Contact, VERTEX_TOLERANCE};
use crate::grasp::wrench::{push_contact_wrenches, WrenchFrame};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// Most samples one call may draw (the epsilons are kept for their quantiles).
pub const MAX_SAMPLES: usize = 10_000_000;

/// Samples drawn from one random stream: sample `j` comes from stream `j / CHUNK`,
/// seeded from the seed and the stream's index alone, so the result does not depend
/// on how many threads share the work.
const CHUNK: usize = 256;

crate::record! {
    /// Quality under uncertainty (docs/conventions.md §11): Monte Carlo estimates over
    /// Gaussian finger placement along the boundary and a shared Gaussian friction
    /// coefficient.
    #[derive(Debug, Clone, PartialEq)]
    pub struct RobustQuality {
        /// The nominal contacts, in the caller's order.
        pub contacts: Vec<Contact>,
        /// Nominal friction coefficient (the mean of the friction's Gaussian).
        pub mu: f64,
        /// Standard deviation of each finger's arc-length slide along the boundary, in the polygon's units.
        pub position_sigma: f64,
        /// Standard deviation of the shared friction coefficient (truncated at 0).
        pub mu_sigma: f64,
        /// Number of samples drawn.
        pub samples: usize,
        /// The seed used (pass it back to repeat the estimate).
        pub seed: u64,
        /// Fraction of samples that are force closure; higher is better.
        pub p_force_closure: f64,
        /// Standard error of p_force_closure, sqrt(p (1 - p) / samples).
        pub standard_error: f64,
        /// Mean epsilon over the samples, 0 for those not force closure; higher is better.
        pub epsilon_mean: f64,
        /// The 5 %, 50 % and 95 % quantiles of the samples' epsilon (linear interpolation, as numpy's default).
        pub epsilon_quantiles: [f64; 3],
    }
}

/// One Gaussian deviate from two uniforms (Box–Muller; the cosine branch).
#[inline]
fn gaussian(rng: &mut Pcg64Mcg) -> f64 {
    // 1 - u lies in (0, 1]: the logarithm is finite.
    let u: f64 = 1.0 - rng.random::<f64>();
    let v: f64 = rng.random::<f64>();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// The random stream of chunk `index` for `seed` (SplitMix64 of the pair).
fn stream(seed: u64, index: u64) -> Pcg64Mcg {
    let mut z = seed.wrapping_add(index.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    Pcg64Mcg::seed_from_u64(z ^ (z >> 31))
}

/// Checks the uncertainty arguments.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `position_sigma`, `mu_sigma` or `samples`.
pub fn check_uncertainty(position_sigma: f64, mu_sigma: f64, samples: usize) -> Result<()> {
    if !(position_sigma.is_finite() && position_sigma >= 0.0) {
        return Err(Error::argument(
            "position_sigma",
            format!(
                "must be a finite number >= 0, got {}",
                short(position_sigma)
            ),
        ));
    }
    if !(mu_sigma.is_finite() && mu_sigma >= 0.0) {
        return Err(Error::argument(
            "mu_sigma",
            format!("must be a finite number >= 0, got {}", short(mu_sigma)),
        ));
    }
    if !(1..=MAX_SAMPLES).contains(&samples) {
        return Err(Error::argument(
            "samples",
            format!("must be 1 to {MAX_SAMPLES}, got {samples}"),
        ));
    }
    Ok(())
}

/// The quantile `q` of `values`, interpolated linearly between order statistics
/// (numpy's default method), and the index of the lower one. The two order
/// statistics are selected in linear time (`values` is reordered, not sorted); the
/// values before `start` must be the `start` least, in any order (as a previous
/// call for a smaller `q` leaves them).
fn quantile(values: &mut [f64], start: usize, q: f64) -> (f64, usize) {
    let h = (values.len() - 1) as f64 * q;
    let below = (h.floor() as usize).max(start);
    let (_, &mut lower, rest) =
        values[start..].select_nth_unstable_by(below - start, f64::total_cmp);
    // The next order statistic is the least of the values above it.
    let upper = rest.iter().copied().min_by(f64::total_cmp).unwrap_or(lower);
    (lower + (h - below as f64) * (upper - lower), below)
}

/// Robust quality of a grasp: each sample slides every contact along the boundary by
/// an independent Gaussian arc length of deviation `position_sigma` (crossing vertices
/// onto the next edges, wrapping round the perimeter) and draws one friction
/// coefficient for all contacts from a Gaussian of mean `mu` and deviation `mu_sigma`
/// truncated at 0 (redrawn while negative); it is then tested for force closure and
/// its epsilon computed (0 when not force closure).
///
/// Deterministic per `seed`, whatever the number of threads. `cancel`, when given,
/// is checked between chunks of 256 samples.
///
/// # Errors
/// [`Error::InvalidArgument`] for a bad `mu`, `position_sigma`, `mu_sigma`,
/// `samples` or finger count; [`Error::Cancelled`] when `cancel` is set.
///
/// # Example
/// ```
/// use fcgrasp::{grasp::contacts_at_points, Polygon};
/// use fcgrasp::quality::robust_quality;
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let cs = contacts_at_points(&square, &[[0.5, 0.0], [0.5, 1.0]]).unwrap();
/// let q = robust_quality(&square, &cs, 0.3, 0.001, 0.0, 1000, 7, None).unwrap();
/// assert_eq!(q.p_force_closure, 1.0);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn robust_quality(
    polygon: &Polygon,
    contacts: &[Contact],
    mu: f64,
    position_sigma: f64,
    mu_sigma: f64,
    samples: usize,
    seed: u64,
    cancel: Option<&AtomicBool>,
) -> Result<RobustQuality> {
    check_mu(mu)?;
    check_finger_count(contacts.len())?;
    check_uncertainty(position_sigma, mu_sigma, samples)?;
    let frame = WrenchFrame::of(polygon);
    let perimeter = polygon.perimeter();
    let arcs: Vec<f64> = contacts.iter().map(|c| c.s * perimeter).collect();
    // With holes a slide wraps round its contact's own ring (start and length).
    let rings: Vec<Option<(f64, f64)>> = contacts
        .iter()
        .map(|c| (polygon.n_holes() > 0).then(|| polygon.ring_arc(polygon.ring_of(c.edge))))
        .collect();
    let within_ring = |arc: f64, ring: Option<(f64, f64)>| match ring {
        Some((start, length)) => start + (arc - start).rem_euclid(length),
        None => arc,
    };
    // Each chunk of samples writes its own slice of `eps`: no allocation per chunk.
    let mut eps = vec![0.0; samples];
    eps.par_chunks_mut(CHUNK).enumerate().try_for_each_init(
        || Vec::with_capacity(2 * contacts.len()),
        |wrenches, (chunk, out)| {
            if cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(Error::Cancelled);
            }
            let mut rng = stream(seed, chunk as u64);
            for sample in out.iter_mut() {
                let mut friction = mu;
                if mu_sigma > 0.0 {
                    // Truncated at 0: redrawn while negative (accepted with
                    // probability at least 1/2 since mu >= 0).
                    loop {
                        friction = mu + mu_sigma * gaussian(&mut rng);
                        if friction >= 0.0 {
                            break;
                        }
                    }
                }
                wrenches.clear();
                for (&arc, &ring) in arcs.iter().zip(&rings) {
                    let slid = if position_sigma > 0.0 {
                        arc + position_sigma * gaussian(&mut rng)
                    } else {
                        arc
                    };
                    let (edge, t) = polygon.locate(within_ring(slid, ring) / perimeter);
                    // A slide that lands within the vertex tolerance of a vertex
                    // (probability ~1e-9) is kept just inside its edge.
                    let margin = 2.0 * VERTEX_TOLERANCE;
                    let t = t.clamp(margin, 1.0 - margin);
                    push_contact_wrenches(
                        &frame,
                        polygon.point_on_edge(edge, t),
                        polygon.inward_normal(edge),
                        polygon.edge_direction(edge),
                        friction,
                        wrenches,
                    );
                }
                // Positive exactly when force closure: one test decides both.
                *sample = epsilon(wrenches);
            }
            Ok(())
        },
    )?;
    let closed = eps.iter().filter(|&&e| e > 0.0).count();
    let n = samples as f64;
    let p = closed as f64 / n;
    let epsilon_mean = eps.iter().sum::<f64>() / n;
    // Ascending quantiles, each selected among the values above the last one's.
    let mut quantiles = [0.0; 3];
    let mut start = 0;
    for (out, q) in quantiles.iter_mut().zip([0.05, 0.5, 0.95]) {
        let (value, below) = quantile(&mut eps, start, q);
        *out = value;
        start = below;
    }
    Ok(RobustQuality {
        contacts: contacts.to_vec(),
        mu,
        position_sigma,
        mu_sigma,
        samples,
        seed,
        p_force_closure: p,
        standard_error: (p * (1.0 - p) / n).sqrt(),
        epsilon_mean,
        epsilon_quantiles: quantiles,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::grasp::contact::contacts_at_points;
    use crate::test_support::rectangle;

    #[test]
    fn the_same_seed_gives_the_same_answer_in_any_pool() {
        let sq = rectangle(1.0, 1.0);
        let cs = contacts_at_points(&sq, &[[0.5, 0.0], [0.6, 1.0], [1.0, 0.5]]).unwrap();
        let run = || robust_quality(&sq, &cs, 0.3, 0.05, 0.1, 3000, 11, None).unwrap();
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(run);
        let three = rayon::ThreadPoolBuilder::new()
            .num_threads(3)
            .build()
            .unwrap()
            .install(run);
        assert_eq!(one, three);
        assert!(one.p_force_closure > 0.0 && one.p_force_closure < 1.0);
        assert_ne!(
            one.p_force_closure,
            robust_quality(&sq, &cs, 0.3, 0.05, 0.1, 3000, 12, None)
                .unwrap()
                .p_force_closure
        );
    }

    #[test]
    fn two_fingers_on_a_square_follow_the_normal_law() {
        // Bottom at x = 0.5 + d_a, top at x = 0.5 - d_b (arc length runs -x there):
        // force closure iff |d_a + d_b| < mu, d_a + d_b ~ N(0, 2 sigma^2).
        let sq = rectangle(1.0, 1.0);
        let cs = contacts_at_points(&sq, &[[0.5, 0.0], [0.5, 1.0]]).unwrap();
        let (mu, sigma) = (0.3, 0.15);
        let q = robust_quality(&sq, &cs, mu, sigma, 0.0, 20_000, 3, None).unwrap();
        // P(|N(0, 2 sigma^2)| < mu) = erf(mu / (2 sigma)) = erf(1) = 0.8427.
        let expected = 0.842_700_792_949_714_9;
        assert!(
            (q.p_force_closure - expected).abs() < 4.0 * q.standard_error,
            "{} vs {expected}",
            q.p_force_closure
        );
    }

    #[test]
    fn quantiles_by_selection_are_those_of_the_sorted_values() {
        let mut lcg = crate::test_support::Lcg::new(3);
        for n in [1usize, 2, 3, 10, 101, 1000] {
            let values: Vec<f64> = (0..n)
                .map(|i| if i % 3 == 0 { 0.0 } else { lcg.signed().abs() })
                .collect();
            let mut sorted = values.clone();
            sorted.sort_unstable_by(f64::total_cmp);
            // One at a time, and in ascending order on the same array.
            let mut chained = values.clone();
            let mut start = 0;
            for q in [0.0, 0.05, 0.5, 0.95, 1.0] {
                let h = (n - 1) as f64 * q;
                let (b, a) = (h.floor() as usize, (h.floor() as usize + 1).min(n - 1));
                let expected = sorted[b] + (h - b as f64) * (sorted[a] - sorted[b]);
                let mut scratch = values.clone();
                assert_eq!(quantile(&mut scratch, 0, q).0, expected, "n {n} q {q}");
                let (value, below) = quantile(&mut chained, start, q);
                assert_eq!(value, expected, "chained n {n} q {q}");
                start = below;
            }
        }
    }

    #[test]
    fn bad_arguments_are_named() {
        let sq = rectangle(1.0, 1.0);
        let cs = contacts_at_points(&sq, &[[0.5, 0.0], [0.5, 1.0]]).unwrap();
        for (sigma, mu_sigma, samples, name) in [
            (-1.0, 0.0, 10, "position_sigma"),
            (f64::NAN, 0.0, 10, "position_sigma"),
            (0.1, -0.1, 10, "mu_sigma"),
            (0.1, 0.0, 0, "samples"),
            (0.1, 0.0, MAX_SAMPLES + 1, "samples"),
        ] {
            let err = robust_quality(&sq, &cs, 0.3, sigma, mu_sigma, samples, 1, None).unwrap_err();
            assert!(err.to_string().contains(name), "{err}");
        }
    }
}
