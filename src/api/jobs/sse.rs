//! Event ids of a job's Server-Sent Events, derived from the job's change sequence numbers alone, so
//! that any process that can read the job's state (this one, a restarted one, another replica) gives
//! the same event the same id.
//!
//! A job's state has a sequence number `seq` that grows with every change, and remembers the `seq`
//! of the change that set its status (`status_seq`) and its progress (`progress_seq`). A stream can
//! send at most three events about one state: the latest `progress`, the current `status` and, once
//! terminal, `result`/`error`. Their ids are `4·seq + k` with k = 1, 2, 3 in that order, so
//! - ids strictly increase along a job's life: a later change has a larger `seq`;
//! - when the last progress and the terminal status come with the same change, the progress is
//!   sent before the status and the result is last: nothing follows `result`/`error`;
//! - a reconnect with `Last-Event-ID: N` is answered by sending the due events with id > N: it gets
//!   the latest progress and status if they changed after N, and the terminal event, never one it had.

use super::JobStatus;

/// Kinds of events, in the order they are sent for one change.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `progress`: the latest optimizer progress.
    Progress = 1,
    /// `status`: the current status.
    Status = 2,
    /// `result` or `error`: the last event of a stream.
    Terminal = 3,
}

/// The id of the event of kind `k` about the change `seq`.
pub fn event_id(seq: u64, k: Kind) -> u64 {
    seq.saturating_mul(4).saturating_add(k as u64)
}

/// The sequence numbers of a job state that the events depend on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Marks {
    /// Current status.
    pub status: JobStatus,
    /// `seq` of the change that set it.
    pub status_seq: u64,
    /// True once the job has reported progress (iteration > 0).
    pub has_progress: bool,
    /// `seq` of the change that set the current progress.
    pub progress_seq: u64,
}

/// The events this state calls for with an id above `after`, in id order.
pub fn due(m: Marks, after: u64) -> Vec<(u64, Kind)> {
    let mut v = Vec::with_capacity(3);
    if m.has_progress {
        v.push((event_id(m.progress_seq, Kind::Progress), Kind::Progress));
    }
    v.push((event_id(m.status_seq, Kind::Status), Kind::Status));
    if m.status.is_terminal() {
        v.push((event_id(m.status_seq, Kind::Terminal), Kind::Terminal));
    }
    v.retain(|(id, _)| *id > after);
    v.sort_by_key(|(id, _)| *id);
    v
}

/// The id of the terminal event, once the job is terminal (a reconnect at or past it gets 204).
pub fn terminal_id(m: Marks) -> Option<u64> {
    m.status
        .is_terminal()
        .then(|| event_id(m.status_seq, Kind::Terminal))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn marks(status: JobStatus, status_seq: u64, progress_seq: Option<u64>) -> Marks {
        Marks {
            status,
            status_seq,
            has_progress: progress_seq.is_some(),
            progress_seq: progress_seq.unwrap_or(1),
        }
    }

    #[test]
    fn the_final_progress_comes_before_the_terminal_status_and_the_result_is_last() {
        let ids = due(marks(JobStatus::Succeeded, 9, Some(9)), 0);
        let kinds: Vec<Kind> = ids.iter().map(|x| x.1).collect();
        assert_eq!(kinds, [Kind::Progress, Kind::Status, Kind::Terminal]);
        assert!(ids.windows(2).all(|w| w[0].0 < w[1].0), "{ids:?}");
    }

    #[test]
    fn a_resume_gets_only_events_after_its_last_event_id() {
        let m = marks(JobStatus::Succeeded, 9, Some(9));
        let status_id = event_id(9, Kind::Status);
        assert_eq!(due(m, status_id), vec![(status_id + 1, Kind::Terminal)]);
        assert!(due(m, status_id + 1).is_empty());
        assert_eq!(terminal_id(m), Some(status_id + 1));
        // Running: the status changed at 2, progress at 7; a client that saw the status gets progress.
        let r = marks(JobStatus::Running, 2, Some(7));
        assert_eq!(
            due(r, event_id(2, Kind::Status)),
            vec![(event_id(7, Kind::Progress), Kind::Progress)]
        );
        assert_eq!(terminal_id(r), None);
    }

    #[test]
    fn ids_of_a_later_change_are_larger_than_every_id_of_an_earlier_one() {
        for seq in [1u64, 2, 1000, u64::MAX / 8] {
            assert!(event_id(seq, Kind::Terminal) < event_id(seq + 1, Kind::Progress));
        }
    }
}
