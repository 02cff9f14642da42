//! The error accumulator every parse function writes into: each problem names its field with a JSON
//! pointer, and problems that are configured limits (not plain invalid values) mark the rejection
//! as `limit_exceeded`.

use uavplan_core::invalid::FieldError;

/// Problems found so far.
#[derive(Debug, Default)]
pub(crate) struct Errors {
    pub(crate) list: Vec<FieldError>,
    pub(crate) limit_exceeded: bool,
}

impl Errors {
    /// An invalid value.
    pub(crate) fn push(&mut self, pointer: impl Into<String>, detail: impl Into<String>) {
        self.list.push(FieldError::new(pointer, detail));
    }

    /// A value beyond a configured limit.
    pub(crate) fn limit(&mut self, pointer: impl Into<String>, detail: impl Into<String>) {
        self.limit_exceeded = true;
        self.push(pointer, detail);
    }

    /// How many problems there are (to tell whether a parse step added any).
    pub(crate) fn len(&self) -> usize {
        self.list.len()
    }

    /// Checks that `v` is finite and in `[lo, hi]`.
    pub(crate) fn finite_in(&mut self, ptr: &str, v: f64, lo: f64, hi: f64, what: &str) -> bool {
        let ok = v.is_finite() && v >= lo && v <= hi;
        if !ok {
            self.push(ptr, format!("{what} = {v} must be between {lo} and {hi}"));
        }
        ok
    }

    /// A count with a default: below `lo` is invalid; above `hi` breaks the limit `limit_name`
    /// (a plain range when the name is empty).
    pub(crate) fn count(
        &mut self,
        ptr: &str,
        v: Option<u64>,
        default: u64,
        (lo, hi): (u64, u64),
        limit_name: &str,
    ) -> u64 {
        let v = v.unwrap_or(default);
        if v < lo {
            self.push(ptr, format!("{v} is below the minimum {lo}"));
        } else if v > hi && limit_name.is_empty() {
            self.push(ptr, format!("{v} exceeds the limit {hi}"));
        } else if v > hi {
            self.limit(ptr, format!("{v} exceeds the limit {limit_name} = {hi}"));
        }
        v
    }
}
