//! A spray multirotor (`vehicle.kind = "multirotor"`): the rotary-wing forward-flight power of
//! Zeng, Xu & Zhang, "Energy Minimization for Wireless Communication With Rotary-Wing UAV"
//! (IEEE TWC 2019, Eq. 12), at air speed V and all-up mass m:
//!
//! `P(V, m) = P0 (1 + 3V²/U²) + Pi(m) (√(1 + V⁴/(4 v0⁴)) − V²/(2 v0²))^½ + ½ d0 ρ s A V³`
//!
//! with `P0 = δ/8 · ρ s A U³` (blade profile; `U = ΩR`, the tip speed), `Pi(m) = (1 + k) W^{3/2} /
//! √(2ρA)` (induced, in hover), `v0 = √(W / (2ρA))`, `W = m·g` and `A` the total disc area
//! (`rotor_count · π R²`). The induced term is evaluated as `(1 / (√(1 + x²) + x))^½`, `x = V²/(2
//! v0²)`, the same value without the cancellation at high speed.
//!
//! Climb costs `m·g·Δz` on top; a descent costs the segment's power and returns nothing. Take-off
//! and landing are vertical at `vertical_speed_mps`, at hover power (plus the lift work going up).
//!
//! The coefficients ([`RotorAero`]) keep the paper's dimensionless values and tip speed (so Ω =
//! U/R scales with the rotor) except `k` and `d0`: `k` is calibrated so that the hover time on the
//! battery matches the DJI Agras T40 sheet (18 min at 50 kg, 7 min at 90 kg; the model gives
//! 15.6 and 7.9 min), and `d0` gives the spray class's larger fuselage. docs/energy.md has the
//! sheet, the numbers and the calibration.

use super::{Energy, G};
use crate::geom::dist;

/// The coefficients of Eq. 12 that are not vehicle fields. [`RotorAero::default`] is calibrated
/// for a 40 L class spray multirotor (docs/energy.md).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotorAero {
    /// Profile drag coefficient δ. Zeng et al.: 0.012.
    pub profile_drag: f64,
    /// Rotor solidity s (blade area / disc area). Zeng et al.: 0.05.
    pub solidity: f64,
    /// Blade tip speed U = ΩR (m/s). Zeng et al.: 120 (Ω = 300 rad/s, R = 0.4 m); kept, so the
    /// rotor speed is Ω = U/R (175 rad/s, 1670 rpm for the default 0.686 m rotors).
    pub tip_speed_mps: f64,
    /// Incremental correction k of the induced power. Zeng et al.: 0.1; calibrated here: 1.05
    /// (it also carries the coaxial pairs' interference and the motor and propeller losses
    /// between the battery and the air).
    pub induced_correction: f64,
    /// Fuselage drag ratio d0 = S_FP / (s·A). Zeng et al.: 0.6; here 1.2, an equivalent flat plate
    /// of 0.71 m² with the default rotors.
    pub fuselage_drag_ratio: f64,
    /// Air density ρ (kg/m³). Zeng et al. and the sheet's sea level: 1.225.
    pub air_density_kg_m3: f64,
}

impl Default for RotorAero {
    fn default() -> Self {
        Self {
            profile_drag: 0.012,
            solidity: 0.05,
            tip_speed_mps: 120.0,
            induced_correction: 1.05,
            fuselage_drag_ratio: 1.2,
            air_density_kg_m3: 1.225,
        }
    }
}

