//! Force closure and the nearest facet of 4 to 8 wrenches from the signs of their triple products.
//!
//! For a few wrenches (up to 4 fingers with friction) every question of the
//! pair-plane test and of the facet search is a question about the sign of a
//! triple product `D(a, b, c) = (w_a x w_b) . w_c` or of an orientation
//! `det(w_b - w_a, w_c - w_a, w_d - w_a)`, a signed sum of four of them. Here they
//! are all computed at once, without branches, in loops unrolled for each size, and
//! the answers are read off bit masks. A sign far enough from 0 is one the tolerant
//! search decides by too. Where some sign is too close to 0 to be sure of, force
//! closure is read off three-way signs (a product certainly 0 for the tolerant pair
//! loop counts as 0: [`plane_test_by_three_signs`](super::three_signs::plane_test_by_three_signs)); where a product is neither, or
//! the wrenches' largest norm is outside 1e-20..1e20 (where products of three norms
//! lose their precision), the caller's tolerant search decides. So the answers are
//! those of the tolerant searches.

// The unrolled loops shift by their index, 0 included.
#![allow(clippy::identity_op)]

use super::fields::{decision_from_fields, FIELDS, FIELD_SET};
use super::plane::{facet_plane, PlaneTest};
use nalgebra::Vector3;
use seq_macro::seq;

/// Up to this many wrenches (4 fingers with friction) the sign tests are used.
pub(super) const SMALL_SET: usize = 8;

/// The pairs, triples and quadruples of [`SMALL_SET`] wrenches.
const PAIRS: usize = SMALL_SET * (SMALL_SET - 1) / 2;
/// See [`PAIRS`].
pub(super) const TRIPLES: usize = PAIRS * (SMALL_SET - 2) / 3;
/// See [`PAIRS`].
const QUADS: usize = TRIPLES * (SMALL_SET - 3) / 4;
// The unrolled loops below run to these literal counts, and the triple masks are u64.
const _: () = assert!(PAIRS == 28 && TRIPLES == 56 && QUADS == 70 && TRIPLES <= 64);

/// Index tables of the pairs, triples and quadruples of `0..SMALL_SET`, each in
/// colexicographic order, in which the subsets of `0..m` come first for every `m`,
/// so one table serves every size.
pub(super) struct SubsetTables {
    /// The pairs `a < b`, by rank.
    pub(super) pairs: [[usize; 2]; PAIRS],
    /// For each pair `a < b`, one bit per triple containing it (bit `t` for rank `t`).
    pub(super) pair_triples: [u64; PAIRS],
    /// For each pair `a < b`, the bits of [`SubsetTables::pair_triples`] whose triple
    /// `{a, b, l}`, sorted, has minus the triple product of `(a, b, l)`: `a < l < b`.
    pub(super) pair_flips: [u64; PAIRS],
    /// The triples `a < b < c`, by rank.
    pub(super) triples: [[usize; 3]; TRIPLES],
    /// For each triple `a < b < c`, the rank of the pair `a < b`.
    triple_pair: [usize; TRIPLES],
    /// For each triple, one bit per quadruple containing it (bit `q` for rank `q`).
    triple_quads: [u128; TRIPLES],
    /// For each triple `i < j < k`, the bits of [`SubsetTables::triple_quads`] whose
    /// quadruple `{i, j, k, x}`, sorted, has minus the orientation of `(i, j, k, x)`.
    triple_flips: [u128; TRIPLES],
    /// For the quadruple `a < b < c < d` of each rank, the ranks of its faces
    /// `bcd, acd, abd, abc`: its orientation is `D(bcd) - D(acd) + D(abd) - D(abc)`.
    quad_faces: [[usize; 4]; QUADS],
}

/// The binomial coefficient `C(n, k)`.
pub(super) const fn choose(n: usize, k: usize) -> usize {
    let mut result = 1;
    let mut i = 0;
    while i < k {
        result = result * (n - i) / (i + 1);
        i += 1;
    }
    result
}

