//! `vehicle`: the request's flat vehicle object, parsed into a validated
//! [`uavplan_core::energy::Vehicle`] (a fixed wing or a multirotor). `kind` picks the model; a field
//! of the other kind is refused by name, and every value is checked against its range. Defaults
//! are the core's: [`FixedWing::default`] (the paper's aircraft) and [`Multirotor::default`] (a
//! 40 L class spray multirotor, docs/energy.md).

use super::checks::Errors;
use serde::{Deserialize, Serialize};
use uavplan_core::energy::{FixedWing, Multirotor, Vehicle};
use utoipa::ToSchema;

pub mod pump;
#[cfg(test)]
mod tests;

pub use pump::{Pump, PumpDto};

/// Which energy model the vehicle uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum VehicleKind {
    /// The paper's fixed-wing aircraft (Eqs. 14–15), the default.
    #[default]
    FixedWing,
    /// A spray multirotor: Zeng, Xu & Zhang's rotary-wing power (IEEE TWC 2019, Eq. 12).
    Multirotor,
}

/// The vehicle of the energy model, one flat object for both kinds: the fixed-wing fields, the
/// multirotor fields, and `vertical_speed_mps` and `battery_wh`, which both have. A field of the
/// other kind is a 422 (docs/energy.md).
#[derive(Clone, Debug, Default, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(as = Vehicle)]
pub struct VehicleDto {
    /// `fixed_wing` (default) or `multirotor`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<VehicleKind>,
    /// Fixed wing: mass m (kg). Default 120 (the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// Fixed wing: drag coefficient C_D. Default 0.546 (the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_coefficient: Option<f64>,
    /// Fixed wing: frontal (windbreak) area S (m²). Default 1.2 (the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub frontal_area_m2: Option<f64>,
    /// Fixed wing: air density ρ (kg/m³). Default 1.39 (the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub air_density_kg_m3: Option<f64>,
    /// Fixed wing: width (span) b (m). Default 8.7 (the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub span_m: Option<f64>,
    /// Fixed wing: cruise airspeed v (m/s). Default 17 (the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_mps: Option<f64>,
    /// Fixed wing: rotor disc area s of Eq. 15 (m²). Default 1.2 (the paper's S; it gives no s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotor_area_m2: Option<f64>,
    /// Both kinds: vertical speed of take-off and landing (m/s); a multirotor also climbs and
    /// descends no faster. Default 3.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertical_speed_mps: Option<f64>,
    /// Both kinds: battery capacity (Wh). A coverage mission is split into sorties that each use at
    /// most 80 % of it. Fixed wing: optional, no default (no sorties). Multirotor: default 1560
    /// (30 Ah at 52 V, the Agras T40's battery).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub battery_wh: Option<f64>,
    /// Multirotor: mass without liquid, battery included (kg). Default 50 (Agras T40 sheet).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub empty_mass_kg: Option<f64>,
    /// Multirotor: number of rotors. Default 8 (Agras T40 sheet: four coaxial pairs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotor_count: Option<u64>,
    /// Multirotor: rotor radius (m). Default 0.686 (Agras T40 sheet: 54 in propellers).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotor_radius_m: Option<f64>,
    /// Multirotor: tank volume (L). Default 40 (Agras T40 sheet).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tank_l: Option<f64>,
    /// Multirotor: density of the liquid (kg/L). Default 1.0 (water).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub liquid_density_kg_l: Option<f64>,
    /// Multirotor: transit speed (m/s), the speed of a plan without coverage and of transit legs.
    /// Default 10.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cruise_speed_mps: Option<f64>,
    /// Multirotor: fastest spraying speed (m/s). Default 7 (the sheet's spray width is given at
    /// 7 m/s; spraying speeds are 3–7 m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_spray_speed_mps: Option<f64>,
    /// Multirotor: largest pump flow (L/min). Default 12 (two sprinklers of the class).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_flow_l_min: Option<f64>,
    /// Multirotor: strongest wind it may spray in (m/s). Default 6 (Agras T40 sheet).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_wind_mps: Option<f64>,
    /// Multirotor: time on the ground per refill and battery swap (s), ≥ 0. Default 120 (crews
    /// turn an aircraft around in 1–3 min).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub service_time_s: Option<f64>,
    /// Multirotor: the spray pump's ArduPilot servo output, `{servo, pwm_min, pwm_max}`: a
    /// spraying job's ArduPilot mission files then set the pump's flow per segment with
    /// `MAV_CMD_DO_SET_SERVO` (183) instead of switching `AC_Sprayer`; a prescription with several
    /// rates needs it for `.waypoints` and `firmware=ardupilot` (docs/operators.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pump: Option<PumpDto>,
}

/// Fields only a fixed wing has.
const FIXED_WING_ONLY: [&str; 7] = [
    "mass_kg",
    "drag_coefficient",
    "frontal_area_m2",
    "air_density_kg_m3",
    "span_m",
    "speed_mps",
    "rotor_area_m2",
];

/// Fields only a multirotor has.
const MULTIROTOR_ONLY: [&str; 11] = [
    "empty_mass_kg",
    "rotor_count",
    "rotor_radius_m",
    "tank_l",
    "liquid_density_kg_l",
    "cruise_speed_mps",
    "max_spray_speed_mps",
    "max_flow_l_min",
    "max_wind_mps",
    "service_time_s",
    "pump",
];

/// Most rotors a multirotor may have.
pub const MAX_ROTORS: u64 = 64;

/// Range of every positive real vehicle field (as the fixed-wing fields always had).
const REAL: (f64, f64) = (1e-3, 1e6);
/// Range of `battery_wh`.
const BATTERY: (f64, f64) = (1e-3, 1e7);

