//! A spraying flight of a multirotor: the application rate and the pump's flow, the speed the flow
//! allows, and the energy of a flight whose mass drains as the liquid is sprayed, in wind.
//!
//! - **Flow** (L/min) = rate (L/ha) × swath (m) × ground speed (m/s) × 0.006 (60 s/min over
//!   10 000 m²/ha); the swath here is the line spacing, what one line adds to the sprayed area.
//! - **Speed** on a spray line: the fastest that keeps the flow ≤ `max_flow_l_min` and the speed ≤
//!   `max_spray_speed_mps`.
//! - **Every speed is horizontal** (what autopilots hold and `DO_CHANGE_SPEED` sets): an edge of
//!   horizontal length h and height change Δz takes `max(h / v, |Δz| / vertical_speed_mps)`.
//! - **Energy** of an edge: `∫ P(V_air, m(t)) dt` (Eq. 12, [`Multirotor::power_w`]) with the mass
//!   falling linearly by what the edge sprays, by 5-point Gauss–Legendre, plus the climb work
//!   `g · max(0, Δz) · (mean mass)` (exact for a linear drain). `V_air = |ground velocity − wind|`.
//! - **Take-off and landing** are vertical at `vertical_speed_mps` at `P(|wind|, m)`; the take-off
//!   also pays its lift `m g × AGL`.

use super::{Energy, Multirotor, SegmentEnergy, Wind, G};

/// m² in a hectare.
pub const HA_M2: f64 = 10_000.0;
/// L/min per (L/ha × m × m/s): 60 s/min ÷ 10 000 m²/ha.
pub const FLOW_FACTOR: f64 = 0.006;

/// Pump flow (L/min) spraying `rate_l_ha` over a swath of `swath_m` at `speed_mps`.
pub fn flow_l_min(rate_l_ha: f64, swath_m: f64, speed_mps: f64) -> f64 {
    rate_l_ha * swath_m * speed_mps * FLOW_FACTOR
}

/// The fastest spraying speed (m/s) that keeps the flow ≤ `max_flow_l_min` and the speed ≤
/// `max_speed_mps`.
pub fn spray_speed_mps(
    rate_l_ha: f64,
    swath_m: f64,
    max_flow_l_min: f64,
    max_speed_mps: f64,
) -> f64 {
    max_speed_mps.min(max_flow_l_min / (rate_l_ha * swath_m * FLOW_FACTOR))
}

/// Litres sprayed at `rate_l_ha` over `length_m` of line `swath_m` wide.
pub fn liquid_l(rate_l_ha: f64, swath_m: f64, length_m: f64) -> f64 {
    rate_l_ha * swath_m * length_m / HA_M2
}

/// One straight edge of a flight: flown at horizontal ground speed `speed_mps` (slower where the
/// climb or sink rate would exceed `vertical_speed_mps`), spraying `liquid_l` along it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Edge {
    /// From.
    pub a: [f64; 3],
    /// To.
    pub b: [f64; 3],
    /// Horizontal ground speed (m/s).
    pub speed_mps: f64,
    /// Litres sprayed along it (0 off the spray lines).
    pub liquid_l: f64,
}

/// 5-point Gauss–Legendre nodes and weights on [0, 1].
const GAUSS5: [(f64, f64); 5] = [
    (0.046_910_077_030_668, 0.118_463_442_528_094_5),
    (0.230_765_344_947_158_5, 0.239_314_335_249_683_2),
    (0.5, 0.284_444_444_444_444_4),
    (0.769_234_655_052_841_5, 0.239_314_335_249_683_2),
    (0.953_089_922_969_332, 0.118_463_442_528_094_5),
];

impl Multirotor {
    /// Time (s) of the edge `a → b` at horizontal ground speed `speed_mps` (see the module doc).
    pub fn edge_time_s(&self, a: [f64; 3], b: [f64; 3], speed_mps: f64) -> f64 {
        let h = (b[0] - a[0]).hypot(b[1] - a[1]);
        (h / speed_mps).max((b[2] - a[2]).abs() / self.vertical_speed_mps)
    }