/// The colexicographic rank of the pair `a < b`.
pub(super) const fn pair_rank(a: usize, b: usize) -> usize {
    choose(b, 2) + a
}

/// The colexicographic rank of the triple `a < b < c`.
const fn triple_rank(a: usize, b: usize, c: usize) -> usize {
    choose(c, 3) + choose(b, 2) + a
}

/// The colexicographic rank of the quadruple `a < b < c < d`.
const fn quad_rank(a: usize, b: usize, c: usize, d: usize) -> usize {
    choose(d, 4) + choose(c, 3) + choose(b, 2) + a
}

/// The colexicographic rank of the triple `{a, b, l}` for a pair `a < b` and another
/// index `l`, sorted.
pub(super) const fn rank_with(a: usize, b: usize, l: usize) -> usize {
    if l < a {
        triple_rank(l, a, b)
    } else if l < b {
        triple_rank(a, l, b)
    } else {
        triple_rank(a, b, l)
    }
}

/// Sorts `x` into the triple `a < b < c`: the sorted quadruple's rank, and whether
/// the orientation of `(a, b, c, x)` is minus the sorted one's (moving `x` from last
/// to its place takes one swap per larger member).
const fn insert_into_triple(a: usize, b: usize, c: usize, x: usize) -> (usize, bool) {
    let larger = (a > x) as usize + (b > x) as usize + (c > x) as usize;
    let rank = match larger {
        3 => quad_rank(x, a, b, c),
        2 => quad_rank(a, x, b, c),
        1 => quad_rank(a, b, x, c),
        _ => quad_rank(a, b, c, x),
    };
    (rank, larger % 2 == 1)
}

/// The tables, built at compile time.
pub(super) const SUBSETS: SubsetTables = {
    let n = SMALL_SET;
    let mut tables = SubsetTables {
        pairs: [[0; 2]; PAIRS],
        pair_triples: [0; PAIRS],
        pair_flips: [0; PAIRS],
        triples: [[0; 3]; TRIPLES],
        triple_pair: [0; TRIPLES],
        triple_quads: [0; TRIPLES],
        triple_flips: [0; TRIPLES],
        quad_faces: [[0; 4]; QUADS],
    };
    let mut b = 1;
    while b < n {
        let mut a = 0;
        while a < b {
            let p = pair_rank(a, b);
            tables.pairs[p] = [a, b];
            let mut l = 0;
            while l < n {
                if l != a && l != b {
                    let t = rank_with(a, b, l);
                    tables.pair_triples[p] |= 1 << t;
                    // (a, b, l) -> (a, l, b) is one swap; (l, a, b) is a rotation.
                    if a < l && l < b {
                        tables.pair_flips[p] |= 1 << t;
                    }
                }
                l += 1;
            }
            a += 1;
        }
        b += 1;
    }
    let mut c = 2;
    while c < n {
        let mut b = 1;
        while b < c {
            let mut a = 0;
            while a < b {
                let t = triple_rank(a, b, c);
                tables.triples[t] = [a, b, c];
                tables.triple_pair[t] = pair_rank(a, b);
                let mut x = 0;
                while x < n {
                    if x != a && x != b && x != c {
                        let (q, flip) = insert_into_triple(a, b, c, x);
                        tables.triple_quads[t] |= 1 << q;
                        if flip {
                            tables.triple_flips[t] |= 1 << q;
                        }
                    }
                    x += 1;
                }
                let mut d = c + 1;
                while d < n {
                    tables.quad_faces[quad_rank(a, b, c, d)] = [
                        triple_rank(b, c, d),
                        triple_rank(a, c, d),
                        triple_rank(a, b, d),
                        triple_rank(a, b, c),
                    ];
                    d += 1;
                }
                a += 1;
            }
            b += 1;
        }
        c += 1;
    }
    tables
};

