//! What a coverage result reports: its segments, the coverage numbers and the sorties.

use super::sorties::Flown;
use crate::scenario::PlanSpec;
use serde::{Deserialize, Serialize};
use uavplan_core::coverage::follow::Lifted;
use uavplan_core::coverage::Layout;
use uavplan_core::energy::BATTERY_RESERVE;
use utoipa::ToSchema;

/// One prescription feature in `coverage.rates`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct RateReport {
    /// The feature's index in `mission.coverage.prescription.features`.
    pub feature: usize,
    /// Its area inside the field minus exclusions (m²).
    pub area_m2: f64,
    /// What the spray segments inside it cover: their horizontal length × line spacing (m²).
    pub sprayed_m2: f64,
    /// Its rate (L/ha).
    pub rate_l_ha: f64,
    /// Litres sprayed inside it: rate × `sprayed_m2` / 10 000.
    pub liquid_l: f64,
}

/// What a range of waypoints is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SegmentKind {
    /// A leg planned by the pipeline at `min_clearance_m` (to or from the field).
    Transit,
    /// The vertical climb or descent between a transit leg and the spray band.
    Approach,
    /// Spraying along a line, inside `agl_m ± agl_tolerance_m`.
    Spray,
    /// Not spraying at band height: between two lines, or along a line over a gap (notch, exclusion).
    Turn,
}

/// A range of waypoints `from..=to` of one kind.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct Segment {
    /// What the range is.
    pub kind: SegmentKind,
    /// Index of its first waypoint.
    pub from: usize,
    /// Index of its last waypoint.
    pub to: usize,
    /// A spraying job's (`rate_l_ha`) horizontal ground speed along it (m/s); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_mps: Option<f64>,
    /// A spraying job's spray segment: the application rate (L/ha); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_l_ha: Option<f64>,
    /// A spraying job's spray segment: the pump flow, rate × line spacing × speed × 0.006 (L/min);
    /// absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub flow_l_min: Option<f64>,
}

impl Segment {
    /// Waypoints `from..=to` of `kind`, without a spraying job's numbers.
    pub fn new(kind: SegmentKind, from: usize, to: usize) -> Self {
        Self {
            kind,
            from,
            to,
            speed_mps: None,
            rate_l_ha: None,
            flow_l_min: None,
        }
    }
}

/// What the coverage part of a mission achieves, measured on the result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct CoverageReport {
    /// Area of the field minus exclusions (m²).
    pub field_area_m2: f64,
    /// Fraction of that area under the spray lines widened by `swath_width_m / 2`.
    pub covered_fraction: f64,
    /// Fraction of it under two swaths or more.
    pub overlap_fraction: f64,
    /// Area of it under no spray band (m²): `field_area_m2 · (1 − covered_fraction)`; beside the
    /// exclusions and zones (no band overlaps them), under a headland, in a corner no line reaches.
    pub unsprayed_m2: f64,
    /// Horizontal length of the spray legs (m).
    pub spray_length_m: f64,
    /// Changes of line.
    pub turns: usize,
    /// Direction of the lines (°, counter-clockwise from east).
    pub angle_deg: f64,
    /// Smallest height above the exact ground along the spray legs (m), as verified.
    pub min_agl_m: f64,
    /// Largest height above the exact ground along the spray legs (m), as verified.
    pub max_agl_m: f64,
    /// A spraying job's litres sprayed (L): rate × line spacing × horizontal spray length; absent
    /// otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub liquid_l: Option<f64>,
    /// A spraying job's operation time (s): the sorties' flight time plus `service_time_s` per
    /// refill and battery swap between two sorties; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub operation_time_s: Option<f64>,
    /// A prescription job's (`mission.coverage.prescription`) numbers per feature, in feature
    /// order; absent otherwise (also with a constant `rate_l_ha`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rates: Option<Vec<RateReport>>,
    /// A mapping survey's (`mission.coverage.camera`) GSD, footprint, spacing, trigger distance
    /// and images; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera: Option<super::survey::CameraReport>,
    /// Why the mission could not be planned or falls short (`covered_fraction < 0.99`), if so.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

/// One sortie of a mission split by `vehicle.battery_wh`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct Sortie {
    /// Index of its first waypoint (the take-off point).
    pub from: usize,
    /// Index of its last waypoint (where it lands).
    pub to: usize,
    /// Where it lands, `[x, y, z]` (the mission's end: `end`, else `start`).
    #[schema(value_type = Vec<f64>)]
    pub returns_to: [f64; 3],
    /// `returns_to` on WGS 84, with the altitude the mission files give it (AMSL: `origin.alt_m + z`,
    /// or a geo-referenced terrain's vertical datum); absent without a geo-reference.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub returns_to_wgs84: Option<GeoPosition>,
    /// Energy it uses by the energy model (Wh).
    pub energy_wh: f64,
    /// Its flight time (s).
    pub flight_time_s: f64,
    /// Horizontal length of its spray legs (m).
    pub spray_length_m: f64,
    /// A spraying job's litres this sortie sprays (L), ≤ `vehicle.tank_l`; absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub liquid_l: Option<f64>,
    /// A spraying job's area under this sortie's spray lines: spray length × line spacing (m²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sprayed_m2: Option<f64>,
    /// A spraying job's: the waypoint (index into `waypoints`) where this sortie resumes the line
    /// the previous one left mid-way, the first point it sprays; null when it starts at the start
    /// of a line; absent without a rate.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "present"
    )]
    #[schema(value_type = Option<usize>, nullable)]
    pub resume_at: Option<Option<usize>>,
    /// A spraying job's all-up mass at take-off: empty + the liquid it carries (kg).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start_mass_kg: Option<f64>,
    /// A spraying job's all-up mass at landing (kg).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub end_mass_kg: Option<f64>,
}

