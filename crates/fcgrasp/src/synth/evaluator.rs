//! The evaluation of a generation: the contact of a gene, the evaluator and its per-thread buffers, and the generation-time estimate.

use super::limits::{Limits, LIMIT_SLACK};
use super::objective::{approach_penalty, objective_value};
use super::options::{Approach, Objective, SolveSettings};
use super::robust::robust_value;
use crate::approach::{blocked_count, blocked_from_above_count};
use crate::geometry::Polygon;
use crate::grasp::contact::{Contact, VERTEX_TOLERANCE};
use crate::grasp::wrench::{cones_per_contact, ArcRow, WrenchFrame};
use nalgebra::Vector3;
use std::time::{Duration, Instant};

/// The contact for a gene: the boundary point at perimeter coordinate `s`, nudged off
/// a vertex when it lands within `1e-6` of an edge length of one.
///
/// # Example
/// ```
/// use fcgrasp::{synth::contact_for_gene, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let c = contact_for_gene(&square, 0.25);
/// assert_eq!(c.edge, 1);
/// assert!(c.t > 0.0 && c.t < 1e-5);
/// ```
pub fn contact_for_gene(polygon: &Polygon, s: f64) -> Contact {
    contact_for_gene_within(polygon, s, 0.0)
}

/// The contact for a gene in a run with edge margin `edge_margin`: as
/// [`contact_for_gene`], and on an edge longer than twice the margin a point nearer
/// an end than the margin is held on the margin (a hair inside it, so that it clears
/// the margin by [`LIMIT_SLACK`](super::LIMIT_SLACK) however it is measured). On a
/// shorter edge the point stays where it is (and the run penalises it).
///
/// # Example
/// ```
/// use fcgrasp::{synth::contact_for_gene_within, Polygon};
/// let square = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap();
/// let c = contact_for_gene_within(&square, 0.01, 0.1); // 0.04 from the corner
/// assert_eq!(c.edge, 0);
/// assert!(c.t >= 0.1 && c.t < 0.1 + 1e-8);
/// assert_eq!(contact_for_gene_within(&square, 0.1, 0.1).t, 0.4);
/// ```
pub fn contact_for_gene_within(polygon: &Polygon, s: f64, edge_margin: f64) -> Contact {
    let (edge, t) = locate_gene(polygon, s, edge_margin);
    Contact {
        edge,
        t,
        s: polygon.perimeter_coordinate(edge, t),
        point: polygon.point_on_edge(edge, t),
        normal: polygon.inward_normal(edge),
        tangent: polygon.edge_direction(edge),
    }
}

/// The edge and parameter of gene `s` (see [`contact_for_gene_within`]).
#[inline]
fn locate_gene(polygon: &Polygon, s: f64, edge_margin: f64) -> (usize, f64) {
    let (edge, t) = polygon.locate(s);
    let lowest = lowest_parameter(polygon, edge, edge_margin);
    (edge, t.clamp(lowest, 1.0 - lowest))
}

/// The least parameter `t` (and `1 - t` the largest) of a gene's contact on `edge`
/// with edge margin `edge_margin` (see [`contact_for_gene_within`]).
#[inline]
fn lowest_parameter(polygon: &Polygon, edge: usize, edge_margin: f64) -> f64 {
    let mut lowest = 1e3 * VERTEX_TOLERANCE;
    if edge_margin > 0.0 {
        let held = edge_margin * (1.0 + 4.0 * LIMIT_SLACK) / polygon.edge_length(edge);
        if held < 0.5 {
            lowest = lowest.max(held);
        }
    }
    lowest
}

/// What a gene's contact needs of its edge, gathered once per run so that it reads
/// one row.
#[derive(Debug, Clone, Copy)]
struct EdgeRow {
    /// The edge's arc and friction cone.
    arc_row: ArcRow,
    /// The least parameter of a gene's contact ([`lowest_parameter`]).
    lowest: f64,
    /// Whether every contact of a gene on this edge clears the edge margin
    /// ([`Limits::clears_margin`]), so the run need not check it.
    clears_margin: bool,
}

