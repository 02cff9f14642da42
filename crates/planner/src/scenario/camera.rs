//! `mission.coverage.camera`: a mapping survey. The camera and a target GSD (or `coverage.agl_m`)
//! give the flying height, and with the overlaps the line spacing and the trigger distance
//! ([`uavplan_core::coverage::camera`], QGroundControl's `CameraCalc` formulas). With a camera,
//! `swath_width_m` (the side footprint) and `overlap` (the side overlap) are derived, so giving
//! them as well is refused; so is giving both `gsd_cm` and `agl_m`, or neither.

use super::checks::Errors;
use super::coverage::CoverageDto;
use serde::{Deserialize, Serialize};
use uavplan_core::coverage::camera::{Camera, Survey};
use utoipa::ToSchema;

/// QGroundControl's default front and side overlap (`CameraCalc.FactMetaData.json`: 70 %).
pub const DEFAULT_OVERLAP: f64 = 0.7;
/// Largest overlap accepted.
pub const MAX_OVERLAP: f64 = 0.95;
/// Largest `turnaround_m` (m).
pub const MAX_TURNAROUND_M: f64 = 500.0;

const PTR: &str = "#/mission/coverage/camera";

/// How the camera is mounted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum Orientation {
    /// The image's width across the flight line (the default).
    #[default]
    Landscape,
    /// The image's width along the flight line.
    Portrait,
}

/// `mission.coverage.camera` as sent.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(as = Camera)]
pub struct CameraDto {
    /// Sensor width (mm), in (0, 100].
    pub sensor_width_mm: f64,
    /// Sensor height (mm), in (0, 100].
    pub sensor_height_mm: f64,
    /// Image width (px), 1–100 000.
    pub image_width_px: u64,
    /// Image height (px), 1–100 000.
    pub image_height_px: u64,
    /// Focal length (mm), in (0, 1000].
    pub focal_length_mm: f64,
    /// Target ground sample distance (cm/px), in [0.01, 1000]; or give `coverage.agl_m` instead.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gsd_cm: Option<f64>,
    /// Overlap of consecutive images along a line, in [0, 0.95]; default 0.7 (QGroundControl's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub front_overlap: Option<f64>,
    /// Overlap of neighbouring lines, in [0, 0.95]; default 0.7 (QGroundControl's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub side_overlap: Option<f64>,
    /// `landscape` (default) or `portrait`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orientation: Option<Orientation>,
    /// How far each imaging line is flown on, straight, beyond the field's edge at both ends (m),
    /// in [0, 500]; default 0. QGroundControl's "turnaround distance": the first and last images of
    /// a line are taken on a straight course, and the turns happen outside the field (clipped to
    /// the terrain, shortened where they would enter a no-fly zone).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub turnaround_m: Option<f64>,
}

impl CameraDto {
    /// The camera with every number checked (problems go to `errs`).
    fn camera(&self, errs: &mut Errors) -> Camera {
        for (name, v, hi) in [
            ("sensor_width_mm", self.sensor_width_mm, 100.0),
            ("sensor_height_mm", self.sensor_height_mm, 100.0),
            ("focal_length_mm", self.focal_length_mm, 1000.0),
        ] {
            if !(v.is_finite() && v > 0.0 && v <= hi) {
                errs.push(
                    format!("{PTR}/{name}"),
                    format!("{name} = {v} must be above 0 and at most {hi}"),
                );
            }
        }
        for (name, v) in [
            ("image_width_px", self.image_width_px),
            ("image_height_px", self.image_height_px),
        ] {
            if !(1..=100_000).contains(&v) {
                errs.push(
                    format!("{PTR}/{name}"),
                    format!("{name} = {v} must be between 1 and 100000"),
                );
            }
        }
        Camera {
            sensor_width_mm: self.sensor_width_mm,
            sensor_height_mm: self.sensor_height_mm,
            image_width_px: self.image_width_px as f64,
            image_height_px: self.image_height_px as f64,
            focal_length_mm: self.focal_length_mm,
            landscape: self.orientation.unwrap_or_default() == Orientation::Landscape,
        }
    }

    /// `turnaround_m`, 0 when absent.
    pub fn turnaround(&self) -> f64 {
        self.turnaround_m.unwrap_or(0.0)
    }

    /// The overlaps `(front, side)`, each in [0, 0.95].
    fn overlaps(&self, errs: &mut Errors) -> (f64, f64) {
        let mut get = |name: &str, v: Option<f64>| {
            let v = v.unwrap_or(DEFAULT_OVERLAP);
            errs.finite_in(&format!("{PTR}/{name}"), v, 0.0, MAX_OVERLAP, name);
            v
        };
        (
            get("front_overlap", self.front_overlap),
            get("side_overlap", self.side_overlap),
        )
    }
}

/// The survey of `c` (None without a camera or when refused); every conflict with the coverage's
/// own `swath_width_m`, `overlap` and `agl_m` is named.
pub(crate) fn parse(c: &CoverageDto, errs: &mut Errors) -> Option<Survey> {
    let dto = c.camera.as_ref()?;
    let before = errs.len();
    let derived = "is derived from mission.coverage.camera (the side footprint and side overlap): remove it, or remove the camera";
    if c.swath_width_m.is_some() {
        errs.push(
            "#/mission/coverage/swath_width_m",
            format!("swath_width_m {derived}"),
        );
    }
    if c.overlap.is_some() {
        errs.push("#/mission/coverage/overlap", format!("overlap {derived}"));
    }
    if c.rate_l_ha.is_some() || c.prescription.is_some() {
        errs.push(PTR, "a mapping survey (camera) does not spray: remove rate_l_ha / prescription, or the camera");
    }
    let camera = dto.camera(errs);
    let (front_overlap, side_overlap) = dto.overlaps(errs);
    errs.finite_in(
        &format!("{PTR}/turnaround_m"),
        dto.turnaround(),
        0.0,
        MAX_TURNAROUND_M,
        "turnaround_m",
    );
    let agl_m = match (dto.gsd_cm, c.agl_m) {
        (Some(_), Some(_)) => {
            for p in [format!("{PTR}/gsd_cm"), "#/mission/coverage/agl_m".into()] {
                errs.push(p, "give either camera.gsd_cm (the height is derived) or coverage.agl_m (the GSD is derived), not both");
            }
            return None;
        }
        (None, None) => {
            errs.push(format!("{PTR}/gsd_cm"), "a survey needs camera.gsd_cm (the target GSD, cm/px) or coverage.agl_m (the flying height)");
            return None;
        }
        (None, Some(agl)) => agl,
        (Some(g), None) => {
            errs.finite_in(&format!("{PTR}/gsd_cm"), g, 0.01, 1000.0, "gsd_cm");
            camera.agl_m(g)
        }
    };
    (errs.len() == before).then_some(Survey {
        camera,
        agl_m,
        front_overlap,
        side_overlap,
    })
}

#[cfg(test)]
mod tests;
