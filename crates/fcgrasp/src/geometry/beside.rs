//! The sweep of a large polygon's edges on the calling thread beside the rest of its checks and its build on a helper thread, whichever thread claims the build first running it.

use super::validate;
use super::Polygon;
use nalgebra::Point2;
use std::sync::atomic::{AtomicBool, Ordering as AtomicOrdering};
use std::sync::{Arc, Condvar, Mutex, OnceLock, PoisonError};

/// Polygons of at least this many vertices sweep their edges for touching pairs (the
/// longest check, [`validate::crossings`]) on the calling thread while a helper
/// thread checks the rest and builds the polygon ([`build_helper`]): below it, waking
/// the helper costs about what it saves (measured in benches/README.md).
pub(super) const SWEEP_BESIDE_THE_BUILD: usize = 1000;

/// The build of [`sweep_beside_the_build`], handed to the helper thread: whoever
/// claims it first (the helper when it starts, or the caller once its sweep is done)
/// runs it.
struct HandedBuild {
    claimed: AtomicBool,
    /// The helper's result (or its panic), once it has claimed and run the build:
    /// `None` inside if the vertices were gone (they cannot be: the caller keeps them
    /// while it waits), and the caller builds.
    result: Mutex<Option<std::thread::Result<Option<validate::Staged<Polygon>>>>>,
    finished: Condvar,
}

/// The thread that builds a large polygon beside its sweep: a pool of one thread of
/// its own, so that the caller and it are two threads, no more (a worker of the
/// global pool would wake its siblings, which then contend for the cores); none on a
/// machine of one core, or when the calling thread is a worker of a rayon pool (a
/// batch: its threads have polygons of their own to build).
pub(super) fn build_helper() -> Option<&'static rayon::ThreadPool> {
    static HELPER: OnceLock<Option<rayon::ThreadPool>> = OnceLock::new();
    if rayon::current_thread_index().is_some() {
        return None;
    }
    HELPER
        .get_or_init(|| {
            let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
            if cores < 2 {
                return None;
            }
            rayon::ThreadPoolBuilder::new()
                .num_threads(1)
                .thread_name(|_| "fcgrasp-polygon-build".to_string())
                .build()
                .ok()
        })
        .as_ref()
}

/// [`validate::crossings`] and [`Polygon::frame_and_build`] of `points`, side by side:
/// the sweep on the calling thread, the build on `helper`'s thread when it starts it
/// before the sweep is done, else on the calling thread after the sweep (a thread
/// that has slept can take milliseconds to wake; the caller never waits for one that
/// has not started). The vertices come back for the polygon to keep.
pub(super) fn sweep_beside_the_build(
    points: Vec<Point2<f64>>,
    helper: &rayon::ThreadPool,
) -> (
    Vec<Point2<f64>>,
    validate::Staged<()>,
    validate::Staged<Polygon>,
) {
    let points = Arc::new(points);
    let handed = Arc::new(HandedBuild {
        claimed: AtomicBool::new(false),
        result: Mutex::new(None),
        finished: Condvar::new(),
    });
    {
        // The worker holds the vertices only while it builds, so that the caller can
        // take them back unshared.
        let (weak, handed) = (Arc::downgrade(&points), Arc::clone(&handed));
        helper.spawn(move || {
            if handed.claimed.swap(true, AtomicOrdering::AcqRel) {
                return;
            }
            let built = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                weak.upgrade()
                    .map(|points| Polygon::frame_and_build(&points))
            }));
            *handed.result.lock().unwrap_or_else(PoisonError::into_inner) = Some(built);
            handed.finished.notify_one();
        });
    }
    let crossed = validate::crossings(&points);
    let built = if handed.claimed.swap(true, AtomicOrdering::AcqRel) {
        // A worker is building: wait for it.
        let mut result = handed.result.lock().unwrap_or_else(PoisonError::into_inner);
        let outcome = loop {
            if let Some(outcome) = result.take() {
                break outcome;
            }
            result = handed
                .finished
                .wait(result)
                .unwrap_or_else(PoisonError::into_inner);
        };
        drop(result);
        match outcome {
            Ok(Some(built)) => built,
            Ok(None) => Polygon::frame_and_build(&points),
            Err(panic) => std::panic::resume_unwind(panic),
        }
    } else {
        Polygon::frame_and_build(&points)
    };
    let points = Arc::try_unwrap(points).unwrap_or_else(|shared| shared.to_vec());
    (points, crossed, built)
}
