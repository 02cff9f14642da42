//! The size limits a request is checked against before any work is queued.

use serde::{Deserialize, Serialize};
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
    /// Longest optimizer wall-clock budget (s).
    pub max_duration_s: f64,
    /// Most waypoints in a result.
    pub max_waypoints: u64,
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
        }
    }
}
