//! Energy model (paper §3.1.4, Eqs. 14–15) and the flight-energy estimate of a path.
//!
//! - Cruise power (Eq. 14): `P = ½·C_D·S·ρ·v³ + W²/(ρ·b²·v)`.
//!   DEVIATION: the paper prints the mass `m` in the induced term; physically it is the weight
//!   `W = m·g` (with `m` a 120 kg aircraft would need 8 W of induced power), so `W = m·g` is used.
//! - Vertical (take-off/landing) power (Eq. 15): `P_v = T^{3/2}/√(2ρs)`, `T = m·g`.
//!   READING: the paper does not define `s`; we take it as the rotor disc area and default it to the
//!   only area the paper gives (S = 1.2 m²). It is a vehicle field.
//! - Estimate: cruise power × length / v, plus vertical power × (start AGL + goal AGL) / v_vertical
//!   (take-off from the ground under the start, landing on the ground under the goal), plus the climb
//!   work `m·g·Σ max(0, Δz)` over the flown polyline, reported as its own term.

use serde::{Deserialize, Serialize};

/// Gravitational acceleration used by the paper (N/kg).
pub const G: f64 = 9.8;

/// Vehicle parameters; [`Vehicle::default`] is the paper's aircraft.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(default, deny_unknown_fields)]
pub struct Vehicle {
    /// Mass m (kg). Paper: 120.
    pub mass_kg: f64,
    /// Drag coefficient C_D. Paper: 0.546.
    pub drag_coefficient: f64,
    /// Frontal (windbreak) area S (m²). Paper: 1.2.
    pub frontal_area_m2: f64,
    /// Air density ρ (kg/m³). Paper: 1.39.
    pub air_density_kg_m3: f64,
    /// Width (span) b (m). Paper: 8.7.
    pub span_m: f64,
    /// Cruise airspeed v (m/s). Paper: 17.
    pub speed_mps: f64,
    /// Rotor disc area s of Eq. 15 (m²). Not given by the paper; default 1.2 (its S).
    pub rotor_area_m2: f64,
    /// Vertical speed during take-off and landing (m/s).
    pub vertical_speed_mps: f64,
    /// Usable battery capacity (Wh), optional. With it a coverage mission is split into sorties
    /// that each use at most (1 − [`BATTERY_RESERVE`]) of it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub battery_wh: Option<f64>,
}

/// Fraction of `battery_wh` kept in reserve (never planned): 20 %, the usual landing reserve of
/// multirotor operations (and a margin for the estimate's wind-free model).
pub const BATTERY_RESERVE: f64 = 0.2;

impl Default for Vehicle {
    fn default() -> Self {
        Self {
            mass_kg: 120.0,
            drag_coefficient: 0.546,
            frontal_area_m2: 1.2,
            air_density_kg_m3: 1.39,
            span_m: 8.7,
            speed_mps: 17.0,
            rotor_area_m2: 1.2,
            vertical_speed_mps: 3.0,
            battery_wh: None,
        }
    }
}

/// The energy estimate of one path.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
pub struct Energy {
    /// Cruise power (W).
    pub cruise_power_w: f64,
    /// Vertical take-off/landing power (W).
    pub vertical_power_w: f64,
    /// Cruise energy (J).
    pub cruise_j: f64,
    /// Take-off + landing energy (J).
    pub vertical_j: f64,
    /// Climb work m·g·Σ max(0, Δz) (J).
    pub climb_j: f64,
    /// Sum of the three terms (J).
    pub total_j: f64,
    /// The total in watt-hours.
    pub total_wh: f64,
    /// Cruise time (s).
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

impl Vehicle {
    /// Weight W = m·g (N).
    pub fn weight_n(&self) -> f64 {
        self.mass_kg * G
    }
    /// Eq. 14 with W = m·g.
    pub fn cruise_power_w(&self) -> f64 {
        let (rho, v) = (self.air_density_kg_m3, self.speed_mps);
        0.5 * self.drag_coefficient * self.frontal_area_m2 * rho * v.powi(3)
            + self.weight_n().powi(2) / (rho * self.span_m.powi(2) * v)
    }
    /// Eq. 15.
    pub fn vertical_power_w(&self) -> f64 {
        self.weight_n().powf(1.5) / (2.0 * self.air_density_kg_m3 * self.rotor_area_m2).sqrt()
    }
    /// Energy of a flight of `length_m` with `climb_m` of accumulated ascent, taking off `start_agl_m`
    /// and landing `goal_agl_m` vertically.
    pub fn estimate(
        &self,
        length_m: f64,
        climb_m: f64,
        start_agl_m: f64,
        goal_agl_m: f64,
    ) -> Energy {
        let (pc, pv) = (self.cruise_power_w(), self.vertical_power_w());
        let cruise_time_s = length_m / self.speed_mps;
        let vertical_time_s =
            (start_agl_m.max(0.0) + goal_agl_m.max(0.0)) / self.vertical_speed_mps;
        let cruise_j = pc * cruise_time_s;
        let vertical_j = pv * vertical_time_s;
        let climb_j = self.weight_n() * climb_m;
        let total_j = cruise_j + vertical_j + climb_j;
        Energy {
            cruise_power_w: pc,
            vertical_power_w: pv,
            cruise_j,
            vertical_j,
            climb_j,
            total_j,
            total_wh: total_j / 3600.0,
            cruise_time_s,
            vertical_time_s,
            flight_time_s: cruise_time_s + vertical_time_s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_vehicle_needs_about_three_kilowatts_in_cruise() {
        // ½·0.546·1.2·1.39·17³ = 2237.19 W parasitic; (120·9.8)²/(1.39·8.7²·17) = 773.21 W induced.
        let v = Vehicle::default();
        assert!(
            (v.cruise_power_w() - 3010.40).abs() < 0.05,
            "{}",
            v.cruise_power_w()
        );
    }

    #[test]
    fn the_paper_vehicle_needs_about_twenty_two_kilowatts_to_hover() {
        // (1176 N)^1.5 / sqrt(2·1.39·1.2) = 40328.9 / 1.82647 = 22080.4 W
        let v = Vehicle::default();
        assert!(
            (v.vertical_power_w() - 22080.4).abs() < 0.5,
            "{}",
            v.vertical_power_w()
        );
    }

    #[test]
    fn estimate_adds_cruise_vertical_and_climb_terms() {
        let v = Vehicle::default();
        let e = v.estimate(170.0, 10.0, 30.0, 0.0);
        assert!((e.cruise_time_s - 10.0).abs() < 1e-12);
        assert!((e.vertical_time_s - 10.0).abs() < 1e-12);
        assert!((e.climb_j - 11760.0).abs() < 1e-9);
        assert!((e.total_j - (e.cruise_j + e.vertical_j + e.climb_j)).abs() < 1e-9);
        assert!((e.total_wh * 3600.0 - e.total_j).abs() < 1e-9);
    }
}
