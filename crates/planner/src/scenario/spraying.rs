//! A spraying job: `mission.coverage.rate_l_ha` (a constant application rate) and `mission.wind`,
//! checked against the vehicle. A rate needs `vehicle.kind = "multirotor"` and an explicit
//! `vehicle.tank_l` (the sorties end when the tank runs dry, so its size must be the aircraft's, not
//! a default); wind is only used by a spraying job. Every rejection names its field.
//!
//! `mission.coverage.prescription` (rates by zone, [`super::prescription`]) makes the same job with
//! a rate per zone and `default_rate_l_ha` outside them; it and `rate_l_ha` exclude each other.

use super::checks::Errors;
use super::coverage::CoverageSpec;
use super::place::Place;
use super::vehicle::Pump;
use super::{MissionDto, VehicleDto};
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use uavplan_core::coverage::prescription::Prescription;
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
#[derive(Clone, Debug, PartialEq)]
pub struct Spraying {
    /// Application rate (L/ha): the constant rate, or a prescription's largest (the reference its
    /// other rates are measured against).
    pub rate_l_ha: f64,
    /// Line spacing `swath_width_m × (1 − overlap)` (m): the swath the flow is computed with.
    pub spacing_m: f64,
    /// Speed along the spray lines and turns (m/s): the fastest within `max_flow_l_min` and
    /// `max_spray_speed_mps` at `rate_l_ha` (with a prescription: the turns' speed, and the spray
    /// speed where the rate is the largest).
    pub speed_mps: f64,
    /// The rates by zone (`mission.coverage.prescription`), None for a constant rate.
    pub prescription: Option<Arc<Prescription>>,
    /// The wind (calm without `mission.wind`).
    pub wind: Wind,
    /// The aircraft.
    pub vehicle: Multirotor,
    /// The pump's ArduPilot servo output (`vehicle.pump`), None when not given.
    pub pump: Option<Pump>,
}

impl Spraying {
    /// The job at `rate_l_ha` (the constant rate, or `prescription`'s largest) over lines
    /// `spacing_m` apart, in `wind`, flown by `vehicle` (its speed follows from them).
    pub fn new(
        rate_l_ha: f64,
        prescription: Option<Arc<Prescription>>,
        spacing_m: f64,
        wind: Wind,
        vehicle: Multirotor,
    ) -> Self {
        let v = &vehicle;
        let speed_mps = spraying::spray_speed_mps(
            rate_l_ha,
            spacing_m,
            v.max_flow_l_min,
            v.max_spray_speed_mps,
        );
        Spraying {
            rate_l_ha,
            spacing_m,
            speed_mps,
            prescription,
            wind,
            vehicle,
            pump: None,
        }
    }

    /// The same job with the pump's ArduPilot servo output `pump` (`vehicle.pump`).
    pub fn with_pump(self, pump: Option<Pump>) -> Self {
        Self { pump, ..self }
    }
    /// Pump flow on the spray lines (L/min).
    pub fn flow_l_min(&self) -> f64 {
        spraying::flow_l_min(self.rate_l_ha, self.spacing_m, self.speed_mps)
    }
    /// Litres sprayed over `length_m` of spray line.
    pub fn liquid_l(&self, length_m: f64) -> f64 {
        spraying::liquid_l(self.rate_l_ha, self.spacing_m, length_m)
    }
    /// The rate at the local point `p` (L/ha).
    pub fn rate_at(&self, p: [f64; 2]) -> f64 {
        match &self.prescription {
            None => self.rate_l_ha,
            Some(rx) => rx.rate_at(p).1,
        }
    }
    /// The spray speed at `rate_l_ha` (m/s).
    pub fn speed_at(&self, rate_l_ha: f64) -> f64 {
        let v = &self.vehicle;
        spraying::spray_speed_mps(
            rate_l_ha,
            self.spacing_m,
            v.max_flow_l_min,
            v.max_spray_speed_mps,
        )
    }
}

/// `rate_l_ha` or the prescription, as given.
enum Given<'a> {
    Rate(f64),
    Map(&'a serde_json::Value, f64),
}

impl Given<'_> {
    fn name(&self) -> &'static str {
        match self {
            Given::Rate(_) => "mission.coverage.rate_l_ha",
            Given::Map(..) => "mission.coverage.prescription",
        }
    }
}

