//! A mapping survey's report (`coverage.camera`): the GSD at the planned height and over the
//! verified height range of the imaging (`spray`) segments, the footprint, line spacing and
//! trigger distance, and the images the distance trigger takes.

use super::report::{runs, spray_length, CoverageReport, Segment, SegmentKind};
use serde::{Deserialize, Serialize};
use uavplan_core::coverage::camera::Survey;
use utoipa::ToSchema;

/// `coverage.camera` of a mapping survey.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct CameraReport {
    /// GSD at the planned height `agl_m` (cm/px).
    pub gsd_cm: f64,
    /// GSD at the lowest verified height along the imaging segments (cm/px).
    pub gsd_cm_min: f64,
    /// GSD at the highest verified height along them (cm/px).
    pub gsd_cm_max: f64,
    /// One image's ground footprint `[side, front]` at the planned height (m): across and along
    /// the line.
    #[schema(value_type = Vec<f64>)]
    pub footprint_m: [f64; 2],
    /// Distance between neighbouring lines (m): side footprint × (1 − side overlap).
    pub line_spacing_m: f64,
    /// Distance between images along a line (m): front footprint × (1 − front overlap), the
    /// `MAV_CMD_DO_SET_CAM_TRIGG_DIST` of the mission files.
    pub trigger_distance_m: f64,
    /// Images the trigger takes along the imaging runs (imaging segments that meet at their ends
    /// are one run: the files start the trigger once for it): on each, one where it starts and one
    /// per trigger distance of its horizontal length.
    pub images: u64,
}

/// The report of survey `s` flown as `segs` over `pts`, with the verified heights of `c`.
pub(super) fn report(
    s: &Survey,
    c: &CoverageReport,
    segs: &[Segment],
    pts: &[[f64; 3]],
) -> CameraReport {
    // a run of imaging segments meeting at their ends (a corridor's line through its bends) is
    // one trigger run: the files start the trigger once where it starts
    let spray = segs.iter().filter(|g| g.kind == SegmentKind::Spray);
    let runs = runs(spray.map(|g| (g.from, g.to)));
    let images = (runs.iter())
        .map(|&(a, b)| s.images_along(spray_length(segs, pts, a, b)))
        .sum();
    CameraReport {
        gsd_cm: s.gsd_cm(),
        gsd_cm_min: s.camera.gsd_cm(c.min_agl_m),
        gsd_cm_max: s.camera.gsd_cm(c.max_agl_m),
        footprint_m: s.footprint_m(),
        line_spacing_m: s.line_spacing_m(),
        trigger_distance_m: s.trigger_distance_m(),
        images,
    }
}
