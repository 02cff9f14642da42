//! Geometry aliases: the only file that names `nalgebra` types directly.
//!
//! Local frame: x east, y north, z up, metres. Positions are [`Point`], differences [`Vector`].

/// Scalar type of the whole crate.
pub type Real = f64;
/// A position in the local frame (metres).
pub type Point = nalgebra::Point3<Real>;
/// A difference of two positions (metres).
pub type Vector = nalgebra::Vector3<Real>;

/// Builds a point from an `[x, y, z]` array.
#[inline]
pub fn point(p: [Real; 3]) -> Point {
    Point::new(p[0], p[1], p[2])
}

/// Euclidean distance between two points.
#[inline]
pub fn distance(a: &Point, b: &Point) -> Real {
    (b - a).norm()
}

/// Length of a polyline (sum of its segment lengths).
pub fn polyline_length(points: &[Point]) -> Real {
    points.windows(2).map(|w| distance(&w[0], &w[1])).sum()
}
