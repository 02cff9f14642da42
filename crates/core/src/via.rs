//! Via points (numeric core): what is guaranteed where two legs of a via mission meet.
//!
//! Each leg is its own clamped B-spline, so it passes through its end points exactly and leaves and
//! enters them along its first and last control-polygon edges. At a via point `V` between `P` (the
//! point before) and `N` (the point after) the common direction is `t = (N − P)/|N − P|`; each leg
//! is priced (like a terrain violation) when its end direction there deviates from `t` by more than
//! [`LEG_COST_DEG`], and the returned polyline is feasible only when the turn between the incoming and
//! the outgoing waypoint segment at every via point is at most [`MAX_VIA_TURN_DEG`] (the two
//! halves are each within `MAX_VIA_TURN_DEG / 2` of `t`).

/// The largest turn the returned polyline makes at a via point when it is feasible (degrees).
pub const MAX_VIA_TURN_DEG: f64 = 45.0;
/// The deviation from the common direction at which a leg's cost starts to rise (degrees): a little
/// under half the turn, for the difference between the spline's end tangent and the first chord.
pub const LEG_COST_DEG: f64 = 18.0;

/// Direction constraints at the two ends of one leg (unit vectors; None: free).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Joints {
    /// Direction the leg must leave its start in.
    pub start: Option<[f64; 3]>,
    /// Direction the leg must arrive at its goal in.
    pub end: Option<[f64; 3]>,
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The angle between two vectors (degrees; 0 when either is zero).
pub fn angle_deg(u: [f64; 3], v: [f64; 3]) -> f64 {
    let d = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    let n = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt()
        * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n == 0.0 {
        0.0
    } else {
        (d / n).clamp(-1.0, 1.0).acos().to_degrees()
    }
}

/// The turn at `b` of the polyline `a → b → c` (degrees).
pub fn turn_deg(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    angle_deg(sub(b, a), sub(c, b))
}

/// The joints of leg `k` of the point sequence `pts` (start, via…, goal).
pub fn leg_joints(pts: &[[f64; 3]], k: usize) -> Joints {
    let dir = |i: usize| {
        let t = sub(pts[i + 1], pts[i - 1]);
        let n = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
        [t[0] / n, t[1] / n, t[2] / n]
    };
    Joints {
        start: (k > 0).then(|| dir(k)),
        end: (k + 2 < pts.len()).then(|| dir(k + 1)),
    }
}

impl Joints {
    /// How far (degrees) the control polygon `cps` deviates beyond `limit` from the joint directions,
    /// summed over both ends.
    pub fn excess_deg(&self, cps: &[[f64; 3]], limit: f64) -> f64 {
        let m = cps.len();
        let mut e = 0.0;
        if let Some(t) = self.start {
            e += (angle_deg(t, sub(cps[1], cps[0])) - limit).max(0.0);
        }
        if let Some(t) = self.end {
            e += (angle_deg(t, sub(cps[m - 1], cps[m - 2])) - limit).max(0.0);
        }
        e
    }

    /// True when the polyline `w` leaves and arrives within `MAX_VIA_TURN_DEG / 2` of the joint
    /// directions.
    pub fn polyline_ok(&self, w: &[[f64; 3]]) -> bool {
        let n = w.len();
        let half = MAX_VIA_TURN_DEG / 2.0;
        n >= 2
            && self
                .start
                .is_none_or(|t| angle_deg(t, sub(w[1], w[0])) <= half)
            && self
                .end
                .is_none_or(|t| angle_deg(t, sub(w[n - 1], w[n - 2])) <= half)
    }

    /// True when there is no constraint.
    pub fn is_free(&self) -> bool {
        self.start.is_none() && self.end.is_none()
    }
}

/// Where the point of the polyline nearest to `from` is, as segment index + fraction.
fn position_along(waypoints: &[[f64; 3]], from: [f64; 3]) -> f64 {
    let near = |p: [f64; 3], a: [f64; 3], b: [f64; 3]| {
        let (d, w) = (sub(b, a), sub(p, a));
        let l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        let t = if l2 > 0.0 {
            ((w[0] * d[0] + w[1] * d[1] + w[2] * d[2]) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let q = [a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]];
        (crate::geom::dist(&p, &q), t)
    };
    (0..waypoints.len().saturating_sub(1))
        .map(|i| {
            let (d, t) = near(from, waypoints[i], waypoints[i + 1]);
            (d, i as f64 + t)
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map_or(0.0, |x| x.1)
}

/// What is left of the polyline for a vehicle at `from`: `from`, then the vertices after the point
/// nearest to it (a replan's warm start).
pub fn rest(waypoints: &[[f64; 3]], from: [f64; 3]) -> Vec<[f64; 3]> {
    let seg = position_along(waypoints, from).floor() as usize;
    let mut out = vec![from];
    out.extend(waypoints.iter().skip(seg + 1));
    if out.len() < 2 {
        out.extend(waypoints.last());
    }
    out
}

/// How many of the via points (vertices of `waypoints`, in order) lie before the point of the
/// polyline nearest to `from`: the via points a vehicle at `from` has passed.
pub fn passed(waypoints: &[[f64; 3]], via: &[[f64; 3]], from: [f64; 3]) -> usize {
    let at = position_along(waypoints, from);
    via.iter()
        .filter(|v| {
            waypoints
                .iter()
                .position(|w| w == *v)
                .is_some_and(|i| (i as f64) <= at)
        })
        .count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_joint_direction_at_a_via_point_joins_its_neighbours() {
        let pts = [[0.0, 0.0, 0.0], [10.0, 10.0, 0.0], [20.0, 0.0, 0.0]];
        let (a, b) = (leg_joints(&pts, 0), leg_joints(&pts, 1));
        assert_eq!((a.start, b.end), (None, None));
        assert_eq!(a.end, Some([1.0, 0.0, 0.0]));
        assert_eq!(b.start, a.end);
        assert!((turn_deg(pts[0], pts[1], pts[2]) - 90.0).abs() < 1e-9);
        // a leg arriving along the diagonal deviates 45° from the joint direction
        let cps = [[0.0, 0.0, 0.0], [5.0, 5.0, 0.0], [10.0, 10.0, 0.0]];
        assert!((a.excess_deg(&cps, 18.0) - 27.0).abs() < 1e-9);
    }

    #[test]
    fn a_position_past_a_via_point_counts_it_as_passed() {
        let w = [
            [0.0, 0.0, 0.0],
            [10.0, 0.0, 0.0],
            [20.0, 0.0, 0.0],
            [30.0, 0.0, 0.0],
        ];
        let via = [[10.0, 0.0, 0.0], [20.0, 0.0, 0.0]];
        assert_eq!(passed(&w, &via, [5.0, 1.0, 0.0]), 0);
        assert_eq!(passed(&w, &via, [12.0, -1.0, 0.0]), 1);
        assert_eq!(passed(&w, &via, [29.0, 0.0, 3.0]), 2);
    }

    #[test]
    fn the_rest_of_a_path_starts_at_the_vehicle_and_keeps_the_vertices_ahead() {
        let w = [[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [20.0, 0.0, 0.0]];
        assert_eq!(
            rest(&w, [12.0, 1.0, 0.0]),
            vec![[12.0, 1.0, 0.0], [20.0, 0.0, 0.0]]
        );
        assert_eq!(rest(&w, [-3.0, 0.0, 0.0]), {
            let mut v = vec![[-3.0, 0.0, 0.0]];
            v.extend_from_slice(&w[1..]);
            v
        });
    }
}
