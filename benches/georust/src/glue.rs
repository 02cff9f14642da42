//! The code uavplan would need to replace each hand-written piece with georust: this file is what
//! the "glue LoC" column counts (per piece, between the `// == piece:` markers; blank lines and
//! comments not counted, `python3 loc.py`). Each function returns what ours returns, in our types,
//! so that the study compares like with like.

use crate::airspace::{Shape, Zone, P2};
use ::geo::algorithm::buffer::{BufferStyle, LineJoin};
use ::geo::{
    Area, BooleanOps, Buffer, Contains, Coord, LineString, MultiLineString, MultiPolygon, Polygon,
    Validation,
};

// == piece: offset (export/offset + crossings: the fence outline of a buffered polygon zone)

/// The counter-clockwise ring `v` grown by `b > 0` as one simple counter-clockwise ring (first
/// vertex not repeated): geo's round-joined buffer, [`crate::zones::DISC_VERTICES`] chords
/// per turn like ours, its largest polygon's exterior (holes the buffer closes off are filled, as
/// ours fills them).
pub fn geo_offset(v: &[P2], b: f64) -> Vec<P2> {
    let n = crate::zones::DISC_VERTICES as f64;
    let style = BufferStyle::new(b).line_join(LineJoin::Round(std::f64::consts::TAU / n));
    let grown = polygon(v, &[]).buffer_with_style(style);
    let Some(biggest) = grown
        .0
        .iter()
        .max_by(|x, y| x.unsigned_area().total_cmp(&y.unsigned_area()))
    else {
        return Vec::new();
    };
    let mut ring: Vec<P2> = biggest.exterior().0.iter().map(|c| [c.x, c.y]).collect();
    ring.pop(); // geo closes rings
    ring
}

// == piece: crossings (the candidate pairs of a segment set, here with the crossing itself)

/// A segment and its index, for geo's sweep.
#[derive(Clone, Copy)]
pub struct Seg(pub usize, pub ::geo::Line<f64>);

impl ::geo::algorithm::sweep::Cross for Seg {
    type Scalar = f64;
    fn line(&self) -> ::geo::Line<f64> {
        self.1
    }
}

/// Every pair of segments of `segs` that meet (geo's Bentley–Ottmann-style sweep, robust
/// predicates), as `(i, j)` with `i < j`.
pub fn geo_meeting_pairs(segs: &[(P2, P2)]) -> Vec<(usize, usize)> {
    let lines = segs
        .iter()
        .enumerate()
        .map(|(i, &(a, b))| Seg(i, ::geo::Line::new(coord(a), coord(b))));
    ::geo::Intersections::from_iter(lines)
        .map(|(a, b, _)| (a.0.min(b.0), a.0.max(b.0)))
        .collect()
}

// == piece: validation (coverage/polygon Region::new, scenario check_ring: geo's rules)

/// The field as a geo polygon (rings closed by geo).
pub fn polygon(outer: &[P2], holes: &[Vec<P2>]) -> Polygon<f64> {
    let ring = |r: &[P2]| LineString::from(r.iter().map(|&p| coord(p)).collect::<Vec<_>>());
    Polygon::new(ring(outer), holes.iter().map(|h| ring(h)).collect())
}

fn coord(p: P2) -> Coord<f64> {
    Coord { x: p[0], y: p[1] }
}

/// geo's validation of a field: None when valid, else geo's message (it names the ring, and a
/// vertex only for a non-finite coordinate).
pub fn geo_validate(outer: &[P2], holes: &[Vec<P2>]) -> Option<String> {
    polygon(outer, holes)
        .check_validation()
        .err()
        .map(|e| e.to_string())
}

// == piece: validation-sweep (our rules, geo's sweep for the pairs)

/// The first pair of edges `(i, j)` (`i < j`, in the order of our loops) of the closed ring `v`
/// that meet other than as neighbours at their shared vertex: geo's sweep finds the meeting
/// pairs, our rule judges them (a neighbour may not fold back over the shared vertex). What
/// `clean_ring` and `check_ring` would call instead of their O(n²) loops.
pub fn geo_first_touch(v: &[P2]) -> Option<(usize, usize)> {
    let n = v.len();
    // a zero-length edge is its own pair, found at its turn (as check_ring's loop finds it)
    let zero = (0..n).find(|&i| v[i] == v[(i + 1) % n]).map(|i| (i, i));
    let segs: Vec<(P2, P2)> = (0..n).map(|i| (v[i], v[(i + 1) % n])).collect();
    let lines = segs
        .iter()
        .enumerate()
        .map(|(i, &(a, b))| Seg(i, ::geo::Line::new(coord(a), coord(b))));
    ::geo::Intersections::from_iter(lines)
        .filter(|(a, b, x)| {
            let (i, j) = (a.0.min(b.0), a.0.max(b.0));
            let neighbours = j == i + 1 || (i == 0 && j == n - 1);
            // neighbours may share their vertex only
            let one_point = match x {
                ::geo::LineIntersection::SinglePoint { is_proper, .. } => !is_proper,
                ::geo::LineIntersection::Collinear { intersection: l } => l.start == l.end,
            };
            !(neighbours && one_point)
        })
        .map(|(a, b, _)| match (a.0.min(b.0), a.0.max(b.0)) {
            (0, j) if j == n - 1 => (j, 0), // the closing neighbours, met at the last edge's turn
            p => p,
        })
        .chain(zero)
        .min()
}