/// Evaluates an objective on genes (shared by the threads of a parallel evaluation).
pub(super) struct Evaluator<'a> {
    polygon: &'a Polygon,
    frame: WrenchFrame,
    options: SolveSettings,
    /// Penalty per blocked finger, 0 without the approach check.
    blocked_penalty: f64,
    /// The spacing and edge-margin limits (both 0: none).
    limits: Limits,
    /// Penalty per unit of [`Limits::shortfall`].
    limit_penalty: f64,
    /// Per edge, what a gene's contact on it needs.
    edges: Vec<EdgeRow>,
    /// Whether every edge's [`EdgeRow::clears_margin`] holds (the run then checks
    /// the spacing alone).
    every_edge_clears_margin: bool,
    /// Forces per contact: 2, or 1 without friction.
    cone: usize,
}

/// One thread's buffers for [`Evaluator::fitness`].
#[derive(Default)]
pub(super) struct Scratch {
    contacts: Vec<Contact>,
    wrenches: Vec<Vector3<f64>>,
    located: Vec<(usize, f64, f64)>,
}

/// Up to this many wrenches (4 fingers with friction) a grasp's are kept on the stack.
const SMALL_GRASP: usize = 8;

/// [`Evaluator::evaluate_each`] places the contacts of this many individuals before
/// it takes their fitness.
const PLACED_TOGETHER: usize = 8;

/// Below this many new individuals a generation is evaluated on one thread.
pub(super) const PARALLEL_EVALUATION_MIN: usize = 16;

/// [`Evaluation::Parallel`](super::Evaluation::Parallel) takes a partner thread only if a generation is estimated
/// to take at least this long. On the 2-core development VM a partner made the
/// default run (3 fingers, about 25 µs a generation) between 3 % slower and 15 %
/// faster for twice the CPU time, 4 fingers 13 % faster, 6 and 8 fingers (120 and
/// 280 µs) about 1.3x faster (`benches/README.md`).
pub(super) const PARALLEL_GENERATION_TIME: Duration = Duration::from_micros(60);

impl<'a> Evaluator<'a> {
    /// The evaluator of `options` on `polygon`, with the limits resolved for it.
    pub(super) fn new(polygon: &'a Polygon, options: SolveSettings, limits: Limits) -> Self {
        let edges = (0..polygon.n_edges())
            .map(|edge| {
                let lowest = lowest_parameter(polygon, edge, limits.edge_margin);
                EdgeRow {
                    arc_row: ArcRow::of(polygon, edge, options.mu),
                    lowest,
                    clears_margin: limits.clears_margin(polygon.edge_length(edge), lowest),
                }
            })
            .collect::<Vec<EdgeRow>>();
        Evaluator {
            every_edge_clears_margin: edges.iter().all(|row| row.clears_margin),
            polygon,
            frame: WrenchFrame::of(polygon),
            options,
            blocked_penalty: approach_penalty(polygon, &options),
            limits,
            limit_penalty: options.limit_penalty(),
            edges,
            cone: cones_per_contact(options.mu),
        }
    }

    /// [`SolveSettings::limit_penalty`] times `shortfall`; exactly 0 for none.
    fn penalty_for(&self, shortfall: f64) -> f64 {
        if shortfall > 0.0 {
            self.limit_penalty * shortfall
        } else {
            0.0
        }
    }

    /// Places the contacts of `genes`: their wrenches into `wrenches` (`cone` per
    /// gene) and, when `located` is not empty, their `(edge, t, s)` into it; returns
    /// the sum of their offsets from the edges' midpoints, `|2t - 1|`. The same
    /// wrenches as `push_primitive_wrenches` of `contact_for_gene_within`, without
    /// building the contacts.
    #[inline(always)]
    fn place(
        &self,
        genes: &[f64],
        wrenches: &mut [Vector3<f64>],
        located: &mut [(usize, f64, f64)],
    ) -> f64 {
        let mut margin = 0.0;
        for (i, (&s, slots)) in genes
            .iter()
            .zip(wrenches.chunks_exact_mut(self.cone))
            .enumerate()
        {
            margin += self.place_gene(s, slots, located.get_mut(i));
        }
        margin
    }