impl VehicleDto {
    /// The validated vehicle (problems go to `errs`; the value returned then is not used).
    pub(crate) fn parse(&self, errs: &mut Errors) -> Vehicle {
        let kind = self.kind.unwrap_or_default();
        let (other, name) = match kind {
            VehicleKind::FixedWing => (&MULTIROTOR_ONLY[..], "\"fixed_wing\" (the default)"),
            VehicleKind::Multirotor => (&FIXED_WING_ONLY[..], "\"multirotor\""),
        };
        let given = serde_json::to_value(self).unwrap_or_default();
        for f in other.iter().filter(|f| given.get(**f).is_some()) {
            errs.push(
                format!("#/vehicle/{f}"),
                format!("{f} is not a field of vehicle.kind = {name}; remove it or set vehicle.kind (docs/energy.md lists the fields of each kind)"),
            );
        }
        match kind {
            VehicleKind::FixedWing => Vehicle::FixedWing(self.fixed_wing(errs)),
            VehicleKind::Multirotor => Vehicle::Multirotor(self.multirotor(errs)),
        }
    }

    /// The validated `pump`, None when it is not given or refused (problems go to `errs`).
    pub(crate) fn pump(&self, errs: &mut Errors) -> Option<Pump> {
        self.pump.as_ref().and_then(|p| p.parse(errs))
    }

    fn fixed_wing(&self, errs: &mut Errors) -> FixedWing {
        let d = FixedWing::default();
        let v = FixedWing {
            mass_kg: self.mass_kg.unwrap_or(d.mass_kg),
            drag_coefficient: self.drag_coefficient.unwrap_or(d.drag_coefficient),
            frontal_area_m2: self.frontal_area_m2.unwrap_or(d.frontal_area_m2),
            air_density_kg_m3: self.air_density_kg_m3.unwrap_or(d.air_density_kg_m3),
            span_m: self.span_m.unwrap_or(d.span_m),
            speed_mps: self.speed_mps.unwrap_or(d.speed_mps),
            rotor_area_m2: self.rotor_area_m2.unwrap_or(d.rotor_area_m2),
            vertical_speed_mps: self.vertical_speed_mps.unwrap_or(d.vertical_speed_mps),
            battery_wh: self.battery_wh,
        };
        for (name, x, lo) in [
            ("mass_kg", v.mass_kg, 1e-3),
            ("drag_coefficient", v.drag_coefficient, 0.0),
            ("frontal_area_m2", v.frontal_area_m2, 0.0),
            ("air_density_kg_m3", v.air_density_kg_m3, 1e-3),
            ("span_m", v.span_m, 1e-3),
            ("speed_mps", v.speed_mps, 1e-3),
            ("rotor_area_m2", v.rotor_area_m2, 1e-6),
            ("vertical_speed_mps", v.vertical_speed_mps, 1e-3),
        ] {
            errs.finite_in(&format!("#/vehicle/{name}"), x, lo, REAL.1, name);
        }
        if let Some(b) = v.battery_wh {
            errs.finite_in(
                "#/vehicle/battery_wh",
                b,
                BATTERY.0,
                BATTERY.1,
                "battery_wh",
            );
        }
        v
    }

    fn multirotor(&self, errs: &mut Errors) -> Multirotor {
        let d = Multirotor::default();
        let rotors = errs.count(
            "#/vehicle/rotor_count",
            self.rotor_count,
            u64::from(d.rotor_count),
            (1, MAX_ROTORS),
            "",
        );
        let v = Multirotor {
            empty_mass_kg: self.empty_mass_kg.unwrap_or(d.empty_mass_kg),
            rotor_count: u32::try_from(rotors.min(MAX_ROTORS)).unwrap_or(d.rotor_count),
            rotor_radius_m: self.rotor_radius_m.unwrap_or(d.rotor_radius_m),
            battery_wh: self.battery_wh.unwrap_or(d.battery_wh),
            tank_l: self.tank_l.unwrap_or(d.tank_l),
            liquid_density_kg_l: self.liquid_density_kg_l.unwrap_or(d.liquid_density_kg_l),
            cruise_speed_mps: self.cruise_speed_mps.unwrap_or(d.cruise_speed_mps),
            max_spray_speed_mps: self.max_spray_speed_mps.unwrap_or(d.max_spray_speed_mps),
            max_flow_l_min: self.max_flow_l_min.unwrap_or(d.max_flow_l_min),
            vertical_speed_mps: self.vertical_speed_mps.unwrap_or(d.vertical_speed_mps),
            max_wind_mps: self.max_wind_mps.unwrap_or(d.max_wind_mps),
            service_time_s: self.service_time_s.unwrap_or(d.service_time_s),
            aero: d.aero,
        };
        for (name, x) in [
            ("empty_mass_kg", v.empty_mass_kg),
            ("rotor_radius_m", v.rotor_radius_m),
            ("tank_l", v.tank_l),
            ("liquid_density_kg_l", v.liquid_density_kg_l),
            ("cruise_speed_mps", v.cruise_speed_mps),
            ("max_spray_speed_mps", v.max_spray_speed_mps),
            ("max_flow_l_min", v.max_flow_l_min),
            ("vertical_speed_mps", v.vertical_speed_mps),
            ("max_wind_mps", v.max_wind_mps),
        ] {
            errs.finite_in(&format!("#/vehicle/{name}"), x, REAL.0, REAL.1, name);
        }
        let b = v.battery_wh;
        errs.finite_in(
            "#/vehicle/battery_wh",
            b,
            BATTERY.0,
            BATTERY.1,
            "battery_wh",
        );
        let s = v.service_time_s;
        errs.finite_in(
            "#/vehicle/service_time_s",
            s,
            0.0,
            86_400.0,
            "service_time_s",
        );
        v
    }
}