    /// The edge `e` flown in `wind` starting at `mass_kg`, the mass falling linearly by
    /// `e.liquid_l × liquid_density_kg_l` along it.
    pub fn drained_edge(&self, e: &Edge, wind: Wind, mass_kg: f64) -> SegmentEnergy {
        let t = self.edge_time_s(e.a, e.b, e.speed_mps);
        if t == 0.0 {
            return SegmentEnergy::default();
        }
        let ground = [(e.b[0] - e.a[0]) / t, (e.b[1] - e.a[1]) / t];
        let air = wind.air_speed(ground);
        let drain = e.liquid_l * self.liquid_density_kg_l;
        let mean_p: f64 = GAUSS5
            .iter()
            .map(|&(u, w)| w * self.power_w(air, mass_kg - drain * u))
            .sum();
        SegmentEnergy {
            time_s: t,
            propulsion_j: mean_p * t,
            climb_j: G * (e.b[2] - e.a[2]).max(0.0) * (mass_kg - 0.5 * drain),
        }
    }

    /// A vertical take-off (`up`) or landing over `agl_m` at `mass_kg` in `wind`.
    pub fn vertical_in(&self, agl_m: f64, mass_kg: f64, wind: Wind, up: bool) -> SegmentEnergy {
        let h = agl_m.max(0.0);
        let t = h / self.vertical_speed_mps;
        SegmentEnergy {
            time_s: t,
            propulsion_j: self.power_w(wind.speed_mps, mass_kg) * t,
            climb_j: if up { mass_kg * G * h } else { 0.0 },
        }
    }