    /// Places the contact of gene `s`: its wrenches into `slots`, its `(edge, t, s)`
    /// into `located` when given; returns its offset from the edge's midpoint,
    /// `|2t - 1|`. As `locate_gene` (`Polygon::locate`), with the edge's arc and the
    /// clamp from the table.
    #[inline(always)]
    fn place_gene(
        &self,
        s: f64,
        slots: &mut [Vector3<f64>],
        located: Option<&mut (usize, f64, f64)>,
    ) -> f64 {
        self.place_on_edge(self.polygon.edge_at(s), slots, located)
    }

    /// [`Evaluator::place_gene`] given the gene's edge and the arc length it stands for
    /// ([`Polygon::edge_at`]).
    #[inline(always)]
    fn place_on_edge(
        &self,
        (edge, arc): (usize, f64),
        slots: &mut [Vector3<f64>],
        located: Option<&mut (usize, f64, f64)>,
    ) -> f64 {
        let row = &self.edges[edge];
        let t = row
            .arc_row
            .parameter(arc)
            .clamp(row.lowest, 1.0 - row.lowest);
        if let Some(slot) = located {
            // As the result reports the contact (`contact_for_gene_within`).
            let (start, length) = row.arc_row.arc;
            *slot = (edge, t, self.polygon.coordinate_on_arc(start, length, t));
        }
        row.arc_row.cone.write_wrenches(&self.frame, t, slots);
        (2.0 * t - 1.0).abs()
    }

    /// Whether a run checks the spacing or the edge margin.
    fn limited(&self) -> bool {
        self.limits.min_spacing > 0.0 || self.limits.edge_margin > 0.0
    }

    /// The fitness of `genes`, on buffers in `scratch`.
    fn fitness(&self, genes: &[f64], scratch: &mut Scratch) -> f64 {
        let Scratch {
            contacts,
            wrenches,
            located,
        } = scratch;
        wrenches.resize(genes.len() * self.cone, Vector3::zeros());
        located.resize(if self.limited() { genes.len() } else { 0 }, (0, 0.0, 0.0));
        let margin = self.place(genes, wrenches, located);
        self.value(genes, wrenches, located, margin, contacts)
    }

    /// The fitness of placed contacts: the objective, plus the penalties for the
    /// limits and for blocked fingers (`contacts`: a buffer for the approach check).
    #[inline(always)]
    fn value(
        &self,
        genes: &[f64],
        wrenches: &[Vector3<f64>],
        located: &[(usize, f64, f64)],
        margin: f64,
        contacts: &mut Vec<Contact>,
    ) -> f64 {
        let polygon = self.polygon;
        let mut value = match self.options.objective {
            Objective::Robust => robust_value(polygon, genes, &self.options, wrenches),
            _ => objective_value(&self.options, wrenches, margin, genes.len()),
        };
        if !located.is_empty() {
            let edges = &self.edges;
            let shortfall = if self.every_edge_clears_margin {
                self.limits.shortfall_with(polygon, located, |_| true)
            } else {
                self.limits
                    .shortfall_with(polygon, located, |edge| edges[edge].clears_margin)
            };
            let penalty = self.penalty_for(shortfall);
            // Added only when there is one: `x + 0.0` is not `x` for x = -0.0.
            if penalty > 0.0 {
                value += penalty;
            }
        }
        if self.blocked_penalty > 0.0 {
            contacts.clear();
            contacts.extend(
                genes
                    .iter()
                    .map(|&s| contact_for_gene_within(polygon, s, self.limits.edge_margin)),
            );
            let finger = &self.options.quality.finger;
            let blocked = if self.options.approach == Approach::Top {
                blocked_from_above_count(polygon, contacts, finger)
            } else {
                blocked_count(polygon, contacts, finger)
            };
            value + self.blocked_penalty * blocked as f64
        } else {
            value
        }
    }

    /// [`Evaluator::place`] of one individual of `K` genes with `C` wrenches a
    /// contact, into fixed slots: the same wrenches, margins and `(edge, t, s)`
    /// (kept when `keep`), with every length known where it is compiled.
    #[inline(always)]
    fn place_fixed<const K: usize, const C: usize>(
        &self,
        edges: &[(usize, f64); K],
        wrenches: &mut [Vector3<f64>; SMALL_GRASP],
        located: &mut [(usize, f64, f64); K],
        keep: bool,
    ) -> f64 {
        let mut margin = 0.0;
        for i in 0..K {
            let slot = if keep { Some(&mut located[i]) } else { None };
            margin += self.place_on_edge(edges[i], &mut wrenches[i * C..(i + 1) * C], slot);
        }
        margin
    }

