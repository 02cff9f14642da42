//! `vehicle.pump`: the spray pump's servo output on ArduPilot, for mission files that set the pump
//! per zone. ArduPilot's `AC_Sprayer` meters by ground speed at a pump rate set by a parameter
//! (`SPRAY_PUMP_RATE`), which no mission item changes; a variable-rate mission therefore drives the
//! pump's output itself with `MAV_CMD_DO_SET_SERVO` (183) on `servo`, at a PWM linear in the pump
//! level: `pwm_min` at no flow, `pwm_max` at `max_flow_l_min` (docs/operators.md).

use super::super::checks::Errors;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// Highest servo output ArduPilot numbers (`SERVO1`…`SERVO32`).
pub const MAX_SERVO: u64 = 32;
/// Range of a pump PWM (µs): wider than any servo or ESC input (800–2200 µs in ArduPilot's
/// `SERVOn_MIN`/`SERVOn_MAX` ranges).
pub const PWM_US: (u64, u64) = (500, 2500);

/// `vehicle.pump` as sent.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
#[schema(as = Pump)]
pub struct PumpDto {
    /// The pump's servo output (1–32: ArduPilot's `SERVOn`), set with `SERVOn_FUNCTION` = 0
    /// (disabled) so that `DO_SET_SERVO` drives it.
    #[schema(minimum = 1, maximum = 32)]
    pub servo: u64,
    /// PWM (µs, 500–2500) at which the pump delivers no flow: written where the sprayer goes off.
    #[schema(minimum = 500, maximum = 2500)]
    pub pwm_min: u64,
    /// PWM (µs, above `pwm_min`, at most 2500) at which the pump delivers `max_flow_l_min`.
    #[schema(minimum = 500, maximum = 2500)]
    pub pwm_max: u64,
}

/// A validated pump output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Pump {
    /// The servo output number.
    pub servo: u8,
    /// PWM at no flow (µs).
    pub pwm_min: u16,
    /// PWM at the largest flow (µs).
    pub pwm_max: u16,
}

impl Pump {
    /// The PWM (µs) for pump level `level` (flow ÷ `max_flow_l_min`, clamped to [0, 1]), rounded
    /// to the microsecond.
    pub fn pwm(&self, level: f64) -> u16 {
        let (lo, hi) = (f64::from(self.pwm_min), f64::from(self.pwm_max));
        let pwm = (lo + level.clamp(0.0, 1.0) * (hi - lo)).round();
        // Within [pwm_min, pwm_max] ⊂ u16 by construction.
        pwm as u16
    }
}

impl PumpDto {
    /// The validated pump, None with the problems recorded at `#/vehicle/pump/...`.
    pub(crate) fn parse(&self, errs: &mut Errors) -> Option<Pump> {
        let p = "#/vehicle/pump";
        let before = errs.len();
        if !(1..=MAX_SERVO).contains(&self.servo) {
            let s = self.servo;
            errs.push(
                format!("{p}/servo"),
                format!("servo = {s} must be an ArduPilot servo output, 1 to {MAX_SERVO}"),
            );
        }
        let (lo, hi) = PWM_US;
        for (name, v) in [("pwm_min", self.pwm_min), ("pwm_max", self.pwm_max)] {
            if !(lo..=hi).contains(&v) {
                errs.push(
                    format!("{p}/{name}"),
                    format!("{name} = {v} µs must be between {lo} and {hi}"),
                );
            }
        }
        if self.pwm_min >= self.pwm_max {
            errs.push(
                format!("{p}/pwm_max"),
                format!(
                    "pwm_max = {} must be above pwm_min = {} (pwm_min is the PWM at no flow, pwm_max at max_flow_l_min)",
                    self.pwm_max, self.pwm_min
                ),
            );
        }
        (errs.len() == before).then(|| Pump {
            servo: u8::try_from(self.servo).unwrap_or(1),
            pwm_min: u16::try_from(self.pwm_min).unwrap_or(0),
            pwm_max: u16::try_from(self.pwm_max).unwrap_or(0),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pwm_is_linear_in_the_pump_level_between_the_two_ends_and_clamped() {
        let p = Pump {
            servo: 9,
            pwm_min: 1100,
            pwm_max: 1900,
        };
        assert_eq!(
            [0.0, 0.25, 0.5, 1.0].map(|l| p.pwm(l)),
            [1100, 1300, 1500, 1900]
        );
        assert_eq!((p.pwm(-1.0), p.pwm(2.0)), (1100, 1900));
        assert_eq!(p.pwm(1.0 / 3.0), 1367, "rounded to the microsecond");
    }

    #[test]
    fn a_pump_out_of_range_is_refused_at_each_field_it_breaks() {
        let refused = |servo, pwm_min, pwm_max| {
            let mut e = Errors::default();
            let got = PumpDto {
                servo,
                pwm_min,
                pwm_max,
            }
            .parse(&mut e);
            assert_eq!(got.is_none(), !e.list.is_empty());
            e.list.into_iter().map(|x| x.pointer).collect::<Vec<_>>()
        };
        assert!(refused(9, 1100, 1900).is_empty());
        assert_eq!(refused(0, 1100, 1900), ["#/vehicle/pump/servo"]);
        assert_eq!(refused(33, 1100, 1900), ["#/vehicle/pump/servo"]);
        assert_eq!(refused(9, 400, 1900), ["#/vehicle/pump/pwm_min"]);
        assert_eq!(refused(9, 1100, 70_000), ["#/vehicle/pump/pwm_max"]);
        assert_eq!(refused(9, 1900, 1100), ["#/vehicle/pump/pwm_max"]);
        assert_eq!(refused(9, 1500, 1500), ["#/vehicle/pump/pwm_max"]);
    }
}
