//! A partner thread that evaluates half of each GA generation while the caller evaluates the other half.
//!
//! A generation of the default run is about 25 µs of work. Waking a sleeping thread
//! (as a thread pool does between jobs) takes tens of microseconds on a virtual
//! machine, so the partner does not sleep while the run lasts: it waits for work by
//! spinning on an epoch counter, and the caller spins for its result. The halves are
//! exchanged by copying (a generation's genes and fitness values are a few hundred
//! numbers) under an uncontended lock, so no unsafe code is needed.
//!
//! The partner only computes values: the search, and so the result, is the same as
//! with one thread.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

/// After spinning this long without news, a waiting thread yields its core between
/// checks (the other thread may have been descheduled).
const SPIN_LIMIT: Duration = Duration::from_micros(200);

/// Partners running in this process now; at most one fewer than the cores.
static ACTIVE: AtomicUsize = AtomicUsize::new(0);

fn spare_cores() -> usize {
    static CORES: OnceLock<usize> = OnceLock::new();
    let cores = *CORES.get_or_init(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    cores.saturating_sub(1)
}

/// Waits until `ready()` holds, or until `limit` has passed (then `false`): spinning
/// at first, then yielding between checks.
fn wait_until(limit: Option<Duration>, mut ready: impl FnMut() -> bool) -> bool {
    let started = Instant::now();
    let mut spins = 0u32;
    while !ready() {
        spins = spins.wrapping_add(1);
        if !spins.is_multiple_of(64) {
            std::hint::spin_loop();
            continue;
        }
        let waited = started.elapsed();
        if limit.is_some_and(|limit| waited > limit) {
            return false;
        }
        if waited < SPIN_LIMIT {
            std::hint::spin_loop();
        } else {
            std::thread::yield_now();
        }
    }
    true
}

/// How much longer than the caller's half the partner may take before the caller
/// gives up on it: the partner is then not running promptly (the cores are shared
/// with other work), and the rest of the run stays on the caller's thread.
const HANDOFF_SLACK: Duration = Duration::from_micros(50);

/// How long the caller waits for a new partner thread to start before its first job.
const STARTUP_LIMIT: Duration = Duration::from_millis(2);

/// One half of a generation: the genes in, the fitness values out.
#[derive(Default)]
struct Job {
    genes: Vec<f64>,
    fitness: Vec<f64>,
}

struct Shared {
    /// Set by the partner thread once it runs.
    started: AtomicBool,
    /// Bumped by the caller when it posts a job, or when the run ends.
    posted: AtomicU64,
    /// The last epoch whose job the partner finished.
    finished: AtomicU64,
    stop: AtomicBool,
    /// The partner's evaluation panicked (the caller then evaluates its halves).
    failed: AtomicBool,
    job: Mutex<Job>,
}

/// Tells the partner to stop when the run ends, however it ends.
struct StopOnDrop<'a>(&'a Shared);

impl Drop for StopOnDrop<'_> {
    fn drop(&mut self) {
        self.0.stop.store(true, Ordering::Release);
        self.0.posted.fetch_add(1, Ordering::Release);
    }
}

/// Runs `body` with an `evaluate(genes, fitness)` that fills `fitness[i]` with the
/// fitness of `genes[i * width..(i + 1) * width]` using `fitness_of`, handing the
/// second half of every call of at least `min_split` individuals to a partner thread.
///
/// Without a spare core (all are taken by other partners, or there is one core), or
/// when no thread can be started, the evaluation stays on the calling thread. If the
/// partner's evaluation panics, the partner stops and the caller evaluates that half
/// and every later one itself (so a panic that does not depend on the thread happens
/// again there, and reaches the caller).
pub(crate) fn with_partner<R>(
    width: usize,
    min_split: usize,
    fitness_of: &(impl Fn(&[f64], &mut [f64]) + Sync),
    body: impl FnOnce(&mut dyn FnMut(&[f64], &mut [f64])) -> R,
) -> R {
    let Some(slot) = Slot::take() else {
        return body(&mut |genes, fitness| fitness_of(genes, fitness));
    };
    let outcome = with_partner_thread(width, min_split, fitness_of, body);
    drop(slot);
    outcome
}

