//! A spraying job: `mission.coverage.rate_l_ha` (a constant application rate) and `mission.wind`,
//! checked against the vehicle. A rate needs `vehicle.kind = "multirotor"` and an explicit
//! `vehicle.tank_l` (the sorties end when the tank runs dry, so its size must be the aircraft's, not
//! a default); wind is only used by a spraying job. Every rejection names its field.

use super::checks::Errors;
use super::coverage::CoverageSpec;
use super::{MissionDto, VehicleDto};
use serde::{Deserialize, Serialize};
use uavplan_core::energy::{spraying, Multirotor, Vehicle, Wind};
use utoipa::ToSchema;

/// Range of `rate_l_ha` (L/ha): drone rates are 5–30 L/ha; 1000 is beyond any sprayer.
pub const RATE_L_HA: (f64, f64) = (0.01, 1000.0);
/// Largest `mission.wind.speed_mps` accepted (m/s); `vehicle.max_wind_mps` decides what may fly.
pub const MAX_WIND_MPS: f64 = 100.0;

/// `mission.wind`: a constant wind over the field, meteorological (where it blows from).
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct WindDto {
    /// Wind speed (m/s), in [0, 100].
    pub speed_mps: f64,
    /// Where the wind blows from (°, clockwise from north: 0 north, 90 east), in [-360, 360].
    pub from_deg: f64,
}

/// A validated spraying job.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spraying {
    /// Application rate (L/ha).
    pub rate_l_ha: f64,
    /// Line spacing `swath_width_m × (1 − overlap)` (m): the swath the flow is computed with.
    pub spacing_m: f64,
    /// Speed along the spray lines and turns (m/s): the fastest within `max_flow_l_min` and
    /// `max_spray_speed_mps`.
    pub speed_mps: f64,
    /// The wind (calm without `mission.wind`).
    pub wind: Wind,
    /// The aircraft.
    pub vehicle: Multirotor,
}

impl Spraying {
    /// Pump flow on the spray lines (L/min).
    pub fn flow_l_min(&self) -> f64 {
        spraying::flow_l_min(self.rate_l_ha, self.spacing_m, self.speed_mps)
    }
    /// Litres sprayed over `length_m` of spray line.
    pub fn liquid_l(&self, length_m: f64) -> f64 {
        spraying::liquid_l(self.rate_l_ha, self.spacing_m, length_m)
    }
}

fn parse_wind(w: &WindDto, errs: &mut Errors) -> Wind {
    let p = "#/mission/wind";
    errs.finite_in(
        &format!("{p}/speed_mps"),
        w.speed_mps,
        0.0,
        MAX_WIND_MPS,
        "speed_mps",
    );
    errs.finite_in(
        &format!("{p}/from_deg"),
        w.from_deg,
        -360.0,
        360.0,
        "from_deg",
    );
    Wind {
        speed_mps: w.speed_mps,
        from_deg: w.from_deg,
    }
}

/// The spraying job of `mission` with `vehicle` (its request form `dto`), None without a rate;
/// problems go to `errs`.
pub(crate) fn parse(
    mission: &MissionDto,
    dto: Option<&VehicleDto>,
    vehicle: &Vehicle,
    cov: Option<&CoverageSpec>,
    errs: &mut Errors,
) -> Option<Spraying> {
    let rate = mission.coverage.as_ref().and_then(|c| c.rate_l_ha);
    let wind = mission.wind.map(|w| parse_wind(&w, errs));
    if wind.is_some() && rate.is_none() {
        errs.push(
            "#/mission/wind",
            "mission.wind is used by spraying jobs only: give mission.coverage.rate_l_ha (with vehicle.kind = \"multirotor\")",
        );
    }
    let rate = rate?;
    let ptr = "#/mission/coverage/rate_l_ha";
    let ok = errs.finite_in(ptr, rate, RATE_L_HA.0, RATE_L_HA.1, "rate_l_ha");
    let Vehicle::Multirotor(v) = vehicle else {
        errs.push(
            "#/vehicle/kind",
            "mission.coverage.rate_l_ha needs vehicle.kind = \"multirotor\" (docs/energy.md)",
        );
        return None;
    };
    if dto.and_then(|d| d.tank_l).is_none() {
        errs.push(
            "#/vehicle/tank_l",
            "mission.coverage.rate_l_ha needs the aircraft's tank size: give vehicle.tank_l (L)",
        );
    }
    let c = cov?;
    let spacing_m = c.params.swath_width_m * (1.0 - c.params.overlap);
    ok.then(|| Spraying {
        rate_l_ha: rate,
        spacing_m,
        speed_mps: spraying::spray_speed_mps(
            rate,
            spacing_m,
            v.max_flow_l_min,
            v.max_spray_speed_mps,
        ),
        wind: wind.unwrap_or(Wind::CALM),
        vehicle: *v,
    })
}
