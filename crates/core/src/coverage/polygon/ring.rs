//! Rings: the point type, the orientation and crossing tests, and the validation of one ring.
//! Which pairs of edges touch is found with the candidates of a [`Grid`] (a loop over every pair
//! for small rings): the same first pair as that loop, in about linear time.

use crate::crossings::Candidates;

/// A point `[x, y]` of the local frame (m).
pub type P2 = [f64; 2];

/// Which ring of a field a validation error is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ring {
    /// The field's boundary.
    Outer,
    /// Exclusion `i`.
    Hole(usize),
}

/// What is wrong with a polygon: the ring, the vertex when one is to blame, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct PolygonError {
    /// The ring.
    pub ring: Ring,
    /// The offending vertex index (after dropping a closing duplicate), if any.
    pub vertex: Option<usize>,
    /// What is wrong, with the values.
    pub detail: String,
}

pub(super) fn err(ring: Ring, vertex: Option<usize>, detail: impl Into<String>) -> PolygonError {
    PolygonError {
        ring,
        vertex,
        detail: detail.into(),
    }
}

/// Twice the signed area of a ring (positive when counter-clockwise).
pub fn signed_area2(r: &[P2]) -> f64 {
    (0..r.len())
        .map(|i| {
            let (a, b) = (r[i], r[(i + 1) % r.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

fn cross(o: P2, a: P2, b: P2) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// True when the closed segments `ab` and `cd` share a point.
fn segments_touch(a: P2, b: P2, c: P2, d: P2) -> bool {
    let (d1, d2) = (cross(c, d, a), cross(c, d, b));
    let (d3, d4) = (cross(a, b, c), cross(a, b, d));
    let on = |p: P2, q: P2, r: P2| {
        r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on(c, d, a))
        || (d2 == 0.0 && on(c, d, b))
        || (d3 == 0.0 && on(a, b, c))
        || (d4 == 0.0 && on(a, b, d))
}

/// Even–odd point-in-ring test.
pub fn inside_ring(r: &[P2], p: P2) -> bool {
    let mut inside = false;
    for i in 0..r.len() {
        let (a, b) = (r[i], r[(i + 1) % r.len()]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
        {
            inside = !inside;
        }
    }
    inside
}

/// Drops a closing duplicate and checks one ring on its own.
pub(super) fn clean_ring(ring: Ring, mut r: Vec<P2>) -> Result<Vec<P2>, PolygonError> {
    if let Some(i) = r
        .iter()
        .position(|p| !(p[0].is_finite() && p[1].is_finite()))
    {
        return Err(err(ring, Some(i), "coordinates must be finite numbers"));
    }
    if r.len() > 1 && r.first() == r.last() {
        r.pop();
    }
    if r.len() < 3 {
        return Err(err(
            ring,
            None,
            format!(
                "a polygon needs at least 3 distinct vertices, got {}",
                r.len()
            ),
        ));
    }
    for i in 0..r.len() {
        if r[i] == r[(i + 1) % r.len()] {
            return Err(err(
                ring,
                Some((i + 1) % r.len()),
                "repeats the previous vertex",
            ));
        }
    }
    let n = r.len();
    if let Some((i, j)) = first_touch(&r) {
        return Err(err(
            ring,
            Some(j),
            format!(
                "edge {j}→{} crosses or touches edge {i}→{}: the ring must be simple",
                (j + 1) % n,
                (i + 1) % n
            ),
        ));
    }
    if signed_area2(&r).abs() < 1e-6 {
        return Err(err(ring, None, "the polygon has no area"));
    }
    Ok(r)
}

/// The first pair of edges `(i, j)`, `i + 1 < j`, not neighbours through the closing vertex, of
/// the ring `r` (no repeated vertex) that touch, in the order of a loop over `i` and then `j`.
pub(super) fn first_touch(r: &[P2]) -> Option<(usize, usize)> {
    first_touch_among(r, &Candidates::of_rings(&[r], r.len() * r.len()))
}

/// [`first_touch`] testing the pairs `candidates` gives.
pub(super) fn first_touch_among(r: &[P2], candidates: &Candidates) -> Option<(usize, usize)> {
    let n = r.len();
    let mut near = Vec::new();
    (0..n).find_map(|i| {
        candidates.near(i, &mut near);
        near.iter()
            // adjacent edges share a vertex by construction; skip them
            .filter(|&&j| j > i + 1 && !(i == 0 && j == n - 1))
            .find(|&&j| segments_touch(r[i], r[(i + 1) % n], r[j], r[(j + 1) % n]))
            .map(|&j| (i, j))
    })
}

/// True when some edge of `a` touches some edge of `b`.
pub(super) fn rings_touch(a: &[P2], b: &[P2]) -> bool {
    rings_touch_among(a, b, &Candidates::of_rings(&[a, b], a.len() * b.len()))
}

/// [`rings_touch`] testing the pairs `candidates` gives (edges of `b` numbered after `a`'s).
pub(super) fn rings_touch_among(a: &[P2], b: &[P2], candidates: &Candidates) -> bool {
    let mut near = Vec::new();
    (0..a.len()).any(|i| {
        candidates.near(i, &mut near);
        near.iter().filter(|&&j| j >= a.len()).any(|&j| {
            let j = j - a.len();
            segments_touch(a[i], a[(i + 1) % a.len()], b[j], b[(j + 1) % b.len()])
        })
    })
}
