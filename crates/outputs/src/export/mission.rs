//! Mission files ground stations upload to an autopilot: QGroundControl `.plan` and `QGC WPL 110`
//! `.waypoints`. Both carry the same MAVLink items:
//!
//! 1. `MAV_CMD_NAV_TAKEOFF` (22) above the start to the start's altitude. ArduCopter refuses AUTO on
//!    the ground when the first command is not a takeoff ("Auto: Missing Takeoff Cmd",
//!    `ArduCopter/mode_auto.cpp`, `AP_Mission::starts_with_takeoff_cmd`); PX4 climbs vertically.
//! 2. One `MAV_CMD_NAV_WAYPOINT` (16) per path waypoint, the start and the goal included.
//! 3. The end the operator chose ([`MissionEnd`]): `MAV_CMD_NAV_LAND` (21) at the goal,
//!    `MAV_CMD_NAV_RETURN_TO_LAUNCH` (20), or nothing.
//!
//! A spraying job (`rate_l_ha`) also sets its speeds: `MAV_CMD_DO_CHANGE_SPEED` (178: param1 1 =
//! ground speed, param2 m/s, param3 −1 = throttle unchanged) right after the waypoint from which
//! the speed changes (the first waypoint included, so every file carries its own speeds), on both
//! firmwares.
//!
//! A coverage mission also sets the sprayer ([`super::sprayer`]): on, off or to a new pump level
//! right after the waypoint from which that holds, with `MAV_CMD_DO_SPRAYER` (216) or
//! `MAV_CMD_DO_SET_SERVO` (183, with `vehicle.pump`) on ArduPilot (`.waypoints` always, `.plan`
//! with `firmware=ardupilot`) and `MAV_CMD_DO_SET_ACTUATOR` (187) on PX4.
//!
//! Every positional item (takeoff, waypoints, land) is in frame 0 (`MAV_FRAME_GLOBAL`, AMSL:
//! `origin.alt_m + z`), so the takeoff altitude is the first waypoint's altitude in the same frame;
//! RTL has no position and uses frame 2 (`MAV_FRAME_MISSION`). Home is the ground under the start
//! (`origin.alt_m` + the terrain height there): the vehicle stands there before it takes off.

use super::geodetic;
use super::sprayer::{Nozzles, Sprayer};
use serde::Deserialize;
use serde_json::{json, Value};
use std::fmt::Write as _;
use uavplan_core::geo::Georef;
use uavplan_core::geom::P3;

/// What the vehicle does after the last waypoint.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum MissionEnd {
    /// Nothing: the autopilot holds position over the goal (ArduCopter and PX4 both loiter at the
    /// last waypoint) until the pilot takes over or a failsafe acts.
    None,
    /// `MAV_CMD_NAV_LAND` (21) at the goal: a vertical descent over the last verified waypoint.
    #[default]
    Land,
    /// `MAV_CMD_NAV_RETURN_TO_LAUNCH` (20): the autopilot's own return (ArduCopter climbs to
    /// `RTL_ALT` above home and flies straight back), a path this service has not checked
    /// against the terrain.
    Rtl,
}

/// The autopilot a QGroundControl plan is written for: its `firmwareType` (MAV_AUTOPILOT).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum Firmware {
    /// PX4 (`firmwareType` 12).
    #[default]
    Px4,
    /// ArduPilot (`firmwareType` 3).
    Ardupilot,
}

impl Firmware {
    /// The MAV_AUTOPILOT value QGroundControl stores in `mission.firmwareType`.
    pub fn mav_autopilot(self) -> u8 {
        match self {
            Self::Px4 => 12,
            Self::Ardupilot => 3,
        }
    }
}

/// MAV_TYPE_QUADROTOR: QGroundControl's `vehicleType` for a multirotor.
const MAV_TYPE_QUADROTOR: u8 = 2;
const NAV_WAYPOINT: u16 = 16;
const NAV_RETURN_TO_LAUNCH: u16 = 20;
const NAV_LAND: u16 = 21;
const NAV_TAKEOFF: u16 = 22;
const DO_CHANGE_SPEED: u16 = 178;
const FRAME_GLOBAL: u8 = 0;
/// MAV_FRAME_MISSION: a DO command's frame.
pub(super) const FRAME_MISSION: u8 = 2;

