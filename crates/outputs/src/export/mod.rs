//! Operator outputs of a planned path: simplification that keeps the path verified, and the mission
//! formats ground stations load (QGroundControl `.plan`, `QGC WPL 110` `.waypoints`, DJI WPML `.kmz`,
//! GeoJSON, KML).
//!
//! Altitudes: every format but the DJI `.kmz` (heights above the take-off point, [`wpml`]) gets
//! absolute altitudes, `origin.alt_m + z` (AMSL, the origin's datum):
//! QGC `frame 0` (MAV_FRAME_GLOBAL) with `AltitudeMode 2` (absolute); WPL frame 0 (the mission
//! items, takeoff and end included, are built once, in [`mission`]); KML
//! `altitudeMode absolute`; GeoJSON's third coordinate with `properties.altitude_reference` naming the
//! datum (RFC 7946 prescribes ellipsoidal heights; we state ours instead of converting with a geoid).

use serde_json::{json, Value};
use uavplan_core::airspace::Airspace;
use uavplan_core::geo::Georef;
use uavplan_core::geom::{dist, lerp, P3};
use uavplan_core::mission::Mission;
use uavplan_core::terrain::Terrain;
use uavplan_core::verify::{verify_banded, Band, Verification};

pub mod files;
pub mod flight;
pub mod mission;
mod offset;
pub mod scene;
pub mod sprayer;
pub mod wpml;
pub mod zones;

/// Douglas–Peucker in 3D: the vertices whose removal moves the polyline by at most `tol` metres.
pub fn douglas_peucker(pts: &[P3], tol: f64) -> Vec<P3> {
    kept(pts, tol, &[]).into_iter().map(|i| pts[i]).collect()
}

/// The indices Douglas–Peucker keeps at `tol`, the end points and every index in `pins` included
/// (each stretch between two kept pins is simplified on its own).
fn kept(pts: &[P3], tol: f64, pins: &[usize]) -> Vec<usize> {
    if pts.len() <= 2 {
        return (0..pts.len()).collect();
    }
    let mut keep = vec![false; pts.len()];
    keep[0] = true;
    keep[pts.len() - 1] = true;
    for &p in pins.iter().filter(|&&p| p < pts.len()) {
        keep[p] = true;
    }
    let anchors: Vec<usize> = (0..pts.len()).filter(|&i| keep[i]).collect();
    let mut stack: Vec<(usize, usize)> = anchors.windows(2).map(|w| (w[0], w[1])).collect();
    while let Some((a, b)) = stack.pop() {
        let (mut worst, mut at) = (0.0, a);
        for i in a + 1..b {
            let d = point_segment(&pts[i], &pts[a], &pts[b]);
            if d > worst {
                worst = d;
                at = i;
            }
        }
        if worst > tol {
            keep[at] = true;
            stack.push((a, at));
            stack.push((at, b));
        }
    }
    (0..pts.len()).filter(|&i| keep[i]).collect()
}

