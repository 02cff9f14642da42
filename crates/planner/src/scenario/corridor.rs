//! `mission.coverage.corridor`: a corridor scan instead of a `field` — lines parallel to a polyline
//! (a hedge, a canal, a pipeline) over a strip `width_m` wide ([`uavplan_core::coverage::corridor`]).
//! The strip's outline becomes the coverage's field (its exclusions, zones, metrics and exports).
//! `angle_deg` and `headland_m` have no meaning for it and are refused.

use super::checks::Errors;
use super::coverage::{CoverageDto, GivenRing, LonLat, PolygonDto};
use super::place::Place;
use serde::{Deserialize, Serialize};
use uavplan_core::coverage::corridor::{outline, Corridor};
use uavplan_core::coverage::P2;
use utoipa::ToSchema;

/// Widest corridor (m).
pub const MAX_CORRIDOR_WIDTH_M: f64 = 5_000.0;

pub(super) const PTR: &str = "#/mission/coverage/corridor";

/// A polyline: `[[x, y], …]` in the local frame or `[{"lon", "lat"}, …]` (WGS 84; needs a
/// geo-referenced terrain or `mission.origin`).
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(untagged)]
pub enum LineDto {
    /// Local vertices `[x, y]` (m).
    #[schema(value_type = Vec<Vec<f64>>)]
    Local(Vec<[f64; 2]>),
    /// WGS 84 vertices.
    Geo(Vec<LonLat>),
}

/// `mission.coverage.corridor` as sent.
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CorridorDto {
    /// The centre line: at least 2 vertices, segments of at least 1 m, bends of at most 120°.
    pub line: LineDto,
    /// The strip's whole width (m), centred on the line, in [0.1, 5000].
    pub width_m: f64,
}

/// The corridor of `c` and its outline as the field's ring, or None with the problems recorded.
pub(super) fn parse(
    c: &CorridorDto,
    dto: &CoverageDto,
    place: &Place,
    errs: &mut Errors,
) -> Option<(Corridor, GivenRing)> {
    for (name, given) in [
        ("angle_deg", dto.angle_deg.is_some()),
        ("headland_m", dto.headland_m.is_some_and(|h| h != 0.0)),
    ] {
        if given {
            errs.push(
                format!("#/mission/coverage/{name}"),
                format!("{name} is not used by a corridor scan (its lines follow corridor.line): remove it"),
            );
        }
    }
    let ok = errs.finite_in(
        &format!("{PTR}/width_m"),
        c.width_m,
        0.1,
        MAX_CORRIDOR_WIDTH_M,
        "width_m",
    );
    let poly = match &c.line {
        LineDto::Local(v) => PolygonDto::Local(v.clone()),
        LineDto::Geo(v) => PolygonDto::Geo(v.clone()),
    };
    let at = (format!("{PTR}/line"), "the corridor's line");
    let line = super::coverage::rings(&poly, (&at.0, at.1), place, errs)?.remove(0);
    super::coverage::check_on_terrain(&line, place, errs);
    if !ok {
        return None;
    }
    let corridor = Corridor::new(line.local, c.width_m)
        .map_err(|e| {
            let ptr = e.vertex.map_or(at.0.clone(), |i| format!("{}/{i}", at.0));
            errs.push(ptr, e.detail);
        })
        .ok()?;
    let ring = outline(&corridor);
    if let Some(p) = ring.iter().find(|p| !place.inside(**p)) {
        errs.push(
            PTR,
            format!(
                "the corridor's outline (its line widened by width_m / 2 = {}) leaves the terrain at ({:.1}, {:.1}), which spans {}: move the line or narrow width_m",
                c.width_m / 2.0, p[0], p[1], place.extent_text()
            ),
        );
        return None;
    }
    Some((corridor, outline_ring(ring)))
}

fn outline_ring(local: Vec<P2>) -> GivenRing {
    GivenRing {
        ptr: PTR.into(),
        what: "the corridor's outline".into(),
        local,
        lonlat: None,
    }
}
