//! The job worker: the only code in the service that runs the planner. It runs on tokio's blocking
//! pool; progress goes to the job record (latest value wins, the solver never blocks).

use super::{Job, JobStatus, Progress};
use crate::optim::Snapshot;
use crate::plan::plan;
use std::sync::atomic::Ordering;
use std::sync::Arc;
use std::time::{Duration, Instant};

/// How often progress wakes subscribers at most (the record itself is updated every iteration).
const NOTIFY_EVERY: Duration = Duration::from_millis(50);

/// Plans `job` to completion, cancellation or failure. Panics in the planner are caught and reported
/// as a failed job.
pub fn run(job: &Job) {
    job.update(|s| s.status = JobStatus::Running);
    tracing::info!("job started");
    let mut last = Instant::now() - NOTIFY_EVERY;
    let mut observer = |snap: &Snapshot<'_>| {
        let p = Progress {
            iteration: snap.iter,
            of: snap.max_iters,
            evaluations: snap.evals,
            best_cost: snap.best_cost.is_finite().then_some(snap.best_cost),
            mean_cost: snap.mean_cost.is_finite().then_some(snap.mean_cost),
            elapsed_ms: snap.elapsed.as_secs_f64() * 1e3,
        };
        if last.elapsed() >= NOTIFY_EVERY || snap.iter == snap.max_iters {
            last = Instant::now();
            job.update(|s| s.progress = p);
        }
    };
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        plan(&job.spec, &mut observer, &job.cancel)
    }));
    match outcome {
        Ok(r) => {
            let cancelled = job.cancel.load(Ordering::SeqCst);
            tracing::info!(
                feasible = r.feasible,
                length_m = r.length_m,
                evaluations = r.evaluations,
                cancelled,
                "job finished"
            );
            job.update(|s| {
                s.progress.iteration = r.iterations;
                s.progress.evaluations = r.evaluations;
                s.progress.best_cost = r.convergence.last().copied().filter(|c| c.is_finite());
                s.status = if cancelled {
                    JobStatus::Cancelled
                } else {
                    JobStatus::Succeeded
                };
                s.result = Some(Arc::new(r));
            });
        }
        Err(_) => {
            tracing::error!("planner panicked");
            job.update(|s| {
                s.status = JobStatus::Failed;
                s.error = Some("internal planner error".into());
            });
        }
    }
}
