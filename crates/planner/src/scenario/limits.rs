//! The size limits a request is checked against before any work is queued.

use super::checks::Errors;
use serde::{Deserialize, Serialize};
use uavplan_core::geom::{dist, P3};
use uavplan_core::path::MAX_CONTROL_POINTS;
use utoipa::ToSchema;

/// Size limits checked before any work is queued. The service reads them from its configuration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(default, deny_unknown_fields)]
pub struct Limits {
    /// Largest population.
    pub max_population: u64,
    /// Most iterations.
    pub max_iterations: u64,
    /// Most intermediate control points.
    pub max_control_points: u64,
    /// Largest `population × iterations × dimension`.
    pub max_work: u64,
    /// Most grid nodes (rows × cols).
    pub max_grid_cells: u64,
    /// Most peaks.
    pub max_peaks: u64,
    /// Longest optimizer wall-clock budget (s). The service caps it at its `job_timeout_s`.
    pub max_duration_s: f64,
    /// Most waypoints one optimized leg is sampled into.
    pub max_waypoints: u64,
    /// Most via points (`mission.via`) in a request.
    pub max_via_points: u64,
    /// Most waypoints in a whole result (every leg, transit and sortie). A request whose straight
    /// legs alone need more is refused; a job whose result has more fails before it is stored.
    pub max_result_waypoints: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_population: 1000,
            max_iterations: 20_000,
            max_control_points: MAX_CONTROL_POINTS as u64,
            max_work: 200_000_000,
            max_grid_cells: 4_000_000,
            max_peaks: 1000,
            max_duration_s: 600.0,
            max_waypoints: 20_000,
            max_via_points: 100,
            max_result_waypoints: 100_000,
        }
    }
}

impl Limits {
    /// Refuses more via points than `max_via_points` (so no leg of them is parsed or planned).
    pub(crate) fn check_via_count(&self, n: usize, errs: &mut Errors) -> bool {
        if n as u64 <= self.max_via_points {
            return true;
        }
        errs.limit(
            "#/mission/via",
            format!(
                "{n} via points exceed the limit max_via_points = {}",
                self.max_via_points
            ),
        );
        false
    }

    /// Refuses a request whose result must exceed `max_result_waypoints`: each straight leg through
    /// `points` (start, via points, goal) sampled every `spacing_m`, as the pipeline samples a leg
    /// (at most `max_waypoints` each). A flown leg is never shorter than its straight line, so this
    /// only refuses what would certainly be too large.
    pub(crate) fn check_result_size(&self, points: &[P3], spacing_m: f64, errs: &mut Errors) {
        let per_leg = |w: &[P3]| {
            let n = (dist(&w[0], &w[1]) / spacing_m).ceil() + 1.0;
            n.clamp(2.0, self.max_waypoints.max(2) as f64) as u64
        };
        let legs: u64 = points.windows(2).map(per_leg).sum();
        let joined = legs.saturating_sub(points.len().saturating_sub(2) as u64);
        if joined > self.max_result_waypoints {
            errs.limit(
                "#/planner/waypoint_spacing_m",
                format!(
                    "at waypoint_spacing_m = {spacing_m} the straight legs through the via points alone need {joined} waypoints, more than the limit max_result_waypoints = {}: give a larger planner.waypoint_spacing_m or fewer via points",
                    self.max_result_waypoints
                ),
            );
        }
    }
}