/// `resume_at` given, null or a number: `Some` (absent is `None`, by `default`).
fn present<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Option<Option<usize>>, D::Error> {
    Option::<usize>::deserialize(d).map(Some)
}

/// A position on WGS 84.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct GeoPosition {
    /// Latitude (°).
    pub lat: f64,
    /// Longitude (°).
    pub lon: f64,
    /// Altitude (m above mean sea level, as in the mission files).
    pub alt_m: f64,
}

/// The sorties of a coverage mission flown with `vehicle.battery_wh`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct SortieReport {
    /// Number of sorties.
    pub count: usize,
    /// The battery capacity given (Wh).
    pub battery_wh: f64,
    /// Fraction of it kept in reserve (0.2).
    pub reserve_fraction: f64,
    /// What one sortie may use: `(1 − reserve_fraction) · battery_wh` (Wh).
    pub usable_wh: f64,
    /// Each sortie, in flight order.
    pub list: Vec<Sortie>,
}

pub(super) fn report(spec: &PlanSpec, lay: &Layout, runs: &[Lifted]) -> CoverageReport {
    let holes = spec
        .coverage
        .as_ref()
        .is_some_and(|c| !c.region.holes().is_empty());
    let short = (lay.covered_fraction < 0.99).then(|| {
        if !holes && spec.airspace.zones.is_empty() {
            format!("covered_fraction {:.4} < 0.99: the field is too narrow for the swath, or the headland or a no-fly zone leaves part of it unsprayed", lay.covered_fraction)
        } else {
            format!("covered_fraction {:.4} < 0.99: no spray band may overlap an exclusion or a no-fly zone, so {:.0} m² beside them (or under a headland, or where the field is too narrow for the swath) stay unsprayed", lay.covered_fraction, lay.unsprayed_m2)
        }
    });
    CoverageReport {
        field_area_m2: lay.field_area_m2,
        covered_fraction: lay.covered_fraction,
        overlap_fraction: lay.overlap_fraction,
        unsprayed_m2: lay.unsprayed_m2,
        spray_length_m: lay.spray_length_m,
        turns: lay.turns,
        angle_deg: lay.angle_deg,
        min_agl_m: runs
            .iter()
            .map(|l| l.min_agl_m)
            .fold(f64::INFINITY, f64::min),
        liquid_l: None,
        operation_time_s: None,
        rates: None,
        camera: None,
        max_agl_m: runs
            .iter()
            .map(|l| l.max_agl_m)
            .fold(f64::NEG_INFINITY, f64::max),
        note: short,
    }
}

/// The sortie report of a mission flown with a battery.
pub(super) fn sortie_report(spec: &PlanSpec, flown: &Flown, battery_wh: f64) -> SortieReport {
    let pts = &flown.asm.points;
    let base = spec.mission.goal();
    let base_wgs84 = spec.georef().map(|g| {
        let (lat, lon, alt_m) = g.to_wgs84(base);
        GeoPosition { lat, lon, alt_m }
    });
    let list: Vec<Sortie> = flown
        .sorties
        .iter()
        .map(|&(from, to, e)| Sortie {
            from,
            to,
            returns_to: base,
            returns_to_wgs84: base_wgs84,
            energy_wh: e.total_wh,
            flight_time_s: e.flight_time_s,
            spray_length_m: spray_length(&flown.asm.segments, pts, from, to),
            liquid_l: None,
            sprayed_m2: None,
            resume_at: None,
            start_mass_kg: None,
            end_mass_kg: None,
        })
        .collect();
    SortieReport {
        count: list.len(),
        battery_wh,
        reserve_fraction: BATTERY_RESERVE,
        usable_wh: (1.0 - BATTERY_RESERVE) * battery_wh,
        list,
    }
}

/// The runs of consecutive ranges `(from, to)` (in order): ranges that meet at a waypoint are one
/// run (a survey's imaging runs: the mission files start the trigger once for each).
pub fn runs(ranges: impl IntoIterator<Item = (usize, usize)>) -> Vec<(usize, usize)> {
    let mut out: Vec<(usize, usize)> = Vec::new();
    for (a, b) in ranges {
        match out.last_mut() {
            Some(r) if r.1 == a => r.1 = b,
            _ => out.push((a, b)),
        }
    }
    out
}

/// Horizontal length of the spray segments inside waypoints `from..=to` (m).
pub(super) fn spray_length(segs: &[Segment], pts: &[[f64; 3]], from: usize, to: usize) -> f64 {
    segs.iter()
        .filter(|s| s.kind == SegmentKind::Spray && s.from >= from && s.to <= to)
        .flat_map(|s| pts[s.from..=s.to].windows(2))
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum()
}
