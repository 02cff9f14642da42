//! The sprayer in mission files: on which legs it sprays and at what pump level, and the DO command
//! each firmware takes to change that. A command follows the waypoint from which the new state
//! holds (frame 2: the autopilot runs it on arrival there) and is written only where the state
//! changes, so two spray segments that meet at a waypoint keep the sprayer on (a level change at
//! most).
//!
//! The pump level of a spraying job's segment is its flow ÷ `max_flow_l_min` (0–1; a coverage
//! mission without a rate sprays at level 1):
//! - PX4 has no sprayer command: `MAV_CMD_DO_SET_ACTUATOR` (187) sets "Peripheral via Actuator
//!   Set 1" (param1) to 2 × level − 1, since PX4 maps an actuator's −1…1 onto its output's
//!   minimum…maximum: −1 (the minimum) is off, 1 is the full flow. The other actuators stay
//!   unchanged (NaN, `null` in the file).
//! - ArduPilot with `vehicle.pump`: `MAV_CMD_DO_SET_SERVO` (183) on the pump's servo, at
//!   `pwm_min` + level × (`pwm_max` − `pwm_min`), and `pwm_min` where it goes off.
//! - ArduPilot without it: `MAV_CMD_DO_SPRAYER` (216), param1 1 = on, 0 = off: `AC_Sprayer`
//!   meters by ground speed at the rate its parameters set (`SPRAY_PUMP_RATE`), so one rate for
//!   the whole mission; a level change writes nothing (the service refuses such a file, 409).
//!
//! A mapping survey's working segments (kind `spray` too) run the camera instead, on both
//! firmwares: `MAV_CMD_DO_SET_CAM_TRIGG_DIST` (206) with the trigger distance where one starts
//! (param3 1: one image at once), and with 0 where it ends.

use super::mission::{Firmware, Item, FRAME_MISSION};
use uavplan_planner::scenario::vehicle::Pump;

/// MAV_CMD_DO_SET_SERVO.
pub const DO_SET_SERVO: u16 = 183;
/// MAV_CMD_DO_SET_ACTUATOR.
pub const DO_SET_ACTUATOR: u16 = 187;
/// MAV_CMD_DO_SPRAYER.
pub const DO_SPRAYER: u16 = 216;
/// MAV_CMD_DO_SET_CAM_TRIGG_DIST.
pub const DO_SET_CAM_TRIGG_DIST: u16 = 206;

/// A spray segment of a flight: the sprayer on from waypoint `from` to waypoint `to` (`from <
/// to`, indices into the flight's points), at pump `level` (None: a coverage mission without a
/// rate, full on).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spray {
    /// The waypoint where it starts.
    pub from: usize,
    /// The waypoint where it ends.
    pub to: usize,
    /// Flow ÷ `max_flow_l_min`, in [0, 1].
    pub level: Option<f64>,
}

/// What the nozzles do along a leg.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Nozzles {
    /// Closed.
    Off,
    /// Spraying, at a pump level (None: full on).
    On(Option<f64>),
}

/// A flight's spray segments and, for ArduPilot, the pump's servo (`vehicle.pump`).
#[derive(Clone, Copy, Debug, Default)]
pub struct Sprayer<'a> {
    /// The spray segments, in order.
    pub spray: &'a [Spray],
    /// The pump's servo output, when given.
    pub pump: Option<Pump>,
    /// A mapping survey's trigger distance (m): the segments run the camera, not a sprayer.
    pub camera_trigger_m: Option<f64>,
}

impl Sprayer<'_> {
    /// The nozzles on the leg after waypoint `i`, `before` on the leg that reaches it.
    pub fn after(&self, i: usize, before: Nozzles) -> Nozzles {
        if let Some(s) = self.spray.iter().find(|s| s.from == i) {
            Nozzles::On(s.level)
        } else if self.spray.iter().any(|s| s.to == i) {
            Nozzles::Off
        } else {
            before
        }
    }

    /// The DO command that turns `before` into `after` on `firmware`, None when none is needed.
    pub fn command(&self, firmware: Firmware, before: Nozzles, after: Nozzles) -> Option<Item> {
        if before == after {
            return None;
        }
        if let Some(d) = self.camera_trigger_m {
            return match (before, after) {
                (Nozzles::On(_), Nozzles::On(_)) => None,
                (_, Nozzles::Off) => Some(camera(0.0)),
                (_, Nozzles::On(_)) => Some(camera(d)),
            };
        }
        match (firmware, self.pump) {
            (Firmware::Px4, _) => Some(actuator(after)),
            (Firmware::Ardupilot, Some(p)) => Some(servo(p, after)),
            (Firmware::Ardupilot, None) => match (before, after) {
                (Nozzles::On(_), Nozzles::On(_)) => None,
                (_, a) => Some(sprayer(a != Nozzles::Off)),
            },
        }
    }
}

/// A DO command's item: no position.
fn command(command: u16, params: [Option<f64>; 4], position: (f64, f64, f64)) -> Item {
    Item {
        command,
        frame: FRAME_MISSION,
        params,
        position,
    }
}

/// PX4's `DO_SET_ACTUATOR` for actuator 1 at 2 × level − 1 (rounded to 1e-4), −1 for off.
fn actuator(n: Nozzles) -> Item {
    let v = match n {
        Nozzles::Off => -1.0,
        Nozzles::On(level) => 2.0 * level.unwrap_or(1.0).clamp(0.0, 1.0) - 1.0,
    };
    let v = (v * 1e4).round() / 1e4;
    command(
        DO_SET_ACTUATOR,
        [Some(v), None, None, None],
        (f64::NAN, f64::NAN, 0.0),
    )
}