/// The triple products `D(a, b, c)` of the first `M` wrenches, by triple rank.
#[inline(always)]
fn triple_products<const M: usize>(w: &[Vector3<f64>]) -> [f64; TRIPLES] {
    let tables = &SUBSETS;
    let mut crosses = [Vector3::zeros(); PAIRS];
    // The pairs a < b of the products (w_a x w_b) . w_c with c > b, so b < M - 1.
    seq!(P in 0..28 {
        if P < choose(M - 1, 2) {
            let [a, b] = tables.pairs[P];
            crosses[P] = w[a].cross(&w[b]);
        }
    });
    let mut products = [0.0f64; TRIPLES];
    seq!(T in 0..56 {
        if T < choose(M, 3) {
            products[T] = crosses[tables.triple_pair[T]].dot(&w[tables.triples[T][2]]);
        }
    });
    products
}

/// The triple products `D(a, b, c)` of the first `M` wrenches, by triple rank,
/// expanded along the torques: `D(a, b, c) = z_a c_bc - z_b c_ac + z_c c_ab`, with
/// the forces' cross products `c_ij = x_i y_j - y_i x_j` (one per pair rather than
/// a 3D cross product, and no shuffling of vectors). They differ from
/// [`triple_products`] by rounding only, within `1e-15 max|w|^3`: far inside the sign
/// test's bound.
///
/// Laid out so that the work vectorises: the crosses `c_ij` by row `j` (contiguous in
/// `i < j`), and for each `b < c` the products of the triples `a < b < c`, which
/// are consecutive in rank, computed together over `a`.
#[inline(always)]
pub(super) fn products_by_torques<const M: usize>(w: &[Vector3<f64>]) -> [f64; TRIPLES] {
    let (mut x, mut y, mut z) = (
        [0.0f64; SMALL_SET],
        [0.0f64; SMALL_SET],
        [0.0f64; SMALL_SET],
    );
    for (i, wrench) in w.iter().take(M).enumerate() {
        (x[i], y[i], z[i]) = (wrench.x, wrench.y, wrench.z);
    }
    // crosses[j][i] = c_ij for i < j.
    let mut crosses = [[0.0f64; SMALL_SET]; SMALL_SET];
    for j in 1..M {
        for i in 0..j {
            crosses[j][i] = x[i] * y[j] - y[i] * x[j];
        }
    }
    let mut products = [0.0f64; TRIPLES];
    for c in 2..M {
        for b in 1..c {
            // The ranks of (a, b, c) for a < b run from choose(c, 3) + choose(b, 2).
            let first = choose(c, 3) + choose(b, 2);
            for a in 0..b {
                products[first + a] =
                    z[a] * crosses[c][b] - z[b] * crosses[c][a] + z[c] * crosses[b][a];
            }
        }
    }
    products
}

/// The pair-plane test (see [`super::is_force_closure`]) of 4 to [`SMALL_SET`] wrenches from
/// the signs of their triple products; `None` when some product is within 2e-12
/// `max|w|^3` of 0, or the largest norm is outside 1e-20..1e20, where the tolerant
/// test decides.
///
/// The tolerant test compares each product with 1e-12 `|w_a| |w_b| |w_c|`; beyond
/// twice that, rounding (about 1e-15 of it) cannot change its decision, which is then
/// the sign. The first pair in colexicographic order (`(1, 2)` before `(0, 3)`) with
/// every product on one side is the witness; the tolerant test may name another
/// separating pair.
#[inline(always)]
pub(super) fn plane_test_by_signs(w: &[Vector3<f64>]) -> Option<PlaneTest> {
    match w.len() {
        4 => signs_of_pairs::<4, true>(w).map(|signs| signs.test),
        5 => signs_of_pairs::<5, true>(w).map(|signs| signs.test),
        6 => signs_of_pairs::<6, true>(w).map(|signs| signs.test),
        7 => signs_of_pairs::<7, true>(w).map(|signs| signs.test),
        8 => signs_of_pairs::<8, true>(w).map(|signs| signs.test),
        _ => None,
    }
}