fn point_segment(p: &P3, a: &P3, b: &P3) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let ap = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
    let l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    let t = if l2 > 0.0 {
        ((ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    dist(p, &lerp(a, b, t))
}

/// A simplified polyline with its verification.
#[derive(Clone, Debug)]
pub struct Simplified {
    /// The waypoints.
    pub points: Vec<P3>,
    /// The index in the original polyline of each of them.
    pub kept: Vec<usize>,
    /// The tolerance that produced them (0 = unchanged).
    pub tolerance_m: f64,
    /// The verifier's verdict on them.
    pub verification: Verification,
}

/// Simplifies `pts` for `mission` (and clear of `airspace`) without losing feasibility, keeping
/// the ends of every band in `bands` (a coverage mission's segments) and holding each band's stretch
/// to its own height band ([`verify_banded`]):
/// - with `tolerance_m`, Douglas–Peucker at that tolerance, halved until the result verifies
///   (down to 1 cm, then the original);
/// - with `max_waypoints`, the smallest tolerance (doubling from 1 cm) that reaches at most that many
///   waypoints; where that cuts into the clearance, the interior waypoints are lifted by the deficit
///   (up to four times) and verified again; refused (`Err`) when it still does not verify, or when
///   the pins alone are more waypoints than that.
///
/// The original is returned unchanged when neither is given.
pub fn simplify(
    terrain: &dyn Terrain,
    mission: &Mission,
    airspace: &Airspace,
    pts: &[P3],
    bands: &[Band],
    tolerance_m: Option<f64>,
    max_waypoints: Option<usize>,
) -> Result<Simplified, String> {
    let pins: Vec<usize> = bands.iter().flat_map(|b| [b.from, b.to]).collect();
    let pins = &pins[..];
    let check = |kept: Vec<usize>, lift: f64, t: f64| {
        let last = kept.len().saturating_sub(1);
        let p: Vec<P3> = (kept.iter().enumerate())
            .map(|(k, &i)| {
                let mut q = pts[i];
                if k > 0 && k < last {
                    q[2] = (q[2] + lift).min(terrain.extent().z);
                }
                q
            })
            .collect();
        let at = |i: usize| kept.binary_search(&i).unwrap_or_else(|k| k);
        let local: Vec<Band> = (bands.iter())
            .map(|b| Band {
                from: at(b.from),
                to: at(b.to),
                ..*b
            })
            .collect();
        let v = verify_banded(terrain, mission, airspace, &p, &local);
        Simplified {
            points: p,
            kept,
            tolerance_m: t,
            verification: v,
        }
    };
    let all: Vec<usize> = (0..pts.len()).collect();
    let original_ok = verify_banded(terrain, mission, airspace, pts, bands).feasible;
    if let Some(n) = max_waypoints {
        if pts.len() <= n {
            return Ok(check(all, 0.0, 0.0));
        }
        let anchors = kept(pts, f64::INFINITY, pins).len();
        if anchors > n.max(2) {
            return Err(format!("this mission keeps its {anchors} segment ends (where spraying starts or stops and the legs meet): ask for at least {anchors} waypoints"));
        }
        let mut t = 0.01;
        loop {
            let s = kept(pts, t, pins);
            if s.len() <= n.max(2) {
                return lifted_until_verified(s, t, n, original_ok, mission, &check);
            }
            t *= 2.0;
        }
    }
    if let Some(tol) = tolerance_m {
        let mut t = tol;
        while t >= 0.01 {
            let r = check(kept(pts, t, pins), 0.0, t);
            if r.verification.feasible || !original_ok {
                return Ok(r);
            }
            t /= 2.0;
        }
    }
    Ok(check(all, 0.0, 0.0))
}

/// Dropping vertices cuts corners: lifts the interior vertices by the clearance deficit (plus 0.5 m)
/// and verifies again, a few times, staying under the box ceiling.
fn lifted_until_verified(
    s: Vec<usize>,
    t: f64,
    n: usize,
    original_ok: bool,
    mission: &Mission,
    check: &dyn Fn(Vec<usize>, f64, f64) -> Simplified,
) -> Result<Simplified, String> {
    let mut lift = 0.0;
    let mut r = check(s.clone(), lift, t);
    for _ in 0..4 {
        if r.verification.feasible || !original_ok {
            return Ok(r);
        }
        lift += (mission.min_clearance_m() - r.verification.min_clearance_m + 0.5).max(0.5);
        r = check(s.clone(), lift, t);
    }
    if r.verification.feasible || !original_ok {
        return Ok(r);
    }
    Err(format!(
        "no simplification to at most {n} waypoints keeps the path clear of the terrain: at tolerance {t:.2} m it has {} waypoints and is not verified; ask for more waypoints",
        r.points.len()
    ))
}

/// Geodetic waypoints `(lat, lon, alt_m)`.
pub fn geodetic(origin: &dyn Georef, pts: &[P3]) -> Vec<(f64, f64, f64)> {
    pts.iter().map(|p| origin.to_wgs84(*p)).collect()
}

/// GeoJSON Feature with a 3D LineString; without a geo-reference, local coordinates marked as such.
pub fn geojson(origin: Option<&dyn Georef>, pts: &[P3], properties: Value) -> Value {
    let (coords, crs): (Vec<Value>, String) = match origin {
        Some(o) => (
            geodetic(o, pts)
                .into_iter()
                .map(|(lat, lon, alt)| json!([lon, lat, alt]))
                .collect(),
            format!("WGS84 lon/lat; {}", o.altitude_reference()),
        ),
        None => (
            pts.iter().map(|p| json!(p)).collect(),
            "LOCAL metres x east, y north, z up (no mission.origin): NOT longitude/latitude".into(),
        ),
    };
    let mut props = properties;
    if let Some(m) = props.as_object_mut() {
        m.insert("coordinates_reference".into(), json!(crs));
        m.insert(
            "altitude_reference".into(),
            json!(if origin.is_some() { "amsl" } else { "local_z" }),
        );
    }
    json!({"type": "Feature", "geometry": {"type": "LineString", "coordinates": coords}, "properties": props})
}

/// KML document with a LineString in `altitudeMode absolute` (and nothing beside it).
pub fn kml(origin: &dyn Georef, pts: &[P3], name: &str) -> String {
    let scene = scene::Scene {
        airspace: &Airspace::default(),
        via: &[],
        segments: &[],
        sortie_of: &[],
        field: None,
        top: 0.0,
        unverified: None,
    };
    scene::kml_scene(origin, pts, name, &scene)
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavplan_core::geo::Origin;
    use uavplan_core::terrain::{Extent, Peak, Peaks};

    fn setup() -> (Peaks, Mission, Vec<P3>) {
        let t = Peaks::new(
            Extent {
                x: 100.0,
                y: 100.0,
                z: 400.0,
            },
            vec![Peak {
                center: [50.0, 50.0],
                height: 60.0,
                spread: [10.0, 10.0],
            }],
        );
        let m = Mission::new(&t, [0.0, 50.0, 10.0], [100.0, 50.0, 10.0], 2.0, None).unwrap();
        // an arc over the hill, 101 vertices, 5 m above the summit
        let pts: Vec<P3> = (0..=100)
            .map(|i| {
                let x = i as f64;
                [
                    x,
                    50.0,
                    10.0 + 55.0 * (std::f64::consts::PI * x / 100.0).sin(),
                ]
            })
            .collect();
        (t, m, pts)
    }

    #[test]
    fn douglas_peucker_keeps_end_points_and_respects_the_tolerance() {
        let (_, _, pts) = setup();
        let s = douglas_peucker(&pts, 0.5);
        assert_eq!((s[0], *s.last().unwrap()), (pts[0], pts[100]));
        assert!(s.len() < pts.len());
        for p in &pts {
            let d = s
                .windows(2)
                .map(|w| point_segment(p, &w[0], &w[1]))
                .fold(f64::INFINITY, f64::min);
            assert!(d <= 0.5 + 1e-9);
        }
    }

    #[test]
    fn simplification_never_returns_an_unverified_path_when_the_original_is_verified() {
        let (t, m, pts) = setup();
        assert!(uavplan_core::verify::verify_polyline(&t, &m, &pts).feasible);
        for tol in [0.1, 1.0, 5.0, 20.0, 60.0] {
            let s = simplify(&t, &m, &Airspace::default(), &pts, &[], Some(tol), None).unwrap();
            assert!(s.verification.feasible, "tolerance {tol}");
            assert!(s.tolerance_m <= tol);
        }
        let s = simplify(&t, &m, &Airspace::default(), &pts, &[], None, Some(12)).unwrap();
        assert!(s.points.len() <= 12 && s.verification.feasible);
        assert!(
            simplify(&t, &m, &Airspace::default(), &pts, &[], None, Some(2)).is_err(),
            "two waypoints would cut through the hill"
        );
    }

    /// Bands between consecutive `pins` at the mission's own clearance.
    fn pinned(m: &Mission, pins: &[usize]) -> Vec<Band> {
        (pins.windows(2))
            .map(|w| Band {
                from: w[0],
                to: w[1],
                clearance: m.min_clearance_m(),
                ceiling: m.max_agl_m(),
            })
            .collect()
    }

    #[test]
    fn pinned_vertices_survive_every_simplification() {
        let (t, m, pts) = setup();
        let s = simplify(
            &t,
            &m,
            &Airspace::default(),
            &pts,
            &pinned(&m, &[17, 60]),
            None,
            Some(8),
        )
        .unwrap();
        assert!(s.kept.contains(&17) && s.kept.contains(&60) && s.points.len() <= 8);
        assert_eq!(s.points.len(), s.kept.len());
        assert!(simplify(
            &t,
            &m,
            &Airspace::default(),
            &pts,
            &pinned(&m, &[5, 6, 7]),
            None,
            Some(4)
        )
        .is_err());
        assert!(kept(&pts, 1e9, &[40]) == vec![0, 40, 100]);
    }

    #[test]
    fn geojson_and_kml_round_trip_coordinates_with_absolute_altitudes() {
        let (_, _, pts) = setup();
        let o = Origin {
            lat: 48.1,
            lon: 11.5,
            alt_m: 520.0,
        };
        let g = geojson(Some(&o), &pts, json!({"length_m": 1.0}));
        assert_eq!(
            (g["type"].as_str(), g["geometry"]["type"].as_str()),
            (Some("Feature"), Some("LineString"))
        );
        let c0 = &g["geometry"]["coordinates"][0];
        let (el, eo, ea) = o.to_wgs84(pts[0]);
        assert!(
            (c0[0].as_f64().unwrap() - eo).abs() < 1e-9
                && (c0[1].as_f64().unwrap() - el).abs() < 1e-9
                && c0[2].as_f64() == Some(ea)
        );
        let local = geojson(None, &pts, json!({}));
        assert!(local["properties"]["coordinates_reference"]
            .as_str()
            .unwrap()
            .starts_with("LOCAL"));
        let k = kml(&o, &pts, "a <b>");
        assert!(k.contains("<altitudeMode>absolute</altitudeMode>") && k.contains("a &lt;b&gt;"));
        let first = k
            .split("<coordinates>")
            .nth(1)
            .unwrap()
            .split(' ')
            .next()
            .unwrap();
        let v: Vec<f64> = first.split(',').map(|x| x.parse().unwrap()).collect();
        assert!((v[0] - eo).abs() < 1e-8 && (v[1] - el).abs() < 1e-8);
    }
}