// == piece: area-contains

/// The field's area (m²).
pub fn geo_area(p: &Polygon<f64>) -> f64 {
    p.unsigned_area()
}

/// True when `q` is in the field's interior (geo: boundary points are not contained).
pub fn geo_contains(p: &Polygon<f64>, q: P2) -> bool {
    p.contains(&::geo::Point::new(q[0], q[1]))
}

// == piece: chords (Frame::chords with and without headland, keep-out)

/// The chords of `poly` (in the rotated frame) on the line `v`, sorted: geo's clip of the line.
pub fn geo_chords(poly: &MultiPolygon<f64>, u_range: (f64, f64), v: f64) -> Vec<(f64, f64)> {
    let line = MultiLineString(vec![LineString::from(vec![
        coord([u_range.0 - 1.0, v]),
        coord([u_range.1 + 1.0, v]),
    ])]);
    let mut out: Vec<(f64, f64)> = poly
        .clip(&line, false)
        .0
        .iter()
        .filter_map(|l| {
            let (a, b) = (l.0.first()?, l.0.last()?);
            Some((a.x.min(b.x), a.x.max(b.x)))
        })
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// The headland region: the outer ring shrunk by `d` (geo's inward buffer, round joins at
/// [`crate::zones::DISC_VERTICES`] chords per turn), minus the holes.
pub fn geo_headland(outer: &[P2], holes: &[Vec<P2>], d: f64) -> MultiPolygon<f64> {
    let n = crate::zones::DISC_VERTICES as f64;
    let style = BufferStyle::new(-d).line_join(LineJoin::Round(std::f64::consts::TAU / n));
    let shrunk = polygon(outer, &[]).buffer_with_style(style);
    let holes = MultiPolygon(holes.iter().map(|h| polygon(h, &[])).collect());
    shrunk.difference(&holes)
}

/// The region minus the zones' widened shapes as polygons (a disc as the
/// [`crate::zones::outline`] 64-gon, a polygon as its offset outline): geo's difference.
pub fn geo_keep_out(region: &Polygon<f64>, zones: &[Zone], standoff: f64) -> MultiPolygon<f64> {
    let cut = MultiPolygon(
        zones
            .iter()
            .map(|z| {
                let z = Zone {
                    buffer: z.buffer + standoff,
                    ..z.clone()
                };
                polygon(&crate::zones::outline(&z), &[])
            })
            .collect(),
    );
    MultiPolygon(vec![region.clone()]).difference(&cut)
}

// == piece: geojson (scenario/airspace/geojson: the FeatureCollection into zones)

/// The collection's zones through the `geojson` crate, its positions through the same
/// `Place::geo_to_local` and rings through the same `check_ring` as ours; a problem is reported with the
/// pointer serde_path_to_error finds and geojson's message.
pub fn geo_geojson(g: &serde_json::Value, buffer: f64) -> Result<Vec<Zone>, Vec<(String, String)>> {
    use crate::scenario::checks::Errors;
    use crate::scenario::place::Place;
    use geojson::GeometryValue as G;
    const ROOT: &str = "#/airspace/geojson";
    let fc: geojson::FeatureCollection = serde_path_to_error::deserialize(g).map_err(|e| {
        use serde_path_to_error::Segment as S;
        let ptr: String = e
            .path()
            .iter()
            .map(|s| match s {
                S::Seq { index } => format!("/{index}"),
                S::Map { key } => format!("/{key}"),
                S::Enum { variant } => format!("/{variant}"),
                S::Unknown => "/?".to_string(),
            })
            .collect();
        vec![(format!("{ROOT}{ptr}"), e.into_inner().to_string())]
    })?;
    let terrain = crate::scenario::terrain();
    let place = Place { terrain: &terrain };
    // geojson 1.0 accepts a position of any length, even 0 or 1 numbers: checked here
    let position = |ptr: &str, p: &geojson::Position, errs: &mut Errors| {
        if !(2..=3).contains(&p.len()) {
            errs.push(ptr, "a position is [lon, lat] (degrees, WGS 84)");
            return None;
        }
        place.geo_to_local(ptr, ["0", "1"], (p[0], p[1]), errs)
    };
    let mut errs = Errors::default();
    let mut zones = Vec::new();
    for (i, f) in fc.features.iter().enumerate() {
        let ptr = format!("{ROOT}/features/{i}");
        let prop = |k: &str| {
            f.properties
                .as_ref()
                .and_then(|p| p.get(k))
                .filter(|v| !v.is_null())
        };
        let mut number = |k: &str| {
            prop(k).and_then(|v| {
                let n = v.as_f64();
                if n.is_none() {
                    errs.push(
                        format!("{ptr}/properties/{k}"),
                        format!("{k} must be a number"),
                    );
                }
                n
            })
        };
        let (floor, ceiling, radius) = (number("floor_m"), number("ceiling_m"), number("radius_m"));
        let name = prop("name").and_then(|v| v.as_str()).map(str::to_string);
        let Some((floor, ceiling)) = crate::scenario::airspace::band(
            &format!("{ptr}/properties"),
            floor,
            ceiling,
            &mut errs,
        ) else {
            continue;
        };
        let cptr = format!("{ptr}/geometry/coordinates");
        let ring = |rptr: &str, r: &[geojson::Position], errs: &mut Errors| {
            let pts: Vec<Option<P2>> = r
                .iter()
                .enumerate()
                .map(|(k, p)| position(&format!("{rptr}/{k}"), p, errs))
                .collect();
            let mut v: Vec<P2> = pts.into_iter().collect::<Option<_>>()?;
            if v.len() > 1 && v.first() == v.last() {
                v.pop();
            }
            crate::scenario::airspace::check_ring(rptr, &v, errs)
                .then_some(Shape::Polygon { vertices: v })
        };
        let shapes: Vec<Option<Shape>> = match f.geometry.as_ref().map(|g| &g.value) {
            Some(G::Polygon { coordinates: c }) if !c.is_empty() => {
                vec![ring(&format!("{cptr}/0"), &c[0], &mut errs)]
            }
            Some(G::MultiPolygon { coordinates: ps }) => ps
                .iter()
                .enumerate()
                .filter(|(_, c)| !c.is_empty())
                .map(|(k, c)| ring(&format!("{cptr}/{k}/0"), &c[0], &mut errs))
                .collect(),
            Some(G::Point { coordinates: p }) => {
                let c = position(&cptr, p, &mut errs);
                let r = match radius {
                    Some(r) if r.is_finite() && r > 0.0 => Some(r),
                    Some(r) => {
                        errs.push(
                            format!("{ptr}/properties/radius_m"),
                            format!("radius_m = {r} must be greater than 0"),
                        );
                        None
                    }
                    None => {
                        errs.push(
                            format!("{ptr}/properties/radius_m"),
                            "a Point zone needs a radius_m property (m)",
                        );
                        None
                    }
                };
                vec![c
                    .zip(r)
                    .map(|(center, radius)| Shape::Disc { center, radius })]
            }
            _ => {
                errs.push(format!("{ptr}/geometry"), "geometry must be a Polygon, MultiPolygon or Point (with a radius_m property) with its coordinates");
                continue;
            }
        };
        for shape in shapes.into_iter().flatten() {
            zones.push(Zone {
                name: name.clone(),
                shape,
                buffer,
                floor,
                ceiling,
            });
        }
    }
    if errs.list.is_empty() {
        Ok(zones)
    } else {
        Err(errs
            .list
            .into_iter()
            .map(|e| (e.pointer, e.detail))
            .collect())
    }
}
// == end

// == variant: offset through i_overlay directly, with its i64 engine (not counted: a probe of
// whether geo's snapping is what costs the exactness)

/// Like [`geo_offset`], through `i_overlay`'s outline with the `i64` integer engine.
pub fn iov64_offset(v: &[P2], b: f64) -> Vec<P2> {
    use i_overlay::mesh::float::outline::offset::OutlineOffset;
    use i_overlay::mesh::float::style::{LineJoin as J, OutlineStyle};
    use i_overlay::mesh::math::MathMode;
    let n = crate::zones::DISC_VERTICES as f64;
    let style = OutlineStyle::new(b)
        .line_join(J::Round(std::f64::consts::TAU / n))
        .math(MathMode::Float);
    let path: Vec<[f64; 2]> = v.to_vec();
    let shapes = path.outline_as::<i64>(&style);
    shapes
        .into_iter()
        .filter_map(|s| s.into_iter().next())
        .max_by(|x, y| {
            crate::signed_area2(x)
                .abs()
                .total_cmp(&crate::signed_area2(y).abs())
        })
        .unwrap_or_default()
}