/// A spray multirotor; [`Multirotor::default`] is a 40 L class aircraft (the DJI Agras T40 sheet,
/// docs/energy.md says which number comes from where).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Multirotor {
    /// Mass without liquid, battery included (kg). Default 50 (the sheet's weight with battery).
    pub empty_mass_kg: f64,
    /// Number of rotors. Default 8 (four coaxial pairs).
    pub rotor_count: u32,
    /// Rotor radius R (m). Default 0.686 (54 in propellers).
    pub rotor_radius_m: f64,
    /// Battery capacity (Wh). Default 1560 (30 Ah at 52 V).
    pub battery_wh: f64,
    /// Tank volume (L). Default 40.
    pub tank_l: f64,
    /// Density of the liquid (kg/L). Default 1.0 (water).
    pub liquid_density_kg_l: f64,
    /// Transit speed (m/s). Default 10.
    pub cruise_speed_mps: f64,
    /// Fastest spraying speed (m/s). Default 7 (the sheet's spray width is given at 7 m/s).
    pub max_spray_speed_mps: f64,
    /// Largest pump flow (L/min). Default 12.
    pub max_flow_l_min: f64,
    /// Climb and descent speed, take-off and landing included (m/s). Default 3.
    pub vertical_speed_mps: f64,
    /// Strongest wind it may spray in (m/s). Default 6 (the sheet's wind resistance).
    pub max_wind_mps: f64,
    /// Time on the ground per refill and battery swap (s). Default 120.
    pub service_time_s: f64,
    /// The coefficients of Eq. 12 that are not request fields.
    pub aero: RotorAero,
}

impl Default for Multirotor {
    fn default() -> Self {
        Self {
            empty_mass_kg: 50.0,
            rotor_count: 8,
            rotor_radius_m: 0.686,
            battery_wh: 1560.0,
            tank_l: 40.0,
            liquid_density_kg_l: 1.0,
            cruise_speed_mps: 10.0,
            max_spray_speed_mps: 7.0,
            max_flow_l_min: 12.0,
            vertical_speed_mps: 3.0,
            max_wind_mps: 6.0,
            service_time_s: 120.0,
            aero: RotorAero::default(),
        }
    }
}

/// Time and energy of one straight piece of flight.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SegmentEnergy {
    /// Time (s).
    pub time_s: f64,
    /// Propulsion energy: the power of Eq. 12 × the time (J).
    pub propulsion_j: f64,
    /// Climb work m·g·max(0, Δz) (J).
    pub climb_j: f64,
}

impl SegmentEnergy {
    /// Propulsion + climb (J).
    pub fn total_j(&self) -> f64 {
        self.propulsion_j + self.climb_j
    }
    /// The two pieces flown one after the other.
    pub fn plus(&self, o: &SegmentEnergy) -> SegmentEnergy {
        SegmentEnergy {
            time_s: self.time_s + o.time_s,
            propulsion_j: self.propulsion_j + o.propulsion_j,
            climb_j: self.climb_j + o.climb_j,
        }
    }
}

impl Multirotor {
    /// Total rotor disc area A = rotor_count · π R² (m²).
    pub fn disc_area_m2(&self) -> f64 {
        f64::from(self.rotor_count) * std::f64::consts::PI * self.rotor_radius_m.powi(2)
    }
    /// All-up mass with `liquid_l` litres in the tank (kg).
    pub fn mass_kg(&self, liquid_l: f64) -> f64 {
        self.empty_mass_kg + liquid_l * self.liquid_density_kg_l
    }
    /// All-up mass with a full tank (kg).
    pub fn takeoff_mass_kg(&self) -> f64 {
        self.mass_kg(self.tank_l)
    }
    /// Blade profile power in hover P0 = δ/8 · ρ s A U³ (W).
    pub fn profile_power_w(&self) -> f64 {
        let a = &self.aero;
        a.profile_drag / 8.0
            * a.air_density_kg_m3
            * a.solidity
            * self.disc_area_m2()
            * a.tip_speed_mps.powi(3)
    }
    /// Induced power in hover Pi = (1 + k) W^{3/2} / √(2ρA) at `mass_kg` (W).
    pub fn induced_power_w(&self, mass_kg: f64) -> f64 {
        let a = &self.aero;
        (1.0 + a.induced_correction) * (mass_kg * G).powf(1.5)
            / (2.0 * a.air_density_kg_m3 * self.disc_area_m2()).sqrt()
    }
    /// Mean induced velocity in hover v0 = √(W / (2ρA)) at `mass_kg` (m/s).
    pub fn induced_velocity_mps(&self, mass_kg: f64) -> f64 {
        (mass_kg * G / (2.0 * self.aero.air_density_kg_m3 * self.disc_area_m2())).sqrt()
    }
    /// Eq. 12: the power at horizontal air speed `air_speed_mps` and all-up mass `mass_kg` (W).
    pub fn power_w(&self, air_speed_mps: f64, mass_kg: f64) -> f64 {
        let a = &self.aero;
        let v2 = air_speed_mps * air_speed_mps;
        let x = v2 / (2.0 * self.induced_velocity_mps(mass_kg).powi(2));
        let blade = self.profile_power_w() * (1.0 + 3.0 * v2 / a.tip_speed_mps.powi(2));
        let induced = self.induced_power_w(mass_kg) * (1.0 / ((1.0 + x * x).sqrt() + x)).sqrt();
        let parasite = 0.5
            * a.fuselage_drag_ratio
            * a.air_density_kg_m3
            * a.solidity
            * self.disc_area_m2()
            * v2
            * air_speed_mps;
        blade + induced + parasite
    }
    /// Power in hover, P0 + Pi(m) (W).
    pub fn hover_power_w(&self, mass_kg: f64) -> f64 {
        self.power_w(0.0, mass_kg)
    }
    /// How long the whole battery lasts in hover at `mass_kg` (s): what spec sheets quote.
    pub fn hover_time_s(&self, mass_kg: f64) -> f64 {
        self.battery_wh * 3600.0 / self.hover_power_w(mass_kg)
    }

