//! Geometry on `[x, y, z]` arrays (local frame: x east, y north, z up, metres), the only file that
//! names `nalgebra`. Positions stay plain `Copy` arrays so that JSON, the spline and the hot path
//! share one representation; the arithmetic goes through nalgebra's fixed-size vectors, which compile
//! to straight-line code with no allocation.

use nalgebra::Vector3;

/// A position `[x, y, z]` in metres.
pub type P3 = [f64; 3];

#[inline]
fn v(p: &P3) -> Vector3<f64> {
    Vector3::new(p[0], p[1], p[2])
}

/// Euclidean distance between two points.
#[inline]
pub fn dist(a: &P3, b: &P3) -> f64 {
    (v(b) - v(a)).norm()
}

/// The point `a + s·(b − a)`.
#[inline]
pub fn lerp(a: &P3, b: &P3, s: f64) -> P3 {
    (v(a) + (v(b) - v(a)) * s).into()
}

/// Length of a polyline (sum of its segment lengths).
pub fn polyline_length(points: &[P3]) -> f64 {
    points.windows(2).map(|w| dist(&w[0], &w[1])).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_lerp_and_length_agree_with_hand_values() {
        assert_eq!(dist(&[0.0, 0.0, 0.0], &[3.0, 4.0, 12.0]), 13.0);
        assert_eq!(
            lerp(&[0.0, 2.0, 4.0], &[10.0, 2.0, 0.0], 0.25),
            [2.5, 2.0, 3.0]
        );
        assert_eq!(
            polyline_length(&[[0.0, 0.0, 0.0], [3.0, 4.0, 0.0], [3.0, 4.0, 2.0]]),
            7.0
        );
    }
}
