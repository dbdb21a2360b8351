//! The sides of 4 to 6 wrenches' pair planes laid out in one bit field per pair, and the pair-plane test's decision read off them at once.

use super::plane::PlaneTest;
use super::signs::{pair_rank, rank_with, SUBSETS, TRIPLES};

/// Up to this many wrenches (3 fingers with friction) the signs are laid out in
/// [`PairFields`], which fit in a `u64`.
pub(super) const FIELD_SET: usize = 6;

/// The signs of the triple products of `m <= FIELD_SET` wrenches laid out by pair:
/// pair `a < b` of rank `p` owns the `m - 2` bits from `p (m - 2)`, one per other
/// wrench `l` (in increasing order), set when `l` is above the pair's plane
/// (`D(a, b, l) > 0`). The pair separates when its field is all clear or all set.
pub(super) struct PairFields {
    /// For each triple, the bits whose sign is its product's sign (one in the field
    /// of each of its three pairs).
    pub(super) spread: [u64; TRIPLES],
    /// The bits whose sign is minus their triple's (`a < l < b`: `D(a, b, l)` is
    /// `-D(a, l, b)`).
    pub(super) flips: u64,
    /// The lowest bit of each pair's field.
    pub(super) lowest: u64,
}

/// The [`PairFields`] of `m` wrenches (empty for `m` outside `4..=FIELD_SET`).
const fn pair_fields(m: usize) -> PairFields {
    let mut fields = PairFields {
        spread: [0; TRIPLES],
        flips: 0,
        lowest: 0,
    };
    if m < 4 || m > FIELD_SET {
        return fields;
    }
    let width = m - 2;
    let mut b = 1;
    while b < m {
        let mut a = 0;
        while a < b {
            let start = pair_rank(a, b) * width;
            fields.lowest |= 1 << start;
            let (mut l, mut slot) = (0, 0);
            while l < m {
                if l != a && l != b {
                    let t = rank_with(a, b, l);
                    fields.spread[t] |= 1 << (start + slot);
                    if a < l && l < b {
                        fields.flips |= 1 << (start + slot);
                    }
                    slot += 1;
                }
                l += 1;
            }
            a += 1;
        }
        b += 1;
    }
    fields
}

/// [`PairFields`] by number of wrenches.
pub(super) const FIELDS: [PairFields; FIELD_SET + 1] = [
    pair_fields(0),
    pair_fields(1),
    pair_fields(2),
    pair_fields(3),
    pair_fields(4),
    pair_fields(5),
    pair_fields(6),
];

/// For `M <= FIELD_SET` wrenches whose sides are `above` (laid out as
/// [`PairFields`]), the separating pairs, each marked at the lowest bit of its field,
/// and those of them with every other wrench above.
#[inline(always)]
fn separating_fields<const M: usize>(above: u64) -> (u64, u64) {
    let fields = &FIELDS[M];
    let width = M - 2;
    let used = fields.lowest.wrapping_mul((1 << width) - 1);
    let (mut all_set, mut all_clear) = (above, !above & used);
    for shift in 1..width {
        all_set &= above >> shift;
        all_clear &= !above >> shift;
    }
    let all_above = all_set & fields.lowest;
    (all_above | (all_clear & fields.lowest), all_above)
}

/// The decision for `M <= FIELD_SET` wrenches whose sides are `above` (laid out as
/// [`PairFields`]): force closure, or the first separating pair in colexicographic
/// order and the side of the others.
#[inline(always)]
pub(super) fn decision_from_fields<const M: usize>(above: u64) -> PlaneTest {
    let (separated, all_above) = separating_fields::<M>(above);
    if separated == 0 {
        PlaneTest::ForceClosure
    } else {
        let bit = separated.trailing_zeros() as usize;
        let [a, b] = SUBSETS.pairs[bit / (M - 2)];
        let side = if all_above >> bit & 1 == 1 { 1.0 } else { -1.0 };
        PlaneTest::Separated { pair: (a, b), side }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::closure::signs::choose;

    /// The fields of every sign pattern of the triples of `M` wrenches agree with
    /// the pairs' masks of [`SUBSETS`]: the same separating pairs, the same sides.
    fn fields_agree_with_the_pair_masks<const M: usize>() {
        let tables = &SUBSETS;
        let fields = &FIELDS[M];
        let (triples, pairs, width) = (choose(M, 3), choose(M, 2), M - 2);
        // Each field bit belongs to one triple.
        let mut all = 0u64;
        for spread in &fields.spread[..triples] {
            assert_eq!(spread.count_ones(), 3);
            assert_eq!(all & spread, 0);
            all |= spread;
        }
        assert_eq!(all.count_ones() as usize, pairs * width);
        for positive in 0u64..1 << triples {
            let mut above = fields.flips;
            for (t, spread) in fields.spread[..triples].iter().enumerate() {
                if positive >> t & 1 == 1 {
                    above ^= spread;
                }
            }
            let (separated, all_above) = separating_fields::<M>(above);
            for p in 0..pairs {
                let mask = tables.pair_triples[p] & ((1 << triples) - 1);
                let side = (positive ^ tables.pair_flips[p]) & mask;
                let bit = p * width;
                assert_eq!(
                    separated >> bit & 1 == 1,
                    side == 0 || side == mask,
                    "M = {M}, signs {positive:b}, pair {p}"
                );
                assert_eq!(all_above >> bit & 1 == 1, side == mask);
            }
            assert_eq!(separated & !fields.lowest, 0);
        }
    }

    #[test]
    fn pair_fields_separate_as_the_pair_masks_do_for_every_sign_pattern() {
        fields_agree_with_the_pair_masks::<4>();
        fields_agree_with_the_pair_masks::<5>();
        fields_agree_with_the_pair_masks::<6>();
    }
}