    /// The segment `a → b` flown in `|b − a| / ground_speed_mps` at horizontal air speed
    /// `air_speed_mps` (Eq. 12's V: relative to the air, so wind changes it but not the time) and
    /// constant mass `mass_kg`; climb work on top. Callers whose mass changes split the segment.
    pub fn segment(
        &self,
        a: [f64; 3],
        b: [f64; 3],
        ground_speed_mps: f64,
        air_speed_mps: f64,
        mass_kg: f64,
    ) -> SegmentEnergy {
        let length = dist(&a, &b);
        if length == 0.0 {
            return SegmentEnergy::default();
        }
        let time_s = length / ground_speed_mps;
        SegmentEnergy {
            time_s,
            propulsion_j: self.power_w(air_speed_mps, mass_kg) * time_s,
            climb_j: mass_kg * G * (b[2] - a[2]).max(0.0),
        }
    }

    /// `(ground speed, horizontal air speed)` of the segment `a → b` flown at `speed_mps` in still
    /// air: slower where the climb or descent rate would exceed `vertical_speed_mps`, and only the
    /// horizontal part of the motion counts as Eq. 12's V (a vertical leg is flown at hover power).
    pub fn still_air(&self, a: [f64; 3], b: [f64; 3], speed_mps: f64) -> (f64, f64) {
        let length = dist(&a, &b);
        if length == 0.0 {
            return (speed_mps, 0.0);
        }
        let dz = (b[2] - a[2]).abs();
        let v = if dz * speed_mps > self.vertical_speed_mps * length {
            self.vertical_speed_mps * length / dz
        } else {
            speed_mps
        };
        (v, v * (b[0] - a[0]).hypot(b[1] - a[1]) / length)
    }

    /// The vertical take-off to `agl_m` above the ground at `mass_kg`.
    pub fn takeoff(&self, agl_m: f64, mass_kg: f64) -> SegmentEnergy {
        let up = [0.0, 0.0, agl_m.max(0.0)];
        self.segment([0.0; 3], up, self.vertical_speed_mps, 0.0, mass_kg)
    }

    /// The vertical landing from `agl_m` above the ground at `mass_kg`.
    pub fn landing(&self, agl_m: f64, mass_kg: f64) -> SegmentEnergy {
        let up = [0.0, 0.0, agl_m.max(0.0)];
        self.segment(up, [0.0; 3], self.vertical_speed_mps, 0.0, mass_kg)
    }

    /// The polyline `pts` flown at `speed_mps` in still air ([`Multirotor::still_air`]) at constant
    /// `mass_kg`, with a vertical take-off `agl[0]` below its first point and a landing `agl[1]`
    /// below its last. `cruise_power_w` reports level flight at `speed_mps`, `vertical_power_w`
    /// hover, both at `mass_kg`.
    pub fn path_energy(
        &self,
        pts: &[[f64; 3]],
        speed_mps: f64,
        mass_kg: f64,
        agl: [f64; 2],
    ) -> Energy {
        let along = pts.windows(2).fold(SegmentEnergy::default(), |sum, w| {
            let (ground, air) = self.still_air(w[0], w[1], speed_mps);
            sum.plus(&self.segment(w[0], w[1], ground, air, mass_kg))
        });
        let vertical = self
            .takeoff(agl[0], mass_kg)
            .plus(&self.landing(agl[1], mass_kg));
        let powers = [
            self.power_w(speed_mps, mass_kg),
            self.hover_power_w(mass_kg),
        ];
        Energy::of_flight(powers, along, vertical)
    }
}

