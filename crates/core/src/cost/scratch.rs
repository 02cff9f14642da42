//! The buffers of one evaluation of [`super::PathProblem::terms`], kept per thread: zeroing them
//! (≈ 5 kB) on every evaluation cost about 2 % of a plan. An evaluation writes every element of a
//! buffer before reading it, so what an earlier evaluation left there never matters.

use super::tally::{Steps, BLOCK};
use super::terrain;
use crate::path::{Polygon, MAX_CONTROL_POINTS};
use std::cell::RefCell;

/// One evaluation's buffers.
pub(super) struct Scratch {
    /// The decoded control polygon.
    pub polygon: Polygon,
    /// A block of curve samples by coordinate.
    pub block: [[f64; BLOCK]; 3],
    pub steps: Steps,
    pub located: terrain::Scratch,
}

thread_local! {
    static SCRATCH: RefCell<Scratch> = const {
        RefCell::new(Scratch {
            polygon: [[0.0; 3]; MAX_CONTROL_POINTS + 2],
            block: [[0.0; BLOCK]; 3],
            steps: Steps::new(),
            located: terrain::Scratch::new(),
        })
    };
}

/// Runs `f` on this thread's buffers (evaluations do not nest).
pub(super) fn with<R>(f: impl FnOnce(&mut Scratch) -> R) -> R {
    SCRATCH.with_borrow_mut(f)
}