/// A planned path ready to be written as a mission.
#[derive(Clone, Copy)]
pub struct MissionPath<'a> {
    /// The geo-reference of the local frame.
    pub origin: &'a dyn Georef,
    /// The waypoints (local metres), start first; at least one.
    pub points: &'a [P3],
    /// Local z of the terrain under the start: where home is.
    pub ground_z: f64,
    /// What follows the last waypoint.
    pub end: MissionEnd,
    /// Spray segments (indices into `points`, in order), with their pump levels, and the pump's
    /// servo for ArduPilot; no segments for a mission that does not spray.
    pub sprayer: Sprayer<'a>,
    /// Where the speed changes: from waypoint `i` on, `speed` m/s (horizontal ground speed), in
    /// order; empty for a mission without a spraying job's speeds.
    pub speeds: &'a [(usize, f64)],
}

/// One MAVLink mission item: command, frame, param1..4 (`None` = "unchanged", NaN on the wire),
/// then latitude, longitude and altitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Item {
    /// MAV_CMD.
    pub command: u16,
    /// MAV_FRAME.
    pub frame: u8,
    /// param1..param4.
    pub params: [Option<f64>; 4],
    /// param5 (latitude, degrees), param6 (longitude, degrees), param7 (altitude, m).
    pub position: (f64, f64, f64),
}

impl Item {
    fn at(command: u16, (lat, lon, alt): (f64, f64, f64)) -> Self {
        Self {
            command,
            frame: FRAME_GLOBAL,
            params: [Some(0.0), Some(0.0), Some(0.0), None],
            position: (lat, lon, alt),
        }
    }
}

impl MissionPath<'_> {
    /// Home: the start's latitude and longitude, on the ground (AMSL).
    pub fn home(&self) -> (f64, f64, f64) {
        let s = self.points[0];
        self.origin.to_wgs84([s[0], s[1], self.ground_z])
    }

    /// The mission items after home: takeoff, one waypoint per path vertex (each followed by the
    /// speed change and the sprayer command `firmware` understands where they change), then the
    /// end.
    pub fn items(&self, firmware: Firmware) -> Vec<Item> {
        let g = geodetic(self.origin, self.points);
        let mut items = Vec::with_capacity(g.len() + 2 + 2 * self.sprayer.spray.len());
        items.push(Item::at(NAV_TAKEOFF, g[0]));
        let mut nozzles = Nozzles::Off;
        for (i, p) in g.iter().enumerate() {
            items.push(Item::at(NAV_WAYPOINT, *p));
            if let Some(&(_, v)) = self.speeds.iter().rev().find(|s| s.0 == i) {
                items.push(change_speed(v));
            }
            let next = self.sprayer.after(i, nozzles);
            items.extend(self.sprayer.command(firmware, nozzles, next));
            nozzles = next;
        }
        match self.end {
            MissionEnd::None => {}
            MissionEnd::Land => items.push(Item::at(NAV_LAND, g[g.len() - 1])),
            MissionEnd::Rtl => items.push(Item {
                command: NAV_RETURN_TO_LAUNCH,
                frame: FRAME_MISSION,
                params: [Some(0.0); 4],
                position: (0.0, 0.0, 0.0),
            }),
        }
        items
    }
}

/// `MAV_CMD_DO_CHANGE_SPEED` (178) to `speed_mps` of ground speed (param1 1), throttle unchanged
/// (param3 −1): both firmwares read it so (ArduCopter `do_change_speed`, PX4 `DO_CHANGE_SPEED`).
fn change_speed(speed_mps: f64) -> Item {
    Item {
        command: DO_CHANGE_SPEED,
        frame: FRAME_MISSION,
        params: [Some(1.0), Some(speed_mps), Some(-1.0), Some(0.0)],
        position: (0.0, 0.0, 0.0),
    }
}

