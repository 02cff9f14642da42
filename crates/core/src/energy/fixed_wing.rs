//! The paper's aircraft (§3.1.4, Eqs. 14–15): `vehicle.kind = "fixed_wing"`, the default.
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

use super::{Energy, G};

/// The paper's fixed-wing vehicle; [`FixedWing::default`] is its aircraft.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedWing {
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
    /// Vertical speed during take-off and landing (m/s). Default 3.
    pub vertical_speed_mps: f64,
    /// Battery capacity (Wh), optional. With it a coverage mission is split into sorties that each
    /// use at most (1 − [`super::BATTERY_RESERVE`]) of it.
    pub battery_wh: Option<f64>,
}

impl Default for FixedWing {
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

impl FixedWing {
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
        let v = FixedWing::default();
        assert!(
            (v.cruise_power_w() - 3010.40).abs() < 0.05,
            "{}",
            v.cruise_power_w()
        );
    }

    #[test]
    fn the_paper_vehicle_needs_about_twenty_two_kilowatts_to_hover() {
        // (1176 N)^1.5 / sqrt(2·1.39·1.2) = 40328.9 / 1.82647 = 22080.4 W
        let v = FixedWing::default();
        assert!(
            (v.vertical_power_w() - 22080.4).abs() < 0.5,
            "{}",
            v.vertical_power_w()
        );
    }

    #[test]
    fn estimate_adds_cruise_vertical_and_climb_terms() {
        let v = FixedWing::default();
        let e = v.estimate(170.0, 10.0, 30.0, 0.0);
        assert!((e.cruise_time_s - 10.0).abs() < 1e-12);
        assert!((e.vertical_time_s - 10.0).abs() < 1e-12);
        assert!((e.climb_j - 11760.0).abs() < 1e-9);
        assert!((e.total_j - (e.cruise_j + e.vertical_j + e.climb_j)).abs() < 1e-9);
        assert!((e.total_wh * 3600.0 - e.total_j).abs() < 1e-9);
    }
}