impl Energy {
    /// The report of a flight `along` its polyline with its `vertical` take-off and landing;
    /// `powers` are the cruise and the vertical power it reports (W).
    pub fn of_flight(powers: [f64; 2], along: SegmentEnergy, vertical: SegmentEnergy) -> Energy {
        let total_j = along.total_j() + vertical.total_j();
        Energy {
            cruise_power_w: powers[0],
            vertical_power_w: powers[1],
            cruise_j: along.propulsion_j,
            vertical_j: vertical.total_j(),
            climb_j: along.climb_j,
            total_j,
            total_wh: total_j / 3600.0,
            cruise_time_s: along.time_s,
            vertical_time_s: vertical.time_s,
            flight_time_s: along.time_s + vertical.time_s,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn t40() -> Multirotor {
        Multirotor::default()
    }

    #[test]
    fn with_the_papers_parameters_the_model_gives_the_papers_hover_powers() {
        // Zeng et al., Table I: W = 20 N, R = 0.4 m (A = 0.503 m²), Ω = 300 rad/s, s = 0.05,
        // δ = 0.012, k = 0.1, d0 = 0.6, ρ = 1.225: P0 = 79.86 W, Pi = 88.63 W, v0 = 4.03 m/s.
        let paper = Multirotor {
            rotor_count: 1,
            rotor_radius_m: 0.4,
            aero: RotorAero {
                induced_correction: 0.1,
                fuselage_drag_ratio: 0.6,
                ..RotorAero::default()
            },
            ..t40()
        };
        let m = 20.0 / G;
        let near = |a: f64, b: f64| (a - b).abs() < 1e-3 * b;
        assert!(
            near(paper.profile_power_w(), 79.86),
            "{}",
            paper.profile_power_w()
        );
        assert!(
            near(paper.induced_power_w(m), 88.63),
            "{}",
            paper.induced_power_w(m)
        );
        assert!((paper.induced_velocity_mps(m) - 4.03).abs() < 5e-3);
        assert!(near(paper.hover_power_w(m), 79.86 + 88.63));
    }

    #[test]
    fn hover_power_above_the_blade_profile_power_grows_as_mass_to_the_one_and_a_half() {
        let v = t40();
        let p0 = v.profile_power_w();
        for m in [30.0, 50.0, 70.0] {
            let ratio = (v.hover_power_w(2.0 * m) - p0) / (v.hover_power_w(m) - p0);
            assert!((ratio - 2f64.powf(1.5)).abs() < 1e-12, "{m} kg: {ratio}");
        }
    }

    #[test]
    fn power_is_lowest_at_a_moderate_speed_and_rises_beyond_it() {
        let v = t40();
        for m in [50.0, 90.0] {
            let p: Vec<f64> = (0..=300).map(|i| v.power_w(0.1 * i as f64, m)).collect();
            let best = (0..p.len()).min_by(|&a, &b| p[a].total_cmp(&p[b])).unwrap();
            let at = 0.1 * best as f64;
            assert!((8.0..16.0).contains(&at), "{m} kg: lowest at {at} m/s");
            assert!(
                p[best] < 0.7 * p[0],
                "{m} kg: {} vs hover {}",
                p[best],
                p[0]
            );
            assert!(p[best..].windows(2).all(|w| w[1] > w[0]), "{m} kg");
            assert!(p[300] > p[best] * 1.1, "{m} kg: {} at 30 m/s", p[300]);
        }
    }

    #[test]
    fn the_default_aircraft_hovers_within_a_quarter_of_the_agras_t40_sheet_at_both_loads() {
        // DJI Agras T40 specs: 18 min at 50 kg (no payload), 7 min at 90 kg (40 L), 30 000 mAh.
        let v = t40();
        assert_eq!(v.takeoff_mass_kg(), 90.0);
        for (m, sheet_min) in [(v.empty_mass_kg, 18.0), (v.takeoff_mass_kg(), 7.0)] {
            let model_min = v.hover_time_s(m) / 60.0;
            let off = model_min / sheet_min - 1.0;
            assert!(
                off.abs() < 0.25,
                "{m} kg: {model_min:.2} min vs {sheet_min}"
            );
        }
    }

    #[test]
    fn a_segment_costs_the_power_at_its_air_speed_times_its_time_plus_the_climb_work() {
        let v = t40();
        let m = 70.0;
        let (a, level) = ([10.0, 20.0, 5.0], [90.0, 80.0, 5.0]); // 100 m
        let e = v.segment(a, level, 8.0, 5.0, m);
        assert!((e.time_s - 12.5).abs() < 1e-12);
        assert!((e.propulsion_j - v.power_w(5.0, m) * 12.5).abs() < 1e-9);
        assert_eq!(e.climb_j, 0.0);
        let up = v.segment(a, [90.0, 80.0, 25.0], 8.0, 5.0, m);
        assert!((up.climb_j - m * G * 20.0).abs() < 1e-9);
        assert!((up.total_j() - up.propulsion_j - up.climb_j).abs() < 1e-9);
        let down = v.segment([90.0, 80.0, 25.0], a, 8.0, 5.0, m);
        assert_eq!(down.climb_j, 0.0);
        assert!((down.propulsion_j - up.propulsion_j).abs() < 1e-9);
    }

    #[test]
    fn in_still_air_a_steep_leg_is_slowed_to_the_vertical_speed_and_a_vertical_one_hovers() {
        let v = t40();
        let (g, air) = v.still_air([0.0; 3], [0.0, 0.0, 30.0], 10.0);
        assert_eq!((g, air), (3.0, 0.0));
        let e = v.segment([0.0; 3], [0.0, 0.0, 30.0], g, air, 90.0);
        let want = v.hover_power_w(90.0) * 10.0 + 90.0 * G * 30.0;
        assert!((e.total_j() - want).abs() < 1e-6);
        let (g, air) = v.still_air([0.0; 3], [10.0, 0.0, 10.0], 10.0); // 45°
        assert!((g - 3.0 * 2f64.sqrt()).abs() < 1e-12 && (air - 3.0).abs() < 1e-12);
        assert_eq!(v.still_air([0.0; 3], [30.0, 40.0, 1.0], 10.0).0, 10.0);
    }

    #[test]
    fn a_path_is_its_take_off_its_segments_and_its_landing() {
        let v = t40();
        let m = v.takeoff_mass_kg();
        let pts = [
            [0.0, 0.0, 10.0],
            [0.0, 300.0, 10.0],
            [0.0, 300.0, 40.0],
            [400.0, 300.0, 20.0],
        ];
        let e = v.path_energy(&pts, 10.0, m, [10.0, 20.0]);
        let mut along = SegmentEnergy::default();
        for w in pts.windows(2) {
            let (g, air) = v.still_air(w[0], w[1], 10.0);
            along = along.plus(&v.segment(w[0], w[1], g, air, m));
        }
        let (up, down) = (v.takeoff(10.0, m), v.landing(20.0, m));
        assert!((up.time_s - 10.0 / 3.0).abs() < 1e-12 && (down.time_s - 20.0 / 3.0).abs() < 1e-12);
        assert!((up.climb_j - m * G * 10.0).abs() < 1e-9 && down.climb_j == 0.0);
        assert!((e.cruise_j - along.propulsion_j).abs() < 1e-9);
        assert!((e.climb_j - m * G * 30.0).abs() < 1e-9);
        assert!((e.vertical_j - up.total_j() - down.total_j()).abs() < 1e-9);
        assert!((e.total_j - e.cruise_j - e.climb_j - e.vertical_j).abs() < 1e-9);
        assert!((e.flight_time_s - along.time_s - 10.0).abs() < 1e-9);
        assert!((e.total_wh * 3600.0 - e.total_j).abs() < 1e-9);
        assert_eq!(e.cruise_power_w, v.power_w(10.0, m));
    }
}
