//! Force closure of 4 to 8 wrenches from three-way signs of their triple products, where some are certainly 0 for the tolerant pair loop.

use super::plane::{PlaneTest, PLANE_TOLERANCE};
use super::signs::{choose, products_by_torques, SMALL_SET, SUBSETS};
use nalgebra::Vector3;

/// The pair-plane test of 4 to [`SMALL_SET`] wrenches from three-way signs of their
/// triple products, for where the sign test
/// ([`plane_test_by_signs`](super::signs::plane_test_by_signs)) gives up because some
/// products are near 0: wrenches with parallel forces (two fingers on one edge and a
/// third on a parallel edge, or an antipodal pair) make exact zeros. `None` when a
/// product is neither clear of 0 (as in the sign test) nor certainly 0 for the
/// tolerant test (the pair loop,
/// [`plane_test_by_pairs_with`](super::plane::plane_test_by_pairs_with)), or the
/// largest norm is outside 1e-20..1e20.
///
/// A product `D(a, b, c)` counts as 0 when no two of its wrenches are nearly
/// dependent (`|w_a x w_b| > 2 PLANE_TOLERANCE |w_a| |w_b|`, and so on) and
/// `|D| + 2e-15 m + 1e-26 max|w|^3` is at most 0.99 `PLANE_TOLERANCE` times the
/// least of `|w_a x w_b| |w_c|`, `|w_a x w_c| |w_b|` and `|w_b x w_c| |w_a|`:
///
/// * `2e-15 m`, with `m = |z_a| (|x_b y_c| + |y_b x_c|) + ...` the magnitude of the
///   terms [`products_by_torques`] sums, bounds its rounding (about `5e-16 m`), so
///   the exact product is below the rest;
/// * the least product, lowered by the rounding of the cross products and of the
///   pair loop's `w_j -+ w_i` (`1e-26 max|w|^3` covers both), is what the tolerant
///   test's tolerance for a wrench on the plane of the other two is at least, beside
///   the allowance it makes for its own rounding.
///
/// Each of the three wrenches is then on the plane of the other two for the tolerant
/// test too, and it skips none of the pairs as dependent (a pair with a clear
/// product is far from dependent, as in the sign test). So every pair's sides are
/// those the tolerant test finds, and the decision is its decision; the
/// witness is the first separating pair in colexicographic order, or
/// [`PlaneTest::Flat`] when every one-sided pair has every wrench on its plane.
#[inline(never)]
pub(super) fn plane_test_by_three_signs(w: &[Vector3<f64>]) -> Option<PlaneTest> {
    let (positive, zero) = three_way_signs_of(w)?;
    let tables = &SUBSETS;
    let m = w.len();
    let within = (1u64 << choose(m, 3)) - 1;
    let mut flat = false;
    for p in 0..choose(m, 2) {
        let sides = tables.pair_triples[p] & within & !zero;
        let above = (positive ^ tables.pair_flips[p]) & sides;
        let below = !(positive ^ tables.pair_flips[p]) & sides;
        let [a, b] = tables.pairs[p];
        match (above != 0, below != 0) {
            (true, true) => {}
            (false, false) => flat = true,
            (true, false) => {
                return Some(PlaneTest::Separated {
                    pair: (a, b),
                    side: 1.0,
                })
            }
            (false, true) => {
                return Some(PlaneTest::Separated {
                    pair: (a, b),
                    side: -1.0,
                })
            }
        }
    }
    if flat {
        return Some(PlaneTest::Flat);
    }
    Some(PlaneTest::ForceClosure)
}

/// The three-way signs of the triple products of 4 to [`SMALL_SET`] wrenches (see
/// [`three_way_signs`]); `None` for other numbers of wrenches.
fn three_way_signs_of(w: &[Vector3<f64>]) -> Option<(u64, u64)> {
    match w.len() {
        4 => three_way_signs::<4>(w),
        5 => three_way_signs::<5>(w),
        6 => three_way_signs::<6>(w),
        7 => three_way_signs::<7>(w),
        8 => three_way_signs::<8>(w),
        _ => None,
    }
}