/// Epsilon (see [`super::epsilon`]) of 4 to [`SMALL_SET`] wrenches from one set of
/// triple products: force closure as [`plane_test_by_signs`] decides it, then the
/// nearest facet as [`nearest_facet`] finds it, on the wrenches as they are (their
/// largest norm is between 1e-20 and 1e20, so no product over- or underflows).
/// `None` where the plane test gives up or no facet is found.
///
/// `tolerant_facet` is as for [`nearest_facet`], with the wrenches' largest norm as
/// a fifth argument (the scale of its tolerances).
pub(super) fn epsilon_by_signs(
    w: &[Vector3<f64>],
    tolerant_facet: impl Fn(Vector3<f64>, f64, Vector3<f64>, Vector3<f64>, f64) -> bool,
) -> Option<f64> {
    match w.len() {
        4 => epsilon_of::<4, u64>(w, tolerant_facet),
        5 => epsilon_of::<5, u64>(w, tolerant_facet),
        6 => epsilon_of::<6, u64>(w, tolerant_facet),
        7 => epsilon_of::<7, u64>(w, tolerant_facet),
        8 => epsilon_of::<8, u128>(w, tolerant_facet),
        _ => None,
    }
}

/// [`epsilon_by_signs`] of exactly `M` wrenches.
#[inline(always)]
fn epsilon_of<const M: usize, Bits: QuadBits>(
    w: &[Vector3<f64>],
    tolerant_facet: impl Fn(Vector3<f64>, f64, Vector3<f64>, Vector3<f64>, f64) -> bool,
) -> Option<f64> {
    let signs = signs_of_pairs::<M, false>(w)?;
    if signs.test != PlaneTest::ForceClosure {
        return Some(0.0);
    }
    // The orientation guard is relative to wrenches of norm at most 1. For largest
    // norms s in 1e-20..1e20, a facet's h^2 |normal|^2 stays within about 1e-250 to
    // 1e201 (h is a certified triple product), so the comparisons cannot overflow.
    let cube = signs.largest * signs.largest * signs.largest;
    let nearest2 = facets_from_products::<M, Bits>(
        w,
        &signs.products,
        ORIENTATION_GUARD * cube,
        |normal, h, eij, eik| tolerant_facet(normal, h, eij, eik, signs.largest),
    );
    let r = nearest2.sqrt();
    (r > 0.0 && r.is_finite()).then_some(r)
}

/// What [`signs_of_pairs`] found.
struct PairSigns {
    /// The decision, with its witness.
    test: PlaneTest,
    /// The triple products, by triple rank.
    products: [f64; TRIPLES],
    /// The largest norm of the wrenches.
    largest: f64,
}

