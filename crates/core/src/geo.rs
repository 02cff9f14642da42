//! Geo-referencing: the local frame (x east, y north, z up, metres) anchored at a WGS84 origin.
//!
//! Convention ("local level"): horizontal positions are East/North coordinates in the tangent plane
//! at the origin (exact WGS84 ellipsoid → ECEF → ENU transform); the altitude is `origin.alt_m + z`
//! in the origin's vertical datum (AMSL, as the mission gives it). So `z` is height above the datum of
//! the origin, not above the tangent plane, whose drop below the horizon (d²/2R, 2 m at 5 km) would
//! otherwise put far waypoints too high.
//!
//! Error: the ENU transform is exact; the only approximation is reading tangent-plane distances as
//! distances on the ground, which differ by about d³/(3R²): 1 mm at 5 km, 8 mm at 10 km (the largest
//! planning box, `limits`, is far below that). Tests check round trips to 1e−9° and known pairs
//! (0.001° of longitude at the equator = 111.3195 m).

use serde::{Deserialize, Serialize};

/// WGS84 semi-major axis (m).
const A: f64 = 6_378_137.0;
/// WGS84 flattening.
const F: f64 = 1.0 / 298.257_223_563;

fn e2() -> f64 {
    F * (2.0 - F)
}

/// A WGS84 position: latitude and longitude in degrees, altitude in metres (AMSL).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields)]
pub struct Origin {
    /// Latitude (°, −90…90).
    pub lat: f64,
    /// Longitude (°, −180…180).
    pub lon: f64,
    /// Altitude of the local frame's z = 0 (m above mean sea level).
    pub alt_m: f64,
}

fn ecef(lat: f64, lon: f64, h: f64) -> [f64; 3] {
    let (p, l) = (lat.to_radians(), lon.to_radians());
    let n = A / (1.0 - e2() * p.sin().powi(2)).sqrt();
    [
        (n + h) * p.cos() * l.cos(),
        (n + h) * p.cos() * l.sin(),
        (n * (1.0 - e2()) + h) * p.sin(),
    ]
}

fn geodetic(x: [f64; 3]) -> (f64, f64, f64) {
    let lon = x[1].atan2(x[0]);
    let p = x[0].hypot(x[1]);
    let mut lat = x[2].atan2(p * (1.0 - e2()));
    let mut h = 0.0;
    for _ in 0..8 {
        let n = A / (1.0 - e2() * lat.sin().powi(2)).sqrt();
        h = p / lat.cos() - n;
        lat = x[2].atan2(p * (1.0 - e2() * n / (n + h)));
    }
    (lat.to_degrees(), lon.to_degrees(), h)
}

/// Places local points `[x, y, z]` on WGS 84 as `(lat, lon, alt_m)`: `mission.origin` ([`Origin`])
/// does, and so does the frame of a geo-referenced DEM ([`crate::dem::Projector`]).
pub trait Georef: Send + Sync {
    /// `(lat, lon, alt_m)` of local point `p`.
    fn to_wgs84(&self, p: [f64; 3]) -> (f64, f64, f64);
    /// What `alt_m` is measured from, for the files that say so.
    fn altitude_reference(&self) -> &'static str;
}

impl Georef for Origin {
    fn to_wgs84(&self, p: [f64; 3]) -> (f64, f64, f64) {
        Origin::to_wgs84(self, p)
    }
    fn altitude_reference(&self) -> &'static str {
        "altitude = origin.alt_m + z (AMSL), not ellipsoidal"
    }
}

impl Origin {
    /// `(lat, lon, alt_m)` of local point `p`.
    pub fn to_wgs84(&self, p: [f64; 3]) -> (f64, f64, f64) {
        let (s0, c0) = self.lat.to_radians().sin_cos();
        let (sl, cl) = self.lon.to_radians().sin_cos();
        let o = ecef(self.lat, self.lon, 0.0);
        let (e, n) = (p[0], p[1]);
        let d = [-sl * e - s0 * cl * n, cl * e - s0 * sl * n, c0 * n];
        let (lat, lon, _) = geodetic([o[0] + d[0], o[1] + d[1], o[2] + d[2]]);
        (lat, lon, self.alt_m + p[2])
    }