/// [`with_partner`] without the spare-core check (a failed thread spawn still falls
/// back to the calling thread).
fn with_partner_thread<R>(
    width: usize,
    min_split: usize,
    fitness_of: &(impl Fn(&[f64], &mut [f64]) + Sync),
    body: impl FnOnce(&mut dyn FnMut(&[f64], &mut [f64])) -> R,
) -> R {
    if width == 0 {
        return body(&mut |genes, fitness| fitness_of(genes, fitness));
    }
    let shared = Shared {
        started: AtomicBool::new(false),
        posted: AtomicU64::new(0),
        finished: AtomicU64::new(0),
        stop: AtomicBool::new(false),
        failed: AtomicBool::new(false),
        job: Mutex::new(Job::default()),
    };
    let outcome = std::thread::scope(|scope| {
        let shared = &shared;
        let spawned = std::thread::Builder::new().spawn_scoped(scope, move || {
            shared.started.store(true, Ordering::Release);
            let mut seen = 0;
            loop {
                wait_until(None, || shared.posted.load(Ordering::Acquire) != seen);
                seen = shared.posted.load(Ordering::Acquire);
                if shared.stop.load(Ordering::Acquire) {
                    return;
                }
                let evaluated = shared.job.lock().is_ok_and(|mut job| {
                    let Job { genes, fitness } = &mut *job;
                    catch_unwind(AssertUnwindSafe(|| fitness_of(genes, fitness))).is_ok()
                });
                if !evaluated {
                    // The caller evaluates this half and the rest itself.
                    shared.failed.store(true, Ordering::Release);
                }
                shared.finished.store(seen, Ordering::Release);
                if !evaluated {
                    return;
                }
            }
        });
        if spawned.is_err() {
            // No thread to be had: evaluate everything here.
            return body(&mut |genes, fitness| fitness_of(genes, fitness));
        }
        let stop = StopOnDrop(shared);
        // Give the new thread a moment to start (bounded), so that the first
        // hand-over does not count its start-up against it.
        wait_until(Some(STARTUP_LIMIT), || {
            shared.started.load(Ordering::Acquire)
        });
        let mut epoch = 0;
        let mut alone = false;
        let (mut own_genes, mut own_fitness) = (Vec::new(), Vec::new());
        let outcome = body(&mut |genes: &[f64], fitness: &mut [f64]| {
            let count = fitness.len();
            if count < min_split || alone || shared.failed.load(Ordering::Acquire) {
                fitness_of(genes, fitness);
                return;
            }
            // Alternate individuals: the immigrants (cheap to reject, or a long
            // equilibrium search) sit together at the front of a generation, so
            // halves would be uneven.
            let (mine, theirs) = (count.div_ceil(2), count / 2);
            if let Ok(mut job) = shared.job.lock() {
                job.genes.clear();
                for individual in genes.chunks(width).skip(1).step_by(2) {
                    job.genes.extend_from_slice(individual);
                }
                job.fitness.clear();
                job.fitness.resize(theirs, 0.0);
            }
            epoch = shared.posted.fetch_add(1, Ordering::AcqRel) + 1;
            let started = Instant::now();
            own_genes.clear();
            for individual in genes.chunks(width).step_by(2) {
                own_genes.extend_from_slice(individual);
            }
            own_fitness.resize(mine, 0.0);
            fitness_of(&own_genes, &mut own_fitness[..mine]);
            for (value, &own) in fitness.iter_mut().step_by(2).zip(&own_fitness[..mine]) {
                *value = own;
            }
            let limit = started.elapsed() + HANDOFF_SLACK;
            let done = wait_until(Some(limit), || {
                shared.finished.load(Ordering::Acquire) == epoch
            });
            if !done {
                // Let the partner go (it stops after its current job) and carry on alone.
                alone = true;
                shared.stop.store(true, Ordering::Release);
                shared.posted.fetch_add(1, Ordering::Release);
            }
            let copied = done
                && !shared.failed.load(Ordering::Acquire)
                && shared.job.lock().is_ok_and(|job| {
                    for (value, &theirs) in fitness.iter_mut().skip(1).step_by(2).zip(&job.fitness)
                    {
                        *value = theirs;
                    }
                    true
                });
            if !copied {
                for (value, individual) in fitness
                    .iter_mut()
                    .zip(genes.chunks(width))
                    .skip(1)
                    .step_by(2)
                {
                    let mut one = [0.0];
                    fitness_of(individual, &mut one);
                    *value = one[0];
                }
            }
        });
        drop(stop);
        outcome
    });
    outcome
}

/// A partner's place in [`ACTIVE`], given back when dropped (also by a panic).
struct Slot;

impl Slot {
    fn take() -> Option<Slot> {
        if ACTIVE.fetch_add(1, Ordering::AcqRel) < spare_cores() {
            Some(Slot)
        } else {
            ACTIVE.fetch_sub(1, Ordering::AcqRel);
            None
        }
    }
}

