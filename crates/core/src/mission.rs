//! A validated mission: start and goal inside the box and clear of the terrain, clearance and ceiling.

use crate::invalid::FieldError;
use crate::terrain::Terrain;

/// Start, goal and the safety envelope. Only [`Mission::new`] builds one, so every mission is valid
/// for the terrain it was checked against.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mission {
    start: [f64; 3],
    goal: [f64; 3],
    min_clearance_m: f64,
    max_agl_m: Option<f64>,
}

impl Mission {
    /// Checks the mission against `terrain`; every problem is reported with its JSON pointer under `#/mission`.
    pub fn new(
        terrain: &dyn Terrain,
        start: [f64; 3],
        goal: [f64; 3],
        min_clearance_m: f64,
        max_agl_m: Option<f64>,
    ) -> Result<Self, Vec<FieldError>> {
        Self::checked(terrain, start, goal, min_clearance_m, max_agl_m, false)
    }

    /// [`Mission::new`] for a mission that may end where it started (a coverage round trip: the
    /// path goes through the field in between).
    pub fn round_trip(
        terrain: &dyn Terrain,
        start: [f64; 3],
        goal: [f64; 3],
        min_clearance_m: f64,
        max_agl_m: Option<f64>,
    ) -> Result<Self, Vec<FieldError>> {
        Self::checked(terrain, start, goal, min_clearance_m, max_agl_m, true)
    }

