//! Inputs that cannot be silently misread (docs/terrain.md, "Points that cannot be misread"):
//!
//! - Over a geo-referenced terrain, the bare points of one request field (start, goal, end, the via
//!   list, a field or exclusion ring, one zone's centre or vertices) look like lon/lat when every
//!   `|x| ≤ 180` and `|y| ≤ 90` and either every point lies outside the terrain's local box or at
//!   least one of them, read as (lon, lat), lies on the terrain. They are refused with a hint.
//! - A zone (one `no_fly` entry, or one GeoJSON feature: all its polygons) wholly outside the
//!   terrain is refused: it could never matter, and is usually a mistake (swapped lon and lat).
//!   Fields and exclusions wholly outside are refused by [`super::coverage`] with the same words.
//!
//! Points over nodata are refused where they are placed ([`super::place`], and the mission check in
//! `uavplan_core::mission`).

#[cfg(test)]
mod tests;

use super::airspace::Parsed;
use super::checks::Errors;
use super::place::{Place, P2};

/// True when the bare points `pts` of one request field look like lon/lat (see the module docs).
pub(crate) fn looks_like_lonlat(place: &Place, pts: &[P2]) -> bool {
    let in_range = |p: &P2| p[0].abs() <= 180.0 && p[1].abs() <= 90.0;
    if !place.is_geo() || pts.is_empty() || !pts.iter().all(in_range) {
        return false;
    }
    pts.iter().all(|p| !place.inside(*p))
        || pts
            .iter()
            .any(|p| place.local_of(p[0], p[1]).is_some_and(|q| place.inside(q)))
}

/// Records at `ptr` that the bare points `pts` of `what` look like lon/lat, when they do, saying
/// what to give instead (`form`: e.g. ` with "alt_m" or "agl_m"`); true then.
pub(crate) fn refuse_lonlat(
    place: &Place,
    (ptr, what): (&str, &str),
    pts: &[P2],
    form: &str,
    errs: &mut Errors,
) -> bool {
    if !looks_like_lonlat(place, pts) {
        return false;
    }
    let first = pts[0];
    let count = match pts.len() {
        1 => String::new(),
        n => format!(" ({n} points)"),
    };
    errs.push(
        ptr,
        format!(
            "{what} at ({}, {}){count} looks like lon/lat: give {{\"lon\", \"lat\"}}{form}; bare numbers are local metres (x east, y north), and the terrain spans {}",
            first[0],
            first[1],
            place.extent_text()
        ),
    );
    true
}

/// What to say of `what` at `ptr` lying wholly outside the terrain; `pts` are some of its local
/// points, to tell whether swapping lon and lat would put it on the terrain.
pub(crate) fn outside_text(place: &Place, what: &str, pts: &[P2]) -> String {
    let swapped = pts.iter().any(|p| {
        place
            .lonlat_of(*p)
            .and_then(|(lon, lat)| place.local_of(lat, lon))
            .is_some_and(|q| place.inside(q))
    });
    let hint = if swapped {
        "; with lon and lat swapped it would lie on the terrain: lon comes first ([lon, lat], {\"lon\", \"lat\"})"
    } else {
        ""
    };
    format!(
        "{what} lies wholly outside the terrain, which spans {}{hint}",
        place.extent_text()
    )
}

/// Refuses every request entry (one pointer) whose zones all lie wholly outside the terrain.
pub(crate) fn zones_outside(place: &Place, parsed: &Parsed, errs: &mut Errors) {
    let zones = &parsed.airspace.zones;
    let mut k = 0;
    while k < zones.len() {
        let ptr = &parsed.pointers[k];
        let end = k + parsed.pointers[k..]
            .iter()
            .take_while(|p| *p == ptr)
            .count();
        if zones[k..end]
            .iter()
            .all(|z| z.gap_to_box(place.bbox()) > 0.0)
        {
            let pts = match &zones[k].shape {
                uavplan_core::airspace::Shape::Disc { center, .. } => vec![*center],
                uavplan_core::airspace::Shape::Polygon { vertices } => vertices.clone(),
            };
            let what = format!("{} ({ptr})", zones[k].label(k));
            let detail = outside_text(place, &what, &pts);
            errs.push(
                ptr.clone(),
                format!("{detail}; a zone partly over the terrain is kept"),
            );
        }
        k = end;
    }
}
