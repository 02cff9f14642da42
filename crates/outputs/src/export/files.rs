//! A flight's mission files: its QGroundControl `.plan` (with the no-fly zones as its fence), its
//! `QGC WPL 110` `.waypoints` and its DJI WPML `.kmz`, home (the take-off point) on the ground under
//! the flight's first waypoint; and all of a plan's flights in one zip.

use super::flight::FlightPath;
use super::mission::{qgc_plan, wpl, Firmware, MissionEnd, MissionPath};
use super::sprayer::{Spray, Sprayer};
use super::wpml::Wayline;
use super::zones::geofence;
use serde_json::Value;
use std::io::Write as _;
use uavplan_core::geo::Georef;
use uavplan_core::terrain::Terrain as _;
use uavplan_planner::scenario::PlanSpec;

/// The flight as the mission both files carry, ending as `end` asks.
fn mission<'a>(
    spec: &PlanSpec,
    o: &'a dyn Georef,
    f: &'a FlightPath,
    end: MissionEnd,
    spray: &'a [Spray],
    speeds: &'a [(usize, f64)],
) -> MissionPath<'a> {
    let first = f.points()[0];
    let spraying = spec.coverage.as_ref().and_then(|c| c.spraying.as_ref());
    let survey = spec.coverage.as_ref().and_then(|c| c.survey.as_ref());
    MissionPath {
        origin: o,
        points: f.points(),
        ground_z: spec.terrain.height(first[0], first[1]),
        end,
        sprayer: Sprayer {
            spray,
            pump: spraying.and_then(|s| s.pump),
            camera_trigger_m: survey.map(|s| s.trigger_distance_m()),
        },
        speeds,
    }
}

/// The flight's spray segments at the pump levels of the job's pump (`max_flow_l_min`).
fn spray(spec: &PlanSpec, f: &FlightPath) -> Vec<Spray> {
    let spraying = spec.coverage.as_ref().and_then(|c| c.spraying.as_ref());
    f.sprays(spraying.map(|s| s.vehicle.max_flow_l_min))
}

/// The flight's QGroundControl plan for `firmware`, and the zones (indices) left out of its fence
/// ([`geofence`]).
pub fn plan_file(
    spec: &PlanSpec,
    o: &dyn Georef,
    f: &FlightPath,
    end: MissionEnd,
    firmware: Firmware,
) -> (Value, Vec<usize>) {
    let (spray, speeds) = (spray(spec, f), f.speeds());
    let top = spec.terrain.extent().z;
    let (fence, omitted) = geofence(o, &spec.airspace, top, f.points());
    let m = mission(spec, o, f, end, &spray, &speeds);
    (
        qgc_plan(&m, firmware, spec.vehicle.cruise_speed_mps(), fence),
        omitted,
    )
}

/// The flight's `QGC WPL 110` text.
pub fn waypoints_file(spec: &PlanSpec, o: &dyn Georef, f: &FlightPath, end: MissionEnd) -> String {
    let (spray, speeds) = (spray(spec, f), f.speeds());
    wpl(&mission(spec, o, f, end, &spray, &speeds))
}

/// The flight's DJI WPML `.kmz` ([`super::wpml`]): a mapping survey's imaging runs shoot every
/// trigger distance; nothing else is an action.
pub fn kmz_file(
    spec: &PlanSpec,
    o: &dyn Georef,
    f: &FlightPath,
    end: MissionEnd,
) -> Result<Vec<u8>, String> {
    let (spray, speeds) = (spray(spec, f), f.speeds());
    Wayline {
        path: mission(spec, o, f, end, &spray, &speeds),
        cruise_mps: spec.vehicle.cruise_speed_mps(),
    }
    .kmz()
}

/// A zip archive (deflated; timestamps 1980-01-01, so the same files give the same bytes) of
/// `(name, contents)` in order.
pub fn zip(files: &[(String, Vec<u8>)]) -> Result<Vec<u8>, String> {
    use zip::write::SimpleFileOptions;
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in files {
        w.start_file(name.as_str(), opts)
            .map_err(|e| e.to_string())?;
        w.write_all(bytes).map_err(|e| e.to_string())?;
    }
    Ok(w.finish().map_err(|e| e.to_string())?.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_zip_holds_each_file_under_its_name_and_the_same_files_give_the_same_bytes() {
        let files = vec![
            ("sortie-1.plan".to_string(), b"{\"a\": 1}".repeat(100)),
            ("sortie-1.waypoints".to_string(), b"QGC WPL 110\n".to_vec()),
        ];
        let z = zip(&files).unwrap();
        assert_eq!(&z[..4], b"PK\x03\x04", "a local file header first");
        assert_eq!(z, zip(&files).unwrap());
        let mut a = zip::ZipArchive::new(std::io::Cursor::new(z)).unwrap();
        assert_eq!(a.len(), 2);
        for (name, bytes) in &files {
            let mut f = a.by_name(name).unwrap();
            assert_eq!(f.compression(), zip::CompressionMethod::Deflated);
            let mut got = Vec::new();
            std::io::Read::read_to_end(&mut f, &mut got).unwrap();
            assert_eq!(&got, bytes, "{name}");
        }
    }
}
