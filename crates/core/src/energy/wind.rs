//! Wind over the field (`mission.wind`): a constant horizontal wind, given the meteorological way
//! (the direction it blows **from**, clockwise from north). The autopilot holds its ground speed,
//! so wind changes no flight time; it changes the air speed, which is what Eq. 12 charges
//! ([`super::spraying`]).

/// A constant wind: `speed_mps` blowing from `from_deg` (0 = from the north, 90 = from the east).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wind {
    /// Wind speed (m/s), ≥ 0.
    pub speed_mps: f64,
    /// Where it blows from (°, clockwise from north).
    pub from_deg: f64,
}

impl Wind {
    /// Still air.
    pub const CALM: Wind = Wind {
        speed_mps: 0.0,
        from_deg: 0.0,
    };

    /// The air's velocity `[east, north]` (m/s): where it blows to.
    pub fn velocity(&self) -> [f64; 2] {
        let t = self.from_deg.to_radians();
        [-self.speed_mps * t.sin(), -self.speed_mps * t.cos()]
    }

    /// The horizontal air speed (m/s) of a vehicle moving over the ground at horizontal velocity
    /// `ground` (`[east, north]`, m/s): `|ground − wind|`. Hovering, it is the wind speed.
    pub fn air_speed(&self, ground: [f64; 2]) -> f64 {
        let w = self.velocity();
        (ground[0] - w[0]).hypot(ground[1] - w[1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_north_wind_blows_south_so_flying_north_into_it_adds_its_speed() {
        let w = Wind {
            speed_mps: 4.0,
            from_deg: 0.0,
        };
        let v = w.velocity();
        assert!(v[0].abs() < 1e-12 && (v[1] + 4.0).abs() < 1e-12, "{v:?}");
        assert!((w.air_speed([0.0, 5.0]) - 9.0).abs() < 1e-12);
        assert!((w.air_speed([0.0, -5.0]) - 1.0).abs() < 1e-12);
        assert!((w.air_speed([3.0, 0.0]) - 5.0).abs() < 1e-12);
        assert!((w.air_speed([0.0, 0.0]) - 4.0).abs() < 1e-12);
    }

    #[test]
    fn an_east_wind_blows_west() {
        let w = Wind {
            speed_mps: 2.0,
            from_deg: 90.0,
        };
        let v = w.velocity();
        assert!((v[0] + 2.0).abs() < 1e-12 && v[1].abs() < 1e-12, "{v:?}");
        assert_eq!(Wind::CALM.air_speed([3.0, 4.0]), 5.0);
    }
}
