//! DJI WPML (the DJI Cloud API's WayPoint Markup Language): a `.kmz` zip holding
//! `wpmz/template.kml` (the route as DJI Pilot 2 edits it, template type `waypoint`) and
//! `wpmz/waylines.wpml` (the route the aircraft executes), both KML 2.2 with the
//! `http://www.dji.com/wpmz/1.0.2` elements.
//!
//! - Positions: `Point/coordinates` `lon,lat` (WGS 84), one `Placemark` per waypoint, numbered
//!   (`wpml:index`) from 0.
//! - Heights: `relativeToStartPoint` (`wpml:executeHeightMode` in waylines.wpml,
//!   `wpml:heightMode` in template.kml): metres above the take-off point, which is the ground under
//!   the flight's first waypoint (where the `.plan`'s home is), so waypoint i is at
//!   `z_i − ground_z`. The other modes need a vertical datum the plan does not have: `WGS84` is the
//!   ellipsoid and `EGM96` a geoid, while the plan's `z` is in its DEM's (or `origin.alt_m`'s) datum,
//!   which is neither in general; a height relative to take-off needs no geoid model, and is what
//!   DJI Pilot 2 flies by default. template.kml's `wpml:ellipsoidHeight` repeats that height (no
//!   ellipsoidal height is known; waylines.wpml, which the aircraft flies, has none).
//! - Speeds: `wpml:waypointSpeed` from each waypoint to the next is the plan's speed there (a
//!   spraying job's per-segment speeds, else the vehicle's cruise speed, `wpml:autoFlightSpeed`),
//!   at most [`MAX_SPEED_MPS`].
//! - Turns: `toPointAndStopWithDiscontinuityCurvature` (straight legs, stopping at each
//!   waypoint): the only turn mode that flies the verified polyline; the curved modes cut corners.
//!   Heading `followWayline`.
//! - Camera: a mapping survey's imaging runs (chains of `spray` segments) each get one action group
//!   on their first waypoint, `actionGroupStartIndex` .. `actionGroupEndIndex` = the run's first ..
//!   last waypoint, triggered `multipleDistance` every trigger distance (`actionTriggerParam`),
//!   with one `takePhoto`: WPML has no "stop shooting" action, a group stops taking effect at its
//!   end index. A job without a camera (spraying) has no action: a spray pump is not a WPML action.
//! - End: `wpml:finishAction` `autoLand` (`end=land`), `goHome` (`rtl`, not checked against the
//!   terrain) or `noAction` (`none`). On a lost RC link the aircraft hovers where it is
//!   (`executeLostAction` + `hover`): it flies no path this service has not verified.
//! - Aircraft: `wpml:droneInfo` 77/2 and `wpml:payloadInfo` 68, the Mavic 3M (multispectral
//!   mapping) and its camera.

use super::files::zip;
use super::geodetic;
use super::mission::{MissionEnd, MissionPath};
use std::fmt::{Display, Write as _};
use uavplan_planner::plan::coverage::runs;

/// The KML 2.2 namespace.
pub const KML_NS: &str = "http://www.opengis.net/kml/2.2";
/// The WPML namespace, version 1.0.2.
pub const WPML_NS: &str = "http://www.dji.com/wpmz/1.0.2";
/// The height mode of both files.
pub const HEIGHT_MODE: &str = "relativeToStartPoint";
/// The turn mode of every waypoint.
const TURN_MODE: &str = "toPointAndStopWithDiscontinuityCurvature";
/// `wpml:droneEnumValue`, `wpml:droneSubEnumValue`: M3E/M3T/M3M, the M3M.
const DRONE: (u32, u32) = (77, 2);
/// `wpml:payloadEnumValue`: the Mavic 3M camera.
const PAYLOAD: u32 = 68;
/// The fastest speed written (m/s): WPML's bound on `wpml:globalTransitionalSpeed` and the
/// Mavic 3M's top speed; a faster plan is flown slower, on the same path.
pub const MAX_SPEED_MPS: f64 = 15.0;
/// `wpml:takeOffSecurityHeight`'s range (m).
const SECURITY_HEIGHT: (f64, f64) = (2.0, 1500.0);

/// A flight to write as WPML.
#[derive(Clone, Copy)]
pub struct Wayline<'a> {
    /// The flight as the MAVLink files carry it: its points, the ground under the start (the
    /// take-off point), its end, its speeds and, for a mapping survey, its imaging segments
    /// (`sprayer.spray`) and trigger distance (`sprayer.camera_trigger_m`).
    pub path: MissionPath<'a>,
    /// The speed where `path.speeds` says none (m/s).
    pub cruise_mps: f64,
}

/// Indented XML text, escaped.
struct Xml(String, usize);

