//! Ctrl-C during long runs: the core runs on a helper thread while this one checks Python's signals.

use crate::error::IntoPyResult;
use pyo3::prelude::*;

/// Runs `work` on a helper thread with the GIL released, checking for Python signals
/// (Ctrl-C) every 20 ms; on a signal it sets the cancellation flag, waits for the
/// work to stop (it checks the flag once per GA generation) and returns the signal's
/// exception.
pub fn run_interruptible<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&std::sync::atomic::AtomicBool) -> fcgrasp::Result<T> + Send,
{
    use std::sync::atomic::{AtomicBool, Ordering};
    use std::sync::mpsc::{channel, RecvTimeoutError};
    use std::time::Duration;
    // A Ctrl-C pressed while the inputs were converted (with the GIL held) is raised
    // here, before any work starts.
    py.check_signals()?;
    let cancel = AtomicBool::new(false);
    let (sender, receiver) = channel();
    std::thread::scope(|scope| {
        let cancel = &cancel;
        scope.spawn(move || {
            // A panic in the core must not cross into Python: catch it here, and the
            // dropped sender reports it below as a disconnection.
            if let Ok(outcome) =
                std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(cancel)))
            {
                // The receiver outlives this thread; a failed send cannot happen.
                let _ = sender.send(outcome);
            }
        });
        let mut interrupted: Option<PyErr> = None;
        let mut receiver = receiver;
        loop {
            // The receiver moves into the GIL-free wait and back (it is Send, not Sync).
            let (received, back) = py.detach(move || {
                let received = receiver.recv_timeout(Duration::from_millis(20));
                (received, receiver)
            });
            receiver = back;
            match received {
                Ok(outcome) => {
                    return match interrupted {
                        Some(err) => Err(err),
                        None => outcome.py(py),
                    };
                }
                Err(RecvTimeoutError::Timeout) => {
                    if interrupted.is_none() {
                        if let Err(err) = py.check_signals() {
                            cancel.store(true, Ordering::Relaxed);
                            interrupted = Some(err);
                        }
                    }
                }
                Err(RecvTimeoutError::Disconnected) => {
                    return Err(pyo3::exceptions::PyRuntimeError::new_err(
                        "fcgrasp: the computation stopped unexpectedly",
                    ));
                }
            }
        }
    })
}