    /// Tangent-plane East/North of the ellipsoid point at `(lat, lon)`.
    fn project(&self, lat: f64, lon: f64) -> (f64, f64) {
        let (s0, c0) = self.lat.to_radians().sin_cos();
        let (sl, cl) = self.lon.to_radians().sin_cos();
        let (o, q) = (ecef(self.lat, self.lon, 0.0), ecef(lat, lon, 0.0));
        let d = [q[0] - o[0], q[1] - o[1], q[2] - o[2]];
        (
            -sl * d[0] + cl * d[1],
            -s0 * cl * d[0] - s0 * sl * d[1] + c0 * d[2],
        )
    }

    /// The local point of `(lat, lon, alt_m)`: the exact inverse of [`Origin::to_wgs84`], found by a
    /// few fixed-point steps from the projection of the ellipsoid point (the map is nearly the identity).
    pub fn to_local(&self, lat: f64, lon: f64, alt_m: f64) -> [f64; 3] {
        let (te, tn) = self.project(lat, lon);
        let (mut e, mut n) = (te, tn);
        for _ in 0..6 {
            let (la, lo, _) = self.to_wgs84([e, n, 0.0]);
            let (pe, pn) = self.project(la, lo);
            e += te - pe;
            n += tn - pn;
        }
        [e, n, alt_m - self.alt_m]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_thousandth_of_a_degree_of_longitude_at_the_equator_is_111_3195_metres() {
        let o = Origin {
            lat: 0.0,
            lon: 0.0,
            alt_m: 0.0,
        };
        let (lat, lon, _) = o.to_wgs84([111.319_491, 0.0, 0.0]);
        assert!(
            (lon - 0.001).abs() < 1e-8 && lat.abs() < 1e-9,
            "{lat} {lon}"
        );
        // one metre north at 45°: the meridian radius there is 6 367 381.8 m → 8.998e−6 °
        let o = Origin {
            lat: 45.0,
            lon: 7.0,
            alt_m: 300.0,
        };
        let (lat, lon, alt) = o.to_wgs84([0.0, 1.0, 12.0]);
        let want = (1.0f64 / 6_367_381.8).to_degrees();
        assert!(
            (lat - 45.0 - want).abs() < 1e-10,
            "{lat} vs {}",
            45.0 + want
        );
        assert!((lon - 7.0).abs() < 1e-12 && (alt - 312.0).abs() < 1e-12);
    }

    #[test]
    fn local_to_wgs84_and_back_round_trips_to_a_nanodegree_over_ten_kilometres() {
        for o in [
            Origin {
                lat: 52.1,
                lon: 5.2,
                alt_m: 3.0,
            },
            Origin {
                lat: -33.9,
                lon: 151.2,
                alt_m: 40.0,
            },
            Origin {
                lat: 64.0,
                lon: -21.9,
                alt_m: 10.0,
            },
        ] {
            for p in [
                [0.0, 0.0, 0.0],
                [10_000.0, 0.0, 50.0],
                [-7000.0, 7000.0, 120.0],
                [500.0, -10_000.0, 5.0],
            ] {
                let (lat, lon, alt) = o.to_wgs84(p);
                let q = o.to_local(lat, lon, alt);
                let (lat2, lon2, _) = o.to_wgs84(q);
                assert!(
                    (lat - lat2).abs() < 1e-9 && (lon - lon2).abs() < 1e-9,
                    "{o:?} {p:?}"
                );
                assert!(
                    (q[0] - p[0]).abs() < 1e-4
                        && (q[1] - p[1]).abs() < 1e-4
                        && (q[2] - p[2]).abs() < 1e-9,
                    "{p:?} → {q:?}"
                );
            }
        }
    }
}