/// What the coverage gives (None without a rate); both → refused at both.
fn given<'a>(mission: &'a MissionDto, errs: &mut Errors) -> Option<Given<'a>> {
    let c = mission.coverage.as_ref()?;
    let p = "#/mission/coverage";
    if c.prescription.is_none() {
        if let Some(d) = c.default_rate_l_ha {
            errs.push(format!("{p}/default_rate_l_ha"), format!("default_rate_l_ha = {d} is the rate outside a prescription's features: give mission.coverage.prescription"));
        }
    }
    match (c.rate_l_ha, c.prescription.as_ref()) {
        (Some(_), Some(_)) => {
            for f in ["rate_l_ha", "prescription"] {
                errs.push(format!("{p}/{f}"), "give either mission.coverage.rate_l_ha (a constant rate) or mission.coverage.prescription (rates by zone), not both");
            }
            None
        }
        (Some(r), None) => Some(Given::Rate(r)),
        (None, Some(m)) => Some(Given::Map(m, c.default_rate_l_ha.unwrap_or(0.0))),
        (None, None) => None,
    }
}

/// The prescription `m` with `default` outside its features; None with the problems recorded.
fn prescription(
    m: &serde_json::Value,
    default: f64,
    place: Option<&Place>,
    errs: &mut Errors,
) -> Option<Prescription> {
    let ptr = "#/mission/coverage/default_rate_l_ha";
    let ok = errs.finite_in(ptr, default, 0.0, RATE_L_HA.1, "default_rate_l_ha");
    let zones = super::prescription::parse(m, place?, errs)?;
    let rx = Prescription {
        zones,
        default_rate_l_ha: default,
    };
    if ok && rx.max_rate_l_ha() <= 0.0 {
        errs.push(
            "#/mission/coverage/prescription",
            "every rate of the prescription and default_rate_l_ha are 0: the job sprays nothing",
        );
        return None;
    }
    ok.then_some(rx)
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
    (dto, vehicle): (Option<&VehicleDto>, &Vehicle),
    cov: Option<&CoverageSpec>,
    place: Option<&Place>,
    errs: &mut Errors,
) -> Option<Spraying> {
    let given = given(mission, errs);
    let wind = mission.wind.map(|w| parse_wind(&w, errs));
    if wind.is_some() && given.is_none() {
        errs.push(
            "#/mission/wind",
            "mission.wind is used by spraying jobs only: give mission.coverage.rate_l_ha or a prescription (with vehicle.kind = \"multirotor\")",
        );
    }
    let multirotor = matches!(vehicle, Vehicle::Multirotor(_));
    let pump = dto.filter(|_| multirotor).and_then(|d| d.pump(errs));
    if multirotor && dto.is_some_and(|d| d.pump.is_some()) && given.is_none() {
        errs.push(
            "#/vehicle/pump",
            "vehicle.pump is used by spraying jobs only: give mission.coverage.rate_l_ha or a prescription",
        );
    }
    let given = given?;
    let name = given.name();
    let (rate, rx) = match given {
        Given::Rate(rate) => {
            let ptr = "#/mission/coverage/rate_l_ha";
            let ok = errs.finite_in(ptr, rate, RATE_L_HA.0, RATE_L_HA.1, "rate_l_ha");
            (ok.then_some(rate), None)
        }
        Given::Map(m, default) => {
            let rx = prescription(m, default, place, errs);
            (rx.as_ref().map(Prescription::max_rate_l_ha), rx)
        }
    };
    let Vehicle::Multirotor(v) = vehicle else {
        errs.push(
            "#/vehicle/kind",
            format!("{name} needs vehicle.kind = \"multirotor\" (docs/energy.md)"),
        );
        return None;
    };
    if dto.and_then(|d| d.tank_l).is_none() {
        errs.push(
            "#/vehicle/tank_l",
            format!("{name} needs the aircraft's tank size: give vehicle.tank_l (L)"),
        );
    }
    let c = cov?;
    let spacing_m = c.params.swath_width_m * (1.0 - c.params.overlap);
    let rx = rx.map(Arc::new);
    Some(Spraying::new(rate?, rx, spacing_m, wind.unwrap_or(Wind::CALM), *v).with_pump(pump))
}