impl Drop for Slot {
    fn drop(&mut self) {
        ACTIVE.fetch_sub(1, Ordering::AcqRel);
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn square_all(genes: &[f64], fitness: &mut [f64]) {
        for (f, g) in fitness.iter_mut().zip(genes.chunks(2)) {
            *f = g[0] * g[0] + g[1];
        }
    }

    // The tests call `with_partner_thread`, which always starts a partner thread (the
    // spare-core check would leave them on one thread whenever another test holds
    // the slot), and make the partner's behaviour depend on the thread, not on time.

    #[test]
    fn split_evaluation_fills_every_value_in_order() {
        let caller = std::thread::current().id();
        let on_partner = AtomicUsize::new(0);
        let counted = |genes: &[f64], fitness: &mut [f64]| {
            if std::thread::current().id() != caller {
                on_partner.fetch_add(1, Ordering::Relaxed);
            }
            square_all(genes, fitness);
        };
        let genes: Vec<f64> = (0..2 * 101).map(|i| i as f64).collect();
        let mut expected = vec![0.0; 101];
        square_all(&genes, &mut expected);
        let got = with_partner_thread(2, 4, &counted, |evaluate| {
            let mut all = Vec::new();
            for round in 0..50 {
                let count = [101, 3, 100, 57][round % 4];
                let mut fitness = vec![f64::NAN; count];
                evaluate(&genes[..2 * count], &mut fitness);
                all.push(fitness);
            }
            all
        });
        for fitness in got {
            assert_eq!(fitness, expected[..fitness.len()]);
        }
        // Calls of 3 individuals stay on the caller; the others are shared (unless
        // the partner fell behind once and was let go, which a loaded machine may do).
        assert!(on_partner.load(Ordering::Relaxed) <= 37);
    }

    #[test]
    fn a_slow_partner_is_left_behind() {
        // The partner's first evaluation blocks until the caller has finished all its
        // rounds: the caller must take that half back after the slack, let the
        // partner go and evaluate alone, so the partner evaluates at most once.
        let caller = std::thread::current().id();
        let (on_partner, release) = (AtomicUsize::new(0), AtomicBool::new(false));
        let blocks = |genes: &[f64], fitness: &mut [f64]| {
            if std::thread::current().id() != caller {
                on_partner.fetch_add(1, Ordering::Relaxed);
                wait_until(None, || release.load(Ordering::Acquire));
            }
            square_all(genes, fitness);
        };
        let genes: Vec<f64> = (0..200).map(|i| i as f64).collect();
        let mut expected = vec![0.0; 100];
        square_all(&genes, &mut expected);
        let rounds = with_partner_thread(2, 4, &blocks, |evaluate| {
            let rounds: Vec<Vec<f64>> = (0..20)
                .map(|_| {
                    let mut fitness = vec![0.0; 100];
                    evaluate(&genes, &mut fitness);
                    fitness
                })
                .collect();
            release.store(true, Ordering::Release);
            rounds
        });
        assert!(rounds.iter().all(|fitness| *fitness == expected));
        assert!(on_partner.load(Ordering::Relaxed) <= 1);
    }

    #[test]
    fn a_panicking_partner_does_not_hang_the_caller() {
        // Every evaluation on the partner's thread panics: the partner stops, the
        // caller evaluates everything itself and gets every value right.
        let caller = std::thread::current().id();
        let fails = |genes: &[f64], fitness: &mut [f64]| {
            assert!(std::thread::current().id() == caller, "boom");
            square_all(genes, fitness);
        };
        let genes: Vec<f64> = (0..200).map(|i| i as f64).collect();
        let mut expected = vec![0.0; 100];
        square_all(&genes, &mut expected);
        let rounds = with_partner_thread(2, 4, &fails, |evaluate| {
            (0..10)
                .map(|_| {
                    let mut fitness = vec![0.0; 100];
                    evaluate(&genes, &mut fitness);
                    fitness
                })
                .collect::<Vec<_>>()
        });
        assert!(rounds.iter().all(|fitness| *fitness == expected));
    }

    #[test]
    fn a_panic_that_does_not_depend_on_the_thread_reaches_the_caller() {
        let fails = |genes: &[f64], fitness: &mut [f64]| {
            assert!(genes.iter().all(|&g| g != 7.0), "boom");
            square_all(genes, fitness);
        };
        let genes: Vec<f64> = (0..200).map(|i| i as f64).collect();
        let outcome = std::panic::catch_unwind(|| {
            with_partner_thread(2, 4, &fails, |evaluate| {
                let mut fitness = vec![0.0; 100];
                evaluate(&genes, &mut fitness);
            })
        });
        assert!(outcome.is_err());
    }
}