    fn checked(
        terrain: &dyn Terrain,
        start: [f64; 3],
        goal: [f64; 3],
        min_clearance_m: f64,
        max_agl_m: Option<f64>,
        may_return: bool,
    ) -> Result<Self, Vec<FieldError>> {
        let mut errs = Vec::new();
        let e = terrain.extent();
        if !(min_clearance_m.is_finite() && (0.0..=e.z).contains(&min_clearance_m)) {
            errs.push(FieldError::new(
                "#/mission/min_clearance_m",
                format!(
                    "min_clearance_m = {min_clearance_m} must be between 0 and the box height {}",
                    e.z
                ),
            ));
        }
        if let Some(a) = max_agl_m {
            if !(a.is_finite() && a > min_clearance_m.max(0.0)) {
                errs.push(FieldError::new(
                    "#/mission/max_agl_m",
                    format!(
                        "max_agl_m = {a} must be greater than min_clearance_m = {min_clearance_m}"
                    ),
                ));
            }
        }
        let clearance = if min_clearance_m.is_finite() {
            min_clearance_m.max(0.0)
        } else {
            0.0
        };
        for (name, p) in [("start", start), ("goal", goal)] {
            let lim = [e.x, e.y, e.z];
            let mut inside = true;
            for k in 0..3 {
                if !(p[k].is_finite() && p[k] >= 0.0 && p[k] <= lim[k]) {
                    inside = false;
                    errs.push(FieldError::new(
                        format!("#/mission/{name}/{k}"),
                        format!("{name}[{k}] = {} is outside the box [0, {}]", p[k], lim[k]),
                    ));
                }
            }
            // over nodata whatever the height: a point placed with `agl_m` there lands on the wall
            let over = (0..2).all(|k| p[k].is_finite() && (0.0..=lim[k]).contains(&p[k]));
            if over && terrain.nodata_along([p[0], p[1]], [p[0], p[1]]).is_some() {
                errs.push(FieldError::new(
                    format!("#/mission/{name}"),
                    format!(
                        "{name} ({}, {}) is over terrain without data (nodata): not flyable",
                        p[0], p[1]
                    ),
                ));
            } else if inside {
                let ground = terrain.height(p[0], p[1]);
                let agl = p[2] - ground;
                if agl < clearance {
                    let what = if agl < 0.0 {
                        format!(
                            "{name} is {:.3} m below terrain (ground {ground:.3} m)",
                            -agl
                        )
                    } else {
                        format!("{name} is {agl:.3} m above terrain (ground {ground:.3} m), less than min_clearance_m = {clearance}")
                    };
                    errs.push(FieldError::new(format!("#/mission/{name}/2"), what));
                } else if let Some(a) = max_agl_m.filter(|a| agl > *a) {
                    errs.push(FieldError::new(
                        format!("#/mission/{name}/2"),
                        format!("{name} is {agl:.3} m above ground, over max_agl_m = {a}"),
                    ));
                }
            }
        }
        if errs.is_empty() {
            let d = ((goal[0] - start[0]).powi(2)
                + (goal[1] - start[1]).powi(2)
                + (goal[2] - start[2]).powi(2))
            .sqrt();
            if d < 1e-6 && !may_return {
                errs.push(FieldError::new(
                    "#/mission/goal",
                    "goal equals start: nothing to plan",
                ));
            }
        }
        if errs.is_empty() {
            Ok(Self {
                start,
                goal,
                min_clearance_m: clearance,
                max_agl_m,
            })
        } else {
            Err(errs)
        }
    }
    /// Start point.
    pub fn start(&self) -> [f64; 3] {
        self.start
    }
    /// Goal point.
    pub fn goal(&self) -> [f64; 3] {
        self.goal
    }
    /// Required clearance above terrain (metres, default 0 as in the paper).
    pub fn min_clearance_m(&self) -> f64 {
        self.min_clearance_m
    }
    /// Optional ceiling above ground level.
    pub fn max_agl_m(&self) -> Option<f64> {
        self.max_agl_m
    }
    /// Straight-line distance start → goal: a lower bound of any path length.
    pub fn straight_distance(&self) -> f64 {
        crate::geom::dist(&self.start, &self.goal)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terrain::{Extent, Peak, Peaks};

    fn hill() -> Peaks {
        Peaks::new(
            Extent {
                x: 100.0,
                y: 100.0,
                z: 400.0,
            },
            vec![Peak {
                center: [50.0, 50.0],
                height: 100.0,
                spread: [10.0, 10.0],
            }],
        )
    }

    #[test]
    fn a_start_below_the_terrain_is_rejected_naming_its_altitude_field_and_the_ground() {
        let e =
            Mission::new(&hill(), [50.0, 50.0, 96.8], [90.0, 90.0, 50.0], 0.0, None).unwrap_err();
        assert_eq!(e.len(), 1);
        assert_eq!(e[0].pointer, "#/mission/start/2");
        assert!(
            e[0].detail
                .contains("3.200 m below terrain (ground 100.000 m)"),
            "{}",
            e[0].detail
        );
    }

    #[test]
    fn points_outside_the_box_and_non_finite_values_name_each_coordinate() {
        let e = Mission::new(
            &hill(),
            [-1.0, f64::NAN, 10.0],
            [10.0, 10.0, 500.0],
            0.0,
            None,
        )
        .unwrap_err();
        let ptrs: Vec<&str> = e.iter().map(|e| e.pointer.as_str()).collect();
        assert_eq!(
            ptrs,
            vec!["#/mission/start/0", "#/mission/start/1", "#/mission/goal/2"]
        );
    }

    #[test]
    fn start_equal_to_goal_is_rejected() {
        let e =
            Mission::new(&hill(), [10.0, 10.0, 10.0], [10.0, 10.0, 10.0], 0.0, None).unwrap_err();
        assert_eq!(e[0].pointer, "#/mission/goal");
    }

    #[test]
    fn clearance_and_ceiling_are_checked_at_start_and_goal() {
        let e = Mission::new(
            &hill(),
            [10.0, 10.0, 1.0],
            [90.0, 90.0, 300.0],
            5.0,
            Some(120.0),
        )
        .unwrap_err();
        assert!(e[0].detail.contains("less than min_clearance_m"));
        assert!(e[1].detail.contains("over max_agl_m"));
    }
}