/// QGroundControl plan (fileType "Plan", version 1; mission version 2) for `firmware`, a multirotor
/// (`vehicleType` 2) flying at `speed_mps` (`cruiseSpeed` and `hoverSpeed`: QGC times multirotor
/// missions with `hoverSpeed`). Positional items carry `AltitudeMode` 2 (absolute) and `Altitude`.
pub fn qgc_plan(m: &MissionPath, firmware: Firmware, speed_mps: f64, fence: Value) -> Value {
    let items: Vec<Value> = m
        .items(firmware)
        .iter()
        .enumerate()
        .map(|(i, it)| plan_item(it, i + 1))
        .collect();
    let (hl, ho, ha) = m.home();
    json!({
        "fileType": "Plan", "version": 1, "groundStation": "uavplan",
        "mission": {"version": 2, "firmwareType": firmware.mav_autopilot(), "vehicleType": MAV_TYPE_QUADROTOR,
                    "cruiseSpeed": speed_mps, "hoverSpeed": speed_mps, "globalPlanAltitudeMode": 2,
                    "plannedHomePosition": [hl, ho, ha], "items": items},
        "geoFence": fence,
        "rallyPoints": {"points": [], "version": 2}
    })
}

/// One `SimpleItem`; `doJumpId` is its sequence number (home is 0).
fn plan_item(it: &Item, seq: usize) -> Value {
    let (lat, lon, alt) = it.position;
    let p = it.params;
    let mut v = json!({"type": "SimpleItem", "autoContinue": true, "command": it.command, "doJumpId": seq,
                       "frame": it.frame, "params": [p[0], p[1], p[2], p[3], lat, lon, alt]});
    if it.frame == FRAME_GLOBAL {
        v["AltitudeMode"] = json!(2);
        v["Altitude"] = json!(alt);
        v["AMSLAltAboveTerrain"] = Value::Null;
    }
    v
}