/// [`plane_test_by_signs`] of exactly `M` wrenches, with their triple products:
/// [`products_by_torques`] when `BY_TORQUES` (for the decision alone), else
/// [`triple_products`] (where the facets are sought from them too, as
/// [`nearest_facet`] computes them).
#[inline(always)]
fn signs_of_pairs<const M: usize, const BY_TORQUES: bool>(w: &[Vector3<f64>]) -> Option<PairSigns> {
    let tables = &SUBSETS;
    let mut largest2 = 0.0f64;
    seq!(I in 0..8 {
        if I < M {
            let norm2 = w[I].norm_squared();
            largest2 = if norm2 > largest2 { norm2 } else { largest2 };
        }
    });
    let largest = largest2.sqrt();
    // Beyond this range the bound below (and the tolerant test's products of
    // norms) lose precision or overflow. NaN norms are skipped by the max, but
    // leave NaN products, which are never clear of the bound.
    if !(largest > 1e-20 && largest < 1e20) {
        return None;
    }
    // 2e-12 |w_a| |w_b| |w_c| <= 2e-12 max|w|^3.
    let bound = 2e-12 * (largest2 * largest);
    let products = if BY_TORQUES {
        products_by_torques::<M>(w)
    } else {
        triple_products::<M>(w)
    };
    let mut clear = true;
    seq!(T in 0..56 {
        if T < choose(M, 3) {
            clear &= products[T].abs() > bound;
        }
    });
    if !clear {
        return None;
    }
    let test = if M <= FIELD_SET {
        // One pass over the products sets every field; each pair's field is then
        // checked at once.
        let fields = &FIELDS[M];
        let mut above = fields.flips;
        seq!(T in 0..56 {
            if T < choose(M, 3) {
                above ^= if products[T] > 0.0 { fields.spread[T] } else { 0 };
            }
        });
        decision_from_fields::<M>(above)
    } else {
        let mut positive = 0u64;
        seq!(T in 0..56 {
            if T < choose(M, 3) {
                positive |= u64::from(products[T] > 0.0) << T;
            }
        });
        let within = (1u64 << choose(M, 3)) - 1;
        let mut separated = 0u64;
        let mut all_above = 0u64;
        seq!(P in 0..28 {
            if P < choose(M, 2) {
                let mask = tables.pair_triples[P] & within;
                let above = (positive ^ tables.pair_flips[P]) & mask;
                separated |= u64::from(above == 0 || above == mask) << P;
                all_above |= u64::from(above == mask) << P;
            }
        });
        if separated == 0 {
            PlaneTest::ForceClosure
        } else {
            let p = separated.trailing_zeros() as usize;
            let [a, b] = tables.pairs[p];
            let side = if all_above >> p & 1 == 1 { 1.0 } else { -1.0 };
            PlaneTest::Separated { pair: (a, b), side }
        }
    };
    Some(PairSigns {
        test,
        products,
        largest,
    })
}

/// Orientations of 4 wrenches (of norm at most 1) smaller than this are too close to
/// 0 for [`nearest_facet`] to trust their sign: far above their rounding (about
/// 1e-15) and above the facet tolerance of the plane searches (at most 4e-13).
const ORIENTATION_GUARD: f64 = 1e-12;

/// Squared distance from the origin to the nearest facet plane of `conv(unit)`, for 4
/// to [`SMALL_SET`] wrenches of norm at most 1 (infinite if there is none), from the
/// signs of the orientations of every 4 of them.
///
/// The plane through `w_i, w_j, w_k` is a facet exactly when the orientations of
/// `(w_i, w_j, w_k, x)` have one sign for every other wrench `x`; the 20 triple
/// products of 6 wrenches give all 15 orientations, instead of 20 planes each tested
/// against every wrench. A triple with an orientation within [`ORIENTATION_GUARD`]
/// of 0 (4 wrenches nearly on one plane, as the 4 of two fingers on one edge are)
/// gets `tolerant_facet(normal, h, e_ij, e_ik)`, the test of the general enumeration.
pub(super) fn nearest_facet(
    unit: &[Vector3<f64>],
    tolerant_facet: impl Fn(Vector3<f64>, f64, Vector3<f64>, Vector3<f64>) -> bool,
) -> f64 {
    match unit.len() {
        4 => orientation_facets::<4, u64>(unit, tolerant_facet),
        5 => orientation_facets::<5, u64>(unit, tolerant_facet),
        6 => orientation_facets::<6, u64>(unit, tolerant_facet),
        7 => orientation_facets::<7, u64>(unit, tolerant_facet),
        8 => orientation_facets::<8, u128>(unit, tolerant_facet),
        _ => f64::INFINITY,
    }
}

/// One bit per quadruple of wrenches: `u64` holds the 35 of 7 wrenches, `u128` the 70
/// of 8.
trait QuadBits:
    Copy
    + Default
    + PartialEq
    + From<bool>
    + std::ops::BitOr<Output = Self>
    + std::ops::BitAnd<Output = Self>
    + std::ops::BitXor<Output = Self>
    + std::ops::Shl<usize, Output = Self>
{
    /// The low bits of a table entry.
    fn narrow(bits: u128) -> Self;
}