    /// The flight along `edges` in `wind` that takes off with `liquid_l` in the tank `agl[0]` below
    /// the first edge's start and lands `agl[1]` below the last edge's end; and its mass at the end
    /// (kg). `cruise_power_w` reports level flight at `cruise_speed_mps` in still air and
    /// `vertical_power_w` hover, both at the take-off mass.
    pub fn spraying_flight(
        &self,
        edges: &[Edge],
        wind: Wind,
        liquid_l: f64,
        agl: [f64; 2],
    ) -> (Energy, f64) {
        let m0 = self.mass_kg(liquid_l);
        let mut m = m0;
        let mut along = SegmentEnergy::default();
        for e in edges {
            along = along.plus(&self.drained_edge(e, wind, m));
            m -= e.liquid_l * self.liquid_density_kg_l;
        }
        let vertical = self
            .vertical_in(agl[0], m0, wind, true)
            .plus(&self.vertical_in(agl[1], m, wind, false));
        let powers = [
            self.power_w(self.cruise_speed_mps, m0),
            self.hover_power_w(m0),
        ];
        (Energy::of_flight(powers, along, vertical), m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edge(a: [f64; 3], b: [f64; 3], speed_mps: f64, liquid_l: f64) -> Edge {
        Edge {
            a,
            b,
            speed_mps,
            liquid_l,
        }
    }

    #[test]
    fn flow_grows_with_rate_swath_and_speed_and_limits_the_speed_when_it_would_exceed_the_pump() {
        // 20 L/ha × 5 m × 5 m/s = 0.05 L/m² ... 20 × 5 × 5 × 0.006 = 3 L/min
        assert!((flow_l_min(20.0, 5.0, 5.0) - 3.0).abs() < 1e-12);
        assert_eq!(spray_speed_mps(20.0, 5.0, 12.0, 7.0), 7.0);
        let v = spray_speed_mps(100.0, 10.0, 12.0, 7.0);
        assert!((v - 2.0).abs() < 1e-12, "{v}");
        assert!((flow_l_min(100.0, 10.0, v) - 12.0).abs() < 1e-9);
        // a hectare at 20 L/ha is 20 L: 1000 m of a 10 m swath
        assert!((liquid_l(20.0, 10.0, 1000.0) - 20.0).abs() < 1e-12);
    }

    #[test]
    fn an_edge_is_timed_by_its_horizontal_speed_unless_the_climb_rate_binds() {
        let v = Multirotor::default();
        assert!((v.edge_time_s([0.0; 3], [30.0, 40.0, 1.0], 5.0) - 10.0).abs() < 1e-12);
        assert!((v.edge_time_s([0.0; 3], [3.0, 4.0, 30.0], 5.0) - 10.0).abs() < 1e-12);
    }

    #[test]
    fn draining_an_edge_costs_between_its_full_and_its_empty_mass_and_gauss_matches_fine_sums() {
        let v = Multirotor::default();
        let e = edge([0.0; 3], [400.0, 0.0, 20.0], 5.0, 30.0);
        let calm = Wind::CALM;
        let s = v.drained_edge(&e, calm, 90.0);
        let full = v.drained_edge(&Edge { liquid_l: 0.0, ..e }, calm, 90.0);
        let empty = v.drained_edge(&Edge { liquid_l: 0.0, ..e }, calm, 60.0);
        assert!(s.propulsion_j < full.propulsion_j && s.propulsion_j > empty.propulsion_j);
        let t = v.edge_time_s(e.a, e.b, e.speed_mps);
        let n = 100_000;
        let fine: f64 = (0..n)
            .map(|k| v.power_w(5.0, 90.0 - 30.0 * (k as f64 + 0.5) / n as f64) * t / n as f64)
            .sum();
        assert!(
            (s.propulsion_j / fine - 1.0).abs() < 1e-9,
            "{} {fine}",
            s.propulsion_j
        );
        assert!((s.climb_j - G * 20.0 * 75.0).abs() < 1e-9);
    }

    #[test]
    fn a_headwind_costs_the_air_speed_and_hovering_in_wind_is_forward_flight_at_the_wind_speed() {
        let v = Multirotor::default();
        let into = Wind {
            speed_mps: 4.0,
            from_deg: 90.0, // from the east
        };
        let e = edge([0.0; 3], [100.0, 0.0, 0.0], 5.0, 0.0); // flying east
        let s = v.drained_edge(&e, into, 80.0);
        assert!((s.propulsion_j - v.power_w(9.0, 80.0) * 20.0).abs() < 1e-6);
        let up = v.vertical_in(30.0, 80.0, into, true);
        assert!((up.propulsion_j - v.power_w(4.0, 80.0) * 10.0).abs() < 1e-6);
        assert!((up.climb_j - 80.0 * G * 30.0).abs() < 1e-9);
        assert_eq!(v.vertical_in(30.0, 80.0, into, false).climb_j, 0.0);
    }

    #[test]
    fn a_spraying_flight_ends_lighter_by_what_it_sprayed_and_sums_its_parts() {
        let v = Multirotor::default();
        let edges = [
            edge([0.0, 0.0, 10.0], [200.0, 0.0, 10.0], 10.0, 0.0),
            edge([200.0, 0.0, 10.0], [200.0, 500.0, 12.0], 6.0, 15.0),
            edge([200.0, 500.0, 12.0], [0.0, 0.0, 10.0], 10.0, 0.0),
        ];
        let (e, end) = v.spraying_flight(&edges, Wind::CALM, 15.0, [10.0, 10.0]);
        assert!((end - 50.0).abs() < 1e-12);
        let mut m = 65.0;
        let mut sum = v.vertical_in(10.0, 65.0, Wind::CALM, true).total_j();
        for x in &edges {
            sum += v.drained_edge(x, Wind::CALM, m).total_j();
            m -= x.liquid_l;
        }
        sum += v.vertical_in(10.0, 50.0, Wind::CALM, false).total_j();
        assert!((e.total_j - sum).abs() < 1e-6);
        assert!((e.total_wh * 3600.0 - e.total_j).abs() < 1e-9);
        assert!((e.total_j - e.cruise_j - e.climb_j - e.vertical_j).abs() < 1e-6);
    }
}