/// `QGC WPL 110` text: row 0 = home (current = 1, frame 0), then the items (ArduPilot's, as Mission
/// Planner loads them), tab separated: INDEX CURRENT FRAME COMMAND P1 P2 P3 P4 LAT LON ALT
/// AUTOCONTINUE ("unchanged" params are 0).
pub fn wpl(m: &MissionPath) -> String {
    let mut s = String::from("QGC WPL 110\n");
    let (hl, ho, ha) = m.home();
    let _ = writeln!(s, "0\t1\t0\t16\t0\t0\t0\t0\t{hl:.9}\t{ho:.9}\t{ha:.3}\t1");
    for (i, it) in m.items(Firmware::Ardupilot).iter().enumerate() {
        let p = it.params.map(|x| x.unwrap_or(0.0));
        let (lat, lon, alt) = it.position;
        let _ = writeln!(
            s,
            "{}\t0\t{}\t{}\t{}\t{}\t{}\t{}\t{lat:.9}\t{lon:.9}\t{alt:.3}\t1",
            i + 1,
            it.frame,
            it.command,
            p[0],
            p[1],
            p[2],
            p[3]
        );
    }
    s
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use crate::export::sprayer::{Spray, DO_SET_ACTUATOR, DO_SPRAYER};
    use uavplan_core::geo::Origin;

    /// The test files' origin.
    pub(crate) const O: Origin = Origin {
        lat: 48.1,
        lon: 11.5,
        alt_m: 520.0,
    };
    const PTS: [P3; 3] = [[0.0, 0.0, 12.0], [100.0, 50.0, 30.0], [200.0, 80.0, 20.0]];

    fn path(end: MissionEnd) -> MissionPath<'static> {
        MissionPath {
            origin: &O,
            points: &PTS,
            ground_z: 2.0,
            end,
            sprayer: Sprayer::default(),
            speeds: &[],
        }
    }

    /// Spraying full on from waypoint 1 to 2.
    const ON_1_2: Spray = Spray {
        from: 1,
        to: 2,
        level: None,
    };

    fn no_fence() -> Value {
        json!({"circles": [], "polygons": [], "version": 2})
    }

    /// The WPL rows after the header, split on tabs.
    fn rows(text: &str) -> Vec<Vec<String>> {
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("QGC WPL 110"));
        lines
            .map(|l| l.split('\t').map(str::to_string).collect())
            .collect()
    }

    #[test]
    fn every_mission_opens_with_a_takeoff_to_the_first_waypoints_altitude_in_the_same_frame() {
        for end in [MissionEnd::None, MissionEnd::Land, MissionEnd::Rtl] {
            let m = path(end);
            let items = m.items(Firmware::Px4);
            let (t, w0) = (items[0], items[1]);
            assert_eq!((t.command, w0.command), (NAV_TAKEOFF, NAV_WAYPOINT));
            assert_eq!((t.frame, t.position), (w0.frame, w0.position), "{end:?}");
            assert_eq!(t.frame, FRAME_GLOBAL);
            assert!((t.position.2 - 532.0).abs() < 1e-6);
            let plan = qgc_plan(&m, Firmware::Px4, 7.0, no_fence());
            let first = &plan["mission"]["items"][0];
            assert_eq!(
                (first["command"].as_u64(), first["frame"].as_u64()),
                (Some(22), Some(0))
            );
            assert_eq!(first["AltitudeMode"], 2);
            assert_eq!(first["Altitude"], first["params"][6]);
            let r = rows(&wpl(&m));
            assert_eq!((&r[1][2], &r[1][3]), (&"0".to_string(), &"22".to_string()));
            assert_eq!(r[1][10], r[2][10], "takeoff altitude = first waypoint's");
        }
    }

    #[test]
    fn the_end_option_closes_the_mission_with_land_at_the_goal_rtl_or_nothing() {
        let goal = O.to_wgs84(PTS[2]);
        let last = |end| *path(end).items(Firmware::Px4).last().unwrap();
        assert_eq!(last(MissionEnd::None).command, NAV_WAYPOINT);
        assert_eq!(last(MissionEnd::None).position, goal);
        let land = last(MissionEnd::Land);
        assert_eq!((land.command, land.frame, land.position), (21, 0, goal));
        let rtl = last(MissionEnd::Rtl);
        assert_eq!((rtl.command, rtl.frame), (20, 2));
        let n = |end| path(end).items(Firmware::Px4).len();
        assert_eq!(
            (n(MissionEnd::None), n(MissionEnd::Land), n(MissionEnd::Rtl)),
            (4, 5, 5)
        );
        let plan = qgc_plan(&path(MissionEnd::Rtl), Firmware::Px4, 7.0, no_fence());
        let rtl = &plan["mission"]["items"][4];
        assert!(
            rtl.get("AltitudeMode").is_none(),
            "RTL has no altitude: {rtl}"
        );
        assert_eq!(MissionEnd::default(), MissionEnd::Land);
    }

    #[test]
    fn plans_name_their_firmware_and_follow_qgroundcontrols_item_rules() {
        for (fw, code) in [(Firmware::Px4, 12), (Firmware::Ardupilot, 3)] {
            let plan = qgc_plan(&path(MissionEnd::Land), fw, 7.0, no_fence());
            let m = &plan["mission"];
            assert_eq!(
                (m["firmwareType"].as_u64(), m["vehicleType"].as_u64()),
                (Some(code), Some(2))
            );
            assert_eq!(
                (m["cruiseSpeed"].as_f64(), m["hoverSpeed"].as_f64()),
                (Some(7.0), Some(7.0))
            );
            for (i, it) in m["items"].as_array().unwrap().iter().enumerate() {
                assert_eq!(it["type"], "SimpleItem");
                assert_eq!(it["autoContinue"], true);
                assert_eq!(it["doJumpId"].as_u64(), Some(i as u64 + 1));
                let p = it["params"].as_array().unwrap();
                assert_eq!(p.len(), 7);
                assert!(p.iter().all(|x| x.is_number() || x.is_null()));
            }
        }
        assert_eq!(Firmware::default(), Firmware::Px4);
    }

    #[test]
    fn home_is_the_ground_under_the_start_and_waypoints_round_trip_through_both_formats() {
        let m = path(MissionEnd::None);
        let plan = qgc_plan(&m, Firmware::Px4, 7.0, no_fence());
        let home = &plan["mission"]["plannedHomePosition"];
        assert!((home[2].as_f64().unwrap() - 522.0).abs() < 1e-6);
        let r = rows(&wpl(&m));
        assert_eq!(r.len(), 1 + 1 + PTS.len());
        assert_eq!(
            (r[0][0].as_str(), r[0][1].as_str(), r[0][3].as_str()),
            ("0", "1", "16")
        );
        assert!((r[0][10].parse::<f64>().unwrap() - 522.0).abs() < 1e-3);
        for (k, p) in PTS.iter().enumerate() {
            let f = &r[k + 2];
            assert_eq!(f.len(), 12);
            assert_eq!(
                (f[0].parse::<usize>().unwrap(), f[3].as_str()),
                (k + 2, "16")
            );
            let q = O.to_local(
                f[8].parse().unwrap(),
                f[9].parse().unwrap(),
                f[10].parse().unwrap(),
            );
            assert!(uavplan_core::geom::dist(&q, p) < 2e-3, "{q:?} vs {p:?}");
            let it = &plan["mission"]["items"][k + 1]["params"];
            let q = O.to_local(
                it[4].as_f64().unwrap(),
                it[5].as_f64().unwrap(),
                it[6].as_f64().unwrap(),
            );
            assert!(uavplan_core::geom::dist(&q, p) < 1e-6);
        }
    }

    #[test]
    fn spray_segments_switch_the_sprayer_on_and_off_right_after_their_end_waypoints() {
        let spray = [ON_1_2];
        let m = MissionPath {
            sprayer: Sprayer {
                spray: &spray,
                ..Sprayer::default()
            },
            ..path(MissionEnd::Land)
        };
        let cmds = |fw| -> Vec<(u16, Option<f64>)> {
            m.items(fw)
                .iter()
                .map(|i| (i.command, i.params[0]))
                .collect()
        };
        assert_eq!(
            cmds(Firmware::Ardupilot),
            vec![
                (NAV_TAKEOFF, Some(0.0)),
                (NAV_WAYPOINT, Some(0.0)),
                (NAV_WAYPOINT, Some(0.0)),
                (DO_SPRAYER, Some(1.0)),
                (NAV_WAYPOINT, Some(0.0)),
                (DO_SPRAYER, Some(0.0)),
                (NAV_LAND, Some(0.0)),
            ]
        );
        let px4 = cmds(Firmware::Px4);
        assert_eq!(
            (px4[3], px4[5]),
            ((DO_SET_ACTUATOR, Some(1.0)), (DO_SET_ACTUATOR, Some(-1.0)))
        );
        let plan = qgc_plan(&m, Firmware::Px4, 7.0, no_fence());
        let on = &plan["mission"]["items"][3];
        assert_eq!(
            (on["command"].as_u64(), on["frame"].as_u64()),
            (Some(187), Some(2))
        );
        assert!(
            on["params"][1].is_null() && on.get("AltitudeMode").is_none(),
            "{on}"
        );
        let r = rows(&wpl(&m));
        assert_eq!((r[4][3].as_str(), r[4][4].as_str()), ("216", "1"));
        assert_eq!((r[6][3].as_str(), r[6][4].as_str()), ("216", "0"));
    }

    #[test]
    fn speed_changes_follow_their_waypoint_on_both_firmwares_before_the_sprayer_goes_on() {
        let (spray, speeds) = ([ON_1_2], [(0, 10.0), (1, 4.5), (2, 10.0)]);
        let m = MissionPath {
            sprayer: Sprayer {
                spray: &spray,
                ..Sprayer::default()
            },
            speeds: &speeds,
            ..path(MissionEnd::Land)
        };
        for fw in [Firmware::Ardupilot, Firmware::Px4] {
            let items = m.items(fw);
            let cmds: Vec<u16> = items.iter().map(|i| i.command).collect();
            assert_eq!(cmds.iter().filter(|&&c| c == DO_CHANGE_SPEED).count(), 3);
            assert_eq!(
                &cmds[..4],
                &[NAV_TAKEOFF, NAV_WAYPOINT, DO_CHANGE_SPEED, NAV_WAYPOINT]
            );
            assert_eq!(cmds[4], DO_CHANGE_SPEED);
            assert!(matches!(cmds[5], DO_SPRAYER | DO_SET_ACTUATOR), "{cmds:?}");
            let speeds: Vec<[Option<f64>; 4]> = (items.iter())
                .filter(|i| i.command == DO_CHANGE_SPEED)
                .map(|i| i.params)
                .collect();
            assert_eq!(speeds[1], [Some(1.0), Some(4.5), Some(-1.0), Some(0.0)]);
            assert_eq!(speeds[2][1], Some(10.0));
        }
        let r = rows(&wpl(&m));
        let change: Vec<&str> = (r.iter())
            .filter(|f| f[3] == "178")
            .map(|f| f[5].as_str())
            .collect();
        assert_eq!(change, ["10", "4.5", "10"]);
        let plan = qgc_plan(&m, Firmware::Px4, 10.0, no_fence());
        let it = &plan["mission"]["items"][4];
        assert_eq!(it["command"].as_u64(), Some(178));
        assert_eq!(it["params"][1].as_f64(), Some(4.5));
    }
}
