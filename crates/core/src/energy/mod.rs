//! Energy models and the flight-energy estimate of a path, one per kind of vehicle
//! (`vehicle.kind`):
//!
//! - [`fixed_wing`]: the paper's aircraft (Eqs. 14–15), the default;
//! - [`rotary`]: a spray multirotor, the rotary-wing forward-flight power of Zeng, Xu & Zhang
//!   (IEEE TWC 2019, Eq. 12) scaled and calibrated to a 40 L class (docs/energy.md);
//! - [`spraying`]: a multirotor's spraying flight (rate, flow-limited speed, the mass draining as
//!   it sprays) and [`wind`] (`mission.wind`).
//!
//! [`Vehicle`] is the validated vehicle of a plan; what the pipeline and the cost need from it
//! (the energy of a waypoint polyline, the take-off and landing, the cruise power and speed) are
//! its methods, the same for both kinds. [`Energy`] is the report of one flight.

pub mod fixed_wing;
pub mod rotary;
pub mod spraying;
pub mod wind;

pub use fixed_wing::FixedWing;
pub use rotary::{Multirotor, RotorAero, SegmentEnergy};
pub use spraying::Edge;
pub use wind::Wind;

use serde::{Deserialize, Serialize};

/// Gravitational acceleration used by the paper (N/kg).
pub const G: f64 = 9.8;

/// Fraction of `battery_wh` kept in reserve (never planned): 20 %, the usual landing reserve of
/// multirotor operations (and a margin for the estimate's wind-free model).
pub const BATTERY_RESERVE: f64 = 0.2;

/// A validated vehicle: the paper's fixed-wing aircraft (the default) or a spray multirotor.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Vehicle {
    /// `vehicle.kind = "fixed_wing"`: Eqs. 14–15.
    FixedWing(FixedWing),
    /// `vehicle.kind = "multirotor"`: Zeng et al.'s Eq. 12 at the take-off mass.
    Multirotor(Multirotor),
}

impl Default for Vehicle {
    fn default() -> Self {
        Vehicle::FixedWing(FixedWing::default())
    }
}

/// Accumulated ascent `Σ max(0, Δz)` of a polyline (m).
pub fn climb_m(pts: &[[f64; 3]]) -> f64 {
    pts.windows(2).map(|w| (w[1][2] - w[0][2]).max(0.0)).sum()
}

impl Vehicle {
    /// Speed along a transit (m/s): `speed_mps` (fixed wing) or `cruise_speed_mps` (multirotor).
    pub fn cruise_speed_mps(&self) -> f64 {
        match self {
            Vehicle::FixedWing(v) => v.speed_mps,
            Vehicle::Multirotor(v) => v.cruise_speed_mps,
        }
    }
    /// Power in level flight at the cruise speed (W); a multirotor's at its take-off mass.
    pub fn cruise_power_w(&self) -> f64 {
        match self {
            Vehicle::FixedWing(v) => v.cruise_power_w(),
            Vehicle::Multirotor(v) => v.power_w(v.cruise_speed_mps, v.takeoff_mass_kg()),
        }
    }
    /// Power during vertical take-off and landing (W): Eq. 15, or a multirotor's hover power at
    /// its take-off mass.
    pub fn vertical_power_w(&self) -> f64 {
        match self {
            Vehicle::FixedWing(v) => v.vertical_power_w(),
            Vehicle::Multirotor(v) => v.hover_power_w(v.takeoff_mass_kg()),
        }
    }
    /// Weight at take-off (N): what the climb work `W·Σ max(0, Δz)` is charged with.
    pub fn weight_n(&self) -> f64 {
        match self {
            Vehicle::FixedWing(v) => v.weight_n(),
            Vehicle::Multirotor(v) => v.takeoff_mass_kg() * G,
        }
    }
    /// Battery capacity (Wh): optional for a fixed wing, always there for a multirotor.
    pub fn battery_wh(&self) -> Option<f64> {
        match self {
            Vehicle::FixedWing(v) => v.battery_wh,
            Vehicle::Multirotor(v) => Some(v.battery_wh),
        }
    }
    /// Energy of the vertical take-off from the ground `start_agl_m` below the first point and
    /// the landing `goal_agl_m` below the last (J).
    pub fn vertical_j(&self, start_agl_m: f64, goal_agl_m: f64) -> f64 {
        match self {
            Vehicle::FixedWing(v) => v.estimate(0.0, 0.0, start_agl_m, goal_agl_m).vertical_j,
            Vehicle::Multirotor(v) => {
                let m = v.takeoff_mass_kg();
                v.takeoff(start_agl_m, m).total_j() + v.landing(goal_agl_m, m).total_j()
            }
        }
    }
    /// The energy of flying the waypoint polyline `pts`, taking off `start_agl_m` below its first
    /// point and landing `goal_agl_m` below its last. A fixed wing cruises at `speed_mps`
    /// ([`FixedWing::estimate`]); a multirotor flies each segment at `cruise_speed_mps` (slower
    /// where the climb or descent rate would exceed `vertical_speed_mps`) at its take-off mass
    /// ([`Multirotor::path_energy`]).
    pub fn path_energy(&self, pts: &[[f64; 3]], start_agl_m: f64, goal_agl_m: f64) -> Energy {
        match self {
            Vehicle::FixedWing(v) => v.estimate(
                crate::geom::polyline_length(pts),
                climb_m(pts),
                start_agl_m,
                goal_agl_m,
            ),
            Vehicle::Multirotor(v) => v.path_energy(
                pts,
                v.cruise_speed_mps,
                v.takeoff_mass_kg(),
                [start_agl_m, goal_agl_m],
            ),
        }
    }
}

/// The energy estimate of one path.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Energy {
    /// Power in level flight at the cruise speed (W); a multirotor's at its take-off mass.
    pub cruise_power_w: f64,
    /// Vertical take-off/landing power (W); a multirotor's hover power at its take-off mass.
    pub vertical_power_w: f64,
    /// Energy of the flight along the polyline, without the climb work (J).
    pub cruise_j: f64,
    /// Take-off + landing energy (J).
    pub vertical_j: f64,
    /// Climb work m·g·Σ max(0, Δz) along the polyline (J).
    pub climb_j: f64,
    /// Sum of the three terms (J).
    pub total_j: f64,
    /// The total in watt-hours.
    pub total_wh: f64,
    /// Time along the polyline (s).
    pub cruise_time_s: f64,
    /// Take-off + landing time (s).
    pub vertical_time_s: f64,
    /// Total flight time (s).
    pub flight_time_s: f64,
}

impl Energy {
    /// The energy of flying `self` and then `other` (powers are the vehicle's, taken from `self`).
    pub fn plus(&self, other: &Energy) -> Energy {
        Energy {
            cruise_j: self.cruise_j + other.cruise_j,
            vertical_j: self.vertical_j + other.vertical_j,
            climb_j: self.climb_j + other.climb_j,
            total_j: self.total_j + other.total_j,
            total_wh: self.total_wh + other.total_wh,
            cruise_time_s: self.cruise_time_s + other.cruise_time_s,
            vertical_time_s: self.vertical_time_s + other.vertical_time_s,
            flight_time_s: self.flight_time_s + other.flight_time_s,
            ..*self
        }
    }
}