/// The three-way signs of the triple products of exactly `M` wrenches, by triple
/// rank, as [`plane_test_by_three_signs`] reads them: the bits of the products clear
/// of 0 and positive, and of those certainly 0; `None` where a product is neither, or
/// the largest norm is outside 1e-20..1e20.
fn three_way_signs<const M: usize>(w: &[Vector3<f64>]) -> Option<(u64, u64)> {
    let tables = &SUBSETS;
    let mut norms = [0.0f64; SMALL_SET];
    for (norm, x) in norms.iter_mut().zip(&w[..M]) {
        *norm = x.norm();
    }
    let largest = norms[..M].iter().copied().fold(0.0, f64::max);
    if !(largest > 1e-20 && largest < 1e20) {
        return None;
    }
    let cube = largest * largest * largest;
    let clear = 2e-12 * cube;
    let products = products_by_torques::<M>(w);
    let (mut positive, mut zero) = (0u64, 0u64);
    for (rank, &product) in products[..choose(M, 3)].iter().enumerate() {
        if product.abs() > clear {
            positive |= u64::from(product > 0.0) << rank;
            continue;
        }
        let [a, b, c] = tables.triples[rank];
        let (ab, ac, bc) = (
            w[a].cross(&w[b]).norm(),
            w[a].cross(&w[c]).norm(),
            w[b].cross(&w[c]).norm(),
        );
        // No pair of the three is (nearly) dependent, which the tolerant test would skip.
        let independent = ab > 2.0 * PLANE_TOLERANCE * norms[a] * norms[b]
            && ac > 2.0 * PLANE_TOLERANCE * norms[a] * norms[c]
            && bc > 2.0 * PLANE_TOLERANCE * norms[b] * norms[c];
        let least = (ab * norms[c]).min(ac * norms[b]).min(bc * norms[a]);
        // What the product's rounding may be, as `products_by_torques` computes it.
        let terms = |i: usize, j: usize| (w[i].x * w[j].y).abs() + (w[i].y * w[j].x).abs();
        let magnitude =
            w[a].z.abs() * terms(b, c) + w[b].z.abs() * terms(a, c) + w[c].z.abs() * terms(a, b);
        // False for a NaN product or norm.
        if independent
            && product.abs() + 2e-15 * magnitude + 1e-26 * cube <= 0.99 * PLANE_TOLERANCE * least
        {
            zero |= 1 << rank;
        } else {
            return None;
        }
    }
    Some((positive, zero))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::closure::plane::PairSides;
    use crate::closure::signs::plane_test_by_signs;
    use crate::closure::tests::assert_agrees_with_pairs;
    use crate::test_support::{signed_uniform, v};

    /// Where the three-way signs are read, each triple's is the side the pair loop
    /// finds for each of its wrenches on the plane of the other two (`D(a, b, c)` is
    /// `D(b, c, a)` and `-D(a, c, b)`), and that loop finds each such pair
    /// independent. Returns whether they were read with a product counted as 0.
    fn assert_three_way_signs_are_the_pair_loops(w: &[Vector3<f64>], case: usize) -> bool {
        let Some((positive, zero)) = three_way_signs_of(w) else {
            return false;
        };
        let norms: Vec<f64> = w.iter().map(|x| x.norm()).collect();
        let triples = choose(w.len(), 3);
        for (rank, &[a, b, c]) in SUBSETS.triples[..triples].iter().enumerate() {
            let sign = if zero >> rank & 1 == 1 {
                0
            } else if positive >> rank & 1 == 1 {
                1
            } else {
                -1
            };
            for (i, j, x, side) in [(a, b, c, sign), (a, c, b, -sign), (b, c, a, sign)] {
                let plane = PairSides::of(w, &norms, i, j);
                let plane =
                    plane.unwrap_or_else(|| panic!("case {case}: pair ({i}, {j}) dependent"));
                assert_eq!(
                    plane.side(&w[x], norms[x]),
                    side,
                    "case {case}: wrench {x} on the plane of ({i}, {j}); {w:?}"
                );
            }
        }
        zero != 0
    }

    #[test]
    fn three_way_signs_hold_at_the_margins_of_their_tolerances() {
        // A third wrench at 0 to 3 times the pair loop's tolerance off the plane of two
        // others, pairs nearly dependent, scales by powers of two and ten: where a
        // product counts as 0 the pair loop must find it on the plane, and where it
        // is clear, on its side. Then three sets (found by review) that looser
        // margins misread.
        let mut next = signed_uniform(41u64);
        let (mut zeros, mut read) = (0, 0);
        for case in 0..40_000 {
            let scale = [1.0, 0.5, 3.0e-7, 2.0e9][case % 4];
            let a = v(next(), next(), next());
            let mut b = v(next(), next(), next());
            if case % 5 == 1 {
                // Nearly dependent: b a hair from a.
                let hair = [1e-13, 1e-12, 3e-12, 1e-9, 1e-3][case / 5 % 5];
                b = a + v(next(), next(), next()) * hair;
            }
            let normal = a.cross(&b);
            let (alpha, beta) = (next(), next());
            let in_plane = a * alpha + b * beta;
            let offset = [0.0, 0.25, 0.5, 0.9, 0.99, 1.0, 1.01, 1.1, 2.0, 3.0][case % 10];
            let c = in_plane
                + normal / normal.norm()
                    * (offset * PLANE_TOLERANCE * normal.norm() * in_plane.norm());
            let mut w = vec![
                a * scale,
                b * scale,
                c * scale,
                v(next(), next(), next()) * scale,
            ];
            for _ in 0..case % 3 {
                w.push(v(next(), next(), next()) * scale);
            }
            if assert_three_way_signs_are_the_pair_loops(&w, case) {
                zeros += 1;
            }
            read += usize::from(three_way_signs_of(&w).is_some());
            let (mut closed, mut separated) = (0, 0);
            assert_agrees_with_pairs(&w, case, &mut closed, &mut separated);
        }
        assert!(
            zeros > 5000 && read > 8000,
            "{zeros} read with a 0, {read} read"
        );
        let found_by_review = [
            vec![
                v(-1.0, -2.0, -4.0),
                v(-4.0, 4.0, -3.0),
                v(-19.0, 10.0, -8.0),
                v(-1.528836288819462, 3.3887554889769933, 0.8682852502137471),
            ],
            vec![
                v(-1.0, 1e-10, 5.919462372600793e-10),
                v(-1.0, -1e-10, 3.919462372600793e-10),
                v(-1e-10, -1.0, 0.4919462100725259),
                v(1e-10, -1.0, 0.4919462100725259),
            ],
            vec![
                v(-1.0, 1e-13, -0.02942576563761589),
                v(-1.0, -1e-13, -0.029425765637814343),
                v(1.0, -1e-13, 0.02942576563781431),
                v(1.0, 1e-13, 0.02942576563761586),
            ],
        ];
        for (case, w) in found_by_review.iter().enumerate() {
            assert_three_way_signs_are_the_pair_loops(w, case);
            let (mut closed, mut separated) = (0, 0);
            assert_agrees_with_pairs(w, case, &mut closed, &mut separated);
        }
    }

    #[test]
    fn three_way_signs_decide_parallel_forces_as_the_pair_planes_do() {
        // Two fingers on one edge and a third on the parallel edge of a decagon, two
        // to four fingers on the sides of a rectangle (antipodal pairs among them),
        // the same edge twice: triple products that are exactly or nearly 0, where
        // the sign test gives up.
        use crate::grasp::{primitive_wrenches, Contact};
        use crate::test_support::{rectangle, regular, Lcg};
        let mut rng = Lcg::new(29);
        let mut unit = move || 0.5 + 0.49 * rng.signed();
        let (decagon, oblong) = (regular(10), rectangle(2.0, 0.7));
        let (mut closed, mut separated, mut by_three, mut gave_up) = (0, 0, 0, 0);
        for case in 0..6000 {
            // The exactly antipodal cases below (case % 10 == 2) run at every friction
            // but 0, where two fingers give too few wrenches.
            let mu = [0.0, 0.3, 1.0, 0.05][(case / 10 + case) % 4];
            let (polygon, edges): (_, Vec<usize>) = match case % 5 {
                0 => (&decagon, vec![case % 10, case % 10, (case + 5) % 10]),
                1 => (
                    &decagon,
                    vec![case % 10, (case + 5) % 10, (case + 5) % 10, case % 3],
                ),
                2 => (&oblong, vec![case % 4, (case + 2) % 4]),
                3 => (&oblong, vec![0, 2, 1 + 2 * (case % 2)]),
                _ => (
                    &oblong,
                    vec![case % 4, case % 4, (case + 2) % 4, (case + 1) % 4],
                ),
            };
            // Every other antipodal pair exactly opposite (t and 1 - t on edges of
            // the same length).
            let mut t: Vec<f64> = edges.iter().map(|_| unit()).collect();
            if case % 10 == 2 {
                t[1] = 1.0 - t[0];
            }
            let contacts: Vec<Contact> = edges
                .iter()
                .zip(&t)
                .map(|(&edge, &t)| Contact::on_edge(polygon, edge, t).unwrap())
                .collect();
            let w = primitive_wrenches(polygon, &contacts, mu);
            if w.len() < 4 {
                continue;
            }
            assert_three_way_signs_are_the_pair_loops(&w, case);
            if plane_test_by_signs(&w).is_none() {
                match plane_test_by_three_signs(&w) {
                    Some(_) => by_three += 1,
                    None => gave_up += 1,
                }
            }
            assert_agrees_with_pairs(&w, case, &mut closed, &mut separated);
        }
        assert!(
            by_three > 2000 && gave_up < by_three / 10,
            "{by_three} by three-way signs, {gave_up} given up"
        );
        assert!(
            closed > 300 && separated > 1000,
            "{closed} closed, {separated} separated"
        );
    }
}