impl Xml {
    fn new() -> Self {
        Self(
            String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"),
            0,
        )
    }
    fn line(&mut self, s: &str) {
        let _ = writeln!(self.0, "{:w$}{s}", "", w = 2 * self.1);
    }
    fn open(&mut self, name: &str) {
        self.line(&format!("<{name}>"));
        self.1 += 1;
    }
    fn close(&mut self, name: &str) {
        self.1 -= 1;
        self.line(&format!("</{name}>"));
    }
    /// `<wpml:name>value</wpml:name>`.
    fn w(&mut self, name: &str, value: impl Display) {
        let v = escape(&value.to_string());
        self.line(&format!("<wpml:{name}>{v}</wpml:{name}>"));
    }
    /// Opens `<kml>` and `<Document>`.
    fn kml() -> Self {
        let mut x = Self::new();
        x.line(&format!(
            "<kml xmlns=\"{KML_NS}\" xmlns:wpml=\"{WPML_NS}\">"
        ));
        x.1 += 1;
        x.open("Document");
        x
    }
    fn finish(mut self) -> String {
        self.close("Document");
        self.close("kml");
        self.0
    }
}

/// `s` with XML's five special characters escaped.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A number with at most `d` decimals, trailing zeros dropped.
fn num(x: f64, d: usize) -> String {
    let s = format!("{x:.d$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.')
    } else {
        &s
    };
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

impl Wayline<'_> {
    /// Each waypoint's height above the take-off point (m).
    pub fn heights(&self) -> Vec<f64> {
        let m = &self.path;
        m.points.iter().map(|p| p[2] - m.ground_z).collect()
    }

    /// A mapping survey's trigger distance and imaging runs; None without a camera.
    fn shooting(&self) -> Option<(f64, Vec<(usize, usize)>)> {
        let s = self.path.sprayer;
        let segments: Vec<(usize, usize)> = s.spray.iter().map(|g| (g.from, g.to)).collect();
        s.camera_trigger_m
            .map(|d| (d, runs(segments.iter().copied())))
    }

    /// The waypoints' `(lat, lon)`.
    fn lat_lon(&self) -> Vec<(f64, f64)> {
        (geodetic(self.path.origin, self.path.points).iter())
            .map(|g| (g.0, g.1))
            .collect()
    }

    /// The speed from waypoint `i` to the next (m/s), at most [`MAX_SPEED_MPS`].
    fn speed(&self, i: usize) -> f64 {
        (self.path.speeds.iter().rev())
            .find(|s| s.0 <= i)
            .map_or(self.cruise_mps, |s| s.1)
            .min(MAX_SPEED_MPS)
    }

    /// The cruise speed, at most [`MAX_SPEED_MPS`].
    fn cruise(&self) -> String {
        num(self.cruise_mps.min(MAX_SPEED_MPS), 3)
    }

    fn finish_action(&self) -> &'static str {
        match self.path.end {
            MissionEnd::Land => "autoLand",
            MissionEnd::Rtl => "goHome",
            MissionEnd::None => "noAction",
        }
    }

    fn mission_config(&self, x: &mut Xml) {
        x.open("wpml:missionConfig");
        x.w("flyToWaylineMode", "safely");
        x.w("finishAction", self.finish_action());
        x.w("exitOnRCLost", "executeLostAction");
        x.w("executeRCLostAction", "hover");
        let first = self.heights()[0].clamp(SECURITY_HEIGHT.0, SECURITY_HEIGHT.1);
        x.w("takeOffSecurityHeight", num(first, 2));
        x.w("globalTransitionalSpeed", self.cruise());
        x.open("wpml:droneInfo");
        x.w("droneEnumValue", DRONE.0);
        x.w("droneSubEnumValue", DRONE.1);
        x.close("wpml:droneInfo");
        x.open("wpml:payloadInfo");
        x.w("payloadEnumValue", PAYLOAD);
        x.w("payloadSubEnumValue", 0);
        x.w("payloadPositionIndex", 0);
        x.close("wpml:payloadInfo");
        x.close("wpml:missionConfig");
    }

    /// The `Point` and `wpml:index` of waypoint `i`.
    fn point(&self, x: &mut Xml, i: usize, (lat, lon): (f64, f64)) {
        x.open("Placemark");
        x.open("Point");
        x.line(&format!(
            "<coordinates>{},{}</coordinates>",
            num(lon, 9),
            num(lat, 9)
        ));
        x.close("Point");
        x.w("index", i);
    }

    /// The distance-interval shooting that starts at waypoint `i`, when a run starts there.
    fn photos(x: &mut Xml, i: usize, shooting: &Option<(f64, Vec<(usize, usize)>)>) {
        let Some((d, runs)) = shooting else {
            return;
        };
        let Some(k) = runs.iter().position(|r| r.0 == i) else {
            return;
        };
        x.open("wpml:actionGroup");
        x.w("actionGroupId", k);
        x.w("actionGroupStartIndex", runs[k].0);
        x.w("actionGroupEndIndex", runs[k].1);
        x.w("actionGroupMode", "sequence");
        x.open("wpml:actionTrigger");
        x.w("actionTriggerType", "multipleDistance");
        x.w("actionTriggerParam", *d);
        x.close("wpml:actionTrigger");
        x.open("wpml:action");
        x.w("actionId", 0);
        x.w("actionActuatorFunc", "takePhoto");
        x.open("wpml:actionActuatorFuncParam");
        x.w("fileSuffix", format!("run{}", k + 1));
        x.w("payloadPositionIndex", 0);
        x.w("useGlobalPayloadLensIndex", 1);
        x.close("wpml:actionActuatorFuncParam");
        x.close("wpml:action");
        x.close("wpml:actionGroup");
    }

    /// `wpmz/template.kml`: a `waypoint` template with every waypoint's own height and speed.
    pub fn template_kml(&self) -> String {
        let mut x = Xml::kml();
        x.w("author", "uavplan");
        self.mission_config(&mut x);
        x.open("Folder");
        x.w("templateType", "waypoint");
        x.w("templateId", 0);
        x.open("wpml:waylineCoordinateSysParam");
        x.w("coordinateMode", "WGS84");
        x.w("heightMode", HEIGHT_MODE);
        x.close("wpml:waylineCoordinateSysParam");
        x.w("autoFlightSpeed", self.cruise());
        let h = self.heights();
        x.w("globalHeight", num(h[0], 3));
        x.w("gimbalPitchMode", "manual");
        x.open("wpml:globalWaypointHeadingParam");
        x.w("waypointHeadingMode", "followWayline");
        x.close("wpml:globalWaypointHeadingParam");
        x.w("globalWaypointTurnMode", TURN_MODE);
        let shooting = self.shooting();
        for (i, g) in self.lat_lon().into_iter().enumerate() {
            self.point(&mut x, i, g);
            x.w("ellipsoidHeight", num(h[i], 3));
            x.w("height", num(h[i], 3));
            x.w("useGlobalHeight", 0);
            x.w("useGlobalSpeed", 0);
            x.w("waypointSpeed", num(self.speed(i), 3));
            x.w("useGlobalHeadingParam", 1);
            x.w("useGlobalTurnParam", 1);
            Self::photos(&mut x, i, &shooting);
            x.close("Placemark");
        }
        x.close("Folder");
        x.finish()
    }

    /// `wpmz/waylines.wpml`: the executable wayline.
    pub fn waylines_wpml(&self) -> String {
        let mut x = Xml::kml();
        self.mission_config(&mut x);
        x.open("Folder");
        x.w("templateId", 0);
        x.w("executeHeightMode", HEIGHT_MODE);
        x.w("waylineId", 0);
        x.w("autoFlightSpeed", self.cruise());
        let h = self.heights();
        let shooting = self.shooting();
        for (i, g) in self.lat_lon().into_iter().enumerate() {
            self.point(&mut x, i, g);
            x.w("executeHeight", num(h[i], 3));
            x.w("waypointSpeed", num(self.speed(i), 3));
            x.open("wpml:waypointHeadingParam");
            x.w("waypointHeadingMode", "followWayline");
            x.close("wpml:waypointHeadingParam");
            x.open("wpml:waypointTurnParam");
            x.w("waypointTurnMode", TURN_MODE);
            x.w("waypointTurnDampingDist", 0);
            x.close("wpml:waypointTurnParam");
            Self::photos(&mut x, i, &shooting);
            x.close("Placemark");
        }
        x.close("Folder");
        x.finish()
    }

    /// The `.kmz`: `wpmz/template.kml` and `wpmz/waylines.wpml`, deflated.
    pub fn kmz(&self) -> Result<Vec<u8>, String> {
        zip(&[
            ("wpmz/template.kml".into(), self.template_kml().into_bytes()),
            (
                "wpmz/waylines.wpml".into(),
                self.waylines_wpml().into_bytes(),
            ),
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::export::mission::tests::O;
    use crate::export::sprayer::{Spray, Sprayer};
    use uavplan_core::geom::P3;
    const PTS: [P3; 4] = [
        [0.0, 0.0, 32.0],
        [50.0, 0.0, 30.0],
        [100.0, 0.0, 31.5],
        [150.0, 0.0, 30.0],
    ];

    /// Imaging from waypoint 1 to 2 and 2 to 3: one run.
    const RUN: [Spray; 2] = [
        Spray {
            from: 1,
            to: 2,
            level: None,
        },
        Spray {
            from: 2,
            to: 3,
            level: None,
        },
    ];

    fn wayline(camera_trigger_m: Option<f64>) -> Wayline<'static> {
        Wayline {
            path: MissionPath {
                origin: &O,
                points: &PTS,
                ground_z: 2.0,
                end: MissionEnd::Land,
                sprayer: Sprayer {
                    spray: &RUN,
                    pump: None,
                    camera_trigger_m,
                },
                speeds: &[(1, 4.5), (3, 10.0)],
            },
            cruise_mps: 10.0,
        }
    }

    /// The texts of every `<wpml:name>` in `s`.
    fn values<'s>(s: &'s str, name: &str) -> Vec<&'s str> {
        let (open, close) = (format!("<wpml:{name}>"), format!("</wpml:{name}>"));
        s.split(open.as_str())
            .skip(1)
            .map(|t| &t[..t.find(close.as_str()).unwrap()])
            .collect()
    }

    #[test]
    fn waypoints_are_placemarks_at_their_height_above_the_ground_under_the_first_one() {
        let w = wayline(None).waylines_wpml();
        assert!(w.contains(&format!("xmlns=\"{KML_NS}\" xmlns:wpml=\"{WPML_NS}\"")));
        assert_eq!(w.matches("<Placemark>").count(), PTS.len());
        assert_eq!(values(&w, "index"), ["0", "1", "2", "3"]);
        assert_eq!(values(&w, "executeHeight"), ["30", "28", "29.5", "28"]);
        assert_eq!(values(&w, "executeHeightMode"), [HEIGHT_MODE]);
        assert_eq!(values(&w, "waypointSpeed"), ["10", "4.5", "4.5", "10"]);
        assert_eq!(values(&w, "takeOffSecurityHeight"), ["30"]);
        assert_eq!(values(&w, "finishAction"), ["autoLand"]);
        let (lat, lon, _) = O.to_wgs84(PTS[2]);
        let c = format!("<coordinates>{},{}</coordinates>", num(lon, 9), num(lat, 9));
        assert!(w.contains(&c), "{c}");
        let t = wayline(None).template_kml();
        assert_eq!(values(&t, "height"), ["30", "28", "29.5", "28"]);
        assert_eq!(values(&t, "heightMode"), [HEIGHT_MODE]);
        assert!(!t.contains("actionGroup") && !w.contains("actionGroup"));
        let fast = Wayline {
            cruise_mps: 17.0,
            ..wayline(None)
        };
        let w = fast.waylines_wpml();
        assert_eq!(values(&w, "waypointSpeed"), ["15", "4.5", "4.5", "10"]);
        assert_eq!(values(&w, "autoFlightSpeed"), ["15"]);
        assert_eq!(values(&w, "globalTransitionalSpeed"), ["15"]);
    }

    #[test]
    fn each_imaging_run_shoots_every_trigger_distance_from_its_first_to_its_last_waypoint() {
        assert_eq!(
            runs([(1, 2), (2, 3)]),
            [(1, 3)],
            "segments that meet are one run"
        );
        assert_eq!(runs([(0, 1), (2, 3)]), [(0, 1), (2, 3)]);
        for s in [
            wayline(Some(7.25)).waylines_wpml(),
            wayline(Some(7.25)).template_kml(),
        ] {
            assert_eq!(values(&s, "actionGroupStartIndex"), ["1"]);
            assert_eq!(values(&s, "actionGroupEndIndex"), ["3"]);
            assert_eq!(values(&s, "actionTriggerType"), ["multipleDistance"]);
            assert_eq!(values(&s, "actionTriggerParam"), ["7.25"]);
            assert_eq!(values(&s, "actionActuatorFunc"), ["takePhoto"]);
            let second = s.split("<Placemark>").nth(2).unwrap();
            assert!(second.contains("<wpml:actionGroup>"), "on waypoint 1");
        }
    }

    #[test]
    fn the_kmz_holds_both_files_and_text_is_escaped() {
        let z = wayline(None).kmz().unwrap();
        let mut a = zip::ZipArchive::new(std::io::Cursor::new(z)).unwrap();
        let mut names: Vec<String> = a.file_names().map(str::to_string).collect();
        names.sort();
        assert_eq!(names, ["wpmz/template.kml", "wpmz/waylines.wpml"]);
        let mut s = String::new();
        std::io::Read::read_to_string(&mut a.by_name("wpmz/waylines.wpml").unwrap(), &mut s)
            .unwrap();
        assert_eq!(s, wayline(None).waylines_wpml());
        assert_eq!(
            escape("a<b & 'c'>\""),
            "a&lt;b &amp; &apos;c&apos;&gt;&quot;"
        );
        assert_eq!(
            (num(-0.0001, 3), num(2.50, 3), num(3.0, 2)),
            ("0".into(), "2.5".into(), "3".into())
        );
    }
}