    /// [`Evaluator::evaluate_here`] of individuals of `K` genes with `C` wrenches a
    /// contact (`K C <= SMALL_GRASP`), [`PLACED_TOGETHER`] at a time: their contacts
    /// are placed first, then their fitness is taken, so that the placements (short,
    /// independent chains of dependent operations) overlap in the processor instead
    /// of each waiting for the sign test before it.
    fn evaluate_each<const K: usize, const C: usize>(
        &self,
        population: &[f64],
        fitness: &mut [f64],
        scratch: &mut Scratch,
    ) {
        // Checked where each case is compiled: its wrenches fit the fixed slots.
        const { assert!(K * C <= SMALL_GRASP) };
        let (individuals, _) = population.as_chunks::<K>();
        // One set of buffers for all: each individual writes every slot it reads.
        let mut wrenches = [[Vector3::zeros(); SMALL_GRASP]; PLACED_TOGETHER];
        let mut located = [[(0, 0.0, 0.0); K]; PLACED_TOGETHER];
        let mut margins = [0.0; PLACED_TOGETHER];
        let mut edges = [[(0, 0.0); K]; PLACED_TOGETHER];
        // The contacts' `(edge, t, s)` are kept only when the run checks a limit.
        let keep = self.limited();
        let kept = if keep { K } else { 0 };
        for (values, block) in fitness
            .chunks_mut(PLACED_TOGETHER)
            .zip(individuals.chunks(PLACED_TOGETHER))
        {
            // Every gene's edge first, then every contact: two loops of independent
            // steps.
            for (genes, edges) in block.iter().zip(&mut edges) {
                for (&s, edge) in genes.iter().zip(edges) {
                    *edge = self.polygon.edge_at(s);
                }
            }
            for (((edges, wrenches), located), margin) in edges
                .iter()
                .zip(&mut wrenches)
                .zip(&mut located)
                .zip(&mut margins)
                .take(block.len())
            {
                *margin = self.place_fixed::<K, C>(edges, wrenches, located, keep);
            }
            for ((((value, genes), wrenches), located), &margin) in values
                .iter_mut()
                .zip(block)
                .zip(&wrenches)
                .zip(&located)
                .zip(&margins)
            {
                *value = self.value(
                    genes,
                    &wrenches[..K * C],
                    &located[..kept],
                    margin,
                    &mut scratch.contacts,
                );
            }
        }
    }

    /// The fitness of each individual of `population` into `fitness`.
    pub(super) fn evaluate_here(
        &self,
        population: &[f64],
        fitness: &mut [f64],
        scratch: &mut Scratch,
    ) {
        match (self.options.fingers, self.cone) {
            (2, 2) => self.evaluate_each::<2, 2>(population, fitness, scratch),
            (3, 2) => self.evaluate_each::<3, 2>(population, fitness, scratch),
            (4, 2) => self.evaluate_each::<4, 2>(population, fitness, scratch),
            (2, 1) => self.evaluate_each::<2, 1>(population, fitness, scratch),
            (3, 1) => self.evaluate_each::<3, 1>(population, fitness, scratch),
            (4, 1) => self.evaluate_each::<4, 1>(population, fitness, scratch),
            (genes, _) => {
                for (value, individual) in fitness.iter_mut().zip(population.chunks(genes)) {
                    *value = self.fitness(individual, scratch);
                }
            }
        }
    }
}

/// The time one generation's evaluation is likely to take, from a few individuals
/// with their fingers spread evenly over the boundary, like the grasps a run settles
/// on (a measurement: it does not touch the search).
pub(super) fn generation_time(
    polygon: &Polygon,
    options: &SolveSettings,
    limits: Limits,
) -> Duration {
    const SAMPLE: usize = 8;
    let evaluator = Evaluator::new(polygon, *options, limits);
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