impl QuadBits for u64 {
    fn narrow(bits: u128) -> Self {
        bits as u64
    }
}

impl QuadBits for u128 {
    fn narrow(bits: u128) -> Self {
        bits
    }
}

/// [`nearest_facet`] for exactly `M` wrenches.
#[inline(always)]
fn orientation_facets<const M: usize, Bits: QuadBits>(
    unit: &[Vector3<f64>],
    tolerant_facet: impl Fn(Vector3<f64>, f64, Vector3<f64>, Vector3<f64>) -> bool,
) -> f64 {
    let products = triple_products::<M>(unit);
    facets_from_products::<M, Bits>(unit, &products, ORIENTATION_GUARD, tolerant_facet)
}

/// [`nearest_facet`] of `M` wrenches from their triple products, with the
/// orientation guard `guard` (in the wrenches' own units).
#[inline(always)]
fn facets_from_products<const M: usize, Bits: QuadBits>(
    w: &[Vector3<f64>],
    products: &[f64; TRIPLES],
    guard: f64,
    tolerant_facet: impl Fn(Vector3<f64>, f64, Vector3<f64>, Vector3<f64>) -> bool,
) -> f64 {
    let tables = &SUBSETS;
    // Bit q: the orientation of quadruple q is positive / too close to 0 to tell.
    let (mut positive, mut unclear) = (Bits::default(), Bits::default());
    seq!(Q in 0..70 {
        if Q < choose(M, 4) {
            let [bcd, acd, abd, abc] = tables.quad_faces[Q];
            let orientation = (products[bcd] - products[acd]) + (products[abd] - products[abc]);
            positive = positive | Bits::from(orientation > 0.0) << Q;
            unclear = unclear | Bits::from(!(orientation.abs() > guard)) << Q;
        }
    });
    let within = Bits::narrow((1u128 << choose(M, 4)) - 1);
    // Bit t: triple t is a facet by the signs / has an unclear orientation.
    let (mut candidates, mut unsure) = (0u64, 0u64);
    seq!(T in 0..56 {
        if T < choose(M, 3) {
            let mask = Bits::narrow(tables.triple_quads[T]) & within;
            let above = (positive ^ Bits::narrow(tables.triple_flips[T])) & mask;
            candidates |= u64::from(above == Bits::default() || above == mask) << T;
            unsure |= u64::from(unclear & mask != Bits::default()) << T;
        }
    });
    candidates |= unsure;
    let (mut best_h2, mut best_nn2) = (f64::INFINITY, 1.0);
    while candidates != 0 {
        let t = candidates.trailing_zeros() as usize;
        candidates &= candidates - 1;
        let [i, j, k] = tables.triples[t];
        let (normal, h, eij, eik) = facet_plane(w[i], w[j], w[k]);
        if unsure >> t & 1 == 1 && !tolerant_facet(normal, h, eij, eik) {
            continue;
        }
        let (h2, nn2) = (h * h, normal.norm_squared());
        if h2 * best_nn2 < best_h2 * nn2 {
            (best_h2, best_nn2) = (h2, nn2);
        }
    }
    best_h2 / best_nn2
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::test_support::Lcg;

    fn det(a: Vector3<f64>, b: Vector3<f64>, c: Vector3<f64>) -> f64 {
        a.cross(&b).dot(&c)
    }

    /// Small integer points, so that every determinant below is exact.
    fn points(seed: u64) -> Vec<Vector3<f64>> {
        let mut lcg = Lcg::new(seed);
        let mut next = move || ((lcg.next_u64() >> 33) % 41) as f64 - 20.0;
        (0..SMALL_SET)
            .map(|_| Vector3::new(next(), next(), next()))
            .collect()
    }

    #[test]
    fn tables_give_the_triple_products_and_orientations_by_definition() {
        let tables = &SUBSETS;
        for seed in 0..20 {
            let w = points(seed);
            let products = triple_products::<SMALL_SET>(&w);
            for (t, &[a, b, c]) in tables.triples.iter().enumerate() {
                assert!(a < b && b < c);
                assert_eq!(products[t], det(w[a], w[b], w[c]));
            }
            for (p, &[a, b]) in tables.pairs.iter().enumerate() {
                let mut seen = 0;
                for l in (0..SMALL_SET).filter(|&l| l != a && l != b) {
                    let t = (0..TRIPLES)
                        .find(|&t| {
                            let mut s = [a, b, l];
                            s.sort_unstable();
                            tables.triples[t] == s
                        })
                        .unwrap();
                    assert!(tables.pair_triples[p] >> t & 1 == 1);
                    let sign = if tables.pair_flips[p] >> t & 1 == 1 {
                        -1.0
                    } else {
                        1.0
                    };
                    assert_eq!(sign * products[t], det(w[a], w[b], w[l]));
                    seen += 1;
                }
                assert_eq!(tables.pair_triples[p].count_ones(), seen);
            }
            for (t, &[i, j, k]) in tables.triples.iter().enumerate() {
                for x in (0..SMALL_SET).filter(|x| ![i, j, k].contains(x)) {
                    let (q, flip) = insert_into_triple(i, j, k, x);
                    assert!(tables.triple_quads[t] >> q & 1 == 1);
                    assert_eq!(tables.triple_flips[t] >> q & 1 == 1, flip);
                    let [bcd, acd, abd, abc] = tables.quad_faces[q].map(|f| products[f]);
                    let sign = if flip { -1.0 } else { 1.0 };
                    let direct = det(w[j] - w[i], w[k] - w[i], w[x] - w[i]);
                    assert_eq!(sign * ((bcd - acd) + (abd - abc)), direct);
                }
                assert_eq!(tables.triple_quads[t].count_ones() as usize, SMALL_SET - 3);
            }
        }
    }

    #[test]
    fn products_by_torques_are_the_triple_products() {
        // Small integers: both ways of computing are exact.
        for seed in 0..20 {
            let w = points(seed);
            assert_eq!(
                products_by_torques::<SMALL_SET>(&w),
                triple_products::<SMALL_SET>(&w)
            );
        }
        // Any floats: within 1e-15 max|w|^3 of the determinant as the robust crate's
        // adaptive orientation computes it (`det(a, b, c)` is the orientation of
        // `a, b, c` about the origin).
        let mut lcg = Lcg::new(7);
        let mut next = move || (lcg.next_u64() >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        let coord = |v: Vector3<f64>| robust::Coord3D {
            x: v.x,
            y: v.y,
            z: v.z,
        };
        let origin = robust::Coord3D {
            x: 0.0,
            y: 0.0,
            z: 0.0,
        };
        for _ in 0..2000 {
            let scale = 10f64.powf(20.0 * next());
            let w: Vec<_> = (0..SMALL_SET)
                .map(|_| Vector3::new(next(), next(), next() * 1e-3_f64.powf(next())) * scale)
                .collect();
            let largest = w.iter().map(|v| v.norm()).fold(0.0, f64::max);
            let products = products_by_torques::<SMALL_SET>(&w);
            for (t, &[a, b, c]) in SUBSETS.triples.iter().enumerate() {
                let exact = robust::orient3d(coord(w[a]), coord(w[b]), coord(w[c]), origin);
                let error = (products[t] - exact).abs();
                assert!(
                    error <= 1e-15 * largest.powi(3),
                    "triple {t}: {} vs {exact}",
                    products[t]
                );
            }
        }
    }

    #[test]
    fn colexicographic_ranks_put_the_subsets_of_fewer_wrenches_first() {
        let tables = &SUBSETS;
        for m in 4..=SMALL_SET {
            assert!(tables.pairs[..choose(m, 2)].iter().all(|p| p[1] < m));
            assert!(tables.triples[..choose(m, 3)].iter().all(|t| t[2] < m));
            assert!(tables.triples[choose(m, 3)..].iter().all(|t| t[2] >= m));
        }
    }
}
