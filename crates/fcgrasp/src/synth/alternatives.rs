//! Alternatives to the best grasp: an archive of the best pairwise-distinct grasps a run evaluates, and their record.
//!
//! Two grasps are the **same** when they put their fingers on the same multiset of
//! edges and each contact of one lies within `min_spacing` (arc length) of its
//! counterpart in the other (contacts matched in perimeter order); otherwise they are
//! distinct. After each generation the archive keeps, greedily by fitness, the best
//! grasps of its previous content and the generation's new individuals, skipping any
//! that is the same as a better one kept.

use crate::quality::Analysis;
use crate::record::{field, Column, Field, Kind, Record, Value};

crate::record! {
    /// Another grasp the run found, with its analysis (docs/conventions.md §6).
    #[derive(Debug, Clone, PartialEq)]
    pub struct Alternative {
        /// The objective's value at this grasp, with the run's penalties; lower is better.
        pub fitness: f64,
        /// Full analysis of the grasp (its columns in line).
        pub analysis: Analysis => inline,
    }
}

/// A list of alternatives is one column: a list of records.
impl Column for Vec<Alternative> {
    fn describe(name: &'static str, doc: &'static str, null_means: f64, out: &mut Vec<Field>) {
        out.push(Field {
            nested: Some(<Alternative as Record>::fields),
            ..field(name, Kind::Records, doc, null_means)
        });
    }
    fn push(&self, out: &mut Vec<Value>) {
        out.push(Value::Records(self.iter().map(Record::values).collect()));
    }
}

/// One grasp of the archive.
#[derive(Debug, Clone)]
pub(super) struct Candidate {
    /// Its genes, as evaluated.
    pub genes: Vec<f64>,
    /// Its fitness (NaN counts as infinite).
    pub fitness: f64,
    /// Its contacts' edges and perimeter coordinates, sorted by the coordinate.
    key: Vec<(usize, f64)>,
}

/// The best pairwise-distinct grasps seen so far.
pub(super) struct Archive<'a> {
    locate: &'a dyn Fn(f64) -> (usize, f64),
    /// Two contacts within this fraction of the perimeter match.
    tolerance: f64,
    limit: usize,
    kept: Vec<Candidate>,
}

impl<'a> Archive<'a> {
    /// An archive of at most `limit` grasps; `locate` gives a gene's edge and perimeter
    /// coordinate, `tolerance` is `min_spacing` over the perimeter.
    pub(super) fn new(
        limit: usize,
        tolerance: f64,
        locate: &'a dyn Fn(f64) -> (usize, f64),
    ) -> Self {
        Archive {
            locate,
            tolerance,
            limit,
            kept: Vec::with_capacity(limit),
        }
    }

    fn candidate(&self, genes: &[f64], fitness: f64) -> Candidate {
        let mut key: Vec<(usize, f64)> = genes.iter().map(|&g| (self.locate)(g)).collect();
        key.sort_by(|a, b| a.1.total_cmp(&b.1));
        Candidate {
            genes: genes.to_vec(),
            fitness: if fitness.is_nan() {
                f64::INFINITY
            } else {
                fitness
            },
            key,
        }
    }

    /// Whether `a` and `b` are the same grasp (see the module docs).
    fn same(&self, a: &Candidate, b: &Candidate) -> bool {
        let mut edges_a: Vec<usize> = a.key.iter().map(|k| k.0).collect();
        let mut edges_b: Vec<usize> = b.key.iter().map(|k| k.0).collect();
        edges_a.sort_unstable();
        edges_b.sort_unstable();
        edges_a == edges_b
            && a.key
                .iter()
                .zip(&b.key)
                .all(|(x, y)| super::limits::arc_between(x.1, y.1) <= self.tolerance)
    }

    /// Whether `genes` is the same grasp as one kept.
    pub(super) fn is_known(&self, genes: &[f64]) -> bool {
        let probe = self.candidate(genes, 0.0);
        self.kept.iter().any(|k| self.same(k, &probe))
    }

    /// Offers a generation: `population` holds `fitness.len()` individuals of
    /// `population.len() / fitness.len()` genes each.
    pub(super) fn offer(&mut self, population: &[f64], fitness: &[f64]) {
        if self.limit == 0 || fitness.is_empty() {
            return;
        }
        let genes = population.len() / fitness.len();
        let worst = if self.kept.len() == self.limit {
            self.kept.last().map_or(f64::INFINITY, |c| c.fitness)
        } else {
            f64::INFINITY
        };
        let mut fresh: Vec<Candidate> = population
            .chunks(genes)
            .zip(fitness)
            .filter(|(_, &f)| f < worst)
            .map(|(g, &f)| self.candidate(g, f))
            .collect();
        if fresh.is_empty() {
            return;
        }
        // Kept grasps first, so that among equals the earlier one stays.
        let mut pool = std::mem::take(&mut self.kept);
        pool.append(&mut fresh);
        pool.sort_by(|a, b| a.fitness.total_cmp(&b.fitness));
        for candidate in pool {
            if self.kept.len() == self.limit {
                break;
            }
            if !self.kept.iter().any(|k| self.same(k, &candidate)) {
                self.kept.push(candidate);
            }
        }
    }

    /// The grasps kept, best first.
    pub(super) fn into_kept(self) -> Vec<Candidate> {
        self.kept
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Ten "edges" of length 0.1 on the unit circle of perimeter coordinates.
    fn locate(s: f64) -> (usize, f64) {
        ((s * 10.0).floor() as usize, s)
    }

    #[test]
    fn keeps_the_best_distinct_grasps_best_first() {
        let mut archive = Archive::new(3, 0.01, &locate);
        // Two fingers each; (0.15, 0.55) and (0.152, 0.551) are the same grasp.
        let population = [0.15, 0.55, 0.152, 0.551, 0.25, 0.55, 0.15, 0.59, 0.35, 0.75];
        let fitness = [1.0, 0.5, 2.0, 3.0, 4.0];
        archive.offer(&population, &fitness);
        let kept: Vec<(Vec<f64>, f64)> = archive
            .into_kept()
            .into_iter()
            .map(|c| (c.genes, c.fitness))
            .collect();
        assert_eq!(
            kept,
            vec![
                (vec![0.152, 0.551], 0.5),
                (vec![0.25, 0.55], 2.0),
                // Same edges as the best, but 0.039 apart: distinct.
                (vec![0.15, 0.59], 3.0),
            ]
        );
    }

    #[test]
    fn later_generations_displace_worse_grasps_only() {
        let mut archive = Archive::new(2, 0.0, &locate);
        archive.offer(&[0.1, 0.2, 0.3], &[3.0, 2.0, 1.0]);
        archive.offer(&[0.4, 0.3, 0.5], &[2.5, 1.0, f64::NAN]);
        assert!(archive.is_known(&[0.3]));
        assert!(!archive.is_known(&[0.31]));
        let kept: Vec<f64> = archive.into_kept().iter().map(|c| c.genes[0]).collect();
        // 0.3 twice at fitness 1: one copy; then 0.2.
        assert_eq!(kept, vec![0.3, 0.2]);
    }
}