/// ArduPilot's `DO_SET_SERVO` on the pump's servo at the level's PWM, `pwm_min` for off.
fn servo(p: Pump, n: Nozzles) -> Item {
    let pwm = match n {
        Nozzles::Off => p.pwm_min,
        Nozzles::On(level) => p.pwm(level.unwrap_or(1.0)),
    };
    let params = [f64::from(p.servo), f64::from(pwm), 0.0, 0.0].map(Some);
    command(DO_SET_SERVO, params, (0.0, 0.0, 0.0))
}

/// `DO_SET_CAM_TRIGG_DIST` every `d` m (one image at once when `d` > 0), 0 = stop.
fn camera(d: f64) -> Item {
    let once = if d > 0.0 { 1.0 } else { 0.0 };
    command(
        DO_SET_CAM_TRIGG_DIST,
        [Some(d), Some(0.0), Some(once), Some(0.0)],
        (0.0, 0.0, 0.0),
    )
}

/// ArduPilot's `DO_SPRAYER`, 1 = on, 0 = off.
fn sprayer(on: bool) -> Item {
    let params = [f64::from(u8::from(on)), 0.0, 0.0, 0.0].map(Some);
    command(DO_SPRAYER, params, (0.0, 0.0, 0.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    const PUMP: Pump = Pump {
        servo: 9,
        pwm_min: 1100,
        pwm_max: 1900,
    };

    /// The commands written along waypoints 0..n: (after waypoint, command, param1, param2).
    fn written(s: Sprayer, fw: Firmware, n: usize) -> Vec<(usize, u16, f64, f64)> {
        let mut state = Nozzles::Off;
        let mut out = Vec::new();
        for i in 0..n {
            let next = s.after(i, state);
            if let Some(it) = s.command(fw, state, next) {
                let p = it.params.map(|x| x.unwrap_or(f64::NAN));
                out.push((i, it.command, p[0], p[1]));
            }
            state = next;
        }
        out
    }

    #[test]
    fn segments_that_meet_keep_the_sprayer_on_and_change_only_the_level() {
        let spray = [
            Spray {
                from: 1,
                to: 3,
                level: Some(0.5),
            },
            Spray {
                from: 3,
                to: 4,
                level: Some(1.0),
            },
            Spray {
                from: 4,
                to: 6,
                level: Some(1.0),
            },
        ];
        let s = Sprayer {
            spray: &spray,
            ..Sprayer::default()
        };
        assert_eq!(
            written(s, Firmware::Ardupilot, 8),
            [(1, DO_SPRAYER, 1.0, 0.0), (6, DO_SPRAYER, 0.0, 0.0)],
            "AC_Sprayer is switched once on and once off"
        );
        let px4: Vec<_> = (written(s, Firmware::Px4, 8).iter())
            .map(|w| (w.0, w.1, w.2))
            .collect();
        assert_eq!(
            px4,
            [
                (1, DO_SET_ACTUATOR, 0.0),
                (3, DO_SET_ACTUATOR, 1.0),
                (6, DO_SET_ACTUATOR, -1.0)
            ]
        );
        let pumped = Sprayer {
            pump: Some(PUMP),
            ..s
        };
        assert_eq!(
            written(pumped, Firmware::Ardupilot, 8),
            [
                (1, DO_SET_SERVO, 9.0, 1500.0),
                (3, DO_SET_SERVO, 9.0, 1900.0),
                (6, DO_SET_SERVO, 9.0, 1100.0),
            ]
        );
    }

    #[test]
    fn px4_sets_the_actuator_to_twice_the_level_less_one_and_full_on_without_a_rate() {
        let spray = [
            Spray {
                from: 0,
                to: 1,
                level: Some(2.0 / 3.0),
            },
            Spray {
                from: 2,
                to: 3,
                level: None,
            },
        ];
        let s = Sprayer {
            spray: &spray,
            ..Sprayer::default()
        };
        let got = written(s, Firmware::Px4, 4);
        let values: Vec<f64> = got.iter().map(|w| w.2).collect();
        assert_eq!(values, [0.3333, -1.0, 1.0, -1.0]);
        assert!(got.iter().all(|w| w.1 == DO_SET_ACTUATOR && w.3.is_nan()));
    }

    #[test]
    fn a_survey_starts_the_distance_trigger_on_its_lines_and_stops_it_after_on_both_firmwares() {
        let spray = [
            Spray {
                from: 1,
                to: 3,
                level: None,
            },
            Spray {
                from: 3,
                to: 4,
                level: None,
            },
            Spray {
                from: 5,
                to: 6,
                level: None,
            },
        ];
        let s = Sprayer {
            spray: &spray,
            pump: Some(PUMP),
            camera_trigger_m: Some(21.888),
        };
        for fw in [Firmware::Px4, Firmware::Ardupilot] {
            assert_eq!(
                written(s, fw, 8),
                [
                    (1, DO_SET_CAM_TRIGG_DIST, 21.888, 0.0),
                    (4, DO_SET_CAM_TRIGG_DIST, 0.0, 0.0),
                    (5, DO_SET_CAM_TRIGG_DIST, 21.888, 0.0),
                    (6, DO_SET_CAM_TRIGG_DIST, 0.0, 0.0),
                ],
                "{fw:?}"
            );
        }
    }
}
